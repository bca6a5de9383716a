//! Planning of the criteria on derived channels (`signals.rs`): one signal
//! per quantity and subject in a chain, shared by every criterion (and set)
//! that reads it, with the run limits and windows those criteria ask for.

use crate::sets::criterion::Criterion;

use crate::engine::plan::SignalPlan;
use crate::engine::plan::{ChainPlan, Context, Limit, Target};
use crate::error::Result;
use crate::formulas::margin::Threshold;
use crate::record::WheelChannels;
use crate::sets::limit_rule::LimitAt;
use crate::sets::quantity::Quantity;

/// Whether the criterion is computed on a derived channel: the quantities
/// beyond the paper's, and dQ/Q0 when it is windowed, zoned or timed (its
/// plain maximum comes from the fused pass).
pub(crate) fn is_derived(c: &Criterion) -> bool {
    !c.quantity.is_paper_index()
        || (c.quantity == Quantity::DqQ0
            && (c.window.is_some() || c.duration.is_some() || !c.zone_names().is_empty()))
}

/// Adds the criterion's signals, limits and windows to `chain`; returns its
/// limits per signal and zone.
pub(crate) fn plan_signals(
    c: &Criterion,
    cx: &Context,
    chain: &mut ChainPlan,
    zones: &[Option<(usize, &str)>],
) -> Result<Vec<Limit>> {
    let inputs = cx.signals;
    let window = c.window.map(
        |w| match chain.signal_windows.iter().position(|x| *x == w) {
            Some(i) => i,
            None => {
                chain.signal_windows.push(w);
                chain.signal_windows.len() - 1
            }
        },
    );
    let mut limits = Vec::new();
    for subject in inputs.subjects(c.quantity, &c.id)? {
        let signal = inputs.signal(c.quantity, subject, &c.id)?;
        let k = match chain
            .signals
            .iter()
            .position(|p| p.signal.quantity == c.quantity && p.signal.subject == subject)
        {
            Some(k) => k,
            None => {
                chain.signals.push(SignalPlan {
                    signal,
                    thresholds: Vec::new(),
                    windows: Vec::new(),
                });
                chain.signals.len() - 1
            }
        };
        let plan = &mut chain.signals[k];
        let wheels: Vec<&WheelChannels> = plan
            .signal
            .wheels
            .iter()
            .map(|&w| &cx.record.wheels[w])
            .collect();
        for zone in zones {
            let at = LimitAt {
                wheels: &wheels,
                p0: plan.signal.p0,
                zone: zone.map(|z| z.1),
                yq_override: cx.yq_limit,
                criterion: &c.id,
            };
            let value = c.limit.value(&at)?;
            limits.push(Limit {
                target: Target::Signal(k),
                zone: zone.map(|z| z.0),
                value,
            });
            if c.duration.is_some() {
                add_threshold(plan, c, value);
            }
        }
        if let Some(w) = window
            && !plan.windows.contains(&w)
        {
            plan.windows.push(w);
        }
    }
    Ok(limits)
}

fn add_threshold(plan: &mut SignalPlan, c: &Criterion, limit: f64) {
    let th = Threshold {
        limit,
        sense: c.sense,
        comparison: c.comparison,
        two_sided: c.quantity.two_sided(),
    };
    match plan.thresholds.iter_mut().find(|(t, _)| *t == th) {
        Some((_, ids)) => {
            if !ids.contains(&c.id) {
                ids.push(c.id.clone());
            }
        }
        None => plan.thresholds.push((th, vec![c.id.clone()])),
    }
}
