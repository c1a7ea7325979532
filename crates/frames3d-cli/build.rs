//! Decides which of the tests against real OpenGL this machine can run (see
//! `oracle/probe.rs`), and whether the Python package's tests can run (`tests/python.rs`:
//! python3 with maturin, pytest, hypothesis, scipy, nbclient, ipykernel, matplotlib, dask and
//! pytransform3d); the others are reported as ignored, with the reason.

include!("../../oracle/probe.rs");

fn main() {
    println!("cargo::rerun-if-changed=../../oracle/probe.rs");
    probe();
    println!("cargo::rustc-check-cfg=cfg(frames_python)");
    let python = std::process::Command::new("python3")
        .args(["-c", "import maturin, pytest, hypothesis, scipy, numpy, nbclient, ipykernel, matplotlib, dask.array, pytransform3d"])
        .output()
        .is_ok_and(|o| o.status.success());
    if python {
        println!("cargo::rustc-cfg=frames_python");
    }
}
