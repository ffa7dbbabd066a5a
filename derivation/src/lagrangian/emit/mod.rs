//! Code generation for a checked, derived model: the parameter struct, the model type with its
//! straight-line evaluation functions, the text of its equations, and the `::model::Model`
//! trait implementation. Every path goes through `::model` (its `__private` module re-exports
//! nalgebra), so a user crate depends on `model` alone.

use std::collections::HashMap;

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote};

use super::ast::Bound;
use super::check::{doc_lines, Built};
use crate::codegen::{self, CompileOptions, Program};
use crate::expr::{Id, Pool, SymbolId};
use crate::symbol::SymbolKind;
use crate::equation_layout::{linear_table, nonlinear_table, render, Format};

fn upper_snake(s: &str) -> String {
    s.to_uppercase()
}

fn docs(lines: &[String]) -> TokenStream {
    let mut t = TokenStream::new();
    for l in lines {
        let l = format!(" {l}");
        t.extend(quote!(#[doc = #l]));
    }
    t
}

/// Where each input symbol lives in the generated functions.
struct Inputs {
    map: HashMap<SymbolId, TokenStream>,
}

impl Inputs {
    fn new(b: &mut Built) -> Inputs {
        let mut map = HashMap::new();
        for (d, &s) in b.parameters.iter().zip(&b.parameter_symbols) {
            let f = &d.name;
            map.insert(s, quote!(p.#f));
        }
        for (i, &s) in b.coordinate_symbols.iter().enumerate() {
            map.insert(s, quote!(q[#i]));
            let v = b.pool.differentiated_symbol(s, 1);
            map.insert(v, quote!(qd[#i]));
            let a = b.pool.differentiated_symbol(s, 2);
            map.insert(a, quote!(qdd[#i]));
            let op = b.pool.symbol(s).operating_point();
            let op = b.pool.intern_symbol(op);
            map.insert(op, quote!(q0[#i]));
        }
        for (c, &s) in b.channel_symbols.iter().enumerate() {
            map.insert(s, quote!(base.position[#c]));
            let v = b.pool.differentiated_symbol(s, 1);
            map.insert(v, quote!(base.velocity[#c]));
            let a = b.pool.differentiated_symbol(s, 2);
            map.insert(a, quote!(base.acceleration[#c]));
        }
        if let Some(t) = b.pool.find_symbol("t", SymbolKind::Time, 0) {
            map.insert(t, quote!(base.time));
        }
        Inputs { map }
    }

    fn tokens(&self, pool: &Pool, s: SymbolId) -> TokenStream {
        match self.map.get(&s) {
            Some(t) => t.clone(),
            None => {
                let msg = format!(
                    "internal error: generated code reads `{}`, which is not an input here",
                    pool.symbol(s).source()
                );
                quote!(compile_error!(#msg))
            }
        }
    }
}

/// A compiled program: `let` statements and one expression per output.
struct Code {
    statements: TokenStream,
    outputs: Vec<TokenStream>,
    ops: usize,
}

fn program(pool: &mut Pool, inputs: &Inputs, outs: Vec<(String, Id)>) -> Code {
    let prog: Program = codegen::compile(pool, &outs, CompileOptions::default());
    let ops = prog.op_count(pool);
    let rust = prog.to_rust(pool, &mut |p, s| inputs.tokens(p, s));
    Code {
        statements: rust.statements,
        outputs: rust.outputs,
        ops,
    }
}

fn at_operating_point(b: &mut Built) -> HashMap<SymbolId, Id> {
    let zero = b.pool.zero();
    let mut map = HashMap::new();
    for (i, &q) in b.coordinate_symbols.iter().enumerate() {
        let op = b.derived.linear.operating_point[i];
        let op = b.pool.sym(op);
        map.insert(q, op);
        for k in 1..=2 {
            let d = b.pool.differentiated_symbol(q, k);
            map.insert(d, zero);
        }
    }
    for &c in &b.channel_symbols {
        for k in 0..=2 {
            let d = b.pool.differentiated_symbol(c, k);
            map.insert(d, zero);
        }
    }
    map
}

/// Emits the generated items.
pub fn emit(b: &mut Built) -> TokenStream {
    let vis = b.def.vis.clone();
    let name = b.def.name.clone();
    let pname = format_ident!("{}Parameters", name);
    let n = b.coordinates.len();
    let c = b.excitation.len();
    let k = b.outputs.len();
    let inputs = Inputs::new(b);
    let nalg = quote!(::model::__private::nalgebra);
    let vecn = quote!(#nalg::SVector<f64, #n>);
    let matn = quote!(#nalg::SMatrix<f64, #n, #n>);
    let vecn_x = quote!(#nalg::SVector::<f64, #n>);
    let matn_x = quote!(#nalg::SMatrix::<f64, #n, #n>);
    let base_t = quote!(::model::Base<#c>);

    // ----- parameter struct --------------------------------------------------------------
    let fields: Vec<Ident> = b.parameters.iter().map(|d| d.name.clone()).collect();
    let pnames: Vec<String> = fields.iter().map(|f| f.to_string()).collect();
    let units: Vec<String> = b
        .parameters
        .iter()
        .map(|d| d.unit.clone().unwrap_or_default())
        .collect();
    let field_docs: Vec<TokenStream> = b
        .parameters
        .iter()
        .map(|d| {
            let mut lines = doc_lines(&d.attrs);
            if lines.is_empty() {
                lines.push(format!("Parameter `{}`.", d.name));
            }
            if let Some(u) = &d.unit {
                lines.push(String::new());
                lines.push(format!("Unit: `{u}`."));
            }
            docs(&lines)
        })
        .collect();
    let indices: Vec<usize> = (0..fields.len()).collect();
    let checks: Vec<TokenStream> = b
        .parameters
        .iter()
        .map(|d| {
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
        })
        .collect();
    let pdoc = format!(" Parameters of [`{name}`], one `f64` per declared parameter (SI units unless the declaration says otherwise).");

    // ----- programs -----------------------------------------------------------------------
    let eq = b.derived.equations.clone();
    let lin = b.derived.linear.clone();
    let mut m_outs = Vec::new();
    let mut m_slots = Vec::new();
    for i in 0..n {
        for j in i..n {
            m_outs.push((format!("M_{i}_{j}"), eq.mass[i][j]));
            m_slots.push((i, j));
        }
    }
    let mass = program(&mut b.pool, &inputs, m_outs.clone());
    let rest = crate::lagrange::rest_of_residual(&mut b.pool, &eq);
    let mut acc_outs = m_outs.clone();
    acc_outs.extend(
        rest.iter()
            .enumerate()
            .map(|(i, &r)| (format!("rest_{i}"), r)),
    );
    let accel = program(&mut b.pool, &inputs, acc_outs);
    let energy = program(
        &mut b.pool,
        &inputs,
        vec![
            ("T".into(), eq.kinetic),
            ("V".into(), eq.potential),
            ("D".into(), eq.dissipation),
        ],
    );
    let mut lin_outs = Vec::new();
    for i in 0..n {
        for j in 0..n {
            lin_outs.push((format!("m0_{i}_{j}"), lin.m0[i][j]));
        }
    }
    for i in 0..n {
        for j in 0..n {
            lin_outs.push((format!("c0_{i}_{j}"), lin.c0[i][j]));
        }
    }
    for i in 0..n {
        for j in 0..n {
            lin_outs.push((format!("k0_{i}_{j}"), lin.k0[i][j]));
        }
    }
    for i in 0..n {
        for j in 0..c {
            lin_outs.push((format!("b0_{i}_{j}"), lin.b0[i][j]));
        }
    }
    for i in 0..n {
        lin_outs.push((format!("r0_{i}"), lin.r0[i]));
    }
    let linear = program(&mut b.pool, &inputs, lin_outs);
    let mut out_outs = Vec::new();
    for (idx, o) in b.outputs.iter().enumerate() {
        for (d, &e) in o.value.iter().enumerate() {
            out_outs.push((format!("o_{idx}_{d}"), e));
        }
    }
    let outs_prog = program(&mut b.pool, &inputs, out_outs);
    // Output linearization: Jacobians of value and acceleration at the operating point.
    let at_op = at_operating_point(b);
    let mut ol_outs = Vec::new();
    let outputs = b.outputs.clone();
    let qs = b.coordinate_symbols.clone();
    let chans = b.channel_symbols.clone();
    for (idx, o) in outputs.iter().enumerate() {
        let [v, _, a] = o.value;
        let jac = |pool: &mut Pool, e: Id, s: SymbolId| {
            let d = pool.diff(e, s);
            let d = pool.substitute(d, &at_op);
            pool.simplify(d)
        };
        let v0 = b.pool.substitute(v, &at_op);
        let v0 = b.pool.simplify(v0);
        ol_outs.push((format!("v0_{idx}"), v0));
        for (j, &q) in qs.iter().enumerate() {
            let qd = b.pool.differentiated_symbol(q, 1);
            let qdd = b.pool.differentiated_symbol(q, 2);
            let e = jac(&mut b.pool, v, q);
            ol_outs.push((format!("pq_{idx}_{j}"), e));
            let e = jac(&mut b.pool, a, qdd);
            ol_outs.push((format!("aqdd_{idx}_{j}"), e));
            let e = jac(&mut b.pool, a, qd);
            ol_outs.push((format!("aqd_{idx}_{j}"), e));
            let e = jac(&mut b.pool, a, q);
            ol_outs.push((format!("aq_{idx}_{j}"), e));
        }
        for (j, &ch) in chans.iter().enumerate() {
            let e = jac(&mut b.pool, v, ch);
            ol_outs.push((format!("pb_{idx}_{j}"), e));
            let chdd = b.pool.differentiated_symbol(ch, 2);
            let e = jac(&mut b.pool, a, chdd);
            ol_outs.push((format!("ab_{idx}_{j}"), e));
        }
    }
    let out_lin = program(&mut b.pool, &inputs, ol_outs);

    // ----- function bodies ------------------------------------------------------------------
    let mass_stmts = &mass.statements;
    // Upper-triangle outputs fill both halves of the symmetric matrix `m`.
    let symmetric_fill = |outputs: &[TokenStream]| -> Vec<TokenStream> {
        m_slots
            .iter()
            .zip(outputs)
            .map(|(&(i, j), e)| {
                if i == j {
                    quote!(m[(#i, #j)] = #e;)
                } else {
                    quote!(m[(#i, #j)] = #e; m[(#j, #i)] = m[(#i, #j)];)
                }
            })
            .collect()
    };
    let mass_assign = symmetric_fill(&mass.outputs);
    let acc_stmts = &accel.statements;
    let nm = m_slots.len();
    let acc_assign = symmetric_fill(&accel.outputs[..nm]);
    let acc_rest = &accel.outputs[nm..];
    let en_stmts = &energy.statements;
    let (t_e, v_e, d_e) = (&energy.outputs[0], &energy.outputs[1], &energy.outputs[2]);
    let lin_stmts = &linear.statements;
    let mut lin_iter = linear.outputs.iter();
    let mut lin_assign = TokenStream::new();
    for (mat, rows, cols) in [("m0", n, n), ("c0", n, n), ("k0", n, n), ("b0", n, c)] {
        let m = format_ident!("{}", mat);
        for i in 0..rows {
            for j in 0..cols {
                let e = lin_iter.next().cloned().unwrap_or_default();
                lin_assign.extend(quote!(#m[(#i, #j)] = #e;));
            }
        }
    }
    for i in 0..n {
        let e = lin_iter.next().cloned().unwrap_or_default();
        lin_assign.extend(quote!(r0[#i] = #e;));
    }
    let out_stmts = &outs_prog.statements;
    let mut out_assign = TokenStream::new();
    for idx in 0..k {
        let (v, r, a) = (
            &outs_prog.outputs[3 * idx],
            &outs_prog.outputs[3 * idx + 1],
            &outs_prog.outputs[3 * idx + 2],
        );
        out_assign.extend(quote!(value[#idx] = #v; rate[#idx] = #r; acceleration[#idx] = #a;));
    }
    let ol_stmts = &out_lin.statements;
    let mut ol_iter = out_lin.outputs.iter();
    let mut ol_assign = TokenStream::new();
    for idx in 0..k {
        let e = ol_iter.next().cloned().unwrap_or_default();
        ol_assign.extend(quote!(value0[#idx] = #e;));
        for j in 0..n {
            let (pq, aqdd, aqd, aq) = (
                ol_iter.next().cloned().unwrap_or_default(),
                ol_iter.next().cloned().unwrap_or_default(),
                ol_iter.next().cloned().unwrap_or_default(),
                ol_iter.next().cloned().unwrap_or_default(),
            );
            ol_assign.extend(quote! {
                p_q[(#idx, #j)] = #pq; a_qdd[(#idx, #j)] = #aqdd;
                a_qd[(#idx, #j)] = #aqd; a_q[(#idx, #j)] = #aq;
            });
        }
        for j in 0..c {
            let (pb, ab) = (
                ol_iter.next().cloned().unwrap_or_default(),
                ol_iter.next().cloned().unwrap_or_default(),
            );
            ol_assign.extend(quote!(p_base[(#idx, #j)] = #pb; a_base[(#idx, #j)] = #ab;));
        }
    }

    // ----- text -----------------------------------------------------------------------------
    let t3 = nonlinear_table(&mut b.pool, &eq);
    let t4 = linear_table(&mut b.pool, &eq, &lin);
    let eq_plain = render(&mut b.pool, &t3, Format::Plain);
    let eq_latex = render(&mut b.pool, &t3, Format::Latex);
    let lin_plain = render(&mut b.pool, &t4, Format::Plain);
    let lin_latex = render(&mut b.pool, &t4, Format::Latex);

    let coord_names: Vec<String> = b.coordinates.iter().map(|d| d.name.to_string()).collect();
    let chan_names: Vec<String> = b.excitation.iter().map(|d| d.name.to_string()).collect();
    let out_names: Vec<String> = b.outputs.iter().map(|o| o.name.clone()).collect();
    let coord_consts: Vec<TokenStream> = coord_names
        .iter()
        .enumerate()
        .map(|(i, cn)| {
            let id = format_ident!("Q_{}", upper_snake(cn));
            let d = format!(" Index of the coordinate `{cn}` in `q`, `q'` and `q''`.");
            quote!(#[doc = #d] pub const #id: usize = #i;)
        })
        .chain(chan_names.iter().enumerate().map(|(i, cn)| {
            let id = format_ident!("CHANNEL_{}", upper_snake(cn));
            let d = format!(
                " Index of the excitation channel `{cn}` in the base motion and in `B0`'s columns."
            );
            quote!(#[doc = #d] pub const #id: usize = #i;)
        }))
        .chain(out_names.iter().enumerate().map(|(i, on)| {
            let id = format_ident!("OUTPUT_{}", upper_snake(&on.replace('.', "_")));
            let d = format!(" Index of the output `{on}` in the outputs and their linearization.");
            quote!(#[doc = #d] pub const #id: usize = #i;)
        }))
        .collect();
    let ops_table: Vec<TokenStream> = [
        ("mass_matrix", mass.ops),
        ("mass_matrix_and_rest", accel.ops),
        // M q'' + rest: n^2 multiplications and n^2 additions.
        ("residual", accel.ops + 2 * n * n),
        ("energy", energy.ops),
        ("linearize", linear.ops),
        ("outputs", outs_prog.ops),
        ("linearize_outputs", out_lin.ops),
    ]
    .iter()
    .map(|(f, o)| {
        let lit = Literal::usize_unsuffixed(*o);
        quote!((#f, #lit))
    })
    .collect();
    let mut model_docs_lines = doc_lines(&b.def.attrs);
    if model_docs_lines.is_empty() {
        model_docs_lines.push(format!("The `{name}` model, generated by `lagrangian!`."));
    }
    model_docs_lines.push(String::new());
    model_docs_lines.push(format!(
        "Coordinates: {}. Excitation channels: {}.",
        coord_names.join(", "),
        if chan_names.is_empty() {
            "none".into()
        } else {
            chan_names.join(", ")
        }
    ));
    let model_docs = docs(&model_docs_lines);
    let name_str = name.to_string();
    let mass_ops_doc = format!(" Mass matrix `M(q)` ({} operations).", mass.ops);

    // The generated arithmetic is parenthesized by construction and index-heavy; these lints
    // are about hand-written style, not about its correctness.
    let allow = quote! {
        #[allow(
            unused_parens,
            clippy::double_parens,
            clippy::suspicious_operation_groupings,
            clippy::approx_constant,
            clippy::excessive_precision,
            clippy::let_and_return,
            clippy::too_many_lines,
            clippy::many_single_char_names
        )]
    };
    let span = Span::call_site();
    let _ = span;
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

        #model_docs
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
        #vis struct #name;

        #allow
        impl #name {
            #( #coord_consts )*
            /// Operation count of each generated function (binary `+ - * /`, negations and
            /// calls count one; integer powers count their multiplications).
            pub const OPERATION_COUNTS: [(&'static str, usize); 7] = [#(#ops_table),*];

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

            /// Accelerations solving `M q'' = -r(q, q', 0, base)` by a Cholesky factorization;
            /// a mass matrix that is not positive definite is an error, never NaN.
            pub fn accelerations(p: &#pname, q: &#vecn, qd: &#vecn, base: &#base_t)
                -> ::core::result::Result<#vecn, ::model::ModelError>
            {
                if !(q.iter().all(|v| v.is_finite()) && qd.iter().all(|v| v.is_finite()) && base.is_finite()) {
                    return ::core::result::Result::Err(::model::ModelError::NonFinite("the state or the base motion"));
                }
                let (m, rest) = Self::mass_matrix_and_rest(p, q, qd, base);
                let chol = match #nalg::Cholesky::new(m) {
                    ::core::option::Option::Some(c) => c,
                    ::core::option::Option::None => return ::core::result::Result::Err(::model::ModelError::SingularMassMatrix),
                };
                let a = chol.solve(&(-rest));
                if !a.iter().all(|v| v.is_finite()) {
                    return ::core::result::Result::Err(::model::ModelError::NonFinite("the accelerations"));
                }
                ::core::result::Result::Ok(a)
            }

            /// Kinetic energy, potential energy and Rayleigh dissipation function.
            pub fn energy(p: &#pname, q: &#vecn, qd: &#vecn, base: &#base_t) -> ::model::Energy {
                let _ = (p, q, qd, base);
                #en_stmts
                ::model::Energy { kinetic: #t_e, potential: #v_e, dissipation: #d_e }
            }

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

        #[automatically_derived]
        impl ::model::Model<#n, #c, #k> for #name {
            type Parameters = #pname;
            const NAME: &'static str = #name_str;
            const COORDINATES: [&'static str; #n] = [#(#coord_names),*];
            const CHANNELS: [&'static str; #c] = [#(#chan_names),*];
            const OUTPUTS: [&'static str; #k] = [#(#out_names),*];
            const EQUATIONS: &'static str = #eq_plain;
            const EQUATIONS_LATEX: &'static str = #eq_latex;
            const LINEAR_EQUATIONS: &'static str = #lin_plain;
            const LINEAR_EQUATIONS_LATEX: &'static str = #lin_latex;
            fn mass_matrix(p: &#pname, q: &#vecn) -> #matn { Self::mass_matrix(p, q) }
            fn residual(p: &#pname, q: &#vecn, qd: &#vecn, qdd: &#vecn, base: &#base_t) -> #vecn {
                Self::residual(p, q, qd, qdd, base)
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
