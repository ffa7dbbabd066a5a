//! Textbook systems with known equations: the derived residuals equal the known ones, both
//! structurally (same canonical form) and semantically (random evaluation).

use derivation::lagrange::{derive, Equations, MechanicalSystem};
use derivation::parse::{parse_scalar, parse_text, Scope};
use derivation::{equality, Pool, Symbol, SymbolId};

struct Case {
    pool: Pool,
    scope: Scope,
    coords: Vec<SymbolId>,
}

fn case(params: &[&str], coords: &[&str]) -> Case {
    let mut pool = Pool::new();
    let scope = Scope::mechanics(params, coords, &["x", "y", "z"]);
    let coords = coords
        .iter()
        .enumerate()
        .map(|(i, c)| pool.intern_symbol(Symbol::coordinate(c, i as u32)))
        .collect();
    Case {
        pool,
        scope,
        coords,
    }
}

impl Case {
    fn e(&mut self, text: &str) -> derivation::Id {
        parse_scalar(&mut self.pool, &self.scope, text).unwrap()
    }

    fn bind(&mut self, name: &str, text: &str) {
        let v = parse_text(&mut self.pool, &self.scope, text).unwrap();
        self.scope.bind(name, v);
    }

    fn derive(&mut self, t: &str, v: &str, d: Option<&str>) -> Equations {
        let kinetic = self.e(t);
        let potential = self.e(v);
        let dissipation = d.map(|d| self.e(d));
        let sys = MechanicalSystem {
            coordinates: self.coords.clone(),
            kinetic,
            potential,
            dissipation,
            forces: Vec::new(),
        };
        derive(&mut self.pool, &sys).unwrap()
    }

    fn assert_residual(&mut self, eq: &Equations, i: usize, expected: &str) {
        let want = self.e(expected);
        let want_s = self.pool.simplify(want);
        let got = eq.residual[i];
        let (g, w) = (self.pool.to_plain(got), self.pool.to_plain(want_s));
        assert!(
            equality::equal(&mut self.pool, got, want),
            "equation {i}: got {g}, want {w}"
        );
        assert_eq!(
            got, want_s,
            "equation {i} not in the same canonical form: {g} vs {w}"
        );
    }
}

#[test]
fn simple_pendulum() {
    let mut c = case(&["m", "l", "g"], &["th"]);
    let eq = c.derive("m * l^2 * dt(th)^2 / 2", "-m * g * l * cos(th)", None);
    c.assert_residual(&eq, 0, "m * l^2 * dt(dt(th)) + m * g * l * sin(th)");
}

#[test]
fn planar_double_pendulum() {
    let mut c = case(&["m_1", "m_2", "l_1", "l_2", "g"], &["th_1", "th_2"]);
    c.bind("p_1", "[l_1 * sin(th_1), 0, -l_1 * cos(th_1)]");
    c.bind("p_2", "p_1 + [l_2 * sin(th_2), 0, -l_2 * cos(th_2)]");
    let eq = c.derive(
        "m_1 / 2 * dot(dt(p_1), dt(p_1)) + m_2 / 2 * dot(dt(p_2), dt(p_2))",
        "m_1 * g * p_1.z + m_2 * g * p_2.z",
        None,
    );
    c.assert_residual(
        &eq,
        0,
        "(m_1 + m_2) * l_1^2 * dt(dt(th_1)) + m_2 * l_1 * l_2 * cos(th_1 - th_2) * dt(dt(th_2))
         + m_2 * l_1 * l_2 * sin(th_1 - th_2) * dt(th_2)^2 + (m_1 + m_2) * g * l_1 * sin(th_1)",
    );
    c.assert_residual(
        &eq,
        1,
        "m_2 * l_2^2 * dt(dt(th_2)) + m_2 * l_1 * l_2 * cos(th_1 - th_2) * dt(dt(th_1))
         - m_2 * l_1 * l_2 * sin(th_1 - th_2) * dt(th_1)^2 + m_2 * g * l_2 * sin(th_2)",
    );
    // The mass matrix is contracted to cos(th_1 - th_2), never expanded products.
    let m01 = c.pool.to_plain(eq.mass[0][1]);
    assert_eq!(m01, "m_2 * l_1 * l_2 * cos(th_1 - th_2)");
}

#[test]
fn spherical_pendulum() {
    let mut c = case(&["m", "l", "g"], &["th", "ph"]);
    c.bind("r", "l * [sin(th) * cos(ph), sin(th) * sin(ph), -cos(th)]");
    let eq = c.derive("m / 2 * dot(dt(r), dt(r))", "m * g * r.z", None);
    c.assert_residual(
        &eq,
        0,
        "m * l^2 * dt(dt(th)) - m * l^2 * sin(th) * cos(th) * dt(ph)^2 + m * g * l * sin(th)",
    );
    c.assert_residual(
        &eq,
        1,
        "m * l^2 * sin(th)^2 * dt(dt(ph)) + 2 * m * l^2 * sin(th) * cos(th) * dt(th) * dt(ph)",
    );
    // sin^2 + cos^2 = 1 was applied: T has no cos(ph)^2 left.
    let t = c.pool.to_plain(eq.kinetic);
    assert!(!t.contains("cos(ph)") && !t.contains("sin(ph)"), "{t}");
}

#[test]
fn spring_mass_on_moving_base() {
    let mut c = case(&["m", "k", "c"], &["u"]);
    let eq = c.derive(
        "m / 2 * (dt(x) + dt(u))^2",
        "k / 2 * u^2",
        Some("c / 2 * dt(u)^2"),
    );
    c.assert_residual(&eq, 0, "m * dt(dt(u)) + m * dt(dt(x)) + c * dt(u) + k * u");
    let m = c.e("m");
    assert_eq!(eq.mass[0][0], m);
    let xdd = c
        .pool
        .find_symbol("x", derivation::SymbolKind::Excitation, 2)
        .unwrap();
    assert_eq!(eq.excitation[0][&xdd], m);
    let cu = c.e("c * dt(u)");
    assert_eq!(eq.dissipative[0], cu);
    let ku = c.e("k * u");
    assert_eq!(eq.statics[0], ku);
    assert_eq!(eq.other[0], c.pool.zero());
}

fn derive_error(kinetic: &str, potential: &str) -> String {
    let mut c = case(&["m"], &["u"]);
    let kinetic = c.e(kinetic);
    let potential = c.e(potential);
    let sys = MechanicalSystem {
        coordinates: c.coords.clone(),
        kinetic,
        potential,
        dissipation: None,
        forces: Vec::new(),
    };
    derive(&mut c.pool, &sys).unwrap_err().to_string()
}

#[test]
fn kinetic_energy_of_degree_three_is_rejected() {
    let err = derive_error("m * dt(u)^3", "0");
    assert!(err.contains("degree at most 2"), "{err}");
}

#[test]
fn potential_depending_on_velocity_is_rejected() {
    let err = derive_error("m * dt(u)^2", "m * dt(u)");
    assert!(err.contains("must not depend on `dt(u)`"), "{err}");
}
