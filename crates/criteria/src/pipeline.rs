//! The pipeline: a [`Record`] and a [`CriteriaSet`] in, an [`Evaluation`] out.
//!
//! 1. check the record (lengths, static loads, flange angles);
//! 2. running distance from the distance or speed channel, checking the time
//!    base on the way (`engine/time_base.rs`);
//! 3. static wheel loads and K per axle, when known or needed
//!    (`engine/static_loads.rs`);
//! 4. plan: each criterion's inputs and limits, grouped into processing
//!    chains, one per filter setting (`engine/plan_criteria.rs`);
//! 5. the chains, merged over the sets (`engine/merge.rs`), run over the
//!    record (`engine/chain.rs`): filter Y and Q if asked (zero-phase,
//!    before the ratio), then the fused pass per axle, axles in parallel,
//!    and the derived channels;
//! 6. verdicts, per set (`judge/`); the per-sample series go to the sets
//!    that draw them (`engine/merge.rs`, `series_shares`).

use rayon::prelude::*;

use crate::engine::chain::{ChainInputs, run_chains, window_grids};
use crate::engine::merge::{merge, project, series_shares};
use crate::engine::plan::{Context, Plan};
use crate::engine::plan_criteria::plan;
use crate::engine::signals::SignalInputs;
use crate::engine::static_loads::static_unbalance;
use crate::engine::time_base::running_distance;
use crate::error::{CriteriaError, Result, SetsError};
use crate::evaluation::{
    ChainResult, ConfigUsed, Evaluation, SetInfo, Skipped, Unbalance, Verdict, WheelRise,
};
use crate::formulas::indices::UnloadedThreshold;
use crate::formulas::position::PositionSource;
use crate::formulas::rise::{rise_channel, rise_statistics};
use crate::formulas::unbalance::StaticLoadSource;
use crate::judge::verdict::judge;
use crate::record::{Record, WheelId};
use crate::sets::criteria_set::CriteriaSet;
use crate::sets::quantity::{Quantity, Scope};
use crate::sets::sections::{Track, TrackSection};
use crate::vehicle::{Bogie, StaticLoads};

/// How to evaluate, beyond what the criteria set says.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct EvalConfig {
    /// When a wheel counts as unloaded (default 1 % of Q0).
    pub unloaded: UnloadedThreshold,
    /// An explicit Y/Q limit that replaces flange-angle tables
    /// (e.g. `--yq-limit` on the command line).
    pub yq_limit: Option<f64>,
    /// Where the static wheel loads of K come from.
    pub static_loads: StaticLoadSource,
    /// Whether to materialise the derived series (Y/Q, dQ/Q0, axle sums,
    /// sliding means) in the result.
    pub series: bool,
    /// Measured static wheel loads \[N\] (a weighing of the vehicle, from the
    /// channel map or the file's metadata). When both wheels of an axle have
    /// one, K uses them in preference to the nominal Q0 (which is the same
    /// for both wheels when only an axle load is known) under
    /// [`StaticLoadSource::Auto`] and [`StaticLoadSource::Given`].
    pub measured_static_loads: Vec<(WheelId, f64)>,
    /// Which axles form each bogie, for the truck-side quantities; `None`
    /// for the default pairs (axles 1-2 bogie 1, 3-4 bogie 2, ...).
    pub bogies: Option<Vec<Bogie>>,
    /// The auxiliary channel with the curve radius \[m\] or the curvature
    /// \[1/m\] (by its unit); `None` looks for `curvature`, `radius`,
    /// `curve_radius` (`sections.rs`).
    pub track_channel: Option<String>,
    /// Test sections the user gives (running distance and radius), used as
    /// they are instead of sections found from the radius channel.
    pub sections: Option<Vec<TrackSection>>,
    /// Columns of the file named like a track channel (`curvature`,
    /// `radius`, `curve_radius`) that were not read because the file gives
    /// no unit for them (a CSV column never does): the zoned criteria's
    /// "not judged" says so and how to give the unit.
    pub unread_track_columns: Vec<String>,
}

/// Evaluates `record` against `set`. Errors name the wheel, axle, criterion
/// or sample that stopped the evaluation.
pub fn evaluate(record: &Record, set: &CriteriaSet, config: &EvalConfig) -> Result<Evaluation> {
    let mut all = evaluate_sets(record, std::slice::from_ref(set), config).map_err(|e| e.error)?;
    Ok(all.pop().expect("one evaluation per set"))
}

/// Evaluates `record` against several sets at once: their chains are merged
/// by filter setting (`merge.rs`), so each filter and each pass over the
/// record runs once for all of them. Each set's [`Evaluation`] is the one
/// [`evaluate`] gives for it alone, except that the per-sample series (with
/// [`EvalConfig::series`]) go only to the first set using each chain.
pub fn evaluate_sets(
    record: &Record,
    sets: &[CriteriaSet],
    config: &EvalConfig,
) -> std::result::Result<Vec<Evaluation>, SetsError> {
    let in_set = |set: &CriteriaSet| {
        let name = set.name.clone();
        move |error| SetsError {
            set: Some(name),
            error,
        }
    };
    for set in sets {
        set.validate().map_err(in_set(set))?;
    }
    check_record(record)?;
    if let Some(v) = config.yq_limit.filter(|v| !v.is_finite()) {
        return Err(
            CriteriaError::InvalidConfig(format!("explicit Y/Q limit {v} is not finite")).into(),
        );
    }
    if let Some(name) = &config.track_channel
        && !record.aux.iter().any(|a| &a.name == name)
    {
        let have: Vec<&str> = record.aux.iter().map(|a| a.name.as_str()).collect();
        return Err(CriteriaError::InvalidConfig(format!(
            "track channel `{name}` is not in the record (its auxiliary channels: {})",
            if have.is_empty() {
                "none".to_string()
            } else {
                have.join(", ")
            }
        ))
        .into());
    }
    let (position, distance) = running_distance(record)?;
    let needs_k = sets
        .iter()
        .flat_map(|s| &s.criteria)
        .any(|c| c.quantity == Quantity::KRatio);
    let unbalance = static_unbalance(
        record,
        config.static_loads,
        &config.measured_static_loads,
        needs_k,
    );
    let q_eps: Vec<Result<f64>> = record
        .wheels
        .iter()
        .map(|w| config.unloaded.resolve(w.id, w.q0))
        .collect();
    let eps_or_zero: Vec<f64> = q_eps.iter().map(|e| *e.as_ref().unwrap_or(&0.0)).collect();
    let bogies = match &config.bogies {
        Some(b) => b.clone(),
        None => Bogie::pairs(&record.axles()),
    };
    let signal_inputs = SignalInputs {
        record,
        loads: StaticLoads {
            record,
            measured: &config.measured_static_loads,
        },
        bogies: &bogies,
        q_eps: &eps_or_zero,
    };
    let track = Track::new(
        record,
        distance.as_deref(),
        config.track_channel.as_deref(),
        config.sections.as_deref(),
        &config.unread_track_columns,
    );
    let cx = Context {
        record,
        has_distance: distance.is_some(),
        yq_limit: config.yq_limit,
        signals: &signal_inputs,
        track: &track,
    };
    let plans = sets
        .iter()
        .map(|set| plan(set, &cx).map_err(in_set(set)))
        .collect::<std::result::Result<Vec<_>, _>>()?;
    let q_eps: Vec<f64> = if plans.iter().all(|p| p.chains.is_empty()) {
        Vec::new()
    } else {
        q_eps.into_iter().collect::<Result<Vec<_>>>()?
    };
    let known_k: Vec<(u32, Unbalance)> = unbalance
        .iter()
        .filter_map(|(a, k)| k.as_ref().ok().map(|k| (*a, *k)))
        .collect();
    let merged = merge(&plans, record.wheels.len());
    let grids = window_grids(&merged.chains, record, distance.as_deref())?;
    let inputs = ChainInputs {
        record,
        s: distance.as_deref(),
        q_eps: &q_eps,
        series: config.series,
        known_k: &known_k,
        grids: &grids,
    };
    let mut results = run_chains(&inputs, &merged.chains)?;
    let shares = series_shares(&plans, &merged.map, results.len());
    // Each set's view of the chains (in order: the series move to the last
    // set that needs them), then the sets judged in parallel.
    let views: Vec<Vec<ChainResult>> = plans
        .iter()
        .zip(&merged.map)
        .zip(shares)
        .map(|((plan, map), shares)| {
            plan.chains
                .iter()
                .zip(map)
                .zip(shares)
                .map(|((local, &g), share)| {
                    project(&mut results[g], &merged.chains[g], local, share)
                })
                .collect()
        })
        .collect();
    sets.par_iter()
        .zip(&plans)
        .zip(views)
        .map(|((set, plan), chains)| {
            let judged = judge(set, plan, &chains, &unbalance).map_err(in_set(set))?;
            Ok(assemble(
                set, plan, record, config, position, chains, &known_k, judged, &bogies,
            ))
        })
        .collect()
}

/// One set's [`Evaluation`] from its plan and its chains' results.
#[allow(clippy::too_many_arguments)]
fn assemble(
    set: &CriteriaSet,
    plan: &Plan,
    record: &Record,
    config: &EvalConfig,
    position: PositionSource,
    chains: Vec<ChainResult>,
    known_k: &[(u32, Unbalance)],
    (verdicts, skipped): (Vec<Verdict>, Vec<Skipped>),
    bogies: &[Bogie],
) -> Evaluation {
    let windows = plan
        .chains
        .iter()
        .flat_map(|c| c.windows.iter().chain(&c.signal_windows).copied())
        .fold(Vec::new(), |mut acc, w| {
            if !acc.contains(&w) {
                acc.push(w);
            }
            acc
        });
    let uses_bogies = set
        .criteria
        .iter()
        .any(|c| c.quantity.scope() == Scope::TruckSide);
    Evaluation {
        set: SetInfo {
            name: set.name.clone(),
            title: set.title.clone(),
            standard: set.standard.clone(),
            edition: set.edition.clone(),
            clause: set.clause.clone(),
            confidence: set.confidence,
            labels: set.labels,
            unconfirmed: set.unconfirmed.clone(),
        },
        samples: record.len(),
        duration_s: record.duration(),
        config: ConfigUsed {
            unloaded: config.unloaded,
            yq_limit_override: config.yq_limit,
            position,
            windows,
            static_loads: config.static_loads,
        },
        chains,
        unbalance: known_k.to_vec(),
        verdicts,
        skipped: plan.skipped.iter().cloned().chain(skipped).collect(),
        zones: plan.zones.clone(),
        bogies: if uses_bogies {
            bogies.to_vec()
        } else {
            Vec::new()
        },
    }
}

/// The rise of every wheel of `record` that has a rise channel (the
/// auxiliary channel `Z1L` of wheel 1L, in m), for the climb threshold
/// `threshold` \[m\], wheels in the record's order; distances are the
/// record's running distance (none without a position channel). A rise
/// channel of another unit, length or with a value that is not finite is an
/// error naming it.
pub fn wheel_rises(record: &Record, threshold: f64) -> Result<Vec<WheelRise>> {
    if !(threshold.is_finite() && threshold > 0.0) {
        return Err(CriteriaError::InvalidConfig(format!(
            "climb rise threshold {threshold} m must be a positive, finite length"
        )));
    }
    let mut out = Vec::new();
    let mut distance = None;
    for w in &record.wheels {
        let channel = rise_channel(w.id);
        let Some(aux) = record.aux(&channel) else {
            continue;
        };
        let bad = |detail: String| CriteriaError::RiseChannel {
            channel: channel.clone(),
            detail,
        };
        if aux.unit != "m" {
            return Err(bad(format!(
                "unit {:?}: a wheel rise is a length (m)",
                aux.unit
            )));
        }
        if aux.values.len() != record.len() {
            return Err(bad(format!(
                "{} samples, the time base has {}",
                aux.values.len(),
                record.len()
            )));
        }
        if let Some(i) = aux.values.iter().position(|z| !z.is_finite()) {
            return Err(bad(format!(
                "sample {i}: value {} is not a finite number",
                aux.values[i]
            )));
        }
        // The running distance once, for the first wheel that needs it.
        if distance.is_none() {
            distance = Some(running_distance(record)?.1);
        }
        let s = distance.as_ref().and_then(|d| d.as_deref());
        if let Some(statistics) = rise_statistics(&record.time, s, &aux.values, threshold) {
            out.push(WheelRise {
                wheel: w.id,
                channel,
                statistics,
            });
        }
    }
    Ok(out)
}

/// Lengths, static loads and flange angles of a record (the time base is
/// checked with the running distance).
fn check_record(record: &Record) -> Result<()> {
    let n = record.len();
    if n == 0 {
        return Err(CriteriaError::EmptyRecord);
    }
    if record.wheels.is_empty() {
        return Err(CriteriaError::NoWheels);
    }
    for (i, w) in record.wheels.iter().enumerate() {
        if record.wheels[..i].iter().any(|o| o.id == w.id) {
            return Err(CriteriaError::InvalidConfig(format!(
                "wheel {} appears twice in the record",
                w.id
            )));
        }
        for (channel, len) in [("Y", w.y.len()), ("Q", w.q.len())] {
            if len != n {
                return Err(CriteriaError::LengthMismatch {
                    wheel: Some(w.id),
                    channel,
                    len,
                    expected: n,
                });
            }
        }
        if let Some(q0) = w.q0.filter(|q0| !(q0.is_finite() && *q0 > 0.0)) {
            return Err(CriteriaError::Q0Invalid { wheel: w.id, q0 });
        }
        if let Some(a) = w
            .flange_angle
            .filter(|a| !(a.is_finite() && *a > 0.0 && *a < std::f64::consts::FRAC_PI_2))
        {
            return Err(CriteriaError::InvalidConfig(format!(
                "wheel {}: flange angle {} deg must lie strictly between 0 and 90 deg",
                w.id,
                a.to_degrees()
            )));
        }
    }
    Ok(())
}
