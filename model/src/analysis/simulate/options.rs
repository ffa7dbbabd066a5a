//! Integration and output settings of a simulation.

use super::SimulationError;

/// Most output samples one simulation may produce (`t_end / output_step + 1`), a guard against
/// exhausting memory by a typo: a HeadNeck4 sample (time, state, outputs, energies) takes
/// about 200 bytes, so the limit is about 1 GB of results.
pub const MAX_SAMPLES: usize = 5_000_000;

/// Integration and output settings of [`simulate`](super::simulate). The simulation starts at
/// `t = 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulationOptions {
    /// End time (s), finite, positive and at least `output_step`.
    pub t_end: f64,
    /// Interval of the output grid (s): samples at `i * output_step` for every `i` with
    /// `i * output_step <= t_end` (within a relative `1e-9` of a step, so an end time that is
    /// a multiple of the step is included).
    pub output_step: f64,
    /// Relative tolerance of the local error control, at least `10 * f64::EPSILON`.
    pub rtol: f64,
    /// Absolute tolerance of the local error control (rad, rad/s), finite and positive.
    pub atol: f64,
    /// Most integrator steps (accepted and rejected), at least 1.
    pub max_steps: u32,
    /// Largest integrator step (s); `None` for automatic. The step is always also limited to
    /// a quarter period of the highest base-motion frequency and to the smallest sample
    /// interval of a base record, so that it cannot step over the prescribed motion.
    pub max_step: Option<f64>,
}

impl Default for SimulationOptions {
    /// 1 s, output every 1 ms, `rtol = 1e-8`, `atol = 1e-10`, at most `10^6` steps.
    fn default() -> Self {
        SimulationOptions {
            t_end: 1.0,
            output_step: 1e-3,
            rtol: 1e-8,
            atol: 1e-10,
            max_steps: 1_000_000,
            max_step: None,
        }
    }
}

impl SimulationOptions {
    /// Checks the options.
    pub fn validate(&self) -> Result<(), SimulationError> {
        let bad = |name: &'static str, value: f64, reason: &'static str| {
            Err(SimulationError::InvalidOption {
                name,
                value,
                reason,
            })
        };
        if !(self.t_end.is_finite() && self.t_end > 0.0) {
            return bad("t_end", self.t_end, "must be finite and positive");
        }
        if !(self.output_step.is_finite() && self.output_step > 0.0) {
            return bad(
                "output_step",
                self.output_step,
                "must be finite and positive",
            );
        }
        if self.output_step > self.t_end {
            return bad("output_step", self.output_step, "must not exceed t_end");
        }
        if !(self.rtol.is_finite() && self.rtol >= 10.0 * f64::EPSILON) {
            return bad(
                "rtol",
                self.rtol,
                "must be finite and at least 10 * f64::EPSILON",
            );
        }
        if !(self.atol.is_finite() && self.atol > 0.0) {
            return bad("atol", self.atol, "must be finite and positive");
        }
        if self.max_steps == 0 {
            return bad("max_steps", 0.0, "must be at least 1");
        }
        if let Some(h) = self.max_step {
            if !(h.is_finite() && h > 0.0) {
                return bad("max_step", h, "must be finite and positive");
            }
        }
        let samples = self.t_end / self.output_step;
        if samples >= MAX_SAMPLES as f64 {
            return bad(
                "output_step",
                self.output_step,
                "gives more than MAX_SAMPLES = 5000000 output samples (t_end / output_step)",
            );
        }
        Ok(())
    }

    /// Number of output samples (`0`, `output_step`, ... up to `t_end`); meaningful for
    /// valid options.
    pub fn samples(&self) -> usize {
        let n = (self.t_end / self.output_step * (1.0 + 1e-9)).floor();
        if n.is_finite() && n >= 0.0 {
            (n as usize).min(MAX_SAMPLES) + 1
        } else {
            1
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sample_limit_message_states_the_limit() {
        let opts = SimulationOptions {
            t_end: MAX_SAMPLES as f64,
            output_step: 1.0,
            ..SimulationOptions::default()
        };
        let e = opts.validate().unwrap_err().to_string();
        assert!(e.contains(&format!("MAX_SAMPLES = {MAX_SAMPLES}")), "{e}");
        let ok = SimulationOptions {
            t_end: (MAX_SAMPLES - 2) as f64,
            ..opts
        };
        assert!(ok.validate().is_ok());
    }
}
