//! Inputs that one command refused and another accepted are refused everywhere, before any
//! work or file is written.

use std::process::Command;

fn headneck(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_headneck"))
        .arg("--quiet")
        .args(args)
        .output()
        .unwrap()
}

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
    let out = headneck(&[
        "frf",
        "--case",
        "center",
        "--damping",
        "0.5",
        "--points",
        "3",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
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
    let json = dir.join("out.json");
    let out = headneck(&["cases", "--csv", f, "--json", json.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
