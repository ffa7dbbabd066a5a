//! The `lagrangian!` macro pipeline, as ordinary functions, one module per stage (the layout
//! of thiserror's and serde_derive's implementations): parse ([`ast`]) -> check ([`check`]:
//! every user-facing rule, errors combined) -> derive ([`derive`]: Lagrange's equations, split,
//! linearization, straight-line programs) -> emit ([`emit`]: one function per generated
//! section). The proc-macro crate `model-macros` only calls [`generate`]; [`source`] finds a
//! model's definition in a source file, so tests, benchmarks and examples derive the models
//! from the very text the macro sees.

pub mod ast;
pub mod check;
pub mod derive;
pub mod emit;
pub mod file;
pub mod runtime;
pub mod source;

use proc_macro2::TokenStream;
use quote::quote;

/// Generates the items of a `lagrangian!` invocation. On any mistake it returns the compile
/// errors (all independent ones together) plus a unit struct of the model's name, so one typo
/// does not cascade into unrelated "not found" errors.
pub fn generate(input: TokenStream) -> TokenStream {
    let def: ast::LagrangianDef = match syn::parse2(input) {
        Ok(d) => d,
        Err(e) => return e.to_compile_error(),
    };
    let vis = def.vis.clone();
    let name = def.name.clone();
    match build(def) {
        Ok(mut built) => emit::emit(&mut built),
        Err(e) => {
            let err = e.to_compile_error();
            quote! {
                #err
                #[allow(dead_code)]
                #vis struct #name;
            }
        }
    }
}

/// Checks and derives a parsed definition: everything [`emit::emit`] needs.
pub fn build(def: ast::LagrangianDef) -> Result<derive::Built, syn::Error> {
    derive::derive(check::check(def)?)
}
