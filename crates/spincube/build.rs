//! Decides which of the tests against real OpenGL this machine can run (see
//! `oracle/probe.rs`), and whether it can run the page's tests in a browser
//! (`tests/browser.rs`); the others are reported as ignored, with the reason.

include!("../../oracle/probe.rs");

/// `frames_browser`: Node.js, Chromium, the page's npm packages (`npm install --prefix web`),
/// the `wasm-bindgen` command and the wasm32 standard library are all here.
fn probe_browser() {
    println!("cargo::rustc-check-cfg=cfg(frames_browser)");
    println!("cargo::rerun-if-env-changed=FRAMES_CHROMIUM");
    let chromium = std::env::var("FRAMES_CHROMIUM").unwrap_or_else(|_| "/usr/bin/chromium".into());
    let sysroot = std::process::Command::new(std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into()))
        .args(["--print", "sysroot"])
        .output()
        .ok()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_owned())
        .unwrap_or_default();
    let wasm_std = format!("{sysroot}/lib/rustlib/wasm32-unknown-unknown");
    let packages =
        ["../../web/node_modules/playwright-core/package.json", "../../web/node_modules/pngjs/package.json"];
    if on_path("node")
        && on_path("wasm-bindgen")
        && any_exists(&[&chromium])
        && packages.iter().all(|p| any_exists(&[p]))
        && any_exists(&[&wasm_std])
    {
        println!("cargo::rustc-cfg=frames_browser");
    }
}

fn main() {
    println!("cargo::rerun-if-changed=../../oracle/probe.rs");
    probe();
    probe_browser();
}
