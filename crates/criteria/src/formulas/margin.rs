//! Exceedance runs of a derived quantity (track shift force, net axle and
//! truck-side L/V, vertical load ratios) over one limit, by its definition.
//!
//! The quantity is `num / den` (a constant `den` for most; the sum of wheel
//! loads for a truck-side L/V). A sample *violates* the limit when the
//! criterion's comparison fails on it; without a division that is the sign
//! of the margin `g`: `num - L den` for an upper limit, `|num| - L den` for a
//! two-sided one, `L den - num` for a lower one (`den > 0`), violated when
//! `g > 0`, or `g >= 0` under a strict comparison (`<`, `>`). A ratio whose
//! denominator is at or below `eps` (the bogie side lifted) violates too, as
//! an unloaded wheel does in `duration.rs` (paper section 4.2.2 (3)).
//!
//! Starts and ends are interpolated between the two samples that straddle a
//! change, as in `formulas/duration.rs`: the zero crossing of the linear interpolant
//! of `g` (or of `h = den - eps`), so a 1.524 m or a 50 ms run is resolved
//! far below the sample interval.

//!
//! [`margin_runs`] is the definition written out over whole channels; the
//! evaluation streams it block by block (`engine/margin_tracker.rs`) through
//! the same [`Threshold`] and crossing rules.

use crate::formulas::comparison::{Comparison, LimitSense};
use crate::formulas::duration::{Run, RunPeak, RunSummary};
use crate::formulas::indices::{IntervalPart, crossing_fraction};

/// How one limit is applied to a quantity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Threshold {
    /// The limit, in the quantity's unit.
    pub limit: f64,
    /// Whether it is a maximum or a minimum.
    pub sense: LimitSense,
    /// Whether the quantity may reach it (`<=`, `>=`) or not (`<`, `>`).
    pub comparison: Comparison,
    /// Whether the magnitude of a signed quantity is judged (the lateral sums of an axle).
    pub two_sided: bool,
}

impl Threshold {
    /// The margin `g` (positive beyond the limit) of `num / den`.
    #[inline(always)]
    pub fn margin(&self, num: f64, den: f64) -> f64 {
        match (self.sense, self.two_sided) {
            (LimitSense::Upper, false) => num - self.limit * den,
            (LimitSense::Upper, true) => num.abs() - self.limit * den,
            (LimitSense::Lower, _) => self.limit * den - num,
        }
    }

    /// Whether a margin `g` is beyond the limit (a strict comparison fails
    /// at `g = 0` too).
    #[inline(always)]
    pub(crate) fn beyond(&self, g: f64) -> bool {
        g > 0.0 || (self.comparison == Comparison::Below && g == 0.0)
    }

    /// Whether `v` is worse than `w` (further beyond the limit).
    // Per sample of an open run, in the trackers' scan loops of another
    // module: inlined there as it was when the tracker held it.
    #[inline]
    pub(crate) fn worse(&self, v: f64, w: f64) -> bool {
        match (self.sense, self.two_sided) {
            (LimitSense::Upper, false) => v > w,
            (LimitSense::Upper, true) => v.abs() > w.abs(),
            (LimitSense::Lower, _) => v < w,
        }
    }

    /// The margins of one sample: `g` of `num / den` and `h = den - eps`
    /// (at or below 0 the denominator is unloaded).
    #[inline(always)]
    pub(crate) fn margins(&self, num: f64, den: f64, eps: f64) -> (f64, f64) {
        (self.margin(num, den), den - eps)
    }

    /// Whether a sample with margins `(g, h)` violates the limit.
    #[inline(always)]
    pub(crate) fn violated(&self, (g, h): (f64, f64)) -> bool {
        h <= 0.0 || self.beyond(g)
    }

    /// Where a run starts between a sample that does not violate (margins
    /// `a`) and one that does (`b`), as a fraction of the interval: the
    /// earlier of the crossings that happen.
    pub(crate) fn entry_fraction(&self, (ga, ha): (f64, f64), (gb, hb): (f64, f64)) -> f64 {
        let fg = if self.beyond(gb) {
            crossing_fraction(ga, gb)
        } else {
            1.0
        };
        let fh = if hb <= 0.0 {
            crossing_fraction(ha, hb)
        } else {
            1.0
        };
        fg.min(fh)
    }

    /// Where a run ends between its last sample (margins `a`) and the next,
    /// which does not violate (`b`): the later of the crossings that happen.
    pub(crate) fn exit_fraction(&self, (ga, ha): (f64, f64), (gb, hb): (f64, f64)) -> f64 {
        let fg = if self.beyond(ga) {
            crossing_fraction(ga, gb)
        } else {
            0.0
        };
        let fh = if ha <= 0.0 {
            crossing_fraction(ha, hb)
        } else {
            0.0
        };
        fg.max(fh)
    }
}

/// `a + f (b - a)`: a time or distance at the fraction `f` of an interval.
#[inline(always)]
pub(crate) fn at_fraction(a: f64, b: f64, f: f64) -> f64 {
    a + f * (b - a)
}

/// The unloaded part \[s\] of the interval `dt` between samples whose
/// denominator margins are `ha` and `hb`.
#[inline(always)]
pub(crate) fn unloaded_part(ha: f64, hb: f64, dt: f64) -> f64 {
    IntervalPart::of_margins(ha, hb, dt).len(dt)
}

/// All runs of the derived quantity `num / den` beyond `threshold`, by the
/// definition in the module docs: `t` \[s\] and `s` \[m\] the time base and
/// running distance, `num` and `den` per sample (in the quantity's units),
/// `eps` the denominator at or below which the quantity is unloaded
/// (`-inf` for a constant denominator). A run's peak is its value furthest
/// beyond the limit. All slices must have the length of `t`.
pub fn margin_runs(
    t: &[f64],
    s: Option<&[f64]>,
    (num, den): (&[f64], &[f64]),
    eps: f64,
    threshold: Threshold,
) -> RunSummary {
    let n = t.len().min(num.len()).min(den.len());
    let m = |k: usize| threshold.margins(num[k], den[k], eps);
    let mut runs = Vec::new();
    let mut k = 0;
    while k < n {
        if !threshold.violated(m(k)) {
            k += 1;
            continue;
        }
        let first = k;
        while k + 1 < n && threshold.violated(m(k + 1)) {
            k += 1;
        }
        let last = k;
        let at = |i: usize, f: f64| {
            (
                at_fraction(t[i - 1], t[i], f),
                s.map(|s| at_fraction(s[i - 1], s[i], f)),
            )
        };
        let part = |i: usize| unloaded_part(m(i - 1).1, m(i).1, t[i] - t[i - 1]);
        let (start_t, start_s) = if first == 0 {
            (t[0], s.map(|s| s[0]))
        } else {
            at(first, threshold.entry_fraction(m(first - 1), m(first)))
        };
        let mut unloaded_s = if first == 0 { 0.0 } else { part(first) };
        let mut peak: Option<(f64, usize)> = None;
        for i in first..=last {
            if i > first {
                unloaded_s += part(i);
            }
            let v = if den[i] > eps {
                num[i] / den[i]
            } else {
                f64::NEG_INFINITY
            };
            if v > f64::NEG_INFINITY && peak.is_none_or(|(p, _)| threshold.worse(v, p)) {
                peak = Some((v, i));
            }
        }
        let ((end_t, end_s), censored_end) = if last == n - 1 {
            ((t[n - 1], s.map(|s| s[n - 1])), true)
        } else {
            unloaded_s += part(last + 1);
            (
                at(last + 1, threshold.exit_fraction(m(last), m(last + 1))),
                false,
            )
        };
        runs.push(Run {
            start_t,
            end_t,
            start_s,
            end_s,
            peak: peak.map(|(v, i)| RunPeak {
                yq: v,
                t: t[i],
                s: s.map(|s| s[i]),
            }),
            unloaded_s,
            censored_start: first == 0,
            censored_end,
            first_sample: first,
            last_sample: last,
        });
        k += 1;
    }
    let t0_s = runs.iter().map(Run::duration).fold(0.0, f64::max);
    RunSummary {
        limit: threshold.limit,
        runs,
        t0_s,
    }
}
