//! `campaign/index.html` from the campaign's entries: the criteria as
//! columns (in the order they first appear), each record's governing
//! verdict per criterion as a cell (its worst subject, `worst.rs`), the
//! records worst first (a failure before a pass, then the largest
//! utilisation), drawn by `derail_report::campaign`.

use super::rows::{Judgement, Row};
use super::state::{Entry, Status};
use super::worst::{severity, worse};
use derail_report::{CampaignInput, CampaignRecord, Cell, CellResult, CriterionColumn};

/// The page's input.
pub fn page_input(title: &str, sets: &str, entries: &[Entry]) -> CampaignInput {
    let mut columns: Vec<CriterionColumn> = Vec::new();
    for r in entries.iter().flat_map(|e| &e.rows) {
        if !columns
            .iter()
            .any(|c| c.set == r.set && c.criterion == r.criterion)
        {
            columns.push(CriterionColumn {
                set: r.set.clone(),
                criterion: r.criterion.clone(),
                unit: r.unit.clone(),
            });
        } else if let Some(c) = columns
            .iter_mut()
            .find(|c| c.set == r.set && c.criterion == r.criterion && c.unit.is_empty())
        {
            c.unit = r.unit.clone();
        }
    }
    let mut records: Vec<(Option<(bool, f64)>, CampaignRecord)> = entries
        .iter()
        .map(|e| {
            let governing: Vec<Option<&Row>> = columns.iter().map(|c| governing(e, c)).collect();
            let rank = governing
                .iter()
                .flatten()
                .filter(|r| r.result != Judgement::NotJudged)
                .map(|r| severity(r))
                .max_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
            let cells = governing.iter().map(|g| cell(*g)).collect();
            (
                rank,
                CampaignRecord {
                    name: e.name.clone(),
                    link: (e.status != Status::Failed).then(|| {
                        if e.report {
                            format!("{}/report.html", e.name)
                        } else {
                            format!("{}/summary.json", e.name)
                        }
                    }),
                    error: e.error.clone(),
                    speed_kmh: e.speed_kmh,
                    cells,
                },
            )
        })
        .collect();
    // Worst first; records judged on nothing last, in their given order.
    records.sort_by(|a, b| b.0.partial_cmp(&a.0).unwrap_or(std::cmp::Ordering::Equal));
    CampaignInput {
        title: title.to_string(),
        sets: sets.to_string(),
        columns,
        records: records.into_iter().map(|(_, r)| r).collect(),
    }
}

/// The record's worst judged row on the criterion, else a row not judged.
fn governing<'a>(e: &'a Entry, c: &CriterionColumn) -> Option<&'a Row> {
    let mine = e
        .rows
        .iter()
        .filter(|r| r.set == c.set && r.criterion == c.criterion);
    let judged = mine
        .clone()
        .filter(|r| r.result != Judgement::NotJudged)
        .reduce(|a, b| if worse(b, a) { b } else { a });
    judged.or_else(|| mine.clone().next())
}

fn cell(row: Option<&Row>) -> Cell {
    let Some(r) = row else {
        return Cell {
            result: CellResult::Absent,
            value: None,
            limit: None,
            subject: String::new(),
            utilisation: None,
            note: String::new(),
        };
    };
    Cell {
        result: match r.result {
            Judgement::Pass => CellResult::Pass,
            Judgement::Fail => CellResult::Fail,
            Judgement::NotJudged => CellResult::NotJudged,
        },
        value: r.value,
        limit: r.limit,
        subject: r.subject.clone(),
        utilisation: r.utilisation(),
        note: r.note.clone().unwrap_or_default(),
    }
}
