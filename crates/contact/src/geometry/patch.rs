//! The interpenetration region of one contact candidate of the direct
//! search: where its reference point lies and how wide it is.
//!
//! Along the wheel profile parameter `s` (m of arc) the vertical gap
//! `g(s) = z_wheel - z_rail` of a candidate dips below zero over one
//! connected interval around its deepest point `s_min`. Both quantities
//! below are integrals or level sets of the gap *function*, evaluated on it
//! directly (not on the 0.2 mm search samples), so they are continuous in
//! the wheelset pose. (They used to be sums over the samples that fell
//! inside the interpenetration; when a sample entered a patch a few
//! micrometres wide, the reference point jumped by up to half its distance
//! to the deepest point, 5e-8 m on the flank of the climb solver's pose,
//! and a Newton iteration on that point cycled across the jump: issue #11,
//! section 7.)
//!
//! * **Reference point**: the centroid of the interpenetration weighted by
//!   its square, `s_ref = ∫ g² s ds / ∫ g² ds` over the connected interval
//!   (the empirical choice that keeps the Manchester contact points
//!   within 0.5 mm of CONTACT's, `docs/validation.md`). For a gap that is
//!   quadratic about its minimum it is the minimum itself.
//! * **Equivalent lateral curvature**: the curvature of the parabola whose
//!   region has the same spread under the same weight. With `x` the arc from
//!   the reference point and the weight `(level - g)²` over the connected
//!   interval where `g < level`, a gap `g = g_min + k x²` has the variance
//!   `σ² = h²/7` (`h²` = `depth / k`, `depth = level - g_min`), so
//!   `B_eq = depth cos δ / (7 σ²)` (the normal gap `g cos δ`). For a gap that
//!   is quadratic across the patch this is Hertz's relative curvature `B`;
//!   for a conformal patch (a flat or concave gap between steeper flanks,
//!   `B <= 0` at the reference point) it is the curvature of the parabola
//!   of the same spread, from which an equivalent Hertzian ellipse follows
//!   ([`super::ContactPoint::normal_contact`]). The level is the rail
//!   (`level = 0`, the interpenetration itself) for a candidate penetrating
//!   by at least [`PROBE_DEPTH`], else `PROBE_DEPTH` above the smallest
//!   gap. The weight vanishes at the interval's ends, so `B_eq` follows the
//!   region continuously as it grows (not where a second lobe joins it
//!   through a hump sinking below the level: the region then takes in the
//!   whole lobe at once, as the search merges two candidates into one).
//!   Equivalent ellipses for non-Hertzian contacts are
//!   Piotrowski's idea (J. Piotrowski, "Calculation of equivalent Hertzian
//!   ellipses with an approximate non-Hertzian method for normal contact
//!   problem", 3rd Reutlingen/Berlin workshop "Mehrkörperdynamik in der
//!   Praxis", 1992; the interpenetration-region model behind it: Piotrowski
//!   and Kik, Vehicle System Dynamics 46(1-2), 2008); this moment form of the
//!   width is ours, checked against CONTACT in `docs/validation.md`.

use crate::roots::illinois;

/// Depth (m, vertical) below the level at which the spread of a candidate
/// that is apart from its rail, or penetrates it by less, is measured: a
/// candidate held apart from the rail (the dynamic model's contacts between
/// lookups) needs a patch law before it is loaded. Over the 1 um region a
/// Hertzian tread or flange gap is quadratic to a fraction of a per cent.
pub const PROBE_DEPTH: f64 = 1e-6;

/// Ends of a region are located to this (m of arc).
const END_TOLERANCE: f64 = 1e-10;

/// Four-point Gauss-Legendre rule on [-1, 1] (exact for polynomials of
/// degree 7: the squared depth of a quadratic gap times x²).
const GAUSS: [(f64, f64); 4] = [
    (-0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
    (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
];

/// What the search keeps of one interpenetration region.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Region {
    /// Squared-interpenetration centroid (m of arc).
    pub reference: f64,
    /// Equivalent lateral relative curvature `B_eq` (1/m).
    pub lateral_curvature: f64,
}

/// The gap function of one wheel at one pose, with the search samples
/// `samples[k] = gap(k step)`.
pub(crate) struct GapFunction<'a, F: Fn(f64) -> f64> {
    pub gap: F,
    pub samples: &'a [f64],
    pub step: f64,
}

impl<F: Fn(f64) -> f64> GapFunction<'_, F> {
    /// The region of an interpenetrating candidate around its deepest
    /// point `s_min` (vertical gap `g_min < 0`); `cos_delta` converts
    /// vertical gaps to normal ones there.
    pub fn region(&self, s_min: f64, g_min: f64, cos_delta: f64) -> Region {
        let (lo, hi) = self.level_interval(s_min, 0.0);
        let m = self.moments(lo, hi, s_min, 0.0);
        let lateral_curvature = if -g_min >= PROBE_DEPTH {
            m.curvature(-g_min, cos_delta)
        } else {
            self.equivalent_curvature(s_min, g_min, cos_delta)
        };
        Region {
            reference: s_min + m.mean(),
            lateral_curvature,
        }
    }

    /// `B_eq` (1/m) of a candidate apart from its rail or penetrating it by
    /// less than [`PROBE_DEPTH`] (smallest gap `g_min` at `s_min`), from the
    /// region [`PROBE_DEPTH`] above that gap.
    pub fn equivalent_curvature(&self, s_min: f64, g_min: f64, cos_delta: f64) -> f64 {
        let level = g_min + PROBE_DEPTH;
        let (lo, hi) = self.level_interval(s_min, level);
        self.moments(lo, hi, s_min, level)
            .curvature(PROBE_DEPTH, cos_delta)
    }

    /// The connected interval around `s_min` where `gap < level`
    /// (`gap(s_min) < level`), cut at the ends of the profile.
    fn level_interval(&self, s_min: f64, level: f64) -> (f64, f64) {
        let last = self.samples.len() - 1;
        let below = |k: usize| self.samples[k] < level;
        // Left: the first sample at or left of s_min that is not below.
        let start = ((s_min / self.step).floor() as usize).min(last);
        let mut k = start;
        let mut inside = s_min;
        while below(k) {
            inside = k as f64 * self.step;
            if k == 0 {
                break;
            }
            k -= 1;
        }
        let lo = if below(k) {
            0.0
        } else {
            self.crossing(level, inside, k as f64 * self.step)
        };
        let start = ((s_min / self.step).ceil() as usize).min(last);
        let mut k = start;
        let mut inside = s_min;
        while below(k) {
            inside = k as f64 * self.step;
            if k == last {
                break;
            }
            k += 1;
        }
        let hi = if below(k) {
            last as f64 * self.step
        } else {
            self.crossing(level, inside, k as f64 * self.step)
        };
        (lo.min(s_min), hi.max(s_min))
    }

    /// Where `gap = level` between `inside` (below) and `outside` (not
    /// below, possibly beside the rail: +inf).
    fn crossing(&self, level: f64, inside: f64, outside: f64) -> f64 {
        illinois(|s| (self.gap)(s) - level, inside, outside, END_TOLERANCE)
    }

    /// Moments of the weight `(level - g)²` over [lo, hi] in `x = s - s_min`:
    /// Gauss on the pieces between the samples inside, split at `s_min`.
    fn moments(&self, lo: f64, hi: f64, s_min: f64, level: f64) -> Moments {
        let mut cuts = vec![lo, s_min, hi];
        let mut k = (lo / self.step).floor() as usize + 1;
        while (k as f64) * self.step < hi {
            cuts.push(k as f64 * self.step);
            k += 1;
        }
        cuts.sort_by(f64::total_cmp);
        cuts.dedup();
        let mut m = Moments::default();
        for pair in cuts.windows(2) {
            let (mid, half) = (0.5 * (pair[0] + pair[1]), 0.5 * (pair[1] - pair[0]));
            for (u, weight) in GAUSS {
                let s = mid + half * u;
                let d = (level - (self.gap)(s)).max(0.0);
                let w = weight * half * d * d;
                let x = s - s_min;
                m.w += w;
                m.wx += w * x;
                m.wxx += w * x * x;
            }
        }
        m
    }
}

/// Zeroth, first and second moments of a region's weight.
#[derive(Debug, Default, Clone, Copy)]
struct Moments {
    w: f64,
    wx: f64,
    wxx: f64,
}

impl Moments {
    /// Mean of x (m), 0 for an empty region.
    fn mean(&self) -> f64 {
        if self.w > 0.0 { self.wx / self.w } else { 0.0 }
    }

    /// `depth cos δ / (7 σ²)` (1/m): the parabola of the same spread.
    fn curvature(&self, depth: f64, cos_delta: f64) -> f64 {
        let mean = self.mean();
        let variance = if self.w > 0.0 {
            (self.wxx / self.w - mean * mean).max(0.0)
        } else {
            0.0
        };
        depth * cos_delta / (7.0 * variance)
    }
}

/// The region of a contact-table candidate, whose gap is known at samples
/// `step` (m of arc) apart: the same integral and level set taken on the
/// piecewise cubic through the samples (each cell on the cubic through its
/// four nearest samples, continuous at the samples). `u_min` and `g_min`:
/// the minimum in sample units and its gap; the reference is returned in
/// sample units, the curvature in 1/m. For a candidate apart from its rail
/// the reference is `u_min`.
pub(crate) fn sampled_region(
    samples: &[f64],
    u_min: f64,
    g_min: f64,
    step: f64,
    cos_delta: f64,
) -> Region {
    let n = samples.len();
    if n < 4 {
        return Region {
            reference: u_min,
            lateral_curvature: f64::NAN,
        };
    }
    let cubic = |u: f64| {
        let j = (u.floor().max(0.0) as usize).clamp(1, n - 3);
        let x = u - j as f64;
        let [a, b, c, d] = [samples[j - 1], samples[j], samples[j + 1], samples[j + 2]];
        // Lagrange through x = -1, 0, 1, 2.
        -a * x * (x - 1.0) * (x - 2.0) / 6.0 + b * (x + 1.0) * (x - 1.0) * (x - 2.0) / 2.0
            - c * (x + 1.0) * x * (x - 2.0) / 2.0
            + d * (x + 1.0) * x * (x - 1.0) / 6.0
    };
    let f = GapFunction {
        gap: cubic,
        samples,
        step: 1.0,
    };
    let scale = 1.0 / (step * step);
    if g_min >= 0.0 {
        return Region {
            reference: u_min,
            lateral_curvature: f.equivalent_curvature(u_min, g_min, cos_delta) * scale,
        };
    }
    let r = f.region(u_min, g_min, cos_delta);
    Region {
        reference: r.reference,
        lateral_curvature: r.lateral_curvature * scale,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sampled<F: Fn(f64) -> f64>(gap: F, n: usize, step: f64) -> Vec<f64> {
        (0..n).map(|k| gap(k as f64 * step)).collect()
    }

    /// A quadratic gap: the centroid is its vertex and the equivalent
    /// curvature its own, whether or not a sample lies in the region.
    #[test]
    fn a_quadratic_gap_gives_its_vertex_and_curvature() {
        let step = 2e-4;
        for (s0, depth) in [(0.0101, 1e-8), (0.0102, 4e-11), (0.01013, 2e-5)] {
            let k = 2.5; // vertical gap curvature (1/m): g = k (s - s0)^2 - depth
            let gap = |s: f64| k * (s - s0) * (s - s0) - depth;
            let samples = sampled(gap, 101, step);
            let f = GapFunction {
                gap,
                samples: &samples,
                step,
            };
            let cos_delta = 0.9;
            let r = f.region(s0, -depth, cos_delta);
            assert!((r.reference - s0).abs() < 1e-12, "{r:?}");
            let b = r.lateral_curvature;
            assert!((b / (k * cos_delta) - 1.0).abs() < 1e-6, "{b}");
        }
    }

    /// The reference point moves continuously as a sample enters the
    /// region (the fault of the sampled centroid).
    #[test]
    fn the_reference_is_continuous_when_a_sample_enters() {
        let step = 2e-4;
        let k = 77.0;
        // An asymmetric gap (cubic term) with its minimum beside sample 50.
        let s0 = 50.0 * step + 3e-7;
        let mut previous: Option<f64> = None;
        for i in 0..200 {
            let depth = 1e-12 * 1.05f64.powi(i);
            let gap = |s: f64| {
                let d = s - s0;
                k * d * d + 2e3 * d * d * d - depth
            };
            let samples = sampled(gap, 101, step);
            let f = GapFunction {
                gap,
                samples: &samples,
                step,
            };
            let r = f.region(s0, -depth, 1.0);
            let width = (depth / k).sqrt();
            if let Some(p) = previous {
                // Moves by a small fraction of the region's width per step.
                assert!(
                    (r.reference - p).abs() < 0.05 * width,
                    "{i}: {p} -> {}",
                    r.reference
                );
            }
            previous = Some(r.reference);
        }
    }

    /// The table's version on samples agrees with the direct one.
    #[test]
    fn the_sampled_curvature_agrees_with_the_function() {
        let step = 2e-4;
        for (k, depth, s0) in [
            (2.5, 2e-5, 0.01011),
            (60.0, 4e-5, 0.01003),
            (60.0, 1e-9, 0.01),
        ] {
            let gap = |s: f64| k * (s - s0) * (s - s0) + 30.0 * (s - s0).powi(3) - depth;
            let samples = sampled(gap, 101, step);
            let direct = GapFunction {
                gap,
                samples: &samples,
                step,
            }
            .equivalent_curvature(s0, -depth, 1.0);
            let table = sampled_region(&samples, s0 / step, -depth, step, 1.0);
            let b = table.lateral_curvature;
            assert!((b / direct - 1.0).abs() < 0.02, "k {k}: {b} vs {direct}");
            let reference = GapFunction {
                gap,
                samples: &samples,
                step,
            }
            .region(s0, -depth, 1.0)
            .reference;
            assert!(
                (table.reference * step - reference).abs() < 1e-3 * step,
                "k {k}"
            );
        }
    }

    /// A flat-bottomed (conformal) gap between two steep flanks: the
    /// equivalent curvature is that of the parabola with the same spread of
    /// the squared interpenetration, here recomputed by a fine midpoint sum.
    #[test]
    fn a_conformal_gap_gets_the_parabola_of_its_spread() {
        let step = 2e-4;
        let (c, half_flat, k, depth) = (0.01, 3e-3, 50.0, 1e-5);
        let gap = |s: f64| {
            let d = ((s - c).abs() - half_flat).max(0.0);
            k * d * d - depth - 1e-3 * (s - c) * (s - c) // slightly concave floor
        };
        let samples = sampled(gap, 101, step);
        let f = GapFunction {
            gap,
            samples: &samples,
            step,
        };
        let r = f.region(c, gap(c), 1.0);
        assert!((r.reference - c).abs() < 1e-9, "symmetric: {}", r.reference);
        let (mut w, mut wxx) = (0.0, 0.0);
        let n = 200_000;
        for i in 0..n {
            let s = (i as f64 + 0.5) / n as f64 * 0.02;
            let d = (-gap(s)).max(0.0);
            w += d * d;
            wxx += d * d * (s - c) * (s - c);
        }
        let g_min = gap(c) - 1e-3 * half_flat * half_flat; // the floor's lowest point, at its ends
        let want = -g_min / (7.0 * wxx / w);
        assert!(
            (r.lateral_curvature / want - 1.0).abs() < 1e-3,
            "{} vs {want}",
            r.lateral_curvature
        );
        assert!(r.lateral_curvature > 0.0);
    }

    /// A quartic-floored gap (flatter than a parabola): as the penetration
    /// grows the equivalent curvature changes smoothly and stays below the
    /// curvature at the bottom's rim, as the region's spread says.
    #[test]
    fn the_equivalent_curvature_follows_a_growing_region_smoothly() {
        let step = 2e-4;
        let c = 0.01;
        let mut previous: Option<f64> = None;
        for i in 0..=300 {
            let depth = 1e-6 * 1.02f64.powi(i);
            let gap = |s: f64| ((s - c) / 2e-3).powi(4) * 1e-5 - depth;
            let samples = sampled(gap, 101, step);
            let f = GapFunction {
                gap,
                samples: &samples,
                step,
            };
            let b = f.region(c, -depth, 1.0).lateral_curvature;
            // For g = K x^4 - d, with h = (d / K)^(1/4) and u = x / h, the
            // weight d^2 (1 - u^4)^2 gives E[x^2] = h^2 (1/3 - 2/7 + 1/11) /
            // (1 - 2/5 + 1/9), and B = d / (7 E[x^2]).
            let h = (depth / 1e-5).powf(0.25) * 2e-3;
            let ex2 = h * h * (1.0 / 3.0 - 2.0 / 7.0 + 1.0 / 11.0) / (1.0 - 2.0 / 5.0 + 1.0 / 9.0);
            let want = depth / (7.0 * ex2);
            assert!(
                (b / want - 1.0).abs() < 1e-3,
                "depth {depth}: {b} vs {want}"
            );
            if let Some(p) = previous {
                assert!((b / p - 1.0).abs() < 0.03, "depth {depth}: {p} -> {b}");
            }
            previous = Some(b);
        }
    }
}
