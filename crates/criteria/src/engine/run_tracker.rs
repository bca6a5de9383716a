//! The streaming form of the exceedance runs of `formulas/duration.rs`: a
//! tracker per wheel and Y/Q limit that the fused pass (`kernel.rs`) feeds
//! stretch by stretch and block by block, keeping only the open run (its
//! start, peak and unloaded time so far), so that no history of samples is
//! kept and a block that cannot exceed is skipped. The definitions (when a
//! sample exceeds, where a run starts and ends between two samples, the
//! unloaded part of an interval) are the formulas' own functions; the
//! property tests check that the tracker gives the runs of
//! [`crate::formulas::duration::exceedance_runs`] exactly.

use crate::formulas::duration::{
    Run, RunPeak, RunSummary, entry_fraction, exceeds, exit_fraction, interpolate, margins,
};
use crate::formulas::indices::unloaded_in_interval;

/// The samples a run tracker reads: the time base and distance of the whole
/// record, and the Y and Q of one wheel from sample `base` on (a stretch of
/// the record, or all of it with `base = 0`). A stretch starts one sample
/// before the first sample scanned, so that the interval into it is known.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Channels<'a> {
    pub t: &'a [f64],
    pub s: Option<&'a [f64]>,
    pub y: &'a [f64],
    pub q: &'a [f64],
    /// The record index of `y[0]` and `q[0]`.
    pub base: usize,
    pub q_eps: f64,
}

impl Channels<'_> {
    #[inline(always)]
    pub(crate) fn y(&self, i: usize) -> f64 {
        self.y[i - self.base]
    }

    #[inline(always)]
    pub(crate) fn q(&self, i: usize) -> f64 {
        self.q[i - self.base]
    }

    /// Samples `a..b` (record indices) of Y and Q.
    pub(crate) fn range(&self, a: usize, b: usize) -> (&[f64], &[f64]) {
        (
            &self.y[a - self.base..b - self.base],
            &self.q[a - self.base..b - self.base],
        )
    }
}

/// A run being tracked: where it started, and its peak and unloaded time
/// so far (accumulated sample by sample, so that no history is kept).
#[derive(Debug, Clone)]
struct OpenRun {
    first: usize,
    start_t: f64,
    start_f: f64,
    peak: Option<RunPeak>,
    unloaded_s: f64,
}

/// Streaming detector of runs over one limit.
#[derive(Debug, Clone)]
pub(crate) struct RunTracker {
    limit: f64,
    open: Option<OpenRun>,
    runs: Vec<Run>,
}

impl RunTracker {
    pub(crate) fn new(limit: f64) -> Self {
        Self {
            limit,
            open: None,
            runs: Vec::new(),
        }
    }

    pub(crate) fn limit(&self) -> f64 {
        self.limit
    }

    pub(crate) fn in_run(&self) -> bool {
        self.open.is_some()
    }

    /// Looks at sample 0.
    pub(crate) fn begin(&mut self, ch: &Channels) {
        if exceeds(self.limit, ch.y(0), ch.q(0), ch.q_eps) {
            self.open = Some(OpenRun {
                first: 0,
                start_t: ch.t[0],
                start_f: 0.0,
                peak: None,
                unloaded_s: 0.0,
            });
            self.sample(ch, 0);
        }
    }

    /// Scans samples `from..to` (`from >= 1`), each against its predecessor.
    pub(crate) fn scan(&mut self, ch: &Channels, from: usize, to: usize) {
        let (y, q) = ch.range(from, to);
        for (k, (&yi, &qi)) in y.iter().zip(q).enumerate() {
            let i = from + k;
            if exceeds(self.limit, yi, qi, ch.q_eps) != self.open.is_some() {
                self.change(ch, i);
            } else if self.open.is_some() {
                self.interval(ch, i);
                self.sample(ch, i);
            }
        }
    }

    /// Adds sample `i` to the open run's peak (loaded samples only).
    fn sample(&mut self, ch: &Channels, i: usize) {
        let open = self.open.as_mut().expect("a run is open");
        let q = ch.q(i);
        if q > ch.q_eps {
            let r = ch.y(i) / q;
            if open.peak.is_none_or(|p| r > p.yq) {
                open.peak = Some(RunPeak {
                    yq: r,
                    t: ch.t[i],
                    s: ch.s.map(|s| s[i]),
                });
            }
        }
    }

    /// Adds the unloaded part of interval `(i - 1, i)` to the open run.
    fn interval(&mut self, ch: &Channels, i: usize) {
        let open = self.open.as_mut().expect("a run is open");
        let dt = ch.t[i] - ch.t[i - 1];
        open.unloaded_s += unloaded_in_interval(ch.q(i - 1), ch.q(i), ch.q_eps, dt);
    }

    /// The margins `g = Y - limit Q` and `h = Q - q_eps` at sample `i`.
    fn margins(&self, ch: &Channels, i: usize) -> (f64, f64) {
        margins(self.limit, ch.y(i), ch.q(i), ch.q_eps)
    }

    #[cold]
    fn change(&mut self, ch: &Channels, i: usize) {
        let ((ga, ha), (gb, hb)) = (self.margins(ch, i - 1), self.margins(ch, i));
        if self.open.is_none() {
            let f = entry_fraction((ga, ha), (gb, hb));
            self.open = Some(OpenRun {
                first: i,
                start_t: interpolate(ch.t, i, f),
                start_f: f,
                peak: None,
                unloaded_s: 0.0,
            });
            self.interval(ch, i);
            self.sample(ch, i);
        } else {
            let f = exit_fraction((ga, ha), (gb, hb));
            self.interval(ch, i);
            let open = self.open.take().expect("a run is open");
            let end = (interpolate(ch.t, i, f), ch.s.map(|s| interpolate(s, i, f)));
            self.close(ch, open, i - 1, Some(end));
        }
    }

    /// A run of samples `open.first..=last`; `end = None` when censored at
    /// the end.
    fn close(
        &mut self,
        ch: &Channels,
        open: OpenRun,
        last: usize,
        end: Option<(f64, Option<f64>)>,
    ) {
        let n = ch.t.len();
        let first = open.first;
        let start_s = ch.s.map(|s| {
            if first == 0 {
                s[0]
            } else {
                interpolate(s, first, open.start_f)
            }
        });
        let (end_t, end_s) = end.unwrap_or((ch.t[n - 1], ch.s.map(|s| s[n - 1])));
        self.runs.push(Run {
            start_t: open.start_t,
            end_t,
            start_s,
            end_s,
            peak: open.peak,
            unloaded_s: open.unloaded_s,
            censored_start: first == 0,
            censored_end: end.is_none(),
            first_sample: first,
            last_sample: last,
        });
    }

    /// Closes a run still open at the last sample (censored) and sums up.
    pub(crate) fn finish(mut self, ch: &Channels) -> RunSummary {
        if let Some(open) = self.open.take() {
            self.close(ch, open, ch.t.len() - 1, None);
        }
        let t0_s = self.runs.iter().map(Run::duration).fold(0.0, f64::max);
        RunSummary {
            limit: self.limit,
            runs: self.runs,
            t0_s,
        }
    }
}
