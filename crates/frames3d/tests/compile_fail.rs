//! What must not compile: the affine algebra and the typed coordinate spaces.
//!
//! Each file under `tests/ui/` is a small program that must fail to compile with the error
//! recorded beside it in a `.stderr` file (regenerate with `TRYBUILD=overwrite` after a
//! deliberate change). The messages are those of the stable toolchain CI runs; other
//! toolchains word them differently, so the MSRV run of `.ci/run` skips
//! `must_not_compile_with_these_errors` by name and runs `must_compile` alone.

#[test]
fn must_not_compile_with_these_errors() {
    trybuild::TestCases::new().compile_fail("tests/ui/*.rs");
}

#[test]
fn must_compile() {
    trybuild::TestCases::new().pass("tests/ui-pass/*.rs");
}
