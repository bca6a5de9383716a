//! Sliding mean over a distance or a time window (paper section 2: the
//! European 2 m window advanced in 0.5 m steps, ORE C138; section 4.2.3: a
//! time window at speed).
//!
//! # Definition
//! Windows are `[s0 + k step, s0 + k step + length]` for `k = 0, 1, ...` while
//! the window fits in the record (`s0` = the first sample's position). The
//! value of a window is the position-weighted mean
//! `(1 / L_loaded) * integral of f ds` over the window, with the integral taken
//! by the trapezoid rule between samples and by linear interpolation at the
//! window edges, so the result does not depend on how the samples fall.
//! The value is reported at the window centre.
//!
//! # Unloaded samples
//! A sample interval counts only when the wheel is loaded at both of its ends;
//! other intervals are left out of the integral *and* of the loaded length
//! `L_loaded`, so the mean is renormalised over the loaded part. A window that
//! lost any length this way is *partial* (flagged); one with less than half its
//! length loaded has no defined value ([`WindowValue::Undefined`]). Y/Q is
//! averaged ratio first (the mean of instantaneous Y/Q), as in EN practice
//! (`docs/presets-sources.md` §2.4).
//!
//! # Here and in the evaluation
//! [`sliding_mean`] is the definition written out window by window. The
//! evaluation computes the same windows in one pass, O(1) work per sample
//! (`engine/sliding.rs`): running sums of the integral and the loaded
//! length (prefix sums in streaming form), taken in vector lanes between
//! window edges; at each edge their values are interpolated and kept in a
//! queue of the open windows. Both count and value the windows with
//! [`window_count`] and [`window_value`]; the means agree to the rounding of
//! the running sums (the property tests check it).

use crate::error::{CriteriaError, Result};
use crate::formulas::indices::Ratio;

/// The axis a window or a duration is measured along.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Domain {
    /// Seconds of the time base.
    Time,
    /// Metres of running distance.
    Distance,
}

impl Domain {
    /// `time` or `distance`.
    pub fn name(self) -> &'static str {
        match self {
            Domain::Time => "time",
            Domain::Distance => "distance",
        }
    }

    /// `s` or `m`.
    pub fn unit(self) -> &'static str {
        match self {
            Domain::Time => "s",
            Domain::Distance => "m",
        }
    }
}

/// How the samples of one window are reduced to one value.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, Default, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "snake_case")]
pub enum Reducer {
    /// The position-weighted mean described in the module docs.
    #[default]
    Mean,
    /// The root mean square: the square root of the same mean of the
    /// squared values (derived quantities only; EN 14363's sliding rms of
    /// the track shift force for stability).
    Rms,
}

/// A sliding window: where it slides, how long it is, how far it steps.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WindowSpec {
    /// Along time or running distance.
    pub domain: Domain,
    /// Window length \[m or s\].
    pub length: f64,
    /// Advance between consecutive windows \[m or s\].
    pub step: f64,
    #[serde(default)]
    /// How a window's samples become its value (mean or rms).
    pub reducer: Reducer,
}

impl WindowSpec {
    /// The European Y/Q window: 2 m long, advanced by 0.5 m (paper section 2).
    pub const EUROPEAN_2M: WindowSpec = WindowSpec {
        domain: Domain::Distance,
        length: 2.0,
        step: 0.5,
        reducer: Reducer::Mean,
    };

    /// A reason why the spec is unusable, if any.
    pub(crate) fn problem(&self) -> Option<String> {
        if !(self.length.is_finite() && self.length > 0.0) {
            Some(format!("window length {} must be positive", self.length))
        } else if !(self.step.is_finite() && self.step > 0.0) {
            Some(format!("window step {} must be positive", self.step))
        } else {
            None
        }
    }
}

/// The value of one window.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum WindowValue {
    /// At least half the window is loaded. `loaded_fraction < 1` marks a
    /// partial window whose mean is renormalised over the loaded length.
    Defined {
        /// The mean (or rms) over the loaded length, in the quantity's unit.
        mean: f64,
        /// The loaded part of the window's length, 0.5 to 1.
        loaded_fraction: f64,
    },
    /// Less than half the window is loaded: no meaningful mean.
    Undefined {
        /// The loaded part of the window's length, below 0.5.
        loaded_fraction: f64,
    },
}

/// One window of a sliding-mean series.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct WindowMean {
    /// Window start \[m or s\].
    pub start: f64,
    /// Window centre \[m or s\], where the value is reported.
    pub centre: f64,
    /// The window's value.
    pub value: WindowValue,
}

/// The highest defined window mean and where its window lies.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct WindowPeak {
    /// The mean (or rms), in the quantity's unit.
    pub mean: f64,
    /// Window start \[m or s\].
    pub start: f64,
    /// Window centre \[m or s\].
    pub centre: f64,
    /// Window end \[m or s\].
    pub end: f64,
}

/// What a sliding mean over a whole record amounts to.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct WindowSummary {
    /// The window.
    pub spec: WindowSpec,
    /// Number of windows that fit in the record.
    pub windows: usize,
    /// Windows that lost some length to unloaded samples (value renormalised).
    pub partial: usize,
    /// Windows less than half loaded (no value).
    pub undefined: usize,
    /// The maximum over defined windows; `None` if no window is defined.
    pub max: Option<WindowPeak>,
}

/// Relative slack on window lengths and loaded fractions, for the rounding
/// of sums (a window loaded over exactly half its length is defined, and a
/// window that ends within it past the last sample still fits).
pub(crate) const FULL_TOLERANCE: f64 = 1e-9;

/// How many windows of `spec` fit in a record spanning `span` \[m or s\]
/// (windows `[s0 + k step, s0 + k step + length]` while the window fits); an
/// error when the spec is unusable or not even one window fits.
pub(crate) fn window_count(spec: &WindowSpec, span: f64) -> Result<usize> {
    if let Some(p) = spec.problem() {
        return Err(CriteriaError::InvalidConfig(p));
    }
    if span.is_nan() || span < spec.length * (1.0 - FULL_TOLERANCE) {
        return Err(CriteriaError::RecordShorterThanWindow {
            domain: spec.domain.name(),
            unit: spec.domain.unit(),
            record_length: span,
            window_length: spec.length,
        });
    }
    Ok((((span - spec.length) / spec.step).max(0.0) + FULL_TOLERANCE).floor() as usize + 1)
}

/// The value of a window of `length` \[m or s\] whose loaded intervals
/// cover `loaded` of it and hold the integral `area` of the values: their
/// mean over the loaded length when at least half the window is loaded.
/// Also whether the window is partial (lost any length to unloaded samples).
#[inline]
pub(crate) fn window_value(area: f64, loaded: f64, length: f64) -> (WindowValue, bool) {
    let fraction = (loaded / length).min(1.0);
    let value = if fraction < 0.5 - FULL_TOLERANCE {
        WindowValue::Undefined {
            loaded_fraction: fraction,
        }
    } else {
        WindowValue::Defined {
            mean: area / loaded,
            loaded_fraction: fraction,
        }
    };
    (value, fraction < 1.0 - FULL_TOLERANCE)
}

/// The sliding windows of `spec` over a whole series, by the definition in
/// the module docs: `position` \[m or s, in `spec.domain`\] of each sample,
/// non-decreasing, and the sample's value (an unloaded sample has none).
/// With [`Reducer::Rms`] each window's value is the root of the mean of the
/// squared values. Returns the summary and every window.
pub fn sliding_mean(
    spec: WindowSpec,
    position: &[f64],
    values: &[Ratio],
) -> Result<(WindowSummary, Vec<WindowMean>)> {
    if position.len() != values.len() || position.is_empty() {
        return Err(CriteriaError::InvalidConfig(format!(
            "sliding mean: {} positions for {} values",
            position.len(),
            values.len()
        )));
    }
    let (s0, s_last) = (position[0], position[position.len() - 1]);
    let windows = window_count(&spec, s_last - s0)?;
    let f: Vec<Option<f64>> = values
        .iter()
        .map(|r| match spec.reducer {
            Reducer::Mean => r.value(),
            Reducer::Rms => r.value().map(|v| v * v),
        })
        .collect();
    let mut summary = WindowSummary {
        spec,
        windows,
        partial: 0,
        undefined: 0,
        max: None,
    };
    let mut series = Vec::with_capacity(windows);
    for k in 0..windows {
        let start = s0 + k as f64 * spec.step;
        let end = start + spec.length;
        let (area, loaded) = integral(position, &f, start, end);
        let (mut value, partial) = window_value(area, loaded, spec.length);
        if let (Reducer::Rms, WindowValue::Defined { mean, .. }) = (spec.reducer, &mut value) {
            *mean = mean.max(0.0).sqrt();
        }
        summary.partial += usize::from(partial);
        let centre = start + 0.5 * spec.length;
        match value {
            WindowValue::Undefined { .. } => summary.undefined += 1,
            WindowValue::Defined { mean, .. } => {
                if summary.max.is_none_or(|m| mean > m.mean) {
                    summary.max = Some(WindowPeak {
                        mean,
                        start,
                        centre,
                        end,
                    });
                }
            }
        }
        series.push(WindowMean {
            start,
            centre,
            value,
        });
    }
    Ok((summary, series))
}

/// The integral of the linear interpolant of `f` over `[a, b]` and the
/// length it covers, over the sample intervals loaded at both ends (the
/// trapezoid rule, each interval clipped to the window).
fn integral(pos: &[f64], f: &[Option<f64>], a: f64, b: f64) -> (f64, f64) {
    let (mut area, mut loaded) = (0.0, 0.0);
    let first = pos.partition_point(|&p| p <= a).max(1);
    for j in first..pos.len() {
        let (sa, sb) = (pos[j - 1], pos[j]);
        if sa >= b {
            break;
        }
        let (Some(fa), Some(fb)) = (f[j - 1], f[j]) else {
            continue;
        };
        let (lo, hi) = (sa.max(a), sb.min(b));
        if hi <= lo {
            continue;
        }
        let at = |x: f64| fa + (fb - fa) * (x - sa) / (sb - sa);
        area += 0.5 * (at(lo) + at(hi)) * (hi - lo);
        loaded += hi - lo;
    }
    (area, loaded)
}
