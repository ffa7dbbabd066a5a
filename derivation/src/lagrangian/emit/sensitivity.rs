//! `linearize_with_sensitivities` (emitted with `generate { sensitivities }`): the linearization `M0, C0, K0, B0, r0` about an operating
//! point together with its exact derivatives in every declared parameter, from one
//! straight-line program (see [`super::super::derive::Sensitivity`]).

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use super::super::derive::{Part, Slot};
use super::{Code, Context};

/// The assignments of the linearization's entries to `m0, c0, k0, b0, r0` (the first outputs
/// of the program, in [`super::super::derive::Programs::linear`]'s order).
fn linearization_assignments(cx: &Context, outputs: &[TokenStream]) -> TokenStream {
    let (n, c) = (cx.n, cx.c);
    let mut next = outputs.iter();
    let mut t = TokenStream::new();
    for (mat, rows, cols) in [("m0", n, n), ("c0", n, n), ("k0", n, n), ("b0", n, c)] {
        let m = format_ident!("{}", mat);
        for i in 0..rows {
            for j in 0..cols {
                let e = next.next().cloned().unwrap_or_default();
                t.extend(quote!(lin.#m[(#i, #j)] = #e;));
            }
        }
    }
    for i in 0..n {
        let e = next.next().cloned().unwrap_or_default();
        t.extend(quote!(lin.r0[#i] = #e;));
    }
    t
}

/// `d[k].part[(row, col)] = e;` for one derivative output.
fn slot_assignment(slot: &Slot, e: &TokenStream) -> TokenStream {
    let Slot {
        parameter,
        part,
        row,
        col,
    } = *slot;
    let field = format_ident!("{}", part.field());
    if part == Part::Residual {
        quote!(d[#parameter].#field[#row] = #e;)
    } else {
        quote!(d[#parameter].#field[(#row, #col)] = #e;)
    }
}

/// The inherent `linearize_with_sensitivities` function and the `PARAMETER_COUNT` constant.
pub fn items(cx: &Context, code: &Code, slots: &[Slot], parameters: usize) -> TokenStream {
    let Context {
        parameters: pname,
        n,
        c,
        vector: vecn,
        ..
    } = cx;
    let stmts = &code.statements;
    let entries = cx.n * (3 * cx.n + cx.c + 1);
    let lin_assign =
        linearization_assignments(cx, &code.outputs[..entries.min(code.outputs.len())]);
    let slot_assign: TokenStream = slots
        .iter()
        .zip(code.outputs.iter().skip(entries))
        .map(|(s, e)| slot_assignment(s, e))
        .collect();
    let doc = format!(
        " The linearization about `q0` (as [`Self::linearize`]) and its exact derivatives in \
         each of the {parameters} parameters, in declaration order: `d[k].m0 = dM0/dp_k`, \
         `d[k].c0 = dC0/dp_k`, `d[k].k0 = dK0/dp_k`, `d[k].b0 = dB0/dp_k`, `d[k].r0 = \
         dr0/dp_k` at fixed `q0`. Derived symbolically and computed by one straight-line \
         program shared with the matrices ({} operations, {} non-zero derivative entries).",
        code.ops,
        slots.len()
    );
    let count_doc = format!(" Number of declared parameters ({parameters}).");
    quote! {
        #[doc = #count_doc]
        pub const PARAMETER_COUNT: usize = #parameters;

        #[doc = #doc]
        pub fn linearize_with_sensitivities(p: &#pname, q0: &#vecn)
            -> (::model::Linearization<#n, #c>, [::model::Linearization<#n, #c>; #parameters])
        {
            let _ = (p, q0);
            #stmts
            let mut lin = ::model::Linearization::<#n, #c>::zeros();
            let mut d = [::model::Linearization::<#n, #c>::zeros(); #parameters];
            #lin_assign
            #slot_assign
            (lin, d)
        }
    }
}

/// The places of the output linearization's entries, in the order of
/// [`super::super::derive::Programs::output_linear`] (see `emit::outputs`).
fn output_places(cx: &Context) -> Vec<TokenStream> {
    let mut places = Vec::new();
    for idx in 0..cx.k {
        places.push(quote!(value0[#idx]));
        for j in 0..cx.n {
            places.push(quote!(p_q[(#idx, #j)]));
            places.push(quote!(a_qdd[(#idx, #j)]));
            places.push(quote!(a_qd[(#idx, #j)]));
            places.push(quote!(a_q[(#idx, #j)]));
        }
        for j in 0..cx.c {
            places.push(quote!(p_base[(#idx, #j)]));
            places.push(quote!(a_base[(#idx, #j)]));
        }
    }
    places
}

/// The inherent `linearize_outputs_with_sensitivities` function.
pub fn output_items(
    cx: &Context,
    code: &Code,
    slots: &[(usize, usize)],
    parameters: usize,
) -> TokenStream {
    let Context {
        parameters: pname,
        n,
        c,
        k,
        vector: vecn,
        ..
    } = cx;
    let places = output_places(cx);
    let stmts = &code.statements;
    let mut assign = TokenStream::new();
    for (place, e) in places.iter().zip(&code.outputs) {
        assign.extend(quote!(out.#place = #e;));
    }
    for (&(param, index), e) in slots.iter().zip(code.outputs.iter().skip(places.len())) {
        let place = &places[index];
        assign.extend(quote!(d[#param].#place = #e;));
    }
    let doc = format!(
        " The output linearization about `q0` (as [`Self::linearize_outputs`]) and its exact \
         derivatives in each of the {parameters} parameters, in declaration order, at fixed \
         `q0` ({} operations, {} non-zero derivative entries).",
        code.ops,
        slots.len()
    );
    quote! {
        #[doc = #doc]
        pub fn linearize_outputs_with_sensitivities(p: &#pname, q0: &#vecn)
            -> (
                ::model::OutputLinearization<#n, #c, #k>,
                [::model::OutputLinearization<#n, #c, #k>; #parameters],
            )
        {
            let _ = (p, q0);
            #stmts
            let mut out = ::model::OutputLinearization::<#n, #c, #k>::zeros();
            let mut d = [::model::OutputLinearization::<#n, #c, #k>::zeros(); #parameters];
            #assign
            (out, d)
        }
    }
}

/// `impl ::model::runtime::LinearSensitivity<n, c, k, p> for <Name>`.
pub fn trait_impl(cx: &Context, parameters: usize) -> TokenStream {
    let Context {
        name,
        parameters: pname,
        n,
        c,
        k,
        vector: vecn,
        ..
    } = cx;
    quote! {
        #[automatically_derived]
        impl ::model::runtime::LinearSensitivity<#n, #c, #k, #parameters> for #name {
            fn linearize_with_sensitivities(p: &#pname, q0: &#vecn)
                -> (::model::Linearization<#n, #c>, [::model::Linearization<#n, #c>; #parameters])
            {
                Self::linearize_with_sensitivities(p, q0)
            }
            fn linearize_outputs_with_sensitivities(p: &#pname, q0: &#vecn)
                -> (
                    ::model::OutputLinearization<#n, #c, #k>,
                    [::model::OutputLinearization<#n, #c, #k>; #parameters],
                )
            {
                Self::linearize_outputs_with_sensitivities(p, q0)
            }
        }
    }
}
