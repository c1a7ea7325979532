//! Decides which of the tests against real OpenGL this machine can run (see
//! `oracle/probe.rs`); the others are reported as ignored, with the reason.

include!("../../oracle/probe.rs");

fn main() {
    println!("cargo::rerun-if-changed=../../oracle/probe.rs");
    probe();
}
