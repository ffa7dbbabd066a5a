//! `headneck linearize`: the linear matrices `M0 dq'' + C0 dq' + K0 dq + B0 a + r0 = 0` of any
//! model at its operating point, each entry with its unit: row `i` is coordinate `i`'s
//! equation, in the unit of its generalized force (N*m for an angle, N for a length); column
//! `j` is per unit of coordinate `j`'s acceleration, rate or displacement (`B0`: per unit of
//! channel `j`'s acceleration). The values are SI as the derivation computes them.

use model::study::Setup;
use thesis::study::{ModelKind, HEAD_BOBBING_FREQUENCY_HZ};

use super::generic::{self, force_unit};
use super::{case_of, spring_of};
use crate::args::LinearizeArgs;
use crate::output::write_files;
use crate::selection::{refuse_case_flags, select, Selected};
use crate::table::Table;
use crate::units::readable;
use crate::{CliError, Run};
use thesis::study::Inputs;

/// Runs `linearize`.
pub fn run(a: &LinearizeArgs, inp: &Inputs, run: &Run) -> Result<String, CliError> {
    match select(&a.case.model, ModelKind::FourDof)? {
        Selected::Thesis(kind) => {
            let case = case_of(&a.case.case)?;
            let props = inp.case_properties(case)?;
            let beta = spring_of(&a.case)?.resolve(&props, kind, &inp.assumptions)?;
            let point = kind.case_point(&props, beta, &inp.assumptions);
            let setup = Setup::new(
                point.model,
                point.parameters,
                model::study::OperatingPoint::Given(point.q0),
            )
            .map_err(|e| CliError::context("the case's parameters", e))?;
            let head = format!(
                "case {}, {} model ({}), beta_thetaH = {} N*cm/rad{}, at the case's geometric \
                 operating point q0 = ({})\n",
                case.name(),
                kind.name(),
                setup.model.name(),
                readable(thesis::units::n_m_to_n_cm(beta)),
                if a.case.beta.is_none() {
                    format!(" (head bobbing at {HEAD_BOBBING_FREQUENCY_HZ} Hz)")
                } else {
                    String::new()
                },
                generic::operating_point(&setup)
            );
            let mut text = head;
            if !setup.is_equilibrium() {
                text.push_str(&format!("note: {}\n", generic::non_equilibrium(&setup)));
            }
            finish(a, &setup, text)
        }
        Selected::Generic(g) => {
            let m = g.model();
            refuse_case_flags(&g.label(), a.case.case.as_deref(), a.case.beta)?;
            let params = generic::parameters(m, run)?;
            let setup = generic::setup(m, &params)?;
            let text = generic::header(&setup, &g.label(), &params);
            finish(a, &setup, text)
        }
    }
}

/// The matrices as text, and the long table into the files.
fn finish(a: &LinearizeArgs, setup: &Setup, mut text: String) -> Result<String, CliError> {
    let t = table(setup);
    write_files(&t, &a.out)?;
    text.push_str(&matrices(setup));
    if a.out.csv.is_some() || a.out.json.is_some() {
        text.push_str("(every entry written with its unit)\n");
    }
    Ok(text)
}

/// Per matrix: its name, what its rows and columns are, and the unit of each entry.
struct Part<'a> {
    name: &'static str,
    what: &'static str,
    rows: usize,
    columns: Vec<String>,
    value: Box<dyn Fn(usize, usize) -> f64 + 'a>,
    unit: Box<dyn Fn(usize, usize) -> String + 'a>,
}

fn parts<'a>(setup: &'a Setup) -> Vec<Part<'a>> {
    let d = setup.model.description();
    let lin = &setup.linearization;
    let coords: Vec<String> = d.coordinates.iter().map(|c| c.name.to_string()).collect();
    let channels: Vec<String> = d.channels.iter().map(|c| c.name.to_string()).collect();
    let force = move |i: usize| force_unit(&d.coordinates[i].unit);
    let per = move |j: usize, derivative: &str| {
        let u = compact(&d.coordinates[j].unit);
        match derivative {
            "" => u,
            d => format!("{u}{d}"),
        }
    };
    let n = d.coordinates.len();
    vec![
        Part {
            name: "M0",
            what: "mass",
            rows: n,
            columns: coords.clone(),
            value: Box::new(move |i, j| lin.m0[(i, j)]),
            unit: Box::new(move |i, j| format!("{} per {}", force(i), per(j, "/s^2"))),
        },
        Part {
            name: "C0",
            what: "damping and gyroscopic",
            rows: n,
            columns: coords.clone(),
            value: Box::new(move |i, j| lin.c0[(i, j)]),
            unit: Box::new(move |i, j| format!("{} per {}", force(i), per(j, "/s"))),
        },
        Part {
            name: "K0",
            what: "stiffness",
            rows: n,
            columns: coords,
            value: Box::new(move |i, j| lin.k0[(i, j)]),
            unit: Box::new(move |i, j| format!("{} per {}", force(i), per(j, ""))),
        },
        Part {
            name: "B0",
            what: "input of the base accelerations",
            rows: n,
            columns: channels,
            value: Box::new(move |i, j| lin.b0[(i, j)]),
            unit: Box::new(move |i, j| {
                format!("{} per {}/s^2", force(i), compact(&d.channels[j].unit))
            }),
        },
        Part {
            name: "r0",
            what: "static residual",
            rows: n,
            columns: vec!["r0".into()],
            value: Box::new(move |i, _| lin.r0[i]),
            unit: Box::new(move |i, _| force(i)),
        },
    ]
}

/// A declared unit without spaces (`kg * m ^ 2` is `kg*m^2`).
fn compact(unit: &str) -> String {
    let u: String = unit.chars().filter(|c| !c.is_whitespace()).collect();
    if u.is_empty() {
        "1".into()
    } else {
        u
    }
}

/// Each matrix as an aligned grid, with its entries' units.
fn matrices(setup: &Setup) -> String {
    let names: Vec<String> = setup
        .model
        .description()
        .coordinates
        .iter()
        .map(|c| c.name.to_string())
        .collect();
    let mut text = String::new();
    for part in parts(setup) {
        let mut units: Vec<String> = Vec::new();
        for i in 0..part.rows {
            for j in 0..part.columns.len() {
                let u = (part.unit)(i, j);
                if !units.contains(&u) {
                    units.push(u);
                }
            }
        }
        let unit_line = if units.len() == 1 {
            format!("in {}", units[0])
        } else {
            format!(
                "row i in the generalized force of coordinate i, per unit of column j: {}",
                units.join(", ")
            )
        };
        text.push_str(&format!("\n{} ({}), {unit_line}:\n", part.name, part.what));
        let mut header = vec![String::new()];
        header.extend(part.columns.iter().cloned());
        let h: Vec<&str> = header.iter().map(String::as_str).collect();
        let mut t = Table::new(&h);
        for (i, row_name) in names.iter().enumerate().take(part.rows) {
            let mut row = vec![row_name.clone()];
            for j in 0..part.columns.len() {
                row.push(format!("{:.6e}", (part.value)(i, j)));
            }
            t.push(row);
        }
        text.push_str(&t.render());
    }
    text
}

/// One row per entry: matrix, row, column, value and its unit.
fn table(setup: &Setup) -> Table {
    let names: Vec<String> = setup
        .model
        .description()
        .coordinates
        .iter()
        .map(|c| c.name.to_string())
        .collect();
    let mut t = Table::new(&["matrix", "row", "column", "value", "unit"]);
    for part in parts(setup) {
        for (i, row_name) in names.iter().enumerate().take(part.rows) {
            for (j, col) in part.columns.iter().enumerate() {
                t.push(vec![
                    part.name.to_string(),
                    row_name.clone(),
                    col.clone(),
                    format!("{:e}", (part.value)(i, j)),
                    (part.unit)(i, j),
                ]);
            }
        }
    }
    t
}
