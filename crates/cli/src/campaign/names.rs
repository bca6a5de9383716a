//! The name of each record in a campaign: its subdirectory and its value in
//! the `record` column. The file's stem (`run01` for `RUNS/run01.mf4`);
//! records sharing a stem are told apart by their extension, then by as
//! many parent directories as it takes (`a_run01`, `b_run01`), then by a
//! counter. Characters other than letters, digits, `.`, `-` and `_` become
//! `_`, and a name that is one of the campaign's own files gets `-record`.

use std::collections::BTreeMap;
use std::path::{Component, Path, PathBuf};

/// Files and directories of the campaign itself, which no record may be named.
pub const RESERVED: &[&str] = &[
    "campaign.csv",
    "campaign.parquet",
    "summary.json",
    "index.html",
];

/// One unique name per path, in the order of `paths`.
pub fn unique_names(paths: &[PathBuf]) -> Vec<String> {
    let mut names: Vec<String> = paths.iter().map(|p| candidate(p, 0, false)).collect();
    for depth in 0..=max_depth(paths) {
        let clashes = clashing(&names);
        if clashes.is_empty() {
            break;
        }
        for i in clashes {
            names[i] = candidate(&paths[i], depth, true);
        }
    }
    let mut seen: BTreeMap<String, usize> = BTreeMap::new();
    for name in &mut names {
        let n = seen.entry(name.clone()).or_insert(0);
        *n += 1;
        if *n > 1 {
            *name = format!("{name}-{n}");
        }
    }
    names
}

fn max_depth(paths: &[PathBuf]) -> usize {
    paths
        .iter()
        .map(|p| p.components().count())
        .max()
        .unwrap_or(0)
}

/// Indices of the names that occur more than once.
fn clashing(names: &[String]) -> Vec<usize> {
    let mut count: BTreeMap<&str, usize> = BTreeMap::new();
    for n in names {
        *count.entry(n).or_insert(0) += 1;
    }
    (0..names.len())
        .filter(|&i| count[names[i].as_str()] > 1)
        .collect()
}

/// The stem (or the file name, `with_ext`) after `parents` parent directories.
fn candidate(path: &Path, parents: usize, with_ext: bool) -> String {
    let own = if with_ext {
        path.file_name()
    } else {
        path.file_stem()
    };
    let mut parts: Vec<String> = path
        .parent()
        .map(|p| {
            p.components()
                .filter_map(|c| match c {
                    Component::Normal(s) => Some(s.to_string_lossy().into_owned()),
                    _ => None,
                })
                .collect()
        })
        .unwrap_or_default();
    let keep = parts.len().saturating_sub(parents);
    parts.drain(..keep);
    parts.push(own.unwrap_or_default().to_string_lossy().into_owned());
    let name: String = parts
        .join("_")
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '.' | '-' | '_') {
                c
            } else {
                '_'
            }
        })
        .collect();
    let name = name.trim_start_matches('.').to_string();
    if name.is_empty() {
        "record".into()
    } else if RESERVED.contains(&name.as_str()) {
        format!("{name}-record")
    } else {
        name
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(paths: &[&str]) -> Vec<String> {
        unique_names(&paths.iter().map(PathBuf::from).collect::<Vec<_>>())
    }

    #[test]
    fn stems_unless_they_clash() {
        assert_eq!(names(&["R/run01.mf4", "R/run02.mf4"]), ["run01", "run02"]);
        assert_eq!(
            names(&["R/run01.mf4", "R/run01.tdms"]),
            ["run01.mf4", "run01.tdms"]
        );
        assert_eq!(
            names(&["R/a/run01.mf4", "R/b/run01.mf4", "R/c/x.mf4"]),
            ["a_run01.mf4", "b_run01.mf4", "x"]
        );
        assert_eq!(names(&["a b/summary.json.csv"]), ["summary.json-record"]);
        // The same path twice (never given by `inputs.rs`): a counter.
        assert_eq!(names(&["x/r.csv", "x/r.csv"]), ["x_r.csv", "x_r.csv-2"]);
    }
}
