//! The pipeline end to end: unloaded samples, errors, derived series.

mod common;

use common::{knots, record, time_base, wheel};
use derail_criteria::{
    CriteriaError, CriteriaSet, EvalConfig, Position, PositionSource, Ratio, Side, Subject,
    WheelId, WindowValue, evaluate,
};

const Q0: f64 = 50e3;

/// 1 kHz, 1 s. 1L loaded at 50 kN with Y/Q 0.3, except samples 400..=409
/// where Q = 100 N (below q_eps = 500 N) and Y = 20 kN: Y/Q there would be
/// 200. 1R: Y/Q 0.4 throughout.
fn lifted_record() -> derail_criteria::Record {
    let n = 1000;
    let lifted = |i: usize| (400..=409).contains(&i);
    let ql = (0..n).map(|i| if lifted(i) { 100.0 } else { Q0 }).collect();
    let yl = (0..n)
        .map(|i| if lifted(i) { 20e3 } else { 0.3 * Q0 })
        .collect();
    record(
        time_base(n, 1000.0),
        Position::Speed(vec![20.0; n]),
        vec![
            wheel(1, Side::Left, yl, ql, Q0),
            wheel(1, Side::Right, vec![0.4 * Q0; n], vec![Q0; n], Q0),
        ],
    )
}

#[test]
fn unloaded_samples_never_reach_a_maximum() {
    let set = CriteriaSet::builtin("rtri-turnout").unwrap();
    let config = EvalConfig {
        series: true,
        ..EvalConfig::default()
    };
    let e = evaluate(&lifted_record(), &set, &config).unwrap();
    let l = &e.wheels()[0];
    assert!(
        (l.yq_max.unwrap().value - 0.3).abs() < 1e-12,
        "{:?}",
        l.yq_max
    );
    assert_eq!(l.unloaded_samples, 10);
    // Q steps 50 kN -> 100 N over one interval: q_eps = 500 N is crossed
    // 49.5/49.9 of the way in, on both sides; 9 whole intervals between.
    let edge = 0.001 * (1.0 - 49.5 / 49.9);
    assert!(
        (l.unloaded_s - (0.009 + 2.0 * edge)).abs() < 1e-12,
        "{}",
        l.unloaded_s
    );
    // Axle sum: 0.3 + 0.4 where both are loaded; the lifted samples are
    // counted apart.
    let a = &e.axles()[0];
    assert!((a.sum_abs_yq_max.unwrap().value - 0.7).abs() < 1e-12);
    assert_eq!(a.either_unloaded_samples, 10);
    // Sliding means exclude the lifted stretch (20 m/s, 2 cm a sample):
    // every defined window is 0.3.
    let smv = &l.windows[0];
    assert!((smv.max.unwrap().mean - 0.3).abs() < 1e-12);
    assert!(smv.partial > 0 && smv.undefined == 0);
    // The verdicts count unloaded time as exceeding (policy "exceeds"):
    // Y/Q max 0.3 < 1.1, but the wheel was lifted, so it fails, with a note.
    let v = e
        .verdicts
        .iter()
        .find(|v| {
            v.criterion == "yq_max" && v.subject == Subject::Wheel(WheelId::new(1, Side::Left))
        })
        .unwrap();
    assert!(!v.pass && (v.value - 0.3).abs() < 1e-12);
    assert!(v.note.as_deref().unwrap().contains("unloaded"), "{v:?}");
    // The series say "unloaded" explicitly.
    let series = l.series.as_ref().unwrap();
    assert_eq!(series.yq[405], Ratio::Unloaded);
    assert_eq!(series.yq[399], Ratio::Loaded(0.3));
    assert!((series.dq_q0.as_ref().unwrap()[405] - (Q0 - 100.0) / Q0).abs() < 1e-15);
    let sums = a.series.as_ref().unwrap();
    assert_eq!(sums[405], None);
    assert!((sums[0].unwrap() - 0.7).abs() < 1e-12);
    assert!(
        series.windows[0]
            .iter()
            .all(|w| matches!(w.value, WindowValue::Defined { .. }))
    );
    // t0 over 0.8 is the lifted stretch, exceeding because unloaded. Between
    // samples 399 and 400, g = Y - 0.8 Q goes -25000 -> 19920 N (crossing
    // at 25000/44920 = 0.556545 of the interval) and h = Q - q_eps goes
    // 49500 -> -400 N (at 0.991984): the run starts at the earlier crossing.
    // It ends, symmetrically, at 19920/44920 = 0.443455 after sample 409.
    let run = &l.runs[0].summary.runs[0];
    assert!(run.peak.is_none());
    assert!(
        (run.start_t - (0.399 + 0.001 * 25000.0 / 44920.0)).abs() < 1e-12,
        "{run:?}"
    );
    assert!(
        (run.end_t - (0.409 + 0.001 * 19920.0 / 44920.0)).abs() < 1e-12,
        "{run:?}"
    );
    assert!((run.unloaded_s - l.unloaded_s).abs() < 1e-15);
}

#[test]
fn smv_follows_distance_from_a_varying_speed() {
    // v = 2 + t m/s at 1 kHz for 2 s: s = 2 t + t^2 / 2 (the trapezoid rule
    // is exact for linear v), 6 m in all. Y/Q = 0.1 + 0.05 s is linear in
    // distance, so each 2 m window mean is its value at the window centre;
    // the last window [4, 6] has centre 5 m: 0.1 + 0.25 = 0.35.
    let n = 2001;
    let t = time_base(n, 1000.0);
    let s: Vec<f64> = t.iter().map(|&t| 2.0 * t + 0.5 * t * t).collect();
    let y: Vec<f64> = s.iter().map(|&s| (0.1 + 0.05 * s) * Q0).collect();
    let speed: Vec<f64> = t.iter().map(|&t| 2.0 + t).collect();
    let rec = record(
        t,
        Position::Speed(speed),
        vec![
            wheel(1, Side::Left, y.clone(), vec![Q0; n], Q0),
            wheel(1, Side::Right, y, vec![Q0; n], Q0),
        ],
    );
    let set = CriteriaSet::builtin("rtri-turnout").unwrap();
    let config = EvalConfig {
        series: true,
        ..EvalConfig::default()
    };
    let e = evaluate(&rec, &set, &config).unwrap();
    assert_eq!(e.config.position, PositionSource::SpeedIntegrated);
    let w = &e.wheels()[0].windows[0];
    assert_eq!(w.windows, 9);
    let max = w.max.unwrap();
    assert!(
        (max.mean - 0.35).abs() < 1e-9 && (max.centre - 5.0).abs() < 1e-9,
        "{max:?}"
    );
    for win in &e.wheels()[0].series.as_ref().unwrap().windows[0] {
        let WindowValue::Defined { mean, .. } = win.value else {
            panic!()
        };
        assert!((mean - (0.1 + 0.05 * win.centre)).abs() < 1e-9);
    }
    // Y/Q max at the end of the record: 0.1 + 0.05 * 6 = 0.4, at s = 6 m.
    let peak = e.wheels()[0].yq_max.unwrap();
    assert!((peak.value - 0.4).abs() < 1e-9 && (peak.s.unwrap() - 6.0).abs() < 1e-9);
}

#[test]
fn a_record_shorter_than_the_window_is_refused() {
    // 0.5 s at 2 m/s: 1 m of track, the 2 m window does not fit.
    let n = 501;
    let rec = record(
        time_base(n, 1000.0),
        Position::Speed(vec![2.0; n]),
        vec![
            wheel(1, Side::Left, vec![0.0; n], vec![Q0; n], Q0),
            wheel(1, Side::Right, vec![0.0; n], vec![Q0; n], Q0),
        ],
    );
    let err = evaluate(
        &rec,
        &CriteriaSet::builtin("rtri-turnout").unwrap(),
        &EvalConfig::default(),
    )
    .unwrap_err();
    assert!(
        matches!(err, CriteriaError::RecordShorterThanWindow { .. }),
        "{err}"
    );
}

#[test]
fn missing_or_bad_inputs_are_named() {
    let set = CriteriaSet::builtin("rtri-quasistatic").unwrap();
    let mut rec = lifted_record();
    rec.wheels[1].q0 = None;
    let err = evaluate(&rec, &set, &EvalConfig::default()).unwrap_err();
    assert_eq!(
        err.to_string(),
        "wheel 1R: static wheel load Q0 unknown; give --q0 or set q0 in the channel map (needed for criterion `dq_q0_max` (dQ/Q0))"
    );

    let mut rec = lifted_record();
    rec.wheels[0].y[123] = f64::NAN;
    let err = evaluate(&rec, &set, &EvalConfig::default()).unwrap_err();
    assert_eq!(
        err.to_string(),
        "wheel 1L: channel Y, sample 123: value NaN is not a finite number"
    );

    let mut rec = lifted_record();
    rec.wheels[1].q.pop();
    let err = evaluate(&rec, &set, &EvalConfig::default()).unwrap_err();
    assert_eq!(
        err.to_string(),
        "wheel 1R: channel Q has 999 samples, the time base has 1000"
    );

    let mut rec = lifted_record();
    rec.time[500] = rec.time[499];
    assert!(matches!(
        evaluate(&rec, &set, &EvalConfig::default()),
        Err(CriteriaError::TimeNotIncreasing { index: 500, .. })
    ));

    // A wheel that never carries load: its Y/Q is undefined throughout.
    // Under the paper's rule (unloaded counts as exceeding, Y/Q = +inf) the
    // peak criterion fails with the value +inf; under a rule that leaves
    // unloaded samples out it is not judged, with the reason; never an
    // error, never a pass.
    let mut rec = lifted_record();
    rec.wheels[1].q = vec![-1.0; 1000];
    let e = evaluate(&rec, &set, &EvalConfig::default()).unwrap();
    let v = e
        .verdicts
        .iter()
        .find(|v| v.criterion == "yq_max" && v.place() == "1R")
        .unwrap();
    assert!(!v.pass && v.value == f64::INFINITY, "{v:?}");
    assert!(v.note.as_deref().unwrap().contains("undefined throughout"));
    let mut ignoring = set.clone();
    ignoring
        .criteria
        .iter_mut()
        .for_each(|c| c.on_unloaded = derail_criteria::UnloadedPolicy::Ignore);
    let e = evaluate(&rec, &ignoring, &EvalConfig::default()).unwrap();
    assert!(
        e.verdicts
            .iter()
            .all(|v| v.place() != "1R" || v.criterion != "yq_max")
    );
    let s = e.skipped.iter().find(|s| s.criterion == "yq_max").unwrap();
    assert_eq!(s.subject.as_deref(), Some("1R"));
    assert!(
        s.reason
            .starts_with("wheel 1R: Y/Q is undefined throughout"),
        "{}",
        s.reason
    );

    // Axle sums need both wheels.
    let mut rec = lifted_record();
    rec.wheels.pop();
    let err = evaluate(
        &rec,
        &CriteriaSet::builtin("rtri-turnout").unwrap(),
        &EvalConfig::default(),
    )
    .unwrap_err();
    assert_eq!(
        err.to_string(),
        "axle 1: criterion `axle_sum_yq` needs both wheels, the record has only the left one"
    );
}

#[test]
fn events_carry_their_limit_and_position() {
    let t = time_base(1000, 1000.0);
    let y = knots(
        &t,
        &[(0.30, 20e3), (0.33, 50e3), (0.34, 50e3), (0.37, 20e3)],
    );
    let rec = record(
        t,
        Position::Distance((0..1000).map(|i| i as f64 * 0.01).collect()),
        vec![
            wheel(1, Side::Left, y, vec![Q0; 1000], Q0),
            wheel(1, Side::Right, vec![0.0; 1000], vec![Q0; 1000], Q0),
        ],
    );
    let e = evaluate(
        &rec,
        &CriteriaSet::builtin("rtri-dynamic").unwrap(),
        &EvalConfig::default(),
    )
    .unwrap();
    let events = e.events();
    assert_eq!(events.len(), 1);
    let ev = events[0];
    assert_eq!((ev.wheel.to_string().as_str(), ev.limit), ("1L", 0.8));
    assert_eq!(ev.criteria, ["yq_t0".to_string()]);
    // 10 m/s: 0.32 s -> 3.2 m, 0.35 s -> 3.5 m.
    assert!(
        (ev.run.start_s.unwrap() - 3.2).abs() < 1e-9 && (ev.run.end_s.unwrap() - 3.5).abs() < 1e-9
    );
    assert_eq!(e.config.position, PositionSource::DistanceChannel);
    assert!((e.wheels()[0].t0_s().unwrap() - 0.03).abs() < 1e-9);
}

/// A non-finite input is reported at its own sample also when a filtered
/// chain meets it first: the zero-phase filter spreads it over the samples
/// before it (the backward pass), whose filtered values are not the input's
/// fault.
#[test]
fn a_non_finite_input_is_named_at_its_sample_through_a_filter() {
    let n = 20_000;
    let mut rec = record(
        time_base(n, 1000.0),
        Position::Speed(vec![20.0; n]),
        vec![
            wheel(1, Side::Left, vec![0.3 * Q0; n], vec![Q0; n], Q0),
            wheel(1, Side::Right, vec![0.4 * Q0; n], vec![Q0; n], Q0),
        ],
    );
    rec.wheels[1].q[15_000] = f64::INFINITY;
    let want = "wheel 1R: channel Q, sample 15000: value inf is not a finite number";
    let aar = CriteriaSet::builtin("aar-chapter11").unwrap();
    let rtri = CriteriaSet::builtin("rtri-dynamic").unwrap();
    for sets in [vec![aar.clone()], vec![aar, rtri]] {
        let err = derail_criteria::evaluate_sets(&rec, &sets, &EvalConfig::default()).unwrap_err();
        assert_eq!(err.error.to_string(), want);
    }
}
