//! Zero-phase filtering of many channels at once: the Y and Q of every wheel
//! through one Butterworth design ([`Sos::filtfilt_many`]).
//!
//! # Why a bank
//! An IIR recursion is serial within a channel: each output waits on the
//! previous one (`y_i = b0 u_i + z0_(i-1)`, `z0_i = b1 u_i - a1 y_i + z1_(i-1)`),
//! so one channel runs at the latency of a few dependent multiply-adds per
//! sample and section, whatever the width of the processor's vector unit.
//! Channels are independent, though, so eight of them go side by side in the
//! lanes of one state array: the compiler turns each line of the recursion
//! into a few vector instructions (AVX2 where the processor has it), and the
//! sections of the cascade, run one after another for each sample, overlap
//! in the pipeline. Each channel is read from memory once per direction
//! instead of once per section.
//!
//! # Same numbers as [`Sos::filtfilt`]
//! Every lane performs exactly the operations of [`Sos::filtfilt`], in the
//! same order and without fused multiply-adds: the odd extension of
//! `3 (order + 1)` samples at each end (computed on the fly, not copied), the
//! forward pass from the steady state of the first extended sample, the
//! backward pass from the steady state of the last forward output. Only the
//! part of the backward pass that lands on the record is computed (SciPy
//! discards the rest). The outputs are bit-identical, which the tests check.

use rayon::prelude::*;

use crate::error::{CriteriaError, Result};
use crate::formulas::filter::Sos;

/// Channels per group: two 4-lane AVX2 vectors, enough independent work to
/// hide the latency of the recursion.
pub(crate) const LANES: usize = 8;

/// One section's coefficients, `[b0, b1, b2, a1, a2]` (a0 = 1).
pub(crate) type Coef = [f64; 5];

impl Sos {
    /// [`Sos::filtfilt`] of every channel (all of the same length), groups of
    /// eight channels in parallel; bit-identical to filtering each alone.
    pub(crate) fn filtfilt_many(&self, channels: &[&[f64]]) -> Result<Vec<Vec<f64>>> {
        let n = channels.first().map_or(0, |c| c.len());
        let mut out: Vec<Vec<f64>> = channels.iter().map(|_| vec![0.0; n]).collect();
        self.filtfilt_many_into(channels, &mut out)?;
        Ok(out)
    }

    /// [`Sos::filtfilt_many`] into caller-owned buffers, one per channel and
    /// of its length (reused between filter settings, so that fresh memory
    /// is faulted in once per evaluation).
    pub(crate) fn filtfilt_many_into(
        &self,
        channels: &[&[f64]],
        out: &mut [Vec<f64>],
    ) -> Result<()> {
        let Some(first) = channels.first() else {
            return Ok(());
        };
        let n = first.len();
        if out.len() != channels.len() || out.iter().any(|o| o.len() != n) {
            return Err(CriteriaError::InvalidConfig(format!(
                "filter bank: {} output buffers for {} channels of {n} samples",
                out.len(),
                channels.len()
            )));
        }
        if let Some(c) = channels.iter().find(|c| c.len() != n) {
            return Err(CriteriaError::InvalidConfig(format!(
                "filter bank: channels of {} and {n} samples",
                c.len()
            )));
        }
        let pad = self.padlen();
        if n <= pad {
            return Err(CriteriaError::TooShortForFilter {
                samples: n,
                padlen: pad,
            });
        }
        let coefs: Vec<Coef> = self
            .sections
            .iter()
            .map(|s| [s[0], s[1], s[2], s[4], s[5]])
            .collect();
        let zi = self.steady_state();
        channels
            .par_chunks(LANES)
            .zip(out.par_chunks_mut(LANES))
            .for_each(|(group, out)| filter_group(self, &coefs, &zi, group, out, pad));
        Ok(())
    }
}

/// Filters up to [`LANES`] channels into `out`; a short group repeats its
/// first channel in the spare lanes and writes their outputs to scratch.
fn filter_group(
    sos: &Sos,
    coefs: &[Coef],
    zi: &[[f64; 2]],
    group: &[&[f64]],
    out: &mut [Vec<f64>],
    pad: usize,
) {
    if coefs.len() > 4 {
        // Orders above 8: the plain path, channel by channel.
        for (x, o) in group.iter().zip(out) {
            *o = sos.filtfilt(x).expect("length checked by the caller");
        }
        return;
    }
    let x: [&[f64]; LANES] = std::array::from_fn(|l| *group.get(l).unwrap_or(&group[0]));
    let mut spare: Vec<Vec<f64>> = (out.len()..LANES).map(|_| vec![0.0; x[0].len()]).collect();
    let mut lanes = out.iter_mut().chain(spare.iter_mut());
    let o: [&mut [f64]; LANES] =
        std::array::from_fn(|_| lanes.next().expect("LANES buffers").as_mut_slice());
    dispatch(coefs, zi, x, o, pad);
}

/// Picks the specialised body for the number of sections (orders 1 to 8),
/// compiled for AVX2 when the processor has it.
fn dispatch(
    coefs: &[Coef],
    zi: &[[f64; 2]],
    x: [&[f64]; LANES],
    out: [&mut [f64]; LANES],
    pad: usize,
) {
    macro_rules! sections {
        ($($s:literal)*) => {
            match coefs.len() {
                $($s => {
                    let c: &[Coef; $s] = coefs.try_into().expect("length checked");
                    let z: &[[f64; 2]; $s] = zi.try_into().expect("one state per section");
                    #[cfg(target_arch = "x86_64")]
                    if std::arch::is_x86_feature_detected!("avx2") {
                        // SAFETY: the processor supports AVX2 (checked above).
                        return unsafe { bank_avx2::<$s>(c, z, x, out, pad) };
                    }
                    bank::<$s>(c, z, x, out, pad)
                })*
                n => unreachable!("{n} sections: orders above 8 take the plain path"),
            }
        };
    }
    sections!(1 2 3 4)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn bank_avx2<const S: usize>(
    c: &[Coef; S],
    zi: &[[f64; 2]; S],
    x: [&[f64]; LANES],
    out: [&mut [f64]; LANES],
    pad: usize,
) {
    bank(c, zi, x, out, pad)
}

/// The cascade's state: `z0`, `z1` of every section and lane.
pub(crate) struct State<const S: usize> {
    pub(crate) z0: [[f64; LANES]; S],
    pub(crate) z1: [[f64; LANES]; S],
}

impl<const S: usize> State<S> {
    /// The steady state of a constant input `x0` in each lane.
    #[inline(always)]
    pub(crate) fn steady(zi: &[[f64; 2]; S], x0: [f64; LANES]) -> Self {
        Self {
            z0: std::array::from_fn(|s| x0.map(|x| zi[s][0] * x)),
            z1: std::array::from_fn(|s| x0.map(|x| zi[s][1] * x)),
        }
    }

    /// One sample through every section, direct form II transposed as in
    /// `filter.rs` (`y = b0 u + z0`, `z0 = b1 u - a1 y + z1`, `z1 = b2 u - a2 y`).
    #[inline(always)]
    pub(crate) fn step(&mut self, c: &[Coef; S], mut u: [f64; LANES]) -> [f64; LANES] {
        for (&[b0, b1, b2, a1, a2], (z0, z1)) in c.iter().zip(self.z0.iter_mut().zip(&mut self.z1))
        {
            for ((u, z0), z1) in u.iter_mut().zip(z0).zip(z1) {
                let y = b0 * *u + *z0;
                // `b1 u + z1` does not wait for `y`: the recursion's
                // critical path is one multiply, one subtract and one add.
                *z0 = (b1 * *u + *z1) - a1 * y;
                *z1 = b2 * *u - a2 * y;
                *u = y;
            }
        }
        u
    }
}

/// Forward over the odd extension (front pad, record, back pad), then
/// backward over the back pad and the record.
#[inline(always)]
fn bank<const S: usize>(
    c: &[Coef; S],
    zi: &[[f64; 2]; S],
    x: [&[f64]; LANES],
    out: [&mut [f64]; LANES],
    pad: usize,
) {
    let n = x[0].len();
    let x: [&[f64]; LANES] = x.map(|v| &v[..n]);
    let out: [&mut [f64]; LANES] = out.map(|v| &mut v[..n]);
    let mut tail = [[0.0; LANES]].repeat(pad);
    // Odd extension: front sample j is 2 x[0] - x[pad - j], back sample j is
    // 2 x[n-1] - x[n-2-j] (SciPy's odd_ext).
    let front =
        |j: usize| -> [f64; LANES] { std::array::from_fn(|l| 2.0 * x[l][0] - x[l][pad - j]) };
    let back =
        |j: usize| -> [f64; LANES] { std::array::from_fn(|l| 2.0 * x[l][n - 1] - x[l][n - 2 - j]) };

    let mut st = State::steady(zi, front(0));
    for j in 0..pad {
        st.step(c, front(j));
    }
    for i in 0..n {
        let y = st.step(c, std::array::from_fn(|l| x[l][i]));
        for l in 0..LANES {
            out[l][i] = y[l];
        }
    }
    for (j, t) in tail.iter_mut().enumerate() {
        *t = st.step(c, back(j));
    }

    let mut st = State::steady(zi, tail[pad - 1]);
    for t in tail.iter().rev() {
        st.step(c, *t);
    }
    for i in (0..n).rev() {
        let y = st.step(c, std::array::from_fn(|l| out[l][i]));
        for l in 0..LANES {
            out[l][i] = y[l];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formulas::filter::butterworth_lowpass;

    fn signal(n: usize, k: usize) -> Vec<f64> {
        (0..n)
            .map(|i| {
                let t = i as f64 * 1e-3;
                (40.0 * t + k as f64).sin() * 1e4 + ((i * 7919 + k * 31) % 97) as f64 * 13.0
            })
            .collect()
    }

    #[test]
    fn the_bank_is_bit_identical_to_filtfilt() {
        for order in [1, 2, 3, 4, 5, 7, 8, 9, 12] {
            let sos = butterworth_lowpass(order, 25.0, 1000.0).unwrap();
            for channels in [1, 3, 8, 11, 17] {
                let xs: Vec<Vec<f64>> = (0..channels).map(|k| signal(700, k)).collect();
                let refs: Vec<&[f64]> = xs.iter().map(Vec::as_slice).collect();
                let many = sos.filtfilt_many(&refs).unwrap();
                assert_eq!(many.len(), channels);
                for (x, y) in xs.iter().zip(&many) {
                    assert_eq!(&sos.filtfilt(x).unwrap(), y, "order {order}");
                }
            }
        }
    }

    #[test]
    fn short_or_unequal_channels_are_refused() {
        let sos = butterworth_lowpass(4, 10.0, 1000.0).unwrap();
        let short = [0.0; 15];
        assert_eq!(
            sos.filtfilt_many(&[&short]),
            Err(CriteriaError::TooShortForFilter {
                samples: 15,
                padlen: 15
            })
        );
        let (a, b) = (vec![0.0; 40], vec![0.0; 41]);
        assert!(sos.filtfilt_many(&[&a, &b]).is_err());
        assert_eq!(sos.filtfilt_many(&[]), Ok(Vec::new()));
    }
}
