//! The streaming form of the sliding windows of `formulas/window.rs`: the
//! window grid shared by all wheels, the per-wheel running integrals, and the
//! sums between window edges, O(1) work per sample. Windows are counted and
//! valued by the formulas' [`window_count`] and [`window_value`]; the property
//! tests check the means against [`crate::formulas::window::sliding_mean`].

use std::collections::VecDeque;

use crate::error::{CriteriaError, Result};
use crate::formulas::window::{
    WindowMean, WindowPeak, WindowSpec, WindowSummary, WindowValue, window_count, window_value,
};

/// The value marking an unloaded sample in [`SlidingMean::feed`]: below
/// every finite Y/Q, and it makes the sum of an interval's end values `-inf`.
pub(crate) const UNLOADED: f64 = f64::NEG_INFINITY;

/// The windows of one spec over one record's positions, shared by every
/// wheel: how many fit, and for each edge (in the order the accumulator meets
/// them) the first sample whose position reaches it. Knowing these, the
/// accumulator sums the stretches between edges without looking for edges.
#[derive(Debug, Clone)]
pub(crate) struct WindowGrid {
    spec: WindowSpec,
    s0: f64,
    s_last: f64,
    n: usize,
    edge_samples: Vec<usize>,
}

impl WindowGrid {
    /// The grid over `pos` (non-decreasing); an error if not even one window
    /// fits.
    pub(crate) fn new(spec: WindowSpec, pos: &[f64]) -> Result<Self> {
        if let Some(p) = spec.problem() {
            return Err(CriteriaError::InvalidConfig(p));
        }
        let (s0, s_last) = match (pos.first(), pos.last()) {
            (Some(&a), Some(&b)) => (a, b),
            _ => return Err(CriteriaError::EmptyRecord),
        };
        let n = window_count(&spec, s_last - s0)?;
        let mut grid = Self {
            spec,
            s0,
            s_last,
            n,
            edge_samples: Vec::with_capacity(2 * n),
        };
        // The same walk over the edges as SlidingMean::edges, one pointer
        // over the samples.
        let (mut next_start, mut next_end, mut i) = (1, 0, 0);
        loop {
            let (start, end) = (grid.start_of(next_start), grid.end_of(next_end));
            let e = start.min(end);
            if e == f64::INFINITY {
                break;
            }
            while i < pos.len() && pos[i] < e {
                i += 1;
            }
            grid.edge_samples.push(i);
            if end <= start {
                next_end += 1;
            } else {
                next_start += 1;
            }
        }
        Ok(grid)
    }

    pub(crate) fn spec(&self) -> WindowSpec {
        self.spec
    }

    fn start_of(&self, k: usize) -> f64 {
        if k < self.n {
            self.s0 + k as f64 * self.spec.step
        } else {
            f64::INFINITY
        }
    }

    fn end_of(&self, k: usize) -> f64 {
        if k < self.n {
            self.s0 + k as f64 * self.spec.step + self.spec.length
        } else {
            f64::INFINITY
        }
    }
}

/// The streaming accumulator of one wheel over a [`WindowGrid`]: feed it the
/// samples in order with [`SlidingMean::feed`], then [`SlidingMean::finish`].
#[derive(Debug, Clone)]
pub(crate) struct SlidingMean<'g> {
    grid: &'g WindowGrid,
    /// Index into `grid.edge_samples` of the next edge not yet passed.
    cursor: usize,
    next_start: usize,
    next_end: usize,
    next_edge: f64,
    /// Running integral of f ds and running loaded length, from `s0`.
    integral: f64,
    loaded_len: f64,
    /// (integral, loaded length) at the start of each open window.
    open: VecDeque<(f64, f64)>,
    summary: WindowSummary,
    series: Option<Vec<WindowMean>>,
}

impl<'g> SlidingMean<'g> {
    pub(crate) fn new(grid: &'g WindowGrid, keep_series: bool) -> Self {
        let spec = grid.spec;
        let mut open = VecDeque::with_capacity((spec.length / spec.step).ceil() as usize + 2);
        open.push_back((0.0, 0.0));
        Self {
            grid,
            cursor: 0,
            next_start: 1,
            next_end: 0,
            next_edge: grid.start_of(1).min(grid.end_of(0)),
            integral: 0.0,
            loaded_len: 0.0,
            open,
            summary: WindowSummary {
                spec,
                windows: grid.n,
                partial: 0,
                undefined: 0,
                max: None,
            },
            series: keep_series.then(|| Vec::with_capacity(grid.n)),
        }
    }

    /// The samples `first..first + pos.len()` of the record (positions and
    /// values, [`UNLOADED`] marking an unloaded sample), the first interval
    /// starting at `start` = (position, value) of sample `first - 1`.
    /// Stretches between edges are summed in lanes; the intervals that hold
    /// an edge go one by one.
    ///
    /// `all_loaded` promises that `start` and every value are loaded, which
    /// allows the cheaper sum of [`loaded_stretch_sums`].
    pub(crate) fn feed(
        &mut self,
        first: usize,
        start: (f64, f64),
        pos: &[f64],
        vals: &[f64],
        all_loaded: bool,
    ) {
        let (mut ps, mut pv) = start;
        let end = first + pos.len();
        let mut k = first;
        while k < end {
            let next = self
                .grid
                .edge_samples
                .get(self.cursor)
                .copied()
                .unwrap_or(usize::MAX);
            let m = next.min(end);
            if m > k {
                let (lo, hi) = (k - first, m - first);
                let (area, len) = if all_loaded {
                    loaded_stretch_sums((ps, pv), &pos[lo..hi], &vals[lo..hi])
                } else {
                    edge_free_sums((ps, pv), &pos[lo..hi], &vals[lo..hi])
                };
                self.integral += area;
                self.loaded_len += len;
                (ps, pv) = (pos[hi - 1], vals[hi - 1]);
            }
            if m == end {
                break;
            }
            let (sb, fb) = (pos[m - first], vals[m - first]);
            self.interval(ps, pv, sb, fb, pv > UNLOADED && fb > UNLOADED);
            while self
                .grid
                .edge_samples
                .get(self.cursor)
                .is_some_and(|&i| i <= m)
            {
                self.cursor += 1;
            }
            (ps, pv) = (sb, fb);
            k = m + 1;
        }
    }

    /// One interval from `sa` (value `fa`) to `sb` (value `fb`), with the
    /// window edges it holds; `loaded` when the wheel is loaded at both ends
    /// (the values are ignored otherwise).
    fn interval(&mut self, sa: f64, fa: f64, sb: f64, fb: f64, loaded: bool) {
        if sb >= self.next_edge {
            self.edges(sa, fa, sb, fb, loaded);
        }
        if loaded {
            self.integral += 0.5 * (fa + fb) * (sb - sa);
            self.loaded_len += sb - sa;
        }
    }

    /// Window edges inside `(sa, sb]`, in order.
    fn edges(&mut self, sa: f64, fa: f64, sb: f64, fb: f64, loaded: bool) {
        let ds = sb - sa;
        loop {
            let (start, end) = (
                self.grid.start_of(self.next_start),
                self.grid.end_of(self.next_end),
            );
            let e = start.min(end);
            if e > sb {
                break;
            }
            let x = e - sa;
            let (integral, len) = if loaded && ds > 0.0 {
                let slope = (fb - fa) / ds;
                (
                    self.integral + fa * x + 0.5 * slope * x * x,
                    self.loaded_len + x,
                )
            } else {
                (self.integral, self.loaded_len)
            };
            if end <= start {
                self.close(integral, len);
            } else {
                self.open.push_back((integral, len));
                self.next_start += 1;
            }
        }
        self.next_edge = self
            .grid
            .start_of(self.next_start)
            .min(self.grid.end_of(self.next_end));
    }

    fn close(&mut self, integral: f64, len: f64) {
        let k = self.next_end;
        self.next_end += 1;
        let (i0, l0) = self
            .open
            .pop_front()
            .expect("a window closes only after it opened");
        let length = self.grid.spec.length;
        let start = self.grid.start_of(k);
        let centre = start + 0.5 * length;
        let (value, partial) = window_value(integral - i0, len - l0, length);
        match value {
            WindowValue::Undefined { .. } => self.summary.undefined += 1,
            WindowValue::Defined { mean, .. } => {
                if self.summary.max.is_none_or(|m| mean > m.mean) {
                    self.summary.max = Some(WindowPeak {
                        mean,
                        start,
                        centre,
                        end: start + length,
                    });
                }
            }
        }
        self.summary.partial += usize::from(partial);
        if let Some(series) = &mut self.series {
            series.push(WindowMean {
                start,
                centre,
                value,
            });
        }
    }

    /// Closes the windows left open by rounding at the record's end (their
    /// end lies within the tolerance beyond the last sample).
    pub(crate) fn finish(mut self) -> (WindowSummary, Option<Vec<WindowMean>>) {
        let grid = self.grid;
        debug_assert!(self.next_end >= grid.n || grid.end_of(self.next_end) >= grid.s_last);
        while self.next_end < grid.n {
            self.close(self.integral, self.loaded_len);
        }
        (self.summary, self.series)
    }
}

/// Integral and loaded length of the intervals from `start` to `pos[0]` and
/// between consecutive samples, none of which holds a window edge. An
/// interval counts when both ends are loaded, i.e. when the sum of its end
/// values is above [`UNLOADED`] (`-inf`); everything is computed first and
/// chosen after, so the loop vectorises.
fn edge_free_sums(start: (f64, f64), pos: &[f64], vals: &[f64]) -> (f64, f64) {
    const LANES: usize = 4;
    #[inline(always)]
    fn part(sa: f64, fa: f64, sb: f64, fb: f64) -> (f64, f64) {
        let (sum, ds) = (fa + fb, sb - sa);
        let area = 0.5 * sum * ds;
        let ok = sum > UNLOADED;
        (if ok { area } else { 0.0 }, if ok { ds } else { 0.0 })
    }
    let (mut area, mut len) = part(start.0, start.1, pos[0], vals[0]);
    let n = pos.len() - 1;
    let (p0, p1, v0, v1) = (&pos[..n], &pos[1..], &vals[..n], &vals[1..]);
    let (mut al, mut ll) = ([0.0; LANES], [0.0; LANES]);
    let ((p0c, p0r), (p1c, p1r)) = (p0.as_chunks::<LANES>(), p1.as_chunks::<LANES>());
    let ((v0c, v0r), (v1c, v1r)) = (v0.as_chunks::<LANES>(), v1.as_chunks::<LANES>());
    for (((p0, p1), v0), v1) in p0c.iter().zip(p1c).zip(v0c).zip(v1c) {
        for l in 0..LANES {
            let (a, d) = part(p0[l], v0[l], p1[l], v1[l]);
            al[l] += a;
            ll[l] += d;
        }
    }
    for (((&sa, &sb), &fa), &fb) in p0r.iter().zip(p1r).zip(v0r).zip(v1r) {
        let (a, d) = part(sa, fa, sb, fb);
        area += a;
        len += d;
    }
    (area + al.iter().sum::<f64>(), len + ll.iter().sum::<f64>())
}

/// [`edge_free_sums`] for a stretch loaded throughout, regrouped by sample:
/// with `x_0 = start` and `x_1..x_L` the samples, the trapezoid sum
/// `1/2 sum_j (f_j + f_(j+1)) (s_(j+1) - s_j)` equals
/// `1/2 [f_0 (s_1 - s_0) + sum_(i=1)^(L-1) f_i (s_(i+1) - s_(i-1)) + f_L (s_L - s_(L-1))]`,
/// one product per sample, and the loaded length is `s_L - s_0`.
fn loaded_stretch_sums(start: (f64, f64), pos: &[f64], vals: &[f64]) -> (f64, f64) {
    const LANES: usize = 4;
    let n = pos.len();
    let (s0, f0) = start;
    if n == 1 {
        return (0.5 * (f0 + vals[0]) * (pos[0] - s0), pos[0] - s0);
    }
    let mut ends = f0 * (pos[0] - s0) + vals[n - 1] * (pos[n - 1] - pos[n - 2]);
    // Interior sample i (1-based above) is pos[i - 1] here: its neighbours
    // are pos[i - 2] (or s0 for the first) and pos[i].
    ends += vals[0] * (pos[1] - s0);
    let (mid, before, after) = (&vals[1..n - 1], &pos[..n - 2], &pos[2..]);
    let mut acc = [0.0; LANES];
    let ((mc, mr), (bc, br), (ac, ar)) = (
        mid.as_chunks::<LANES>(),
        before.as_chunks::<LANES>(),
        after.as_chunks::<LANES>(),
    );
    for ((m, b), a) in mc.iter().zip(bc).zip(ac) {
        for l in 0..LANES {
            acc[l] += m[l] * (a[l] - b[l]);
        }
    }
    let rest: f64 = mr
        .iter()
        .zip(br)
        .zip(ar)
        .map(|((m, b), a)| m * (a - b))
        .sum();
    (
        0.5 * (ends + rest + acc.iter().sum::<f64>()),
        pos[n - 1] - s0,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_regrouped_sum_equals_the_trapezoid_sum() {
        let pos: Vec<f64> = (1..40)
            .map(|i| i as f64 * 0.1 + (i % 3) as f64 * 0.01)
            .collect();
        let vals: Vec<f64> = (1..40)
            .map(|i| ((i * 37) % 11) as f64 * 0.1 - 0.3)
            .collect();
        for n in [1, 2, 3, 7, 39] {
            let start = (0.05, 0.4);
            let (a, l) = loaded_stretch_sums(start, &pos[..n], &vals[..n]);
            let (b, m) = edge_free_sums(start, &pos[..n], &vals[..n]);
            assert!(
                (a - b).abs() < 1e-12 && (l - m).abs() < 1e-12,
                "n = {n}: {a} {b} {l} {m}"
            );
        }
    }
}
