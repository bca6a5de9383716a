//! derail's evaluation core: derailment indices, their theoretical limits,
//! sliding windows, exceedance durations, filters and criteria sets, after
//! Ishida & Matsuo, "Safety Criteria for Evaluation of Railway Vehicle
//! Derailment", QR of RTRI 40(1), 1999 (`docs/paper.md`, restated in
//! `docs/paper.md`).
//!
//! Pure numerics: functions take slices and plain structs and return plain
//! structs. Nothing here reads files, prints or knows about JSON; see
//! `derail-io` for records on disk and `derail-cli` for the terminal.
//! Units and signs: [`convention`].
//!
//! # The pipeline ([`evaluate()`])
//! ```text
//! Record ──check──> time base, running distance (distance channel, or speed integrated)
//!        ──K──────> static wheel loads per axle (given Q0, a stretch, or a standstill)
//!        ──plan───> each criterion: inputs present? its limit per wheel / axle
//!                   (constant, by flange angle, Nadal eq. 1, Weinstock eq. 3, eq. 2);
//!                   criteria grouped into chains, one per filter setting
//!        ──chain──> optional zero-phase Butterworth on Y and Q (filter.rs), then one
//!                   fused pass per axle, axles in parallel (kernel.rs):
//!                     Y/Q with an explicit unloaded state, dQ/Q0, maxima (indices.rs)
//!                     exceedance runs with interpolated crossings, t0 (duration.rs)
//!                     sliding means over distance or time windows (window.rs)
//!                     axle sums |Y/Q|_L + |Y/Q|_R where both wheels are loaded
//!        ──judge──> verdicts (verdict.rs), or an error naming what is missing
//! ```
//! The result ([`Evaluation`]) carries every index with where it occurs, the
//! configuration actually used (filters with their sections, windows,
//! thresholds), the exceedance events, and on request the derived series.
//!
//! # Criteria sets
//! Sets are data ([`CriteriaSet`], TOML): the RTRI sets of the paper ship in
//! the crate (`rtri-dynamic`, `rtri-quasistatic`, `rtri-turnout`,
//! `rtri-unbalance`; [`CriteriaSet::builtin`]), and users load their own with
//! [`CriteriaSet::from_toml_str`]. The RTRI sets evaluate instantaneous values
//! as the paper does: no filter unless a set asks for one.
//!
//! # Unloaded wheels
//! A wheel is unloaded at a sample when `Q <= q_eps` (default 1 % of Q0,
//! [`UnloadedThreshold`]). Its Y/Q is then [`Ratio::Unloaded`], never a
//! number: it stays out of maxima, sliding means and axle sums (which report
//! it separately), and counts as time above the limit in runs (paper section
//! 4.2.2 (3)).

pub mod convention;
pub mod engine;
pub mod error;
pub mod evaluation;
pub mod formulas;
pub mod judge;
pub mod pipeline;
pub mod record;
pub mod sets;
pub mod vehicle;

pub use sets::criteria_set::{
    Comparison, Confidence, CriteriaSet, Criterion, DurationRule, LimitSense, UnloadedPolicy,
    builtin_names,
};
pub use formulas::duration::{Run, RunPeak, RunSummary, exceedance_runs};
pub use error::{CriteriaError, Result, SetsError};
pub use pipeline::{EvalConfig, evaluate, evaluate_sets};
pub use evaluation::{
    AxleResult, ChainResult, ConfigUsed, Evaluation, Event, FilterUsed, SamplePeak, SetInfo,
    Skipped, StaticLoadOrigin, Subject, Unbalance, Verdict, WheelResult, WheelRuns, WheelSeries,
};
pub use formulas::filter::{FilterSpec, Sos, butterworth_lowpass};
pub use formulas::indices::{Ratio, UnloadedThreshold, axle_sum, derailment_quotient, wheel_load_reduction};
pub use sets::limit_rule::{FlangeStep, LimitRule, WheelLoadReductionLimit, ZoneLimit};
pub use formulas::limits::{
    FlangeClimbCase, lambda_non_flanging, nadal, weinstock, wheel_load_reduction_limit,
};
pub use formulas::position::{PositionSource, running_distance};
pub use sets::quantity::{Labels, Quantity, Scope};
pub use record::{AuxChannel, Position, Record, Side, WheelChannels, WheelId};
pub use sets::sections::{Section, TrackSection, ZoneSections};
pub use engine::signal_pass::{SignalResult, SignalRuns};
pub use engine::signals::SignalSubject;
pub use formulas::statistic::{PercentileMethod, Statistic, ZoneStatistic, percentile};
pub use formulas::unbalance::{StaticLoadSource, unbalance_ratio};
pub use vehicle::Bogie;
pub use formulas::window::{
    Domain, Reducer, WindowMean, WindowPeak, WindowSpec, WindowSummary, WindowValue, sliding_mean,
};
pub use sets::zones::{Condition, ZoneDef};
