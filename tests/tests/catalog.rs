//! No hand-kept list may miss a model: every `lagrangian!` block in `model/src/models/` is in
//! the catalog (`model::models::CATALOG`), which drives the snapshots, the operation counts and
//! the benchmarks, with the file that defines it.

use model::models::CATALOG;
use proc_macro2::TokenTree;

/// The names of the `lagrangian!` invocations of a source file, in order.
fn lagrangian_names(source: &str) -> Vec<String> {
    let file = syn::parse_file(source).expect("model source parses");
    let mut names = Vec::new();
    for item in file.items {
        let syn::Item::Macro(m) = item else { continue };
        // `lagrangian!`, `model::lagrangian!` or `crate::lagrangian!`.
        if m.mac
            .path
            .segments
            .last()
            .is_none_or(|s| s.ident != "lagrangian")
        {
            continue;
        }
        // `#[doc = ...]* [pub] Name { ... }`: the first identifier that is not `pub`, outside
        // the attributes' brackets.
        let name = m.mac.tokens.clone().into_iter().find_map(|t| match t {
            TokenTree::Ident(i) if i != "pub" => Some(i.to_string()),
            _ => None,
        });
        names.push(name.expect("a lagrangian! block names its model"));
    }
    names
}

#[test]
fn every_model_file_block_is_in_the_catalog() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../model/src/models");
    let mut found = Vec::new();
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .expect("model/src/models exists")
        .map(|e| e.expect("readable entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "rs"))
        .collect();
    files.sort();
    for path in files {
        let text = std::fs::read_to_string(&path).expect("readable model file");
        let rel = format!(
            "model/src/models/{}",
            path.file_name().unwrap().to_string_lossy()
        );
        let names = lagrangian_names(&text);
        // Every invocation in the file is a top-level item the scan saw (none hidden in a
        // nested module, which the scan would miss).
        assert_eq!(
            names.len(),
            text.matches("lagrangian! {").count(),
            "{rel}: a lagrangian! block the scan does not see"
        );
        for name in names {
            let entry = CATALOG.iter().find(|e| e.name == name).unwrap_or_else(|| {
                panic!("{name} ({rel}) is not in the catalog: add it to model::for_each_model!")
            });
            assert_eq!(entry.source_path, rel, "{name} is listed with another file");
            assert_eq!(
                entry.source, text,
                "{name}: the catalog holds a stale copy of {rel}"
            );
            found.push(name);
        }
    }
    let listed: Vec<&str> = CATALOG.iter().map(|e| e.name).collect();
    let mut sorted_found = found.clone();
    sorted_found.sort();
    let mut sorted_listed: Vec<String> = listed.iter().map(|s| s.to_string()).collect();
    sorted_listed.sort();
    assert_eq!(
        sorted_found, sorted_listed,
        "the catalog lists a model that no file defines"
    );
}

#[test]
fn the_scan_finds_blocks_and_skips_other_macros() {
    let src = "lagrangian! { /// doc\n pub A { } }\nprintln!(\"x\");\nmodel::lagrangian! { B { } }";
    assert_eq!(lagrangian_names(src), ["A", "B"]);
}
