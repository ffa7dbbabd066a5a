//! The parameter struct `<Name>Parameters` and its `::model::ParameterSet` implementation
//! (names, units, declared bounds, lookup by name, validation of the bounds), and `<Name>Required`:
//! the parameters without a default value, from which `<Name>Parameters` is built with the
//! defaults filled in.

use proc_macro2::{Ident, Literal, TokenStream};
use quote::{format_ident, quote};

use super::super::ast::{Bound, Decl};
use super::super::check::{doc_lines, Declarations};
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
pub fn items(cx: &Context, decl: &Declarations) -> TokenStream {
    let (vis, name, pname) = (&cx.vis, &cx.name, &cx.parameters);
    let fields: Vec<&Ident> = decl.parameters.iter().map(|d| &d.name).collect();
    let pnames: Vec<String> = fields.iter().map(|f| f.to_string()).collect();
    let units: Vec<String> = decl
        .parameters
        .iter()
        .map(|d| d.unit.clone().unwrap_or_default())
        .collect();
    let bounds: Vec<TokenStream> = decl
        .parameters
        .iter()
        .map(|d| match d.bound {
            Some(Bound::Positive) => quote!(::model::ParameterBound::Positive),
            Some(Bound::NonNegative) => quote!(::model::ParameterBound::NonNegative),
            None => quote!(::model::ParameterBound::Unbounded),
        })
        .collect();
    let field_docs: Vec<TokenStream> = decl.parameters.iter().map(field_docs).collect();
    let indices: Vec<usize> = (0..fields.len()).collect();
    let count = fields.len();
    let checks: Vec<TokenStream> = decl.parameters.iter().map(check).collect();
    let pdoc = format!(" Parameters of [`{name}`], one `f64` per declared parameter (SI units unless the declaration says otherwise).");
    let rname = format_ident!("{}Required", name);
    let pdoc_construct = format!(
        " Code outside the model should construct it as `{rname} {{ .. }}.into()` (or \
         [`{pname}::from_required`]), which fills in the declared defaults: adding a parameter \
         with a default then breaks no code."
    );
    let required = required(cx, decl, &rname);
    quote! {
        #[doc = #pdoc]
        #[doc = ""]
        #[doc = #pdoc_construct]
        #[derive(Debug, Clone, Copy, PartialEq, Default)]
        #vis struct #pname {
            #( #field_docs pub #fields: f64, )*
        }

        #[automatically_derived]
        impl ::model::ParameterSet for #pname {
            const NAMES: &'static [&'static str] = &[#(#pnames),*];
            const UNITS: &'static [&'static str] = &[#(#units),*];
            const BOUNDS: &'static [::model::ParameterBound] = &[#(#bounds),*];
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
            fn from_values(values: &[f64]) -> ::core::option::Option<Self> {
                if values.len() != #count {
                    return ::core::option::Option::None;
                }
                ::core::option::Option::Some(#pname { #( #fields: values[#indices], )* })
            }
            fn write_values(&self, out: &mut [f64]) {
                out.copy_from_slice(&[#( self.#fields ),*]);
            }
        }

        #required
    }
}

/// A float literal; a negative value is a negated literal, since literals carry no sign.
pub(crate) fn float(v: f64) -> TokenStream {
    let lit = Literal::f64_unsuffixed(v.abs());
    if v < 0.0 {
        quote!(-#lit)
    } else {
        quote!(#lit)
    }
}

/// `<Name>Required`, `From<<Name>Required> for <Name>Parameters`, `from_required` and the
/// list of defaults.
fn required(cx: &Context, decl: &Declarations, rname: &Ident) -> TokenStream {
    let (vis, name, pname) = (&cx.vis, &cx.name, &cx.parameters);
    let with_default = |want: bool| {
        decl.parameters
            .iter()
            .zip(&decl.defaults)
            .filter(move |(_, d)| d.is_some() == want)
    };
    let fields: Vec<&Ident> = with_default(false).map(|(d, _)| &d.name).collect();
    let docs: Vec<TokenStream> = with_default(false).map(|(d, _)| field_docs(d)).collect();
    let defaulted: Vec<&Ident> = with_default(true).map(|(d, _)| &d.name).collect();
    let names: Vec<String> = defaulted.iter().map(|f| f.to_string()).collect();
    let values: Vec<TokenStream> = with_default(true)
        .map(|(_, v)| float(v.unwrap_or_default()))
        .collect();
    let rdoc = format!(
        " The parameters of [`{name}`] that have no default value. Construct [`{pname}`] as \
         `{rname} {{ .. }}.into()`: the declared defaults fill in the rest, so adding a \
         parameter with a default breaks no code that builds parameters this way."
    );
    quote! {
        #[doc = #rdoc]
        #[derive(Debug, Clone, Copy, PartialEq, Default)]
        #vis struct #rname {
            #( #docs pub #fields: f64, )*
        }

        // Defaults are the author's numbers: a mass of 6.28 kg is not an approximation of tau.
        #[automatically_derived]
        #[allow(clippy::approx_constant)]
        impl ::core::convert::From<#rname> for #pname {
            fn from(required: #rname) -> Self {
                let #rname { #( #fields ),* } = required;
                #pname { #( #fields, )* #( #defaulted: #values, )* }
            }
        }

        #[allow(clippy::approx_constant)]
        impl #pname {
            /// The declared default values, `(name, value)`, in declaration order; the
            /// parameters not listed are required.
            pub const DEFAULTS: &'static [(&'static str, f64)] = &[#( (#names, #values) ),*];

            /// The parameters from the required ones, every other one at its declared default
            /// (the same as `required.into()`).
            pub fn from_required(required: #rname) -> Self {
                ::core::convert::From::from(required)
            }
        }
    }
}
