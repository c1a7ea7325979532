//! Decides whether the URDF tests can ask pytransform3d (`tests/urdf.rs`): with `python3` and
//! the package, the cfg `frames_pytransform3d`; without, the tests are reported as ignored,
//! with the reason, never as passed.

fn main() {
    println!("cargo::rustc-check-cfg=cfg(frames_pytransform3d)");
    println!("cargo::rerun-if-env-changed=PATH");
    println!("cargo::rerun-if-changed=build.rs");
    let found = std::process::Command::new("python3")
        .args(["-c", "import pytransform3d.urdf"])
        .output()
        .is_ok_and(|o| o.status.success());
    if found {
        println!("cargo::rustc-cfg=frames_pytransform3d");
    }
}
