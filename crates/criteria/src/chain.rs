//! Running one processing chain: the filter (if any) on the Y and Q of
//! every wheel, the fused Y/Q pass per axle (`kernel.rs`) and the pass over
//! the derived channels (`signal_pass.rs`), all in one sweep over the record.
//!
//! # Tasks and stretches
//! The axles are split into tasks, one per thread; axles whose wheels a
//! derived channel combines (the two axles of a bogie for a truck-side L/V)
//! stay in one task. A task sweeps the record in stretches: with a filter,
//! each stretch of its wheels' Y and Q is filtered (`filter_stream.rs`) and
//! handed, while in cache, to its axles' fused pass and to its derived
//! channels, block by block; without one, the record's own channels are the
//! one stretch. So a filtered chain never holds channel-length buffers, and
//! each sample is read from memory once per chain.

use rayon::prelude::*;

use crate::duration::Channels;
use crate::error::{CriteriaError, Result};
use crate::evaluation::{AxleResult, ChainResult, FilterUsed, Unbalance, WheelResult};
use crate::filter::Sos;
use crate::filter_stream::{StreamFilter, plan as stream_plan};
use crate::kernel::{AxleSums, AxleTask, BLOCK, Common, WheelJob};
use crate::plan::ChainPlan;
use crate::position::sampling_rate;
use crate::record::Record;
use crate::signal_pass::{SignalCommon, SignalResult, SignalState};
use crate::sliding::WindowGrid;
use crate::window::Domain;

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
    let mut specs: Vec<crate::window::WindowSpec> = Vec::new();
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
    specs: &[crate::window::WindowSpec],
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

/// The axles, wheels (record indices) and derived channels (indices into
/// the chain's) of one task.
#[derive(Debug, Clone, Default)]
struct Task {
    axles: Vec<u32>,
    wheels: Vec<usize>,
    signals: Vec<usize>,
}

/// Groups axles that a derived channel joins, then deals the groups out to
/// one task per thread, in axle order, balancing the wheels.
fn tasks(record: &Record, cp: &ChainPlan) -> Vec<Task> {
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
    for sp in &cp.signals {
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
    for (k, sp) in cp.signals.iter().enumerate() {
        if let Some(t) = out
            .iter_mut()
            .find(|t| sp.signal.wheels.iter().all(|w| t.wheels.contains(w)))
        {
            t.signals.push(k);
        }
    }
    out
}

/// Where a task's Y and Q come from, stretch by stretch.
enum Source<'a> {
    /// Whole channels (the record's, or filtered whole when the filter is
    /// too slow to stream), as one stretch.
    Whole {
        chans: Vec<(&'a [f64], &'a [f64])>,
        done: bool,
    },
    Owned {
        bufs: Vec<Vec<f64>>,
        done: bool,
    },
    /// Groups of up to four wheels (eight channels) filtered in stretches.
    Stream(Vec<StreamFilter<'a>>),
}

impl<'a> Source<'a> {
    fn new(record: &'a Record, wheels: &[usize], sos: Option<&Sos>) -> Result<Self> {
        let raw: Vec<&'a [f64]> = wheels
            .iter()
            .flat_map(|&w| [record.wheels[w].y.as_slice(), record.wheels[w].q.as_slice()])
            .collect();
        let Some(sos) = sos else {
            return Ok(Source::Whole {
                chans: raw.chunks(2).map(|p| (p[0], p[1])).collect(),
                done: false,
            });
        };
        match stream_plan(sos, record.len()) {
            Some(p) => Ok(Source::Stream(
                raw.chunks(8)
                    .map(|group| StreamFilter::new(sos, group, p))
                    .collect(),
            )),
            None => Ok(Source::Owned {
                bufs: sos.filtfilt_many(&raw)?,
                done: false,
            }),
        }
    }

    /// The next stretch `a..b` with each wheel's channels from `a - 1` on.
    fn next<'s>(
        &'s mut self,
        t: &'a [f64],
        s: Option<&'a [f64]>,
        q_eps: &[f64],
    ) -> Option<(usize, usize, Vec<Channels<'s>>)> {
        fn make<'s>(
            t: &'s [f64],
            s: Option<&'s [f64]>,
            (y, q): (&'s [f64], &'s [f64]),
            base: usize,
            q_eps: f64,
        ) -> Channels<'s> {
            Channels {
                t,
                s,
                y,
                q,
                base,
                q_eps,
            }
        }
        let make = |c, base, eps| make(t, s, c, base, eps);
        match self {
            Source::Whole { chans, done } => {
                if std::mem::replace(done, true) {
                    return None;
                }
                let chs = chans
                    .iter()
                    .zip(q_eps)
                    .map(|(&c, &e)| make(c, 0, e))
                    .collect();
                Some((0, t.len(), chs))
            }
            Source::Owned { bufs, done } => {
                if std::mem::replace(done, true) {
                    return None;
                }
                let chs = bufs
                    .chunks(2)
                    .zip(q_eps)
                    .map(|(p, &e)| make((&p[0], &p[1]), 0, e))
                    .collect();
                Some((0, t.len(), chs))
            }
            Source::Stream(filters) => {
                let mut range = None;
                for f in filters.iter_mut() {
                    range = f.advance();
                }
                let (a, b, base) = range?;
                let chs = filters
                    .iter()
                    .flat_map(|f| f.out.chunks(2))
                    .zip(q_eps)
                    .map(|(p, &e)| make((&p[0], &p[1]), base, e))
                    .collect();
                Some((a, b, chs))
            }
        }
    }
}

/// What one task found.
struct TaskResult {
    axles: Vec<(u32, Vec<WheelResult>, AxleSums)>,
    signals: Vec<(usize, SignalResult)>,
}

struct Passes<'a> {
    common: Common<'a>,
    signals: SignalCommon<'a>,
    jobs: &'a [WheelJob],
    cp: &'a ChainPlan,
    sos: Option<&'a Sos>,
}

fn run_task(p: &Passes, task: &Task, record: &Record, q_eps: &[f64]) -> Result<TaskResult> {
    let (t, s) = (p.common.t, p.common.s);
    let axle_jobs: Vec<Vec<WheelJob>> = task
        .axles
        .iter()
        .map(|&a| {
            let mut g: Vec<WheelJob> = p.jobs.iter().filter(|j| j.id.axle == a).cloned().collect();
            g.sort_by_key(|j| j.id.side);
            g
        })
        .collect();
    // Each axle's wheels as indices into the task's channels.
    let local: Vec<Vec<usize>> = axle_jobs
        .iter()
        .map(|g| {
            g.iter()
                .map(|j| {
                    task.wheels
                        .iter()
                        .position(|&w| record.wheels[w].id == j.id)
                        .expect("an axle's wheels are in its task")
                })
                .collect()
        })
        .collect();
    let eps: Vec<f64> = task.wheels.iter().map(|&w| q_eps[w]).collect();
    let mut source = Source::new(record, &task.wheels, p.sos)?;
    let mut axles: Vec<AxleTask> = Vec::new();
    let mut signals: Vec<SignalState> = Vec::new();
    while let Some((a, b, chs)) = source.next(t, s, &eps) {
        let pick = |ix: &[usize]| -> Vec<Channels> { ix.iter().map(|&k| chs[k]).collect() };
        let axle_chs: Vec<Vec<Channels>> = local.iter().map(|ix| pick(ix)).collect();
        if a == 0 {
            axles = axle_jobs
                .iter()
                .zip(&axle_chs)
                .map(|(g, ch)| AxleTask::new(g, &p.common, ch))
                .collect();
            signals = task
                .signals
                .iter()
                .map(|&k| SignalState::new(&p.cp.signals[k], &p.signals, &task.wheels))
                .collect();
        }
        for lo in (a..b).step_by(BLOCK) {
            let hi = (lo + BLOCK).min(b);
            for (axle, ch) in axles.iter_mut().zip(&axle_chs) {
                axle.block(ch, lo, hi)?;
            }
            for sig in &mut signals {
                sig.block(&chs, lo, hi);
            }
        }
    }
    // Finishing reads only the time base and distance.
    let end = |eps: f64| Channels {
        t,
        s,
        y: &[],
        q: &[],
        base: t.len(),
        q_eps: eps,
    };
    let axles = axles
        .into_iter()
        .zip(&task.axles)
        .zip(&local)
        .map(|((axle, &id), ix)| {
            let chs: Vec<Channels> = ix.iter().map(|&k| end(eps[k])).collect();
            let (wheels, sums) = axle.finish(&chs);
            (id, wheels, sums)
        })
        .collect();
    let signals = task
        .signals
        .iter()
        .zip(signals)
        .map(|(&k, st)| (k, st.finish()))
        .collect();
    Ok(TaskResult { axles, signals })
}

/// A chain ready to run: its filter, the wheels' jobs, its window grids
/// and its tasks.
struct Prepared<'a> {
    cp: &'a ChainPlan,
    filter: Option<FilterUsed>,
    jobs: Vec<WheelJob>,
    kernel_grids: Vec<(&'a WindowGrid, &'a [f64])>,
    signal_grids: Vec<(&'a WindowGrid, &'a [f64])>,
    tasks: Vec<Task>,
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
    let jobs: Vec<WheelJob> = record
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
    Ok(Prepared {
        cp,
        filter,
        jobs,
        kernel_grids: grids_of(&cp.windows, cx)?,
        signal_grids: grids_of(&cp.signal_windows, cx)?,
        tasks: tasks(record, cp),
    })
}

impl Prepared<'_> {
    fn run(&self, cx: &ChainInputs, task: usize) -> Result<TaskResult> {
        let record = cx.record;
        let passes = Passes {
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
        };
        run_task(&passes, &self.tasks[task], record, cx.q_eps)
    }
}

/// Runs every chain over the whole record. The tasks of all chains go into
/// one queue, filtered chains first (they cost most), which the threads
/// take from as they come free: a thread done with its share of one chain
/// starts on the next instead of waiting for the slowest task of the chain.
pub(crate) fn run_chains(cx: &ChainInputs, chains: &[ChainPlan]) -> Result<Vec<ChainResult>> {
    let prepared = chains
        .iter()
        .map(|cp| prepare(cx, cp))
        .collect::<Result<Vec<_>>>()?;
    let mut queue: Vec<(usize, usize)> = prepared
        .iter()
        .enumerate()
        .flat_map(|(c, p)| (0..p.tasks.len()).map(move |t| (c, t)))
        .collect();
    // Stable: within a cost class, chain and task order.
    queue.sort_by_key(|&(c, _)| {
        (
            prepared[c].filter.is_none(),
            prepared[c].cp.signals.is_empty(),
        )
    });
    let next = std::sync::atomic::AtomicUsize::new(0);
    let threads = rayon::current_num_threads().clamp(1, queue.len().max(1));
    let done: Vec<((usize, usize), Result<TaskResult>)> = (0..threads)
        .into_par_iter()
        .flat_map_iter(|_| {
            let mut mine = Vec::new();
            loop {
                let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some(&(c, t)) = queue.get(k) else { break };
                mine.push(((c, t), prepared[c].run(cx, t)));
            }
            mine
        })
        .collect();
    let mut per_chain: Vec<Vec<(usize, TaskResult)>> =
        prepared.iter().map(|_| Vec::new()).collect();
    let mut done = done;
    // In chain order, so that an error is the one the chains run one after
    // another would report.
    done.sort_by_key(|(k, _)| *k);
    for ((c, t), r) in done {
        per_chain[c].push((t, r?));
    }
    prepared
        .into_iter()
        .zip(per_chain)
        .map(|(p, mut results)| {
            results.sort_by_key(|(t, _)| *t);
            let n_signals = p.cp.signals.len();
            let results = results.into_iter().map(|(_, r)| r).collect();
            Ok(assemble(cx, p.filter, results, n_signals))
        })
        .collect()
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
