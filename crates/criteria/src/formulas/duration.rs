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
//!
//! [`exceedance_runs`] is the definition written out over whole channels.
//! The evaluation runs the same definition streamed, fused with the other
//! indices (`engine/run_tracker.rs`), through the functions below; the
//! property tests check that both give the same runs.

use crate::error::{CriteriaError, Result};
use crate::formulas::indices::{crossing_fraction, unloaded_in_interval};

/// The highest loaded Y/Q inside a run.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct RunPeak {
    /// The value: Y/Q, or a derived quantity's value furthest beyond its limit.
    pub yq: f64,
    /// Where it occurs: time \[s\].
    pub t: f64,
    /// Where it occurs: running distance \[m\], when known.
    pub s: Option<f64>,
}

/// One exceedance run (an event of `events.csv`).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Run {
    /// Interpolated start \[s\].
    pub start_t: f64,
    /// Interpolated end \[s\].
    pub end_t: f64,
    /// Running distance at the start \[m\], when the record has it.
    pub start_s: Option<f64>,
    /// Running distance at the end \[m\], when the record has it.
    pub end_s: Option<f64>,
    /// Highest loaded Y/Q in the run; `None` when it is unloaded throughout.
    pub peak: Option<RunPeak>,
    /// Time inside the run with the wheel unloaded \[s\] (interpolated).
    pub unloaded_s: f64,
    /// The run starts at the record's first sample (it may be longer).
    pub censored_start: bool,
    /// The run ends at the record's last sample (it may be longer).
    pub censored_end: bool,
    /// First exceeding sample (0-based).
    pub first_sample: usize,
    /// Last exceeding sample.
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
    /// The limit that defines the runs (in the quantity's unit).
    pub limit: f64,
    /// Every run, in order.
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

/// Whether a sample exceeds `limit`: its wheel is unloaded (`q <= q_eps`),
/// or `g = y - limit q > 0` (Y/Q above the limit, without a division).
#[inline(always)]
pub(crate) fn exceeds(limit: f64, y: f64, q: f64, q_eps: f64) -> bool {
    q <= q_eps || y - limit * q > 0.0
}

/// The margins of one sample: `g = y - limit q` (\[N\], positive above the
/// limit) and `h = q - q_eps` (\[N\], at or below 0 unloaded).
#[inline(always)]
pub(crate) fn margins(limit: f64, y: f64, q: f64, q_eps: f64) -> (f64, f64) {
    (y - limit * q, q - q_eps)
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

/// Where a run starts in the interval from a sample that does not exceed
/// (margins `(ga, ha)`) to one that does (`(gb, hb)`), as a fraction of the
/// interval: the earlier of the crossings that happen (`g` rising through 0,
/// `h` falling through 0).
pub(crate) fn entry_fraction((ga, ha): (f64, f64), (gb, hb): (f64, f64)) -> f64 {
    crossing_or(gb > 0.0, ga, gb, 1.0).min(crossing_or(hb <= 0.0, ha, hb, 1.0))
}

/// Where a run ends in the interval from its last sample (margins
/// `(ga, ha)`) to the next one, which does not exceed (`(gb, hb)`): the
/// later of the crossings that happen.
pub(crate) fn exit_fraction((ga, ha): (f64, f64), (gb, hb): (f64, f64)) -> f64 {
    crossing_or(ga > 0.0, ga, gb, 0.0).max(crossing_or(ha <= 0.0, ha, hb, 0.0))
}

/// `v` at the fraction `frac` of the interval from sample `i - 1` to `i`,
/// linearly (exactly `v[i - 1]` at 0).
#[inline(always)]
pub(crate) fn interpolate(v: &[f64], i: usize, frac: f64) -> f64 {
    if frac == 0.0 {
        v[i - 1]
    } else {
        v[i - 1] + frac * (v[i] - v[i - 1])
    }
}

/// All runs of one wheel over `limit`, by the definition in the module
/// docs: `t` the time base \[s\], `s` the running distance \[m\] when
/// known, `y` and `q` the wheel's lateral force and load \[N\], `q_eps` the
/// unloaded threshold \[N\]. All slices must have the length of `t`.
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
    let over = |k: usize| exceeds(limit, y[k], q[k], q_eps);
    let mut runs = Vec::new();
    let mut k = 0;
    while k < n {
        if !over(k) {
            k += 1;
            continue;
        }
        let first = k;
        while k + 1 < n && over(k + 1) {
            k += 1;
        }
        runs.push(run(t, s, y, q, q_eps, limit, (first, k)));
        k += 1;
    }
    let t0_s = runs.iter().map(Run::duration).fold(0.0, f64::max);
    Ok(RunSummary { limit, runs, t0_s })
}

/// The run of the exceeding samples `first..=last` (a maximal stretch).
fn run(
    t: &[f64],
    s: Option<&[f64]>,
    y: &[f64],
    q: &[f64],
    q_eps: f64,
    limit: f64,
    (first, last): (usize, usize),
) -> Run {
    let n = t.len();
    let m = |k: usize| margins(limit, y[k], q[k], q_eps);
    let at = |i: usize, f: f64| (interpolate(t, i, f), s.map(|s| interpolate(s, i, f)));
    let (start_t, start_s) = if first == 0 {
        (t[0], s.map(|s| s[0]))
    } else {
        at(first, entry_fraction(m(first - 1), m(first)))
    };
    let (end_t, end_s) = if last == n - 1 {
        (t[n - 1], s.map(|s| s[n - 1]))
    } else {
        at(last + 1, exit_fraction(m(last), m(last + 1)))
    };
    // The highest loaded Y/Q, the first of equal ones.
    let mut peak: Option<RunPeak> = None;
    for k in (first..=last).filter(|&k| q[k] > q_eps) {
        let yq = y[k] / q[k];
        if peak.is_none_or(|p| yq > p.yq) {
            peak = Some(RunPeak {
                yq,
                t: t[k],
                s: s.map(|s| s[k]),
            });
        }
    }
    // Every interval the run covers, the ones into and out of it included.
    let unloaded_s = (first.max(1)..=(last + 1).min(n - 1))
        .map(|k| unloaded_in_interval(q[k - 1], q[k], q_eps, t[k] - t[k - 1]))
        .fold(0.0, |acc, part| acc + part);
    Run {
        start_t,
        end_t,
        start_s,
        end_s,
        peak,
        unloaded_s,
        censored_start: first == 0,
        censored_end: last == n - 1,
        first_sample: first,
        last_sample: last,
    }
}
