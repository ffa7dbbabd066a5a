//! Output of the `headneck` command: aligned text tables on the terminal, and the same rows as
//! CSV or JSON files on request.

use std::fmt::Write as _;

/// A table: a header and rows of cells (already formatted for the terminal), plus the raw
/// values for CSV/JSON.
#[derive(Debug, Clone, Default)]
pub struct Table {
    /// Column names.
    pub header: Vec<String>,
    /// Rows of cells.
    pub rows: Vec<Vec<String>>,
}

impl Table {
    /// A table with these column names.
    pub fn new(header: &[&str]) -> Table {
        Table {
            header: header.iter().map(|s| s.to_string()).collect(),
            rows: Vec::new(),
        }
    }

    /// Appends a row.
    pub fn push(&mut self, row: Vec<String>) {
        self.rows.push(row);
    }

    /// Aligned text (numbers right-aligned).
    pub fn render(&self) -> String {
        let n = self.header.len();
        let mut w: Vec<usize> = self.header.iter().map(|h| h.chars().count()).collect();
        for r in &self.rows {
            for (i, c) in r.iter().enumerate().take(n) {
                w[i] = w[i].max(c.chars().count());
            }
        }
        let mut s = String::new();
        let line = |cells: &[String], s: &mut String| {
            for (i, c) in cells.iter().enumerate().take(n) {
                let numeric = c.parse::<f64>().is_ok();
                if numeric {
                    let _ = write!(s, "{c:>width$}", width = w[i]);
                } else {
                    let _ = write!(s, "{c:<width$}", width = w[i]);
                }
                if i + 1 < n {
                    s.push_str("  ");
                }
            }
            s.push('\n');
        };
        line(&self.header, &mut s);
        let rule: Vec<String> = w.iter().map(|&k| "-".repeat(k)).collect();
        line(&rule, &mut s);
        for r in &self.rows {
            line(r, &mut s);
        }
        s
    }

    /// CSV (cells containing commas or quotes are quoted).
    pub fn csv(&self) -> String {
        let esc = |c: &str| {
            if c.contains([',', '"', '\n']) {
                format!("\"{}\"", c.replace('"', "\"\""))
            } else {
                c.to_string()
            }
        };
        let mut s = String::new();
        let row = |cells: &[String], s: &mut String| {
            let v: Vec<String> = cells.iter().map(|c| esc(c)).collect();
            s.push_str(&v.join(","));
            s.push('\n');
        };
        row(&self.header, &mut s);
        for r in &self.rows {
            row(r, &mut s);
        }
        s
    }

    /// JSON: an array of objects keyed by the header; numeric cells become numbers.
    pub fn json(&self) -> String {
        let rows: Vec<serde_json::Value> = self
            .rows
            .iter()
            .map(|r| {
                let mut m = serde_json::Map::new();
                for (h, c) in self.header.iter().zip(r) {
                    let v = match c.parse::<f64>() {
                        Ok(x) if x.is_finite() => serde_json::json!(x),
                        _ => serde_json::Value::String(c.clone()),
                    };
                    m.insert(h.clone(), v);
                }
                serde_json::Value::Object(m)
            })
            .collect();
        serde_json::to_string_pretty(&rows).unwrap_or_else(|_| "[]".into())
    }
}

/// A number with `decimals` decimals, as used in tables; from 1e6 on in scientific notation
/// with as many decimals in the mantissa (a table cell never holds a 300-digit number).
pub fn num(x: f64, decimals: usize) -> String {
    if !x.is_finite() {
        format!("{x}")
    } else if x.abs() >= 1e6 {
        format!("{x:.decimals$e}")
    } else {
        format!("{x:.decimals$}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_csv_json_and_text() {
        let mut t = Table::new(&["case", "beta"]);
        t.push(vec!["center".into(), "1.5".into()]);
        t.push(vec!["a, b".into(), "2".into()]);
        assert!(t.render().contains("center"));
        assert_eq!(t.csv(), "case,beta\ncenter,1.5\n\"a, b\",2\n");
        let j: serde_json::Value = serde_json::from_str(&t.json()).unwrap();
        assert_eq!(j[0]["beta"], 1.5);
        assert_eq!(num(12.345, 1), "12.3");
        assert_eq!(num(1e300, 2), "1.00e300");
        assert_eq!(num(-2.5e6, 1), "-2.5e6");
    }
}
