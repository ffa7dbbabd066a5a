//! The catalog's head-neck models run without a parameter file because every parameter has a
//! default: the case study's center helmet (Table 5's aviator with Table 6's center helmet,
//! `Assumptions::default()`), each model with its own head spring `beta_thetaH` for head
//! bobbing at the study's 5 Hz, and the case's geometric operating point as the declared
//! `operating_point`. These tests hold the declared values to the thesis layer's computation,
//! exactly: a change of the thesis layer that moves a value fails here, and the message gives
//! the declarations to paste.

use model::{Model, ParameterSet};
use nalgebra::SVector;
use thesis::case::{Assumptions, CaseProperties};
use thesis::data::HelmetCase;
use thesis::helmet_study::head_neck4_exact_beta_for_frequency;
use thesis::study::{tuned_case, CaseModel, Inputs, ModelKind, HEAD_BOBBING_FREQUENCY_HZ};

use model::models::{HeadNeck4, HeadNeck4Exact, HeadNeck6, ThetaH1};

/// The center helmet's properties under the default inputs.
fn center() -> (CaseProperties, Assumptions) {
    let inputs = Inputs::default();
    assert_eq!(inputs.assumptions, Assumptions::default());
    let p = inputs.case_properties(HelmetCase::Center).unwrap();
    (p, inputs.assumptions)
}

/// The spring that puts `kind`'s head-bobbing mode at 5 Hz for the center helmet.
fn tuned_beta(kind: ModelKind) -> f64 {
    let t = tuned_case(
        &Inputs::default(),
        HelmetCase::Center,
        kind,
        HEAD_BOBBING_FREQUENCY_HZ,
    )
    .unwrap();
    t.at_target.beta
}

/// Whether model `M` declares `expected` as the default of every parameter and `q0` as its
/// operating point, exactly (`==`, so a signed zero equals `0`); otherwise the declarations
/// that would.
fn declares<M, const N: usize, const C: usize, const K: usize>(
    expected: &M::Parameters,
    q0: &SVector<f64, N>,
) -> Result<(), String>
where
    M: Model<N, C, K>,
{
    let d = M::DESCRIPTION;
    let names = <M::Parameters as ParameterSet>::NAMES;
    let mut wrong = Vec::new();
    for (i, name) in names.iter().enumerate() {
        let want = expected.value(i).unwrap();
        if d.parameters[i].default != Some(want) {
            wrong.push(format!(
                "{name}: declared {:?}, computed {want:?}",
                d.parameters[i].default
            ));
        }
    }
    for (i, q) in M::COORDINATES.iter().enumerate() {
        if d.operating_point[i] != q0[i] {
            wrong.push(format!(
                "operating point {q}: declared {:?}, computed {:?}",
                d.operating_point[i], q0[i]
            ));
        }
    }
    if wrong.is_empty() {
        return Ok(());
    }
    let defaults: Vec<String> = names
        .iter()
        .enumerate()
        .map(|(i, n)| format!("{n} = {:?}", expected.value(i).unwrap()))
        .collect();
    let op: Vec<String> = M::COORDINATES
        .iter()
        .zip(q0.iter())
        .filter(|(_, v)| **v != 0.0)
        .map(|(q, v)| format!("{q} = {v:?}"))
        .collect();
    Err(format!(
        "{}: {}\nthe computed defaults:\n{}\noperating_point {{ {} }}",
        M::NAME,
        wrong.join("; "),
        defaults.join("\n"),
        op.join(", ")
    ))
}

#[test]
fn theta_h1_defaults_are_the_center_helmet() {
    let (p, a) = center();
    let beta = tuned_beta(ModelKind::OneDof);
    let expected = <ThetaH1 as CaseModel<1, 2, 3>>::parameters(&p, beta, &a);
    let q0 = <ThetaH1 as CaseModel<1, 2, 3>>::operating_point(&p);
    declares::<ThetaH1, 1, 2, 3>(&expected, &q0).unwrap();
}

#[test]
fn head_neck4_defaults_are_the_center_helmet() {
    let (p, a) = center();
    let beta = tuned_beta(ModelKind::FourDof);
    let expected = <HeadNeck4 as CaseModel<4, 3, 6>>::parameters(&p, beta, &a);
    let q0 = <HeadNeck4 as CaseModel<4, 3, 6>>::operating_point(&p);
    declares::<HeadNeck4, 4, 3, 6>(&expected, &q0).unwrap();
}

#[test]
fn head_neck6_defaults_are_the_center_helmet() {
    let (p, a) = center();
    let beta = tuned_beta(ModelKind::SixDof);
    let expected = <HeadNeck6 as CaseModel<6, 3, 6>>::parameters(&p, beta, &a);
    let q0 = <HeadNeck6 as CaseModel<6, 3, 6>>::operating_point(&p);
    declares::<HeadNeck6, 6, 3, 6>(&expected, &q0).unwrap();
}

#[test]
fn head_neck4_exact_defaults_are_the_center_helmet() {
    let (p, a) = center();
    let beta = head_neck4_exact_beta_for_frequency(&p, HEAD_BOBBING_FREQUENCY_HZ, &a)
        .unwrap()
        .beta;
    let expected = p.head_neck4_exact(beta, &a);
    declares::<HeadNeck4Exact, 4, 3, 3>(&expected, &p.operating_point()).unwrap();
}
