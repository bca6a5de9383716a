//! Issue #13: records in the formats DAQs and MATLAB write (MDF4, TDMS,
//! MAT), from the fixtures in tests/fixtures (written by asammdf, npTDMS,
//! scipy and h5py; `tests/fixtures/make_fixtures.py`). Each evaluates to the
//! same summary.json numbers as the same data in CSV (what the writing tool
//! itself decodes), to 1e-12 relative; every corrupt variant exits 2 with a
//! message naming the file and leaves nothing written.

mod common;

use common::{derail, read_json};
use serde_json::Value;
use std::path::{Path, PathBuf};

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/fixtures")
        .join(name)
}

const ARGS: [&str; 8] = [
    "--criteria",
    "all",
    "--flange-angle",
    "70",
    "--q0",
    "60000",
    "--series",
    "none",
];

/// Evaluates `record` (with `extra` options) into a fresh directory.
fn summary(record: &Path, extra: &[&str]) -> Value {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let mut args = vec![
        "evaluate",
        record.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend(ARGS);
    args.extend(extra);
    let o = derail(&args);
    assert!(
        o.status.code() == Some(0) || o.status.code() == Some(1),
        "{}: {}",
        record.display(),
        String::from_utf8_lossy(&o.stderr)
    );
    read_json(&out.join("summary.json"))
}

/// Every number equal to 1e-12 relative, every string and bool equal.
fn same(a: &Value, b: &Value, path: &str) {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert!(
                (x - y).abs() <= 1e-12 * x.abs().max(y.abs()),
                "{path}: {x} vs {y}"
            );
        }
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{path}: lengths");
            for (i, (p, q)) in x.iter().zip(y).enumerate() {
                same(p, q, &format!("{path}[{i}]"));
            }
        }
        (Value::Object(x), Value::Object(y)) => {
            assert_eq!(
                x.keys().collect::<Vec<_>>(),
                y.keys().collect::<Vec<_>>(),
                "{path}: keys"
            );
            for (k, p) in x {
                same(p, &y[k], &format!("{path}.{k}"));
            }
        }
        _ => assert_eq!(a, b, "{path}"),
    }
}

/// The results of two runs agree (the input and channel provenance differ
/// by nature: file, format, hash, groups).
fn same_results(a: &Value, b: &Value, what: &str) {
    for key in [
        "wheels",
        "axles",
        "verdicts",
        "skipped",
        "sets",
        "pass",
        "verdicts_failed",
        "verdicts_total",
    ] {
        same(&a[key], &b[key], &format!("{what}: {key}"));
    }
    same(
        &a["config"]["sets"],
        &b["config"]["sets"],
        &format!("{what}: config.sets"),
    );
    same(&a["input"]["samples"], &b["input"]["samples"], what);
    assert!(
        a["verdicts"].as_array().unwrap().len() > 10,
        "{what}: verdicts were judged"
    );
}

fn agrees_with_csv(record: &str, csv: &str) -> Value {
    let got = summary(&fixture(record), &[]);
    let want = summary(&fixture(csv), &[]);
    same_results(&got, &want, record);
    got
}

#[test]
fn mdf4_uncompressed_deflate_and_transposed_equal_the_csv() {
    for f in ["mdf_plain.mf4", "mdf_deflate.mf4", "mdf_transposed.mf4"] {
        let s = agrees_with_csv(f, "record.csv");
        assert_eq!(s["input"]["format"], "mdf4");
    }
}

#[test]
fn mdf4_unsorted_groups_equal_the_csv() {
    let s = agrees_with_csv("mdf_unsorted.mf4", "mdf_unsorted.csv");
    let speed = &s["config"]["channels"][1];
    assert_eq!(speed["channel"], "speed");
    assert_eq!(speed["resampled"]["method"], "linear", "{speed}");
}

#[test]
fn mdf4_conversions_on_int16_raw_values_and_file_units_equal_the_csv() {
    // Linear (one into kN: the file's unit is used), rational, algebraic.
    let s = agrees_with_csv("mdf_conversions.mf4", "mdf_conversions.csv");
    let q1l = s["config"]["channels"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["channel"] == "Q1L")
        .unwrap();
    assert_eq!(q1l["unit"], "kN", "{q1l}");
    assert_eq!(q1l["factor"], 1000.0);
}

#[test]
fn mdf4_value_tables_with_and_without_interpolation_equal_the_csv() {
    agrees_with_csv("mdf_tables.mf4", "mdf_tables.csv");
}

#[test]
fn mdf4_two_rasters_put_the_slow_speed_on_the_force_time_base() {
    let s = agrees_with_csv("mdf_two_rasters.mf4", "mdf_two_rasters.csv");
    let speed = &s["config"]["channels"][1];
    assert_eq!(speed["resampled"]["method"], "linear");
    assert!((speed["resampled"]["from_rate_hz"].as_f64().unwrap() - 10.0).abs() < 1e-9);
    assert!((speed["resampled"]["to_rate_hz"].as_f64().unwrap() - 500.0).abs() < 1e-9);
    assert!(
        s["config"]["notes"]
            .to_string()
            .contains("interpolated linear"),
        "{}",
        s["config"]["notes"]
    );
}

#[test]
fn tdms_contiguous_interleaved_and_segmented_equal_the_csv() {
    agrees_with_csv("tdms_contiguous.tdms", "tdms_waveform.csv");
    agrees_with_csv("tdms_interleaved.tdms", "tdms_waveform.csv");
    let s = agrees_with_csv("tdms_segments.tdms", "record.csv");
    assert_eq!(s["input"]["format"], "tdms");
}

#[test]
fn mat_v5_struct_vectors_and_v73_equal_the_csv() {
    for f in ["mat_v5_struct.mat", "mat_v5_vectors.mat", "mat_v73.mat"] {
        agrees_with_csv(f, "record.csv");
    }
}

/// Runs derail on a bad input: exit code 2, a message holding every
/// `needle`, and no result file.
fn refused(record: &Path, extra: &[&str], needles: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let mut args = vec![
        "evaluate",
        record.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend(ARGS);
    args.extend(extra);
    let o = derail(&args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{}: {err}", record.display());
    for n in needles {
        assert!(err.contains(n), "{}: {n:?} not in {err}", record.display());
    }
    assert!(!out.exists(), "nothing is written for bad input");
}

#[test]
fn an_invalid_sample_is_named_with_channel_group_and_index() {
    refused(
        &fixture("mdf_invalid.mf4"),
        &[],
        &[
            "mdf_invalid.mf4",
            "\"Y1L\"",
            "group 0 \"forces\"",
            "sample index 123",
            "invalid",
        ],
    );
}

#[test]
fn forces_at_two_rates_name_both_rates() {
    refused(
        &fixture("mdf_force_rates.mf4"),
        &[],
        &[
            "forces at different rates",
            "500.000000 Hz",
            "250.000000 Hz",
            "\"Y1R\"",
        ],
    );
}

#[test]
fn tdms_daqmx_raw_data_is_refused_by_name() {
    refused(
        &fixture("tdms_daqmx.tdms"),
        &[],
        &["tdms_daqmx.tdms", "DAQmx"],
    );
}

#[test]
fn a_name_in_two_groups_needs_a_qualifier_and_the_map_can_give_it() {
    refused(
        &fixture("mdf_duplicate_names.mf4"),
        &[],
        &["several groups", "\"Y1L@0\"", "\"Y1L@1\"", "bogie2"],
    );
    // MDF names with group qualifiers (by name and by index), units left
    // to the file.
    let dir = tempfile::tempdir().unwrap();
    let map = dir.path().join("map.toml");
    std::fs::write(
        &map,
        r#"
time = { column = "time" }
speed = { column = "speed" }
[[wheel]]
id = "1L"
y = { column = "Y1L@bogie1" }
q = { column = "Q1L@#0" }
[[wheel]]
id = "1R"
y = { column = "Y1R@0" }
q = { column = "Q1R@bogie1" }
"#,
    )
    .unwrap();
    let got = summary(
        &fixture("mdf_duplicate_names.mf4"),
        &["--channels", map.to_str().unwrap()],
    );
    let want = summary(&fixture("record.csv"), &[]);
    same_results(&got, &want, "qualified names");
    assert_eq!(got["config"]["channels"][2]["group"], "group 0 \"bogie1\"");
}

#[test]
fn a_map_unit_that_contradicts_the_file_is_an_error() {
    let dir = tempfile::tempdir().unwrap();
    let map = dir.path().join("map.toml");
    std::fs::write(
        &map,
        r#"
time = { column = "time", unit = "s" }
[[wheel]]
id = "1L"
y = { column = "Y1L", unit = "N" }
q = { column = "Q1L", unit = "N" }
"#,
    )
    .unwrap();
    refused(
        &fixture("mdf_conversions.mf4"),
        &["--channels", map.to_str().unwrap()],
        &["\"Q1L\"", "the channel map says N but the file says \"kN\""],
    );
}

/// A copy of `name` with `edit` applied, in `dir`.
fn corrupted(dir: &Path, name: &str, tag: &str, edit: impl Fn(&mut Vec<u8>)) -> PathBuf {
    let mut bytes = std::fs::read(fixture(name)).unwrap();
    edit(&mut bytes);
    let ext = Path::new(name).extension().unwrap().to_str().unwrap();
    let p = dir.join(format!("{tag}.{ext}"));
    std::fs::write(&p, bytes).unwrap();
    p
}

fn find(bytes: &[u8], what: &[u8]) -> usize {
    bytes
        .windows(what.len())
        .position(|w| w == what)
        .unwrap_or_else(|| panic!("{:?} not found", String::from_utf8_lossy(what)))
}

#[test]
fn corrupt_mdf4_files_exit_2_with_a_message() {
    let dir = tempfile::tempdir().unwrap();
    for name in [
        "mdf_plain.mf4",
        "mdf_deflate.mf4",
        "mdf_transposed.mf4",
        "mdf_unsorted.mf4",
    ] {
        let half = corrupted(dir.path(), name, "truncated", |b| b.truncate(b.len() / 2));
        refused(
            &half,
            &[],
            &["truncated.mf4", "truncated or corrupt MDF4 file"],
        );
        let id = corrupted(dir.path(), name, "bad_id", |b| {
            let at = find(b, b"##CN");
            b[at..at + 4].copy_from_slice(b"##XY");
        });
        refused(
            &id,
            &[],
            &["bad_id.mf4", "expected a ##CN block, found id \"##XY\""],
        );
        let head = corrupted(dir.path(), name, "not_mdf", |b| {
            b[0..3].copy_from_slice(b"XYZ")
        });
        refused(&head, &[], &["not_mdf.mf4", "not an MDF file"]);
    }
    for name in ["mdf_deflate.mf4", "mdf_transposed.mf4"] {
        let stream = corrupted(dir.path(), name, "bad_stream", |b| {
            // The zlib stream starts 48 bytes into the DZ block; garble its middle.
            let at = find(b, b"##DZ") + 48 + 64;
            for x in &mut b[at..at + 32] {
                *x ^= 0x5a;
            }
        });
        refused(
            &stream,
            &[],
            &["bad_stream.mf4", "bad compressed stream in DZ block"],
        );
    }
}

/// A DZ block whose compressed length is 2^64 - 1 (the end of its stored
/// bytes wrapped past zero and passed the bounds check; the allocation of
/// the stored bytes then panicked with "capacity overflow"), with an
/// original length and a cycle count small enough to pass the other checks.
#[test]
fn a_dz_block_with_a_compressed_length_near_2_64_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let huge = corrupted(dir.path(), "mdf_deflate.mf4", "dz_huge", |b| {
        let u64_at = |b: &[u8], at: usize| u64::from_le_bytes(b[at..at + 8].try_into().unwrap());
        let dz = find(b, b"##DZ") + 24; // DZ has no links: its data section
        let cg = find(b, b"##CG");
        let cg_data = cg + 24 + 8 * u64_at(b, cg + 16) as usize;
        // One record: the group's data bytes and invalidation bytes
        // (cg_data_bytes, cg_inval_bytes, MDF 4.2 section 6.14).
        let u32_at = |at: usize| u64::from(u32::from_le_bytes(b[at..at + 4].try_into().unwrap()));
        let record = u32_at(cg_data + 24) + u32_at(cg_data + 28);
        b[dz + 8..dz + 16].copy_from_slice(&record.to_le_bytes());
        b[dz + 16..dz + 24].copy_from_slice(&u64::MAX.to_le_bytes());
        b[cg_data + 8..cg_data + 16].copy_from_slice(&1u64.to_le_bytes());
    });
    refused(
        &huge,
        &[],
        &[
            "dz_huge.mf4",
            "DZ says 18446744073709551615 compressed bytes",
        ],
    );
}

/// A TDMS raw data index giving a channel 2^61 values of 8 bytes: the
/// chunk size wrapped to the other channels' bytes, passed the bounds check
/// and the allocation of 2^61 samples panicked ("capacity overflow").
#[test]
fn a_tdms_value_count_whose_bytes_overflow_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let huge = corrupted(dir.path(), "tdms_contiguous.tdms", "count_huge", |b| {
        // The first channel's raw data index: length 20, type tdsTypeDoubleFloat
        // (10), dimension 1, then the number of values (u64).
        let index = [20u32, 10, 1].map(u32::to_le_bytes).concat();
        let count = find(b, &index) + index.len();
        assert_eq!(&b[count..count + 8], &400u64.to_le_bytes());
        b[count..count + 8].copy_from_slice(&(1u64 << 61).to_le_bytes());
    });
    refused(
        &huge,
        &[],
        &[
            "count_huge.tdms",
            "truncated or corrupt TDMS file",
            "more values than any file can hold",
        ],
    );
}

/// A MAT v7.3 dataset whose HDF5 dataspace claims 2^40 values (the first
/// 400, a u64 in the dataspace message of the first dataset, rewritten):
/// `hdf5-pure` allocated 8 TiB for it and the run aborted.
#[test]
fn a_mat_v73_dataset_claiming_2_40_values_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let huge = corrupted(dir.path(), "mat_v73.mat", "v73_huge", |b| {
        let at = find(b, &400u64.to_le_bytes());
        b[at..at + 8].copy_from_slice(&(1u64 << 40).to_le_bytes());
    });
    refused(
        &huge,
        &[],
        &[
            "v73_huge.mat",
            "truncated or corrupt MAT file",
            "1099511627776 values of 8 bytes",
            "even compressed",
        ],
    );
}

#[test]
fn corrupt_tdms_and_mat_files_exit_2_with_a_message() {
    let dir = tempfile::tempdir().unwrap();
    for name in [
        "tdms_contiguous.tdms",
        "tdms_segments.tdms",
        "tdms_interleaved.tdms",
    ] {
        let half = corrupted(dir.path(), name, "truncated", |b| b.truncate(b.len() / 2));
        refused(
            &half,
            &[],
            &["truncated.tdms", "truncated or corrupt TDMS file"],
        );
        let tag = corrupted(dir.path(), name, "bad_tag", |b| {
            b[0..4].copy_from_slice(b"TDSx")
        });
        refused(&tag, &[], &["bad_tag.tdms", "expected the tag \"TDSm\""]);
    }
    for name in ["mat_v5_struct.mat", "mat_v5_vectors.mat", "mat_v73.mat"] {
        let half = corrupted(dir.path(), name, "truncated", |b| b.truncate(b.len() / 2));
        refused(
            &half,
            &[],
            &["truncated.mat", "truncated or corrupt MAT file"],
        );
    }
    let stream = corrupted(dir.path(), "mat_v5_vectors.mat", "bad_stream", |b| {
        for x in &mut b[128 + 8 + 20..128 + 8 + 60] {
            *x ^= 0x5a;
        }
    });
    refused(&stream, &[], &["bad_stream.mat", "bad compressed stream"]);
}
