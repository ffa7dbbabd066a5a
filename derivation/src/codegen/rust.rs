//! Rust emission of a program as `proc_macro2` tokens: the Rust back end of the emission plan
//! ([`super::schedule`]), and the cutting of a long program into functions ([`RustProgram::pieces`]).

use std::collections::{HashMap, HashSet};

use proc_macro2::{Ident, Span, TokenStream};
use quote::quote;

use super::schedule::{walk, Call, Emitter, Name, Order, Schedule, Step};
use super::Program;
use crate::expr::{Func, Pool, SymbolId};

/// A program as Rust: `let` statements for the temporaries, and one expression per output.
#[derive(Debug, Clone)]
pub struct RustProgram {
    /// `let t_... : f64 = ...;` statements, in dependency order: [`Self::calls`] followed by
    /// [`Self::arithmetic`].
    pub statements: TokenStream,
    /// The leading `sincos` (and lone `sin`, `cos`) calls whose arguments read inputs only.
    pub calls: TokenStream,
    /// The names the calls bind, in order.
    pub call_names: Vec<Ident>,
    /// Everything after the calls.
    pub arithmetic: TokenStream,
    /// One `f64` expression per output, in order.
    pub outputs: Vec<TokenStream>,
    /// Interleaved only: [`Self::arithmetic`] cut before each output's temporaries, so
    /// `per_output[k]` is what output `k` needs first, ending with its assignment (the
    /// input of [`Self::pieces`]).
    pub per_output: Vec<TokenStream>,
}

/// [`RustProgram::pieces`]: an interleaved program cut into functions that share values
/// through one array.
#[derive(Debug, Clone)]
pub struct RustPieces {
    /// The leading calls, each value a piece reads stored into the shared array after it.
    pub calls: TokenStream,
    /// The body of each piece: its statements in order, each value read from another piece
    /// loaded from the shared array before its first use, each value another piece reads
    /// stored into it after its definition.
    pub pieces: Vec<TokenStream>,
    /// Length of the shared array.
    pub shared: usize,
}

/// A token stream cut after each top-level `;` (a statement's inner blocks are groups).
fn split_statements(tokens: &TokenStream) -> Vec<TokenStream> {
    use proc_macro2::TokenTree;
    let mut out = Vec::new();
    let mut current = TokenStream::new();
    for tree in tokens.clone() {
        let end = matches!(&tree, TokenTree::Punct(p) if p.as_char() == ';');
        current.extend([tree]);
        if end {
            out.push(std::mem::take(&mut current));
        }
    }
    if !current.is_empty() {
        out.push(current);
    }
    out
}

/// The names a `let` statement binds (`let x: f64 = ...;` or `let (s, c): ... = ...;`).
fn binds(statement: &TokenStream) -> Vec<String> {
    use proc_macro2::TokenTree;
    let mut it = statement.clone().into_iter();
    match (it.next(), it.next()) {
        (Some(TokenTree::Ident(l)), Some(TokenTree::Ident(x))) if l == "let" => vec![x.to_string()],
        (Some(TokenTree::Ident(l)), Some(TokenTree::Group(g))) if l == "let" => g
            .stream()
            .into_iter()
            .filter_map(|t| match t {
                TokenTree::Ident(x) => Some(x.to_string()),
                _ => None,
            })
            .collect(),
        _ => Vec::new(),
    }
}

/// Every identifier of `tokens` in `names` that is not a field (not after a `.`), in order
/// of first appearance.
fn names_read(tokens: &TokenStream, names: &HashSet<String>, found: &mut Vec<String>) {
    use proc_macro2::TokenTree;
    let mut after_dot = false;
    for tree in tokens.clone() {
        match &tree {
            TokenTree::Ident(x) => {
                let x = x.to_string();
                if !after_dot && names.contains(&x) && !found.contains(&x) {
                    found.push(x);
                }
            }
            TokenTree::Group(g) => names_read(&g.stream(), names, found),
            _ => {}
        }
        after_dot = matches!(&tree, TokenTree::Punct(p) if p.as_char() == '.');
    }
}

impl RustProgram {
    /// Cuts an interleaved program ([`Program::to_rust_interleaved`]) into `count` pieces,
    /// output `k` and the statements emitted for it going to piece `piece(k)`; the leading
    /// calls stay outside every piece. A value defined in one piece (or by the calls) and
    /// read in another goes through `shared[i]`: stored right after its definition, loaded
    /// right before its first use in the reading piece. Each piece then becomes a function
    /// of its own (`#[inline(never)]`), whose register allocation sees only its own
    /// values: in one long function the values kept live across hundreds of statements are
    /// spilled and reloaded repeatedly (tools/callgrind). Storing a double and loading it
    /// back is exact: the values computed are the same.
    /// `piece` must not decrease with `k` (a piece runs after the ones before it).
    pub fn pieces(
        &self,
        count: usize,
        piece: &dyn Fn(usize) -> usize,
        shared: &Ident,
    ) -> RustPieces {
        assert!(
            (1..self.per_output.len()).all(|k| piece(k - 1) <= piece(k)),
            "pieces follow the outputs' order"
        );
        let calls = split_statements(&self.calls);
        let bodies: Vec<Vec<(usize, TokenStream)>> = (0..count)
            .map(|c| {
                self.per_output
                    .iter()
                    .enumerate()
                    .filter(|&(k, _)| piece(k) == c)
                    .flat_map(|(_, t)| split_statements(t))
                    .map(|t| (c, t))
                    .collect()
            })
            .collect();
        // where each value is defined: `count` for the calls
        let mut home: HashMap<String, usize> = HashMap::new();
        for t in &calls {
            for x in binds(t) {
                home.insert(x, count);
            }
        }
        for body in &bodies {
            for (c, t) in body {
                for x in binds(t) {
                    home.insert(x, *c);
                }
            }
        }
        let names: HashSet<String> = home.keys().cloned().collect();
        let mut reads: HashMap<String, bool> = HashMap::new();
        for body in &bodies {
            for (c, t) in body {
                let mut found = Vec::new();
                names_read(t, &names, &mut found);
                for x in found {
                    if home[&x] != *c {
                        reads.insert(x, true);
                    }
                }
            }
        }
        // slots in order of definition
        let mut slot: HashMap<String, usize> = HashMap::new();
        for t in calls.iter().chain(bodies.iter().flatten().map(|(_, t)| t)) {
            for x in binds(t) {
                if reads.contains_key(&x) {
                    let k = slot.len();
                    slot.insert(x, k);
                }
            }
        }
        let store = |t: &TokenStream, out: &mut TokenStream| {
            for x in binds(t) {
                if let Some(&k) = slot.get(&x) {
                    let name = Ident::new(&x, Span::call_site());
                    let k = proc_macro2::Literal::usize_unsuffixed(k);
                    out.extend(quote! { #shared[#k] = #name; });
                }
            }
        };
        let mut call_tokens = TokenStream::new();
        for t in &calls {
            call_tokens.extend(t.clone());
            store(t, &mut call_tokens);
        }
        let pieces = bodies
            .iter()
            .map(|body| {
                let mut out = TokenStream::new();
                let mut loaded: HashSet<String> = HashSet::new();
                for (c, t) in body {
                    let mut found = Vec::new();
                    names_read(t, &names, &mut found);
                    for x in found {
                        if home[&x] != *c && loaded.insert(x.clone()) {
                            let name = Ident::new(&x, Span::call_site());
                            let k = proc_macro2::Literal::usize_unsuffixed(slot[&x]);
                            out.extend(quote! { let #name: f64 = #shared[#k]; });
                        }
                    }
                    out.extend(t.clone());
                    store(t, &mut out);
                }
                out
            })
            .collect();
        RustPieces {
            calls: call_tokens,
            pieces,
            shared: slot.len(),
        }
    }
}

fn literal(x: f64) -> TokenStream {
    let lit = proc_macro2::Literal::f64_suffixed(x.abs());
    if x < 0.0 {
        quote!((-#lit))
    } else {
        quote!(#lit)
    }
}

/// The path of the sine-cosine routine of the generated code. Every sine and cosine of the
/// generated functions goes through the `libm` crate (musl's algorithms: below 1 ulp over the
/// whole `f64` range; `tests/tests/trig_accuracy.rs` measures its distance from `f64::sin_cos`
/// in ulp). Its `sincos` returns both values in registers and, for the arguments of a model
/// (|x| below pi/4 needs no range reduction), costs about half of glibc's `sincos` in
/// instructions (tools/callgrind, README "Benchmarks").
const SINCOS: &str = "::model::__private::libm::sincos";

fn libm_call(name: &str, arg: TokenStream) -> TokenStream {
    let path: TokenStream = format!("::model::__private::libm::{name}")
        .parse()
        .expect("a path");
    quote!(#path(#arg))
}

/// The Rust back end of [`walk`]: every operation as tokens, parenthesized so that Rust's
/// precedence and left-to-right association evaluate exactly the operations issued.
struct Tokens<'a> {
    input: &'a mut dyn FnMut(&Pool, SymbolId) -> TokenStream,
}

fn temporary_ident(pool: &Pool, s: SymbolId) -> Ident {
    Ident::new(&pool.symbol(s).name, Span::call_site())
}

/// The identifier of a value a step binds.
fn name_ident(pool: &Pool, name: Name) -> Ident {
    match name {
        Name::Temporary(s) => temporary_ident(pool, s),
        Name::Companion(s, Func::Sin) => {
            Ident::new(&format!("{}_sin", pool.symbol(s).name), Span::call_site())
        }
        Name::Companion(s, _) => {
            Ident::new(&format!("{}_cos", pool.symbol(s).name), Span::call_site())
        }
    }
}

impl Emitter for Tokens<'_> {
    type Value = TokenStream;
    fn input(&mut self, pool: &Pool, s: SymbolId) -> TokenStream {
        (self.input)(pool, s)
    }
    fn temporary(&mut self, pool: &Pool, s: SymbolId) -> TokenStream {
        let name = temporary_ident(pool, s);
        quote!(#name)
    }
    fn number(&mut self, x: f64) -> TokenStream {
        literal(x)
    }
    fn one(&mut self) -> TokenStream {
        quote!(1.0_f64)
    }
    fn add(&mut self, a: TokenStream, b: TokenStream) -> TokenStream {
        quote!(#a + #b)
    }
    fn sub(&mut self, a: TokenStream, b: TokenStream) -> TokenStream {
        quote!(#a - (#b))
    }
    fn mul(&mut self, a: TokenStream, b: TokenStream) -> TokenStream {
        quote!(#a * #b)
    }
    fn div(&mut self, a: TokenStream, b: TokenStream) -> TokenStream {
        quote!(#a / (#b))
    }
    fn neg(&mut self, a: TokenStream) -> TokenStream {
        quote!((-(#a)))
    }
    fn group(&mut self, a: TokenStream) -> TokenStream {
        quote!((#a))
    }
    fn call(&mut self, f: Call, a: TokenStream) -> TokenStream {
        match f {
            Call::Sqrt => quote!((#a).sqrt()),
            Call::Exp => quote!((#a).exp()),
            Call::Ln => quote!((#a).ln()),
            Call::Sin => libm_call("sin", a),
            Call::Cos => libm_call("cos", a),
        }
    }
    fn powf(&mut self, a: TokenStream, e: f64) -> TokenStream {
        let e = literal(e);
        quote!((#a).powf(#e))
    }
    fn square_in(
        &mut self,
        b: TokenStream,
        body: &mut dyn FnMut(&mut Self, TokenStream) -> TokenStream,
    ) -> TokenStream {
        let half = body(self, quote!(__s));
        quote!({ let __s: f64 = #b * #b; #half })
    }
}

/// The `let` statement of a step that binds values (`None` for an output).
fn statement(pool: &mut Pool, e: &mut Tokens, step: &Step) -> Option<TokenStream> {
    let sincos: TokenStream = SINCOS.parse().expect("a path");
    Some(match *step {
        Step::SinCos { arg, sin, cos } => {
            let arg = walk(pool, arg, e);
            let (s, c) = (name_ident(pool, sin), name_ident(pool, cos));
            quote! { let (#s, #c): (f64, f64) = #sincos(#arg); }
        }
        Step::Sin { arg, out } | Step::Cos { arg, out } => {
            let arg = walk(pool, arg, e);
            let call = libm_call(
                if matches!(step, Step::Sin { .. }) {
                    "sin"
                } else {
                    "cos"
                },
                arg,
            );
            let name = temporary_ident(pool, out);
            quote! { let #name: f64 = #call; }
        }
        Step::Theorem { out, value } => {
            let ident = |n| name_ident(pool, n);
            let (a, b) = (ident(value.first.0), ident(value.first.1));
            let (c, d) = (ident(value.second.0), ident(value.second.1));
            let body = match (value.subtract, value.negate) {
                (false, false) => quote!(#a * #b + #c * #d),
                (true, false) => quote!(#a * #b - #c * #d),
                (false, true) => quote!(-(#a * #b + #c * #d)),
                (true, true) => quote!(-(#a * #b - #c * #d)),
            };
            let name = temporary_ident(pool, out);
            quote! { let #name: f64 = #body; }
        }
        Step::Let { out, expr } => {
            let body = walk(pool, expr, e);
            let name = temporary_ident(pool, out);
            quote! { let #name: f64 = #body; }
        }
        Step::Output { .. } => return None,
    })
}

impl Program {
    /// Emits Rust. `input` maps each input symbol to the tokens that read it (e.g.
    /// `p.m_h` or `q[0]`); temporaries become local `let` bindings.
    ///
    /// Three emission choices, none of which changes the program or its operation count:
    /// - a sine and a cosine of the same argument come from one `sincos` call;
    /// - every `sincos` whose argument reads inputs only comes first, before any arithmetic,
    ///   so that no other value is live across the calls (the calls clobber every vector
    ///   register, and values live across them would be spilled to the stack);
    /// - the sine and cosine of `±x ± y`, with `x` and `y` inputs whose own sine or cosine
    ///   the program computes anyway, come from the addition theorems,
    ///   `sin(x + y) = sin x cos y + cos x sin y`, `cos(x + y) = cos x cos y - sin x sin y`
    ///   (two products and a sum each instead of a call). Rounding: with `sin x`, `cos x`,
    ///   `sin y`, `cos y` each within 1 ulp, the result is within `4 * 2^-53` *absolutely*
    ///   of the exact value (the two products are each at most 1 in size), against `ulp(x +
    ///   y)`-sized errors for the direct call; its *relative* error grows where the result
    ///   is near zero, as for any computation of `sin(x - y)` with `x` close to `y`.
    ///   `tests/tests/trig_accuracy.rs` checks the bound.
    pub fn to_rust(
        &self,
        pool: &mut Pool,
        input: &mut dyn FnMut(&Pool, SymbolId) -> TokenStream,
    ) -> RustProgram {
        self.emit(pool, input, None)
    }

    /// Emits Rust as [`Self::to_rust`] does, but with each output's statement, `assign(k,
    /// expression)`, placed right after the last temporary it needs, and each temporary
    /// emitted where the first output that needs it is built (outputs in order). A temporary
    /// that serves only a few outputs then lives only until they are stored, instead of
    /// until the end of the function: in a long straight-line function, values kept live
    /// across hundreds of statements are spilled to the stack and reloaded, and those moves
    /// cost more instructions than the arithmetic (tools/callgrind). The values computed are
    /// the same. [`RustProgram::outputs`] is then empty: the outputs are in `arithmetic`.
    pub fn to_rust_interleaved(
        &self,
        pool: &mut Pool,
        input: &mut dyn FnMut(&Pool, SymbolId) -> TokenStream,
        assign: &mut dyn FnMut(usize, TokenStream) -> TokenStream,
    ) -> RustProgram {
        self.emit(pool, input, Some(assign))
    }

    /// Renders the schedule of the program ([`Schedule`]) as tokens.
    fn emit(
        &self,
        pool: &mut Pool,
        input: &mut dyn FnMut(&Pool, SymbolId) -> TokenStream,
        assign: Option<&mut dyn FnMut(usize, TokenStream) -> TokenStream>,
    ) -> RustProgram {
        let order = if assign.is_some() {
            Order::Interleaved
        } else {
            Order::Program
        };
        let schedule = Schedule::new(self, pool, order);
        let mut e = Tokens { input };
        let mut calls = TokenStream::new();
        let mut call_names: Vec<Ident> = Vec::new();
        for step in &schedule.calls {
            calls.extend(statement(pool, &mut e, step));
            call_names.extend(step.binds().into_iter().map(|n| name_ident(pool, n)));
        }
        let mut arithmetic = TokenStream::new();
        let mut outputs = Vec::new();
        let mut per_output: Vec<TokenStream> = Vec::new();
        match assign {
            None => {
                for step in &schedule.body {
                    match *step {
                        Step::Output { expr, .. } => outputs.push(walk(pool, expr, &mut e)),
                        _ => arithmetic.extend(statement(pool, &mut e, step)),
                    }
                }
            }
            Some(assign) => {
                let mut statements = TokenStream::new();
                for step in &schedule.body {
                    match *step {
                        Step::Output { index, expr } => {
                            let value = walk(pool, expr, &mut e);
                            statements.extend(assign(index, value));
                            arithmetic.extend(statements.clone());
                            per_output.push(std::mem::take(&mut statements));
                        }
                        _ => statements.extend(statement(pool, &mut e, step)),
                    }
                }
            }
        }
        RustProgram {
            statements: quote!(#calls #arithmetic),
            calls,
            call_names,
            arithmetic,
            outputs,
            per_output,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proc_macro2::TokenTree;

    /// `let NAME: f64 = __sh[K];` as `(NAME, K)`.
    fn load(t: &TokenStream) -> Option<(String, String)> {
        let v: Vec<TokenTree> = t.clone().into_iter().collect();
        match v.as_slice() {
            [TokenTree::Ident(l), TokenTree::Ident(x), _, _, _, TokenTree::Ident(sh), TokenTree::Group(k), _]
                if l == "let" && sh == "__sh" =>
            {
                Some((x.to_string(), k.stream().to_string()))
            }
            _ => None,
        }
    }

    /// `__sh[K] = NAME;` as `(NAME, K)`.
    fn store(t: &TokenStream) -> Option<(String, String)> {
        let v: Vec<TokenTree> = t.clone().into_iter().collect();
        match v.as_slice() {
            [TokenTree::Ident(sh), TokenTree::Group(k), _, TokenTree::Ident(x), _]
                if sh == "__sh" =>
            {
                Some((x.to_string(), k.stream().to_string()))
            }
            _ => None,
        }
    }

    /// The 8-link chain's M + rest cut as the generated `mass_matrix_and_rest` cuts it (a
    /// piece per row of M and per rest entry) runs the statements of the uncut program in
    /// the same order, each value another piece reads stored before it is loaded and loaded
    /// under its own name, and every name a piece reads bound in that piece before.
    #[test]
    fn pieces_run_the_same_statements_in_the_same_order() {
        let source = crate::systems::spherical_chain_source(8);
        let mut built = crate::lagrangian::source::build(&source, "Chain8").expect("builds");
        let n = 16;
        let program = built.programs.mass_and_rest.program.clone();
        let pool = &mut built.pool;
        let mut input = |pool: &Pool, s: SymbolId| {
            let name = pool.symbol(s).name.clone();
            quote!(inp(#name))
        };
        let mut assign = |k: usize, e: TokenStream| quote!(out[#k] = #e;);
        let rust = program.to_rust_interleaved(pool, &mut input, &mut assign);
        let upper = n * (n + 1) / 2;
        let row = |k: usize| {
            let (mut k, mut i) = (k, 0);
            while k >= n - i {
                k -= n - i;
                i += 1;
            }
            i
        };
        let piece = |k: usize| if k < upper { row(k) } else { n + k - upper };
        let shared = Ident::new("__sh", Span::call_site());
        let cut = rust.pieces(2 * n, &piece, &shared);
        assert_eq!(cut.pieces.len(), 2 * n);
        assert!(cut.shared > 0);
        // stripped of loads and stores: the uncut statements, in order
        let mut stripped = Vec::new();
        let mut stored: HashMap<String, String> = HashMap::new();
        let mut loads = 0;
        for t in split_statements(&cut.calls) {
            if let Some((x, k)) = store(&t) {
                assert!(stored.insert(k, x).is_none(), "one value per slot");
            } else {
                stripped.push(t.to_string());
            }
        }
        let names: HashSet<String> = split_statements(&rust.statements)
            .iter()
            .flat_map(binds)
            .collect();
        for body in &cut.pieces {
            let mut bound: HashSet<String> = HashSet::new();
            for t in split_statements(body) {
                if let Some((x, k)) = load(&t) {
                    assert_eq!(
                        stored.get(&k),
                        Some(&x),
                        "slot {k} stored before it is loaded"
                    );
                    loads += 1;
                    bound.insert(x);
                } else if let Some((x, k)) = store(&t) {
                    assert!(bound.contains(&x));
                    assert!(stored.insert(k, x).is_none(), "one value per slot");
                } else {
                    let mut read = Vec::new();
                    names_read(&t, &names, &mut read);
                    let own = binds(&t);
                    for x in read.into_iter().filter(|x| !own.contains(x)) {
                        assert!(bound.contains(&x), "{x} read before it is bound: {t}");
                    }
                    bound.extend(binds(&t));
                    stripped.push(t.to_string());
                }
            }
        }
        assert_eq!(stored.len(), cut.shared);
        assert!(loads >= cut.shared);
        let uncut: Vec<String> = split_statements(&rust.statements)
            .iter()
            .map(|t| t.to_string())
            .collect();
        assert_eq!(stripped, uncut);
    }
}
