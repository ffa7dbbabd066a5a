//! The `::model::Model` trait implementation: names, equation text, the description, and the
//! functions forwarded to the inherent ones.

use proc_macro2::TokenStream;
use quote::quote;

use super::super::ast::Bound;
use super::super::check::{Declared, Description};
use super::super::derive::Built;
use super::parameters::float;
use super::text::EquationText;
use super::Context;

/// `::std::borrow::Cow::Borrowed(...)` of a constant.
fn borrowed(value: TokenStream) -> TokenStream {
    quote!(::std::borrow::Cow::Borrowed(#value))
}

/// A `::model::Declared` constant.
fn declared(d: &Declared) -> TokenStream {
    let [name, unit, tex, doc] = [&d.name, &d.unit, &d.tex, &d.doc].map(|s| borrowed(quote!(#s)));
    quote!(::model::Declared { name: #name, unit: #unit, tex: #tex, doc: #doc })
}

/// The `::model::Description` constant rendering the checked description (the one value that
/// a model loaded at run time is described by too).
fn description(d: &Description) -> TokenStream {
    let [name, doc] = [&d.name, &d.doc].map(|s| borrowed(quote!(#s)));
    let list = |v: &[Declared]| {
        let items = v.iter().map(declared);
        borrowed(quote!(&[#(#items),*]))
    };
    let (coordinates, channels, outputs) =
        (list(&d.coordinates), list(&d.channels), list(&d.outputs));
    let parameters = d.parameters.iter().map(|p| {
        let declared = declared(&p.declared);
        let bound = match p.bound {
            Some(Bound::Positive) => quote!(::model::ParameterBound::Positive),
            Some(Bound::NonNegative) => quote!(::model::ParameterBound::NonNegative),
            None => quote!(::model::ParameterBound::Unbounded),
        };
        let default = match p.default {
            Some(v) => {
                let v = float(v);
                quote!(::core::option::Option::Some(#v))
            }
            None => quote!(::core::option::Option::None),
        };
        quote!(::model::DeclaredParameter { declared: #declared, bound: #bound, default: #default })
    });
    let parameters = borrowed(quote!(&[#(#parameters),*]));
    let op = d.operating_point.iter().map(|&v| float(v));
    let operating_point = borrowed(quote!(&[#(#op),*]));
    let (dissipation, sensitivities) = (d.dissipation, d.sensitivities);
    quote! {
        ::model::Description {
            name: #name,
            doc: #doc,
            coordinates: #coordinates,
            channels: #channels,
            outputs: #outputs,
            parameters: #parameters,
            operating_point: #operating_point,
            dissipation: #dissipation,
            sensitivities: #sensitivities,
        }
    }
}

/// `impl ::model::Model<n, c, k> for <Name>`.
pub fn item(cx: &Context, b: &Built, text: &EquationText) -> TokenStream {
    let Context {
        name,
        parameters: pname,
        n,
        c,
        k,
        vector: vecn,
        matrix: matn,
        base: base_t,
        ..
    } = cx;
    let name_str = name.to_string();
    let decl = &b.declarations;
    let coord_names: Vec<String> = decl
        .coordinates
        .iter()
        .map(|d| d.name.to_string())
        .collect();
    let chan_names: Vec<String> = decl.excitation.iter().map(|d| d.name.to_string()).collect();
    let out_names: Vec<&str> = b.outputs.iter().map(|o| o.name.as_str()).collect();
    let EquationText {
        plain,
        latex,
        linear_plain,
        linear_latex,
    } = text;
    let description = description(&decl.description);
    quote! {
        // The description holds the author's numbers (defaults, operating point).
        #[automatically_derived]
        #[allow(clippy::approx_constant)]
        impl ::model::Model<#n, #c, #k> for #name {
            type Parameters = #pname;
            const NAME: &'static str = #name_str;
            const COORDINATES: [&'static str; #n] = [#(#coord_names),*];
            const CHANNELS: [&'static str; #c] = [#(#chan_names),*];
            const OUTPUTS: [&'static str; #k] = [#(#out_names),*];
            const EQUATIONS: &'static str = #plain;
            const EQUATIONS_LATEX: &'static str = #latex;
            const LINEAR_EQUATIONS: &'static str = #linear_plain;
            const LINEAR_EQUATIONS_LATEX: &'static str = #linear_latex;
            const DESCRIPTION: ::model::Description = #description;
            fn mass_matrix(p: &#pname, q: &#vecn) -> #matn { Self::mass_matrix(p, q) }
            fn residual(p: &#pname, q: &#vecn, qd: &#vecn, qdd: &#vecn, base: &#base_t) -> #vecn {
                Self::residual(p, q, qd, qdd, base)
            }
            fn mass_matrix_and_rest(p: &#pname, q: &#vecn, qd: &#vecn, base: &#base_t) -> (#matn, #vecn) {
                Self::mass_matrix_and_rest(p, q, qd, base)
            }
            fn mass_matrix_and_rest_lanes<const L: usize>(
                p: &#pname, q: &[#vecn; L], qd: &[#vecn; L], base: &[#base_t; L],
                out: &mut [(#matn, #vecn); L],
            ) {
                Self::mass_matrix_and_rest_lanes(p, q, qd, base, out)
            }
            fn accelerations(p: &#pname, q: &#vecn, qd: &#vecn, base: &#base_t)
                -> ::core::result::Result<#vecn, ::model::ModelError> {
                Self::accelerations(p, q, qd, base)
            }
            fn energy(p: &#pname, q: &#vecn, qd: &#vecn, base: &#base_t) -> ::model::Energy {
                Self::energy(p, q, qd, base)
            }
            fn linearize(p: &#pname, q0: &#vecn) -> ::model::Linearization<#n, #c> {
                Self::linearize(p, q0)
            }
            fn outputs(p: &#pname, q: &#vecn, qd: &#vecn, qdd: &#vecn, base: &#base_t) -> ::model::Outputs<#k> {
                Self::outputs(p, q, qd, qdd, base)
            }
            fn linearize_outputs(p: &#pname, q0: &#vecn) -> ::model::OutputLinearization<#n, #c, #k> {
                Self::linearize_outputs(p, q0)
            }
        }
    }
}
