//! The `lagrangian!` macro: energies in, Lagrange's equations, linearized matrices and
//! straight-line Rust out, at compile time. All the work (parse, check, derive, emit) is in
//! `derivation::lagrangian`, where it is unit-testable without a compiler invocation; this crate
//! only hands the tokens over. The language is documented in `docs/GRAMMAR.md` and on
//! `model::lagrangian`.

/// Derives a model from its energies. See the `model` crate for the language and an example.
#[proc_macro]
pub fn lagrangian(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    derivation::lagrangian::generate(input.into()).into()
}
