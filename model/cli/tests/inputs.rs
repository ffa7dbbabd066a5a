//! Inputs a user types or feeds: what one command refused and another accepted is refused
//! everywhere, before any work or file is written; what is normal data is accepted.

mod common;
use common::{headneck, succeeds};

fn refused(args: &[&str], message: &str) {
    let out = headneck(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{args:?}: {stderr}");
    assert!(stderr.contains(message), "{args:?}: {stderr}");
}

#[test]
fn damping_outside_the_underdamped_range_is_refused_by_frf_as_by_modes() {
    for d in ["5", "1", "-0.1", "NaN"] {
        for cmd in ["modes", "frf"] {
            refused(
                &[cmd, "--case", "center", "--damping", d],
                "--damping must be a modal damping ratio in [0, 1)",
            );
        }
    }
    succeeds(&[
        "frf",
        "--case",
        "center",
        "--damping",
        "0.5",
        "--points",
        "3",
    ]);
}

#[test]
fn csv_and_json_into_one_file_is_refused() {
    let dir = std::env::temp_dir().join(format!("headneck-refusals-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("sub")).unwrap();
    let f = dir.join("out.txt");
    let f = f.to_str().unwrap();
    let other = dir.join("sub").join("..").join("out.txt");
    for (csv, json) in [(f, f), (f, other.to_str().unwrap())] {
        refused(
            &["cases", "--csv", csv, "--json", json],
            "--csv and --json name the same file",
        );
    }
    assert!(!std::path::Path::new(f).exists(), "nothing is written");
    // One file under two names: a hard link.
    let first = dir.join("first.txt");
    let link = dir.join("link.txt");
    std::fs::write(&first, "x").unwrap();
    std::fs::hard_link(&first, &link).unwrap();
    refused(
        &[
            "cases",
            "--csv",
            first.to_str().unwrap(),
            "--json",
            link.to_str().unwrap(),
        ],
        "--csv and --json name the same file",
    );
    assert_eq!(
        std::fs::read_to_string(&first).unwrap(),
        "x",
        "nothing is written"
    );
    let json = dir.join("out.json");
    succeeds(&["cases", "--csv", f, "--json", json.to_str().unwrap()]);
    std::fs::remove_dir_all(&dir).unwrap();
}

fn record(name: &str, text: &str) -> std::path::PathBuf {
    let p = std::env::temp_dir().join(format!("headneck-inputs-{}-{name}", std::process::id()));
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn spectra_accepts_times_rounded_to_microseconds_and_names_bad_lines() {
    // 1024 Hz, times printed to 1 us (each interval strays by up to 0.1%); output = 2 input.
    let mut text = String::from("time_s,input,output\n");
    for i in 0..4096 {
        let t = i as f64 / 1024.0;
        let x = (30.0 * t).sin() + 0.3 * (7.0 * t).cos();
        text.push_str(&format!("{t:.6},{x},{}\n", 2.0 * x));
    }
    let p = record("rounded.csv", &text);
    let stdout = succeeds(&["spectra", "--record", p.to_str().unwrap()]);
    assert!(stdout.contains("fs = 1024 Hz"), "{stdout}");
    // Every row: |H1| = 2 and coherence 1 (y = 2x exactly).
    let rows: Vec<Vec<f64>> = stdout
        .lines()
        .filter_map(|l| {
            let v: Option<Vec<f64>> = l.split_whitespace().map(|c| c.parse().ok()).collect();
            v.filter(|v| v.len() == 7)
        })
        .collect();
    assert!(rows.len() > 10, "{stdout}");
    for r in &rows {
        assert!(
            (r[5] - 2.0).abs() < 1e-4 && (r[6] - 1.0).abs() < 1e-4,
            "{r:?}"
        );
    }

    let nan = record("nan.csv", "time,input,output\n0,1,1\nnan,1,1\n0.2,1,1\n");
    refused(&["spectra", "--record", nan.to_str().unwrap()], "line 3");
    let back = record(
        "back.csv",
        "# a comment\ntime,input,output\n0,1,1\n0.1,1,1\n0.05,1,1\n",
    );
    refused(
        &["spectra", "--record", back.to_str().unwrap()],
        "line 5: times must increase",
    );
    for p in [p, nan, back] {
        std::fs::remove_file(p).unwrap();
    }
}

#[test]
fn a_record_outside_the_simulated_interval_is_refused() {
    let late = record(
        "late.csv",
        "time_s,acceleration_m_s2\n100,1\n100.1,1\n100.2,0\n",
    );
    refused(
        &[
            "simulate",
            "--case",
            "center",
            "--record",
            late.to_str().unwrap(),
            "--duration",
            "1",
        ],
        "outside the simulated 0 to 1 s",
    );
    let mid = record("mid.csv", "time_s,acceleration_m_s2\n0.5,1\n0.6,1\n0.7,0\n");
    let stdout = succeeds(&[
        "simulate",
        "--case",
        "center",
        "--record",
        mid.to_str().unwrap(),
        "--duration",
        "1",
    ]);
    assert!(
        stdout.contains("it starts at 0.5 s; zero acceleration before"),
        "{stdout}"
    );
    assert!(stdout.contains("it ends at 0.7 s"), "{stdout}");
    for p in [late, mid] {
        std::fs::remove_file(p).unwrap();
    }
}

#[test]
fn simulate_refuses_an_unstable_start_and_warns_outside_the_small_angle_range() {
    // What modes and frf refuse (beta below the gravitational stiffness), simulate refuses too.
    refused(
        &[
            "simulate", "--case", "center", "--sine", "0.5g", "--beta", "100",
        ],
        "the static equilibrium a simulation would start from is unstable (raise --beta)",
    );
    // A huge sine: the run completes, and says it left the small-angle range.
    let stdout = succeeds(&[
        "simulate",
        "--case",
        "center",
        "--sine",
        "1e3g",
        "--duration",
        "0.5",
    ]);
    assert!(
        stdout.contains("warning: the motion leaves the small-angle range"),
        "{stdout}"
    );
    // A gentle one does not warn about the range.
    let stdout = succeeds(&[
        "simulate",
        "--case",
        "front",
        "--sine",
        "0.001g",
        "--frequency",
        "2",
        "--duration",
        "0.5",
    ]);
    assert!(!stdout.contains("small-angle"), "{stdout}");
}

#[test]
fn messages_name_the_flags_the_user_typed() {
    refused(
        &[
            "simulate",
            "--case",
            "center",
            "--sine",
            "0.1g",
            "--duration",
            "-1",
        ],
        "invalid --duration -1 s",
    );
    refused(
        &[
            "simulate",
            "--case",
            "center",
            "--sine",
            "0.1g",
            "--duration",
            "1e9",
        ],
        "(--duration / --step)",
    );
    let fixture = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../thesis/tests/fixtures/headneck4_center_theta_h_frf.csv"
    );
    refused(
        &["fit", "--data", fixture, "--band-low", "1000"],
        "--band-low 1000 Hz leaves 0 of the data's 97 points (the data cover 1 to 25 Hz)",
    );
}

/// The trial's `refuse-csv-is-record` and `refuse-fit-csv-is-data`: an output naming the
/// command's own input file used to overwrite the data it was computed from, with exit 0.
#[test]
fn an_output_naming_the_input_file_is_refused_and_the_input_kept() {
    let run = record("own-input-run.csv", "");
    succeeds(&[
        "simulate",
        "--random",
        "1",
        "--duration",
        "1",
        "--csv",
        run.to_str().unwrap(),
    ]);
    let before = std::fs::read(&run).unwrap();
    let path = run.to_str().unwrap();
    for out in ["--csv", "--json"] {
        refused(
            &["simulate", "--record", path, out, path],
            "names the input file",
        );
        refused(
            &["spectra", "--record", path, out, path],
            "names the input file",
        );
    }
    let frf = record("own-input-frf.csv", "");
    succeeds(&["frf", "--csv", frf.to_str().unwrap()]);
    let frf_before = std::fs::read(&frf).unwrap();
    let f = frf.to_str().unwrap();
    refused(
        &["fit", "--data", f, "--free-gain", "--csv", f],
        "names the input file",
    );
    assert_eq!(
        std::fs::read(&run).unwrap(),
        before,
        "the record was changed"
    );
    assert_eq!(
        std::fs::read(&frf).unwrap(),
        frf_before,
        "the FRF was changed"
    );
}

/// Negative counts name the flag (clap used to read `-1` as an unknown argument). A usage
/// error exits with clap's status 2.
#[test]
fn a_negative_count_names_its_flag() {
    for (args, flag) in [
        (&["frf", "--points", "-1"][..], "--points"),
        (&["simulate", "--random", "1", "--seed", "-1"][..], "--seed"),
        (&["spectra", "--segment", "-1"][..], "--segment"),
    ] {
        let out = headneck(args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(
            stderr.contains(&format!("invalid value '-1' for '{flag}")),
            "{args:?}: {stderr}"
        );
    }
}

/// The trial's `chain-spectra-on-frf-csv`: an `frf` CSV given to `spectra` used to be read with
/// its frequencies as times ("fewer than one segment"); now the column is named.
#[test]
fn spectra_refuses_a_frequency_column_as_time() {
    let frf = record("frf-for-spectra.csv", "");
    succeeds(&["frf", "--csv", frf.to_str().unwrap()]);
    refused(
        &["spectra", "--record", frf.to_str().unwrap()],
        "the first column `frequency_hz` is not a time",
    );
}

/// The trial's `x-simulate-random-neg1`: the message names `--random` (it said "RMS -1").
#[test]
fn a_negative_random_rms_names_its_flag() {
    refused(
        &["simulate", "--random", "-1"],
        "--random must be a non-negative finite RMS base acceleration (m/s^2), found -1",
    );
}
