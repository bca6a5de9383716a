//! Inputs found by fuzzing (`scripts/fuzz`, issue #11 §8; the findings are
//! listed in docs/validation.md, "Fuzzing"), minimised and kept here so that
//! the stable test suite holds every fix. Each runs the command the fuzz
//! target ran and checks what a user must get: exit 2, a message naming the
//! file and what is wrong with it, no panic, and no result directory.

mod common;

use common::derail;
use std::path::{Path, PathBuf};

/// An input under tests/data/fuzz.
fn input(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/fuzz")
        .join(name)
}

/// The sample record of tests/fixtures (default channel names, 2 axles).
fn record() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/record.csv")
}

/// `derail ARGS... --out DIR` exits 2, says each of `says`, never panics,
/// and leaves no result (or staging) directory.
fn refused(args: &[&str], says: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let mut argv = args.to_vec();
    argv.extend(["--out", out.to_str().unwrap()]);
    let o = derail(&argv);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{argv:?}: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    for s in says {
        assert!(stderr.contains(s), "stderr lacks `{s}`: {stderr}");
    }
    let left: Vec<_> = std::fs::read_dir(dir.path()).unwrap().flatten().collect();
    assert!(left.is_empty(), "a refused run left {left:?}");
}

/// A Parquet sections table whose footer gives a column chunk a negative
/// start: the `parquet` crate asserts on it (`byte_range`) and the run
/// aborted with a panic. Fuzz target `sections`.
#[test]
fn parquet_table_with_a_negative_column_chunk_offset() {
    let table = input("sections_negative_chunk.parquet");
    let record = record();
    refused(
        &[
            "evaluate",
            record.to_str().unwrap(),
            "--sections",
            table.to_str().unwrap(),
            "--criteria",
            "en14363,gbt5599",
            "--q0",
            "60000",
            "--flange-angle",
            "70",
        ],
        &[
            "sections_negative_chunk.parquet",
            "corrupt Parquet file",
            "outside the file",
        ],
    );
}
