//! The 24-DOF cervical spine model ([`CervicalSpine`]), in its own package: its `lagrangian!`
//! expansion and the compilation of its generated code cost far more than every other model
//! together, so it is kept out of `model` (whose every build and test would pay for it) and
//! its cost is measured on its own (README, "Benchmarks").

pub mod cervical_spine;

pub use cervical_spine::{CervicalSpine, CervicalSpineParameters, CervicalSpineRequired};
