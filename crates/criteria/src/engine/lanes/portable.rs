//! The portable reductions: written so that the compiler vectorises them,
//! with independent accumulators in a few lanes, branch-free bodies, one
//! simple operation per loop.

use rayon::prelude::*;

const LANES: usize = 4;

/// Samples per task of the parallel scans over whole channels (2 MiB: the
/// second look at a chunk comes from cache).
const PAR_CHUNK: usize = 1 << 18;

/// Folds `v` in lanes with `step(acc, x)`, then the lanes and the remainder
/// with `join`.
#[inline(always)]
fn fold_lanes(
    v: &[f64],
    init: f64,
    step: impl Fn(f64, f64) -> f64,
    join: impl Fn(f64, f64) -> f64,
) -> f64 {
    let mut acc = [init; LANES];
    let (chunks, rest) = v.as_chunks::<LANES>();
    for c in chunks {
        for l in 0..LANES {
            acc[l] = step(acc[l], c[l]);
        }
    }
    let lanes = acc.into_iter().fold(init, &join);
    rest.iter().fold(lanes, |a, &x| step(a, x))
}

/// Whether every value is finite: `x * 0` is 0 for finite `x` and NaN for
/// infinities and NaN, so a single NaN test on the lane sums decides.
pub(crate) fn all_finite(v: &[f64]) -> bool {
    !fold_lanes(v, 0.0, |a, x| a + x * 0.0, |a, b| a + b).is_nan()
}

/// The smallest difference between consecutive values (`+inf` for fewer than
/// two): `> 0` means strictly increasing, `>= 0` non-decreasing. NaN
/// differences are skipped, so check finiteness first.
pub(crate) fn min_step(v: &[f64]) -> f64 {
    if v.len() < 2 {
        return f64::INFINITY;
    }
    let (a, b) = (&v[..v.len() - 1], &v[1..]);
    let mut acc = [f64::INFINITY; LANES];
    let ((ac, ar), (bc, br)) = (a.as_chunks::<LANES>(), b.as_chunks::<LANES>());
    for (x, y) in ac.iter().zip(bc) {
        for l in 0..LANES {
            let d = y[l] - x[l];
            acc[l] = if d < acc[l] { d } else { acc[l] };
        }
    }
    ar.iter()
        .zip(br)
        .map(|(x, y)| y - x)
        .fold(min_of(acc), f64::min)
}

/// `out = y / q` element by element; false if any input is not finite
/// (`x * 0` is NaN exactly for infinities and NaN).
pub(crate) fn divide_checked(y: &[f64], q: &[f64], out: &mut [f64]) -> bool {
    let n = out.len();
    let (y, q) = (&y[..n], &q[..n]);
    let mut fin = [0.0; LANES];
    let ((yc, yr), (qc, qr)) = (y.as_chunks::<LANES>(), q.as_chunks::<LANES>());
    let (oc, or) = out.as_chunks_mut::<LANES>();
    for ((yc, qc), oc) in yc.iter().zip(qc).zip(oc) {
        for l in 0..LANES {
            fin[l] += yc[l] * 0.0 + qc[l] * 0.0;
            oc[l] = yc[l] / qc[l];
        }
    }
    let mut rest = 0.0;
    for ((y, q), o) in yr.iter().zip(qr).zip(or) {
        rest += y * 0.0 + q * 0.0;
        *o = y / q;
    }
    !(fin.iter().sum::<f64>() + rest).is_nan()
}

// The lane accumulators go by value: taking their address would keep them
// in memory and stop the loops vectorising.
#[inline(always)]
fn max_of(v: [f64; LANES]) -> f64 {
    v.into_iter()
        .fold(f64::NEG_INFINITY, |a, b| if b > a { b } else { a })
}

#[inline(always)]
fn min_of(v: [f64; LANES]) -> f64 {
    v.into_iter()
        .fold(f64::INFINITY, |a, b| if b < a { b } else { a })
}

/// Replaces `r` by `unloaded` where `q <= eps`; returns the largest `r`
/// after that, the smallest `q`, and how many were replaced.
pub(crate) fn mask_unloaded(
    r: &mut [f64],
    q: &[f64],
    eps: f64,
    unloaded: f64,
) -> (f64, f64, usize) {
    let q = &q[..r.len()];
    let (mut mx, mut mn, mut cnt) = (
        [f64::NEG_INFINITY; LANES],
        [f64::INFINITY; LANES],
        [0.0; LANES],
    );
    let (qc, qr) = q.as_chunks::<LANES>();
    let (rc, rr) = r.as_chunks_mut::<LANES>();
    for (rc, qc) in rc.iter_mut().zip(qc) {
        for l in 0..LANES {
            // Load before choosing: a load inside the choice becomes a branch.
            let cur = rc[l];
            let loaded = qc[l] > eps;
            let v = if loaded { cur } else { unloaded };
            rc[l] = v;
            mx[l] = if v > mx[l] { v } else { mx[l] };
            mn[l] = if qc[l] < mn[l] { qc[l] } else { mn[l] };
            cnt[l] += if loaded { 0.0 } else { 1.0 };
        }
    }
    let (mut top, mut low, mut rest) = (max_of(mx), min_of(mn), 0usize);
    for (r, &q) in rr.iter_mut().zip(qr) {
        if q <= eps {
            *r = unloaded;
            rest += 1;
        }
        top = top.max(*r);
        low = low.min(q);
    }
    (top, low, cnt.iter().sum::<f64>() as usize + rest)
}

/// `out = |l| + |r|` where neither is `-inf` (the kernel's unloaded mark),
/// else `-inf`; returns the largest sum and how many samples had an unloaded
/// side. With `-inf` on a side the sum of absolute values is `+inf`, so one
/// comparison after the (unconditional) sum decides, and the loop vectorises.
pub(crate) fn abs_sums_portable(l: &[f64], r: &[f64], out: &mut [f64]) -> (f64, usize) {
    const UNLOADED: f64 = f64::NEG_INFINITY;
    let n = out.len();
    let (l, r) = (&l[..n], &r[..n]);
    let (mut mx, mut cnt) = ([UNLOADED; LANES], [0.0; LANES]);
    let ((lc, lr), (rc, rr)) = (l.as_chunks::<LANES>(), r.as_chunks::<LANES>());
    let (oc, or) = out.as_chunks_mut::<LANES>();
    for ((lc, rc), oc) in lc.iter().zip(rc).zip(oc) {
        for k in 0..LANES {
            let sum = lc[k].abs() + rc[k].abs();
            let both = sum < f64::INFINITY;
            let v = if both { sum } else { UNLOADED };
            oc[k] = v;
            mx[k] = if v > mx[k] { v } else { mx[k] };
            cnt[k] += if both { 0.0 } else { 1.0 };
        }
    }
    let (mut top, mut rest) = (max_of(mx), 0usize);
    for ((&l, &r), o) in lr.iter().zip(rr).zip(or) {
        let sum = l.abs() + r.abs();
        if sum < f64::INFINITY {
            *o = sum;
            top = top.max(sum);
        } else {
            *o = UNLOADED;
            rest += 1;
        }
    }
    (top, cnt.iter().sum::<f64>() as usize + rest)
}

/// The smallest and the largest value (`+inf`, `-inf` for an empty slice).
#[inline]
pub(crate) fn extremes(v: &[f64]) -> (f64, f64) {
    let (mut lo, mut hi) = ([f64::INFINITY; LANES], [f64::NEG_INFINITY; LANES]);
    let (vc, vr) = v.as_chunks::<LANES>();
    for c in vc {
        for l in 0..LANES {
            lo[l] = if c[l] < lo[l] { c[l] } else { lo[l] };
            hi[l] = if c[l] > hi[l] { c[l] } else { hi[l] };
        }
    }
    vr.iter()
        .fold((min_of(lo), max_of(hi)), |(a, b), &x| (a.min(x), b.max(x)))
}

/// `out = a + b` (or `a - b` with `negate`), and the smallest and largest
/// result: the numerator of a two-term derived channel and its
/// [`extremes`] in one pass, the same operations and lane order as the sum
/// and [`extremes`] done one after the other.
#[inline(always)]
pub(crate) fn sum2_extremes(a: &[f64], b: &[f64], negate: bool, out: &mut [f64]) -> (f64, f64) {
    if negate {
        zip_extremes(a, b, out, |x, y| x - y)
    } else {
        zip_extremes(a, b, out, |x, y| x + y)
    }
}

/// `out = x` and its [`extremes`], in one pass.
#[inline(always)]
pub(crate) fn copy_extremes(x: &[f64], out: &mut [f64]) -> (f64, f64) {
    zip_extremes(x, x, out, |x, _| x)
}

/// `out = offset + c x` and its [`extremes`], in one pass.
#[inline(always)]
pub(crate) fn affine_extremes(x: &[f64], offset: f64, c: f64, out: &mut [f64]) -> (f64, f64) {
    zip_extremes(x, x, out, |x, _| offset + c * x)
}

/// [`masked_ratio`] of `(a1 + a2) / (b1 + b2)`, writing the sums to `num`
/// and `den` as well, in one pass (the truck-side L/V of a two-axle bogie).
#[inline(always)]
pub(crate) fn masked_ratio_of_sums(
    (a1, a2): (&[f64], &[f64]),
    (b1, b2): (&[f64], &[f64]),
    eps: f64,
    num: &mut [f64],
    den: &mut [f64],
    out: &mut [f64],
) -> (f64, f64, usize) {
    const UNLOADED: f64 = f64::NEG_INFINITY;
    let n = out.len();
    let (a1, a2, b1, b2) = (&a1[..n], &a2[..n], &b1[..n], &b2[..n]);
    let (num, den) = (&mut num[..n], &mut den[..n]);
    let (mut lo, mut hi, mut cnt) = ([f64::INFINITY; LANES], [UNLOADED; LANES], [0.0; LANES]);
    let whole = n / LANES * LANES;
    for i0 in (0..whole).step_by(LANES) {
        let (a1c, a2c): (&[f64; LANES], &[f64; LANES]) = (
            a1[i0..i0 + LANES].try_into().expect("a chunk"),
            a2[i0..i0 + LANES].try_into().expect("a chunk"),
        );
        let (b1c, b2c): (&[f64; LANES], &[f64; LANES]) = (
            b1[i0..i0 + LANES].try_into().expect("a chunk"),
            b2[i0..i0 + LANES].try_into().expect("a chunk"),
        );
        for l in 0..LANES {
            let (nv, dv) = (a1c[l] + a2c[l], b1c[l] + b2c[l]);
            num[i0 + l] = nv;
            den[i0 + l] = dv;
            let r = nv / dv;
            let loaded = dv > eps;
            let v = if loaded { r } else { UNLOADED };
            let w = if loaded { r } else { f64::INFINITY };
            out[i0 + l] = v;
            hi[l] = if v > hi[l] { v } else { hi[l] };
            lo[l] = if w < lo[l] { w } else { lo[l] };
            cnt[l] += if loaded { 0.0 } else { 1.0 };
        }
    }
    let (mut low, mut top, mut rest) = (min_of(lo), max_of(hi), 0usize);
    for i in whole..n {
        let (nv, dv) = (a1[i] + a2[i], b1[i] + b2[i]);
        num[i] = nv;
        den[i] = dv;
        if dv > eps {
            out[i] = nv / dv;
            low = low.min(out[i]);
            top = top.max(out[i]);
        } else {
            out[i] = UNLOADED;
            rest += 1;
        }
    }
    (low, top, cnt.iter().sum::<f64>() as usize + rest)
}

/// `out = f(a, b)` element by element and the extremes of `out`, lane by
/// lane as [`extremes`]; chunked, so that the loop has no bounds checks and
/// vectorises.
#[inline(always)]
fn zip_extremes(a: &[f64], b: &[f64], out: &mut [f64], f: impl Fn(f64, f64) -> f64) -> (f64, f64) {
    let n = out.len();
    let (a, b) = (&a[..n], &b[..n]);
    let (mut lo, mut hi) = ([f64::INFINITY; LANES], [f64::NEG_INFINITY; LANES]);
    let ((ac, ar), (bc, br)) = (a.as_chunks::<LANES>(), b.as_chunks::<LANES>());
    let (oc, or) = out.as_chunks_mut::<LANES>();
    for ((ac, bc), oc) in ac.iter().zip(bc).zip(oc) {
        for l in 0..LANES {
            let v = f(ac[l], bc[l]);
            oc[l] = v;
            lo[l] = if v < lo[l] { v } else { lo[l] };
            hi[l] = if v > hi[l] { v } else { hi[l] };
        }
    }
    let (mut low, mut top) = (min_of(lo), max_of(hi));
    for ((&x, &y), o) in ar.iter().zip(br).zip(or) {
        *o = f(x, y);
        low = low.min(*o);
        top = top.max(*o);
    }
    (low, top)
}

/// `out = num / den` where `den > eps`, else `-inf` (the unloaded mark);
/// returns the smallest and largest loaded value and how many samples were
/// unloaded. Branch-free, so that the loop vectorises.
#[inline]
pub(crate) fn masked_ratio(
    num: &[f64],
    den: &[f64],
    eps: f64,
    out: &mut [f64],
) -> (f64, f64, usize) {
    const UNLOADED: f64 = f64::NEG_INFINITY;
    let n = out.len();
    let (num, den) = (&num[..n], &den[..n]);
    let (mut lo, mut hi, mut cnt) = ([f64::INFINITY; LANES], [UNLOADED; LANES], [0.0; LANES]);
    let ((nc, nr), (dc, dr)) = (num.as_chunks::<LANES>(), den.as_chunks::<LANES>());
    let (oc, or) = out.as_chunks_mut::<LANES>();
    for ((nc, dc), oc) in nc.iter().zip(dc).zip(oc) {
        for l in 0..LANES {
            let r = nc[l] / dc[l];
            let loaded = dc[l] > eps;
            let v = if loaded { r } else { UNLOADED };
            let w = if loaded { r } else { f64::INFINITY };
            oc[l] = v;
            hi[l] = if v > hi[l] { v } else { hi[l] };
            lo[l] = if w < lo[l] { w } else { lo[l] };
            cnt[l] += if loaded { 0.0 } else { 1.0 };
        }
    }
    let (mut low, mut top, mut rest) = (min_of(lo), max_of(hi), 0usize);
    for ((&n, &d), o) in nr.iter().zip(dr).zip(or) {
        if d > eps {
            *o = n / d;
            low = low.min(*o);
            top = top.max(*o);
        } else {
            *o = UNLOADED;
            rest += 1;
        }
    }
    (low, top, cnt.iter().sum::<f64>() as usize + rest)
}

/// `(all finite, smallest step between consecutive values)` of a whole
/// channel, chunks in parallel.
pub(crate) fn finite_and_min_step(v: &[f64]) -> (bool, f64) {
    (0..v.len().div_ceil(PAR_CHUNK))
        .into_par_iter()
        .map(|c| {
            let (a, b) = (c * PAR_CHUNK, ((c + 1) * PAR_CHUNK).min(v.len()));
            (all_finite(&v[a..b]), min_step(&v[a.saturating_sub(1)..b]))
        })
        .reduce(|| (true, f64::INFINITY), |x, y| (x.0 && y.0, x.1.min(y.1)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reductions_agree_with_plain_iterators() {
        let v: Vec<f64> = (0..37).map(|i| ((i * 7919) % 101) as f64 - 50.0).collect();
        let steps = v
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min);
        assert_eq!(min_step(&v), steps);
        assert!(all_finite(&v));
        let mut bad = v.clone();
        bad[33] = f64::INFINITY;
        assert!(!all_finite(&bad));
        bad[33] = f64::NAN;
        assert!(!all_finite(&bad));
    }

    /// The one-pass numerators of derived channels give the numbers of the
    /// passes they fuse, bit for bit, also where the denominator is unloaded.
    #[test]
    fn fused_numerators_equal_the_separate_passes() {
        for n in [1, 3, 4, 5, 1023, 1024] {
            let a: Vec<f64> = (0..n)
                .map(|i| ((i * 7919) % 211) as f64 * 0.37 - 40.0)
                .collect();
            let b: Vec<f64> = (0..n)
                .map(|i| ((i * 104729) % 97) as f64 * 1.1 - 50.0)
                .collect();
            let q1: Vec<f64> = (0..n)
                .map(|i| {
                    if i % 9 == 4 {
                        0.0
                    } else {
                        30.0 + (i % 7) as f64
                    }
                })
                .collect();
            let q2: Vec<f64> = (0..n)
                .map(|i| {
                    if i % 9 == 4 {
                        0.5
                    } else {
                        20.0 + (i % 5) as f64
                    }
                })
                .collect();
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            let mut out = vec![0.0; n];
            for negate in [false, true] {
                let want: Vec<f64> = a
                    .iter()
                    .zip(&b)
                    .map(|(x, y)| if negate { x - y } else { x + y })
                    .collect();
                let ext = sum2_extremes(&a, &b, negate, &mut out);
                assert_eq!((bits(&out), ext), (bits(&want), extremes(&want)), "n = {n}");
            }
            let want: Vec<f64> = a.iter().map(|x| 7.5 + -1.0 * x).collect();
            let ext = affine_extremes(&a, 7.5, -1.0, &mut out);
            assert_eq!((bits(&out), ext), (bits(&want), extremes(&want)));
            let ext = copy_extremes(&a, &mut out);
            assert_eq!((bits(&out), ext), (bits(&a), extremes(&a)));
            let num: Vec<f64> = a.iter().zip(&b).map(|(x, y)| x + y).collect();
            let den: Vec<f64> = q1.iter().zip(&q2).map(|(x, y)| x + y).collect();
            let mut want = vec![0.0; n];
            let r = masked_ratio(&num, &den, 1.0, &mut want);
            let (mut fnum, mut fden) = (vec![0.0; n], vec![0.0; n]);
            let f = masked_ratio_of_sums((&a, &b), (&q1, &q2), 1.0, &mut fnum, &mut fden, &mut out);
            assert_eq!(f, r, "n = {n}");
            assert_eq!(
                (bits(&fnum), bits(&fden), bits(&out)),
                (bits(&num), bits(&den), bits(&want))
            );
        }
    }

    #[test]
    fn masked_ratios_and_sums() {
        let y: Vec<f64> = (0..11).map(|i| i as f64).collect();
        let q: Vec<f64> = (0..11)
            .map(|i| if i % 4 == 1 { 0.5 } else { 2.0 })
            .collect();
        let mut r = vec![0.0; 11];
        assert!(divide_checked(&y, &q, &mut r));
        let (mx, mn, cnt) = mask_unloaded(&mut r, &q, 1.0, f64::NEG_INFINITY);
        // Unloaded: samples 1, 5, 9. Largest loaded ratio: 10 / 2.
        assert_eq!((mx, mn, cnt), (5.0, 0.5, 3));
        assert_eq!(r[5], f64::NEG_INFINITY);
        let mut out = vec![0.0; 11];
        let neg: Vec<f64> = r
            .iter()
            .map(|x| if x.is_finite() { -x } else { *x })
            .collect();
        let (smax, either) = abs_sums_portable(&r, &neg, &mut out);
        assert_eq!((smax, either), (10.0, 3));
        let mut bad_y = y.clone();
        bad_y[10] = f64::NAN;
        assert!(!divide_checked(&bad_y, &q, &mut r));
    }
}
