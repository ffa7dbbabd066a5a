//! The one harness of the binary tests: run `headneck --quiet ARGS` and check its outcome.
#![allow(dead_code)] // each test file uses the part it needs

use std::process::{Command, Output};

/// Runs the built `headneck` with `--quiet` and `args`.
pub fn headneck(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_headneck"))
        .arg("--quiet")
        .args(args)
        .output()
        .unwrap()
}

/// Runs a command that must succeed and returns its standard output.
pub fn succeeds(args: &[&str]) -> String {
    let out = headneck(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}
