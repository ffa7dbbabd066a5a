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

/// Checks model `M`'s `DESCRIPTION` against its other constants and its parameter set
/// (`defaults` is `<M>Parameters::DEFAULTS`, an inherent constant generic code cannot name),
/// that `from_values` and `write_values` invert each other, and that the model runs on its
/// declared defaults alone: they validate, and at the declared operating point the mass
/// matrix is regular and every mode stable. Returns the model's name and natural frequencies
/// there (Hz).
fn description_agrees<M, const N: usize, const C: usize, const K: usize>(
    defaults: &[(&str, f64)],
) -> (&'static str, Vec<f64>)
where
    M: model::Model<N, C, K>,
{
    use model::{ParameterBound, ParameterSet};
    let d = M::DESCRIPTION;
    let names =
        |v: &[model::Declared]| -> Vec<String> { v.iter().map(|x| x.name.to_string()).collect() };
    assert_eq!(d.name, M::NAME);
    assert_eq!(names(&d.coordinates), M::COORDINATES, "{}", M::NAME);
    assert_eq!(names(&d.channels), M::CHANNELS, "{}", M::NAME);
    assert_eq!(names(&d.outputs), M::OUTPUTS, "{}", M::NAME);
    let parameters: Vec<&str> = d.parameters.iter().map(|p| &*p.declared.name).collect();
    assert_eq!(parameters, M::Parameters::NAMES, "{}", M::NAME);
    let units: Vec<&str> = d.parameters.iter().map(|p| &*p.declared.unit).collect();
    assert_eq!(units, M::Parameters::UNITS, "{}", M::NAME);
    let bounds: Vec<ParameterBound> = d.parameters.iter().map(|p| p.bound).collect();
    assert_eq!(bounds, M::Parameters::BOUNDS, "{}", M::NAME);
    let declared: Vec<(&str, f64)> = d
        .parameters
        .iter()
        .filter_map(|p| Some((&*p.declared.name, p.default?)))
        .collect();
    assert_eq!(declared, defaults, "{}", M::NAME);
    assert_eq!(d.operating_point.len(), N, "{}", M::NAME);
    for p in d.parameters.iter() {
        if let Some(v) = p.default {
            assert!(p.bound.admits(v), "{}: {} = {v}", M::NAME, p.declared.name);
        }
    }
    // Distinct values, so a permutation would show.
    let values: Vec<f64> = (0..d.parameters.len()).map(|i| 0.5 + i as f64).collect();
    let p = M::Parameters::from_values(&values).expect("one value per parameter");
    for (i, v) in values.iter().enumerate() {
        assert_eq!(p.value(i), Some(*v), "{}", M::NAME);
    }
    let mut out = vec![f64::NAN; values.len()];
    p.write_values(&mut out);
    assert_eq!(out, values, "{}", M::NAME);
    assert!(M::Parameters::from_values(&values[1..]).is_none());
    assert!(M::Parameters::from_values(&[values.clone(), vec![1.0]].concat()).is_none());
    // Every model of the catalog runs without a parameter file: every parameter defaults.
    let values = d
        .default_values()
        .unwrap_or_else(|| panic!("{}: a parameter without a default", M::NAME));
    let p = M::Parameters::from_values(&values).expect("one value per parameter");
    assert!(p.validate().is_ok(), "{}: the defaults validate", M::NAME);
    let q0 = nalgebra::SVector::<f64, N>::from_column_slice(&d.operating_point);
    let rest = nalgebra::SVector::<f64, N>::zeros();
    M::accelerations(&p, &q0, &rest, &model::Base::at_rest())
        .unwrap_or_else(|e| panic!("{}: at its operating point: {e}", M::NAME));
    let s = model::analysis::stability::stability(&M::linearize(&p, &q0), &M::COORDINATES)
        .expect("the modes of the defaults");
    assert!(s.is_stable(), "{}: {:?}", M::NAME, s.unstable);
    (M::NAME, s.modes.frequencies_hz)
}

#[test]
fn every_description_agrees_with_its_model() {
    use model::models::*;
    let checked = [
        description_agrees::<HeadNeck4, _, _, _>(HeadNeck4Parameters::DEFAULTS),
        description_agrees::<HeadNeck6, _, _, _>(HeadNeck6Parameters::DEFAULTS),
        description_agrees::<HeadNeck4Exact, _, _, _>(HeadNeck4ExactParameters::DEFAULTS),
        description_agrees::<ThetaH1, _, _, _>(ThetaH1Parameters::DEFAULTS),
        description_agrees::<Chain1, _, _, _>(chains::Chain1Parameters::DEFAULTS),
        description_agrees::<Chain2, _, _, _>(chains::Chain2Parameters::DEFAULTS),
        description_agrees::<Chain3, _, _, _>(chains::Chain3Parameters::DEFAULTS),
        description_agrees::<Chain4, _, _, _>(chains::Chain4Parameters::DEFAULTS),
    ];
    let names: Vec<&str> = checked.iter().map(|c| c.0).collect();
    let listed: Vec<&str> = CATALOG.iter().map(|e| e.name).collect();
    assert_eq!(names, listed, "every catalog model is checked");
    // What chains.rs's module docs state of the chains' modes.
    let hz = |name: &str| -> Vec<f64> {
        let f = &checked.iter().find(|c| c.0 == name).unwrap().1;
        f.iter().map(|x| (x * 100.0).round() / 100.0).collect()
    };
    assert_eq!(hz("Chain1"), [4.82, 6.29]);
    let four = hz("Chain4");
    assert_eq!((four[0], four[7]), (0.69, 22.03), "{four:?}");
}

/// The checked declarations' plain-data description (what a model loaded at run time is
/// described by) as a `model::Description` that owns its data.
fn owned(d: &derivation::lagrangian::check::Description) -> model::Description {
    use derivation::lagrangian::ast::Bound;
    use derivation::lagrangian::check::Declared;
    let declared = |x: &Declared| model::Declared {
        name: x.name.clone().into(),
        unit: x.unit.clone().into(),
        tex: x.tex.clone().into(),
        doc: x.doc.clone().into(),
    };
    let list = |v: &[Declared]| v.iter().map(declared).collect::<Vec<_>>().into();
    model::Description {
        name: d.name.clone().into(),
        doc: d.doc.clone().into(),
        coordinates: list(&d.coordinates),
        channels: list(&d.channels),
        outputs: list(&d.outputs),
        parameters: d
            .parameters
            .iter()
            .map(|p| model::DeclaredParameter {
                declared: declared(&p.declared),
                bound: match p.bound {
                    Some(Bound::Positive) => model::ParameterBound::Positive,
                    Some(Bound::NonNegative) => model::ParameterBound::NonNegative,
                    None => model::ParameterBound::Unbounded,
                },
                default: p.default,
            })
            .collect::<Vec<_>>()
            .into(),
        operating_point: d.operating_point.clone().into(),
        dissipation: d.dissipation,
        sensitivities: d.sensitivities,
    }
}

fn description_of<M, const N: usize, const C: usize, const K: usize>() -> model::Description
where
    M: model::Model<N, C, K>,
{
    M::DESCRIPTION
}

/// The compiled description of every catalog model is the one its checked source gives, as a
/// model loaded from text would have it: the two are rendered from one value.
#[test]
fn compiled_descriptions_are_the_checked_ones() {
    macro_rules! compare {
        ($($ty:ident = $file:literal),* $(,)?) => {$({
            let entry = model::models::catalog::find(stringify!($ty)).unwrap();
            let checked = derivation::lagrangian::source::check(entry.source, entry.name)
                .expect("a catalog model checks");
            let compiled = description_of::<model::models::$ty, _, _, _>();
            assert_eq!(owned(&checked.declarations.description), compiled, "{}", entry.name);
        })*};
    }
    model::for_each_model!(compare);
}
