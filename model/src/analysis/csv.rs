//! The one reader of numeric CSV input (measured frequency responses, acceleration records,
//! spectra records), with one header rule and errors that name the line.
//!
//! # Format
//!
//! * Byte-order marks (U+FEFF) at the start of a line are dropped, wherever the line is (an
//!   editor may write one after a comment, or concatenated files carry one each); `\n` and
//!   `\r\n` line endings are accepted. A header that still does not match is shown with its
//!   invisible characters escaped (`\u{200b}`), so the "found" text never looks like the
//!   expected one.
//! * Blank lines and comment lines (first non-blank character `#`) are skipped anywhere.
//! * The first other line is the **header**: it names the columns, with their units in the
//!   names where they have any (`time_s`, `acceleration_m_s2`, `frequency_hz`), because CSV
//!   has no other place for units. A header is required: a first line of numbers is an error,
//!   so data are never silently taken for names (or names for data).
//! * Every later line is a data row of exactly as many comma-separated numbers as the header
//!   has names (Rust's `f64` syntax: `1.5`, `-2e-3`; spaces around fields allowed). NaN and
//!   infinities are rejected: no numeric input of this crate can use them.
//! * The delimiter is the comma. A header or row that uses `;` or a tab instead is reported
//!   as such (spreadsheets in many locales write `;`), not as a wrong number of columns.
//!
//! Every error is a [`CsvError`] with the 1-based line number (counting every line, comments
//! and blank ones included, as an editor does), optionally the file it came from
//! ([`CsvError::in_file`]), and the cause ([`std::error::Error::source`] gives the
//! `ParseFloatError` of a field that is not a number).

use std::fmt;
use std::num::ParseFloatError;

/// The columns a reader expects.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Columns<'a> {
    /// The columns' names, in order: what error messages call them, and with `exact` what the
    /// header must say.
    pub names: &'a [&'a str],
    /// Whether the header must name exactly `names` (case-insensitive); otherwise any names,
    /// as many as `names`, are accepted.
    pub exact: bool,
}

impl<'a> Columns<'a> {
    /// A header that must be exactly `names` (case-insensitive, spaces around names allowed).
    pub const fn exact(names: &'a [&'a str]) -> Self {
        Columns { names, exact: true }
    }

    /// A header of any `names.len()` names; `names` describe the columns in messages.
    pub const fn described(names: &'a [&'a str]) -> Self {
        Columns {
            names,
            exact: false,
        }
    }

    /// A header of any names, as many as it has (at least one): for readers that pick their
    /// columns by name ([`NumericTable::column`]). It is `described(&[])`.
    pub const fn any() -> Self {
        Columns {
            names: &[],
            exact: false,
        }
    }

    fn is_any(&self) -> bool {
        !self.exact && self.names.is_empty()
    }
}

/// A numeric table read by [`read_numeric_csv`], stored by column.
#[derive(Debug, Clone, PartialEq)]
pub struct NumericTable {
    /// The header's names as written (trimmed).
    pub header: Vec<String>,
    /// 1-based line of the header.
    pub header_line: usize,
    /// The values, one vector per column, each with one entry per row.
    pub columns: Vec<Vec<f64>>,
    /// 1-based line of each row.
    pub lines: Vec<usize>,
}

impl NumericTable {
    /// Number of data rows.
    pub fn rows(&self) -> usize {
        self.lines.len()
    }

    /// Whether there are no data rows.
    pub fn is_empty(&self) -> bool {
        self.lines.is_empty()
    }

    /// The index of the column `name` (case-insensitive), if the header has it.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.header
            .iter()
            .position(|h| h.eq_ignore_ascii_case(name))
    }

    /// The values of the column `name` (case-insensitive), if the header has it.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.index_of(name).map(|i| self.columns[i].as_slice())
    }
}

/// `text` with its invisible characters (controls, zero-width and format characters such as
/// U+FEFF or U+200B, non-breaking spaces) written as `\u{...}` escapes, for messages that
/// quote a line: two headers that print alike but differ must not look the same.
pub fn visible(text: &str) -> String {
    text.chars()
        .map(|c| {
            let invisible = c.is_control()
                || matches!(c, '\u{00a0}' | '\u{00ad}' | '\u{200b}'..='\u{200f}' | '\u{2028}'..='\u{202f}' | '\u{2060}'..='\u{206f}' | '\u{feff}');
            if invisible {
                format!("\\u{{{:x}}}", c as u32)
            } else {
                c.to_string()
            }
        })
        .collect()
}

/// What is wrong with a CSV text (the line is in [`CsvError`]).
#[derive(Debug, Clone, PartialEq)]
pub enum CsvErrorKind {
    /// No header: the text is empty or holds only blank lines and comments.
    MissingHeader {
        /// The names expected.
        expected: String,
    },
    /// The first line that is not a comment holds numbers, not column names.
    HeaderIsData {
        /// The names expected.
        expected: String,
        /// The line as found.
        found: String,
    },
    /// The header does not name the required columns.
    HeaderMismatch {
        /// The names required.
        expected: String,
        /// The line as found.
        found: String,
    },
    /// The fields are separated by `;` or a tab instead of commas.
    Delimiter {
        /// The delimiter found.
        found: char,
    },
    /// A header or row with the wrong number of fields.
    FieldCount {
        /// Fields expected.
        expected: usize,
        /// The names of the columns expected, comma-separated.
        names: String,
        /// Fields found.
        found: usize,
    },
    /// A field that is not a number.
    NotANumber {
        /// 0-based column index.
        column: usize,
        /// The column's name in the header.
        name: String,
        /// The field as found.
        field: String,
        /// Why `f64` parsing failed.
        source: ParseFloatError,
    },
    /// A field that is NaN or infinite.
    NonFinite {
        /// 0-based column index.
        column: usize,
        /// The column's name in the header.
        name: String,
        /// The value read.
        value: f64,
    },
}

/// Why a CSV text could not be read: the line, the file if known and the problem.
#[derive(Debug, Clone, PartialEq)]
pub struct CsvError {
    /// The file (or other description of the input), when the caller knows it.
    pub file: Option<String>,
    /// 1-based line; for [`CsvErrorKind::MissingHeader`] the number of lines read.
    pub line: usize,
    /// What is wrong.
    pub kind: CsvErrorKind,
}

impl CsvError {
    fn new(line: usize, kind: CsvErrorKind) -> Self {
        CsvError {
            file: None,
            line,
            kind,
        }
    }

    /// The same error, said to come from `file` (a path or a description such as
    /// "acceleration record"), which its message then starts with.
    pub fn in_file(self, file: impl Into<String>) -> Self {
        CsvError {
            file: Some(file.into()),
            ..self
        }
    }
}

impl fmt::Display for CsvErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CsvErrorKind::MissingHeader { expected } => write!(
                f,
                "no header line (expected one naming the columns `{expected}`); the text is \
                 empty or only comments"
            ),
            CsvErrorKind::HeaderIsData { expected, found } => write!(
                f,
                "expected a header line naming the columns `{expected}`, found the numbers \
                 `{}`",
                visible(found)
            ),
            CsvErrorKind::HeaderMismatch { expected, found } => {
                write!(
                    f,
                    "expected the header `{expected}`, found `{}`",
                    visible(found)
                )
            }
            CsvErrorKind::Delimiter { found } => {
                let name = if *found == ';' { "semicolons" } else { "tabs" };
                write!(
                    f,
                    "the fields are separated by {name}; this reader needs commas (`,`) \
                     with `.` as the decimal point"
                )
            }
            CsvErrorKind::FieldCount {
                expected,
                names,
                found,
            } => write!(f, "expected {expected} columns ({names}), found {found}"),
            CsvErrorKind::NotANumber { name, field, .. } if field.is_empty() => {
                write!(f, "column `{name}` is empty")
            }
            CsvErrorKind::NotANumber { name, field, .. } => {
                write!(f, "column `{name}`: `{field}` is not a number")
            }
            CsvErrorKind::NonFinite { name, value, .. } => {
                write!(f, "column `{name}`: {value} is not finite")
            }
        }
    }
}

impl fmt::Display for CsvError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(file) = &self.file {
            write!(f, "{file}: ")?;
        }
        match self.kind {
            CsvErrorKind::MissingHeader { .. } => write!(f, "{}", self.kind),
            _ => write!(f, "line {}: {}", self.line, self.kind),
        }
    }
}

impl std::error::Error for CsvError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match &self.kind {
            CsvErrorKind::NotANumber { source, .. } => Some(source),
            _ => None,
        }
    }
}

/// Reads a numeric table in the format of the module documentation, with the columns
/// `columns`. The table may have no data rows; the caller checks how many it needs.
pub fn read_numeric_csv(text: &str, columns: &Columns) -> Result<NumericTable, CsvError> {
    let mut lines = content_lines(text);
    let Some((header_line, header)) = lines.next() else {
        let kind = CsvErrorKind::MissingHeader {
            expected: columns.names.join(","),
        };
        return Err(CsvError::new(text.lines().count(), kind));
    };
    let header = read_header(header_line, header, columns)?;
    let mut table = NumericTable {
        columns: vec![Vec::new(); header.len()],
        header,
        header_line,
        lines: Vec::new(),
    };
    for (line, content) in lines {
        let row = read_row(line, content, &table.header, columns)?;
        for (column, value) in table.columns.iter_mut().zip(row) {
            column.push(value);
        }
        table.lines.push(line);
    }
    Ok(table)
}

/// The lines that are neither blank nor comments, trimmed, with their 1-based numbers.
fn content_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.lines()
        .enumerate()
        .map(|(i, raw)| {
            let content = raw.trim().trim_start_matches('\u{feff}').trim();
            (i + 1, content)
        })
        .filter(|(_, c)| !c.is_empty() && !c.starts_with('#'))
}

/// `;` or tab when a line does not split into `expected > 1` comma-separated fields but holds
/// one of those (a decimal comma between semicolons included).
fn wrong_delimiter(content: &str, expected: usize) -> Option<char> {
    if expected < 2 || content.split(',').count() == expected {
        return None;
    }
    [';', '\t'].into_iter().find(|d| content.contains(*d))
}

/// [`wrong_delimiter`] for a header of unknown width: a single field holding `;` or a tab.
fn wrong_delimiter_any(content: &str) -> Option<char> {
    if content.contains(',') {
        return None;
    }
    [';', '\t'].into_iter().find(|d| content.contains(*d))
}

fn split(content: &str) -> Vec<&str> {
    content.split(',').map(str::trim).collect()
}

/// Checks the header line against `columns` and returns its names.
fn read_header(line: usize, content: &str, columns: &Columns) -> Result<Vec<String>, CsvError> {
    let expected = columns.names.join(",");
    let delimiter = if columns.is_any() {
        wrong_delimiter_any(content)
    } else {
        wrong_delimiter(content, columns.names.len())
    };
    if let Some(found) = delimiter {
        return Err(CsvError::new(line, CsvErrorKind::Delimiter { found }));
    }
    let names = split(content);
    // A first row of numbers means the header is missing (its first field decides, so that a
    // malformed number still reads as data, not as a strange column name).
    if names.first().is_some_and(|n| n.parse::<f64>().is_ok()) {
        let found = content.to_string();
        return Err(CsvError::new(
            line,
            CsvErrorKind::HeaderIsData { expected, found },
        ));
    }
    if columns.exact {
        let lower: Vec<String> = names.iter().map(|n| n.to_ascii_lowercase()).collect();
        if lower != columns.names {
            let found = content.to_string();
            return Err(CsvError::new(
                line,
                CsvErrorKind::HeaderMismatch { expected, found },
            ));
        }
    } else if columns.is_any() {
        if let Some(empty) = names.iter().position(|n| n.is_empty()) {
            let kind = CsvErrorKind::HeaderMismatch {
                expected: format!("a name for every column (column {} has none)", empty + 1),
                found: content.to_string(),
            };
            return Err(CsvError::new(line, kind));
        }
    } else if names.len() != columns.names.len() {
        let kind = CsvErrorKind::FieldCount {
            expected: columns.names.len(),
            names: columns.names.join(", "),
            found: names.len(),
        };
        return Err(CsvError::new(line, kind));
    }
    Ok(names.into_iter().map(String::from).collect())
}

/// Reads one data row of `header.len()` finite numbers.
fn read_row(
    line: usize,
    content: &str,
    header: &[String],
    columns: &Columns,
) -> Result<Vec<f64>, CsvError> {
    let fields = split(content);
    if fields.len() != header.len() {
        let kind = match wrong_delimiter(content, header.len()) {
            Some(found) => CsvErrorKind::Delimiter { found },
            None => CsvErrorKind::FieldCount {
                expected: header.len(),
                names: if columns.is_any() {
                    header.join(", ")
                } else {
                    columns.names.join(", ")
                },
                found: fields.len(),
            },
        };
        return Err(CsvError::new(line, kind));
    }
    fields
        .iter()
        .enumerate()
        .map(|(column, field)| read_number(line, column, &header[column], field))
        .collect()
}

fn read_number(line: usize, column: usize, name: &str, field: &str) -> Result<f64, CsvError> {
    let name = name.to_string();
    match field.parse::<f64>() {
        Ok(value) if value.is_finite() => Ok(value),
        Ok(value) => Err(CsvError::new(
            line,
            CsvErrorKind::NonFinite {
                column,
                name,
                value,
            },
        )),
        Err(source) => Err(CsvError::new(
            line,
            CsvErrorKind::NotANumber {
                column,
                name,
                field: field.to_string(),
                source,
            },
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::error::Error;

    const TA: Columns = Columns::described(&["time", "acceleration"]);

    fn kind(text: &str, columns: &Columns) -> (usize, CsvErrorKind) {
        let e = read_numeric_csv(text, columns).unwrap_err();
        (e.line, e.kind)
    }

    #[test]
    fn reads_bom_crlf_comments_blank_lines_and_spaces() {
        let text = "\u{feff}# made by hand\r\n\r\n time_s , acceleration_m_s2\r\n0, 1.5\r\n  \
                    # mid comment\n1e-1,-2E-3\n\n0.25 ,-0\n";
        let t = read_numeric_csv(text, &TA).unwrap();
        assert_eq!(t.header, ["time_s", "acceleration_m_s2"]);
        assert_eq!(t.header_line, 3);
        assert_eq!(t.columns, [vec![0.0, 0.1, 0.25], vec![1.5, -2e-3, 0.0]]);
        assert_eq!(t.lines, [4, 6, 8]);
        assert_eq!(t.rows(), 3);
        // A header alone is an empty table.
        assert!(read_numeric_csv("t,a\n", &TA).unwrap().is_empty());
    }

    #[test]
    fn exact_headers_are_case_insensitive_and_must_match() {
        let c = Columns::exact(&["frequency_hz", "real", "imag"]);
        assert!(read_numeric_csv("Frequency_Hz, REAL ,imag\n1,2,3\n", &c).is_ok());
        let (line, k) = kind("# c\nf,re,im\n1,2,3\n", &c);
        assert_eq!(line, 2);
        assert!(matches!(k, CsvErrorKind::HeaderMismatch { ref found, .. } if found == "f,re,im"));
    }

    #[test]
    fn the_header_is_required() {
        let e = read_numeric_csv("# only\n\n# comments\n", &TA).unwrap_err();
        assert_eq!(e.line, 3);
        assert!(matches!(e.kind, CsvErrorKind::MissingHeader { .. }));
        assert!(e.to_string().contains("`time,acceleration`"), "{e}");
        assert_eq!(read_numeric_csv("", &TA).unwrap_err().line, 0);
        let e = read_numeric_csv("\n0,1\n0.1,2\n", &TA).unwrap_err();
        assert_eq!(e.line, 2);
        assert!(matches!(e.kind, CsvErrorKind::HeaderIsData { .. }));
        assert!(
            e.to_string().starts_with("line 2: expected a header"),
            "{e}"
        );
    }

    #[test]
    fn byte_order_marks_anywhere_at_a_line_start_are_dropped_and_invisibles_shown() {
        let c = Columns::exact(&["frequency_hz", "real", "imag"]);
        for text in [
            "\u{feff}\u{feff}frequency_hz,real,imag\n1,2,3\n",
            "# comment\n\u{feff}frequency_hz,real,imag\n1,2,3\n",
        ] {
            assert_eq!(read_numeric_csv(text, &c).unwrap().rows(), 1, "{text:?}");
        }
        let e = read_numeric_csv("\u{200b}frequency_hz,real,imag\n1,2,3\n", &c).unwrap_err();
        assert!(
            e.to_string()
                .contains("found `\\u{200b}frequency_hz,real,imag`"),
            "{e}"
        );
    }

    #[test]
    fn any_header_is_read_by_name() {
        let t = read_numeric_csv("time_s, X ,y\n0,1,2\n0.1,3,4\n", &Columns::any()).unwrap();
        assert_eq!(t.column("x"), Some(&[1.0, 3.0][..]));
        assert_eq!(t.index_of("Y"), Some(2));
        assert!(t.column("z").is_none());
        let e = read_numeric_csv("t;x;y\n", &Columns::any()).unwrap_err();
        assert_eq!(e.kind, CsvErrorKind::Delimiter { found: ';' });
        let e = read_numeric_csv("t,x\n0,1,2\n", &Columns::any()).unwrap_err();
        assert!(
            e.to_string().contains("expected 2 columns (t, x), found 3"),
            "{e}"
        );
        assert!(read_numeric_csv("t,,y\n", &Columns::any()).is_err());
    }

    #[test]
    fn semicolons_and_tabs_are_named() {
        let e = read_numeric_csv("time;acceleration\n0;1\n", &TA).unwrap_err();
        assert_eq!(
            (e.line, &e.kind),
            (1, &CsvErrorKind::Delimiter { found: ';' })
        );
        assert!(e.to_string().contains("semicolons"), "{e}");
        let e = read_numeric_csv("t,a\n0\t1\n", &TA).unwrap_err();
        assert_eq!(
            (e.line, &e.kind),
            (2, &CsvErrorKind::Delimiter { found: '\t' })
        );
        assert!(e
            .to_string()
            .contains("line 2: the fields are separated by tabs"));
        // A decimal comma between semicolons still names the semicolon.
        let (line, k) = kind("t,a\n0,5;1,5\n", &TA);
        assert_eq!((line, k), (2, CsvErrorKind::Delimiter { found: ';' }));
        // Commas win: a stray semicolon in a well-formed row is just a bad number.
        let (line, k) = kind("t,a\n0,1;\n", &TA);
        assert_eq!(line, 2);
        assert!(
            matches!(k, CsvErrorKind::NotANumber { column: 1, .. }),
            "{k:?}"
        );
    }

    #[test]
    fn row_errors_name_the_line_the_column_and_the_problem() {
        let e = read_numeric_csv("t,a\n0,0\n# c\n0.1,zero\n", &TA).unwrap_err();
        assert_eq!(e.to_string(), "line 4: column `a`: `zero` is not a number");
        let cause = e.source().expect("the parse error");
        assert_eq!(cause.to_string(), "invalid float literal");
        let e = e.in_file("rec.csv");
        assert_eq!(e.file.as_deref(), Some("rec.csv"));
        assert!(e.to_string().starts_with("rec.csv: line 4: "), "{e}");
        let e = read_numeric_csv("t,a\n0,0,1\n", &TA).unwrap_err();
        assert_eq!(
            e.to_string(),
            "line 2: expected 2 columns (time, acceleration), found 3"
        );
        assert!(e.source().is_none());
        let e = read_numeric_csv("t,a\n0,\n", &TA).unwrap_err();
        assert_eq!(e.to_string(), "line 2: column `a` is empty");
        let (line, k) = kind("t,a\n0,1\n1,NaN\n", &TA);
        assert_eq!(line, 3);
        assert!(
            matches!(k, CsvErrorKind::NonFinite { column: 1, .. }),
            "{k:?}"
        );
        let (line, k) = kind("t,a\n-inf,1\n", &TA);
        assert_eq!(line, 2);
        assert!(
            matches!(k, CsvErrorKind::NonFinite { column: 0, .. }),
            "{k:?}"
        );
        // A described header must still have the right number of names.
        let (line, k) = kind("t\n0\n", &TA);
        assert_eq!(line, 1);
        assert!(matches!(
            k,
            CsvErrorKind::FieldCount {
                expected: 2,
                found: 1,
                ..
            }
        ));
    }
}
