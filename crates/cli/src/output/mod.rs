//! Where an evaluation goes: one sink per output (terminal table,
//! `summary.json`, `events.csv`, derived series). The numerical core returns
//! plain [`Evaluation`]s; each sink turns them into its own form, so adding an
//! output never touches the numerics. File layouts: `docs/outputs.md`.

pub mod atomic;
pub mod comparison;
pub mod events;
pub mod report;
pub mod result_dir;
pub mod rise;
pub mod series;
pub mod summary;
pub mod table;
pub mod text;

use derail_criteria::{CriteriaSet, Evaluation, Record, WheelRise};
use derail_io::Provenance;

/// Everything a sink may need about one `derail evaluate` run.
pub struct Run<'a> {
    pub record: &'a Record,
    pub provenance: &'a Provenance,
    /// One evaluation per criteria set, in the order the user gave them.
    pub evaluations: &'a [Evaluation],
    /// The sets evaluated, in the same order (their criteria's definitions).
    pub sets: &'a [CriteriaSet],
    /// The rise of each wheel with a rise channel (`Z1L`), record order.
    pub rises: &'a [WheelRise],
    /// Plausibility warnings about the input (also printed on stderr).
    pub warnings: &'a [String],
    /// `--strict`: a criterion not judged counts as a failure.
    pub strict: bool,
    /// Where each set came from (same order as `evaluations`).
    pub origins: &'a [crate::set_origin::SetOrigin],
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

    /// Whether the run passes: something was judged, no judged verdict
    /// fails and (with `--strict`) nothing was left not judged.
    pub fn passes(&self) -> bool {
        self.result() == RunResult::Pass
    }

    /// (failed, total) judged verdict counts over all sets.
    pub fn verdict_counts(&self) -> (usize, usize) {
        let c = self.counts();
        (c.failed, c.judged)
    }

    /// The judged, passed, failed and not judged counts over all sets.
    pub fn counts(&self) -> Counts {
        Counts::of(self.evaluations)
    }

    /// Where the `i`th set came from (built-in when not recorded).
    pub fn origin(&self, i: usize) -> crate::set_origin::SetOrigin {
        self.origins
            .get(i)
            .cloned()
            .unwrap_or(crate::set_origin::SetOrigin::Builtin)
    }

    /// The overall result (`docs/outputs.md`, "Result and exit code").
    pub fn result(&self) -> RunResult {
        self.counts().result(self.strict)
    }
}

/// How many verdicts were judged, passed and failed, and how many criteria
/// (per wheel, axle or zone where that is how far they got) were not judged.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct Counts {
    pub judged: usize,
    pub passed: usize,
    pub failed: usize,
    pub not_judged: usize,
}

impl Counts {
    pub fn of(evaluations: &[Evaluation]) -> Self {
        let verdicts = evaluations.iter().flat_map(|e| &e.verdicts);
        let judged = verdicts.clone().count();
        let failed = verdicts.filter(|v| !v.pass).count();
        Counts {
            judged,
            passed: judged - failed,
            failed,
            not_judged: evaluations.iter().map(|e| e.skipped.len()).sum(),
        }
    }

    /// FAIL when a judged verdict fails (or, `strict`, one was not
    /// judged); NOT JUDGED when nothing was judged; else PASS.
    pub fn result(self, strict: bool) -> RunResult {
        if self.failed > 0 || (strict && self.not_judged > 0) {
            RunResult::Fail
        } else if self.judged == 0 {
            RunResult::NotJudged
        } else {
            RunResult::Pass
        }
    }

    /// The result line's parenthesis: `0 of 12 judged verdicts fail; 52
    /// not judged` (the short form `0 of 4 verdicts fail` when everything
    /// was judged).
    pub fn describe(self, strict: bool) -> String {
        let fails = if self.not_judged == 0 {
            format!("{} of {} verdicts fail", self.failed, self.judged)
        } else {
            format!(
                "{} of {} judged verdicts fail; {} not judged",
                self.failed, self.judged, self.not_judged
            )
        };
        match self.result(strict) {
            RunResult::NotJudged => format!(
                "no criterion could be judged: {} not judged, reasons above",
                self.not_judged
            ),
            RunResult::Fail if strict && self.failed == 0 => {
                format!("--strict: not judged counts as failing; {fails}")
            }
            _ => fails,
        }
    }
}

/// The overall result of a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RunResult {
    Pass,
    Fail,
    NotJudged,
}

impl RunResult {
    /// `PASS`, `FAIL`, `NOT JUDGED` (summary.json's `result`).
    pub fn word(self) -> &'static str {
        match self {
            RunResult::Pass => "PASS",
            RunResult::Fail => "FAIL",
            RunResult::NotJudged => "NOT JUDGED",
        }
    }
}

/// An output of an evaluation run.
pub trait Sink {
    /// Writes the run; an error stops the command with exit code 2.
    fn write(&mut self, run: &Run) -> anyhow::Result<()>;
}
