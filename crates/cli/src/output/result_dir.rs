//! A result directory holds exactly one run (issue #11 §5).
//!
//! Every command that writes a directory (`evaluate --out`, `--plots`,
//! `simulate`, `sweep`, `demo`, `report --plots`) writes it into a hidden
//! staging directory beside the target (`.NAME.partial-PID`) and renames it
//! into place only when every file is written. A failed run (exit 2) removes
//! the staging directory, so nothing of it is left; a finished run never
//! shares a directory with files of an earlier one.
//!
//! Every directory written this way carries a small manifest,
//! [`MANIFEST`], naming the command, the derail version and the files. A
//! target that already exists is:
//! * missing or an empty directory: written;
//! * a derail result directory (it has the manifest): replaced as a whole,
//!   and stderr says so;
//! * anything else (a file, or a directory with other files): refused
//!   before any work is done, so no user file is ever deleted.

use anyhow::{Context, Result, bail};
use std::fs;
use std::path::{Path, PathBuf};

/// The manifest file that marks a derail result directory.
pub const MANIFEST: &str = ".derail-result.json";

/// What the target held before this run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Previous {
    /// Missing or empty.
    Nothing,
    /// An earlier derail result, replaced as a whole.
    Result,
}

/// A directory being written; dropped without [`Staged::commit`], it is
/// removed with everything in it.
#[derive(Debug)]
pub struct Staged {
    target: PathBuf,
    staging: PathBuf,
    command: &'static str,
    previous: Previous,
    /// Parent directories this run created (removed again on failure).
    created: Vec<PathBuf>,
    done: bool,
}

/// Checks that `target` may receive a result (see the module docs).
pub fn check_target(target: &Path) -> Result<Previous> {
    let meta = match fs::symlink_metadata(target) {
        Ok(m) => m,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Previous::Nothing),
        Err(e) => return Err(e).with_context(|| format!("cannot inspect {}", target.display())),
    };
    if !meta.is_dir() {
        bail!(
            "{}: exists and is not a directory; give a new or empty directory for the results",
            target.display()
        );
    }
    let mut entries =
        fs::read_dir(target).with_context(|| format!("cannot read {}", target.display()))?;
    if entries.next().is_none() {
        return Ok(Previous::Nothing);
    }
    if target.join(MANIFEST).is_file() {
        return Ok(Previous::Result);
    }
    bail!(
        "{}: the directory is not empty and is not a derail result directory (it has no {MANIFEST}); \
         derail replaces only its own result directories: give a new or empty directory",
        target.display()
    )
}

impl Staged {
    /// Prepares to write `target` for `command` (`"evaluate"`, ...). Call it
    /// before the work starts, so a target that would be refused costs nothing.
    pub fn begin(target: &Path, command: &'static str) -> Result<Staged> {
        let previous = check_target(target)?;
        let name = target
            .file_name()
            .with_context(|| format!("{}: not a directory name", target.display()))?
            .to_string_lossy()
            .into_owned();
        let parent = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        let created = create_parents(&parent)?;
        remove_abandoned(&parent, &name);
        let staging = parent.join(format!(".{name}.partial-{}", std::process::id()));
        if staging.exists() {
            fs::remove_dir_all(&staging).ok();
        }
        let staged = Staged {
            target: target.to_path_buf(),
            staging,
            command,
            previous,
            created,
            done: false,
        };
        fs::create_dir(&staged.staging)
            .with_context(|| format!("cannot create {}", staged.staging.display()))?;
        Ok(staged)
    }

    /// Where the files go while the run is written.
    pub fn path(&self) -> &Path {
        &self.staging
    }

    /// `path` of the final directory mapped into the staging directory
    /// (for an output nested inside this one, e.g. `--plots DIR/plots`).
    pub fn inside(&self, path: &Path) -> Option<PathBuf> {
        path.strip_prefix(&self.target)
            .ok()
            .map(|rest| self.staging.join(rest))
    }

    /// Writes the manifest and moves the directory into place; an earlier
    /// derail result there is replaced as a whole. Says on stderr what
    /// was replaced.
    pub fn commit(mut self) -> Result<()> {
        write_manifest(&self.staging, self.command)?;
        // Checked again: another process may have filled the target meanwhile.
        let previous = check_target(&self.target)?;
        match previous {
            Previous::Nothing => {
                if self.target.exists() {
                    fs::remove_dir(&self.target).with_context(|| {
                        format!("cannot replace the empty {}", self.target.display())
                    })?;
                }
                self.rename_into_place()?;
            }
            Previous::Result => {
                let old = self.staging.with_file_name(format!(
                    "{}.old",
                    self.staging
                        .file_name()
                        .unwrap_or_default()
                        .to_string_lossy()
                ));
                fs::rename(&self.target, &old).with_context(|| {
                    format!("cannot move the earlier {} aside", self.target.display())
                })?;
                if let Err(e) = self.rename_into_place() {
                    fs::rename(&old, &self.target).ok();
                    return Err(e);
                }
                fs::remove_dir_all(&old).ok();
            }
        }
        self.done = true;
        if self.previous == Previous::Result || previous == Previous::Result {
            eprintln!(
                "replaced the earlier derail result in {} as a whole",
                self.target.display()
            );
        }
        Ok(())
    }

    fn rename_into_place(&self) -> Result<()> {
        fs::rename(&self.staging, &self.target).with_context(|| {
            format!(
                "cannot move {} to {}",
                self.staging.display(),
                self.target.display()
            )
        })
    }
}

impl Drop for Staged {
    fn drop(&mut self) {
        if !self.done {
            fs::remove_dir_all(&self.staging).ok();
            for dir in self.created.iter().rev() {
                fs::remove_dir(dir).ok();
            }
        }
    }
}

/// Creates `dir` and its missing ancestors; returns those created, outermost first.
fn create_parents(dir: &Path) -> Result<Vec<PathBuf>> {
    let missing: Vec<PathBuf> = dir
        .ancestors()
        .take_while(|a| !a.as_os_str().is_empty() && !a.exists())
        .map(Path::to_path_buf)
        .collect();
    fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    Ok(missing.into_iter().rev().collect())
}

/// The manifest: command, version and the files of the run (sorted).
fn write_manifest(dir: &Path, command: &str) -> Result<()> {
    let mut files = Vec::new();
    list_files(dir, Path::new(""), &mut files)?;
    files.sort();
    let doc = serde_json::json!({
        "generator": "derail",
        "derail_version": env!("CARGO_PKG_VERSION"),
        "command": command,
        "files": files,
    });
    let path = dir.join(MANIFEST);
    fs::write(&path, serde_json::to_string_pretty(&doc)? + "\n")
        .with_context(|| format!("cannot write {}", path.display()))
}

fn list_files(dir: &Path, rel: &Path, out: &mut Vec<String>) -> Result<()> {
    for entry in fs::read_dir(dir).with_context(|| format!("cannot read {}", dir.display()))? {
        let entry = entry.with_context(|| format!("cannot read {}", dir.display()))?;
        let rel = rel.join(entry.file_name());
        if entry.file_type().is_ok_and(|t| t.is_dir()) {
            list_files(&entry.path(), &rel, out)?;
        } else {
            out.push(rel.to_string_lossy().into_owned());
        }
    }
    Ok(())
}

/// Removes the staging directories of runs into the same target whose
/// process is gone (killed, e.g. by `kill -9` or the OOM killer, before it
/// could clean up): `.NAME.partial-PID` with no live process PID. A live
/// PID's directory is left alone: another derail may be writing it.
fn remove_abandoned(parent: &Path, name: &str) {
    let prefix = format!(".{name}.partial-");
    let Ok(entries) = fs::read_dir(parent) else {
        return;
    };
    for entry in entries.flatten() {
        let file = entry.file_name();
        let Some(pid) = file.to_str().and_then(|f| f.strip_prefix(&prefix)) else {
            continue;
        };
        let Ok(pid) = pid.parse::<u32>() else {
            continue;
        };
        if pid != std::process::id() && !process_alive(pid) {
            fs::remove_dir_all(entry.path()).ok();
        }
    }
}

/// Whether a process with this id runs (Linux: `/proc/PID`). Where there
/// is no `/proc`, every process counts as alive, so nothing is removed.
fn process_alive(pid: u32) -> bool {
    let proc_root = Path::new("/proc");
    !proc_root.join("self").exists() || proc_root.join(pid.to_string()).exists()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_dropped_run_leaves_nothing_and_a_commit_replaces_the_old_run_whole() {
        let root = tempfile::tempdir().unwrap();
        let target = root.path().join("a/b/out");
        {
            let s = Staged::begin(&target, "test").unwrap();
            fs::write(s.path().join("x"), "1").unwrap();
        }
        assert!(!root.path().join("a").exists(), "created parents removed");
        let s = Staged::begin(&target, "test").unwrap();
        fs::write(s.path().join("old.txt"), "1").unwrap();
        s.commit().unwrap();
        assert!(target.join(MANIFEST).is_file());
        let s = Staged::begin(&target, "test").unwrap();
        fs::write(s.path().join("new.txt"), "2").unwrap();
        s.commit().unwrap();
        assert!(target.join("new.txt").is_file());
        assert!(!target.join("old.txt").exists(), "old run's file gone");
        let leftovers: Vec<_> = fs::read_dir(target.parent().unwrap())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(leftovers, vec![std::ffi::OsString::from("out")]);
    }

    #[test]
    fn a_directory_of_other_files_is_refused_and_kept() {
        let root = tempfile::tempdir().unwrap();
        fs::write(root.path().join("mine.txt"), "keep").unwrap();
        let e = Staged::begin(root.path(), "test").unwrap_err().to_string();
        assert!(e.contains("not a derail result directory"), "{e}");
        assert!(root.path().join("mine.txt").is_file());
    }

    #[test]
    fn a_killed_run_s_staging_directory_is_removed_by_the_next_run() {
        let root = tempfile::tempdir().unwrap();
        let target = root.path().join("out");
        // Above Linux's largest pid (4194304): no live process has it.
        let dead = root.path().join(".out.partial-999999999");
        fs::create_dir(&dead).unwrap();
        fs::write(dead.join("summary.json"), "{").unwrap();
        // A live process's staging (this test's parent shell stands in: pid 1).
        let live = root.path().join(".out.partial-1");
        fs::create_dir(&live).unwrap();
        let other = root.path().join(".other.partial-999999999");
        fs::create_dir(&other).unwrap();
        let s = Staged::begin(&target, "test").unwrap();
        assert!(!dead.exists(), "the dead run's staging is removed");
        assert!(live.exists(), "a live process's staging is kept");
        assert!(other.exists(), "another target's staging is not touched");
        s.commit().unwrap();
    }
}
