//! Files and the terminal: reading inputs, writing tables as CSV/JSON, progress bars.

use std::path::Path;

use crate::args::OutputArgs;
use crate::table::Table;
use crate::CliError;

/// Reads a text file, naming `what` and the path in the error.
pub fn read(path: &Path, what: &str) -> Result<String, CliError> {
    std::fs::read_to_string(path)
        .map_err(|e| CliError::context(format!("cannot read {what} `{}`", path.display()), e))
}

/// Writes a file, naming it in the error.
pub fn write(path: &Path, text: &str) -> Result<(), CliError> {
    std::fs::write(path, text)
        .map_err(|e| CliError::context(format!("cannot write `{}`", path.display()), e))
}

/// Writes `table` where `out` asks for it and returns its terminal rendering.
pub fn emit(table: &Table, out: &OutputArgs) -> Result<String, CliError> {
    write_files(table, out)?;
    Ok(table.render())
}

/// Writes `table` where `out` asks for it (CSV and/or JSON).
pub fn write_files(table: &Table, out: &OutputArgs) -> Result<(), CliError> {
    if let (Some(c), Some(j)) = (&out.csv, &out.json) {
        if same_file(c, j) {
            return Err(CliError::msg(format!(
                "--csv and --json name the same file `{}`: one would overwrite the other",
                c.display()
            )));
        }
    }
    if let Some(p) = &out.csv {
        write(p, &table.csv())?;
    }
    if let Some(p) = &out.json {
        write(p, &table.json())?;
    }
    Ok(())
}

/// Refuses `--csv`/`--json` naming the command's own input file (`flag` is how it was given):
/// writing the result would destroy the data it was computed from.
pub fn refuse_overwriting_input(
    out: &OutputArgs,
    flag: &str,
    input: Option<&Path>,
) -> Result<(), CliError> {
    let Some(input) = input else {
        return Ok(());
    };
    for (name, path) in [("--csv", &out.csv), ("--json", &out.json)] {
        if let Some(p) = path {
            if same_file(p, input) {
                return Err(CliError::msg(format!(
                    "{name} names the input file `{}` ({flag}): writing the result would \
                     overwrite the data it is computed from; choose another output file",
                    input.display()
                )));
            }
        }
    }
    Ok(())
}

/// A progress bar of `len` steps (a spinner for `None`) on stderr, hidden when quiet or when
/// stderr is not a terminal.
pub fn progress(quiet: bool, len: Option<u64>, msg: &'static str) -> indicatif::ProgressBar {
    use std::io::IsTerminal;
    if quiet || !std::io::stderr().is_terminal() {
        return indicatif::ProgressBar::hidden();
    }
    let pb = match len {
        Some(n) => indicatif::ProgressBar::new(n),
        None => {
            let pb = indicatif::ProgressBar::new_spinner();
            pb.enable_steady_tick(std::time::Duration::from_millis(100));
            pb
        }
    };
    pb.set_message(msg);
    pb
}

/// Whether two paths name one file: the same directory (after resolving links and `..`) and
/// the same file name, whether or not the file exists yet.
fn same_file(a: &Path, b: &Path) -> bool {
    let identity = |p: &Path| {
        let dir = match p.parent() {
            Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
            _ => std::path::PathBuf::from("."),
        };
        Some((dir.canonicalize().ok()?, p.file_name()?.to_owned()))
    };
    // Both exist: one file under two names (a link) has one device and inode.
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        if let (Ok(x), Ok(y)) = (std::fs::metadata(a), std::fs::metadata(b)) {
            if (x.dev(), x.ino()) == (y.dev(), y.ino()) {
                return true;
            }
        }
    }
    match (identity(a), identity(b)) {
        (Some(x), Some(y)) => x == y,
        _ => std::path::absolute(a).ok() == std::path::absolute(b).ok(),
    }
}
