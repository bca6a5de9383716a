//! Running the processing chains: per chain (one per filter setting) the
//! filter on the Y and Q of every wheel, the fused Y/Q pass per axle
//! (`kernel.rs`) and the pass over the derived channels (`signal_pass.rs`);
//! all chains in one sweep over the record (`chain_task.rs`).
//!
//! # Tasks and stretches
//! The axles are split into tasks, one per thread; axles whose wheels a
//! derived channel of any chain combines (the two axles of a bogie for a
//! truck-side L/V) stay in one task. A task sweeps the record in stretches
//! through every chain: with a filter, each stretch of its wheels' Y and Q
//! is filtered (`filter/stream.rs`) and handed, while in cache, to its
//! axles' fused pass and to its derived channels, block by block; without
//! one, the record's own channels are cut into stretches alike. So a
//! filtered chain never holds channel-length buffers, and each raw sample
//! is read from main memory about once for all chains.

use rayon::prelude::*;

use crate::engine::chain_task::{Passes, Task, TaskResult, run_group};
use crate::engine::kernel::{AxleSums, Common, WheelJob};
use crate::engine::plan::ChainPlan;
use crate::engine::signal_pass::SignalCommon;
use crate::engine::sliding::WindowGrid;
use crate::error::{CriteriaError, Result};
use crate::evaluation::SignalResult;
use crate::evaluation::{AxleResult, ChainResult, FilterUsed, Unbalance, WheelResult};
use crate::formulas::position::sampling_rate;
use crate::formulas::window::Domain;
use crate::record::Record;

/// Everything a chain's passes share.
pub(crate) struct ChainInputs<'a> {
    pub record: &'a Record,
    pub s: Option<&'a [f64]>,
    /// Unloaded threshold per wheel \[N\], in record order.
    pub q_eps: &'a [f64],
    pub series: bool,
    pub known_k: &'a [(u32, Unbalance)],
    /// The window grids of every chain, built once.
    pub grids: &'a [WindowGrid],
}

/// The grids of every distinct window spec of `chains` (Y/Q and derived).
pub(crate) fn window_grids(
    chains: &[ChainPlan],
    record: &Record,
    s: Option<&[f64]>,
) -> Result<Vec<WindowGrid>> {
    let mut specs: Vec<crate::formulas::window::WindowSpec> = Vec::new();
    for w in chains
        .iter()
        .flat_map(|c| c.windows.iter().chain(&c.signal_windows))
    {
        if !specs.contains(w) {
            specs.push(*w);
        }
    }
    specs
        .iter()
        .map(|spec| {
            let pos = positions(spec.domain, record, s)?;
            WindowGrid::new(*spec, pos)
        })
        .collect()
}

fn positions<'a>(domain: Domain, record: &'a Record, s: Option<&'a [f64]>) -> Result<&'a [f64]> {
    match domain {
        Domain::Time => Ok(record.time.as_slice()),
        Domain::Distance => s.ok_or_else(|| {
            CriteriaError::InvalidConfig("a distance window without running distance".into())
        }),
    }
}

/// Each spec's grid (from `grids`) and the positions it runs on.
fn grids_of<'a>(
    specs: &[crate::formulas::window::WindowSpec],
    cx: &ChainInputs<'a>,
) -> Result<Vec<(&'a WindowGrid, &'a [f64])>> {
    specs
        .iter()
        .map(|spec| {
            let grid = cx
                .grids
                .iter()
                .find(|g| g.spec() == *spec)
                .expect("every window has a grid");
            Ok((grid, positions(spec.domain, cx.record, cx.s)?))
        })
        .collect()
}

/// Groups axles that a derived channel of any chain joins, then deals the
/// groups out to one task per thread, in axle order, balancing the wheels;
/// per chain, the same tasks with that chain's derived channels.
fn tasks(record: &Record, chains: &[ChainPlan]) -> Vec<Vec<Task>> {
    let axles = record.axles();
    let mut group: Vec<usize> = (0..axles.len()).collect();
    let root = |g: &[usize], mut i: usize| {
        while g[i] != i {
            i = g[i];
        }
        i
    };
    let axle_index = |w: usize| {
        axles
            .iter()
            .position(|&a| a == record.wheels[w].id.axle)
            .unwrap_or(0)
    };
    for sp in chains.iter().flat_map(|cp| &cp.signals) {
        let ix: Vec<usize> = sp.signal.wheels.iter().map(|&w| axle_index(w)).collect();
        for pair in ix.windows(2) {
            let (a, b) = (root(&group, pair[0]), root(&group, pair[1]));
            group[a.max(b)] = a.min(b);
        }
    }
    let mut groups: Vec<(usize, Task)> = Vec::new();
    for (i, &axle) in axles.iter().enumerate() {
        let r = root(&group, i);
        let wheels: Vec<usize> = (0..record.wheels.len())
            .filter(|&w| record.wheels[w].id.axle == axle)
            .collect();
        match groups.iter_mut().find(|(g, _)| *g == r) {
            Some((_, t)) => {
                t.axles.push(axle);
                t.wheels.extend(wheels);
            }
            None => groups.push((
                r,
                Task {
                    axles: vec![axle],
                    wheels,
                    signals: Vec::new(),
                },
            )),
        }
    }
    let threads = rayon::current_num_threads().max(1);
    let target = record.wheels.len().div_ceil(threads);
    let mut out: Vec<Task> = Vec::new();
    let mut current = Task::default();
    for (_, g) in groups {
        if !current.axles.is_empty() && out.len() + 1 < threads && current.wheels.len() >= target {
            out.push(std::mem::take(&mut current));
        }
        current.axles.extend(g.axles);
        current.wheels.extend(g.wheels);
    }
    out.push(current);
    chains
        .iter()
        .map(|cp| {
            let mut mine = out.clone();
            for (k, sp) in cp.signals.iter().enumerate() {
                if let Some(t) = mine
                    .iter_mut()
                    .find(|t| sp.signal.wheels.iter().all(|w| t.wheels.contains(w)))
                {
                    t.signals.push(k);
                }
            }
            mine
        })
        .collect()
}

/// A chain ready to run: its filter, the wheels' jobs (in axle and side
/// order) and its window grids.
struct Prepared<'a> {
    cp: &'a ChainPlan,
    filter: Option<FilterUsed>,
    jobs: Vec<WheelJob>,
    kernel_grids: Vec<(&'a WindowGrid, &'a [f64])>,
    signal_grids: Vec<(&'a WindowGrid, &'a [f64])>,
}

fn prepare<'a>(cx: &ChainInputs<'a>, cp: &'a ChainPlan) -> Result<Prepared<'a>> {
    let record = cx.record;
    let filter = match cp.filter {
        Some(spec) => {
            let fs_hz = sampling_rate(&record.time)?;
            let sos = spec.design(fs_hz)?;
            if record.len() <= sos.padlen() {
                return Err(CriteriaError::TooShortForFilter {
                    samples: record.len(),
                    padlen: sos.padlen(),
                });
            }
            Some(FilterUsed {
                spec,
                fs_hz,
                padlen: sos.padlen(),
                sos,
                applied: "zero-phase forward-backward, applied to Y and Q before the ratio",
            })
        }
        None => None,
    };
    let mut jobs: Vec<WheelJob> = record
        .wheels
        .iter()
        .enumerate()
        .map(|(i, w)| WheelJob {
            id: w.id,
            q0: w.q0,
            q_eps: cx.q_eps[i],
            thresholds: cp.thresholds[i].clone(),
        })
        .collect();
    // In axle and side order: each axle's wheels are then one slice.
    jobs.sort_by_key(|j| (j.id.axle, j.id.side));
    Ok(Prepared {
        cp,
        filter,
        jobs,
        kernel_grids: grids_of(&cp.windows, cx)?,
        signal_grids: grids_of(&cp.signal_windows, cx)?,
    })
}

impl Prepared<'_> {
    fn passes<'s>(&'s self, cx: &ChainInputs<'s>) -> Passes<'s> {
        let record = cx.record;
        Passes {
            common: Common {
                t: &record.time,
                s: cx.s,
                windows: &self.kernel_grids,
                keep: &self.cp.keep,
                keep_series: cx.series,
            },
            signals: SignalCommon {
                t: &record.time,
                s: cx.s,
                grids: &self.signal_grids,
            },
            jobs: &self.jobs,
            cp: self.cp,
            sos: self.filter.as_ref().map(|f| &f.sos),
        }
    }
}

/// Runs every chain over the whole record: each task (a group of axles)
/// through all chains in one sweep (`chain_task.rs`), the tasks in parallel.
pub(crate) fn run_chains(cx: &ChainInputs, chains: &[ChainPlan]) -> Result<Vec<ChainResult>> {
    let prepared = chains
        .iter()
        .map(|cp| prepare(cx, cp))
        .collect::<Result<Vec<_>>>()?;
    let passes: Vec<Passes> = prepared.iter().map(|p| p.passes(cx)).collect();
    let tasks = tasks(cx.record, chains);
    let groups = tasks.first().map_or(0, Vec::len);
    let done = (0..groups)
        .into_par_iter()
        .map(|g| {
            let parts: Vec<(&Passes, &Task)> = passes
                .iter()
                .zip(&tasks)
                .map(|(p, ts)| (p, &ts[g]))
                .collect();
            run_group(&parts, cx.record, cx.q_eps)
        })
        .collect::<Result<Vec<_>>>()
        .map_err(|e| at_input(e, cx.record))?;
    let mut per_chain: Vec<Vec<TaskResult>> = prepared.iter().map(|_| Vec::new()).collect();
    for group in done {
        for (c, r) in group.into_iter().enumerate() {
            per_chain[c].push(r);
        }
    }
    Ok(prepared
        .into_iter()
        .zip(per_chain)
        .map(|(p, results)| {
            let n_signals = p.cp.signals.len();
            assemble(cx, p.filter, results, n_signals)
        })
        .collect())
}

/// A non-finite value met by a chain, reported where it is in the input:
/// a filtered chain meets it first at a filtered sample before it (the
/// zero-phase filter's backward pass carries it back), which is not where
/// the record is wrong. The earliest non-finite input sample (the first
/// wheel in record order, Y before Q, on a tie) replaces it.
fn at_input(e: CriteriaError, record: &Record) -> CriteriaError {
    if !matches!(e, CriteriaError::NonFinite { .. }) {
        return e;
    }
    let first = record
        .wheels
        .iter()
        .flat_map(|w| [(w, "Y", &w.y), (w, "Q", &w.q)])
        .filter_map(|(w, channel, v)| {
            let index = v.iter().position(|x| !x.is_finite())?;
            Some((index, w.id, channel, v[index]))
        })
        .min_by_key(|&(index, ..)| index);
    match first {
        Some((index, wheel, channel, value)) => CriteriaError::NonFinite {
            wheel: Some(wheel),
            channel,
            index,
            value,
        },
        None => e,
    }
}

/// The tasks' results in record order (wheels), axle order and the chain's
/// signal order.
fn assemble(
    cx: &ChainInputs,
    filter: Option<FilterUsed>,
    results: Vec<TaskResult>,
    n_signals: usize,
) -> ChainResult {
    let record = cx.record;
    let mut axle_parts: Vec<(u32, Vec<WheelResult>, AxleSums)> = Vec::new();
    let mut signal_parts: Vec<Option<SignalResult>> = (0..n_signals).map(|_| None).collect();
    for r in results {
        axle_parts.extend(r.axles);
        for (k, sig) in r.signals {
            signal_parts[k] = Some(sig);
        }
    }
    axle_parts.sort_by_key(|(a, _, _)| *a);
    let mut wheels: Vec<WheelResult> = Vec::with_capacity(record.wheels.len());
    let mut axles = Vec::with_capacity(axle_parts.len());
    for (axle, ws, sums) in axle_parts {
        wheels.extend(ws);
        axles.push(AxleResult {
            axle,
            sum_abs_yq_max: sums.max,
            either_unloaded_samples: sums.either_unloaded_samples,
            either_unloaded_s: sums.either_unloaded_s,
            k: cx.known_k.iter().find(|(a, _)| *a == axle).map(|(_, k)| *k),
            series: sums.series,
        });
    }
    let order = |id| {
        record
            .wheels
            .iter()
            .position(|w| w.id == id)
            .unwrap_or(usize::MAX)
    };
    wheels.sort_by_key(|w| order(w.id));
    ChainResult {
        filter,
        wheels,
        axles,
        signals: signal_parts
            .into_iter()
            .map(|s| s.expect("every signal belongs to a task"))
            .collect(),
    }
}
