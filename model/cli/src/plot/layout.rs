//! Layout: where the legend goes (a corner that covers the fewest data, or beside or below
//! the plot) and the pixel areas that result.

use super::chart::{Chart, Style};
use super::data::{clip_segment, Prepared, Rect};
use super::text::{
    px, text_width, DESC_SIZE, LEGEND_INSET, LEGEND_PAD, LEGEND_ROW, LEGEND_SAMPLE, LEGEND_SIZE,
    MARKER_RADIUS, TICK_LABEL_GAP, TICK_SIZE, TITLE_SIZE,
};
use super::ticks::{linear_ticks, log_ticks, Along, AxisSpec};

#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Corner {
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
pub(super) enum LegendPlace {
    Inside(Corner),
    Beside,
    Below,
    /// No series has a label: no legend.
    Hidden,
}

/// The legend's entries in a grid (row-major): the number of columns, a column's width and the
/// box's size in pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct LegendGrid {
    pub(super) columns: usize,
    pub(super) column_width: i32,
    pub(super) width: i32,
    pub(super) height: i32,
}

/// The series listed in the legend: those with a label.
pub(super) fn legend_entries(series: &[Prepared]) -> impl Iterator<Item = &Prepared> {
    series.iter().filter(|s| !s.label.is_empty())
}

pub(super) fn legend_grid(series: &[Prepared], columns: usize) -> LegendGrid {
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
pub(super) struct Layout {
    pub(super) top: f64,
    pub(super) right: f64,
    pub(super) bottom: f64,
    pub(super) left_area: f64,
    pub(super) bottom_area: f64,
    pub(super) plot: Rect,
    pub(super) x_axis: AxisSpec,
    pub(super) y_axis: AxisSpec,
    pub(super) legend: LegendPlace,
    pub(super) grid: LegendGrid,
}

pub(super) const MARGIN_LEFT: f64 = 8.0;
pub(super) const MARGIN_BOTTOM: f64 = 8.0;
pub(super) const LEGEND_COLUMN_GAP: i32 = 20;

/// The layout with the legend at `place`, and the legend's choice among them.
pub(super) fn choose_layout(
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

pub(super) fn plan_layout(
    chart: &Chart,
    series: &[Prepared],
    view: Rect,
    legend: LegendPlace,
) -> Layout {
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
pub(super) fn legend_rect(layout: &Layout, corner: Corner) -> Rect {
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
pub(super) fn to_pixel(layout: &Layout, view: &Rect, (x, y): (f64, f64)) -> (f64, f64) {
    let p = layout.plot;
    (
        p.x0 + (x - view.x0) / (view.x1 - view.x0) * (p.x1 - p.x0),
        p.y1 - (y - view.y0) / (view.y1 - view.y0) * (p.y1 - p.y0),
    )
}

/// How much of the data the legend would cover in `corner`: segments and markers that meet
/// its rectangle, grown by a few pixels.
pub(super) fn coverage(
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
pub(super) const CORNERS: [Corner; 4] = [
    Corner::UpperRight,
    Corner::UpperLeft,
    Corner::LowerRight,
    Corner::LowerLeft,
];
