//! A report is built whole in a staging directory beside its target and then renamed into
//! place, so a failed or concurrent run never leaves a directory that mixes files of two runs
//! (an old `index.html` beside new plots, or no index at all).
//!
//! What happens to an existing target: an empty directory or an earlier report (it holds the
//! [`MARKER`] file every report writes) is replaced whole; any other non-empty directory is
//! refused unless `--force` is given, because replacing it would delete files headneck did not
//! write.

use std::path::{Path, PathBuf};

use crate::CliError;

/// The file every report directory holds, naming the tool that wrote it.
pub const MARKER: &str = ".headneck-report";

/// A staging directory that becomes the report directory on [`Staging::commit`], and is
/// removed if dropped before.
#[derive(Debug)]
pub struct Staging {
    target: PathBuf,
    dir: PathBuf,
    committed: bool,
}

impl Staging {
    /// Checks `target` (see the module documentation) and creates the staging directory
    /// beside it (same parent, so the final rename stays on one file system).
    pub fn new(target: &Path, force: bool) -> Result<Staging, CliError> {
        check_target(target, force)?;
        let name = target
            .file_name()
            .ok_or_else(|| {
                CliError::msg(format!(
                    "`{}` does not name a directory to write the report to",
                    target.display()
                ))
            })?
            .to_string_lossy()
            .into_owned();
        let parent = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        let dir = parent.join(format!(".{name}.partial-{}", std::process::id()));
        let cannot = |e: std::io::Error| {
            CliError::context(
                format!("cannot create the output directory `{}`", target.display()),
                e,
            )
        };
        std::fs::create_dir_all(&parent).map_err(cannot)?;
        if dir.exists() {
            std::fs::remove_dir_all(&dir).map_err(cannot)?;
        }
        std::fs::create_dir(&dir).map_err(cannot)?;
        std::fs::write(dir.join(MARKER), "written by headneck report\n").map_err(cannot)?;
        Ok(Staging {
            target: target.to_path_buf(),
            dir,
            committed: false,
        })
    }

    /// Where the report's files are written until [`Staging::commit`].
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Moves the staged report into place, replacing the target whole. Concurrent runs each
    /// stage their own directory; the last to commit wins and the directory is always one
    /// run's complete report.
    pub fn commit(mut self) -> Result<(), CliError> {
        let failed = |e: std::io::Error| {
            CliError::context(
                format!("cannot move the report into `{}`", self.target.display()),
                e,
            )
        };
        let old = self.dir.with_extension("replaced");
        for _ in 0..100 {
            match std::fs::rename(&self.target, &old) {
                Ok(()) => {}
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
                Err(e) => return Err(failed(e)),
            }
            match std::fs::rename(&self.dir, &self.target) {
                Ok(()) => {
                    self.committed = true;
                    if old.exists() {
                        std::fs::remove_dir_all(&old).map_err(failed)?;
                    }
                    return Ok(());
                }
                // Another run put its report in place between our two renames: move it
                // aside too and try again.
                Err(_) if self.target.exists() => {
                    if old.exists() {
                        std::fs::remove_dir_all(&old).map_err(failed)?;
                    }
                }
                Err(e) => return Err(failed(e)),
            }
        }
        Err(CliError::msg(format!(
            "cannot move the report into `{}`: other runs keep replacing it",
            self.target.display()
        )))
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.dir);
        }
    }
}

/// Refuses a non-empty target that is not an earlier report, unless `force`.
fn check_target(target: &Path, force: bool) -> Result<(), CliError> {
    if !target.exists() || force {
        return Ok(());
    }
    if !target.is_dir() {
        return Err(CliError::msg(format!(
            "cannot create the output directory `{}`: it is a file",
            target.display()
        )));
    }
    let mut entries = std::fs::read_dir(target)
        .map_err(|e| CliError::context(format!("cannot read `{}`", target.display()), e))?;
    let empty = entries.next().is_none();
    if empty || target.join(MARKER).is_file() {
        Ok(())
    } else {
        Err(CliError::msg(format!(
            "`{}` exists and is not a headneck report: refusing to replace it (give --force to \
             replace it whole, or choose another --out)",
            target.display()
        )))
    }
}
