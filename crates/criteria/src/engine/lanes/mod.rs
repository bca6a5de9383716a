//! Reductions over slices, the bricks of the evaluation's hot loops: the
//! portable loops (`portable.rs`), written so that the compiler vectorises
//! them, and AVX-512 versions of the kernel's two hottest passes
//! (`avx512.rs`), chosen here, at run time, where the processor has it.

#[cfg(target_arch = "x86_64")]
mod avx512;
mod portable;

pub(crate) use portable::{
    affine_extremes, copy_extremes, extremes, finite_and_min_step, masked_ratio,
    masked_ratio_of_sums, sum2_extremes,
};

/// The ratios of a block, `y / q`, replaced by `unloaded` where `q <= eps`
/// ([`portable::divide_checked`] then [`portable::mask_unloaded`]): the largest value, the
/// smallest `q` and the unloaded count, or `None` if an input is not finite.
/// One fused pass (`avx512.rs`) where the processor has AVX-512.
#[inline]
pub(crate) fn ratios(
    y: &[f64],
    q: &[f64],
    eps: f64,
    unloaded: f64,
    out: &mut [f64],
) -> Option<(f64, f64, usize)> {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx512f") {
        // SAFETY: the processor supports AVX-512F (checked above).
        return unsafe { avx512::ratios(y, q, eps, unloaded, out) };
    }
    if !portable::divide_checked(y, q, out) {
        return None;
    }
    Some(portable::mask_unloaded(out, q, eps, unloaded))
}

/// [`portable::abs_sums_portable`], in one AVX-512 pass where the processor has it.
#[inline]
pub(crate) fn abs_sums(l: &[f64], r: &[f64], out: &mut [f64]) -> (f64, usize) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx512f") {
        // SAFETY: the processor supports AVX-512F (checked above).
        return unsafe { avx512::abs_sums(l, r, out) };
    }
    portable::abs_sums_portable(l, r, out)
}
