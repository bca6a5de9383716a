//! Where a criteria set came from: built into derail, or a user's TOML file
//! (its path and SHA-256), recorded in summary.json, the terminal and the
//! report so that a file that keeps a built-in set's name (`name =
//! "rtri-dynamic"`) never passes as the built-in set (issue #11 §3).

use serde_json::{Value, json};
use std::path::PathBuf;

/// The origin of one set of `--criteria`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SetOrigin {
    /// One of `derail presets`.
    Builtin,
    /// A user's file: its path as given and the SHA-256 of its bytes.
    File {
        path: PathBuf,
        sha256: String,
        /// Whether the file's set has the name of a built-in set.
        shadows_builtin: bool,
    },
}

impl SetOrigin {
    /// A user's file holding `bytes`, whose set is called `name`.
    pub fn file(path: PathBuf, bytes: &[u8], name: &str) -> Self {
        use sha2::{Digest, Sha256};
        let sha256 = Sha256::digest(bytes)
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect();
        SetOrigin::File {
            path,
            sha256,
            shadows_builtin: derail_criteria::builtin_names().contains(&name),
        }
    }

    /// summary.json's `origin`: `{"kind": "built-in"}` or `{"kind":
    /// "file", "path", "sha256", "shadows_builtin"}`.
    pub fn to_json(&self) -> Value {
        match self {
            SetOrigin::Builtin => json!({"kind": "built-in"}),
            SetOrigin::File {
                path,
                sha256,
                shadows_builtin,
            } => json!({
                "kind": "file",
                "path": path.display().to_string(),
                "sha256": sha256,
                "shadows_builtin": shadows_builtin,
            }),
        }
    }

    /// One line for the terminal and the report.
    pub fn describe(&self) -> String {
        match self {
            SetOrigin::Builtin => "built-in set".into(),
            SetOrigin::File {
                path,
                sha256,
                shadows_builtin,
            } => format!(
                "user file {} (sha256 {sha256}){}",
                path.display(),
                if *shadows_builtin {
                    "; it has the name of a built-in set but is not the built-in set"
                } else {
                    ""
                }
            ),
        }
    }
}
