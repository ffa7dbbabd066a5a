//! The report's files and its self-contained `index.html`: every file is written to the
//! output directory and listed, every table and plot is also embedded in the page.

use std::path::PathBuf;

use crate::plot::{render_svg, Chart};
use crate::table::Table;
use crate::{write, CliError};

/// The whole page around the sections: title, assumptions, the list of files.
const PAGE: &str = include_str!("templates/page.html");
/// An embedded plot with its caption.
const FIGURE: &str = include_str!("templates/figure.html");
/// The caption line above an embedded table.
const TABLE: &str = include_str!("templates/table.html");
/// One entry of the list of files.
const FILE: &str = include_str!("templates/file.html");

/// `template` with every `{key}` of `values` replaced by its value, in one pass (a value is
/// never scanned again, so an SVG or a table cannot be mistaken for a placeholder). Only
/// `{` + lowercase letters and underscores + `}` is a placeholder, so CSS rules pass through.
pub fn fill(template: &str, values: &[(&str, &str)]) -> String {
    let mut out = String::with_capacity(template.len());
    let mut rest = template;
    while let Some(open) = rest.find('{') {
        out.push_str(&rest[..open]);
        let after = &rest[open + 1..];
        let key_len = after
            .find(|c: char| !(c.is_ascii_lowercase() || c == '_'))
            .unwrap_or(after.len());
        let value = (after[key_len..].starts_with('}'))
            .then(|| values.iter().find(|(k, _)| *k == &after[..key_len]))
            .flatten();
        match value {
            Some((_, v)) => {
                out.push_str(v);
                rest = &after[key_len + 1..];
            }
            None => {
                out.push('{');
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

/// HTML text for `s`.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// A table as HTML.
pub fn html_table(t: &Table) -> String {
    let mut s = String::from("<table><thead><tr>");
    for h in &t.header {
        s.push_str(&format!("<th>{}</th>", escape(h)));
    }
    s.push_str("</tr></thead><tbody>");
    for r in &t.rows {
        s.push_str("<tr>");
        for c in r {
            s.push_str(&format!("<td>{}</td>", escape(c)));
        }
        s.push_str("</tr>");
    }
    s.push_str("</tbody></table>");
    s
}

/// The SVG element of a document, without the XML declaration (to embed it in HTML).
fn strip_xml_header(svg: &str) -> &str {
    match svg.find("<svg") {
        Some(i) => &svg[i..],
        None => svg,
    }
}

/// The report being written: the files so far and the body of the page.
pub struct Page {
    dir: PathBuf,
    files: Vec<(String, String)>,
    body: String,
}

impl Page {
    /// An empty report in `dir`.
    pub fn new(dir: PathBuf) -> Self {
        Page {
            dir,
            files: Vec::new(),
            body: String::new(),
        }
    }

    /// Writes a file and lists it.
    pub fn file(&mut self, name: &str, what: &str, text: &str) -> Result<(), CliError> {
        write(&self.dir.join(name), text)?;
        self.files.push((name.to_string(), what.to_string()));
        Ok(())
    }

    /// Writes a chart as SVG, lists it and embeds it.
    pub fn chart(&mut self, name: &str, what: &str, chart: &Chart) -> Result<(), CliError> {
        let svg = render_svg(chart).map_err(|e| CliError::context(format!("plot `{name}`"), e))?;
        self.file(name, what, &svg)?;
        let svg = strip_xml_header(&svg);
        let values = [("name", name), ("svg", svg), ("what", what)];
        self.body.push_str(&fill(FIGURE, &values));
        Ok(())
    }

    /// Writes a table as CSV, lists it and embeds it.
    pub fn table(&mut self, name: &str, what: &str, t: &Table) -> Result<(), CliError> {
        self.file(name, what, &t.csv())?;
        self.body
            .push_str(&fill(TABLE, &[("name", name), ("what", what)]));
        self.body.push_str(&html_table(t));
        self.body.push('\n');
        Ok(())
    }

    /// Adds HTML text (a section's heading and introduction) to the page.
    pub fn text(&mut self, html: &str) {
        self.body.push_str(html);
    }

    /// The number of files written so far.
    pub fn file_count(&self) -> usize {
        self.files.len()
    }

    /// The self-contained `index.html`: `assumptions` (placeholder, value) pairs, the list of
    /// files and the body.
    pub fn index(&self, assumptions: &[(&str, &str)]) -> String {
        let files: String = self
            .files
            .iter()
            .map(|(name, what)| fill(FILE, &[("name", name), ("what", &escape(what))]))
            .collect();
        let mut values = assumptions.to_vec();
        values.extend([("files", files.as_str()), ("body", self.body.as_str())]);
        fill(PAGE, &values)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fill_replaces_known_keys_once_and_leaves_css_alone() {
        let t = "a{x}b{y}c{unknown}d body{font-family:sans}";
        let s = fill(t, &[("x", "{y}"), ("y", "2")]);
        assert_eq!(s, "a{y}b2c{unknown}d body{font-family:sans}");
        assert_eq!(fill("{", &[]), "{");
        assert_eq!(fill("{x", &[("x", "1")]), "{x");
    }

    #[test]
    fn every_template_placeholder_is_filled() {
        let keys = [
            "ear_x",
            "ear_y",
            "ear_z",
            "neck_inertia",
            "beta_theta_n",
            "beta_phi_n",
            "beta_phi_h",
            "gravity",
            "files",
            "body",
            "name",
            "svg",
            "what",
        ];
        let values: Vec<(&str, &str)> = keys.iter().map(|k| (*k, "")).collect();
        for t in [PAGE, FIGURE, TABLE, FILE] {
            let s = fill(t, &values);
            for k in keys {
                assert!(!s.contains(&format!("{{{k}}}")), "{k} in {t}");
            }
        }
    }
}
