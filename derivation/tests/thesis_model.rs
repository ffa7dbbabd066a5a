//! The thesis's 4-DOF model (Appendix A kinematics, Table 2 rotational terms and springs), as
//! defined in `model/src/models/head_neck4.rs` (the source the macro expands): compact coefficients, symmetric positive definite mass matrix, an
//! independent cross-check against SymPy's derivation, and the linearization against finite
//! differences.

#![allow(clippy::needless_range_loop)] // parallel 4x4 matrices indexed together

use std::collections::HashMap;

use derivation::equality::SplitMix;
use derivation::lagrange::{derive, rest_of_residual, Equations};
use derivation::lagrangian::source;
use derivation::linearize::linearize;
use derivation::parse::{parse_scalar, Scope};
use derivation::{systems, Env, Id, Node, Pool, SymbolId, SymbolKind};

const HEAD_NECK4: &str = include_str!("../../model/src/models/head_neck4.rs");

fn thesis() -> (Pool, Equations) {
    let checked = source::check(HEAD_NECK4, "HeadNeck4").unwrap();
    let mut pool = checked.pool;
    let eq = derive(&mut pool, &checked.system).unwrap();
    (pool, eq)
}

/// Random admissible values: parameters positive, angles tilted away from the singular
/// upright posture.
fn random_env(pool: &Pool, rng: &mut SplitMix) -> Env {
    let mut env = Env::new();
    for (id, s) in pool.symbols() {
        let v = match (s.kind, s.order) {
            (SymbolKind::Parameter, _) => rng.uniform(0.5, 1.5),
            (SymbolKind::Coordinate, 0) | (SymbolKind::OperatingPoint, _) => rng.uniform(0.2, 1.2),
            _ => rng.uniform(-1.0, 1.0),
        };
        env.insert(id, v);
    }
    // Cross inertias small so the head's inertia tensor stays positive definite.
    for name in ["i_yz_o", "i_yz_p"] {
        if let Some(s) = pool.find_symbol(name, SymbolKind::Parameter, 0) {
            env.insert(s, rng.uniform(-0.2, 0.2));
        }
    }
    env
}

fn cholesky_ok(m: &[Vec<f64>]) -> bool {
    let n = m.len();
    let mut l = vec![vec![0.0; n]; n];
    for i in 0..n {
        for j in 0..=i {
            let s: f64 = (0..j).map(|k| l[i][k] * l[j][k]).sum();
            if i == j {
                let d = m[i][i] - s;
                if d <= 0.0 {
                    return false;
                }
                l[i][j] = d.sqrt();
            } else {
                l[i][j] = (m[i][j] - s) / l[j][j];
            }
        }
    }
    true
}

#[test]
fn mass_matrix_is_symmetric_and_positive_definite() {
    let (mut pool, eq) = thesis();
    for i in 0..4 {
        for j in 0..4 {
            assert_eq!(
                eq.mass[i][j], eq.mass[j][i],
                "M[{i}][{j}] structurally symmetric"
            );
        }
    }
    let mut rng = SplitMix(7);
    for _ in 0..50 {
        let env = random_env(&pool, &mut rng);
        let m: Vec<Vec<f64>> = (0..4)
            .map(|i| pool.eval_many(&eq.mass[i], &env).unwrap())
            .collect();
        assert!(
            cholesky_ok(&m),
            "M not positive definite at a sample: {m:?}"
        );
    }
    assert!(eq.other.iter().all(|&o| o == pool.zero()));
    // Nothing recorded a sticky build error (an overflowed rational, a division by exact
    // zero) while the model was derived and evaluated.
    assert_eq!(pool.check(), Ok(()), "a build error was recorded");
}

#[test]
fn theta_h_equation_has_the_compact_coefficient() {
    let (mut pool, eq) = thesis();
    let f = pool.factor_common(eq.mass[2][0]);
    let text = format!("{} * ({})", pool.to_plain(f.common), pool.to_plain(f.rest));
    assert_eq!(
        text,
        "m_h * len_n * len_h * (sin(theta_n) * sin(theta_h) + cos(theta_n) * cos(theta_h) * cos(phi_n - phi_h))"
    );
}

#[test]
fn no_expanded_products_of_phi_trigonometry() {
    let (pool, eq) = thesis();
    let phi: Vec<SymbolId> = ["phi_n", "phi_h"]
        .iter()
        .map(|n| pool.find_symbol(n, SymbolKind::Coordinate, 0).unwrap())
        .collect();
    for (i, &r) in eq.residual.iter().enumerate() {
        for t in pool.terms(r) {
            let (_, mono) = pool.split_coeff(t);
            let trig_of_single_phi = pool
                .factors(mono)
                .into_iter()
                .filter(|&f| {
                    let (b, _) = pool.base_exp(f);
                    matches!(pool.node(b), Node::Func(_, a) if phi.iter().any(|&s| pool.as_symbol(*a) == Some(s)))
                })
                .count();
            assert!(
                trig_of_single_phi <= 1,
                "equation {i} has an expanded product of phi trigonometry"
            );
        }
    }
}

/// Evaluates a SymPy `cse` listing (`name = expr` lines) with values looked up by identifier.
fn eval_listing(text: &str, values: &HashMap<String, f64>) -> HashMap<String, f64> {
    let mut pool = Pool::new();
    let mut known: HashMap<String, f64> = values.clone();
    let mut out = HashMap::new();
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        let (name, rhs) = line.split_once('=').unwrap();
        let name = name.trim().to_string();
        let mut scope = Scope::new();
        let tokens: proc_macro2::TokenStream = rhs.parse().unwrap();
        fn idents(ts: proc_macro2::TokenStream, out: &mut Vec<String>) {
            for t in ts {
                match t {
                    proc_macro2::TokenTree::Ident(i) => out.push(i.to_string()),
                    proc_macro2::TokenTree::Group(g) => idents(g.stream(), out),
                    _ => {}
                }
            }
        }
        let mut names = Vec::new();
        idents(tokens, &mut names);
        let mut env = Env::new();
        for n in names {
            if derivation::parse::FUNCTIONS.iter().any(|(f, _)| *f == n) {
                continue;
            }
            let s = derivation::Symbol::parameter(&n, 0);
            let sid = pool.intern_symbol(s.clone());
            scope.declare(s);
            let v = *known
                .get(&n)
                .or_else(|| known.get(&n.to_lowercase()))
                .unwrap_or_else(|| panic!("no value for {n}"));
            env.insert(sid, v);
        }
        let e = parse_scalar(&mut pool, &scope, rhs).unwrap();
        let v = pool.eval(e, &env).unwrap();
        known.insert(name.clone(), v);
        out.insert(name, v);
    }
    out
}

fn cross_check(pool: &mut Pool, eq: &Equations, listing: &str, seed: u64) {
    let rest = rest_of_residual(pool, eq);
    let n = eq.coordinates.len();
    let mut rng = SplitMix(seed);
    for _ in 0..5 {
        let env = random_env(pool, &mut rng);
        let by_name: HashMap<String, f64> = env
            .iter()
            .map(|(&s, &v)| (pool.symbol(s).ident().to_lowercase(), v))
            .collect();
        let theirs = eval_listing(listing, &by_name);
        for i in 0..n {
            for j in 0..n {
                let ours = pool.eval(eq.mass[i][j], &env).unwrap();
                let t = theirs[&format!("M_{i}_{j}")];
                assert!(
                    (ours - t).abs() <= 1e-9 * (1.0 + t.abs()),
                    "M[{i}][{j}]: {ours} vs {t}"
                );
            }
            // SymPy's forcing F solves M q'' = F, so F = -rest.
            let ours = -pool.eval(rest[i], &env).unwrap();
            let t = theirs[&format!("F_{i}")];
            assert!(
                (ours - t).abs() <= 1e-9 * (1.0 + t.abs()),
                "F[{i}]: {ours} vs {t}"
            );
        }
    }
}

#[test]
fn agrees_with_sympy_physics_mechanics() {
    let (mut pool, eq) = thesis();
    let listing = include_str!("../benches/sympy_peer/out/thesis_cse.txt");
    cross_check(&mut pool, &eq, listing, 11);
    for (n, listing) in [
        (1, include_str!("../benches/sympy_peer/out/chain_1_cse.txt")),
        (2, include_str!("../benches/sympy_peer/out/chain_2_cse.txt")),
        (3, include_str!("../benches/sympy_peer/out/chain_3_cse.txt")),
    ] {
        let checked = systems::spherical_chain(n).unwrap();
        let mut pool = checked.pool;
        let eq = derive(&mut pool, &checked.system).unwrap();
        cross_check(&mut pool, &eq, listing, 100 + n as u64);
    }
}

#[test]
fn linearization_matches_finite_differences_of_the_residual() {
    let (mut pool, eq) = thesis();
    let channels: Vec<SymbolId> = ["x", "y", "z"]
        .iter()
        .map(|c| pool.find_symbol(c, SymbolKind::Excitation, 0).unwrap())
        .collect();
    let lin = linearize(&mut pool, &eq, &channels);
    let mut rng = SplitMix(3);
    let mut env = random_env(&pool, &mut rng);
    // The operating point: q = q_0, everything moving set to zero.
    for (id, s) in pool
        .symbols()
        .map(|(i, s)| (i, s.clone()))
        .collect::<Vec<_>>()
    {
        if s.kind == SymbolKind::Excitation || (s.kind == SymbolKind::Coordinate && s.order > 0) {
            env.insert(id, 0.0);
        }
    }
    for (i, &q) in eq.coordinates.iter().enumerate() {
        let v = env[&lin.operating_point[i]];
        env.insert(q, v);
    }
    let eval = |pool: &Pool, id: Id, env: &Env| pool.eval(id, env).unwrap();
    let h = 1e-6;
    let vars: [(&[SymbolId], &Vec<Vec<Id>>); 3] = [
        (&eq.coordinates, &lin.k0),
        (&eq.velocities, &lin.c0),
        (&eq.accelerations, &lin.m0),
    ];
    for (syms, matrix) in vars {
        for (j, &s) in syms.iter().enumerate() {
            let mut plus = env.clone();
            *plus.get_mut(&s).unwrap() += h;
            let mut minus = env.clone();
            *minus.get_mut(&s).unwrap() -= h;
            for i in 0..4 {
                let fd = (eval(&pool, eq.residual[i], &plus) - eval(&pool, eq.residual[i], &minus))
                    / (2.0 * h);
                let exact = eval(&pool, matrix[i][j], &env);
                assert!(
                    (fd - exact).abs() < 1e-6 * (1.0 + exact.abs()),
                    "[{i}][{j}]: {fd} vs {exact}"
                );
            }
        }
    }
    for (c, &a) in lin.channel_accelerations.iter().enumerate() {
        let mut plus = env.clone();
        plus.insert(a, h);
        let mut minus = env.clone();
        minus.insert(a, -h);
        for i in 0..4 {
            let fd = (eval(&pool, eq.residual[i], &plus) - eval(&pool, eq.residual[i], &minus))
                / (2.0 * h);
            let exact = eval(&pool, lin.b0[i][c], &env);
            assert!(
                (fd - exact).abs() < 1e-6 * (1.0 + exact.abs()),
                "B0[{i}][{c}]"
            );
        }
    }
    for i in 0..4 {
        let r = eval(&pool, eq.residual[i], &env);
        let r0 = eval(&pool, lin.r0[i], &env);
        assert!((r - r0).abs() < 1e-12 * (1.0 + r.abs()));
    }
    // No damping in the thesis model: C0 is identically zero.
    assert!(lin.c0.iter().flatten().all(|&c| c == pool.zero()));
}
