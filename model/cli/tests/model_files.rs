//! Any model through the commands: the catalog's models by name and model files derived at
//! run time (`--model-file`), their parameter files, and their bad inputs. Every mistake of
//! the model language, reached from a file, is the macro's message at the same line and
//! column (the compile-fail cases run as files); a bad parameter file names what is wrong;
//! nothing is written when a command fails.

mod common;
use common::{headneck, succeeds};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "headneck-model-files-{}-{name}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn seated() -> String {
    root()
        .join("docs/examples/seated_head.lagrangian")
        .to_str()
        .unwrap()
        .to_string()
}

/// Runs a command from `dir` (so that relative paths in messages are as typed).
fn in_dir(dir: &Path, args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_headneck"))
        .arg("--quiet")
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

/// Every compile-fail case of the language, given to `derive` as a file, prints exactly the
/// compiler's message for it (the `.stderr` beside it) and exits 1.
#[test]
fn every_mistake_of_the_language_is_the_macros_message_from_a_file() {
    let ui = root().join("tests/compile-fail");
    let mut cases: Vec<PathBuf> = std::fs::read_dir(ui.join("ui"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "rs"))
        .collect();
    cases.sort();
    assert!(cases.len() >= 60, "{} cases", cases.len());
    for case in &cases {
        let name = case.file_name().unwrap().to_str().unwrap();
        let relative = format!("ui/{name}");
        let out = in_dir(&ui, &["derive", &relative]);
        let expected = std::fs::read_to_string(case.with_extension("stderr")).unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{name}: {stderr}");
        assert_eq!(stderr.trim_end(), expected.trim_end(), "{name}");
        assert!(out.stdout.is_empty(), "{name}");
    }
}

/// A bad model file fails every model-taking command the same way, and writes no file.
#[test]
fn a_bad_model_file_fails_with_its_location_and_writes_nothing() {
    let d = scratch("bad");
    std::fs::write(
        d.join("bad.lagrangian"),
        "Bad {\n    coordinates { u [m] }\n    parameters { k [N/m] = 100 }\n    kinetic = dt(u)^2 / 2;\n    potential = k * u^2 / 2 + c;\n}\n",
    )
    .unwrap();
    for args in [
        vec![
            "modes",
            "--model-file",
            "bad.lagrangian",
            "--csv",
            "out.csv",
        ],
        vec!["frf", "--model-file", "bad.lagrangian", "--csv", "out.csv"],
        vec![
            "linearize",
            "--model-file",
            "bad.lagrangian",
            "--csv",
            "out.csv",
        ],
        vec!["equations", "--model-file", "bad.lagrangian"],
    ] {
        let out = in_dir(&d, &args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        assert!(
            stderr.starts_with("error: unknown symbol `c`")
                && stderr.contains(" --> bad.lagrangian:5:31\n")
                && stderr.contains("5 |     potential = k * u^2 / 2 + c;\n")
                && stderr.contains("  |                               ^"),
            "{args:?}: {stderr}"
        );
        assert!(!d.join("out.csv").exists(), "{args:?} wrote a file");
    }
    // a missing file, and a model whose expansion exceeds the bound
    let out = in_dir(&d, &["modes", "--model-file", "missing.lagrangian"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr)
        .contains("cannot read the model file missing.lagrangian"));
    let huge = std::fs::read_to_string(root().join("fuzz/findings/lagrangian-huge-power")).unwrap();
    std::fs::write(d.join("huge.lagrangian"), huge).unwrap();
    let out = in_dir(&d, &["modes", "--model-file", "huge.lagrangian"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("huge.lagrangian:1:") && stderr.contains("expansion"),
        "{stderr}"
    );
}

/// A model's parameter file: values with units or unit suffixes, the operating point, the
/// channel and outputs; and each of its mistakes named.
#[test]
fn a_models_parameter_file() {
    let d = scratch("params");
    let model = seated();
    let write = |name: &str, text: &str| {
        let p = d.join(name);
        std::fs::write(&p, text).unwrap();
        p
    };
    let good = write(
        "good.toml",
        "[parameters]\nk_n = \"45 N*m/rad\"\nk_h_n_cm_per_rad = 2500\nl_h = \"55 mm\"\n\n[analysis]\nchannel = \"x\"\noutputs = [\"head.x\"]\n",
    );
    let text = succeeds(&[
        "--params",
        s(&good),
        "frf",
        "--model-file",
        &model,
        "--points",
        "20",
    ]);
    assert!(
        text.contains("with l_h, k_n, k_h from the parameter file"),
        "{text}"
    );
    assert!(text.contains("head.x transmissibility peak:"), "{text}");
    assert!(!text.contains("head.z"), "{text}");
    // the same spring two ways gives the same modes
    let a = write("a.toml", "[parameters]\nk_h = \"25 N*m/rad\"\n");
    let b = write("b.toml", "[parameters]\nk_h_n_cm_per_rad = 2500\n");
    let modes = |p: &Path| {
        let t = succeeds(&["--params", s(p), "modes", "--model-file", &model]);
        t.lines().skip(2).collect::<Vec<_>>().join("\n")
    };
    assert_eq!(modes(&a), modes(&b));
    for (text, says) in [
        (
            "[parameters]\nk_q = \"1 N*m/rad\"\n",
            "unknown key `parameters.k_q`",
        ),
        (
            "[parameters]\nk_h = \"1 kg\"\n",
            "is a mass, where `k_h` is a rotational stiffness",
        ),
        (
            "[parameters]\nk_h_cm = 3\n",
            "the suffix `_cm` names a length",
        ),
        (
            "[parameters]\nk_h = 25\n",
            "has no unit: write `k_h_n_cm_per_rad = 25`",
        ),
        ("[parameters]\nm_h = \"-1 kg\"\n", "`m_h` = -1: must be > 0"),
        (
            "[operating_point]\ntheta_x = \"1 deg\"\n",
            "unknown key `operating_point.theta_x`",
        ),
        (
            "[analysis]\nchannel = \"y\"\n",
            "has no channel `y` (it has x, z)",
        ),
        (
            "[assumptions]\nneck_inertia = true\n",
            "belongs to the parameter file of the thesis's models",
        ),
        ("[helmet]\n", "unknown section `helmet`"),
        (
            "[parameters]\nk_h = \"25 N*m/rad\"\nk_h_n_m_per_rad = 25\n",
            "gives `k_h` twice",
        ),
    ] {
        let p = write("bad.toml", text);
        let out = headneck(&[
            "--params",
            s(&p),
            "modes",
            "--model-file",
            &model,
            "--csv",
            s(&d.join("o.csv")),
        ]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{text}");
        assert!(stderr.contains(says), "{text}: {stderr}");
        assert!(!d.join("o.csv").exists());
    }
    // a parameter without a default must be given
    std::fs::write(
        d.join("required.lagrangian"),
        "Spring {\n    coordinates { u [m] }\n    parameters { m [kg] > 0, k [N/m] >= 0 = 100 }\n    kinetic = m * dt(u)^2 / 2;\n    potential = k * u^2 / 2;\n}\n",
    )
    .unwrap();
    let out = in_dir(&d, &["modes", "--model-file", "required.lagrangian"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("declares no default for m: give it in [parameters]"),
        "{stderr}"
    );
    let p = write("m.toml", "[parameters]\nm_kg = 2\n");
    let text = succeeds(&[
        "--params",
        s(&p),
        "modes",
        "--model-file",
        s(&d.join("required.lagrangian")),
    ]);
    // sqrt(100 / 2) / 2 pi = 1.1254 Hz
    assert!(text.contains("1.1254"), "{text}");
}

/// An operating point that is not an equilibrium is a warning that states r0; one solved for
/// is none.
#[test]
fn the_operating_point_warning_states_r0() {
    let text = succeeds(&["modes", "--model", "HeadNeck4"]);
    assert!(
        text.contains("warning: the operating point is not a static equilibrium: the static residual r0 is theta_n 4.40588 N*m"),
        "{text}"
    );
    let d = scratch("equilibrium");
    let p = d.join("eq.toml");
    std::fs::write(&p, "[operating_point]\nequilibrium = true\n").unwrap();
    let text = succeeds(&["--params", s(&p), "modes", "--model", "HeadNeck4"]);
    assert!(text.contains("at its static equilibrium"), "{text}");
    assert!(!text.contains("warning"), "{text}");
    // the seated model is upright at rest: no warning
    let text = succeeds(&["modes", "--model-file", &seated()]);
    assert!(!text.contains("warning"), "{text}");
}

/// The catalog's HeadNeck4, at its declared defaults (the center helmet with the 5 Hz spring
/// at the case's posture), is the thesis's 4dof model of the center case.
#[test]
fn the_catalog_head_neck4_is_the_center_case() {
    let rows = |text: &str| -> Vec<String> {
        text.lines()
            .filter(|l| l.trim_start().starts_with(|c: char| c.is_ascii_digit()))
            .map(|l| l.split_whitespace().take(4).collect::<Vec<_>>().join(" "))
            .collect()
    };
    let generic = succeeds(&["modes", "--model", "HeadNeck4"]);
    let thesis = succeeds(&["modes", "--model", "4dof", "--case", "center"]);
    assert_eq!(rows(&generic), rows(&thesis));
    assert_eq!(rows(&generic).len(), 4);
    // and the file of the same model is the same model
    let file = root().join("model/src/models/head_neck4.rs");
    let loaded = succeeds(&["modes", "--model-file", s(&file)]);
    assert_eq!(rows(&loaded), rows(&generic));
}

/// Every model-taking command takes every catalog model by name and a model file.
#[test]
fn every_command_takes_every_model() {
    let d = scratch("every");
    let model = seated();
    for name in [
        "HeadNeck4",
        "HeadNeck6",
        "HeadNeck4Exact",
        "ThetaH1",
        "Chain1",
        "Chain2",
        "Chain3",
        "chain4",
    ] {
        for cmd in ["equations", "modes", "linearize"] {
            let out = headneck(&[cmd, "--model", name]);
            assert!(
                out.status.success(),
                "{cmd} --model {name}: {}",
                String::from_utf8_lossy(&out.stderr)
            );
        }
        let out = headneck(&["frf", "--model", name, "--points", "10"]);
        assert!(
            out.status.success(),
            "frf --model {name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    for args in [
        vec!["equations", "--model-file", &model, "--linear", "--latex"],
        vec!["linearize", "--model-file", &model],
        vec!["modes", "--model-file", &model],
        vec!["frf", "--model-file", &model, "--points", "10"],
        vec![
            "simulate",
            "--model-file",
            &model,
            "--sine",
            "0.2g",
            "--duration",
            "0.5",
        ],
        vec!["derive", &model, "--emit", "rust"],
    ] {
        let out = in_dir(&d, &args);
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    // the thesis's flags are refused on other models
    let out = headneck(&["modes", "--model", "Chain3", "--case", "front"]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("--case applies to the thesis's models"));
    let out = headneck(&["frf", "--model", "Chain3", "--channel", "q"]);
    assert!(String::from_utf8_lossy(&out.stderr)
        .contains("Chain3 has no excitation channel `q`: it has x, y, z"));
}

/// The 24-DOF spine, out of the catalog, reaches the commands as a model file.
#[test]
fn the_spine_is_a_model_file() {
    let file = root().join("model/spine/src/cervical_spine.rs");
    let text = succeeds(&["modes", "--model-file", s(&file)]);
    assert!(text.starts_with("CervicalSpine (model file"), "{text}");
    let modes = text
        .lines()
        .filter(|l| l.trim_start().starts_with(|c: char| c.is_ascii_digit()))
        .count();
    assert_eq!(modes, 24, "{text}");
}

/// `derive --emit rust` is the Rust the macro generates from the file: the generated-code
/// snapshot of the catalog model, after the comment that says so.
#[test]
fn derive_emits_the_macros_rust() {
    let file = root().join("model/src/models/theta_h1.rs");
    let text = succeeds(&["derive", s(&file), "--emit", "rust"]);
    let snap =
        std::fs::read_to_string(root().join("tests/tests/snapshots/theta_h1_generated_rust.snap"))
            .unwrap();
    let body = snap.splitn(3, "---\n").nth(2).unwrap();
    let code: String = text.lines().skip(3).map(|l| format!("{l}\n")).collect();
    assert_eq!(code.trim_end(), body.trim_end());
}
