//! The streamed filter's two recursions (`stream.rs`) for AVX-512,
//! with the 8 x 8 transposes between channel-major and sample-major layout
//! done in registers, inside the recursion loop.
//!
//! # Why
//! The recursion of a cascade is bound by the latency of its dependent
//! adds and multiplies (about 9 cycles per sample and section), which
//! leaves most of the vector ports idle. The portable path transposes in
//! separate loops through memory (64 scalar loads and stores per 8 samples
//! and direction), and those loops took about half of the filter's time.
//! Here each group of 8 samples is loaded as 8 vectors (one per channel),
//! transposed with 24 shuffles, run through the recursion and stored as
//! 8 vectors, so the shuffles fill the ports the recursion leaves idle and
//! the interleaved buffer is written once and read once.
//!
//! # Same numbers
//! Every lane performs exactly the operations of `State::step` (and so of
//! `Sos::filtfilt`), in the same order and without fused multiply-adds:
//! the outputs are bit-identical to the portable path, which a test checks.

#![cfg(target_arch = "x86_64")]

use std::arch::x86_64::*;

use crate::engine::filter::bank::{Coef, LANES, State};

/// A cascade's coefficients and state in registers.
struct Regs<const S: usize> {
    b0: [__m512d; S],
    b1: [__m512d; S],
    b2: [__m512d; S],
    a1: [__m512d; S],
    a2: [__m512d; S],
    z0: [__m512d; S],
    z1: [__m512d; S],
}

impl<const S: usize> Regs<S> {
    #[target_feature(enable = "avx512f")]
    #[inline]
    fn new(c: &[Coef; S], st: &State<S>) -> Self {
        let splat = |k: usize| -> [__m512d; S] { std::array::from_fn(|s| _mm512_set1_pd(c[s][k])) };
        // SAFETY (both loads): `[f64; LANES]` is 8 doubles, 64 bytes.
        let load = |v: &[f64; LANES]| unsafe { _mm512_loadu_pd(v.as_ptr()) };
        Self {
            b0: splat(0),
            b1: splat(1),
            b2: splat(2),
            a1: splat(3),
            a2: splat(4),
            z0: std::array::from_fn(|s| load(&st.z0[s])),
            z1: std::array::from_fn(|s| load(&st.z1[s])),
        }
    }

    /// One sample through every section, as `State::step`: `y = b0 u + z0`,
    /// `z0 = (b1 u + z1) - a1 y`, `z1 = b2 u - a2 y`.
    #[target_feature(enable = "avx512f")]
    #[inline]
    fn step(&mut self, mut u: __m512d) -> __m512d {
        for s in 0..S {
            let y = _mm512_add_pd(_mm512_mul_pd(self.b0[s], u), self.z0[s]);
            let t = _mm512_add_pd(_mm512_mul_pd(self.b1[s], u), self.z1[s]);
            self.z0[s] = _mm512_sub_pd(t, _mm512_mul_pd(self.a1[s], y));
            self.z1[s] = _mm512_sub_pd(_mm512_mul_pd(self.b2[s], u), _mm512_mul_pd(self.a2[s], y));
            u = y;
        }
        u
    }

    #[target_feature(enable = "avx512f")]
    #[inline]
    fn state(&self) -> State<S> {
        let store = |v: __m512d| {
            let mut a = [0.0; LANES];
            // SAFETY: `a` holds 8 doubles.
            unsafe { _mm512_storeu_pd(a.as_mut_ptr(), v) };
            a
        };
        State {
            z0: std::array::from_fn(|s| store(self.z0[s])),
            z1: std::array::from_fn(|s| store(self.z1[s])),
        }
    }
}

/// `v[j][l] = r[l][j]`: the 8 x 8 transpose (its own inverse), in three
/// rounds of 8 shuffles.
#[target_feature(enable = "avx512f")]
#[inline]
fn transpose(r: [__m512d; 8]) -> [__m512d; 8] {
    // Round 1, pairs of rows: s[2i] = (r_2i[0], r_2i+1[0], r_2i[2], ...),
    // s[2i+1] the odd columns.
    let s: [__m512d; 8] = std::array::from_fn(|k| {
        let (a, b) = (r[k & !1], r[k | 1]);
        if k & 1 == 0 {
            _mm512_unpacklo_pd(a, b)
        } else {
            _mm512_unpackhi_pd(a, b)
        }
    });
    // Round 2, pairs of 2-element blocks: u[c] for c = 0..4 holds column c
    // (and c + 4) of rows 0-3, u[c + 4] the same of rows 4-7.
    let lo = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0);
    let hi = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);
    let u: [__m512d; 8] = std::array::from_fn(|k| {
        let rows = (k / 4) * 4; // s[rows..rows + 4]
        let c = k % 4; // column 0..4 (and c + 4)
        let (a, b) = (s[rows + (c & 1)], s[rows + 2 + (c & 1)]);
        _mm512_permutex2var_pd(a, if c < 2 { lo } else { hi }, b)
    });
    // Round 3, 4-element halves: column c from u[c] and u[c + 4].
    std::array::from_fn(|j| {
        let (a, b) = (u[j % 4], u[j % 4 + 4]);
        if j < 4 {
            _mm512_shuffle_f64x2::<0x44>(a, b)
        } else {
            _mm512_shuffle_f64x2::<0xEE>(a, b)
        }
    })
}

/// The forward cascade over samples `lo..hi` of the channels into `out`
/// (sample-major), from `st`; returns the state after the last sample.
#[target_feature(enable = "avx512f")]
pub(crate) fn forward<const S: usize>(
    c: &[Coef; S],
    st: State<S>,
    x: &[&[f64]; LANES],
    lo: usize,
    hi: usize,
    out: &mut [[f64; LANES]],
) -> State<S> {
    let m = hi - lo;
    let xs: [&[f64]; LANES] = std::array::from_fn(|l| &x[l][lo..hi]);
    let out = &mut out[..m];
    let mut regs = Regs::new(c, &st);
    let blocks = m / 8 * 8;
    for k0 in (0..blocks).step_by(8) {
        // SAFETY: k0 + 8 <= m, the length of every `xs[l]`.
        let rows: [__m512d; 8] =
            std::array::from_fn(|l| unsafe { _mm512_loadu_pd(xs[l].as_ptr().add(k0)) });
        let cols = transpose(rows);
        for (j, v) in cols.into_iter().enumerate() {
            let y = regs.step(v);
            // SAFETY: out[k0 + j] is 8 doubles.
            unsafe { _mm512_storeu_pd(out[k0 + j].as_mut_ptr(), y) };
        }
    }
    let mut st = regs.state();
    for k in blocks..m {
        out[k] = st.step(c, std::array::from_fn(|l| xs[l][k]));
    }
    st
}

/// The backward cascade over `fwd` (from its end) from `st`, into one
/// buffer per lane; `fwd` is overwritten.
#[target_feature(enable = "avx512f")]
pub(crate) fn backward<const S: usize>(
    c: &[Coef; S],
    mut st: State<S>,
    fwd: &mut [[f64; LANES]],
    out: [&mut [f64]; LANES],
) {
    let m = fwd.len();
    let mut out = out.map(|o| &mut o[..m]);
    let blocks = m / 8 * 8;
    // The samples after the last whole block come first going backward.
    for k in (blocks..m).rev() {
        let y = st.step(c, fwd[k]);
        for (l, o) in out.iter_mut().enumerate() {
            o[k] = y[l];
        }
    }
    let mut regs = Regs::new(c, &st);
    for k0 in (0..blocks).step_by(8).rev() {
        let mut cols = [_mm512_setzero_pd(); 8];
        for j in (0..8).rev() {
            // SAFETY: fwd[k0 + j] is 8 doubles.
            cols[j] = regs.step(unsafe { _mm512_loadu_pd(fwd[k0 + j].as_ptr()) });
        }
        let rows = transpose(cols);
        for (o, r) in out.iter_mut().zip(rows) {
            // SAFETY: k0 + 8 <= m, the length of every `out[l]`.
            unsafe { _mm512_storeu_pd(o.as_mut_ptr().add(k0), r) };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transpose_is_a_transpose() {
        if !std::arch::is_x86_feature_detected!("avx512f") {
            eprintln!("no AVX-512F on this processor: nothing to check");
            return;
        }
        #[target_feature(enable = "avx512f")]
        fn check() {
            let m: [[f64; 8]; 8] =
                std::array::from_fn(|i| std::array::from_fn(|j| (10 * i + j) as f64));
            // SAFETY: each row is 8 doubles.
            let rows = m.map(|r| unsafe { _mm512_loadu_pd(r.as_ptr()) });
            let cols = transpose(rows);
            for (j, v) in cols.into_iter().enumerate() {
                let mut a = [0.0; 8];
                // SAFETY: `a` holds 8 doubles.
                unsafe { _mm512_storeu_pd(a.as_mut_ptr(), v) };
                let want: [f64; 8] = std::array::from_fn(|i| m[i][j]);
                assert_eq!(a, want, "column {j}");
            }
        }
        // SAFETY: the processor supports AVX-512F (checked above).
        unsafe { check() }
    }
}
