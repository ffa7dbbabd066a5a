//! A mistake in a model file, located in the file and rendered as rustc renders the macro's
//! compile errors (the expected outputs in `tests/compile-fail/ui/*.stderr`):
//!
//! ```text
//! error: `t` is reserved for time
//!  --> ui/several-errors.rs:6:25
//!   |
//! 6 |         parameters { m, t }
//!   |                         ^
//! ```
//!
//! A span over several lines is drawn as rustc draws one (`/` or `_^` at its start, `|` down
//! the left, `|_^` under its end; the middle of a long span elided with `...`).

use std::fmt;

/// One error, with where it is.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Diagnostic {
    /// What is wrong.
    pub message: String,
    /// The file, as given to the loader.
    pub path: String,
    /// The line where the offending text starts, 1-based.
    pub line: usize,
    /// Its column, 1-based, in characters.
    pub column: usize,
    /// The offending text's width in characters on `line` (to the line's end when it goes
    /// on); 0 for a position, drawn as one caret.
    pub width: usize,
    /// The text of `line`.
    pub source_line: String,
    /// The line where the offending text ends (`line` when it fits on one).
    pub end_line: usize,
    /// The column just after its last character on `end_line`, 1-based.
    pub end_column: usize,
    /// The lines `line..=end_line`.
    pub source_lines: Vec<String>,
}

/// Every error of one load, in the order found (independent mistakes are reported together).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Diagnostics {
    /// The errors.
    pub items: Vec<Diagnostic>,
}

impl Diagnostic {
    /// The diagnostic of `message` at the span from (`line`, `column`) to (`end_line`,
    /// `end_column`) (1-based; the end exclusive) of the file `text` at `path`.
    pub fn at(
        message: String,
        path: &str,
        text: &str,
        (line, column): (usize, usize),
        (end_line, end_column): (usize, usize),
    ) -> Diagnostic {
        let lines: Vec<&str> = text.split('\n').collect();
        let get = |l: usize| {
            lines
                .get(l.wrapping_sub(1))
                .map(|s| s.strip_suffix('\r').unwrap_or(s).to_string())
                .unwrap_or_default()
        };
        let (end_line, end_column) = if (end_line, end_column) < (line, column) {
            (line, column)
        } else {
            (end_line, end_column)
        };
        let source_line = get(line);
        let width = if end_line == line {
            end_column - column
        } else {
            (source_line.chars().count() + 1).saturating_sub(column)
        };
        Diagnostic {
            message,
            path: path.to_string(),
            line,
            column,
            width,
            source_line,
            end_line,
            end_column,
            source_lines: (line..=end_line).map(get).collect(),
        }
    }
}

/// The display column of character `column` (0-based) of `line`: tabs are drawn as four
/// spaces, as rustc draws them.
fn display_column(line: &str, column: usize) -> usize {
    line.chars()
        .take(column)
        .map(|c| if c == '\t' { 4 } else { 1 })
        .sum::<usize>()
        + column.saturating_sub(line.chars().count())
}

fn display_line(line: &str) -> String {
    line.replace('\t', "    ")
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let digits = self.end_line.to_string().len();
        let pad = " ".repeat(digits);
        let mut out: Vec<String> = vec![
            format!("error: {}", self.message),
            format!("{pad}--> {}:{}:{}", self.path, self.line, self.column),
            format!("{pad} |"),
        ];
        let column0 = self.column.saturating_sub(1);
        if self.end_line == self.line {
            let start = display_column(&self.source_line, column0);
            let end = display_column(&self.source_line, column0 + self.width);
            out.push(format!(
                "{:>digits$} | {}",
                self.line,
                display_line(&self.source_line)
            ));
            out.push(format!(
                "{pad} | {}{}",
                " ".repeat(start),
                "^".repeat((end - start).max(1))
            ));
        } else {
            let source = |l: usize| {
                display_line(
                    self.source_lines
                        .get(l - self.line)
                        .map(String::as_str)
                        .unwrap_or(""),
                )
            };
            let first = &self.source_line;
            let from_line_start = first.chars().take(column0).all(char::is_whitespace);
            if from_line_start {
                out.push(format!("{:>digits$} | / {}", self.line, source(self.line)));
            } else {
                out.push(format!("{:>digits$} |   {}", self.line, source(self.line)));
                out.push(format!(
                    "{pad} |  {}^",
                    "_".repeat(display_column(first, column0) + 1)
                ));
            }
            // rustc shows up to three lines after the start, the line before the end and
            // the end; a gap of one line is shown, a longer one elided
            let middle = (self.line + 4).min(self.end_line);
            let mut shown: Vec<usize> = (self.line + 1..middle).collect();
            if middle < self.end_line - 1 {
                shown.push(self.end_line - 1);
            }
            shown.push(self.end_line);
            let mut previous = self.line;
            for l in shown {
                if l - previous > 2 {
                    out.push(format!("...{}|", " ".repeat(digits)));
                } else if l - previous == 2 {
                    out.push(format!("{:>digits$} | | {}", l - 1, source(l - 1)));
                }
                out.push(format!("{l:>digits$} | | {}", source(l)));
                previous = l;
            }
            let last = self.source_lines.last().map(String::as_str).unwrap_or("");
            let end = display_column(last, self.end_column.saturating_sub(2));
            out.push(format!("{pad} | |{}^", "_".repeat(end + 1)));
        }
        let text: Vec<&str> = out.iter().map(|l| l.trim_end()).collect();
        f.write_str(&text.join("\n"))
    }
}

impl fmt::Display for Diagnostics {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (k, d) in self.items.iter().enumerate() {
            if k > 0 {
                f.write_str("\n\n")?;
            }
            write!(f, "{d}")?;
        }
        Ok(())
    }
}

impl std::error::Error for Diagnostics {}
