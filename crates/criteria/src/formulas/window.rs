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
//! # Cost
//! One pass, O(1) work per sample (`sliding.rs`): running sums of the
//! integral and the loaded length (prefix sums in streaming form), taken in
//! vector lanes between window edges; at each edge (rare) their values are
//! interpolated and kept in a queue of the open windows. Where each edge
//! falls among the samples is found once per record, for all wheels.

use crate::error::{CriteriaError, Result};
use crate::formulas::indices::Ratio;
use crate::engine::sliding::{SlidingMean, UNLOADED, WindowGrid};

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
    pub fn name(self) -> &'static str {
        match self {
            Domain::Time => "time",
            Domain::Distance => "distance",
        }
    }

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
    pub domain: Domain,
    /// Window length \[m or s\].
    pub length: f64,
    /// Advance between consecutive windows \[m or s\].
    pub step: f64,
    #[serde(default)]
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
    pub fn problem(&self) -> Option<String> {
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
    Defined { mean: f64, loaded_fraction: f64 },
    /// Less than half the window is loaded: no meaningful mean.
    Undefined { loaded_fraction: f64 },
}

/// One window of a sliding-mean series.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct WindowMean {
    /// Window start \[m or s\].
    pub start: f64,
    /// Window centre \[m or s\], where the value is reported.
    pub centre: f64,
    pub value: WindowValue,
}

/// The highest defined window mean and where its window lies.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct WindowPeak {
    pub mean: f64,
    pub start: f64,
    pub centre: f64,
    pub end: f64,
}

/// What a sliding mean over a whole record amounts to.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct WindowSummary {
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

/// The sliding mean of a whole series (each sample's position and Y/Q).
/// The evaluation pipeline runs the same accumulator fused with the other
/// indices; this is the stand-alone form.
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
    let grid = WindowGrid::new(spec, position)?;
    let mut acc = SlidingMean::new(&grid, true);
    let vals: Vec<f64> = values
        .iter()
        .map(|r| r.value().unwrap_or(UNLOADED))
        .collect();
    let all_loaded = values.iter().all(|r| !r.is_unloaded());
    acc.feed(
        1,
        (position[0], vals[0]),
        &position[1..],
        &vals[1..],
        all_loaded,
    );
    let (summary, series) = acc.finish();
    Ok((summary, series.unwrap_or_default()))
}
