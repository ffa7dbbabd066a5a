//! Emit: Rust code for a checked, derived model, one function per generated section: the
//! parameter structs ([`parameters`]), the model type with its index constants and docs
//! ([`model_type`]), its straight-line evaluation functions ([`functions`]: mass matrix,
//! residual, accelerations, energy; [`linearization`]: the linearized equations and outputs;
//! [`outputs`]), the text of its equations ([`text`]) and the `::model::Model` trait
//! implementation ([`model_impl`]). Every path goes through `::model` (its `__private` module
//! re-exports nalgebra), so a user crate depends on `model` alone.

pub mod functions;
pub mod linearization;
pub mod model_impl;
pub mod model_type;
pub mod outputs;
pub mod parameters;
pub mod sensitivity;
pub mod text;

use std::collections::HashMap;

use proc_macro2::{Ident, Span, TokenStream};
use quote::{format_ident, quote};

use super::derive::{Built, Compiled, Input};
use crate::codegen::RustPieces;
use crate::expr::{Pool, SymbolId};

/// Doc attributes, one per line.
pub(crate) fn docs(lines: &[String]) -> TokenStream {
    let mut t = TokenStream::new();
    for l in lines {
        let l = format!(" {l}");
        t.extend(quote!(#[doc = #l]));
    }
    t
}

/// Names and types shared by the sections.
pub struct Context {
    /// Visibility of the generated items.
    pub vis: syn::Visibility,
    /// The model type.
    pub name: Ident,
    /// `<Name>Parameters`.
    pub parameters: Ident,
    /// Number of coordinates.
    pub n: usize,
    /// Number of excitation channels.
    pub c: usize,
    /// Number of scalar output channels.
    pub k: usize,
    /// `::model::__private::nalgebra`.
    pub nalgebra: TokenStream,
    /// `SVector<f64, n>` (type position).
    pub vector: TokenStream,
    /// `SMatrix<f64, n, n>` (type position).
    pub matrix: TokenStream,
    /// `SVector::<f64, n>` (expression position).
    pub vector_expr: TokenStream,
    /// `SMatrix::<f64, n, n>` (expression position).
    pub matrix_expr: TokenStream,
    /// `::model::Base<c>`.
    pub base: TokenStream,
}

impl Context {
    fn new(b: &Built) -> Context {
        let decl = &b.declarations;
        let (n, c) = (decl.coordinates.len(), decl.excitation.len());
        let nalgebra = quote!(::model::__private::nalgebra);
        Context {
            vis: decl.def.vis.clone(),
            name: decl.def.name.clone(),
            parameters: format_ident!("{}Parameters", decl.def.name),
            n,
            c,
            k: b.outputs.len(),
            vector: quote!(#nalgebra::SVector<f64, #n>),
            matrix: quote!(#nalgebra::SMatrix<f64, #n, #n>),
            vector_expr: quote!(#nalgebra::SVector::<f64, #n>),
            matrix_expr: quote!(#nalgebra::SMatrix::<f64, #n, #n>),
            base: quote!(::model::Base<#c>),
            nalgebra,
        }
    }
}

/// Where each input symbol lives in the generated functions.
struct Inputs {
    map: HashMap<SymbolId, TokenStream>,
}

impl Inputs {
    /// The inputs of the batched functions (`*_lanes`): the state of lane `__l` read from
    /// lane-major copies (`__q[i][__l]`, ...), so that consecutive lanes sit side by side in
    /// memory and the loop over lanes vectorizes with plain vector loads.
    fn lanes(b: &Built) -> Inputs {
        let mut inputs = Inputs::new(b);
        for &(s, input) in &b.inputs {
            let tokens = match input {
                Input::Coordinate(i, 0) => quote!(__q[#i][__l]),
                Input::Coordinate(i, 1) => quote!(__qd[#i][__l]),
                Input::Channel(c, 0) => quote!(__base_position[#c][__l]),
                Input::Channel(c, 1) => quote!(__base_velocity[#c][__l]),
                Input::Channel(c, _) => quote!(__base_acceleration[#c][__l]),
                Input::Time => quote!(__time[__l]),
                _ => continue,
            };
            inputs.map.insert(s, tokens);
        }
        inputs
    }

    fn new(b: &Built) -> Inputs {
        let map = b
            .inputs
            .iter()
            .map(|&(s, input)| {
                let tokens = match input {
                    Input::Parameter(i) => {
                        let f = &b.declarations.parameters[i].name;
                        quote!(p.#f)
                    }
                    Input::Coordinate(i, 0) => quote!(q[#i]),
                    Input::Coordinate(i, 1) => quote!(qd[#i]),
                    Input::Coordinate(i, _) => quote!(qdd[#i]),
                    Input::OperatingPoint(i) => quote!(q0[#i]),
                    Input::Channel(c, 0) => quote!(base.position[#c]),
                    Input::Channel(c, 1) => quote!(base.velocity[#c]),
                    Input::Channel(c, _) => quote!(base.acceleration[#c]),
                    Input::Time => quote!(base.time),
                };
                (s, tokens)
            })
            .collect();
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

/// A program as Rust: `let` statements and one expression per output.
pub struct Code {
    /// The temporaries.
    pub statements: TokenStream,
    /// The leading trigonometric calls of `statements` (see `codegen::RustProgram`).
    pub calls: TokenStream,
    /// The names bound by `calls`.
    pub call_names: Vec<Ident>,
    /// The rest of `statements`, after the calls.
    pub arithmetic: TokenStream,
    /// One expression per program output, in order.
    pub outputs: Vec<TokenStream>,
    /// Operation count.
    pub ops: usize,
}

impl Code {
    /// The `index`th output expression.
    pub fn output(&self, index: usize) -> TokenStream {
        self.outputs.get(index).cloned().unwrap_or_default()
    }
}

/// The upper-triangle slot `(i, j)` of output `k` of a mass-matrix-first program with `n`
/// coordinates, or `Err(r)` for rest entry `r` after the `n (n + 1) / 2` matrix entries.
fn mass_and_rest_slot(n: usize, k: usize) -> Result<(usize, usize), usize> {
    let upper = n * (n + 1) / 2;
    if k >= upper {
        return Err(k - upper);
    }
    let mut k = k;
    for i in 0..n {
        if k < n - i {
            return Ok((i, i + k));
        }
        k -= n - i;
    }
    unreachable!("k < n (n + 1) / 2")
}

/// The M + rest program with each output stored where it is ready
/// (`Program::to_rust_interleaved`): into the matrix `m` (both triangles) and the vector
/// `rest` of `mass_matrix_and_rest`, or, with `lanes`, into the lane-major `__m[k][__l]` and
/// `__rest[r][__l]` of `mass_matrix_and_rest_lanes`.
fn mass_and_rest_interleaved(
    pool: &mut Pool,
    inputs: &Inputs,
    compiled: &Compiled,
    n: usize,
    lanes: bool,
) -> Code {
    let mut assign = |k: usize, e: TokenStream| match (mass_and_rest_slot(n, k), lanes) {
        (Ok(_), true) => quote!(__m[#k][__l] = #e;),
        (Err(r), true) => quote!(__rest[#r][__l] = #e;),
        (Ok((i, j)), false) if i == j => quote!(m[(#i, #j)] = #e;),
        (Ok((i, j)), false) => quote!(m[(#i, #j)] = #e; m[(#j, #i)] = m[(#i, #j)];),
        (Err(r), false) => quote!(rest[#r] = #e;),
    };
    let rust =
        compiled
            .program
            .to_rust_interleaved(pool, &mut |p, s| inputs.tokens(p, s), &mut assign);
    Code {
        statements: rust.statements,
        calls: rust.calls,
        call_names: rust.call_names,
        arithmetic: rust.arithmetic,
        outputs: rust.outputs,
        ops: compiled.ops,
    }
}

/// The M + rest program of `mass_matrix_and_rest` in pieces: piece `i < n` stores row `i`
/// of the mass matrix (its upper triangle and the mirrored entries), piece `n + r` rest
/// entry `r`; they share values through `__sh`.
fn mass_and_rest_pieces(
    pool: &mut Pool,
    inputs: &Inputs,
    compiled: &Compiled,
    n: usize,
) -> RustPieces {
    let mut assign = |k: usize, e: TokenStream| match mass_and_rest_slot(n, k) {
        Ok((i, j)) if i == j => quote!(m[(#i, #j)] = #e;),
        Ok((i, j)) => quote!(m[(#i, #j)] = #e; m[(#j, #i)] = m[(#i, #j)];),
        Err(r) => quote!(rest[#r] = #e;),
    };
    let rust =
        compiled
            .program
            .to_rust_interleaved(pool, &mut |p, s| inputs.tokens(p, s), &mut assign);
    let shared = Ident::new("__sh", Span::call_site());
    let piece = |k: usize| match mass_and_rest_slot(n, k) {
        Ok((i, _)) => i,
        Err(r) => n + r,
    };
    rust.pieces(2 * n, &piece, &shared)
}

fn code(pool: &mut Pool, inputs: &Inputs, compiled: &Compiled) -> Code {
    let rust = compiled
        .program
        .to_rust(pool, &mut |p, s| inputs.tokens(p, s));
    Code {
        statements: rust.statements,
        calls: rust.calls,
        call_names: rust.call_names,
        arithmetic: rust.arithmetic,
        outputs: rust.outputs,
        ops: compiled.ops,
    }
}

/// Above this many temporaries `mass_matrix_and_rest` is cut into `#[inline(never)]`
/// pieces ([`crate::codegen::RustProgram::pieces`]): one per row of the mass matrix, then
/// one per rest entry. Chosen between the two programs tools/callgrind counts: the 8-link
/// chain (290 temporaries) needs fewer instructions per call cut, the thesis model
/// (31) more (README, "Instructions per call").
pub const PIECES_ABOVE: usize = 200;

/// The Rust of every generated function.
pub struct Codes {
    /// `mass_matrix`.
    pub mass: Code,
    /// `mass_matrix_and_rest`, each output stored where it is ready (its `outputs` are empty).
    pub mass_and_rest: Code,
    /// `mass_matrix_and_rest_lanes`: the same program reading the lane-major inputs, each
    /// output stored where it is ready.
    pub mass_and_rest_lanes: Code,
    /// `mass_matrix_and_rest` cut into pieces (each row of the mass matrix, then each rest
    /// entry), for
    /// programs of more than [`PIECES_ABOVE`] temporaries; `None` for smaller ones, which
    /// stay one function (`mass_and_rest`).
    pub mass_and_rest_pieces: Option<RustPieces>,
    /// `energy`.
    pub energy: Code,
    /// `linearize`.
    pub linear: Code,
    /// `outputs`.
    pub outputs: Code,
    /// `linearize_outputs`.
    pub output_linear: Code,
    /// `linearize_with_sensitivities` (with `generate { sensitivities }`).
    pub sensitivity: Option<Code>,
    /// `linearize_outputs_with_sensitivities` (with `generate { sensitivities }`).
    pub output_sensitivity: Option<Code>,
}

impl Codes {
    fn new(b: &mut Built) -> Codes {
        let inputs = Inputs::new(b);
        let lanes = Inputs::lanes(b);
        let n = b.declarations.coordinates.len();
        let p = &b.programs;
        let pool = &mut b.pool;
        Codes {
            mass: code(pool, &inputs, &p.mass),
            mass_and_rest: mass_and_rest_interleaved(pool, &inputs, &p.mass_and_rest, n, false),
            mass_and_rest_lanes: mass_and_rest_interleaved(pool, &lanes, &p.mass_and_rest, n, true),
            mass_and_rest_pieces: (p.mass_and_rest.program.temporaries.len() > PIECES_ABOVE)
                .then(|| mass_and_rest_pieces(pool, &inputs, &p.mass_and_rest, n)),
            energy: code(pool, &inputs, &p.energy),
            linear: code(pool, &inputs, &p.linear),
            outputs: code(pool, &inputs, &p.outputs),
            output_linear: code(pool, &inputs, &p.output_linear),
            sensitivity: p
                .sensitivity
                .as_ref()
                .map(|s| code(pool, &inputs, &s.compiled)),
            output_sensitivity: p
                .output_sensitivity
                .as_ref()
                .map(|s| code(pool, &inputs, &s.compiled)),
        }
    }
}

/// Emits the generated items.
pub fn emit(b: &mut Built) -> TokenStream {
    let cx = Context::new(b);
    let codes = Codes::new(b);
    let text = text::equations(b);
    let parameters = parameters::items(&cx, &b.declarations);
    let model_type = model_type::item(&cx, b);
    let functions = functions::items(&cx, &codes);
    let linearization = linearization::items(&cx, &codes);
    let outputs = outputs::items(&cx, &codes);
    let fingerprint = super::runtime::fingerprint(&super::runtime::listing(b));
    let constants = model_type::constants(b, &codes, fingerprint);
    let model_impl = model_impl::item(&cx, b, &text);
    let np = b.declarations.parameters.len();
    let p = &b.programs;
    let (sensitivity, sensitivity_impl) = match (
        &codes.sensitivity,
        &p.sensitivity,
        &codes.output_sensitivity,
        &p.output_sensitivity,
    ) {
        (Some(code), Some(s), Some(out_code), Some(out)) => {
            let items = sensitivity::items(&cx, code, &s.slots, np);
            let outputs = sensitivity::output_items(&cx, out_code, &out.slots, np);
            (quote!(#items #outputs), sensitivity::trait_impl(&cx, np))
        }
        _ => (TokenStream::new(), TokenStream::new()),
    };
    let name = &cx.name;
    // The generated arithmetic is parenthesized by construction and index-heavy; these lints
    // are about hand-written style, not about its correctness.
    quote! {
        #parameters
        #model_type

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
        impl #name {
            #constants
            #functions
            #linearization
            #outputs
            #sensitivity
        }

        #model_impl
        #sensitivity_impl
    }
}

#[cfg(test)]
mod tests {
    use super::mass_and_rest_slot;

    #[test]
    fn mass_and_rest_outputs_are_the_upper_triangle_row_by_row_then_the_rest() {
        let slots: Vec<_> = (0..8).map(|k| mass_and_rest_slot(3, k)).collect();
        assert_eq!(
            slots,
            [
                Ok((0, 0)),
                Ok((0, 1)),
                Ok((0, 2)),
                Ok((1, 1)),
                Ok((1, 2)),
                Ok((2, 2)),
                Err(0),
                Err(1)
            ]
        );
    }
}
