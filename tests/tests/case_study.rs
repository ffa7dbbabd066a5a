//! The case study of the thesis (Sections III-IV) computed by the library and written to
//! docs/CASE_STUDY.md; this test regenerates the document and fails if the committed one
//! differs (`HEADNECK_BLESS=1 cargo test -p headneck-tests --test case_study` rewrites it).
//!
//! Every number comes from `thesis` (its `study` layer, the statics comparison and the helmet
//! study); the functions below only format them, one per section of the document. The prose of
//! the findings is formatted from the same results, and each of its qualitative words ("every",
//! "never", "near 1", ...) is asserted on them ([`claim`]), so a change in the library that
//! makes a sentence false fails this test instead of leaving the sentence behind. No table or
//! sentence prints a non-finite number ([`num`] refuses one).

use model::analysis::frf::linear_grid;
use thesis::case::Assumptions;
use thesis::data::{HelmetCase, TABLE7};
use thesis::helmet_study::{helmet_dynamics, HelmetDynamics, ModalPoint};
use thesis::oneeq::{format_printed, format_table, Entry, OneeqRow, ONEEQ_PI};
use thesis::statics::{ear_canal_sensitivity, reading_error, table7, Reading, Table7Comparison};
use thesis::study::{
    case_response, first_table7_row, oneeq_consistent_runs, oneeq_run, oneeq_runs, Axis,
    CaseResponse, HeadSpring, Inputs, ModelKind, OneeqRun, HEAD_BOBBING_FREQUENCY_HZ,
    RESPONSE_BAND_HZ, THESIS_MODAL_DAMPING_RATIO, UNFORCED_RELATIVE_POWER,
};
use thesis::units::{kg_m2_to_kg_cm2, m_to_cm, n_cm_to_n_m, n_m_to_n_cm};

/// Frequencies of the document's response table: 0.05 Hz steps over the response band.
const GRID_POINTS: usize = 491;

/// The ear-canal shifts (dx, dz) of the sensitivity table, cm.
const EAR_CANAL_SHIFTS_CM: [(f64, f64); 5] =
    [(0.0, 0.0), (-2.0, 0.0), (2.0, 0.0), (0.0, -2.0), (0.0, 2.0)];

/// The two ways ONEEQ's inputs are entered, in the document's order.
const ENTRIES: [Entry; 2] = [Entry::AsPrompted, Entry::Metres];

/// How ONEEQ's inputs were entered: the table's wording and the prose's.
fn entry_labels(e: Entry) -> (&'static str, &'static str) {
    match e {
        Entry::AsPrompted => ("as prompted (cm, kg cm^2)", "as prompted"),
        Entry::Metres => ("LH in m, IYYP in kg m^2", "in metres"),
    }
}

/// The value the thesis gives for the spring above which its runs showed "continuous negative
/// deflections" (Section IV, page text: "spring values above 210 N-cm/rad showed continuous
/// negative deflections"), N·cm/rad.
const THESIS_CONTINUOUS_NEGATIVE_N_CM: f64 = 210.0;

/// How far the head's vertical transmissibility may stray from 1 over the response band for
/// the document to say it "stays near 1".
const NEAR_ONE: f64 = 0.1;

/// How close (Hz) a theta_H peak must be to a natural frequency for the document to say it is
/// "at" that mode.
const AT_MODE_HZ: f64 = 0.25;

/// A frequency "near" the head-bobbing frequency is within this, Hz; one "not at" it is
/// farther than [`NOT_AT_BOBBING_HZ`].
const NEAR_BOBBING_HZ: f64 = 1.5;

/// See [`NEAR_BOBBING_HZ`], Hz.
const NOT_AT_BOBBING_HZ: f64 = 1.0;

/// The low modes of the neck: natural frequencies below this, Hz.
const LOW_MODE_HZ: f64 = 2.0;

/// A printed ONEEQ row "jumps" when its amplitude exceeds this many times the largest of its
/// neighbours'.
const JUMP_FACTOR: f64 = 10.0;

/// Fails the generator when a sentence of the document is false of the computed data.
#[track_caller]
fn claim(holds: bool, sentence: &str) {
    assert!(
        holds,
        "CASE_STUDY.md would claim what the data contradict: {sentence}"
    );
}

/// `v` with `decimals` decimals; a non-finite value fails the generator.
#[track_caller]
fn num(v: f64, decimals: usize) -> String {
    assert!(v.is_finite(), "a non-finite number ({v}) would be printed");
    format!("{v:.decimals$}")
}

/// `v` in scientific notation with `decimals` decimals; a non-finite value fails.
#[track_caller]
fn sci(v: f64, decimals: usize) -> String {
    assert!(v.is_finite(), "a non-finite number ({v}) would be printed");
    format!("{v:.decimals$e}")
}

/// The smallest and largest of `values` (at least one, every one finite).
#[track_caller]
fn min_max(values: impl IntoIterator<Item = f64>) -> (f64, f64) {
    let v: Vec<f64> = values.into_iter().collect();
    assert!(!v.is_empty(), "a range of no values");
    assert!(
        v.iter().all(|x| x.is_finite()),
        "a range of non-finite values: {v:?}"
    );
    v.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
            (lo.min(*x), hi.max(*x))
        })
}

/// The computed min-max of `values`, rounded as printed: `a-b`, `a to b` when `a` is
/// negative, or one number when both round alike.
#[track_caller]
fn range(values: impl IntoIterator<Item = f64>, decimals: usize) -> String {
    let (lo, hi) = min_max(values);
    let (a, b) = (num(lo, decimals), num(hi, decimals));
    if a == b {
        a
    } else if lo < 0.0 {
        format!("{a} to {b}")
    } else {
        format!("{a}-{b}")
    }
}

/// [`range`] in scientific notation (always `a to b`).
#[track_caller]
fn sci_range(values: impl IntoIterator<Item = f64>, decimals: usize) -> String {
    let (lo, hi) = min_max(values);
    format!("{} to {}", sci(lo, decimals), sci(hi, decimals))
}

/// "all 6 rows", "none of the 6 rows" or "3 of the 6 rows".
fn count_phrase(n: usize, total: usize, noun: &str) -> String {
    match n {
        0 => format!("none of the {total} {noun}"),
        n if n == total => format!("all {total} {noun}"),
        n => format!("{n} of the {total} {noun}"),
    }
}

/// The labels of `models` joined: "1-DOF, 4-DOF and 6-DOF".
fn and_list(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
}

fn render() -> String {
    let inputs = Inputs::default();
    let dynamics = all_dynamics(&inputs.assumptions);
    let responses = responses(&inputs);
    [
        header(),
        assumptions(&inputs.assumptions),
        combined(&inputs),
        statics(&inputs.assumptions),
        table7_family(&inputs.assumptions),
        ear_canal_bands(&inputs.assumptions),
        dynamics
            .iter()
            .map(|(m, d)| dynamics_table(*m, d))
            .collect(),
        dynamics_finding(&inputs, &dynamics),
        neck_spring_curve(&inputs.assumptions),
        response(&responses),
        response_finding(&inputs, &responses, &dynamics),
        oneeq(&inputs),
        oneeq_finding(&inputs),
    ]
    .concat()
}

fn header() -> String {
    "# The thesis's case study, recomputed\n\n<!-- Generated by tests/tests/case_study.rs from \
     the model library; do not edit by hand (HEADNECK_BLESS=1 cargo test -p headneck-tests \
     --test case_study). -->\n\n"
        .to_string()
}

fn assumptions(a: &Assumptions) -> String {
    format!(
        "## Assumptions (what the thesis leaves open)\n\n\
         - Ear-canal reference point of Table 6 in Table 5's frame: ({:.1}, {:.1}, {:.1}) cm \
         (1.0 cm behind and 2.5 cm below the head CG; see `Assumptions::ear_canal_cm`).\n\
         - Neck rod from O (C7-T1) to the A-OC pivot P; the neck mass at the projection of the \
         neck CG on it; neck inertia (Table 5) as `I^O`: {}.\n\
         - beta_thetaN = {} N m/rad, beta_phiN = {} N m/rad, beta_phiH = {} N m/rad, g = {} m/s^2.\n\
         - `I^P` is the combined head/helmet inertia about the combined CG.\n\n",
        a.ear_canal_cm[0],
        a.ear_canal_cm[1],
        a.ear_canal_cm[2],
        a.neck_inertia,
        a.beta_theta_n,
        a.beta_phi_n,
        a.beta_phi_h,
        a.gravity
    )
}

fn combined(inputs: &Inputs) -> String {
    let mut s = String::from(
        "## Combined head and helmet (Tables 5 and 6)\n\n| helmet | mass kg | CG x, y, z cm | \
         L_H cm | theta_H0 deg | phi_H0 deg | I_yy at CG kg cm^2 | I_yy at P kg cm^2 |\n\
         |---|---:|---|---:|---:|---:|---:|---:|\n",
    );
    for c in HelmetCase::ALL {
        let p = inputs.case_properties(c).unwrap();
        let cg = p.head_helmet.cg * 100.0;
        s.push_str(&format!(
            "| {} | {} | {}, {}, {} | {} | {} | {} | {} | {} |\n",
            c.name(),
            num(p.head_helmet.mass, 2),
            num(cg.x, 2),
            num(cg.y, 2),
            num(cg.z, 2),
            num(m_to_cm(p.len_h), 3),
            num(p.theta_h0.to_degrees(), 2),
            num(p.phi_h0.to_degrees(), 1),
            num(kg_m2_to_kg_cm2(p.head_helmet.inertia_cg[(1, 1)]), 1),
            num(kg_m2_to_kg_cm2(p.inertia_at_pivot[(1, 1)]), 1)
        ));
    }
    s
}

fn statics(a: &Assumptions) -> String {
    let rows = table7(a).unwrap();
    let mut s = String::from(
        "\n## Table 7: static spring constants\n\n| helmet | printed static N cm/rad | stated \
         condition | torque only | 4-DOF relative | L_H needed for the printed value cm |\n\
         |---|---:|---:|---:|---:|---:|\n",
    );
    for r in &rows {
        s.push_str(&table7_row(r));
    }
    s.push_str("\nRMS of ln(computed / printed) over the six rows, per reading:\n\n");
    for k in Reading::ALL {
        s.push_str(&format!("- {}: {}\n", k.describe(), rms_text(&rows, k)));
    }
    s.push_str(&statics_finding(&rows));
    s.push_str(&sensitivity(a));
    s
}

/// A reading's computed value in a row.
fn reading(r: &Table7Comparison, k: Reading) -> f64 {
    r.computed.iter().find(|x| x.0 == k).map(|x| x.1).unwrap()
}

/// The RMS of a reading, or why it has none: `reading_error` is infinite exactly where a
/// computed value is not positive (its logarithm is undefined), and the text says which.
fn rms_text(rows: &[Table7Comparison], k: Reading) -> String {
    let e = reading_error(rows, k);
    let bad: Vec<String> = rows
        .iter()
        .filter(|r| reading(r, k) <= 0.0)
        .map(|r| format!("{} ({})", r.case.name(), r.treatment))
        .collect();
    claim(
        e.is_finite() == bad.is_empty(),
        "an RMS is undefined exactly where a computed value is not positive",
    );
    if bad.is_empty() {
        return num(e, 3);
    }
    format!(
        "n/a (ln undefined: the computed value is not positive for {})",
        and_list(&bad)
    )
}

fn table7_row(r: &Table7Comparison) -> String {
    let v = |k: Reading| num(reading(r, k), 1);
    format!(
        "| {} ({}) | {} | {} | {} | {} | {} |\n",
        r.case.name(),
        r.treatment,
        num(r.printed_static, 1),
        v(Reading::Stated),
        v(Reading::TorqueOnly),
        v(Reading::FourDof),
        num(r.len_h_needed_cm, 3)
    )
}

/// The helmets in decreasing order of `value` (each once): "high > front > ...".
fn ordering(rows: &[Table7Comparison], value: impl Fn(&Table7Comparison) -> f64) -> String {
    let mut v: Vec<(f64, &str)> = Vec::new();
    for r in rows {
        if !v.iter().any(|(_, n)| *n == r.case.name()) {
            v.push((value(r), r.case.name()));
        }
    }
    v.sort_by(|a, b| b.0.total_cmp(&a.0));
    v.iter().map(|(_, n)| *n).collect::<Vec<_>>().join(" > ")
}

fn statics_finding(rows: &[Table7Comparison]) -> String {
    let misfit = 2f64.ln();
    claim(
        Reading::ALL
            .iter()
            .all(|k| reading_error(rows, *k) > misfit),
        "no reading reproduces Table 7 (every RMS above ln 2, or undefined)",
    );
    let stated = rows.iter().map(|r| reading(r, Reading::Stated));
    let sinc = rows.iter().map(|r| {
        let t = r.theta_h0_deg.to_radians();
        t.sin() / t
    });
    let (sinc_min, _) = min_max(sinc);
    claim(sinc_min > 0.99, "sin(theta)/theta ~ 1 for every helmet");
    let (printed, computed) = (
        ordering(rows, |r| r.printed_static),
        ordering(rows, |r| reading(r, Reading::Stated)),
    );
    claim(printed != computed, "the ordering is not reproduced");
    let moved = printed
        .split(" > ")
        .zip(computed.split(" > "))
        .filter(|(a, b)| a != b)
        .count();
    format!(
        "\n**Finding.** Table 7's static values do not reproduce under any of these readings \
         (every RMS is above ln 2 = {}, or undefined). The stated condition beta theta_H0 = m_H \
         L_H g sin theta_H0 gives m_H g L_H sin(theta_H0)/theta_H0, {} N cm/rad, within {}% of \
         m_H g L_H for every helmet (sin(theta)/theta >= {} for the angles the geometry gives); \
         the printed {} N cm/rad would need L_H of {} cm. The ordering is not reproduced \
         either (printed: {printed}; stated condition: {computed}; {} of the {} helmets change \
         place). {}\n\nSensitivity to the \
         ear-canal assumption (stated condition, N cm/rad):\n\n",
        num(misfit, 2),
        range(stated, 0),
        num((1.0 - sinc_min) * 100.0, 1),
        num(sinc_min, 3),
        range(rows.iter().map(|r| r.printed_static), 0),
        range(rows.iter().map(|r| r.len_h_needed_cm), 1),
        moved,
        printed.split(" > ").count(),
        four_dof_sentence(rows)
    )
}

/// The 4-DOF reading: how many rows it makes negative, and what it gives elsewhere.
fn four_dof_sentence(rows: &[Table7Comparison]) -> String {
    let v = |r: &Table7Comparison| reading(r, Reading::FourDof);
    let negative: Vec<String> = rows
        .iter()
        .filter(|r| v(r) < 0.0)
        .map(|r| format!("{} ({})", r.case.name(), r.treatment))
        .collect();
    let positive: Vec<f64> = rows.iter().map(v).filter(|x| *x > 0.0).collect();
    claim(
        !negative.is_empty(),
        "the 4-DOF condition is negative for some rows",
    );
    let rest = if positive.is_empty() {
        String::new()
    } else {
        format!(" For the others it gives {} N cm/rad.", range(positive, 0))
    };
    format!(
        "The 4-DOF condition on the relative angle theta_H0 - theta_N0 is negative for {}: {}. \
         For those, zero-neutral springs cannot hold the geometric posture.{rest}",
        count_phrase(negative.len(), rows.len(), "rows"),
        and_list(&negative)
    )
}

fn sensitivity(a: &Assumptions) -> String {
    let mut s = String::from("| shift (dx, dz) cm |");
    for c in HelmetCase::ALL {
        s.push_str(&format!(" {} |", c.name()));
    }
    s.push_str("\n|---|");
    s.push_str(&"---:|".repeat(HelmetCase::ALL.len()));
    s.push('\n');
    for ((dx, dz), row) in ear_canal_sensitivity(a, &EAR_CANAL_SHIFTS_CM).unwrap() {
        s.push_str(&format!("| ({}, {}) |", signed(dx), signed(dz)));
        for (_, b) in row {
            s.push_str(&format!(" {} |", num(b, 1)));
        }
        s.push('\n');
    }
    s
}

/// `+2`, `-2`, `+0`.
fn signed(v: f64) -> String {
    let t = num(v, 0);
    if v < 0.0 {
        t
    } else {
        format!("+{t}")
    }
}

/// Every model's study of every case, in [`ModelKind::ALL`]'s order.
type Dynamics = Vec<(ModelKind, Vec<HelmetDynamics>)>;

fn all_dynamics(a: &Assumptions) -> Dynamics {
    ModelKind::ALL
        .iter()
        .map(|m| {
            let d = HelmetCase::ALL
                .iter()
                .map(|c| helmet_dynamics(*c, *m, HEAD_BOBBING_FREQUENCY_HZ, a).unwrap())
                .collect();
            (*m, d)
        })
        .collect()
}

fn dynamics_table(model: ModelKind, cases: &[HelmetDynamics]) -> String {
    let mut s = format!(
        "\n## Dynamics, {} model (SI, Jacobian linearization, geometric operating point with \
         preloaded springs)\n\n| helmet | Table 7 beta N cm/rad | stable there? | stability \
         threshold N cm/rad | beta for 5 Hz head bobbing N cm/rad | natural frequencies there \
         Hz |\n|---|---:|---|---:|---:|---|\n",
        model.title()
    );
    for d in cases {
        s.push_str(&dynamics_row(d));
    }
    s
}

fn dynamics_row(d: &HelmetDynamics) -> String {
    let join = |v: Vec<String>| v.join(", ");
    let stable = |m: &ModalPoint| match m.unstable.first() {
        None => "yes".to_string(),
        Some(u) => format!("no ({})", u.dominant),
    };
    format!(
        "| {} | {} | {} | {} | {} | {} |\n",
        d.case.name(),
        join(
            d.at_table7
                .iter()
                .map(|m| num(n_m_to_n_cm(m.beta), 1))
                .collect()
        ),
        join(d.at_table7.iter().map(stable).collect()),
        num(n_m_to_n_cm(d.beta_min), 1),
        num(n_m_to_n_cm(d.at_target.beta), 1),
        join(
            d.at_target
                .frequencies_hz
                .iter()
                .map(|f| num(*f, 2))
                .collect()
        )
    )
}

/// `m_H g L_H cos theta_H0` of a case, N·m/rad.
fn gravitational_stiffness(inputs: &Inputs, c: HelmetCase) -> f64 {
    let p = inputs.case_properties(c).unwrap();
    p.head_helmet.mass * inputs.assumptions.gravity * p.len_h * p.theta_h0.cos()
}

fn dynamics_finding(inputs: &Inputs, dynamics: &Dynamics) -> String {
    let gravity: Vec<(HelmetCase, f64)> = HelmetCase::ALL
        .iter()
        .map(|c| (*c, gravitational_stiffness(inputs, *c)))
        .collect();
    let table7_beta = |c: HelmetCase| TABLE7.iter().filter(move |r| r.case == c);
    claim(
        gravity
            .iter()
            .all(|(c, g)| table7_beta(*c).all(|r| n_cm_to_n_m(r.dynamic_n_cm) < *g)),
        "every Table 7 spring constant is below the gravitational stiffness of its case",
    );
    let one_dof = &dynamics
        .iter()
        .find(|(m, _)| *m == ModelKind::OneDof)
        .unwrap()
        .1;
    claim(
        one_dof
            .iter()
            .zip(&gravity)
            .all(|(d, (_, g))| (d.beta_min - g).abs() < 1e-6 * g),
        "m_H g L_H cos theta_H0 is the 1-DOF stability threshold",
    );
    for (m, cases) in dynamics {
        let unstable = cases
            .iter()
            .all(|d| d.at_table7.iter().all(|p| !p.is_stable()));
        claim(
            unstable,
            &format!("unstable in every case in the {} model", m.label()),
        );
    }
    let dyn_n_cm = TABLE7.iter().map(|r| r.dynamic_n_cm);
    format!(
        "\n**Finding.** In consistent units every Table 7 spring constant ({} N cm/rad = {} N \
         m/rad) is below the gravitational stiffness m_H g L_H cos theta_H0 of the head ({} N \
         m/rad, the 1-DOF model's stability threshold): the upright posture is unstable at \
         every Table 7 value in every case, in each of the {} models ({}). A {bobbing} Hz \
         head-bobbing mode needs {}.\n\n",
        range(dyn_n_cm.clone(), 1),
        range(dyn_n_cm.map(n_cm_to_n_m), 2),
        range(gravity.iter().map(|g| g.1), 2),
        dynamics.len(),
        and_list(
            &dynamics
                .iter()
                .map(|(m, d)| threshold_phrase(*m, d))
                .collect::<Vec<_>>()
        ),
        and_list(
            &dynamics
                .iter()
                .map(|(m, d)| target_phrase(*m, d))
                .collect::<Vec<_>>()
        ),
        bobbing = num(HEAD_BOBBING_FREQUENCY_HZ, 0)
    )
}

/// "1-DOF: threshold 209-249 N cm/rad".
fn threshold_phrase(m: ModelKind, cases: &[HelmetDynamics]) -> String {
    let t = cases.iter().map(|d| n_m_to_n_cm(d.beta_min));
    format!(
        "{}: stability threshold {} N cm/rad",
        m.label(),
        range(t, 0)
    )
}

/// "3565-3833 N cm/rad in the 1-DOF model (22-25 times Table 7's values)".
fn target_phrase(m: ModelKind, cases: &[HelmetDynamics]) -> String {
    let beta = cases.iter().map(|d| n_m_to_n_cm(d.at_target.beta));
    let factors = cases.iter().flat_map(|d| {
        let target = d.at_target.beta;
        d.at_table7.iter().map(move |p| target / p.beta)
    });
    format!(
        "{} N cm/rad in the {} model ({} times Table 7's values)",
        range(beta, 0),
        m.label(),
        range(factors, 0)
    )
}

/// The document's frequency responses: 4-DOF, beta for 5 Hz, z excitation, every case.
fn responses(inputs: &Inputs) -> Vec<CaseResponse> {
    let grid = linear_grid(RESPONSE_BAND_HZ.0, RESPONSE_BAND_HZ.1, GRID_POINTS);
    let spring = HeadSpring::ForHeadBobbingAt(HEAD_BOBBING_FREQUENCY_HZ);
    let ratio = THESIS_MODAL_DAMPING_RATIO;
    HelmetCase::ALL
        .iter()
        .map(|c| {
            case_response(
                inputs,
                *c,
                ModelKind::FourDof,
                spring,
                ratio,
                Axis::Z,
                &grid,
            )
            .unwrap()
        })
        .collect()
}

fn response(responses: &[CaseResponse]) -> String {
    let mut s = format!(
        "## Frequency response with {}% modal damping (4-DOF, beta for 5 Hz, z excitation)\n\n\
         | helmet | peak of abs(theta_H / z'') Hz | its value rad/(m/s^2) | peak of abs(Im) Hz | \
         head z transmissibility peak | at Hz |\n|---|---:|---:|---:|---:|---:|\n",
        num(THESIS_MODAL_DAMPING_RATIO * 100.0, 0)
    );
    for r in responses {
        let mag = r.head_flexion_peak().unwrap();
        let imag = r.head_flexion_imaginary_peak().unwrap();
        let tr = r.transmissibility_peak().unwrap();
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} |\n",
            r.case.name(),
            num(mag.frequency_hz, 2),
            num(mag.value, 4),
            num(imag.frequency_hz, 2),
            num(tr.value, 3),
            num(tr.frequency_hz, 2)
        ));
    }
    s
}

/// The 4-DOF natural frequencies (Hz) of a case at the response's spring.
fn four_dof_modes(dynamics: &Dynamics, c: HelmetCase) -> &[f64] {
    let cases = &dynamics
        .iter()
        .find(|(m, _)| *m == ModelKind::FourDof)
        .unwrap()
        .1;
    &cases
        .iter()
        .find(|d| d.case == c)
        .unwrap()
        .at_target
        .frequencies_hz
}

/// The distance (Hz) from each theta_H peak to the nearest natural frequency, claiming that
/// it is one of the low modes and not the head-bobbing mode.
fn peak_distances(responses: &[CaseResponse], dynamics: &Dynamics) -> Vec<f64> {
    responses
        .iter()
        .map(|r| {
            let f = r.head_flexion_peak().unwrap().frequency_hz;
            let modes = four_dof_modes(dynamics, r.case);
            let near = modes
                .iter()
                .copied()
                .min_by(|a, b| (a - f).abs().total_cmp(&(b - f).abs()));
            let near = near.unwrap();
            claim(
                near < LOW_MODE_HZ && (near - f).abs() < AT_MODE_HZ,
                &format!("the {} theta_H peak is at a low neck mode", r.case.name()),
            );
            claim(
                (f - HEAD_BOBBING_FREQUENCY_HZ).abs() > NOT_AT_BOBBING_HZ,
                "the theta_H peak is not at the head-bobbing mode",
            );
            (near - f).abs()
        })
        .collect()
}

fn response_finding(inputs: &Inputs, responses: &[CaseResponse], dynamics: &Dynamics) -> String {
    let distances = peak_distances(responses, dynamics);
    let low = responses.iter().flat_map(|r| {
        let modes = four_dof_modes(dynamics, r.case);
        modes
            .iter()
            .copied()
            .filter(|f| *f < LOW_MODE_HZ)
            .collect::<Vec<_>>()
    });
    let magnitudes = responses
        .iter()
        .flat_map(|r| r.head_transmissibility.iter().map(|t| t.norm()));
    let (lo, hi) = min_max(magnitudes.clone());
    claim(
        (1.0 - lo).max(hi - 1.0) < NEAR_ONE,
        "the head's vertical transmissibility stays near 1",
    );
    format!(
        "\n**Finding.** Under base z excitation the head's theta_H response peaks at {} Hz, at \
         the low modes of the neck (the 4-DOF modes below {} Hz are at {} Hz with the assumed \
         beta_thetaN = {} N m/rad; every peak is within {} Hz of one), not at the {bobbing} \
         Hz head-bobbing mode. {} {} The head's \
         vertical transmissibility stays near 1 ({} over the band in every case): the head \
         rides on the base. The thesis's {bobbing} Hz z-axis peak is therefore not what this model, \
         with these data, predicts for theta_H (see the ONEEQ section for what the thesis's \
         program did produce).\n\n",
        range(
            responses
                .iter()
                .map(|r| r.head_flexion_peak().unwrap().frequency_hz),
            2
        ),
        num(LOW_MODE_HZ, 0),
        range(low, 2),
        num(inputs.assumptions.beta_theta_n, 0),
        num(min_max(distances).1, 2),
        angles_sentence(inputs),
        coupling_sentence(inputs, responses),
        range(magnitudes, 2),
        bobbing = num(HEAD_BOBBING_FREQUENCY_HZ, 0)
    )
}

/// The head's and the neck's angles, and which cases have the CG behind the pivot.
fn angles_sentence(inputs: &Inputs) -> String {
    let props: Vec<_> = HelmetCase::ALL
        .iter()
        .map(|c| inputs.case_properties(*c).unwrap())
        .collect();
    let theta = props.iter().map(|p| p.theta_h0.to_degrees());
    let sin = props.iter().map(|p| p.theta_h0.sin().abs());
    let (neck_lo, neck_hi) = min_max(props.iter().map(|p| p.theta_n0.to_degrees()));
    claim(
        neck_hi - neck_lo < 1e-9,
        "the neck leans the same angle in every case",
    );
    let behind: Vec<String> = props
        .iter()
        .filter(|p| p.theta_h0 < 0.0)
        .map(|p| {
            let dx = p.head_helmet.cg.x - p.pivot.x;
            claim(dx < 0.0, "theta_H0 < 0 puts the CG behind the pivot");
            format!(
                "the {} helmet's CG {} cm behind it",
                p.case.name(),
                num(-m_to_cm(dx), 3)
            )
        })
        .collect();
    let behind = match behind.len() {
        0 => "Every case has its combined CG ahead of the pivot.".to_string(),
        n => format!(
            "{} of the {} cases {} its combined CG behind the pivot P (theta_H0 < 0): {}.",
            n,
            props.len(),
            if n == 1 { "has" } else { "have" },
            and_list(&behind)
        ),
    };
    format!(
        "The geometry gives theta_H0 = {} degrees (|sin theta_H0| = {}), while the neck leans \
         {} degrees in every case. {behind}",
        range(theta, 2),
        range(sin, 3),
        num(neck_hi, 1)
    )
}

/// How z reaches theta_H: in the 1-DOF model only through sin theta_H0 (its z response is
/// tan theta_H0 times its x response at every frequency, x coupling through cos theta_H0); in
/// the 4-DOF model through the neck as well (its peaks hardly follow sin theta_H0).
fn coupling_sentence(inputs: &Inputs, four_dof: &[CaseResponse]) -> String {
    let grid = linear_grid(RESPONSE_BAND_HZ.0, RESPONSE_BAND_HZ.1, GRID_POINTS);
    let spring = HeadSpring::ForHeadBobbingAt(HEAD_BOBBING_FREQUENCY_HZ);
    let ratio = THESIS_MODAL_DAMPING_RATIO;
    for c in HelmetCase::ALL {
        let tan = inputs.case_properties(c).unwrap().theta_h0.tan().abs();
        let h = |axis| {
            let r = case_response(inputs, c, ModelKind::OneDof, spring, ratio, axis, &grid);
            r.unwrap().head_flexion_response().to_vec()
        };
        let (z, x) = (h(Axis::Z), h(Axis::X));
        claim(
            z.iter()
                .zip(&x)
                .all(|(z, x)| (z.norm() - tan * x.norm()).abs() <= 1e-9 * x.norm()),
            "in the 1-DOF model z reaches theta_H only through sin theta_H0",
        );
    }
    let sin: Vec<f64> = four_dof
        .iter()
        .map(|r| inputs.case_properties(r.case).unwrap().theta_h0.sin().abs())
        .collect();
    let peaks: Vec<f64> = four_dof
        .iter()
        .map(|r| r.head_flexion_peak().unwrap().value)
        .collect();
    let spread = |v: &[f64]| {
        let (lo, hi) = min_max(v.iter().copied());
        hi / lo
    };
    claim(
        spread(&peaks) < 2.0 && spread(&sin) > 10.0,
        "the 4-DOF theta_H peaks do not follow sin theta_H0",
    );
    format!(
        "In the 1-DOF model z reaches theta_H only through sin theta_H0 (its theta_H response \
         to z is tan theta_H0 times that to x at every frequency, in every case); in the 4-DOF \
         model it also reaches it through the neck: its peaks ({} rad/(m/s^2)) vary by a factor \
         of {} across the cases while |sin theta_H0| varies by a factor of {}.",
        range(peaks.iter().copied(), 4),
        num(spread(&peaks), 1),
        num(spread(&sin), 0)
    )
}

fn oneeq(inputs: &Inputs) -> String {
    let mut s = String::from(
        "## ONEEQ.FOR reproduced (its own unit mix)\n\nThe spectral step is emulated as \
         `docs/FTFREQ.md` describes IMSL FTFREQ (a lag-window estimate with FCOUNT = 50 lags and \
         the 0.23/0.54/0.23 smoothing, `thesis::ftfreq`), and the program's print loop is \
         reproduced quantity for quantity (`thesis::oneeq::printed`): FREQ(I), XSPECT(I+FCOUNT), \
         AMPHAS(I), PHASANG = 360 AMPHAS(I+FCOUNT) and COHER(I). XSPECT(I+FCOUNT) is the \
         quadrature spectrum of the line 0.5 Hz below FREQ(I) (the cospectrum at the Nyquist \
         line for I = 1): the thesis's 'imaginary' column. The last column is an option kept \
         for comparison, clearly not what ONEEQ printed: the imaginary part of the periodogram \
         transfer estimate H = Sxy/Sxx.\n\n| Table 7 row | beta N cm/rad | entry | \
         A22 - B22/omega^2 root Hz | DENOM changes sign for f in Hz | printed: largest \
         \\|XSPECT(I+FCOUNT)\\| at FREQ Hz | printed: largest AMPHAS(I) at FREQ Hz | printed \
         COHER | periodogram option: largest Im H on a forced bin at Hz |\n\
         |---|---:|---|---:|---|---:|---:|---|---:|\n",
    );
    let runs = oneeq_runs(inputs, &ENTRIES).unwrap();
    for run in &runs {
        s.push_str(&oneeq_row(run));
        claim_no_unmarked_jump(run);
    }
    let center = first_table7_row(HelmetCase::Center).unwrap();
    let mass = inputs.helmet(HelmetCase::Center).mass_kg;
    for entry in ENTRIES {
        let (_, entered) = entry_labels(entry);
        let run = oneeq_run(inputs, center, entry).unwrap();
        s.push_str(&format!(
            "\nWhat ONEEQ printed (FTFREQ emulated), center {mass} kg helmet, BTHETH = {}, \
             entered {entered}:\n\n```text\n{}```\n",
            center.dynamic_n_cm,
            format_printed(&run.printed)
        ));
        s.push_str(&format!(
            "\nPeriodogram option (a transfer estimate H = Sxy/Sxx of one unsmoothed segment; \
             not what ONEEQ printed), center {mass} kg helmet, BTHETH = {}, entered \
             {entered}:\n\n```text\n{}```\n",
            center.dynamic_n_cm,
            marked_table(&run)
        ));
    }
    s.push_str(&unforced_note(&runs));
    s
}

/// Why each unforced bin of any run has no forcing, each reason checked on the run's data.
fn unforced_note(runs: &[OneeqRun]) -> String {
    let mut reasons: Vec<(f64, String)> = Vec::new();
    for run in runs {
        let unforced = run.unforced_rows().unwrap();
        for (row, _) in run.rows.iter().zip(unforced).filter(|(_, u)| *u) {
            let f = row.frequency;
            if !reasons.iter().any(|(g, _)| *g == f) {
                reasons.push((f, unforced_reason(run, f)));
            }
        }
    }
    reasons.sort_by(|a, b| a.0.total_cmp(&b.0));
    let list: Vec<String> = reasons.into_iter().map(|(_, r)| r).collect();
    format!(
        "\n`<- unforced` marks a bin at which the forcing QUAD has no power (below {} of its \
         largest), in any run: {}. There the printed QUAD2/QUAD is a quotient of round-off, \
         not a response.\n",
        sci(UNFORCED_RELATIVE_POWER, 0),
        and_list(&list)
    )
}

/// Why the forcing of `run` has no power at bin `f` (Hz); fails if none of the known reasons
/// holds.
fn unforced_reason(run: &OneeqRun, f: f64) -> String {
    let t = &run.time;
    let record_s = t.time.len() as f64 * (t.time[1] - t.time[0]);
    let nyquist = 0.5 / (t.time[1] - t.time[0]);
    if f == 0.0 {
        return "DC (the mean is removed)".into();
    }
    if (f - nyquist).abs() < 1e-9 {
        let w = 2.0 * ONEEQ_PI * f;
        let (_, largest) = min_max(t.time.iter().map(|s| (w * s).sin().abs()));
        claim(
            largest < 1e-3,
            "the Nyquist forcing is sampled at its zeros",
        );
        return format!(
            "{} Hz, the Nyquist frequency of the {} s steps, at which the {} Hz forcing \
             sin(OMG TIME) is sampled at its zeros (|sin| at most {})",
            num(f, 1),
            num(t.time[1] - t.time[0], 2),
            num(f, 1),
            sci(largest, 0)
        );
    }
    let whole = t.frequencies.iter().all(|g| {
        let cycles = g * record_s;
        (cycles - cycles.round()).abs() < 1e-9
    });
    claim(
        whole && !t.frequencies.contains(&f),
        &format!("the unforced bin at {f} Hz is no excitation frequency"),
    );
    format!(
        "{} Hz (no excitation frequency: the sweep starts at {} Hz, and the {} s record holds \
         whole cycles of every excitation frequency)",
        num(f, 1),
        num(t.frequencies[0], 1),
        num(record_s, 0)
    )
}

/// ONEEQ's printed table with every unforced row marked; a non-finite value fails.
fn marked_table(run: &OneeqRun) -> String {
    let finite = |r: &OneeqRow| {
        [
            r.frequency,
            r.transfer.re,
            r.transfer.im,
            r.amplitude,
            r.phase_deg,
            r.coherence,
        ]
        .iter()
        .all(|v| v.is_finite())
    };
    assert!(
        run.rows.iter().all(finite),
        "a non-finite number in ONEEQ's table"
    );
    let unforced = run.unforced_rows().unwrap();
    let table = format_table(&run.rows);
    let mut lines = table.lines();
    let mut s = format!("{}\n", lines.next().unwrap());
    for (line, u) in lines.zip(&unforced) {
        let mark = if *u { "  <- unforced" } else { "" };
        s.push_str(&format!("{line}{mark}\n"));
    }
    s
}

/// Every printed row whose amplitude jumps above its neighbours' is an unforced one.
fn claim_no_unmarked_jump(run: &OneeqRun) {
    let unforced = run.unforced_rows().unwrap();
    let amp: Vec<f64> = run.rows.iter().map(|r| r.amplitude).collect();
    for k in 0..amp.len() {
        let neighbours = [k.checked_sub(1), Some(k + 1)];
        let (_, largest) = min_max(
            neighbours
                .iter()
                .flatten()
                .filter_map(|i| amp.get(*i).copied()),
        );
        if amp[k] > JUMP_FACTOR * largest {
            claim(
                unforced[k],
                &format!(
                    "the jump of ONEEQ's {} ({}) row at {} Hz is marked",
                    run.row.case.name(),
                    run.row.treatment,
                    run.rows[k].frequency
                ),
            );
        }
    }
}

fn oneeq_row(run: &OneeqRun) -> String {
    let (entry, _) = entry_labels(run.entry);
    let band = run.sign_change_band().map_or("never".into(), |(a, b)| {
        format!("{}-{}", num(a, 1), num(b, 1))
    });
    let root = run
        .formula_resonance_hz()
        .map_or("none (B22 < 0)".to_string(), |f| num(f, 2));
    let peak = run
        .forced_imaginary_peak()
        .unwrap()
        .map_or("-".to_string(), |(f, _)| num(f, 1));
    let xspect = run
        .printed
        .largest_xspect()
        .map_or("-".to_string(), |(f, _)| num(f, 1));
    let amphas = run
        .printed
        .largest_amphas()
        .map_or("-".to_string(), |(f, _)| num(f, 1));
    let coher = run.printed.lines.iter().map(|l| l.coher);
    let (lo, hi) = min_max(coher);
    let coher = format!("{}-{}", num(lo, 3), num(hi, 3));
    let row = &run.row;
    format!(
        "| {} ({}) | {} | {entry} | {root} | {band} | {xspect} | {amphas} | {coher} | {peak} |\n",
        row.case.name(),
        row.treatment,
        num(row.dynamic_n_cm, 1)
    )
}

/// The runs of one entry.
fn runs_of(runs: &[OneeqRun], e: Entry) -> Vec<&OneeqRun> {
    runs.iter().filter(|r| r.entry == e).collect()
}

fn oneeq_finding(inputs: &Inputs) -> String {
    let runs = oneeq_runs(inputs, &ENTRIES).unwrap();
    claim(
        runs.iter()
            .all(|r| r.b22() < 0.0 && r.formula_resonance_hz().is_none()),
        "B22 is negative in every run, so A22 - B22/OMG^2 never vanishes",
    );
    format!(
        "\n**Finding.** ONEEQ's response `RESPN = C2 / DENOM` has no resonance of its own at \
         Table 7's spring constants: `B22 = BTHETH - 981 MH LH cos THETH0` is negative in \
         {}, so `A22 - B22/OMG^2` never vanishes. {} {} {} {}\n",
        count_phrase(runs.len(), runs.len(), "runs (every row, both entries)"),
        prompted_sentence(
            &runs_of(&runs, Entry::AsPrompted),
            &runs_of(&runs, Entry::Metres)
        ),
        metres_sentence(inputs, &runs_of(&runs, Entry::Metres)),
        consistent_sentence(inputs, &runs_of(&runs, Entry::Metres)),
        coherence_sentence(&runs)
    )
}

/// The runs entered as prompted: B22, how small the response is, where its Im peaks.
fn prompted_sentence(runs: &[&OneeqRun], metres: &[&OneeqRun]) -> String {
    claim(
        runs.iter().all(|r| r.sign_change_band().is_none()),
        "as prompted, DENOM never changes sign",
    );
    let peaks: Vec<f64> = runs
        .iter()
        .map(|r| r.forced_imaginary_peak().unwrap().unwrap().0)
        .collect();
    claim(
        peaks
            .iter()
            .all(|f| (f - HEAD_BOBBING_FREQUENCY_HZ).abs() > NOT_AT_BOBBING_HZ),
        "as prompted there is no 5 Hz peak",
    );
    let (small, large) = (largest_forced(runs), largest_forced(metres));
    claim(small < 1e-3 * large, "as prompted the response is small");
    format!(
        "Entered as prompted (cm, kg cm^2) the mix of N cm with kg cm^2/s^2 makes B22 {} and \
         DENOM never changes sign: the response is small (amplitudes at most {} on the forced \
         bins, against up to {} entered in metres) with its largest |Im H| at {} Hz, no {} Hz \
         peak.",
        sci_range(runs.iter().map(|r| r.b22()), 1),
        sci(small, 1),
        sci(large, 1),
        range(peaks, 1),
        num(HEAD_BOBBING_FREQUENCY_HZ, 0)
    )
}

/// The largest printed amplitude on a forced bin of any of `runs`.
fn largest_forced(runs: &[&OneeqRun]) -> f64 {
    let amplitudes = runs.iter().flat_map(|r| {
        let u = r.unforced_rows().unwrap();
        r.rows
            .iter()
            .zip(u)
            .filter(|(_, u)| !u)
            .map(|(x, _)| x.amplitude)
            .collect::<Vec<_>>()
    });
    min_max(amplitudes).1
}

/// The runs entered in metres: where B22 changes sign and the band where DENOM does.
fn metres_sentence(inputs: &Inputs, runs: &[&OneeqRun]) -> String {
    let first = runs[0].time.frequencies[0];
    let (tops, edges) = metres_bands(runs, first);
    let zero = |c: HelmetCase| n_m_to_n_cm(gravitational_stiffness(inputs, c));
    let zeros = HelmetCase::ALL.iter().map(|c| zero(*c));
    let center = zero(HelmetCase::Center);
    claim(
        (center - THESIS_CONTINUOUS_NEGATIVE_N_CM).abs() < 5.0,
        "B22 changes sign near the thesis's 210 N cm/rad (center helmet)",
    );
    let (_, off) = min_max(tops.iter().map(|t| (t - HEAD_BOBBING_FREQUENCY_HZ).abs()));
    claim(
        off <= NEAR_BOBBING_HZ,
        "the edge is near 5 Hz for every case",
    );
    format!(
        "Entered in metres (LH in m, IYYP in kg m^2, BTHETH in N cm/rad, for which `981 MH LH` \
         is in N cm), B22 changes sign at 981 MH LH cos THETH0 = {} N cm/rad ({} for the center \
         helmet, next to the {} N cm/rad above which the thesis reports 'continuous negative \
         deflections'), and for Table 7's values the time-varying term `ZDENOM` drives DENOM \
         through zero at every excitation frequency from {} Hz up to {} Hz, where the response \
         is singular, and at none above (in closed form |A22 - B22/OMG^2| < |ZDENOM|'s \
         amplitude up to {} Hz). That edge lies within {} Hz of {} Hz for every case. {}",
        range(zeros, 0),
        num(center, 0),
        num(THESIS_CONTINUOUS_NEGATIVE_N_CM, 0),
        num(first, 1),
        range(tops.iter().copied(), 1),
        range(edges, 2),
        num(off, 1),
        num(HEAD_BOBBING_FREQUENCY_HZ, 0),
        origin_sentence(runs)
    )
}

/// The "candidate origin of the 5 Hz peak" re-tested against what the program printed: where
/// the largest printed quantities fall in the metres runs.
fn origin_sentence(runs: &[&OneeqRun]) -> String {
    let xs: Vec<f64> = runs
        .iter()
        .map(|r| r.printed.largest_xspect().unwrap().0)
        .collect();
    let am: Vec<f64> = runs
        .iter()
        .map(|r| r.printed.largest_amphas().unwrap().0)
        .collect();
    let near = |f: &f64| (f - HEAD_BOBBING_FREQUENCY_HZ).abs() <= NOT_AT_BOBBING_HZ;
    claim(
        !xs.iter().any(near) && !am.iter().any(near),
        "no metres run prints its largest XSPECT or AMPHAS near 5 Hz",
    );
    format!(
        "Whether that edge is the origin of the thesis's 'single resonant peak near 5 Hz' was \
         re-tested against what the program printed (FTFREQ emulated, print loop as listed): in \
         every metres run the largest printed |XSPECT(I+FCOUNT)| falls at FREQ = {} Hz and the \
         largest AMPHAS(I) at {} Hz, none within {} Hz of {} Hz. So the explanation is **not \
         supported** by the emulated output: what is supported is only that, entered in metres, \
         the response is singular at every excitation frequency up to an edge near 5 Hz; the \
         printed columns show no peak there.",
        range(xs, 1),
        range(am, 1),
        num(NOT_AT_BOBBING_HZ, 1),
        num(HEAD_BOBBING_FREQUENCY_HZ, 0)
    )
}

/// The top of each metres run's sign-change band (claimed to start at the sweep's first
/// frequency and be contiguous) and its closed-form edge (claimed to bound it).
fn metres_bands(runs: &[&OneeqRun], first: f64) -> (Vec<f64>, Vec<f64>) {
    runs.iter()
        .map(|r| {
            let (lo, hi) = r.sign_change_band().unwrap();
            let t = &r.time;
            let inside = t.frequencies.iter().zip(&t.denominator_changes_sign);
            claim(
                lo == first && inside.clone().all(|(f, c)| *c == (*f <= hi)),
                "DENOM changes sign at every frequency up to the edge and at none above",
            );
            let (_, edge) = r.singular_band_hz().unwrap();
            claim(
                hi <= edge && edge - hi < 1.0,
                "the closed-form edge bounds the sampled band",
            );
            (hi, edge)
        })
        .unzip()
}

/// The consistent entry: where the same formula puts the edge.
fn consistent_sentence(inputs: &Inputs, metres: &[&OneeqRun]) -> String {
    let runs = oneeq_consistent_runs(inputs).unwrap();
    let first = runs[0].time.frequencies[0];
    let edges: Vec<f64> = runs
        .iter()
        .map(|r| r.singular_band_hz().unwrap().1)
        .collect();
    claim(
        runs.iter().all(|r| r.sign_change_band().is_none()) && edges.iter().all(|e| *e < first),
        "in consistent units DENOM changes sign at no frequency of the sweep",
    );
    let ratios = metres
        .iter()
        .zip(&edges)
        .map(|(m, e)| m.singular_band_hz().unwrap().1 / e);
    format!(
        "In consistent units (LH in cm, IYYP in kg cm^2 and BTHETH in kg cm^2/s^2 per rad, 100 \
         times its N cm/rad value: `thesis::study::consistent_inputs`) the same formula places \
         the edge at {} Hz, {} times lower and below the sweep's {} Hz start: the program's \
         time loop on these inputs finds DENOM changing sign at no frequency of the sweep, so \
         there is no singular band at all.",
        range(edges.iter().copied(), 2),
        range(ratios, 0),
        num(first, 1)
    )
}

/// What the printed COHER is under the emulated FTFREQ, against the periodogram option.
fn coherence_sentence(runs: &[OneeqRun]) -> String {
    let deviation = runs
        .iter()
        .flat_map(|r| r.rows.iter().map(|x| (x.coherence - 1.0).abs()));
    let (_, deviation) = min_max(deviation);
    claim(
        deviation < 1e-9,
        "the periodogram's coherence is 1 in every row",
    );
    let coher: Vec<f64> = runs
        .iter()
        .flat_map(|r| r.printed.lines.iter().map(|l| l.coher))
        .collect();
    let ones = coher.iter().filter(|c| **c == 1.0).count();
    let (lo, _) = min_max(coher.iter().copied());
    claim(
        lo < 0.5 && ones > 0 && ones < coher.len(),
        "the emulated COHER is not identically 1",
    );
    let clamped = runs.iter().filter(|r| r.printed.response_ier == 68).count();
    claim(
        runs.iter().all(|r| {
            let f = &r.printed.ftfreq;
            f.ps_x.iter().chain(&f.ps_y).all(|p| *p > 0.0)
        }),
        "no power spectrum estimate is zero, so every COHER of 1 is a clamped estimate",
    );
    format!(
        "The printed COHER of the emulated FTFREQ is not identically 1: it ranges from {} to 1 \
         over the {} printed lines of the {} runs, and is exactly 1 on {} of them, where FTFREQ \
         clamped an estimate above 1 (IER = 68 in {} of the {} runs; no power spectrum estimate \
         is zero). Only the periodogram option's \
         coherence is 1 in every row (within {}), by construction for a single unsmoothed \
         segment. With so few degrees of freedom the smoothed estimate carries little \
         information either way.",
        num(lo, 3),
        coher.len(),
        runs.len(),
        ones,
        clamped,
        runs.len(),
        sci(deviation.max(f64::EPSILON), 0)
    )
}

#[test]
fn case_study_document_is_current() {
    let text = render();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/CASE_STUDY.md");
    if std::env::var_os("HEADNECK_BLESS").is_some() {
        std::fs::write(path, &text).unwrap();
    }
    let on_disk = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        on_disk == text,
        "docs/CASE_STUDY.md is out of date: run HEADNECK_BLESS=1 cargo test -p headneck-tests --test case_study"
    );
}

/// The README's summary of the case study quotes numbers of the generated document; each
/// range or decimal it quotes must be one the document computes, so the README cannot keep a
/// number the library no longer gives.
#[test]
fn readme_summary_quotes_the_document() {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../README.md"))
        .expect("README.md is readable");
    let start = readme
        .find("generated from the library by a test. In short:")
        .expect("the README summarises the case study");
    let end = start
        + readme[start..]
            .find("Each number above")
            .expect("the summary ends with its provenance sentence");
    let summary = &readme[start..end];
    let document = render();
    let quoted: Vec<&str> = summary
        .split(|c: char| c.is_whitespace() || "(),;:".contains(c))
        .map(|t| t.trim_end_matches(['.', ',']))
        .filter(|t| t.chars().next().is_some_and(|c| c.is_ascii_digit()))
        .filter(|t| t.contains('-') || t.contains('.'))
        .collect();
    assert!(
        quoted.len() >= 10,
        "the scan found the summary's figures: {quoted:?}"
    );
    for q in quoted {
        assert!(
            document.contains(q),
            "README quotes `{q}`, which docs/CASE_STUDY.md does not compute"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Issue #11, items 4-6: Table 7's reading family, the ear-canal bands, the neck-spring curve.

/// Table 7 against the documented family of readings (`thesis::statics::family`).
fn table7_family(a: &Assumptions) -> String {
    use thesis::statics::family::{all, table7_family_search};
    let fits = table7_family_search(a).unwrap();
    let finite = fits.iter().filter(|f| f.rms.is_finite()).count();
    let mut s = format!(
        "\n### Table 7: a family of readings searched\n\nEvery reading beta = m g d f(theta) x slip \
         of the family `thesis::statics::family` was fitted to the six printed static values: \
         mass (head, helmet, combined) x centre of gravity (head, helmet, combined) x pivot (P, \
         the C7-T1 origin O, the assumed ear canal) x angle factor (sin(theta)/theta, \
         sin(theta), cos(theta), 1) x unit slip (none, g left out, /100, x100), {} readings, \
         {} of them positive for every row. The best, by RMS of ln(computed / printed):\n\n\
         | reading | RMS | center | heavy | center | front | high | side |\n\
         |---|---:|---:|---:|---:|---:|---:|---:|\n",
        all().len(),
        finite
    );
    s.push_str(&format!(
        "| printed | - | {} |\n",
        TABLE7
            .iter()
            .map(|r| num(r.static_n_cm, 1))
            .collect::<Vec<_>>()
            .join(" | ")
    ));
    for f in fits.iter().take(8) {
        s.push_str(&format!(
            "| {} | {} | {} |\n",
            f.reading.describe(),
            num(f.rms, 3),
            f.values
                .iter()
                .map(|v| num(*v, 1))
                .collect::<Vec<_>>()
                .join(" | ")
        ));
    }
    let best = &fits[0];
    let helmet_only = fits
        .iter()
        .take_while(|f| f.reading.mass == thesis::statics::family::Mass::Helmet)
        .count();
    let within = |r: f64| fits.iter().filter(|f| f.rms < r).count();
    claim(best.rms.is_finite(), "the search has a best reading");
    let verdict = if best.rms < 0.05 {
        format!(
            "The best reading, {}, reproduces the printed values to an RMS of {} (about {}%).",
            best.reading.describe(),
            num(best.rms, 3),
            num(100.0 * (best.rms.exp() - 1.0), 0)
        )
    } else {
        format!(
            "No reading of this family reproduces the printed values: the best, {}, is off by an \
             RMS of {} in ln (a factor {} typical), {} readings are within ln 1.25 = 0.223 and {} \
             within ln 2 = 0.693.",
            best.reading.describe(),
            num(best.rms, 3),
            num(best.rms.exp(), 2),
            within(1.25f64.ln()),
            within(2f64.ln())
        )
    };
    s.push_str(&format!(
        "\n{verdict} The {helmet_only} best readings all take the helmet's mass alone, not the \
         combined mass the stated condition names. This concludes only about the family searched; it depends on the ear-canal \
         assumption through every CG except the helmet's own offset from the ear canal.\n"
    ));
    s
}

/// The assumptions with the ear canal moved by (dx, dz) cm.
fn shifted(a: &Assumptions, dx: f64, dz: f64) -> Assumptions {
    let mut b = *a;
    b.ear_canal_cm[0] += dx;
    b.ear_canal_cm[2] += dz;
    b
}

/// The ear-canal placements of the bands: every (dx, dz) of -2..2 cm in 1 cm steps.
fn placements() -> Vec<(f64, f64)> {
    let steps = [-2.0, -1.0, 0.0, 1.0, 2.0];
    steps
        .iter()
        .flat_map(|dx| steps.iter().map(move |dz| (*dx, *dz)))
        .collect()
}

/// Key figures as bands over the ear-canal placements, and the default checked against
/// Section V's qualitative statements.
fn ear_canal_bands(a: &Assumptions) -> String {
    use thesis::case::properties;
    use thesis::helmet_study::{beta_for_frequency, stability_threshold};
    let places = placements();
    // (case, figure) -> values over placements.
    let grid = linear_grid(RESPONSE_BAND_HZ.0, RESPONSE_BAND_HZ.1, GRID_POINTS);
    let mut bands: Vec<(HelmetCase, [Vec<f64>; 6])> = HelmetCase::ALL
        .iter()
        .map(|c| (*c, Default::default()))
        .collect();
    let mut section_v = Vec::new();
    for &(dx, dz) in &places {
        let b = shifted(a, dx, dz);
        let shifted_inputs = Inputs {
            assumptions: b,
            ..Inputs::default()
        };
        let mut at = std::collections::HashMap::new();
        for (c, figs) in bands.iter_mut() {
            let p = properties(*c, &b).unwrap();
            figs[0].push(m_to_cm(p.len_h));
            figs[1].push(p.theta_h0.to_degrees());
            figs[2].push(Reading::Stated.beta_n_cm(&p, b.gravity));
            figs[3].push(n_m_to_n_cm(
                stability_threshold(&p, ModelKind::OneDof, &b).unwrap(),
            ));
            figs[4].push(n_m_to_n_cm(
                beta_for_frequency(&p, ModelKind::FourDof, HEAD_BOBBING_FREQUENCY_HZ, &b)
                    .unwrap()
                    .beta,
            ));
            let r = case_response(
                &shifted_inputs,
                *c,
                ModelKind::FourDof,
                HeadSpring::ForHeadBobbingAt(HEAD_BOBBING_FREQUENCY_HZ),
                THESIS_MODAL_DAMPING_RATIO,
                Axis::Z,
                &grid,
            )
            .unwrap();
            figs[5].push(r.head_flexion_peak().unwrap().frequency_hz);
            at.insert(*c, p);
        }
        let (center, heavy) = (&at[&HelmetCase::Center], &at[&HelmetCase::Heavy]);
        section_v.push((
            (dx, dz),
            heavy.len_h < center.len_h,
            heavy.theta_h0 > center.theta_h0,
            heavy.theta_h0 > 0.0,
        ));
    }
    let mut s = format!(
        "\n## The ear-canal assumption as a band\n\nThe helmet's CG and inertias are given about \
         the ear canal, whose place on the head the thesis does not state. Each figure below is \
         the range over {} placements: the default ({}, {}, {}) cm moved by dx, dz = -2, -1, 0, \
         1, 2 cm (forward, up). Default value first, band after.\n\n\
         | helmet | L_H cm | theta_H0 deg | stated static N cm/rad | 1-DOF threshold N cm/rad | \
         4-DOF beta for 5 Hz N cm/rad | 4-DOF theta_H/z'' peak Hz (19% damping) |\n\
         |---|---|---|---|---|---|---|\n",
        places.len(),
        num(a.ear_canal_cm[0], 1),
        num(a.ear_canal_cm[1], 1),
        num(a.ear_canal_cm[2], 1)
    );
    let default = places.iter().position(|p| *p == (0.0, 0.0)).unwrap();
    for (c, figs) in &bands {
        let cells: Vec<String> = figs
            .iter()
            .zip([3, 2, 1, 1, 1, 2])
            .map(|(v, d)| {
                let (lo, hi) = min_max(v.iter().copied());
                format!("{} ({} to {})", num(v[default], d), num(lo, d), num(hi, d))
            })
            .collect();
        s.push_str(&format!("| {} | {} |\n", c.name(), cells.join(" | ")));
    }
    let all_three: Vec<(f64, f64)> = section_v
        .iter()
        .filter(|(_, l, t, pos)| *l && *t && *pos)
        .map(|(p, ..)| *p)
        .collect();
    let (_, dl, dt, dpos) = section_v[default];
    claim(
        dl && !dt && !dpos,
        "the default: heavy L_H shorter, theta_H0 smaller and negative",
    );
    let list: Vec<String> = all_three
        .iter()
        .map(|(dx, dz)| format!("({}, {})", signed(*dx), signed(*dz)))
        .collect();
    s.push_str(&format!(
        "\n**Check against Section V.** Section V says the heavier helmet reduces L_H and \
         increases theta_H0. Under the default placement the heavy helmet reduces L_H \
         ({} against {} cm) but its theta_H0 is {} deg against the center helmet's {} deg: \
         negative, its CG behind the pivot, the opposite of the statement. **This flags the \
         default.** Of the {} placements, {} give all three (heavy L_H shorter, theta_H0 larger, \
         and positive): {}. The default is kept, so that the other documents stay comparable; \
         choosing among these would rest on Section V's words alone, and the bands above show \
         what each figure does over the whole range. Section V's 'model frequency rises slightly \
         with mass' and 'front and side more sensitive' are tested in docs/CLAIMS.md (V1b, V2).\n",
        num(bands[4].1[0][default], 3),
        num(bands[0].1[0][default], 3),
        num(bands[4].1[1][default], 2),
        num(bands[0].1[1][default], 2),
        places.len(),
        all_three.len(),
        if list.is_empty() {
            "none".to_string()
        } else {
            and_list(&list)
        }
    ));
    s
}

/// The 4-DOF spring for a 5 Hz mode against the assumed neck spring, and the side helmet.
fn neck_spring_curve(a: &Assumptions) -> String {
    use thesis::case::properties;
    use thesis::helmet_study::beta_for_frequency;
    let neck = [5.0, 7.5, 10.0, 15.0, 20.0, 30.0, 40.0, 60.0, 80.0];
    let mut s = String::from(
        "\n## The 4-DOF spring for 5 Hz against the assumed neck spring\n\nbeta_thetaH (N cm/rad) \
         that puts the 4-DOF head-bobbing mode at 5 Hz, per assumed beta_thetaN (N m/rad; the \
         default is 20):\n\n| beta_thetaN |",
    );
    for c in HelmetCase::ALL {
        s.push_str(&format!(" {} |", c.name()));
    }
    s.push_str("\n|---:|");
    s.push_str(&"---:|".repeat(HelmetCase::ALL.len()));
    s.push('\n');
    let mut side_ratio = Vec::new();
    for bn in neck {
        let mut b = *a;
        b.beta_theta_n = bn;
        s.push_str(&format!("| {bn} |"));
        let mut row = Vec::new();
        for c in HelmetCase::ALL {
            let p = properties(c, &b).unwrap();
            let v = beta_for_frequency(&p, ModelKind::FourDof, HEAD_BOBBING_FREQUENCY_HZ, &b)
                .map(|m| n_m_to_n_cm(m.beta));
            s.push_str(&match &v {
                Ok(v) => format!(" {} |", num(*v, 1)),
                Err(e) if e.to_string().contains("stabilizes") => " none (a) |".to_string(),
                Err(e) if e.to_string().contains("above") => " none (b) |".to_string(),
                Err(e) if e.to_string().contains("jumps") => " none (c) |".to_string(),
                Err(e) => panic!("{c:?} at beta_thetaN = {bn}: {e}"),
            });
            row.push(v.ok());
        }
        if let (Some(center), Some(side)) = (row[0], row[3]) {
            side_ratio.push(side / center);
        }
        s.push('\n');
    }
    s.push_str(
        "\n(a) no beta_thetaH stabilizes the operating point: the neck spring is too weak \
         for the neck to carry the head. (b) the head-bobbing mode is above 5 Hz already at the \
         stability threshold: a stiff neck leaves no beta_thetaH for 5 Hz. (c) the head-bobbing mode \
         changes identity with another mode before it reaches 5 Hz. So the figure exists \
         only for a window of neck springs, and within it falls as the neck stiffens.\n",
    );
    // The side helmet's outlier: its CG is off the mid-sagittal plane, so the spherical
    // coordinates put phi_H0 near 83 deg and theta_H moves the CG mostly sideways.
    let p = properties(HelmetCase::Side, a).unwrap();
    let fore_aft = p.phi_h0.cos();
    let sideways = p.phi_h0.sin();
    let side = n_m_to_n_cm(
        beta_for_frequency(&p, ModelKind::FourDof, HEAD_BOBBING_FREQUENCY_HZ, a)
            .unwrap()
            .beta,
    );
    let mut planar = p;
    planar.phi_h0 = 0.0;
    let planar_beta = n_m_to_n_cm(
        beta_for_frequency(&planar, ModelKind::FourDof, HEAD_BOBBING_FREQUENCY_HZ, a)
            .unwrap()
            .beta,
    );
    let six = n_m_to_n_cm(
        beta_for_frequency(&p, ModelKind::SixDof, HEAD_BOBBING_FREQUENCY_HZ, a)
            .unwrap()
            .beta,
    );
    let others: Vec<f64> = [HelmetCase::Center, HelmetCase::Front]
        .iter()
        .map(|c| {
            let q = properties(*c, a).unwrap();
            n_m_to_n_cm(
                beta_for_frequency(&q, ModelKind::FourDof, HEAD_BOBBING_FREQUENCY_HZ, a)
                    .unwrap()
                    .beta,
            )
        })
        .collect();
    let (lo, hi) = min_max(others.iter().copied());
    claim(
        side > 1.5 * hi && (planar_beta - hi).abs() < 0.2 * hi && (six - hi).abs() < 0.2 * hi,
        "the side outlier disappears with phi_H0 = 0 and in the 6-DOF model",
    );
    s.push_str(&format!(
        "\nThe side helmet's outlier ({} N cm/rad in the 4-DOF model against {}-{} for the \
         center and front helmets, {} in the 6-DOF model) comes from the spherical coordinates: \
         its CG is {} cm to the side, so phi_H0 = {} deg and the theta_H coordinate moves the CG \
         along (cos theta cos phi, cos theta sin phi, -sin theta): fore-aft by cos phi_H0 = {} \
         and sideways by sin phi_H0 = {} of its travel. beta_thetaH then mostly resists lateral \
         motion, and a much larger value is needed to place the nodding mode at 5 Hz. With \
         phi_H0 set to 0 (everything else equal) the 4-DOF value is {} N cm/rad; the 6-DOF \
         model, whose lateral angle is a separate coordinate, needs {}. Over the neck springs \
         above the side/center ratio is {}.\n\n",
        num(side, 1),
        num(lo, 1),
        num(hi, 1),
        num(six, 1),
        num(m_to_cm(p.head_helmet.cg.y - p.pivot.y), 2),
        num(p.phi_h0.to_degrees(), 1),
        num(fore_aft, 3),
        num(sideways, 3),
        num(planar_beta, 1),
        num(six, 1),
        range(side_ratio.iter().copied(), 2)
    ));
    s
}
