//! Common-subexpression elimination into straight-line programs, with an operation count, and
//! their printers (plain text, LaTeX, Rust tokens).
//!
//! [`compile`] rewrites every output in Horner form ([`factorize`]), builds the evaluation DAG
//! (`dag`), shares sub-products and sub-sums across different products and sums (`share`),
//! and emits it: every node evaluated more than once (and every compound base of an integer
//! power) becomes a temporary, in dependency order. Temporaries are named from a hash of their
//! *content* (`t_3fa2c1d0`), so a change to one term does not rename the rest of the program in
//! a snapshot diff. The operation count rule is documented in [`shape`].
//!
//! [`schedule`] is the one emission plan of a program: which values are computed in which
//! order, and the floating-point operations of every expression. The Rust tokens
//! ([`Program::to_rust`]) are one rendering of it, the register tape of [`bytecode`] (run at
//! run time, bit-identical to the compiled code) the other.

pub mod bytecode;
pub mod count;
mod dag;
pub mod factorize;
mod rust;
pub mod schedule;
pub mod shape;
mod share;
mod text;

pub use rust::{RustPieces, RustProgram};
pub use shape::{powi_cost, Shape};

use crate::expr::{Id, Pool, SymbolId};

/// A straight-line program: temporaries in dependency order, then named outputs.
#[derive(Debug, Clone)]
pub struct Program {
    /// `(temporary symbol, definition)`; definitions refer to inputs and earlier temporaries.
    pub temporaries: Vec<(SymbolId, Id)>,
    /// `(name, expression)`; expressions refer to inputs and temporaries.
    pub outputs: Vec<(String, Id)>,
    /// The input symbols used, in canonical order.
    pub inputs: Vec<SymbolId>,
}

/// Options of [`compile`].
#[derive(Debug, Clone, Copy)]
pub struct CompileOptions {
    /// Rewrite sums in Horner form first (fewer multiplications).
    pub horner: bool,
    /// Share sub-products and sub-sums across different products and sums (greedy pair
    /// replacement, module `codegen::share`): fewer operations, with products and sums
    /// reassociated (a few ulp).
    pub share: bool,
}

impl Default for CompileOptions {
    fn default() -> Self {
        CompileOptions {
            horner: true,
            share: true,
        }
    }
}

fn fnv1a(text: &str) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// Compiles named outputs into a straight-line program: Horner form (optional), the
/// evaluation DAG, sharing of sub-products and sub-sums across different products and sums
/// (optional, `codegen::share`), then temporaries for every node evaluated more than once.
pub fn compile(pool: &mut Pool, outputs: &[(String, Id)], opts: CompileOptions) -> Program {
    let mut memo = crate::fast_hash::FastMap::default();
    let roots: Vec<(String, Id)> = outputs
        .iter()
        .map(|(name, id)| {
            let id = if opts.horner {
                factorize::horner(pool, *id, &mut memo)
            } else {
                *id
            };
            (name.clone(), id)
        })
        .collect();
    let mut dag = dag::Dag::build(pool, &roots);
    if opts.share {
        share::share(&mut dag);
    }
    dag.emit(pool)
}

impl Program {
    /// Total operations by the rule of [`shape`].
    pub fn op_count(&self, pool: &mut Pool) -> usize {
        let mut total = 0;
        for &(_, e) in &self.temporaries {
            total += tree_cost(pool, e);
        }
        for (_, e) in &self.outputs {
            total += tree_cost(pool, *e);
        }
        total
    }

    /// Evaluates the program (for checking it against the direct expressions).
    pub fn eval(&self, pool: &Pool, env: &crate::Env) -> Result<Vec<f64>, crate::EvalError> {
        let mut env = env.clone();
        for &(s, e) in &self.temporaries {
            let v = pool.eval(e, &env)?;
            env.insert(s, v);
        }
        self.outputs
            .iter()
            .map(|(_, e)| pool.eval(*e, &env))
            .collect()
    }
}

/// Operations of one expression evaluated as a tree (temporaries and inputs are leaves).
pub fn tree_cost(pool: &mut Pool, id: Id) -> usize {
    let shape = pool.shape(id);
    let mut c = shape.own_cost();
    for k in shape.children() {
        c += tree_cost(pool, k);
    }
    c
}
