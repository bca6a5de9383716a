//! From a criteria set and a record to the work to do: which inputs each
//! criterion needs (and the error or skip when one is missing), its limit for
//! every wheel, axle or derived channel (and test zone), and the processing
//! chains (one per filter setting) with their windows, run limits and
//! derived channels.

use crate::sets::criteria_set::CriteriaSet;

use crate::sets::criterion::Criterion;

use crate::engine::plan::{ChainPlan, Context, Limit, Plan, Planned, Target, chain_for};
use crate::error::{CriteriaError, Result};
use crate::evaluation::Skipped;
use crate::formulas::indices::checked_q0;
use crate::formulas::window::Domain;
use crate::record::WheelChannels;
use crate::sets::limit_rule::LimitAt;
use crate::sets::quantity::Quantity;
use crate::sets::sections::ZoneSections;

/// A missing input that an optional criterion may be skipped for.
fn is_missing_input(e: &CriteriaError) -> bool {
    matches!(
        e,
        CriteriaError::Q0Unknown { .. }
            | CriteriaError::FlangeAngleUnknown { .. }
            | CriteriaError::NoPosition { .. }
            | CriteriaError::AxleIncomplete { .. }
            | CriteriaError::StaticLoadsUnknown { .. }
            | CriteriaError::StaticAxleLoadUnknown { .. }
            | CriteriaError::NoTrackGeometry { .. }
            | CriteriaError::NoSpeed { .. }
    )
}

pub(crate) fn plan<'a>(set: &'a CriteriaSet, cx: &Context) -> Result<Plan<'a>> {
    let mut plan = Plan::default();
    let (zones, failed) = build_zones(set, cx);
    plan.zones = zones;
    for c in &set.criteria {
        let zones = match zone_indices(c, cx, &plan.zones, &failed) {
            Ok(z) => z,
            Err(e) if c.optional && is_missing_input(&e) => {
                plan.skipped.push(skipped(set, c, e.to_string()));
                continue;
            }
            Err(e) => return Err(e),
        };
        match plan_one(c, cx, &mut plan.chains, &zones, &plan.zones) {
            Ok(p) => plan.planned.push(p),
            Err(e) if c.optional && is_missing_input(&e) => {
                plan.skipped.push(skipped(set, c, e.to_string()))
            }
            Err(e) => return Err(e),
        }
        for &z in &zones {
            if let Some(why) = zone_unjudged(c, &plan.zones[z]) {
                plan.skipped.push(skipped(set, c, why));
            }
        }
        if let Some(why) = outside_zones(&zones, &plan.zones, cx.track.s) {
            plan.skipped.push(skipped(set, c, why));
        }
    }
    collect_thresholds(&mut plan, cx.record.wheels.len());
    Ok(plan)
}

/// Why `c` is not judged in the zone `zs` of this record, if it is not: no
/// section of the record lies in the zone, or the one-dimensional method
/// (`mean + k s`, `docs/presets-sources.md` §2.3) has fewer than the
/// two sections a standard deviation needs. Either is a property of the
/// record's track, not of its forces, so the criterion is skipped there
/// (reported), not failed, and the other zones and sets are still judged.
pub(crate) fn zone_unjudged(c: &Criterion, zs: &ZoneSections) -> Option<String> {
    let n = zs.sections.len();
    if n == 0 {
        return Some(format!(
            "zone {} ({}): no section of the record lies in it",
            zs.zone, zs.condition
        ));
    }
    if let crate::formulas::statistic::ZoneStatistic::MeanPlusKSigma(_) = c.zone_statistic
        && n < 2
    {
        return Some(format!(
            "zone {} ({}): {n} section, the one-dimensional method needs at least 2",
            zs.zone, zs.condition
        ));
    }
    None
}

/// How much of the record lies in none of a zoned criterion's zones (GB/T
/// 5599's Q/P bands stop at R 250 m; EN 14363's `yq_2m` leaves curves
/// below 250 m to `yq_2m_small_radius`): that stretch is not judged by the
/// criterion, which is said rather than passed. Stretches inside a zone but
/// too short for a section are counted as inside.
fn outside_zones(zones: &[usize], all: &[ZoneSections], s: Option<&[f64]>) -> Option<String> {
    let (first, last) = (*s?.first()?, *s?.last()?);
    // Only where some zone has sections: an empty zone is reported already.
    if zones.iter().all(|&z| all[z].sections.is_empty()) {
        return None;
    }
    // A section table may reach beyond the record: only the record counts.
    let clipped = |a: f64, b: f64| (b.min(last) - a.max(first)).max(0.0);
    let inside: f64 = zones
        .iter()
        .map(|&z| {
            let zs = &all[z];
            zs.not_evaluated_m
                + zs.sections
                    .iter()
                    .map(|x| clipped(x.start_s, x.end_s))
                    .sum::<f64>()
        })
        .sum();
    let outside = (last - first) - inside;
    // Rounding of section ends is far below a metre.
    (outside > 1.0).then(|| {
        let names: Vec<&str> = zones.iter().map(|&z| all[z].zone.as_str()).collect();
        format!(
            "{outside:.0} m of the record lie in none of its zones ({}) and are not judged by it",
            names.join(", ")
        )
    })
}

fn skipped(set: &CriteriaSet, c: &Criterion, reason: String) -> Skipped {
    Skipped {
        preset: set.name.clone(),
        criterion: c.id.clone(),
        reason,
        subject: None,
    }
}

/// The sections of every zone the set's criteria name and the record
/// allows (one sweep), and for the others why not.
fn build_zones(
    set: &CriteriaSet,
    cx: &Context,
) -> (Vec<ZoneSections>, Vec<(String, bool, String)>) {
    let mut ok: Vec<&crate::sets::zones::ZoneDef> = Vec::new();
    let mut failed = Vec::new();
    for name in set.criteria.iter().flat_map(|c| c.zone_names()) {
        let Some(def) = set.zone(name) else { continue };
        if ok.iter().any(|z| z.name == name) || failed.iter().any(|(n, _, _)| n == name) {
            continue;
        }
        match cx.track.problem(&def.condition) {
            None => ok.push(def),
            Some((radius, why)) => failed.push((name.to_string(), radius, why)),
        }
    }
    (cx.track.sections(&ok), failed)
}

/// The criterion's zones as indices into `zones`, or the error that names
/// what they need.
fn zone_indices(
    c: &Criterion,
    cx: &Context,
    zones: &[ZoneSections],
    failed: &[(String, bool, String)],
) -> Result<Vec<usize>> {
    let mut out = Vec::new();
    for name in c.zone_names() {
        if let Some(i) = zones.iter().position(|z| z.zone == name) {
            out.push(i);
            continue;
        }
        let Some((_, radius, why)) = failed.iter().find(|(n, _, _)| n == name) else {
            return Err(CriteriaError::InvalidConfig(format!(
                "criterion `{}`: unknown zone `{name}`",
                c.id
            )));
        };
        let criterion = c.id.clone();
        return Err(match (radius, cx.has_distance) {
            (_, false) => CriteriaError::NoPosition { criterion },
            (true, true) => CriteriaError::NoTrackGeometry {
                criterion,
                detail: why.clone(),
            },
            (false, true) => CriteriaError::NoSpeed { criterion },
        });
    }
    Ok(out)
}

fn plan_one<'a>(
    c: &'a Criterion,
    cx: &Context,
    chains: &mut Vec<ChainPlan>,
    zones: &[usize],
    all_zones: &[ZoneSections],
) -> Result<Planned<'a>> {
    let needs_distance = c.window.is_some_and(|w| w.domain == Domain::Distance)
        || c.duration.is_some_and(|d| d.domain() == Domain::Distance);
    if needs_distance && !cx.has_distance {
        return Err(CriteriaError::NoPosition {
            criterion: c.id.clone(),
        });
    }
    let zone_names: Vec<Option<(usize, &str)>> = if zones.is_empty() {
        vec![None]
    } else {
        zones
            .iter()
            .map(|&z| Some((z, all_zones[z].zone.as_str())))
            .collect()
    };
    if crate::engine::plan_signals::is_derived(c) {
        let chain = chain_for(chains, c.filter);
        let limits =
            crate::engine::plan_signals::plan_signals(c, cx, &mut chains[chain], &zone_names)?;
        return Ok(Planned {
            criterion: c,
            chain: Some(chain),
            window: None,
            limits,
        });
    }
    let limits = if c.quantity.is_axle() {
        axle_limits(c, cx)?
    } else {
        wheel_limits(c, cx, &zone_names)?
    };
    if c.quantity == Quantity::KRatio {
        return Ok(Planned {
            criterion: c,
            chain: None,
            window: None,
            limits,
        });
    }
    let chain = chain_for(chains, c.filter);
    let keep = c.needs_window_values();
    let window = c.window.map(|w| {
        let ch = &mut chains[chain];
        match ch.windows.iter().position(|x| *x == w) {
            Some(i) => {
                ch.keep[i] |= keep;
                i
            }
            None => {
                ch.windows.push(w);
                ch.keep.push(keep);
                ch.windows.len() - 1
            }
        }
    });
    Ok(Planned {
        criterion: c,
        chain: Some(chain),
        window,
        limits,
    })
}

fn wheel_limits(
    c: &Criterion,
    cx: &Context,
    zones: &[Option<(usize, &str)>],
) -> Result<Vec<Limit>> {
    let mut out = Vec::with_capacity(cx.record.wheels.len());
    for (i, w) in cx.record.wheels.iter().enumerate() {
        if c.quantity == Quantity::DqQ0 {
            checked_q0(w.id, w.q0, &format!("criterion `{}` (dQ/Q0)", c.id))?;
        }
        for zone in zones {
            let at = LimitAt {
                wheels: &[w],
                p0: None,
                zone: zone.map(|z| z.1),
                yq_override: cx.yq_limit,
                criterion: &c.id,
            };
            out.push(Limit {
                target: Target::Wheel(i),
                zone: zone.map(|z| z.0),
                value: c.limit.value(&at)?,
            });
        }
    }
    Ok(out)
}

fn axle_limits(c: &Criterion, cx: &Context) -> Result<Vec<Limit>> {
    let mut out = Vec::new();
    for axle in cx.record.axles() {
        let (left, right) = cx.record.axle_wheels(axle);
        let wheels: Vec<&WheelChannels> = left.into_iter().chain(right).collect();
        if c.quantity == Quantity::AxleSumYq && wheels.len() < 2 {
            return Err(CriteriaError::AxleIncomplete {
                axle,
                criterion: c.id.clone(),
                present: if left.is_some() { "left" } else { "right" },
            });
        }
        // An axle without known static loads keeps its limit: the judge
        // reports its K as not judged, with the reason (`judge/verdict.rs`).
        out.push(Limit {
            target: Target::Axle(axle),
            zone: None,
            value: c.limit.for_axle(&wheels, &c.id)?,
        });
    }
    Ok(out)
}

/// Run limits per wheel and chain: Y/Q criteria without a window, the ones
/// with a duration rule first (so a wheel's first runs are its `t0`).
fn collect_thresholds(plan: &mut Plan, n_wheels: usize) {
    for ch in &mut plan.chains {
        ch.thresholds = vec![Vec::new(); n_wheels];
    }
    let instantaneous = |p: &&Planned| p.criterion.quantity == Quantity::Yq && p.window.is_none();
    let (with_rule, without): (Vec<&Planned>, Vec<&Planned>) = plan
        .planned
        .iter()
        .filter(instantaneous)
        .partition(|p| p.criterion.duration.is_some());
    for p in with_rule.into_iter().chain(without) {
        let Some(chain) = p.chain else { continue };
        for l in &p.limits {
            let Target::Wheel(i) = l.target else { continue };
            let list = &mut plan.chains[chain].thresholds[i];
            match list.iter_mut().find(|(v, _)| *v == l.value) {
                Some((_, ids)) => {
                    if !ids.contains(&p.criterion.id) {
                        ids.push(p.criterion.id.clone())
                    }
                }
                None => list.push((l.value, vec![p.criterion.id.clone()])),
            }
        }
    }
}
