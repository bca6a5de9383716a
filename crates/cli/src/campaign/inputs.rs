//! The records of a campaign from the command line's paths: a file is a
//! record, a directory gives the records directly in it (files whose
//! extension is a record format; `**` in a pattern reaches deeper), a
//! pattern gives the files it matches (`glob.rs`). A path that is none of
//! these stays a record, which then fails to read with its error, as every
//! unreadable record of a campaign does. Records are taken once each, in
//! the order given, and never from inside the campaign's own directory.

use super::glob;
use anyhow::{Result, bail};
use derail_io::Format;
use std::path::{Path, PathBuf};

/// Whether the arguments make a campaign rather than one record.
pub fn is_campaign(records: &[PathBuf]) -> bool {
    match records {
        [one] => one.is_dir() || (!one.exists() && glob::is_pattern(&one.to_string_lossy())),
        _ => true,
    }
}

/// The records named by `args`, without those under `out`.
pub fn expand(args: &[PathBuf], out: &Path) -> Result<Vec<PathBuf>> {
    let out = canonical(out);
    let mut found: Vec<PathBuf> = Vec::new();
    for arg in args {
        let text = arg.to_string_lossy();
        let more = if arg.is_dir() {
            in_directory(arg)?
        } else if !arg.exists() && glob::is_pattern(&text) {
            let m = glob::expand(&text)?;
            if m.is_empty() {
                bail!("no file matches {text}");
            }
            m
        } else {
            vec![arg.clone()]
        };
        for p in more {
            let c = canonical(&p);
            let inside_out = c.starts_with(&out) || is_staging(&c, &out);
            if !inside_out && !found.iter().any(|f| canonical(f) == c) {
                found.push(p);
            }
        }
    }
    if found.is_empty() {
        bail!(
            "the campaign has no record (a directory gives its .csv, .parquet, .mf4, .tdms and .mat files)"
        );
    }
    Ok(found)
}

/// The record files directly in `dir`, sorted by name.
fn in_directory(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| anyhow::anyhow!("cannot read the directory {}: {e}", dir.display()))?
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.is_file() && Format::from_path(p).is_ok())
        .filter(|p| {
            !p.file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with('.'))
        })
        .collect();
    files.sort();
    Ok(files)
}

/// A path inside the staging directory of `out` (`.NAME.partial-PID`).
fn is_staging(path: &Path, out: &Path) -> bool {
    let name = out.file_name().unwrap_or_default().to_string_lossy();
    path.ancestors().any(|a| {
        a.file_name().is_some_and(|n| {
            n.to_string_lossy()
                .starts_with(&format!(".{name}.partial-"))
        })
    })
}

/// The absolute, resolved path (as given when it cannot be resolved).
pub fn canonical(path: &Path) -> PathBuf {
    if let Ok(c) = path.canonicalize() {
        return c;
    }
    // A missing path: its parent resolved, its name kept.
    match (path.parent(), path.file_name()) {
        (Some(d), Some(n)) if !d.as_os_str().is_empty() => canonical(d).join(n),
        _ => std::env::current_dir().map_or(path.to_path_buf(), |d| d.join(path)),
    }
}
