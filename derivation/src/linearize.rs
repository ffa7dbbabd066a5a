//! Jacobian linearization of Lagrange's equations about an operating point.
//!
//! With the operating point `q = q_0` (symbols written `theta_n_0` etc.), base at rest
//! (`x = x' = x'' = 0` for every excitation channel) and `q' = q'' = 0`:
//!
//! ```text
//! r(q, q', q'', a) ~ r0 + M0 dq'' + C0 dq' + K0 dq + B0 a
//! M0 = dr/dq''|0,  C0 = dr/dq'|0,  K0 = dr/dq|0,  B0 = dr/da|0,  r0 = r|0,
//! ```
//!
//! where `a` are the base accelerations (second derivatives of the excitation channels). All
//! of them stay symbolic in the operating point and the parameters. Products of the
//! excitation with the displacement (the thesis's `(z'' + g) theta cos theta_0`) are second
//! order and vanish here; a non-zero `r0` means `q_0` is not a static equilibrium.

use std::collections::HashMap;

use crate::expr::{Id, Pool, SymbolId};
use crate::lagrange::Equations;
use crate::symbol::SymbolKind;

/// The linearized equations `M0 dq'' + C0 dq' + K0 dq + B0 a + r0 = 0`.
#[derive(Debug, Clone)]
pub struct Linearization {
    /// Operating-point symbols `q_i0`, one per coordinate.
    pub operating_point: Vec<SymbolId>,
    /// Excitation channels (order-0 symbols) whose accelerations are the columns of `B0`.
    pub channels: Vec<SymbolId>,
    /// The base accelerations (second derivatives of the channels).
    pub channel_accelerations: Vec<SymbolId>,
    /// Mass matrix at the operating point.
    pub m0: Vec<Vec<Id>>,
    /// Velocity Jacobian (damping and gyroscopic terms).
    pub c0: Vec<Vec<Id>>,
    /// Stiffness: Jacobian of the residual in the coordinates.
    pub k0: Vec<Vec<Id>>,
    /// Input matrix: Jacobian in the base accelerations.
    pub b0: Vec<Vec<Id>>,
    /// Static residual (zero exactly at a static equilibrium).
    pub r0: Vec<Id>,
}

/// Linearizes about the operating point `q_0`, for the given excitation channels (order-0
/// excitation symbols, e.g. x, y, z).
pub fn linearize(pool: &mut Pool, eq: &Equations, channels: &[SymbolId]) -> Linearization {
    let n = eq.coordinates.len();
    let zero = pool.zero();
    let op: Vec<SymbolId> = eq
        .coordinates
        .iter()
        .map(|&q| {
            let s = pool.symbol(q).operating_point();
            pool.intern_symbol(s)
        })
        .collect();
    let chan_acc: Vec<SymbolId> = channels
        .iter()
        .map(|&c| pool.differentiated_symbol(c, 2))
        .collect();
    // Every excitation symbol (any order) and every velocity/acceleration goes to zero.
    // Substitution maps are only looked up (by `Pool::substitute`), never iterated, so a
    // hash map's order cannot leak into the result.
    let mut rest_map: HashMap<SymbolId, Id> = HashMap::new();
    let excitation_syms: Vec<SymbolId> = pool
        .symbols()
        .filter(|(_, s)| s.kind == SymbolKind::Excitation)
        .map(|(id, _)| id)
        .collect();
    for s in excitation_syms {
        rest_map.insert(s, zero);
    }
    for i in 0..n {
        rest_map.insert(eq.velocities[i], zero);
        rest_map.insert(eq.accelerations[i], zero);
    }
    let mut at_op: HashMap<SymbolId, Id> = rest_map.clone();
    for i in 0..n {
        let q0 = pool.sym(op[i]);
        at_op.insert(eq.coordinates[i], q0);
    }
    // Substituting before differentiating with respect to q is exact: the other variables are
    // held at constants either way.
    let statics = pool.substitute_many(&eq.residual, &rest_map);
    let mut k0 = vec![vec![zero; n]; n];
    let mut c0 = vec![vec![zero; n]; n];
    let mut m0 = vec![vec![zero; n]; n];
    let mut b0 = vec![vec![zero; channels.len()]; n];
    let mut r0 = Vec::with_capacity(n);
    let mut velocity_map: HashMap<SymbolId, Id> = rest_map.clone();
    for i in 0..n {
        velocity_map.remove(&eq.velocities[i]);
    }
    for i in 0..n {
        // Each row's derivatives in one pass over the residual's terms (`Pool::gradient`).
        let k_row = pool.gradient(statics[i], &eq.coordinates);
        for j in 0..n {
            let d = pool.substitute(k_row[j], &at_op);
            k0[i][j] = pool.simplify(d);
            let m = pool.substitute(eq.mass[i][j], &at_op);
            m0[i][j] = pool.simplify(m);
        }
        let r = pool.substitute(statics[i], &at_op);
        r0.push(pool.simplify(r));
        let with_velocity = pool.substitute(eq.residual[i], &velocity_map);
        let c_row = pool.gradient(with_velocity, &eq.velocities);
        for j in 0..n {
            let d = pool.substitute(c_row[j], &at_op);
            c0[i][j] = pool.simplify(d);
        }
        let b_row = pool.gradient(eq.residual[i], &chan_acc);
        for (c, &d) in b_row.iter().enumerate() {
            let d = pool.substitute(d, &at_op);
            b0[i][c] = pool.simplify(d);
        }
    }
    Linearization {
        operating_point: op,
        channels: channels.to_vec(),
        channel_accelerations: chan_acc,
        m0,
        c0,
        k0,
        b0,
        r0,
    }
}
