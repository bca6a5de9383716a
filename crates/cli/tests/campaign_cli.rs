//! Campaigns (issue #13 §3): three records in a directory, one of them
//! corrupt; the exit code, `campaign.csv` against each record evaluated
//! alone, `summary.json`'s worst cases against the same single runs, the
//! re-run that skips unchanged records, `--force`, a changed record, globs
//! and explicit paths, the memory bound, and `index.html` in headless
//! Chromium (no blank chart, no console message, every link resolves).

mod common;
mod report_support;

use common::{derail, read_json};
use report_support::browser::inspect;
use serde_json::Value;
use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

const SETS: &str = "rtri-dynamic,rtri-turnout";

fn synth(path: &Path, seed: u32, duration_s: u32) {
    fs::create_dir_all(path.parent().unwrap()).unwrap();
    let o = derail(&[
        "synth",
        "--out",
        path.to_str().unwrap(),
        "--seed",
        &seed.to_string(),
        "--duration",
        &duration_s.to_string(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

/// RUNS/run01.parquet, RUNS/run02.parquet (readable, different seeds and
/// lengths) and RUNS/run03.parquet (run01 cut in half: no footer).
fn three_records(root: &Path) -> PathBuf {
    let runs = root.join("RUNS");
    synth(&runs.join("run01.parquet"), 1, 60);
    synth(&runs.join("run02.parquet"), 2, 90);
    let bytes = fs::read(runs.join("run01.parquet")).unwrap();
    fs::write(runs.join("run03.parquet"), &bytes[..bytes.len() / 2]).unwrap();
    runs
}

fn run(args: &[&str]) -> (i32, String, String) {
    let o = derail(args);
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

fn csv_rows(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let header = r.headers().unwrap().iter().map(str::to_string).collect();
    let rows = r
        .records()
        .map(|x| x.unwrap().iter().map(str::to_string).collect())
        .collect();
    (header, rows)
}

/// The verdicts of `record` evaluated alone, as (set, criterion, subject)
/// -> (value, limit, pass, at_t_s).
fn single_run(root: &Path, record: &Path) -> BTreeMap<(String, String, String), Value> {
    let out = root.join(format!(
        "single-{}",
        record.file_stem().unwrap().to_string_lossy()
    ));
    let (code, _, err) = run(&[
        "evaluate",
        record.to_str().unwrap(),
        "--criteria",
        SETS,
        "--out",
        out.to_str().unwrap(),
        "--series",
        "none",
    ]);
    assert!(code == 0 || code == 1, "{err}");
    let s = read_json(&out.join("summary.json"));
    s["verdicts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| {
            (
                (
                    v["preset"].as_str().unwrap().to_string(),
                    v["criterion"].as_str().unwrap().to_string(),
                    v["subject"].as_str().unwrap().to_string(),
                ),
                v.clone(),
            )
        })
        .collect()
}

fn campaign(runs: &str, out: &Path, extra: &[&str]) -> (i32, String, String) {
    let mut args = vec![
        "evaluate",
        runs,
        "--criteria",
        SETS,
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    run(&args)
}

#[test]
fn three_records_one_corrupt_rows_worst_cases_and_exit_code() {
    let root = tempfile::tempdir().unwrap();
    let runs = three_records(root.path());
    let out = root.path().join("campaign");
    let (code, stdout, stderr) = campaign(runs.to_str().unwrap(), &out, &[]);
    assert_eq!(
        code, 2,
        "a record could not be read: exit 2\n{stdout}{stderr}"
    );
    assert!(
        stderr.contains("run03.parquet") && stderr.contains("corrupt"),
        "{stderr}"
    );
    assert!(out.join(".derail-result.json").is_file());
    for name in ["run01", "run02"] {
        assert!(out.join(name).join("summary.json").is_file(), "{name}");
    }
    assert!(
        !out.join("run03").exists(),
        "no directory for an unread record"
    );

    let (header, rows) = csv_rows(&out.join("campaign.csv"));
    assert_eq!(
        header,
        [
            "record",
            "set",
            "criterion",
            "subject",
            "value",
            "limit",
            "result",
            "where"
        ]
    );
    let mut expected_rows = 0;
    let mut worst: BTreeMap<(String, String), (bool, f64, String)> = BTreeMap::new();
    for name in ["run01", "run02"] {
        let single = single_run(root.path(), &runs.join(format!("{name}.parquet")));
        let mine: Vec<&Vec<String>> = rows.iter().filter(|r| r[0] == name).collect();
        let judged: Vec<&&Vec<String>> = mine.iter().filter(|r| r[6] != "NOT JUDGED").collect();
        assert_eq!(judged.len(), single.len(), "{name}: one row per verdict");
        expected_rows += mine.len();
        for r in judged {
            let v = &single[&(r[1].clone(), r[2].clone(), r[3].clone())];
            let value: f64 = r[4].parse().unwrap();
            let limit: f64 = r[5].parse().unwrap();
            // summary.json's numbers are read back by serde_json, which may
            // differ from the written shortest text in the last bit.
            let close = |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * a.abs().max(b.abs());
            assert!(close(value, v["value"].as_f64().unwrap()), "{r:?} {v}");
            assert!(close(limit, v["limit"].as_f64().unwrap()), "{r:?} {v}");
            let pass = v["pass"].as_bool().unwrap();
            assert_eq!(r[6], if pass { "PASS" } else { "FAIL" }, "{r:?}");
            if let Some(t) = v["at_t_s"].as_f64() {
                assert!(r[7].contains(&format!("t {t:.3} s")), "{r:?} vs {t}");
            }
            // The worst case from the single runs: a failure first, then
            // the largest value / limit (these sets' limits are maxima).
            let key = (r[1].clone(), r[2].clone());
            let cand = (!pass, value / limit, name.to_string());
            let e = worst.entry(key).or_insert(cand.clone());
            if (cand.0, cand.1) > (e.0, e.1) {
                *e = cand;
            }
        }
    }
    assert_eq!(rows.len(), expected_rows, "only run01 and run02 have rows");

    let s = read_json(&out.join("summary.json"));
    assert_eq!(s["records_total"], 3);
    assert_eq!(s["records_failed"], 1);
    let bad = s["records"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["record"] == "run03")
        .unwrap();
    assert_eq!(bad["status"], "failed");
    assert!(bad["error"].as_str().unwrap().contains("run03.parquet"));
    for w in s["worst"].as_array().unwrap() {
        let key = (
            w["set"].as_str().unwrap().to_string(),
            w["criterion"].as_str().unwrap().to_string(),
        );
        let Some((fail, ratio, record)) = worst.get(&key) else {
            assert_eq!(w["result"], "NOT JUDGED", "{w}");
            continue;
        };
        assert_eq!(w["record"], record.as_str(), "{w}");
        assert_eq!(w["result"], if *fail { "FAIL" } else { "PASS" }, "{w}");
        let u = w["utilisation"].as_f64().unwrap();
        assert!((u - ratio).abs() <= 1e-12 * ratio.abs(), "{w} vs {ratio}");
    }

    // Without the corrupt record: a failing verdict gives exit 1; with a
    // Y/Q limit no record reaches, every verdict passes: exit 0.
    fs::remove_file(runs.join("run03.parquet")).unwrap();
    let (code, _, err) = campaign(runs.to_str().unwrap(), &out, &[]);
    assert_eq!(code, 1, "{err}");
    let (code, _, err) = run(&[
        "evaluate",
        runs.to_str().unwrap(),
        "--criteria",
        "rtri-dynamic",
        "--yq-limit",
        "10",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
}

#[test]
fn a_rerun_skips_unchanged_records_and_force_evaluates_them_again() {
    let root = tempfile::tempdir().unwrap();
    let runs = three_records(root.path());
    let out = root.path().join("campaign");
    let dir = runs.to_str().unwrap();
    let (code, first, _) = campaign(dir, &out, &[]);
    assert_eq!(code, 2);
    assert!(
        first.contains("(2 evaluated, 0 unchanged, 1 not readable)"),
        "{first}"
    );
    let csv1 = fs::read(out.join("campaign.csv")).unwrap();
    let summary1 = fs::read(out.join("run01/summary.json")).unwrap();

    let (code, again, _) = campaign(dir, &out, &[]);
    assert_eq!(code, 2, "the unread record is tried again and fails again");
    assert!(
        again.contains("(0 evaluated, 2 unchanged, 1 not readable)"),
        "{again}"
    );
    assert_eq!(fs::read(out.join("campaign.csv")).unwrap(), csv1);
    assert_eq!(fs::read(out.join("run01/summary.json")).unwrap(), summary1);
    let s = read_json(&out.join("summary.json"));
    assert_eq!(s["records_unchanged"], 2);

    // A changed record is evaluated again; the other is kept.
    synth(&runs.join("run02.parquet"), 7, 90);
    let (_, changed, _) = campaign(dir, &out, &[]);
    assert!(
        changed.contains("(1 evaluated, 1 unchanged, 1 not readable)"),
        "{changed}"
    );
    // Other settings evaluate every record again.
    let (_, other, _) = campaign(dir, &out, &["--unloaded-fraction", "0.02"]);
    assert!(other.contains("(2 evaluated, 0 unchanged"), "{other}");
    let (_, forced, _) = campaign(dir, &out, &["--unloaded-fraction", "0.02", "--force"]);
    assert!(forced.contains("(2 evaluated, 0 unchanged"), "{forced}");
    // Nothing is left beside the campaign (staging directories, old runs).
    let beside: Vec<String> = fs::read_dir(root.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with('.'))
        .collect();
    assert!(beside.is_empty(), "{beside:?}");
}

#[test]
fn globs_and_explicit_paths_name_records_uniquely() {
    let root = tempfile::tempdir().unwrap();
    let runs = root.path().join("RUNS");
    synth(&runs.join("a/run01.parquet"), 1, 30);
    synth(&runs.join("b/run01.parquet"), 2, 30);
    synth(&runs.join("b/deeper/run05.parquet"), 3, 30);
    fs::write(runs.join("b/notes.txt"), "not a record").unwrap();
    let out = root.path().join("by-glob");
    let pattern = format!("{}/**/*.parquet", runs.display());
    let (code, stdout, err) = campaign(&pattern, &out, &[]);
    assert!(code == 0 || code == 1, "{stdout}{err}");
    let s = read_json(&out.join("summary.json"));
    let names: Vec<&str> = s["records"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["record"].as_str().unwrap())
        .collect();
    // In path order (the pattern's matches sorted).
    assert_eq!(names, ["a_run01.parquet", "run05", "b_run01.parquet"]);
    for n in &names {
        assert!(out.join(n).join("summary.json").is_file(), "{n}");
    }

    // Explicit paths (one missing: listed with its error, exit 2).
    let out2 = root.path().join("by-path");
    let a = runs.join("a/run01.parquet");
    let c = runs.join("b/deeper/run05.parquet");
    let missing = runs.join("missing.parquet");
    let (code, _, err) = run(&[
        "evaluate",
        a.to_str().unwrap(),
        c.to_str().unwrap(),
        missing.to_str().unwrap(),
        "--criteria",
        SETS,
        "--out",
        out2.to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("missing.parquet"), "{err}");
    let (_, rows) = csv_rows(&out2.join("campaign.csv"));
    let mut seen: Vec<&str> = rows.iter().map(|r| r[0].as_str()).collect();
    seen.dedup();
    assert_eq!(seen, ["run01", "run05"]);

    // A pattern matching nothing is a usage error: exit 2, nothing written.
    let out3 = root.path().join("none");
    let (code, _, err) = campaign(&format!("{}/*.mf4", runs.display()), &out3, &[]);
    assert_eq!(code, 2);
    assert!(err.contains("no file matches"), "{err}");
    assert!(!out3.exists());
}

#[test]
fn records_that_do_not_fit_in_memory_fail_with_the_numbers_and_nothing_is_written() {
    let root = tempfile::tempdir().unwrap();
    let runs = three_records(root.path());
    let out = root.path().join("campaign");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_derail"))
        .args([
            "evaluate",
            runs.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .env("DERAIL_MEMORY_LIMIT", "1M")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("no record of the campaign could be read"),
        "{err}"
    );
    assert!(err.contains("of memory"), "{err}");
    assert!(!out.exists(), "nothing written");
}

#[test]
fn a_directory_of_other_files_is_refused_before_any_work() {
    let root = tempfile::tempdir().unwrap();
    let runs = three_records(root.path());
    let out = root.path().join("mine");
    fs::create_dir(&out).unwrap();
    fs::write(out.join("keep.txt"), "mine").unwrap();
    let (code, _, err) = campaign(runs.to_str().unwrap(), &out, &[]);
    assert_eq!(code, 2);
    assert!(err.contains("not a derail result directory"), "{err}");
    assert_eq!(fs::read_dir(&out).unwrap().count(), 1);
}

/// `href` values of `<a>` elements.
fn links(html: &str) -> Vec<String> {
    html.split("<a href=\"")
        .skip(1)
        .filter_map(|s| s.split('"').next())
        .map(str::to_string)
        .collect()
}

#[test]
fn index_html_renders_in_headless_chromium_and_its_links_resolve() {
    let root = tempfile::tempdir().unwrap();
    let runs = three_records(root.path());
    let out = root.path().join("campaign");
    let (code, _, err) = campaign(
        runs.to_str().unwrap(),
        &out,
        &["--report", "--series", "none"],
    );
    assert_eq!(code, 2, "{err}");
    let page = out.join("index.html");
    let html = fs::read_to_string(&page).unwrap();
    for outside in ["src=\"http", "href=\"http", "url(", "<link", "@import"] {
        assert!(!html.contains(outside), "offline: {outside}");
    }
    let hrefs = links(&html);
    assert_eq!(hrefs.len(), 2, "one link per readable record: {hrefs:?}");
    for h in &hrefs {
        assert!(h.ends_with("/report.html"), "{h}");
        assert!(out.join(h).is_file(), "{h} does not resolve");
    }
    // Worst first: records in descending order of their worst row (a
    // failure first, then value / limit; these sets' limits are maxima).
    let (_, rows) = csv_rows(&out.join("campaign.csv"));
    let mut rank: BTreeMap<String, (bool, f64)> = BTreeMap::new();
    for r in rows.iter().filter(|r| r[6] != "NOT JUDGED") {
        let u = r[4].parse::<f64>().unwrap() / r[5].parse::<f64>().unwrap();
        let cand = (r[6] == "FAIL", u);
        let e = rank.entry(r[0].clone()).or_insert(cand);
        if cand > *e {
            *e = cand;
        }
    }
    let mut expected: Vec<(&String, &(bool, f64))> = rank.iter().collect();
    expected.sort_by(|a, b| b.1.partial_cmp(a.1).unwrap());
    let shown: Vec<String> = hrefs
        .iter()
        .map(|h| h.trim_end_matches("/report.html").to_string())
        .collect();
    let expected: Vec<String> = expected.into_iter().map(|(n, _)| n.clone()).collect();
    assert_eq!(shown, expected, "records worst first");
    let s = read_json(&out.join("summary.json"));
    assert!(html.contains("run03") && html.contains("could not be read"));

    let state = inspect(&page, root.path());
    assert!(state.height > 0, "the page's script did not run");
    assert!(state.console.is_empty(), "console: {:?}", state.console);
    let criteria: Vec<&Value> = s["worst"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|w| w["value"].is_number())
        .collect();
    assert_eq!(
        state.charts.len(),
        criteria.len(),
        "one chart per judged criterion"
    );
    for c in &state.charts {
        assert!(
            c.points > 0 && c.drawn == c.points && c.status == "ok",
            "chart {c:?}"
        );
        assert!(c.rect[2] > 400 && c.rect[3] > 150, "chart {c:?}");
    }
}
