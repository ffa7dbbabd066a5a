//! Snapshots of what a reviewer reads when an energy definition changes: the derived
//! equations in the layout of the thesis's Table 3 (plain text and LaTeX), the linearized
//! equations in Table 4's layout, and the generated Rust code of the models. Review changes
//! with `cargo insta review`; CI fails on any unreviewed change.

use headneck_tests::{lagrangian_input, CHAINS_SOURCE, HEAD_NECK4_SOURCE, THETA_H1_SOURCE};
use model::models::{HeadNeck4, ThetaH1};
use model::Model;

fn settings(description: &str) -> insta::Settings {
    let mut s = insta::Settings::clone_current();
    s.set_description(description);
    s.set_omit_expression(true);
    s.set_prepend_module_to_snapshot(false);
    s
}

#[test]
fn head_neck4_nonlinear_equations() {
    settings("HeadNeck4: Lagrange's equations derived from the energies, grouped as Table 3").bind(
        || {
            insta::assert_snapshot!("head_neck4_table3_plain", HeadNeck4::EQUATIONS);
            insta::assert_snapshot!("head_neck4_table3_latex", HeadNeck4::EQUATIONS_LATEX);
        },
    );
}

#[test]
fn head_neck4_linearized_equations() {
    settings("HeadNeck4: Jacobian linearization about q_0 (base at rest), grouped as Table 4")
        .bind(|| {
            insta::assert_snapshot!("head_neck4_table4_plain", HeadNeck4::LINEAR_EQUATIONS);
            insta::assert_snapshot!("head_neck4_table4_latex", HeadNeck4::LINEAR_EQUATIONS_LATEX);
        });
}

#[test]
fn head_neck6_equations() {
    use model::models::HeadNeck6;
    settings("HeadNeck6 (lateral bending): derived equations and Jacobian linearization").bind(
        || {
            insta::assert_snapshot!("head_neck6_table3_plain", HeadNeck6::EQUATIONS);
            insta::assert_snapshot!("head_neck6_table4_plain", HeadNeck6::LINEAR_EQUATIONS);
            insta::assert_snapshot!("head_neck6_table3_latex", HeadNeck6::EQUATIONS_LATEX);
        },
    );
}

#[test]
fn theta_h1_equations() {
    settings("ThetaH1: the 1-DOF theta_H model of Section III").bind(|| {
        insta::assert_snapshot!("theta_h1_equations", ThetaH1::EQUATIONS);
        insta::assert_snapshot!("theta_h1_linear_equations", ThetaH1::LINEAR_EQUATIONS);
    });
}

fn generated_code(source: &str, name: &str) -> String {
    let tokens = derivation::lagrangian::generate(lagrangian_input(source, name));
    let file: syn::File = syn::parse2(tokens).expect("generated code parses as a file");
    prettyplease::unparse(&file)
}

#[test]
fn generated_rust_code() {
    settings("Generated Rust of the models (pretty-printed), so code changes are reviewable").bind(
        || {
            insta::assert_snapshot!(
                "head_neck4_generated_rust",
                generated_code(HEAD_NECK4_SOURCE, "HeadNeck4")
            );
            insta::assert_snapshot!(
                "theta_h1_generated_rust",
                generated_code(THETA_H1_SOURCE, "ThetaH1")
            );
            insta::assert_snapshot!(
                "chain1_generated_rust",
                generated_code(CHAINS_SOURCE, "Chain1")
            );
        },
    );
}

#[test]
fn expansion_is_deterministic() {
    let a = generated_code(HEAD_NECK4_SOURCE, "HeadNeck4");
    let b = generated_code(HEAD_NECK4_SOURCE, "HeadNeck4");
    assert_eq!(a, b);
}

#[test]
fn operation_counts_of_generated_functions() {
    use model::models::{Chain1, Chain2, Chain3, Chain4};
    let mut s = String::from("| model | ");
    let names: Vec<&str> = HeadNeck4::OPERATION_COUNTS
        .iter()
        .map(|(n, _)| *n)
        .collect();
    s.push_str(&names.join(" | "));
    s.push_str(" |\n");
    let rows: [(&str, [(&str, usize); 7]); 7] = [
        ("HeadNeck4", HeadNeck4::OPERATION_COUNTS),
        ("HeadNeck6", model::models::HeadNeck6::OPERATION_COUNTS),
        ("ThetaH1", ThetaH1::OPERATION_COUNTS),
        ("Chain1", Chain1::OPERATION_COUNTS),
        ("Chain2", Chain2::OPERATION_COUNTS),
        ("Chain3", Chain3::OPERATION_COUNTS),
        ("Chain4", Chain4::OPERATION_COUNTS),
    ];
    for (name, counts) in rows {
        let cells: Vec<String> = counts.iter().map(|(_, c)| c.to_string()).collect();
        s.push_str(&format!("| {name} | {} |\n", cells.join(" | ")));
    }
    settings("Operations of each generated function (the rule of derivation::codegen::shape)")
        .bind(|| insta::assert_snapshot!("operation_counts", s));
}
