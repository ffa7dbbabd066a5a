//! Term-by-term comparison of the thesis's printed Tables 2, 3 and 4 with the derivation, as a
//! snapshot, and the errata document generated from it (docs/ERRATA.md) checked against it so
//! the two cannot drift apart. `HEADNECK_BLESS=1 cargo test -p headneck-tests --test
//! thesis_tables` rewrites docs/ERRATA.md after a reviewed change.

use headneck_tests::thesis_tables::*;
use headneck_tests::{build_model, HEAD_NECK4_SOURCE};

const TABLE2: &str = include_str!("../thesis/table2.txt");
const TABLE3: &str = include_str!("../thesis/table3.txt");
const TABLE4: &str = include_str!("../thesis/table4.txt");

const FINDINGS: &str = include_str!("../thesis/findings.txt");

/// The comparisons of [`compare_all`], the only values an `equal-in:` line may name.
const COMPARISONS: [&str; 5] = [
    "table2",
    "table3",
    "table3-from-table2",
    "table4",
    "table4-from-table3",
];

struct Comparison {
    report: String,
    summary: String,
    differences: Vec<(String, String, String)>,
    /// Every group of every comparison: key `comparison | block | group` -> (printed, derived, equal).
    groups: std::collections::BTreeMap<String, (String, String, bool)>,
}

fn compare_all() -> Comparison {
    let mut built = build_model(HEAD_NECK4_SOURCE, "HeadNeck4");
    let scope = thesis_scope();
    let pool = &mut built.pool;
    let eq = built.derived.equations.clone();
    let t2 = parse_table_file(TABLE2).unwrap();
    let t3 = parse_table_file(TABLE3).unwrap();
    let t4 = parse_table_file(TABLE4).unwrap();
    let coords = ["theta_n", "phi_n", "theta_h", "phi_h"];
    let idx = |name: &str| {
        coords
            .iter()
            .position(|c| *c == name)
            .expect("known coordinate")
    };

    // Table 2: the energies.
    let mut c2 = Vec::new();
    let mut printed_energy = std::collections::HashMap::new();
    for b in &t2.blocks {
        let pb = parse_block(pool, &scope, b).unwrap();
        let derived = if b.name == "kinetic" {
            eq.kinetic
        } else {
            eq.potential
        };
        printed_energy.insert(b.name.clone(), pb.total);
        c2.push(compare_energy(pool, &b.name, pb.total, derived));
    }
    // The equations that follow from the printed Table 2 energies.
    let from_t2 = derivation::lagrange::derive(
        pool,
        &derivation::lagrange::MechanicalSystem {
            coordinates: built.declarations.coordinate_symbols.clone(),
            kinetic: printed_energy["kinetic"],
            potential: printed_energy["potential"],
            dissipation: None,
            forces: Vec::new(),
        },
    )
    .expect("Table 2's printed energies derive");

    // Table 3 against the derivation from the kinematics, and against Table 2's energies.
    let mut c3 = Vec::new();
    let mut c3_t2 = Vec::new();
    let mut printed3 = Vec::new();
    for b in &t3.blocks {
        let pb = parse_block(pool, &scope, b).unwrap();
        let i = idx(&b.name);
        c3.push(compare_equation(pool, &b.name, pb.total, eq.residual[i]));
        c3_t2.push(compare_equation(
            pool,
            &b.name,
            pb.total,
            from_t2.residual[i],
        ));
        printed3.push((i, pb.total));
    }
    // Table 4 against the Jacobian linearization of the derived equations, and of Table 3.
    let mut c4 = Vec::new();
    let mut c4_t3 = Vec::new();
    for b in &t4.blocks {
        let pb = parse_block(pool, &scope, b).unwrap();
        let i = idx(&b.name);
        let lin = jacobian_linear(pool, eq.residual[i]);
        c4.push(compare_linear(pool, &b.name, pb.total, lin));
        let p3 = printed3.iter().find(|(k, _)| *k == i).map(|p| p.1).unwrap();
        let lin3 = jacobian_linear(pool, p3);
        c4_t3.push(compare_linear(pool, &b.name, pb.total, lin3));
    }

    let mut report = String::from("## Term-by-term comparison\n\n");
    let sections = [
        (
            "Table 2 (energies) vs the energies of the kinematics",
            "table2",
            &c2,
        ),
        (
            "Table 3 vs Lagrange's equations derived from the kinematics",
            "table3",
            &c3,
        ),
        (
            "Table 3 vs Lagrange's equations of the printed Table 2 energies",
            "table3-from-table2",
            &c3_t2,
        ),
        (
            "Table 4 vs the Jacobian linearization of the derived equations",
            "table4",
            &c4,
        ),
        (
            "Table 4 vs the Jacobian linearization of the printed Table 3",
            "table4-from-table3",
            &c4_t3,
        ),
    ];
    assert_eq!(sections.map(|s| s.1), COMPARISONS);
    let mut summary =
        String::from("| comparison | groups equal | groups compared |\n|---|---:|---:|\n");
    let mut body = String::new();
    let mut diffs = Vec::new();
    let mut groups = std::collections::BTreeMap::new();
    for (title, key, blocks) in sections {
        for b in blocks.iter() {
            for g in &b.groups {
                groups.insert(
                    format!("{key} | {} | {}", b.name, label(&g.group)),
                    (g.printed.clone(), g.derived.clone(), g.equal),
                );
            }
        }
        let (text, e, t) = render_comparisons(title, blocks);
        summary.push_str(&format!("| {title} | {e} | {t} |\n"));
        body.push_str(&text);
        if key == "table2" || key == "table3" || key == "table4" {
            for (k, g) in differences(key, blocks) {
                diffs.push((k, g.printed.clone(), g.derived.clone()));
            }
        }
    }
    report.push_str(&summary);
    report.push('\n');
    report.push_str(&body);
    Comparison {
        report,
        summary,
        differences: diffs,
        groups,
    }
}

#[test]
fn transcriptions_parse_and_cover_every_equation() {
    for (t, n) in [(TABLE2, 2), (TABLE3, 4), (TABLE4, 4)] {
        let f = parse_table_file(t).unwrap();
        assert_eq!(f.blocks.len(), n);
        assert!(
            f.header.iter().any(|h| h.contains("Repairs")),
            "header lists the repairs"
        );
    }
}

#[test]
fn comparison_report() {
    let c = compare_all();
    let mut s = insta::Settings::clone_current();
    s.set_prepend_module_to_snapshot(false);
    s.set_omit_expression(true);
    s.set_description("Printed Tables 2-4 of Hayes (1988) against the derivation, group by group");
    s.bind(|| insta::assert_snapshot!("thesis_comparison_report", c.report));
    for (k, p, d) in &c.differences {
        println!("{k}\n    printed: {p}\n    derived: {d}");
    }
}

fn render_errata(c: &Comparison, findings: &[Finding]) -> String {
    let mut s = String::from(
        "# Errata of Hayes (1988), Tables 2, 3 and 4\n\n\
         <!-- Generated by tests/tests/thesis_tables.rs from tests/thesis/table*.txt and \
         tests/thesis/findings.txt; do not edit by hand: edit those files and run \
         `HEADNECK_BLESS=1 cargo test -p headneck-tests --test thesis_tables`. -->\n\n",
    );
    s.push_str(
        "The thesis's printed energies (Table 2), nonlinear equations (Table 3) and linearized \
         equations (Table 4) were transcribed into the expression language \
         (`tests/thesis/table2.txt`, `table3.txt`, `table4.txt`; each header lists every OCR \
         repair and uncertain reading) and compared, group by group, with what the derivation \
         gives from the thesis's own kinematics (Appendix A) and energies: Lagrange's equations \
         of `HeadNeck4` for Table 3, and their Jacobian linearization about the operating \
         point for Table 4. A group is the coefficient of one acceleration, one velocity \
         product, one spring constant, g, or one base acceleration (for Table 4: one entry of \
         M0, C0, K0, B0, the constant r0, or a term of second order). Equality is decided \
         symbolically (the same canonical form) and confirmed by seeded random evaluation.\n\n",
    );
    s.push_str("## Summary\n\n");
    s.push_str(&c.summary);
    let count = |class: &str| findings.iter().filter(|f| f.class == class).count();
    s.push_str(&format!(
        "\n{} differences against the derivation, explained by {} findings: {} misprints and {} \
         substantive discrepancies; {} notes on how the thesis's linearization differs in \
         method.\n\n",
        c.differences.len(),
        count("misprint") + count("substantive"),
        count("misprint"),
        count("substantive"),
        count("method"),
    ));
    s.push_str("## Findings\n\n");
    for f in findings.iter().filter(|f| f.class != "method") {
        s.push_str(&format!("### {} ({}): {}\n\n", f.id, f.class, f.title));
        s.push_str("| group | printed | derived |\n|---|---|---|\n");
        for k in &f.covers {
            let (p, d, _) = &c.groups[k];
            s.push_str(&format!(
                "| {} | `{p}` | `{d}` |\n",
                k.replace(" | ", " / ")
            ));
        }
        s.push('\n');
        s.push_str(&f.evidence);
        s.push_str("\n\n");
        if let Some(e) = &f.equal_in {
            s.push_str(&format!(
                "*Machine-checked:* every group above is equal in the comparison `{e}`"
            ));
            if !f.zero_in_both.is_empty() {
                let zero: Vec<String> = f
                    .zero_in_both
                    .iter()
                    .map(|z| format!("`{}`", z.replace(" | ", " / ")))
                    .collect();
                s.push_str(&format!(
                    "; {} {} zero on both sides there (printed as zero, and absent from it)",
                    zero.join(" and "),
                    if zero.len() == 1 { "is" } else { "are" }
                ));
            }
            s.push_str(".\n\n");
        }
    }
    s.push_str("## How the thesis's linearization differs in method\n\n");
    for f in findings.iter().filter(|f| f.class == "method") {
        s.push_str(&format!("### {}: {}\n\n{}\n\n", f.id, f.title, f.evidence));
    }
    s.push_str("## Appendix: the full comparison\n\n");
    s.push_str(&c.report);
    s
}

/// What is wrong with a finding's machine-checked evidence: every covered group must be a
/// group of the `equal-in` comparison and equal there, except the groups the finding names in
/// `zero-in-both` (a covered group that is zero on both sides there, so the comparison has no
/// such group: Table 3 prints no such term and neither does the other side). A misspelled
/// comparison or group, or a group missing without being claimed zero, is an error.
fn equal_in_errors(c: &Comparison, f: &Finding) -> Vec<String> {
    let mut errors = Vec::new();
    let rest_of = |k: &str| {
        k.split_once(" | ")
            .map_or(String::new(), |r| r.1.to_string())
    };
    let covered: Vec<String> = f.covers.iter().map(|k| rest_of(k)).collect();
    let Some(other) = &f.equal_in else {
        if !f.zero_in_both.is_empty() {
            errors.push(format!("{}: `zero-in-both` without `equal-in`", f.id));
        }
        return errors;
    };
    if !COMPARISONS.contains(&other.as_str()) {
        errors.push(format!(
            "{}: `equal-in: {other}` is not a comparison (one of {COMPARISONS:?})",
            f.id
        ));
        return errors;
    }
    for z in &f.zero_in_both {
        if !covered.contains(z) {
            errors.push(format!(
                "{}: `zero-in-both: {z}` is not a covered group",
                f.id
            ));
        }
    }
    for (k, rest) in f.covers.iter().zip(&covered) {
        let key = format!("{other} | {rest}");
        let claimed_zero = f.zero_in_both.contains(rest);
        match (c.groups.get(&key), claimed_zero) {
            (Some((_, _, true)), false) => {}
            (Some((p, d, false)), _) => {
                errors.push(format!("{}: `{key}` is not equal: {p} vs {d}", f.id))
            }
            (Some((p, d, true)), true) => errors.push(format!(
                "{}: `{key}` is claimed zero on both sides but is {p} vs {d}",
                f.id
            )),
            // Absent from the comparison: zero on both sides there. The covered group's
            // printed side must be zero too (the same printed table is compared).
            (None, true) => {
                if c.groups.get(k).map(|g| g.0.as_str()) != Some("0") {
                    errors.push(format!("{}: `{k}` is printed, not zero", f.id));
                }
            }
            (None, false) => errors.push(format!(
                "{}: `{key}` is not a group of `{other}` (if it is zero on both sides there, \
                 say so with `zero-in-both: {rest}`)",
                f.id
            )),
        }
    }
    errors
}

#[test]
fn equal_in_evidence_cannot_pass_by_a_misspelling() {
    let c = compare_all();
    let findings = parse_findings(FINDINGS).unwrap();
    let t33 = findings.iter().find(|f| f.id == "T3-3").unwrap();
    assert!(equal_in_errors(&c, t33).is_empty());
    // A misspelled comparison.
    let mut bad = t33.clone();
    bad.equal_in = Some("table3-from-tabel2".into());
    assert_eq!(equal_in_errors(&c, &bad).len(), 1);
    // A group that is zero on both sides but not claimed so.
    let mut bad = t33.clone();
    bad.zero_in_both.pop();
    assert_eq!(equal_in_errors(&c, &bad).len(), 1);
    // A group claimed zero on both sides that is not.
    let mut bad = t33.clone();
    bad.zero_in_both
        .push("phi_n | coefficient of dt(dt(theta_h))".into());
    assert_eq!(equal_in_errors(&c, &bad).len(), 1);
    // A misspelled key is a parse error, not evidence text.
    for key in ["equal_in", "equal-in:x", "zero-in-bth"] {
        let text = format!("## X misprint\ntitle: t\n{key}: table3\n");
        assert!(parse_findings(&text).is_err(), "{key}");
    }
}

#[test]
fn every_difference_is_classified_and_the_errata_are_current() {
    let c = compare_all();
    let findings = parse_findings(FINDINGS).unwrap();
    let diff_keys: std::collections::BTreeSet<&String> =
        c.differences.iter().map(|d| &d.0).collect();
    let mut covered = std::collections::BTreeSet::new();
    let mut unproven = Vec::new();
    for f in &findings {
        for k in &f.covers {
            assert!(diff_keys.contains(k), "{}: `{k}` is not a difference", f.id);
            covered.insert(k.clone());
        }
        unproven.extend(equal_in_errors(&c, f));
    }
    assert!(
        unproven.is_empty(),
        "`equal-in` evidence that does not hold: {unproven:#?}"
    );
    let missing: Vec<&&String> = diff_keys
        .iter()
        .filter(|k| !covered.contains(**k))
        .collect();
    assert!(missing.is_empty(), "unclassified differences: {missing:#?}");
    let errata = render_errata(&c, &findings);
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/ERRATA.md");
    if std::env::var_os("HEADNECK_BLESS").is_some() {
        std::fs::write(path, &errata).unwrap();
    }
    let on_disk = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        on_disk == errata,
        "docs/ERRATA.md is out of date: run HEADNECK_BLESS=1 cargo test -p headneck-tests --test thesis_tables"
    );
}
