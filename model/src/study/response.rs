//! The frequency response of a setup to base acceleration of one channel: every coordinate's
//! response and the transmissibility to chosen outputs, with their peaks.

use nalgebra::Complex;

use super::{Setup, StudyError};
use crate::analysis::frf::frequency_response_dyn;
use crate::analysis::modal::{damping_matrix_dyn, Damping};
use crate::analysis::stability::stability_dyn;

/// The largest value of a series on its grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// Index in the grid.
    pub index: usize,
    /// Its frequency, Hz.
    pub frequency_hz: f64,
    /// The value there.
    pub value: f64,
}

/// The largest of `values` on the grid `frequency_hz` (the first of equal ones; `None` for an
/// empty grid; a series of zeros peaks at its first point with value 0).
pub fn peak(frequency_hz: &[f64], values: impl IntoIterator<Item = f64>) -> Option<Peak> {
    let (index, value) =
        values.into_iter().enumerate().fold(
            (0, 0.0f64),
            |best, (k, v)| if v > best.1 { (k, v) } else { best },
        );
    frequency_hz.get(index).map(|&frequency_hz| Peak {
        index,
        frequency_hz,
        value,
    })
}

/// What a response is asked for.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseRequest {
    /// The excitation channel (index into the model's channels).
    pub channel: usize,
    /// The frequencies, Hz (positive, increasing).
    pub grid_hz: Vec<f64>,
    /// The damping.
    pub damping: Damping,
    /// The outputs whose transmissibility is wanted (indices into the model's outputs).
    pub outputs: Vec<usize>,
}

/// The response of every coordinate and the transmissibility of the requested outputs.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseReport {
    /// The frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// The excitation channel.
    pub channel: usize,
    /// The damping.
    pub damping: Damping,
    /// Per coordinate, its response per unit base acceleration at every frequency.
    pub coordinates: Vec<Vec<Complex<f64>>>,
    /// Per requested output `(index, series)`: output acceleration per base acceleration.
    pub transmissibility: Vec<(usize, Vec<Complex<f64>>)>,
}

impl ResponseReport {
    /// The peak of coordinate `i`'s response magnitude.
    pub fn coordinate_peak(&self, i: usize) -> Option<Peak> {
        let h = self.coordinates.get(i)?;
        peak(&self.frequency_hz, h.iter().map(|v| v.norm()))
    }

    /// The peak of the `k`th requested output's transmissibility magnitude.
    pub fn transmissibility_peak(&self, k: usize) -> Option<Peak> {
        let (_, t) = self.transmissibility.get(k)?;
        peak(&self.frequency_hz, t.iter().map(|v| v.norm()))
    }
}

/// The frequency response of `setup` (see [`ResponseRequest`]). An unstable operating point
/// is [`StudyError::Unstable`]: it has no steady response.
pub fn response(setup: &Setup, request: &ResponseRequest) -> Result<ResponseReport, StudyError> {
    let model = setup.model;
    if request.channel >= model.channel_count() {
        return Err(StudyError::Invalid(format!(
            "channel {} of a model with {} channels",
            request.channel,
            model.channel_count()
        )));
    }
    if let Some(&o) = request.outputs.iter().find(|&&o| o >= model.output_count()) {
        return Err(StudyError::Invalid(format!(
            "output {o} of a model with {} outputs",
            model.output_count()
        )));
    }
    let lin = &setup.linearization;
    stability_dyn(&lin.m0, &lin.k0, &setup.coordinate_names())?
        .require()
        .map_err(StudyError::Unstable)?;
    let c = damping_matrix_dyn(&lin.m0, &lin.c0, &lin.k0, request.damping)?;
    let frf = frequency_response_dyn(lin, &c, &request.grid_hz)?;
    let coordinates = (0..model.dof())
        .map(|i| frf.h.iter().map(|h| h[(i, request.channel)]).collect())
        .collect();
    let transmissibility = if request.outputs.is_empty() {
        Vec::new()
    } else {
        let out = setup.output_linearization()?;
        let t = frf
            .transmissibility(&out)
            .ok_or_else(|| StudyError::Invalid("the output linearization's sizes".into()))?;
        request
            .outputs
            .iter()
            .map(|&o| (o, t.iter().map(|m| m[(o, request.channel)]).collect()))
            .collect()
    };
    Ok(ResponseReport {
        frequency_hz: request.grid_hz.clone(),
        channel: request.channel,
        damping: request.damping,
        coordinates,
        transmissibility,
    })
}
