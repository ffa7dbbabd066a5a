//! Golden outputs: the command lines of `tests/golden/commands.txt`, whose outputs were
//! captured before the tools became generic over models, print the same bytes today. What is
//! compared per command: the exit status, stdout, stderr and every file it writes (text files
//! inline, the report's files by SHA-256, with the report's provenance section left out).
//!
//! The workspace root is written `{root}` in the expected texts, so that the files compare on
//! any checkout. `HEADNECK_GOLDEN_WRITE=1 cargo test -p headneck --test golden` rewrites them;
//! do that only when a change of output is intended, and say so in the commit.

use std::path::{Path, PathBuf};
use std::process::Command;

use sha2::{Digest, Sha256};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .unwrap()
}

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

/// `(name, arguments)` of every line of `commands.txt`.
fn commands() -> Vec<(String, Vec<String>)> {
    let text = std::fs::read_to_string(golden_dir().join("commands.txt")).unwrap();
    let root = root();
    let root = root.to_str().unwrap();
    text.lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .map(|l| {
            let (name, args) = l.split_once(':').expect("`name: arguments`");
            let args = args
                .split_whitespace()
                .map(|a| a.replace("{root}", root))
                .collect();
            (name.trim().to_string(), args)
        })
        .collect()
}

/// Every file under `dir`, relative paths sorted.
fn files(dir: &Path, prefix: &str, out: &mut Vec<(String, PathBuf)>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for p in entries {
        let name = format!("{prefix}{}", p.file_name().unwrap().to_str().unwrap());
        if p.is_dir() {
            files(&p, &format!("{name}/"), out);
        } else {
            out.push((name, p));
        }
    }
}

/// The report's page without its provenance section (the command line, with the binary's
/// path, and the parameter file as read).
fn without_provenance(html: &str) -> String {
    let start = html.find("<h2 id=\"provenance\">");
    let end = html.find("<h2 id=\"assumptions\">");
    match (start, end) {
        (Some(s), Some(e)) if s < e => format!("{}{}", &html[..s], &html[e..]),
        _ => html.to_string(),
    }
}

/// What a command did, as the text the golden file holds.
fn record(args: &[String], scratch: &Path) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_headneck"))
        .arg("--quiet")
        .args(args)
        .current_dir(scratch)
        .output()
        .unwrap();
    let root = root();
    let root = root.to_str().unwrap();
    let clean = |b: &[u8]| String::from_utf8_lossy(b).replace(root, "{root}");
    let mut text = format!(
        "status: {}\n--- stdout\n{}\n--- stderr\n{}\n",
        out.status.code().map_or("signal".into(), |c| c.to_string()),
        clean(&out.stdout),
        clean(&out.stderr)
    );
    let mut written = Vec::new();
    files(scratch, "", &mut written);
    for (name, path) in written {
        let bytes = std::fs::read(&path).unwrap();
        if name.starts_with("report/") {
            let bytes = if name.ends_with("index.html") {
                without_provenance(&String::from_utf8_lossy(&bytes)).into_bytes()
            } else {
                bytes
            };
            let hash = Sha256::digest(&bytes);
            let hex: String = hash.iter().map(|b| format!("{b:02x}")).collect();
            text.push_str(&format!("--- file {name} sha256 {hex}\n"));
        } else {
            text.push_str(&format!("--- file {name}\n{}\n", clean(&bytes)));
        }
    }
    text
}

/// The first line where two texts differ, with its neighbours.
fn first_difference(expected: &str, actual: &str) -> String {
    let (e, a): (Vec<&str>, Vec<&str>) = (expected.lines().collect(), actual.lines().collect());
    let k = e
        .iter()
        .zip(&a)
        .position(|(x, y)| x != y)
        .unwrap_or(e.len().min(a.len()));
    format!(
        "first difference at line {}:\n  expected: {}\n  actual:   {}",
        k + 1,
        e.get(k).unwrap_or(&"<end>"),
        a.get(k).unwrap_or(&"<end>")
    )
}

#[test]
fn the_golden_command_lines_print_the_captured_bytes() {
    let write = std::env::var_os("HEADNECK_GOLDEN_WRITE").is_some();
    let mut failures = Vec::new();
    for (name, args) in commands() {
        let scratch =
            std::env::temp_dir().join(format!("headneck-golden-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&scratch);
        std::fs::create_dir_all(&scratch).unwrap();
        let actual = record(&args, &scratch);
        std::fs::remove_dir_all(&scratch).unwrap();
        let path = golden_dir().join(format!("{name}.txt"));
        if write {
            std::fs::write(&path, &actual).unwrap();
            continue;
        }
        let expected =
            std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        if expected != actual {
            failures.push(format!("{name}: {}", first_difference(&expected, &actual)));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
