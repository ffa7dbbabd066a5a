//! The thesis's numbers that the whole case study shares, named once.

use crate::oneeq::ONEEQ_FMAX;

/// The modal damping ratio of the consistent frequency responses and damped modes: the 19% of
/// critical damping that Hayes (1988) recommends for the head-neck system in the dynamic
/// analysis of Sections III-IV. Every front end (CLI defaults, report, CASE_STUDY.md) uses
/// this value, so the figures and tables describe the same damped model.
pub const THESIS_MODAL_DAMPING_RATIO: f64 = 0.19;

/// The head-bobbing frequency of Hayes (1988), Section IV: the "single resonant peak near
/// 5 Hz" of the z-axis response. The study chooses `beta_thetaH` so that the head-bobbing mode
/// sits here (`helmet_study::beta_for_frequency`), since the thesis's own spring constants
/// (Table 7) leave the posture unstable in consistent units.
pub const HEAD_BOBBING_FREQUENCY_HZ: f64 = 5.0;

/// The frequency band of the consistent frequency responses, Hz: from 0.5 Hz, below the low
/// neck mode (about 1 Hz with the assumed `beta_thetaN`), up to ONEEQ.FOR's `FMAX` of 25 Hz,
/// the top of the thesis's excitation frequencies (Section III).
pub const RESPONSE_BAND_HZ: (f64, f64) = (0.5, ONEEQ_FMAX);

/// The initial guess of the 1-DOF fit's spring, N·cm/rad: near the `beta_thetaH` that puts the
/// 1-DOF head-bobbing mode at [`HEAD_BOBBING_FREQUENCY_HZ`] (3565-3833 N·cm/rad over the
/// helmets), so Levenberg-Marquardt starts in the right basin.
pub const FIT_INITIAL_BETA_N_CM: f64 = 3760.0;
