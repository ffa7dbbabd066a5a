//! One file per subcommand: each turns its arguments into a study request and formats the
//! typed result; the shared argument handling is here.

pub mod cases;
pub mod derive;
pub mod equations;
pub mod fit;
pub mod frf;
pub mod generic;
pub mod linearize;
pub mod merge;
pub mod modes;
pub mod oneeq;
pub mod report;
pub mod sensitivity;
pub mod simulate;
pub mod spectra;
pub mod statics;
pub mod sweep;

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

/// The case named on the command line (`--case`, default center).
pub fn case_of(name: &Option<String>) -> Result<HelmetCase, CliError> {
    case_named(name.as_deref().unwrap_or("center"))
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

/// The highest frequency a command computes or excites, Hz: some 30 times the highest mode of
/// the head-neck models (under 30 Hz) and far above the thesis's 0-25 Hz band. Beyond it a
/// value is a slip, and a sine there would need millions of integrator steps per second.
pub const MAX_FREQUENCY_HZ: f64 = 1000.0;

/// The largest base acceleration `simulate` accepts, m/s^2 (about 10,000 g): far beyond any
/// impact a head survives, and before the integrator's accelerations overflow. The motion's
/// small-angle warning speaks long before it.
pub const MAX_BASE_ACCELERATION_M_S2: f64 = 1e5;

/// A frequency flag, checked: finite, and in `(0, MAX_FREQUENCY_HZ]` (`0` allowed when
/// `zero_allowed`).
pub fn frequency_flag(flag: &str, f: f64, zero_allowed: bool) -> Result<f64, CliError> {
    let low_ok = if zero_allowed { f >= 0.0 } else { f > 0.0 };
    if f.is_finite() && low_ok && f <= MAX_FREQUENCY_HZ {
        Ok(f)
    } else {
        Err(CliError::msg(format!(
            "{flag} must be {} and at most {} Hz, got {} Hz",
            if zero_allowed { ">= 0" } else { "positive" },
            readable(MAX_FREQUENCY_HZ),
            readable(f)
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
