//! The spherical chain of the benchmarks, as `lagrangian!` source text for any number of
//! links: the chains measured for N up to 8 (against SymPy) are the very models
//! `Chain1`..`Chain4` of `model/src/models/chains.rs` for N = 1..4 (a test checks that their
//! derivations agree).

use crate::lagrangian::check::Checked;

/// The `lagrangian!` invocation of the spherical chain of `n` links (2n degrees of freedom),
/// named `Chain<n>`: base O at (x, y, z); link k has angles `th_k` (from the vertical) and
/// `ph_k` (about it), length `l_k` and a point mass `m_k` at its end;
/// `V = sum 1/2 bth_k (th_k - th_{k-1})^2 + 1/2 bph_k (ph_k - ph_{k-1})^2 + m_k g z_k`.
pub fn spherical_chain_source(n: usize) -> String {
    let mut coordinates = Vec::new();
    let mut parameters = Vec::new();
    let mut lets = String::new();
    let mut kinetic = Vec::new();
    let mut potential = Vec::new();
    for k in 1..=n {
        coordinates.push(format!("th_{k}, ph_{k}"));
        parameters.push(format!("m_{k} > 0, l_{k} > 0, bth_{k} >= 0, bph_{k} >= 0"));
        let previous = if k == 1 {
            "[x, y, z]".to_string()
        } else {
            format!("r_{}", k - 1)
        };
        lets.push_str(&format!(
            "        let r_{k} = {previous} + l_{k} * [sin(th_{k}) * cos(ph_{k}), \
             sin(th_{k}) * sin(ph_{k}), cos(th_{k})];\n"
        ));
        kinetic.push(format!("m_{k} / 2 * dot(dt(r_{k}), dt(r_{k}))"));
        let (dth, dph) = if k == 1 {
            ("th_1".to_string(), "ph_1".to_string())
        } else {
            let p = k - 1;
            (format!("(th_{k} - th_{p})"), format!("(ph_{k} - ph_{p})"))
        };
        potential.push(format!(
            "bth_{k} / 2 * {dth}^2 + bph_{k} / 2 * {dph}^2 + m_{k} * g * r_{k}.z"
        ));
    }
    format!(
        "lagrangian! {{\n    /// Spherical chain with {n} links.\n    pub Chain{n} {{\n        \
         coordinates {{ {} }}\n        parameters {{ {}, g >= 0 }}\n        \
         excitation {{ x, y, z }}\n{lets}        kinetic = {};\n        potential = {};\n    \
         }}\n}}\n",
        coordinates.join(", "),
        parameters.join(", "),
        kinetic.join(" + "),
        potential.join(" + "),
    )
}

/// The checked spherical chain of `n` links (energies parsed into a fresh pool).
pub fn spherical_chain(n: usize) -> Result<Checked, syn::Error> {
    crate::lagrangian::source::check(&spherical_chain_source(n), &format!("Chain{n}"))
}
