//! `report` is all or nothing: a failed run leaves the previous report untouched, a directory
//! that is not a report is refused unless `--force`, and concurrent runs into one directory
//! leave one run's complete report whose index embeds exactly the SVG files beside it.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn headneck(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_headneck"))
        .arg("--quiet")
        .args(args)
        .output()
        .unwrap()
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("headneck-atomic-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn report(out: &Path, params: Option<&Path>, force: bool) -> Output {
    let mut args: Vec<String> = Vec::new();
    if let Some(p) = params {
        args.extend(["--params".into(), p.display().to_string()]);
    }
    args.extend(["report".into(), "--out".into(), out.display().to_string()]);
    if force {
        args.push("--force".into());
    }
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    headneck(&refs)
}

/// Every file of a directory with its bytes, sorted by name.
fn contents(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let p = e.unwrap().path();
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read(&p).unwrap(),
            )
        })
        .collect();
    v.sort();
    v
}

/// Every SVG file of the directory appears, byte for byte, inside its index.html.
fn svgs_match_the_index(dir: &Path) {
    let index = std::fs::read_to_string(dir.join("index.html")).unwrap();
    let mut n = 0;
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "svg") {
            let svg = std::fs::read_to_string(&p).unwrap();
            let body = svg.trim_start_matches(|c| c != '<');
            let body = body
                .strip_prefix("<?xml")
                .map_or(body, |r| &r[r.find("?>").unwrap() + 2..]);
            assert!(
                index.contains(body.trim()),
                "{} differs from the one in index.html",
                p.display()
            );
            n += 1;
        }
    }
    assert!(n >= 15, "{n} plots");
}

#[test]
fn a_failed_rerun_leaves_the_previous_report_whole() {
    let d = scratch("rerun");
    let out = d.join("report");
    assert!(report(&out, None, false).status.success());
    let before = contents(&out);
    // Gravity this large passes validation, and the run fails mid-way (no spring gives a
    // 5 Hz mode) after the properties and statics tables, which depend on it, are made.
    let bad = d.join("bad.toml");
    std::fs::write(&bad, "[assumptions]\ngravity = 1e308\n").unwrap();
    let o = report(&out, Some(&bad), false);
    assert_eq!(
        o.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(
        contents(&out) == before,
        "a failed run changed the previous report"
    );
    svgs_match_the_index(&out);
    // No staging directory is left behind.
    let leftovers: Vec<_> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.contains("partial") || n.contains("replaced"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn a_directory_that_is_not_a_report_is_refused_unless_forced() {
    let d = scratch("foreign");
    let out = d.join("mine");
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(out.join("notes.txt"), "my notes").unwrap();
    let o = report(&out, None, false);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("not a headneck report"), "{stderr}");
    assert!(out.join("notes.txt").exists(), "nothing was deleted");
    assert!(report(&out, None, true).status.success());
    assert!(
        !out.join("notes.txt").exists(),
        "--force replaces the directory whole"
    );
    assert!(out.join("index.html").exists());
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn concurrent_runs_leave_one_complete_report() {
    let d = scratch("concurrent");
    let out = d.join("report");
    let heavy = d.join("heavy.toml");
    std::fs::write(&heavy, "[assumptions]\ngravity = 9.0\n").unwrap();
    let runs: Vec<_> = (0..4)
        .map(|i| {
            let mut c = Command::new(env!("CARGO_BIN_EXE_headneck"));
            c.arg("--quiet");
            if i % 2 == 1 {
                c.args(["--params", heavy.to_str().unwrap()]);
            }
            c.args(["report", "--out", out.to_str().unwrap()])
                .spawn()
                .unwrap()
        })
        .collect();
    for mut r in runs {
        assert!(r.wait().unwrap().success());
    }
    svgs_match_the_index(&out);
    std::fs::remove_dir_all(&d).unwrap();
}
