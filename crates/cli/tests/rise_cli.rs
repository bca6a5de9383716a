//! The wheel-rise channels in `derail evaluate` (issue #15 section 3): a
//! constructed record whose climb start, climb distance and mean rise
//! velocity are worked out by hand below; the threshold flag; the terminal
//! table, `summary.json` and the report's rise panel; a CSV's unmapped
//! `Z1R`, which is not read but warned about; Figs. 5 and 7 of
//! `derail report` over several result directories.

mod common;
use common::{derail, read_json};
use std::path::Path;

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// 31 samples 0.1 s apart, running distance s = 100 m + 10 m/s * t; wheel
/// 1R's rise is 0 to t = 1.0 s, then 0.4 mm per sample up to 6 mm at
/// t = 2.5 s, then down by 1.2 mm per sample to 0 at t = 3.0 s. Wheel 1L
/// has no rise column.
fn record(dir: &Path, rise_column: &str) -> std::path::PathBuf {
    scaled_record(dir, "run.csv", rise_column, 1.0)
}

/// [`record`] with the rise and Y1R scaled by `k`, written to `name`.
fn scaled_record(dir: &Path, name: &str, rise_column: &str, k: f64) -> std::path::PathBuf {
    let mut text = format!("time,distance,Y1L,Q1L,Y1R,Q1R,{rise_column}\n");
    for i in 0..=30 {
        let t = 0.1 * f64::from(i);
        let z = match i {
            0..=10 => 0.0,
            11..=25 => 0.4 * f64::from(i - 10),
            _ => 6.0 - 1.2 * f64::from(i - 25),
        };
        text.push_str(&format!(
            "{t:.1},{:.1},10000,50000,{:.1},48000,{:.3}\n",
            100.0 + 10.0 * t,
            12000.0 * k,
            z * k
        ));
    }
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

const MAP: &str = r#"
time = { column = "time", unit = "s" }
distance = { column = "distance", unit = "m" }
[defaults]
q0 = "50 kN"
flange_angle = "70 deg"
[[wheel]]
id = "1L"
y = { column = "Y1L", unit = "N" }
q = { column = "Q1L", unit = "N" }
[[wheel]]
id = "1R"
y = { column = "Y1R", unit = "N" }
q = { column = "Q1R", unit = "N" }
rise = { column = "z_1R_mm", unit = "mm" }
"#;

fn close(v: &serde_json::Value, want: f64, what: &str) {
    let got = v.as_f64().unwrap_or_else(|| panic!("{what}: {v}"));
    assert!((got - want).abs() < 1e-9, "{what}: {got}, by hand {want}");
}

#[test]
fn evaluate_reports_the_rise_worked_out_by_hand() {
    let dir = tempfile::tempdir().unwrap();
    let rec = record(dir.path(), "z_1R_mm");
    let map = dir.path().join("map.toml");
    std::fs::write(&map, MAP).unwrap();
    let out = dir.path().join("out");
    let o = derail(&[
        "evaluate",
        s(&rec),
        "--channels",
        s(&map),
        "--out",
        s(&out),
        // `derail report DIR` below redraws from the written series.
        "--series",
        "parquet",
        "--report",
    ]);
    assert_ne!(
        o.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let summary = read_json(&out.join("summary.json"));
    let rise = summary["rise"].as_array().unwrap();
    assert_eq!(rise.len(), 1, "only 1R has a rise: {rise:?}");
    let z = &rise[0];
    assert_eq!(
        (z["wheel"].as_str(), z["channel"].as_str()),
        (Some("1R"), Some("Z1R"))
    );
    // The maximum: 6 mm at t = 2.5 s, s = 125 m.
    close(&z["max_rise_m"], 6e-3, "max_rise_m");
    close(&z["max_rise_t_s"], 2.5, "max_rise_t_s");
    close(&z["max_rise_s_m"], 125.0, "max_rise_s_m");
    // 1 mm is passed between 0.8 mm at 1.2 s and 1.2 mm at 1.3 s, halfway:
    // t = 1.25 s, s = 112.5 m. To the maximum: 1.25 s and 12.5 m; the mean
    // rise velocity (6 - 1) mm / 1.25 s = 4 mm/s.
    close(&z["threshold_m"], 1e-3, "threshold_m");
    close(&z["climb_start_t_s"], 1.25, "climb_start_t_s");
    close(&z["climb_start_s_m"], 112.5, "climb_start_s_m");
    close(&z["climb_time_s"], 1.25, "climb_time_s");
    close(&z["climb_distance_m"], 12.5, "climb_distance_m");
    close(&z["mean_rise_velocity_m_s"], 4e-3, "mean_rise_velocity_m_s");
    // The terminal table has the same numbers, in mm and mm/s.
    let table = String::from_utf8_lossy(&o.stdout);
    let row = table
        .lines()
        .find(|l| l.starts_with("1R (Z1R)"))
        .unwrap_or_else(|| panic!("no rise row in\n{table}"));
    let cells: Vec<&str> = row.split_whitespace().collect();
    assert_eq!(
        cells[2..],
        [
            "6.00", "2.500", "125.00", "1.250", "112.50", "12.500", "1.250", "4.0"
        ],
        "{row}"
    );
    // The report draws the rise under Y/Q, against time and distance.
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    // Y/Q stays below the t0 limit: no t0 zoom, only the peak's.
    assert_eq!(
        html.matches("rise z (mm)").count(),
        3,
        "1R: time, distance, peak zoom"
    );
    // The series carry it for `derail report DIR`, which draws it again.
    let o = derail(&[
        "report",
        s(&out),
        "--out",
        s(&dir.path().join("again.html")),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let again = std::fs::read_to_string(dir.path().join("again.html")).unwrap();
    assert_eq!(again.matches("rise z (mm)").count(), 3);
}

#[test]
fn the_climb_threshold_is_a_flag() {
    let dir = tempfile::tempdir().unwrap();
    let rec = record(dir.path(), "z_1R_mm");
    let map = dir.path().join("map.toml");
    std::fs::write(&map, MAP).unwrap();
    let o = derail(&[
        "evaluate",
        s(&rec),
        "--channels",
        s(&map),
        "--climb-rise",
        "2",
        "--json",
    ]);
    assert_ne!(
        o.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let summary: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let z = &summary["rise"][0];
    // 2 mm is reached at 1.5 s (s = 115 m): 1.0 s and 10 m to the maximum,
    // (6 - 2) mm / 1.0 s = 4 mm/s.
    close(&z["threshold_m"], 2e-3, "threshold_m");
    close(&z["climb_start_t_s"], 1.5, "climb_start_t_s");
    close(&z["climb_distance_m"], 10.0, "climb_distance_m");
    close(&z["mean_rise_velocity_m_s"], 4e-3, "mean_rise_velocity_m_s");
    for bad in ["0", "-1", "abc", "101"] {
        let o = derail(&[
            "evaluate",
            s(&rec),
            "--channels",
            s(&map),
            "--climb-rise",
            bad,
        ]);
        assert_eq!(o.status.code(), Some(2), "--climb-rise {bad}");
    }
}

#[test]
fn a_csv_rise_column_without_a_unit_is_not_guessed() {
    let dir = tempfile::tempdir().unwrap();
    let rec = record(dir.path(), "Z1R");
    let o = derail(&[
        "evaluate",
        s(&rec),
        "--q0",
        "50000",
        "--flange-angle",
        "70",
        "--json",
    ]);
    assert_ne!(
        o.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let summary: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(summary["rise"].as_array().map(Vec::len), Some(0));
    let warnings = summary["warnings"].to_string();
    assert!(
        warnings.contains("\\\"Z1R\\\"")
            && warnings.contains("no unit")
            && warnings.contains("rise = {"),
        "{warnings}"
    );
    assert!(String::from_utf8_lossy(&o.stderr).contains("Z1R"));
}

#[test]
fn report_over_several_directories_draws_figs_5_and_7() {
    let dir = tempfile::tempdir().unwrap();
    let map = dir.path().join("map.toml");
    std::fs::write(&map, MAP).unwrap();
    // Three records, rise and Y of 1R scaled by 1, 2 and 3 (6, 12, 18 mm),
    // evaluated by rtri-turnout (t0 over Y/Q 0.8).
    let mut dirs = Vec::new();
    for k in [1.0, 2.0, 3.0] {
        let rec = scaled_record(dir.path(), &format!("run{k}.csv"), "z_1R_mm", k);
        let out = dir.path().join(format!("eval{k}"));
        let o = derail(&[
            "evaluate",
            s(&rec),
            "--channels",
            s(&map),
            "--criteria",
            "rtri-turnout",
            "--series",
            "parquet",
            "--out",
            s(&out),
        ]);
        assert_ne!(
            o.status.code(),
            Some(2),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
        dirs.push(out);
    }
    let page = dir.path().join("campaign.html");
    let figs = dir.path().join("figs");
    let mut a = vec!["report"];
    a.extend(dirs.iter().map(|d| s(d)));
    a.extend(["--out", s(&page), "--plots", s(&figs)]);
    let o = derail(&a);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // Fig. 7: one point per record and wheel with a rise (1R of each of
    // the three) in each of the four panels, every index defined: 12.
    let fig7 = std::fs::read_to_string(figs.join("fig7.svg")).unwrap();
    assert_eq!(fig7.matches("<circle").count(), 3 * 4);
    // Fig. 5: one line (2 px; the axes are 1 px) per record whose wheel
    // climbed: 3, each from its climb start (0 m, 1 mm) through the samples
    // after it to the maximum at 125 m: 1 mm is passed at 112.5 m (0.8 to
    // 1.2 mm), 111.25 m (0.8 to 1.6 mm) and 110.83 m (0 to 1.2 mm), so
    // 13, 14 and 15 samples follow (113, 112 and 111 m to 125 m).
    let fig5 = std::fs::read_to_string(figs.join("fig5.svg")).unwrap();
    let curves: Vec<&str> = fig5
        .split("<polyline")
        .skip(1)
        .filter(|p| p.contains("stroke-width=\"2\""))
        .collect();
    assert_eq!(curves.len(), 3);
    for (c, n) in curves.iter().zip([14, 15, 16]) {
        let points = c
            .split("points=\"")
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap();
        assert_eq!(points.split_whitespace().count(), n, "{points}");
    }
    // The page holds both and one table row per point, with its rise.
    let html = std::fs::read_to_string(&page).unwrap();
    assert_eq!(html.matches("<svg").count(), 2);
    for (d, mm) in dirs.iter().zip(["6.00", "12.00", "18.00"]) {
        let row = format!("<tr><td>{}</td><td>1R</td><td>{mm}</td>", d.display());
        assert!(html.contains(&row), "{row} not in the page");
    }
    // Several directories need --out; a directory without summary.json is
    // an error naming it, and nothing is written.
    let o = derail(&["report", s(&dirs[0]), s(&dirs[1])]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--out"));
    let missing = dir.path().join("missing");
    let other = dir.path().join("other.html");
    let o = derail(&["report", s(&dirs[0]), s(&missing), "--out", s(&other)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("missing"));
    assert!(!other.exists());
}
