//! Benchmark families as `lagrangian!` source text for any size: the same language, parser and
//! checks as the models of the `model` crate, so what the benchmarks measure is what the macro
//! runs. One file per family:
//!
//! - [`spherical_chain`](mod@spherical_chain): the spherical chain of N links under base motion (2N DOF);
//! - [`pendulum_on_cart`](mod@pendulum_on_cart): the planar n-link pendulum on a cart pushed by a force (n + 1 DOF),
//!   SymPy's own benchmark model `n_link_pendulum_on_cart`.
//!
//! The thesis's HeadNeck4 is not rebuilt here: tests, benchmarks and examples take it from
//! `model/src/models/head_neck4.rs` through [`crate::lagrangian::source`].

pub mod pendulum_on_cart;
pub mod spherical_chain;

pub use pendulum_on_cart::{pendulum_on_cart, pendulum_on_cart_source};
pub use spherical_chain::{spherical_chain, spherical_chain_source};
