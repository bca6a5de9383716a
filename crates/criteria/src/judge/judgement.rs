//! The parts of a verdict that depend on the quantity and how it was judged
//! (value, limit, comparison, where it occurs, notes), and whether unloaded
//! samples count against a criterion.

use crate::formulas::comparison::{Comparison, LimitSense};
use crate::sets::criterion::{Criterion, UnloadedPolicy};

/// The parts of a verdict that depend on the quantity.
pub(crate) struct Judgement {
    pub value: f64,
    pub limit: f64,
    pub comparison: Comparison,
    pub unit: &'static str,
    pub threshold: Option<f64>,
    pub at: (Option<f64>, Option<f64>),
    /// Set when unloaded samples fail a value within its limit.
    pub unloaded_note: Option<String>,
    pub note: Option<String>,
    /// The sense of the comparison (a run length is always at most).
    pub sense: LimitSense,
}

impl Judgement {
    pub(crate) fn plain(
        value: f64,
        limit: f64,
        c: &Criterion,
        at: (Option<f64>, Option<f64>),
    ) -> Self {
        Self {
            value,
            limit,
            comparison: c.comparison,
            unit: c.quantity.unit(),
            threshold: None,
            at,
            unloaded_note: None,
            note: None,
            sense: c.sense,
        }
    }

    /// Fails the judgement, with a note, when `samples` unloaded samples
    /// (`seconds` long) count as exceeding under `c`'s policy.
    pub(crate) fn with_unloaded(
        mut self,
        c: &Criterion,
        who: &str,
        seconds: f64,
        samples: usize,
    ) -> Self {
        if samples > 0 && counts_unloaded(c) {
            self.unloaded_note = Some(format!(
                "{who} unloaded for {seconds:.6} s ({samples} samples), counted as exceeding"
            ));
        }
        self
    }
}

/// Whether unloaded samples count as exceeding under `c`'s policy.
pub(crate) fn counts_unloaded(c: &Criterion) -> bool {
    c.on_unloaded == UnloadedPolicy::Exceeds
}
