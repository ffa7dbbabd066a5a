//! The thesis's program ONEEQ.FOR run on Table 7's rows, next to the consistent 1-DOF analysis
//! at the same spring constants.

use model::analysis::spectra::{cross_spectra, Detrend, WelchOptions, Window};

use super::model::ModelKind;
use super::Inputs;
use crate::case::CaseProperties;
use crate::data::{HelmetCase, Table7Row, TABLE7};
use crate::helmet_study::{
    modes_at, stability_threshold, ModalPoint, OperatingPointKind, StudyError,
};
use crate::oneeq::{
    formula_resonance_hz, imaginary_peak, inputs_for, printed, run, time_domain, Entry, OneeqError,
    OneeqInputs, OneeqPrinted, OneeqRow, OneeqTime, ONEEQ_FMAX, ONEEQ_GRAV, ONEEQ_PI,
};
use crate::units::n_cm_to_n_m;

/// One run of ONEEQ.FOR for a Table 7 row.
#[derive(Debug, Clone, PartialEq)]
pub struct OneeqRun {
    /// The row (its `dynamic_n_cm` is the program's `BTHETH`).
    pub row: Table7Row,
    /// How the properties were entered at the prompts.
    pub entry: Entry,
    /// What was entered.
    pub inputs: OneeqInputs,
    /// The program's time-domain data.
    pub time: OneeqTime,
    /// The periodogram option's transfer estimate (not what the program printed).
    pub rows: Vec<OneeqRow>,
    /// What the program printed: FTFREQ emulated and its print loops.
    pub printed: OneeqPrinted,
}

impl OneeqRun {
    /// The first and last excitation frequency (Hz) at which the program's denominator
    /// changes sign (where its response is singular), or `None` if it never does.
    pub fn sign_change_band(&self) -> Option<(f64, f64)> {
        sign_change_band(&self.time)
    }

    /// `B22 = BTHETH - GRAV MH LH cos THETH0` as the program computes it, in the entered units.
    pub fn b22(&self) -> f64 {
        b22(&self.inputs)
    }

    /// The band of excitation frequencies (Hz) in which DENOM can vanish, in closed form; see
    /// [`singular_band_hz`].
    pub fn singular_band_hz(&self) -> Option<(f64, f64)> {
        singular_band_hz(&self.inputs)
    }

    /// Per printed row, the forcing's (`QUAD`'s) spectral density at its bin relative to the
    /// largest over the bins. Where it is round-off (see [`OneeqRun::unforced_rows`]) the
    /// printed transfer `QUAD2 / QUAD` is a quotient of round-off, not a response.
    pub fn relative_forcing_power(&self) -> Result<Vec<f64>, OneeqError> {
        let force = &self.time.force;
        // The options of `oneeq::run`: the whole record as one mean-removed rectangular segment.
        let opts = WelchOptions::new(force.len())
            .with_overlap(0.0)
            .with_window(Window::Rectangular)
            .with_detrend(Detrend::Mean);
        let s = cross_spectra(force, &self.time.response, 2.0 * ONEEQ_FMAX, &opts)
            .map_err(OneeqError::Spectra)?;
        let max = s.sxx.iter().fold(0.0f64, |m, v| m.max(*v));
        Ok(s.sxx.iter().map(|v| v / max).collect())
    }

    /// Per printed row, whether the forcing has no power at its bin (relative power below
    /// [`UNFORCED_RELATIVE_POWER`]): the DC bin (the mean is removed), bins that are no
    /// excitation frequency (0.5 Hz: the sweep starts at 1 Hz, and a 2 s record holds whole
    /// cycles of every excitation frequency) and the Nyquist bin (25 Hz with 0.02 s steps: the
    /// 25 Hz forcing `sin(OMG TIME)` is sampled at its zeros).
    pub fn unforced_rows(&self) -> Result<Vec<bool>, OneeqError> {
        Ok(self
            .relative_forcing_power()?
            .iter()
            .map(|p| *p < UNFORCED_RELATIVE_POWER)
            .collect())
    }
    /// The resonance of the program's response formula, Hz, if `B22 > 0`.
    pub fn formula_resonance_hz(&self) -> Option<f64> {
        formula_resonance_hz(&self.inputs)
    }

    /// The frequency (Hz) and value of the largest imaginary part of the printed transfer.
    pub fn imaginary_peak(&self) -> Option<(f64, f64)> {
        imaginary_peak(&self.rows)
    }

    /// [`OneeqRun::imaginary_peak`] over the forced rows only (see
    /// [`OneeqRun::unforced_rows`]): where an unforced bin's quotient of round-off is largest,
    /// it says nothing about the response.
    pub fn forced_imaginary_peak(&self) -> Result<Option<(f64, f64)>, OneeqError> {
        let unforced = self.unforced_rows()?;
        let forced: Vec<OneeqRow> = self
            .rows
            .iter()
            .zip(&unforced)
            .filter(|(_, u)| !**u)
            .map(|(r, _)| *r)
            .collect();
        Ok(imaginary_peak(&forced))
    }
}

/// The relative forcing power below which a printed ONEEQ row has no forcing at its bin: far
/// below the forcing of any excitation frequency (whose amplitudes `490.5 / OMG^2` span a
/// factor of 625, a power ratio of 4e5) and far above round-off.
pub const UNFORCED_RELATIVE_POWER: f64 = 1e-8;

/// The first and last excitation frequency (Hz) at which the program's denominator changes
/// sign within the window, or `None` if it never does.
pub fn sign_change_band(t: &OneeqTime) -> Option<(f64, f64)> {
    let mut band = t
        .frequencies
        .iter()
        .zip(&t.denominator_changes_sign)
        .filter(|(_, changes)| **changes)
        .map(|(f, _)| *f);
    let first = band.next()?;
    Some((first, band.next_back().unwrap_or(first)))
}

/// `B22 = BTHETH - GRAV MH LH cos THETH0`, in the entered units.
pub fn b22(inp: &OneeqInputs) -> f64 {
    inp.btheth - ONEEQ_GRAV * inp.mh * inp.lh * inp.theth0.cos()
}

/// The excitation frequencies (Hz) at which ONEEQ's `DENOM` can vanish, in closed form.
///
/// `DENOM = D + Z sin(OMG t)` with `D = A22 - B22 / OMG^2` and
/// `Z = ZAMP LMDA5 cos THETH0 / OMG^2`, so it can change sign only where `|D| < |Z|`, that is
/// where `B22 - Zc < A22 OMG^2 < B22 + Zc` with `Zc = ZAMP LMDA5 |cos THETH0|`. The band runs
/// from the lower root (0 if negative) to the upper one; `None` if `B22 + Zc <= 0`. Whether the
/// program's 100 samples see the sign change at a frequency of its grid also depends on how
/// close the sampled `sin` comes to ±1 ([`OneeqTime::denominator_changes_sign`] is what they
/// see); near the band's edges they may not.
pub fn singular_band_hz(inp: &OneeqInputs) -> Option<(f64, f64)> {
    let a22 = inp.mh * inp.lh * inp.lh + inp.iyyp;
    let zc = 0.5 * ONEEQ_GRAV * inp.mh * inp.lh * inp.theth0.cos().abs();
    let b = b22(inp);
    let hz = |w2: f64| w2.max(0.0).sqrt() / (2.0 * ONEEQ_PI);
    (a22 > 0.0 && b + zc > 0.0).then(|| (hz((b - zc) / a22), hz((b + zc) / a22)))
}

/// ONEEQ's inputs for a case in consistent units: `LH` in cm, `IYYP` in kg·cm² and `BTHETH`
/// in kg·cm²/s² per radian (100 times the N·cm/rad value), with the program's `GRAV` = 981
/// cm/s². Every term of `DENOM` is then in kg·cm², so this is the SI computation with every
/// term scaled by 10^4: the sign of `DENOM`, and so where the response is singular, is the same
/// as in SI. (Neither of the program's prompted entries is consistent: as prompted `BTHETH` is
/// in N·cm, a hundredth of its kg·cm²/s² value; in metres `LH` and `IYYP` are in m and kg·m².)
pub fn consistent_inputs(p: &CaseProperties, btheth_n_cm: f64) -> OneeqInputs {
    OneeqInputs {
        btheth: 100.0 * btheth_n_cm,
        ..inputs_for(p, btheth_n_cm, Entry::AsPrompted)
    }
}

/// ONEEQ.FOR's time loop for a Table 7 row entered in consistent units
/// ([`consistent_inputs`]).
#[derive(Debug, Clone, PartialEq)]
pub struct ConsistentRun {
    /// The row (its `dynamic_n_cm`, times 100, is the program's `BTHETH`).
    pub row: Table7Row,
    /// What was entered.
    pub inputs: OneeqInputs,
    /// The program's time-domain data.
    pub time: OneeqTime,
}

impl ConsistentRun {
    /// See [`OneeqRun::sign_change_band`].
    pub fn sign_change_band(&self) -> Option<(f64, f64)> {
        sign_change_band(&self.time)
    }

    /// See [`singular_band_hz`].
    pub fn singular_band_hz(&self) -> Option<(f64, f64)> {
        singular_band_hz(&self.inputs)
    }
}

/// ONEEQ.FOR's time loop for every Table 7 row entered in consistent units.
pub fn oneeq_consistent_runs(inputs: &Inputs) -> Result<Vec<ConsistentRun>, StudyError> {
    TABLE7
        .iter()
        .map(|row| {
            let p = inputs.case_properties(row.case)?;
            let entered = consistent_inputs(&p, row.dynamic_n_cm);
            Ok(ConsistentRun {
                row: *row,
                inputs: entered,
                time: time_domain(&entered).map_err(StudyError::Oneeq)?,
            })
        })
        .collect()
}

/// ONEEQ.FOR for `row` under `inputs`, entered as `entry`.
pub fn oneeq_run(inputs: &Inputs, row: &Table7Row, entry: Entry) -> Result<OneeqRun, StudyError> {
    let p = inputs.case_properties(row.case)?;
    let entered = inputs_for(&p, row.dynamic_n_cm, entry);
    let (time, rows) = run(&entered).map_err(StudyError::Oneeq)?;
    let printed = printed(&time, entered.fcount).map_err(StudyError::Oneeq)?;
    Ok(OneeqRun {
        row: *row,
        entry,
        inputs: entered,
        time,
        rows,
        printed,
    })
}

/// ONEEQ.FOR for every Table 7 row, each entered in every way of `entries` (row-major).
pub fn oneeq_runs(inputs: &Inputs, entries: &[Entry]) -> Result<Vec<OneeqRun>, StudyError> {
    TABLE7
        .iter()
        .flat_map(|row| entries.iter().map(move |e| oneeq_run(inputs, row, *e)))
        .collect()
}

/// The first Table 7 row of `case` (the center helmet has two).
pub fn first_table7_row(case: HelmetCase) -> Result<&'static Table7Row, StudyError> {
    TABLE7.iter().find(|r| r.case == case).ok_or_else(|| {
        StudyError::NotFound(format!("Table 7 has no row for the {} helmet", case.name()))
    })
}

/// A ONEEQ run next to the consistent 1-DOF analysis at the same spring constant.
#[derive(Debug, Clone, PartialEq)]
pub struct OneeqComparison {
    /// The program's run.
    pub run: OneeqRun,
    /// The consistent 1-DOF modes at Table 7's spring (geometric operating point).
    pub consistent: ModalPoint,
    /// The consistent 1-DOF stability threshold, N·m/rad.
    pub threshold: f64,
}

/// ONEEQ.FOR and the consistent 1-DOF analysis for every Table 7 row.
pub fn oneeq_comparison(inputs: &Inputs, entry: Entry) -> Result<Vec<OneeqComparison>, StudyError> {
    let a = &inputs.assumptions;
    TABLE7
        .iter()
        .map(|row| {
            let p = inputs.case_properties(row.case)?;
            let beta = n_cm_to_n_m(row.dynamic_n_cm);
            let geometric = OperatingPointKind::Geometric;
            Ok(OneeqComparison {
                run: oneeq_run(inputs, row, entry)?,
                consistent: modes_at(&p, ModelKind::OneDof, geometric, beta, a)?,
                threshold: stability_threshold(&p, ModelKind::OneDof, a)?,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_time_loop_changes_sign_only_inside_the_closed_form_band() {
        let inputs = Inputs::default();
        let mut entered: Vec<OneeqInputs> =
            oneeq_runs(&inputs, &[Entry::AsPrompted, Entry::Metres])
                .unwrap()
                .into_iter()
                .map(|r| r.inputs)
                .collect();
        entered.extend(
            oneeq_consistent_runs(&inputs)
                .unwrap()
                .iter()
                .map(|r| r.inputs),
        );
        let mut changes = 0;
        for inp in entered {
            let t = time_domain(&inp).unwrap();
            let band = singular_band_hz(&inp);
            for (f, c) in t.frequencies.iter().zip(&t.denominator_changes_sign) {
                if *c {
                    let (lo, hi) = band.expect("a sign change needs a band");
                    assert!(lo <= *f && *f <= hi, "{f} Hz outside {lo}-{hi}");
                    changes += 1;
                }
            }
        }
        assert!(changes > 0, "the metres entry changes sign somewhere");
    }

    #[test]
    fn consistent_inputs_are_si_scaled_by_ten_thousand() {
        let inputs = Inputs::default();
        let p = inputs.case_properties(HelmetCase::Center).unwrap();
        let inp = consistent_inputs(&p, 150.0);
        let m = p.head_helmet.mass;
        let g = ONEEQ_GRAV / 100.0;
        let si_b22 = 1.50 - m * g * p.len_h * p.theta_h0.cos();
        let si_a22 = m * p.len_h * p.len_h + p.head_helmet.inertia_cg[(1, 1)];
        assert!((b22(&inp) - 1e4 * si_b22).abs() < 1e-9 * b22(&inp).abs());
        let a22 = inp.mh * inp.lh * inp.lh + inp.iyyp;
        assert!((a22 - 1e4 * si_a22).abs() < 1e-9 * a22);
        // Below the sweep, as in SI: 1.50 N m/rad is above half the gravitational stiffness.
        let (_, edge) = singular_band_hz(&inp).unwrap();
        assert!(edge > 0.0 && edge < 1.0, "{edge}");
    }

    #[test]
    fn the_unforced_bins_are_dc_half_a_hertz_and_nyquist() {
        let inputs = Inputs::default();
        let row = first_table7_row(HelmetCase::Center).unwrap();
        for entry in [Entry::AsPrompted, Entry::Metres] {
            let run = oneeq_run(&inputs, row, entry).unwrap();
            let unforced: Vec<f64> = run
                .rows
                .iter()
                .zip(run.unforced_rows().unwrap())
                .filter(|(_, u)| *u)
                .map(|(r, _)| r.frequency)
                .collect();
            assert_eq!(unforced, [0.0, 0.5, 25.0], "{entry:?}");
            let (f, _) = run.forced_imaginary_peak().unwrap().unwrap();
            assert!(!unforced.contains(&f));
        }
    }
}
