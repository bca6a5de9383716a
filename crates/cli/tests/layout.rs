//! The shape of the source (issue #12): no two files of `crates/criteria`
//! or `crates/cli` import each other, directly or through a circle, and in
//! `crates/criteria` the rooms depend one way only.
//!
//! Every crate's `src/**/*.rs` is read; each path to an item of the crate
//! (`use crate::...`, `crate::a::b` in code, `super::` and `self::` paths,
//! and paths through a child module such as `lib.rs`'s `pub use
//! formulas::...`) is resolved to the file that holds it, the longest
//! prefix of the path that is a file's module. Comments, strings and
//! `mod x;` declarations are not imports; `#[cfg(test)]` code is (a test
//! module that imports its importer closes a circle too). A circle is
//! reported with the files in it, in order.
//!
//! The rooms of `crates/criteria/src`, lowest first: the inputs and errors
//! (`record.rs`, `error.rs`, `convention.rs`, `vehicle.rs`), `formulas/`,
//! `sets/`, the results (`evaluation.rs`), `engine/`, `judge/`, the
//! pipeline (`pipeline.rs`), and `lib.rs`'s re-exports. A file uses its own
//! room and lower ones only (`docs/architecture.md`).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The crates kept free of import circles (issue #12). The others still
/// have some (a `mod.rs` and the files it declares using each other's
/// items; `every_crate_is_free_of_import_circles` lists them); a crate joins
/// this list when its circles are broken.
const CHECKED: &[&str] = &["criteria", "cli"];

/// This workspace, or the tree `LAYOUT_ROOT` names (to list another
/// revision's circles, e.g. the `git archive` of `scripts/compare-outputs`).
fn workspace() -> PathBuf {
    std::env::var_os("LAYOUT_ROOT")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../.."))
}

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Ident(String),
    Sep,
    Open,
    Close,
    Semi,
    Other(char),
}

/// The tokens of Rust source that matter for paths: identifiers, `::`,
/// braces and `;`. Comments, string, char and number literals are dropped.
fn tokens(src: &str) -> Vec<Tok> {
    let c: Vec<char> = src.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    let ident = |ch: char| ch.is_alphanumeric() || ch == '_';
    while i < c.len() {
        let (ch, next) = (c[i], c.get(i + 1).copied().unwrap_or(' '));
        if ch.is_whitespace() {
            i += 1;
        } else if ch == '/' && next == '/' {
            while i < c.len() && c[i] != '\n' {
                i += 1;
            }
        } else if ch == '/' && next == '*' {
            let mut depth = 0;
            while i < c.len() {
                if c[i] == '/' && c.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if c[i] == '*' && c.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
        } else if ch == '"' || ((ch == 'r' || ch == 'b') && (next == '"' || next == '#')) {
            i = skip_string(&c, i);
        } else if ch == 'b' && next == '\'' {
            i = skip_char(&c, i + 1);
        } else if ch == '\'' {
            i = skip_char(&c, i);
        } else if ch.is_ascii_digit() {
            while i < c.len() && (ident(c[i]) || c[i] == '.') {
                i += 1;
            }
        } else if ident(ch) {
            let start = i;
            while i < c.len() && ident(c[i]) {
                i += 1;
            }
            out.push(Tok::Ident(c[start..i].iter().collect()));
        } else {
            out.push(match (ch, next) {
                (':', ':') => {
                    i += 1;
                    Tok::Sep
                }
                ('{', _) => Tok::Open,
                ('}', _) => Tok::Close,
                (';', _) => Tok::Semi,
                (other, _) => Tok::Other(other),
            });
            i += 1;
        }
    }
    out
}

/// Past a string literal starting at `i` (plain, byte or raw).
fn skip_string(c: &[char], mut i: usize) -> usize {
    while c[i] != '"' && c[i] != '#' {
        i += 1; // the `r` / `b` prefix
    }
    let hashes = c[i..].iter().take_while(|&&x| x == '#').count();
    i += hashes;
    if c.get(i) != Some(&'"') {
        return i; // `r#ident`, not a string
    }
    i += 1;
    while i < c.len() {
        if hashes == 0 && c[i] == '\\' {
            i += 2;
        } else if c[i] == '"' && c[i + 1..].iter().take(hashes).all(|&x| x == '#') {
            return i + 1 + hashes;
        } else {
            i += 1;
        }
    }
    i
}

/// Past a char literal at `i`, or past the `'` of a lifetime.
fn skip_char(c: &[char], i: usize) -> usize {
    match (c.get(i + 1), c.get(i + 2)) {
        (Some('\\'), _) => {
            // Past the escaped character, then to the closing quote.
            let mut j = i + 3;
            while j < c.len() && c[j] != '\'' {
                j += 1;
            }
            j + 1
        }
        (Some(_), Some('\'')) => i + 3,
        _ => i + 1,
    }
}

/// A crate's files by module path (`[]` for `lib.rs` / `main.rs`).
fn modules(src: &Path) -> BTreeMap<Vec<String>, PathBuf> {
    let mut out = BTreeMap::new();
    let mut stack = vec![src.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for e in std::fs::read_dir(&dir).expect("readable src dir").flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                let rel = p.strip_prefix(src).unwrap();
                let mut m: Vec<String> = rel
                    .with_extension("")
                    .iter()
                    .map(|s| s.to_string_lossy().into_owned())
                    .collect();
                if matches!(m.last().map(String::as_str), Some("mod" | "lib" | "main")) {
                    m.pop();
                }
                out.insert(m, p);
            }
        }
    }
    out
}

/// The paths of a use tree or a code path starting at `toks[*i]`, each as
/// its segments (a glob names its module).
fn paths(toks: &[Tok], i: &mut usize, prefix: Vec<String>, out: &mut Vec<Vec<String>>) {
    match toks.get(*i) {
        Some(Tok::Open) => {
            *i += 1;
            while *i < toks.len() && toks[*i] != Tok::Close {
                paths(toks, i, prefix.clone(), out);
                if toks.get(*i) == Some(&Tok::Other(',')) {
                    *i += 1;
                } else if toks.get(*i) != Some(&Tok::Close) {
                    *i += 1;
                }
            }
            *i += 1;
        }
        Some(Tok::Other('*')) => {
            *i += 1;
            out.push(prefix);
        }
        Some(Tok::Ident(name)) => {
            let mut p = prefix;
            p.push(name.clone());
            *i += 1;
            if toks.get(*i) == Some(&Tok::Sep)
                && matches!(
                    toks.get(*i + 1),
                    Some(Tok::Ident(_) | Tok::Open | Tok::Other('*'))
                )
            {
                *i += 1;
                paths(toks, i, p, out);
            } else {
                if toks.get(*i) == Some(&Tok::Ident("as".into())) {
                    *i += 2;
                }
                out.push(p);
            }
        }
        _ => out.push(prefix),
    }
}

/// The files that `file` (module `module`) imports, from `files`.
fn imports(
    file: &Path,
    module: &[String],
    files: &BTreeMap<Vec<String>, PathBuf>,
) -> BTreeSet<PathBuf> {
    let toks = tokens(&std::fs::read_to_string(file).expect("readable source"));
    let mut out = BTreeSet::new();
    // Inline modules (`mod tests { ... }`): their names and brace depths.
    let mut inline: Vec<(String, usize)> = Vec::new();
    let mut depth = 0;
    let mut i = 0;
    while i < toks.len() {
        let cur: Vec<String> = module
            .iter()
            .cloned()
            .chain(inline.iter().map(|(n, _)| n.clone()))
            .collect();
        match &toks[i] {
            Tok::Open => depth += 1,
            Tok::Close => {
                depth -= 1;
                if inline.last().is_some_and(|&(_, d)| d == depth) {
                    inline.pop();
                }
            }
            Tok::Ident(kw) if kw == "mod" => {
                if let (Some(Tok::Ident(name)), Some(Tok::Open)) =
                    (toks.get(i + 1), toks.get(i + 2))
                {
                    inline.push((name.clone(), depth));
                    depth += 1;
                    i += 3;
                    continue;
                }
                i += 2; // `mod name;` declares, it does not import
                continue;
            }
            Tok::Ident(first) if i == 0 || toks[i - 1] != Tok::Sep => {
                let is_use = i > 0 && toks[i - 1] == Tok::Ident("use".into());
                let starts = ["crate", "self", "super"].contains(&first.as_str())
                    || files.contains_key(&[cur.as_slice(), &[first.clone()]].concat());
                if starts && (is_use || toks.get(i + 1) == Some(&Tok::Sep)) {
                    let mut found = Vec::new();
                    paths(&toks, &mut i, Vec::new(), &mut found);
                    for p in found {
                        if let Some(f) = resolve(&p, &cur, files)
                            && f != file
                        {
                            out.insert(f.to_path_buf());
                        }
                    }
                    continue;
                }
            }
            _ => {}
        }
        i += 1;
    }
    out
}

/// The file holding the item at path `p` seen from module `cur`.
fn resolve<'a>(
    p: &[String],
    cur: &[String],
    files: &'a BTreeMap<Vec<String>, PathBuf>,
) -> Option<&'a Path> {
    let mut abs: Vec<String> = match p.first()?.as_str() {
        "crate" => Vec::new(),
        "self" => cur.to_vec(),
        "super" => {
            let ups = p.iter().take_while(|s| *s == "super").count();
            cur[..cur.len().saturating_sub(ups)].to_vec()
        }
        _ => cur.to_vec(),
    };
    let skip = match p[0].as_str() {
        "crate" | "self" => 1,
        "super" => p.iter().take_while(|s| *s == "super").count(),
        _ => 0,
    };
    abs.extend(p[skip..].iter().cloned());
    (0..=abs.len())
        .rev()
        .find_map(|k| files.get(&abs[..k]))
        .map(PathBuf::as_path)
}

/// The circles of a graph: its strongly connected components of more than
/// one file (Tarjan's algorithm), each as its files, sorted.
fn circles(edges: &BTreeMap<PathBuf, BTreeSet<PathBuf>>) -> Vec<Vec<PathBuf>> {
    struct Tarjan<'a> {
        edges: &'a BTreeMap<PathBuf, BTreeSet<PathBuf>>,
        index: BTreeMap<&'a PathBuf, (usize, usize)>,
        stack: Vec<&'a PathBuf>,
        next: usize,
        out: Vec<Vec<PathBuf>>,
    }
    impl<'a> Tarjan<'a> {
        fn visit(&mut self, v: &'a PathBuf) {
            self.index.insert(v, (self.next, self.next));
            self.next += 1;
            self.stack.push(v);
            for w in self.edges.get(v).into_iter().flatten() {
                if !self.index.contains_key(w) {
                    self.visit(w);
                    let low = self.index[w].1.min(self.index[v].1);
                    self.index.get_mut(v).unwrap().1 = low;
                } else if self.stack.contains(&w) {
                    let low = self.index[w].0.min(self.index[v].1);
                    self.index.get_mut(v).unwrap().1 = low;
                }
            }
            if self.index[v].0 == self.index[v].1 {
                let mut comp = Vec::new();
                while let Some(w) = self.stack.pop() {
                    comp.push(w.clone());
                    if w == v {
                        break;
                    }
                }
                if comp.len() > 1 {
                    comp.sort();
                    self.out.push(comp);
                }
            }
        }
    }
    let mut t = Tarjan {
        edges,
        index: BTreeMap::new(),
        stack: Vec::new(),
        next: 0,
        out: Vec::new(),
    };
    for v in edges.keys() {
        if !t.index.contains_key(v) {
            t.visit(v);
        }
    }
    t.out
}

/// Each crate's import graph, files relative to the crate.
fn graphs() -> BTreeMap<String, BTreeMap<PathBuf, BTreeSet<PathBuf>>> {
    let mut out = BTreeMap::new();
    for e in std::fs::read_dir(workspace().join("crates"))
        .unwrap()
        .flatten()
    {
        let krate = e.path();
        let src = krate.join("src");
        if !src.is_dir() {
            continue;
        }
        let files = modules(&src);
        let rel = |p: &Path| p.strip_prefix(&krate).unwrap().to_path_buf();
        let graph = files
            .iter()
            .map(|(m, f)| {
                (
                    rel(f),
                    imports(f, m, &files).iter().map(|g| rel(g)).collect(),
                )
            })
            .collect();
        out.insert(e.file_name().to_string_lossy().into_owned(), graph);
    }
    out
}

/// The circles of the named crates, one line each.
fn circle_report(crates: &[&str]) -> Vec<String> {
    let mut found = Vec::new();
    for (krate, graph) in graphs() {
        if !crates.contains(&krate.as_str()) {
            continue;
        }
        for circle in circles(&graph) {
            let names: Vec<String> = circle.iter().map(|p| p.display().to_string()).collect();
            found.push(format!("crates/{krate}: {}", names.join(" <-> ")));
        }
    }
    found
}

#[test]
fn no_two_files_import_each_other() {
    let found = circle_report(CHECKED);
    assert!(found.is_empty(), "import circles:\n{}", found.join("\n"));
}

#[test]
#[ignore = "circles remain in crates/contact, io, report and sim; run with --ignored to list them"]
fn every_crate_is_free_of_import_circles() {
    let all: Vec<String> = graphs().into_keys().collect();
    let found = circle_report(&all.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(found.is_empty(), "import circles:\n{}", found.join("\n"));
}

/// The room of a file of `crates/criteria` and its rank.
fn room(file: &Path) -> (String, usize) {
    let parts: Vec<String> = file
        .iter()
        .map(|s| s.to_string_lossy().into_owned())
        .collect();
    let name = match parts.as_slice() {
        [_, dir, _, ..] => dir.clone(),
        [_, f] => match f.trim_end_matches(".rs") {
            "record" | "error" | "convention" | "vehicle" => "inputs".to_string(),
            other => other.to_string(),
        },
        _ => String::new(),
    };
    let rank = match name.as_str() {
        "inputs" => 0,
        "formulas" => 1,
        "sets" => 2,
        "evaluation" => 3,
        "engine" => 4,
        "judge" => 5,
        "pipeline" => 6,
        "lib" => 7,
        other => panic!(
            "{}: a file outside the rooms of docs/architecture.md ({other})",
            file.display()
        ),
    };
    (name, rank)
}

#[test]
fn the_criteria_rooms_depend_one_way() {
    let graphs = graphs();
    let graph = &graphs["criteria"];
    let mut wrong = Vec::new();
    for (from, tos) in graph {
        let (a, ra) = room(from);
        for to in tos {
            let (b, rb) = room(to);
            if rb > ra || (rb == ra && a != b) {
                wrong.push(format!(
                    "{} ({a}) uses {} ({b})",
                    from.display(),
                    to.display()
                ));
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "against the direction of the rooms:\n{}",
        wrong.join("\n")
    );
    // The resolution itself: known edges are seen.
    let sees = |a: &str, b: &str| graph[Path::new(a)].contains(Path::new(b));
    assert!(sees("src/engine/kernel.rs", "src/engine/run_tracker.rs"));
    assert!(sees("src/lib.rs", "src/formulas/limits.rs"));
    assert!(sees(
        "src/engine/lanes/mod.rs",
        "src/engine/lanes/portable.rs"
    ));
}

#[test]
fn the_resolver_finds_circles_and_ignores_comments_and_strings() {
    let dir = tempfile::tempdir().unwrap();
    let src = dir.path().join("src");
    std::fs::create_dir_all(src.join("a")).unwrap();
    let write = |p: &str, text: &str| std::fs::write(src.join(p), text).unwrap();
    write(
        "lib.rs",
        "mod a;\nmod b;\n// use crate::c;\nconst S: &str = \"crate::b::X\";\n",
    );
    write("a/mod.rs", "pub mod x;\npub mod y;\n");
    write("a/x.rs", "use super::y::Y;\npub struct X;\n");
    write(
        "a/y.rs",
        "pub struct Y(crate::a::x::X);\n#[cfg(test)]\nmod tests {\n    use super::*;\n}\n",
    );
    write(
        "b.rs",
        "use crate::a::{x::X, y};\nfn f(_: X) { let _ = 'c'; let _ = y::Y; }\n",
    );
    let files = modules(&src);
    let graph: BTreeMap<PathBuf, BTreeSet<PathBuf>> = files
        .iter()
        .map(|(m, f)| (f.clone(), imports(f, m, &files)))
        .collect();
    assert!(graph[&src.join("lib.rs")].is_empty(), "{graph:?}");
    assert_eq!(graph[&src.join("b.rs")].len(), 2);
    assert_eq!(
        circles(&graph),
        vec![vec![src.join("a/x.rs"), src.join("a/y.rs")]]
    );
}
