//! ONEEQ.FOR (the thesis's Appendix C), reimplemented as listed - its frequency loop, time
//! grid, response formula and its own unit mix - with the IMSL FTFREQ step done by
//! [`model::analysis::spectra`].
//!
//! **This module is the one deliberate exception to "SI inside"**: it reproduces the program,
//! units and all. Its inputs are what the program prompts for: the combined head/helmet mass
//! `MH` (kg), the head rod `LH` ("in cm"), the initial angle `THETH0` (rad), `IYYP` ("in
//! kg-cm**2") and the spring `BTHETH` ("in N-cm/rad"), with `GRAV = 981` cm/s² and `PI =
//! 3.14159` as in the listing. The program then mixes `BTHETH` (N·cm = 100 kg·cm²/s²) with
//! `GRAV * MH * LH` (kg·cm²/s²) in `B22 = BTHETH - GRAV * LMDA5 * DCOS(THETH0)`.
//!
//! Program, line by line (FCOUNT = 50 lines of resolution):
//! * frequencies `FF = J / FCOUNT * FMAX`, `J = FCOUNT / FMAX ..= FCOUNT`, i.e. 1, 1.5, ..., 25 Hz;
//! * for each, `COUNT = 2 FCOUNT` samples at `DELTA = 1 / (2 FMAX)` = 0.02 s from `TIME = 0.1`
//!   (a 2 s window, reset for every frequency);
//! * base displacement `FORCE = AMPZ sin(OMG t)`, `AMPZ = ZAMP / OMG²`, `ZAMP = GRAV / 2` (1 g
//!   peak to peak of acceleration), summed over frequencies into `QUAD`;
//! * response `RESPN = ENUME / (DENOM * OMGSIN)` with `ENUME = C2 OMGSIN`,
//!   `C2 = AMPZ LMDA5 sin THETH0`, `DENOM = A22 - B22 / OMG² + AMPZ LMDA5 cos THETH0 OMGSIN`,
//!   `A22 = MH LH² + IYYP`; summed into `QUAD2`;
//! * FTFREQ on `QUAD` alone, then on (`QUAD`, `QUAD2`) as a bivariate series: printed are the
//!   frequency, the cross spectrum, amplitude, phase and coherence for `FCOUNT + 1` bins.
//!
//! Two spectral steps are offered, and only the first is what the program printed:
//!
//! * [`printed`]: FTFREQ emulated ([`crate::ftfreq`]: a lag-window (Blackman-Tukey) estimate
//!   with `FCOUNT` lags and the 0.23/0.54/0.23 smoothing, `docs/FTFREQ.md`), called twice as the
//!   listing calls it, and ONEEQ's print loops quantity for quantity: `PS(I)`, `FREQ(I)` after
//!   the first call (FORMAT 240), then `FREQ(I)`, `XSPECT(I+FCOUNT)`, `AMPHAS(I)`, `PHASANG =
//!   360 AMPHAS(I+FCOUNT)` and `COHER(I)` for I = 1..FCOUNT+1 (FORMAT 260), with the listing's
//!   index `I+FCOUNT` (which reads the quadrature and the phase one line below `FREQ(I)`).
//! * [`run`] (an option, **not what ONEEQ printed**): the cross periodogram of the whole record
//!   as one mean-removed rectangular segment, `Sxy = conj(X) Y`, and the transfer estimate
//!   `H = Sxy / Sxx` with its real and imaginary parts; its coherence is identically 1.
//!
//! The findings about ONEEQ's response (where it is singular) come from the time loop and do
//! not depend on the spectral step.

use std::fmt;

use nalgebra::Complex;

use model::analysis::spectra::{cross_spectra, Detrend, SpectraError, WelchOptions, Window};

/// `PI = 3.14159D0` as in the listing.
// The program's truncated pi, reproduced on purpose.
#[allow(clippy::approx_constant)]
pub const ONEEQ_PI: f64 = 3.14159;
/// `GRAV = 981.0D0`, cm/s².
pub const ONEEQ_GRAV: f64 = 981.0;
/// `FMAX = 25.0D0`, Hz.
pub const ONEEQ_FMAX: f64 = 25.0;

/// What ONEEQ.FOR reads from the keyboard, in its units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OneeqInputs {
    /// `MH`: combined head/helmet mass, kg.
    pub mh: f64,
    /// `LH`: length of the head rod, as entered (the prompt says cm).
    pub lh: f64,
    /// `THETH0`: initial angle, rad.
    pub theth0: f64,
    /// `IYYP`: IYY of the combined head/helmet, as entered (the prompt says kg·cm²).
    pub iyyp: f64,
    /// `BTHETH`: spring constant, as entered (the prompt says N·cm/rad).
    pub btheth: f64,
    /// `FCOUNT`: lines of frequency resolution (50 in the thesis).
    pub fcount: usize,
}

/// Why ONEEQ could not run.
#[derive(Debug, Clone, PartialEq)]
pub enum OneeqError {
    /// An input is not finite or out of range.
    Input(String),
    /// The spectral step failed.
    Spectra(SpectraError),
    /// The emulated FTFREQ refused its arguments.
    Ftfreq(crate::ftfreq::FtfreqError),
}

impl fmt::Display for OneeqError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            OneeqError::Input(s) => write!(f, "invalid ONEEQ input: {s}"),
            OneeqError::Spectra(e) => write!(f, "{e}"),
            OneeqError::Ftfreq(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for OneeqError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            OneeqError::Input(_) => None,
            OneeqError::Spectra(e) => Some(e),
            OneeqError::Ftfreq(e) => Some(e),
        }
    }
}

/// The program's time-domain data.
#[derive(Debug, Clone, PartialEq)]
pub struct OneeqTime {
    /// Sample times, s (0.1, 0.12, ...).
    pub time: Vec<f64>,
    /// `QUAD`: summed forcing (base displacement, cm).
    pub force: Vec<f64>,
    /// `QUAD2`: summed response.
    pub response: Vec<f64>,
    /// Excitation frequencies, Hz.
    pub frequencies: Vec<f64>,
    /// Largest `|RESPN|` at each excitation frequency (the "large angle" monitor of Section III).
    pub max_response: Vec<f64>,
    /// Whether `DENOM` changes sign within the window at each frequency (a singular response).
    pub denominator_changes_sign: Vec<bool>,
}

/// One line of the periodogram option [`run`] (a transfer estimate; not what ONEEQ printed).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OneeqRow {
    /// Bin frequency, Hz.
    pub frequency: f64,
    /// The transfer estimate `QUAD2 / QUAD` at this bin.
    pub transfer: Complex<f64>,
    /// Its amplitude.
    pub amplitude: f64,
    /// Its phase, degrees in (-180, 180].
    pub phase_deg: f64,
    /// Coherence (identically 1 for a single segment).
    pub coherence: f64,
}

/// Runs the time loop of ONEEQ.FOR exactly as listed.
pub fn time_domain(inp: &OneeqInputs) -> Result<OneeqTime, OneeqError> {
    for (name, v) in [
        ("MH", inp.mh),
        ("LH", inp.lh),
        ("THETH0", inp.theth0),
        ("IYYP", inp.iyyp),
        ("BTHETH", inp.btheth),
    ] {
        if !v.is_finite() {
            return Err(OneeqError::Input(format!("{name} = {v} is not finite")));
        }
    }
    if inp.fcount < 2 || inp.fcount > 512 {
        return Err(OneeqError::Input(format!(
            "FCOUNT = {} must be between 2 and 512 (the arrays hold 1024 points)",
            inp.fcount
        )));
    }
    let fcount = inp.fcount;
    let zamp = 0.5 * ONEEQ_GRAV;
    let lmda4 = inp.mh * inp.lh * inp.lh;
    let lmda5 = inp.mh * inp.lh;
    let a22 = lmda4 + inp.iyyp;
    let b22 = inp.btheth - ONEEQ_GRAV * lmda5 * inp.theth0.cos();
    let count = 2 * fcount;
    let delta = 1.0 / (ONEEQ_FMAX * 2.0);
    // ISTART = FCOUNT/FMAX: an INTEGER assigned a REAL quotient (truncated).
    let istart = (fcount as f64 / ONEEQ_FMAX) as usize;
    let time: Vec<f64> = (0..count).map(|i| 0.1 + i as f64 * delta).collect();
    let mut quad = vec![0.0; count];
    let mut quad2 = vec![0.0; count];
    let mut frequencies = Vec::new();
    let mut max_response = Vec::new();
    let mut sign_change = Vec::new();
    for j in istart.max(1)..=fcount {
        let ff = j as f64 / fcount as f64 * ONEEQ_FMAX;
        let omg = ff * 2.0 * ONEEQ_PI;
        let omg2 = omg * omg;
        let ampz = zamp / omg2;
        let c2 = ampz * lmda5 * inp.theth0.sin();
        let bdenom = b22 / omg2;
        let mut peak: f64 = 0.0;
        let (mut pos, mut neg) = (false, false);
        // TIME accumulates DELTA from 0.1, as in the listing.
        let mut t = 0.1;
        for i in 0..count {
            let omgsin = (omg * t).sin();
            let force = omgsin * ampz;
            quad[i] += force;
            let zdenom = ampz * lmda5 * inp.theth0.cos() * omgsin;
            let enume = c2 * omgsin;
            let denom = a22 - bdenom + zdenom;
            let respn = enume / (denom * omgsin);
            quad2[i] += respn;
            peak = peak.max(respn.abs());
            pos |= denom > 0.0;
            neg |= denom < 0.0;
            t += delta;
        }
        frequencies.push(ff);
        max_response.push(peak);
        sign_change.push(pos && neg);
    }
    Ok(OneeqTime {
        time,
        force: quad,
        response: quad2,
        frequencies,
        max_response,
        denominator_changes_sign: sign_change,
    })
}

/// One line ONEEQ.FOR printed after its second FTFREQ call (FORMAT 260), quantity for
/// quantity: `FREQ(I)`, `XSPECT(I+FCOUNT)`, `AMPHAS(I)`, `PHASANG`, `COHER(I)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PrintedLine {
    /// `FREQ(I)`, Hz.
    pub freq: f64,
    /// `XSPECT(I+FCOUNT)`: the cospectrum at the Nyquist line for I = 1, the quadrature
    /// spectrum of line I-1 (0.5 Hz below `FREQ(I)`) for I >= 2. The thesis's "imaginary
    /// coefficient".
    pub xspect: f64,
    /// `AMPHAS(I)`: the cross amplitude at `FREQ(I)`.
    pub amphas: f64,
    /// `PHASANG = 360 AMPHAS(I+FCOUNT)`, less 360 above 180: the Nyquist amplitude times 360
    /// for I = 1, the phase of line I-1 in degrees for I >= 2.
    pub phasang: f64,
    /// `COHER(I)`: the squared coherence at `FREQ(I)`.
    pub coher: f64,
}

/// Everything ONEEQ.FOR printed in its frequency domain part.
#[derive(Debug, Clone, PartialEq)]
pub struct OneeqPrinted {
    /// `IER` of the first call (forcing alone).
    pub forcing_ier: u32,
    /// FORMAT 240 after the first call: `(I, PS(I), FREQ(I))`, I = 1..FCOUNT+1.
    pub forcing: Vec<(usize, f64, f64)>,
    /// `IER` of the second call (forcing and response).
    pub response_ier: u32,
    /// FORMAT 260 after the second call.
    pub lines: Vec<PrintedLine>,
    /// The second call's full output, for checks.
    pub ftfreq: crate::ftfreq::Ftfreq,
}

impl OneeqPrinted {
    /// The line (`FREQ(I)`, value) with the largest `|XSPECT(I+FCOUNT)|` (the printed
    /// "imaginary" column), DC excluded.
    pub fn largest_xspect(&self) -> Option<(f64, f64)> {
        self.lines
            .iter()
            .filter(|l| l.freq > 0.0)
            .max_by(|a, b| a.xspect.abs().total_cmp(&b.xspect.abs()))
            .map(|l| (l.freq, l.xspect))
    }

    /// The line with the largest printed `AMPHAS(I)`, DC excluded.
    pub fn largest_amphas(&self) -> Option<(f64, f64)> {
        self.lines
            .iter()
            .filter(|l| l.freq > 0.0)
            .max_by(|a, b| a.amphas.total_cmp(&b.amphas))
            .map(|l| (l.freq, l.amphas))
    }
}

/// ONEEQ's frequency domain part as listed: FTFREQ on `QUAD` (`IND(1) = 0`), then on `QUAD`
/// and `QUAD2` (`IND(1) = 1`), `IND(2) = COUNT`, `IND(3) = 1`, `IND(4) = FCOUNT`,
/// `XIND(1) = DELTA`, and the two print loops.
pub fn printed(t: &OneeqTime, fcount: usize) -> Result<OneeqPrinted, OneeqError> {
    let delta = t.time[1] - t.time[0];
    let first =
        crate::ftfreq::ftfreq(&t.force, &t.force, fcount, delta).map_err(OneeqError::Ftfreq)?;
    let f =
        crate::ftfreq::ftfreq(&t.force, &t.response, fcount, delta).map_err(OneeqError::Ftfreq)?;
    let (xspect, amphas) = (f.xspect(), f.amphas());
    // Fortran index I (1-based) is Rust index I - 1.
    let lines = (1..=fcount + 1)
        .map(|i| {
            let mut phasang = amphas[i + fcount - 1] * 360.0;
            if phasang > 180.0 {
                phasang -= 360.0;
            }
            PrintedLine {
                freq: f.freq[i - 1],
                xspect: xspect[i + fcount - 1],
                amphas: amphas[i - 1],
                phasang,
                coher: f.coher[i - 1],
            }
        })
        .collect();
    Ok(OneeqPrinted {
        forcing_ier: first.ier,
        forcing: (1..=fcount + 1)
            .map(|i| (i, first.ps_x[i - 1], first.freq[i - 1]))
            .collect(),
        response_ier: f.ier,
        lines,
        ftfreq: f,
    })
}

/// The program's FORMAT 255/260 table (`F10.4, 2X, G13.6` x 4; `G13.6` written as `{:13.6e}`).
pub fn format_printed(p: &OneeqPrinted) -> String {
    let mut s = format!(
        " RESPONSE FUNCTION OUTPUT      IER = {:5}\n\n FREQ         XSPECT          AMPHAS          \
         PHASEANG        COHER \n",
        p.response_ier
    );
    for l in &p.lines {
        s.push_str(&format!(
            "{:10.4}  {:13.6e}  {:13.6e}  {:13.6e}  {:13.6e}\n",
            l.freq, l.xspect, l.amphas, l.phasang, l.coher
        ));
    }
    s
}

/// The periodogram option (**not what ONEEQ printed**): the time loop, then the whole record's
/// cross periodogram and the transfer estimate `H = Sxy / Sxx`, giving `FCOUNT + 1` rows.
pub fn run(inp: &OneeqInputs) -> Result<(OneeqTime, Vec<OneeqRow>), OneeqError> {
    let t = time_domain(inp)?;
    if !t.response.iter().all(|v| v.is_finite()) {
        return Err(OneeqError::Input(
            "the summed response contains NaN or infinity (DENOM or OMGSIN vanished at a sample)"
                .into(),
        ));
    }
    let count = t.time.len();
    let fs = ONEEQ_FMAX * 2.0;
    let opts = WelchOptions::new(count)
        .with_overlap(0.0)
        .with_window(Window::Rectangular)
        .with_detrend(Detrend::Mean);
    let s = cross_spectra(&t.force, &t.response, fs, &opts).map_err(OneeqError::Spectra)?;
    let rows = s
        .frequency
        .iter()
        .zip(&s.h1)
        .zip(&s.coherence)
        .map(|((&f, &h), &c)| OneeqRow {
            frequency: f,
            transfer: h,
            amplitude: h.norm(),
            phase_deg: h.arg().to_degrees(),
            coherence: c,
        })
        .collect();
    Ok((t, rows))
}

/// The frequency (Hz, excluding DC) of the largest `|Im H|` among the rows: where the thesis
/// read its "upward spike" in the imaginary part.
pub fn imaginary_peak(rows: &[OneeqRow]) -> Option<(f64, f64)> {
    rows.iter()
        .filter(|r| r.frequency > 0.0)
        .max_by(|a, b| a.transfer.im.abs().total_cmp(&b.transfer.im.abs()))
        .map(|r| (r.frequency, r.transfer.im))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The listing's `PI = 3.14159D0`, written out here rather than taken from
    /// [`ONEEQ_PI`], so that the values below are by hand.
    #[allow(clippy::approx_constant)]
    const PI_LISTING: f64 = 3.14159;

    fn thesis_like() -> OneeqInputs {
        OneeqInputs {
            mh: 6.276,
            lh: 3.39,
            theth0: 0.0222,
            iyyp: 288.0,
            btheth: 150.0,
            fcount: 50,
        }
    }

    #[test]
    fn grid_and_forcing_follow_the_listing() {
        let t = time_domain(&thesis_like()).unwrap();
        assert_eq!(t.time.len(), 100);
        assert!((t.time[0] - 0.1).abs() < 1e-15 && (t.time[99] - 2.08).abs() < 1e-12);
        assert_eq!(t.frequencies.len(), 49);
        assert!((t.frequencies[0] - 1.0).abs() < 1e-15 && (t.frequencies[48] - 25.0).abs() < 1e-12);
        // QUAD is the sum of the displacement sinusoids 490.5 / OMG^2 sin(OMG t).
        let s: f64 = t
            .frequencies
            .iter()
            .map(|f| {
                let w = f * 2.0 * ONEEQ_PI;
                490.5 / (w * w) * (w * 0.1).sin()
            })
            .sum();
        assert!((t.force[0] - s).abs() < 1e-12);
    }

    /// Inputs that make ONEEQ's terms easy by hand: `MH = LH = 1`, `IYYP = 0` (so
    /// `A22 = LMDA5 = 1`), two excitation frequencies (`FCOUNT = 2`: 12.5 and 25 Hz).
    fn by_hand(theth0: f64, btheth: f64) -> OneeqTime {
        time_domain(&OneeqInputs {
            mh: 1.0,
            lh: 1.0,
            theth0,
            iyyp: 0.0,
            btheth,
            fcount: 2,
        })
        .unwrap()
    }

    /// `AMPZ = 490.5 / OMG^2` at 12.5 Hz with the program's pi; 25 Hz has a quarter of it.
    fn ampz1() -> f64 {
        490.5 / (2.0 * PI_LISTING * 12.5f64).powi(2)
    }

    #[test]
    fn response_at_hand_computed_points() {
        let a1 = ampz1();
        // THETH0 = pi/2: C2 = AMPZ, no gravity term in B22 and no time-varying ZDENOM
        // (cos THETH0 = 0). With BTHETH = 0, DENOM = A22 = 1: the response is
        // AMPZ1 + AMPZ2 = 1.25 AMPZ1 at every sample.
        let t = by_hand(std::f64::consts::FRAC_PI_2, 0.0);
        assert_eq!(t.frequencies, [12.5, 25.0]);
        for &r in &t.response {
            assert!((r - 1.25 * a1).abs() < 1e-12, "{r} vs {}", 1.25 * a1);
        }
        // BTHETH = OMG1^2 / 2: DENOM1 = 1 - 1/2, DENOM2 = 1 - 1/8, so the response is
        // 2 AMPZ1 + (8/7) AMPZ1 / 4 = (16/7) AMPZ1.
        let w1 = 2.0 * PI_LISTING * 12.5;
        let t = by_hand(std::f64::consts::FRAC_PI_2, w1 * w1 / 2.0);
        for &r in &t.response {
            assert!((r - 16.0 / 7.0 * a1).abs() < 1e-12, "{r}");
        }
        // THETH0 = pi/3 and BTHETH = 981 cos(pi/3) = 490.5: B22 = 0, C2 = (sqrt 3 / 2) AMPZ,
        // ZDENOM = AMPZ / 2 sin(OMG t). At t = 0.1, sin(OMG1 t) = sin(2.5 pi') = 1 and
        // sin(OMG2 t) = sin(5 pi') = 0 (to 1e-5, pi' = 3.14159); at t = 0.12 both are 0.
        let t = by_hand(std::f64::consts::FRAC_PI_3, 490.5);
        let c = 3.0f64.sqrt() / 2.0;
        let at_01 = c * (a1 / (1.0 + a1 / 2.0) + a1 / 4.0);
        let at_012 = c * 1.25 * a1;
        assert!(
            (t.response[0] - at_01).abs() < 1e-6 * at_01,
            "{}",
            t.response[0]
        );
        assert!(
            (t.response[1] - at_012).abs() < 1e-6 * at_012,
            "{}",
            t.response[1]
        );
        // Without an initial angle there is nothing to respond with: C2 = 0.
        let t = by_hand(0.0, 490.5);
        assert!(t.response.iter().all(|&r| r == 0.0));
        assert!(t.max_response.iter().all(|&r| r == 0.0));
    }

    #[test]
    fn spectral_step_and_bad_inputs() {
        let (_, rows) = run(&thesis_like()).unwrap();
        assert_eq!(rows.len(), 51);
        assert!((rows[10].frequency - 5.0).abs() < 1e-12);
        // The imaginary peak is the largest |Im H| off DC, checked on rows made by hand.
        let row = |frequency: f64, im: f64| OneeqRow {
            frequency,
            transfer: Complex::new(1.0, im),
            amplitude: 0.0,
            phase_deg: 0.0,
            coherence: 1.0,
        };
        let made = [row(0.0, 9.0), row(0.5, 1.0), row(1.0, -3.0), row(1.5, 2.0)];
        assert_eq!(imaginary_peak(&made), Some((1.0, -3.0)));
        assert_eq!(imaginary_peak(&made[..1]), None, "DC alone has no peak");
        // Where the program's response is singular, by hand: DENOM = D + Z sin(OMG t) with
        // D = A22 - B22 / OMG^2 and Z = AMPZ LMDA5 cos THETH0. It cannot change sign where
        // |D| > Z, and must where |D| < Z / 2 (the 100 samples reach |sin| > 1/2 of both
        // signs at every frequency of the grid).
        let (mut never, mut always) = (0, 0);
        for inp in [
            thesis_like(),
            OneeqInputs {
                lh: 0.0339,
                iyyp: 0.0288,
                btheth: 300.0,
                ..thesis_like()
            },
        ] {
            let t = time_domain(&inp).unwrap();
            let a22 = inp.mh * inp.lh * inp.lh + inp.iyyp;
            let b22 = inp.btheth - 981.0 * inp.mh * inp.lh * inp.theth0.cos();
            for (f, &changes) in t.frequencies.iter().zip(&t.denominator_changes_sign) {
                let w2 = (2.0 * PI_LISTING * f).powi(2);
                let d = a22 - b22 / w2;
                let z = 490.5 / w2 * inp.mh * inp.lh * inp.theth0.cos();
                if d.abs() > z {
                    assert!(!changes, "{f} Hz: |D| = {} > Z = {z}", d.abs());
                    never += 1;
                } else if d.abs() < z / 2.0 {
                    assert!(changes, "{f} Hz: |D| = {} < Z / 2 = {}", d.abs(), z / 2.0);
                    always += 1;
                }
            }
        }
        // Both cases occur (the cm entry never changes sign, the m entry does below 12 Hz).
        assert!(never > 20 && always > 5, "never {never}, always {always}");
        let bad = OneeqInputs {
            mh: f64::NAN,
            ..thesis_like()
        };
        assert!(matches!(run(&bad), Err(OneeqError::Input(_))));
        let bad = OneeqInputs {
            fcount: 1,
            ..thesis_like()
        };
        assert!(run(&bad).is_err());
    }
}

/// How the case's properties are entered at ONEEQ's prompts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Entry {
    /// As prompted: `LH` in cm, `IYYP` in kg·cm².
    AsPrompted,
    /// `LH` in m and `IYYP` in kg·m² (with `BTHETH` still in N·cm/rad): the reading under
    /// which `B22 = BTHETH - 981 MH LH cos THETH0` is in consistent units (N·cm) and changes
    /// sign near 210 N·cm/rad, where the thesis reports its response changing character.
    Metres,
}

/// ONEEQ's inputs for a helmet case and spring constant (N·cm/rad).
pub fn inputs_for(p: &crate::case::CaseProperties, btheth_n_cm: f64, entry: Entry) -> OneeqInputs {
    let (lh, iyyp) = match entry {
        Entry::AsPrompted => (
            crate::units::m_to_cm(p.len_h),
            crate::units::kg_m2_to_kg_cm2(p.head_helmet.inertia_cg[(1, 1)]),
        ),
        Entry::Metres => (p.len_h, p.head_helmet.inertia_cg[(1, 1)]),
    };
    OneeqInputs {
        mh: p.head_helmet.mass,
        lh,
        theth0: p.theta_h0,
        iyyp,
        btheth: btheth_n_cm,
        fcount: 50,
    }
}

/// The resonance of ONEEQ's own response formula: where `A22 - B22 / OMG² = 0`, i.e.
/// `f = sqrt(B22 / A22) / 2 pi` (Hz), if `B22 > 0`.
pub fn formula_resonance_hz(inp: &OneeqInputs) -> Option<f64> {
    let a22 = inp.mh * inp.lh * inp.lh + inp.iyyp;
    let b22 = inp.btheth - ONEEQ_GRAV * inp.mh * inp.lh * inp.theth0.cos();
    (b22 > 0.0 && a22 > 0.0).then(|| (b22 / a22).sqrt() / (2.0 * ONEEQ_PI))
}

/// The periodogram option's table (bin frequency, real and imaginary part of the transfer
/// estimate, its amplitude, phase in degrees, coherence), fixed-width. This is a transfer
/// estimate, not ONEEQ's output: that is [`format_printed`].
pub fn format_table(rows: &[OneeqRow]) -> String {
    let mut s = String::from(
        "   FREQ Hz        Re H          Im H           |H|   arg H (deg)     coherence\n",
    );
    for r in rows {
        s.push_str(&format!(
            "{:10.4}  {:12.5e}  {:12.5e}  {:12.5e}  {:12.4}  {:12.5}\n",
            r.frequency, r.transfer.re, r.transfer.im, r.amplitude, r.phase_deg, r.coherence
        ));
    }
    s
}
