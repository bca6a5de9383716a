//! What a campaign remembers of its records, so that a re-run skips those
//! whose input and settings are unchanged: `.derail-campaign.json` in the
//! campaign directory (beside the manifest), one entry per record with the
//! input's SHA-256, the settings' hash and the record's rows. A skipped
//! record's subdirectory is carried into the new campaign as it was
//! (hard links where the file system allows, else copies), so the new
//! campaign is still written whole into its staging directory and a failed
//! re-run leaves the earlier campaign untouched.

use super::rows::Row;
use anyhow::{Context, Result};
use serde::{Deserialize, Serialize};
use std::fs;
use std::path::Path;

/// The state file's name.
pub const STATE: &str = ".derail-campaign.json";

/// How a record came into this campaign.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// Read and evaluated by this run.
    Evaluated,
    /// Input and settings as in the earlier campaign: its results kept.
    Unchanged,
    /// Could not be read or evaluated (`error` says why).
    Failed,
}

/// One record of the campaign.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Entry {
    /// Its name: the subdirectory and the `record` column.
    pub name: String,
    /// The path as given (or found by the directory or pattern).
    pub file: String,
    /// The absolute path, which identifies the record across runs.
    pub path: String,
    /// SHA-256 of the input file (`None` with `--no-hash` or when unreadable).
    pub sha256: Option<String>,
    /// Hash of the settings it was evaluated with ([`settings_hash`]).
    pub settings: String,
    pub status: Status,
    /// Why it failed.
    pub error: Option<String>,
    /// Its rows of the campaign table.
    pub rows: Vec<Row>,
    /// Mean running speed \[km/h\], when the record has speed or distance.
    pub speed_kmh: Option<f64>,
    /// Whether its subdirectory has `report.html`.
    pub report: bool,
    /// Size of the input file \[bytes\].
    pub bytes: u64,
    /// Wall time of its evaluation in this run \[s\] (0 when skipped or failed).
    pub seconds: f64,
}

#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct State {
    pub derail_version: String,
    pub records: Vec<Entry>,
}

impl State {
    /// The state of the campaign in `dir`, if it is one (anything else,
    /// including an unreadable state file, means nothing to skip).
    pub fn load(dir: &Path) -> Option<State> {
        let text = fs::read_to_string(dir.join(STATE)).ok()?;
        let state: State = serde_json::from_str(&text).ok()?;
        (state.derail_version == env!("CARGO_PKG_VERSION")).then_some(state)
    }

    /// The earlier entry of the record at `path` if it was evaluated with
    /// the same input and settings.
    pub fn unchanged(&self, path: &str, sha256: &str, settings: &str) -> Option<&Entry> {
        self.records.iter().find(|e| {
            e.path == path
                && e.status != Status::Failed
                && e.sha256.as_deref() == Some(sha256)
                && e.settings == settings
        })
    }

    pub fn write(&self, dir: &Path) -> Result<()> {
        let text = serde_json::to_string_pretty(self)? + "\n";
        crate::output::atomic::write(&dir.join(STATE), text.as_bytes())
    }
}

/// A hash of everything that shapes a record's results besides the record
/// itself: derail's version, the arguments that change numbers or files,
/// and the contents of the files they name (sets, channel map, sections).
pub fn settings_hash(parts: &[(&str, String)], files: &[&Path]) -> Result<String> {
    let mut text = format!("derail {}\n", env!("CARGO_PKG_VERSION"));
    for (k, v) in parts {
        text.push_str(&format!("{k}={v}\n"));
    }
    for f in files {
        let bytes = fs::read(f).with_context(|| format!("cannot read {}", f.display()))?;
        text.push_str(&format!(
            "file {}={}\n",
            f.display(),
            derail_io::sha256_hex(&bytes)
        ));
    }
    Ok(derail_io::sha256_hex(text.as_bytes()))
}

/// Copies the directory `from` to `to` (a new path), hard-linking files
/// where it can.
pub fn carry(from: &Path, to: &Path) -> Result<()> {
    fs::create_dir(to).with_context(|| format!("cannot create {}", to.display()))?;
    for e in fs::read_dir(from).with_context(|| format!("cannot read {}", from.display()))? {
        let e = e.with_context(|| format!("cannot read {}", from.display()))?;
        let (src, dst) = (e.path(), to.join(e.file_name()));
        if e.file_type().is_ok_and(|t| t.is_dir()) {
            carry(&src, &dst)?;
        } else if fs::hard_link(&src, &dst).is_err() {
            fs::copy(&src, &dst)
                .with_context(|| format!("cannot copy {} to {}", src.display(), dst.display()))?;
        }
    }
    Ok(())
}
