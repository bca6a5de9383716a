//! The record's time base and running distance: what makes them valid,
//! distance from speed (the trapezoid rule), speed from distance, and the
//! sampling rate filters need. The evaluation checks long channels with the
//! vector reductions of `engine/time_base.rs` first and reports what is
//! wrong with these definitions.

use std::borrow::Cow;

use crate::error::{CriteriaError, Result};
use crate::record::{Position, Record};

/// Where the running distance of an evaluation came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PositionSource {
    /// The record's distance channel.
    DistanceChannel,
    /// The record's speed channel integrated over time (trapezoid rule).
    SpeedIntegrated,
    /// Neither: distance windows and positions are unavailable.
    Unavailable,
}

/// What is wrong with a time base \[s\], if anything: its first value that
/// is not finite, else the first sample that does not increase on the
/// previous one (a time base is finite and strictly increasing).
pub(crate) fn time_error(t: &[f64]) -> Option<CriteriaError> {
    if t.iter().any(|v| !v.is_finite()) {
        return Some(non_finite(t, "time"));
    }
    let i = t.windows(2).position(|w| w[1] <= w[0])?;
    Some(CriteriaError::TimeNotIncreasing {
        index: i + 1,
        prev: t[i],
        t: t[i + 1],
    })
}

/// What is wrong with a distance channel \[m\], if anything: its first
/// value that is not finite, else the first sample below the previous one
/// (running distance never decreases).
pub(crate) fn distance_error(s: &[f64]) -> Option<CriteriaError> {
    if s.iter().any(|v| !v.is_finite()) {
        return Some(non_finite(s, "distance"));
    }
    let i = s.windows(2).position(|w| w[1] < w[0])?;
    Some(CriteriaError::DistanceDecreasing {
        index: i + 1,
        prev: s[i],
        s: s[i + 1],
    })
}

/// The error for the first value of `values` that is not finite.
#[cold]
fn non_finite(values: &[f64], channel: &'static str) -> CriteriaError {
    let index = values.iter().position(|v| !v.is_finite()).unwrap_or(0);
    CriteriaError::NonFinite {
        wheel: None,
        channel,
        index,
        value: values[index],
    }
}

/// Running distance \[m\] from speed \[m/s\] by the trapezoid rule,
/// `s_i = s_(i-1) + (v_(i-1) + v_i)/2 (t_i - t_(i-1))`, starting at 0.
/// Also checks the time base (finite, increasing) and the speed (finite,
/// `>= 0`) in the same pass: one read of both channels from memory, which is
/// what this step costs on a long record.
pub(crate) fn distance_from_speed(t: &[f64], v: &[f64]) -> Result<Vec<f64>> {
    length_matches(v, t.len(), "speed")?;
    let Some(&v0) = v.first() else {
        return Ok(Vec::new());
    };
    let mut s = Vec::with_capacity(t.len());
    s.push(0.0);
    let mut ok = v0.is_finite() && v0 >= 0.0 && t[0].is_finite();
    let mut acc = 0.0;
    s.extend(t.windows(2).zip(v.windows(2)).map(|(tw, vw)| {
        let dt = tw[1] - tw[0];
        // NaN fails every comparison; an infinite time gives an infinite or NaN step.
        ok &= (dt > 0.0) & (dt < f64::INFINITY) & (vw[1] >= 0.0) & (vw[1] < f64::INFINITY);
        acc += 0.5 * (vw[0] + vw[1]) * dt;
        acc
    }));
    if ok {
        return Ok(s);
    }
    if let Some(e) = time_error(t) {
        return Err(e);
    }
    if v.iter().any(|x| !x.is_finite()) {
        return Err(non_finite(v, "speed"));
    }
    let index = v.iter().position(|&x| x < 0.0).unwrap_or(0);
    Err(CriteriaError::SpeedNegative { index, v: v[index] })
}

pub(crate) fn length_matches(values: &[f64], expected: usize, channel: &'static str) -> Result<()> {
    if values.len() == expected {
        Ok(())
    } else {
        Err(CriteriaError::LengthMismatch {
            wheel: None,
            channel,
            len: values.len(),
            expected,
        })
    }
}

/// Forward speed \[m/s\] at every sample: the speed channel, or the distance
/// channel differentiated (central differences, one-sided at the ends).
pub(crate) fn speed(record: &Record) -> Option<Cow<'_, [f64]>> {
    let t = &record.time;
    match &record.position {
        Position::Speed(v) => Some(Cow::Borrowed(v)),
        Position::Distance(s) if s.len() >= 2 => {
            let n = s.len();
            let d = |a: usize, b: usize| (s[b] - s[a]) / (t[b] - t[a]);
            Some(Cow::Owned(
                (0..n)
                    .map(|i| d(i.saturating_sub(1), (i + 1).min(n - 1)))
                    .collect(),
            ))
        }
        _ => None,
    }
}

/// Relative deviation of any sample interval from the mean interval that the
/// filters accept: a 1 % error in the rate moves the cut-off by 1 %.
const UNIFORM_TOLERANCE: f64 = 0.01;

/// Sampling rate \[Hz\] of a uniformly sampled time base; an error naming the
/// first interval that departs from the mean by more than 1 %.
pub(crate) fn sampling_rate(t: &[f64]) -> Result<f64> {
    if t.len() < 2 {
        return Err(CriteriaError::InvalidConfig(
            "a sampling rate needs at least two samples".into(),
        ));
    }
    let mean_dt = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    let bad = t
        .windows(2)
        .position(|w| ((w[1] - w[0]) - mean_dt).abs() > UNIFORM_TOLERANCE * mean_dt);
    match bad {
        Some(i) => Err(CriteriaError::NonUniformSampling {
            index: i + 1,
            dt: t[i + 1] - t[i],
            mean_dt,
        }),
        None => Ok(1.0 / mean_dt),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_of_uniform_acceleration_is_exact() {
        // v = a t is linear, so the trapezoid rule gives s = a t^2 / 2 exactly.
        let t: Vec<f64> = (0..11).map(|i| i as f64 * 0.1).collect();
        let v: Vec<f64> = t.iter().map(|t| 3.0 * t).collect();
        let s = distance_from_speed(&t, &v).unwrap();
        assert!((s[10] - 1.5).abs() < 1e-12);
    }

    #[test]
    fn long_integration_matches_the_closed_form() {
        // A long record: rounding in the running sum stays negligible.
        // Several of the parallel check's chunks (2^18 samples).
        let chunk = 1 << 18;
        let n = 3 * chunk + 17;
        let t: Vec<f64> = (0..n).map(|i| i as f64 * 1e-3).collect();
        let v: Vec<f64> = t.iter().map(|t| 2.0 + 3.0 * t).collect();
        let s = distance_from_speed(&t, &v).unwrap();
        for i in [1, chunk - 1, chunk, 2 * chunk + 5, n - 1] {
            let exact = 2.0 * t[i] + 1.5 * t[i] * t[i];
            assert!(
                (s[i] - exact).abs() < 1e-9 * exact.max(1.0),
                "sample {i}: {} vs {exact}",
                s[i]
            );
        }
    }

    #[test]
    fn jittery_time_base_is_refused_for_filters() {
        let t = [0.0, 0.001, 0.002, 0.0031, 0.004];
        assert!(matches!(
            sampling_rate(&t),
            Err(CriteriaError::NonUniformSampling { index: 3, .. })
        ));
        let fs = sampling_rate(&[0.0, 0.001, 0.002]).unwrap();
        assert!((fs - 1000.0).abs() < 1e-9);
    }
}
