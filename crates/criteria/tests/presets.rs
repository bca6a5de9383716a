//! Every built-in criteria set, parsed and evaluated on a small constructed
//! record whose pass/fail is worked out by hand below.

mod common;

use common::{knots, record, time_base, wheel};
use derail_criteria::{
    CriteriaError, CriteriaSet, EvalConfig, Evaluation, Position, Side, StaticLoadOrigin,
    StaticLoadSource, Subject, UnloadedThreshold, Verdict, WheelId, builtin_names, evaluate,
};

const Q0: f64 = 50e3;

fn verdict<'a>(e: &'a Evaluation, criterion: &str, subject: Subject) -> &'a Verdict {
    e.verdicts
        .iter()
        .find(|v| v.criterion == criterion && v.subject == subject)
        .unwrap_or_else(|| panic!("no verdict {criterion} for {subject:?}: {:#?}", e.verdicts))
}

fn w(axle: u32, side: Side) -> Subject {
    Subject::Wheel(WheelId::new(axle, side))
}

#[test]
fn every_builtin_set_parses_with_paper_confidence() {
    // The RTRI sets come first; the other standards' presets follow
    // (tests/presets_*.rs).
    let names = builtin_names();
    assert_eq!(
        names[..4],
        [
            "rtri-dynamic",
            "rtri-quasistatic",
            "rtri-turnout",
            "rtri-unbalance"
        ]
    );
    for name in names.into_iter().take(4) {
        let set = CriteriaSet::builtin(name).unwrap();
        assert_eq!(set.name, name);
        assert_eq!(set.confidence, derail_criteria::Confidence::B);
        assert!(
            set.criteria.iter().all(|c| c.filter.is_none()),
            "{name}: the RTRI sets use no filter"
        );
    }
    let err = CriteriaSet::builtin("en-14363").unwrap_err();
    assert!(
        err.to_string().contains("rtri-dynamic, rtri-quasistatic"),
        "{err}"
    );
}

/// 1 kHz, one axle, Q = 50 kN on both wheels, 60 deg flanges.
/// 1L: Y ramps 20 -> 50 kN over 0.30..0.33 s, holds to 0.34 s, back to 20 kN
///     at 0.37 s: Y/Q > 0.8 from 0.32 s to 0.35 s, t0 = 30 ms > 15 ms: fails.
/// 1R: a spike to Y = 75 kN (Y/Q 1.5) at 0.600 s from 20 kN at 0.595 and
///     0.605 s: above 40 kN for 2 * 5 ms * (1 - 20/55) = 6.364 ms: passes,
///     though its peak is almost twice the limit.
fn dynamic_record() -> derail_criteria::Record {
    let t = time_base(1000, 1000.0);
    let yl = knots(
        &t,
        &[(0.30, 20e3), (0.33, 50e3), (0.34, 50e3), (0.37, 20e3)],
    );
    let yr = knots(&t, &[(0.595, 20e3), (0.600, 75e3), (0.605, 20e3)]);
    let q = vec![Q0; t.len()];
    record(
        t,
        Position::None,
        vec![
            wheel(1, Side::Left, yl, q.clone(), Q0),
            wheel(1, Side::Right, yr, q, Q0),
        ],
    )
}

#[test]
fn rtri_dynamic_judges_the_time_duration_not_the_peak() {
    let set = CriteriaSet::builtin("rtri-dynamic").unwrap();
    let e = evaluate(&dynamic_record(), &set, &EvalConfig::default()).unwrap();
    let l = verdict(&e, "yq_t0", w(1, Side::Left));
    assert!(!l.pass);
    assert!((l.value - 0.030).abs() < 1e-9, "{l:?}");
    assert_eq!((l.limit, l.threshold, l.unit), (0.015, Some(0.8), "s"));
    let r = verdict(&e, "yq_t0", w(1, Side::Right));
    assert!(r.pass);
    assert!(
        (r.value - 0.010 * (1.0 - 20.0 / 55.0)).abs() < 1e-9,
        "{r:?}"
    );
    let peak = e.wheels()[1].yq_max.unwrap();
    assert!((peak.value - 1.5).abs() < 1e-12 && (peak.t - 0.6).abs() < 1e-9);
    assert_eq!(e.verdicts.len(), 2);
    assert_eq!(e.events().len(), 2);
}

#[test]
fn rtri_dynamic_takes_1_0_for_a_70_deg_flange() {
    // With 70 deg the limit is 1.0; 1L peaks at exactly Y/Q = 1.0 and never
    // exceeds it: t0 = 0.
    let mut rec = dynamic_record();
    rec.wheels[0].flange_angle = Some(70f64.to_radians());
    let set = CriteriaSet::builtin("rtri-dynamic").unwrap();
    let e = evaluate(&rec, &set, &EvalConfig::default()).unwrap();
    let l = verdict(&e, "yq_t0", w(1, Side::Left));
    assert_eq!((l.threshold, l.value, l.pass), (Some(1.0), 0.0, true));
    // 65 deg takes the conservative step, 0.8.
    rec.wheels[0].flange_angle = Some(65f64.to_radians());
    let e = evaluate(&rec, &set, &EvalConfig::default()).unwrap();
    assert_eq!(verdict(&e, "yq_t0", w(1, Side::Left)).threshold, Some(0.8));
}

#[test]
fn rtri_dynamic_refuses_to_guess_a_flange_angle() {
    let set = CriteriaSet::builtin("rtri-dynamic").unwrap();
    let mut rec = dynamic_record();
    rec.wheels[1].flange_angle = None;
    let err = evaluate(&rec, &set, &EvalConfig::default()).unwrap_err();
    assert!(
        matches!(err, CriteriaError::FlangeAngleUnknown { wheel, .. } if wheel.to_string() == "1R")
    );
    // An explicit limit replaces the table: at 1.6 no wheel exceeds.
    let config = EvalConfig {
        yq_limit: Some(1.6),
        ..EvalConfig::default()
    };
    let e = evaluate(&rec, &set, &config).unwrap();
    assert!(
        e.verdicts
            .iter()
            .all(|v| v.pass && v.value == 0.0 && v.threshold == Some(1.6))
    );
    // Below 60 deg there is no value in the table.
    rec.wheels[1].flange_angle = Some(55f64.to_radians());
    let err = evaluate(&rec, &set, &EvalConfig::default()).unwrap_err();
    assert!(
        err.to_string().contains("55.00 deg is outside the table"),
        "{err}"
    );
}

#[test]
fn rtri_quasistatic_pairs_yq_and_wheel_load_reduction() {
    // 1L: Q = 50 kN, Y peaks at 35 kN: Y/Q 0.7 <= 0.8, dQ/Q0 = 0 <= 0.6.
    // 1R: Y = 5 kN, Q dips to 15 kN at 0.5 s: Y/Q 5/15 = 0.333 <= 0.8,
    //     dQ/Q0 = (50 - 15)/50 = 0.7 > 0.6: fails.
    let t = time_base(1000, 1000.0);
    let yl = knots(&t, &[(0.2, 10e3), (0.25, 35e3), (0.3, 10e3)]);
    let qr = knots(&t, &[(0.4, Q0), (0.5, 15e3), (0.6, Q0)]);
    let rec = record(
        t.clone(),
        Position::None,
        vec![
            wheel(1, Side::Left, yl, vec![Q0; 1000], Q0),
            wheel(1, Side::Right, vec![5e3; 1000], qr, Q0),
        ],
    );
    let set = CriteriaSet::builtin("rtri-quasistatic").unwrap();
    let e = evaluate(&rec, &set, &EvalConfig::default()).unwrap();
    let v = verdict(&e, "yq_max", w(1, Side::Left));
    assert!(v.pass && (v.value - 0.7).abs() < 1e-12);
    let v = verdict(&e, "yq_max", w(1, Side::Right));
    assert!(v.pass && (v.value - 1.0 / 3.0).abs() < 1e-12);
    let v = verdict(&e, "dq_q0_max", w(1, Side::Left));
    assert!(v.pass && v.value.abs() < 1e-12);
    let v = verdict(&e, "dq_q0_max", w(1, Side::Right));
    assert!(!v.pass && (v.value - 0.7).abs() < 1e-12 && (v.at_t.unwrap() - 0.5).abs() < 1e-9);
    assert!(!e.passes());
}

/// 1 kHz for 2 s at 5 m/s (speed channel, 0..10 m, 5 mm a sample).
/// 1L (Q0 = Q = 50 kN): Y/Q 0.5, and 0.9 on samples 800..=900 (4.0..4.5 m).
/// 1R (Q0 = Q = 40 kN): Y/Q 0.2, and -0.6 on the same samples.
fn turnout_record() -> derail_criteria::Record {
    let n = 2001;
    let t = time_base(n, 1000.0);
    let plateau = |i: usize| (800..=900).contains(&i);
    let yl = (0..n)
        .map(|i| if plateau(i) { 0.9 } else { 0.5 } * Q0)
        .collect();
    let yr = (0..n)
        .map(|i| if plateau(i) { -0.6 } else { 0.2 } * 40e3)
        .collect();
    record(
        t,
        Position::Speed(vec![5.0; n]),
        vec![
            wheel(1, Side::Left, yl, vec![Q0; n], Q0),
            wheel(1, Side::Right, yr, vec![40e3; n], 40e3),
        ],
    )
}

#[test]
fn rtri_turnout_by_hand() {
    let set = CriteriaSet::builtin("rtri-turnout").unwrap();
    // K needs measured static loads (a weighing): 50 kN and 40 kN.
    let config = EvalConfig {
        measured_static_loads: vec![
            (WheelId::new(1, Side::Left), 50e3),
            (WheelId::new(1, Side::Right), 40e3),
        ],
        ..EvalConfig::default()
    };
    let e = evaluate(&turnout_record(), &set, &config).unwrap();
    // Y/Q max: 0.9 and 0.2 < 1.1.
    assert!(verdict(&e, "yq_max", w(1, Side::Left)).pass);
    assert!((verdict(&e, "yq_max", w(1, Side::Left)).value - 0.9).abs() < 1e-12);
    // 2 m smv: the plateau's excess 0.4 over 0.5 m plus two ramp triangles
    // 0.4 * 0.005 / 2: (0.2 + 0.002) / 2 + 0.5 = 0.601 < 0.8.
    let smv = verdict(&e, "yq_smv", w(1, Side::Left));
    assert!(smv.pass && (smv.value - 0.601).abs() < 1e-9, "{smv:?}");
    let c = smv.at_s.unwrap();
    assert!((c - 4.0).abs() < 1e-9 || (c - 4.5).abs() < 1e-9, "{c}");
    assert!((verdict(&e, "yq_smv", w(1, Side::Right)).value - 0.2).abs() < 1e-9);
    // Axle sum on the plateau: 0.9 + 0.6 = 1.5 >= 1.4: fails.
    let sum = verdict(&e, "axle_sum_yq", Subject::Axle(1));
    assert!(!sum.pass && (sum.value - 1.5).abs() < 1e-12);
    assert!((sum.at_t.unwrap() - 0.8).abs() < 1e-9);
    // t0 over 0.8: Y/Q 0.5 -> 0.9 crosses 0.8 at 3/4 of the interval before
    // sample 800 and at 1/4 of the one after 900:
    // 0.90025 - 0.79975 = 0.1005 s < 0.150 s.
    let t0 = verdict(&e, "yq_t0", w(1, Side::Left));
    assert!(t0.pass && (t0.value - 0.1005).abs() < 1e-9, "{t0:?}");
    assert_eq!(verdict(&e, "yq_t0", w(1, Side::Right)).value, 0.0);
    // K from the measured static loads: 50 / 40 = 1.25 <= 1.5.
    let k = verdict(&e, "k_ratio", Subject::Axle(1));
    assert!(k.pass && (k.value - 1.25).abs() < 1e-12);
    assert_eq!(e.axles()[0].k.unwrap().origin, StaticLoadOrigin::Measured);
    assert_eq!(e.verdicts.len(), 2 + 2 + 1 + 2 + 1);
    assert!(e.skipped.is_empty());
}

/// The nominal Q0 is no static load: with Q0 = 50 kN and 40 kN given but
/// nothing measured (and no standstill: the record runs at 5 m/s), K is not
/// judged for axle 1, with the reason, and no K is reported.
#[test]
fn rtri_turnout_does_not_take_k_from_the_nominal_q0() {
    let set = CriteriaSet::builtin("rtri-turnout").unwrap();
    let e = evaluate(&turnout_record(), &set, &EvalConfig::default()).unwrap();
    assert!(e.verdicts.iter().all(|v| v.criterion != "k_ratio"));
    assert_eq!(e.skipped.len(), 1, "{:?}", e.skipped);
    let s = &e.skipped[0];
    assert_eq!(
        (s.criterion.as_str(), s.subject.as_deref()),
        ("k_ratio", Some("axle 1"))
    );
    assert!(
        s.reason.starts_with(
            "axle 1: no measured static wheel loads; give them in the channel map or --static-stretch"
        ),
        "{}",
        s.reason
    );
    assert!(e.axles()[0].k.is_none() && e.unbalance.is_empty());
    assert_eq!(e.verdicts.len(), 2 + 2 + 1 + 2);
}

#[test]
fn rtri_turnout_skips_k_when_static_loads_are_unknown() {
    // Without Q0 (and an absolute unloaded threshold) the K criterion, which
    // is optional in this set, is skipped with its reason, not passed.
    let mut rec = turnout_record();
    rec.wheels.iter_mut().for_each(|w| w.q0 = None);
    let config = EvalConfig {
        unloaded: UnloadedThreshold::Newtons(500.0),
        ..EvalConfig::default()
    };
    let set = CriteriaSet::builtin("rtri-turnout").unwrap();
    let e = evaluate(&rec, &set, &config).unwrap();
    assert_eq!(e.skipped.len(), 1);
    assert!(
        e.skipped[0].reason.contains("standstill"),
        "{:?}",
        e.skipped
    );
    assert!(e.verdicts.iter().all(|v| v.criterion != "k_ratio"));
}

/// 100 Hz for 4 s; standing (speed 0) until 1.5 s, then accelerating.
/// Axle 1 stands on QL = 60 kN, QR = 40 kN: K = 1.5 <= 1.5 passes.
/// Axle 2 stands on QL = 20 kN, QR = 50 kN: K = 2.5 fails (the paper's
/// derailing case, K = 1/2.5). Once moving, all loads become 45 kN.
#[test]
fn rtri_unbalance_from_a_standstill() {
    let t = time_base(400, 100.0);
    let speed = knots(&t, &[(1.5, 0.0), (2.5, 20.0)]);
    let load = |standing: f64| -> Vec<f64> {
        t.iter()
            .map(|&t| if t < 2.0 { standing } else { 45e3 })
            .collect()
    };
    let mut wheels = vec![
        wheel(1, Side::Left, vec![0.0; 400], load(60e3), 1.0),
        wheel(1, Side::Right, vec![0.0; 400], load(40e3), 1.0),
        wheel(2, Side::Left, vec![0.0; 400], load(20e3), 1.0),
        wheel(2, Side::Right, vec![0.0; 400], load(50e3), 1.0),
    ];
    wheels.iter_mut().for_each(|w| w.q0 = None);
    let rec = record(t, Position::Speed(speed), wheels);
    let set = CriteriaSet::builtin("rtri-unbalance").unwrap();
    let e = evaluate(&rec, &set, &EvalConfig::default()).unwrap();
    let k1 = verdict(&e, "k_ratio", Subject::Axle(1));
    assert!(k1.pass && (k1.value - 1.5).abs() < 1e-12, "{k1:?}");
    let k2 = verdict(&e, "k_ratio", Subject::Axle(2));
    assert!(!k2.pass && (k2.value - 2.5).abs() < 1e-12);
    let (_, k) = e.unbalance[0];
    assert_eq!(
        k.origin,
        StaticLoadOrigin::Stationary {
            from_s: 0.0,
            to_s: 1.5
        }
    );
    assert!(
        e.chains.is_empty(),
        "a static set runs no pass over the series"
    );

    // A caller's stretch gives the same, a stretch while moving does not.
    let stretch = |from_s, to_s| EvalConfig {
        static_loads: StaticLoadSource::Stretch { from_s, to_s },
        ..EvalConfig::default()
    };
    let e = evaluate(&rec, &set, &stretch(0.2, 1.0)).unwrap();
    assert!((verdict(&e, "k_ratio", Subject::Axle(2)).value - 2.5).abs() < 1e-12);
    let e = evaluate(&rec, &set, &stretch(2.5, 3.5)).unwrap();
    assert!((verdict(&e, "k_ratio", Subject::Axle(2)).value - 1.0).abs() < 1e-12);
    // No speed, nothing measured: not judged per axle with the reason,
    // never a pass (and nothing is an error).
    let mut blind = rec.clone();
    blind.position = Position::None;
    let e = evaluate(&blind, &set, &EvalConfig::default()).unwrap();
    assert!(e.verdicts.is_empty() && !e.passes() && !e.fails());
    let subjects: Vec<_> = e.skipped.iter().map(|s| s.subject.as_deref()).collect();
    assert_eq!(subjects, [Some("axle 1"), Some("axle 2")]);
    assert!(
        e.skipped[0].reason.starts_with(
            "axle 1: no measured static wheel loads; give them in the channel map or --static-stretch (the record has no speed or distance channel"
        ),
        "{}",
        e.skipped[0].reason
    );
}

/// Measured static loads (a weighing) take precedence over the nominal Q0,
/// which is the same on both wheels: QL = 62 kN, QR = 48 kN gives
/// K = 62 / 48 = 1.2917 <= 1.5 (pass) on axle 1; QL = 30 kN, QR = 80 kN gives
/// K = 2.667 (fail) on axle 2. An explicit stretch still wins over them.
#[test]
fn rtri_unbalance_from_measured_static_loads() {
    let t = time_base(400, 100.0);
    let n = t.len();
    let wheels = vec![
        wheel(1, Side::Left, vec![0.0; n], vec![55e3; n], 1.0),
        wheel(1, Side::Right, vec![0.0; n], vec![55e3; n], 1.0),
        wheel(2, Side::Left, vec![0.0; n], vec![55e3; n], 1.0),
        wheel(2, Side::Right, vec![0.0; n], vec![55e3; n], 1.0),
    ];
    let rec = record(t, Position::Speed(vec![10.0; n]), wheels);
    let measured = vec![
        (WheelId::new(1, Side::Left), 62e3),
        (WheelId::new(1, Side::Right), 48e3),
        (WheelId::new(2, Side::Left), 30e3),
        (WheelId::new(2, Side::Right), 80e3),
    ];
    let config = EvalConfig {
        measured_static_loads: measured,
        ..EvalConfig::default()
    };
    let set = CriteriaSet::builtin("rtri-unbalance").unwrap();
    let e = evaluate(&rec, &set, &config).unwrap();
    let k1 = verdict(&e, "k_ratio", Subject::Axle(1));
    assert!(k1.pass && (k1.value - 62.0 / 48.0).abs() < 1e-12, "{k1:?}");
    let k2 = verdict(&e, "k_ratio", Subject::Axle(2));
    assert!(!k2.pass && (k2.value - 80.0 / 30.0).abs() < 1e-12, "{k2:?}");
    assert_eq!(e.unbalance[0].1.origin, StaticLoadOrigin::Measured);
    let stretch = EvalConfig {
        static_loads: StaticLoadSource::Stretch {
            from_s: 0.5,
            to_s: 1.5,
        },
        ..config
    };
    let e = evaluate(&rec, &set, &stretch).unwrap();
    assert!((verdict(&e, "k_ratio", Subject::Axle(2)).value - 1.0).abs() < 1e-12);
}
