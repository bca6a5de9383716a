//! Zero-phase filtering in stretches (superblocks), so that a long record's
//! filtered channels never exist whole: each stretch is filtered, handed to
//! the passes over the record, and its buffers reused for the next one.
//!
//! # How, and how exactly
//! The forward pass is causal: it runs on from stretch to stretch with its
//! state, exactly as [`Sos::filtfilt`] runs it. The backward pass of a
//! stretch `[a, b)` needs the forward output after `b`; it is started `W`
//! samples later, at `b + W`, from the steady state of the forward output
//! there, and its outputs on `[b, b + W)` are dropped. The error of that
//! start decays like the slowest pole of the filter, `|p|^k` after `k`
//! samples; `W` is chosen so that `|p|^W <= 1e-20`, far below the rounding of
//! a double (for the 4th-order 20 Hz low-pass at 5 kHz, |p| = 0.990429 and
//! W = 4789). The last stretches, within `W` of the record's end, are
//! filtered exactly as [`Sos::filtfilt`] does (odd extension, steady start of
//! the backward pass at the extended end). The outputs therefore agree with
//! [`Sos::filtfilt`] to rounding; the tests check 1e-12 of the signal's
//! range. Filters whose poles are too slow for the record (W above a quarter
//! of it) are not streamed.
//!
//! # Cost
//! Each stretch's backward pass covers `b - a + W` samples: with stretches
//! of 16 Ki samples and the 20 Hz low-pass at 5 kHz that is 15 % more
//! arithmetic than the whole-record filter, in exchange for no
//! channel-length memory at all, and for the filtered samples being read
//! from cache by the passes that use them. The stretch is a trade: a
//! stretch's eight filtered channels (16 Ki x 8 x 8 bytes = 1 MiB) still
//! fit the level-2 cache, where the passes read them; 64 Ki stretches,
//! whose outputs spill to level 3, made `--criteria all` on the 1-hour
//! benchmark record some 20 % slower although they filter 10 % less.

use crate::engine::filter::bank::{Coef, LANES, State};
use crate::formulas::filter::Sos;

/// Decay below which the backward pass's start no longer shows.
const DECAY: f64 = 1e-20;

/// Samples per stretch (a whole number of the passes' 1024-sample blocks);
/// at least `2 W`, so that the look-ahead never costs more than half.
const STRETCH: usize = 16 * 1024;

/// The stretch length and look-ahead `W` for `sos` on `n` samples, or
/// `None` when the filter's slowest pole is too slow to stream it.
pub(crate) fn plan(sos: &Sos, n: usize) -> Option<(usize, usize)> {
    if sos.sections.len() > 4 || n <= sos.padlen() {
        return None;
    }
    let slowest = sos
        .sections
        .iter()
        .map(|s| pole_modulus(s[4], s[5]))
        .fold(0.0, f64::max);
    if slowest.is_nan() || slowest >= 1.0 {
        return None;
    }
    let w = (DECAY.ln() / slowest.ln()).ceil() as usize;
    if w > n / 4 {
        return None;
    }
    let stretch = STRETCH.max((2 * w).div_ceil(1024) * 1024);
    Some((stretch, w))
}

/// The largest pole modulus of `z^2 + a1 z + a2`.
fn pole_modulus(a1: f64, a2: f64) -> f64 {
    let disc = a1 * a1 - 4.0 * a2;
    if disc < 0.0 {
        a2.sqrt()
    } else {
        let r = disc.sqrt();
        ((-a1 + r) / 2.0).abs().max(((-a1 - r) / 2.0).abs())
    }
}

/// A group of up to [`LANES`] channels filtered stretch by stretch.
pub(crate) struct StreamFilter<'a> {
    x: [&'a [f64]; LANES],
    coefs: Vec<Coef>,
    zi: Vec<[f64; 2]>,
    n: usize,
    pad: usize,
    lookahead: usize,
    stretch: usize,
    /// Forward state: z0, z1 per section.
    z0: Vec<[f64; LANES]>,
    z1: Vec<[f64; LANES]>,
    started: bool,
    /// Forward outputs of samples `lo..lo + fwd_len` in `fwd[..fwd_len]`;
    /// the rest of `fwd` is spare room, kept so that it is not zeroed again
    /// for every stretch.
    fwd: Vec<[f64; LANES]>,
    fwd_len: usize,
    lo: usize,
    /// Forward outputs over the back pad, once the forward pass got there.
    tail: Vec<[f64; LANES]>,
    /// Outputs of the current stretch, samples `base..b` (one sample of the
    /// previous stretch first, for the passes' first interval).
    pub out: Vec<Vec<f64>>,
    /// Interleaved inputs, then backward outputs, of a stretch.
    scratch: Vec<[f64; LANES]>,
    next: usize,
}

impl<'a> StreamFilter<'a> {
    /// The filter over `channels` (1 to 8 of equal length, longer than the
    /// padding), with `plan`'s stretch and look-ahead.
    pub(crate) fn new(
        sos: &Sos,
        channels: &[&'a [f64]],
        (stretch, lookahead): (usize, usize),
    ) -> Self {
        let n = channels[0].len();
        let x: [&[f64]; LANES] = std::array::from_fn(|l| *channels.get(l).unwrap_or(&channels[0]));
        let s = sos.sections.len();
        Self {
            x,
            coefs: sos
                .sections
                .iter()
                .map(|c| [c[0], c[1], c[2], c[4], c[5]])
                .collect(),
            zi: sos.steady_state(),
            n,
            pad: sos.padlen(),
            lookahead,
            stretch,
            z0: vec![[0.0; LANES]; s],
            z1: vec![[0.0; LANES]; s],
            started: false,
            fwd: Vec::with_capacity(stretch + lookahead),
            fwd_len: 0,
            lo: 0,
            tail: Vec::new(),
            out: (0..channels.len()).map(|_| vec![0.0; 1]).collect(),
            scratch: Vec::new(),
            next: 0,
        }
    }

    /// Filters the next stretch into [`StreamFilter::out`]; returns
    /// `(a, b, base)`: the stretch `a..b` and the record index of `out[_][0]`
    /// (`a - 1`, or 0 for the first stretch). `None` after the last.
    pub(crate) fn advance(&mut self) -> Option<(usize, usize, usize)> {
        let a = self.next;
        if a >= self.n {
            return None;
        }
        let b = (a + self.stretch).min(self.n);
        macro_rules! sections {
            ($($s:literal)*) => {
                match self.coefs.len() {
                    $($s => {
                        #[cfg(target_arch = "x86_64")]
                        if std::arch::is_x86_feature_detected!("avx512f") {
                            // SAFETY: the processor supports AVX-512F (checked above).
                            unsafe { stretch_avx512::<$s>(self, a, b) };
                            self.next = b;
                            return Some((a, b, a.saturating_sub(1)));
                        }
                        #[cfg(target_arch = "x86_64")]
                        if std::arch::is_x86_feature_detected!("avx2") {
                            // SAFETY: the processor supports AVX2 (checked above).
                            unsafe { stretch_avx2::<$s>(self, a, b) };
                            self.next = b;
                            return Some((a, b, a.saturating_sub(1)));
                        }
                        stretch_body::<$s, false>(self, a, b);
                    })*
                    n => unreachable!("{n} sections are not streamed"),
                }
            };
        }
        sections!(1 2 3 4);
        self.next = b;
        Some((a, b, a.saturating_sub(1)))
    }
}

/// Eight lanes fill one 512-bit register, and the 32 registers hold the
/// whole cascade's state.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn stretch_avx512<const S: usize>(f: &mut StreamFilter, a: usize, b: usize) {
    stretch_body::<S, true>(f, a, b)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn stretch_avx2<const S: usize>(f: &mut StreamFilter, a: usize, b: usize) {
    stretch_body::<S, false>(f, a, b)
}

/// The forward cascade over samples `lo..hi` of the channels into `out`;
/// returns the state after the last one. Each lane reads its own channel,
/// so the inputs stream from memory while the recursion computes.
#[inline(always)]
fn forward<const S: usize>(
    c: &[Coef; S],
    mut st: State<S>,
    x: &[&[f64]; LANES],
    lo: usize,
    hi: usize,
    out: &mut [[f64; LANES]],
) -> State<S> {
    let m = hi - lo;
    let xs: [&[f64]; LANES] = std::array::from_fn(|l| &x[l][lo..hi]);
    let out = &mut out[..m];
    // Interleave first (8 x 8 blocks), then run the recursion in place: the
    // recursion then loads one vector per sample instead of eight scalars.
    let blocks = m / LANES * LANES;
    for k0 in (0..blocks).step_by(LANES) {
        let block: &mut [[f64; LANES]; LANES] =
            (&mut out[k0..k0 + LANES]).try_into().expect("a block");
        for (l, x) in xs.iter().enumerate() {
            let x: &[f64; LANES] = x[k0..k0 + LANES].try_into().expect("a block");
            for j in 0..LANES {
                block[j][l] = x[j];
            }
        }
    }
    for k in blocks..m {
        out[k] = std::array::from_fn(|l| xs[l][k]);
    }
    for v in out.iter_mut() {
        *v = st.step(c, *v);
    }
    st
}

/// The backward cascade over `fwd` (from its end), in place, then
/// de-interleaved into one buffer per lane. Storing whole sample vectors and
/// transposing 8 x 8 blocks afterwards keeps the recursion free of the eight
/// scattered scalar stores (and their bounds checks) per sample, which cost
/// more than the arithmetic.
#[inline(always)]
fn backward<const S: usize>(
    c: &[Coef; S],
    mut st: State<S>,
    fwd: &mut [[f64; LANES]],
    out: [&mut [f64]; LANES],
) {
    let m = fwd.len();
    for v in fwd.iter_mut().rev() {
        *v = st.step(c, *v);
    }
    let mut out = out.map(|o| &mut o[..m]);
    let blocks = m / LANES * LANES;
    for k0 in (0..blocks).step_by(LANES) {
        let block: &[[f64; LANES]; LANES] = fwd[k0..k0 + LANES].try_into().expect("a block");
        for (l, o) in out.iter_mut().enumerate() {
            let o: &mut [f64; LANES] = (&mut o[k0..k0 + LANES]).try_into().expect("a block");
            for j in 0..LANES {
                o[j] = block[j][l];
            }
        }
    }
    for k in blocks..m {
        for (l, o) in out.iter_mut().enumerate() {
            o[k] = fwd[k][l];
        }
    }
}

/// Forward as far as the stretch needs, then backward over it; `AVX512`
/// takes the recursions of `avx512.rs` (same numbers, transposes in
/// registers) and is true only in [`stretch_avx512`].
#[inline(always)]
fn stretch_body<const S: usize, const AVX512: bool>(f: &mut StreamFilter, a: usize, b: usize) {
    let c: &[Coef; S] = f.coefs.as_slice().try_into().expect("S sections");
    let zi: &[[f64; 2]; S] = f.zi.as_slice().try_into().expect("S sections");
    let (n, pad, x) = (f.n, f.pad, f.x);
    let end = (b + f.lookahead).min(n);
    // Drop the forward outputs before `a`.
    let keep_from = a - f.lo;
    let dropped = keep_from.min(f.fwd_len);
    f.fwd.copy_within(dropped..f.fwd_len, 0);
    f.fwd_len -= dropped;
    f.lo = a;
    let mut st = State::<S> {
        z0: std::array::from_fn(|s| f.z0[s]),
        z1: std::array::from_fn(|s| f.z1[s]),
    };
    if !f.started {
        // Odd extension in front: 2 x[0] - x[pad - j] (SciPy's odd_ext).
        let front =
            |j: usize| -> [f64; LANES] { std::array::from_fn(|l| 2.0 * x[l][0] - x[l][pad - j]) };
        st = State::steady(zi, front(0));
        for j in 0..pad {
            st.step(c, front(j));
        }
        f.started = true;
    }
    let from = f.lo + f.fwd_len;
    let mut scratch = std::mem::take(&mut f.scratch);
    let done = f.fwd_len;
    f.fwd_len = done + (end - from);
    if f.fwd.len() < f.fwd_len {
        f.fwd.resize(f.fwd_len, [0.0; LANES]);
    }
    st = if AVX512 {
        // SAFETY: only `stretch_avx512` sets AVX512, after detecting AVX-512F.
        #[cfg(target_arch = "x86_64")]
        unsafe {
            crate::engine::filter::avx512::forward(c, st, &x, from, end, &mut f.fwd[done..])
        }
        #[cfg(not(target_arch = "x86_64"))]
        unreachable!("AVX-512 only on x86_64")
    } else {
        forward(c, st, &x, from, end, &mut f.fwd[done..])
    };
    if end == n && f.tail.is_empty() {
        let back = |j: usize| -> [f64; LANES] {
            std::array::from_fn(|l| 2.0 * x[l][n - 1] - x[l][n - 2 - j])
        };
        f.tail = (0..pad).map(|j| st.step(c, back(j))).collect();
    }
    for s in 0..S {
        f.z0[s] = st.z0[s];
        f.z1[s] = st.z1[s];
    }
    // Backward: exactly from the extended end when the stretch is within W of
    // it, else from the steady state W samples past the stretch.
    let mut st = if end == n {
        let mut st = State::steady(zi, f.tail[pad - 1]);
        for t in f.tail.iter().rev() {
            st.step(c, *t);
        }
        st
    } else {
        State::steady(zi, f.fwd[end - 1 - f.lo])
    };
    for u in f.fwd[b - f.lo..end - f.lo].iter().rev() {
        st.step(c, *u);
    }
    // Into one buffer per channel; the previous stretch's last output comes
    // first. Lanes without a channel write to scratch.
    let base = a.saturating_sub(1);
    let skip = a - base;
    for o in f.out.iter_mut() {
        let carry = o[o.len() - 1];
        o.resize(b - base, 0.0);
        if a > 0 {
            o[0] = carry;
        }
    }
    scratch.resize((LANES - f.out.len()) * (b - a), [0.0; LANES]);
    let mut spare = scratch.as_flattened_mut().chunks_mut(b - a);
    let mut outs = f.out.iter_mut().map(|o| &mut o[skip..]);
    let out: [&mut [f64]; LANES] = std::array::from_fn(|_| {
        outs.next()
            .or_else(|| spare.next())
            .expect("a buffer per lane")
    });
    let fwd = &mut f.fwd[a - f.lo..b - f.lo];
    if AVX512 {
        // SAFETY: as for the forward pass.
        #[cfg(target_arch = "x86_64")]
        unsafe {
            crate::engine::filter::avx512::backward(c, st, fwd, out)
        }
    } else {
        backward(c, st, fwd, out)
    }
    f.scratch = scratch;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formulas::filter::butterworth_lowpass;

    fn signal(n: usize, k: usize) -> Vec<f64> {
        (0..n)
            .map(|i| {
                let t = i as f64 / 5000.0;
                6e4 + 2e4 * (2.0 * std::f64::consts::PI * 3.0 * t + k as f64).sin()
                    + ((i * 7919 + k * 31) % 1009) as f64 * 10.0
            })
            .collect()
    }

    #[test]
    fn streamed_output_equals_filtfilt_to_rounding() {
        let n = 300_001;
        for (order, fc) in [(4, 20.0), (4, 25.0), (3, 40.0), (2, 10.0), (1, 100.0)] {
            let sos = butterworth_lowpass(order, fc, 5000.0).unwrap();
            let p = plan(&sos, n).expect("streamable");
            let xs: Vec<Vec<f64>> = (0..5).map(|k| signal(n, k)).collect();
            let refs: Vec<&[f64]> = xs.iter().map(Vec::as_slice).collect();
            let mut f = StreamFilter::new(&sos, &refs, p);
            let exact: Vec<Vec<f64>> = xs.iter().map(|x| sos.filtfilt(x).unwrap()).collect();
            let mut covered = 0;
            while let Some((a, b, base)) = f.advance() {
                assert_eq!(a, covered);
                for (o, e) in f.out.iter().zip(&exact) {
                    for i in base..b {
                        let d = (o[i - base] - e[i]).abs();
                        assert!(d <= 1e-12 * 4e4, "order {order} {fc} Hz, sample {i}: {d}");
                    }
                }
                covered = b;
            }
            assert_eq!(covered, n);
        }
    }

    /// The AVX-512 recursions (`avx512.rs`) give the portable path's
    /// numbers bit for bit, over stretches that are not whole 8-sample
    /// groups and records that end inside one.
    #[test]
    fn avx512_path_is_bit_identical_to_the_portable_one() {
        #[cfg(target_arch = "x86_64")]
        {
            if !std::arch::is_x86_feature_detected!("avx512f") {
                eprintln!("no AVX-512F on this processor: nothing to compare");
                return;
            }
            let n = 200_003;
            let xs: Vec<Vec<f64>> = (0..7).map(|k| signal(n, k)).collect();
            let refs: Vec<&[f64]> = xs.iter().map(Vec::as_slice).collect();
            for (order, fc) in [(4, 20.0), (5, 60.0), (8, 100.0), (1, 100.0)] {
                let sos = butterworth_lowpass(order, fc, 5000.0).unwrap();
                let (_, w) = plan(&sos, n).unwrap();
                // 8 * 1024 + 5: stretches that split the 8-sample groups.
                let p = (8 * 1024 + 5, w);
                let mut portable = StreamFilter::new(&sos, &refs, p);
                let mut simd = StreamFilter::new(&sos, &refs, p);
                let mut a = 0;
                while a < n {
                    let b = (a + p.0).min(n);
                    macro_rules! both {
                        ($s:literal) => {{
                            stretch_body::<$s, false>(&mut portable, a, b);
                            // SAFETY: AVX-512F detected above.
                            unsafe { stretch_avx512::<$s>(&mut simd, a, b) };
                        }};
                    }
                    match sos.sections.len() {
                        1 => both!(1),
                        2 => both!(2),
                        3 => both!(3),
                        _ => both!(4),
                    }
                    for (x, y) in portable.out.iter().zip(&simd.out) {
                        assert!(
                            x.iter().zip(y).all(|(u, v)| u.to_bits() == v.to_bits()),
                            "order {order}: stretch {a}..{b} differs"
                        );
                    }
                    a = b;
                }
            }
        }
    }

    #[test]
    fn slow_filters_on_short_records_are_not_streamed() {
        let sos = butterworth_lowpass(4, 0.5, 5000.0).unwrap();
        assert!(plan(&sos, 100_000).is_none());
        assert!(plan(&sos, 100_000_000).is_some());
        let (stretch, w) = plan(&butterworth_lowpass(4, 20.0, 5000.0).unwrap(), 1 << 24).unwrap();
        assert_eq!((stretch, w), (16 * 1024, 4789));
    }
}
