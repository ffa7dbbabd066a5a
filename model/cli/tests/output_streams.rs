//! Standard output that cannot be written is an outcome, not a panic: a reader that closes the
//! pipe early (`headneck equations | head -1`) ends the command quietly with 141 (128 +
//! SIGPIPE), and a full device (`> /dev/full`) is an error message with status 1.

use std::io::Read;
use std::process::{Command, Stdio};

fn headneck() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_headneck"));
    c.arg("--quiet");
    c
}

#[test]
fn a_closed_pipe_ends_quietly_with_the_sigpipe_status() {
    for args in [&["equations", "--model", "6dof"][..], &["--help"][..]] {
        // A pipe whose reading end is closed before the command starts: its first write
        // meets a broken pipe, deterministically.
        let (reader, writer) = std::io::pipe().unwrap();
        drop(reader);
        let mut child = headneck()
            .args(args)
            .stdout(writer)
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let status = child.wait().unwrap();
        let mut stderr = String::new();
        child
            .stderr
            .take()
            .unwrap()
            .read_to_string(&mut stderr)
            .unwrap();
        assert_eq!(
            status.code(),
            Some(headneck::EXIT_BROKEN_PIPE),
            "{args:?}: {stderr}"
        );
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
        assert!(stderr.is_empty(), "{args:?} should end quietly: {stderr}");
    }
}

#[test]
fn a_full_device_is_an_error_message() {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        eprintln!("no /dev/full on this system: skipped");
        return;
    };
    for args in [&["equations"][..], &["--help"][..]] {
        let out = headneck()
            .args(args)
            .stdout(full.try_clone().unwrap())
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {stderr}");
        assert!(
            stderr.contains("cannot write to standard output"),
            "{args:?}: {stderr}"
        );
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    }
}
