//! One task of the evaluation: a group of axles swept through every
//! processing chain at once (`chain.rs` plans the tasks and assembles their
//! results).
//!
//! # Why all chains in one sweep
//! Each chain reads the same raw Y and Q (the unfiltered chain directly,
//! each filtered chain through its filter), and the same time base and
//! distance. Run one after another, the chains read the whole record from
//! main memory once each; swept together, stretch by stretch, with the chain
//! furthest behind always advanced next, they stay within a stretch of each
//! other, so the later chains find a stretch's raw samples still in cache.
//! Each chain's passes see the same blocks in the same order as when run
//! alone, so the results do not change.

use crate::engine::filter::stream::{StreamFilter, plan as stream_plan};
use crate::engine::kernel::{AxleSums, AxleTask, BLOCK, Common, WheelJob};
use crate::engine::plan::ChainPlan;
use crate::engine::run_tracker::Channels;
use crate::engine::signal_pass::{SignalCommon, SignalState};
use crate::error::Result;
use crate::evaluation::SignalResult;
use crate::evaluation::WheelResult;
use crate::formulas::filter::Sos;
use crate::record::Record;

/// Samples per stretch of an unfiltered chain (as many as a streamed
/// filter's shortest stretch, so that the chains advance alike).
const WHOLE_STRETCH: usize = 16 * BLOCK;

/// The axles, wheels (record indices) and derived channels (indices into
/// the chain's) of one task.
#[derive(Debug, Clone, Default)]
pub(crate) struct Task {
    pub axles: Vec<u32>,
    pub wheels: Vec<usize>,
    pub signals: Vec<usize>,
}

/// What one task found in one chain.
pub(crate) struct TaskResult {
    pub axles: Vec<(u32, Vec<WheelResult>, AxleSums)>,
    pub signals: Vec<(usize, SignalResult)>,
}

/// What the tasks of one chain share.
pub(crate) struct Passes<'a> {
    pub common: Common<'a>,
    pub signals: SignalCommon<'a>,
    pub jobs: &'a [WheelJob],
    pub cp: &'a ChainPlan,
    pub sos: Option<&'a Sos>,
}

/// Where a task's Y and Q come from, stretch by stretch.
enum Source<'a> {
    /// Whole channels: the record's, or filtered whole when the filter is
    /// too slow to stream. `next` is the start of the next stretch.
    Whole {
        chans: Vec<(&'a [f64], &'a [f64])>,
        next: usize,
    },
    Owned {
        bufs: Vec<Vec<f64>>,
        next: usize,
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
                next: 0,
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
                next: 0,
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
        let make = |(y, q): (&'s [f64], &'s [f64]), base: usize, q_eps: f64| Channels {
            t,
            s,
            y,
            q,
            base,
            q_eps,
        };
        // A stretch of whole channels: they start at sample 0 (base 0).
        let stretch = |next: &mut usize| {
            let a = *next;
            (a < t.len()).then(|| {
                *next = (a + WHOLE_STRETCH).min(t.len());
                (a, *next)
            })
        };
        match self {
            Source::Whole { chans, next } => {
                let (a, b) = stretch(next)?;
                let chs = chans
                    .iter()
                    .zip(q_eps)
                    .map(|(&c, &e)| make(c, 0, e))
                    .collect();
                Some((a, b, chs))
            }
            Source::Owned { bufs, next } => {
                let (a, b) = stretch(next)?;
                let chs = bufs
                    .chunks(2)
                    .zip(q_eps)
                    .map(|(p, &e)| make((&p[0], &p[1]), 0, e))
                    .collect();
                Some((a, b, chs))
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

/// The jobs of `axle`'s wheels, in side order: a slice of the chain's jobs,
/// which are in axle and side order.
fn axle_jobs(jobs: &[WheelJob], axle: u32) -> &[WheelJob] {
    let from = jobs.partition_point(|j| j.id.axle < axle);
    let to = jobs.partition_point(|j| j.id.axle <= axle);
    &jobs[from..to]
}

/// One task in one chain, between stretches.
struct TaskRun<'a> {
    p: &'a Passes<'a>,
    task: &'a Task,
    /// Each axle's wheels' jobs, in side order.
    axle_jobs: Vec<&'a [WheelJob]>,
    /// Each axle's wheels as indices into the task's channels.
    local: Vec<Vec<usize>>,
    eps: Vec<f64>,
    source: Source<'a>,
    axles: Vec<AxleTask<'a>>,
    signals: Vec<SignalState<'a>>,
    /// Samples done, and whether that is all of them.
    pos: usize,
    done: bool,
}

impl<'a> TaskRun<'a> {
    fn new(p: &'a Passes<'a>, task: &'a Task, record: &'a Record, q_eps: &[f64]) -> Result<Self> {
        let axle_jobs: Vec<&[WheelJob]> =
            task.axles.iter().map(|&a| axle_jobs(p.jobs, a)).collect();
        let local = axle_jobs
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
        Ok(Self {
            p,
            task,
            axle_jobs,
            local,
            eps: task.wheels.iter().map(|&w| q_eps[w]).collect(),
            source: Source::new(record, &task.wheels, p.sos)?,
            axles: Vec::new(),
            signals: Vec::new(),
            pos: 0,
            done: false,
        })
    }

    /// The next stretch through the task's axles and derived channels.
    fn step(&mut self) -> Result<()> {
        let (t, s) = (self.p.common.t, self.p.common.s);
        let Some((a, b, chs)) = self.source.next(t, s, &self.eps) else {
            self.done = true;
            return Ok(());
        };
        let (p, task) = (self.p, self.task);
        let pick = |ix: &[usize]| -> Vec<Channels> { ix.iter().map(|&k| chs[k]).collect() };
        let axle_chs: Vec<Vec<Channels>> = self.local.iter().map(|ix| pick(ix)).collect();
        if a == 0 {
            self.axles = self
                .axle_jobs
                .iter()
                .zip(&axle_chs)
                .map(|(&g, ch)| AxleTask::new(g, &p.common, ch))
                .collect();
            self.signals = task
                .signals
                .iter()
                .map(|&k| SignalState::new(&p.cp.signals[k], &p.signals, &task.wheels))
                .collect();
        }
        for lo in (a..b).step_by(BLOCK) {
            let hi = (lo + BLOCK).min(b);
            for (axle, ch) in self.axles.iter_mut().zip(&axle_chs) {
                axle.block(ch, lo, hi)?;
            }
            for sig in &mut self.signals {
                sig.block(&chs, lo, hi);
            }
        }
        self.pos = b;
        Ok(())
    }

    fn finish(self) -> TaskResult {
        let (t, s) = (self.p.common.t, self.p.common.s);
        // Finishing reads only the time base and distance.
        let end = |eps: f64| Channels {
            t,
            s,
            y: &[],
            q: &[],
            base: t.len(),
            q_eps: eps,
        };
        let eps = &self.eps;
        let axles = self
            .axles
            .into_iter()
            .zip(&self.task.axles)
            .zip(&self.local)
            .map(|((axle, &id), ix)| {
                let chs: Vec<Channels> = ix.iter().map(|&k| end(eps[k])).collect();
                let (wheels, sums) = axle.finish(&chs);
                (id, wheels, sums)
            })
            .collect();
        let signals = self
            .task
            .signals
            .iter()
            .zip(self.signals)
            .map(|(&k, st)| (k, st.finish()))
            .collect();
        TaskResult { axles, signals }
    }
}

/// One task (the same axles) through every chain, `parts[c]` being chain
/// `c`'s passes and its task; the results in chain order. The chain that is
/// furthest behind always takes the next stretch.
pub(crate) fn run_group(
    parts: &[(&Passes, &Task)],
    record: &Record,
    q_eps: &[f64],
) -> Result<Vec<TaskResult>> {
    let mut runs = parts
        .iter()
        .map(|&(p, task)| TaskRun::new(p, task, record, q_eps))
        .collect::<Result<Vec<_>>>()?;
    while let Some(run) = runs.iter_mut().filter(|r| !r.done).min_by_key(|r| r.pos) {
        run.step()?;
    }
    Ok(runs.into_iter().map(TaskRun::finish).collect())
}
