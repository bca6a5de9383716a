//! Where an evaluation goes: one sink per output (terminal table,
//! `summary.json`, `events.csv`, derived series). The numerical core returns
//! plain [`Evaluation`]s; each sink turns them into its own form, so adding an
//! output never touches the numerics. File layouts: `docs/outputs.md`.

pub mod atomic;
pub mod comparison;
pub mod events;
pub mod report;
pub mod result_dir;
pub mod series;
pub mod summary;
pub mod table;
pub mod text;

use derail_criteria::{CriteriaSet, Evaluation, Record};
use derail_io::Provenance;

/// Everything a sink may need about one `derail evaluate` run.
pub struct Run<'a> {
    pub record: &'a Record,
    pub provenance: &'a Provenance,
    /// One evaluation per criteria set, in the order the user gave them.
    pub evaluations: &'a [Evaluation],
    /// The sets evaluated, in the same order (their criteria's definitions).
    pub sets: &'a [CriteriaSet],
    /// Plausibility warnings about the input (also printed on stderr).
    pub warnings: &'a [String],
}

impl Run<'_> {
    /// The comma list of the sets' names (`criteria_set` in summary.json).
    pub fn set_names(&self) -> String {
        self.evaluations
            .iter()
            .map(|e| e.set.name.as_str())
            .collect::<Vec<_>>()
            .join(",")
    }

    /// Whether every verdict of every set passes.
    pub fn passes(&self) -> bool {
        self.evaluations.iter().all(Evaluation::passes)
    }

    /// (failed, total) verdict counts over all sets.
    pub fn verdict_counts(&self) -> (usize, usize) {
        let all = self.evaluations.iter().flat_map(|e| &e.verdicts);
        let total = all.clone().count();
        (all.filter(|v| !v.pass).count(), total)
    }
}

/// An output of an evaluation run.
pub trait Sink {
    /// Writes the run; an error stops the command with exit code 2.
    fn write(&mut self, run: &Run) -> anyhow::Result<()>;
}
