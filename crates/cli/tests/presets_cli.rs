//! `derail presets` and `derail evaluate --criteria all` (issue #7): every
//! built-in set listed with its confidence tag, its definition printed and
//! re-loadable, every set's verdicts in summary.json under its `preset`, and
//! comparison.csv consistent with them. Expected outcomes come from the
//! features `derail synth --truth` planted, not from the evaluation's code.

mod common;
use common::{derail, read_json};

use derail_criteria::{CriteriaSet, builtin_names};
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::Path;
use std::process::Output;

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

#[test]
fn presets_lists_every_builtin_set_with_its_tag() {
    let o = derail(&["presets"]);
    assert!(o.status.success());
    let text = stdout(&o);
    for name in builtin_names() {
        let set = CriteriaSet::builtin(name).unwrap();
        let line = text
            .lines()
            .find(|l| l.split_whitespace().next() == Some(name))
            .unwrap_or_else(|| panic!("{name} not listed:\n{text}"));
        assert_eq!(
            line.split_whitespace().nth(1),
            Some(set.confidence.letter()),
            "{line}"
        );
    }
}

#[test]
fn presets_show_prints_the_definition_that_evaluate_runs() {
    for name in builtin_names() {
        let o = derail(&["presets", "show", name, "--toml"]);
        assert!(o.status.success(), "{name}");
        let reparsed = CriteriaSet::from_toml_str(&stdout(&o), name).unwrap();
        assert_eq!(reparsed, CriteriaSet::builtin(name).unwrap(), "{name}");
        let o = derail(&["presets", "show", name]);
        let text = stdout(&o);
        for c in &reparsed.criteria {
            assert!(text.contains(&format!("\n  {} [", c.id)), "{name}/{}", c.id);
        }
        if !reparsed.confidence.is_confirmed() {
            assert!(text.contains("unconfirmed"), "{name} must say so");
        }
    }
    let o = derail(&["presets", "show", "en-14363"]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("en14363") && err.contains("fra-tier2"),
        "{err}"
    );
}

fn read_csv(p: &Path) -> (Vec<String>, Vec<BTreeMap<String, String>>) {
    let mut r = csv::Reader::from_path(p).unwrap();
    let header: Vec<String> = r.headers().unwrap().iter().map(String::from).collect();
    let rows = r
        .records()
        .map(|rec| {
            header
                .iter()
                .cloned()
                .zip(rec.unwrap().iter().map(String::from))
                .collect()
        })
        .collect();
    (header, rows)
}

#[test]
fn criteria_all_judges_every_preset_and_compares_them() {
    let dir = tempfile::tempdir().unwrap();
    let record = dir.path().join("r.parquet");
    let truth = dir.path().join("truth.json");
    let o = derail(&[
        "synth",
        "--out",
        record.to_str().unwrap(),
        "--truth",
        truth.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let truth: Value = serde_json::from_str(&std::fs::read_to_string(&truth).unwrap()).unwrap();
    let out = dir.path().join("out");
    let o = derail(&[
        "evaluate",
        record.to_str().unwrap(),
        "--criteria",
        "all",
        "--out",
        out.to_str().unwrap(),
    ]);
    // The planted 30 ms excursion over 1.0 (70 deg flange) exceeds t0 <= 15 ms.
    let over_1 = truth["pulse"]["over_1_0"]["duration_s"].as_f64().unwrap();
    assert!(over_1 > 0.015);
    assert_eq!(o.status.code(), Some(1), "{}", stdout(&o));
    let text = stdout(&o);
    let side = text
        .split("\nside by side\n")
        .nth(1)
        .expect("side-by-side table");
    let header = side.lines().next().unwrap();
    for name in builtin_names() {
        assert!(header.contains(name), "{name} column missing: {header}");
    }

    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let verdicts = summary["verdicts"].as_array().unwrap();
    let mut per_preset: BTreeMap<(String, String), (usize, usize)> = BTreeMap::new();
    for v in verdicts {
        let preset = v["preset"].as_str().unwrap().to_string();
        let set = CriteriaSet::builtin(&preset).unwrap();
        let c = set
            .criteria
            .iter()
            .find(|c| c.id == v["criterion"].as_str().unwrap())
            .unwrap();
        // The criterion's own tag, and `confirmed` false for S, U and I.
        let tag = c.confidence_in(&set);
        assert_eq!(v["confidence"].as_str(), Some(tag.letter()));
        assert_eq!(v["confirmed"].as_bool(), Some(tag.is_confirmed()));
        let e = per_preset
            .entry((preset, v["quantity"].as_str().unwrap().to_string()))
            .or_default();
        e.0 += 1;
        e.1 += usize::from(!v["pass"].as_bool().unwrap());
    }
    for name in builtin_names() {
        assert!(
            per_preset.keys().any(|(p, _)| p == name),
            "no verdict of {name}"
        );
    }

    let (header, rows) = read_csv(&out.join("comparison.csv"));
    assert_eq!(
        header[..5],
        [
            "quantity",
            "measure",
            "symbol",
            "preset",
            "preset_confidence"
        ]
    );
    // Counts per preset and quantity add up to summary.json's verdicts.
    let mut counted: BTreeMap<(String, String), (usize, usize)> = BTreeMap::new();
    for r in &rows {
        let e = counted
            .entry((r["preset"].clone(), r["quantity"].clone()))
            .or_default();
        e.0 += r["verdicts"].parse::<usize>().unwrap();
        e.1 += r["verdicts_failed"].parse::<usize>().unwrap();
        // Failing verdicts govern, so a cell fails exactly when one fails.
        assert_eq!(r["result"] == "FAIL", r["verdicts_failed"] != "0", "{r:?}");
    }
    assert_eq!(counted, per_preset);

    let cell = |preset: &str, quantity: &str, measure: &str| {
        rows.iter()
            .find(|r| r["preset"] == preset && r["quantity"] == quantity && r["measure"] == measure)
            .unwrap_or_else(|| panic!("no {preset} {quantity} {measure} row"))
    };
    // rtri-dynamic: t0 over 1.0 is the planted excursion (interpolated
    // crossings: within 0.1 ms), on the flanging wheel, failing.
    let t0 = cell("rtri-dynamic", "yq", "run beyond limit");
    assert_eq!(t0["subject"], truth["pulse"]["wheel"].as_str().unwrap());
    assert!(
        (t0["value"].parse::<f64>().unwrap() - over_1).abs() < 1e-4,
        "{t0:?}"
    );
    assert_eq!(t0["result"], "FAIL");
    // rtri-turnout: t0 over 0.8 is 50 ms, under its 150 ms.
    let over_08 = truth["pulse"]["over_0_8"]["duration_s"].as_f64().unwrap();
    let turnout = cell("rtri-turnout", "yq", "run beyond limit");
    assert!((turnout["value"].parse::<f64>().unwrap() - over_08).abs() < 1e-4);
    assert_eq!(turnout["result"], "PASS");
    // The governing cell of a U-tagged set carries its mark.
    assert_eq!(cell("en14363", "yq", "windowed")["confidence"], "U");
}

/// A run that evaluated (exit 0 or 1, not 2).
fn evaluated(o: &Output) {
    assert!(
        o.status.code().is_some_and(|c| c < 2),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

fn synth_four_axles(dir: &Path) -> std::path::PathBuf {
    let record = dir.join("r4.parquet");
    let o = derail(&["synth", "--axles", "4", "--out", record.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    record
}

fn summary_of(out: &Path) -> Value {
    read_json(&out.join("summary.json"))
}

/// A channel map for synth's default names with the given bogie tables.
fn map_with_bogies(bogies: &str) -> String {
    let mut m = String::from(
        "time = { column = \"time\", unit = \"s\" }\nspeed = { column = \"speed\", unit = \"m/s\" }\n",
    );
    for axle in 1..=4 {
        for side in ["L", "R"] {
            m.push_str(&format!(
                "[[wheel]]\nid = \"{axle}{side}\"\ny = {{ column = \"Y{axle}{side}\", unit = \"N\" }}\nq = {{ column = \"Q{axle}{side}\", unit = \"N\" }}\n"
            ));
        }
    }
    m + bogies
}

#[test]
fn bogies_from_the_channel_map_set_the_truck_sides() {
    let dir = tempfile::tempdir().unwrap();
    let record = synth_four_axles(dir.path());
    let layout = |map: &str| {
        let map_path = dir.path().join("map.toml");
        std::fs::write(&map_path, map).unwrap();
        let out = dir.path().join("out-bogies");
        let o = derail(&[
            "evaluate",
            record.to_str().unwrap(),
            "--channels",
            map_path.to_str().unwrap(),
            "--criteria",
            "fra-tier2",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(
            o.status.code().is_some_and(|c| c < 2),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
        let s = summary_of(&out);
        let sides: Vec<u64> = s["verdicts"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|v| v["criterion"] == "truck_side_lv")
            .map(|v| v["bogie"].as_u64().unwrap())
            .collect();
        (s["sets"][0]["bogies"].clone(), sides)
    };
    // Default pairs: axles 1-2 and 3-4; two sides each.
    let (bogies, sides) = layout(&map_with_bogies(""));
    assert_eq!(
        bogies,
        serde_json::json!([{"id": 1, "axles": [1, 2]}, {"id": 2, "axles": [3, 4]}])
    );
    assert_eq!(sides, [1, 1, 2, 2]);
    // An articulated layout given in the map is used as given.
    let (bogies, sides) = layout(&map_with_bogies(
        "[[bogie]]\nid = 7\naxles = [1, 3]\n[[bogie]]\nid = 8\naxles = [2, 4]\n",
    ));
    assert_eq!(
        bogies,
        serde_json::json!([{"id": 7, "axles": [1, 3]}, {"id": 8, "axles": [2, 4]}])
    );
    assert_eq!(sides, [7, 7, 8, 8]);
}

#[test]
fn a_section_table_places_the_record_in_its_zones() {
    let dir = tempfile::tempdir().unwrap();
    let record = synth_four_axles(dir.path());
    let run = |table: &str| {
        let sections = dir.path().join("sections.csv");
        std::fs::write(&sections, table).unwrap();
        let out = dir.path().join("out-sections");
        let o = derail(&[
            "evaluate",
            record.to_str().unwrap(),
            "--criteria",
            "en14363",
            "--sections",
            sections.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        (o, out)
    };
    // The whole run (60 s at 20 m/s: 1200 m) on a 200 m curve: only the
    // R < 250 m criterion (limit 1.2) and the all-zone sum Y are judged.
    let (o, out) = run("start_m,end_m,radius_m\n0,1300,200\n");
    evaluated(&o);
    let s = summary_of(&out);
    let verdicts = s["verdicts"].as_array().unwrap();
    assert!(!verdicts.is_empty());
    for v in verdicts {
        assert_eq!(v["zone"], "R<250", "{v}");
        let c = v["criterion"].as_str().unwrap();
        assert!(
            c == "yq_2m_small_radius" || c.starts_with("sum_y_2m"),
            "{c}"
        );
        if c == "yq_2m_small_radius" {
            assert_eq!(v["limit"], 1.2);
        }
    }
    assert_eq!(s["sets"][0]["zones"].as_array().unwrap().len(), 5);
    // Overlapping rows are refused, naming the file.
    let (o, _) = run("start_m,end_m,radius_m\n0,700,200\n600,1300,\n");
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("sections.csv") && err.contains("overlap"),
        "{err}"
    );
}

#[test]
fn the_report_marks_every_verdict_with_its_confidence() {
    let dir = tempfile::tempdir().unwrap();
    let record = synth_four_axles(dir.path());
    let out = dir.path().join("out-report");
    let o = derail(&[
        "evaluate",
        record.to_str().unwrap(),
        "--criteria",
        "rtri-dynamic,fra-tier2,aar-chapter11",
        "--out",
        out.to_str().unwrap(),
        "--report",
        // `derail report DIR` draws from the written series.
        "--series",
        "parquet",
    ]);
    evaluated(&o);
    let again = dir.path().join("again.html");
    let o = derail(&[
        "report",
        out.to_str().unwrap(),
        "--out",
        again.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for page in [out.join("report.html"), again] {
        let html = std::fs::read_to_string(&page).unwrap();
        for mark in [
            "rtri-dynamic [B]",
            "fra-tier2 [C]",
            "aar-chapter11 [U]",
            "bogie 1 left)",
        ] {
            assert!(html.contains(mark), "{}: no {mark}", page.display());
        }
        // A minimum reads as such.
        assert!(html.contains("vertical_wheel"), "{}", page.display());
    }
}
