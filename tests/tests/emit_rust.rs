//! A model loaded from its file at run time (`derivation::lagrangian::file::load`) emits the
//! very Rust the macro generates from it: for every catalog model, `file::emit_rust` of its
//! source file equals, line for line, the body of its `*_generated_rust.snap` snapshot (the
//! text after insta's header).

use derivation::lagrangian::file;
use model::models::CATALOG;

/// The snapshot's text after its `---` header.
fn snapshot_body(text: &str) -> &str {
    let rest = text.strip_prefix("---\n").expect("an insta header");
    let end = rest.find("\n---\n").expect("the end of the header");
    &rest[end + "\n---\n".len()..]
}

#[test]
fn emit_rust_of_every_catalog_file_is_its_generated_code_snapshot() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/..");
    for e in CATALOG {
        let text =
            std::fs::read_to_string(format!("{root}/{}", e.source_path)).expect("the model's file");
        let mut built = file::load(e.source_path, &text, Some(e.name))
            .unwrap_or_else(|d| panic!("{}: {d}", e.name));
        let emitted = file::emit_rust(&mut built);
        let snap = std::fs::read_to_string(format!(
            "{root}/tests/tests/snapshots/{}_generated_rust.snap",
            e.key()
        ))
        .expect("the snapshot");
        let expected = snapshot_body(&snap);
        let (got, want): (Vec<&str>, Vec<&str>) = (
            emitted.trim_end().lines().collect(),
            expected.trim_end().lines().collect(),
        );
        for (k, (g, w)) in got.iter().zip(&want).enumerate() {
            assert_eq!(g, w, "{}: line {} differs", e.name, k + 1);
        }
        assert_eq!(got.len(), want.len(), "{}: line count", e.name);
    }
}
