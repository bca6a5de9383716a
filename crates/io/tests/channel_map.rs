//! Channel maps: the documented example, unit and sign conversion, the
//! precedence of static values, and the errors a map can have.

mod common;

use common::*;
use derail_criteria::{Position, Side, WheelId};
use derail_io::{
    ChannelMap, IoError, ParameterSource, ReadOptions, WriteOptions, read_record, write_record,
};
use std::path::{Path, PathBuf};

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The ```toml block of docs/channel-map.md.
fn documented_example() -> String {
    let doc_path = workspace_root().join("docs/channel-map.md");
    let doc = std::fs::read_to_string(&doc_path)
        .unwrap_or_else(|e| panic!("{}: {e}", doc_path.display()));
    let start = doc.find("```toml\n").expect("a ```toml block") + "```toml\n".len();
    let len = doc[start..].find("```").expect("closing fence");
    doc[start..start + len].to_string()
}

fn map_from(text: &str) -> Result<ChannelMap, IoError> {
    ChannelMap::from_toml_str(text, Path::new("test-map.toml"))
}

fn map_error(text: &str) -> String {
    map_from(text)
        .expect_err("the map must be refused")
        .to_string()
}

fn with_map(map: ChannelMap) -> ReadOptions {
    ReadOptions {
        channel_map: Some(map),
        ..ReadOptions::default()
    }
}

/// A DAQ export matching the documented example: kN, ms, km/h, track-axis
/// lateral forces on the right wheels.
const DAQ_CSV: &str = "\
Zeit_ms,v_kmh,Y_A1_links,Q_A1_links,X_A1_links,Y_A1_rechts,Q_A1_rechts,X_A1_rechts,Y_A2_links,Q_A2_links,Y_A2_rechts,Q_A2_rechts,R_m,z_A1_rechts,gauge_mm,comment
0,72,1.5,60.0,0.1,-2.5,57.0,-0.1,0.5,59.0,-0.25,58.0,600,0.0,1067,a
10,72,1.6,60.5,0.2,-2.0,56.5,-0.2,0.6,59.5,-0.5,58.5,600,1.5,1068,b
20,90,1.7,61.0,0.3,3.0,56.0,-0.3,0.7,60.0,0.75,59.0,600,2.5,1066,c
";

#[test]
fn documented_example_converts_units_and_signs() {
    let d = dir();
    let map = map_from(&documented_example()).expect("the documented example is a valid map");
    assert_eq!(map.wheels().len(), 4);
    let p = write_text(d.path(), "run042.csv", DAQ_CSV);
    let loaded = read_record(&p, &with_map(map)).expect("reads");
    let r = &loaded.record;
    // ms -> s and km/h -> m/s.
    assert_eq!(r.time, vec![0.0, 0.01, 0.02]);
    match &r.position {
        Position::Speed(v) => {
            assert!(
                (v[0] - 20.0).abs() < 1e-12 && (v[2] - 25.0).abs() < 1e-12,
                "{v:?}"
            );
        }
        p => panic!("{p:?}"),
    }
    let w = |a, s| r.wheel(WheelId::new(a, s)).unwrap();
    // kN -> N, sign +1 on the left.
    assert_eq!(w(1, Side::Left).y, vec![1500.0, 1600.0, 1700.0]);
    assert_eq!(w(1, Side::Left).q, vec![60_000.0, 60_500.0, 61_000.0]);
    assert_eq!(w(1, Side::Left).x.as_ref().unwrap()[2], 300.0);
    // kN -> N and sign -1 on the right: track-axis -2.5 kN is 2500 N toward the flange.
    assert_eq!(w(1, Side::Right).y, vec![2500.0, 2000.0, -3000.0]);
    assert_eq!(w(2, Side::Right).y, vec![250.0, 500.0, -750.0]);
    // Q keeps sign +1.
    assert_eq!(w(1, Side::Right).q[0], 57_000.0);
    // The wheel's rise becomes its channel Z1R, in SI: mm -> m; so do the
    // auxiliary channels.
    let z = r.aux("Z1R").unwrap();
    assert_eq!(z.unit, "m");
    assert_eq!(z.values, vec![0.0, 0.0015, 0.0025]);
    assert_eq!(
        r.aux("track_gauge").unwrap().values,
        vec![1.067, 1.068, 1.066]
    );
    assert_eq!(r.aux("curve_radius").unwrap().values, vec![600.0; 3]);
    // Static values: wheel table > defaults.
    assert_eq!(w(1, Side::Left).q0, Some(58_800.0));
    assert_eq!(w(2, Side::Left).q0, Some(60_100.0));
    let deg = std::f64::consts::PI / 180.0;
    assert!((w(2, Side::Right).flange_angle.unwrap() - 65.0 * deg).abs() < 1e-15);
    assert!((w(1, Side::Left).flange_angle.unwrap() - 70.0 * deg).abs() < 1e-15);
    assert_eq!(
        loaded.static_load(WheelId::new(1, Side::Right)),
        Some(57_700.0)
    );
    // The provenance records each column's unit, sign and factor.
    let c = loaded
        .provenance
        .channels
        .iter()
        .find(|c| c.channel == "Y1R")
        .unwrap();
    assert_eq!(
        (c.column.as_str(), c.unit.as_str(), c.sign, c.factor),
        ("Y_A1_rechts", "kN", -1.0, -1000.0)
    );
    assert_eq!(
        loaded.provenance.channel_map.as_deref(),
        Some(Path::new("test-map.toml"))
    );
}

#[test]
fn us_units_convert_by_their_definitions() {
    let d = dir();
    let p = write_text(d.path(), "us.csv", "t,V,L\n0,10,2\n1,20,3\n");
    let map = map_from(
        r#"
        time = { column = "t", unit = "s" }
        [[wheel]]
        id = "1L"
        q = { column = "V", unit = "kip" }
        y = { column = "L", unit = "lbf" }
        "#,
    )
    .unwrap();
    let r = read_record(&p, &with_map(map)).unwrap().record;
    // 1 lbf = 0.45359237 kg * 9.80665 m/s^2.
    let lbf = 0.453_592_37 * 9.806_65;
    let w = &r.wheels[0];
    assert!((w.y[0] - 2.0 * lbf).abs() < 1e-9);
    assert!((w.q[1] - 20_000.0 * lbf).abs() < 1e-6);
}

#[test]
fn option_overrides_map_which_overrides_file_metadata() {
    let d = dir();
    // A Parquet record written by derail, carrying q0 = 50 kN per wheel.
    let mut rec = read(&write_text(d.path(), "r.csv", GOOD_CSV))
        .unwrap()
        .record;
    for w in &mut rec.wheels {
        w.q0 = Some(50_000.0);
        w.flange_angle = Some(1.0);
    }
    let p = d.path().join("r.parquet");
    write_record(&p, &rec, &WriteOptions::default()).unwrap();

    let from_file = read(&p).unwrap();
    assert_eq!(from_file.record.wheels[0].q0, Some(50_000.0));
    assert_eq!(
        from_file.provenance.wheels[0].q0.unwrap().source,
        ParameterSource::FileMetadata
    );
    assert!(
        from_file
            .provenance
            .notes
            .iter()
            .any(|n| n.contains("derail.q0")),
        "{:?}",
        from_file.provenance.notes
    );

    let map = map_from(
        r#"
        time = { column = "time", unit = "s" }
        [defaults]
        q0 = "60 kN"
        [[wheel]]
        id = "1L"
        y = { column = "Y1L", unit = "N" }
        q = { column = "Q1L", unit = "N" }
        q0 = "55 kN"
        [[wheel]]
        id = "1R"
        y = { column = "Y1R", unit = "N" }
        q = { column = "Q1R", unit = "N" }
        "#,
    )
    .unwrap();
    let mapped = read_record(&p, &with_map(map.clone())).unwrap();
    let q0s: Vec<_> = mapped.record.wheels.iter().map(|w| w.q0).collect();
    assert_eq!(q0s, vec![Some(55_000.0), Some(60_000.0)]);
    assert_eq!(
        mapped.provenance.wheels[1].q0.unwrap().source,
        ParameterSource::ChannelMapDefaults
    );
    // The map has no flange angle: the file's metadata still supplies it.
    assert_eq!(mapped.record.wheels[0].flange_angle, Some(1.0));

    let opts = ReadOptions {
        q0: Some(58_800.0),
        ..with_map(map)
    };
    let forced = read_record(&p, &opts).unwrap();
    assert!(forced.record.wheels.iter().all(|w| w.q0 == Some(58_800.0)));
    assert_eq!(
        forced.provenance.wheels[0].q0.unwrap().source,
        ParameterSource::Option
    );
}

#[test]
fn wheel_selection_reads_only_those_wheels() {
    let d = dir();
    let p = write_text(d.path(), "r.csv", GOOD_CSV);
    let opts = ReadOptions {
        wheels: Some(vec![WheelId::new(1, Side::Right)]),
        ..ReadOptions::default()
    };
    let loaded = read_record(&p, &opts).unwrap();
    assert_eq!(loaded.record.wheels.len(), 1);
    assert_eq!(loaded.record.wheels[0].q[0], 51_000.0);
    assert!(
        loaded
            .provenance
            .channels
            .iter()
            .all(|c| !c.channel.ends_with("1L"))
    );
}

const MINIMAL: &str = r#"
time = { column = "t", unit = "s" }
[[wheel]]
id = "1L"
y = { column = "y", unit = "N" }
q = { column = "q", unit = "N" }
"#;

#[test]
fn minimal_map_is_valid() {
    assert_eq!(
        map_from(MINIMAL).unwrap().wheels(),
        vec![WheelId::new(1, Side::Left)]
    );
}

#[test]
fn unknown_keys_are_errors() {
    let typo = MINIMAL.replace("column = \"y\"", "colum = \"y\"");
    let msg = map_error(&typo);
    assert_mentions(&msg, &["test-map.toml", "unknown field `colum`"]);
    let msg = map_error(&MINIMAL.replace("unit = \"N\" }\nq", "unit = \"N\", sing = -1 }\nq"));
    assert_mentions(&msg, &["unknown field `sing`"]);
    let msg = map_error(&format!("{MINIMAL}flange-angle = \"70 deg\"\n"));
    assert_mentions(&msg, &["unknown field `flange-angle`"]);
    let msg = map_error(&format!("[wheels]\n{MINIMAL}"));
    assert!(msg.contains("wheels"), "{msg}");
}

#[test]
fn units_must_be_known_and_of_the_right_quantity() {
    let msg = map_error(&MINIMAL.replace("unit = \"s\"", "unit = \"kN\""));
    assert_mentions(&msg, &["time", "\"kN\"", "for a time", "ms"]);
    let msg = map_error(&MINIMAL.replace(
        "q = { column = \"q\", unit = \"N\"",
        "q = { column = \"q\", unit = \"kg\"",
    ));
    assert_mentions(&msg, &["wheel 1L q", "\"kg\""]);
    let msg = map_error(&format!(
        "{MINIMAL}[[aux]]\nname = \"r\"\ncolumn = \"r\"\nunit = \"furlong\"\n"
    ));
    assert_mentions(&msg, &["aux r", "\"furlong\""]);
}

#[test]
fn values_need_their_units_and_a_sane_range() {
    let msg = map_error(&format!("{MINIMAL}q0 = 58.8\n"));
    assert_mentions(&msg, &["q0 = 58.8", "with its unit", "\"58.8 kN\""]);
    let msg = map_error(&format!("{MINIMAL}flange_angle = \"95 deg\"\n"));
    assert_mentions(&msg, &["flange_angle", "between 0 and 90 deg"]);
    let msg = map_error(&format!("{MINIMAL}q0 = \"-1 kN\"\n"));
    assert_mentions(&msg, &["positive"]);
    let msg = map_error(&format!("{MINIMAL}static_load = \"58.8kN\"\n"));
    assert_mentions(&msg, &["<number> <unit>"]);
    let msg = map_error(&MINIMAL.replace("unit = \"N\" }\nq", "unit = \"N\", sign = 2 }\nq"));
    assert_mentions(&msg, &["sign must be 1 or -1"]);
}

#[test]
fn structural_errors() {
    let both = MINIMAL.replace(
        "[[wheel]]",
        "distance = { column = \"d\", unit = \"m\" }\nspeed = { column = \"v\", unit = \"m/s\" }\n[[wheel]]",
    );
    assert_mentions(&map_error(&both), &["either [distance] or [speed]"]);
    let twice = MINIMAL.replace("column = \"q\"", "column = \"y\"");
    assert_mentions(&map_error(&twice), &["column \"y\"", "Y1L", "Q1L"]);
    assert_mentions(
        &map_error(&MINIMAL.replace("id = \"1L\"", "id = \"L1\"")),
        &["\"L1\""],
    );
    assert_mentions(
        &map_error(&MINIMAL.replace("id = \"1L\"", "id = \"1L\"\naxle = 1")),
        &["either id"],
    );
    assert_mentions(
        &map_error(&MINIMAL.replace("id = \"1L\"", "axle = 0\nside = \"L\"")),
        &["from 1"],
    );
    assert_mentions(
        &map_error(&MINIMAL.replace("id = \"1L\"", "axle = 1\nside = \"up\"")),
        &["\"up\""],
    );
    let no_wheel = "time = { column = \"t\", unit = \"s\" }\n";
    assert_mentions(&map_error(no_wheel), &["[[wheel]]"]);
    let no_time = MINIMAL.replace("time = { column = \"t\", unit = \"s\" }", "");
    assert_mentions(&map_error(&no_time), &["time"]);
    let aux_twice = format!(
        "{MINIMAL}[[aux]]\nname = \"r\"\ncolumn = \"a\"\nunit = \"m\"\n[[aux]]\nname = \"r\"\ncolumn = \"b\"\nunit = \"m\"\n"
    );
    assert_mentions(
        &map_error(&aux_twice),
        &["aux channel \"r\" is defined twice"],
    );
}

#[test]
fn bogie_tables_reach_the_provenance_and_are_checked() {
    let d = dir();
    let p = write_text(d.path(), "run042.csv", DAQ_CSV);
    let map = map_from(&documented_example()).unwrap();
    let loaded = read_record(&p, &with_map(map)).unwrap();
    assert_eq!(
        loaded.provenance.bogies,
        vec![derail_criteria::Bogie {
            id: 1,
            axles: vec![1, 2]
        }]
    );
    let example = documented_example();
    let twice = example.replace(
        "axles = [1, 2]",
        "axles = [1, 2]\n[[bogie]]\nid = 2\naxles = [2]",
    );
    assert_mentions(
        &map_error(&twice),
        &["test-map.toml", "axle 2 is already on bogie 1"],
    );
    let missing = example.replace("axles = [1, 2]", "axles = [1, 3]");
    assert_mentions(
        &map_error(&missing),
        &["bogie", "axle 3 has no wheel in the map"],
    );
    let dup = example.replace(
        "axles = [1, 2]",
        "axles = [1]\n[[bogie]]\nid = 1\naxles = [2]",
    );
    assert_mentions(&map_error(&dup), &["id = 1", "defined twice"]);
    // Without the tables: no layout (the criteria core's default pairs).
    let none = example.replace("[[bogie]]\nid = 1\naxles = [1, 2]\n", "");
    let loaded = read_record(&p, &with_map(map_from(&none).unwrap())).unwrap();
    assert!(loaded.provenance.bogies.is_empty());
}

#[test]
fn the_documented_block_format_example_is_a_valid_map() {
    // The second ```toml block of docs/channel-map.md: MDF names with
    // `@group` qualifiers and units left to the file.
    let doc = std::fs::read_to_string(workspace_root().join("docs/channel-map.md")).unwrap();
    let at = doc.find("### Block formats").expect("the section");
    let start = doc[at..].find("```toml\n").unwrap() + at + "```toml\n".len();
    let len = doc[start..].find("```").unwrap();
    let map = map_from(&doc[start..start + len]).unwrap();
    assert_eq!(map.wheels().len(), 1);
}

#[test]
fn a_rise_must_be_a_length_and_its_channel_unique() {
    let wheel = |rise: &str| {
        format!(
            "time = {{ column = \"t\" }}\n[[wheel]]\nid = \"1R\"\ny = {{ column = \"y\" }}\nq = {{ column = \"q\" }}\n{rise}"
        )
    };
    let e = map_error(&wheel("rise = { column = \"z\", unit = \"kN\" }"));
    assert!(e.contains("wheel 1R rise") && e.contains("kN"), "{e}");
    let e = map_error(&format!(
        "{}\n[[aux]]\nname = \"Z1R\"\ncolumn = \"z2\"\nunit = \"mm\"\n",
        wheel("rise = { column = \"z\", unit = \"mm\" }")
    ));
    assert!(e.contains("Z1R") && e.contains("twice"), "{e}");
    assert!(map_from(&wheel("rise = { column = \"z\", unit = \"m\" }")).is_ok());
}
