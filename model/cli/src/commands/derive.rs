//! `headneck derive FILE`: a model file derived as the macro derives it, and what it
//! generates: the Rust the macro would compile (`--emit rust`, to move from exploring at run
//! time to the compiled path), the straight-line programs (`--emit listing`), or a summary.

use model::dynamic::DynModel;

use crate::args::{DeriveArgs, EmitArg};
use crate::output::write;
use crate::selection::load;
use crate::table::Table;
use crate::CliError;

/// Runs `derive`.
pub fn run(a: &DeriveArgs) -> Result<String, CliError> {
    let m = load(&a.file, a.name.as_deref())?;
    let text = match a.emit {
        EmitArg::Rust => {
            let code = m.rust_code().map_err(CliError::from_source)?;
            format!(
                "// The Rust that `lagrangian! {{ ... }}` generates from {} ({}). Compiled in a\n\
                 // crate that depends on `model`, it is the same model, evaluated by compiled\n\
                 // code instead of the run-time tapes.\n{code}",
                m.origin(),
                m.name()
            )
        }
        EmitArg::Listing => m.listing().map_err(CliError::from_source)?,
        EmitArg::Summary => summary(&m),
    };
    match &a.out {
        None => Ok(text),
        Some(path) => {
            write(path, &text)?;
            Ok(format!("written to {}\n", path.display()))
        }
    }
}

/// The model's name, sizes and declarations.
fn summary(m: &model::loaded::LoadedModel) -> String {
    let d = m.description();
    let mut text = format!(
        "{} (from {}): {} coordinates, {} excitation channels, {} outputs, {} parameters; {}\n",
        m.name(),
        m.origin(),
        m.dof(),
        m.channel_count(),
        m.output_count(),
        m.parameter_count(),
        if d.dissipation {
            "a dissipation function"
        } else {
            "no dissipation function"
        }
    );
    if !d.doc.is_empty() {
        text.push_str(&format!("{}\n", d.doc));
    }
    let mut t = Table::new(&["kind", "name", "unit", "default", "description"]);
    for (c, q0) in d.coordinates.iter().zip(d.operating_point.iter()) {
        t.push(vec![
            "coordinate".into(),
            c.name.to_string(),
            c.unit.to_string(),
            format!("q0 = {q0}"),
            c.doc.to_string(),
        ]);
    }
    for c in d.channels.iter() {
        t.push(vec![
            "channel".into(),
            c.name.to_string(),
            c.unit.to_string(),
            "-".into(),
            c.doc.to_string(),
        ]);
    }
    for o in d.outputs.iter() {
        t.push(vec![
            "output".into(),
            o.name.to_string(),
            o.unit.to_string(),
            "-".into(),
            o.doc.to_string(),
        ]);
    }
    for p in d.parameters.iter() {
        t.push(vec![
            "parameter".into(),
            p.declared.name.to_string(),
            p.declared.unit.to_string(),
            p.default.map_or("required".into(), |v| v.to_string()),
            p.declared.doc.to_string(),
        ]);
    }
    text.push_str(&t.render());
    text.push_str(&format!(
        "mass_matrix_and_rest: {} tape instructions\n",
        m.mass_and_rest_instructions()
    ));
    text
}
