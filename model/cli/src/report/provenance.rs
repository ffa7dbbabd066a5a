//! Where a report comes from and what it assumes: the tool's version, the command line, the
//! parameter file's contents (or the built-in thesis data), and the assumptions in force, each
//! taken from the values the run used (`thesis::study`), never retyped.

use std::path::Path;

use thesis::study::{
    Inputs, HEAD_BOBBING_FREQUENCY_HZ, RESPONSE_BAND_HZ, THESIS_MODAL_DAMPING_RATIO,
};
use thesis::units::n_m_to_n_cm;

use super::charts::NORMALISATION_BAND_HZ;
use super::page::escape;
use crate::output::read;
use crate::CliError;

/// What made a report: the command line and the parameter file, if any.
#[derive(Debug, Clone, PartialEq)]
pub struct Provenance {
    /// The command line, one argument per entry, the program first.
    pub command_line: Vec<String>,
    /// The parameter file's path and its contents; `None` for the built-in thesis data.
    pub parameters: Option<(String, String)>,
}

impl Provenance {
    /// The provenance of a run with `command_line` and the parameter file `params` (read here:
    /// [`Provenance::check`] makes sure it is the file the inputs came from).
    pub fn new(command_line: Vec<String>, params: Option<&Path>) -> Result<Self, CliError> {
        let parameters = match params {
            None => None,
            Some(p) => Some((p.display().to_string(), read(p, "parameter file")?)),
        };
        Ok(Provenance {
            command_line,
            parameters,
        })
    }

    /// Fails when the recorded parameter file does not give `inp` (it changed after the run
    /// read it), so the page never shows a file other than the one its numbers came from.
    pub fn check(&self, inp: &Inputs) -> Result<(), CliError> {
        let recorded = match &self.parameters {
            None => Inputs::default(),
            Some((path, text)) => crate::config::parse(text)
                .map_err(|e| CliError::context(format!("parameter file `{path}`"), e))?,
        };
        if &recorded == inp {
            Ok(())
        } else {
            Err(CliError::msg(
                "the parameter file changed while the report was being written; run it again",
            ))
        }
    }

    /// The command line as one line a POSIX shell reads back into the same arguments.
    pub fn shell_line(&self) -> String {
        self.command_line
            .iter()
            .map(|a| shell_quote(a))
            .collect::<Vec<_>>()
            .join(" ")
    }

    /// The page's provenance section (HTML).
    pub fn html(&self) -> String {
        let line = if self.command_line.is_empty() {
            "(not recorded: the report was written through the library)".to_string()
        } else {
            escape(&self.shell_line())
        };
        let parameters = match &self.parameters {
            None => "<p>Parameters: built-in thesis data (Tables 5 and 6 as printed, the \
                     default assumptions below); no parameter file.</p>"
                .to_string(),
            Some((path, text)) => format!(
                "<p>Parameter file <code>{}</code>, as read:</p><pre class=\"parameters\">{}</pre>",
                escape(path),
                escape(text)
            ),
        };
        format!(
            "<p>Written by headneck {} with the command line:</p><pre class=\"command\">{line}</pre>{parameters}",
            env!("CARGO_PKG_VERSION")
        )
    }
}

/// `s` quoted for a POSIX shell when it has anything but safe characters.
fn shell_quote(s: &str) -> String {
    let safe = |c: char| c.is_ascii_alphanumeric() || "-_./=:,+@%".contains(c);
    if !s.is_empty() && s.chars().all(safe) {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', "'\\''"))
    }
}

/// The assumptions in force, as an HTML table: what the thesis leaves open (the run's
/// [`thesis::case::Assumptions`]) and the study's shared choices (`thesis::study::constants`).
pub fn assumptions_html(inp: &Inputs) -> String {
    let a = &inp.assumptions;
    let [x, y, z] = a.ear_canal_cm;
    let spring = |v: f64| (n_m_to_n_cm(v).to_string(), "N*cm/rad");
    let rows = [
        (
            "ear-canal reference point of Table 6",
            (format!("({x}, {y}, {z})"), "cm"),
            "in Table 5's frame, from the C7-T1 junction; the thesis does not give it",
        ),
        (
            "neck inertia",
            if a.neck_inertia {
                ("Table 5's neck inertias".to_string(), "")
            } else {
                ("zero, as in the thesis".to_string(), "")
            },
            "the thesis set the neck's inertia to zero (Section II)",
        ),
        (
            "neck flexion spring beta_thetaN",
            spring(a.beta_theta_n),
            "the thesis gives none",
        ),
        (
            "neck axial-rotation spring beta_phiN",
            spring(a.beta_phi_n),
            "the thesis gives none",
        ),
        (
            "head axial-rotation spring beta_phiH",
            spring(a.beta_phi_h),
            "the thesis gives none",
        ),
        ("gravity g", (a.gravity.to_string(), "m/s^2"), ""),
        (
            "modal damping ratio",
            (THESIS_MODAL_DAMPING_RATIO.to_string(), ""),
            "of every mode of the frequency responses: the thesis's recommended value",
        ),
        (
            "head-bobbing frequency",
            (HEAD_BOBBING_FREQUENCY_HZ.to_string(), "Hz"),
            "beta_thetaH is chosen to put the head-bobbing mode here (Section IV's peak near 5 Hz)",
        ),
        (
            "frequency band of the responses",
            (
                format!("{} to {}", RESPONSE_BAND_HZ.0, RESPONSE_BAND_HZ.1),
                "Hz",
            ),
            "up to ONEEQ.FOR's FMAX",
        ),
        (
            "normalisation band of the sagittal plots",
            (
                format!("{} to {}", NORMALISATION_BAND_HZ.0, NORMALISATION_BAND_HZ.1),
                "Hz",
            ),
            "each normalised curve is divided by its largest magnitude in this band",
        ),
    ];
    let mut s = String::from(
        "<table class=\"assumptions\"><thead><tr><th>assumption</th><th>value</th><th>unit</th><th>why</th></tr></thead><tbody>",
    );
    for (what, (value, unit), why) in rows {
        // A cell is never empty: "-" for a dimensionless value or an absent note.
        let or_dash = |s: &str| {
            if s.is_empty() {
                "-".to_string()
            } else {
                escape(s)
            }
        };
        s.push_str(&format!(
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(what),
            escape(&value),
            or_dash(unit),
            or_dash(why)
        ));
    }
    s.push_str("</tbody></table>");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_command_line_is_quoted_so_a_shell_reads_it_back() {
        let p = Provenance {
            command_line: [
                "headneck",
                "--params",
                "my file.toml",
                "report",
                "--out",
                "it's",
            ]
            .map(String::from)
            .to_vec(),
            parameters: None,
        };
        assert_eq!(
            p.shell_line(),
            "headneck --params 'my file.toml' report --out 'it'\\''s'"
        );
        assert!(p.html().contains("built-in thesis data"));
    }

    #[test]
    fn a_parameter_file_is_shown_escaped_and_checked_against_the_inputs() {
        let text = "# <b>\n[assumptions]\n";
        let p = Provenance {
            command_line: vec!["headneck".into()],
            parameters: Some(("p.toml".into(), text.into())),
        };
        let html = p.html();
        assert!(html.contains("# &lt;b&gt;"), "{html}");
        let parsed = crate::config::parse(text).unwrap();
        assert!(p.check(&parsed).is_ok());
        let mut other = parsed.clone();
        other.assumptions.gravity += 1.0;
        assert!(p.check(&other).is_err());
    }

    #[test]
    fn the_assumptions_come_from_the_inputs() {
        let mut inp = Inputs::default();
        inp.assumptions.beta_theta_n = 12.5;
        let html = assumptions_html(&inp);
        assert!(html.contains("<td>1250</td><td>N*cm/rad</td>"), "{html}");
        assert!(html.contains(&format!("{THESIS_MODAL_DAMPING_RATIO}")));
    }
}
