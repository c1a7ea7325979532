//! What must not compile: the affine algebra and the typed coordinate spaces.
//!
//! Each file under `tests/ui/` is a small program that must fail to compile with the error
//! recorded beside it in a `.stderr` file (regenerate with `TRYBUILD=overwrite` after a
//! deliberate change).

#[test]
fn typed_spaces_and_affine_algebra() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
    t.pass("tests/ui-pass/*.rs");
}
