//! Issue 7 acceptance, EN 14363: the preset on constructed records whose
//! outcome is worked out by hand here, with margins chosen so that a wrong
//! rule (a maximum for a percentile, one tail for two) fails the test. The
//! filters' effect on these shapes: `common/standards_records.rs`.

mod common;

use common::standards::*;
use common::standards_records::*;
use derail_criteria::{CriteriaSet, EvalConfig, Evaluation, Position, Subject, evaluate};

#[test]
fn en_99_85_percentile_of_the_2m_mean_just_above_0_8_fails_just_below_passes() {
    // 250 m of tangent track (zone 1, one 250 m section) at 2 m/s, 200 Hz.
    // Y/Q = b + 0.6 c(s), c a raised cosine 2 m wide centred at 125 m (a
    // window centre). The 2 m windows start every 0.5 m from 0 m: 497 of
    // them, centres 1..249 m. The one centred at 125 m holds the whole
    // bump: b + 0.6 x 1 / 2 = b + 0.3. Its neighbours (124.5, 125.5) hold
    // 0.75 + 1 / (2 pi) = 0.909155 of it: b + 0.272747; the next ones
    // half: b + 0.15. Hyndman-Fan 7 at 99.85 %: h = 496 x 0.9985 = 495.256,
    // between the 2nd highest (index 495) and the highest (496):
    // b + 0.272747 + 0.256 x 0.027253 = b + 0.279724.
    // b = 0.521276 gives 0.801 (fails), b = 0.519276 gives 0.799 (passes),
    // though there the highest window, 0.819276, is above 0.8.
    let (a, width, centre) = (0.6, 2.0, 125.0);
    let means = |b: f64| -> Vec<f64> {
        (0..497)
            .map(|k| {
                let start = 0.5 * k as f64;
                b + a * raised_cosine_integral(start, start + 2.0, centre, width) / 2.0
            })
            .collect()
    };
    let p0 = hyndman_fan_7(&means(0.0), 99.85);
    assert_near(p0, 0.272747 + 0.256 * (0.3 - 0.272747), 1e-6, "HF7 by hand");
    for (target, pass) in [(0.801, false), (0.799, true)] {
        let b = target - p0;
        let rec = en_record(
            250.0,
            2.0,
            200.0,
            |s| {
                raised_cosine(s, centre, width)
                    .iter()
                    .map(|c| b + a * c)
                    .collect()
            },
            0.2,
        );
        let e = eval(&rec, "en14363");
        let v = find(&e, "yq_2m", w(1, L), Some("1"));
        assert_near(v.value, target, 1e-5, "(Y/Q)2m p99.85");
        assert_eq!((v.pass, v.limit), (pass, 0.8));
        let max = e.wheels()[0].windows[0].max.unwrap();
        assert_near(max.mean, b + 0.3, 1e-5, "highest window");
        assert_near(max.centre, 125.0, 1e-9, "highest window's centre");
        // Sum Y = Y_L - Y_R = 50 kN (Y/Q_L - 0.2): 50 (target - 0.2) kN.
        let sy = find(&e, "sum_y_2m", Subject::Axle(1), Some("1"));
        assert_near(sy.value, Q0 * (target - 0.2), 1.0, "(sum Y)2m [N]");
        assert!(sy.pass);
        // One section: the one-dimensional method is skipped, not an error.
        for c in ["yq_2m_onedim", "sum_y_2m_onedim"] {
            assert!(
                e.skipped.iter().any(|s| s.criterion == c
                    && s.reason.contains("zone 1")
                    && s.reason.contains("needs at least 2")),
                "{:#?}",
                e.skipped
            );
        }
        let expect: Vec<String> = if pass {
            vec![]
        } else {
            vec!["yq_2m 1L [1]".into()]
        };
        assert_eq!(failing(&e), expect);
    }
}

/// The radius at `s` of the zones record: tangent to 300 m (written as 0),
/// then R = 500 m (left-hand), R = 300 m (right-hand, negative), R = 200 m.
fn radius_at(s: f64) -> f64 {
    match s {
        s if s < 300.0 => 0.0,
        s if s < 400.0 => 500.0,
        s if s < 500.0 => -300.0,
        _ => 200.0,
    }
}

#[test]
fn en_zones_follow_the_curve_radius() {
    // 600 m at 5 m/s, 100 Hz: tangent 0..300 m (zone 1), R = 500 m
    // 300..400 m (zone 3), R = 300 m 400..500 m (zone 4), R = 200 m
    // 500..600 m (below 250 m, limit 1.2); one section each. 1L: Y/Q 0.5
    // with a 30 m plateau in the middle of each: 0.75, 0.85, 0.78, 1.1.
    // The 99.85 % value of each section's 2 m means is its plateau (dozens
    // of windows lie on it): 0.75 <= 0.8, 0.85 > 0.8 (fails), 0.78 <= 0.8,
    // and 1.1 <= 1.2 in the small-radius zone (it would fail 0.8). 1R: Y/Q
    // 0.3, so sum Y = 50 kN (Y/Q_L - 0.3) peaks at 40 kN < 43.33 kN.
    let levels = [(150.0, 0.25), (350.0, 0.35), (450.0, 0.28), (550.0, 0.6)];
    let mut rec = en_record(600.0, 5.0, 100.0, |s| plateaus(s, 0.5, &levels), 0.3);
    let Position::Distance(s) = rec.position.clone() else {
        unreachable!()
    };
    let radius: Vec<f64> = s.iter().map(|&s| radius_at(s)).collect();
    rec.aux = vec![aux("radius", "m", radius.clone())];
    let e = eval(&rec, "en14363");
    for (zone, want, pass) in [("1", 0.75, true), ("3", 0.85, false), ("4", 0.78, true)] {
        let v = find(&e, "yq_2m", w(1, L), Some(zone));
        assert_near(v.value, want, 1e-6, "(Y/Q)2m of the zone");
        assert_eq!((v.pass, v.limit), (pass, 0.8), "zone {zone}");
    }
    let v = find(&e, "yq_2m_small_radius", w(1, L), Some("R<250"));
    assert_near(v.value, 1.1, 1e-6, "(Y/Q)2m below 250 m");
    assert_eq!((v.pass, v.limit), (true, 1.2));
    let v = find(&e, "sum_y_2m", Subject::Axle(1), Some("R<250"));
    assert_near(v.value, 40e3, 0.1, "(sum Y)2m below 250 m");
    assert_eq!(failing(&e), ["yq_2m 1L [3]"]);
    let no_zone_2 = |c: &str| {
        e.skipped.iter().any(|s| {
            s.criterion == c && s.reason.starts_with("zone 2 ") && s.reason.contains("no section")
        })
    };
    assert!(
        no_zone_2("yq_2m") && no_zone_2("sum_y_2m"),
        "{:#?}",
        e.skipped
    );
    let sections: Vec<(String, usize)> = e
        .zones
        .iter()
        .map(|z| (z.zone.clone(), z.sections.len()))
        .collect();
    assert!(sections.contains(&("3".to_string(), 1)), "{sections:?}");

    // The same track as a signed curvature [1/m] (0 on tangent track), and
    // as a section table: the same verdicts.
    let mut by_curvature = rec.clone();
    let curvature = radius
        .iter()
        .map(|&r| if r == 0.0 { 0.0 } else { 1.0 / r })
        .collect();
    by_curvature.aux = vec![aux("curvature", "1/m", curvature)];
    assert_eq!(outcome(&eval(&by_curvature, "en14363")), outcome(&e));
    let mut untracked = rec.clone();
    untracked.aux.clear();
    let table = [
        (0.0, 300.0, None),
        (300.0, 400.0, Some(500.0)),
        (400.0, 500.0, Some(-300.0)),
        (500.0, 600.0, Some(200.0)),
    ];
    let config = sections_config(&table);
    let by_table = evaluate(&untracked, &builtin("en14363"), &config).unwrap();
    let rounded = |e: &Evaluation| -> Vec<(String, String, Option<String>, bool, i64)> {
        outcome(e)
            .into_iter()
            .map(|(c, p, z, ok, v)| (c, p, z, ok, (v * 1e6).round() as i64))
            .collect()
    };
    assert_eq!(rounded(&by_table), rounded(&e));
    // Without any track geometry the zoned criteria (all optional) are
    // skipped, not passed.
    let e = eval(&untracked, "en14363");
    assert!(
        e.verdicts.is_empty() && e.skipped.len() == 5,
        "{:#?}",
        e.skipped
    );
}

#[test]
fn en_track_shift_force_against_prudhomme_per_axle_load() {
    // 250 m tangent at 5 m/s, 100 Hz; a 30 m plateau of sum Y = Y_L - Y_R:
    // axle 1 (Q0 = 50 kN a wheel, P0 = 100 kN): 25 - (-20) = +45 kN against
    //   1.0 (10 + 100 / 3) = 43.333 kN: fails;
    // axle 2 (P0 = 100 kN): -22 - 20 = -42 kN, |-42| <= 43.333: passes;
    // axle 3 (Q0 = 70 kN, P0 = 140 kN): -25 - 20 = -45 kN against
    //   10 + 140 / 3 = 56.667 kN: passes (the lower tail is judged, against
    //   the axle's own limit).
    // Wheel Y/Q at most 0.5 < 0.8.
    let (len, v, fs) = (250.0, 5.0, 100.0);
    let n = (len / v * fs) as usize + 1;
    let s: Vec<f64> = (0..n).map(|i| v * i as f64 / fs).collect();
    let f = trapezoid(&s, 100.0, 10.0, 30.0);
    let y = |kn: f64| -> Vec<f64> { f.iter().map(|f| kn * 1e3 * f).collect() };
    let en = |axle, side, y, q0: f64| flanged(axle, side, y, vec![q0; n], q0, 70.0);
    let wheels = vec![
        en(1, L, y(25.0), Q0),
        en(1, R, y(-20.0), Q0),
        en(2, L, y(-22.0), Q0),
        en(2, R, y(20.0), Q0),
        en(3, L, y(-25.0), 70e3),
        en(3, R, y(20.0), 70e3),
    ];
    let mut rec = at_speed(n, fs, v, wheels);
    rec.aux.push(aux("curvature", "1/m", vec![0.0; n]));
    let e = eval(&rec, "en14363");
    let prudhomme = |alpha: f64, p0_kn: f64| alpha * (10.0 + p0_kn / 3.0) * 1e3;
    for (axle, sum_y, p0) in [(1, 45e3, 100.0), (2, 42e3, 100.0), (3, 45e3, 140.0)] {
        let v = find(&e, "sum_y_2m", Subject::Axle(axle), Some("1"));
        assert_near(v.value, sum_y, 0.1, "(sum Y)2m [N]");
        assert_near(v.limit, prudhomme(1.0, p0), 1e-6, "Prud'homme limit [N]");
    }
    assert_near(prudhomme(1.0, 100.0), 43_333.333, 1e-3, "10 + 100/3 kN");
    assert_eq!(failing(&e), ["sum_y_2m axle 1 [1]"]);
    // Freight wagons, alpha = 0.85: 36.833 kN for P0 = 100 kN, 48.167 kN for
    // 140 kN: axle 2's 42 kN now fails too.
    let freight = CriteriaSet::from_toml_str(
        r#"
extends = "en14363"
name = "en14363-freight"
[[criterion]]
id = "sum_y_2m"
quantity = "track_shift_force"
filter = { kind = "butterworth", order = 4, cutoff_hz = 20.0 }
window = { domain = "distance", length = 2.0, step = 0.5 }
statistic = { percentile = 99.85, method = "hyndman-fan-7" }
zones = ["1", "2", "3", "4", "R<250"]
limit = { prudhomme = { alpha = 0.85 } }
comparison = "<="
optional = true
"#,
        "freight.toml",
    )
    .unwrap();
    let e = evaluate(&rec, &freight, &EvalConfig::default()).unwrap();
    for (axle, p0) in [(1, 100.0), (2, 100.0), (3, 140.0)] {
        let v = find(&e, "sum_y_2m", Subject::Axle(axle), Some("1"));
        assert_near(v.limit, prudhomme(0.85, p0), 1e-6, "alpha 0.85 [N]");
    }
    assert_eq!(failing(&e), ["sum_y_2m axle 1 [1]", "sum_y_2m axle 2 [1]"]);
}

#[test]
fn en_one_dimensional_method_mean_plus_3_s_over_four_sections() {
    // 1000 m of tangent at 5 m/s, 100 Hz: zone 1 cut into round(1000 / 250)
    // = 4 sections of 250 m. 1L: Y/Q 0.4 with a 30 m plateau in the middle
    // of each section at 0.45, 0.55, 0.65, 0.75 (the sections' 99.85 %
    // values). Maximum of sections 0.75 <= 0.8: passes. One-dimensional:
    // mean 0.6, s = sqrt((0.15^2 + 0.05^2 + 0.05^2 + 0.15^2) / 3)
    // = sqrt(0.05 / 3) = 0.129099, 0.6 + 3 x 0.129099 = 0.987298 > 0.8:
    // fails. 1R: Y/Q 0.3 throughout: 0.3 + 3 x 0 = 0.3.
    // Sum Y = 50 kN (Y/Q_L - 0.3): sections 7.5, 12.5, 17.5, 22.5 kN,
    // maximum 22.5 kN, mean + 3 s = 15 + 3 x 6.454972 = 34.364916 kN, both
    // within 43.333 kN.
    let levels = [(125.0, 0.05), (375.0, 0.15), (625.0, 0.25), (875.0, 0.35)];
    let rec = en_record(1000.0, 5.0, 100.0, |s| plateaus(s, 0.4, &levels), 0.3);
    let e = eval(&rec, "en14363");
    let zone1 = e.zones.iter().find(|z| z.zone == "1").unwrap();
    assert_eq!(zone1.sections.len(), 4);
    let sections = [0.45, 0.55, 0.65, 0.75];
    let (mean, sd) = mean_and_sd(&sections);
    assert_near(mean + 3.0 * sd, 0.987298, 1e-6, "by hand");
    let one_dim = find(&e, "yq_2m_onedim", w(1, L), Some("1"));
    assert_near(one_dim.value, mean + 3.0 * sd, 1e-6, "(Y/Q)2m mean + 3 s");
    assert!(!one_dim.pass);
    assert!(
        one_dim.note.as_deref().unwrap_or("").contains("4 sections"),
        "{one_dim:?}"
    );
    assert_near(
        find(&e, "yq_2m", w(1, L), Some("1")).value,
        0.75,
        1e-6,
        "maximum of sections",
    );
    assert_near(
        find(&e, "yq_2m_onedim", w(1, R), Some("1")).value,
        0.3,
        1e-6,
        "1R",
    );
    let sums: Vec<f64> = sections.iter().map(|yq| Q0 * (yq - 0.3)).collect();
    let (mean, sd) = mean_and_sd(&sums);
    assert_near(mean + 3.0 * sd, 34_364.916, 1e-3, "by hand [N]");
    let v = find(&e, "sum_y_2m_onedim", Subject::Axle(1), Some("1"));
    assert_near(v.value, mean + 3.0 * sd, 0.1, "(sum Y)2m mean + 3 s [N]");
    assert_near(
        find(&e, "sum_y_2m", Subject::Axle(1), Some("1")).value,
        22.5e3,
        0.1,
        "max",
    );
    assert_eq!(failing(&e), ["yq_2m_onedim 1L [1]"]);
}
