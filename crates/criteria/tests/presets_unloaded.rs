//! Regression tests from the review of the standards presets: a lifted
//! wheel exceeds in every ratio criterion (paper section 4.2.2 (3), spec
//! §2.4 and §9.3: its Y/Q is +inf), wherever in the record and whatever the
//! other runs; the one-dimensional method keeps the two tails of the track
//! shift force apart (spec §2.3, §9.5); too few sections skip a zone rather
//! than stopping the evaluation.

mod common;

use common::standards::*;
use common::standards_records::*;
use derail_criteria::{CriteriaSet, EvalConfig, Position, Record, evaluate, evaluate_sets};

const FS: f64 = 1000.0;
const V: f64 = 20.0;

/// 1 kHz at 20 m/s, `secs` long, one axle with 60 deg flanges; wheel 1L's
/// Y/Q and Q are given per sample (Y = yq * Q: a lifted wheel carries no
/// lateral force either, and a linear filter keeps the ratio of two signals
/// in proportion), 1R runs at Y/Q 0.2.
fn one_axle(secs: f64, yq_l: impl Fn(f64) -> f64, q_l: impl Fn(f64) -> f64) -> Record {
    let n = (secs * FS) as usize + 1;
    let t: Vec<f64> = (0..n).map(|i| i as f64 / FS).collect();
    let wheels = vec![
        flanged(
            1,
            L,
            t.iter().map(|&t| yq_l(t) * q_l(t)).collect(),
            t.iter().map(|&t| q_l(t)).collect(),
            Q0,
            60.0,
        ),
        flanged(1, R, vec![0.2 * Q0; n], vec![Q0; n], Q0, 60.0),
    ];
    let mut r = at_speed(n, FS, V, wheels);
    r.position = Position::Distance(t.iter().map(|t| V * t).collect());
    r
}

fn tangent(len_m: f64) -> EvalConfig {
    sections_config(&[(0.0, len_m, None)])
}

#[test]
fn jnr_an_unloaded_run_fails_even_when_another_run_governs_by_peak() {
    // Run A at 0.20 s: Y/Q 0.85 for 5 ms with Q = 0 at one sample in it
    // (allowed 0.04 / 0.005 = 8, so only the lift can fail it).
    // Run B at 0.50 s: Y/Q 3.0 for 10 ms (allowed 0.04 / 0.010 = 4: passes
    // on its own, but its peak / allowed 0.75 is above run A's 0.106).
    let yq = |t: f64| {
        if (0.200..0.205).contains(&t) {
            0.85
        } else if (0.500..0.510).contains(&t) {
            3.0
        } else {
            0.3
        }
    };
    let q = |t: f64| if (t - 0.202).abs() < 1e-9 { 0.0 } else { Q0 };
    let e = eval(&one_axle(1.0, yq, q), "jnr-inverse-time");
    let v = find(&e, "qp_inverse_time", w(1, L), None);
    assert!(!v.pass, "{v:?}");
    assert!(
        v.note.as_deref().unwrap_or("").contains("unloaded"),
        "{v:?}"
    );
    // Without the lift, the same record passes (both runs within 0.04 / t).
    let e = eval(&one_axle(1.0, yq, |_| Q0), "jnr-inverse-time");
    assert!(find(&e, "qp_inverse_time", w(1, L), None).pass);
}

#[test]
fn a_partly_lifted_window_exceeds_in_the_windowed_criteria() {
    // Y/Q 0.3 throughout; 1L lifted (Q = 0) for 46 ms = 0.92 m at 1.0 s:
    // every 2 m window over it is partly unloaded (at least 1.08 m loaded,
    // so each still has a mean of 0.3 over its loaded length).
    let lifted = |t: f64| (1.000..1.046).contains(&t);
    let rec = one_axle(20.0, |_| 0.3, |t| if lifted(t) { 0.0 } else { Q0 });
    let cfg = tangent(400.0);
    let en = evaluate(&rec, &builtin("en14363"), &cfg).unwrap();
    let v = find(&en, "yq_2m", w(1, L), Some("1"));
    assert_near(v.value, 0.3, 1e-9, "the 2 m means over the loaded length");
    assert!(!v.pass, "a lift must fail (Y/Q = +inf): {v:?}");
    assert!(
        v.note.as_deref().unwrap_or("").contains("unloaded"),
        "{v:?}"
    );
    assert!(find(&en, "yq_2m", w(1, R), Some("1")).pass);
    let turnout = eval(&rec, "rtri-turnout");
    assert!(!find(&turnout, "yq_smv", w(1, L), None).pass);
    // Without the lift both pass at 0.3.
    let rec = one_axle(20.0, |_| 0.3, |_| Q0);
    let en = evaluate(&rec, &builtin("en14363"), &cfg).unwrap();
    assert!(find(&en, "yq_2m", w(1, L), Some("1")).pass);
}

/// Two tangent sections of 200 m; axle 1's track shift force (Y_L - Y_R)
/// is +30 kN over the first and -30 kN over the second, with excursions of
/// -5 kN / +5 kN: per section the 99.85 % and 0.15 % values are
/// (+30, -5) kN and (+5, -30) kN.
#[test]
fn the_one_dimensional_method_keeps_the_tails_of_sum_y_apart() {
    let n = (400.0 / V * FS) as usize + 1;
    let s: Vec<f64> = (0..n).map(|i| V * i as f64 / FS).collect();
    // Each section: a 100 m plateau at the main value and a 60 m one at the
    // other sign (smooth ramps of 10 m), so both tails are flat plateaus.
    let sum_y: Vec<f64> = s
        .iter()
        .map(|&x| {
            let (main, other, x0) = if x < 200.0 {
                (30e3, -5e3, 0.0)
            } else {
                (-30e3, 5e3, 200.0)
            };
            let u = x - x0;
            let ramp = |a: f64, b: f64| {
                ((u - a) / 10.0).clamp(0.0, 1.0) - ((u - b) / 10.0).clamp(0.0, 1.0)
            };
            main * ramp(10.0, 110.0) + other * ramp(120.0, 180.0)
        })
        .collect();
    // Y_L = sum_y / 2, Y_R = -sum_y / 2 (per-wheel sign: Y_R pushes right).
    let yl: Vec<f64> = sum_y.iter().map(|v| v / 2.0).collect();
    let yr: Vec<f64> = sum_y.iter().map(|v| -v / 2.0).collect();
    let wheels = vec![
        flanged(1, L, yl, vec![Q0; n], Q0, 60.0),
        flanged(1, R, yr, vec![Q0; n], Q0, 60.0),
    ];
    let rec = at_speed(n, FS, V, wheels);
    let cfg = sections_config(&[(0.0, 200.0, None), (200.0, 400.0, None)]);
    let e = evaluate(&rec, &builtin("en14363"), &cfg).unwrap();
    let v = find(
        &e,
        "sum_y_2m_onedim",
        derail_criteria::Subject::Axle(1),
        Some("1"),
    );
    // Upper tail: 30 and 5 kN: mean 17.5, s = 25 / sqrt 2 = 17.678, so
    // 17.5 + 3 x 17.678 = 70.53 kN; the lower tail mirrors it. Over the
    // sections' magnitudes (30, 30) it would be 30 kN and pass.
    let s_tail = 25e3 / 2f64.sqrt();
    assert_near(v.value, 17.5e3 + 3.0 * s_tail, 200.0, "mean + 3 s per tail");
    assert!(!v.pass, "70.5 kN against 43.3 kN: {v:?}");
    // The maximum of sections is 30 kN either way: passes.
    assert!(find(&e, "sum_y_2m", derail_criteria::Subject::Axle(1), Some("1")).pass);
}

#[test]
fn one_section_holding_windows_skips_the_one_dimensional_method() {
    // Two tangent sections, the second only 0.3 m long: no 0.5 m-step
    // window centre lies in it, so only one section has values.
    let rec = one_axle(12.0, |_| 0.3, |_| Q0);
    let cfg = sections_config(&[(0.0, 200.0, None), (200.1, 200.4, None)]);
    let sets = [
        builtin("en14363"),
        CriteriaSet::builtin("rtri-dynamic").unwrap(),
    ];
    let out = evaluate_sets(&rec, &sets, &cfg).expect("skipped, not an error");
    let en = &out[0];
    assert!(en.verdicts.iter().all(|v| v.criterion != "yq_2m_onedim"));
    assert!(
        en.skipped
            .iter()
            .any(|s| s.criterion == "yq_2m_onedim" && s.reason.contains("at least 2")),
        "{:?}",
        en.skipped
    );
    assert!(find(en, "yq_2m", w(1, L), Some("1")).pass);
    assert!(!out[1].verdicts.is_empty(), "the other set is still judged");
}

#[test]
fn a_named_track_channel_that_is_missing_is_an_error() {
    let rec = one_axle(2.0, |_| 0.3, |_| Q0);
    let cfg = EvalConfig {
        track_channel: Some("nosuch".into()),
        ..EvalConfig::default()
    };
    let err = evaluate(&rec, &builtin("en14363"), &cfg)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("nosuch") && err.contains("not in the record"),
        "{err}"
    );
}

#[test]
fn a_stretch_in_none_of_a_criterions_zones_is_reported_not_judged() {
    // 20 s at 20 m/s = 400 m: 0..250 m tangent (GB/T's R > 400 band), then
    // 150 m of R 200 m, below GB/T's Q/P bands: Y/Q 1.0 there is judged by
    // no Q/P limit, and the set says so.
    let rec = one_axle(20.0, |t| if t * V > 250.0 { 1.0 } else { 0.3 }, |_| Q0);
    let cfg = sections_config(&[(0.0, 250.0, None), (250.0, 400.0, Some(200.0))]);
    let e = evaluate(&rec, &builtin("gbt5599"), &cfg).unwrap();
    let why = e
        .skipped
        .iter()
        .find(|s| s.criterion == "qp" && s.reason.contains("none of its zones"))
        .unwrap_or_else(|| panic!("{:?}", e.skipped));
    assert!(
        why.reason.starts_with("150 m of the record"),
        "{}",
        why.reason
    );
    assert!(find(&e, "qp", w(1, L), Some("R>400")).pass);
}
