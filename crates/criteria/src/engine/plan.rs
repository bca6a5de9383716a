//! The work an evaluation plans before it reads a sample: for each criterion
//! of a set its chain, window and limits per target (`plan_criteria.rs`,
//! `plan_signals.rs` fill these in), and the processing chains, one per
//! filter setting, with what their passes compute. The passes
//! (`chain.rs`) and the judgement (`judge/`) read the plan.

use crate::engine::signals::{Signal, SignalInputs};
use crate::evaluation::Skipped;
use crate::formulas::filter::FilterSpec;
use crate::formulas::margin::Threshold;
use crate::formulas::window::WindowSpec;
use crate::record::Record;
use crate::sets::criterion::Criterion;
use crate::sets::sections::{Track, ZoneSections};

/// What a criterion is judged for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Target {
    /// Index into `record.wheels`.
    Wheel(usize),
    Axle(u32),
    /// Index into the chain's derived channels.
    Signal(usize),
}

/// A limit of one criterion for one target, in one zone (index into
/// [`Plan::zones`]) or over the record.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Limit {
    pub target: Target,
    pub zone: Option<usize>,
    pub value: f64,
}

/// A criterion ready to be judged.
#[derive(Debug, Clone)]
pub(crate) struct Planned<'a> {
    pub criterion: &'a Criterion,
    /// Index into [`Plan::chains`]; `None` for static criteria (K).
    pub chain: Option<usize>,
    /// Index into the chain's (Y/Q) windows.
    pub window: Option<usize>,
    pub limits: Vec<Limit>,
}

/// One processing chain: a filter setting and what its passes compute.
#[derive(Debug, Clone, Default)]
pub(crate) struct ChainPlan {
    pub filter: Option<FilterSpec>,
    /// Y/Q windows of the fused pass, and whether each one's values are
    /// kept (for zones and order statistics).
    pub windows: Vec<WindowSpec>,
    pub keep: Vec<bool>,
    /// Per wheel (index into `record.wheels`): distinct run limits with the
    /// criteria using each, duration-rule criteria first.
    pub thresholds: Vec<Vec<(f64, Vec<String>)>>,
    /// Derived channels (`signals.rs`) and their distinct window specs.
    pub signals: Vec<SignalPlan>,
    pub signal_windows: Vec<WindowSpec>,
}

#[derive(Debug, Clone, Default)]
pub(crate) struct Plan<'a> {
    pub planned: Vec<Planned<'a>>,
    pub chains: Vec<ChainPlan>,
    pub skipped: Vec<Skipped>,
    /// The sections of every zone the set's criteria use.
    pub zones: Vec<ZoneSections>,
}

/// What the planner knows about the record beyond its channels.
pub(crate) struct Context<'a> {
    pub record: &'a Record,
    pub has_distance: bool,
    pub yq_limit: Option<f64>,
    pub signals: &'a SignalInputs<'a>,
    pub track: &'a Track<'a>,
}

/// One derived channel's work in a pass.
#[derive(Debug, Clone)]
pub(crate) struct SignalPlan {
    pub signal: Signal,
    /// Distinct limits with the criteria using each.
    pub thresholds: Vec<(Threshold, Vec<String>)>,
    /// Indices into the chain's signal window grids.
    pub windows: Vec<usize>,
}

/// The chain of a filter setting, created on first use.
pub(crate) fn chain_for(chains: &mut Vec<ChainPlan>, filter: Option<FilterSpec>) -> usize {
    match chains.iter().position(|ch| ch.filter == filter) {
        Some(i) => i,
        None => {
            chains.push(ChainPlan {
                filter,
                ..ChainPlan::default()
            });
            chains.len() - 1
        }
    }
}
