//! Several criteria sets in one evaluation: their processing chains merged
//! by filter setting, so that every filter runs once and every pass over the
//! record serves all sets at once; then each set's view of the results.
//!
//! A merged chain holds the union of the sets' windows, run limits and
//! derived channels. Criteria ids are tagged with their set (`"3:yq_t0"`)
//! while they are shared; each set gets back its own windows, runs and
//! signals in its own order, exactly as if it had been evaluated alone. The
//! per-sample series (`EvalConfig::series`), which are large, go to the
//! first set that uses a chain; the others get `None` for them.

use crate::engine::plan::{ChainPlan, Plan, chain_for};
use crate::evaluation::SignalResult;
use crate::evaluation::{ChainResult, WheelResult, WheelRuns, WheelSeries};

fn tag(set: usize, id: &str) -> String {
    format!("{set}:{id}")
}

/// The chains of every set's plan merged by filter setting.
pub(crate) struct Merged {
    pub chains: Vec<ChainPlan>,
    /// Per set, per local chain: the merged chain.
    pub map: Vec<Vec<usize>>,
}

pub(crate) fn merge(plans: &[Plan], n_wheels: usize) -> Merged {
    let mut chains: Vec<ChainPlan> = Vec::new();
    let mut map = Vec::new();
    for (k, plan) in plans.iter().enumerate() {
        let mut local_map = Vec::new();
        for local in &plan.chains {
            let g = chain_for(&mut chains, local.filter);
            let global = &mut chains[g];
            if global.thresholds.is_empty() {
                global.thresholds = vec![Vec::new(); n_wheels];
            }
            for (w, keep) in local.windows.iter().zip(&local.keep) {
                match global.windows.iter().position(|x| x == w) {
                    Some(i) => global.keep[i] |= keep,
                    None => {
                        global.windows.push(*w);
                        global.keep.push(*keep);
                    }
                }
            }
            for (wheel, list) in local.thresholds.iter().enumerate() {
                for (limit, ids) in list {
                    let tagged = ids.iter().map(|id| tag(k, id));
                    let glist = &mut global.thresholds[wheel];
                    match glist.iter_mut().find(|(l, _)| l == limit) {
                        Some((_, gids)) => gids.extend(tagged),
                        None => glist.push((*limit, tagged.collect())),
                    }
                }
            }
            merge_signals(global, local, k);
            local_map.push(g);
        }
        map.push(local_map);
    }
    Merged { chains, map }
}

fn merge_signals(global: &mut ChainPlan, local: &ChainPlan, set: usize) {
    let window_map: Vec<usize> = local
        .signal_windows
        .iter()
        .map(
            |w| match global.signal_windows.iter().position(|x| x == w) {
                Some(i) => i,
                None => {
                    global.signal_windows.push(*w);
                    global.signal_windows.len() - 1
                }
            },
        )
        .collect();
    for sp in &local.signals {
        let g = match global.signals.iter().position(|g| {
            g.signal.quantity == sp.signal.quantity && g.signal.subject == sp.signal.subject
        }) {
            Some(g) => g,
            None => {
                let mut fresh = sp.clone();
                fresh.thresholds.clear();
                fresh.windows.clear();
                global.signals.push(fresh);
                global.signals.len() - 1
            }
        };
        let gs = &mut global.signals[g];
        for (th, ids) in &sp.thresholds {
            let tagged = ids.iter().map(|id| tag(set, id));
            match gs.thresholds.iter_mut().find(|(t, _)| t == th) {
                Some((_, gids)) => gids.extend(tagged),
                None => gs.thresholds.push((*th, tagged.collect())),
            }
        }
        for &w in &sp.windows {
            let gw = window_map[w];
            if !gs.windows.contains(&gw) {
                gs.windows.push(gw);
            }
        }
    }
}

/// Whether a set's view of a merged chain gets the per-sample series.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum SeriesShare {
    /// Moved out of the merged result (the last set that needs them).
    Take,
    /// Copied (an earlier set that needs them too).
    Copy,
    None,
}

/// Set `set`'s view of a merged chain's result under its local plan, with
/// the per-sample series as `share` says.
pub(crate) fn project(
    global: &mut ChainResult,
    global_plan: &ChainPlan,
    local: &ChainPlan,
    share: SeriesShare,
) -> ChainResult {
    let window_at: Vec<usize> = local
        .windows
        .iter()
        .map(|w| {
            global_plan
                .windows
                .iter()
                .position(|x| x == w)
                .expect("merged window")
        })
        .collect();
    let wheels = global
        .wheels
        .iter_mut()
        .enumerate()
        .map(|(i, w)| project_wheel(w, &local.thresholds[i], &window_at, local, share))
        .collect();
    let axles = global
        .axles
        .iter_mut()
        .map(|a| {
            let mut out = a.clone();
            out.series = match share {
                SeriesShare::Take => a.series.take(),
                SeriesShare::Copy => a.series.clone(),
                SeriesShare::None => None,
            };
            out
        })
        .collect();
    let signals = local
        .signals
        .iter()
        .map(|sp| {
            let g = global
                .signals
                .iter()
                .find(|g| g.quantity == sp.signal.quantity && g.subject == sp.signal.subject)
                .expect("merged signal");
            project_signal(g, global_plan, local, sp)
        })
        .collect();
    ChainResult {
        filter: global.filter.clone(),
        wheels,
        axles,
        signals,
    }
}

fn project_wheel(
    w: &mut WheelResult,
    thresholds: &[(f64, Vec<String>)],
    window_at: &[usize],
    local: &ChainPlan,
    share: SeriesShare,
) -> WheelResult {
    let runs = thresholds
        .iter()
        .filter_map(|(limit, ids)| {
            w.runs
                .iter()
                .find(|r| r.summary.limit == *limit)
                .map(|r| WheelRuns {
                    criteria: ids.clone(),
                    summary: r.summary.clone(),
                })
        })
        .collect();
    let series = w
        .series
        .as_mut()
        .filter(|_| share != SeriesShare::None)
        .map(|s| {
            let windows = window_at
                .iter()
                .map(|&g| s.windows.get(g).cloned().unwrap_or_default())
                .collect();
            match share {
                SeriesShare::Take => WheelSeries {
                    yq: std::mem::take(&mut s.yq),
                    dq_q0: s.dq_q0.take(),
                    windows,
                },
                _ => WheelSeries {
                    yq: s.yq.clone(),
                    dq_q0: s.dq_q0.clone(),
                    windows,
                },
            }
        });
    WheelResult {
        id: w.id,
        q0: w.q0,
        q_eps: w.q_eps,
        yq_max: w.yq_max,
        dq_q0_max: w.dq_q0_max,
        unloaded_samples: w.unloaded_samples,
        unloaded_s: w.unloaded_s,
        windows: window_at.iter().map(|&g| w.windows[g].clone()).collect(),
        runs,
        series,
        window_values: window_at
            .iter()
            .zip(&local.keep)
            .map(|(&g, keep)| {
                if *keep {
                    w.window_values[g].clone()
                } else {
                    None
                }
            })
            .collect(),
    }
}

fn project_signal(
    g: &SignalResult,
    global_plan: &ChainPlan,
    local: &ChainPlan,
    sp: &crate::engine::plan::SignalPlan,
) -> SignalResult {
    let gplan = global_plan
        .signals
        .iter()
        .find(|p| p.signal.quantity == sp.signal.quantity && p.signal.subject == sp.signal.subject)
        .expect("merged signal plan");
    let runs = sp
        .thresholds
        .iter()
        .filter_map(|(th, ids)| {
            let j = gplan.thresholds.iter().position(|(t, _)| t == th)?;
            let mut r = g.runs[j].clone();
            r.criteria = ids.clone();
            Some(r)
        })
        .collect();
    let mut windows = Vec::new();
    let mut window_values = Vec::new();
    for &w in &sp.windows {
        let spec = local.signal_windows[w];
        if let Some(j) = gplan
            .windows
            .iter()
            .position(|&gw| global_plan.signal_windows[gw] == spec)
        {
            windows.push(g.windows[j].clone());
            window_values.push(g.window_values[j].clone());
        }
    }
    SignalResult {
        runs,
        windows,
        window_values,
        ..g.clone()
    }
}

/// Which set's view of each merged chain gets the per-sample series: the
/// first set using the chain (the series files and the report draw it) and
/// every set with sliding windows on it (their window series, for
/// `smv.parquet` and the report's mean charts); the last of these takes the
/// series, the others copy them, the rest get none.
pub(crate) fn series_shares(
    plans: &[Plan],
    map: &[Vec<usize>],
    chains: usize,
) -> Vec<Vec<SeriesShare>> {
    let mut seen = vec![false; chains];
    let mut needs: Vec<Vec<bool>> = plans
        .iter()
        .zip(map)
        .map(|(plan, m)| {
            plan.chains
                .iter()
                .zip(m)
                .map(|(local, &g)| {
                    !std::mem::replace(&mut seen[g], true) || !local.windows.is_empty()
                })
                .collect()
        })
        .collect();
    let mut taken = vec![false; chains];
    let mut shares: Vec<Vec<SeriesShare>> = needs
        .iter()
        .map(|n| vec![SeriesShare::None; n.len()])
        .collect();
    for (i, m) in map.iter().enumerate().rev() {
        for (k, &g) in m.iter().enumerate() {
            if std::mem::take(&mut needs[i][k]) {
                shares[i][k] = if std::mem::replace(&mut taken[g], true) {
                    SeriesShare::Copy
                } else {
                    SeriesShare::Take
                };
            }
        }
    }
    shares
}
