//! The one list of models. Everything that iterates over models - the snapshots of equations
//! and generated code, the operation-count table, the benchmarks, the determinism check -
//! takes them from here, so adding a model is one `lagrangian!` block plus one line in
//! [`for_each_model!`](crate::for_each_model). A test in `tests/tests/catalog.rs` reads every
//! file of `model/src/models/` and fails if a `lagrangian!` block is missing from the list.

use std::sync::OnceLock;

use crate::dynamic::{DynModel, Generated};
use crate::runtime::LinearSensitivity;
use crate::Model;

/// Calls `$callback! { Type = "file.rs", ... }` with every model of the crate and the file of
/// `model/src/models/` that defines it, in a fixed order (the thesis's models first).
///
/// The callback is a `macro_rules!` macro taking `$($ty:ident = $file:literal),*`; with it a
/// benchmark or test can name each model's type, which a `const` table cannot provide.
#[macro_export]
macro_rules! for_each_model {
    ($callback:ident) => {
        $callback! {
            HeadNeck4 = "head_neck4.rs",
            HeadNeck6 = "head_neck6.rs",
            HeadNeck4Exact = "head_neck6.rs",
            ThetaH1 = "theta_h1.rs",
            Chain1 = "chains.rs",
            Chain2 = "chains.rs",
            Chain3 = "chains.rs",
            Chain4 = "chains.rs",
        }
    };
}

/// What is known of a model without naming its type: its name, its source, its equations as
/// text and the operation counts of its generated functions.
#[derive(Debug, Clone, Copy)]
pub struct CatalogEntry {
    /// The model's type name, `Model::NAME` (`HeadNeck4`).
    pub name: &'static str,
    /// The file that defines it, relative to the workspace root.
    pub source_path: &'static str,
    /// That file's text (its `lagrangian!` block is the model's only definition).
    pub source: &'static str,
    /// Number of generalized coordinates.
    pub dof: usize,
    /// Number of excitation channels.
    pub channels: usize,
    /// Number of scalar outputs.
    pub outputs: usize,
    /// Coordinate names, in equation order.
    pub coordinates: &'static [&'static str],
    /// Derived equations in Table 3's layout, plain text.
    pub equations: &'static str,
    /// The same, LaTeX.
    pub equations_latex: &'static str,
    /// Linearized equations in Table 4's layout, plain text.
    pub linear_equations: &'static str,
    /// The same, LaTeX.
    pub linear_equations_latex: &'static str,
    /// Operations of each generated function (the rule of `derivation::codegen::shape`).
    pub operation_counts: &'static [(&'static str, usize)],
    /// The fingerprint of the model's straight-line programs as the macro built them
    /// (`PROGRAMS_FINGERPRINT`).
    pub programs_fingerprint: u64,
}

impl CatalogEntry {
    /// The entry of model `M` defined in `file` (a name in `model/src/models/`).
    pub const fn of<M, const N: usize, const C: usize, const K: usize>(
        source_path: &'static str,
        source: &'static str,
        operation_counts: &'static [(&'static str, usize)],
        programs_fingerprint: u64,
    ) -> Self
    where
        M: Model<N, C, K>,
    {
        CatalogEntry {
            name: M::NAME,
            source_path,
            source,
            dof: N,
            channels: C,
            outputs: K,
            coordinates: &M::COORDINATES,
            equations: M::EQUATIONS,
            equations_latex: M::EQUATIONS_LATEX,
            linear_equations: M::LINEAR_EQUATIONS,
            linear_equations_latex: M::LINEAR_EQUATIONS_LATEX,
            operation_counts,
            programs_fingerprint,
        }
    }

    /// The model's name in snake case (`HeadNeck4` -> `head_neck4`, `ThetaH1` -> `theta_h1`),
    /// the prefix of its snapshot files.
    pub fn key(&self) -> String {
        let mut s = String::new();
        for (i, c) in self.name.chars().enumerate() {
            if c.is_ascii_uppercase() {
                if i > 0 {
                    s.push('_');
                }
                s.push(c.to_ascii_lowercase());
            } else {
                s.push(c);
            }
        }
        s
    }
}

macro_rules! catalog {
    ($($ty:ident = $file:literal),* $(,)?) => {
        /// Every model of the crate, in the order of [`for_each_model!`](crate::for_each_model).
        pub const CATALOG: &[CatalogEntry] = &[$(
            CatalogEntry::of::<super::$ty, _, _, _>(
                concat!("model/src/models/", $file),
                include_str!($file),
                &super::$ty::OPERATION_COUNTS,
                super::$ty::PROGRAMS_FINGERPRINT,
            )
        ),*];
    };
}
for_each_model!(catalog);

/// The wrapper that brings a generated model with sensitivities to [`DynModel`]; the sizes
/// are inferred from `M`'s one implementation of the traits.
const fn wrap<M, const N: usize, const C: usize, const K: usize, const P: usize>(
) -> Generated<M, N, C, K, P>
where
    M: LinearSensitivity<N, C, K, P>,
{
    Generated::new()
}

macro_rules! dynamic {
    ($($ty:ident = $file:literal),* $(,)?) => {
        /// Every model of the catalog as a [`DynModel`], in the order of
        /// [`for_each_model!`](crate::for_each_model): what the tools reach by name.
        pub fn dynamic_models() -> &'static [(&'static str, Box<dyn DynModel>)] {
            static MODELS: OnceLock<Vec<(&'static str, Box<dyn DynModel>)>> = OnceLock::new();
            MODELS.get_or_init(|| {
                vec![$(
                    (
                        stringify!($ty),
                        Box::new(wrap::<super::$ty, _, _, _, _>()) as Box<dyn DynModel>,
                    )
                ),*]
            })
        }
    };
}
for_each_model!(dynamic);

/// The catalog model named `name` (`Model::NAME`) as a [`DynModel`], if there is one.
pub fn dynamic(name: &str) -> Option<&'static dyn DynModel> {
    dynamic_models()
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, m)| &**m)
}

/// The catalog entry of the model named `name` (`Model::NAME`), if there is one.
pub fn find(name: &str) -> Option<&'static CatalogEntry> {
    CATALOG.iter().find(|e| e.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_are_snake_case_names() {
        let keys: Vec<String> = CATALOG.iter().map(CatalogEntry::key).collect();
        assert_eq!(
            keys,
            [
                "head_neck4",
                "head_neck6",
                "head_neck4_exact",
                "theta_h1",
                "chain1",
                "chain2",
                "chain3",
                "chain4"
            ]
        );
    }

    #[test]
    fn every_entry_is_its_model_and_names_are_unique() {
        let h4 = find("HeadNeck4").expect("HeadNeck4 is listed");
        assert_eq!((h4.dof, h4.channels, h4.outputs), (4, 3, 6));
        assert!(h4.source.contains("pub HeadNeck4 {"));
        assert_eq!(
            h4.equations,
            <super::super::HeadNeck4 as Model<4, 3, 6>>::EQUATIONS
        );
        for (i, a) in CATALOG.iter().enumerate() {
            assert!(
                a.source.contains(&format!("pub {} {{", a.name)),
                "{} is not defined in {}",
                a.name,
                a.source_path
            );
            for b in &CATALOG[i + 1..] {
                assert_ne!(a.name, b.name);
            }
        }
        assert!(find("NoSuchModel").is_none());
    }

    /// Every catalog model reaches the dynamic interface, named and sized as its entry.
    #[test]
    fn every_entry_is_a_dynamic_model() {
        assert_eq!(dynamic_models().len(), CATALOG.len());
        for e in CATALOG {
            let m = dynamic(e.name).unwrap_or_else(|| panic!("{}", e.name));
            assert_eq!(m.name(), e.name);
            assert_eq!(
                (m.dof(), m.channel_count(), m.output_count()),
                (e.dof, e.channels, e.outputs)
            );
            assert_eq!(m.equations().plain, e.equations);
        }
        assert!(dynamic("NoSuchModel").is_none());
    }
}
