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
        .stdout(predicate::str::contains("printed_static_N_cm"));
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
            "--input",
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
        .args(["frf", "--input", "w"])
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
            "0.1",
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
    // Spectra of a synthetic record: y = 2 x.
    let rec = d.join("xy.csv");
    let mut text = String::from("time,input,output\n");
    for i in 0..2048 {
        let t = i as f64 / 100.0;
        let x = (7.0 * t).sin() + (23.0 * t).cos();
        text.push_str(&format!("{t},{x},{}\n", 2.0 * x));
    }
    std::fs::write(&rec, text).unwrap();
    headneck()
        .args([
            "spectra",
            "--input",
            rec.to_str().unwrap(),
            "--segment",
            "256",
        ])
        .assert()
        .success()
        .stdout(predicate::str::contains("segments"));
    std::fs::write(&rec, "time,input\n0,1\n").unwrap();
    headneck()
        .args(["spectra", "--input", rec.to_str().unwrap()])
        .assert()
        .code(1)
        .stderr(predicate::str::contains("expected 3 columns"));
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
        if name == "index.html" {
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
        &["simulate", "--sine", "0.1", "--model", "1dof"],
        "--model must be 4dof",
    );
    fails(
        &[
            "simulate",
            "--sine",
            "0.1",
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
            "--input",
            rec.to_str().unwrap(),
            "--segment",
            "16",
        ],
        "not uniformly spaced",
    );
    std::fs::write(&rec, "time,input,output\n0.2,1,1\n0.1,1,1\n0,1,1\n").unwrap();
    fails(
        &["spectra", "--input", rec.to_str().unwrap()],
        "times must increase",
    );
}
