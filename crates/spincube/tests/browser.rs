//! The page in a real browser: builds the WebAssembly module (`web/build.sh`), then runs
//! `web/tests/` with Node's test runner, Playwright driving headless Chromium on WebGL2. The
//! tests compare the page's canvas with this package's native `--headless` render, click its
//! buttons, and check that its playground prints what the `frames` program prints. A test
//! there that fails, or is skipped, fails this one. Where Node, Chromium, the npm packages or
//! wasm-bindgen are missing, the build script says so and this is reported as ignored.

use std::path::{Path, PathBuf};
use std::process::Command;

fn repository() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The `frames` program: built beside this package's programs by `cargo test --workspace`;
/// when only this package is tested, built into a target directory of its own.
fn frames_program() -> PathBuf {
    let beside = Path::new(env!("CARGO_BIN_EXE_spincube"))
        .with_file_name(format!("frames{}", std::env::consts::EXE_SUFFIX));
    if beside.is_file() {
        return beside;
    }
    let target = repository().join("target/browser-test");
    let status = Command::new(env!("CARGO"))
        .args(["build", "--quiet", "-p", "frames3d-cli", "--bin", "frames", "--target-dir"])
        .arg(&target)
        .current_dir(repository())
        .status()
        .expect("cargo runs");
    assert!(status.success(), "cargo build of the frames program failed");
    target.join("debug").join(format!("frames{}", std::env::consts::EXE_SUFFIX))
}

#[test]
#[cfg_attr(
    not(frames_browser),
    ignore = "needs Node.js, Chromium (apt-get install chromium), the page's npm packages (npm install --prefix web), \
              wasm-bindgen (cargo install wasm-bindgen-cli --version 0.2.130) and the wasm32-unknown-unknown target"
)]
fn the_page_in_headless_chromium() {
    let root = repository();
    let built =
        Command::new("bash").arg(root.join("web/build.sh")).env("CARGO", env!("CARGO")).status().unwrap();
    assert!(built.success(), "web/build.sh failed");
    let out = Command::new("node")
        .args(["--test", "--test-reporter=tap", "tests/"])
        .current_dir(root.join("web"))
        .env("SPINCUBE_BIN", env!("CARGO_BIN_EXE_spincube"))
        .env("FRAMES_BIN", frames_program())
        .output()
        .expect("node runs");
    let report = String::from_utf8_lossy(&out.stdout);
    eprintln!("{report}{}", String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "the page's tests failed");
    let count = |what: &str| {
        report
            .lines()
            .find_map(|l| l.strip_prefix(&format!("# {what} ")))
            .and_then(|n| n.trim().parse::<u32>().ok())
            .unwrap_or_else(|| panic!("the report has no '# {what}' line"))
    };
    assert_eq!((count("fail"), count("skipped"), count("todo"), count("cancelled")), (0, 0, 0, 0));
    assert!(count("pass") >= 10, "only {} of the page's tests ran", count("pass"));
}
