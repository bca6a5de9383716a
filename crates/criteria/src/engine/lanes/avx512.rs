//! The kernel's per-block passes (`portable.rs`) fused and written for
//! AVX-512, where the processor has it.
//!
//! # Why
//! The portable loops are compiled for the baseline x86-64 (two doubles per
//! instruction), and the masked maximum of [`lanes::mask_unloaded`] does not
//! vectorise well there. Here the ratio, its finiteness check, the unloaded
//! mask, the maximum, the smallest Q and the unloaded count are one pass of
//! eight lanes with mask registers.
//!
//! # Same numbers
//! Each sample's value is the same IEEE division as in the portable path,
//! and `max`/`min` over values that are never NaN do not depend on the order
//! of the lanes; the unit tests compare both paths on blocks with unloaded,
//! infinite and NaN samples.
//!
//! [`lanes::mask_unloaded`]: super::portable::mask_unloaded

use std::arch::x86_64::*;

/// `out = y / q`, replaced by `unloaded` where `q <= eps`, as
/// [`super::portable::divide_checked`] then [`super::portable::mask_unloaded`]:
/// the largest value after masking, the smallest Q and the unloaded count;
/// `None` if any input is not finite (`x * 0` is NaN exactly for infinities
/// and NaN).
#[target_feature(enable = "avx512f")]
pub(crate) fn ratios(
    y: &[f64],
    q: &[f64],
    eps: f64,
    unloaded: f64,
    out: &mut [f64],
) -> Option<(f64, f64, usize)> {
    let n = out.len();
    let (y, q) = (&y[..n], &q[..n]);
    let zero = _mm512_setzero_pd();
    let (epsv, unl) = (_mm512_set1_pd(eps), _mm512_set1_pd(unloaded));
    let (mut fin_y, mut fin_q) = (zero, zero);
    let mut mx = _mm512_set1_pd(f64::NEG_INFINITY);
    let mut mn = _mm512_set1_pd(f64::INFINITY);
    let mut count = 0u32;
    let whole = n / 8 * 8;
    for i in (0..whole).step_by(8) {
        // SAFETY: i + 8 <= n, the length of `y`, `q` and `out`.
        let (yv, qv) = unsafe {
            (
                _mm512_loadu_pd(y.as_ptr().add(i)),
                _mm512_loadu_pd(q.as_ptr().add(i)),
            )
        };
        fin_y = _mm512_add_pd(fin_y, _mm512_mul_pd(yv, zero));
        fin_q = _mm512_add_pd(fin_q, _mm512_mul_pd(qv, zero));
        let loaded = _mm512_cmp_pd_mask::<_CMP_GT_OQ>(qv, epsv);
        let v = _mm512_mask_blend_pd(loaded, unl, _mm512_div_pd(yv, qv));
        // SAFETY: as above.
        unsafe { _mm512_storeu_pd(out.as_mut_ptr().add(i), v) };
        // `max_pd(v, mx)` is `if v > mx { v } else { mx }`, as in portable.rs.
        mx = _mm512_max_pd(v, mx);
        mn = _mm512_min_pd(qv, mn);
        count += (!loaded).count_ones();
    }
    let fin = _mm512_reduce_add_pd(_mm512_add_pd(fin_y, fin_q));
    let (mut top, mut low) = (_mm512_reduce_max_pd(mx), _mm512_reduce_min_pd(mn));
    let mut rest = 0.0;
    for i in whole..n {
        rest += y[i] * 0.0 + q[i] * 0.0;
        let v = if q[i] > eps {
            y[i] / q[i]
        } else {
            count += 1;
            unloaded
        };
        out[i] = v;
        top = if v > top { v } else { top };
        low = if q[i] < low { q[i] } else { low };
    }
    (!(fin + rest).is_nan()).then_some((top, low, count as usize))
}

/// `out = |l| + |r|` where neither is `-inf`, else `-inf`, as
/// [`super::portable::abs_sums_portable`]: the largest sum and the count of samples
/// with an unloaded side.
#[target_feature(enable = "avx512f")]
pub(crate) fn abs_sums(l: &[f64], r: &[f64], out: &mut [f64]) -> (f64, usize) {
    const UNLOADED: f64 = f64::NEG_INFINITY;
    let n = out.len();
    let (l, r) = (&l[..n], &r[..n]);
    let (inf, unl) = (_mm512_set1_pd(f64::INFINITY), _mm512_set1_pd(UNLOADED));
    let mut mx = unl;
    let mut count = 0u32;
    let whole = n / 8 * 8;
    for i in (0..whole).step_by(8) {
        // SAFETY: i + 8 <= n, the length of `l`, `r` and `out`.
        let (lv, rv) = unsafe {
            (
                _mm512_loadu_pd(l.as_ptr().add(i)),
                _mm512_loadu_pd(r.as_ptr().add(i)),
            )
        };
        let sum = _mm512_add_pd(_mm512_abs_pd(lv), _mm512_abs_pd(rv));
        let both = _mm512_cmp_pd_mask::<_CMP_LT_OQ>(sum, inf);
        let v = _mm512_mask_blend_pd(both, unl, sum);
        // SAFETY: as above.
        unsafe { _mm512_storeu_pd(out.as_mut_ptr().add(i), v) };
        mx = _mm512_max_pd(v, mx);
        count += (!both).count_ones();
    }
    let mut top = _mm512_reduce_max_pd(mx);
    for i in whole..n {
        let sum = l[i].abs() + r[i].abs();
        if sum < f64::INFINITY {
            out[i] = sum;
            top = top.max(sum);
        } else {
            out[i] = UNLOADED;
            count += 1;
        }
    }
    (top, count as usize)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::lanes::portable as lanes;

    fn block(n: usize) -> (Vec<f64>, Vec<f64>) {
        let y: Vec<f64> = (0..n).map(|i| ((i * 7919) % 211) as f64 - 100.0).collect();
        let q: Vec<f64> = (0..n)
            .map(|i| match i % 13 {
                3 => 0.0,
                7 => -5.0,
                11 => 0.4,
                _ => 50.0 + (i % 17) as f64,
            })
            .collect();
        (y, q)
    }

    #[test]
    fn fused_ratios_equal_the_portable_passes() {
        if !std::arch::is_x86_feature_detected!("avx512f") {
            eprintln!("no AVX-512F on this processor: nothing to compare");
            return;
        }
        for n in [1, 7, 8, 9, 64, 1023, 1024] {
            let (y, q) = block(n);
            let (mut want, mut got) = (vec![0.0; n], vec![0.0; n]);
            assert!(lanes::divide_checked(&y, &q, &mut want));
            let masked = lanes::mask_unloaded(&mut want, &q, 0.5, f64::NEG_INFINITY);
            // SAFETY: AVX-512F detected above.
            let r = unsafe { ratios(&y, &q, 0.5, f64::NEG_INFINITY, &mut got) }.unwrap();
            assert_eq!(r, masked, "n = {n}");
            assert!(
                want.iter()
                    .zip(&got)
                    .all(|(a, b)| a.to_bits() == b.to_bits())
            );
            let (mut sw, mut sg) = (vec![0.0; n], vec![0.0; n]);
            let rev: Vec<f64> = want.iter().rev().copied().collect();
            let a = lanes::abs_sums_portable(&want, &rev, &mut sw);
            // SAFETY: as above.
            let b = unsafe { abs_sums(&want, &rev, &mut sg) };
            assert_eq!(a, b, "n = {n}");
            assert!(sw.iter().zip(&sg).all(|(a, b)| a.to_bits() == b.to_bits()));
        }
    }

    #[test]
    fn a_non_finite_input_anywhere_is_found() {
        if !std::arch::is_x86_feature_detected!("avx512f") {
            return;
        }
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for at in [0, 5, 8, 1000, 1023] {
                for channel in 0..2 {
                    let (mut y, mut q) = block(1024);
                    if channel == 0 {
                        y[at] = bad
                    } else {
                        q[at] = bad
                    }
                    let mut out = vec![0.0; 1024];
                    // SAFETY: AVX-512F detected above.
                    let r = unsafe { ratios(&y, &q, 0.5, f64::NEG_INFINITY, &mut out) };
                    assert!(r.is_none(), "{bad} at {at} in channel {channel}");
                }
            }
        }
    }
}
