//! Zero-phase Butterworth low-pass filtering (paper section 4.2.3: low-pass
//! filtered Y/Q; EN 14363 / FRA presets: 20 Hz / 25 Hz low-pass).
//!
//! # Design
//! The analog Butterworth prototype of order `n` has its poles on the unit
//! circle, `p_k = exp(i pi (2k + n + 1) / (2n))`, `k = 0..n` (Butterworth 1930;
//! any DSP text, e.g. Oppenheim & Schafer, *Discrete-Time Signal Processing*,
//! 3rd ed., §7.3). It is scaled to the pre-warped cut-off
//! `W = tan(pi fc / fs)` (units of `2 fs`) and mapped by the bilinear
//! transform `z = (1 + s) / (1 - s)`. Each conjugate pole pair gives one
//! second-order section with a double zero at `z = -1`,
//!
//! `d = 1 - 2 W Re(p) + W^2`, `a1 = 2 (W^2 - 1) / d`, `a2 = (1 + 2 W Re(p) + W^2) / d`,
//! `b = g (1, 2, 1)` with `g = (1 + a1 + a2) / 4`;
//!
//! an odd order adds the first-order section of the real pole `p = -1`,
//! `a1 = -(1 - W) / (1 + W)`, `b = g (1, 1)`, `g = (1 + a1) / 2`. Every section
//! has unit gain at DC, so the cascade does too.
//!
//! # Zero phase
//! [`Sos::filtfilt`] filters forward, then backward, as `scipy.signal.sosfiltfilt`
//! does (SciPy 1.17 `_signaltools.py`): odd extension of `3 (order + 1)`
//! samples at each end (SciPy's `3 * ntaps`, where `ntaps = 2 n_sections + 1`
//! less one for the first-order section of an odd order), each pass started in
//! the steady state of its first sample (`sosfilt_zi` scaled by that sample).
//! The magnitude response is then `|H|^2`:
//! `1 / (1 + (tan(pi f / fs) / tan(pi fc / fs))^(2n))`, with no phase shift.

use crate::error::{CriteriaError, Result};

/// A cascade of second-order sections `[b0, b1, b2, a0 = 1, a1, a2]`, the
/// layout of SciPy's `sos` arrays.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Sos {
    /// The sections, each `[b0, b1, b2, 1, a1, a2]`, applied in order.
    pub sections: Vec<[f64; 6]>,
    /// The order of the filter the sections realise.
    pub order: usize,
}

/// The highest order accepted: beyond it the sections add nothing a
/// derailment preset asks for and rounding starts to show.
pub(crate) const MAX_ORDER: usize = 16;

/// A digital Butterworth low-pass of `order` with cut-off `cutoff_hz` at
/// sampling rate `fs_hz` (see the module docs for the formulas).
pub fn butterworth_lowpass(order: usize, cutoff_hz: f64, fs_hz: f64) -> Result<Sos> {
    let fail = |reason| CriteriaError::FilterDesign {
        order,
        cutoff_hz,
        fs_hz,
        reason,
    };
    if order == 0 || order > MAX_ORDER {
        return Err(fail("the order must be between 1 and 16"));
    }
    if !(fs_hz.is_finite() && fs_hz > 0.0) {
        return Err(fail("the sampling rate must be positive"));
    }
    if !(cutoff_hz.is_finite() && cutoff_hz > 0.0 && cutoff_hz < 0.5 * fs_hz) {
        return Err(fail(
            "the cut-off must lie between 0 and half the sampling rate",
        ));
    }
    let w = (std::f64::consts::PI * cutoff_hz / fs_hz).tan();
    let n = order as f64;
    let mut sections = Vec::with_capacity(order.div_ceil(2));
    for k in 0..order / 2 {
        // Re(p_k) = cos(pi (2k + n + 1) / (2n)) = -sin(pi (2k + 1) / (2n)).
        let re = -(std::f64::consts::PI * (2 * k + 1) as f64 / (2.0 * n)).sin();
        let d = 1.0 - 2.0 * w * re + w * w;
        let a1 = 2.0 * (w * w - 1.0) / d;
        let a2 = (1.0 + 2.0 * w * re + w * w) / d;
        let g = (1.0 + a1 + a2) / 4.0;
        sections.push([g, 2.0 * g, g, 1.0, a1, a2]);
    }
    if order % 2 == 1 {
        let a1 = -(1.0 - w) / (1.0 + w);
        let g = (1.0 + a1) / 2.0;
        sections.push([g, g, 0.0, 1.0, a1, 0.0]);
    }
    Ok(Sos { sections, order })
}

impl Sos {
    /// Samples of odd extension at each end in [`Sos::filtfilt`].
    pub fn padlen(&self) -> usize {
        3 * (self.order + 1)
    }

    /// Steady-state section states for a unit constant input (SciPy's
    /// `sosfilt_zi`): for direct form II transposed, `y = G = sum b / sum a`,
    /// `z1 = b2 - a2 G`, `z0 = b1 - a1 G + z1`; each section's input level is
    /// the DC gain of the sections before it.
    pub(crate) fn steady_state(&self) -> Vec<[f64; 2]> {
        let mut scale = 1.0;
        self.sections
            .iter()
            .map(|s| {
                let g = (s[0] + s[1] + s[2]) / (s[3] + s[4] + s[5]);
                let z1 = s[2] - s[5] * g;
                let z0 = s[1] - s[4] * g + z1;
                let zi = [scale * z0, scale * z1];
                scale *= g;
                zi
            })
            .collect()
    }

    /// Zero-phase forward-backward filtering with odd-extension padding,
    /// matching `scipy.signal.sosfiltfilt(sos, x)` with its defaults.
    pub fn filtfilt(&self, x: &[f64]) -> Result<Vec<f64>> {
        let [y] = self.filtfilt_lanes([x])?;
        Ok(y)
    }

    /// [`Sos::filtfilt`] of two channels at once (the Y and Q of a wheel):
    /// their recursions are independent, so running them side by side keeps
    /// the processor busy while each waits on its own previous output.
    pub fn filtfilt_pair(&self, a: &[f64], b: &[f64]) -> Result<(Vec<f64>, Vec<f64>)> {
        if a.len() != b.len() {
            let [ya] = self.filtfilt_lanes([a])?;
            let [yb] = self.filtfilt_lanes([b])?;
            return Ok((ya, yb));
        }
        let [ya, yb] = self.filtfilt_lanes([a, b])?;
        Ok((ya, yb))
    }

    /// Forward-backward filtering of `L` channels of equal length.
    fn filtfilt_lanes<const L: usize>(&self, xs: [&[f64]; L]) -> Result<[Vec<f64>; L]> {
        let n = xs[0].len();
        let pad = self.padlen();
        if n <= pad {
            return Err(CriteriaError::TooShortForFilter {
                samples: n,
                padlen: pad,
            });
        }
        let mut ext: [Vec<f64>; L] = xs.map(|x| odd_extension(x, pad));
        let zi = self.steady_state();
        for reverse in [false, true] {
            // Each pass starts in the steady state of the first sample it meets.
            let x0: [f64; L] = std::array::from_fn(|l| {
                if reverse {
                    ext[l][n + 2 * pad - 1]
                } else {
                    ext[l][0]
                }
            });
            for (sec, z) in self.sections.iter().zip(&zi) {
                let mut bufs = ext.each_mut().map(|v| v.as_mut_slice());
                section_pass(sec, *z, x0, &mut bufs, reverse);
            }
        }
        Ok(ext.map(|mut v| {
            v.truncate(n + pad);
            v.drain(..pad);
            v
        }))
    }
}

/// `2 x[0] - x[pad..0]`, `x`, `2 x[n-1] - x[n-2..n-2-pad]` (SciPy's `odd_ext`).
fn odd_extension(x: &[f64], pad: usize) -> Vec<f64> {
    let n = x.len();
    let (first, last) = (x[0], x[n - 1]);
    let mut ext = Vec::with_capacity(n + 2 * pad);
    ext.extend((0..pad).map(|j| 2.0 * first - x[pad - j]));
    ext.extend_from_slice(x);
    ext.extend((0..pad).map(|j| 2.0 * last - x[n - 2 - j]));
    ext
}

/// One second-order section over `L` buffers in place, direct form II
/// transposed (`y = b0 u + z0`, `z0 = b1 u - a1 y + z1`, `z1 = b2 u - a2 y`),
/// from the state `zi * x0` of each lane.
fn section_pass<const L: usize>(
    s: &[f64; 6],
    zi: [f64; 2],
    x0: [f64; L],
    bufs: &mut [&mut [f64]; L],
    reverse: bool,
) {
    let [b0, b1, b2, _, a1, a2] = *s;
    let mut z0: [f64; L] = x0.map(|x| zi[0] * x);
    let mut z1: [f64; L] = x0.map(|x| zi[1] * x);
    let n = bufs[0].len();
    let mut step = |i: usize| {
        for l in 0..L {
            let u = bufs[l][i];
            let y = b0 * u + z0[l];
            z0[l] = (b1 * u + z1[l]) - a1 * y;
            z1[l] = b2 * u - a2 * y;
            bufs[l][i] = y;
        }
    };
    if reverse {
        (0..n).rev().for_each(&mut step);
    } else {
        (0..n).for_each(&mut step);
    }
}

/// The filter a criterion asks for, as written in a criteria set.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum FilterSpec {
    /// Zero-phase (forward-backward) Butterworth low-pass. The effective
    /// magnitude is `|H|^2` of an `order` filter, -6 dB at `cutoff_hz`.
    Butterworth {
        /// The order of the design (the zero-phase result has twice its
        /// attenuation).
        order: usize,
        /// The cut-off \[Hz\].
        cutoff_hz: f64,
    },
}

impl FilterSpec {
    /// The filter designed for sampling rate `fs_hz`.
    pub fn design(&self, fs_hz: f64) -> Result<Sos> {
        match *self {
            FilterSpec::Butterworth { order, cutoff_hz } => {
                butterworth_lowpass(order, cutoff_hz, fs_hz)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_designs_are_refused() {
        assert!(butterworth_lowpass(0, 10.0, 1000.0).is_err());
        assert!(butterworth_lowpass(4, 500.0, 1000.0).is_err());
        assert!(butterworth_lowpass(4, -1.0, 1000.0).is_err());
        assert!(butterworth_lowpass(17, 10.0, 1000.0).is_err());
    }

    #[test]
    fn odd_order_has_a_first_order_section() {
        let sos = butterworth_lowpass(3, 100.0, 1000.0).unwrap();
        assert_eq!(sos.sections.len(), 2);
        assert_eq!(sos.sections[1][2], 0.0);
        assert_eq!(sos.sections[1][5], 0.0);
        assert_eq!(sos.padlen(), 12);
    }

    #[test]
    fn too_short_a_signal_is_an_error() {
        let sos = butterworth_lowpass(4, 10.0, 1000.0).unwrap();
        assert_eq!(
            sos.filtfilt(&[0.0; 15]),
            Err(CriteriaError::TooShortForFilter {
                samples: 15,
                padlen: 15
            })
        );
        assert!(sos.filtfilt(&[0.0; 16]).is_ok());
    }
}
