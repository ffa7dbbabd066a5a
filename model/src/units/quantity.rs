//! Values with their unit as a person types them: `4.5 cm`, `15N*m/rad`, `0.5g`, `-2e-1 m/s2`.

use super::dimension::Dimension;
use super::unit::{Unit, UnitError};

/// Splits `text` into its number and the unit after it (empty when there is none): the longest
/// leading part that reads as a number (`inf` and `nan` read as numbers; a unit never starts
/// with a digit).
pub fn split_number(text: &str) -> Option<(f64, &str)> {
    let text = text.trim();
    let mut ends: Vec<usize> = text.char_indices().map(|(i, _)| i).skip(1).collect();
    ends.push(text.len());
    ends.into_iter().rev().find_map(|end| {
        let value = text[..end].trim().parse::<f64>().ok()?;
        Some((value, text[end..].trim()))
    })
}

/// Why a value with a unit could not be read.
#[derive(Debug, Clone, PartialEq)]
pub enum QuantityError {
    /// No number at the start.
    NotANumber(String),
    /// The unit does not parse.
    Unit(UnitError),
    /// The unit is of another dimension than the quantity's.
    WrongDimension {
        /// The text.
        text: String,
        /// The unit's dimension.
        found: Dimension,
        /// The quantity's.
        expected: Dimension,
    },
}

impl std::fmt::Display for QuantityError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            QuantityError::NotANumber(t) => {
                write!(
                    f,
                    "`{t}` is not a number with an optional unit (e.g. `4.5` or `4.5 cm`)"
                )
            }
            QuantityError::Unit(e) => write!(f, "{e}"),
            QuantityError::WrongDimension {
                text,
                found,
                expected,
            } => write!(
                f,
                "`{text}` is {}, where {} is expected",
                found.describe(),
                expected.describe()
            ),
        }
    }
}

impl std::error::Error for QuantityError {}

/// A number and the unit typed after it (`None` for a bare number).
pub fn parse_quantity(text: &str) -> Result<(f64, Option<Unit>), QuantityError> {
    let (value, unit) =
        split_number(text).ok_or_else(|| QuantityError::NotANumber(text.trim().to_string()))?;
    if unit.is_empty() {
        return Ok((value, None));
    }
    Ok((value, Some(Unit::parse(unit).map_err(QuantityError::Unit)?)))
}

/// A value with a unit of dimension `expected`, in SI (`4.5 cm` is 0.045). A bare number is
/// `Ok(None)`: what it means is the caller's rule (the convention unit, or refused).
pub fn parse_si(text: &str, expected: Dimension) -> Result<Option<f64>, QuantityError> {
    match parse_quantity(text)? {
        (_, None) => Ok(None),
        (value, Some(unit)) if unit.dimension == expected => Ok(Some(value * unit.factor)),
        (_, Some(unit)) => Err(QuantityError::WrongDimension {
            text: text.trim().to_string(),
            found: unit.dimension,
            expected,
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_with_units() {
        assert_eq!(parse_si("4.5 cm", Dimension::LENGTH), Ok(Some(0.045)));
        assert_eq!(
            parse_si("15N*m/rad", Dimension::ROTATIONAL_STIFFNESS),
            Ok(Some(15.0))
        );
        assert_eq!(
            parse_si("0.5g", Dimension::ACCELERATION),
            Ok(Some(0.5 * 9.80665))
        );
        assert_eq!(
            parse_si("-2e-1 m/s2", Dimension::ACCELERATION),
            Ok(Some(-0.2))
        );
        assert_eq!(parse_si("3", Dimension::LENGTH), Ok(None));
        let e = parse_si("3 kg", Dimension::LENGTH).unwrap_err().to_string();
        assert_eq!(e, "`3 kg` is a mass, where a length is expected");
        assert!(parse_si("cm", Dimension::LENGTH)
            .unwrap_err()
            .to_string()
            .contains("not a number"));
        assert!(parse_si("3 parsec", Dimension::LENGTH)
            .unwrap_err()
            .to_string()
            .contains("`parsec`"));
        assert_eq!(parse_quantity("1e3 Nm").unwrap().0, 1e3);
    }
}
