//! The presets side by side (issue #7): one row per quantity and kind of
//! measure, one column per criteria set, each cell the set's governing
//! verdict on that row. `comparison.csv` holds the same cells in long form
//! (one line per row and set) for scripts; the terminal prints the grid.
//!
//! Governing verdict: a failing one before a passing one, then the one
//! nearest its limit (largest utilisation, see [`utilisation`]). The cell's
//! confidence mark is the criterion's own tag, so an unconfirmed value is
//! never shown without its `[U]`.

use super::text::{Table, amount};
use super::{Run, Sink, atomic};
use anyhow::Result;
use derail_criteria::{
    CriteriaSet, Criterion, Evaluation, LimitRule, LimitSense, Quantity, Verdict,
};
use std::path::PathBuf;

/// How a criterion reduces its quantity: the rows of the comparison.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Measure {
    /// The raw (or filtered) signal's maximum, minimum or order statistic.
    Peak,
    /// A statistic of a sliding window's means (2 m mean, 99.85 % of them).
    Windowed,
    /// The length of runs beyond the limit (t0, 5 ft, 50 ms, inverse time).
    Run,
}

impl Measure {
    pub fn of(c: &Criterion) -> Self {
        if c.duration.is_some() || matches!(c.limit, LimitRule::InverseTime { .. }) {
            Measure::Run
        } else if c.window.is_some() {
            Measure::Windowed
        } else {
            Measure::Peak
        }
    }

    fn short(self) -> &'static str {
        match self {
            Measure::Peak => "peak",
            Measure::Windowed => "window",
            Measure::Run => "run",
        }
    }

    fn word(self) -> &'static str {
        match self {
            Measure::Peak => "peak",
            Measure::Windowed => "windowed",
            Measure::Run => "run beyond limit",
        }
    }
}

/// One cell: a set's governing verdict for one row, with its counts.
pub struct Cell<'a> {
    pub verdict: &'a Verdict,
    pub verdicts: usize,
    pub failed: usize,
}

/// One row: a quantity and measure, with a cell per set (`None`: the set
/// has no criterion on it).
pub struct Row<'a> {
    pub quantity: Quantity,
    pub measure: Measure,
    pub cells: Vec<Option<Cell<'a>>>,
}

impl Row<'_> {
    /// "Y/Q run" (European lettering: Y/Q is also L/V and Q/P).
    pub fn label(&self) -> String {
        format!(
            "{} {}",
            self.quantity.symbol(derail_criteria::Labels::Eu),
            self.measure.short()
        )
    }
}

/// The rows' order: the paper's indices first, then the derived channels.
fn rank(q: Quantity) -> usize {
    use Quantity::*;
    [
        Yq,
        DqQ0,
        AxleSumYq,
        WheelVerticalLoadRatio,
        TrackShiftForce,
        NetAxleLv,
        TruckSideLv,
        TruckSideVertical,
        KRatio,
    ]
    .iter()
    .position(|&x| x == q)
    .unwrap_or(usize::MAX)
}

/// How close a verdict's value is to its limit: value / limit for a maximum,
/// limit / value for a minimum (1 = at the limit; larger is worse).
pub fn utilisation(v: &Verdict) -> f64 {
    let (num, den) = match v.sense {
        LimitSense::Upper => (v.value.abs(), v.limit.abs()),
        LimitSense::Lower => (v.limit.abs(), v.value.abs()),
    };
    if den > 0.0 {
        num / den
    } else if num > 0.0 {
        f64::INFINITY
    } else {
        0.0
    }
}

fn worse(a: &Verdict, b: &Verdict) -> bool {
    match (a.pass, b.pass) {
        (false, true) => true,
        (true, false) => false,
        _ => utilisation(a) > utilisation(b),
    }
}

fn criterion<'a>(sets: &'a [CriteriaSet], v: &Verdict) -> Option<&'a Criterion> {
    sets.iter()
        .find(|s| s.name == v.preset)?
        .criteria
        .iter()
        .find(|c| c.id == v.criterion)
}

/// The grid of a run, rows in the order of the quantities' first use.
pub fn rows<'a>(run: &Run<'a>) -> Vec<Row<'a>> {
    let mut rows: Vec<Row<'a>> = Vec::new();
    let n = run.evaluations.len();
    for (col, e) in run.evaluations.iter().enumerate() {
        for v in &e.verdicts {
            let measure = criterion(run.sets, v).map_or(Measure::Peak, Measure::of);
            let i = match rows
                .iter()
                .position(|r| r.quantity == v.quantity && r.measure == measure)
            {
                Some(i) => i,
                None => {
                    rows.push(Row {
                        quantity: v.quantity,
                        measure,
                        cells: (0..n).map(|_| None).collect(),
                    });
                    rows.len() - 1
                }
            };
            let cell = &mut rows[i].cells[col];
            match cell {
                None => {
                    *cell = Some(Cell {
                        verdict: v,
                        verdicts: 1,
                        failed: usize::from(!v.pass),
                    })
                }
                Some(c) => {
                    c.verdicts += 1;
                    c.failed += usize::from(!v.pass);
                    if worse(v, c.verdict) {
                        c.verdict = v;
                    }
                }
            }
        }
    }
    rows.sort_by_key(|r| (rank(r.quantity), r.measure));
    rows
}

/// "1R 30.0 ms <= 15.0 ms FAIL [B]", "z2 ..." in a test zone, and "(3 fail)"
/// when more verdicts than the shown one fail.
pub fn cell_text(c: &Cell) -> String {
    let v = c.verdict;
    let mut s = format!(
        "{} {} {} {} {} [{}]",
        v.place(),
        amount(v.value, v.unit),
        v.relation(),
        amount(v.limit, v.unit),
        if v.pass { "PASS" } else { "FAIL" },
        v.confidence.letter()
    );
    if let Some(z) = &v.zone {
        s = format!("z{z} {s}");
    }
    // A failing verdict governs, so the shown one is among those counted.
    if c.failed > 1 {
        s.push_str(&format!(" ({} fail)", c.failed));
    }
    s
}

/// What the rows' labels and the cells mean, printed under the table.
pub const LEGEND: &str = "rows: quantity (Y/Q = L/V = Q/P; dQ/Q0 = dP/P; sum Y = H = net axle L) and measure \
(peak: maximum or order statistic of the signal; window: of sliding-window means; run: length of the runs beyond the limit); \
cells: the set's governing verdict (a failing one first, else the one nearest its limit): where, value relation limit, result, \
[confidence] (C, B confirmed; S, U, I not: check before relying on it); zN: test zone; (n fail): failing verdicts in the cell; \
every verdict in comparison.csv and summary.json";

/// The side-by-side table for the terminal.
pub fn render(run: &Run) -> String {
    let mut header = vec!["quantity".to_string()];
    header.extend(run.evaluations.iter().map(set_header));
    let refs: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut t = Table::new(&refs);
    for r in rows(run) {
        let mut cells = vec![r.label()];
        cells.extend(
            r.cells
                .iter()
                .map(|c| c.as_ref().map_or_else(|| "-".into(), cell_text)),
        );
        t.row(cells);
    }
    t.render()
}

fn set_header(e: &Evaluation) -> String {
    // A set that judged nothing neither passes nor fails.
    let verdict = super::Counts::of(std::slice::from_ref(e))
        .result(false)
        .word();
    format!("{} [{}] {verdict}", e.set.name, e.set.confidence.letter())
}

/// `comparison.csv`, one line per row and set that judges it.
pub struct ComparisonCsv {
    pub path: PathBuf,
}

pub const COLUMNS: [&str; 19] = [
    "quantity",
    "measure",
    "symbol",
    "preset",
    "preset_confidence",
    "confidence",
    "criterion",
    "subject",
    "zone",
    "statistic",
    "value",
    "relation",
    "limit",
    "unit",
    "result",
    "utilisation",
    "verdicts",
    "verdicts_failed",
    "note",
];

impl Sink for ComparisonCsv {
    fn write(&mut self, run: &Run) -> Result<()> {
        let mut w = csv::Writer::from_writer(Vec::new());
        w.write_record(COLUMNS)?;
        for r in rows(run) {
            for (e, c) in run.evaluations.iter().zip(&r.cells) {
                let Some(c) = c else { continue };
                let v = c.verdict;
                w.write_record([
                    r.quantity.name().to_string(),
                    r.measure.word().to_string(),
                    r.quantity.symbol(e.set.labels).to_string(),
                    e.set.name.clone(),
                    e.set.confidence.letter().to_string(),
                    v.confidence.letter().to_string(),
                    v.criterion.clone(),
                    v.place(),
                    v.zone.clone().unwrap_or_default(),
                    v.statistic.clone(),
                    format!("{}", v.value),
                    v.relation().to_string(),
                    format!("{}", v.limit),
                    v.unit.to_string(),
                    if v.pass { "PASS" } else { "FAIL" }.to_string(),
                    format!("{:.6}", utilisation(v)),
                    c.verdicts.to_string(),
                    c.failed.to_string(),
                    v.note.clone().unwrap_or_default(),
                ])?;
            }
        }
        let bytes = w.into_inner().map_err(|e| anyhow::anyhow!("{e}"))?;
        atomic::write(&self.path, &bytes)
    }
}
