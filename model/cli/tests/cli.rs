//! The `headneck` command, end to end: every subcommand, every documented bad input (a clear
//! message and a non-zero exit, never a panic), and the report's files checked for content.

use assert_cmd::Command;
use predicates::prelude::*;
use std::path::PathBuf;

fn headneck() -> Command {
    let mut c = Command::cargo_bin("headneck").unwrap();
    c.arg("--quiet");
    c
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("headneck-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn help_at_every_level() {
    headneck()
        .arg("--help")
        .assert()
        .success()
        .stdout(predicate::str::contains("report"));
    for sub in [
        "equations",
        "cases",
        "statics",
        "modes",
        "frf",
        "simulate",
        "spectra",
        "oneeq",
        "fit",
        "report",
    ] {
        headneck()
            .args([sub, "--help"])
            .assert()
            .success()
            .stdout(predicate::str::contains("Usage"));
    }
}

#[test]
fn equations_in_every_form() {
    headneck()
        .arg("equations")
        .assert()
        .success()
        .stdout(predicate::str::contains("dt(dt(theta_h))"));
    headneck()
        .args(["equations", "--linear"])
        .assert()
        .success()
        .stdout(predicate::str::contains("theta_h_0"));
    headneck()
        .args(["equations", "--latex"])
        .assert()
        .success()
        .stdout(predicate::str::contains("\\begin{aligned}"));
    headneck()
        .args(["equations", "--model", "1dof"])
        .assert()
        .success()
        .stdout(predicate::str::contains("theta_h:"));
}

#[test]
fn cases_and_statics_with_csv_and_json() {
    let d = tmp("cases");
    let csv = d.join("cases.csv");
    let json = d.join("cases.json");
    headneck()
        .args([
            "cases",
            "--csv",
            csv.to_str().unwrap(),
            "--json",
            json.to_str().unwrap(),
        ])
        .assert()
        .success()
        .stdout(predicate::str::contains("heavy"));
    assert!(std::fs::read_to_string(&csv)
        .unwrap()
        .starts_with("case,mass_kg"));
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(j.as_array().unwrap().len(), 5);
    headneck()
        .arg("statics")
        .assert()
        .success()
        .stdout(predicate::str::contains("printed_static_n_cm_per_rad"));
}

#[test]
fn modes_frf_and_their_errors() {
    headneck()
        .args(["modes", "--case", "front"])
        .assert()
        .success()
        .stdout(predicate::str::contains("head_bobbing"));
    headneck()
        .args(["modes", "--case", "side", "--model", "1dof"])
        .assert()
        .success();
    headneck()
        .args(["modes", "--case", "purple"])
        .assert()
        .code(1)
        .stderr(predicate::str::contains("unknown helmet case `purple`"));
    headneck()
        .args(["modes", "--beta", "150"])
        .assert()
        .code(1)
        .stderr(predicate::str::contains("unstable"));
    let d = tmp("frf");
    let csv = d.join("frf.csv");
    headneck()
        .args([
            "frf",
            "--case",
            "side",
            "--channel",
            "y",
            "--points",
            "20",
            "--csv",
            csv.to_str().unwrap(),
        ])
        .assert()
        .success()
        .stdout(predicate::str::contains("transmissibility"));
    assert_eq!(std::fs::read_to_string(&csv).unwrap().lines().count(), 21);
    headneck()
        .args(["frf", "--from", "10", "--to", "5"])
        .assert()
        .code(1)
        .stderr(predicate::str::contains("frequencies out of order"));
    headneck()
        .args(["frf", "--channel", "w"])
        .assert()
        .code(1)
        .stderr(predicate::str::contains("unknown excitation channel"));
}

#[test]
fn simulate_spectra_and_bad_records() {
    let d = tmp("sim");
    let csv = d.join("sim.csv");
    headneck()
        .args([
            "simulate",
            "--sine",
            "0.1g",
            "--duration",
            "0.5",
            "--step",
            "0.01",
            "--csv",
            csv.to_str().unwrap(),
        ])
        .assert()
        .success()
        .stdout(predicate::str::contains("peak"));
    assert!(std::fs::read_to_string(&csv).unwrap().lines().count() > 40);
    headneck()
        .args(["simulate", "--random", "0.5", "--duration", "0.5"])
        .assert()
        .success();
    headneck()
        .args([
            "simulate",
            "--record",
            d.join("missing.csv").to_str().unwrap(),
        ])
        .assert()
        .code(1)
        .stderr(predicate::str::contains("cannot read acceleration record"));
    let short = d.join("short.csv");
    std::fs::write(&short, "t,a\n0,0\n0.1,1\n0.2,0\n").unwrap();
    headneck()
        .args([
            "simulate",
            "--record",
            short.to_str().unwrap(),
            "--duration",
            "0.5",
        ])
        .assert()
        .success()
        .stdout(predicate::str::contains(
            "it ends at 0.2 s; zero acceleration from there to 0.5 s",
        ));
    let bad = d.join("bad.csv");
    std::fs::write(&bad, "t,a\n0,0\n0.1,zero\n").unwrap();
    headneck()
        .args(["simulate", "--record", bad.to_str().unwrap()])
        .assert()
        .code(1)
        .stderr(predicate::str::contains("line 3"));
    headneck()
        .args(["simulate"])
        .assert()
        .code(1)
        .stderr(predicate::str::contains("exactly one excitation"));
    // The spectra of a good record: spectra_of_y_equal_2x_is_a_gain_of_2_with_coherence_1.
    let rec = d.join("xy.csv");
    std::fs::write(&rec, "time,input\n0,1\n").unwrap();
    headneck()
        .args(["spectra", "--record", rec.to_str().unwrap()])
        .assert()
        .code(1)
        .stderr(predicate::str::contains(
            "has no output column: name it with --output-column",
        ));
}

#[test]
fn oneeq_and_fit() {
    headneck()
        .arg("oneeq")
        .assert()
        .success()
        .stdout(predicate::str::contains("denom_sign_change_hz"));
    headneck()
        .args(["oneeq", "--entry", "metres", "--table"])
        .assert()
        .success()
        .stdout(predicate::str::contains("PHASEANG"));
    let fixture = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../thesis/tests/fixtures/headneck4_center_theta_h_frf.csv"
    );
    headneck()
        .args(["fit", "--data", fixture, "--free-gain", "--band-low", "2.5"])
        .assert()
        .success()
        .stdout(predicate::str::contains("resonance"));
    let d = tmp("fit");
    let bad = d.join("bad.csv");
    std::fs::write(&bad, "frequency_hz,real,imag\n1,2\n").unwrap();
    headneck()
        .args(["fit", "--data", bad.to_str().unwrap()])
        .assert()
        .code(1)
        .stderr(predicate::str::contains("line 2"));
}

#[test]
fn parameter_files_good_and_bad() {
    let d = tmp("params");
    let example = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/parameters.toml");
    headneck()
        .args(["--params", example, "cases"])
        .assert()
        .success();
    headneck()
        .args(["--params", d.join("none.toml").to_str().unwrap(), "cases"])
        .assert()
        .code(1)
        .stderr(predicate::str::contains("cannot read parameter file"));
    let cases = [
        ("malformed.toml", "[assumptions\n", "invalid parameter file"),
        (
            "negative.toml",
            "[helmets.center]\nmass_kg = -2.0\n",
            "must be positive",
        ),
        (
            "inertia.toml",
            "[helmets.front]\ninertia_kg_cm2 = [10.0, 10.0, 400.0]\n",
            "triangle inequality",
        ),
        (
            "typo.toml",
            "[assumptions]\nbeta_theta = 3\n",
            "unknown field",
        ),
        (
            "case.toml",
            "[helmets.purple]\nmass_kg = 2.0\n",
            "unknown helmet",
        ),
    ];
    for (name, text, message) in cases {
        let f = d.join(name);
        std::fs::write(&f, text).unwrap();
        headneck()
            .args(["--params", f.to_str().unwrap(), "cases"])
            .assert()
            .code(1)
            .stderr(predicate::str::contains(message));
    }
}

#[test]
fn report_writes_every_file_with_content() {
    let d = tmp("report");
    headneck()
        .args(["report", "--out", d.to_str().unwrap()])
        .assert()
        .success()
        .stdout(predicate::str::contains("report written"));
    let index = std::fs::read_to_string(d.join("index.html")).unwrap();
    let mut svgs = 0;
    for entry in std::fs::read_dir(&d).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        // The index itself, and the hidden marker that says the directory is a report.
        if name == "index.html" || name == headneck::report::staging::MARKER {
            continue;
        }
        assert!(
            index.contains(&format!("href=\"{name}\"")),
            "index links {name}"
        );
        if name.ends_with(".svg") {
            svgs += 1;
            let svg = std::fs::read_to_string(d.join(&name)).unwrap();
            assert!(svg.contains("<svg"), "{name}");
            assert!(
                svg.contains("frequency") || svg.contains("time"),
                "{name} has its x axis label"
            );
            assert!(
                svg.contains("<polyline") || svg.contains("<path") || svg.contains("<circle"),
                "{name} has series"
            );
        }
    }
    assert!(svgs >= 15, "{svgs} plots");
    for must in [
        "imag_center.svg",
        "mag_side.svg",
        "transmissibility.svg",
        "time_sine.svg",
        "time_random.svg",
        "oneeq.svg",
        "statics.csv",
        "modes.csv",
        "oneeq.csv",
    ] {
        assert!(d.join(must).exists(), "{must}");
    }
    assert!(index.contains("<svg"), "plots are embedded inline");
    assert!(
        index.contains("thesis model (ONEEQ"),
        "the thesis's model is compared"
    );
}

#[test]
fn unwritable_output_directory_is_an_error() {
    let d = tmp("ro");
    let file = d.join("a-file");
    std::fs::write(&file, "x").unwrap();
    headneck()
        .args(["report", "--out", file.join("sub").to_str().unwrap()])
        .assert()
        .code(1)
        .stderr(predicate::str::contains(
            "cannot create the output directory",
        ));
    headneck()
        .args([
            "cases",
            "--csv",
            d.join("no/such/dir.csv").to_str().unwrap(),
        ])
        .assert()
        .code(1)
        .stderr(predicate::str::contains("cannot write"));
}

/// Inputs a reviewer found to hang, allocate without bound or report
/// meaningless numbers; each is now a one-line error with exit code 1.
#[test]
fn out_of_range_options_are_errors() {
    let fails = |args: &[&str], message: &str| {
        headneck()
            .args(args)
            .assert()
            .code(1)
            .stderr(predicate::str::contains(message.to_string()));
    };
    fails(&["frf", "--points", "1"], "--points must be between 2");
    fails(&["frf", "--beta", "150"], "no steady frequency response");
    fails(
        &["modes", "--damping", "1.5"],
        "--damping must be a modal damping ratio",
    );
    fails(
        &["simulate", "--sine", "0.1g", "--model", "1dof"],
        "--model must be 4dof",
    );
    fails(
        &[
            "simulate",
            "--sine",
            "0.1g",
            "--duration",
            "1e4",
            "--step",
            "1e-3",
        ],
        "MAX_SAMPLES = 5000000",
    );
    let d = tmp("ranges");
    let rec = d.join("uneven.csv");
    let mut text = String::from("time,input,output\n");
    for i in 0..64 {
        let t = (i as f64).powf(1.5) / 100.0;
        text.push_str(&format!("{t},{},{}\n", t.sin(), t.cos()));
    }
    std::fs::write(&rec, text).unwrap();
    fails(
        &[
            "spectra",
            "--record",
            rec.to_str().unwrap(),
            "--segment",
            "16",
        ],
        "not uniformly spaced",
    );
    std::fs::write(&rec, "time,input,output\n0.2,1,1\n0.1,1,1\n0,1,1\n").unwrap();
    fails(
        &["spectra", "--record", rec.to_str().unwrap()],
        "times must increase",
    );
}

/// A record of `y = 2 x` (two sinusoids, 2048 samples at 100 Hz) for `spectra`.
fn doubled_record(d: &std::path::Path) -> PathBuf {
    let rec = d.join("xy.csv");
    let mut text = String::from("time,input,output\n");
    for i in 0..2048 {
        let t = i as f64 / 100.0;
        let x = (7.0 * t).sin() + (23.0 * t).cos();
        text.push_str(&format!("{t},{x},{}\n", 2.0 * x));
    }
    std::fs::write(&rec, text).unwrap();
    rec
}

/// Runs a subcommand with `--csv` and `--json` and returns the parsed JSON rows, checked
/// against the CSV: the same rows, the header's keys, each cell the same value, and no
/// non-finite number (the JSON writer turns those into strings).
fn json_rows(
    d: &std::path::Path,
    args: &[&str],
) -> Vec<serde_json::Map<String, serde_json::Value>> {
    let name = args[0];
    let (csv, json) = (
        d.join(format!("{name}.csv")),
        d.join(format!("{name}.json")),
    );
    headneck()
        .args(args)
        .args([
            "--csv",
            csv.to_str().unwrap(),
            "--json",
            json.to_str().unwrap(),
        ])
        .assert()
        .success();
    let text = std::fs::read_to_string(&json).unwrap();
    let rows: Vec<serde_json::Map<String, serde_json::Value>> = serde_json::from_str(&text)
        .unwrap_or_else(|e| panic!("{name}: --json is not an array of objects: {e}"));
    let csv = std::fs::read_to_string(&csv).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let cells: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert!(!rows.is_empty(), "{name}: no rows");
    assert_eq!(rows.len(), cells.len(), "{name}: JSON and CSV rows");
    for (row, line) in rows.iter().zip(&cells) {
        let keys: Vec<&str> = row.keys().map(String::as_str).collect();
        let mut want = header.clone();
        want.sort_unstable();
        let mut keys = keys;
        keys.sort_unstable();
        assert_eq!(keys, want, "{name}: keys are the CSV header");
        for (h, c) in header.iter().zip(line) {
            match &row[*h] {
                // The same number, to serde_json's parsing (the last bit may differ).
                serde_json::Value::Number(n) => {
                    let (j, c) = (n.as_f64().unwrap(), c.parse::<f64>().unwrap());
                    assert!((j - c).abs() <= 1e-15 * c.abs(), "{name}: {h}: {j} vs {c}")
                }
                serde_json::Value::String(s) => {
                    assert_eq!(s, c, "{name}: {h}");
                    assert!(
                        !matches!(s.to_ascii_lowercase().as_str(), "nan" | "inf" | "-inf"),
                        "{name}: {h} is {s}"
                    );
                }
                v => panic!("{name}: {h} is {v}"),
            }
        }
    }
    rows
}

#[test]
fn json_of_every_subcommand_that_writes_it_parses_and_matches_its_csv() {
    let d = tmp("json");
    let rec = doubled_record(&d);
    let rec = rec.to_str().unwrap();
    let runs: [&[&str]; 7] = [
        &["cases"],
        &["statics"],
        &["modes", "--case", "center"],
        &["frf", "--points", "10"],
        &[
            "simulate",
            "--sine",
            "0.1g",
            "--duration",
            "0.2",
            "--step",
            "0.01",
        ],
        &["spectra", "--record", rec, "--segment", "256"],
        &["oneeq"],
    ];
    for args in runs {
        let rows = json_rows(&d, args);
        println!(
            "{}: {} rows, keys {:?}",
            args[0],
            rows.len(),
            rows[0].keys().collect::<Vec<_>>()
        );
    }
    assert_eq!(json_rows(&d, &["cases"]).len(), 5, "five helmet cases");
    assert_eq!(json_rows(&d, &["frf", "--points", "10"]).len(), 10);
}

#[test]
fn spectra_of_y_equal_2x_is_a_gain_of_2_with_coherence_1() {
    let d = tmp("spectra2x");
    let rec = doubled_record(&d);
    headneck()
        .args([
            "spectra",
            "--record",
            rec.to_str().unwrap(),
            "--segment",
            "256",
        ])
        .assert()
        .success()
        // (2048 - 256) / 128 + 1 segments with 50% overlap.
        .stdout(predicate::str::contains(
            "15 segments of 256 samples, fs = 100 Hz",
        ));
    let rows = json_rows(
        &d,
        &[
            "spectra",
            "--record",
            rec.to_str().unwrap(),
            "--segment",
            "256",
        ],
    );
    assert_eq!(rows.len(), 128, "256 / 2 + 1 bins but the 0 Hz one");
    let f = |r: &serde_json::Map<String, serde_json::Value>, k: &str| r[k].as_f64().unwrap();
    // y = 2 x exactly, so Y = 2 X bin by bin: H1 = 2 + 0j and coherence 1 wherever the input
    // has power (every bin but DC, whose mean is removed); the printed 5 and 4 digits.
    let mut checked = 0;
    for r in &rows {
        if f(r, "frequency_hz") == 0.0 || f(r, "sxx_per_hz") == 0.0 {
            continue;
        }
        assert!((f(r, "h1_mag") - 2.0).abs() < 1e-4, "{r:?}");
        assert!(
            (f(r, "h1_re") - 2.0).abs() < 1e-4 && f(r, "h1_im").abs() < 1e-4,
            "{r:?}"
        );
        assert!((f(r, "coherence") - 1.0).abs() < 1e-4, "{r:?}");
        assert!(
            (f(r, "syy_per_hz") / f(r, "sxx_per_hz") - 4.0).abs() < 1e-4,
            "{r:?}"
        );
        checked += 1;
    }
    assert!(checked >= 120, "{checked} bins checked");
}

#[test]
fn the_6dof_model_runs_from_the_command_line() {
    headneck()
        .args(["equations", "--model", "6dof"])
        .assert()
        .success()
        .stdout(predicate::str::contains("psi_n:").and(predicate::str::contains("psi_h:")));
    let d = tmp("6dof");
    let rows = json_rows(&d, &["modes", "--case", "side", "--model", "6dof"]);
    let rows4 = json_rows(&d, &["modes", "--case", "side", "--model", "4dof"]);
    assert_eq!(rows.len(), 6, "six modes: {rows:?}");
    assert_eq!(rows4.len(), 4);
    let rows = json_rows(
        &d,
        &[
            "frf",
            "--case",
            "side",
            "--model",
            "6dof",
            "--channel",
            "y",
            "--points",
            "8",
        ],
    );
    assert_eq!(rows.len(), 8);
}

#[test]
fn a_parameter_file_changes_the_output_as_predicted() {
    let d = tmp("params-effect");
    let base = json_rows(&d, &["cases"]);
    let f = d.join("heavier.toml");
    // The center helmet 1 kg heavier than Table 6's 2.04 kg.
    std::fs::write(&f, "[helmets.center]\nmass_kg = 3.04\n").unwrap();
    let csv = d.join("p.csv");
    let json = d.join("p.json");
    headneck()
        .args(["--params", f.to_str().unwrap(), "cases"])
        .args([
            "--csv",
            csv.to_str().unwrap(),
            "--json",
            json.to_str().unwrap(),
        ])
        .assert()
        .success();
    let changed: Vec<serde_json::Map<String, serde_json::Value>> =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let mass = |rows: &[serde_json::Map<String, serde_json::Value>], case: &str| {
        let r = rows.iter().find(|r| r["case"] == case).unwrap();
        r["mass_kg"].as_f64().unwrap()
    };
    // The combined head + helmet mass of the center case grows by exactly 1 kg; every other
    // case keeps its own helmet.
    assert!((mass(&changed, "center") - mass(&base, "center") - 1.0).abs() < 1e-9);
    for case in ["high", "front", "side", "heavy"] {
        assert_eq!(mass(&changed, case), mass(&base, case), "{case}");
    }
    // Gravity off: at a fixed spring the 1-DOF model's stiffness is beta instead of
    // beta - m g L cos theta_H0 (the 1-DOF stability threshold G the statics table prints),
    // with the same inertia, so f^2 scales by beta / (beta - G).
    let no_gravity = d.join("no-gravity.toml");
    std::fs::write(&no_gravity, "[assumptions]\ngravity = 0.0\n").unwrap();
    let statics = json_rows(&d, &["statics"]);
    let g_n_cm = statics.iter().find(|r| r["case"] == "center").unwrap()
        ["stability_threshold_1dof_n_cm_per_rad"]
        .as_f64()
        .unwrap();
    let natural_hz = |params: Option<&std::path::Path>| {
        let json = d.join("m.json");
        let mut c = headneck();
        if let Some(p) = params {
            c.args(["--params", p.to_str().unwrap()]);
        }
        c.args([
            "modes", "--case", "center", "--model", "1dof", "--beta", "1000",
        ])
        .args(["--json", json.to_str().unwrap()])
        .assert()
        .success();
        let rows: Vec<serde_json::Map<String, serde_json::Value>> =
            serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
        assert_eq!(rows.len(), 1);
        rows[0]["natural_hz"].as_f64().unwrap()
    };
    let (with_g, without_g) = (natural_hz(None), natural_hz(Some(&no_gravity)));
    let predicted = 1000.0 / (1000.0 - g_n_cm);
    let ratio = (without_g / with_g).powi(2);
    // G is printed to 0.05 N cm and f to 5e-5 Hz: 3e-4 of the ratio.
    assert!(
        (ratio - predicted).abs() < 3e-4 * predicted,
        "f^2 ratio {ratio} ({without_g} / {with_g} Hz), predicted {predicted} (G = {g_n_cm})"
    );
}

#[test]
fn the_report_has_no_nan_inf_or_empty_table() {
    let d = tmp("report-scan");
    headneck()
        .args(["report", "--out", d.to_str().unwrap()])
        .assert()
        .success();
    let index = std::fs::read_to_string(d.join("index.html")).unwrap();
    let tables: Vec<&str> = index.split("<table").skip(1).collect();
    assert!(tables.len() >= 5, "{} tables", tables.len());
    for (i, t) in tables.iter().enumerate() {
        let t = &t[..t.find("</table>").expect("a closed table")];
        let cells: Vec<&str> = t
            .split("<td>")
            .skip(1)
            .map(|c| &c[..c.find("</td>").unwrap()])
            .collect();
        assert!(!cells.is_empty(), "table {i} has no cells");
        assert!(
            cells.iter().any(|c| c.parse::<f64>().is_ok()),
            "table {i} has no numbers"
        );
        for c in &cells {
            assert!(!c.trim().is_empty(), "table {i} has an empty cell");
            assert!(
                c.parse::<f64>().is_ok_and(f64::is_finite) || c.parse::<f64>().is_err(),
                "table {i}: {c}"
            );
        }
    }
    // No non-finite number anywhere in the page or the files it links (NaN, inf as a word).
    let non_finite = |text: &str| {
        text.split(|c: char| !(c.is_ascii_alphanumeric() || c == '-' || c == '.'))
            .find(|w| {
                matches!(
                    w.trim_start_matches('-').to_ascii_lowercase().as_str(),
                    "nan" | "inf" | "infinity"
                )
            })
            .map(str::to_string)
    };
    assert_eq!(non_finite(&index), None, "index.html");
    for entry in std::fs::read_dir(&d).unwrap() {
        let path = entry.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(non_finite(&text), None, "{}", path.display());
    }
}
