//! Judging: each planned criterion against the indices of its chain, for
//! every wheel, axle or derived channel, and every test zone it names. A
//! value that cannot be computed is an error, never a pass; unloaded samples
//! fail a criterion whose policy counts them as exceeding, with a note.

use std::collections::BTreeMap;

use crate::sets::criteria_set::CriteriaSet;

use crate::sets::criterion::Criterion;

use crate::sets::quantity::Quantity;

use crate::engine::plan::{Limit, Plan, Planned, Target};
use crate::engine::plan_criteria::zone_unjudged;
use crate::error::{CriteriaError, Result};
use crate::evaluation::SignalResult;
use crate::evaluation::SignalSubject;
use crate::evaluation::{ChainResult, Skipped, Subject, Unbalance, Verdict, WheelResult};
use crate::formulas::comparison::LimitSense;
use crate::formulas::window::{Domain, WindowMean};
use crate::judge::judgement::{Judgement, Outcome, counts_unloaded, undefined_throughout};
use crate::judge::runs::{judge_inverse_time, judge_runs, wheel_runs};
use crate::judge::zones::{sections_with_windows, zone_value};
use crate::record::WheelId;
use crate::sets::limit_rule::LimitRule;

/// The verdicts of a set, and the criteria skipped in zones where none of
/// their windows lies, or too few sections for the one-dimensional method
/// (see [`sections_with_windows`]).
/// Why `c` has nothing to judge in zone `z` from its windows `values`.
fn too_few_windows(
    c: &crate::sets::criterion::Criterion,
    values: &[crate::formulas::window::WindowMean],
    z: &crate::sets::sections::ZoneSections,
) -> Option<String> {
    let n = sections_with_windows(values, c.window.expect("zones have a window").domain, z);
    match c.zone_statistic {
        _ if n == 0 => Some(format!(
            "zone {} ({}): no window of the criterion lies in the record's sections there",
            z.zone, z.condition
        )),
        crate::formulas::statistic::ZoneStatistic::MeanPlusKSigma(_) if n < 2 => Some(format!(
            "zone {} ({}): only {n} section holds a window of the criterion; the one-dimensional method needs at least 2",
            z.zone, z.condition
        )),
        _ => None,
    }
}

pub(crate) fn judge(
    set: &CriteriaSet,
    plan: &Plan,
    chains: &[ChainResult],
    unbalance: &BTreeMap<u32, std::result::Result<Unbalance, String>>,
) -> Result<(Vec<Verdict>, Vec<Skipped>)> {
    let mut out = Vec::new();
    let mut skipped: Vec<Skipped> = Vec::new();
    for p in &plan.planned {
        let c = p.criterion;
        for l in &p.limits {
            if l.zone
                .is_some_and(|z| zone_unjudged(c, &plan.zones[z]).is_some())
            {
                continue; // reported as skipped by the planner
            }
            let chain = p.chain.map(|k| &chains[k]);
            if let (Some(z), Some(chain)) = (l.zone.map(|z| &plan.zones[z]), chain)
                && let Some(values) = zone_window_values(p, l.target, chain)
                && let Some(reason) = too_few_windows(c, values, z)
            {
                if !skipped
                    .iter()
                    .any(|s| s.criterion == c.id && s.reason == reason)
                {
                    skipped.push(Skipped {
                        preset: set.name.clone(),
                        criterion: c.id.clone(),
                        reason,
                        subject: None,
                    });
                }
                continue;
            }
            let (subject, bogie, outcome) = match l.target {
                Target::Wheel(i) => {
                    let w = &chain.expect("wheel criteria have a chain").wheels[i];
                    (Subject::Wheel(w.id), None, judge_wheel(p, w, l, plan)?)
                }
                Target::Axle(axle) => (
                    Subject::Axle(axle),
                    None,
                    judge_axle(p, axle, l.value, chains, unbalance)?,
                ),
                Target::Signal(k) => {
                    let sig = &chain.expect("derived criteria have a chain").signals[k];
                    let (subject, bogie) = signal_subject(sig);
                    (subject, bogie, judge_signal(p, sig, l, plan)?)
                }
            };
            match outcome {
                Outcome::Judged(j) => out.push(verdict(set, c, l, plan, subject, bogie, j)),
                Outcome::NotJudged(reason) => {
                    let v = verdict(set, c, l, plan, subject, bogie, nothing(c));
                    skipped.push(Skipped {
                        preset: set.name.clone(),
                        criterion: c.id.clone(),
                        reason,
                        subject: Some(v.place()),
                    });
                }
            }
        }
    }
    Ok((out, skipped))
}

/// The window values a zoned criterion is judged on, for one target.
fn zone_window_values<'a>(
    p: &Planned,
    target: Target,
    chain: &'a ChainResult,
) -> Option<&'a [WindowMean]> {
    match target {
        Target::Wheel(i) => chain.wheels[i].window_values.get(p.window?)?.as_deref(),
        Target::Signal(k) => {
            let sig = &chain.signals[k];
            let spec = p.criterion.window?;
            let w = sig.windows.iter().position(|w| w.spec == spec)?;
            sig.window_values.get(w).map(Vec::as_slice)
        }
        Target::Axle(_) => None,
    }
}

fn verdict(
    set: &CriteriaSet,
    c: &Criterion,
    l: &Limit,
    plan: &Plan,
    subject: Subject,
    bogie: Option<u32>,
    j: Judgement,
) -> Verdict {
    let pass = j.sense.holds(j.comparison, j.value, j.limit) && j.unloaded_note.is_none();
    let note = match (j.unloaded_note, j.note) {
        (Some(a), Some(b)) => Some(format!("{a}; {b}")),
        (a, b) => a.or(b),
    };
    Verdict {
        preset: set.name.clone(),
        criterion: c.id.clone(),
        subject,
        quantity: c.quantity,
        value: j.value,
        limit: j.limit,
        comparison: j.comparison,
        pass,
        unit: j.unit,
        threshold: j.threshold,
        at_t: j.at.0,
        at_s: j.at.1,
        note,
        sense: j.sense,
        zone: l.zone.map(|z| plan.zones[z].zone.clone()),
        statistic: c.statistic_label(),
        confidence: c.confidence_in(set),
        bogie,
    }
}

/// A placeholder judgement, only to name the subject of a criterion not
/// judged.
fn nothing(c: &Criterion) -> Judgement {
    Judgement::plain(f64::NAN, f64::NAN, c, (None, None))
}

/// A truck side is named by its leading wheel and its bogie.
fn signal_subject(sig: &SignalResult) -> (Subject, Option<u32>) {
    match sig.subject {
        SignalSubject::Wheel(w) => (Subject::Wheel(w), None),
        SignalSubject::Axle(a) => (Subject::Axle(a), None),
        SignalSubject::TruckSide { bogie, side } => {
            let lead = sig.wheels.first().copied().unwrap_or(WheelId::new(0, side));
            (Subject::Wheel(lead), Some(bogie))
        }
    }
}

/// Where a windowed value occurs, as (time, distance).
fn place(domain: Domain, at: Option<f64>) -> (Option<f64>, Option<f64>) {
    match domain {
        Domain::Distance => (None, at),
        Domain::Time => (at, None),
    }
}

/// A criterion judged on window values (zones, order statistics, minima).
fn judge_window_values(
    p: &Planned,
    values: &[WindowMean],
    l: &Limit,
    plan: &Plan,
    who: impl Fn() -> String,
) -> Result<Judgement> {
    let c = p.criterion;
    let domain = c.window.expect("window criteria have a window").domain;
    let zone = l.zone.map(|z| &plan.zones[z]);
    let v = zone_value(c, values, domain, zone).map_err(|reason| {
        CriteriaError::InvalidConfig(format!(
            "{}: criterion `{}`{}: {reason}",
            who(),
            c.id,
            zone.map(|z| format!(" in zone {}", z.zone))
                .unwrap_or_default()
        ))
    })?;
    let mut j = Judgement::plain(v.value, l.value, c, place(domain, v.at));
    if v.unloaded > 0 && counts_unloaded(c) {
        j.unloaded_note = Some(format!(
            "{} windows hold unloaded samples (counted as exceeding)",
            v.unloaded
        ));
    }
    let mut notes = Vec::new();
    if zone.is_some() {
        notes.push(format!("{} sections", v.sections));
    }
    if let Some(sec) = &v.section {
        notes.push(format!(
            "governing section {:.1}..{:.1} m",
            sec.start_s, sec.end_s
        ));
    }
    j.note = (!notes.is_empty()).then(|| notes.join(", "));
    Ok(j)
}

fn judge_wheel(p: &Planned, w: &WheelResult, l: &Limit, plan: &Plan) -> Result<Outcome> {
    let c = p.criterion;
    let limit = l.value;
    let who = format!("wheel {}", w.id);
    // No loaded sample: Y/Q is undefined throughout (spec §2.4); the
    // criteria that count unloaded time judge it, the others cannot.
    if c.quantity == Quantity::Yq
        && w.yq_max.is_none()
        && let Outcome::NotJudged(why) = undefined_throughout(c, limit, &who, "Y/Q", (None, None))
    {
        return Ok(Outcome::NotJudged(why));
    }
    if let LimitRule::InverseTime {
        limit: base,
        below_s,
    } = c.limit
    {
        return Ok(judge_inverse_time(c, w, limit, base, below_s).into());
    }
    match (c.quantity, c.duration, p.window) {
        (Quantity::Yq, Some(rule), _) => {
            let mut j = judge_runs(c, wheel_runs(w, limit), limit, rule, "Y/Q");
            if w.yq_max.is_none() {
                j.unloaded_note = Some(format!(
                    "{who} unloaded at every sample (Y/Q undefined throughout), counted as exceeding"
                ));
            }
            Ok(j.into())
        }
        (Quantity::Yq, None, Some(k)) if c.needs_window_values() => {
            let values = w.window_values[k].as_deref().unwrap_or_default();
            judge_window_values(p, values, l, plan, || format!("wheel {}", w.id)).map(Outcome::from)
        }
        (Quantity::Yq, None, Some(k)) => {
            let summary = &w.windows[k];
            let Some(peak) = summary.max else {
                // Every window less than half loaded: the sliding mean is
                // undefined throughout.
                return Ok(undefined_throughout(
                    c,
                    limit,
                    &who,
                    "the sliding mean of Y/Q (every window less than half loaded)",
                    (None, None),
                ));
            };
            let mut j = Judgement::plain(
                peak.mean,
                limit,
                c,
                place(summary.spec.domain, Some(peak.centre)),
            );
            // An unloaded sample is Y/Q = +inf (paper section 4.2.2 (3), spec
            // §2.4, §9.3): a window holding one exceeds, however little of it
            // is unloaded.
            let touched = summary.undefined + summary.partial;
            if touched > 0 && counts_unloaded(c) {
                j.unloaded_note = Some(format!(
                    "{touched} of {} windows hold unloaded samples ({} less than half loaded; counted as exceeding)",
                    summary.windows, summary.undefined
                ));
            } else if summary.partial > 0 {
                j.note = Some(format!(
                    "{} windows partly unloaded (mean over the loaded length)",
                    summary.partial
                ));
            }
            Ok(j.into())
        }
        (Quantity::Yq, None, None) => {
            let Some(peak) = w.yq_max else {
                return Ok(undefined_throughout(c, limit, &who, "Y/Q", (None, None)));
            };
            Ok(
                Judgement::plain(peak.value, limit, c, (Some(peak.t), peak.s))
                    .with_unloaded(c, "wheel", w.unloaded_s, w.unloaded_samples)
                    .into(),
            )
        }
        (Quantity::DqQ0, ..) => {
            let peak = w.dq_q0_max.ok_or_else(|| CriteriaError::Q0Unknown {
                wheel: w.id,
                needed_for: format!("criterion `{}` (dQ/Q0)", c.id),
            })?;
            Ok(Judgement::plain(peak.value, limit, c, (Some(peak.t), peak.s)).into())
        }
        (q, ..) => Err(CriteriaError::InvalidConfig(format!(
            "criterion `{}`: `{}` is not a wheel quantity",
            c.id,
            q.name()
        ))),
    }
}

fn judge_signal(p: &Planned, sig: &SignalResult, l: &Limit, plan: &Plan) -> Result<Outcome> {
    let c = p.criterion;
    let who = || sig.subject.to_string();
    if let Some(rule) = c.duration {
        let runs = sig
            .runs
            .iter()
            .find(|r| {
                r.summary.limit == l.value && r.sense == c.sense && r.comparison == c.comparison
            })
            .map(|r| r.summary.runs.as_slice())
            .unwrap_or_default();
        let mut j = judge_runs(
            c,
            runs,
            l.value,
            rule,
            c.quantity.symbol(Default::default()),
        );
        if c.quantity.unit() == "N" {
            j.threshold = Some(l.value);
        }
        return Ok(j.into());
    }
    if let Some(spec) = c.window {
        let values = sig
            .windows
            .iter()
            .position(|w| w.spec == spec)
            .map(|k| sig.window_values[k].as_slice())
            .unwrap_or_default();
        return judge_window_values(p, values, l, plan, who).map(Outcome::from);
    }
    let two_sided = c.quantity.two_sided();
    let peak = match c.sense {
        LimitSense::Lower => sig.min,
        LimitSense::Upper if two_sided => match (sig.max, sig.min) {
            (Some(a), Some(b)) => Some(if a.value.abs() >= b.value.abs() { a } else { b }),
            (a, b) => a.or(b),
        },
        LimitSense::Upper => sig.max,
    };
    let Some(peak) = peak else {
        // The denominator is unloaded at every sample.
        return Ok(undefined_throughout(
            c,
            l.value,
            &who(),
            c.quantity.symbol(Default::default()),
            (None, None),
        ));
    };
    let value = if two_sided {
        peak.value.abs()
    } else {
        peak.value
    };
    Ok(Judgement::plain(value, l.value, c, (Some(peak.t), peak.s))
        .with_unloaded(c, "the bogie side", sig.unloaded_s, sig.unloaded_samples)
        .into())
}

fn judge_axle(
    p: &Planned,
    axle: u32,
    limit: f64,
    chains: &[ChainResult],
    unbalance: &BTreeMap<u32, std::result::Result<Unbalance, String>>,
) -> Result<Outcome> {
    let c = p.criterion;
    match c.quantity {
        Quantity::KRatio => {
            // K from assumed loads would be a tautology (1 for equal Q0):
            // without measured static loads K is not judged.
            let k = match unbalance.get(&axle) {
                Some(Ok(k)) => k,
                Some(Err(reason)) => {
                    return Ok(Outcome::NotJudged(format!("axle {axle}: {reason}")));
                }
                None => {
                    return Ok(Outcome::NotJudged(format!(
                        "axle {axle}: the static wheel loads were not determined"
                    )));
                }
            };
            Ok(Judgement::plain(k.k, limit, c, (None, None)).into())
        }
        Quantity::AxleSumYq => {
            let chain = &chains[p.chain.expect("axle sums have a chain")];
            let a = chain.axles.iter().find(|a| a.axle == axle).ok_or_else(|| {
                CriteriaError::InvalidConfig(format!("axle {axle} missing from its chain"))
            })?;
            let Some(peak) = a.sum_abs_yq_max else {
                return Ok(undefined_throughout(
                    c,
                    limit,
                    &format!("axle {axle}"),
                    "the axle sum of |Y/Q| (a wheel unloaded at every sample)",
                    (None, None),
                ));
            };
            Ok(
                Judgement::plain(peak.value, limit, c, (Some(peak.t), peak.s))
                    .with_unloaded(c, "a wheel", a.either_unloaded_s, a.either_unloaded_samples)
                    .into(),
            )
        }
        q => Err(CriteriaError::InvalidConfig(format!(
            "criterion `{}`: `{}` is not an axle quantity",
            c.id,
            q.name()
        ))),
    }
}
