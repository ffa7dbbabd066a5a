//! # derivation: the symbolic core of headneck
//!
//! A small, deterministic computer-algebra core specialised for analytical mechanics:
//!
//! * [`Pool`]/[`Id`]: one interned expression type with canonicalizing constructors
//!   ([`expr`], [`order`]);
//! * [`Pool::simplify`]: expansion plus the trigonometric rules of [`trig`], so derived
//!   coefficients come out compact (`cos(phi_n - phi_h)`, never expanded products);
//! * calculus ([`Pool::diff`], [`Pool::dt`], [`Pool::substitute`], [`Pool::jacobian`],
//!   [`Pool::taylor1`]) and evaluation ([`Pool::eval`]);
//! * Lagrange's equations with their structured split ([`lagrange`]) and the Jacobian
//!   linearization about an operating point ([`linearize`]);
//! * common-subexpression elimination into straight-line programs with an operation count,
//!   printed as plain text, LaTeX or Rust tokens ([`codegen`]);
//! * the expression language's parser ([`parse`]); its grammar is in `docs/GRAMMAR.md`.
//! * semantic equality of expressions ([`equality`]) and the layout of equations in term groups
//!   ([`equation_layout`], the layout of the thesis's Tables 3 and 4);
//! * the `lagrangian!` macro pipeline, parse -> check -> derive -> emit ([`lagrangian`]), and
//!   the benchmark families as model source: the spherical chain and the n-link pendulum on a
//!   cart ([`systems`]).
//!
//! Determinism: every output (printed equations, generated code, operation counts) depends only
//! on the input, never on a hash seed. Hash maps in this crate are memo tables, interning indices
//! and substitution maps that are only looked up (the pool's own hash with a fixed,
//! seedless multiply-rotate hasher, `fast_hash`, for speed); the two places that iterate one
//! (`codegen::factorize`, `print::factor`) reduce it by the structural total order
//! ([`Pool::cmp`]), and the `lagrangian` pipeline keeps declarations and sections in
//! declaration order or in `BTreeMap`s.
#![warn(missing_docs)]
// Index loops over several parallel matrices (M, C, K, B rows) read clearer than zips.
#![allow(clippy::needless_range_loop)]
// Checked rational arithmetic returns `Result`, so it cannot be the `std::ops` traits.
#![allow(clippy::should_implement_trait)]

pub mod calculus;
pub mod codegen;
pub mod equality;
pub mod equation_layout;
pub mod eval;
pub mod expand;
pub mod expr;
mod fast_hash;
pub mod lagrange;
pub mod lagrangian;
pub mod linearize;
pub mod number;
pub mod order;
pub mod parse;
pub mod pipeline;
pub mod print;
pub mod symbol;
pub mod systems;
pub mod trig;
pub mod vector;

pub use eval::{Env, EvalError};
pub use expr::{BuildError, Func, Id, Node, Pool, SymbolId};
pub use number::{Number, Overflow, Rational};
pub use symbol::{Symbol, SymbolKind};
