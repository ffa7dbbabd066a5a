//! The planar n-link pendulum on a cart, as `lagrangian!` source text for any number of links:
//! the model of SymPy's benchmark `sympy.physics.mechanics.models.n_link_pendulum_on_cart(n)`
//! (with its default `cart_force = True`, `joint_torques = False`), written in our language so
//! that the two derivations can be timed and counted side by side.
//!
//! Kinematics, as in SymPy's model: the cart (mass `m_0`) slides along the horizontal axis at
//! `x`; link k (length `l_k`, massless) carries a point mass `m_k` at its end, and its angle
//! `th_k` is absolute, measured from the *upward* vertical (positive anticlockwise), so
//!
//! ```text
//! r_0 = (x, 0),   r_k = r_{k-1} + l_k (-sin th_k, cos th_k),
//! T = m_0 x'^2 / 2 + sum_k m_k |r_k'|^2 / 2,   V = sum_k m_k g r_k.y,   Q_x = f,
//! ```
//!
//! with gravity `g` along -y and a prescribed horizontal force `f` on the cart. `f` is declared
//! as an excitation channel (the language's only prescribed input) and enters as the
//! generalized force on `x`; it appears in the residual at order 0, so the linearization's `B0`
//! (the Jacobian in the channels' *accelerations*) is zero for it. The upright posture is
//! `th = 0`; the hanging posture, about which the tests linearize, is `th_k = pi`.
//! SymPy's names map as `q0 -> x`, `q_k -> th_k`, `m0 -> m_0`, `m_k -> m_k`,
//! `l_{k-1} -> l_k`, `F -> f`.

use crate::lagrangian::check::Checked;

/// The `lagrangian!` invocation of the pendulum of `n` links on a cart (`n + 1` degrees of
/// freedom), named `PendulumOnCart<n>`; see the module documentation for its equations.
pub fn pendulum_on_cart_source(n: usize) -> String {
    let mut coordinates = vec!["x".to_string()];
    let mut parameters = vec!["m_0 [kg] > 0".to_string()];
    let mut lets = String::new();
    let mut kinetic = vec!["m_0 / 2 * dt(x)^2".to_string()];
    let mut potential = Vec::new();
    for k in 1..=n {
        coordinates.push(format!("th_{k}"));
        parameters.push(format!("m_{k} [kg] > 0, l_{k} [m] > 0"));
        let previous = if k == 1 {
            "[x, 0, 0]".to_string()
        } else {
            format!("r_{}", k - 1)
        };
        lets.push_str(&format!(
            "        let r_{k} = {previous} + l_{k} * [-sin(th_{k}), cos(th_{k}), 0];\n"
        ));
        kinetic.push(format!("m_{k} / 2 * dot(dt(r_{k}), dt(r_{k}))"));
        potential.push(format!("m_{k} * g * r_{k}.y"));
    }
    format!(
        "lagrangian! {{\n    /// Planar pendulum of {n} links on a cart.\n    \
         pub PendulumOnCart{n} {{\n        \
         coordinates {{ {} }}\n        parameters {{ {}, g [m/s^2] >= 0 }}\n        \
         excitation {{ f [N] }}\n{lets}        kinetic = {};\n        potential = {};\n        \
         forces {{ x: f }}\n    }}\n}}\n",
        coordinates.join(", "),
        parameters.join(", "),
        kinetic.join(" + "),
        potential.join(" + "),
    )
}

/// The checked pendulum of `n` links on a cart (energies parsed into a fresh pool).
pub fn pendulum_on_cart(n: usize) -> Result<Checked, syn::Error> {
    crate::lagrangian::source::check(&pendulum_on_cart_source(n), &format!("PendulumOnCart{n}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_size_passes_the_language_checks() {
        for n in [1, 2, 5] {
            let c = pendulum_on_cart(n).unwrap_or_else(|e| panic!("n = {n}: {e}"));
            assert_eq!(c.system.coordinates.len(), n + 1);
            assert_eq!(c.system.forces.len(), n + 1);
            assert_eq!(c.declarations.channel_symbols.len(), 1);
        }
    }

    #[test]
    fn the_whole_macro_pipeline_accepts_it() {
        crate::lagrangian::source::build(&pendulum_on_cart_source(2), "PendulumOnCart2")
            .unwrap_or_else(|e| panic!("{e}"));
    }
}
