//! Models whose sizes are known only at run time: the data the dynamic-size analyses take and
//! return ([`DynLinearization`], [`DynOutputLinearization`], [`DynOutputs`], [`DynBase`]),
//! beside the fixed-size types that generated models return.

mod base;
mod linearization;

pub use base::DynBase;
pub use linearization::{DynLinearization, DynOutputLinearization, DynOutputs};
