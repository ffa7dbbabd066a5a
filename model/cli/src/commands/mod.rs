//! One file per subcommand: each turns its arguments into a study request and formats the
//! typed result; the shared argument handling is here.

pub mod cases;
pub mod equations;
pub mod fit;
pub mod frf;
pub mod modes;
pub mod oneeq;
pub mod report;
pub mod simulate;
pub mod spectra;
pub mod statics;

use thesis::data::HelmetCase;
use thesis::study::{HeadSpring, HEAD_BOBBING_FREQUENCY_HZ};
use thesis::units::n_cm_to_n_m;

use crate::args::{CaseArgs, OldInput};
use crate::units::readable;
use crate::CliError;

/// Refuses the retired `--input` flag, naming the flag that replaced it (`new`): it meant a
/// channel in one command and a file in another, so an old command line is not guessed at.
pub fn refuse_old_input(old: &OldInput, new: &str) -> Result<(), CliError> {
    match &old.input {
        Some(v) => Err(CliError::msg(format!(
            "--input is no longer accepted (it meant a channel in frf and simulate and a file in \
             spectra): give {new} {v}"
        ))),
        None => Ok(()),
    }
}

/// The case named on the command line.
pub fn case_named(name: &str) -> Result<HelmetCase, CliError> {
    HelmetCase::from_name(name).ok_or_else(|| {
        CliError::msg(format!(
            "unknown helmet case `{name}`: expected one of center, high (top), front, side, heavy"
        ))
    })
}

/// `--damping`, checked: a modal damping ratio in `[0, 1)`, so every mode is underdamped (what
/// the damped modes and the frequency response with modal damping assume).
pub fn damping_ratio(d: f64) -> Result<f64, CliError> {
    if d.is_finite() && (0.0..1.0).contains(&d) {
        Ok(d)
    } else {
        Err(CliError::msg(format!(
            "--damping must be a modal damping ratio in [0, 1) (underdamped modes), got {}",
            readable(d)
        )))
    }
}

/// The stiffest `--beta`, N*cm/rad: the top of the study's spring searches (1e6 N*m/rad),
/// some 10^5 times the thesis's springs. Beyond it the eigenproblem loses the other terms'
/// digits, and the value is a unit slip.
pub const MAX_BETA_N_CM_PER_RAD: f64 = 1e8;

/// The head spring of a run: `--beta` (N*cm/rad, checked), or the one for head bobbing at the
/// thesis's frequency.
pub fn spring_of(args: &CaseArgs) -> Result<HeadSpring, CliError> {
    match args.beta {
        Some(b) if b.is_finite() && (0.0..=MAX_BETA_N_CM_PER_RAD).contains(&b) => {
            Ok(HeadSpring::Given(n_cm_to_n_m(b)))
        }
        Some(b) => Err(CliError::msg(format!(
            "--beta must be between 0 and {} N*cm/rad, got {} N*cm/rad",
            readable(MAX_BETA_N_CM_PER_RAD),
            readable(b)
        ))),
        None => Ok(HeadSpring::ForHeadBobbingAt(HEAD_BOBBING_FREQUENCY_HZ)),
    }
}
