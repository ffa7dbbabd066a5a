//! The benchmark chain generator (`systems::spherical_chain_source`) and the models
//! `Chain1`..`Chain4` written by hand in `model/src/models/chains.rs` are one system: their
//! derived equations and linearizations, in canonical form, are identical. (The canonical form
//! does not depend on how an energy is written or in which order it was built, so equal text
//! is symbolic equality.) The catalog's blocks add only what does not enter the equations:
//! units, docs, defaults, an operating point and `generate { sensitivities }`; the generator
//! stays bare, so the benchmarks and the 8-link chain of tools/callgrind derive what they did.

use derivation::equation_layout::{linear_table, nonlinear_table, render, Format};
use derivation::lagrangian::{derive::Built, source};
use derivation::systems::spherical_chain_source;

const CHAINS: &str = include_str!("../../model/src/models/chains.rs");

/// Lagrange's equations and their linearization as text.
fn equations(mut b: Built) -> (String, String) {
    let eq = b.derived.equations.clone();
    let nonlinear = nonlinear_table(&mut b.pool, &eq);
    let linear = linear_table(&mut b.pool, &eq, &b.derived.linear);
    (
        render(&mut b.pool, &nonlinear, Format::Plain),
        render(&mut b.pool, &linear, Format::Plain),
    )
}

#[test]
fn generated_chains_are_the_chain_models() {
    for n in 1..=4 {
        let name = format!("Chain{n}");
        let model = source::build(CHAINS, &name).unwrap();
        let generated = source::build(&spherical_chain_source(n), &name).unwrap();
        let declared = |b: &Built| -> Vec<Vec<String>> {
            [
                &b.declarations.coordinates,
                &b.declarations.parameters,
                &b.declarations.excitation,
            ]
            .iter()
            .map(|d| d.iter().map(|d| d.name.to_string()).collect())
            .collect()
        };
        assert_eq!(
            declared(&model),
            declared(&generated),
            "{name}: declarations"
        );
        let bounds =
            |b: &Built| -> Vec<_> { b.declarations.parameters.iter().map(|d| d.bound).collect() };
        assert_eq!(bounds(&model), bounds(&generated), "{name}: bounds");
        let (model_eq, model_lin) = equations(model);
        let (gen_eq, gen_lin) = equations(generated);
        assert_eq!(model_eq, gen_eq, "{name}: equations of motion");
        assert_eq!(model_lin, gen_lin, "{name}: linearized equations");
    }
}

#[test]
fn a_chain_with_an_extra_link_is_a_different_system() {
    // Guards the comparison above against comparing nothing.
    let three = source::build(&spherical_chain_source(3), "Chain3").unwrap();
    let (three_eq, _) = equations(three);
    let four = source::build(CHAINS, "Chain4").unwrap();
    let (four_eq, _) = equations(four);
    assert_ne!(three_eq, four_eq);
    assert!(three_eq.contains("th_3") && !three_eq.contains("th_4"));
}

#[test]
fn the_catalog_chains_declare_units_defaults_and_sensitivities() {
    for n in 1..=4 {
        let name = format!("Chain{n}");
        let model = source::check(CHAINS, &name).unwrap();
        let d = &model.declarations.description;
        for x in d.coordinates.iter().chain(&d.channels) {
            assert!(!x.unit.is_empty(), "{name}: {} has no unit", x.name);
        }
        for p in &d.parameters {
            assert!(!p.declared.unit.is_empty(), "{name}: {}", p.declared.name);
            assert!(
                p.default.is_some(),
                "{name}: {} has no default",
                p.declared.name
            );
        }
        assert!(d.sensitivities, "{name}");
        assert!(d.operating_point.iter().any(|&q| q != 0.0), "{name} leans");
        let generated = source::check(&spherical_chain_source(n), &name).unwrap();
        let g = &generated.declarations.description;
        assert!(!g.sensitivities && g.parameters.iter().all(|p| p.default.is_none()));
    }
}
