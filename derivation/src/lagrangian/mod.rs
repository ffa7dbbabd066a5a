//! The `lagrangian!` expansion pipeline, as ordinary functions: parse ([`ast`]) -> check and
//! derive ([`check`]) -> emit ([`emit`]). The proc-macro crate `model-macros` only calls
//! [`generate`].

pub mod ast;
pub mod check;
pub mod emit;

use proc_macro2::TokenStream;
use quote::quote;

/// Expands a `lagrangian!` invocation. On any mistake it returns the compile errors (all
/// independent ones together) plus a unit struct of the model's name, so one typo does not
/// cascade into unrelated "not found" errors.
pub fn generate(input: TokenStream) -> TokenStream {
    let def: ast::LagrangianDef = match syn::parse2(input) {
        Ok(d) => d,
        Err(e) => return e.to_compile_error(),
    };
    let vis = def.vis.clone();
    let name = def.name.clone();
    match check::build(def) {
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
