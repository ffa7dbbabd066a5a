//! # model: the headneck runtime
//!
//! Models are written as energies in the `lagrangian!` language (see `docs/GRAMMAR.md`) and
//! derived at compile time into plain Rust: a parameter struct, the mass matrix, the residual
//! of Lagrange's equations, accelerations by a checked factorization, energies, the Jacobian
//! linearization, named outputs and the equations as text. Every generated model implements
//! [`Model`], so the analyses are generic over models.
//!
//! ```
//! use model::{lagrangian, Base, Model};
//!
//! lagrangian! {
//!     /// A pendulum hanging from a moving base.
//!     pub Pendulum {
//!         coordinates { theta [rad] }
//!         parameters { m [kg] > 0, l [m] > 0, g [m / s^2] >= 0 }
//!         excitation { x [m], z [m] }
//!         let bob = [x + l * sin(theta), 0, z - l * cos(theta)];
//!         kinetic = m / 2 * dot(dt(bob), dt(bob));
//!         potential = m * g * bob.z;
//!         outputs { bob = bob }
//!     }
//! }
//!
//! let p = PendulumParameters { m: 1.0, l: 0.5, g: 9.81 };
//! let q = nalgebra::SVector::<f64, 1>::new(0.1);
//! let a = Pendulum::accelerations(&p, &q, &q, &Base::at_rest()).unwrap();
//! assert!((a[0] + 9.81 / 0.5 * 0.1f64.sin()).abs() < 1e-12);
//! assert!(Pendulum::EQUATIONS.contains("m * l^2 * dt(dt(theta))"));
//! ```
#![warn(missing_docs)]
// Index loops over several parallel matrices read clearer than zipped iterators.
#![allow(clippy::needless_range_loop)]

extern crate self as model;

pub mod analysis;
pub mod dynamic;
#[cfg(feature = "model-files")]
pub mod loaded;
pub mod models;
pub mod runtime;
pub mod study;
pub mod units;

pub use model_macros::lagrangian;
pub use runtime::{
    Base, Declared, DeclaredParameter, Description, Energy, Linearization, Model, ModelError,
    OutputLinearization, Outputs, ParameterBound, ParameterSet,
};

/// What generated code needs, re-exported so a user crate depends on `model` alone.
#[doc(hidden)]
pub mod __private {
    pub use libm;
    pub use nalgebra;
}
