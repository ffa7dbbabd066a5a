//! SVG line charts for the report, drawn with plotters' SVG backend.
//!
//! A [`Chart`] is a title, two axis labels (with units), a list of [`Series`] and a few
//! options; [`render_svg`] turns it into a complete SVG document as a string (no file I/O: the
//! caller writes it). The layout follows the figures of a thesis: a framed plot area with a
//! light grid, tick labels, the axis labels, a title above and a legend box that lists every
//! series with its line style. The legend goes into the corner of the plot area that covers
//! the fewest data, or beside the plot when every corner would cover some.
//!
//! Colours come from the Okabe-Ito palette ([`PALETTE`]), which stays distinguishable under
//! the common colour-vision deficiencies; [`Style`] (solid, dashed, dotted, markers of a shape
//! that changes with the palette index) keeps the series apart in greyscale too.
//!
//! Robustness: non-finite points break a line instead of drawing to infinity; on a logarithmic
//! y axis non-positive values are ignored the same way; lines are clipped to the plot area when
//! a range is given; automatic ranges get a 5% margin and a constant series gets a range around
//! its value. What cannot be drawn is a typed [`PlotError`], never a panic. The output is a
//! function of the input alone (same chart, same string).
//!
//! ```
//! use headneck::plot::{render_svg, Chart, Series, Style};
//!
//! let f: Vec<f64> = (0..=100).map(|i| f64::from(i) * 0.1).collect();
//! let im: Vec<f64> = f.iter().map(|&f| -f / ((25.0 - f * f).powi(2) + f * f)).collect();
//! let chart = Chart::new("Imaginary part", "frequency (Hz)", "Im H (1/s^2)")
//!     .with_series(Series::new("model", f.clone(), im).with_style(Style::Dashed));
//! let svg = render_svg(&chart).unwrap();
//! assert!(svg.starts_with("<svg") && svg.contains("frequency (Hz)"));
//! ```

use std::fmt;
use std::ops::Range;

use plotters::coord::ranged1d::{KeyPointHint, NoDefaultFormatting, Ranged, ValueFormatter};
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// The Okabe-Ito colour-blind-friendly palette, in the order series use it: blue, vermillion,
/// bluish green, reddish purple, orange, sky blue, black, yellow (last: it is faint on white).
pub const PALETTE: [(u8, u8, u8); 8] = [
    (0, 114, 178),
    (213, 94, 0),
    (0, 158, 115),
    (204, 121, 167),
    (230, 159, 0),
    (86, 180, 233),
    (0, 0, 0),
    (240, 228, 66),
];

/// How a series is drawn. Give the series of one chart different styles when the figure must
/// also read in greyscale (the palette colours alone do not survive a black-and-white print).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Style {
    /// A continuous line.
    #[default]
    Solid,
    /// A dashed line (9 px dashes, 5 px gaps).
    Dashed,
    /// A dotted line (2 px dots, 4 px gaps).
    Dotted,
    /// A marker at every point, no line; the marker's shape (circle, square, triangle, diamond,
    /// cross) follows the series' palette index, so two point series differ in shape too.
    Points,
}

/// The colour of a series.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Colour {
    /// The palette colour of the series' position in [`Chart::series`].
    #[default]
    Auto,
    /// [`PALETTE`]`[i % 8]`.
    Palette(usize),
    /// An explicit colour (red, green, blue).
    Rgb(u8, u8, u8),
}

/// One curve of a chart: the points `(x[i], y[i])`, a legend label and a style.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// The legend's text for this series.
    pub label: String,
    /// The abscissae, in the units of [`Chart::x_label`].
    pub x: Vec<f64>,
    /// The ordinates, as many as `x`, in the units of [`Chart::y_label`].
    pub y: Vec<f64>,
    /// Line or marker style.
    pub style: Style,
    /// Colour of the line or markers.
    pub colour: Colour,
}

impl Series {
    /// A solid series in its automatic palette colour.
    pub fn new(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Series {
            label: label.into(),
            x,
            y,
            style: Style::Solid,
            colour: Colour::Auto,
        }
    }

    /// The same series drawn in `style`.
    pub fn with_style(mut self, style: Style) -> Self {
        self.style = style;
        self
    }

    /// The same series drawn in `colour`.
    pub fn with_colour(mut self, colour: Colour) -> Self {
        self.colour = colour;
        self
    }
}

/// A line chart: what [`render_svg`] draws.
#[derive(Debug, Clone, PartialEq)]
pub struct Chart {
    /// The title above the plot; empty for none.
    pub title: String,
    /// The x axis label, with units, e.g. `"frequency (Hz)"`.
    pub x_label: String,
    /// The y axis label, with units.
    pub y_label: String,
    /// The curves, drawn in order (later ones on top) and listed in the legend in order.
    pub series: Vec<Series>,
    /// A logarithmic (base 10) y axis; non-positive values are then left out.
    pub log_y: bool,
    /// The x range shown; `None` for the data's range plus a 5% margin.
    pub x_range: Option<(f64, f64)>,
    /// The y range shown; `None` for the range of the data within the x range plus a 5%
    /// margin (of the decades, on a log axis).
    pub y_range: Option<(f64, f64)>,
    /// Width of the SVG in pixels (at least [`Chart::MIN_WIDTH`]).
    pub width: u32,
    /// Height of the SVG in pixels (at least [`Chart::MIN_HEIGHT`]).
    pub height: u32,
}

impl Chart {
    /// Default width in pixels.
    pub const DEFAULT_WIDTH: u32 = 720;
    /// Default height in pixels.
    pub const DEFAULT_HEIGHT: u32 = 450;
    /// Smallest width that leaves room for the axes.
    pub const MIN_WIDTH: u32 = 240;
    /// Smallest height that leaves room for the axes.
    pub const MIN_HEIGHT: u32 = 180;

    /// An empty chart of the default size with linear axes and automatic ranges.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
    ) -> Self {
        Chart {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series: Vec::new(),
            log_y: false,
            x_range: None,
            y_range: None,
            width: Self::DEFAULT_WIDTH,
            height: Self::DEFAULT_HEIGHT,
        }
    }

    /// The same chart with `series` appended.
    pub fn with_series(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }

    /// The same chart with a logarithmic (`true`) or linear y axis.
    pub fn with_log_y(mut self, log_y: bool) -> Self {
        self.log_y = log_y;
        self
    }

    /// The same chart showing x from `lo` to `hi`.
    pub fn with_x_range(mut self, lo: f64, hi: f64) -> Self {
        self.x_range = Some((lo, hi));
        self
    }

    /// The same chart showing y from `lo` to `hi`.
    pub fn with_y_range(mut self, lo: f64, hi: f64) -> Self {
        self.y_range = Some((lo, hi));
        self
    }

    /// The same chart at `width` x `height` pixels.
    pub fn with_size(mut self, width: u32, height: u32) -> Self {
        self.width = width;
        self.height = height;
        self
    }
}

/// Which axis a [`PlotError`] is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axis {
    /// The horizontal axis.
    X,
    /// The vertical axis.
    Y,
}

impl fmt::Display for Axis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Axis::X => "x",
            Axis::Y => "y",
        })
    }
}

/// Why a chart cannot be drawn.
#[derive(Debug, Clone, PartialEq)]
pub enum PlotError {
    /// The chart has no series.
    NoSeries,
    /// No series has a single finite point (with a positive y, on a log axis).
    NoFinitePoints,
    /// A series has different numbers of x and y values.
    LengthMismatch {
        /// The series' label.
        label: String,
        /// Number of x values.
        x: usize,
        /// Number of y values.
        y: usize,
    },
    /// A given range is not finite, is reversed, is not positive on a log axis, or the data's
    /// range overflows.
    InvalidRange {
        /// The axis.
        axis: Axis,
        /// Lower end.
        lo: f64,
        /// Upper end.
        hi: f64,
    },
    /// The size is below [`Chart::MIN_WIDTH`] x [`Chart::MIN_HEIGHT`].
    InvalidSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
    },
    /// The drawing backend failed (not expected for an in-memory SVG).
    Drawing(String),
}

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlotError::NoSeries => write!(f, "the chart has no series"),
            PlotError::NoFinitePoints => write!(f, "no series has a finite point to draw"),
            PlotError::LengthMismatch { label, x, y } => write!(
                f,
                "series \"{label}\" has {x} x values but {y} y values"
            ),
            PlotError::InvalidRange { axis, lo, hi } => write!(
                f,
                "invalid {axis} range [{lo}, {hi}] (must be finite, increasing, and positive on a log axis)"
            ),
            PlotError::InvalidSize { width, height } => write!(
                f,
                "chart size {width} x {height} is below the minimum {} x {}",
                Chart::MIN_WIDTH,
                Chart::MIN_HEIGHT
            ),
            PlotError::Drawing(message) => write!(f, "drawing failed: {message}"),
        }
    }
}

impl std::error::Error for PlotError {}

/// Renders `chart` as a complete SVG document.
///
/// # Errors
/// [`PlotError`] for a chart without series, without any drawable point, with a series whose x
/// and y lengths differ, with an invalid given range or a size below the minimum.
pub fn render_svg(chart: &Chart) -> Result<String, PlotError> {
    if chart.width < Chart::MIN_WIDTH || chart.height < Chart::MIN_HEIGHT {
        return Err(PlotError::InvalidSize {
            width: chart.width,
            height: chart.height,
        });
    }
    if chart.series.is_empty() {
        return Err(PlotError::NoSeries);
    }
    let series = prepare_series(chart)?;
    let x_range = data_range(chart, &series, Axis::X, None)?;
    let y_range = data_range(chart, &series, Axis::Y, Some(x_range))?;
    let view = Rect {
        x0: x_range.0,
        x1: x_range.1,
        y0: y_range.0,
        y1: y_range.1,
    };
    let clipped: Vec<Vec<Vec<(f64, f64)>>> = series
        .iter()
        .map(|s| clip_pieces(&s.pieces, &view, s.style == Style::Points))
        .collect();

    let layout = choose_layout(chart, &series, &clipped, view);

    let mut svg = String::new();
    draw(&mut svg, chart, &series, &clipped, &layout)?;
    // Plotters puts 1 px lines on whole pixels, which anti-aliasing smears over two pixel
    // rows; snap the grid, axes, ticks and frames (the only 1 px strokes) to the pixel grid.
    // Text is escaped (`"` becomes `&quot;`), so no label can contain the attribute.
    Ok(svg.replace(
        "stroke-width=\"1\"",
        "stroke-width=\"1\" shape-rendering=\"crispEdges\"",
    ))
}

// ---------------------------------------------------------------------------------------------
// Fonts and sizes. Plotters' SVG backend writes `font-size = size / 1.24`; the sizes below are
// plotters' sizes, the estimates work in the SVG's pixels.

const FONT: &str = "sans-serif";
const TITLE_SIZE: f64 = 22.0;
const DESC_SIZE: f64 = 18.0;
const TICK_SIZE: f64 = 16.0;
const LEGEND_SIZE: f64 = 16.0;
/// Distance from the axis to its tick labels (plotters: twice the tick length of 5 px).
const TICK_LABEL_GAP: f64 = 10.0;
const LINE_WIDTH: u32 = 2;
const MARKER_RADIUS: i32 = 4;
const LEGEND_SAMPLE: i32 = 36;
const LEGEND_PAD: i32 = 8;
const LEGEND_ROW: i32 = 20;
const LEGEND_INSET: i32 = 8;

/// The SVG font size in pixels of a plotters font size.
fn px(size: f64) -> f64 {
    size / 1.24
}

/// Advance widths of the printable ASCII characters (space to `~`) in DejaVu Sans, in units of
/// 1/2048 em. DejaVu Sans is what "sans-serif" resolves to on Debian (and so for the PNG
/// converter); it is wider than Arial, Helvetica or Liberation Sans, so the estimates below are
/// an upper bound for the fonts a browser picks.
const ADVANCE: [u16; 95] = [
    651, 821, 942, 1716, 1303, 1946, 1597, 563, 799, 799, 1024, 1716, 651, 739, 651, 690, 1303,
    1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 690, 690, 1716, 1716, 1716, 1087, 2048,
    1401, 1405, 1430, 1577, 1294, 1178, 1587, 1540, 604, 604, 1343, 1141, 1767, 1532, 1612, 1235,
    1612, 1423, 1300, 1251, 1499, 1401, 2025, 1403, 1251, 1403, 799, 690, 799, 1716, 1024, 1024,
    1255, 1300, 1126, 1300, 1260, 721, 1300, 1298, 569, 569, 1186, 569, 1995, 1298, 1253, 1300,
    1300, 842, 1067, 803, 1298, 1212, 1675, 1212, 1212, 1075, 1303, 690, 1303, 1716,
];

/// An estimate (slightly generous) of the width of `text` in pixels at plotters size `size`.
fn text_width(text: &str, size: f64) -> f64 {
    let units: u32 = text
        .chars()
        .map(|c| match c {
            ' '..='~' => u32::from(ADVANCE[c as usize - 32]),
            // Greek letters, operators and the like: about as wide as a capital.
            _ => 1450,
        })
        .sum();
    f64::from(units) / 2048.0 * px(size) * 1.03
}

/// `text`, shortened with an ellipsis to fit in `max_width` pixels at plotters size `size`.
fn fit_text(text: &str, size: f64, max_width: f64) -> String {
    if text_width(text, size) <= max_width {
        return text.to_string();
    }
    let mut chars: Vec<char> = text.chars().collect();
    while !chars.is_empty() {
        chars.pop();
        let candidate: String =
            chars.iter().collect::<String>().trim_end().to_string() + "\u{2026}";
        if text_width(&candidate, size) <= max_width {
            return candidate;
        }
    }
    String::new()
}

// ---------------------------------------------------------------------------------------------
// Data preparation.

/// A series reduced to what is drawn: its finite runs of points in plot space (x, and y or
/// log10 y), colour, marker and style.
struct Prepared {
    label: String,
    style: Style,
    colour: RGBColor,
    marker: usize,
    pieces: Vec<Vec<(f64, f64)>>,
}

fn prepare_series(chart: &Chart) -> Result<Vec<Prepared>, PlotError> {
    let mut out = Vec::with_capacity(chart.series.len());
    let mut any = false;
    for (index, s) in chart.series.iter().enumerate() {
        if s.x.len() != s.y.len() {
            return Err(PlotError::LengthMismatch {
                label: s.label.clone(),
                x: s.x.len(),
                y: s.y.len(),
            });
        }
        let mut pieces = Vec::new();
        let mut run: Vec<(f64, f64)> = Vec::new();
        for (&x, &y) in s.x.iter().zip(&s.y) {
            let y = if chart.log_y {
                if y > 0.0 {
                    y.log10()
                } else {
                    f64::NAN
                }
            } else {
                y
            };
            if x.is_finite() && y.is_finite() {
                run.push((x, y));
            } else if !run.is_empty() {
                pieces.push(std::mem::take(&mut run));
            }
        }
        if !run.is_empty() {
            pieces.push(run);
        }
        any |= !pieces.is_empty();
        let (colour, marker) = match s.colour {
            Colour::Auto => (palette(index), index),
            Colour::Palette(i) => (palette(i), i),
            Colour::Rgb(r, g, b) => (RGBColor(r, g, b), index),
        };
        // A legend label may be as wide as the picture allows (a legend below the plot).
        let max_label = f64::from(chart.width)
            - 2.0 * MARGIN_LEFT
            - f64::from(2 * LEGEND_PAD + LEGEND_SAMPLE + 8);
        out.push(Prepared {
            label: fit_text(&s.label, LEGEND_SIZE, max_label),
            style: s.style,
            colour,
            marker,
            pieces,
        });
    }
    if any {
        Ok(out)
    } else {
        Err(PlotError::NoFinitePoints)
    }
}

fn palette(i: usize) -> RGBColor {
    let (r, g, b) = PALETTE[i % PALETTE.len()];
    RGBColor(r, g, b)
}

/// The shown range of `axis` in plot space (log10 for a log y axis): the given one, checked,
/// or the data's plus a margin. For y, the data are those with x inside `x_range`.
fn data_range(
    chart: &Chart,
    series: &[Prepared],
    axis: Axis,
    x_range: Option<(f64, f64)>,
) -> Result<(f64, f64), PlotError> {
    let log = axis == Axis::Y && chart.log_y;
    let given = match axis {
        Axis::X => chart.x_range,
        Axis::Y => chart.y_range,
    };
    if let Some((lo, hi)) = given {
        let invalid = PlotError::InvalidRange { axis, lo, hi };
        if !lo.is_finite() || !hi.is_finite() || lo > hi || (log && lo <= 0.0) {
            return Err(invalid);
        }
        let (lo, hi) = if log {
            (lo.log10(), hi.log10())
        } else {
            (lo, hi)
        };
        let (lo, hi) = widen_if_flat(lo, hi, log);
        return if lo.is_finite() && hi.is_finite() && (hi - lo).is_finite() {
            Ok((lo, hi))
        } else {
            Err(invalid)
        };
    }
    let points = || series.iter().flat_map(|s| s.pieces.iter().flatten());
    let pick = |p: &(f64, f64)| match axis {
        Axis::X => p.0,
        Axis::Y => p.1,
    };
    let min_max = |within: bool| {
        points()
            .filter(|p| match (within, x_range) {
                (true, Some((a, b))) => p.0 >= a && p.0 <= b,
                _ => true,
            })
            .map(pick)
            .fold(None, |acc: Option<(f64, f64)>, v| match acc {
                None => Some((v, v)),
                Some((a, b)) => Some((a.min(v), b.max(v))),
            })
    };
    let (data_lo, data_hi) = min_max(true)
        .or_else(|| min_max(false))
        .ok_or(PlotError::NoFinitePoints)?;
    let (wlo, whi) = widen_if_flat(data_lo, data_hi, log);
    let (lo, hi) = if (wlo, whi) == (data_lo, data_hi) {
        let margin = 0.05 * (data_hi - data_lo);
        (data_lo - margin, data_hi + margin)
    } else {
        (wlo, whi)
    };
    if lo.is_finite() && hi.is_finite() && (hi - lo).is_finite() && hi > lo {
        Ok((lo, hi))
    } else {
        // The data's own range, which cannot be shown.
        Err(PlotError::InvalidRange {
            axis,
            lo: if log { 10f64.powf(data_lo) } else { data_lo },
            hi: if log { 10f64.powf(data_hi) } else { data_hi },
        })
    }
}

/// Spans and values below this are taken as zero (their ticks would be subnormal numbers).
const TINY: f64 = 1e-290;

/// A range around a single value (or one too narrow for the floating point numbers to
/// resolve): +-10% of the value (+-1 around zero), or half a decade on a log axis.
fn widen_if_flat(lo: f64, hi: f64, log: bool) -> (f64, f64) {
    let magnitude = lo.abs().max(hi.abs());
    let span = hi - lo;
    if span > magnitude * 1e-12 && span > TINY {
        return (lo, hi);
    }
    let mid = 0.5 * lo + 0.5 * hi;
    let half = if log {
        0.5
    } else if mid.abs() < TINY {
        1.0
    } else {
        0.1 * mid.abs()
    };
    (mid - half, mid + half)
}

/// A rectangle in plot space or pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Rect {
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
}

impl Rect {
    fn contains(&self, (x, y): (f64, f64)) -> bool {
        x >= self.x0 && x <= self.x1 && y >= self.y0 && y <= self.y1
    }
}

/// The parameters `t0 <= t1` in [0, 1] of the part of segment `a`-`b` inside `r`
/// (Liang-Barsky), or `None`.
fn clip_segment(a: (f64, f64), b: (f64, f64), r: &Rect) -> Option<(f64, f64)> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    if !dx.is_finite() || !dy.is_finite() {
        return None;
    }
    let mut t0: f64 = 0.0;
    let mut t1: f64 = 1.0;
    for (p, q) in [
        (-dx, a.0 - r.x0),
        (dx, r.x1 - a.0),
        (-dy, a.1 - r.y0),
        (dy, r.y1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    (t0 <= t1).then_some((t0, t1))
}

/// The polylines of `pieces` inside `view`; with `points_only`, just the points inside.
fn clip_pieces(pieces: &[Vec<(f64, f64)>], view: &Rect, points_only: bool) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    if points_only {
        let inside: Vec<(f64, f64)> = pieces
            .iter()
            .flatten()
            .copied()
            .filter(|&p| view.contains(p))
            .collect();
        if !inside.is_empty() {
            out.push(inside);
        }
        return out;
    }
    let lerp = |a: (f64, f64), b: (f64, f64), t: f64| {
        if t <= 0.0 {
            a
        } else if t >= 1.0 {
            b
        } else {
            (a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t)
        }
    };
    for piece in pieces {
        if piece.len() == 1 {
            if view.contains(piece[0]) {
                out.push(piece.clone());
            }
            continue;
        }
        let mut current: Vec<(f64, f64)> = Vec::new();
        for w in piece.windows(2) {
            match clip_segment(w[0], w[1], view) {
                None => {
                    if !current.is_empty() {
                        out.push(std::mem::take(&mut current));
                    }
                }
                Some((t0, t1)) => {
                    if t0 > 0.0 && !current.is_empty() {
                        out.push(std::mem::take(&mut current));
                    }
                    if current.is_empty() {
                        current.push(lerp(w[0], w[1], t0));
                    }
                    current.push(lerp(w[0], w[1], t1));
                    if t1 < 1.0 {
                        out.push(std::mem::take(&mut current));
                    }
                }
            }
        }
        if !current.is_empty() {
            out.push(current);
        }
    }
    out
}

// ---------------------------------------------------------------------------------------------
// Ticks.

/// An axis in plot space: its range, labelled (major) ticks and unlabelled (minor) grid lines.
#[derive(Debug, Clone)]
struct AxisSpec {
    lo: f64,
    hi: f64,
    major: Vec<(f64, String)>,
    minor: Vec<f64>,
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
fn exponent10(v: f64) -> i32 {
    if v.is_finite() && v > 0.0 {
        v.log10().floor().clamp(-400.0, 400.0) as i32
    } else {
        0
    }
}

/// The smallest of 1, 2, 5 x 10^k that is at least `raw`.
fn nice_step(raw: f64) -> f64 {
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
fn round_step(raw: f64) -> f64 {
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
fn next_step(step: f64) -> f64 {
    nice_step(step * 1.5)
}

/// Multiples of `step` in [lo, hi] (at most 1000).
fn multiples(lo: f64, hi: f64, step: f64) -> Vec<f64> {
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
fn linear_labels(values: &[f64], step: f64) -> Vec<String> {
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
fn decade_label(m: u32, e: i32) -> String {
    match e {
        0..=5 => format!("{m}{}", "0".repeat(e as usize)),
        -3..=-1 => format!("0.{}{m}", "0".repeat((-e - 1) as usize)),
        _ => format!("{m}e{e}"),
    }
}

/// Which axis of the picture ticks are for: how much room a label needs along the axis.
#[derive(Clone, Copy, PartialEq)]
enum Along {
    Horizontal,
    Vertical,
}

/// Room a set of labels needs between neighbouring ticks, in pixels.
fn label_room(labels: &[String], along: Along) -> f64 {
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
fn linear_ticks(lo: f64, hi: f64, pixels: f64, along: Along) -> AxisSpec {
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
fn log_ticks(lo: f64, hi: f64, pixels: f64) -> AxisSpec {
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

// ---------------------------------------------------------------------------------------------
// Layout.

#[derive(Debug, Clone, Copy, PartialEq)]
enum Corner {
    UpperRight,
    UpperLeft,
    LowerRight,
    LowerLeft,
}

/// Where the legend goes: into a corner of the plot area that covers no data, else beside the
/// plot (right), else, when that would leave the plot too narrow, below it in columns, else
/// (a small picture with a big legend) in the corner that covers the fewest data.
/// Series without a label are left out of the legend.
#[derive(Debug, Clone, Copy, PartialEq)]
enum LegendPlace {
    Inside(Corner),
    Beside,
    Below,
    /// No series has a label: no legend.
    Hidden,
}

/// The legend's entries in a grid (row-major): the number of columns, a column's width and the
/// box's size in pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
struct LegendGrid {
    columns: usize,
    column_width: i32,
    width: i32,
    height: i32,
}

/// The series listed in the legend: those with a label.
fn legend_entries(series: &[Prepared]) -> impl Iterator<Item = &Prepared> {
    series.iter().filter(|s| !s.label.is_empty())
}

fn legend_grid(series: &[Prepared], columns: usize) -> LegendGrid {
    let label_w = legend_entries(series)
        .map(|s| text_width(&s.label, LEGEND_SIZE))
        .fold(0.0, f64::max);
    let entries = legend_entries(series).count();
    let column_width = LEGEND_SAMPLE + 8 + label_w.ceil() as i32;
    let columns = columns.clamp(1, entries.max(1));
    let rows = entries.div_ceil(columns).max(1);
    LegendGrid {
        columns,
        column_width,
        width: 2 * LEGEND_PAD + columns as i32 * (column_width + LEGEND_COLUMN_GAP)
            - LEGEND_COLUMN_GAP,
        height: 2 * LEGEND_PAD + LEGEND_ROW * rows as i32 - 4,
    }
}

/// Pixel layout: margins and label areas (what plotters is told) and the resulting plot area.
#[derive(Debug, Clone)]
struct Layout {
    top: f64,
    right: f64,
    bottom: f64,
    left_area: f64,
    bottom_area: f64,
    plot: Rect,
    x_axis: AxisSpec,
    y_axis: AxisSpec,
    legend: LegendPlace,
    grid: LegendGrid,
}

const MARGIN_LEFT: f64 = 8.0;
const MARGIN_BOTTOM: f64 = 8.0;
const LEGEND_COLUMN_GAP: i32 = 20;

/// The layout with the legend at `place`, and the legend's choice among them.
fn choose_layout(
    chart: &Chart,
    series: &[Prepared],
    clipped: &[Vec<Vec<(f64, f64)>>],
    view: Rect,
) -> Layout {
    let inside = plan_layout(chart, series, view, LegendPlace::Inside(Corner::UpperRight));
    if legend_entries(series).next().is_none() {
        return Layout {
            legend: LegendPlace::Hidden,
            ..inside
        };
    }
    if let Some(corner) = CORNERS
        .into_iter()
        .find(|&c| coverage(&inside, clipped, series, &view, c) == 0)
    {
        return Layout {
            legend: LegendPlace::Inside(corner),
            ..inside
        };
    }
    let beside = plan_layout(chart, series, view, LegendPlace::Beside);
    if beside.plot.x1 - beside.plot.x0 >= 0.6 * f64::from(chart.width) {
        return beside;
    }
    let below = plan_layout(chart, series, view, LegendPlace::Below);
    if below.plot.y1 - below.plot.y0 >= 0.4 * f64::from(chart.height) {
        return below;
    }
    // A small picture with a big legend: the corner that covers the least.
    let corner = CORNERS
        .into_iter()
        .min_by_key(|&c| coverage(&inside, clipped, series, &view, c))
        .unwrap_or(Corner::UpperRight);
    Layout {
        legend: LegendPlace::Inside(corner),
        ..inside
    }
}

fn plan_layout(chart: &Chart, series: &[Prepared], view: Rect, legend: LegendPlace) -> Layout {
    let (w, h) = (f64::from(chart.width), f64::from(chart.height));
    let grid = if legend == LegendPlace::Below {
        let one = legend_grid(series, 1);
        let available = w - 2.0 * MARGIN_LEFT - f64::from(2 * LEGEND_PAD);
        let columns = (available + f64::from(LEGEND_COLUMN_GAP))
            / f64::from(one.column_width + LEGEND_COLUMN_GAP);
        legend_grid(series, columns.floor().max(1.0) as usize)
    } else {
        legend_grid(series, 1)
    };
    let top = if chart.title.is_empty() {
        16.0
    } else {
        12.0 + px(TITLE_SIZE) * 1.3 + 10.0
    };
    let bottom = if legend == LegendPlace::Below {
        MARGIN_BOTTOM + f64::from(grid.height) + 10.0
    } else {
        MARGIN_BOTTOM
    };
    let desc_h = px(DESC_SIZE) * 1.25;
    let bottom_area = TICK_LABEL_GAP + px(TICK_SIZE) * 1.2 + 8.0 + desc_h;
    let plot_h = (h - top - bottom_area - bottom).max(20.0);
    let y_axis = if chart.log_y {
        log_ticks(view.y0, view.y1, plot_h)
    } else {
        linear_ticks(view.y0, view.y1, plot_h, Along::Vertical)
    };
    let y_label_w = y_axis
        .major
        .iter()
        .map(|(_, l)| text_width(l, TICK_SIZE))
        .fold(0.0, f64::max);
    let left_area = TICK_LABEL_GAP + y_label_w + 10.0 + desc_h;
    let legend_w = if legend == LegendPlace::Beside {
        f64::from(grid.width + 2 * LEGEND_INSET)
    } else {
        0.0
    };
    // The x labels hang over the plot's right end by half their width.
    let mut right = 24.0 + legend_w;
    let mut x_axis = linear_ticks(view.x0, view.x1, 100.0, Along::Horizontal);
    for _ in 0..3 {
        let plot_w = (w - MARGIN_LEFT - left_area - right).max(20.0);
        x_axis = linear_ticks(view.x0, view.x1, plot_w, Along::Horizontal);
        let overhang = x_axis
            .major
            .last()
            .map(|(v, l)| {
                let from_end = (view.x1 - v) / (view.x1 - view.x0) * plot_w;
                0.5 * text_width(l, TICK_SIZE) - from_end + 6.0
            })
            .unwrap_or(0.0);
        let needed = 24.0f64.max(overhang) + legend_w;
        if (needed - right).abs() < 1.0 {
            break;
        }
        right = needed;
    }
    let (left_area, bottom_area, top, right, bottom) = (
        left_area.ceil(),
        bottom_area.ceil(),
        top.ceil(),
        right.ceil(),
        bottom.ceil(),
    );
    let plot = Rect {
        x0: MARGIN_LEFT + left_area,
        x1: w - right - 1.0,
        y0: top,
        y1: h - bottom - bottom_area - 1.0,
    };
    Layout {
        top,
        right,
        bottom,
        left_area,
        bottom_area,
        plot,
        x_axis,
        y_axis,
        legend,
        grid,
    }
}

/// The legend's rectangle in pixels for `corner` of the plot area.
fn legend_rect(layout: &Layout, corner: Corner) -> Rect {
    let (w, h) = (f64::from(layout.grid.width), f64::from(layout.grid.height));
    let inset = f64::from(LEGEND_INSET);
    let p = layout.plot;
    let (x0, y0) = match corner {
        Corner::UpperRight => (p.x1 - inset - w, p.y0 + inset),
        Corner::UpperLeft => (p.x0 + inset, p.y0 + inset),
        Corner::LowerRight => (p.x1 - inset - w, p.y1 - inset - h),
        Corner::LowerLeft => (p.x0 + inset, p.y1 - inset - h),
    };
    Rect {
        x0,
        x1: x0 + w,
        y0,
        y1: y0 + h,
    }
}

/// Plot space to (approximate) pixels of `layout`.
fn to_pixel(layout: &Layout, view: &Rect, (x, y): (f64, f64)) -> (f64, f64) {
    let p = layout.plot;
    (
        p.x0 + (x - view.x0) / (view.x1 - view.x0) * (p.x1 - p.x0),
        p.y1 - (y - view.y0) / (view.y1 - view.y0) * (p.y1 - p.y0),
    )
}

/// How much of the data the legend would cover in `corner`: segments and markers that meet
/// its rectangle, grown by a few pixels.
fn coverage(
    layout: &Layout,
    clipped: &[Vec<Vec<(f64, f64)>>],
    series: &[Prepared],
    view: &Rect,
    corner: Corner,
) -> usize {
    let r = legend_rect(layout, corner);
    let grow = 4.0 + f64::from(MARKER_RADIUS);
    let r = Rect {
        x0: r.x0 - grow,
        x1: r.x1 + grow,
        y0: r.y0 - grow,
        y1: r.y1 + grow,
    };
    let mut count = 0;
    for (pieces, s) in clipped.iter().zip(series) {
        for piece in pieces {
            let pixels: Vec<(f64, f64)> =
                piece.iter().map(|&p| to_pixel(layout, view, p)).collect();
            if s.style == Style::Points || pixels.len() == 1 {
                count += pixels.iter().filter(|&&p| r.contains(p)).count();
            } else {
                count += pixels
                    .windows(2)
                    .filter(|w| clip_segment(w[0], w[1], &r).is_some())
                    .count();
            }
        }
    }
    count
}

/// The corners in the order of preference.
const CORNERS: [Corner; 4] = [
    Corner::UpperRight,
    Corner::UpperLeft,
    Corner::LowerRight,
    Corner::LowerLeft,
];

// ---------------------------------------------------------------------------------------------
// Drawing.

fn drawing_error(e: impl fmt::Display) -> PlotError {
    PlotError::Drawing(e.to_string())
}

fn draw(
    svg: &mut String,
    chart: &Chart,
    series: &[Prepared],
    clipped: &[Vec<Vec<(f64, f64)>>],
    layout: &Layout,
) -> Result<(), PlotError> {
    let root = SVGBackend::with_string(svg, (chart.width, chart.height)).into_drawing_area();
    root.fill(&WHITE).map_err(drawing_error)?;

    if !chart.title.is_empty() {
        let style = TextStyle::from((FONT, TITLE_SIZE).into_font())
            .color(&BLACK)
            .pos(Pos::new(HPos::Center, VPos::Top));
        // Centred over the plot, but kept inside the picture.
        let width = f64::from(chart.width);
        let title = fit_text(&chart.title, TITLE_SIZE, width - 16.0);
        let half = 0.5 * text_width(&title, TITLE_SIZE);
        let centre = (0.5 * (layout.plot.x0 + layout.plot.x1))
            .min(width - 8.0 - half)
            .max(8.0 + half);
        root.draw_text(&title, &style, (centre.round() as i32, 12))
            .map_err(drawing_error)?;
    }

    let mut context = ChartBuilder::on(&root)
        .margin_top(layout.top as u32)
        .margin_right(layout.right as u32)
        .margin_left(MARGIN_LEFT as u32)
        .margin_bottom(layout.bottom as u32)
        .x_label_area_size(layout.bottom_area as u32)
        .y_label_area_size(layout.left_area as u32)
        .build_cartesian_2d(layout.x_axis.clone(), layout.y_axis.clone())
        .map_err(drawing_error)?;

    let tick_font = TextStyle::from((FONT, TICK_SIZE).into_font()).color(&BLACK);
    let desc_font = TextStyle::from((FONT, DESC_SIZE).into_font()).color(&BLACK);
    context
        .configure_mesh()
        .x_labels(layout.x_axis.major.len().max(1))
        .y_labels(layout.y_axis.major.len().max(1))
        .x_desc(fit_text(
            &chart.x_label,
            DESC_SIZE,
            layout.plot.x1 - layout.plot.x0,
        ))
        .y_desc(fit_text(
            &chart.y_label,
            DESC_SIZE,
            layout.plot.y1 - layout.plot.y0,
        ))
        .label_style(tick_font)
        .axis_desc_style(desc_font)
        .bold_line_style(RGBColor(208, 208, 208).stroke_width(1))
        .light_line_style(RGBColor(238, 238, 238).stroke_width(1))
        .axis_style(BLACK.stroke_width(1))
        .draw()
        .map_err(drawing_error)?;

    // Frame the plot area: the mesh draws the left and bottom axes just outside it (at
    // x = start - 1 and y = end); the frame runs along them and closes the box.
    let (xs, ys) = context.plotting_area().get_pixel_range();
    let frame = [
        (xs.start - 1, ys.start - 1),
        (xs.end, ys.start - 1),
        (xs.end, ys.end),
        (xs.start - 1, ys.end),
        (xs.start - 1, ys.start - 1),
    ];
    root.draw(&PathElement::new(frame.to_vec(), BLACK.stroke_width(1)))
        .map_err(drawing_error)?;

    for (s, pieces) in series.iter().zip(clipped) {
        for piece in pieces {
            let mut pixels: Vec<(i32, i32)> =
                piece.iter().map(|p| context.backend_coord(p)).collect();
            pixels.dedup();
            draw_piece(&root, s, &pixels)?;
        }
    }

    draw_legend(&root, series, layout, (xs, ys), (chart.width, chart.height))?;
    root.present().map_err(drawing_error)?;
    Ok(())
}

fn line_style(colour: RGBColor) -> ShapeStyle {
    colour.stroke_width(LINE_WIDTH)
}

/// Draws one clipped polyline (pixels) of `s`, or its markers.
fn draw_piece(
    root: &DrawingArea<SVGBackend, Shift>,
    s: &Prepared,
    pixels: &[(i32, i32)],
) -> Result<(), PlotError> {
    let style = line_style(s.colour);
    match s.style {
        Style::Points => {
            for &p in pixels {
                draw_marker(root, s.marker, s.colour, p)?;
            }
            Ok(())
        }
        _ if pixels.len() == 1 => root
            .draw(&Circle::new(pixels[0], 2, s.colour.filled()))
            .map_err(drawing_error),
        Style::Solid => root
            .draw(&PathElement::new(pixels.to_vec(), style))
            .map_err(drawing_error),
        Style::Dashed => root
            .draw(&DashedPathElement::new(pixels.iter().copied(), 9, 5, style))
            .map_err(drawing_error),
        Style::Dotted => root
            .draw(&DashedPathElement::new(pixels.iter().copied(), 2, 4, style))
            .map_err(drawing_error),
    }
}

/// A marker of shape `marker % 5` (circle, square, triangle, diamond, cross) at `(x, y)`.
fn draw_marker(
    root: &DrawingArea<SVGBackend, Shift>,
    marker: usize,
    colour: RGBColor,
    (x, y): (i32, i32),
) -> Result<(), PlotError> {
    let r = MARKER_RADIUS;
    let fill = colour.filled();
    let result = match marker % 5 {
        0 => root.draw(&Circle::new((x, y), r, fill)),
        1 => root.draw(&Rectangle::new(
            [(x - r + 1, y - r + 1), (x + r - 1, y + r - 1)],
            fill,
        )),
        2 => root.draw(&Polygon::new(
            vec![(x, y - r - 1), (x + r, y + r - 1), (x - r, y + r - 1)],
            fill,
        )),
        3 => root.draw(&Polygon::new(
            vec![
                (x, y - r - 1),
                (x + r + 1, y),
                (x, y + r + 1),
                (x - r - 1, y),
            ],
            fill,
        )),
        _ => root
            .draw(&PathElement::new(
                vec![(x - r, y - r), (x + r, y + r)],
                line_style(colour),
            ))
            .and_then(|()| {
                root.draw(&PathElement::new(
                    vec![(x - r, y + r), (x + r, y - r)],
                    line_style(colour),
                ))
            }),
    };
    result.map_err(drawing_error)
}

fn draw_legend(
    root: &DrawingArea<SVGBackend, Shift>,
    series: &[Prepared],
    layout: &Layout,
    (xs, ys): (Range<i32>, Range<i32>),
    (width, height): (u32, u32),
) -> Result<(), PlotError> {
    let grid = layout.grid;
    let (w, h) = (grid.width, grid.height);
    let (x0, y0) = match layout.legend {
        LegendPlace::Hidden => return Ok(()),
        LegendPlace::Inside(corner) => {
            let r = legend_rect(layout, corner);
            (r.x0.round() as i32, r.y0.round() as i32)
        }
        LegendPlace::Beside => (xs.end + 2 * LEGEND_INSET, ys.start),
        LegendPlace::Below => {
            let centre = (xs.start + xs.end) / 2;
            let x0 = (centre - w / 2).clamp(4, (width as i32 - w - 4).max(4));
            (x0, height as i32 - MARGIN_BOTTOM as i32 - h)
        }
    };
    root.draw(&Rectangle::new(
        [(x0, y0), (x0 + w, y0 + h)],
        WHITE.mix(0.9).filled(),
    ))
    .map_err(drawing_error)?;
    root.draw(&Rectangle::new(
        [(x0, y0), (x0 + w, y0 + h)],
        RGBColor(150, 150, 150).stroke_width(1),
    ))
    .map_err(drawing_error)?;
    let font = TextStyle::from((FONT, LEGEND_SIZE).into_font())
        .color(&BLACK)
        .pos(Pos::new(HPos::Left, VPos::Center));
    for (i, s) in legend_entries(series).enumerate() {
        let (row, column) = ((i / grid.columns) as i32, (i % grid.columns) as i32);
        let y = y0 + LEGEND_PAD + LEGEND_ROW * row + (LEGEND_ROW - 4) / 2;
        let sx0 = x0 + LEGEND_PAD + column * (grid.column_width + LEGEND_COLUMN_GAP);
        let sx1 = sx0 + LEGEND_SAMPLE;
        if s.style == Style::Points {
            draw_marker(root, s.marker, s.colour, ((sx0 + sx1) / 2, y))?;
        } else {
            draw_piece(root, s, &[(sx0, y), (sx1, y)])?;
        }
        root.draw_text(&s.label, &font, (sx1 + 8, y))
            .map_err(drawing_error)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frequencies() -> Vec<f64> {
        (0..=200).map(|i| f64::from(i) * 0.05).collect()
    }

    /// Imaginary part of a single-degree-of-freedom receptance, natural frequency `fn_hz`.
    fn imaginary(f: &[f64], fn_hz: f64, zeta: f64) -> Vec<f64> {
        f.iter()
            .map(|&f| {
                let r = f / fn_hz;
                -2.0 * zeta * r / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2))
            })
            .collect()
    }

    fn sample_chart() -> Chart {
        let f = frequencies();
        let f10: Vec<f64> = f.iter().map(|f| f * 10.0).collect();
        Chart::new(
            "Frequency x 10 vs. imaginary coefficients of transfer function",
            "frequency x 10 (0.1 Hz)",
            "imaginary part (rad/(m/s^2))",
        )
        .with_series(Series::new(
            "thesis model (ONEEQ)",
            f10.clone(),
            imaginary(&f, 5.0, 0.05),
        ))
        .with_series(
            Series::new("consistent model", f10, imaginary(&f, 3.2, 0.19))
                .with_style(Style::Dashed),
        )
    }

    fn count(svg: &str, needle: &str) -> usize {
        svg.matches(needle).count()
    }

    /// The text of every `<text>` element.
    fn texts(svg: &str) -> Vec<String> {
        svg.split("<text")
            .skip(1)
            .map(|t| {
                let start = t.find('>').unwrap() + 1;
                let end = t.find("</text>").unwrap();
                t[start..end].trim().to_string()
            })
            .collect()
    }

    #[test]
    fn contains_title_axis_labels_legend_and_lines() {
        let svg = render_svg(&sample_chart()).unwrap();
        assert!(svg.starts_with("<svg"), "{}", &svg[..100]);
        assert!(svg.trim_end().ends_with("</svg>"));
        let t = texts(&svg);
        for wanted in [
            "Frequency x 10 vs. imaginary coefficients of transfer function",
            "frequency x 10 (0.1 Hz)",
            "imaginary part (rad/(m/s^2))",
            "thesis model (ONEEQ)",
            "consistent model",
        ] {
            assert_eq!(
                t.iter().filter(|s| *s == wanted).count(),
                1,
                "{wanted}: {t:?}"
            );
        }
        // One long polyline for the solid series, many dashes for the dashed one.
        assert!(
            count(&svg, "<polyline") > 20,
            "{}",
            count(&svg, "<polyline")
        );
        let blue = "stroke=\"#0072B2\"";
        let vermillion = "stroke=\"#D55E00\"";
        assert!(count(&svg, blue) >= 2, "line and legend sample in blue");
        assert!(count(&svg, vermillion) > 10, "dashes in vermillion");
    }

    #[test]
    fn tick_labels_are_nice_numbers() {
        let svg = render_svg(&sample_chart()).unwrap();
        let t = texts(&svg);
        // x runs over -5..105 with the margin: ticks at multiples of 10 or 20 from 0 to 100.
        assert!(t.iter().any(|s| s == "0"), "{t:?}");
        assert!(t.iter().any(|s| s == "100"), "{t:?}");
        assert!(t.iter().any(|s| s == "40"), "{t:?}");
        // y: peak of about -10 (5% damping): labels such as -10, -8 ... 0, whole numbers.
        assert!(t.iter().any(|s| s == "-10" || s == "-8"), "{t:?}");
        assert!(!t.iter().any(|s| s.contains("0000001")), "{t:?}");
    }

    #[test]
    fn non_finite_points_break_the_line_and_never_reach_the_svg() {
        let x: Vec<f64> = (0..20).map(f64::from).collect();
        let mut y: Vec<f64> = x.iter().map(|x| x.sin()).collect();
        y[5] = f64::NAN;
        y[12] = f64::INFINITY;
        let mut x2 = x.clone();
        x2[8] = f64::NEG_INFINITY;
        let chart = Chart::new("broken", "t (s)", "y (m)")
            .with_series(Series::new("with gaps", x.clone(), y))
            .with_series(Series::new(
                "x gap",
                x2,
                x.iter().map(|x| x.cos()).collect(),
            ));
        let svg = render_svg(&chart).unwrap();
        for bad in ["NaN", "inf", "Infinity"] {
            assert!(!svg.contains(bad), "{bad} in the svg");
        }
        // Pieces: 0..5, 6..12, 13..20 for the first series; 0..8, 9..20 for the second.
        let polylines: Vec<&str> = svg
            .split("<polyline")
            .skip(1)
            .filter(|p| p.contains("stroke-width=\"2\""))
            .collect();
        // Three pieces + one legend sample, two pieces + one legend sample.
        assert_eq!(polylines.len(), 7, "{svg}");
    }

    #[test]
    fn isolated_finite_point_is_a_dot() {
        let chart = Chart::new("dot", "x (1)", "y (1)").with_series(Series::new(
            "one",
            vec![0.0, 1.0, 2.0],
            vec![f64::NAN, 3.0, f64::NAN],
        ));
        let svg = render_svg(&chart).unwrap();
        assert_eq!(count(&svg, "<circle"), 1, "{svg}");
    }

    #[test]
    fn log_axis_has_decade_labels_and_ignores_non_positive_values() {
        let f: Vec<f64> = (1..=100).map(|i| f64::from(i) * 0.1).collect();
        let magnitude: Vec<f64> = f
            .iter()
            .map(|&f| 1.0 / ((1.0 - (f / 3.0f64).powi(2)).powi(2) + (0.02 * f).powi(2)).sqrt())
            .collect();
        let mut with_bad = magnitude.clone();
        with_bad[10] = 0.0;
        with_bad[11] = -4.0;
        let chart = Chart::new("Magnitude", "frequency (Hz)", "|H| (1)")
            .with_log_y(true)
            .with_series(Series::new("|H|", f, with_bad));
        let svg = render_svg(&chart).unwrap();
        let t = texts(&svg);
        // The data run from about 0.1 to about 16: decades 0.1, 1, 10 labelled.
        for decade in ["0.1", "1", "10"] {
            assert!(t.iter().any(|s| s == decade), "{decade}: {t:?}");
        }
        assert!(!svg.contains("NaN"));
        // The zero and the negative value break the line: two pieces plus the legend sample.
        let lines = svg
            .split("<polyline")
            .filter(|p| p.contains("stroke-width=\"2\""))
            .count();
        assert_eq!(lines, 3);
        // A linear axis of the same data has no "0.1" label.
        let linear = render_svg(&Chart {
            log_y: false,
            ..chart
        })
        .unwrap();
        assert!(!texts(&linear).iter().any(|s| s == "0.1"));
    }

    #[test]
    fn log_axis_spanning_many_decades_labels_some_decades_only() {
        let x: Vec<f64> = (0..=40).map(f64::from).collect();
        let y: Vec<f64> = x.iter().map(|&x| 10f64.powf(-x / 2.0)).collect();
        let chart = Chart::new("decay", "t (s)", "e (J)")
            .with_log_y(true)
            .with_series(Series::new("energy", x, y));
        let svg = render_svg(&chart).unwrap();
        let t = texts(&svg);
        assert!(t.iter().any(|s| s == "1"), "{t:?}");
        assert!(
            t.iter().any(|s| s.ends_with("e-20") || s == "1e-18"),
            "{t:?}"
        );
    }

    #[test]
    fn log_axis_within_one_decade_still_has_labels() {
        let chart = Chart::new("narrow", "x (1)", "y (1)")
            .with_log_y(true)
            .with_series(Series::new("s", vec![0.0, 1.0], vec![2.0, 3.0]));
        let svg = render_svg(&chart).unwrap();
        let numbers = texts(&svg)
            .into_iter()
            .filter(|s| s.parse::<f64>().is_ok_and(|v| v > 1.9 && v < 3.1))
            .count();
        assert!(numbers >= 2, "{:?}", texts(&svg));
    }

    #[test]
    fn constant_data_renders() {
        let chart = Chart::new("flat", "t (s)", "y (m)").with_series(Series::new(
            "c",
            vec![0.0, 1.0, 2.0],
            vec![3.0; 3],
        ));
        let svg = render_svg(&chart).unwrap();
        let t = texts(&svg);
        assert!(t.iter().any(|s| s == "3.0" || s == "3"), "{t:?}");
        // A single point, and zero everywhere.
        let single = Chart::new("one", "t (s)", "y (m)")
            .with_series(Series::new("p", vec![2.0], vec![0.0]).with_style(Style::Points));
        let svg = render_svg(&single).unwrap();
        assert!(!svg.contains("NaN"));
        let zero = Chart::new("zero", "t (s)", "y (m)")
            .with_log_y(true)
            .with_series(Series::new("p", vec![1.0, 1.0], vec![5.0, 5.0]));
        assert!(render_svg(&zero).is_ok());
    }

    #[test]
    fn given_ranges_clip_the_lines() {
        let x: Vec<f64> = (0..=100).map(f64::from).collect();
        let y: Vec<f64> = x.iter().map(|x| x * x).collect();
        let chart = Chart::new("clip", "x (m)", "y (m^2)")
            .with_x_range(10.0, 50.0)
            .with_y_range(0.0, 1000.0)
            .with_series(Series::new("square", x, y));
        let svg = render_svg(&chart).unwrap();
        let t = texts(&svg);
        assert!(t.iter().any(|s| s == "1000"), "{t:?}");
        assert!(!t.iter().any(|s| s == "60" || s == "1200"), "{t:?}");
        // Every point of the data polyline lies inside the frame.
        let frame = svg
            .split("<polyline")
            .find(|p| p.contains("stroke=\"#000000\"") && p.matches(',').count() == 5)
            .unwrap();
        let coords = |p: &str| -> Vec<(i32, i32)> {
            let start = p.find("points=\"").unwrap() + 8;
            let end = start + p[start..].find('"').unwrap();
            p[start..end]
                .split_whitespace()
                .map(|xy| {
                    let (a, b) = xy.split_once(',').unwrap();
                    (a.parse().unwrap(), b.parse().unwrap())
                })
                .collect()
        };
        let f = coords(frame);
        let (fx0, fx1) = (f[0].0, f[1].0);
        let (fy0, fy1) = (f[0].1, f[2].1);
        let data = svg
            .split("<polyline")
            .find(|p| p.contains("stroke=\"#0072B2\"") && p.matches(',').count() > 5)
            .unwrap();
        for (x, y) in coords(data) {
            assert!(
                x >= fx0 && x <= fx1 && y >= fy0 && y <= fy1,
                "({x}, {y}) outside"
            );
        }
    }

    #[test]
    fn y_autorange_follows_the_given_x_range() {
        let x: Vec<f64> = (0..=100).map(f64::from).collect();
        let y: Vec<f64> = x.iter().map(|x| x * x).collect();
        let chart = Chart::new("zoom", "x (m)", "y (m^2)")
            .with_x_range(0.0, 10.0)
            .with_series(Series::new("square", x, y));
        let t = texts(&render_svg(&chart).unwrap());
        // y up to about 100, not 10000.
        assert!(t.iter().any(|s| s == "100"), "{t:?}");
        assert!(!t.iter().any(|s| s == "10000" || s == "5000"), "{t:?}");
    }

    #[test]
    fn errors_are_typed() {
        let empty = Chart::new("t", "x", "y");
        assert_eq!(render_svg(&empty), Err(PlotError::NoSeries));

        let nan = Chart::new("t", "x", "y").with_series(Series::new(
            "n",
            vec![1.0, f64::NAN],
            vec![f64::NAN, 1.0],
        ));
        assert_eq!(render_svg(&nan), Err(PlotError::NoFinitePoints));

        let empty_series = Chart::new("t", "x", "y").with_series(Series::new("e", vec![], vec![]));
        assert_eq!(render_svg(&empty_series), Err(PlotError::NoFinitePoints));

        let negative_log = Chart::new("t", "x", "y")
            .with_log_y(true)
            .with_series(Series::new("neg", vec![1.0, 2.0], vec![-1.0, 0.0]));
        assert_eq!(render_svg(&negative_log), Err(PlotError::NoFinitePoints));

        let mismatch =
            Chart::new("t", "x", "y").with_series(Series::new("short", vec![1.0, 2.0], vec![1.0]));
        let err = render_svg(&mismatch).unwrap_err();
        assert_eq!(
            err,
            PlotError::LengthMismatch {
                label: "short".into(),
                x: 2,
                y: 1
            }
        );
        assert!(err.to_string().contains("short"));

        let ok = Series::new("ok", vec![1.0, 2.0], vec![1.0, 2.0]);
        let reversed = Chart::new("t", "x", "y")
            .with_series(ok.clone())
            .with_x_range(2.0, 1.0);
        assert!(matches!(
            render_svg(&reversed),
            Err(PlotError::InvalidRange { axis: Axis::X, .. })
        ));
        let infinite = Chart::new("t", "x", "y")
            .with_series(ok.clone())
            .with_y_range(0.0, f64::INFINITY);
        assert!(matches!(
            render_svg(&infinite),
            Err(PlotError::InvalidRange { axis: Axis::Y, .. })
        ));
        let log_zero = Chart::new("t", "x", "y")
            .with_series(ok.clone())
            .with_log_y(true)
            .with_y_range(0.0, 10.0);
        assert!(matches!(
            render_svg(&log_zero),
            Err(PlotError::InvalidRange { axis: Axis::Y, .. })
        ));
        let tiny = Chart::new("t", "x", "y")
            .with_series(ok.clone())
            .with_size(10, 10);
        assert_eq!(
            render_svg(&tiny),
            Err(PlotError::InvalidSize {
                width: 10,
                height: 10
            })
        );
        let overflow = Chart::new("t", "x", "y").with_series(Series::new(
            "huge",
            vec![-f64::MAX, f64::MAX],
            vec![1.0, 2.0],
        ));
        assert!(matches!(
            render_svg(&overflow),
            Err(PlotError::InvalidRange { axis: Axis::X, .. })
        ));
        let as_error: Box<dyn std::error::Error> = Box::new(PlotError::NoSeries);
        assert_eq!(as_error.to_string(), "the chart has no series");
    }

    #[test]
    fn awkward_data_never_panics_nor_leaks_non_numbers() {
        let two = |y0: f64, y1: f64| vec![y0, y1];
        let long = "a rather long legend label that will not fit in a small chart at all";
        let cases: Vec<Chart> = vec![
            Chart::new("", "", "")
                .with_log_y(true)
                .with_series(Series::new("", two(0.0, 1.0), two(1e-300, 1e300))),
            Chart::new("t", "x", "y")
                .with_log_y(true)
                .with_series(Series::new(
                    "s",
                    two(0.0, 1.0),
                    two(f64::MIN_POSITIVE, f64::MAX),
                )),
            Chart::new("t", "x", "y").with_series(Series::new(
                "s",
                two(1.0, 1.0 + 1e-15),
                two(5e-324, 1e-323),
            )),
            Chart::new("t", "x", "y").with_series(Series::new(
                "s",
                two(0.0, 1.0),
                two(-f64::MAX, f64::MAX),
            )),
            Chart::new("t", "x", "y")
                .with_x_range(100.0, 200.0)
                .with_series(Series::new("outside", two(0.0, 1.0), two(0.0, 1.0))),
            Chart::new(long, long, long)
                .with_size(Chart::MIN_WIDTH, Chart::MIN_HEIGHT)
                .with_series(Series::new(long, two(0.0, 1.0), two(0.0, 1.0)))
                .with_series(Series::new(long, two(0.0, 1.0), two(1.0, 0.0))),
            Chart::new("t", "x", "y")
                .with_y_range(-1e-9, 1e-9)
                .with_series(Series::new("s", two(0.0, 1.0), two(-1e20, 1e20))),
            (0..12).fold(Chart::new("many", "x", "y"), |c, i| {
                c.with_series(Series::new(
                    format!("s{i}"),
                    two(0.0, 1.0),
                    two(f64::from(i), -f64::from(i)),
                ))
            }),
        ];
        for chart in &cases {
            if let Ok(svg) = render_svg(chart) {
                assert!(!svg.contains("NaN") && !svg.contains("inf"), "{chart:?}");
            }
        }
        // A long series renders in reasonable size.
        let n = 100_000;
        let x: Vec<f64> = (0..n).map(|i| f64::from(i) * 1e-3).collect();
        let y: Vec<f64> = x.iter().map(|x| (x * 3.0).sin()).collect();
        let svg = render_svg(
            &Chart::new("long", "t (s)", "y (m)").with_series(Series::new("sine", x, y)),
        )
        .unwrap();
        assert!(svg.len() < 2_000_000, "{}", svg.len());
    }

    #[test]
    fn output_is_deterministic() {
        let a = render_svg(&sample_chart()).unwrap();
        let b = render_svg(&sample_chart().clone()).unwrap();
        assert_eq!(a, b);
        // ... and depends on the input.
        let mut other = sample_chart();
        other.series[1].y[50] += 1.0;
        assert_ne!(a, render_svg(&other).unwrap());
    }

    #[test]
    fn points_use_distinct_markers_and_explicit_colours() {
        let x = vec![1.0, 2.0, 3.0];
        let chart = Chart::new("markers", "x (1)", "y (1)")
            .with_series(
                Series::new("circles", x.clone(), vec![1.0, 2.0, 3.0]).with_style(Style::Points),
            )
            .with_series(
                Series::new("squares", x.clone(), vec![3.0, 2.0, 1.0])
                    .with_style(Style::Points)
                    .with_colour(Colour::Rgb(1, 2, 3)),
            )
            .with_series(
                Series::new("triangles", x, vec![2.0, 2.5, 2.0])
                    .with_style(Style::Points)
                    .with_colour(Colour::Palette(2)),
            );
        let svg = render_svg(&chart).unwrap();
        // Three data markers and one legend marker per series.
        assert_eq!(count(&svg, "<circle"), 4);
        assert_eq!(count(&svg, "fill=\"#010203\""), 4);
        assert_eq!(count(&svg, "<polygon"), 4);
        assert_eq!(count(&svg, "fill=\"#009E73\""), 4);
    }

    /// The layout `render_svg` would choose for `chart`.
    fn chosen_layout(chart: &Chart) -> Layout {
        let series = prepare_series(chart).unwrap();
        let x = data_range(chart, &series, Axis::X, None).unwrap();
        let y = data_range(chart, &series, Axis::Y, Some(x)).unwrap();
        let view = Rect {
            x0: x.0,
            x1: x.1,
            y0: y.0,
            y1: y.1,
        };
        let clipped: Vec<_> = series
            .iter()
            .map(|s| clip_pieces(&s.pieces, &view, s.style == Style::Points))
            .collect();
        choose_layout(chart, &series, &clipped, view)
    }

    /// The legend box: the rectangle drawn with the legend's grey border.
    fn legend_box(svg: &str) -> (i32, i32, i32, i32) {
        let rect = svg
            .split("<rect")
            .find(|r| r.contains("stroke=\"#969696\""))
            .unwrap();
        let attr = |name: &str| -> i32 {
            let start = rect.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
            let end = start + rect[start..].find('"').unwrap();
            rect[start..end].parse().unwrap()
        };
        (attr("x"), attr("y"), attr("width"), attr("height"))
    }

    #[test]
    fn legend_avoids_the_data() {
        // A curve through the upper right: the legend moves to the upper left.
        let x: Vec<f64> = (0..=50).map(f64::from).collect();
        let rising: Vec<f64> = x.iter().map(|x| x * x).collect();
        let chart = Chart::new("rising", "x (m)", "y (m)").with_series(Series::new(
            "rising",
            x.clone(),
            rising.clone(),
        ));
        assert_eq!(
            chosen_layout(&chart).legend,
            LegendPlace::Inside(Corner::UpperLeft)
        );
        // Falling: the upper right is free.
        let falling = Chart::new("falling", "x (m)", "y (m)").with_series(Series::new(
            "falling",
            x.clone(),
            rising.iter().map(|v| -v).collect(),
        ));
        assert_eq!(
            chosen_layout(&falling).legend,
            LegendPlace::Inside(Corner::UpperRight)
        );

        // Data everywhere, short labels: the legend goes beside the plot, which narrows.
        let noise: Vec<f64> = x.iter().map(|x| (x * 7.3).sin()).collect();
        let busy = Chart::new("busy", "x (m)", "y (m)")
            .with_series(Series::new("noise", x.clone(), noise.clone()))
            .with_series(Series::new(
                "noise too",
                x.clone(),
                noise.iter().map(|v| -v).collect(),
            ));
        let layout = chosen_layout(&busy);
        assert_eq!(layout.legend, LegendPlace::Beside);
        let svg = render_svg(&busy).unwrap();
        let (bx, _, _, _) = legend_box(&svg);
        assert!(f64::from(bx) > layout.plot.x1, "{bx} {:?}", layout.plot);

        // Data everywhere, long labels: below the plot, in columns, inside the picture.
        let long = |i: usize| format!("consistent {i}-DOF (beta 3560 N cm/rad)");
        let mut crowded = Chart::new("crowded", "x (m)", "y (m)").with_size(820, 480);
        for i in 0..4 {
            crowded.series.push(Series::new(
                long(i),
                x.clone(),
                noise.iter().map(|v| v * (1.0 + i as f64)).collect(),
            ));
        }
        let layout = chosen_layout(&crowded);
        assert_eq!(layout.legend, LegendPlace::Below);
        assert_eq!(layout.grid.columns, 2);
        let svg = render_svg(&crowded).unwrap();
        let (bx, by, bw, bh) = legend_box(&svg);
        assert!(f64::from(by) > layout.plot.y1 + layout.bottom_area - 1.0);
        assert!(
            bx >= 0 && bx + bw <= 820 && by + bh <= 480,
            "{bx} {by} {bw} {bh}"
        );
        for i in 0..4 {
            assert!(texts(&svg).contains(&long(i)));
        }

        // The same in a small picture: below would crush the plot, so a corner it is.
        let small = crowded
            .clone()
            .with_size(Chart::MIN_WIDTH, Chart::MIN_HEIGHT);
        assert!(matches!(
            chosen_layout(&small).legend,
            LegendPlace::Inside(_)
        ));
        let svg = render_svg(&small).unwrap();
        assert!(texts(&svg).iter().any(|t| t.ends_with('\u{2026}')));

        // No labels, no legend.
        let unlabelled = Chart::new("t", "x", "y").with_series(Series::new("", x.clone(), noise));
        assert_eq!(chosen_layout(&unlabelled).legend, LegendPlace::Hidden);
        assert!(!render_svg(&unlabelled)
            .unwrap()
            .contains("stroke=\"#969696\""));
    }

    #[test]
    fn tick_helpers() {
        assert_eq!(nice_step(0.13), 0.2);
        assert_eq!(nice_step(3.0), 5.0);
        assert_eq!(nice_step(7.0), 10.0);
        assert_eq!(nice_step(1.0), 1.0);
        assert_eq!(multiples(-0.1, 1.0, 0.5), vec![0.0, 0.5, 1.0]);
        assert_eq!(
            linear_labels(&[-0.5, 0.0, 0.5], 0.5),
            ["-0.5", "0.0", "0.5"]
        );
        assert_eq!(linear_labels(&[0.0, 2e6, 4e6], 2e6), ["0", "2e6", "4e6"]);
        assert_eq!(decade_label(1, -2), "0.01");
        assert_eq!(decade_label(5, 3), "5000");
        assert_eq!(decade_label(1, -7), "1e-7");
        assert_eq!(decade_label(2, 8), "2e8");
        assert_eq!(fit_text("short", LEGEND_SIZE, 100.0), "short");
        let cut = fit_text("a long label to shorten", LEGEND_SIZE, 60.0);
        assert!(
            cut.ends_with('\u{2026}') && text_width(&cut, LEGEND_SIZE) <= 60.0,
            "{cut}"
        );
        // DejaVu Sans: "0" is 1303/2048 em, at 16 / 1.24 px.
        assert!((text_width("00", 16.0) - 2.0 * 1303.0 / 2048.0 * 16.0 / 1.24 * 1.03).abs() < 1e-9);
    }

    /// Renders sample charts to /tmp for a person to look at (`cargo test -p model --lib
    /// report::plot -- --ignored`, then e.g. `rsvg-convert -o /tmp/plot_check.png
    /// /tmp/plot_check.svg`).
    #[test]
    #[ignore]
    fn write_sample_charts() {
        let mut chart = sample_chart();
        // A gap, to see the line break.
        chart.series[0].y[150] = f64::NAN;
        std::fs::write("/tmp/plot_check.svg", render_svg(&chart).unwrap()).unwrap();

        let f: Vec<f64> = (1..=400).map(|i| f64::from(i) * 0.025).collect();
        let mag = |fn_hz: f64, zeta: f64| -> Vec<f64> {
            f.iter()
                .map(|&f| {
                    let r = f / fn_hz;
                    1.0 / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)).sqrt()
                })
                .collect()
        };
        let measured_f: Vec<f64> = (1..=20).map(|i| f64::from(i) * 0.5).collect();
        let measured: Vec<f64> = measured_f
            .iter()
            .map(|&f| {
                let r = f / 3.2;
                1.05 / ((1.0 - r * r).powi(2) + (0.38 * r).powi(2)).sqrt()
            })
            .collect();
        let log = Chart::new(
            "Transmissibility, head to base",
            "frequency (Hz)",
            "|T| (1)",
        )
        .with_log_y(true)
        .with_series(Series::new(
            "thesis model (ONEEQ)",
            f.clone(),
            mag(5.0, 0.05),
        ))
        .with_series(
            Series::new("consistent model", f.clone(), mag(3.2, 0.19)).with_style(Style::Dashed),
        )
        .with_series(Series::new("fit", f.clone(), mag(3.3, 0.2)).with_style(Style::Dotted))
        .with_series(Series::new("measured", measured_f, measured).with_style(Style::Points));
        std::fs::write("/tmp/plot_check_log.svg", render_svg(&log).unwrap()).unwrap();

        let t: Vec<f64> = (0..=1000).map(|i| f64::from(i) * 0.01).collect();
        let theta: Vec<f64> = t
            .iter()
            .map(|&t| 0.02 * (-0.3 * t).exp() * (2.0 * std::f64::consts::PI * 1.2 * t).sin())
            .collect();
        let base: Vec<f64> = t
            .iter()
            .map(|&t| 0.015 * (2.0 * std::f64::consts::PI * 0.5 * t).sin())
            .collect();
        let time = Chart::new(
            "Time history under a 0.5 g, 5 Hz base sine",
            "time (s)",
            "angle (rad)",
        )
        .with_size(640, 360)
        .with_series(Series::new("theta_H", t.clone(), theta))
        .with_series(Series::new("theta_N", t, base).with_style(Style::Dashed));
        std::fs::write("/tmp/plot_check_time.svg", render_svg(&time).unwrap()).unwrap();

        // Long labels over busy data, as the report has them: the legend goes below.
        let x10: Vec<f64> = frequencies().iter().map(|f| f * 10.0).collect();
        let oneeq_x: Vec<f64> = (0..=40).map(|i| f64::from(i) * 2.5).collect();
        let oneeq: Vec<f64> = oneeq_x
            .iter()
            .map(|&x| (x * 0.7).sin() * (-x / 60.0).exp())
            .collect();
        let crowded = Chart::new(
            "Frequency x 10 vs. imaginary coefficients (normalised)",
            "frequency x 10 (0.1 Hz)",
            "imaginary part / max (1)",
        )
        .with_size(820, 480)
        .with_series(
            Series::new("thesis model (ONEEQ, beta 160 N cm/rad)", oneeq_x, oneeq)
                .with_style(Style::Points),
        )
        .with_series(
            Series::new(
                "consistent 1-DOF (beta 3560 N cm/rad, 19%)",
                x10.clone(),
                imaginary(&frequencies(), 5.0, 0.19)
                    .iter()
                    .map(|v| v / 2.63)
                    .collect(),
            )
            .with_style(Style::Dashed),
        )
        .with_series(Series::new(
            "consistent 4-DOF (beta 1070 N cm/rad, 19%)",
            x10,
            imaginary(&frequencies(), 4.8, 0.19)
                .iter()
                .map(|v| -v / 2.63)
                .collect(),
        ));
        std::fs::write("/tmp/plot_check_crowded.svg", render_svg(&crowded).unwrap()).unwrap();
    }
}
