//! The records and shorthands shared by the standards presets' tests
//! (`tests/presets_fra.rs`, `presets_aar.rs`, `presets_en14363.rs`,
//! `presets_gbt5599.rs`, `presets_jnr.rs`, and `presets_together.rs`, which
//! judges these records by every set at once), with the hand arithmetic of
//! their outcomes.
//!
//! Filters: the presets low-pass Y and Q (25 Hz FRA/AAR, 20 Hz EN/GB) with a
//! zero-phase 4th-order Butterworth. A zero-phase filter with unit DC gain
//! leaves straight lines straight and keeps areas, so the excursions below
//! are long ramps whose limit crossings lie at least ~0.1 s from any kink
//! (the slowest pole decays with a time constant of about 17 ms at 25 Hz),
//! or smooth bumps whose content lies far below the cut-off: the crossings
//! and window means then move by far less than the tolerances used.

use super::knots;
use super::standards::{at_speed, aux, flanged, trapezoid};
use derail_criteria::{
    CriteriaSet, EvalConfig, Evaluation, Position, Record, Side, TrackSection, evaluate,
};

pub const Q0: f64 = 50e3;
pub const L: Side = Side::Left;
pub const R: Side = Side::Right;

pub fn builtin(name: &str) -> CriteriaSet {
    CriteriaSet::builtin(name).unwrap()
}

pub fn eval(rec: &Record, set: &str) -> Evaluation {
    evaluate(rec, &builtin(set), &EvalConfig::default()).unwrap()
}

pub fn assert_near(got: f64, want: f64, tol: f64, what: &str) {
    assert!(
        (got - want).abs() <= tol,
        "{what}: got {got}, want {want} +- {tol}"
    );
}

// ---------------------------------------------------------------- FRA ----

/// FRA records: 500 Hz for 6 s at 2 m/s (s = 2 t), so 1.524 m of travel
/// takes 0.762 s, 45 times the 25 Hz filter's slowest time constant.
pub const FRA_FS: f64 = 500.0;
pub const FRA_V: f64 = 2.0;
pub const FRA_N: usize = 3001;
/// Ramp time of the trapezoid excursions [s].
pub const RAMP: f64 = 0.5;

pub fn fra_time() -> Vec<f64> {
    (0..FRA_N).map(|i| i as f64 / FRA_FS).collect()
}

/// The plateau [s] of a trapezoid (ramps of `RAMP`) whose part above the
/// level `l` (0..1 of its height) covers `run_m` of travel at `FRA_V`:
/// `run = v (plateau + 2 RAMP (1 - l))`.
pub fn plateau_for(run_m: f64, l: f64) -> f64 {
    plateau_ramp(run_m, l, RAMP)
}

/// [`plateau_for`] with ramps of `ramp` [s].
pub fn plateau_ramp(run_m: f64, l: f64, ramp: f64) -> f64 {
    run_m / FRA_V - 2.0 * ramp * (1.0 - l)
}

/// A 75 deg wheel with constant Q = `q0` and Y = `yq` Q.
pub fn fra_wheel(axle: u32, side: Side, yq: &[f64], q0: f64) -> derail_criteria::WheelChannels {
    let y = yq.iter().map(|r| r * q0).collect();
    flanged(axle, side, y, vec![q0; yq.len()], q0, 75.0)
}

/// The record of [`fra_truck_side_lv_is_a_ratio_of_sums_over_the_bogie_side`]
/// (`tests/presets_fra.rs`).
pub fn fra_truck_record() -> Record {
    let t = fra_time();
    let l = 0.6 / 0.76;
    let f1 = trapezoid(&t, 0.5, RAMP, plateau_for(1.6, l));
    let f3 = trapezoid(&t, 3.0, RAMP, plateau_for(1.4, l));
    let k = |f: &[f64], k: f64| -> Vec<f64> { f.iter().map(|f| k * f).collect() };
    let quiet = vec![0.0; FRA_N];
    let wheels = vec![
        fra_wheel(1, L, &k(&f1, 0.9), 80e3),
        fra_wheel(1, R, &k(&f1, 0.24), Q0),
        fra_wheel(2, L, &k(&f1, 0.2), 20e3),
        fra_wheel(2, R, &quiet, Q0),
        fra_wheel(3, L, &k(&f3, 0.24), Q0),
        fra_wheel(3, R, &k(&f3, 0.9), 80e3),
        fra_wheel(4, L, &quiet, Q0),
        fra_wheel(4, R, &k(&f3, 0.2), 20e3),
    ];
    at_speed(FRA_N, FRA_FS, FRA_V, wheels)
}

// ----------------------------------------------------------- EN 14363 ----

/// EN records: a tangent (`curvature` = 0) of `len` m at `v` m/s, `fs` Hz,
/// axle 1 with Y/Q `yq_l(s)` on the left and `yq_r` on the right, Q = Q0.
pub fn en_record(
    len: f64,
    v: f64,
    fs: f64,
    yq_l: impl Fn(&[f64]) -> Vec<f64>,
    yq_r: f64,
) -> Record {
    let n = (len / v * fs).round() as usize + 1;
    let s: Vec<f64> = (0..n).map(|i| v * i as f64 / fs).collect();
    let wheels = vec![
        fra_wheel(1, L, &yq_l(&s), Q0),
        fra_wheel(1, R, &vec![yq_r; n], Q0),
    ];
    let mut rec = at_speed(n, fs, v, wheels);
    rec.aux.push(aux("curvature", "1/m", vec![0.0; n]));
    rec
}

/// Y/Q `base` plus plateaus `(centre [m], height)`: 30 m flat, ramps of
/// 10 m (2 s at 5 m/s, far slower than the 20 Hz filter).
pub fn plateaus(s: &[f64], base: f64, bumps: &[(f64, f64)]) -> Vec<f64> {
    let mut out = vec![base; s.len()];
    for &(centre, height) in bumps {
        for (o, f) in out.iter_mut().zip(trapezoid(s, centre - 25.0, 10.0, 30.0)) {
            *o += height * f;
        }
    }
    out
}

/// One verdict per (criterion, subject, zone) as comparable tuples.
pub fn outcome(e: &Evaluation) -> Vec<(String, String, Option<String>, bool, f64)> {
    e.verdicts
        .iter()
        .map(|v| {
            (
                v.criterion.clone(),
                v.place(),
                v.zone.clone(),
                v.pass,
                v.value,
            )
        })
        .collect()
}

// ---------------------------------------------------------- GB/T 5599 ----

/// 800 m at 20 m/s (72 km/h), 500 Hz; R = 500 m over 0..400 m ("R>400"),
/// R = 300 m over 400..800 m ("250..400"). `g(c)`: a 40 m plateau centred at `c` m with
/// ramps of 10 m (0.5 s). Static loads 50 kN a wheel (P0 = 100 kN).
/// 1L: Q/P 0.3 + 0.55 (g(200) + g(600)), 1R: 0.3.
/// Axle 2: Y = 30 kN g(200) left, -20 kN g(200) right: H = +50 kN.
/// Axle 3: Y = -22 kN g(600) left, +25 kN g(600) right: H = -47 kN.
pub fn gbt_radius_record() -> Record {
    let (v, fs) = (20.0, 500.0);
    let n = (800.0 / v * fs) as usize + 1;
    let s: Vec<f64> = (0..n).map(|i| v * i as f64 / fs).collect();
    let g = |c: f64| trapezoid(&s, c - 30.0, 10.0, 40.0);
    let (g200, g600) = (g(200.0), g(600.0));
    let y = |g: &[f64], kn: f64| -> Vec<f64> { g.iter().map(|g| kn * 1e3 * g).collect() };
    let yq_1l: Vec<f64> = g200
        .iter()
        .zip(&g600)
        .map(|(a, b)| 0.3 + 0.55 * (a + b))
        .collect();
    let cn = |axle, side, y| flanged(axle, side, y, vec![Q0; n], Q0, 70.0);
    let wheels = vec![
        fra_wheel(1, L, &yq_1l, Q0),
        fra_wheel(1, R, &vec![0.3; n], Q0),
        cn(2, L, y(&g200, 30.0)),
        cn(2, R, y(&g200, -20.0)),
        cn(3, L, y(&g600, -22.0)),
        cn(3, R, y(&g600, 25.0)),
    ];
    let mut rec = at_speed(n, fs, v, wheels);
    let radius = s
        .iter()
        .map(|&s| if s < 400.0 { 500.0 } else { 300.0 })
        .collect();
    rec.aux.push(aux("radius", "m", radius));
    rec
}

// ---------------------------------------------------- JNR inverse time ----

/// 1 kHz for 1 s, no filter. Pulses of Q/P from 0.4 to `peak` and back,
/// each edge one sample (1 ms) long: 0.8 is crossed at the fraction
/// c = 0.4 / (peak - 0.4) of the rising edge and 1 - c of the falling one,
/// so the run above 0.8 lasts (t2 - t1) + 1 ms (1 - 2 c), t1 the start of
/// the rising edge and t2 that of the falling one (see `pulse`).
/// 1L: 1.2 for 30 ms; 1R: 1.2 for 40 ms; 2L: 0.85 for 61 ms; 2R: 3.5 for
/// 9 ms; 3L: unloaded (Q = 0) for 5 ms, Y = 0; 3R: Q/P 0.3 throughout.
pub fn jnr_record() -> Record {
    let n = 1001;
    let t: Vec<f64> = (0..n).map(|i| i as f64 / 1000.0).collect();
    let pulse = |t1: f64, t2: f64, peak: f64| {
        knots(
            &t,
            &[(t1, 0.4), (t1 + 0.001, peak), (t2, peak), (t2 + 0.001, 0.4)],
        )
    };
    let q = knots(&t, &[(0.5, Q0), (0.501, 0.0), (0.506, 0.0), (0.507, Q0)]);
    let wheels = vec![
        fra_wheel(1, L, &pulse(0.2, 0.23, 1.2), Q0),
        fra_wheel(1, R, &pulse(0.2, 0.24, 1.2), Q0),
        fra_wheel(2, L, &pulse(0.3, 0.361, 0.85), Q0),
        fra_wheel(2, R, &pulse(0.3, 0.309, 3.5), Q0),
        flanged(3, L, vec![0.0; n], q, Q0, 60.0),
        fra_wheel(3, R, &vec![0.3; n], Q0),
    ];
    Record {
        time: t,
        position: Position::None,
        wheels,
        aux: Vec::new(),
    }
}

/// A section table from `(start, end, radius)` rows [m] (`None`: tangent).
pub fn sections_config(rows: &[(f64, f64, Option<f64>)]) -> EvalConfig {
    EvalConfig {
        sections: Some(
            rows.iter()
                .map(|&(start_m, end_m, radius_m)| TrackSection {
                    start_m,
                    end_m,
                    radius_m,
                })
                .collect(),
        ),
        ..EvalConfig::default()
    }
}
