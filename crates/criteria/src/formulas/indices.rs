//! Per-sample derailment indices (paper section 1, docs/paper.md §1) and the
//! explicit *unloaded* state of a wheel.
//!
//! A wheel whose load `Q` is at or below a small threshold `q_eps` cannot
//! transmit a lateral force through a real contact: it is lifted, or the
//! measurement is invalid. Its Y/Q is then undefined, and this module says so
//! with [`Ratio::Unloaded`] instead of dividing by a near-zero `Q`. Unloaded
//! samples never enter a maximum of Y/Q; the paper counts the time in this
//! state as time above the limit (section 4.2.2 (3)), see `duration.rs`.

use crate::error::{CriteriaError, Result};
use crate::record::WheelId;

/// Y/Q of one wheel at one sample.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Ratio {
    /// The wheel carries load (`Q > q_eps`); the value is `Y/Q`.
    Loaded(f64),
    /// `Q <= q_eps`: Y/Q is undefined (wheel lifted or signal invalid).
    Unloaded,
}

impl Ratio {
    /// The value when loaded.
    pub fn value(self) -> Option<f64> {
        match self {
            Ratio::Loaded(v) => Some(v),
            Ratio::Unloaded => None,
        }
    }

    /// Whether the wheel is unloaded at the sample.
    pub fn is_unloaded(self) -> bool {
        matches!(self, Ratio::Unloaded)
    }
}

/// Derailment quotient `Y/Q` of one wheel (paper index (1)), with `Y` and `Q`
/// in the convention of [`crate::convention`] (`Y > 0` toward flange climb).
pub fn derailment_quotient(y: f64, q: f64, q_eps: f64) -> Ratio {
    if q > q_eps {
        Ratio::Loaded(y / q)
    } else {
        Ratio::Unloaded
    }
}

/// Wheel load reduction ratio `dQ/Q0 = (Q0 - Q) / Q0` (paper index (2)).
/// Defined at every sample, unloaded ones included (there it is about 1 or
/// more), since unloading is exactly what it measures.
pub fn wheel_load_reduction(q: f64, q0: f64) -> f64 {
    (q0 - q) / q0
}

/// Axle sum `|Y/Q|_L + |Y/Q|_R` (paper index (3), Weinstock), defined only
/// when both wheels are loaded.
pub fn axle_sum(left: Ratio, right: Ratio) -> Option<f64> {
    match (left, right) {
        (Ratio::Loaded(l), Ratio::Loaded(r)) => Some(l.abs() + r.abs()),
        _ => None,
    }
}

/// The wheel load at or below which a wheel counts as unloaded.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum UnloadedThreshold {
    /// `q_eps = fraction x Q0` (needs Q0). Default 0.01, after the 1 % of Q0
    /// suggested in `docs/presets-sources.md` §2.4.
    FractionOfQ0(f64),
    /// An absolute `q_eps` \[N\], for records without Q0.
    Newtons(f64),
}

impl Default for UnloadedThreshold {
    fn default() -> Self {
        UnloadedThreshold::FractionOfQ0(0.01)
    }
}

impl UnloadedThreshold {
    /// `q_eps` \[N\] for a wheel with static load `q0`.
    pub fn resolve(self, wheel: WheelId, q0: Option<f64>) -> Result<f64> {
        let invalid = |v: f64| {
            CriteriaError::InvalidConfig(format!("unloaded threshold {v} must be finite and >= 0"))
        };
        match self {
            UnloadedThreshold::FractionOfQ0(f) => {
                if !(f.is_finite() && f >= 0.0) {
                    return Err(invalid(f));
                }
                let q0 = checked_q0(wheel, q0, "the unloaded threshold (a fraction of Q0)")?;
                Ok(f * q0)
            }
            UnloadedThreshold::Newtons(v) if v.is_finite() && v >= 0.0 => Ok(v),
            UnloadedThreshold::Newtons(v) => Err(invalid(v)),
        }
    }
}

/// Q0 of a wheel, or the error that names what needed it.
pub(crate) fn checked_q0(wheel: WheelId, q0: Option<f64>, needed_for: &str) -> Result<f64> {
    match q0 {
        Some(q0) if q0.is_finite() && q0 > 0.0 => Ok(q0),
        Some(q0) => Err(CriteriaError::Q0Invalid { wheel, q0 }),
        None => Err(CriteriaError::Q0Unknown {
            wheel,
            needed_for: needed_for.to_string(),
        }),
    }
}

/// Where, as a fraction of the interval, a linearly interpolated quantity
/// going from `a` to `b` crosses zero. Callers guarantee the sign change.
pub(crate) fn crossing_fraction(a: f64, b: f64) -> f64 {
    (a / (a - b)).clamp(0.0, 1.0)
}

/// The unloaded part of one sample interval of length `dt`, from the margins
/// `h = Q - q_eps` at its two ends (unloaded where the linear interpolant of
/// `h` is `<= 0`). It is always a head or a tail of the interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum IntervalPart {
    Nothing,
    Whole,
    /// The first `len` of the interval.
    Head(f64),
    /// The last `len` of the interval.
    Tail(f64),
}

impl IntervalPart {
    pub(crate) fn of_margins(h0: f64, h1: f64, dt: f64) -> Self {
        match (h0 <= 0.0, h1 <= 0.0) {
            (false, false) => IntervalPart::Nothing,
            (true, true) => IntervalPart::Whole,
            (true, false) => IntervalPart::Head(dt * crossing_fraction(h0, h1)),
            (false, true) => IntervalPart::Tail(dt * (1.0 - crossing_fraction(h0, h1))),
        }
    }

    pub(crate) fn len(self, dt: f64) -> f64 {
        match self {
            IntervalPart::Nothing => 0.0,
            IntervalPart::Whole => dt,
            IntervalPart::Head(l) | IntervalPart::Tail(l) => l,
        }
    }

    /// Length of the union of two such parts of the same interval.
    pub(crate) fn union_len(self, other: Self, dt: f64) -> f64 {
        use IntervalPart::*;
        match (self, other) {
            (Whole, _) | (_, Whole) => dt,
            (Nothing, p) | (p, Nothing) => p.len(dt),
            (Head(a), Head(b)) | (Tail(a), Tail(b)) => a.max(b),
            (Head(a), Tail(b)) | (Tail(a), Head(b)) => (a + b).min(dt),
        }
    }
}

/// The unloaded time \[s\] of one sample interval of length `dt` \[s\]
/// whose wheel loads are `q_a` and `q_b` \[N\] at its ends: where the
/// linear interpolant of `Q` is at or below `q_eps` (paper section 4.2.2
/// (3): the time with `Q = 0` counts).
#[inline(always)]
pub(crate) fn unloaded_in_interval(q_a: f64, q_b: f64, q_eps: f64, dt: f64) -> f64 {
    IntervalPart::of_margins(q_a - q_eps, q_b - q_eps, dt).len(dt)
}

/// The time \[s\] a wheel is unloaded over a record: the sum of
/// [`unloaded_in_interval`] over its intervals (`t` the time base \[s\], `q`
/// the wheel load \[N\], `q_eps` the unloaded threshold \[N\]).
pub fn unloaded_time(t: &[f64], q: &[f64], q_eps: f64) -> f64 {
    (1..t.len().min(q.len()))
        .map(|i| unloaded_in_interval(q[i - 1], q[i], q_eps, t[i] - t[i - 1]))
        .fold(0.0, |acc, part| acc + part)
}

/// The time \[s\] either wheel of an axle is unloaded (where its axle sum
/// is undefined): per interval the union of the two wheels' unloaded parts.
/// `q_left`, `q_right` \[N\] with their thresholds `eps_left`, `eps_right`
/// \[N\], on the time base `t` \[s\].
pub fn either_unloaded_time(
    t: &[f64],
    (q_left, eps_left): (&[f64], f64),
    (q_right, eps_right): (&[f64], f64),
) -> f64 {
    let part = |q: &[f64], eps: f64, i: usize, dt: f64| {
        IntervalPart::of_margins(q[i - 1] - eps, q[i] - eps, dt)
    };
    (1..t.len())
        .map(|i| {
            let dt = t[i] - t[i - 1];
            part(q_left, eps_left, i, dt).union_len(part(q_right, eps_right, i, dt), dt)
        })
        .fold(0.0, |acc, part| acc + part)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interval_parts_follow_the_interpolated_crossing() {
        // h goes from +3 to -1: crosses at 3/4 of the interval.
        assert_eq!(
            IntervalPart::of_margins(3.0, -1.0, 1.0),
            IntervalPart::Tail(0.25)
        );
        assert_eq!(
            IntervalPart::of_margins(-1.0, 3.0, 2.0),
            IntervalPart::Head(0.5)
        );
        assert_eq!(
            IntervalPart::of_margins(-1.0, 0.0, 2.0),
            IntervalPart::Whole
        );
        let head = IntervalPart::Head(0.3);
        assert_eq!(head.union_len(IntervalPart::Tail(0.4), 1.0), 0.7);
        assert_eq!(head.union_len(IntervalPart::Tail(0.9), 1.0), 1.0);
        assert_eq!(head.union_len(IntervalPart::Head(0.1), 1.0), 0.3);
    }

    #[test]
    fn fraction_threshold_needs_q0() {
        let w = WheelId::new(1, crate::record::Side::Left);
        let err = UnloadedThreshold::default().resolve(w, None).unwrap_err();
        assert!(
            err.to_string()
                .contains("wheel 1L: static wheel load Q0 unknown")
        );
        assert_eq!(UnloadedThreshold::Newtons(50.0).resolve(w, None), Ok(50.0));
        assert_eq!(
            UnloadedThreshold::default().resolve(w, Some(60e3)),
            Ok(600.0)
        );
    }
}
