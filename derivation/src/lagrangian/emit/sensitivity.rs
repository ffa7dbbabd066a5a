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
        }
    }
}
