//! `derail simulate` and `derail sweep` end to end (issue #5): the commands
//! as the issue writes them (shortened by `--set` so the suite stays fast),
//! the files they write, `derail evaluate` reading the simulated record, and
//! the errors on bad input (exit code 2, a message naming the culprit).

mod common;
use common::derail;

use std::path::{Path, PathBuf};
use std::process::Output;

fn ok(o: &Output) {
    assert!(
        o.status.success(),
        "derail failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

fn scenario(name: &str) -> String {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenarios")
        .join(name);
    assert!(p.is_file(), "scenario file missing: {}", p.display());
    p.to_string_lossy().into_owned()
}

fn json(path: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap()
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn simulate_writes_the_record_evaluate_reads_and_the_summary() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    let o = derail(&[
        "simulate",
        &scenario("fig10b.toml"),
        "--out",
        s(&run),
        "--plot",
        "--set",
        "duration_s=0.3",
        "--set",
        "solver.settle_s=0.05",
    ]);
    ok(&o);
    let summary = json(&run.join("summary.json"));
    for key in [
        "max_rise_m",
        "t0_s",
        "yq_max",
        "effective_duration_s",
        "climb_start_t_s",
        "climb_start_mx_Nm",
    ] {
        assert!(summary.get(key).is_some(), "summary.json lacks {key}");
    }
    assert_eq!(
        summary["status"], "no_climb",
        "0.3 s of the ramp is far from the climb"
    );
    assert!(summary["t0_s"].as_f64().unwrap() >= 0.0);
    assert!(std::fs::metadata(run.join("chart.svg")).unwrap().len() > 10_000);
    // `derail evaluate` reads the record as written (Q0, flange angle and the
    // auxiliary units from the Parquet metadata) and finds the same t0.
    let eval = dir.path().join("eval");
    let o = derail(&[
        "evaluate",
        s(&run.join("record.parquet")),
        "--criteria",
        "rtri-dynamic",
        "--out",
        s(&eval),
    ]);
    assert_ne!(
        o.status.code(),
        Some(2),
        "evaluate refused the record: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let evaluated = json(&eval.join("summary.json"));
    let wheels = evaluated["wheels"].as_array().unwrap();
    let left = wheels
        .iter()
        .find(|w| w["id"] == "1L")
        .expect("wheel 1L evaluated");
    let t0 = left["t0_s"].as_f64().unwrap();
    assert!(
        (t0 - summary["t0_s"].as_f64().unwrap()).abs() < 1e-12,
        "evaluate t0 {t0}"
    );
    // ... and the rise of the flanging wheel from its rise channel Z1L, as
    // the simulation's summary has it.
    let rise = evaluated["rise"].as_array().unwrap();
    assert_eq!(rise.len(), 2, "Z1L and Z1R: {rise:?}");
    let z = rise.iter().find(|r| r["wheel"] == "1L").unwrap();
    assert_eq!(z["channel"], "Z1L");
    for key in ["max_rise_m", "max_rise_t_s"] {
        let (a, b) = (z[key].as_f64().unwrap(), summary[key].as_f64().unwrap());
        assert!((a - b).abs() < 1e-12, "{key}: evaluate {a}, simulate {b}");
    }
}

#[test]
fn sweep_runs_every_case_and_writes_one_row_each() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("small.toml");
    // Four short cases of the Fig. 11 set-up.
    let text = std::fs::read_to_string(scenario("fig11.toml")).unwrap();
    let head = text.split("[sweep]").next().unwrap();
    let small = format!(
        "{head}[sweep]\nplot = \"fig11\"\n[[sweep.axis]]\nkey = \"running.speed_kmh\"\nvalues = [300.0, 500.0]\n[[sweep.axis]]\nkey = \"protuberance.height_m\"\nvalues = [0.5e-3, 2.0e-3]\n"
    )
    .replace("duration_s = 0.25", "duration_s = 0.1");
    std::fs::write(&file, small).unwrap();
    let out = dir.path().join("sweep");
    let o = derail(&["sweep", s(&file), "--out", s(&out), "-j", "2", "--plot"]);
    ok(&o);
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    for col in [
        "case",
        "running.speed_kmh",
        "protuberance.height_m",
        "max_rise_m",
        "t0_s",
        "yq_max",
        "effective_duration_s",
        "climb_start_t_s",
        "climb_start_mx_Nm",
        "status",
    ] {
        assert!(header.contains(&col), "sweep.csv lacks {col}: {header:?}");
    }
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 4);
    let speed = header
        .iter()
        .position(|&c| c == "running.speed_kmh")
        .unwrap();
    let speeds: Vec<&str> = rows.iter().map(|r| r[speed]).collect();
    assert_eq!(
        speeds,
        ["300.0", "300.0", "500.0", "500.0"],
        "the last axis varies fastest"
    );
    assert!(out.join("sweep.parquet").is_file() && out.join("fig11.svg").is_file());
    let meta = json(&out.join("sweep.json"));
    assert_eq!(meta["cases"], 4);
    assert_eq!(meta["counts"]["failed"], 0);
}

#[test]
fn bad_input_is_exit_2_naming_the_culprit() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x");
    let cases: [(&[&str], &str); 4] = [
        (
            &["simulate", "no/such/scenario.toml", "--out", s(&out)],
            "no/such/scenario.toml",
        ),
        (
            &[
                "simulate",
                &scenario("fig10a.toml"),
                "--out",
                s(&out),
                "--set",
                "running.sped_kmh=100",
            ],
            "sped_kmh",
        ),
        (
            &[
                "simulate",
                &scenario("fig10a.toml"),
                "--out",
                s(&out),
                "--set",
                "running.speed_kmh",
            ],
            "KEY=VALUE",
        ),
        (
            &["sweep", &scenario("fig10a.toml"), "--out", s(&out)],
            "[sweep]",
        ),
    ];
    for (args, culprit) in cases {
        let o = derail(args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(culprit), "{args:?}: {err}");
    }
    assert!(!out.exists(), "nothing is written on bad input");
}
