//! `derail simulate` and `derail sweep` on vehicle scenarios end to end
//! (issue #15): the record with every wheel's forces and rise channel,
//! `derail evaluate --criteria rtri-turnout` judging it, `summary.json`'s
//! rise statistics, the Fig. 6 chart on the paper's axes, and refused
//! inputs (exit code 2, the numbers in the message). Runs are shortened by
//! `--set` so the suite stays fast.

mod common;
use common::{derail, read_json};

use derail_io::table_reader::{ColumnKind, read_table};
use std::path::{Path, PathBuf};

fn repo(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(path)
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The fig6-turnout passage from 3 m before the tip to 2 m after, with
/// half a second of settling.
fn short() -> Vec<String> {
    [
        "--set",
        "running.start_s_m=-3.0",
        "--set",
        "running.end_s_m=2.0",
        "--set",
        "solver.settle_s=0.5",
    ]
    .map(String::from)
    .to_vec()
}

fn args<'a>(head: &[&'a str], tail: &'a [String]) -> Vec<&'a str> {
    head.iter()
        .copied()
        .chain(tail.iter().map(String::as_str))
        .collect()
}

#[test]
fn simulate_writes_the_record_evaluate_judges_and_the_rise_summary() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    let scenario = repo("scenarios/fig6-turnout.toml");
    let tail = short();
    let o = derail(&args(
        &[
            "simulate",
            s(&scenario),
            "--out",
            s(&run),
            "--plot",
            "--set",
            "running.speed_kmh=20",
        ],
        &tail,
    ));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary = read_json(&run.join("summary.json"));
    let wheels = summary["wheels"].as_array().unwrap();
    assert_eq!(wheels.len(), 8);
    for w in wheels {
        for key in [
            "max_rise_m",
            "climb_start_s_m",
            "climb_distance_m",
            "mean_rise_velocity_m_s",
            "derailed",
        ] {
            assert!(w.get(key).is_some(), "{key} missing in {w}");
        }
    }
    let k = summary["static_k"][0].as_f64().unwrap();
    assert!((k / 0.4 - 1.0).abs() < 0.01, "K {k}");
    assert!(run.join("chart.svg").is_file());
    // The record: forces and rise of every wheel, in SI.
    let mut names = vec!["time".to_string(), "distance".to_string()];
    for a in 1..=4 {
        for side in ["L", "R"] {
            for q in ["Y", "Q", "X", "Z"] {
                names.push(format!("{q}{a}{side}"));
            }
        }
    }
    let select: Vec<(&str, ColumnKind)> = names
        .iter()
        .map(|n| (n.as_str(), ColumnKind::Number))
        .collect();
    let table = read_table(&run.join("record.parquet"), &select).unwrap();
    let z = table.numbers("Z1R").unwrap();
    let max = z.iter().flatten().fold(f64::NEG_INFINITY, |a, &b| a.max(b));
    let reported = wheels.iter().find(|w| w["wheel"] == "1R").unwrap()["max_rise_m"]
        .as_f64()
        .unwrap();
    assert!((max - reported).abs() < 1e-12, "{max} against {reported}");
    assert!(max < 0.05, "rise in metres: {max}");
    // derail evaluate judges the simulated record with rtri-turnout.
    let eval = dir.path().join("eval");
    let o = derail(&[
        "evaluate",
        s(&run.join("record.parquet")),
        "--criteria",
        "rtri-turnout",
        "--out",
        s(&eval),
    ]);
    let code = o.status.code();
    assert!(
        code == Some(0) || code == Some(1),
        "{code:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let verdicts = read_json(&eval.join("summary.json"));
    let text = verdicts.to_string();
    assert!(
        text.contains("rtri-turnout") && text.contains("4R"),
        "{text:.400}"
    );
    // Its rise channels give every wheel the simulation's rise statistics
    // (one definition, derail_criteria::rise_statistics). Distances are the
    // record's, the leading axle's: equal for axle 1, a constant offset for
    // the others, so their differences (the climb distance) agree.
    let rise = verdicts["rise"].as_array().unwrap();
    assert_eq!(rise.len(), 8);
    let mut climbed = 0;
    for w in wheels {
        let id = w["wheel"].as_str().unwrap();
        let e = rise.iter().find(|r| r["wheel"] == id).unwrap();
        let mut keys = vec![
            "max_rise_m",
            "max_rise_t_s",
            "climb_start_t_s",
            "climb_time_s",
            "climb_distance_m",
            "mean_rise_velocity_m_s",
        ];
        if id.starts_with('1') {
            keys.extend(["max_rise_s_m", "climb_start_s_m"]);
        }
        for key in keys {
            match (e[key].as_f64(), w[key].as_f64()) {
                (Some(a), Some(b)) => {
                    assert!(
                        (a - b).abs() <= 1e-9 * (1.0 + b.abs()),
                        "{id} {key}: {a} against {b}"
                    )
                }
                (a, b) => assert_eq!(a, b, "{id} {key}"),
            }
        }
        climbed += usize::from(w["mean_rise_velocity_m_s"].is_number());
    }
    assert!(
        climbed >= 1,
        "no wheel climbed: the comparison would be empty"
    );
}

#[test]
fn sweep_draws_fig6_on_the_paper_s_axes() {
    let dir = tempfile::tempdir().unwrap();
    // Two ratios at two speeds, short passages.
    let track = repo("scenarios/tracks/turnout-no8.toml");
    let file = dir.path().join("fig6-small.toml");
    std::fs::write(
        &file,
        format!(
            r#"model = "vehicle"
name = "fig6-small"
track = "{}"
[running]
speed_kmh = 20.0
start_s_m = -3.0
end_s_m = 2.0
[solver]
settle_s = 0.5
[sweep]
plot = "fig6"
[[sweep.axis]]
key = "unbalance.k"
values = [1.0, 0.4]
[[sweep.axis]]
key = "running.speed_kmh"
values = [15.0, 25.0]
"#,
            track.display()
        ),
    )
    .unwrap();
    let out = dir.path().join("out");
    let o = derail(&["sweep", s(&file), "--out", s(&out), "-j", "2", "--plot"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(out.join("fig6.svg")).unwrap();
    for needle in [
        "running speed v (km/h)",
        "mean velocity of wheel rise z/t (m/s)",
        "K = 1/1",
        "K = 1/2.5",
        "\n40.0\n",
        "\n0.1\n",
    ] {
        assert!(svg.contains(needle), "{needle} not in fig6.svg");
    }
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert_eq!(
        header,
        "case,unbalance.k,running.speed_kmh,max_rise_m,climb_start_s_m,climb_distance_m,mean_rise_velocity_m_s,derailed,yq_max,static_k_axle1,status"
    );
    assert_eq!(csv.lines().count(), 5);
}

#[test]
fn refused_inputs_exit_2_with_the_numbers() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = repo("scenarios/fig6-turnout.toml");
    let run = dir.path().join("x");
    let cases: [(&str, &[&str]); 5] = [
        ("solver.time_step_s=1e-9", &["time step", "1e-9", "1e-5"]),
        ("running.end_s_m=1e9", &["time steps", "at most"]),
        ("running.speed_kmh=-5", &["speed", "range"]),
        ("vehicle.car_body_mass_kg=1e9", &["car body mass", "range"]),
        ("unbalance.k=0.01", &["static wheel load ratio", "range"]),
    ];
    for (set, needles) in cases {
        let o = derail(&["simulate", s(&scenario), "--out", s(&run), "--set", set]);
        assert_eq!(o.status.code(), Some(2), "{set}");
        let err = String::from_utf8_lossy(&o.stderr);
        for n in needles {
            assert!(err.contains(n), "{set}: `{n}` not in {err}");
        }
        assert!(!run.exists(), "{set}: output written");
    }
    // A sweep axis with too many values, and a missing track file.
    let file = dir.path().join("big.toml");
    let text = std::fs::read_to_string(&scenario).unwrap();
    let track = repo("scenarios/tracks/turnout-no8.toml");
    let text = text.replace(
        "track = \"tracks/turnout-no8.toml\"",
        &format!("track = \"{}\"", track.display()),
    );
    std::fs::write(
        &file,
        format!("{text}\n[sweep]\n[[sweep.axis]]\nkey = \"running.speed_kmh\"\nfrom = 5.0\nto = 40.0\nstep = 1e-9\n"),
    )
    .unwrap();
    let o = derail(&["sweep", s(&file), "--out", s(&run)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("at most"));
    let missing = dir.path().join("missing.toml");
    std::fs::write(
        &missing,
        text.replace(&track.display().to_string(), "nowhere.toml"),
    )
    .unwrap();
    let o = derail(&["simulate", s(&missing), "--out", s(&run)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("nowhere.toml"));
}
