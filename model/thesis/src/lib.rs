//! The thesis's case study (Hayes 1988, Sections III-IV): its data (Tables 5-7) at the edge in
//! its own units, the head/helmet combination in SI, the statics of Table 7, and ONEEQ.FOR.
//! [`study`] computes each result of the case study once, as typed values, for the command
//! line, the HTML report and docs/CASE_STUDY.md to format.
#![warn(missing_docs)]
// Index loops over parallel matrices read clearer than zipped iterators.
#![allow(clippy::needless_range_loop)]

pub mod case;
pub mod combine;
pub mod data;
pub mod fit;
pub mod ftfreq;
pub mod helmet_study;
pub mod oneeq;
pub mod statics;
pub mod study;
pub mod units;
