//! Parameter defaults (`c >= 0 = 0`): `<Name>Required` holds only the parameters without a
//! default, and `<Name>Required { .. }.into()` fills in the declared defaults. And what a
//! model's `DESCRIPTION` says of its declarations (units, LaTeX, docs, bounds, defaults, the
//! default operating point, output units).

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

lagrangian! {
    /// A pendulum on a cart, described for tools that read any model: this first paragraph
    /// spans two lines.
    ///
    /// A second paragraph, which the description leaves out.
    pub Described {
        coordinates {
            /// Cart position.
            s [m],
            /// Pendulum angle from the vertical, tilted by default.
            theta [rad] tex r"\vartheta",
            /// An angle left at zero.
            phi [rad],
        }
        parameters {
            /// Mass.
            m [kg] > 0 = 2,
            /// Length.
            l_p [m] > 0 = 1 / 3,
            /// Damping.
            c [N * s / m] >= 0,
            g [m / s^2] >= 0 = 9.80665,
        }
        excitation {
            /// Ground motion.
            x [m],
        }
        let bob = [x + s + l_p * sin(theta), 0, l_p * cos(theta)];
        kinetic = m / 2 * dot(dt(bob), dt(bob)) + m / 2 * dt(s)^2 + m / 2 * l_p^2 * dt(phi)^2;
        potential = m * g * bob.z + phi^2 / 2;
        dissipation = c / 2 * dt(s)^2;
        operating_point { theta = exp(0) / 10, s = -1 / 4 }
        outputs {
            /// The bob's position.
            ///
            /// Not in the description.
            bob [m] = bob,
            /// The cart, without a unit.
            cart = x + s,
        }
    }
}

#[test]
fn the_description_holds_what_the_model_declares() {
    use model::{Model, ParameterBound};
    let d = <Described as Model<3, 1, 4>>::DESCRIPTION;
    assert_eq!(d.name, "Described");
    assert_eq!(
        d.doc,
        "A pendulum on a cart, described for tools that read any model: this first paragraph \
         spans two lines."
    );
    let theta = &d.coordinates[1];
    assert_eq!(
        (&*theta.name, &*theta.unit, &*theta.tex, &*theta.doc),
        (
            "theta",
            "rad",
            r"\vartheta",
            "Pendulum angle from the vertical, tilted by default."
        )
    );
    // The LaTeX of an undeclared `tex` is the printed equations' (`l_p` -> `l_{p}`).
    assert_eq!(d.parameters[1].declared.tex, "l_{p}");
    assert_eq!(d.coordinates[2].tex, r"\phi");
    let p: Vec<(&str, &str, ParameterBound, Option<f64>)> = d
        .parameters
        .iter()
        .map(|p| (&*p.declared.name, &*p.declared.unit, p.bound, p.default))
        .collect();
    assert_eq!(
        p,
        [
            ("m", "kg", ParameterBound::Positive, Some(2.0)),
            ("l_p", "m", ParameterBound::Positive, Some(1.0 / 3.0)),
            ("c", "N * s / m", ParameterBound::NonNegative, None),
            ("g", "m / s ^ 2", ParameterBound::NonNegative, Some(9.80665)),
        ]
    );
    assert_eq!(d.parameters[3].declared.doc, "", "no doc comment");
    assert_eq!(d.default_values(), None, "`c` has no default");
    assert_eq!(d.channels[0].doc, "Ground motion.");
    // Listed coordinates in any order; the rest at 0.
    assert_eq!(d.operating_point[..], [-0.25, 0.1, 0.0]);
    let outputs: Vec<(&str, &str, &str, &str)> = d
        .outputs
        .iter()
        .map(|o| (&*o.name, &*o.unit, &*o.tex, &*o.doc))
        .collect();
    assert_eq!(
        outputs,
        [
            ("bob.x", "m", r"\mathrm{bob}_{x}", "The bob's position."),
            ("bob.y", "m", r"\mathrm{bob}_{y}", "The bob's position."),
            ("bob.z", "m", r"\mathrm{bob}_{z}", "The bob's position."),
            ("cart", "", r"\mathrm{cart}", "The cart, without a unit."),
        ]
    );
    assert!(d.dissipation && !d.sensitivities);
    let o = <Oscillator as Model<1, 0, 0>>::DESCRIPTION;
    assert!(o.dissipation && o.outputs.is_empty());
    assert_eq!(o.operating_point[..], [0.0], "no operating point declared");
}

#[test]
fn the_operating_point_is_documentation_the_functions_take_q0() {
    use model::Model;
    let p = DescribedParameters::from(DescribedRequired { c: 0.5 });
    let q0 = nalgebra::SVector::<f64, 3>::from_column_slice(
        &<Described as Model<3, 1, 4>>::DESCRIPTION.operating_point,
    );
    let lin = Described::linearize(&p, &q0);
    // The gravity stiffness of the tilted pendulum about its declared posture.
    let expected = -2.0 * 9.80665 * (1.0 / 3.0) * 0.1f64.cos();
    assert!((lin.k0[(1, 1)] - expected).abs() < 1e-12, "{}", lin.k0);
}
