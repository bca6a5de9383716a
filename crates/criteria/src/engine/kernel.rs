//! The fused single pass over a task's axles: Y/Q, dQ/Q0, maxima, unloaded
//! time, exceedance runs, sliding means and the axle sums, block by block.
//!
//! Why blocks: on a long record the pass is bound by memory bandwidth, so
//! each block of the wheels' samples (and of the shared distance) is read
//! from memory once; the vectorisable work (ratios, maxima, counts) runs over
//! the block in lanes (`lanes/`), and the sequential work (runs, windows)
//! then reads the block's ratios from cache. A run tracker skips a block outright when it is not in a run and
//! nothing in the block can exceed its limit. Nothing is allocated per sample;
//! the derived series are materialised only when asked for.
//!
//! Inside a block, an unloaded sample's ratio is stored as `-inf`, a private
//! sentinel that never leaves this module (the public state is
//! [`Ratio::Unloaded`]).

use crate::engine::lanes;
use crate::engine::run_tracker::{Channels, RunTracker};
use crate::engine::sliding::{SlidingMean, UNLOADED, WindowGrid};
use crate::error::{CriteriaError, Result};
use crate::evaluation::{SamplePeak, WheelResult, WheelRuns, WheelSeries};
use crate::formulas::indices::{IntervalPart, Ratio, wheel_load_reduction};
use crate::record::WheelId;

/// Samples per block: a wheel's Y, Q and ratios (24 KiB) stay in L1.
pub(crate) const BLOCK: usize = 1024;

/// One wheel's inputs to a pass.
#[derive(Debug, Clone)]
pub(crate) struct WheelJob {
    pub id: WheelId,
    pub q0: Option<f64>,
    pub q_eps: f64,
    /// Distinct Y/Q limits for runs, with the criteria using each.
    pub thresholds: Vec<(f64, Vec<String>)>,
}

/// What all wheels of a pass share.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Common<'a> {
    pub t: &'a [f64],
    pub s: Option<&'a [f64]>,
    /// Each window's grid and the positions it runs on (time or distance).
    pub windows: &'a [(&'a WindowGrid, &'a [f64])],
    /// Per window: keep its values (zones, order statistics) even without
    /// `keep_series`.
    pub keep: &'a [bool],
    pub keep_series: bool,
}

/// The axle sum of one axle.
#[derive(Debug, Clone, Default)]
pub(crate) struct AxleSums {
    pub max: Option<SamplePeak>,
    pub either_unloaded_samples: usize,
    pub either_unloaded_s: f64,
    pub series: Option<Vec<Option<f64>>>,
}

struct WheelState<'a> {
    job: &'a WheelJob,
    t: &'a [f64],
    s: Option<&'a [f64]>,
    q_eps: f64,
    yq_max: (f64, usize),
    q_min: (f64, usize),
    unloaded_samples: usize,
    unloaded_s: f64,
    trackers: Vec<RunTracker>,
    windows: Vec<(SlidingMean<'a>, &'a [f64])>,
    keep: &'a [bool],
    keep_series: bool,
    buf: Vec<f64>,
    /// Ratio of the last sample of the previous block.
    prev_r: f64,
    series: Option<(Vec<Ratio>, Option<Vec<f64>>)>,
}

impl<'a> WheelState<'a> {
    /// The state before sample 0; `ch` holds the wheel's first samples.
    fn new(job: &'a WheelJob, common: &Common<'a>, ch: &Channels) -> Self {
        let n = common.t.len();
        let mut trackers: Vec<RunTracker> = job
            .thresholds
            .iter()
            .map(|(l, _)| RunTracker::new(*l))
            .collect();
        trackers.iter_mut().for_each(|t| t.begin(ch));
        let windows = common
            .windows
            .iter()
            .zip(common.keep)
            .map(|((grid, pos), keep)| (SlidingMean::new(grid, common.keep_series || *keep), *pos))
            .collect();
        let series = common
            .keep_series
            .then(|| (Vec::with_capacity(n), job.q0.map(|_| Vec::with_capacity(n))));
        Self {
            job,
            t: common.t,
            s: common.s,
            q_eps: job.q_eps,
            yq_max: (UNLOADED, usize::MAX),
            q_min: (f64::INFINITY, usize::MAX),
            unloaded_samples: 0,
            unloaded_s: 0.0,
            trackers,
            windows,
            keep: common.keep,
            keep_series: common.keep_series,
            buf: vec![0.0; BLOCK],
            prev_r: 0.0,
            series,
        }
    }

    /// Samples `a..b` (in `ch`, with sample `a - 1`): ratios and maxima,
    /// then runs, windows, unloaded time.
    fn block(&mut self, ch: &Channels, a: usize, b: usize) -> Result<()> {
        let (block_max, unloaded) = self.ratios(ch, a, b)?;
        let prev_unloaded = a > 0 && self.unloaded_at(ch, a - 1);
        for tr in &mut self.trackers {
            let lim = tr.limit();
            // A loaded sample with Y - lim Q > 0 has Y/Q above lim less rounding.
            let may_exceed = unloaded > 0 || block_max >= lim - 1e-12 * lim.abs().max(1.0);
            if tr.in_run() || may_exceed {
                tr.scan(ch, a.max(1), b);
            }
        }
        let from = a.max(1);
        let buf = &self.buf[..b - a];
        for (acc, pos) in &mut self.windows {
            let start = if a == 0 {
                (pos[0], buf[0])
            } else {
                (pos[a - 1], self.prev_r)
            };
            acc.feed(
                from,
                start,
                &pos[from..b],
                &buf[from - a..],
                unloaded == 0 && !prev_unloaded,
            );
        }
        if unloaded > 0 || prev_unloaded {
            let part: f64 = (from..b)
                .map(|i| self.unloaded_part(ch, i).len(self.dt(i)))
                .sum();
            self.unloaded_s += part;
        }
        self.unloaded_samples += unloaded;
        if let Some((yq, dq)) = &mut self.series {
            yq.extend(buf.iter().map(|&r| {
                if r == UNLOADED {
                    Ratio::Unloaded
                } else {
                    Ratio::Loaded(r)
                }
            }));
            if let (Some(dq), Some(q0)) = (dq, self.job.q0) {
                dq.extend(
                    ch.range(a, b)
                        .1
                        .iter()
                        .map(|&q| wheel_load_reduction(q, q0)),
                );
            }
        }
        self.prev_r = buf[b - a - 1];
        Ok(())
    }

    fn unloaded_at(&self, ch: &Channels, i: usize) -> bool {
        ch.q(i) <= self.q_eps
    }

    fn dt(&self, i: usize) -> f64 {
        self.t[i] - self.t[i - 1]
    }

    /// The unloaded part of interval `(i - 1, i)`.
    fn unloaded_part(&self, ch: &Channels, i: usize) -> IntervalPart {
        let eps = self.q_eps;
        IntervalPart::of_margins(ch.q(i - 1) - eps, ch.q(i) - eps, self.dt(i))
    }

    /// Fills the block buffer with Y/Q; returns the block's maximum ratio
    /// and its number of unloaded samples. Simple separate loops over the
    /// block (in cache), each of which the compiler vectorises.
    fn ratios(&mut self, ch: &Channels, a: usize, b: usize) -> Result<(f64, usize)> {
        let (y, q) = ch.range(a, b);
        let buf = &mut self.buf[..b - a];
        let Some((block_max, block_min, unloaded)) = lanes::ratios(y, q, self.q_eps, UNLOADED, buf)
        else {
            return Err(self.non_finite(ch, a, b));
        };
        if block_max > self.yq_max.0 {
            let k = buf.iter().position(|&r| r == block_max).unwrap_or(0);
            self.yq_max = (block_max, a + k);
        }
        if block_min < self.q_min.0 {
            let k = q.iter().position(|&v| v == block_min).unwrap_or(0);
            self.q_min = (block_min, a + k);
        }
        Ok((block_max, unloaded))
    }

    #[cold]
    fn non_finite(&self, ch: &Channels, a: usize, b: usize) -> CriteriaError {
        let wheel = Some(self.job.id);
        for i in a..b {
            for (channel, v) in [("Y", ch.y(i)), ("Q", ch.q(i))] {
                if !v.is_finite() {
                    return CriteriaError::NonFinite {
                        wheel,
                        channel,
                        index: i,
                        value: v,
                    };
                }
            }
        }
        unreachable!("a block flagged non-finite holds a non-finite value")
    }

    fn peak(&self, value: f64, index: usize) -> SamplePeak {
        SamplePeak {
            value,
            index,
            t: self.t[index],
            s: self.s.map(|s| s[index]),
        }
    }

    fn finish(self, ch: &Channels) -> WheelResult {
        let yq_max = (self.yq_max.1 != usize::MAX).then(|| self.peak(self.yq_max.0, self.yq_max.1));
        let dq_q0_max = self
            .job
            .q0
            .map(|q0| self.peak(wheel_load_reduction(self.q_min.0, q0), self.q_min.1));
        let runs = self
            .trackers
            .into_iter()
            .zip(&self.job.thresholds)
            .map(|(tr, (_, criteria))| WheelRuns {
                criteria: criteria.clone(),
                summary: tr.finish(ch),
            })
            .collect();
        let (windows, window_series): (Vec<_>, Vec<_>) = self
            .windows
            .into_iter()
            .map(|(acc, _)| acc.finish())
            .unzip();
        let window_values = window_series
            .iter()
            .zip(self.keep)
            .map(|(w, keep)| if *keep { w.clone() } else { None })
            .collect();
        let keep_series = self.keep_series;
        let series = self.series.map(|(yq, dq_q0)| WheelSeries {
            yq,
            dq_q0,
            windows: window_series
                .into_iter()
                .map(|w| {
                    if keep_series {
                        w.unwrap_or_default()
                    } else {
                        Vec::new()
                    }
                })
                .collect(),
        });
        WheelResult {
            id: self.job.id,
            q0: self.job.q0,
            q_eps: self.job.q_eps,
            yq_max,
            dq_q0_max,
            unloaded_samples: self.unloaded_samples,
            unloaded_s: self.unloaded_s,
            windows,
            runs,
            series,
            window_values,
        }
    }
}

struct AxleState {
    max: (f64, usize),
    either_samples: usize,
    either_s: f64,
    buf: Vec<f64>,
    series: Option<Vec<Option<f64>>>,
}

impl AxleState {
    fn block(
        &mut self,
        (a, b): (usize, usize),
        (left, lch): (&WheelState, &Channels),
        (right, rch): (&WheelState, &Channels),
    ) {
        let (lb, rb) = (&left.buf[..b - a], &right.buf[..b - a]);
        let out = &mut self.buf[..b - a];
        let (block_max, either) = lanes::abs_sums(lb, rb, out);
        if block_max > self.max.0 {
            self.max = (
                block_max,
                a + out.iter().position(|&v| v == block_max).unwrap_or(0),
            );
        }
        let prev_either = a > 0 && (left.unloaded_at(lch, a - 1) || right.unloaded_at(rch, a - 1));
        if either > 0 || prev_either {
            self.either_s += (a.max(1)..b)
                .map(|i| {
                    left.unloaded_part(lch, i)
                        .union_len(right.unloaded_part(rch, i), left.dt(i))
                })
                .sum::<f64>();
        }
        self.either_samples += either;
        if let Some(series) = &mut self.series {
            series.extend(out.iter().map(|&v| (v != UNLOADED).then_some(v)));
        }
    }
}

/// The wheels of one axle in a pass, and its axle sum when it has two.
pub(crate) struct AxleTask<'a> {
    states: Vec<WheelState<'a>>,
    sums: Option<AxleState>,
}

impl<'a> AxleTask<'a> {
    /// The axle's state before sample 0; `chs` (one per wheel, in `wheels`'
    /// order) hold the first samples.
    pub(crate) fn new(wheels: &'a [WheelJob], common: &Common<'a>, chs: &[Channels]) -> Self {
        let states: Vec<WheelState> = wheels
            .iter()
            .zip(chs)
            .map(|(j, ch)| WheelState::new(j, common, ch))
            .collect();
        let sums = (states.len() == 2).then(|| AxleState {
            max: (UNLOADED, usize::MAX),
            either_samples: 0,
            either_s: 0.0,
            buf: vec![0.0; BLOCK],
            series: common
                .keep_series
                .then(|| Vec::with_capacity(common.t.len())),
        });
        Self { states, sums }
    }

    /// Samples `a..b` (at most [`BLOCK`], starting on a multiple of it).
    pub(crate) fn block(&mut self, chs: &[Channels], a: usize, b: usize) -> Result<()> {
        for (st, ch) in self.states.iter_mut().zip(chs) {
            st.block(ch, a, b)?;
        }
        if let (Some(ax), [l, r], [lch, rch]) = (&mut self.sums, self.states.as_slice(), chs) {
            ax.block((a, b), (l, lch), (r, rch));
        }
        Ok(())
    }

    pub(crate) fn finish(self, chs: &[Channels]) -> (Vec<WheelResult>, AxleSums) {
        let sums = match (self.sums, self.states.as_slice()) {
            (Some(ax), [l, _]) => AxleSums {
                max: (ax.max.1 != usize::MAX).then(|| l.peak(ax.max.0, ax.max.1)),
                either_unloaded_samples: ax.either_samples,
                either_unloaded_s: ax.either_s,
                series: ax.series,
            },
            _ => AxleSums::default(),
        };
        let wheels = self
            .states
            .into_iter()
            .zip(chs)
            .map(|(st, ch)| st.finish(ch))
            .collect();
        (wheels, sums)
    }
}
