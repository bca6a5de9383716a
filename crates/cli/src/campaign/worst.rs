//! `campaign/summary.json`: the records (evaluated, unchanged or failed,
//! with their errors) and, per criterion of each set, the worst case across
//! the campaign and where it occurred (record, subject, time, distance).
//! The worst case is a failing verdict before a passing one, then the
//! largest utilisation (value / limit for a maximum, limit / value for a
//! minimum); criteria not judged on a record count apart and never win.

use super::rows::{Judgement, Row};
use super::state::{Entry, Status};
use serde_json::{Value, json};

/// One criterion of one set across the campaign.
#[derive(Debug, Clone, PartialEq)]
pub struct Worst<'a> {
    pub set: &'a str,
    pub criterion: &'a str,
    /// The worst judged row; `None` when no record judged the criterion.
    pub row: Option<&'a Row>,
    /// Records that judged it, that failed it, and that could not judge it.
    pub judged: usize,
    pub failed: usize,
    pub not_judged: usize,
}

/// Ranks judged rows: failing first, then by utilisation.
pub fn severity(r: &Row) -> (bool, f64) {
    (
        r.result == Judgement::Fail,
        r.utilisation().unwrap_or(f64::NEG_INFINITY),
    )
}

/// Whether `a` is worse than `b`.
pub fn worse(a: &Row, b: &Row) -> bool {
    let (fa, ua) = severity(a);
    let (fb, ub) = severity(b);
    (fa, ua) > (fb, ub)
}

/// The worst case of every (set, criterion), in the order they first appear.
pub fn worst_cases(entries: &[Entry]) -> Vec<Worst<'_>> {
    let mut out: Vec<Worst> = Vec::new();
    for e in entries {
        let mut seen: Vec<(&str, &str, Judgement)> = Vec::new();
        for r in &e.rows {
            let i = match out
                .iter()
                .position(|w| w.set == r.set && w.criterion == r.criterion)
            {
                Some(i) => i,
                None => {
                    out.push(Worst {
                        set: &r.set,
                        criterion: &r.criterion,
                        row: None,
                        judged: 0,
                        failed: 0,
                        not_judged: 0,
                    });
                    out.len() - 1
                }
            };
            let w = &mut out[i];
            if r.result != Judgement::NotJudged && w.row.is_none_or(|b| worse(r, b)) {
                w.row = Some(r);
            }
            match seen
                .iter_mut()
                .find(|(s, c, _)| *s == r.set && *c == r.criterion)
            {
                Some(s) => s.2 = combine(s.2, r.result),
                None => seen.push((&r.set, &r.criterion, r.result)),
            }
        }
        for (set, criterion, result) in seen {
            let w = out
                .iter_mut()
                .find(|w| w.set == set && w.criterion == criterion)
                .expect("pushed above");
            match result {
                Judgement::Fail => {
                    w.judged += 1;
                    w.failed += 1;
                }
                Judgement::Pass => w.judged += 1,
                Judgement::NotJudged => w.not_judged += 1,
            }
        }
    }
    out
}

/// A record's result on one criterion from two of its rows: any failure
/// fails it; it is judged when any subject was.
fn combine(a: Judgement, b: Judgement) -> Judgement {
    use Judgement::*;
    match (a, b) {
        (Fail, _) | (_, Fail) => Fail,
        (Pass, _) | (_, Pass) => Pass,
        _ => NotJudged,
    }
}

/// The whole `summary.json` of a campaign.
pub fn summary(entries: &[Entry], sets: &str) -> Value {
    let count = |s: Status| entries.iter().filter(|e| e.status == s).count();
    let rows = entries.iter().flat_map(|e| &e.rows);
    let failed_verdicts = rows.clone().filter(|r| r.result == Judgement::Fail).count();
    let not_judged = rows
        .clone()
        .filter(|r| r.result == Judgement::NotJudged)
        .count();
    let read_failed = count(Status::Failed);
    json!({
        "derail_version": env!("CARGO_PKG_VERSION"),
        "criteria_set": sets,
        "pass": read_failed == 0 && failed_verdicts == 0,
        "records_total": entries.len(),
        "records_evaluated": count(Status::Evaluated),
        "records_unchanged": count(Status::Unchanged),
        "records_failed": read_failed,
        "verdicts_total": rows.clone().count() - not_judged,
        "verdicts_failed": failed_verdicts,
        "verdicts_not_judged": not_judged,
        "records": entries.iter().map(record).collect::<Vec<_>>(),
        "worst": worst_cases(entries).iter().map(worst).collect::<Vec<_>>(),
    })
}

fn record(e: &Entry) -> Value {
    let failed = e
        .rows
        .iter()
        .filter(|r| r.result == Judgement::Fail)
        .count();
    let judged = e
        .rows
        .iter()
        .filter(|r| r.result != Judgement::NotJudged)
        .count();
    json!({
        "record": e.name,
        "file": e.file,
        "sha256": e.sha256,
        "status": e.status,
        "error": e.error,
        "pass": (e.status != Status::Failed).then_some(failed == 0),
        "verdicts_total": judged,
        "verdicts_failed": failed,
        "verdicts_not_judged": e.rows.len() - judged,
        "speed_kmh": e.speed_kmh,
        "dir": (e.status != Status::Failed).then_some(&e.name),
    })
}

fn worst(w: &Worst) -> Value {
    let r = w.row;
    json!({
        "set": w.set,
        "criterion": w.criterion,
        "result": r.map_or("NOT JUDGED", |r| r.result.word()),
        "record": r.map(|r| &r.record),
        "subject": r.map(|r| &r.subject),
        "value": r.and_then(|r| r.value),
        "limit": r.and_then(|r| r.limit),
        "relation": r.map(|r| &r.relation),
        "unit": r.map(|r| &r.unit),
        "utilisation": r.and_then(Row::utilisation),
        "at_t_s": r.and_then(|r| r.at_t_s),
        "at_s_m": r.and_then(|r| r.at_s_m),
        "records_judged": w.judged,
        "records_failed": w.failed,
        "records_not_judged": w.not_judged,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(record: &str, value: Option<f64>, limit: f64, relation: &str, result: Judgement) -> Row {
        Row {
            record: record.into(),
            set: "s".into(),
            criterion: "c".into(),
            subject: "1L".into(),
            value,
            limit: value.map(|_| limit),
            relation: relation.into(),
            unit: String::new(),
            result,
            at_t_s: Some(1.0),
            at_s_m: None,
            note: None,
        }
    }

    fn entry(name: &str, rows: Vec<Row>) -> Entry {
        Entry {
            name: name.into(),
            file: name.into(),
            path: name.into(),
            sha256: None,
            settings: String::new(),
            status: Status::Evaluated,
            error: None,
            rows,
            speed_kmh: None,
            report: false,
            bytes: 0,
            seconds: 0.0,
        }
    }

    #[test]
    fn a_failure_outranks_a_larger_passing_utilisation_and_not_judged_never_wins() {
        // 0.9 against <= 1.0 is utilisation 0.9 but a pass; the failing
        // minimum 0.3 against >= 0.4 (utilisation 0.4 / 0.3) wins.
        let entries = vec![
            entry("a", vec![row("a", Some(0.9), 1.0, "<=", Judgement::Pass)]),
            entry("b", vec![row("b", Some(0.3), 0.4, ">=", Judgement::Fail)]),
            entry("c", vec![row("c", None, 0.0, "", Judgement::NotJudged)]),
        ];
        let w = worst_cases(&entries);
        assert_eq!(w.len(), 1);
        assert_eq!(w[0].row.unwrap().record, "b");
        assert_eq!((w[0].judged, w[0].failed, w[0].not_judged), (2, 1, 1));
        assert!((w[0].row.unwrap().utilisation().unwrap() - 0.4 / 0.3).abs() < 1e-15);
    }
}
