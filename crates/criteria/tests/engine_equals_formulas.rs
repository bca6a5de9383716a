//! What runs is what `formulas/` defines: for every index, the evaluation's
//! fused and streamed results (`evaluate_sets`, through the engine's block
//! passes, run trackers, sliding accumulators, lanes and streamed filters)
//! equal the plain definitions of the formulas (`exceedance_runs`,
//! `sliding_mean`, `margin_runs`, the derived quantities, ...) applied to
//! the same record, over random records: several sampling rates and
//! lengths (across the 1024-sample blocks and the 16 Ki-sample filter
//! stretches), 1 to 4 axles, loads with unloaded spans (lifted wheels,
//! ramps through the threshold), speed or distance channels, NaN-free.
//!
//! Exactly equal where both sides do the same arithmetic in the same order
//! (per-sample values, maxima and where they occur, every run with its
//! interpolated ends, peak and unloaded time, window counts); within a
//! stated tolerance where the engine sums in another order: a window's mean
//! is a difference of running sums over the record (rounding of order
//! 1e-16 of the running integral), the unloaded time is summed per block,
//! and the streamed filter agrees with the reference `filtfilt` to 1e-12 of
//! the signal's range (`engine/filter/stream.rs`).

use derail_criteria::{
    ChainResult, Domain, EvalConfig, Evaluation, FilterSpec, Quantity, Ratio, Record, RunSummary,
    Side, SignalResult, SignalSubject, Threshold, WheelId, WindowMean, WindowSpec, WindowSummary,
    WindowValue, axle_sum, butterworth_lowpass, derailment_quotient, either_unloaded_time,
    evaluate_sets, exceedance_runs, margin_runs, net_axle_lv, sliding_mean, track_shift_force,
    truck_side_lv, truck_side_vertical, unbalance_ratio, unloaded_time, wheel_load_reduction,
    wheel_load_reduction_fraction, wheel_vertical_load_ratio,
};
mod engine_cases;

use engine_cases::{every_index, limits, record, shapes};
use proptest::prelude::*;

/// The first of the most extreme `(value, index)` pairs (`beyond(v, b)`:
/// `v` is more extreme than `b`), as a running extreme that only a strictly
/// more extreme value replaces finds it.
fn first_extreme(
    values: impl Iterator<Item = (f64, usize)>,
    beyond: impl Fn(f64, f64) -> bool,
) -> Option<(f64, usize)> {
    values.fold(None, |m, (v, i)| match m {
        Some((b, _)) if !beyond(v, b) => m,
        _ => Some((v, i)),
    })
}

/// Relative agreement to `tol` of the magnitude `scale`.
fn close(a: f64, b: f64, tol: f64, scale: f64) -> bool {
    (a - b).abs() <= tol * scale.max(a.abs()).max(b.abs())
}

/// Running distance as the evaluation uses it (the distance channel, or the
/// speed integrated by the trapezoid rule).
fn distance(r: &Record) -> Vec<f64> {
    derail_criteria::running_distance(r)
        .expect("valid record")
        .1
        .expect("the record has a position")
        .into_owned()
}

/// The window values a series of `WindowMean`s hold, for comparison.
fn means(w: &[WindowMean]) -> Vec<Option<f64>> {
    w.iter()
        .map(|m| match m.value {
            WindowValue::Defined { mean, .. } => Some(mean),
            WindowValue::Undefined { .. } => None,
        })
        .collect()
}

/// One window series and its summary from the engine against
/// [`sliding_mean`] of the same values.
fn check_windows(
    what: &str,
    spec: WindowSpec,
    pos: &[f64],
    values: &[Ratio],
    engine: (&WindowSummary, &[WindowMean]),
    tol: f64,
) -> Result<(), TestCaseError> {
    let (summary, series) = sliding_mean(spec, pos, values).expect("windows fit");
    let (es, ew) = engine;
    prop_assert_eq!(
        (es.windows, es.partial, es.undefined),
        (summary.windows, summary.partial, summary.undefined),
        "{}: window counts",
        what
    );
    let scale = values
        .iter()
        .filter_map(|r| r.value())
        .fold(0.0f64, |a, v| a.max(v.abs()));
    match (es.max, summary.max) {
        (Some(a), Some(b)) => prop_assert!(
            close(a.mean, b.mean, tol, scale),
            "{}: max {} vs {}",
            what,
            a.mean,
            b.mean
        ),
        (a, b) => prop_assert_eq!(a.is_some(), b.is_some(), "{}: max", what),
    }
    if !ew.is_empty() {
        prop_assert_eq!(ew.len(), series.len(), "{}: windows", what);
        for (k, (a, b)) in means(ew).iter().zip(means(&series)).enumerate() {
            match (a, b) {
                (Some(a), Some(b)) => prop_assert!(
                    close(*a, b, tol, scale),
                    "{}: window {} mean {} vs {}",
                    what,
                    k,
                    a,
                    b
                ),
                (a, b) => prop_assert_eq!(a.is_some(), b.is_some(), "{}: window {}", what, k),
            }
        }
    }
    Ok(())
}

/// Runs of the engine against the definition; `exact` for the unfiltered
/// chain, else within `tol` [s or m] (the filtered inputs agree to rounding).
fn check_runs(
    what: &str,
    engine: &RunSummary,
    plain: &RunSummary,
    exact: bool,
) -> Result<(), TestCaseError> {
    prop_assert_eq!(
        engine.runs.len(),
        plain.runs.len(),
        "{}: number of runs",
        what
    );
    if exact {
        for (a, b) in engine.runs.iter().zip(&plain.runs) {
            prop_assert_eq!(a, b, "{}: a run", what);
        }
        prop_assert_eq!(engine.t0_s, plain.t0_s, "{}: t0", what);
        return Ok(());
    }
    for (a, b) in engine.runs.iter().zip(&plain.runs) {
        prop_assert!(
            close(a.start_t, b.start_t, 1e-9, 1.0) && close(a.end_t, b.end_t, 1e-9, 1.0),
            "{}: run {:?} vs {:?}",
            what,
            a,
            b
        );
        prop_assert_eq!(
            (a.first_sample, a.last_sample),
            (b.first_sample, b.last_sample)
        );
    }
    Ok(())
}

/// The Y and Q a chain works on: the record's, or filtered by the
/// reference zero-phase filter.
fn chain_inputs(r: &Record, chain: &ChainResult) -> Vec<(Vec<f64>, Vec<f64>)> {
    r.wheels
        .iter()
        .map(|w| match &chain.filter {
            None => (w.y.clone(), w.q.clone()),
            Some(f) => {
                // The reference filter of the chain's design (the design
                // itself is checked against SciPy in tests/filter.rs).
                let FilterSpec::Butterworth { order, cutoff_hz } = f.spec;
                let sos = butterworth_lowpass(order, cutoff_hz, f.fs_hz).unwrap();
                assert_eq!(sos, f.sos);
                (sos.filtfilt(&w.y).unwrap(), sos.filtfilt(&w.q).unwrap())
            }
        })
        .collect()
}

/// Every wheel's and axle's indices of one chain against the formulas.
fn check_wheels_and_axles(
    r: &Record,
    eval: &Evaluation,
    chain: &ChainResult,
    inputs: &[(Vec<f64>, Vec<f64>)],
) -> Result<(), TestCaseError> {
    let exact = chain.filter.is_none();
    let tol = if exact { 1e-9 } else { 1e-7 };
    let s = distance(r);
    for (w, ((y, q), rec)) in chain.wheels.iter().zip(inputs.iter().zip(&r.wheels)) {
        let what = |x: &str| format!("wheel {} ({}): {x}", w.id, eval.set.name);
        let eps = w.q_eps;
        let yq: Vec<Ratio> = y
            .iter()
            .zip(q)
            .map(|(&y, &q)| derailment_quotient(y, q, eps))
            .collect();
        let series = w.series.as_ref().expect("series asked for");
        // Y/Q at every sample, and its maximum where it first occurs.
        if exact {
            prop_assert_eq!(&series.yq, &yq, "{}", what("Y/Q per sample"));
        }
        let loaded = yq
            .iter()
            .enumerate()
            .filter_map(|(i, r)| r.value().map(|v| (v, i)));
        let best = first_extreme(loaded, |v, b| v > b);
        match (w.yq_max, best) {
            (Some(p), Some((v, i))) if exact => {
                prop_assert_eq!((p.value, p.index, p.t, p.s), (v, i, r.time[i], Some(s[i])))
            }
            (Some(p), Some((v, _))) => {
                prop_assert!(close(p.value, v, tol, 1.0), "{}", what("Y/Q max"))
            }
            (a, b) => prop_assert_eq!(a.is_some(), b.is_some(), "{}", what("Y/Q max")),
        }
        // dQ/Q0: its maximum, attained at the engine's sample.
        let q0 = rec.q0.expect("q0");
        let dq_max = q
            .iter()
            .map(|&q| wheel_load_reduction(q, q0))
            .fold(f64::NEG_INFINITY, f64::max);
        let p = w.dq_q0_max.expect("Q0 known");
        prop_assert!(
            close(p.value, dq_max, if exact { 0.0 } else { tol }, 1.0),
            "{}",
            what("dQ/Q0 max")
        );
        if exact {
            prop_assert_eq!(wheel_load_reduction(q[p.index], q0), dq_max);
            let dq: Vec<f64> = q.iter().map(|&q| wheel_load_reduction(q, q0)).collect();
            prop_assert_eq!(series.dq_q0.as_ref(), Some(&dq));
        }
        // Unloaded samples and time (summed per block by the engine).
        if exact {
            prop_assert_eq!(w.unloaded_samples, q.iter().filter(|&&v| v <= eps).count());
        }
        let plain_unloaded = unloaded_time(&r.time, q, eps);
        prop_assert!(
            close(w.unloaded_s, plain_unloaded, 1e-12, r.duration() * 1e-3) || !exact,
            "{}: {} vs {}",
            what("unloaded time"),
            w.unloaded_s,
            plain_unloaded
        );
        // Runs over each Y/Q limit.
        for runs in &w.runs {
            let plain = exceedance_runs(&r.time, Some(&s), y, q, eps, runs.summary.limit).unwrap();
            check_runs(&what("runs"), &runs.summary, &plain, exact)?;
        }
        // Sliding means in distance and in time.
        for (k, summary) in w.windows.iter().enumerate() {
            let pos = match summary.spec.domain {
                Domain::Distance => s.as_slice(),
                Domain::Time => r.time.as_slice(),
            };
            let windows = &series.windows[k];
            check_windows(
                &what("window"),
                summary.spec,
                pos,
                &yq,
                (summary, windows),
                tol,
            )?;
        }
    }
    for a in &chain.axles {
        let idx = |side| {
            r.wheels
                .iter()
                .position(|w| w.id == WheelId::new(a.axle, side))
        };
        let (Some(l), Some(rt)) = (idx(Side::Left), idx(Side::Right)) else {
            continue;
        };
        let (wl, wr) = (&chain.wheels[l], &chain.wheels[rt]);
        let ((yl, ql), (yr, qr)) = (&inputs[l], &inputs[rt]);
        let sums: Vec<Option<f64>> = (0..r.len())
            .map(|i| {
                axle_sum(
                    derailment_quotient(yl[i], ql[i], wl.q_eps),
                    derailment_quotient(yr[i], qr[i], wr.q_eps),
                )
            })
            .collect();
        let defined = sums
            .iter()
            .enumerate()
            .filter_map(|(i, v)| v.map(|v| (v, i)));
        let best = first_extreme(defined, |v, b| v > b);
        if exact {
            prop_assert_eq!(a.series.as_ref(), Some(&sums), "axle {}: sums", a.axle);
            prop_assert_eq!(a.sum_abs_yq_max.map(|p| (p.value, p.index)), best);
            prop_assert_eq!(
                a.either_unloaded_samples,
                sums.iter().filter(|v| v.is_none()).count()
            );
            let plain = either_unloaded_time(&r.time, (ql, wl.q_eps), (qr, wr.q_eps));
            prop_assert!(close(
                a.either_unloaded_s,
                plain,
                1e-12,
                r.duration() * 1e-3
            ));
            // K from the measured static loads (the wheels' Q0 here).
            let k = a.k.expect("static loads given");
            let q0 = |w: usize| r.wheels[w].q0.unwrap();
            prop_assert_eq!(k.k, unbalance_ratio(q0(l), q0(rt)).unwrap());
        } else if let (Some(p), Some((v, _))) = (a.sum_abs_yq_max, best) {
            prop_assert!(close(p.value, v, tol, 1.0), "axle {}: sum max", a.axle);
        }
    }
    Ok(())
}

/// The plain per-sample fraction of a derived channel, and its unloaded
/// threshold (`-inf` for a constant denominator).
fn signal_fractions(
    r: &Record,
    sig: &SignalResult,
    inputs: &[(Vec<f64>, Vec<f64>)],
    q_eps: &[f64],
) -> (Vec<f64>, Vec<f64>, f64) {
    let w = |id: WheelId| r.wheels.iter().position(|w| w.id == id).unwrap();
    let ix: Vec<usize> = sig.wheels.iter().map(|&id| w(id)).collect();
    let n = r.len();
    let mut num = Vec::with_capacity(n);
    let mut den = Vec::with_capacity(n);
    let eps = match sig.quantity {
        Quantity::TruckSideLv => ix.iter().map(|&k| q_eps[k]).sum(),
        _ => f64::NEG_INFINITY,
    };
    for i in 0..n {
        let y = |k: usize| inputs[ix[k]].0[i];
        let q = |k: usize| inputs[ix[k]].1[i];
        let f = match sig.quantity {
            Quantity::TrackShiftForce => track_shift_force(y(0), y(1)),
            Quantity::NetAxleLv => net_axle_lv(y(0), y(1), sig.p0.unwrap()),
            Quantity::TruckSideLv => {
                let ys: Vec<f64> = (0..ix.len()).map(y).collect();
                let qs: Vec<f64> = (0..ix.len()).map(q).collect();
                truck_side_lv(&ys, &qs)
            }
            Quantity::TruckSideVertical => {
                let qs: Vec<f64> = (0..ix.len()).map(q).collect();
                truck_side_vertical(&qs, sig.p0.unwrap())
            }
            Quantity::WheelVerticalLoadRatio => {
                wheel_vertical_load_ratio(q(0), r.wheels[ix[0]].q0.unwrap())
            }
            Quantity::DqQ0 => wheel_load_reduction_fraction(q(0), r.wheels[ix[0]].q0.unwrap()),
            other => panic!("{other:?} is not derived"),
        };
        num.push(f.num);
        den.push(f.den);
    }
    (num, den, eps)
}

/// Every derived channel of one chain against the formulas.
fn check_signals(
    r: &Record,
    chain: &ChainResult,
    inputs: &[(Vec<f64>, Vec<f64>)],
) -> Result<(), TestCaseError> {
    let exact = chain.filter.is_none();
    let tol = if exact { 1e-9 } else { 1e-7 };
    let s = distance(r);
    let q_eps: Vec<f64> = chain.wheels.iter().map(|w| w.q_eps).collect();
    for sig in &chain.signals {
        let what = |x: &str| format!("{:?} of {}: {x}", sig.quantity, sig.subject);
        if let SignalSubject::TruckSide { .. } = sig.subject {
            prop_assert!(!sig.wheels.is_empty());
        }
        let (num, den, eps) = signal_fractions(r, sig, inputs, &q_eps);
        let values: Vec<Ratio> = num
            .iter()
            .zip(&den)
            .map(|(&n, &d)| {
                if d > eps {
                    Ratio::Loaded(n / d)
                } else {
                    Ratio::Unloaded
                }
            })
            .collect();
        let defined = || {
            values
                .iter()
                .enumerate()
                .filter_map(|(i, v)| v.value().map(|v| (v, i)))
        };
        let max = first_extreme(defined(), |v, b| v > b);
        let min = first_extreme(defined(), |v, b| v < b);
        let scale = defined().fold(0.0f64, |a, (v, _)| a.max(v.abs()));
        if exact {
            prop_assert_eq!(sig.max.map(|p| (p.value, p.index)), max, "{}", what("max"));
            prop_assert_eq!(sig.min.map(|p| (p.value, p.index)), min, "{}", what("min"));
            prop_assert_eq!(
                sig.unloaded_samples,
                values.iter().filter(|v| v.is_unloaded()).count()
            );
        } else {
            for (a, b) in [(sig.max, max), (sig.min, min)] {
                if let (Some(a), Some((b, _))) = (a, b) {
                    prop_assert!(close(a.value, b, tol, scale), "{}", what("extreme"));
                }
            }
        }
        if eps > f64::NEG_INFINITY && exact {
            let plain = unloaded_time(&r.time, &den, eps);
            prop_assert!(
                close(sig.unloaded_s, plain, 1e-12, r.duration() * 1e-3),
                "{}",
                what("unloaded time")
            );
        }
        for runs in &sig.runs {
            let threshold = Threshold {
                limit: runs.summary.limit,
                sense: runs.sense,
                comparison: runs.comparison,
                two_sided: sig.quantity.two_sided(),
            };
            let plain = margin_runs(&r.time, Some(&s), (&num, &den), eps, threshold);
            check_runs(&what("runs"), &runs.summary, &plain, exact)?;
        }
        for (summary, windows) in sig.windows.iter().zip(&sig.window_values) {
            let pos = match summary.spec.domain {
                Domain::Distance => s.as_slice(),
                Domain::Time => r.time.as_slice(),
            };
            check_windows(
                &what("window"),
                summary.spec,
                pos,
                &values,
                (summary, windows),
                tol,
            )?;
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Every index of the fused, streamed evaluation equals its plain
    /// definition in `formulas/`, unfiltered exactly (to summation order for
    /// the window means and unloaded times) and through a 4th-order
    /// low-pass to the streamed filter's rounding.
    #[test]
    fn the_engine_computes_the_formulas(shape in shapes(), l in limits()) {
        let r = record(&shape);
        let cutoff = shape.rate / 40.0;
        let sets = [every_index(&l, "plain", None), every_index(&l, "filtered", Some(cutoff))];
        // K needs measured static loads: the wheels' Q0 given as measured.
        let measured = r.wheels.iter().filter_map(|w| Some((w.id, w.q0?))).collect();
        let config = EvalConfig {
            series: true,
            measured_static_loads: measured,
            ..EvalConfig::default()
        };
        let evals = evaluate_sets(&r, &sets, &config).expect("the record evaluates");
        let mut kinds = std::collections::BTreeSet::new();
        for eval in &evals {
            for chain in &eval.chains {
                let inputs = chain_inputs(&r, chain);
                check_wheels_and_axles(&r, eval, chain, &inputs)?;
                check_signals(&r, chain, &inputs)?;
                kinds.extend(chain.signals.iter().map(|s| format!("{:?}", s.quantity)));
            }
        }
        // Every derived quantity was computed (the test covers all of them).
        prop_assert_eq!(kinds.len(), 6, "derived quantities: {:?}", kinds);
    }
}
