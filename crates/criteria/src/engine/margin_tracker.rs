//! The streaming form of the runs of a derived quantity
//! (`formulas/margin.rs`): a tracker per signal and limit that the pass over
//! the derived channels (`signal_pass.rs`) feeds block by block, keeping
//! only the open run and the previous sample's margins. A block that cannot
//! violate and starts no run is skipped ([`may_violate`]). The margins,
//! crossings and peaks are the formula's own ([`Threshold`]).

use crate::formulas::comparison::LimitSense;
use crate::formulas::duration::{Run, RunPeak, RunSummary};
use crate::formulas::margin::{Threshold, at_fraction, unloaded_part};

/// Whether a block whose values span `lo..=hi` may hold a sample that
/// violates `th` (with a little slack for the rounding of the ratio).
pub(crate) fn may_violate(th: &Threshold, lo: f64, hi: f64) -> bool {
    let slack = 1e-12 * th.limit.abs().max(1.0);
    match (th.sense, th.two_sided) {
        (LimitSense::Upper, false) => hi >= th.limit - slack,
        (LimitSense::Upper, true) => hi.max(-lo) >= th.limit - slack,
        (LimitSense::Lower, _) => lo <= th.limit + slack,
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
        self.threshold.margins(b.num[k], b.den[k], b.eps)
    }

    /// Scans the block (every sample); [`MarginTracker::skip`] is the cheap
    /// alternative when the block cannot violate and no run is open.
    pub(crate) fn scan(&mut self, b: &Block) {
        for k in 0..b.num.len() {
            let (g, h) = self.margins(b, k);
            let i = b.start + k;
            let (t, s) = (b.t[i], b.s.map(|s| s[i]));
            let violating = self.threshold.violated((g, h));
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
                    open.unloaded_s += unloaded_part(ha, h, t - ta);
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
        let at = |f: f64| {
            (
                at_fraction(ta, tb, f),
                sa.zip(sb).map(|(a, b)| at_fraction(a, b, f)),
            )
        };
        let th = self.threshold;
        if entering {
            let (start_t, start_s) = at(th.entry_fraction((ga, ha), (gb, hb)));
            self.open = Some(Open {
                first: i,
                start_t,
                start_s,
                peak: None,
                unloaded_s: unloaded_part(ha, hb, tb - ta),
            });
        } else {
            let end = at(th.exit_fraction((ga, ha), (gb, hb)));
            let open = self.open.take().expect("leaving an open run");
            let unloaded = unloaded_part(ha, hb, tb - ta);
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
