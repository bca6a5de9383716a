//! derail's evaluation core: derailment indices, their theoretical limits,
//! sliding windows, exceedance durations, filters and criteria sets, after
//! Ishida & Matsuo, "Safety Criteria for Evaluation of Railway Vehicle
//! Derailment", QR of RTRI 40(1), 1999 (restated in `docs/paper.md`).
//!
//! Pure numerics: functions take slices and plain structs and return plain
//! structs. Nothing here reads files, prints or knows about JSON; see
//! `derail-io` for records on disk and `derail-cli` for the terminal.
//! Units and signs: [`convention`].
//!
//! # The rooms of the crate (`src/`, `docs/architecture.md`)
//! * `record.rs`, `convention.rs`, `vehicle.rs`, `error.rs`: what goes in
//!   (the record in SI and one sign convention, bogies and static loads) and
//!   what can go wrong; `evaluation.rs`: what comes out.
//! * `formulas/`: the paper's and the standards' definitions, written out
//!   plainly over whole channels, each citing its equation or clause.
//! * `sets/`: criteria sets as data: the schema, TOML, checks, limit rules,
//!   quantities, test zones and sections, the built-in presets.
//! * `engine/`: how a record is run fast: the plan, the chains and their
//!   tasks, the fused block passes, vector lanes, streamed filters, derived
//!   channels. Its results equal the formulas' (`tests/engine_equals_formulas.rs`).
//! * `judge/`: from results to verdicts: runs, inverse time, zones.
//! * `pipeline.rs`: [`evaluate()`] and [`evaluate_sets()`], which tie them up.
//!
//! Each room uses only the rooms above it in this list (`record.rs` ...
//! before `formulas/`, `sets/`, `evaluation.rs`, `engine/`, `judge/`,
//! `pipeline.rs`); no two files import each other (`crates/cli/tests/layout.rs`).
//!
//! # The pipeline ([`evaluate()`])
//! ```text
//! Record ──check──> time base, running distance (distance channel, or speed
//!        │          integrated; engine/time_base.rs, formulas/position.rs)
//!        ──K──────> static wheel loads per axle (given Q0, a stretch, or a
//!        │          standstill; engine/static_loads.rs, formulas/unbalance.rs)
//!        ──plan───> each criterion: inputs present? its limit per wheel / axle
//!        │          (constant, by flange angle, Nadal eq. 1, Weinstock eq. 3,
//!        │          eq. 2; sets/limit_rule.rs, formulas/limits.rs); criteria
//!        │          grouped into chains, one per filter setting, merged over the
//!        │          sets (engine/plan*.rs, engine/merge.rs)
//!        ──chain──> optional zero-phase Butterworth on Y and Q (engine/filter/,
//!        │          formulas/filter.rs), then one fused pass per axle, axles in
//!        │          parallel (engine/kernel.rs, engine/chain*.rs):
//!        │            Y/Q with an explicit unloaded state, dQ/Q0, maxima
//!        │              (formulas/indices.rs)
//!        │            exceedance runs with interpolated crossings, t0
//!        │              (formulas/duration.rs, engine/run_tracker.rs)
//!        │            sliding means over distance or time windows
//!        │              (formulas/window.rs, engine/sliding.rs)
//!        │            axle sums |Y/Q|_L + |Y/Q|_R where both wheels are loaded
//!        │          and the derived channels of the other standards
//!        │          (formulas/derived.rs, engine/signal_pass.rs)
//!        ──judge──> verdicts (judge/), or an error naming what is missing
//! ```
//! The result ([`Evaluation`]) carries every index with where it occurs, the
//! configuration actually used (filters with their sections, windows,
//! thresholds), the exceedance events, and on request the derived series.
//!
//! # Criteria sets
//! Sets are data ([`CriteriaSet`], TOML): the RTRI sets of the paper and the
//! other standards' presets ship in the crate ([`CriteriaSet::builtin`],
//! [`builtin_names`]), and users load their own with
//! [`CriteriaSet::from_toml_str`]. The RTRI sets evaluate instantaneous
//! values as the paper does: no filter unless a set asks for one.
//!
//! # Unloaded wheels
//! A wheel is unloaded at a sample when `Q <= q_eps` (default 1 % of Q0,
//! [`UnloadedThreshold`]). Its Y/Q is then [`Ratio::Unloaded`], never a
//! number: it stays out of maxima, sliding means and axle sums (which report
//! it separately), and counts as time above the limit in runs (paper section
//! 4.2.2 (3)).

#![warn(missing_docs, unreachable_pub)]

pub mod convention;
mod engine;
mod error;
mod evaluation;
mod formulas;
mod judge;
mod pipeline;
mod record;
mod sets;
mod vehicle;

pub use engine::time_base::running_distance;
pub use error::{CriteriaError, Result, SetsError};
pub use evaluation::{
    AxleResult, ChainResult, ConfigUsed, Evaluation, Event, FilterUsed, SamplePeak, SetInfo,
    SignalResult, SignalRuns, SignalSubject, Skipped, StaticLoadOrigin, Subject, Unbalance,
    Verdict, WheelResult, WheelRise, WheelRuns, WheelSeries,
};
pub use formulas::comparison::{Comparison, LimitSense};
pub use formulas::derived::{
    Fraction, net_axle_lv, track_shift_force, truck_side_lv, truck_side_vertical,
    wheel_load_reduction_fraction, wheel_vertical_load_ratio,
};
pub use formulas::duration::{Run, RunPeak, RunSummary, exceedance_runs};
pub use formulas::filter::{FilterSpec, Sos, butterworth_lowpass};
pub use formulas::indices::{
    Ratio, UnloadedThreshold, axle_sum, derailment_quotient, either_unloaded_time, unloaded_time,
    wheel_load_reduction,
};
pub use formulas::limits::{
    FlangeClimbCase, lambda_non_flanging, nadal, weinstock, wheel_load_reduction_limit,
};
pub use formulas::margin::{Threshold, margin_runs};
pub use formulas::position::PositionSource;
pub use formulas::rise::{DEFAULT_CLIMB_RISE, RiseStatistics, rise_channel, rise_statistics};
pub use formulas::statistic::{PercentileMethod, Statistic, ZoneStatistic, percentile};
pub use formulas::unbalance::{StaticLoadSource, unbalance_ratio};
pub use formulas::window::{
    Domain, Reducer, WindowMean, WindowPeak, WindowSpec, WindowSummary, WindowValue, sliding_mean,
};
pub use pipeline::{EvalConfig, evaluate, evaluate_sets, wheel_rises};
pub use record::{AuxChannel, Position, Record, Side, WheelChannels, WheelId};
pub use sets::criteria_set::{CriteriaSet, builtin_names};
pub use sets::criterion::{Confidence, Criterion, DurationRule, UnloadedPolicy};
pub use sets::limit_rule::{FlangeStep, LimitRule, WheelLoadReductionLimit, ZoneLimit};
pub use sets::quantity::{Labels, Quantity};
pub use sets::sections::{Section, TrackSection, ZoneSections};
pub use sets::zones::{Condition, ZoneDef};
pub use vehicle::Bogie;
