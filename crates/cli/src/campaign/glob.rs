//! Shell-style patterns for the records of a campaign, expanded by derail
//! itself (a quoted `'RUNS/**/*.tdms'` reaches it unexpanded, and a shell
//! without `globstar` would not expand `**`): `*` any characters of one
//! name, `?` one character, `[abc]`, `[a-z]`, `[!a]` one of (or none of) a
//! set, `**` as a whole path component any depth of directories (none
//! included). Hidden files and directories match only a pattern that
//! names them with a leading dot.

use anyhow::{Context, Result};
use std::path::{Path, PathBuf};

/// Whether `text` holds a pattern character.
pub fn is_pattern(text: &str) -> bool {
    text.contains(['*', '?', '['])
}

/// The files matching `pattern`, sorted.
pub fn expand(pattern: &str) -> Result<Vec<PathBuf>> {
    let absolute = pattern.starts_with('/');
    let parts: Vec<&str> = pattern.split('/').filter(|p| !p.is_empty()).collect();
    let literal = parts.iter().take_while(|p| !is_pattern(p)).count();
    let mut root = PathBuf::from(if absolute { "/" } else { "." });
    for p in &parts[..literal] {
        root.push(p);
    }
    let mut found = Vec::new();
    walk(&root, &parts[literal..], &mut found)
        .with_context(|| format!("expanding the pattern {pattern}"))?;
    found.sort();
    found.dedup();
    if !absolute {
        found = found
            .into_iter()
            .map(|p| p.strip_prefix(".").map(Path::to_path_buf).unwrap_or(p))
            .collect();
    }
    Ok(found)
}

fn walk(dir: &Path, parts: &[&str], found: &mut Vec<PathBuf>) -> Result<()> {
    let Some((first, rest)) = parts.split_first() else {
        if dir.is_file() {
            found.push(dir.to_path_buf());
        }
        return Ok(());
    };
    if *first == "**" {
        walk(dir, rest, found)?;
        for sub in entries(dir)?
            .into_iter()
            .filter(|(p, hidden)| !hidden && p.is_dir())
        {
            walk(&sub.0, parts, found)?;
        }
        return Ok(());
    }
    if !is_pattern(first) {
        return walk(&dir.join(first), rest, found);
    }
    for (path, hidden) in entries(dir)? {
        let name = path.file_name().unwrap_or_default().to_string_lossy();
        if (hidden && !first.starts_with('.')) || !matches(first, &name) {
            continue;
        }
        if rest.is_empty() {
            if path.is_file() {
                found.push(path);
            }
        } else if path.is_dir() {
            walk(&path, rest, found)?;
        }
    }
    Ok(())
}

/// The entries of `dir` with whether each is hidden; a missing directory has none.
fn entries(dir: &Path) -> Result<Vec<(PathBuf, bool)>> {
    let Ok(read) = std::fs::read_dir(dir) else {
        return Ok(Vec::new());
    };
    let mut out = Vec::new();
    for e in read {
        let e = e.with_context(|| format!("cannot read {}", dir.display()))?;
        let hidden = e.file_name().to_string_lossy().starts_with('.');
        out.push((e.path(), hidden));
    }
    Ok(out)
}

/// Whether one path component `name` matches the component pattern `pat`.
pub fn matches(pat: &str, name: &str) -> bool {
    let p: Vec<char> = pat.chars().collect();
    let n: Vec<char> = name.chars().collect();
    match_from(&p, &n)
}

fn match_from(p: &[char], n: &[char]) -> bool {
    match p.first() {
        None => n.is_empty(),
        Some('*') => (0..=n.len()).any(|k| match_from(&p[1..], &n[k..])),
        Some('?') => !n.is_empty() && match_from(&p[1..], &n[1..]),
        Some('[') => match (n.first(), class(&p[1..])) {
            (Some(&c), Some((set, negated, len))) => {
                set.iter().any(|&(a, b)| a <= c && c <= b) != negated
                    && match_from(&p[1 + len..], &n[1..])
            }
            // An unclosed `[` is a literal character.
            (Some(&c), None) => c == '[' && match_from(&p[1..], &n[1..]),
            (None, _) => false,
        },
        Some(&c) => n.first() == Some(&c) && match_from(&p[1..], &n[1..]),
    }
}

/// A character class after its `[`: the ranges, whether negated, and the
/// characters it spans including the closing `]`.
type Class = (Vec<(char, char)>, bool, usize);

fn class(p: &[char]) -> Option<Class> {
    let negated = matches!(p.first(), Some('!') | Some('^'));
    let mut i = usize::from(negated);
    let mut set = Vec::new();
    while i < p.len() {
        if p[i] == ']' && !set.is_empty() {
            return Some((set, negated, i + 1));
        }
        if i + 2 < p.len() && p[i + 1] == '-' && p[i + 2] != ']' {
            set.push((p[i], p[i + 2]));
            i += 3;
        } else {
            set.push((p[i], p[i]));
            i += 1;
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn components_match_as_a_shell_does() {
        assert!(matches("*.tdms", "run01.tdms"));
        assert!(!matches("*.tdms", "run01.tdms.bak"));
        assert!(matches("run0?.mf4", "run07.mf4"));
        assert!(!matches("run0?.mf4", "run10.mf4"));
        assert!(matches("run[0-2]*", "run1x"));
        assert!(!matches("run[!0-2]*", "run1x"));
        assert!(matches("a[", "a["));
        assert!(matches("*", ""));
    }

    #[test]
    fn double_star_spans_any_depth_including_none() {
        let root = tempfile::tempdir().unwrap();
        for f in ["a.tdms", "x/b.tdms", "x/y/c.tdms", "x/y/c.csv", ".h/d.tdms"] {
            let p = root.path().join(f);
            std::fs::create_dir_all(p.parent().unwrap()).unwrap();
            std::fs::write(&p, "").unwrap();
        }
        let pat = format!("{}/**/*.tdms", root.path().display());
        let got: Vec<String> = expand(&pat)
            .unwrap()
            .iter()
            .map(|p| p.strip_prefix(root.path()).unwrap().display().to_string())
            .collect();
        assert_eq!(got, ["a.tdms", "x/b.tdms", "x/y/c.tdms"]);
    }
}
