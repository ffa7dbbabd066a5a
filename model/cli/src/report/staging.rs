//! A report is built whole in a staging directory beside its target and then renamed into
//! place, so a failed or concurrent run never leaves a directory that mixes files of two runs
//! (an old `index.html` beside new plots, or no index at all).
//!
//! What happens to an existing target: an empty directory or an earlier report (it holds the
//! [`MARKER`] file every report writes) is replaced whole; any other non-empty directory is
//! refused unless `--force` is given, because replacing it would delete files headneck did not
//! write.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use crate::CliError;

/// The file every report directory holds, naming the tool that wrote it.
pub const MARKER: &str = ".headneck-report";

/// A staging directory that becomes the report directory on [`Staging::commit`], and is
/// removed if dropped before.
#[derive(Debug)]
pub struct Staging {
    target: PathBuf,
    dir: PathBuf,
    aside: PathBuf,
    force: bool,
    committed: bool,
}

/// Distinguishes the staging directories of one process (two reports at once in one program).
static SEQUENCE: AtomicUsize = AtomicUsize::new(0);

impl Staging {
    /// Checks `target` (see the module documentation) and creates the staging directory
    /// beside it (same parent, so the final rename stays on one file system). Its name is new
    /// to this run (process id and a sequence number); an existing directory of that name is
    /// never reused or deleted.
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
        let cannot = |e: std::io::Error| {
            CliError::context(
                format!("cannot create the output directory `{}`", target.display()),
                e,
            )
        };
        std::fs::create_dir_all(&parent).map_err(cannot)?;
        let (dir, tag) = loop {
            let tag = format!(
                "{}-{}",
                std::process::id(),
                SEQUENCE.fetch_add(1, Ordering::Relaxed)
            );
            let dir = parent.join(format!(".{name}.partial-{tag}"));
            match std::fs::create_dir(&dir) {
                Ok(()) => break (dir, tag),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
                Err(e) => return Err(cannot(e)),
            }
        };
        let aside = parent.join(format!(".{name}.replaced-{tag}"));
        let staging = Staging {
            target: target.to_path_buf(),
            dir,
            aside,
            force,
            committed: false,
        };
        std::fs::write(staging.dir.join(MARKER), "written by headneck report\n").map_err(cannot)?;
        Ok(staging)
    }

    /// Where the report's files are written until [`Staging::commit`].
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Moves the staged report into place, replacing the target whole. The target is checked
    /// again once it is moved aside (it may have changed while the report was computed) and
    /// put back if it may not be replaced or the move fails. Concurrent runs each stage their
    /// own directory; the last to commit wins and the directory is always one run's complete
    /// report.
    pub fn commit(mut self) -> Result<(), CliError> {
        let failed = |e: std::io::Error| {
            CliError::context(
                format!("cannot move the report into `{}`", self.target.display()),
                e,
            )
        };
        for _ in 0..100 {
            let moved = match std::fs::rename(&self.target, &self.aside) {
                Ok(()) => true,
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => false,
                Err(e) => return Err(failed(e)),
            };
            if moved && check_target(&self.aside, self.force).is_err() {
                let _ = std::fs::rename(&self.aside, &self.target);
                return Err(CliError::msg(format!(
                    "`{}` changed while the report was computed and is no longer empty or an \
                     earlier report: left as it is (give --force to replace it whole)",
                    self.target.display()
                )));
            }
            match std::fs::rename(&self.dir, &self.target) {
                Ok(()) => {
                    self.committed = true;
                    if moved {
                        remove_replaced(&self.aside);
                    }
                    return Ok(());
                }
                // Another run put its report in place between our two renames: what we moved
                // aside is replaced anyway; move theirs aside too and try again.
                Err(_) if self.target.exists() => {
                    if moved {
                        remove_replaced(&self.aside);
                    }
                }
                Err(e) => {
                    if moved {
                        let _ = std::fs::rename(&self.aside, &self.target);
                    }
                    return Err(failed(e));
                }
            }
        }
        Err(CliError::msg(format!(
            "cannot move the report into `{}`: other runs keep replacing it",
            self.target.display()
        )))
    }
}

/// Deletes what a committed report replaced. The report is in place by then, so a failure is
/// a warning, not a failed run.
fn remove_replaced(p: &Path) {
    let removed = if p.is_dir() {
        std::fs::remove_dir_all(p)
    } else {
        std::fs::remove_file(p)
    };
    if let Err(e) = removed {
        eprintln!(
            "warning: the report is in place, but what it replaced is left at `{}`: {e}",
            p.display()
        );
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

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d =
            std::env::temp_dir().join(format!("headneck-staging-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn a_target_that_changes_while_the_report_is_made_is_left_alone() {
        let d = scratch("changed");
        let target = d.join("out");
        std::fs::create_dir(&target).unwrap();
        let staging = Staging::new(&target, false).unwrap();
        std::fs::write(staging.dir().join("index.html"), "new").unwrap();
        // Another program writes into the (empty, so accepted) target meanwhile.
        std::fs::write(target.join("run.csv"), "theirs").unwrap();
        let e = staging.commit().unwrap_err().to_string();
        assert!(e.contains("changed while the report was computed"), "{e}");
        assert_eq!(
            std::fs::read_to_string(target.join("run.csv")).unwrap(),
            "theirs"
        );
        let left: Vec<_> = std::fs::read_dir(&d)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(
            left.len(),
            1,
            "no staging or moved-aside directory is left: {left:?}"
        );
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn two_stagings_of_one_target_in_one_process_do_not_collide() {
        let d = scratch("twice");
        let target = d.join("out");
        let a = Staging::new(&target, false).unwrap();
        let b = Staging::new(&target, false).unwrap();
        assert_ne!(a.dir(), b.dir());
        std::fs::write(a.dir().join("index.html"), "a").unwrap();
        std::fs::write(b.dir().join("index.html"), "b").unwrap();
        a.commit().unwrap();
        b.commit().unwrap();
        assert_eq!(
            std::fs::read_to_string(target.join("index.html")).unwrap(),
            "b"
        );
        let left: Vec<_> = std::fs::read_dir(&d)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(left.len(), 1, "{left:?}");
        std::fs::remove_dir_all(&d).unwrap();
    }
}
