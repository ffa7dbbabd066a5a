//! The study layer: each result of the case study computed once, as a typed value that the
//! command line, the HTML report and docs/CASE_STUDY.md only format.
//!
//! * [`constants`]: the thesis's shared numbers (19% modal damping, the 5 Hz head bobbing).
//! * [`inputs`]: the resolved inputs (assumptions, aviator, helmets) of a run.
//! * [`model`]: the three models, their names and the one dispatch over them.
//! * [`modes`]: a case's spring, stability threshold, undamped and damped modes.
//! * [`response`]: a case's frequency response, head transmissibility and their peaks.
//! * [`statics`]: Table 7 next to the computed static constants.
//! * [`oneeq`]: ONEEQ.FOR on Table 7's rows next to the consistent 1-DOF analysis.
//! * [`time`]: nonlinear time histories of the 4-DOF model.

pub mod constants;
pub mod inputs;
pub mod model;
pub mod modes;
pub mod oneeq;
pub mod response;
pub mod statics;
pub mod time;

pub use crate::helmet_study::StudyError;
pub use constants::{
    FIT_INITIAL_BETA_N_CM, HEAD_BOBBING_FREQUENCY_HZ, RESPONSE_BAND_HZ, THESIS_MODAL_DAMPING_RATIO,
};
pub use inputs::Inputs;
pub use model::{Axis, CaseModel, CasePoint, ModelKind, ModelVisitor};
pub use modes::{case_modes, tuned_case, CaseModes, HeadSpring, TunedCase};
pub use oneeq::{
    b22, consistent_inputs, first_table7_row, oneeq_comparison, oneeq_consistent_runs, oneeq_run,
    oneeq_runs, sign_change_band, singular_band_hz, ConsistentRun, OneeqComparison, OneeqRun,
    UNFORCED_RELATIVE_POWER,
};
pub use response::{case_response, peak, CaseResponse, Peak};
pub use statics::{statics_rows, StaticsRow};
pub use time::{time_history, TimeHistory, SMALL_ANGLE_RAD};
