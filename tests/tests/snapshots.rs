//! Snapshots of what a reviewer reads when an energy definition changes: the derived
//! equations in the layout of the thesis's Table 3 (plain text and LaTeX), the linearized
//! equations in Table 4's layout, and the generated Rust code of the models. Review changes
//! with `cargo insta review`; CI fails on any unreviewed change.

use headneck_tests::lagrangian_input;
use model::models::CATALOG;

fn settings(description: &str) -> insta::Settings {
    let mut s = insta::Settings::clone_current();
    s.set_description(description);
    s.set_omit_expression(true);
    s.set_prepend_module_to_snapshot(false);
    s
}

/// Checks one snapshot without stopping at the first difference: every changed snapshot of
/// an edit gets its `.snap.new` in one run, so `cargo insta review` shows them all. The failed
/// snapshots' names are collected in `failed`.
fn check(failed: &mut Vec<String>, name: String, description: String, value: &str) {
    let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        settings(&description).bind(|| insta::assert_snapshot!(name.clone(), value));
    }));
    if outcome.is_err() {
        failed.push(name);
    }
}

/// Fails the test when any snapshot differed, naming them all.
fn all_passed(failed: Vec<String>) {
    assert!(failed.is_empty(), "snapshots differ: {}", failed.join(", "));
}

/// Table 3 and Table 4 of every model of the catalog, plain text and LaTeX.
#[test]
fn equations_of_every_model() {
    let mut failed = Vec::new();
    for e in CATALOG {
        let (key, name) = (e.key(), e.name);
        let table3 =
            format!("{name}: Lagrange's equations derived from the energies, grouped as Table 3");
        let table4 =
            format!("{name}: Jacobian linearization about q_0 (base at rest), grouped as Table 4");
        check(
            &mut failed,
            format!("{key}_table3_plain"),
            table3.clone(),
            e.equations,
        );
        check(
            &mut failed,
            format!("{key}_table3_latex"),
            table3,
            e.equations_latex,
        );
        check(
            &mut failed,
            format!("{key}_table4_plain"),
            table4.clone(),
            e.linear_equations,
        );
        check(
            &mut failed,
            format!("{key}_table4_latex"),
            table4,
            e.linear_equations_latex,
        );
    }
    all_passed(failed);
}

fn generated_code(source: &str, name: &str) -> String {
    let tokens = derivation::lagrangian::generate(lagrangian_input(source, name));
    let file: syn::File = syn::parse2(tokens).expect("generated code parses as a file");
    prettyplease::unparse(&file)
}

/// The generated Rust of every model of the catalog (pretty-printed), so code changes are
/// reviewable.
#[test]
fn generated_rust_of_every_model() {
    let mut failed = Vec::new();
    for e in CATALOG {
        let description = format!(
            "{}: generated Rust (pretty-printed), so code changes are reviewable",
            e.name
        );
        let code = generated_code(e.source, e.name);
        check(
            &mut failed,
            format!("{}_generated_rust", e.key()),
            description,
            &code,
        );
    }
    all_passed(failed);
}

/// Set in the child processes of
/// [`generated_code_and_equations_are_identical_across_processes`]: the file to write the
/// generated code of the catalog to.
const DETERMINISM_OUT: &str = "HEADNECK_DETERMINISM_OUT";

/// The generated Rust of every model of the catalog, pretty-printed, in one text. It holds the
/// equation texts (`EQUATIONS`, `EQUATIONS_LATEX`, `LINEAR_EQUATIONS`,
/// `LINEAR_EQUATIONS_LATEX` of each model) as string literals.
fn catalog_generated_code() -> String {
    let mut s = String::new();
    for e in CATALOG {
        s.push_str(&format!("==== {}\n", e.name));
        s.push_str(&generated_code(e.source, e.name));
    }
    s
}

/// The derivation uses `HashMap`s, whose hash seeds differ from process to process: two
/// separate processes (this test binary, re-run on this test alone) must generate
/// byte-identical code and equation texts for every model of the catalog.
#[test]
fn generated_code_and_equations_are_identical_across_processes() {
    const NAME: &str = "generated_code_and_equations_are_identical_across_processes";
    if let Some(path) = std::env::var_os(DETERMINISM_OUT) {
        std::fs::write(path, catalog_generated_code()).expect("the child writes its output");
        return;
    }
    let run = |i: usize| {
        let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
            .join(format!("determinism-{}-{i}.rs", std::process::id()));
        let status = std::process::Command::new(std::env::current_exe().unwrap())
            .args(["--exact", NAME, "--test-threads=1", "--quiet"])
            .env(DETERMINISM_OUT, &path)
            .stdout(std::process::Stdio::null())
            .status()
            .expect("the test binary runs");
        assert!(status.success(), "child {i} failed: {status}");
        let text = std::fs::read_to_string(&path).expect("the child wrote its output");
        std::fs::remove_file(&path).ok();
        text
    };
    let (a, b) = (run(1), run(2));
    for e in CATALOG {
        assert!(
            a.contains(&format!("==== {}\n", e.name)),
            "{} generated",
            e.name
        );
    }
    let n = CATALOG.len();
    for item in [
        "const EQUATIONS: &'static str",
        "const EQUATIONS_LATEX: &'static str",
        "const LINEAR_EQUATIONS: &'static str",
        "const LINEAR_EQUATIONS_LATEX: &'static str",
    ] {
        assert_eq!(
            a.matches(item).count(),
            n,
            "every model's `{item}` is compared"
        );
    }
    if let Some((line, (x, y))) = a
        .lines()
        .zip(b.lines())
        .enumerate()
        .find(|(_, (x, y))| x != y)
    {
        panic!(
            "the two processes differ first at line {}:\n{x}\n{y}",
            line + 1
        );
    }
    assert_eq!(
        a.len(),
        b.len(),
        "one process generated more than the other"
    );
}

#[test]
fn operation_counts_of_generated_functions() {
    let names: Vec<&str> = CATALOG[0]
        .operation_counts
        .iter()
        .map(|(n, _)| *n)
        .collect();
    let mut s = format!("| model | {} |\n", names.join(" | "));
    for e in CATALOG {
        let fns: Vec<&str> = e.operation_counts.iter().map(|(n, _)| *n).collect();
        assert_eq!(fns, names, "{} counts other functions", e.name);
        let cells: Vec<String> = e
            .operation_counts
            .iter()
            .map(|(_, c)| c.to_string())
            .collect();
        s.push_str(&format!("| {} | {} |\n", e.name, cells.join(" | ")));
    }
    settings("Operations of each generated function (the rule of derivation::codegen::shape)")
        .bind(|| insta::assert_snapshot!("operation_counts", s));
}
