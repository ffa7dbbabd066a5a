//! A model's definition from the Rust source file that holds it, so that tests, benchmarks
//! and examples derive the models from the very text the macro sees (for instance
//! `include_str!("../../model/src/models/head_neck4.rs")`) instead of from a copy that could
//! drift from it.

use proc_macro2::{Span, TokenStream};

use super::ast::LagrangianDef;
use super::check::Checked;
use super::derive::Built;

/// The token stream inside the top-level `lagrangian! { ... }` invocation of `source` whose
/// model is named `name`.
pub fn find(source: &str, name: &str) -> Result<TokenStream, syn::Error> {
    let file = syn::parse_file(source)?;
    let mut others = Vec::new();
    for item in file.items {
        let syn::Item::Macro(m) = item else { continue };
        if !m.mac.path.is_ident("lagrangian") {
            continue;
        }
        let def: LagrangianDef = syn::parse2(m.mac.tokens.clone())?;
        if def.name == name {
            return Ok(m.mac.tokens);
        }
        others.push(def.name.to_string());
    }
    Err(syn::Error::new(
        Span::call_site(),
        format!(
            "no `lagrangian!` invocation named `{name}` (the source defines: {})",
            if others.is_empty() {
                "none".to_string()
            } else {
                others.join(", ")
            }
        ),
    ))
}

/// The parsed definition of the model `name` in `source`.
pub fn definition(source: &str, name: &str) -> Result<LagrangianDef, syn::Error> {
    syn::parse2(find(source, name)?)
}

/// Checks the model `name` of `source`: its energies parsed into a fresh pool, not yet
/// derived (what the derivation benchmarks start from).
pub fn check(source: &str, name: &str) -> Result<Checked, syn::Error> {
    super::check::check(definition(source, name)?)
}

/// Checks and derives the model `name` of `source`, as the macro does.
pub fn build(source: &str, name: &str) -> Result<Built, syn::Error> {
    super::build(definition(source, name)?)
}
