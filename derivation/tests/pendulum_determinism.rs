//! The generated text of the n-link pendulum on a cart is byte-identical from run to run.
//!
//! The derivation keeps `HashMap`s whose hash keys are random per map (std's `RandomState`
//! seeds each thread randomly and steps per map) and differ from process to process. Nothing in
//! `derivation` is threaded, so "across thread counts" reduces to "across threads": the text
//! generated on two different threads of this process and in two separate processes (this test
//! binary, re-run on this test alone) must be the same. The text is the whole `lagrangian!`
//! expansion (every generated function, the equations' plain and LaTeX texts) for n = 5, plus
//! the plain listing of the mass-matrix-and-forcing program for n = 10 (larger sizes take too
//! long in a debug build; `examples/pendulum_scale.rs --listing 60` prints the n = 60 listing
//! for a release-build comparison of two processes).

use derivation::lagrangian::{self, source};
use derivation::{pipeline, systems};

/// Set in the child processes: the file to write the generated text to.
const OUT: &str = "DERIVATION_PENDULUM_DETERMINISM_OUT";
/// Links of the model expanded by the macro pipeline.
const EXPANDED: usize = 5;
/// Links of the model whose mass-and-forcing listing is compared.
const LISTED: usize = 10;

fn generated_text() -> String {
    let src = systems::pendulum_on_cart_source(EXPANDED);
    let name = format!("PendulumOnCart{EXPANDED}");
    let tokens = source::find(&src, &name).expect("the generated source has the model");
    let mut text = lagrangian::generate(tokens).to_string();
    let c = systems::pendulum_on_cart(LISTED).unwrap();
    let mut pool = c.pool;
    let d = pipeline::run(&mut pool, &c.system, &c.declarations.channel_symbols).unwrap();
    text.push_str("\n==== mass and forcing\n");
    text.push_str(&d.mass_and_forcing.to_plain(&mut pool));
    text
}

fn first_difference(a: &str, b: &str) -> Option<usize> {
    a.bytes().zip(b.bytes()).position(|(x, y)| x != y)
}

#[test]
fn generated_text_is_identical_across_threads_and_processes() {
    const NAME: &str = "generated_text_is_identical_across_threads_and_processes";
    if let Some(path) = std::env::var_os(OUT) {
        std::fs::write(path, generated_text()).expect("the child writes its output");
        return;
    }
    let here = generated_text();
    assert!(
        here.contains("fn mass_matrix"),
        "the expansion generated code"
    );
    assert!(
        !here.contains("compile_error"),
        "the expansion has no errors"
    );
    let other_thread = std::thread::spawn(generated_text).join().unwrap();
    let run = |i: usize| {
        let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!(
            "pendulum-determinism-{}-{i}.txt",
            std::process::id()
        ));
        let status = std::process::Command::new(std::env::current_exe().unwrap())
            .args(["--exact", NAME, "--test-threads=1", "--quiet"])
            .env(OUT, &path)
            .stdout(std::process::Stdio::null())
            .status()
            .expect("the test binary runs");
        assert!(status.success(), "child {i} failed: {status}");
        let text = std::fs::read_to_string(&path).expect("the child wrote its output");
        std::fs::remove_file(&path).ok();
        text
    };
    for (what, text) in [
        ("another thread", other_thread),
        ("child process 1", run(1)),
        ("child process 2", run(2)),
    ] {
        if let Some(at) = first_difference(&here, &text) {
            let from = at.saturating_sub(80);
            panic!(
                "{what} differs at byte {at}:\n{}\n{}",
                &here[from..(at + 80).min(here.len())],
                &text[from..(at + 80).min(text.len())]
            );
        }
        assert_eq!(
            here.len(),
            text.len(),
            "{what} generated a different length"
        );
    }
}
