//! The pass over a chain's derived channels (`signals.rs`): each signal's
//! values block by block, with their extremes, their runs beyond each limit
//! (`margin_tracker.rs`) and their sliding windows, kept whole for the section
//! statistics.
//!
//! As in `kernel.rs`, the signals of one task advance block by block in
//! lockstep, so the wheels' samples they share are read from memory once,
//! and nothing is allocated per sample: a one-hour record at 5 kHz never has
//! a derived channel materialised.

use crate::engine::margin_tracker::{Block, MarginTracker, may_violate};
use crate::engine::plan::SignalPlan;
use crate::engine::run_tracker::Channels;
use crate::engine::signals::Denominator;
use crate::engine::sliding::{SlidingMean, UNLOADED, WindowGrid};
use crate::evaluation::SamplePeak;
use crate::evaluation::{SignalResult, SignalRuns};
use crate::formulas::indices::IntervalPart;
use crate::formulas::window::{Reducer, WindowMean, WindowSummary, WindowValue};

use crate::engine::kernel::BLOCK;

/// What the signals of a pass share.
pub(crate) struct SignalCommon<'a> {
    pub t: &'a [f64],
    pub s: Option<&'a [f64]>,
    pub grids: &'a [(&'a WindowGrid, &'a [f64])],
}

/// One derived channel in a pass. Its inputs arrive with each block, as the
/// (possibly filtered) Y and Q of the wheels of the pass's task: `chs[k]`
/// is the wheel of record index `wheels[k]`.
pub(crate) struct SignalState<'a> {
    plan: &'a SignalPlan,
    common: &'a SignalCommon<'a>,
    /// (index into the task's channels, lateral, coefficient).
    terms: Vec<(usize, bool, f64)>,
    den_q: Vec<usize>,
    eps: f64,
    /// The constant denominator (1 for a ratio of sums, whose `den` varies).
    constant: f64,
    /// Whether `val` holds the current block's values.
    divided: bool,
    /// Per tracker: whether it scans the current block (kept to reuse).
    scans: Vec<bool>,
    num: Vec<f64>,
    den: Vec<f64>,
    val: Vec<f64>,
    sq: Vec<f64>,
    max: (f64, usize),
    min: (f64, usize),
    unloaded_samples: usize,
    unloaded_s: f64,
    trackers: Vec<MarginTracker>,
    windows: Vec<(SlidingMean<'a>, &'a [f64], Reducer)>,
    prev: f64,
    prev_den: f64,
}

impl<'a> SignalState<'a> {
    /// The state before sample 0; `wheels` are the record indices of the
    /// task's channels.
    pub(crate) fn new(
        plan: &'a SignalPlan,
        common: &'a SignalCommon<'a>,
        wheels: &[usize],
    ) -> Self {
        let sig = &plan.signal;
        let local = |w: usize| {
            wheels
                .iter()
                .position(|&x| x == w)
                .expect("a signal's wheels are in its task")
        };
        let terms = sig
            .terms
            .iter()
            .map(|t| (local(t.wheel), t.lateral, t.coef))
            .collect();
        let (den_q, eps, den, constant) = match &sig.den {
            Denominator::Constant(d) => (Vec::new(), f64::NEG_INFINITY, vec![*d; BLOCK], *d),
            Denominator::SumQ { wheels, eps } => (
                wheels.iter().map(|&w| local(w)).collect(),
                *eps,
                vec![0.0; BLOCK],
                1.0,
            ),
        };
        let windows = plan
            .windows
            .iter()
            .map(|&k| {
                let (grid, pos) = &common.grids[k];
                (SlidingMean::new(grid, true), *pos, grid.spec().reducer)
            })
            .collect();
        Self {
            plan,
            common,
            terms,
            den_q,
            eps,
            constant,
            divided: false,
            scans: Vec::new(),
            num: vec![0.0; BLOCK],
            den,
            val: vec![0.0; BLOCK],
            sq: vec![0.0; BLOCK],
            max: (f64::NEG_INFINITY, usize::MAX),
            min: (f64::INFINITY, usize::MAX),
            unloaded_samples: 0,
            unloaded_s: 0.0,
            trackers: plan
                .thresholds
                .iter()
                .map(|(th, _)| MarginTracker::new(*th))
                .collect(),
            windows,
            prev: 0.0,
            prev_den: f64::INFINITY,
        }
    }

    /// The numerator and denominator of samples `a..b` into the block
    /// buffers, and, for a ratio of sums, the values; returns the lowest and
    /// highest defined value and the unloaded count. With a constant
    /// (positive) denominator the extremes come from the numerator, since
    /// dividing by it is monotonic also after rounding, and the values are
    /// left to [`SignalState::divide`] for the blocks that need them.
    #[inline(always)]
    fn values(&mut self, chs: &[Channels], a: usize, b: usize) -> (f64, f64, usize) {
        let m = b - a;
        let (num, den, val) = (&mut self.num[..m], &mut self.den[..m], &mut self.val[..m]);
        let offset = self.plan.signal.offset;
        let input = |&(k, lateral, _): &(usize, bool, f64)| {
            let (y, q) = chs[k].range(a, b);
            if lateral { y } else { q }
        };
        // The common numerators (a force or load, an affine function of one,
        // a sum or difference of two) with their extremes in one pass, for a
        // constant denominator; the same operations as the loop below.
        if self.den_q.is_empty() {
            let fused = match self.terms.as_slice() {
                [t] if t.2 == 1.0 && offset == 0.0 => {
                    Some(crate::engine::lanes::copy_extremes(input(t), num))
                }
                [t] => Some(crate::engine::lanes::affine_extremes(
                    input(t),
                    offset,
                    t.2,
                    num,
                )),
                [t, u] if offset == 0.0 && t.2 == 1.0 && u.2.abs() == 1.0 => Some(
                    crate::engine::lanes::sum2_extremes(input(t), input(u), u.2 < 0.0, num),
                ),
                _ => None,
            };
            if let Some((lo, hi)) = fused {
                let d = self.constant;
                self.divided = false;
                return (lo / d, hi / d, 0);
            }
        }
        // The truck-side L/V of a two-axle bogie: sums and ratio in one pass.
        if let ([t, u], &[k1, k2]) = (self.terms.as_slice(), self.den_q.as_slice())
            && offset == 0.0
            && t.2 == 1.0
            && u.2 == 1.0
        {
            self.divided = true;
            return crate::engine::lanes::masked_ratio_of_sums(
                (input(t), input(u)),
                (chs[k1].range(a, b).1, chs[k2].range(a, b).1),
                self.eps,
                num,
                den,
                val,
            );
        }
        for (j, term) in self.terms.iter().enumerate() {
            let (x, c) = (input(term), term.2);
            // The first term starts the sum (offset + c x: 0 + x is x, so a
            // sum of forces is exactly what it is written as); unit
            // coefficients need no product.
            match (j, c) {
                (0, 1.0) if offset == 0.0 => num.copy_from_slice(x),
                (0, c) => num.iter_mut().zip(x).for_each(|(n, x)| *n = offset + c * x),
                (_, 1.0) => num.iter_mut().zip(x).for_each(|(n, x)| *n += x),
                (_, -1.0) => num.iter_mut().zip(x).for_each(|(n, x)| *n -= x),
                (_, c) => num.iter_mut().zip(x).for_each(|(n, x)| *n += c * x),
            }
        }
        let Some((&first, rest)) = self.den_q.split_first() else {
            let d = self.constant;
            let (lo, hi) = crate::engine::lanes::extremes(num);
            self.divided = false;
            return (lo / d, hi / d, 0);
        };
        den.copy_from_slice(chs[first].range(a, b).1);
        for &k in rest {
            for (d, q) in den.iter_mut().zip(chs[k].range(a, b).1) {
                *d += q;
            }
        }
        self.divided = true;
        crate::engine::lanes::masked_ratio(num, den, self.eps, val)
    }

    /// The values of the block, `num / d`, for a constant denominator.
    fn divide(&mut self, m: usize) {
        if !self.divided {
            let d = self.constant;
            if d == 1.0 {
                // x / 1 is x, exactly (a track shift force).
                self.val[..m].copy_from_slice(&self.num[..m]);
            } else {
                for (v, n) in self.val[..m].iter_mut().zip(&self.num[..m]) {
                    *v = n / d;
                }
            }
            self.divided = true;
        }
    }

    /// Samples `a..b` (at most a kernel block), compiled for AVX2 where the
    /// processor has it (the same operations, in wider vectors).
    pub(crate) fn block(&mut self, chs: &[Channels], a: usize, b: usize) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the processor supports AVX2 (checked above).
            return unsafe { self.block_avx2(chs, a, b) };
        }
        self.block_body(chs, a, b)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn block_avx2(&mut self, chs: &[Channels], a: usize, b: usize) {
        self.block_body(chs, a, b)
    }

    #[inline(always)]
    fn block_body(&mut self, chs: &[Channels], a: usize, b: usize) {
        let (lo, hi, unloaded) = self.values(chs, a, b);
        let m = b - a;
        let (t, s) = (self.common.t, self.common.s);
        let mut scans = std::mem::take(&mut self.scans);
        scans.clear();
        scans.extend(
            self.trackers
                .iter()
                .map(|tr| unloaded > 0 || tr.in_run() || may_violate(&tr.threshold, lo, hi)),
        );
        let new_extreme = hi > self.max.0 || lo < self.min.0;
        if new_extreme || !self.windows.is_empty() || scans.contains(&true) {
            self.divide(m);
        }
        if hi > self.max.0 {
            self.max = (
                hi,
                a + self.val[..m].iter().position(|&v| v == hi).unwrap_or(0),
            );
        }
        if lo < self.min.0 {
            self.min = (
                lo,
                a + self.val[..m].iter().position(|&v| v == lo).unwrap_or(0),
            );
        }
        if unloaded > 0 || self.prev_den <= self.eps {
            let mut prev = self.prev_den;
            for k in 0..m {
                let i = a + k;
                if i > 0 {
                    let dt = t[i] - t[i - 1];
                    self.unloaded_s +=
                        IntervalPart::of_margins(prev - self.eps, self.den[k] - self.eps, dt)
                            .len(dt);
                }
                prev = self.den[k];
            }
        }
        self.unloaded_samples += unloaded;
        let blk = Block {
            start: a,
            t,
            s,
            num: &self.num[..m],
            den: &self.den[..m],
            val: &self.val[..m],
            eps: self.eps,
        };
        for (tr, &scan) in self.trackers.iter_mut().zip(&scans) {
            if scan {
                tr.scan(&blk);
            } else {
                tr.skip(&blk);
            }
        }
        self.scans = scans;
        self.feed_windows(a, b, unloaded == 0 && self.prev_den > self.eps);
        self.prev = if self.divided {
            self.val[m - 1]
        } else {
            self.num[m - 1] / self.constant
        };
        self.prev_den = self.den[m - 1];
    }

    fn feed_windows(&mut self, a: usize, b: usize, all_loaded: bool) {
        let m = b - a;
        let from = a.max(1);
        for (acc, pos, reducer) in &mut self.windows {
            let vals: &[f64] = match reducer {
                Reducer::Mean => &self.val[..m],
                Reducer::Rms => {
                    for (q, &v) in self.sq[..m].iter_mut().zip(&self.val[..m]) {
                        *q = if v == UNLOADED { v } else { v * v };
                    }
                    &self.sq[..m]
                }
            };
            let prev = match reducer {
                Reducer::Rms if self.prev > UNLOADED => self.prev * self.prev,
                _ => self.prev,
            };
            let start = if a == 0 {
                (pos[0], vals[0])
            } else {
                (pos[a - 1], prev)
            };
            acc.feed(from, start, &pos[from..b], &vals[from - a..], all_loaded);
        }
    }

    pub(crate) fn finish(self) -> SignalResult {
        let (t, s) = (self.common.t, self.common.s);
        let peak = |(value, index): (f64, usize)| {
            (index != usize::MAX).then(|| SamplePeak {
                value,
                index,
                t: t[index],
                s: s.map(|s| s[index]),
            })
        };
        let runs = self
            .trackers
            .into_iter()
            .zip(&self.plan.thresholds)
            .map(|(tr, (th, criteria))| SignalRuns {
                criteria: criteria.clone(),
                sense: th.sense,
                comparison: th.comparison,
                summary: tr.finish(t, s),
            })
            .collect();
        let (windows, window_values) = self
            .windows
            .into_iter()
            .map(|(acc, _, reducer)| {
                let (summary, series) = acc.finish();
                finish_window(summary, series.unwrap_or_default(), reducer)
            })
            .unzip();
        SignalResult {
            quantity: self.plan.signal.quantity,
            subject: self.plan.signal.subject,
            wheels: self.plan.signal.wheel_ids.clone(),
            p0: self.plan.signal.p0,
            max: peak(self.max),
            min: peak(self.min),
            unloaded_samples: self.unloaded_samples,
            unloaded_s: self.unloaded_s,
            runs,
            windows,
            window_values,
        }
    }
}

/// An rms window's mean of squares becomes its root.
fn finish_window(
    mut summary: WindowSummary,
    mut series: Vec<WindowMean>,
    reducer: Reducer,
) -> (WindowSummary, Vec<WindowMean>) {
    if reducer == Reducer::Rms {
        if let Some(m) = &mut summary.max {
            m.mean = m.mean.max(0.0).sqrt();
        }
        for w in &mut series {
            if let WindowValue::Defined { mean, .. } = &mut w.value {
                *mean = mean.max(0.0).sqrt();
            }
        }
    }
    (summary, series)
}
