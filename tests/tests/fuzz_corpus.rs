//! The fuzz targets' saved corpus as a stable regression test: every file under
//! `tests/fuzz-corpus/<target>/` goes through the very function the cargo-fuzz target of that
//! name calls (`fuzz/src/lib.rs`, included below), and must come back without a panic. The
//! corpus (written by `fuzz/refresh-corpus.sh`) is the seeds from the repository's own inputs,
//! a sample of the libFuzzer-minimized corpus of the runs reported in README's "Fuzzing"
//! section (`min-*`), and every input that once failed a target (`crash-*`).

use std::path::{Path, PathBuf};

#[path = "../../fuzz/src/lib.rs"]
mod targets;

/// The files of one target's corpus, sorted (at least one: an empty corpus tests nothing).
fn corpus(target: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz-corpus")
        .join(target);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("corpus entry").path())
        .filter(|p| p.is_file())
        .collect();
    files.sort();
    assert!(!files.is_empty(), "{} holds no corpus", dir.display());
    files
}

/// Replays every file of `target`'s corpus through `run`; every panic is reported with the
/// file that caused it, after all files have been tried. A file named `known-*` reproduces a
/// panic found by the fuzzer in a crate whose fix is pending elsewhere: its panic is printed,
/// not failed on, and once it no longer panics the test says to rename it (then it guards
/// the fix like every other file).
fn replay(target: &str, run: fn(&[u8])) {
    let mut failures = Vec::new();
    let files = corpus(target);
    for file in &files {
        let data = std::fs::read(file).expect("corpus file");
        let known = file
            .file_name()
            .is_some_and(|n| n.to_string_lossy().starts_with("known-"));
        match std::panic::catch_unwind(|| run(&data)) {
            Err(p) => {
                let why = p
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                    .unwrap_or_default();
                if known {
                    eprintln!("known panic, fix pending: {}: {why}", file.display());
                } else {
                    failures.push(format!("{}: {why}", file.display()));
                }
            }
            Ok(()) if known => eprintln!(
                "{} no longer panics: rename it without `known-` so it guards the fix",
                file.display()
            ),
            Ok(()) => {}
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} {target} corpus files panic:\n{}",
        failures.len(),
        files.len(),
        failures.join("\n")
    );
}

#[test]
fn parse_text_corpus_never_panics() {
    replay("parse_text", targets::parse_text_target);
}

#[test]
fn lagrangian_corpus_never_panics() {
    replay("lagrangian", targets::lagrangian_target);
}

#[test]
fn csv_corpus_never_panics() {
    replay("csv", targets::csv_target);
}

#[test]
fn config_corpus_never_panics() {
    replay("config", targets::config_target);
}

/// The class of the `parse_text` finding (a constant that overflows to `inf`, or a division by
/// a float zero) in the macro: its pipeline checks the pool, so the model is a compile error
/// rather than generated code holding `inf` or `NaN`.
#[test]
fn a_non_finite_constant_in_a_model_is_a_compile_error() {
    for (energy, why) in [
        ("m / 2 * dt(u)^2 * 2^3^25", "overflowed"),
        ("m / 2 * dt(u)^2 / 0.0", "non-finite value: inf"),
        // The fuzzer's memory finding (fuzz/findings/lagrangian-huge-power): the expansion is
        // bounded, so the power is an error instead of a 2.67 GB allocation.
        ("m / 2 * dt(u)^2 * (u + m)^666666666", "expansion too large"),
    ] {
        let src = format!(
            "Blowup {{ coordinates {{ u }} parameters {{ m > 0, k > 0 }} \
             kinetic = {energy}; potential = k / 2 * u^2; }}"
        );
        let out = derivation::lagrangian::generate(src.parse().expect("tokens")).to_string();
        assert!(
            out.contains("compile_error") && out.contains(why),
            "{energy}: {out}"
        );
    }
}
