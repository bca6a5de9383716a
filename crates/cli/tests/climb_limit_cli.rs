//! `derail climb-limit` end to end: both example commands of issue #4 on
//! reduced ranges, the CSV contract, the overrides, and bad input (exit
//! code 2 with a message naming the flag).

mod common;
use common::derail;

use std::collections::HashMap;
use std::path::Path;

fn succeed(args: &[&str]) {
    let o = derail(args);
    assert!(
        o.status.success(),
        "derail {args:?} failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

fn fails_naming(args: &[&str], needle: &str) {
    let o = derail(args);
    assert_eq!(
        o.status.code(),
        Some(2),
        "derail {args:?} should fail with exit code 2"
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains(needle),
        "stderr of {args:?} does not name {needle:?}: {err}"
    );
}

type Row = HashMap<String, String>;

/// The CSV's rows by column name (the last column, `detail`, may be quoted).
fn read_csv(path: &Path) -> (Vec<String>, Vec<Row>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| {
            let cells: Vec<&str> = l.splitn(header.len(), ',').collect();
            assert_eq!(cells.len(), header.len(), "row {l:?}");
            header
                .iter()
                .cloned()
                .zip(cells.iter().map(|c| c.to_string()))
                .collect()
        })
        .collect();
    (header, rows)
}

fn num(row: &Row, key: &str) -> f64 {
    row[key]
        .parse()
        .unwrap_or_else(|_| panic!("{key} = {:?} is not a number", row[key]))
}

const CONTRACT: [&str; 5] = ["aoa_mrad", "fy_kN", "xq", "yq_limit", "dq_q0_limit"];

#[test]
fn fig2_command_on_a_reduced_range() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, svg) = (dir.path().join("fig2.csv"), dir.path().join("fig2.svg"));
    succeed(&[
        "climb-limit",
        "--wheel",
        "shinkansen-70",
        "--aoa",
        "-4:4:2",
        "--fy",
        "0,50",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    let (header, rows) = read_csv(&csv);
    for c in CONTRACT.iter().chain(&[
        "status",
        "nadal",
        "eq2",
        "mx_kNm",
        "flange_N_kN",
        "flange_xi",
        "flange_eta",
        "flange_spin_per_m",
        "tread_N_kN",
    ]) {
        assert!(header.iter().any(|h| h == c), "column {c} missing");
    }
    assert_eq!(rows.len(), 10);
    // Ordered by Fy, then angle of attack.
    assert_eq!(
        (num(&rows[0], "fy_kN"), num(&rows[0], "aoa_mrad")),
        (0.0, -4.0)
    );
    assert_eq!(
        (num(&rows[9], "fy_kN"), num(&rows[9], "aoa_mrad")),
        (50.0, 4.0)
    );
    for r in &rows {
        match r["status"].as_str() {
            "converged" => {
                let a = num(r, "flange_angle_deg").to_radians();
                let yq = num(r, "yq_limit");
                assert!(
                    yq > num(r, "nadal") && (yq < a.tan() || num(r, "aoa_mrad") < 0.0),
                    "{r:?}"
                );
                assert!((0.0..=1.0).contains(&num(r, "dq_q0_limit")));
                assert!((num(r, "flange_Q_kN") + num(r, "tread_Q_kN") - 117.6).abs() < 1e-6);
            }
            "no_flange_contact" => {
                assert!(
                    r["yq_limit"].is_empty() && !r["detail"].is_empty() && !r["nadal"].is_empty(),
                    "{r:?}"
                );
                assert!(num(r, "aoa_mrad") < 0.0 && num(r, "fy_kN") == 0.0);
            }
            other => panic!("unexpected status {other}: {r:?}"),
        }
    }
    let plot = std::fs::read_to_string(&svg).unwrap();
    assert!(plot.starts_with("<svg") && plot.contains("dQ/Q0 (%)") && plot.contains("Nadal"));
}

#[test]
fn fig3_command_on_a_reduced_range() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, svg) = (dir.path().join("fig3.csv"), dir.path().join("fig3.svg"));
    succeed(&[
        "climb-limit",
        "--wheel",
        "conventional-60",
        "--aoa",
        "0,2,10",
        "--xq",
        "-0.6:0.6:0.3",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    let (header, rows) = read_csv(&csv);
    for c in CONTRACT {
        assert!(header.iter().any(|h| h == c), "column {c} missing");
    }
    assert_eq!(rows.len(), 15);
    let xqs: Vec<f64> = rows[..5].iter().map(|r| num(r, "xq")).collect();
    assert_eq!(xqs, [-0.6, -0.3, 0.0, 0.3, 0.6]);
    for r in &rows {
        assert!(r["fy_kN"].is_empty() && r["dq_q0_limit"].is_empty() && r["eq2"].is_empty());
        assert!(
            matches!(r["status"].as_str(), "converged" | "saturated"),
            "{r:?}"
        );
        assert!(
            (num(r, "flange_N_kN") - 30.0).abs() < 1e-9
                && (num(r, "flange_radius_m") - 0.439).abs() < 2e-4
        );
    }
    // Lowest Y/Q at 10 mrad and X/Q = 0.
    let lowest = rows
        .iter()
        .min_by(|a, b| num(a, "yq_limit").total_cmp(&num(b, "yq_limit")))
        .unwrap();
    assert_eq!((num(lowest, "aoa_mrad"), num(lowest, "xq")), (10.0, 0.0));
    assert!(std::fs::read_to_string(&svg).unwrap().contains("X/Q"));
    // Beyond what the contact transmits: the saturated state, said so.
    let over = dir.path().join("over.csv");
    succeed(&[
        "climb-limit",
        "--wheel",
        "conventional-60",
        "--aoa",
        "10",
        "--xq",
        "0.8",
        "--out",
        over.to_str().unwrap(),
    ]);
    let (_, rows) = read_csv(&over);
    assert_eq!(rows[0]["status"], "saturated");
    assert!(num(&rows[0], "xq_result") < 0.62 && rows[0]["detail"].contains("exceeds"));
}

#[test]
fn overrides_reach_the_model() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("o.csv");
    let out = csv.to_str().unwrap();
    succeed(&[
        "climb-limit",
        "--wheel",
        "shinkansen-70",
        "--aoa",
        "0",
        "--fy",
        "25",
        "--flange-angle",
        "65",
        "--mu",
        "0.25",
        "--fz",
        "100000",
        "--no-spin",
        "--creep",
        "linear-saturated",
        "--out",
        out,
    ]);
    let (_, rows) = read_csv(&csv);
    let r = &rows[0];
    let angle = num(r, "flange_angle_deg");
    assert!((angle - 65.0).abs() < 0.5, "{angle}");
    // No spin, no lateral creepage: Y/Q = tan of the contact angle.
    assert!((num(r, "yq_limit") / angle.to_radians().tan() - 1.0).abs() < 1e-6);
    assert!((num(r, "flange_Q_kN") + num(r, "tread_Q_kN") - 100.0).abs() < 1e-6);
    let nadal = (angle.to_radians().tan() - 0.25) / (1.0 + 0.25 * angle.to_radians().tan());
    assert!((num(r, "nadal") - nadal).abs() < 1e-9);
    succeed(&[
        "climb-limit",
        "--wheel",
        "conventional-60",
        "--aoa",
        "0",
        "--xq",
        "0",
        "--radius",
        "0.45",
        "--normal-force",
        "20000",
        "--tread-slope",
        "0.025",
        "--out",
        out,
    ]);
    let (_, rows) = read_csv(&csv);
    assert!(
        (num(&rows[0], "flange_radius_m") - 0.45).abs() < 1e-6
            && (num(&rows[0], "flange_N_kN") - 20.0).abs() < 1e-9
    );
}

#[test]
fn bad_input_names_the_flag() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("x.csv");
    let out = csv.to_str().unwrap();
    let base = |extra: &[&'static str]| {
        let mut v = vec!["climb-limit", "--wheel", "shinkansen-70", "--out", out];
        v.extend_from_slice(extra);
        v
    };
    fails_naming(&base(&["--aoa", "0:10:0"]), "--aoa");
    fails_naming(&base(&["--aoa", "0,abc"]), "--aoa");
    fails_naming(&base(&["--aoa", "10:0:1"]), "--aoa");
    fails_naming(&base(&["--aoa", "0", "--fy", "1:2"]), "--fy");
    fails_naming(&base(&["--aoa", "0", "--xq", "0", "--fy", "10"]), "--fy");
    fails_naming(&base(&["--aoa", "0", "--mu", "-1"]), "friction");
    fails_naming(&base(&["--aoa", "0", "--fz", "-5"]), "axle load");
    fails_naming(
        &base(&["--aoa", "0", "--flange-angle", "20"]),
        "flange angle",
    );
    fails_naming(
        &["climb-limit", "--wheel", "tgv", "--aoa", "0", "--out", out],
        "shinkansen-70",
    );
    assert!(!csv.exists(), "nothing is written on bad input");
}

/// Issue #11, section 7: the reported command failed at 65 deg ("the pose
/// did not converge in 40 iterations") while 64.9 and 65.1 deg worked; now
/// all three give converged points.
#[test]
fn the_reported_flange_angle_converges() {
    let dir = tempfile::tempdir().unwrap();
    for angle in ["64.9", "65", "65.1"] {
        let csv = dir.path().join(format!("c{angle}.csv"));
        succeed(&[
            "climb-limit",
            "--wheel",
            "conventional-60",
            "--flange-angle",
            angle,
            "--mu",
            "0.4",
            "--aoa",
            "0,40",
            "--fy",
            "0",
            "--out",
            csv.to_str().unwrap(),
        ]);
        let (_, rows) = read_csv(&csv);
        assert_eq!(rows.len(), 2);
        for r in &rows {
            assert_eq!(r["status"], "converged", "{angle} deg: {r:?}");
            let a = num(r, "flange_angle_deg");
            assert!((a - angle.parse::<f64>().unwrap()).abs() < 0.2, "{r:?}");
        }
    }
}

/// An Fy beyond the largest the critical state holds (the right wheel
/// unloaded) is a saturated row with its reason and the state at that
/// largest Fy: the right tread carries nothing, the flanging wheel the axle
/// load (98 kN); below it the rows converge.
#[test]
fn a_lateral_force_beyond_the_state_is_saturated() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("sat.csv");
    let svg = dir.path().join("sat.svg");
    succeed(&[
        "climb-limit",
        "--wheel",
        "conventional-60",
        "--flange-angle",
        "55",
        "--mu",
        "0.6",
        "--aoa",
        "40",
        "--fy",
        "30,50",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    let (_, rows) = read_csv(&csv);
    assert_eq!(rows[0]["status"], "converged", "{:?}", rows[0]);
    let sat = &rows[1];
    assert_eq!(sat["status"], "saturated", "{sat:?}");
    assert!(num(sat, "tread_N_kN").abs() < 1e-2, "{sat:?}");
    assert!((num(sat, "flange_Q_kN") - 98.0).abs() < 1e-2, "{sat:?}");
    assert!(
        sat["detail"].contains("exceeds the largest lateral force"),
        "{sat:?}"
    );
    assert!(num(sat, "fy_kN") == 50.0);
}
