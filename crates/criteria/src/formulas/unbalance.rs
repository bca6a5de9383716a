//! Static wheel load unbalance `K` of an axle (paper sections 3.2 and 5:
//! "the right to left static wheel load unbalance ratio K has to be within
//! 1.5"; the paper writes it as 1/K, e.g. K = 1/2.5).
//!
//! `K = max(QL0, QR0) / min(QL0, QR0) >= 1` ([`crate::convention`]), from
//! static wheel loads given per wheel, or from the mean wheel load over a
//! stationary stretch of the record.

use crate::error::{CriteriaError, Result};

/// `K = max(QL0, QR0) / min(QL0, QR0)`; an error unless both loads are
/// positive and finite.
pub fn unbalance_ratio(ql0: f64, qr0: f64) -> Result<f64> {
    if !(ql0.is_finite() && qr0.is_finite() && ql0 > 0.0 && qr0 > 0.0) {
        return Err(CriteriaError::InvalidLimitInput {
            what: "the static wheel load unbalance K",
            reason: format!("static wheel loads {ql0} N and {qr0} N must both be positive"),
        });
    }
    Ok(ql0.max(qr0) / ql0.min(qr0))
}

/// Where the static wheel loads of the K ratio come from.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StaticLoadSource {
    /// The measured static wheel loads if given, else the longest
    /// stationary stretch of the record; never the nominal Q0 (equal Q0 on
    /// both wheels would give K = 1 whatever the vehicle).
    #[default]
    Auto,
    /// The wheels' given nominal static loads Q0 (an assumption, labelled
    /// `given` in the result; the command line never chooses it).
    Given,
    /// The mean wheel loads over the samples with `from_s <= t <= to_s`.
    Stretch {
        /// Start of the stretch \[s\].
        from_s: f64,
        /// End of the stretch \[s\].
        to_s: f64,
    },
    /// The mean wheel loads over the longest stationary stretch.
    Stationary,
}

/// Below this speed the vehicle counts as standing \[m/s\]. Implementation
/// choice (derail design decision 6), not a value from a standard.
pub(crate) const STATIONARY_SPEED: f64 = 0.1;
/// Shortest standstill used for static loads \[s\] (same origin).
pub(crate) const STATIONARY_MIN_DURATION: f64 = 1.0;

/// The longest stretch of samples `(first, last)` with speed below
/// [`STATIONARY_SPEED`] lasting at least [`STATIONARY_MIN_DURATION`].
pub(crate) fn stationary_stretch(t: &[f64], speed: &[f64]) -> Option<(usize, usize)> {
    let mut best: Option<(usize, usize)> = None;
    let mut i = 0;
    while i < speed.len() {
        if speed[i] >= STATIONARY_SPEED {
            i += 1;
            continue;
        }
        let first = i;
        while i + 1 < speed.len() && speed[i + 1] < STATIONARY_SPEED {
            i += 1;
        }
        let len = t[i] - t[first];
        let longer = best.is_none_or(|(a, b)| len > t[b] - t[a]);
        if len >= STATIONARY_MIN_DURATION && longer {
            best = Some((first, i));
        }
        i += 1;
    }
    best
}

/// Samples `(first, last)` with `from_s <= t <= to_s`, if any.
pub(crate) fn stretch_samples(t: &[f64], from_s: f64, to_s: f64) -> Option<(usize, usize)> {
    let first = t.partition_point(|&x| x < from_s);
    let end = t.partition_point(|&x| x <= to_s);
    (first < end).then(|| (first, end - 1))
}

/// Time-weighted mean (trapezoid rule) of `q` over samples `first..=last`;
/// the sample itself when the stretch is a single sample.
pub(crate) fn mean_over(t: &[f64], q: &[f64], first: usize, last: usize) -> f64 {
    if first == last {
        return q[first];
    }
    let area: f64 = (first + 1..=last)
        .map(|i| 0.5 * (q[i - 1] + q[i]) * (t[i] - t[i - 1]))
        .sum();
    area / (t[last] - t[first])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_longest_standstill_of_at_least_a_second_is_found() {
        let t: Vec<f64> = (0..60).map(|i| i as f64 * 0.1).collect();
        // stand 0.0..0.5 s (too short), move, stand 2.0..4.0 s, move.
        let v: Vec<f64> = t
            .iter()
            .map(|&t| {
                if t < 0.55 || (1.95..4.05).contains(&t) {
                    0.0
                } else {
                    5.0
                }
            })
            .collect();
        assert_eq!(stationary_stretch(&t, &v), Some((20, 40)));
        assert_eq!(stationary_stretch(&t[..10], &v[..10]), None);
    }

    #[test]
    fn stretch_bounds_are_inclusive() {
        let t = [0.0, 0.5, 1.0, 1.5, 2.0];
        assert_eq!(stretch_samples(&t, 0.5, 1.5), Some((1, 3)));
        assert_eq!(stretch_samples(&t, 0.6, 0.9), None);
    }
}
