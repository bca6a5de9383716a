//! End to end: `derail synth` plants known features, `derail evaluate`
//! must recover them (issue #2 acceptance), and bad input must exit with
//! code 2 without writing results.
//!
//! Expected values come from the generator's closed-form truth (printed by
//! `derail synth --truth`) or are computed here from the raw arrays of the
//! written record, never from the evaluation's own code.

mod common;
use common::{derail, read_json};

use serde_json::Value;
use std::path::PathBuf;
use std::process::Output;

struct Case {
    _dir: tempfile::TempDir,
    record: PathBuf,
    truth: Value,
    out: PathBuf,
}

fn synth_and_evaluate(criteria: &str) -> (Case, Output) {
    let dir = tempfile::tempdir().unwrap();
    let record = dir.path().join("r.parquet");
    let truth_path = dir.path().join("truth.json");
    let o = derail(&[
        "synth",
        "--out",
        record.to_str().unwrap(),
        "--truth",
        truth_path.to_str().unwrap(),
    ]);
    assert!(
        o.status.success(),
        "synth: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let out = dir.path().join("out");
    let o = derail(&[
        "evaluate",
        record.to_str().unwrap(),
        "--criteria",
        criteria,
        "--out",
        out.to_str().unwrap(),
    ]);
    let truth = read_json(&truth_path);
    (
        Case {
            _dir: dir,
            record,
            truth,
            out,
        },
        o,
    )
}

fn wheel<'a>(summary: &'a Value, id: &str) -> &'a Value {
    summary["wheels"]
        .as_array()
        .unwrap()
        .iter()
        .find(|w| w["id"] == id)
        .unwrap_or_else(|| panic!("wheel {id}"))
}

fn verdicts<'a>(summary: &'a Value, preset: &str, criterion: &str) -> Vec<&'a Value> {
    summary["verdicts"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|v| v["preset"] == preset && v["criterion"] == criterion)
        .collect()
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// Time with `Q <= q_eps`, crossings interpolated linearly, computed here from
/// the record's raw samples.
fn unloaded_time(t: &[f64], q: &[f64], q_eps: f64) -> f64 {
    let mut total = 0.0;
    for i in 1..t.len() {
        let (a, b) = (q[i - 1] - q_eps, q[i] - q_eps);
        let dt = t[i] - t[i - 1];
        total += match (a <= 0.0, b <= 0.0) {
            (true, true) => dt,
            (false, false) => 0.0,
            (true, false) => dt * a / (a - b),
            (false, true) => dt * b / (b - a),
        };
    }
    total
}

#[test]
fn evaluate_recovers_the_planted_features() {
    let (case, o) = synth_and_evaluate("rtri-dynamic,rtri-turnout");
    // The planted pulse lasts 30 ms over 1.0 > 15 ms: a criterion fails, exit 1.
    assert_eq!(
        o.status.code(),
        Some(1),
        "stderr: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let s = read_json(&case.out.join("summary.json"));
    let truth = &case.truth;
    assert_eq!(s["criteria_set"], "rtri-dynamic,rtri-turnout");
    assert_eq!(s["input"]["samples"], truth["samples"]);
    assert_eq!(s["input"]["sha256"].as_str().unwrap().len(), 64);

    // Peak Y/Q: the clean trapezoid's top is the record's maximum.
    let pw = truth["pulse"]["wheel"].as_str().unwrap();
    let w = wheel(&s, pw);
    assert!(
        (f(&w["yq_max"]) - f(&truth["pulse"]["peak_yq"])).abs() < 1e-9,
        "yq_max {}",
        w["yq_max"]
    );
    assert!((f(&w["yq_max_t_s"]) - f(&truth["pulse"]["peak_t_s"])).abs() <= 0.006);
    assert!(
        (f(&w["yq_max_s_m"]) - f(&truth["pulse"]["peak_s_m"])).abs()
            <= 0.006 * f(&truth["speed_m_s"])
    );

    // t0 over the 70 deg limit 1.0: the closed-form 30 ms, resolved far below
    // the 1 ms sample interval (issue: within one sample interval / 10).
    let want = f(&truth["pulse"]["over_1_0"]["duration_s"]);
    let t0 = f(&w["t0_s"]);
    assert!((t0 - want).abs() < 1e-4, "t0 {t0} vs planted {want}");
    let dynamic = verdicts(&s, "rtri-dynamic", "yq_t0");
    assert_eq!(dynamic.len(), 4);
    let failing: Vec<&str> = dynamic
        .iter()
        .filter(|v| v["pass"] == false)
        .map(|v| v["wheel"].as_str().unwrap())
        .collect();
    assert_eq!(failing, vec![pw]);

    // Turnout set: t0 over 0.8 is the planted 50 ms (< 150 ms passes) and the
    // peak 1.2 >= 1.1 fails its instantaneous limit.
    let over08 = f(&truth["pulse"]["over_0_8"]["duration_s"]);
    let v = verdicts(&s, "rtri-turnout", "yq_t0")
        .into_iter()
        .find(|v| v["wheel"] == pw)
        .unwrap();
    assert!(
        (f(&v["value"]) - over08).abs() < 1e-4,
        "t0 over 0.8 {} vs {over08}",
        v["value"]
    );
    assert_eq!(v["pass"], true);
    let v = verdicts(&s, "rtri-turnout", "yq_max")
        .into_iter()
        .find(|v| v["wheel"] == pw)
        .unwrap();
    assert_eq!(v["pass"], false);

    // The lift: Q = 0 for the planted time, within the unloaded time that
    // the 1 % threshold adds on the tapers, which we recompute from the file.
    let lw = truth["lift"]["wheel"].as_str().unwrap();
    let w = wheel(&s, lw);
    let zero = f(&truth["lift"]["zero_load_s"]);
    let unloaded = f(&w["unloaded_s"]);
    let loaded = derail_io::read_record(&case.record, &derail_io::ReadOptions::default()).unwrap();
    let ch = loaded
        .record
        .wheels
        .iter()
        .find(|c| c.id.to_string() == lw)
        .unwrap();
    let q_eps = 0.01 * ch.q0.unwrap();
    let expect = unloaded_time(&loaded.record.time, &ch.q, q_eps);
    assert!(
        unloaded >= zero,
        "unloaded {unloaded} < zero-load time {zero}"
    );
    assert!(
        (unloaded - expect).abs() < 1e-9,
        "unloaded {unloaded} vs recomputed {expect}"
    );
    assert!(
        (f(&w["dq_q0_max"]) - 1.0).abs() < 1e-12,
        "Q = 0 gives dQ/Q0 = 1"
    );
    // The lift is short: its run (unloaded time counted) passes the 15 ms rule.
    let v = verdicts(&s, "rtri-dynamic", "yq_t0")
        .into_iter()
        .find(|v| v["wheel"] == lw)
        .unwrap();
    assert_eq!(v["pass"], true);
    assert!(f(&v["value"]) >= unloaded - 1e-12);

    // K: the planted static unbalance of every axle.
    for k in truth["k_ratio"].as_array().unwrap() {
        let axle = s["axles"]
            .as_array()
            .unwrap()
            .iter()
            .find(|a| a["axle"] == k["axle"])
            .unwrap();
        assert!(
            (f(&axle["k_ratio"]) - f(&k["k"])).abs() < 1e-9,
            "K {} vs planted {}",
            axle["k_ratio"],
            k["k"]
        );
    }

    // events.csv has the pulse's runs and the lift's run.
    let events = std::fs::read_to_string(case.out.join("events.csv")).unwrap();
    assert!(
        events
            .starts_with("preset,criteria,filter,wheel,limit,start_t_s,end_t_s,duration_s,peak_yq")
    );
    assert!(
        events
            .lines()
            .filter(|l| l.contains(&format!(",{pw},")))
            .count()
            >= 2
    );
    // The default run writes no series (issue #13 §4); --series parquet
    // writes them, the smv grid from the 2 m / 0.5 m window.
    assert!(!case.out.join("series.parquet").exists());
    assert!(!case.out.join("smv.parquet").exists());
    let with = case.out.with_file_name("with-series");
    let o = derail(&[
        "evaluate",
        case.record.to_str().unwrap(),
        "--criteria",
        "rtri-dynamic,rtri-turnout",
        "--series",
        "parquet",
        "--out",
        with.to_str().unwrap(),
    ]);
    assert!(o.status.code().is_some_and(|c| c < 2));
    assert!(with.join("series.parquet").is_file());
    assert!(with.join("smv.parquet").is_file());
}

#[test]
fn bad_input_exits_2_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("bad.csv");
    std::fs::write(
        &csv,
        "time,Y1L,Q1L,Y1R,Q1R\n0.0,1,58800,1,58800\n0.001,1,58800,1,58800\n0.001,1,58800,1,58800\n",
    )
    .unwrap();
    for (args, needle) in [
        (vec!["evaluate", "missing.parquet"], "missing.parquet"),
        (
            vec![
                "evaluate",
                csv.to_str().unwrap(),
                "--q0",
                "58800",
                "--flange-angle",
                "70",
            ],
            "row",
        ),
        (
            vec![
                "evaluate",
                csv.to_str().unwrap(),
                "--criteria",
                "no-such-set",
            ],
            "no-such-set",
        ),
    ] {
        let out = dir.path().join("out");
        let mut a = args.clone();
        a.extend(["--out", out.to_str().unwrap()]);
        let o = derail(&a);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!out.exists(), "{args:?} wrote a result directory");
    }
}

#[test]
fn csv_record_needs_q0_and_flange_angle() {
    let dir = tempfile::tempdir().unwrap();
    let record = dir.path().join("r.csv");
    let o = derail(&[
        "synth",
        "--out",
        record.to_str().unwrap(),
        "--duration",
        "5",
    ]);
    assert!(o.status.success());
    let o = derail(&["evaluate", record.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("--q0") || err.contains("flange"), "{err}");
    let o = derail(&[
        "evaluate",
        record.to_str().unwrap(),
        "--q0",
        "58800",
        "--flange-angle",
        "70",
    ]);
    assert!(
        o.status.code() == Some(0) || o.status.code() == Some(1),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// The bare value `derail limits ...` prints (a command line as one string).
fn limit(cmd: &str) -> f64 {
    let args: Vec<&str> = cmd.split_whitespace().collect();
    let o = derail(&args);
    assert!(
        o.status.success(),
        "{cmd}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8_lossy(&o.stdout).trim().parse().unwrap()
}

#[test]
fn limits_print_the_hand_computed_values() {
    // Nadal (eq. 1): (tan a - mu) / (1 + mu tan a), by hand in the test.
    let nadal = |a: f64, mu: f64| {
        let t = a.to_radians().tan();
        (t - mu) / (1.0 + mu * t)
    };
    for (a, mu, rounded) in [(60.0, 0.3, 0.942), (70.0, 0.3, 1.342), (75.0, 0.5, 1.128)] {
        let v = limit(&format!("limits nadal --flange-angle {a} --mu {mu}"));
        assert!(
            (v - nadal(a, mu)).abs() < 1e-6 && (v - rounded).abs() < 5e-4,
            "{a} {mu}: {v}"
        );
        let w = limit(&format!("limits weinstock --flange-angle {a} --mu {mu}"));
        assert!((w - nadal(a, mu) - mu).abs() < 1e-6);
    }
    // eq. (2), docs/paper.md check value: 60 deg, tread 1/20, mu 0.2, Fy 0 -> 0.637.
    let v = limit("limits dq --flange-angle 60 --tread-slope 1/20 --mu 0.2");
    assert!((v - 0.637).abs() < 5e-4, "{v}");
    // Fy needs the axle load; a positive Fy lowers the limit by 2 Fy / (W (lL + lR)).
    let o = derail(&[
        "limits",
        "dq",
        "--flange-angle",
        "60",
        "--tread-slope",
        "0.05",
        "--mu",
        "0.2",
        "--fy",
        "10000",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let w = limit(
        "limits dq --flange-angle 60 --tread-slope 0.05 --mu 0.2 --fy 10000 --axle-load 100000",
    );
    let ll = nadal(60.0, 0.2);
    let lr = (0.05 + 0.2) / (1.0 - 0.2 * 0.05);
    assert!((w - (v - 2.0 * 0.1 / (ll + lr))).abs() < 1e-5, "{w}");
}
