//! The report's chart conventions: one size for every plot, series normalised where the
//! thesis's program and the consistent models do not share units.

use crate::plot::{Chart, Series, Style};

/// Width of every report chart, px.
const WIDTH: u32 = 820;
/// Height of every report chart, px.
const HEIGHT: u32 = 480;

/// `v` divided by its largest finite magnitude (unchanged if that is 0).
pub fn normalised(v: &[f64]) -> Vec<f64> {
    let m = v
        .iter()
        .filter(|x| x.is_finite())
        .fold(0.0f64, |a, x| a.max(x.abs()));
    if m > 0.0 {
        v.iter().map(|x| x / m).collect()
    } else {
        v.to_vec()
    }
}

/// A series with a style.
pub fn series(label: &str, x: Vec<f64>, y: Vec<f64>, style: Style) -> Series {
    Series::new(label, x, y).with_style(style)
}

/// A report chart: automatic ranges, the report's size.
pub fn chart(title: &str, x_label: &str, y_label: &str, series: Vec<Series>, log_y: bool) -> Chart {
    Chart {
        title: title.to_string(),
        x_label: x_label.to_string(),
        y_label: y_label.to_string(),
        series,
        log_y,
        x_range: None,
        y_range: None,
        width: WIDTH,
        height: HEIGHT,
    }
}
