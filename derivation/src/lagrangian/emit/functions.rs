//! The equations of motion as functions: `mass_matrix`, `residual`, `mass_matrix_and_rest`,
//! `accelerations` and `energy`.

use proc_macro2::TokenStream;
use quote::quote;

use super::{Codes, Context};

/// Assignments filling the symmetric `m` from its upper triangle, given row by row.
fn symmetric_fill(n: usize, outputs: &[TokenStream]) -> Vec<TokenStream> {
    let slots = (0..n).flat_map(|i| (i..n).map(move |j| (i, j)));
    slots
        .zip(outputs)
        .map(|((i, j), e)| {
            if i == j {
                quote!(m[(#i, #j)] = #e;)
            } else {
                quote!(m[(#i, #j)] = #e; m[(#j, #i)] = m[(#i, #j)];)
            }
        })
        .collect()
}

/// `mass_matrix`, `residual`, `mass_matrix_and_rest`, `accelerations`, `energy`.
pub fn items(cx: &Context, codes: &Codes) -> TokenStream {
    let Context {
        parameters: pname,
        n,
        vector: vecn,
        matrix: matn,
        vector_expr: vecn_x,
        matrix_expr: matn_x,
        base: base_t,
        ..
    } = cx;
    let mass_stmts = &codes.mass.statements;
    let mass_assign = symmetric_fill(*n, &codes.mass.outputs);
    let upper = n * (n + 1) / 2;
    let acc = &codes.mass_and_rest;
    let acc_stmts = &acc.statements;
    let acc_assign = symmetric_fill(*n, &acc.outputs[..upper]);
    let acc_rest = &acc.outputs[upper..];
    let energy = &codes.energy;
    let en_stmts = &energy.statements;
    let (t_e, v_e, d_e) = (energy.output(0), energy.output(1), energy.output(2));
    let mass_ops_doc = format!(" Mass matrix `M(q)` ({} operations).", codes.mass.ops);
    quote! {
        #[doc = #mass_ops_doc]
        pub fn mass_matrix(p: &#pname, q: &#vecn) -> #matn {
            let _ = (p, q);
            #mass_stmts
            let mut m = #matn_x::zeros();
            #( #mass_assign )*
            m
        }

        /// Residual `r(q, q', q'', base) = M(q) q'' + rest(q, q', base)` of Lagrange's
        /// equations; the motion satisfies `r = 0`.
        pub fn residual(p: &#pname, q: &#vecn, qd: &#vecn, qdd: &#vecn, base: &#base_t) -> #vecn {
            let (m, rest) = Self::mass_matrix_and_rest(p, q, qd, base);
            m * qdd + rest
        }

        /// The mass matrix and the rest of the residual, `rest = r(q, q', 0, base)`, from
        /// one straight-line program (shared subexpressions computed once).
        pub fn mass_matrix_and_rest(p: &#pname, q: &#vecn, qd: &#vecn, base: &#base_t) -> (#matn, #vecn) {
            let _ = (p, q, qd, base);
            #acc_stmts
            let mut m = #matn_x::zeros();
            #( #acc_assign )*
            (m, #vecn_x::from([#(#acc_rest),*]))
        }

        /// Accelerations solving `M q'' = -r(q, q', 0, base)` by a Cholesky factorization
        /// (`model::runtime::solve_accelerations`): a mass matrix that is not positive
        /// definite, or too ill-conditioned to give reliable digits, is an error, never NaN.
        pub fn accelerations(p: &#pname, q: &#vecn, qd: &#vecn, base: &#base_t)
            -> ::core::result::Result<#vecn, ::model::ModelError>
        {
            if !(q.iter().all(|v| v.is_finite()) && qd.iter().all(|v| v.is_finite()) && base.is_finite()) {
                return ::core::result::Result::Err(::model::ModelError::NonFinite("the state or the base motion"));
            }
            let (m, rest) = Self::mass_matrix_and_rest(p, q, qd, base);
            ::model::runtime::solve_accelerations(m, rest)
        }

        /// Kinetic energy, potential energy and Rayleigh dissipation function.
        pub fn energy(p: &#pname, q: &#vecn, qd: &#vecn, base: &#base_t) -> ::model::Energy {
            let _ = (p, q, qd, base);
            #en_stmts
            ::model::Energy { kinetic: #t_e, potential: #v_e, dissipation: #d_e }
        }
    }
}
