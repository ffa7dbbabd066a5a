//! What each fuzz target does with one input, as plain functions: the cargo-fuzz binaries
//! (`fuzz_targets/`, nightly) call them on generated inputs, and the stable regression test
//! `tests/tests/fuzz_corpus.rs` includes this very file (`#[path]`) and replays the saved corpus
//! (`tests/fuzz-corpus/<target>/`) through them. A function returns normally for every input
//! that the code under test answers with `Ok` or a typed error; a panic, an abort or an
//! assertion below failing is a finding.
//!
//! Only library entry points the user's input reaches are called (no clap flags), so that a
//! rename of a command-line flag does not touch the fuzz targets.

use derivation::parse::{parse_text, Scope, Value};
use derivation::Pool;
use model::analysis::csv::{read_numeric_csv, Columns};
use model::analysis::fit::read_frf_csv;
use model::analysis::simulate::Record;
use model::analysis::spectra::{cross_spectra, WelchOptions};
use model::models::ThetaH1;
use thesis::data::HelmetCase;
use thesis::fit::{fit_theta_h1_multistart, ThetaH1FitOptions};
use thesis::oneeq::Entry;
use thesis::study::{
    case_modes, oneeq_runs, statics_rows, HeadSpring, Inputs, ModelKind, FIT_INITIAL_BETA_N_CM,
    HEAD_BOBBING_FREQUENCY_HZ, THESIS_MODAL_DAMPING_RATIO,
};
use thesis::units::n_cm_to_n_m;

/// The names the expression target's scope declares (those of `derivation/tests/canonical.rs`).
fn expression_scope() -> Scope {
    Scope::mechanics(
        &["a", "b", "c", "m", "l"],
        &["theta_n", "phi_n", "theta_h", "phi_h"],
        &["x", "y", "z"],
    )
}

/// Target `parse_text`: the expression language from text (`derivation::parse::parse_text`).
/// A scalar that parses is also printed (plain and LaTeX), simplified and differentiated, and
/// its plain text must parse again: the printer writes the language the parser reads.
pub fn parse_text_target(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let scope = expression_scope();
    let mut pool = Pool::new();
    let Ok(Value::Scalar(id)) = parse_text(&mut pool, &scope, text) else {
        return;
    };
    // An exact constant that overflowed (`2^3^25`) is folded to a float, possibly `inf`, and
    // recorded in the pool: the documented contract is that the caller checks at its boundary
    // (`Pool::check`, as `pipeline` and `lagrange` do), and an expression built with an error
    // is not promised to print back. The fuzzer's first finding was exactly that case.
    if pool.check().is_err() {
        return;
    }
    let plain = pool.to_plain(id);
    let _ = pool.to_latex(id);
    if let Err(e) = parse_text(&mut pool, &scope, &plain) {
        panic!("the printed form `{plain}` of `{text}` does not parse: {e}");
    }
    let simplified = pool.simplify(id);
    let _ = pool.to_plain(simplified);
    if let Some(derivation::parse::Binding::Symbol(s)) = scope.get("theta_n") {
        let sid = pool.intern_symbol(s.clone());
        let d = pool.diff(id, sid);
        let _ = pool.to_plain(d);
    }
}

/// Target `lagrangian`: the model language, the tokens inside `lagrangian! { ... }`, through
/// the macro's whole pipeline (`derivation::lagrangian::generate`: parse, check, derive,
/// emit), as `model-macros` calls it. Text that does not tokenize is rustc's business.
pub fn lagrangian_target(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(tokens) = text.parse::<proc_macro2::TokenStream>() else {
        return;
    };
    let out = derivation::lagrangian::generate(tokens);
    let _ = out.to_string();
}

/// Target `csv`: the numeric CSV readers of `model::analysis`, on one text: the reader as
/// `headneck spectra` calls it (time, input, output) followed by Welch cross-spectra; the
/// measured-FRF reader followed by the 1-DOF fit `headneck fit` runs (both with and without
/// the free input gain); the acceleration record reader followed by its interpolation.
pub fn csv_target(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    spectra_input(text);
    fit_input(text);
    record_input(text);
}

fn spectra_input(text: &str) {
    let Ok(table) = read_numeric_csv(text, &Columns::described(&["time", "input", "output"]))
    else {
        return;
    };
    let [time, input, output] = &table.columns[..] else {
        panic!(
            "the reader returned {} columns for 3 names",
            table.columns.len()
        );
    };
    if time.len() < 2 {
        return;
    }
    let fs = (time.len() - 1) as f64 / (time[time.len() - 1] - time[0]);
    // The largest power of two segment the record holds, at most the CLI's default 256.
    let segment = (1usize << time.len().ilog2()).min(256);
    let _ = cross_spectra(input, output, fs, &WelchOptions::new(segment));
}

fn fit_input(text: &str) {
    let Ok(frf) = read_frf_csv(text) else {
        return;
    };
    let inputs = Inputs::default();
    let Ok(props) = inputs.case_properties(HelmetCase::Center) else {
        panic!("the thesis's own center case has no properties");
    };
    for free_gain in [false, true] {
        let options = ThetaH1FitOptions {
            free_gain,
            ..ThetaH1FitOptions::default()
        };
        if let Ok(fit) = fit_theta_h1_multistart(
            &props,
            &inputs.assumptions,
            &frf,
            ThetaH1::CHANNEL_Z,
            (
                n_cm_to_n_m(FIT_INITIAL_BETA_N_CM),
                THESIS_MODAL_DAMPING_RATIO,
            ),
            &options,
        ) {
            let _ = fit.best.quality().verdict();
        }
    }
}

fn record_input(text: &str) {
    let Ok(record) = Record::from_csv(text) else {
        return;
    };
    let t = record.time();
    let (first, last) = (t[0], t[t.len() - 1]);
    let _ = record.min_interval();
    for at in [
        first - 1.0,
        first,
        0.5 * (first + last),
        last,
        last + 1.0,
        f64::NAN,
    ] {
        let _ = record.at(at);
    }
}

/// Target `config`: the TOML parameter file (`headneck::config::parse`), and what the CLI
/// computes from the inputs it resolves: every case's properties, the statics rows, the modes
/// of every case and model, and the ONEEQ runs.
pub fn config_target(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(inputs) = headneck::config::parse(text) else {
        return;
    };
    for case in HelmetCase::ALL {
        let _ = inputs.case_properties(case);
    }
    let _ = statics_rows(&inputs);
    for case in HelmetCase::ALL {
        for model in ModelKind::ALL {
            let _ = case_modes(
                &inputs,
                case,
                model,
                HeadSpring::ForHeadBobbingAt(HEAD_BOBBING_FREQUENCY_HZ),
                THESIS_MODAL_DAMPING_RATIO,
            );
        }
    }
    let _ = oneeq_runs(&inputs, &[Entry::AsPrompted, Entry::Metres]);
}
