//! Compile-fail tests of the `lagrangian!` language: every DSL mistake is a compile error at
//! the offending token, with a message saying what is wrong and what is expected.

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.compile_fail("ui/*.rs");
}
