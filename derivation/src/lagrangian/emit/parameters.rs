//! The parameter struct `<Name>Parameters` and its `::model::ParameterSet` implementation
//! (names, units, lookup by name, validation of the declared bounds).

use proc_macro2::{Ident, TokenStream};
use quote::quote;

use super::super::ast::{Bound, Decl};
use super::super::check::doc_lines;
use super::super::derive::Built;
use super::{docs, Context};

/// A field's docs: the declaration's doc comment (or a placeholder) and its unit.
fn field_docs(d: &Decl) -> TokenStream {
    let mut lines = doc_lines(&d.attrs);
    if lines.is_empty() {
        lines.push(format!("Parameter `{}`.", d.name));
    }
    if let Some(u) = &d.unit {
        lines.push(String::new());
        lines.push(format!("Unit: `{u}`."));
    }
    docs(&lines)
}

/// The checks of `validate` for one parameter: finite, and within its bound.
fn check(d: &Decl) -> TokenStream {
    let f = &d.name;
    let fname = f.to_string();
    let bound = match d.bound {
        Some(Bound::Positive) => quote! {
            if !(self.#f > 0.0) {
                return ::core::result::Result::Err(::model::ModelError::InvalidParameter {
                    name: #fname.to_string(), value: self.#f, reason: "must be > 0".to_string(),
                });
            }
        },
        Some(Bound::NonNegative) => quote! {
            if !(self.#f >= 0.0) {
                return ::core::result::Result::Err(::model::ModelError::InvalidParameter {
                    name: #fname.to_string(), value: self.#f, reason: "must be >= 0".to_string(),
                });
            }
        },
        None => quote!(),
    };
    quote! {
        if !self.#f.is_finite() {
            return ::core::result::Result::Err(::model::ModelError::InvalidParameter {
                name: #fname.to_string(), value: self.#f, reason: "must be finite".to_string(),
            });
        }
        #bound
    }
}

/// `<Name>Parameters` and its `ParameterSet` implementation.
pub fn items(cx: &Context, b: &Built) -> TokenStream {
    let (vis, name, pname) = (&cx.vis, &cx.name, &cx.parameters);
    let fields: Vec<&Ident> = b.parameters.iter().map(|d| &d.name).collect();
    let pnames: Vec<String> = fields.iter().map(|f| f.to_string()).collect();
    let units: Vec<String> = b
        .parameters
        .iter()
        .map(|d| d.unit.clone().unwrap_or_default())
        .collect();
    let field_docs: Vec<TokenStream> = b.parameters.iter().map(field_docs).collect();
    let indices: Vec<usize> = (0..fields.len()).collect();
    let checks: Vec<TokenStream> = b.parameters.iter().map(check).collect();
    let pdoc = format!(" Parameters of [`{name}`], one `f64` per declared parameter (SI units unless the declaration says otherwise).");
    quote! {
        #[doc = #pdoc]
        #[derive(Debug, Clone, Copy, PartialEq, Default)]
        #vis struct #pname {
            #( #field_docs pub #fields: f64, )*
        }

        #[automatically_derived]
        impl ::model::ParameterSet for #pname {
            const NAMES: &'static [&'static str] = &[#(#pnames),*];
            const UNITS: &'static [&'static str] = &[#(#units),*];
            fn value(&self, index: usize) -> ::core::option::Option<f64> {
                match index {
                    #( #indices => ::core::option::Option::Some(self.#fields), )*
                    _ => ::core::option::Option::None,
                }
            }
            fn set(&mut self, name: &str, value: f64) -> ::core::result::Result<(), ::model::ModelError> {
                match name {
                    #( #pnames => self.#fields = value, )*
                    _ => return ::core::result::Result::Err(::model::ModelError::UnknownParameter(name.to_string())),
                }
                ::core::result::Result::Ok(())
            }
            fn validate(&self) -> ::core::result::Result<(), ::model::ModelError> {
                #( #checks )*
                ::core::result::Result::Ok(())
            }
        }
    }
}
