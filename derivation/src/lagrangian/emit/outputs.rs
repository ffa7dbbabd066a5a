//! The named outputs: `outputs` (values with their first two time derivatives) and
//! `linearize_outputs` (their Jacobians at an operating point).

use proc_macro2::TokenStream;
use quote::quote;

use super::{Codes, Context};

/// The `outputs` and `linearize_outputs` functions.
pub fn items(cx: &Context, codes: &Codes) -> TokenStream {
    let outputs = outputs(cx, codes);
    let linear = linearize_outputs(cx, codes);
    quote!(#outputs #linear)
}

fn outputs(cx: &Context, codes: &Codes) -> TokenStream {
    let Context {
        parameters: pname,
        k,
        nalgebra: nalg,
        vector: vecn,
        base: base_t,
        ..
    } = cx;
    let code = &codes.outputs;
    let out_stmts = &code.statements;
    let mut out_assign = TokenStream::new();
    for idx in 0..*k {
        let (v, r, a) = (
            code.output(3 * idx),
            code.output(3 * idx + 1),
            code.output(3 * idx + 2),
        );
        out_assign.extend(quote!(value[#idx] = #v; rate[#idx] = #r; acceleration[#idx] = #a;));
    }
    quote! {
        /// Named outputs with their first two time derivatives.
        pub fn outputs(p: &#pname, q: &#vecn, qd: &#vecn, qdd: &#vecn, base: &#base_t) -> ::model::Outputs<#k> {
            let _ = (p, q, qd, qdd, base);
            #out_stmts
            let mut value = #nalg::SVector::<f64, #k>::zeros();
            let mut rate = #nalg::SVector::<f64, #k>::zeros();
            let mut acceleration = #nalg::SVector::<f64, #k>::zeros();
            #out_assign
            ::model::Outputs { value, rate, acceleration }
        }
    }
}

fn linearize_outputs(cx: &Context, codes: &Codes) -> TokenStream {
    let Context {
        parameters: pname,
        n,
        c,
        k,
        nalgebra: nalg,
        vector: vecn,
        ..
    } = cx;
    let code = &codes.output_linear;
    let ol_stmts = &code.statements;
    // Order of the program's outputs: see `derive::Programs::output_linear`.
    let mut next = code.outputs.iter();
    let mut next = || next.next().cloned().unwrap_or_default();
    let mut ol_assign = TokenStream::new();
    for idx in 0..*k {
        let e = next();
        ol_assign.extend(quote!(value0[#idx] = #e;));
        for j in 0..*n {
            let (pq, aqdd, aqd, aq) = (next(), next(), next(), next());
            ol_assign.extend(quote! {
                p_q[(#idx, #j)] = #pq; a_qdd[(#idx, #j)] = #aqdd;
                a_qd[(#idx, #j)] = #aqd; a_q[(#idx, #j)] = #aq;
            });
        }
        for j in 0..*c {
            let (pb, ab) = (next(), next());
            ol_assign.extend(quote!(p_base[(#idx, #j)] = #pb; a_base[(#idx, #j)] = #ab;));
        }
    }
    quote! {
        /// Jacobians of the outputs (values and accelerations) about `q0`, base at rest.
        pub fn linearize_outputs(p: &#pname, q0: &#vecn) -> ::model::OutputLinearization<#n, #c, #k> {
            let _ = (p, q0);
            #ol_stmts
            let mut value0 = #nalg::SVector::<f64, #k>::zeros();
            let mut p_q = #nalg::SMatrix::<f64, #k, #n>::zeros();
            let mut p_base = #nalg::SMatrix::<f64, #k, #c>::zeros();
            let mut a_qdd = #nalg::SMatrix::<f64, #k, #n>::zeros();
            let mut a_qd = #nalg::SMatrix::<f64, #k, #n>::zeros();
            let mut a_q = #nalg::SMatrix::<f64, #k, #n>::zeros();
            let mut a_base = #nalg::SMatrix::<f64, #k, #c>::zeros();
            #ol_assign
            ::model::OutputLinearization { value0, p_q, p_base, a_qdd, a_qd, a_q, a_base }
        }
    }
}
