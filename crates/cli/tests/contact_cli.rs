//! `derail contact ...` end to end: the binary's JSON and CSV against the
//! reference data, and its errors on bad input (exit code 2, a message that
//! names the culprit).

mod common;
use common::derail;

use std::path::PathBuf;
use std::process::Output;

fn stdout(o: &Output) -> String {
    assert!(
        o.status.success(),
        "derail failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn reference(name: &str) -> String {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/data/contact")
        .join(name);
    assert!(
        p.is_file(),
        "reference file missing: {} (part of the repository: tests/data/contact/)",
        p.display()
    );
    p.to_string_lossy().into_owned()
}

/// `derail contact geometry` on the Manchester benchmark profiles, then `args`.
fn benchmark_geometry(args: &[&str]) -> Output {
    let (wheel, rail) = (
        reference("MBench_S1002_v3.prw"),
        reference("MBench_UIC60_v3.prr"),
    );
    let head = ["contact", "geometry", "--wheel", &wheel, "--rail", &rail];
    derail(&[&head[..], args].concat())
}

fn json(o: &Output) -> serde_json::Value {
    serde_json::from_str(&stdout(o)).expect("JSON output")
}

/// Case 1 of `hertz_cases.csv`: 0.46 m wheel, straight transverse, 0.3 m rail, 10 kN.
#[test]
fn hertz_json_matches_reference_case() {
    let v = json(&derail(&[
        "contact",
        "hertz",
        "--wheel-radius",
        "0.46",
        "--wheel-transverse-radius",
        "inf",
        "--rail-transverse-radius",
        "0.3",
        "--fn",
        "10000",
        "--g",
        "82e9",
        "--nu",
        "0.28",
        "--json",
    ]));
    for (key, want) in [
        ("a", 0.00333864467),
        ("b", 0.00251140281),
        ("p0", 569448969.0),
        ("approach", 2.26277201e-05),
    ] {
        let got = v[key].as_f64().unwrap_or_else(|| panic!("no {key} in {v}"));
        assert!((got / want - 1.0).abs() < 0.005, "{key}: {got} vs {want}");
    }
}

/// A concave wheel radius is accepted as a negative number.
#[test]
fn hertz_accepts_negative_concave_radius() {
    let v = json(&derail(&[
        "contact",
        "hertz",
        "--wheel-radius",
        "0.46",
        "--wheel-transverse-radius",
        "-0.5",
        "--rail-transverse-radius",
        "0.3",
        "--fn",
        "100000",
        "--json",
    ]));
    assert!(
        (v["a"].as_f64().unwrap() / 0.00617126525 - 1.0).abs() < 0.005,
        "{v}"
    );
}

/// One classic FASTSIM row of `creep_hertz_30kN.csv` (elliptic bound;
/// CONTACT's grid is 50 x 50 over 1.05 times the bounding box, ours over the
/// box itself, so only the 2.5%-of-mu-N acceptance bound applies).
#[test]
fn creep_json_fastsim_matches_classic_row() {
    let v = json(&derail(&[
        "contact",
        "creep",
        "--a",
        "0.00470598",
        "--b",
        "0.00365169",
        "--fn",
        "30000",
        "--g",
        "82.03e9",
        "--nu",
        "0.28",
        "--mu",
        "0.3",
        "--xi",
        "0.001",
        "--eta",
        "0.001",
        "--phi",
        "0.1",
        "--grid",
        "50",
        "--bound",
        "elliptic",
        "--method",
        "fastsim",
        "--json",
    ]));
    let mu_n = 0.3 * 30000.0;
    let (fx, fy) = (v["fx"].as_f64().unwrap(), v["fy"].as_f64().unwrap());
    assert!((fx - -4717.5940).abs() < 0.025 * mu_n, "fx {fx}");
    assert!((fy - -5252.9099).abs() < 0.025 * mu_n, "fy {fy}");
    assert!(v["mz"].as_f64().is_some(), "{v}");
}

/// Linear theory signs (forces on the wheel oppose the creepage); Polach
/// gives no spin moment (JSON null) and saturates below mu N.
#[test]
fn creep_linear_and_polach_signs() {
    let base = [
        "contact", "creep", "--a", "0.005", "--b", "0.004", "--fn", "50000", "--json",
    ];
    let lin = json(&derail(
        &[&base[..], &["--method", "linear", "--xi", "-0.0001"]].concat(),
    ));
    assert!(
        lin["fx"].as_f64().unwrap() > 0.0 && lin["fy"].as_f64().unwrap() == 0.0,
        "{lin}"
    );
    let pol = json(&derail(
        &[&base[..], &["--method", "polach", "--xi", "-0.5"]].concat(),
    ));
    assert!(pol["mz"].is_null(), "{pol}");
    let ratio = pol["fx_over_mu_fn"].as_f64().unwrap();
    assert!(ratio > 0.99 && ratio < 1.0, "{pol}");
}

/// Manchester at CONTACT's y_ws = 7 mm (ours: y = -7 mm, the right
/// wheel flanging) with 10 kN per wheel: the CSV has the contract columns and
/// the right flange contact near the reference (rail y -41.49 mm, 60.93 deg).
#[test]
fn geometry_csv_finds_the_benchmark_flange_contact() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("points.svg");
    let out = stdout(&benchmark_geometry(&[
        "--y",
        "-7:-7:1",
        "--yaw-per-mm",
        "0.0024",
        "--load",
        "10000",
        "--csv",
        "--plot",
        svg.to_str().unwrap(),
    ]));
    let mut lines = out.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    for col in [
        "side",
        "y_mm",
        "rail_y_mm",
        "wheel_y_mm",
        "contact_angle_deg",
        "rolling_radius_mm",
    ] {
        assert!(header.contains(&col), "column {col} missing: {header:?}");
    }
    let idx = |c: &str| header.iter().position(|h| *h == c).unwrap();
    let right: Vec<Vec<&str>> = lines
        .map(|l| l.split(',').collect::<Vec<_>>())
        .filter(|r| r[idx("side")] == "right")
        .collect();
    assert_eq!(right.len(), 1, "{out}");
    let f = |c: &str| right[0][idx(c)].parse::<f64>().unwrap();
    assert!(
        (f("rail_y_mm") - -41.4881).abs() < 0.5
            && (f("contact_angle_deg") - 1.0634f64.to_degrees()).abs() < 0.5,
        "{out}"
    );
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
}

/// A preset name works in place of a file.
#[test]
fn geometry_with_presets() {
    let out = stdout(&derail(&[
        "contact",
        "geometry",
        "--wheel",
        "shinkansen-70",
        "--rail",
        "jis60",
        "--y",
        "4.75:5:0.25",
        "--csv",
    ]));
    assert!(out.lines().count() == 5, "{out}");
    assert!(out.contains("left,4.7500"), "{out}");
}

/// Runs `args`, expecting exit code 2 and `needle` in the error message.
fn assert_fails_with(args: &[&str], needle: &str) {
    let o = derail(args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert!(
        err.contains(needle),
        "{args:?}: expected {needle:?} in {err}"
    );
}

#[test]
fn bad_input_exits_2_and_names_the_problem() {
    let geometry = [
        "contact",
        "geometry",
        "--wheel",
        "shinkansen-70",
        "--rail",
        "jis60",
    ];
    assert_fails_with(
        &[
            "contact",
            "geometry",
            "--wheel",
            "/no/such/wheel.prw",
            "--rail",
            "jis60",
            "--y",
            "0:1:1",
        ],
        "/no/such/wheel.prw",
    );
    assert_fails_with(&[&geometry[..], &["--y", "0:1"]].concat(), "FROM:TO:STEP");
    assert_fails_with(&[&geometry[..], &["--y", "0:1:x"]].concat(), "STEP \"x\"");
    let hertz = [
        "contact",
        "hertz",
        "--wheel-radius",
        "0.46",
        "--rail-transverse-radius",
        "0.3",
        "--fn",
        "1e4",
    ];
    assert_fails_with(
        &[&hertz[..], &["--wheel-transverse-radius", "-0.2"]].concat(),
        "non-Hertzian",
    );
    assert_fails_with(
        &[
            "contact", "creep", "--a", "0", "--b", "0.004", "--fn", "1e4",
        ],
        "semi-axis a",
    );
    assert_fails_with(
        &[
            "contact", "creep", "--a", "0.005", "--b", "0.004", "--fn", "1e4", "--grid", "0",
        ],
        "grid",
    );
}

/// Issue #11, section 7: with 10 kN per wheel used to fail for the
/// whole range at y = -0.5 mm ("non-Hertzian contact"). From -1 to 0 mm in
/// 0.1 mm steps every row is solved, both wheels carry their load, and the
/// conformal patch of the right wheel at -0.5 mm is an equivalent ellipse.
#[test]
fn geometry_solves_the_conformal_shifts() {
    let out = stdout(&benchmark_geometry(&[
        "--y",
        "-1:0:0.1",
        "--yaw-per-mm",
        "0.0024",
        "--load",
        "10000",
        "--csv",
    ]));
    let mut lines = out.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let idx = |c: &str| {
        header
            .iter()
            .position(|h| *h == c)
            .unwrap_or_else(|| panic!("column {c} missing"))
    };
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let mut loads: std::collections::BTreeMap<(String, &str), f64> = Default::default();
    for r in &rows {
        assert_eq!(r[idx("status")], "ok", "{r:?}");
        let n: f64 = r[idx("normal_force_N")].parse().unwrap();
        let delta = r[idx("contact_angle_deg")]
            .parse::<f64>()
            .unwrap()
            .to_radians();
        *loads
            .entry((r[idx("y_mm")].to_string(), r[idx("side")]))
            .or_default() += n * delta.cos();
    }
    assert_eq!(loads.len(), 22, "both wheels at 11 shifts: {loads:?}");
    for (k, q) in &loads {
        assert!((q - 1e4).abs() < 2.0, "{k:?}: {q} N");
    }
    let conformal = rows
        .iter()
        .find(|r| r[idx("y_mm")] == "-0.5000" && r[idx("side")] == "right")
        .unwrap();
    assert_eq!(conformal[idx("patch_model")], "equivalent_ellipse");
}

/// A shift without a pose is a row with its status and reason; the other
/// shifts are still written and the command succeeds (with a warning).
#[test]
fn a_shift_without_a_pose_does_not_kill_the_table() {
    let o = benchmark_geometry(&["--y", "30:60:30", "--csv"]);
    let out = stdout(&o);
    let lines: Vec<&str> = out.lines().collect();
    assert!(
        lines[0].ends_with(",patch_model,status,detail"),
        "{}",
        lines[0]
    );
    let ok = lines.iter().filter(|l| l.contains(",ok,")).count();
    assert_eq!(ok, 2, "{out}");
    let failed: Vec<&&str> = lines
        .iter()
        .filter(|l| l.contains(",pose_failed,"))
        .collect();
    assert_eq!(failed.len(), 1, "{out}");
    assert!(failed[0].starts_with(",60.0000,") && failed[0].contains("no wheel/rail contact"));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("1 of 3 rows have no contact result"), "{err}");
}
