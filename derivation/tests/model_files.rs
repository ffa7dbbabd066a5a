//! `lagrangian::file`: models loaded from text. Every compile-fail case of the macro language
//! (`tests/compile-fail/ui/*.rs`), loaded as a file, renders exactly the error rustc prints
//! for it (its `.stderr`); bare definitions, Rust files with several models, lexer errors,
//! an empty file and a runaway expansion are diagnostics, never panics.

use derivation::lagrangian::file::{self, Diagnostics};
use derivation::lagrangian::runtime;

const UI: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/compile-fail/ui");

/// Cases whose `.stderr` holds something rustc adds by itself, which a file loader cannot
/// reproduce (name, reason). None so far: every case matches.
const UNREPRODUCIBLE: &[(&str, &str)] = &[];

fn error(path: &str, text: &str, name: Option<&str>) -> Diagnostics {
    match file::load(path, text, name) {
        Ok(b) => panic!("{path}: loaded `{}`", b.declarations.def.name),
        Err(d) => d,
    }
}

#[test]
fn every_compile_fail_case_renders_its_stderr() {
    let mut cases: Vec<_> = std::fs::read_dir(UI)
        .expect("the ui directory")
        .map(|e| e.expect("an entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "rs"))
        .collect();
    cases.sort();
    assert!(cases.len() >= 60, "{} cases", cases.len());
    let mut mismatched = Vec::new();
    for case in &cases {
        let stem = case.file_stem().and_then(|s| s.to_str()).expect("a name");
        if UNREPRODUCIBLE.iter().any(|(n, _)| *n == stem) {
            continue;
        }
        let text = std::fs::read_to_string(case).expect("the case");
        let expected = std::fs::read_to_string(case.with_extension("stderr")).expect("stderr");
        let path = format!("ui/{stem}.rs");
        let got = error(&path, &text, None).to_string();
        if got.trim_end() != expected.trim_end() {
            mismatched.push(format!(
                "{stem}:\n--- expected\n{expected}\n--- got\n{got}\n"
            ));
        }
    }
    assert!(mismatched.is_empty(), "{}", mismatched.join("\n"));
}

const PENDULUM: &str = "/// A pendulum.
pub Pendulum {
    coordinates { theta }
    parameters { m > 0, l > 0, g >= 0 = 9.81 }
    kinetic = m / 2 * l^2 * dt(theta)^2;
    potential = -m * g * l * cos(theta);
}
";

#[test]
fn a_bare_definition_loads_and_derives() {
    let mut built = file::load("pendulum.model", PENDULUM, None).expect("loads");
    assert_eq!(built.declarations.def.name, "Pendulum");
    assert!(file::load("pendulum.model", PENDULUM, Some("Pendulum")).is_ok());
    let tapes = runtime::tapes(&mut built).expect("tapes");
    assert_eq!(tapes.mass_and_rest.output_len(), 2);
    // inner doc comments before the definition are allowed
    let documented = format!("//! A model file.\n\n{PENDULUM}");
    assert!(file::load("pendulum.model", &documented, None).is_ok());
    let e = error("pendulum.model", PENDULUM, Some("Spring")).to_string();
    assert_eq!(
        e,
        "error: the file defines the model `Pendulum`, not `Spring`
 --> pendulum.model:2:5
  |
2 | pub Pendulum {
  |     ^^^^^^^^"
    );
}

const TWO: &str = "use model::lagrangian;

lagrangian! {
    pub First {
        coordinates { u }
        parameters { m }
        kinetic = m / 2 * dt(u)^2;
    }
}

model::lagrangian! {
    pub Second {
        coordinates { v }
        parameters { m, k }
        kinetic = m / 2 * dt(v)^2;
        potential = k / 2 * v^2;
    }
}
";

#[test]
fn a_rust_file_with_two_models_needs_a_name() {
    let first = file::load("two.rs", TWO, Some("First")).expect("First");
    assert_eq!(first.declarations.def.name, "First");
    let second = file::definition("two.rs", TWO, Some("Second")).expect("Second");
    assert_eq!(second.name, "Second");
    let e = error("two.rs", TWO, None).to_string();
    assert_eq!(
        e,
        "error: the file defines 2 models (First, Second): name the one to load
  --> two.rs:11:8
   |
11 | model::lagrangian! {
   |        ^^^^^^^^^^"
    );
    let e = error("two.rs", TWO, Some("Third")).to_string();
    assert!(
        e.starts_with(
            "error: no `lagrangian!` invocation named `Third` (the file defines: First, Second)\n --> two.rs:3:1"
        ),
        "{e}"
    );
}

/// An error at the macro's call site points at the whole invocation, as rustc's does.
#[test]
fn a_call_site_error_points_at_the_invocation() {
    // a definition without a body: syn reports the end of the input at the call site
    let text = "use model::lagrangian;\n\nlagrangian! {\n    pub Empty\n}\n";
    let d = error("empty.rs", text, None);
    assert_eq!(
        d.to_string(),
        "error: unexpected end of input, expected curly braces
 --> empty.rs:3:1
  |
3 | / lagrangian! {
4 | |     pub Empty
5 | | }
  | |_^"
    );
    let d = error("empty.model", "pub Empty", None);
    assert_eq!(
        d.to_string(),
        "error: unexpected end of input, expected curly braces
 --> empty.model:1:1
  |
1 | pub Empty
  | ^"
    );
}

#[test]
fn lexer_errors_are_diagnostics() {
    for (text, message, line, column) in [
        (
            "pub A {\n    coordinates { u }\n",
            "unclosed delimiter",
            1,
            7,
        ),
        (
            "pub A {\n    coordinates { u ) }\n}\n",
            "mismatched closing delimiter: `)`",
            2,
            21,
        ),
        ("pub A { }\n}\n", "unexpected closing delimiter: `}`", 2, 1),
        (
            "pub A {\n  /* never closed\n}\n",
            "unterminated block comment",
            2,
            3,
        ),
        (
            "pub A {\n  tex \"L_N\n}\n",
            "unterminated double quote string",
            2,
            7,
        ),
        (
            "pub A {\n  kinetic = m \u{20ac} 2;\n}\n",
            "unknown start of token: \\u{20ac}",
            2,
            15,
        ),
    ] {
        let d = error("lex.model", text, None);
        assert_eq!(d.items.len(), 1, "{text}");
        let item = &d.items[0];
        assert!(item.message.contains(message), "{text}: {}", item.message);
        assert_eq!((item.line, item.column), (line, column), "{text}: {d}");
        assert!(d
            .to_string()
            .contains(&format!(" --> lex.model:{line}:{column}")));
    }
}

#[test]
fn an_empty_file_or_one_without_a_model_is_a_diagnostic() {
    for text in ["", "   \n\n", "// only a comment\n", "//! only docs\n"] {
        let d = error("empty.model", text, None);
        assert!(d.items[0].message.contains("holds no model"), "{d}");
        assert_eq!((d.items[0].line, d.items[0].column), (1, 1));
    }
    let d = error("main.rs", "use std::fmt;\nfn main() {}\n", None);
    assert!(
        d.to_string().contains("no top-level `lagrangian! { ... }`"),
        "{d}"
    );
}

/// The fuzzer's runaway expansion (fuzz/findings/lagrangian-huge-power): a diagnostic at the
/// potential energy, in bounded memory.
#[test]
fn an_expansion_beyond_the_term_bound_is_a_diagnostic() {
    let text = include_str!("../../fuzz/findings/lagrangian-huge-power");
    let d = error("huge.model", text, None);
    let first = &d.items[0];
    assert!(first.message.contains("expansion too large"), "{d}");
    assert_eq!(first.line, 1);
    assert!(first.source_line.contains("potential"), "{d}");
}

#[test]
fn several_errors_are_separated_by_a_blank_line() {
    let text =
        "pub A {\n    coordinates { u, u }\n    parameters { t }\n    kinetic = dt(u)^2;\n}\n";
    let d = error("several.model", text, None);
    assert_eq!(d.items.len(), 2, "{d}");
    let s = d.to_string();
    assert!(s.contains("^\n\nerror: "), "{s}");
    assert!(std::error::Error::source(&d).is_none());
}

/// An expression over several lines is underlined as rustc underlines it.
#[test]
fn a_span_over_several_lines_is_drawn_as_rustc_draws_it() {
    let text = "pub Cubic {
    coordinates { u }
    parameters { m }
    kinetic = m / 2 * dt(u)^2
        + m * dt(u)^3;
}
";
    let d = error("cubic.model", text, None);
    assert_eq!(
        d.to_string(),
        "error: the kinetic energy must be a polynomial of degree at most 2 in the generalized velocities; offending term: m * dt(u)^3
 --> cubic.model:4:15
  |
4 |       kinetic = m / 2 * dt(u)^2
  |  _______________^
5 | |         + m * dt(u)^3;
  | |_____________________^"
    );
}

/// The example of `docs/GRAMMAR.md`, "Model files".
#[test]
fn the_documented_example_renders_as_documented() {
    let text = "/// A pendulum.
pub Pendulum {
    parameters { m, t }
    coordinates { theta }
    kinetic = m / 2 * dt(theta)^2;
}
";
    assert_eq!(
        error("pendulum.model", text, None).to_string(),
        "error: `t` is reserved for time
 --> pendulum.model:3:21
  |
3 |     parameters { m, t }
  |                     ^"
    );
}

/// Input that would exhaust the stack of the recursive parser is refused first.
#[test]
fn nesting_beyond_the_bound_is_a_diagnostic() {
    let model = |e: &str| {
        format!(
            "pub Deep {{ coordinates {{ u }} parameters {{ m }} kinetic = m * dt(u)^2 + {e}; }}"
        )
    };
    let nested = |n: usize| format!("{}u{}", "(".repeat(n), ")".repeat(n));
    // up to the bound, in a test thread's stack and without optimization
    for e in [
        nested(63),
        format!("{}u", "- ".repeat(64)),
        format!("u{}", "^1".repeat(64)),
        format!("{}u{}", "sin(".repeat(62), ")".repeat(62)),
    ] {
        if let Err(d) = file::load("deep.model", &model(&e), None) {
            panic!("{d}");
        }
    }
    for e in [
        nested(100_000),
        format!("{}u", "- ".repeat(100_000)),
        format!("u{}", "^1".repeat(100_000)),
        format!("{}u{}", "sin(".repeat(100_000), ")".repeat(100_000)),
    ] {
        let d = error("deep.model", &model(&e), None);
        assert!(
            d.items[0].message.contains("more than 64"),
            "{}",
            d.items[0].message
        );
    }
}
