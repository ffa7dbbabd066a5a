//! Ticks: nice linear steps, decade labels of log axes, and how much room labels need.

use std::ops::Range;

use plotters::coord::ranged1d::{KeyPointHint, NoDefaultFormatting, Ranged, ValueFormatter};

use super::text::{px, text_width, TICK_SIZE};

/// An axis in plot space: its range, labelled (major) ticks and unlabelled (minor) grid lines.
#[derive(Debug, Clone)]
pub(super) struct AxisSpec {
    pub(super) lo: f64,
    pub(super) hi: f64,
    pub(super) major: Vec<(f64, String)>,
    pub(super) minor: Vec<f64>,
}

impl Ranged for AxisSpec {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        let fraction = (value - self.lo) / (self.hi - self.lo);
        let pixel = f64::from(limit.0) + fraction * f64::from(limit.1 - limit.0);
        // `as` saturates (and maps NaN to 0); clipped data never get near the limits.
        pixel.round() as i32
    }

    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        let mut points: Vec<f64> = self.major.iter().map(|m| m.0).collect();
        if hint.weight().allow_light_points() {
            points.extend(&self.minor);
        }
        points
    }

    fn range(&self) -> Range<f64> {
        self.lo..self.hi
    }
}

impl ValueFormatter<f64> for AxisSpec {
    fn format_ext(&self, value: &f64) -> String {
        self.major
            .iter()
            .find(|m| m.0 == *value)
            .map(|m| m.1.clone())
            .unwrap_or_default()
    }
}

/// The decimal exponent `floor(log10 v)` of a positive finite `v` (0 for anything else).
pub(super) fn exponent10(v: f64) -> i32 {
    if v.is_finite() && v > 0.0 {
        v.log10().floor().clamp(-400.0, 400.0) as i32
    } else {
        0
    }
}

/// The smallest of 1, 2, 5 x 10^k that is at least `raw`.
pub(super) fn nice_step(raw: f64) -> f64 {
    let exponent = exponent10(raw);
    let base = 10f64.powi(exponent);
    let mantissa = raw / base;
    let m = if mantissa <= 1.0 + 1e-9 {
        1.0
    } else if mantissa <= 2.0 + 1e-9 {
        2.0
    } else if mantissa <= 5.0 + 1e-9 {
        5.0
    } else {
        10.0
    };
    m * base
}

/// The 1, 2, 5 x 10^k nearest to `raw` (on a log scale, roughly).
pub(super) fn round_step(raw: f64) -> f64 {
    let exponent = exponent10(raw);
    let base = 10f64.powi(exponent);
    let mantissa = raw / base;
    let m = if mantissa < 1.5 {
        1.0
    } else if mantissa < 3.5 {
        2.0
    } else if mantissa < 7.5 {
        5.0
    } else {
        10.0
    };
    m * base
}

/// The next nice step after `step`.
pub(super) fn next_step(step: f64) -> f64 {
    nice_step(step * 1.5)
}

/// Multiples of `step` in [lo, hi] (at most 1000).
pub(super) fn multiples(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let k0 = (lo / step - 1e-9).ceil();
    let k1 = (hi / step + 1e-9).floor();
    if !(k0.is_finite() && k1.is_finite()) || k1 - k0 > 1000.0 {
        return Vec::new();
    }
    let mut out = Vec::new();
    let mut k = k0;
    while k <= k1 {
        let v = k * step;
        out.push(if v.abs() < step * 1e-9 { 0.0 } else { v });
        k += 1.0;
    }
    out
}

/// Labels of linear ticks at multiples of `step`, all with the same number of decimals (or
/// the same exponent notation for very large or small numbers).
pub(super) fn linear_labels(values: &[f64], step: f64) -> Vec<String> {
    let max_abs = values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let step_exp = exponent10(step);
    if max_abs >= 1e6 || (max_abs > 0.0 && max_abs < 1e-3) {
        let value_exp = exponent10(max_abs);
        let decimals = (value_exp - step_exp).clamp(0, 8) as usize;
        values
            .iter()
            .map(|&v| {
                if v == 0.0 {
                    "0".to_string()
                } else {
                    format!("{v:.decimals$e}")
                }
            })
            .collect()
    } else {
        let decimals = (-step_exp).clamp(0, 12) as usize;
        values
            .iter()
            .map(|&v| {
                let s = format!("{v:.decimals$}");
                if s.trim_start_matches('-')
                    .chars()
                    .all(|c| c == '0' || c == '.')
                {
                    s.trim_start_matches('-').to_string()
                } else {
                    s
                }
            })
            .collect()
    }
}

/// `m x 10^e` written plainly for moderate exponents, as `me<e>` otherwise.
pub(super) fn decade_label(m: u32, e: i32) -> String {
    match e {
        0..=5 => format!("{m}{}", "0".repeat(e as usize)),
        -3..=-1 => format!("0.{}{m}", "0".repeat((-e - 1) as usize)),
        _ => format!("{m}e{e}"),
    }
}

/// Which axis of the picture ticks are for: how much room a label needs along the axis.
#[derive(Clone, Copy, PartialEq)]
pub(super) enum Along {
    Horizontal,
    Vertical,
}

/// Room a set of labels needs between neighbouring ticks, in pixels.
pub(super) fn label_room(labels: &[String], along: Along) -> f64 {
    match along {
        Along::Horizontal => {
            labels
                .iter()
                .map(|l| text_width(l, TICK_SIZE))
                .fold(0.0, f64::max)
                + 14.0
        }
        Along::Vertical => px(TICK_SIZE) * 2.0,
    }
}

/// Nice linear ticks in plot space for the data interval [lo, hi] shown over `pixels`.
pub(super) fn linear_ticks(lo: f64, hi: f64, pixels: f64, along: Along) -> AxisSpec {
    let target = match along {
        Along::Horizontal => 90.0,
        Along::Vertical => 50.0,
    };
    let count = (pixels / target).clamp(2.0, 12.0);
    // The nearest nice step; the loop makes it coarser while the labels do not fit.
    let mut step = round_step((hi - lo) / count);
    let mut major = Vec::new();
    for _ in 0..40 {
        let values = multiples(lo, hi, step);
        let labels = linear_labels(&values, step);
        let spacing = step / (hi - lo) * pixels;
        let fits = spacing >= label_room(&labels, along);
        major = values.into_iter().zip(labels).collect();
        if fits && !major.is_empty() {
            break;
        }
        step = next_step(step);
    }
    let mantissa = (step / 10f64.powi(exponent10(step))).round();
    let minor_step = step / if mantissa == 2.0 { 4.0 } else { 5.0 };
    let minor = multiples(lo, hi, minor_step);
    AxisSpec {
        lo,
        hi,
        major,
        minor,
    }
}

/// Ticks of a log axis: the plot-space range [lo, hi] is in decades (log10 of the data).
pub(super) fn log_ticks(lo: f64, hi: f64, pixels: f64) -> AxisSpec {
    let d0 = (lo - 1e-9).ceil() as i32;
    let d1 = (hi + 1e-9).floor() as i32;
    let per_decade = pixels / (hi - lo);
    let room = label_room(&[], Along::Vertical);
    if d1 - d0 < 1 {
        // Less than two decade ticks: linear ticks of the values, placed logarithmically.
        let (vlo, vhi) = (10f64.powf(lo), 10f64.powf(hi));
        let linear = linear_ticks(vlo, vhi, pixels, Along::Vertical);
        let mut major: Vec<(f64, String)> = Vec::new();
        for (v, label) in linear.major.into_iter().filter(|(v, _)| *v > 0.0) {
            let t = v.log10();
            if major
                .last()
                .is_none_or(|(last, _)| (t - last) * per_decade >= room)
            {
                major.push((t, label));
            }
        }
        let minor = linear
            .minor
            .into_iter()
            .filter(|&v| v > 0.0)
            .map(f64::log10)
            .collect();
        return AxisSpec {
            lo,
            hi,
            major,
            minor,
        };
    }
    // Label every decade, or every 2nd, 5th, 10th, 20th, ... when they would crowd; grid
    // lines at the decades in between (at most five per labelled step).
    let mut every: i32 = 1;
    while f64::from(every) * per_decade < room && every < 1000 {
        every = nice_step(f64::from(every) * 1.5) as i32;
    }
    let minor_every = match every {
        1 | 2 | 5 => 1,
        _ => {
            let leading = every / 10i32.pow(exponent10(f64::from(every)) as u32);
            every / if leading == 2 { 4 } else { 5 }
        }
    };
    let mut major = Vec::new();
    let mut minor = Vec::new();
    let with_25 = every == 1 && per_decade * 2f64.log10() >= room;
    for d in (lo.floor() as i32)..=(hi.ceil() as i32) {
        let t = f64::from(d);
        if d >= d0 && d <= d1 {
            if d.rem_euclid(every) == 0 {
                major.push((t, decade_label(1, d)));
            } else if d.rem_euclid(minor_every) == 0 {
                minor.push(t);
            }
        }
        if every == 1 {
            for m in 2..=9u32 {
                let tm = t + f64::from(m).log10();
                if tm >= lo && tm <= hi {
                    if with_25 && (m == 2 || m == 5) {
                        major.push((tm, decade_label(m, d)));
                    } else {
                        minor.push(tm);
                    }
                }
            }
        }
    }
    AxisSpec {
        lo,
        hi,
        major,
        minor,
    }
}
