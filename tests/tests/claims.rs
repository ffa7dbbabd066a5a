//! The claims ledger (issue #11, item 8): every numbered claim of the thesis's abstract,
//! Sections III-V and Figures 3-4, with its status and the computation that ties it. The test
//! computes each status from the library, checks that each cited document still carries the
//! cited evidence, and regenerates docs/CLAIMS.md (`HEADNECK_BLESS=1 cargo test -p
//! headneck-tests --test claims`).

use thesis::case::{properties, Assumptions};
use thesis::data::{HelmetCase, CENTER_OF_GRAVITY_EFFECTS, MASS_EFFECTS, TABLE7};
use thesis::helmet_study::{beta_for_frequency, modes_at, stability_threshold, OperatingPointKind};
use thesis::oneeq::Entry;
use thesis::statics::family::table7_family_search;
use thesis::study::{
    oneeq_run, oneeq_runs, Inputs, ModelKind, OneeqRun, HEAD_BOBBING_FREQUENCY_HZ,
};
use thesis::units::n_m_to_n_cm;

/// The statuses a claim can have.
const STATUSES: [&str; 5] = [
    "reproduced",
    "not reproduced",
    "not supported",
    "not testable",
    "not yet tested",
];

/// One row of the ledger.
struct Claim {
    id: &'static str,
    /// Where the thesis makes it (section, line of the OCR text).
    source: &'static str,
    /// What it says (quoted or closely paraphrased).
    claim: &'static str,
    status: &'static str,
    /// The computation and its measured result.
    evidence: String,
    /// The test that ties it, and `(document, text)` pairs that must be in that document.
    test: &'static str,
    anchors: Vec<(&'static str, &'static str)>,
}

fn num(v: f64, d: usize) -> String {
    format!("{v:.d$}")
}

fn range(v: impl IntoIterator<Item = f64>, d: usize) -> String {
    let v: Vec<f64> = v.into_iter().collect();
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if num(lo, d) == num(hi, d) {
        num(lo, d)
    } else {
        format!("{}-{}", num(lo, d), num(hi, d))
    }
}

/// The printed XSPECT(I+FCOUNT) at FREQ = 5 Hz of a run.
fn xspect_at_5(run: &OneeqRun) -> f64 {
    run.printed
        .lines
        .iter()
        .find(|l| (l.freq - HEAD_BOBBING_FREQUENCY_HZ).abs() < 1e-9)
        .unwrap()
        .xspect
}

fn ledger() -> Vec<Claim> {
    let inputs = Inputs::default();
    let a = Assumptions::default();
    let runs = oneeq_runs(&inputs, &[Entry::AsPrompted, Entry::Metres]).unwrap();
    let props = |c: HelmetCase| properties(c, &a).unwrap();
    let threshold_n_cm: Vec<f64> = HelmetCase::ALL
        .iter()
        .map(|c| n_m_to_n_cm(stability_threshold(&props(*c), ModelKind::OneDof, &a).unwrap()))
        .collect();
    let table7_beta: Vec<f64> = TABLE7.iter().map(|r| r.dynamic_n_cm).collect();
    let beta5 = |m: ModelKind| -> Vec<f64> {
        HelmetCase::ALL
            .iter()
            .map(|c| {
                n_m_to_n_cm(
                    beta_for_frequency(&props(*c), m, HEAD_BOBBING_FREQUENCY_HZ, &a)
                        .unwrap()
                        .beta,
                )
            })
            .collect()
    };
    let (b1, b4) = (beta5(ModelKind::OneDof), beta5(ModelKind::FourDof));
    let b6 = beta5(ModelKind::SixDof);
    let stated: Vec<f64> = HelmetCase::ALL
        .iter()
        .map(|c| thesis::statics::Reading::Stated.beta_n_cm(&props(*c), a.gravity))
        .collect();
    let steps = [-2.0, -1.0, 0.0, 1.0, 2.0];
    let mut agree = 0;
    let mut placements = 0;
    for dx in steps {
        for dz in steps {
            let mut b = a;
            b.ear_canal_cm[0] += dx;
            b.ear_canal_cm[2] += dz;
            let (c, h) = (
                properties(HelmetCase::Center, &b).unwrap(),
                properties(HelmetCase::Heavy, &b).unwrap(),
            );
            placements += 1;
            if h.len_h < c.len_h && h.theta_h0 > c.theta_h0 && h.theta_h0 > 0.0 {
                agree += 1;
            }
        }
    }
    let mut out = Vec::new();

    out.push(Claim {
        id: "A1",
        source: "Abstract (line 21)",
        claim: "Lagrange's equation gives four second-order nonlinear differential equations with nonconstant coefficients",
        status: "reproduced",
        evidence: format!(
            "HeadNeck4 derives {} equations from the thesis's kinematics and energies; the \
             printed Table 3 differs from them only by the errata (root causes RC1-RC3, RC6 and \
             the OCR-ambiguous readings)",
            <model::models::HeadNeck4 as model::Model<4, 3, 6>>::COORDINATES.len()
        ),
        test: "thesis_tables::every_difference_is_classified_and_the_errata_are_current",
        anchors: vec![("ERRATA.md", "## Root causes, by consequence")],
    });
    out.push(Claim {
        id: "A2",
        source: "Abstract (line 21); Appendix B",
        claim: "the equations were linearized by neglecting high order terms and assuming small angles",
        status: "not reproduced",
        evidence: "the procedure is the Jacobian linearization, but the printed result (Table 4, \
                   Appendix B's final set) carries four substantive root causes: a wrong coupling \
                   sign (RC1), a negative inertia (RC2), an input on the wrong coordinate (RC3) and \
                   no gravitational stiffness (RC4)"
            .into(),
        test: "thesis_tables::every_difference_is_classified_and_the_errata_are_current",
        anchors: vec![
            ("ERRATA.md", "RC2: the sign of the phi_H'' inertia term"),
            ("ERRATA.md", "RC4: the gravity term linearized"),
        ],
    });
    let unstable = TABLE7.iter().all(|r| {
        let i = HelmetCase::ALL.iter().position(|c| *c == r.case).unwrap();
        r.dynamic_n_cm < threshold_n_cm[i]
    });
    assert!(
        unstable,
        "every Table 7 spring is below the 1-DOF threshold"
    );
    out.push(Claim {
        id: "A3",
        source: "Abstract (line 23)",
        claim: "the theta_H equation reproduced the frequency responses exhibited in the physical data",
        status: "not supported",
        evidence: format!(
            "the experimental data are not available (not testable as a comparison), and the \
             model side does not hold: at Table 7's springs ({} N cm/rad) the consistent 1-DOF \
             model is statically unstable in every case (threshold {} N cm/rad)",
            range(table7_beta.iter().copied(), 1),
            range(threshold_n_cm.iter().copied(), 1)
        ),
        test: "case_study::case_study_document_is_current",
        anchors: vec![("CASE_STUDY.md", "## Dynamics, 1-DOF theta_H model")],
    });
    out.push(Claim {
        id: "S3-1",
        source: "Section III (lines 411-413)",
        claim: "the theta_H equation in its linear form, (m_H L_H^2 + I_YY^P) theta_H'' + beta (theta_H0 + theta_H) + m_H L_H [x'' cos theta_H0 - (z'' + g)(sin theta_H0 + theta_H cos theta_H0)] = 0",
        status: "reproduced",
        evidence: "it is the 4-DOF theta_H equation with the neck upright and still (theta_N = \
                   phi_N = 0), the head in the sagittal plane (phi_H = 0) and no lateral input, to \
                   first order in the deviation, except that it keeps the product z'' theta_H and \
                   drops x'' theta_H (- m_H L_H sin theta_H0 theta_H x''); no root cause of the \
                   errata reaches it"
            .into(),
        test: "thesis_tables::section_iii_is_the_reduction_of_the_derivation",
        anchors: vec![("ERRATA.md", "is not reached by any root cause")],
    });
    out.push(Claim {
        id: "S3-2",
        source: "Section III (lines 435-437)",
        claim: "static equilibrium: beta_thetaH theta_H0 - m_H L_H g sin theta_H0 = 0",
        status: "reproduced",
        evidence: format!(
            "it is the vanishing of the constant r0 of the Jacobian linearization of the \
             reduced equation (method note M1); it gives {} N cm/rad, not Table 7's static values",
            range(stated.iter().copied(), 1)
        ),
        test: "case_study::case_study_document_is_current",
        anchors: vec![
            ("ERRATA.md", "### M1: constant offsets are kept"),
            ("CASE_STUDY.md", "209-249 N cm/rad"),
        ],
    });
    let grid = &runs[0].printed.lines;
    assert!((grid[10].freq - 5.0).abs() < 1e-12 && grid.len() == 51);
    out.push(Claim {
        id: "S3-3",
        source: "Section III (line 449)",
        claim: "sinusoidal excitation from 1 to 25 Hz in 0.5 Hz steps, 2 s of 0.02 s steps per frequency, summed, then FTFREQ",
        status: "reproduced",
        evidence: format!(
            "ONEEQ.FOR's loop as listed: 49 excitation frequencies, 100 samples, FTFREQ with \
             FCOUNT = 50 lags gives {} lines at 0.5 Hz",
            grid.len()
        ),
        test: "thesis::oneeq::tests::grid_and_forcing_follow_the_listing",
        anchors: vec![("FTFREQ.md", "## How `ONEEQ.FOR` called it")],
    });
    out.push(Claim {
        id: "S3-4",
        source: "Section III (line 458)",
        claim: "the output was the frequency response between excitation and theta_H: real and imaginary coefficients, phase angle, coherence",
        status: "not reproduced",
        evidence: "the print loop (emulated line for line) prints FREQ(I), XSPECT(I+FCOUNT) (the \
                   quadrature spectrum of the line 0.5 Hz below, no real part), AMPHAS(I) (the \
                   cross amplitude, not a gain), PHASANG and COHER(I): a cross spectrum, not a \
                   transfer function"
            .into(),
        test: "case_study::case_study_document_is_current",
        anchors: vec![("CASE_STUDY.md", "What ONEEQ printed (FTFREQ emulated)")],
    });
    let largest: Vec<f64> = runs
        .iter()
        .map(|r| r.printed.largest_xspect().unwrap().0)
        .collect();
    let near5 = largest
        .iter()
        .filter(|f| (*f - HEAD_BOBBING_FREQUENCY_HZ).abs() <= 1.0)
        .count();
    assert_eq!(near5, 0);
    out.push(Claim {
        id: "R1",
        source: "Section IV (line 521)",
        claim: "the computational solution algorithm produced a single resonant peak near 5 Hz for each of the five cases",
        status: "not reproduced",
        evidence: format!(
            "with FTFREQ emulated, the largest printed XSPECT(I+FCOUNT) of the {} runs (six \
             Table 7 rows, two entries) falls at {} Hz, {} of them within 1 Hz of 5 Hz; the \
             consistent 4-DOF response to z peaks at 0.95-1.30 Hz",
            runs.len(),
            range(largest.iter().copied(), 1),
            near5
        ),
        test: "case_study::case_study_document_is_current",
        anchors: vec![
            ("CASE_STUDY.md", "**not supported** by the emulated output"),
            ("CASE_STUDY.md", "peaks at 0.95-1.30 Hz"),
        ],
    });
    let fits = table7_family_search(&a).unwrap();
    out.push(Claim {
        id: "R2",
        source: "Section IV, Table 7 (lines 531-539)",
        claim: "calculated static values 33.0-74.0 N cm/rad",
        status: "not reproduced",
        evidence: format!(
            "no reading of a family of {} (mass, CG, pivot, angle factor, unit slip) reproduces \
             them; the best, {}, has RMS ln error {}",
            fits.len(),
            fits[0].reading.describe(),
            num(fits[0].rms, 3)
        ),
        test: "case_study::case_study_document_is_current",
        anchors: vec![(
            "CASE_STUDY.md",
            "### Table 7: a family of readings searched",
        )],
    });
    let zero_center = {
        let p = props(HelmetCase::Center);
        n_m_to_n_cm(p.head_helmet.mass * a.gravity * p.len_h * p.theta_h0.cos())
    };
    assert!((zero_center - 210.0).abs() < 5.0);
    out.push(Claim {
        id: "R3",
        source: "Section IV (lines 527, 541)",
        claim: "springs of 130-210 N cm/rad give deflections above and below equilibrium; above 210 N cm/rad continuous negative deflections",
        status: "reproduced",
        evidence: format!(
            "only under the metres entry of ONEEQ's prompts (LH in m, IYYP in kg m^2): its B22 \
             changes sign at 981 MH LH cos THETH0 = {} N cm/rad for the center helmet; as \
             prompted (cm) B22 never changes sign",
            num(zero_center, 0)
        ),
        test: "case_study::case_study_document_is_current",
        anchors: vec![("CASE_STUDY.md", "209 for the center helmet")],
    });
    out.push(Claim {
        id: "R4",
        source: "Section IV (line 545), Figure 3a",
        claim: "the model's upward spike near 5 Hz corresponds to the experimental peak at approximately 4 Hz",
        status: "not testable",
        evidence: "the experimental data (Maday and Butler 1985) are not available to the project; \
                   the model side, a spike near 5 Hz, is not reproduced (R1)"
            .into(),
        test: "claims::claims_ledger_is_current (R1's computation)",
        anchors: vec![],
    });
    let center = |entry: Entry| {
        runs.iter()
            .find(|r| {
                r.entry == entry
                    && r.row.case == HelmetCase::Center
                    && r.row.treatment == MASS_EFFECTS
            })
            .unwrap()
    };
    let heavy = |entry: Entry| {
        runs.iter()
            .find(|r| r.entry == entry && r.row.case == HelmetCase::Heavy)
            .unwrap()
    };
    let pairs: Vec<(f64, f64)> = [Entry::AsPrompted, Entry::Metres]
        .iter()
        .map(|e| (xspect_at_5(center(*e)), xspect_at_5(heavy(*e))))
        .collect();
    // 0.3 to -0.3: a change of sign from + to -, each of order 0.3 (within a factor 3).
    let order = |v: f64| (0.1..0.9).contains(&v.abs());
    let flips = pairs
        .iter()
        .any(|(c, h)| *c > 0.0 && *h < 0.0 && order(*c) && order(*h));
    out.push(Claim {
        id: "R5",
        source: "Section V (line 586), Figure 3",
        claim: "the model's 5 Hz imaginary part goes from 0.3 to -0.3 between the 2.04 and 2.95 kg helmets",
        status: if flips { "reproduced" } else { "not reproduced" },
        evidence: format!(
            "the emulated printed XSPECT(I+FCOUNT) at FREQ = 5 Hz goes from {:.3e} to {:.3e} \
             entered as prompted and from {:.3e} to {:.3e} entered in metres (center 2.04 kg, \
             heavy 2.95 kg, 150 N cm/rad){}",
            pairs[0].0,
            pairs[0].1,
            pairs[1].0,
            pairs[1].1,
            if flips {
                ""
            } else {
                ": in neither entry a change from about +0.3 to about -0.3"
            }
        ),
        test: "claims::claims_ledger_is_current",
        anchors: vec![],
    });
    let f10 = runs[0].printed.lines.iter().all(|l| {
        let i = (l.freq / 0.5).round();
        (l.freq - 0.5 * i).abs() < 1e-12
    });
    assert!(f10);
    out.push(Claim {
        id: "R6",
        source: "Figures 3-4 captions (lines 552, 569)",
        claim: "the plots show 'Frequency x 10' against the imaginary coefficients",
        status: "not testable",
        evidence: "the figures are not in the OCR text. What the program gives: ONEEQ's FREQ(I) = \
                   (I-1)/(2 FCOUNT DELTA) is in Hz on 0.5 Hz lines (0, 0.5, ..., 25), so no \
                   factor 10 arises in the program; the x10 belongs to the plotting"
            .into(),
        test: "claims::claims_ledger_is_current",
        anchors: vec![],
    });
    out.push(Claim {
        id: "R7",
        source: "Section IV (lines 556-576), Figure 4",
        claim: "springs of 156, 168, 159 and 150.5 N cm/rad fit the center, front, top and side helmets; the front case is very unstable in this range",
        status: "not testable",
        evidence: format!(
            "fitting needs the experimental data. The model side: at these springs the \
             consistent 1-DOF model is unstable for every case (threshold {} N cm/rad); the \
             springs that put the 5 Hz mode there are {} N cm/rad (1-DOF) and {} N cm/rad \
             (4-DOF)",
            range(threshold_n_cm.iter().copied(), 1),
            range(b1.iter().copied(), 1),
            range(b4.iter().copied(), 1)
        ),
        test: "case_study::case_study_document_is_current",
        anchors: vec![("CASE_STUDY.md", "## Dynamics, 4-DOF HeadNeck4 model")],
    });
    let h = props(HelmetCase::Heavy);
    let c = props(HelmetCase::Center);
    assert!(h.len_h < c.len_h && h.theta_h0 < c.theta_h0);
    out.push(Claim {
        id: "V1a",
        source: "Section V (lines 596-598)",
        claim: "the heavier helmet reduces L_H and increases theta_H0",
        status: "not reproduced",
        evidence: format!(
            "under the default ear-canal placement L_H falls ({:.3} to {:.3} cm) but theta_H0 \
             also falls ({:.2} to {:.2} deg, negative); {agree} of {placements} placements within \
             2 cm give both (and a positive theta_H0)",
            c.len_h * 100.0,
            h.len_h * 100.0,
            c.theta_h0.to_degrees(),
            h.theta_h0.to_degrees()
        ),
        test: "case_study::case_study_document_is_current",
        anchors: vec![("CASE_STUDY.md", "**This flags the default.**")],
    });
    // V1b: at a fixed spring, does the heavier helmet's head-bobbing frequency rise?
    let beta_c = beta_for_frequency(&c, ModelKind::FourDof, HEAD_BOBBING_FREQUENCY_HZ, &a)
        .unwrap()
        .beta;
    let heavy_f = modes_at(
        &h,
        ModelKind::FourDof,
        OperatingPointKind::Geometric,
        beta_c,
        &a,
    )
    .unwrap()
    .bobbing
    .unwrap()
    .1;
    out.push(Claim {
        id: "V1b",
        source: "Section V (lines 590-598)",
        claim: "at the same spring the model's resonant frequency rises slightly as the mass increases",
        status: if heavy_f > HEAD_BOBBING_FREQUENCY_HZ { "reproduced" } else { "not reproduced" },
        evidence: format!(
            "with the 4-DOF spring that puts the center helmet's head bobbing at 5 Hz ({} N cm/rad), \
             the heavy helmet's is at {} Hz (Table 7's own 150 N cm/rad is unstable in every \
             consistent model, A3)",
            num(n_m_to_n_cm(beta_c), 1),
            num(heavy_f, 2)
        ),
        test: "claims::claims_ledger_is_current",
        anchors: vec![],
    });
    // V2: sensitivity of what ONEEQ printed to the spring, per CG case, entered in metres.
    let change = |case: HelmetCase, delta: f64| -> f64 {
        let row = *TABLE7
            .iter()
            .find(|r| r.case == case && r.treatment == CENTER_OF_GRAVITY_EFFECTS)
            .unwrap();
        let at = |b: f64| {
            let mut r = row;
            r.dynamic_n_cm = b;
            let run = oneeq_run(&inputs, &r, Entry::Metres).unwrap();
            run.printed
                .lines
                .iter()
                .map(|l| l.xspect)
                .collect::<Vec<f64>>()
        };
        let (x0, x1) = (at(row.dynamic_n_cm), at(row.dynamic_n_cm + delta));
        let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
        let d: Vec<f64> = x0.iter().zip(&x1).map(|(p, q)| q - p).collect();
        norm(&d) / norm(&x0)
    };
    let sensitive: Vec<f64> = [HelmetCase::Front, HelmetCase::Side]
        .iter()
        .map(|c| change(*c, 0.2))
        .collect();
    let stable: Vec<f64> = [HelmetCase::Center, HelmetCase::High]
        .iter()
        .map(|c| change(*c, 2.0))
        .collect();
    let (s_lo, st_hi) = (
        sensitive.iter().copied().fold(f64::INFINITY, f64::min),
        stable.iter().copied().fold(0.0, f64::max),
    );
    out.push(Claim {
        id: "V2",
        source: "Section V (line 608)",
        claim: "front and side loading are much more sensitive: 0.2 N cm/rad changes the solution radically, where center and top stand 2 N cm/rad",
        status: if s_lo > st_hi { "reproduced" } else { "not reproduced" },
        evidence: format!(
            "relative change of ONEEQ's printed XSPECT column (entered in metres, FTFREQ \
             emulated) for +0.2 N cm/rad: front {}, side {}; for +2 N cm/rad: center {}, top {}. This depends on the metres entry, the \
             only one with a singular band; there every case changes radically",
            num(sensitive[0], 3),
            num(sensitive[1], 3),
            num(stable[0], 3),
            num(stable[1], 3)
        ),
        test: "claims::claims_ledger_is_current",
        anchors: vec![],
    });
    let side_cg = TABLE7
        .iter()
        .any(|r| r.case == HelmetCase::Side && r.treatment == CENTER_OF_GRAVITY_EFFECTS);
    assert!(side_cg);
    out.push(Claim {
        id: "V3",
        source: "Section V (line 622)",
        claim: "the side load needs a lower beta_thetaH (150.5 N cm/rad) because muscles not represented by it share the load",
        status: "not supported",
        evidence: format!(
            "an interpretation of the fitted springs; in the 4-DOF model the side helmet needs \
             the highest spring for 5 Hz ({} N cm/rad, against {} for the others), an artifact \
             of its spherical coordinates (phi_H0 = 83.4 deg), not of muscles",
            num(b4[3], 1),
            range([b4[0], b4[1], b4[2], b4[4]], 1)
        ),
        test: "case_study::case_study_document_is_current",
        anchors: vec![("CASE_STUDY.md", "The side helmet's outlier")],
    });
    out.push(Claim {
        id: "V4",
        source: "Section V (line 637)",
        claim: "the spherical coordinates cannot represent the lateral rotation; a rotation about x at both pivots (six degrees of freedom) would",
        status: "reproduced",
        evidence: format!(
            "HeadNeck6 adds the lateral angles; its springs for 5 Hz are {} N cm/rad over the \
             five helmets (side {}), where the 4-DOF model's side value ({}) is an outlier",
            range(b6.iter().copied(), 1),
            num(b6[3], 1),
            num(b4[3], 1)
        ),
        test: "case_study::case_study_document_is_current",
        anchors: vec![("CASE_STUDY.md", "the 6-DOF model, whose lateral angle is a separate coordinate")],
    });
    out
}

fn render(claims: &[Claim]) -> String {
    let mut s = String::from(
        "# Claims ledger: Hayes (1988) against the library\n\n<!-- Generated by \
         tests/tests/claims.rs; do not edit by hand (HEADNECK_BLESS=1 cargo test -p \
         headneck-tests --test claims). -->\n\nEvery numbered claim of the thesis's abstract, \
         Sections III-V and Figures 3-4, with its status (reproduced, not reproduced, not \
         supported, not testable, or not yet tested), the evidence the library computes, and \
         the test that ties it. The numbers depend on the assumptions of `docs/CASE_STUDY.md` \
         (ear canal, neck springs), whose bands are given there.\n\n",
    );
    let count = |st: &str| claims.iter().filter(|c| c.status == st).count();
    s.push_str(&format!(
        "{} claims: {}.\n\n| id | where | claim | status | evidence | test |\n|---|---|---|---|---|---|\n",
        claims.len(),
        STATUSES
            .iter()
            .map(|st| format!("{} {st}", count(st)))
            .collect::<Vec<_>>()
            .join(", ")
    ));
    for c in claims {
        s.push_str(&format!(
            "| {} | {} | {} | **{}** | {} | `{}` |\n",
            c.id, c.source, c.claim, c.status, c.evidence, c.test
        ));
    }
    s
}

#[test]
fn claims_ledger_is_current() {
    let claims = ledger();
    for c in &claims {
        assert!(
            STATUSES.contains(&c.status),
            "{}: status {}",
            c.id,
            c.status
        );
        for (doc, text) in &c.anchors {
            let path = format!("{}/../docs/{doc}", env!("CARGO_MANIFEST_DIR"));
            let body = std::fs::read_to_string(&path).unwrap();
            assert!(
                body.contains(text),
                "{}: docs/{doc} no longer says `{text}`",
                c.id
            );
        }
    }
    for id in ["R4", "R5", "R6"] {
        assert!(
            claims.iter().any(|c| c.id == id),
            "the issue's named claim {id}"
        );
    }
    let text = render(&claims);
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/CLAIMS.md");
    if std::env::var_os("HEADNECK_BLESS").is_some() {
        std::fs::write(path, &text).unwrap();
    }
    let on_disk = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        on_disk == text,
        "docs/CLAIMS.md is out of date: run HEADNECK_BLESS=1 cargo test -p headneck-tests --test claims"
    );
}
