//! Exceedance runs and the time duration `t0` of Y/Q (paper section 4.2.2:
//! "the time duration while the value of Y/Q continues to exceed the limit",
//! including "the time while the wheel load Q is equal to zero").
//!
//! A sample *exceeds* when its wheel is unloaded (`Q <= q_eps`) or when
//! `g = Y - limit Q > 0`, which for `Q > 0` is `Y/Q > limit` without a
//! division. A run is a maximal stretch of exceeding samples. Its start and
//! end are not sample times: they are where the linear interpolants of `g`
//! (and of `h = Q - q_eps` when the change is into or out of the unloaded
//! state) cross zero between the two samples that straddle the change, so a
//! 15 ms run is resolved far below the sample interval. A run that begins at
//! the first sample or ends at the last one is *censored*: its true length is
//! unknown and at least the reported one.
//!
//! Inside a run the samples are taken as contiguous; a sub-sample gap that
//! the two interpolants might open between a `g` exceedance and an unloaded
//! sample is not split off (it is shorter than one sample interval).

use crate::error::{CriteriaError, Result};
use crate::formulas::indices::{IntervalPart, crossing_fraction};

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
    fn at(&self, v: &[f64], i: usize, frac: f64) -> f64 {
        if frac == 0.0 {
            v[i - 1]
        } else {
            v[i - 1] + frac * (v[i] - v[i - 1])
        }
    }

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

/// Where the interpolant from `a` to `b` crosses zero when `happens`, else
/// `otherwise` (a fraction of the sample interval).
fn crossing_or(happens: bool, a: f64, b: f64, otherwise: f64) -> f64 {
    if happens {
        crossing_fraction(a, b)
    } else {
        otherwise
    }
}

/// The highest loaded Y/Q inside a run.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct RunPeak {
    pub yq: f64,
    pub t: f64,
    pub s: Option<f64>,
}

/// One exceedance run (an event of `events.csv`).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Run {
    /// Interpolated start and end \[s\].
    pub start_t: f64,
    pub end_t: f64,
    /// Running distance at start and end \[m\], when the record has it.
    pub start_s: Option<f64>,
    pub end_s: Option<f64>,
    /// Highest loaded Y/Q in the run; `None` when it is unloaded throughout.
    pub peak: Option<RunPeak>,
    /// Time inside the run with the wheel unloaded \[s\] (interpolated).
    pub unloaded_s: f64,
    /// The run touches the record's first / last sample.
    pub censored_start: bool,
    pub censored_end: bool,
    /// First and last exceeding sample.
    pub first_sample: usize,
    pub last_sample: usize,
}

impl Run {
    /// Duration \[s\].
    pub fn duration(&self) -> f64 {
        self.end_t - self.start_t
    }

    /// Length in running distance \[m\], when the record has it.
    pub fn length_m(&self) -> Option<f64> {
        Some(self.end_s? - self.start_s?)
    }
}

/// All runs of one wheel over one limit.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RunSummary {
    pub limit: f64,
    pub runs: Vec<Run>,
    /// Duration of the longest run \[s\]; 0 when there is none.
    pub t0_s: f64,
}

impl RunSummary {
    /// The longest run, if any.
    pub fn longest(&self) -> Option<&Run> {
        self.runs
            .iter()
            .max_by(|a, b| a.duration().total_cmp(&b.duration()))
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

    #[inline(always)]
    pub(crate) fn exceeds(limit: f64, y: f64, q: f64, q_eps: f64) -> bool {
        q <= q_eps || y - limit * q > 0.0
    }

    /// Looks at sample 0.
    pub(crate) fn begin(&mut self, ch: &Channels) {
        if Self::exceeds(self.limit, ch.y(0), ch.q(0), ch.q_eps) {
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
            if Self::exceeds(self.limit, yi, qi, ch.q_eps) != self.open.is_some() {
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
        open.unloaded_s +=
            IntervalPart::of_margins(ch.q(i - 1) - ch.q_eps, ch.q(i) - ch.q_eps, dt).len(dt);
    }

    /// The margins `g = Y - limit Q` and `h = Q - q_eps` at sample `i`.
    fn margins(&self, ch: &Channels, i: usize) -> (f64, f64) {
        (ch.y(i) - self.limit * ch.q(i), ch.q(i) - ch.q_eps)
    }

    #[cold]
    fn change(&mut self, ch: &Channels, i: usize) {
        let ((ga, ha), (gb, hb)) = (self.margins(ch, i - 1), self.margins(ch, i));
        if self.open.is_none() {
            // Entering: the earlier of the crossings that happen.
            let f = crossing_or(gb > 0.0, ga, gb, 1.0).min(crossing_or(hb <= 0.0, ha, hb, 1.0));
            self.open = Some(OpenRun {
                first: i,
                start_t: ch.at(ch.t, i, f),
                start_f: f,
                peak: None,
                unloaded_s: 0.0,
            });
            self.interval(ch, i);
            self.sample(ch, i);
        } else {
            // Leaving: the later of the crossings that happen.
            let f = crossing_or(ga > 0.0, ga, gb, 0.0).max(crossing_or(ha <= 0.0, ha, hb, 0.0));
            self.interval(ch, i);
            let open = self.open.take().expect("a run is open");
            let end = (ch.at(ch.t, i, f), ch.s.map(|s| ch.at(s, i, f)));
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
                ch.at(s, first, open.start_f)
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

/// All runs of one wheel over `limit`, stand-alone (the pipeline runs the
/// same tracker fused with the other indices). `s` is the running distance
/// when known; `q_eps` the unloaded threshold \[N\]. All slices must have the
/// length of `t`.
pub fn exceedance_runs(
    t: &[f64],
    s: Option<&[f64]>,
    y: &[f64],
    q: &[f64],
    q_eps: f64,
    limit: f64,
) -> Result<RunSummary> {
    let n = t.len();
    if y.len() != n || q.len() != n || s.is_some_and(|s| s.len() != n) {
        return Err(CriteriaError::InvalidConfig(format!(
            "exceedance runs: channels of unequal length for a time base of {n} samples"
        )));
    }
    let ch = Channels {
        t,
        s,
        y,
        q,
        base: 0,
        q_eps,
    };
    let mut tracker = RunTracker::new(limit);
    if n > 0 {
        tracker.begin(&ch);
        tracker.scan(&ch, 1, n);
    }
    Ok(tracker.finish(&ch))
}
