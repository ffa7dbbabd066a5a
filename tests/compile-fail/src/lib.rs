//! Compile-fail cases of the `lagrangian!` language live in `ui/` (one mistake per file, with
//! the compiler's expected message in the `.stderr` beside it); `tests/ui.rs` runs them with
//! trybuild. This library is empty: the package exists so that trybuild's scratch project
//! depends on `model` and nothing else.
