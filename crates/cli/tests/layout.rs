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

mod layout_support;

use layout_support::{circles, imports, modules};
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
