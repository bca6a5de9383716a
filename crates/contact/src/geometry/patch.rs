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
//! * **Equivalent lateral curvature**: Piotrowski and Kik (Vehicle System
//!   Dynamics 46(1-2), 2008, "A simplified model of wheel/rail contact
//!   mechanics for non-Hertzian problems and its application in rail vehicle
//!   dynamic simulations") take the contact area as the interpenetration of
//!   the undeformed profiles at a reduced, *virtual* penetration `ε δ`
//!   (`ε` = [`VIRTUAL_PENETRATION`] = 0.55) rather than at the penetration
//!   `δ`. Its lateral half-width `w` defines the curvature of the parabola
//!   that has the same virtual region, `B_eq = ε δ / w²` (the gap measured
//!   along the normal). For a gap that is quadratic across the patch,
//!   `B_eq` is the relative curvature `B` of Hertz's theory whatever `ε`;
//!   for a conformal patch (a flat or concave gap between steeper flanks,
//!   `B <= 0` at the reference point) it is the curvature of the parabola
//!   that the flanks bound, from which an equivalent Hertzian ellipse
//!   follows ([`super::ContactPoint::normal_contact`]).

use crate::roots::illinois;

/// Ratio of the virtual penetration to the penetration, Piotrowski & Kik
/// (2008): their contact area is the interpenetration region at `ε δ`.
pub const VIRTUAL_PENETRATION: f64 = 0.55;

/// Depth (m, vertical) below its minimum at which the width of a candidate
/// that is apart from its rail, or penetrates it by less, is measured: a
/// candidate held apart from the rail (the dynamic model's contacts between
/// lookups) needs a patch law before it is loaded. At 1 um a Hertzian
/// tread or flange gap is quadratic over its region to a fraction of a per
/// cent.
pub const PROBE_DEPTH: f64 = 1e-6;

/// Ends of a region are located to this (m of arc).
const END_TOLERANCE: f64 = 1e-12;

/// Three-point Gauss-Legendre rule on [-1, 1] (exact for polynomials of
/// degree 5: the squared gap of a quadratic gap and its first moment).
const GAUSS: [(f64, f64); 3] = [
    (-0.774_596_669_241_483_4, 5.0 / 9.0),
    (0.0, 8.0 / 9.0),
    (0.774_596_669_241_483_4, 5.0 / 9.0),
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
        Region {
            reference: self.centroid(lo, hi, s_min),
            lateral_curvature: self.equivalent_curvature(s_min, g_min, cos_delta),
        }
    }

    /// `B_eq = ε d cos δ / w²` (1/m) of the candidate whose gap is smallest,
    /// `g_min`, at `s_min`: `w` the half-width of the interval where the gap
    /// lies less than `ε d` above `g_min`, `d` its penetration or
    /// [`PROBE_DEPTH`], whichever is larger.
    pub fn equivalent_curvature(&self, s_min: f64, g_min: f64, cos_delta: f64) -> f64 {
        let depth = (-g_min).max(PROBE_DEPTH);
        let rise = VIRTUAL_PENETRATION * depth;
        let (a, b) = self.level_interval(s_min, g_min + rise);
        let half = 0.5 * (b - a);
        rise * cos_delta / (half * half)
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

    /// `∫ g² s ds / ∫ g² ds` over [lo, hi]: Gauss on the pieces between the
    /// samples inside, split at `s_min` too.
    fn centroid(&self, lo: f64, hi: f64, s_min: f64) -> f64 {
        let mut cuts = vec![lo, s_min, hi];
        let first = (lo / self.step).floor() as usize + 1;
        let mut k = first;
        while (k as f64) * self.step < hi {
            cuts.push(k as f64 * self.step);
            k += 1;
        }
        cuts.sort_by(f64::total_cmp);
        cuts.dedup();
        let (mut w, mut ws) = (0.0, 0.0);
        for pair in cuts.windows(2) {
            let (a, b) = (pair[0], pair[1]);
            let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
            for (x, weight) in GAUSS {
                let s = mid + half * x;
                let g = (self.gap)(s).min(0.0);
                let v = weight * half * g * g;
                w += v;
                ws += v * s;
            }
        }
        if w > 0.0 { ws / w } else { s_min }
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
    /// equivalent curvature is that of the parabola through the virtual
    /// region's ends.
    #[test]
    fn a_conformal_gap_gets_the_curvature_of_its_flanks() {
        let step = 2e-4;
        let (c, half_flat, k) = (0.01, 3e-3, 50.0);
        let gap = |s: f64| {
            let d = ((s - c).abs() - half_flat).max(0.0);
            k * d * d - 1e-5 - 1e-3 * (s - c) * (s - c) // slightly concave floor
        };
        let samples = sampled(gap, 101, step);
        let f = GapFunction {
            gap,
            samples: &samples,
            step,
        };
        let r = f.region(c, gap(c), 1.0);
        // Virtual level: gap < -0.45e-5; by symmetry the centroid is c.
        assert!((r.reference - c).abs() < 1e-9);
        let level = (1.0 - VIRTUAL_PENETRATION) * gap(c);
        let (a, b) = f.level_interval(c, level);
        assert!((gap(a) - level).abs() < 1e-15 && (gap(b) - level).abs() < 1e-15);
        let half = 0.5 * (b - a);
        let want = VIRTUAL_PENETRATION * 1e-5 / (half * half);
        assert!((r.lateral_curvature / want - 1.0).abs() < 1e-12);
        assert!(half > half_flat, "the flat part lies inside the region");
    }
}
