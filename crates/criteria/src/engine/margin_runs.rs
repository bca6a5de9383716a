//! Exceedance runs of a derived quantity (track shift force, net axle and
//! truck-side L/V, vertical load ratios) over one limit, fed block by block.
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
//! change, as in `duration.rs`: the zero crossing of the linear interpolant
//! of `g` (or of `h = den - eps`), so a 1.524 m or a 50 ms run is resolved
//! far below the sample interval.

use crate::sets::criteria_set::{Comparison, LimitSense};
use crate::formulas::duration::{Run, RunPeak, RunSummary};
use crate::formulas::indices::{IntervalPart, crossing_fraction};

/// How one limit is applied to a quantity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Threshold {
    pub limit: f64,
    pub sense: LimitSense,
    pub comparison: Comparison,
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

    #[inline(always)]
    fn beyond(&self, g: f64) -> bool {
        g > 0.0 || (self.comparison == Comparison::Below && g == 0.0)
    }

    /// Whether a block whose values span `lo..=hi` may hold a violating
    /// sample (with a little slack for the rounding of the ratio).
    pub fn may_violate(&self, lo: f64, hi: f64) -> bool {
        let slack = 1e-12 * self.limit.abs().max(1.0);
        match (self.sense, self.two_sided) {
            (LimitSense::Upper, false) => hi >= self.limit - slack,
            (LimitSense::Upper, true) => hi.max(-lo) >= self.limit - slack,
            (LimitSense::Lower, _) => lo <= self.limit + slack,
        }
    }

    /// Whether `v` is worse than `w` (further beyond the limit).
    fn worse(&self, v: f64, w: f64) -> bool {
        match (self.sense, self.two_sided) {
            (LimitSense::Upper, false) => v > w,
            (LimitSense::Upper, true) => v.abs() > w.abs(),
            (LimitSense::Lower, _) => v < w,
        }
    }
}

/// The samples of one block: positions and the quantity's parts.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Block<'a> {
    /// Index of the block's first sample in the record.
    pub start: usize,
    pub t: &'a [f64],
    pub s: Option<&'a [f64]>,
    pub num: &'a [f64],
    pub den: &'a [f64],
    /// The value `num / den`, `-inf` where the denominator is at or below eps.
    pub val: &'a [f64],
    pub eps: f64,
}

#[derive(Debug, Clone)]
struct Open {
    first: usize,
    start_t: f64,
    start_s: Option<f64>,
    peak: Option<(f64, usize)>,
    unloaded_s: f64,
}

/// The streaming detector.
#[derive(Debug, Clone)]
pub(crate) struct MarginTracker {
    pub threshold: Threshold,
    open: Option<Open>,
    /// (g, h, t, s) at the previous sample.
    prev: Option<(f64, f64, f64, Option<f64>)>,
    runs: Vec<Run>,
    last_index: usize,
}

impl MarginTracker {
    pub(crate) fn new(threshold: Threshold) -> Self {
        Self {
            threshold,
            open: None,
            prev: None,
            runs: Vec::new(),
            last_index: 0,
        }
    }

    pub(crate) fn in_run(&self) -> bool {
        self.open.is_some()
    }

    fn margins(&self, b: &Block, k: usize) -> (f64, f64) {
        (self.threshold.margin(b.num[k], b.den[k]), b.den[k] - b.eps)
    }

    /// Scans the block (every sample); [`MarginTracker::skip`] is the cheap
    /// alternative when the block cannot violate and no run is open.
    pub(crate) fn scan(&mut self, b: &Block) {
        for k in 0..b.num.len() {
            let (g, h) = self.margins(b, k);
            let i = b.start + k;
            let (t, s) = (b.t[i], b.s.map(|s| s[i]));
            let violating = h <= 0.0 || self.threshold.beyond(g);
            match (self.prev, violating == self.open.is_some()) {
                (None, _) => {
                    if violating {
                        self.open = Some(Open {
                            first: i,
                            start_t: t,
                            start_s: s,
                            peak: None,
                            unloaded_s: 0.0,
                        });
                    }
                }
                (Some(_), true) => {}
                (Some((ga, ha, ta, sa)), false) => {
                    self.change(b, violating, (ga, ha, ta, sa), (g, h, t, s), i)
                }
            }
            if let Some(open) = &mut self.open {
                if let Some(&(_, ha, ta, _)) = self.prev.as_ref().filter(|_| open.first < i) {
                    open.unloaded_s += IntervalPart::of_margins(ha, h, t - ta).len(t - ta);
                }
                let v = b.val[k];
                if v > f64::NEG_INFINITY
                    && open.peak.is_none_or(|(p, _)| self.threshold.worse(v, p))
                {
                    open.peak = Some((v, i));
                }
            }
            self.prev = Some((g, h, t, s));
        }
        self.last_index = b.start + b.num.len() - 1;
    }

    /// Passes over a block known to hold no violation: only its last
    /// sample's margins are kept, for the next crossing.
    pub(crate) fn skip(&mut self, b: &Block) {
        let k = b.num.len() - 1;
        let (g, h) = self.margins(b, k);
        let i = b.start + k;
        self.prev = Some((g, h, b.t[i], b.s.map(|s| s[i])));
        self.last_index = i;
    }

    #[cold]
    fn change(
        &mut self,
        b: &Block,
        entering: bool,
        (ga, ha, ta, sa): (f64, f64, f64, Option<f64>),
        (gb, hb, tb, sb): (f64, f64, f64, Option<f64>),
        i: usize,
    ) {
        let at = |f: f64| (ta + f * (tb - ta), sa.zip(sb).map(|(a, b)| a + f * (b - a)));
        let beyond = |g| self.threshold.beyond(g);
        if entering {
            // The earlier of the crossings that happen.
            let fg = if beyond(gb) {
                crossing_fraction(ga, gb)
            } else {
                1.0
            };
            let fh = if hb <= 0.0 {
                crossing_fraction(ha, hb)
            } else {
                1.0
            };
            let (start_t, start_s) = at(fg.min(fh));
            let unloaded_s = IntervalPart::of_margins(ha, hb, tb - ta).len(tb - ta);
            self.open = Some(Open {
                first: i,
                start_t,
                start_s,
                peak: None,
                unloaded_s,
            });
        } else {
            // The later of the crossings that happen.
            let fg = if beyond(ga) {
                crossing_fraction(ga, gb)
            } else {
                0.0
            };
            let fh = if ha <= 0.0 {
                crossing_fraction(ha, hb)
            } else {
                0.0
            };
            let end = at(fg.max(fh));
            let open = self.open.take().expect("leaving an open run");
            let unloaded = IntervalPart::of_margins(ha, hb, tb - ta).len(tb - ta);
            self.close((b.t, b.s), open, i - 1, end, false, unloaded);
        }
    }

    fn close(
        &mut self,
        (t, s): (&[f64], Option<&[f64]>),
        open: Open,
        last: usize,
        end: (f64, Option<f64>),
        censored: bool,
        extra: f64,
    ) {
        self.runs.push(Run {
            start_t: open.start_t,
            end_t: end.0,
            start_s: open.start_s,
            end_s: end.1,
            peak: open.peak.map(|(v, i)| RunPeak {
                yq: v,
                t: t[i],
                s: s.map(|s| s[i]),
            }),
            unloaded_s: open.unloaded_s + extra,
            censored_start: open.first == 0,
            censored_end: censored,
            first_sample: open.first,
            last_sample: last,
        });
    }

    /// Closes a run still open at the last sample (censored) and sums up.
    pub(crate) fn finish(mut self, t: &[f64], s: Option<&[f64]>) -> RunSummary {
        if let Some(open) = self.open.take() {
            let i = self.last_index;
            self.close((t, s), open, i, (t[i], s.map(|s| s[i])), true, 0.0);
        }
        let t0_s = self.runs.iter().map(Run::duration).fold(0.0, f64::max);
        RunSummary {
            limit: self.threshold.limit,
            runs: self.runs,
            t0_s,
        }
    }
}
