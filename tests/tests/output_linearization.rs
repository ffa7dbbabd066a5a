//! `linearize_outputs` of HeadNeck4 and HeadNeck6 against central finite differences of
//! `outputs` (the head CG and its derivatives) at the thesis's operating points.

use model::models::{HeadNeck4, HeadNeck6};
use model::{Base, Model, OutputLinearization};
use nalgebra::{SMatrix, SVector};
use thesis::case::{properties, Assumptions};
use thesis::data::HelmetCase;

/// Step of the central differences.
const H: f64 = 1e-6;

/// Central difference of `f` along each unit vector of dimension `D`, as the columns of a
/// `K x D` matrix.
fn jacobian<const K: usize, const D: usize>(
    f: impl Fn(&SVector<f64, D>) -> SVector<f64, K>,
) -> SMatrix<f64, K, D> {
    let mut m = SMatrix::<f64, K, D>::zeros();
    for j in 0..D {
        let mut e = SVector::<f64, D>::zeros();
        e[j] = H;
        m.set_column(j, &((f(&e) - f(&(-e))) / (2.0 * H)));
    }
    m
}

/// Every matrix of `linearize_outputs` at `q0` against finite differences of `outputs` about
/// `(q0, 0, 0, base at rest)`; returns the linearization for checks of its content.
fn check<M, const N: usize, const C: usize, const K: usize>(
    p: &M::Parameters,
    q0: &SVector<f64, N>,
) -> OutputLinearization<N, C, K>
where
    M: Model<N, C, K>,
{
    let lin = M::linearize_outputs(p, q0);
    let zero = SVector::<f64, N>::zeros();
    let rest = Base::<C>::at_rest();
    let with_base = |position: &SVector<f64, C>, acceleration: &SVector<f64, C>| {
        let mut b = rest;
        b.position.copy_from_slice(position.as_slice());
        b.acceleration.copy_from_slice(acceleration.as_slice());
        b
    };
    let at = |q: &SVector<f64, N>, qd: &SVector<f64, N>, qdd: &SVector<f64, N>, b: &Base<C>| {
        M::outputs(p, q, qd, qdd, b)
    };
    let out0 = at(q0, &zero, &zero, &rest);
    let zc = SVector::<f64, C>::zeros();
    let fd = [
        (
            "P_q",
            jacobian::<K, N>(|d| at(&(q0 + d), &zero, &zero, &rest).value)
                .as_slice()
                .to_vec(),
            lin.p_q.as_slice().to_vec(),
        ),
        (
            "P_base",
            jacobian::<K, C>(|d| at(q0, &zero, &zero, &with_base(d, &zc)).value)
                .as_slice()
                .to_vec(),
            lin.p_base.as_slice().to_vec(),
        ),
        (
            "A_qdd",
            jacobian::<K, N>(|d| at(q0, &zero, d, &rest).acceleration)
                .as_slice()
                .to_vec(),
            lin.a_qdd.as_slice().to_vec(),
        ),
        (
            "A_qd",
            jacobian::<K, N>(|d| at(q0, d, &zero, &rest).acceleration)
                .as_slice()
                .to_vec(),
            lin.a_qd.as_slice().to_vec(),
        ),
        (
            "A_q",
            jacobian::<K, N>(|d| at(&(q0 + d), &zero, &zero, &rest).acceleration)
                .as_slice()
                .to_vec(),
            lin.a_q.as_slice().to_vec(),
        ),
        (
            "A_base",
            jacobian::<K, C>(|d| at(q0, &zero, &zero, &with_base(&zc, d)).acceleration)
                .as_slice()
                .to_vec(),
            lin.a_base.as_slice().to_vec(),
        ),
    ];
    assert!(
        (lin.value0 - out0.value).norm() < 1e-14 * (1.0 + out0.value.norm()),
        "value0 {} vs outputs {}",
        lin.value0,
        out0.value
    );
    // Central differences with h = 1e-6 of functions of size |v| ~ 0.3 m: rounding
    // eps |v| / h ~ 1e-10 |v| per entry and truncation h^2 |v'''| / 6 ~ 1e-13; the outputs are
    // linear in q'' and in the base, and even in q' about q' = 0, so those columns have
    // rounding only. 1e-8 (|matrix| + |value0|) admits an error of ~1e-8 of the matrix.
    let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    for (name, fd, lin) in &fd {
        let err = norm(&fd.iter().zip(lin).map(|(a, b)| a - b).collect::<Vec<_>>());
        let tol = 1e-8 * (norm(lin) + out0.value.norm());
        assert!(
            err < tol,
            "{}: {name}: |fd - lin| = {err:e} >= {tol:e}",
            M::NAME
        );
    }
    lin
}

/// What the outputs (head CG, then pivot P) must be, so the comparison is not of zeros: the
/// head CG moves with every coordinate, the pivot with the neck's (the first `neck`) only, and
/// a translation of the base translates both one to one.
fn content<const N: usize>(lin: &OutputLinearization<N, 3, 6>, neck: usize) {
    for j in 0..N {
        assert!(
            lin.a_qdd.fixed_view::<3, 1>(0, j).norm() > 1e-4,
            "head, coordinate {j}"
        );
        let pivot = lin.a_qdd.fixed_view::<3, 1>(3, j).norm();
        assert_eq!(pivot > 1e-4, j < neck, "pivot, coordinate {j}: {pivot}");
        assert_eq!(
            lin.a_qdd.column(j),
            lin.p_q.column(j),
            "the same Jacobian at q' = 0"
        );
    }
    let one = SMatrix::<f64, 3, 3>::identity();
    for rows in [0, 3] {
        assert!((lin.a_base.fixed_view::<3, 3>(rows, 0) - one).norm() < 1e-12);
        assert!((lin.p_base.fixed_view::<3, 3>(rows, 0) - one).norm() < 1e-12);
    }
}

#[test]
fn head_neck4_output_linearization_is_the_finite_difference_of_its_outputs() {
    let a = Assumptions::default();
    for case in [HelmetCase::Center, HelmetCase::Side] {
        let props = properties(case, &a).unwrap();
        let p = props.head_neck4(13.5, &a);
        let lin = check::<HeadNeck4, 4, 3, 6>(&p, &props.operating_point());
        content(&lin, 2);
    }
}

#[test]
fn head_neck6_output_linearization_is_the_finite_difference_of_its_outputs() {
    let a = Assumptions::default();
    for case in [HelmetCase::Center, HelmetCase::Side] {
        let props = properties(case, &a).unwrap();
        let p = props.head_neck6(13.5, &a);
        let lin = check::<HeadNeck6, 6, 3, 6>(&p, &props.operating_point6());
        content(&lin, 3);
    }
}
