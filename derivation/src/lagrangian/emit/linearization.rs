//! `linearize`: the Jacobian linearization `M0, C0, K0, B0, r0` about an operating point.

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use super::{Codes, Context};

/// The `linearize` function.
pub fn items(cx: &Context, codes: &Codes) -> TokenStream {
    let Context {
        parameters: pname,
        n,
        c,
        nalgebra: nalg,
        vector: vecn,
        vector_expr: vecn_x,
        matrix_expr: matn_x,
        ..
    } = cx;
    let (n, c) = (*n, *c);
    let linear = &codes.linear;
    let lin_stmts = &linear.statements;
    // The program's outputs are M0, C0, K0 (n x n), B0 (n x c), row-major, then r0.
    let mut next = linear.outputs.iter();
    let mut lin_assign = TokenStream::new();
    for (mat, rows, cols) in [("m0", n, n), ("c0", n, n), ("k0", n, n), ("b0", n, c)] {
        let m = format_ident!("{}", mat);
        for i in 0..rows {
            for j in 0..cols {
                let e = next.next().cloned().unwrap_or_default();
                lin_assign.extend(quote!(#m[(#i, #j)] = #e;));
            }
        }
    }
    for i in 0..n {
        let e = next.next().cloned().unwrap_or_default();
        lin_assign.extend(quote!(r0[#i] = #e;));
    }
    quote! {
        /// Jacobian linearization about `q0` with the base at rest: `M0, C0, K0, B0, r0`.
        pub fn linearize(p: &#pname, q0: &#vecn) -> ::model::Linearization<#n, #c> {
            let _ = (p, q0);
            #lin_stmts
            let mut m0 = #matn_x::zeros();
            let mut c0 = #matn_x::zeros();
            let mut k0 = #matn_x::zeros();
            let mut b0 = #nalg::SMatrix::<f64, #n, #c>::zeros();
            let mut r0 = #vecn_x::zeros();
            #lin_assign
            ::model::Linearization { m0, c0, k0, b0, r0 }
        }
    }
}
