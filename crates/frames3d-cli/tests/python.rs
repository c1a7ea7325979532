//! The Python package's tests, run from `cargo test`: builds the wheel of `python/` with
//! maturin, installs it into `target/python-site` (not into the interpreter's packages), and
//! runs its pytest suite (scipy as the oracle, Mesa for `frames3d.gl`, hypothesis, the
//! docstrings' examples, the notebook, dask, pytransform3d for the frame graph). Without
//! python3 and those packages the test is reported as ignored, with the command that installs
//! them.

use std::path::{Path, PathBuf};
use std::process::Command;

#[path = "../../../oracle/support.rs"]
mod support;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().unwrap()
}

fn run(cmd: &mut Command, what: &str) -> String {
    let out = cmd.output().unwrap_or_else(|e| panic!("{what}: cannot start: {e}"));
    let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "{what} failed:\n{text}");
    text
}

#[test]
#[cfg_attr(
    not(all(frames_python, frames_mesa)),
    ignore = "needs python3 with maturin, pytest, hypothesis, scipy, nbclient, ipykernel, matplotlib, dask and pytransform3d (pip install maturin pytest hypothesis scipy nbclient ipykernel matplotlib 'dask[array]' pytransform3d), and Mesa for frames3d.gl's oracle (see oracle/probe.rs)"
)]
fn the_python_package_passes_its_tests() {
    let repo = repo();
    let python = repo.join("python");
    let wheels = repo.join("target/python-wheels");
    let site = repo.join("target/python-site");
    let _ = std::fs::remove_dir_all(&wheels);
    let _ = std::fs::remove_dir_all(&site);
    run(
        Command::new("python3")
            .args(["-m", "maturin", "build", "--release", "--quiet", "--out"])
            .arg(&wheels)
            .arg("--manifest-path")
            .arg(python.join("Cargo.toml"))
            .env("CARGO_TARGET_DIR", python.join("target")),
        "maturin build",
    );
    let wheel = std::fs::read_dir(&wheels)
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| p.extension().is_some_and(|x| x == "whl"))
        .expect("maturin wrote no wheel");
    run(
        Command::new("python3")
            .args(["-m", "pip", "install", "--quiet", "--no-deps", "--disable-pip-version-check", "--target"])
            .arg(&site)
            .arg(&wheel),
        "pip install",
    );
    let log = run(
        Command::new("python3")
            // From the tests' directory, so that `python/frames3d` (the sources, without the
            // compiled module) does not hide the installed package.
            .args(["-m", "pytest", "-q", "-rs", "-p", "no:cacheprovider", "."])
            .current_dir(python.join("tests"))
            .env("PYTHONPATH", &site)
            .env("FRAMES_GL_ORACLE", support::oracles_here().gl_replay),
        "pytest",
    );
    println!("{log}");
    assert!(!log.contains(" skipped"), "pytest skipped tests; every test must run:\n{log}");
    assert!(log.contains(" passed"), "pytest ran no test:\n{log}");
}
