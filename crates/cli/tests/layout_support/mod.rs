//! The import graph of a crate's source for `tests/layout.rs`: a lexer
//! that keeps what matters for paths (identifiers, `::`, braces, `;`; no
//! comments, strings, chars or numbers), the paths of use trees and code,
//! their resolution to the files that hold them, and the circles of the
//! graph (Tarjan's strongly connected components).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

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
pub fn modules(src: &Path) -> BTreeMap<Vec<String>, PathBuf> {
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
                // Past the `,` (or whatever a tree left), unless at the end.
                if toks.get(*i) != Some(&Tok::Close) {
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
pub fn imports(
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
                    || files.contains_key(&[cur.as_slice(), std::slice::from_ref(first)].concat());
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
pub fn circles(edges: &BTreeMap<PathBuf, BTreeSet<PathBuf>>) -> Vec<Vec<PathBuf>> {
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
