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
const READINGS: &str = include_str!("../thesis/readings.txt");
const ROOT_CAUSES: &str = include_str!("../thesis/root_causes.txt");
const SECTION3: &str = include_str!("../thesis/section3.txt");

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

/// The literal comparison (every glyph as printed).
fn compare_all() -> Comparison {
    compare_all_read(&[])
}

/// The comparison with the tables read under `readings` (empty: the literal reading).
fn compare_all_read(readings: &[Reading]) -> Comparison {
    let mut built = build_model(HEAD_NECK4_SOURCE, "HeadNeck4");
    let scope = thesis_scope();
    let pool = &mut built.pool;
    let eq = built.derived.equations.clone();
    let t2 = apply_readings("table2", &parse_table_file(TABLE2).unwrap(), readings).unwrap();
    let t3 = apply_readings("table3", &parse_table_file(TABLE3).unwrap(), readings).unwrap();
    let t4 = apply_readings("table4", &parse_table_file(TABLE4).unwrap(), readings).unwrap();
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

/// Whether the group `key` of the literal comparison is equal under the reading rule (absent
/// there: zero on both sides, equal).
fn equal_under_rule(rule: &Comparison, key: &str) -> bool {
    rule.groups.get(key).is_none_or(|g| g.2)
}

/// (groups compared, equal) of one table's comparison with the derivation.
fn table_counts(c: &Comparison, table: &str) -> (usize, usize) {
    let prefix = format!("{table} | ");
    let g: Vec<_> = c
        .groups
        .iter()
        .filter(|(k, _)| k.starts_with(&prefix))
        .collect();
    (g.len(), g.iter().filter(|(_, v)| v.2).count())
}

/// The rule's text: the header of readings.txt from "THE RULE." up to "Format:".
fn rule_text() -> String {
    let mut out = Vec::new();
    let mut on = false;
    for line in READINGS.lines() {
        let l = line.strip_prefix('#').unwrap_or("").trim();
        if l.starts_with("THE RULE.") {
            on = true;
        }
        if l.starts_with("Format:") {
            break;
        }
        if on {
            out.push(l);
        }
    }
    out.join(" ").split("  ").collect::<Vec<_>>().join(" ")
}

struct Errata<'a> {
    literal: &'a Comparison,
    rule: &'a Comparison,
    findings: &'a [Finding],
    causes: &'a [RootCause],
    readings: &'a [Reading],
    section3_reached: bool,
}

fn render_errata(e: &Errata) -> String {
    let (c, rule, findings) = (e.literal, e.rule, e.findings);
    let mut s = String::from(
        "# Errata of Hayes (1988), Tables 2, 3 and 4\n\n\
         <!-- Generated by tests/tests/thesis_tables.rs from tests/thesis/table*.txt, \
         tests/thesis/findings.txt, tests/thesis/root_causes.txt and tests/thesis/readings.txt; \
         do not edit by hand: edit those files and run \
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
    // Counts.
    let diffs: Vec<&String> = c.differences.iter().map(|d| &d.0).collect();
    let ambiguous_groups = diffs.iter().filter(|k| equal_under_rule(rule, k)).count();
    let count_c = |class: &str| e.causes.iter().filter(|r| r.class == class).count();
    let count_f = |class: &str| findings.iter().filter(|f| f.class == class).count();
    s.push_str("## Summary\n\n");
    s.push_str(&format!(
        "- {} groups differ from the derivation in the literal reading of the three tables.\n\
         - {} of them exist only under the literal reading of an ambiguous glyph and disappear \
         under the reading rule: they are OCR-ambiguous ({} findings) and not counted as errors.\n\
         - The other {} are explained by {} findings with {} distinct root causes: {} \
         substantive (they reach the linear model of Appendix B / Table 4) and {} misprints \
         (they do not). Findings: {} substantive, {} misprint.\n\
         - Section III's equation, the model ONEEQ evaluates, is {} by any root cause (test \
         `section_iii_is_the_reduction_of_the_derivation`).\n\
         - {} notes on how the thesis's linearization differs in method.\n\n",
        diffs.len(),
        ambiguous_groups,
        count_f("ocr-ambiguous"),
        diffs.len() - ambiguous_groups,
        count_f("misprint") + count_f("substantive"),
        e.causes.len(),
        count_c("substantive"),
        count_c("misprint"),
        count_f("substantive"),
        count_f("misprint"),
        if e.section3_reached {
            "reached"
        } else {
            "not reached"
        },
        count_f("method"),
    ));
    s.push_str(
        "| table | groups compared | equal, literal reading | equal under the reading rule |\n\
         |---|---:|---:|---:|\n",
    );
    for (t, title) in [
        ("table2", "Table 2 (energies)"),
        ("table3", "Table 3 (nonlinear equations)"),
        ("table4", "Table 4 (linearized equations)"),
    ] {
        let (n, eq) = table_counts(c, t);
        let (nr, eqr) = table_counts(rule, t);
        s.push_str(&format!("| {title} | {n} | {eq} | {eqr} of {nr} |\n"));
    }
    s.push_str("\nAll comparisons of the literal reading:\n\n");
    s.push_str(&c.summary);
    // Root causes.
    s.push_str(
        "\n## Root causes, by consequence\n\n\
         A root cause is substantive when it reaches what the thesis used downstream: the linear \
         model of Appendix B (Table 4) or Section III's equation, which ONEEQ.FOR evaluates. \
         Which tables it reaches is computed from the groups its findings cover; whether \
         Appendix A's final equations (D) carry it is read from the thesis (the lines are \
         cited). Each consequence is measured on Table 4 as read by the rule, evaluated with \
         the default assumptions of the case study (geometric operating point; 4-DOF spring \
         for a 5 Hz mode unless stated).\n\n\
         | root cause | class | findings | groups | Table 2 | Table 3 | Appendix A (D) | Table 4 | Section III, ONEEQ |\n\
         |---|---|---|---:|---|---|---|---|---|\n",
    );
    let mut details = String::new();
    for r in e.causes {
        let fs: Vec<&Finding> = findings
            .iter()
            .filter(|f| f.root_cause.as_deref() == Some(r.id.as_str()))
            .collect();
        let keys: std::collections::BTreeSet<&String> = fs.iter().flat_map(|f| &f.covers).collect();
        let reaches = |t: &str| {
            if keys.iter().any(|k| k.starts_with(&format!("{t} | "))) {
                "yes"
            } else {
                "no"
            }
        };
        let ids: Vec<&str> = fs.iter().map(|f| f.id.as_str()).collect();
        let app_a = r.appendix_a.split(':').next().unwrap_or("");
        s.push_str(&format!(
            "| {}: {} | {} | {} | {} | {} | {} | {app_a} | {} | {} |\n",
            r.id,
            r.title,
            r.class,
            ids.join(", "),
            keys.len(),
            reaches("table2"),
            reaches("table3"),
            reaches("table4"),
            if e.section3_reached { "yes" } else { "no" },
        ));
        details.push_str(&format!(
            "### {} ({}): {}\n\n{}\n\nAppendix A (D): {}.\n\n*Measured:* {}\n\n",
            r.id,
            r.class,
            r.title,
            r.text,
            r.appendix_a,
            consequence(&r.check, rule, &fs)
        ));
    }
    s.push('\n');
    s.push_str(&details);
    // The reading rule.
    s.push_str("## The reading rule for OCR-ambiguous glyphs\n\n");
    s.push_str(&rule_text());
    s.push_str(
        "\n\nThe alternative readings the rule admits (`tests/thesis/readings.txt`; the test \
         `every_reading_changes_only_glyphs_of_its_class_and_matches_a_printed_term` checks \
         that each changes only glyphs of its class):\n\n\
         | table | equation | printed | read as | class | other printing |\n|---|---|---|---|---|---|\n",
    );
    for r in e.readings {
        s.push_str(&format!(
            "| {} | {} | `{}` | `{}` | {} | {} |\n",
            r.table, r.block, r.literal, r.alternative, r.class, r.printing
        ));
    }
    s.push('\n');
    let render_finding = |s: &mut String, f: &Finding| {
        s.push_str(&format!("### {} ({}): {}\n\n", f.id, f.class, f.title));
        s.push_str("| group | printed | derived | under the rule |\n|---|---|---|---|\n");
        for k in &f.covers {
            let (p, d, _) = &c.groups[k];
            let under = if equal_under_rule(rule, k) {
                "equal"
            } else {
                "differs"
            };
            s.push_str(&format!(
                "| {} | `{p}` | `{d}` | {under} |\n",
                k.replace(" | ", " / ")
            ));
        }
        s.push('\n');
        if let Some(rc) = &f.root_cause {
            s.push_str(&format!("Root cause: {rc}. "));
        }
        s.push_str(&f.evidence);
        s.push_str("\n\n");
        if let Some(eq) = &f.equal_in {
            s.push_str(&format!(
                "*Machine-checked:* every group above is equal in the comparison `{eq}`"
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
    };
    s.push_str(
        "## OCR-ambiguous differences (not counted as errors)\n\n\
         Each of these exists only under the literal reading of a glyph that another printing of \
         the same term reads otherwise; the column `under the rule` shows which groups \
         disappear (a group that still differs is explained by a counted finding as well).\n\n",
    );
    for f in findings.iter().filter(|f| f.class == "ocr-ambiguous") {
        render_finding(&mut s, f);
    }
    s.push_str("## Findings (counted)\n\n");
    for f in findings
        .iter()
        .filter(|f| f.class == "substantive" || f.class == "misprint")
    {
        render_finding(&mut s, f);
    }
    s.push_str("## How the thesis's linearization differs in method\n\n");
    for f in findings.iter().filter(|f| f.class == "method") {
        s.push_str(&format!("### {}: {}\n\n{}\n\n", f.id, f.title, f.evidence));
    }
    s.push_str("## Appendix: the full comparison (literal reading)\n\n");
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

/// What is wrong with the classification by consequence: every difference is explained; one
/// that disappears under the reading rule only by OCR-ambiguous findings, one that does not by
/// at least one counted finding; a counted finding has a root cause of its class; a root cause
/// is substantive exactly when its findings reach Table 4.
fn classification_errors(
    literal: &Comparison,
    rule: &Comparison,
    findings: &[Finding],
    causes: &[RootCause],
) -> Vec<String> {
    let mut errors = Vec::new();
    for (k, _, _) in &literal.differences {
        let fs: Vec<&Finding> = findings.iter().filter(|f| f.covers.contains(k)).collect();
        let counted = fs.iter().any(|f| f.class != "ocr-ambiguous");
        if equal_under_rule(rule, k) && counted {
            errors.push(format!(
                "`{k}` disappears under the reading rule but is counted"
            ));
        }
        if !equal_under_rule(rule, k) && !counted {
            errors.push(format!(
                "`{k}` stands under the reading rule but no counted finding covers it"
            ));
        }
    }
    for f in findings {
        match (f.class.as_str(), &f.root_cause) {
            ("ocr-ambiguous", None) => {
                if !f.covers.iter().any(|k| equal_under_rule(rule, k)) {
                    errors.push(format!(
                        "{}: no covered group disappears under the rule",
                        f.id
                    ));
                }
            }
            ("method", None) => {}
            ("misprint" | "substantive", Some(rc)) => match causes.iter().find(|r| &r.id == rc) {
                Some(r) if r.class == f.class => {}
                Some(r) => errors.push(format!(
                    "{}: class {} but {rc} is {}",
                    f.id, f.class, r.class
                )),
                None => errors.push(format!("{}: unknown root cause {rc}", f.id)),
            },
            _ => errors.push(format!(
                "{}: a {} finding with root cause {:?}",
                f.id, f.class, f.root_cause
            )),
        }
    }
    for r in causes {
        let fs: Vec<&Finding> = findings
            .iter()
            .filter(|f| f.root_cause.as_deref() == Some(r.id.as_str()))
            .collect();
        if fs.is_empty() {
            errors.push(format!("{}: no finding", r.id));
        }
        let reaches4 = fs
            .iter()
            .flat_map(|f| &f.covers)
            .any(|k| k.starts_with("table4 | "));
        if reaches4 != (r.class == "substantive") {
            errors.push(format!(
                "{}: class {} but it {} Table 4",
                r.id,
                r.class,
                if reaches4 {
                    "reaches"
                } else {
                    "does not reach"
                }
            ));
        }
    }
    errors
}

#[test]
fn every_difference_is_classified_and_the_errata_are_current() {
    let c = compare_all();
    let rs = readings();
    let rule = compare_all_read(&rs);
    let findings = parse_findings(FINDINGS).unwrap();
    let causes = parse_root_causes(ROOT_CAUSES).unwrap();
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
    let errors = classification_errors(&c, &rule, &findings, &causes);
    assert!(errors.is_empty(), "classification: {errors:#?}");
    // The check can fail: an OCR-ambiguous finding reclassified as a misprint is caught, and so
    // is a root cause whose class does not follow from its reach.
    let mut bad = findings.clone();
    let t41 = bad.iter_mut().find(|f| f.id == "T4-1").unwrap();
    t41.class = "misprint".into();
    t41.root_cause = Some("RC5".into());
    assert!(!classification_errors(&c, &rule, &bad, &causes).is_empty());
    let mut bad = causes.clone();
    bad.iter_mut().find(|r| r.id == "RC4").unwrap().class = "misprint".into();
    assert!(!classification_errors(&c, &rule, &findings, &bad).is_empty());

    let errata = render_errata(&Errata {
        literal: &c,
        rule: &rule,
        findings: &findings,
        causes: &causes,
        readings: &rs,
        section3_reached: !section_iii_differences()
            .iter()
            .all(|k| k == SECTION3_DROPPED),
    });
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

/// The README's summary of the errata quotes counts of the generated document: every "N of M"
/// and every other number it quotes must be in docs/ERRATA.md.
#[test]
fn readme_errata_summary_quotes_the_document() {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../README.md"))
        .expect("README.md is readable");
    let start = readme
        .find("## The thesis's tables, checked term by term")
        .expect("the README has the tables section");
    let end = start
        + readme[start..]
            .find("## The analyses")
            .expect("next section");
    let summary = &readme[readme[start..end].find("In short:").unwrap() + start..end];
    let errata =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/ERRATA.md")).unwrap();
    let words: Vec<&str> = summary
        .split(|c: char| !c.is_ascii_alphanumeric())
        .filter(|w| !w.is_empty())
        .collect();
    let mut checked = 0;
    for (i, w) in words.iter().enumerate() {
        if !w.chars().all(|c| c.is_ascii_digit()) {
            continue;
        }
        let phrase = if words.get(i + 1) == Some(&"of") {
            format!("{w} of {}", words[i + 2])
        } else {
            w.to_string()
        };
        // A bare number must be a whole word of the document; "N of M" a phrase of it.
        let found = if phrase.contains(" of ") {
            errata.contains(&phrase)
        } else {
            errata
                .split(|c: char| !c.is_ascii_alphanumeric())
                .any(|t| t == phrase)
        };
        assert!(
            found,
            "README quotes `{phrase}`, which docs/ERRATA.md does not say"
        );
        checked += 1;
    }
    assert!(
        checked >= 8,
        "the scan found the summary's numbers ({checked})"
    );
}

// ---------------------------------------------------------------------------------------------
// Section III's equation against the reduction of the derivation (issue #11, item 3).

/// The one group in which Section III's equation differs from the derivation's reduction.
const SECTION3_DROPPED: &str = "coefficient of dt(dt(x))";

/// The derivation's theta_H equation reduced as Section III does: the neck held upright and
/// still (theta_N = phi_N = 0 with their rates), the head in the sagittal plane (phi_H = 0),
/// no lateral input (y = 0), theta_H = theta_H0 + deviation, expanded to first order in the
/// deviation with the base input kept exactly (so products of input and deviation stay).
/// Returns the groups that differ from Section III's printed equation, and checks the dropped
/// product.
fn section_iii_differences() -> Vec<String> {
    let mut built = build_model(HEAD_NECK4_SOURCE, "HeadNeck4");
    let scope = thesis_scope();
    let pool = &mut built.pool;
    let r = built.derived.equations.residual[2];
    let t = parse_table_file(SECTION3).unwrap();
    let printed = parse_block(pool, &scope, &t.blocks[0]).unwrap().total;
    let zero = pool.zero();
    let mut map = std::collections::HashMap::new();
    let find = |pool: &derivation::Pool, n: &str, k: derivation::SymbolKind, o: u8| {
        pool.find_symbol(n, k, o)
    };
    use derivation::SymbolKind::{Coordinate, Excitation};
    for q in ["theta_n", "phi_n", "phi_h"] {
        for o in 0..=2 {
            if let Some(sym) = find(pool, q, Coordinate, o) {
                map.insert(sym, zero);
            }
        }
    }
    for o in 0..=2 {
        if let Some(sym) = find(pool, "y", Excitation, o) {
            map.insert(sym, zero);
        }
    }
    let th = find(pool, "theta_h", Coordinate, 0).unwrap();
    let th0 = pool.symbol(th).operating_point();
    let th0 = pool.symbol_expr(th0);
    let thx = pool.sym(th);
    let shifted = pool.add(th0, thx);
    map.insert(th, shifted);
    let reduced = pool.substitute(r, &map);
    let reduced = pool.taylor1(reduced, &[th], &[zero]);
    let reduced = pool.simplify(reduced);
    let cmp = compare_equation(pool, "theta_h", printed, reduced);
    let differing: Vec<String> = cmp
        .groups
        .iter()
        .filter(|g| !g.equal)
        .map(|g| label(&g.group).to_string())
        .collect();
    // The dropped product: derived - printed = - m_H L_H sin(theta_H0) theta_H x''.
    let gp = equation_groups(pool, printed);
    let gd = equation_groups(pool, reduced);
    let pick = |g: &std::collections::BTreeMap<String, derivation::Id>| {
        g.iter()
            .find(|(k, _)| label(k) == SECTION3_DROPPED)
            .map(|(_, v)| *v)
            .unwrap()
    };
    let (xp, xd) = (pick(&gp), pick(&gd));
    // A group is the coefficient of its acceleration.
    let product =
        derivation::parse::parse_scalar(pool, &scope, "-m_h * len_h * sin(theta_h_0) * theta_h")
            .unwrap();
    let expected = pool.add(xp, product);
    assert!(
        derivation::equality::equal(pool, expected, xd),
        "the x'' group differs by more than the dropped product"
    );
    differing
}

#[test]
fn section_iii_is_the_reduction_of_the_derivation() {
    // Section III's equation follows from the 4-DOF equations with the neck upright and still,
    // the head in the sagittal plane and no lateral input, to first order in the deviation,
    // except that it keeps the product z'' theta_H and drops the product x'' theta_H
    // (- m_H L_H sin(theta_H0) theta_H x''): a second-order product kept for one input and not
    // for the other. No root cause of the errata reaches it.
    assert_eq!(
        section_iii_differences(),
        vec![SECTION3_DROPPED.to_string()]
    );
}

// ---------------------------------------------------------------------------------------------
// The reading rule (tests/thesis/readings.txt).

/// One alternative reading the rule admits: in `block` of `table`, `literal` may be read as
/// `alternative` (a glyph of `class` that `printing` reads so).
#[derive(Debug, Clone)]
struct Reading {
    table: String,
    block: String,
    literal: String,
    alternative: String,
    class: String,
    printing: String,
}

/// The glyph classes of the reading rule.
const GLYPH_CLASSES: [&str; 3] = ["case", "subscript", "dots"];

fn parse_readings(text: &str) -> Result<Vec<Reading>, String> {
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let parts: Vec<&str> = line.split(" | ").map(str::trim).collect();
        let [table, block, change, class, printing] = parts[..] else {
            return Err(format!(
                "line {}: expected 5 fields separated by ` | `",
                i + 1
            ));
        };
        let Some((literal, alternative)) = change.split_once(" => ") else {
            return Err(format!("line {}: no `=>` in `{change}`", i + 1));
        };
        if !GLYPH_CLASSES.contains(&class) {
            return Err(format!("line {}: unknown glyph class `{class}`", i + 1));
        }
        if printing.is_empty() {
            return Err(format!("line {}: no printing cited", i + 1));
        }
        out.push(Reading {
            table: table.into(),
            block: block.into(),
            literal: literal.trim().into(),
            alternative: alternative.trim().into(),
            class: class.into(),
            printing: printing.into(),
        });
    }
    Ok(out)
}

/// Identifiers and single other characters, spaces dropped.
fn glyph_tokens(s: &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    let mut word = String::new();
    for c in s.chars() {
        if c.is_ascii_alphanumeric() || c == '_' {
            word.push(c);
            continue;
        }
        if !word.is_empty() {
            out.push(std::mem::take(&mut word));
        }
        if !c.is_whitespace() {
            out.push(c.to_string());
        }
    }
    if !word.is_empty() {
        out.push(word);
    }
    out
}

/// Why `r` is not a re-reading of glyphs of its class only (`None`: it is). A case change is
/// `l_x` <-> `len_x` (the transcriptions write L as `len`); a subscript change is the last
/// letter `n` <-> `h` of an identifier; a dots change adds or removes `dt(` ... `)`.
fn reading_error(r: &Reading) -> Option<String> {
    let (a, b) = (glyph_tokens(&r.literal), glyph_tokens(&r.alternative));
    if r.class == "dots" {
        let strip = |t: &[String]| -> String { t.concat().replace("dt(", "(") };
        return (strip(&a) != strip(&b)).then(|| format!("`{}` changes more than dots", r.literal));
    }
    if a.len() != b.len() {
        return Some(format!(
            "`{}` and `{}` differ in length",
            r.literal, r.alternative
        ));
    }
    let mut changed = 0;
    for (x, y) in a.iter().zip(&b) {
        if x == y {
            continue;
        }
        changed += 1;
        let ok = match r.class.as_str() {
            "case" => {
                let lower = |s: &str| s.strip_prefix("l_").map(str::to_string);
                let upper = |s: &str| s.strip_prefix("len_").map(str::to_string);
                (lower(x).is_some() && lower(x) == upper(y))
                    || (upper(x).is_some() && upper(x) == lower(y))
            }
            _ => {
                x.len() == y.len()
                    && x[..x.len() - 1] == y[..y.len() - 1]
                    && matches!(
                        (x.chars().last(), y.chars().last()),
                        (Some('n'), Some('h')) | (Some('h'), Some('n'))
                    )
            }
        };
        if !ok {
            return Some(format!("`{x}` -> `{y}` is not a {} change", r.class));
        }
    }
    (changed == 0).then(|| format!("`{}` changes nothing", r.literal))
}

/// `file` with every reading of `table` applied (each must match a term of its block).
fn apply_readings(
    table: &str,
    file: &TableFile,
    readings: &[Reading],
) -> Result<TableFile, String> {
    let mut out = file.clone();
    for r in readings.iter().filter(|r| r.table == table) {
        let b = out
            .blocks
            .iter_mut()
            .find(|b| b.name == r.block)
            .ok_or(format!("{table}: no block `{}`", r.block))?;
        let mut hits = 0;
        for (_, text) in b.lines.iter_mut() {
            if text.contains(&r.literal) {
                *text = text.replace(&r.literal, &r.alternative);
                hits += 1;
            }
        }
        if hits == 0 {
            return Err(format!(
                "{table} | {}: `{}` is not printed",
                r.block, r.literal
            ));
        }
    }
    Ok(out)
}

fn readings() -> Vec<Reading> {
    parse_readings(READINGS).unwrap()
}

#[test]
fn every_reading_changes_only_glyphs_of_its_class_and_matches_a_printed_term() {
    let rs = readings();
    assert!(!rs.is_empty());
    let errors: Vec<String> = rs.iter().filter_map(reading_error).collect();
    assert!(errors.is_empty(), "{errors:#?}");
    for t in ["table2", "table3", "table4"] {
        let text = match t {
            "table2" => TABLE2,
            "table3" => TABLE3,
            _ => TABLE4,
        };
        apply_readings(t, &parse_table_file(text).unwrap(), &rs).unwrap();
    }
    // The check can fail: a sign or a sin/cos change is not a glyph re-reading, and a
    // reading that matches no printed term is an error.
    let mut bad = rs[0].clone();
    bad.alternative = bad.alternative.replacen('+', "-", 1);
    assert!(reading_error(&bad).is_some());
    let mut bad = rs[1].clone();
    bad.class = "subscript".into();
    assert!(reading_error(&bad).is_some(), "l_n/len_n is a case change");
    let mut bad = rs[1].clone();
    bad.literal = "m_n * len_q".into();
    assert!(apply_readings("table3", &parse_table_file(TABLE3).unwrap(), &[bad]).is_err());
}

// ---------------------------------------------------------------------------------------------
// Root causes (tests/thesis/root_causes.txt) and their consequences in the linear model.

/// One root cause: a single error of the thesis that one or more findings express.
#[derive(Debug, Clone)]
struct RootCause {
    id: String,
    class: String,
    title: String,
    appendix_a: String,
    check: String,
    text: String,
}

fn parse_root_causes(text: &str) -> Result<Vec<RootCause>, String> {
    let mut out: Vec<RootCause> = Vec::new();
    for (i, line) in text.lines().enumerate() {
        if let Some(head) = line.strip_prefix("## ") {
            let (id, class) = head
                .split_once(' ')
                .ok_or(format!("line {}: `## <id> <class>`", i + 1))?;
            if !["substantive", "misprint"].contains(&class.trim()) {
                return Err(format!("line {}: unknown class `{class}`", i + 1));
            }
            out.push(RootCause {
                id: id.into(),
                class: class.trim().into(),
                title: String::new(),
                appendix_a: String::new(),
                check: String::new(),
                text: String::new(),
            });
            continue;
        }
        if line.starts_with('#') || line.trim().is_empty() {
            continue;
        }
        let r = out
            .last_mut()
            .ok_or(format!("line {}: text before the first root cause", i + 1))?;
        if let Some(t) = line.strip_prefix("title: ") {
            r.title = t.trim().into();
        } else if let Some(t) = line.strip_prefix("appendix-a: ") {
            r.appendix_a = t.trim().into();
        } else if let Some(t) = line.strip_prefix("check: ") {
            r.check = t.trim().into();
        } else if line.split_once(':').is_some_and(|(w, rest)| {
            !w.contains(' ')
                && rest.starts_with(' ')
                && w.chars().all(|c| c.is_ascii_lowercase() || c == '-')
        }) {
            return Err(format!("line {}: unknown key in `{line}`", i + 1));
        } else {
            if !r.text.is_empty() {
                r.text.push(' ');
            }
            r.text.push_str(line.trim());
        }
    }
    for r in &out {
        if r.title.is_empty() || r.appendix_a.is_empty() || r.check.is_empty() {
            return Err(format!("{}: needs title, appendix-a and check", r.id));
        }
    }
    Ok(out)
}

const COORDS: [&str; 4] = ["theta_n", "phi_n", "theta_h", "phi_h"];
const CHANNELS: [&str; 3] = ["x", "y", "z"];

/// The printed and derived values of Table 4 group `key` (`block | group`) in comparison `c`
/// for one helmet case at spring `beta` (N m/rad), at the geometric operating point.
struct CaseEval {
    params: model::models::HeadNeck4Parameters,
    q0: [f64; 4],
}

impl CaseEval {
    fn new(case: thesis::data::HelmetCase, beta: Option<f64>) -> CaseEval {
        let a = thesis::case::Assumptions::default();
        let props = thesis::case::properties(case, &a).unwrap();
        let beta = beta.unwrap_or_else(|| {
            thesis::helmet_study::beta_for_frequency(
                &props,
                thesis::study::ModelKind::FourDof,
                5.0,
                &a,
            )
            .unwrap()
            .beta
        });
        let q = props.operating_point();
        CaseEval {
            params: props.head_neck4(beta, &a),
            q0: [q[0], q[1], q[2], q[3]],
        }
    }

    /// Evaluates expressions written in the expression language (the comparison's strings).
    fn eval(&self, exprs: &[&str]) -> Vec<f64> {
        use model::ParameterSet;
        let mut pool = derivation::Pool::new();
        let scope = thesis_scope();
        let ids: Vec<_> = exprs
            .iter()
            .map(|e| derivation::parse::parse_scalar(&mut pool, &scope, e).unwrap())
            .collect();
        let state = headneck_tests::State {
            coordinates: &COORDS,
            channels: &CHANNELS,
            q: &self.q0,
            qd: &[0.0; 4],
            qdd: &[0.0; 4],
            base: ([0.0; 3], [0.0; 3], [0.0; 3]),
        };
        let p = &self.params;
        let env = headneck_tests::bind_state(&pool, &|n| p.get(n), &state);
        ids.iter().map(|&i| pool.eval(i, &env).unwrap()).collect()
    }

    /// (printed, derived) of a Table 4 group of `c`, zero where neither side has it.
    fn entry(&self, c: &Comparison, block: &str, group: &str) -> (f64, f64) {
        let key = format!("table4 | {block} | {group}");
        match c.groups.get(&key) {
            Some((p, d, _)) => {
                let v = self.eval(&[p, d]);
                (v[0], v[1])
            }
            None => (0.0, 0.0),
        }
    }

    /// M0 and K0 of Table 4's groups: (printed, derived).
    fn matrices(&self, c: &Comparison) -> [[[f64; 4]; 4]; 4] {
        let mut out = [[[0.0; 4]; 4]; 4];
        for (i, qi) in COORDS.iter().enumerate() {
            for (j, qj) in COORDS.iter().enumerate() {
                let m = self.entry(c, qi, &format!("M0: coefficient of dt(dt({qj}))"));
                let k = self.entry(c, qi, &format!("K0: coefficient of {qj}"));
                out[0][i][j] = m.0;
                out[1][i][j] = m.1;
                out[2][i][j] = k.0;
                out[3][i][j] = k.1;
            }
        }
        out
    }
}

/// Characteristic exponents of `M q'' + K q = 0`: eigenvalues lambda of M^-1 K; a negative
/// lambda is a real exponent sqrt(-lambda) (a diverging mode), a positive one a frequency.
/// Returns (natural frequencies Hz, sorted; growth rates 1/s of diverging modes, sorted).
fn exponents(m: &[[f64; 4]; 4], k: &[[f64; 4]; 4]) -> (Vec<f64>, Vec<f64>) {
    use nalgebra::Matrix4;
    let mm = Matrix4::from_fn(|i, j| m[i][j]);
    let kk = Matrix4::from_fn(|i, j| k[i][j]);
    let a = mm.try_inverse().expect("M0 invertible") * kk;
    let mut freq = Vec::new();
    let mut grow = Vec::new();
    for l in a.complex_eigenvalues().iter() {
        assert!(
            l.im.abs() < 1e-6 * l.re.abs().max(1.0),
            "complex lambda {l}"
        );
        if l.re > 0.0 {
            freq.push(l.re.sqrt() / (2.0 * std::f64::consts::PI));
        } else {
            grow.push((-l.re).sqrt());
        }
    }
    freq.sort_by(f64::total_cmp);
    grow.sort_by(f64::total_cmp);
    (freq, grow)
}

fn hz_list(v: &[f64]) -> String {
    v.iter()
        .map(|f| format!("{f:.2}"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn range(v: &[f64], digits: usize) -> String {
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if format!("{lo:.digits$}") == format!("{hi:.digits$}") {
        format!("{lo:.digits$}")
    } else {
        format!("{lo:.digits$} to {hi:.digits$}")
    }
}

/// The measured consequence of a root cause in the linear model (Table 4 read by the rule,
/// evaluated with the default assumptions), as the sentence the errata print. Panics when the
/// consequence the root cause claims is not there.
fn consequence(check: &str, rule: &Comparison, findings: &[&Finding]) -> String {
    use thesis::data::HelmetCase;
    let cases = HelmetCase::ALL;
    match check {
        "coupling-sign" => {
            let mut zero = Vec::new();
            let mut text = String::new();
            for case in cases {
                let e = CaseEval::new(case, None);
                let (p, d) = e.entry(rule, "phi_n", "M0: coefficient of dt(dt(theta_h))");
                if e.q0[1] == e.q0[3] {
                    assert!(p.abs() < 1e-15 && d.abs() < 1e-15, "{case:?}: {p} {d}");
                    zero.push(case.name());
                    continue;
                }
                assert!(
                    (p + d).abs() < 1e-12 * d.abs() && d.abs() > 1e-6,
                    "{case:?}: {p} {d}"
                );
                let mut mats = e.matrices(rule);
                let derived = exponents(&mats[1], &mats[3]);
                // Only this entry (and its symmetric partner) as printed.
                mats[1][1][2] = p;
                mats[1][2][1] = e
                    .entry(rule, "theta_h", "M0: coefficient of dt(dt(phi_n))")
                    .0;
                let printed = exponents(&mats[1], &mats[3]);
                text = format!(
                    "M0[phi_N][theta_H] is {d:.3e} kg m^2 derived and {p:.3e} printed for the {} \
                     helmet (phi_H0 = {:.1} deg); with the 4-DOF spring for 5 Hz ({:.1} N cm/rad) \
                     the printed sign moves the natural frequencies from {} Hz to {} Hz",
                    case.name(),
                    e.q0[3].to_degrees(),
                    e.params.beta_theta_h * 100.0,
                    hz_list(&derived.0),
                    hz_list(&printed.0),
                );
            }
            format!(
                "{text}. It is zero on both sides for the {} helmets (phi_N0 = phi_H0 = 0).",
                zero.join(", ")
            )
        }
        "negative-inertia" => {
            let mut rates = Vec::new();
            for case in cases {
                let e = CaseEval::new(case, None);
                let (p, d) = e.entry(rule, "phi_h", "M0: coefficient of dt(dt(phi_h))");
                assert!(
                    p < 0.0 && d > 0.0 && (p + d).abs() < 1e-12,
                    "{case:?}: {p} {d}"
                );
                let mut mats = e.matrices(rule);
                let derived = exponents(&mats[1], &mats[3]);
                assert!(derived.1.is_empty(), "{case:?}: derived model unstable");
                mats[1][3][3] = p;
                let printed = exponents(&mats[1], &mats[3]);
                assert_eq!(printed.1.len(), 1, "{case:?}: one diverging mode");
                rates.push(printed.1[0]);
            }
            let e = CaseEval::new(HelmetCase::Center, None);
            let (p, _) = e.entry(rule, "phi_h", "M0: coefficient of dt(dt(phi_h))");
            format!(
                "M0[phi_H][phi_H] is printed negative ({p:.3e} kg m^2 for the center helmet). With \
                 the derived M0 and K0 (4-DOF spring for 5 Hz) every mode oscillates; with this \
                 one entry as printed, exactly one mode diverges, growth rate {} 1/s over the \
                 five helmets (e-folding time {} s).",
                range(&rates, 2),
                range(&rates.iter().map(|r| 1.0 / r).collect::<Vec<_>>(), 3),
            )
        }
        "wrong-coordinate" => {
            let mut printed = Vec::new();
            let mut side = String::new();
            for case in cases {
                let e = CaseEval::new(case, None);
                let (p, d) = e.entry(rule, "phi_h", "B0: coefficient of dt(dt(x))");
                let ml = e.params.m_h * e.params.len_h;
                if e.q0[3] == 0.0 {
                    assert!(d.abs() < 1e-15 && p.abs() > 0.9 * ml, "{case:?}: {p} {d}");
                    printed.push(p / ml);
                } else {
                    side = format!(
                        "; for the {} helmet (phi_H0 = {:.1} deg) it is {p:.4} kg m printed against \
                         {d:.4} kg m derived",
                        case.name(),
                        e.q0[3].to_degrees()
                    );
                }
            }
            format!(
                "The fore-aft input x'' drives phi_H with B0[phi_H][x] = {} m_H L_H (printed) \
                 where the derivation gives 0, for the four sagittal helmets{side}.",
                range(&printed, 3),
            )
        }
        "no-gravity-stiffness" => {
            let mut lost = Vec::new();
            let mut ratio = Vec::new();
            for case in cases {
                let e = CaseEval::new(case, Some(1.5));
                let (p, d) = e.entry(rule, "theta_h", "K0: coefficient of theta_h");
                assert!((p - 1.5).abs() < 1e-12, "{case:?}: printed K0 = beta: {p}");
                assert!(
                    d < 0.0,
                    "{case:?}: derived K0 at Table 7's spring is negative: {d}"
                );
                lost.push((p - d) * 100.0);
                let (bp, bd) = e.entry(rule, "theta_h", "B0: coefficient of dt(dt(z))");
                ratio.push(bp / bd);
            }
            let t7: Vec<f64> = thesis::data::TABLE7
                .iter()
                .map(|r| r.dynamic_n_cm)
                .collect();
            assert!(t7.iter().all(|b| lost.iter().all(|l| b < l)));
            format!(
                "K0[theta_H][theta_H] is printed as beta_thetaH; the derivation subtracts m_H g L_H \
                 cos theta_H0 = {} N cm/rad, more than every spring of Table 7 ({} N cm/rad). At \
                 beta_thetaH = 150 N cm/rad the derived entry is negative for all five helmets (statically \
                 unstable) and the printed one positive (it oscillates). The z'' gain \
                 B0[theta_H][z] is printed {} times the derived.",
                range(&lost, 1),
                range(&t7, 1),
                range(&ratio, 3),
            )
        }
        "energy-only" => {
            for f in findings {
                for k in &f.covers {
                    assert!(k.starts_with("table2 | "), "{}: {k}", f.id);
                }
            }
            let key = "table3 | theta_n | coefficient of dt(dt(phi_h))";
            let g = &rule.groups[key];
            assert!(g.2, "{key} differs");
            format!(
                "Only Table 2 differs: the coefficient of phi_H'' in the theta_N equation, which \
                 this product of T produces, is equal to the derivation's in Table 3 (`{}`).",
                g.0
            )
        }
        "velocity-products-only" => {
            let mut n = 0;
            for f in findings {
                for k in &f.covers {
                    let group = k.rsplit(" | ").next().unwrap();
                    let rest = group.strip_prefix("coefficient of ").unwrap();
                    assert!(
                        !rest.contains("dt(dt(") && rest.starts_with("dt("),
                        "{}: `{k}` is not a velocity product",
                        f.id
                    );
                    n += 1;
                }
            }
            format!(
                "All {n} groups are velocity products, which vanish in the Jacobian \
                 linearization (C0 = 0 on both sides): Table 4 and Section III do not carry them."
            )
        }
        other => panic!("unknown consequence check `{other}`"),
    }
}
