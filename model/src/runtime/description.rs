//! What a model declares about itself, as data: names, units, LaTeX, docs, bounds, defaults and
//! the default operating point. A generated model has its [`Description`] as the constant
//! [`Model::DESCRIPTION`](super::Model::DESCRIPTION) (every text borrowed, `Cow::Borrowed`); a
//! model loaded at run time owns a value of the same type (`Cow::Owned`), so tools that work on
//! any model read one description either way.

use std::borrow::Cow;

use super::ParameterBound;

/// One declared name as documentation: a coordinate, an excitation channel or a scalar output
/// channel.
#[derive(Debug, Clone, PartialEq)]
pub struct Declared {
    /// The name (`theta_n`; `head.x` for a component of a vector output).
    pub name: Cow<'static, str>,
    /// The unit as declared (`N * m / rad`), `""` where none is.
    pub unit: Cow<'static, str>,
    /// The LaTeX the printed equations use for it (the declared `tex`, or the one derived from
    /// the name: `theta_n` is `\theta_{n}`).
    pub tex: Cow<'static, str>,
    /// The first paragraph of its doc comment, on one line (`""` without one).
    pub doc: Cow<'static, str>,
}

/// A declared parameter: its name, unit, LaTeX and doc, its bound and its default.
#[derive(Debug, Clone, PartialEq)]
pub struct DeclaredParameter {
    /// Name, unit, LaTeX and doc.
    pub declared: Declared,
    /// The declared bound (`> 0`, `>= 0`, or none).
    pub bound: ParameterBound,
    /// The declared default value, if any (finite and within the bound).
    pub default: Option<f64>,
}

/// Everything a model declares about itself.
#[derive(Debug, Clone, PartialEq)]
pub struct Description {
    /// The model's name.
    pub name: Cow<'static, str>,
    /// The first paragraph of the model's doc comment, on one line.
    pub doc: Cow<'static, str>,
    /// The generalized coordinates, in equation order.
    pub coordinates: Cow<'static, [Declared]>,
    /// The excitation channels, in declaration order.
    pub channels: Cow<'static, [Declared]>,
    /// One entry per scalar output channel (`head.x`), with its output's unit and doc.
    pub outputs: Cow<'static, [Declared]>,
    /// The parameters, in declaration order.
    pub parameters: Cow<'static, [DeclaredParameter]>,
    /// The declared default operating point `q0`, one value per coordinate (0 where the model
    /// declares none): the posture the model is meant to be analysed at.
    pub operating_point: Cow<'static, [f64]>,
    /// Whether the model declares a Rayleigh dissipation function.
    pub dissipation: bool,
    /// Whether the model generates its parameter sensitivities (`generate { sensitivities }`).
    pub sensitivities: bool,
}

impl Description {
    /// The declared default of every parameter in declaration order, or `None` if some
    /// parameter has no default (then the model cannot run without being given it).
    pub fn default_values(&self) -> Option<Vec<f64>> {
        self.parameters.iter().map(|p| p.default).collect()
    }

    /// The index of the parameter named `name`, if any.
    pub fn parameter_index(&self, name: &str) -> Option<usize> {
        self.parameters.iter().position(|p| p.declared.name == name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ONE: Declared = Declared {
        name: Cow::Borrowed("u"),
        unit: Cow::Borrowed("m"),
        tex: Cow::Borrowed("u"),
        doc: Cow::Borrowed("Displacement."),
    };

    /// A description as a generated model has it: a constant of borrowed data.
    const BORROWED: Description = Description {
        name: Cow::Borrowed("Spring"),
        doc: Cow::Borrowed("A spring."),
        coordinates: Cow::Borrowed(&[ONE]),
        channels: Cow::Borrowed(&[]),
        outputs: Cow::Borrowed(&[]),
        parameters: Cow::Borrowed(&[DeclaredParameter {
            declared: Declared {
                name: Cow::Borrowed("k"),
                unit: Cow::Borrowed("N / m"),
                tex: Cow::Borrowed("k"),
                doc: Cow::Borrowed(""),
            },
            bound: ParameterBound::NonNegative,
            default: Some(2.0),
        }]),
        operating_point: Cow::Borrowed(&[0.0]),
        dissipation: false,
        sensitivities: false,
    };

    #[test]
    fn a_borrowed_constant_equals_the_same_description_owned() {
        let owned = Description {
            name: Cow::Owned("Spring".into()),
            doc: Cow::Owned("A spring.".into()),
            coordinates: Cow::Owned(vec![ONE]),
            channels: Cow::Owned(Vec::new()),
            outputs: Cow::Owned(Vec::new()),
            parameters: Cow::Owned(BORROWED.parameters.to_vec()),
            operating_point: Cow::Owned(vec![0.0]),
            dissipation: false,
            sensitivities: false,
        };
        assert_eq!(owned, BORROWED);
        assert_eq!(BORROWED.default_values(), Some(vec![2.0]));
        assert_eq!(BORROWED.parameter_index("k"), Some(0));
        assert_eq!(BORROWED.parameter_index("m"), None);
    }
}
