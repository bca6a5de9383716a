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

/// A criterion for one wheel, axle or derived channel: judged, or not
/// judged with the reason (its value is undefined and its rule does not
/// count the undefined samples).
pub(crate) enum Outcome {
    Judged(Judgement),
    NotJudged(String),
}

impl From<Judgement> for Outcome {
    fn from(j: Judgement) -> Self {
        Outcome::Judged(j)
    }
}

/// A value undefined throughout (`what`, e.g. "Y/Q"), because `who` is
/// unloaded: under a rule that counts unloaded samples as exceeding (paper
/// section 4.2.2 (3): unloaded is Y/Q = +inf) the criterion fails with the
/// value +inf; under a rule that leaves them out nothing is left to judge.
pub(crate) fn undefined_throughout(
    c: &Criterion,
    limit: f64,
    who: &str,
    what: &str,
    at: (Option<f64>, Option<f64>),
) -> Outcome {
    if counts_unloaded(c) {
        let mut j = Judgement::plain(f64::INFINITY, limit, c, at);
        j.unloaded_note = Some(format!(
            "{who}: {what} undefined throughout (unloaded), counted as exceeding"
        ));
        Outcome::Judged(j)
    } else {
        Outcome::NotJudged(format!(
            "{who}: {what} is undefined throughout (unloaded at every sample) and criterion `{}` leaves unloaded samples out (on_unloaded = \"ignore\"); check the wheel load channel and its sign",
            c.id
        ))
    }
}
