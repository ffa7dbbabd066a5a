//! Units: dimensions ([`Dimension`], with the plane angle as a base quantity), units read from
//! text ([`Unit`]: `kg*m^2`, `N*cm/rad`, `m/s^2`), values with units (`4.5 cm`,
//! [`parse_si`]) and the one convention of what users type and read ([`CONVENTION`],
//! [`shown`]). Models declare a unit per parameter, coordinate, channel and output
//! (documentation to the derivation, which is unit-agnostic); the tools read values in any
//! unit of the right dimension and show them in the convention's.

mod convention;
mod dimension;
mod quantity;
mod unit;

pub use convention::{convention, shown, ConventionUnit, Shown, CONVENTION};
pub use dimension::Dimension;
pub use quantity::{parse_quantity, parse_si, split_number, QuantityError};
pub use unit::{unit_of_suffix, Unit, UnitError, ATOM_LIST, STANDARD_GRAVITY_M_S2};
