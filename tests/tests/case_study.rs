//! The case study of the thesis (Sections III-IV) computed by the library and written to
//! docs/CASE_STUDY.md; this test regenerates the document and fails if the committed one
//! differs (`HEADNECK_BLESS=1 cargo test -p headneck-tests --test case_study` rewrites it).
//!
//! Every number comes from `thesis` (its `study` layer, the statics comparison and the helmet
//! study); the functions below only format them, one per section of the document.

use model::analysis::frf::linear_grid;
use thesis::case::Assumptions;
use thesis::data::HelmetCase;
use thesis::helmet_study::{helmet_dynamics, HelmetDynamics, ModalPoint};
use thesis::oneeq::{format_table, Entry};
use thesis::statics::{ear_canal_sensitivity, reading_error, table7, Reading, Table7Comparison};
use thesis::study::{
    case_response, first_table7_row, oneeq_run, oneeq_runs, Axis, HeadSpring, Inputs, ModelKind,
    OneeqRun, HEAD_BOBBING_FREQUENCY_HZ, RESPONSE_BAND_HZ, THESIS_MODAL_DAMPING_RATIO,
};
use thesis::units::{kg_m2_to_kg_cm2, m_to_cm, n_m_to_n_cm};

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

const STATICS_FINDING: &str = "\n**Finding.** Table 7's static values do not reproduce under any \
    of these readings. The stated condition beta theta_H0 = m_H L_H g sin theta_H0 gives about \
    m_H g L_H (200-250 N cm/rad for every helmet, because sin(theta)/theta ~ 1 for the small \
    angles the geometry gives); the printed 33-74 N cm/rad would need L_H of 0.5-1.2 cm. The \
    ordering is not reproduced either (printed: top > front > heavy > side > center). The 4-DOF \
    condition on the relative angle theta_H0 - theta_N0 is negative for most cases: zero-neutral \
    springs cannot hold the geometric posture.\n\nSensitivity to the ear-canal assumption \
    (stated condition, N cm/rad):\n\n";

const DYNAMICS_FINDING: &str = "\n**Finding.** In consistent units every Table 7 spring constant \
    (150-168 N cm/rad = 1.50-1.68 N m/rad) is below the gravitational stiffness m_H g L_H cos \
    theta_H0 of the head (about 2.1-2.4 N m/rad): the upright posture is unstable in every case, \
    in both models. A 5 Hz head-bobbing mode needs about 20-25 times Table 7's values.\n\n";

const RESPONSE_FINDING: &str = "\n**Finding.** Under base z excitation the head's theta_H \
    response peaks at the low neck mode (about 1 Hz with the assumed beta_thetaN = 20 N m/rad), \
    not at the 5 Hz head-bobbing mode: z couples into theta_H only through sin theta_H0, which \
    the geometry makes small (1-12 degrees), while the neck leans 10.3 degrees. The head's \
    vertical transmissibility stays near 1 (the head rides on the base). The thesis's 5 Hz \
    z-axis peak is therefore not what this model, with these data, predicts for theta_H (see \
    the ONEEQ section for what the thesis's program did produce).\n\n";

const ONEEQ_FINDING: &str = "\n**Finding.** ONEEQ's response `RESPN = C2 / DENOM` has no \
    resonance of its own at Table 7's spring constants: `B22 = BTHETH - 981 MH LH cos THETH0` \
    is negative, so `A22 - B22/OMG^2` never vanishes. Entered as prompted (cm, kg cm^2) the mix \
    of N cm with kg cm^2/s^2 makes B22 about -2e4 and the response is small and featureless: no \
    5 Hz peak. Entered in metres (LH in m, IYYP in kg m^2, BTHETH in N cm/rad, for which `981 MH \
    LH` is in N cm), B22 changes sign near 210 N cm/rad - the value above which the thesis \
    reports 'continuous negative deflections' - and for Table 7's values the time-varying term \
    `ZDENOM` drives DENOM through zero at every excitation frequency up to 4.5-6.5 Hz, where the \
    response is singular, and at none above. That edge, near 5 Hz for every case, is the most \
    likely origin of the thesis's 'single resonant peak near 5 Hz': an artifact of a division \
    by a vanishing parametric denominator, not a natural frequency of the model (in consistent \
    SI units the same formula places the edge about ten times higher). With a single \
    100-sample record the FTFREQ-style coherence is identically 1, so the printed COHER carried \
    no information either.\n";

fn render() -> String {
    let inputs = Inputs::default();
    [
        header(),
        assumptions(&inputs.assumptions),
        combined(&inputs),
        statics(&inputs.assumptions),
        ModelKind::ALL
            .iter()
            .map(|m| dynamics(*m, &inputs.assumptions))
            .collect(),
        DYNAMICS_FINDING.to_string(),
        response(&inputs),
        RESPONSE_FINDING.to_string(),
        oneeq(&inputs),
        ONEEQ_FINDING.to_string(),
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
            "| {} | {:.2} | {:.2}, {:.2}, {:.2} | {:.3} | {:.2} | {:.1} | {:.1} | {:.1} |\n",
            c.name(),
            p.head_helmet.mass,
            cg.x,
            cg.y,
            cg.z,
            m_to_cm(p.len_h),
            p.theta_h0.to_degrees(),
            p.phi_h0.to_degrees(),
            kg_m2_to_kg_cm2(p.head_helmet.inertia_cg[(1, 1)]),
            kg_m2_to_kg_cm2(p.inertia_at_pivot[(1, 1)])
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
        let e = reading_error(&rows, k);
        s.push_str(&format!("- {}: {e:.3}\n", k.describe()));
    }
    s.push_str(STATICS_FINDING);
    s.push_str(&sensitivity(a));
    s
}

fn table7_row(r: &Table7Comparison) -> String {
    let v = |k: Reading| r.computed.iter().find(|x| x.0 == k).map(|x| x.1).unwrap();
    format!(
        "| {} ({}) | {:.1} | {:.1} | {:.1} | {:.1} | {:.3} |\n",
        r.case.name(),
        r.treatment,
        r.printed_static,
        v(Reading::Stated),
        v(Reading::TorqueOnly),
        v(Reading::FourDof),
        r.len_h_needed_cm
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
        s.push_str(&format!("| ({dx:+.0}, {dz:+.0}) |"));
        for (_, b) in row {
            s.push_str(&format!(" {b:.1} |"));
        }
        s.push('\n');
    }
    s
}

fn dynamics(model: ModelKind, a: &Assumptions) -> String {
    let mut s = format!(
        "\n## Dynamics, {} model (SI, Jacobian linearization, geometric operating point with \
         preloaded springs)\n\n| helmet | Table 7 beta N cm/rad | stable there? | stability \
         threshold N cm/rad | beta for 5 Hz head bobbing N cm/rad | natural frequencies there \
         Hz |\n|---|---:|---|---:|---:|---|\n",
        model.title()
    );
    for c in HelmetCase::ALL {
        let d = helmet_dynamics(c, model, HEAD_BOBBING_FREQUENCY_HZ, a).unwrap();
        s.push_str(&dynamics_row(&d));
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
        "| {} | {} | {} | {:.1} | {:.1} | {} |\n",
        d.case.name(),
        join(
            d.at_table7
                .iter()
                .map(|m| format!("{:.1}", n_m_to_n_cm(m.beta)))
                .collect()
        ),
        join(d.at_table7.iter().map(stable).collect()),
        n_m_to_n_cm(d.beta_min),
        n_m_to_n_cm(d.at_target.beta),
        join(
            d.at_target
                .frequencies_hz
                .iter()
                .map(|f| format!("{f:.2}"))
                .collect()
        )
    )
}

fn response(inputs: &Inputs) -> String {
    let mut s = format!(
        "## Frequency response with {:.0}% modal damping (4-DOF, beta for 5 Hz, z excitation)\n\n\
         | helmet | peak of abs(theta_H / z'') Hz | its value rad/(m/s^2) | peak of abs(Im) Hz | \
         head z transmissibility peak | at Hz |\n|---|---:|---:|---:|---:|---:|\n",
        THESIS_MODAL_DAMPING_RATIO * 100.0
    );
    let grid = linear_grid(RESPONSE_BAND_HZ.0, RESPONSE_BAND_HZ.1, GRID_POINTS);
    let spring = HeadSpring::ForHeadBobbingAt(HEAD_BOBBING_FREQUENCY_HZ);
    for c in HelmetCase::ALL {
        let ratio = THESIS_MODAL_DAMPING_RATIO;
        let r =
            case_response(inputs, c, ModelKind::FourDof, spring, ratio, Axis::Z, &grid).unwrap();
        let mag = r.head_flexion_peak().unwrap();
        let imag = r.head_flexion_imaginary_peak().unwrap();
        let tr = r.transmissibility_peak().unwrap();
        s.push_str(&format!(
            "| {} | {:.2} | {:.4} | {:.2} | {:.3} | {:.2} |\n",
            c.name(),
            mag.frequency_hz,
            mag.value,
            imag.frequency_hz,
            tr.value,
            tr.frequency_hz
        ));
    }
    s
}

fn oneeq(inputs: &Inputs) -> String {
    let mut s = String::from(
        "## ONEEQ.FOR reproduced (its own unit mix)\n\n| Table 7 row | beta N cm/rad | entry | \
         A22 - B22/omega^2 root Hz | DENOM changes sign for f in Hz | largest Im H at Hz |\n\
         |---|---:|---|---:|---|---:|\n",
    );
    for run in oneeq_runs(inputs, &ENTRIES).unwrap() {
        s.push_str(&oneeq_row(&run));
    }
    let center = first_table7_row(HelmetCase::Center).unwrap();
    let mass = inputs.helmet(HelmetCase::Center).mass_kg;
    for entry in ENTRIES {
        let (_, entered) = entry_labels(entry);
        let run = oneeq_run(inputs, center, entry).unwrap();
        s.push_str(&format!(
            "\nONEEQ's output table, center {mass} kg helmet, BTHETH = {}, entered {entered}:\n\n\
             ```text\n{}```\n",
            center.dynamic_n_cm,
            format_table(&run.rows)
        ));
    }
    s
}

fn oneeq_row(run: &OneeqRun) -> String {
    let (entry, _) = entry_labels(run.entry);
    let band = run
        .sign_change_band()
        .map_or("never".into(), |(a, b)| format!("{a:.1}-{b:.1}"));
    let root = run
        .formula_resonance_hz()
        .map_or("none (B22 < 0)".to_string(), |f| format!("{f:.2}"));
    let peak = run
        .imaginary_peak()
        .map_or("-".to_string(), |(f, _)| format!("{f:.1}"));
    let row = &run.row;
    format!(
        "| {} ({}) | {:.1} | {entry} | {root} | {band} | {peak} |\n",
        row.case.name(),
        row.treatment,
        row.dynamic_n_cm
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
