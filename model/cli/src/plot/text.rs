//! Fonts and sizes, and estimates of text widths (plotters cannot measure text for SVG).
//! Plotters' SVG backend writes `font-size = size / 1.24`; the sizes below are plotters'
//! sizes, the estimates work in the SVG's pixels.

pub(super) const FONT: &str = "sans-serif";
pub(super) const TITLE_SIZE: f64 = 22.0;
pub(super) const DESC_SIZE: f64 = 18.0;
pub(super) const TICK_SIZE: f64 = 16.0;
pub(super) const LEGEND_SIZE: f64 = 16.0;
/// Distance from the axis to its tick labels (plotters: twice the tick length of 5 px).
pub(super) const TICK_LABEL_GAP: f64 = 10.0;
pub(super) const LINE_WIDTH: u32 = 2;
pub(super) const MARKER_RADIUS: i32 = 4;
pub(super) const LEGEND_SAMPLE: i32 = 36;
pub(super) const LEGEND_PAD: i32 = 8;
pub(super) const LEGEND_ROW: i32 = 20;
pub(super) const LEGEND_INSET: i32 = 8;

/// The SVG font size in pixels of a plotters font size.
pub(super) fn px(size: f64) -> f64 {
    size / 1.24
}

/// Advance widths of the printable ASCII characters (space to `~`) in DejaVu Sans, in units of
/// 1/2048 em. DejaVu Sans is what "sans-serif" resolves to on Debian (and so for the PNG
/// converter); it is wider than Arial, Helvetica or Liberation Sans, so the estimates below are
/// an upper bound for the fonts a browser picks.
pub(super) const ADVANCE: [u16; 95] = [
    651, 821, 942, 1716, 1303, 1946, 1597, 563, 799, 799, 1024, 1716, 651, 739, 651, 690, 1303,
    1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 690, 690, 1716, 1716, 1716, 1087, 2048,
    1401, 1405, 1430, 1577, 1294, 1178, 1587, 1540, 604, 604, 1343, 1141, 1767, 1532, 1612, 1235,
    1612, 1423, 1300, 1251, 1499, 1401, 2025, 1403, 1251, 1403, 799, 690, 799, 1716, 1024, 1024,
    1255, 1300, 1126, 1300, 1260, 721, 1300, 1298, 569, 569, 1186, 569, 1995, 1298, 1253, 1300,
    1300, 842, 1067, 803, 1298, 1212, 1675, 1212, 1212, 1075, 1303, 690, 1303, 1716,
];

/// An estimate (slightly generous) of the width of `text` in pixels at plotters size `size`.
pub(super) fn text_width(text: &str, size: f64) -> f64 {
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
pub(super) fn fit_text(text: &str, size: f64, max_width: f64) -> String {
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
