//! `lagrangian::source`: a model's definition found by name in a Rust source file.

use derivation::lagrangian::source;

const MODELS: &str = r#"
use crate::lagrangian;

lagrangian! {
    /// A pendulum.
    pub Pendulum {
        coordinates { theta }
        parameters { m > 0, l > 0, g >= 0 = 9.81 }
        kinetic = m / 2 * l^2 * dt(theta)^2;
        potential = -m * g * l * cos(theta);
    }
}

lagrangian! {
    pub Spring {
        coordinates { u }
        parameters { k >= 0 }
        kinetic = dt(u)^2 / 2;
        potential = k / 2 * u^2;
    }
}
"#;

#[test]
fn finds_each_invocation_by_name() {
    let spring = source::definition(MODELS, "Spring").unwrap();
    assert_eq!(spring.name, "Spring");
    let pendulum = source::build(MODELS, "Pendulum").unwrap();
    assert_eq!(pendulum.declarations.coordinates.len(), 1);
    assert_eq!(pendulum.declarations.defaults, vec![None, None, Some(9.81)]);
}

#[test]
fn a_missing_model_is_an_error_naming_the_ones_there() {
    let e = source::find(MODELS, "Pendulm").unwrap_err().to_string();
    assert!(
        e.contains("`Pendulm`") && e.contains("Pendulum, Spring"),
        "{e}"
    );
}

#[test]
fn a_mistake_in_the_model_is_reported_not_panicked() {
    let broken = MODELS.replace("potential = k / 2 * u^2;", "potential = k / 2 * w^2;");
    let e = source::build(&broken, "Spring").err().unwrap().to_string();
    assert!(e.contains("`w`"), "{e}");
    assert!(source::check(&broken, "Pendulum").is_ok());
}
