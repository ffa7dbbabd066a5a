//! Parameter defaults (`c >= 0 = 0`): `<Name>Required` holds only the parameters without a
//! default, and `<Name>Required { .. }.into()` fills in the declared defaults.

use model::{lagrangian, ParameterSet};

lagrangian! {
    /// A damped oscillator whose damping and preload default, so adding them broke no caller.
    pub Oscillator {
        coordinates { u [m] }
        parameters {
            /// Mass.
            m [kg] > 0,
            /// Stiffness.
            k [N / m] >= 0,
            /// Damping, off unless asked for.
            c [N * s / m] >= 0 = 0 tex "c_d",
            /// A constant force, as a constant expression.
            f [N] = -3 / 4,
            /// A positive default.
            s > 0 = (1 + 2) / 6,
        }
        kinetic = m / 2 * dt(u)^2;
        potential = k / 2 * u^2 - f * u;
        dissipation = c / 2 * dt(u)^2;
    }
}

#[test]
fn required_parameters_fill_in_the_defaults() {
    let p: OscillatorParameters = OscillatorRequired { m: 2.0, k: 8.0 }.into();
    assert_eq!(
        p,
        OscillatorParameters {
            m: 2.0,
            k: 8.0,
            c: 0.0,
            f: -0.75,
            s: 0.5,
        }
    );
    assert_eq!(
        OscillatorParameters::from_required(OscillatorRequired { m: 2.0, k: 8.0 }),
        p
    );
    assert!(p.validate().is_ok());
}

#[test]
fn defaults_are_listed_in_declaration_order() {
    assert_eq!(
        OscillatorParameters::DEFAULTS,
        &[("c", 0.0), ("f", -0.75), ("s", 0.5)]
    );
    assert_eq!(OscillatorParameters::NAMES, &["m", "k", "c", "f", "s"]);
}

#[test]
fn defaulted_parameters_enter_the_equations() {
    let p: OscillatorParameters = OscillatorRequired { m: 2.0, k: 8.0 }.into();
    let q = [0.25].into();
    let qd = [0.0].into();
    let base = model::Base::<0>::at_rest();
    // m u'' = -k u + f: the default preload f = -3/4 is in the generated residual.
    let a = Oscillator::accelerations(&p, &q, &qd, &base).unwrap();
    assert!((a[0] - (-8.0 * 0.25 - 0.75) / 2.0).abs() < 1e-12, "{a}");
}

#[test]
fn a_default_may_be_followed_by_the_latex_name() {
    use model::Model;
    assert!(
        Oscillator::EQUATIONS_LATEX.contains("c_d"),
        "{}",
        Oscillator::EQUATIONS_LATEX
    );
}
