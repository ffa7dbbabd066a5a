//! Cross-crate tests of headneck live in `tests/tests/`; this library only holds helpers
//! shared by them.

use derivation::{Env, Pool, SymbolId, SymbolKind};

/// Binds the pool's symbols to values read from a parameter set, a state and a base motion, so
/// the symbolic core can be evaluated at the same point as the generated code.
/// A state of a model: coordinate and channel names, `q`, `q'`, `q''`, and the base motion
/// (position, velocity, acceleration per channel).
pub struct State<'a> {
    /// Coordinate names.
    pub coordinates: &'a [&'a str],
    /// Channel names.
    pub channels: &'a [&'a str],
    /// Coordinates.
    pub q: &'a [f64],
    /// Velocities.
    pub qd: &'a [f64],
    /// Accelerations.
    pub qdd: &'a [f64],
    /// Base position, velocity, acceleration.
    pub base: ([f64; 3], [f64; 3], [f64; 3]),
}

/// Binds the pool's symbols to a parameter lookup and a state.
pub fn bind_state(pool: &Pool, param: &dyn Fn(&str) -> Option<f64>, st: &State) -> Env {
    let (coordinates, channels, q, qd, qdd, base) =
        (st.coordinates, st.channels, st.q, st.qd, st.qdd, st.base);
    let mut env = Env::new();
    for (id, s) in pool.symbols() {
        let v: Option<f64> = match s.kind {
            SymbolKind::Parameter => param(&s.name),
            SymbolKind::Coordinate => {
                coordinates
                    .iter()
                    .position(|c| *c == s.name)
                    .map(|i| match s.order {
                        0 => q[i],
                        1 => qd[i],
                        _ => qdd[i],
                    })
            }
            SymbolKind::OperatingPoint => {
                coordinates.iter().position(|c| *c == s.name).map(|i| q[i])
            }
            SymbolKind::Excitation => {
                channels
                    .iter()
                    .position(|c| *c == s.name)
                    .map(|i| match s.order {
                        0 => base.0[i],
                        1 => base.1[i],
                        _ => base.2[i],
                    })
            }
            _ => None,
        };
        if let Some(v) = v {
            let id: SymbolId = id;
            env.insert(id, v);
        }
    }
    env
}

/// The token stream inside the `lagrangian! { ... }` invocation named `model_name` in a
/// source file of the `model` crate (so tests and benchmarks use the model's own definition);
/// a thin wrapper over [`derivation::lagrangian::source::find`] that fails the test on error.
pub fn lagrangian_input(source: &str, model_name: &str) -> proc_macro2::TokenStream {
    derivation::lagrangian::source::find(source, model_name)
        .unwrap_or_else(|e| panic!("{model_name}: {e}"))
}

/// The source of the HeadNeck4 model.
pub const HEAD_NECK4_SOURCE: &str = include_str!("../../model/src/models/head_neck4.rs");
/// The source of the 1-DOF theta_H model.
pub const THETA_H1_SOURCE: &str = include_str!("../../model/src/models/theta_h1.rs");
/// The source of the 6-DOF models.
pub const HEAD_NECK6_SOURCE: &str = include_str!("../../model/src/models/head_neck6.rs");
/// The source of the chain models.
pub const CHAINS_SOURCE: &str = include_str!("../../model/src/models/chains.rs");

/// Builds (checks and derives) a model from its source, as the macro does (a thin wrapper
/// over [`derivation::lagrangian::source::build`] that fails the test on error).
pub fn build_model(source: &str, name: &str) -> derivation::lagrangian::derive::Built {
    derivation::lagrangian::source::build(source, name).unwrap_or_else(|e| panic!("{name}: {e}"))
}

pub mod hand_written;

pub mod thesis_tables;
