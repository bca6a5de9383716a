//! The rows of `campaign.csv` / `campaign.parquet`: one per record and
//! verdict, and one per criterion that was not judged (with its reason),
//! built from a record's evaluations alone (no files, no terminal), so that
//! any caller evaluating records (a campaign, the Python package's Dask
//! workers) builds the same table. Columns: `docs/outputs.md`, "Campaigns".

use derail_criteria::{Evaluation, Verdict};
use serde::{Deserialize, Serialize};

/// What a verdict says, as the `result` column spells it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Judgement {
    #[serde(rename = "PASS")]
    Pass,
    #[serde(rename = "FAIL")]
    Fail,
    /// The criterion could not be evaluated on this record (its reason in
    /// [`Row::note`]); never counted as a pass or a failure.
    #[serde(rename = "NOT JUDGED")]
    NotJudged,
}

impl Judgement {
    pub fn word(self) -> &'static str {
        match self {
            Judgement::Pass => "PASS",
            Judgement::Fail => "FAIL",
            Judgement::NotJudged => "NOT JUDGED",
        }
    }
}

/// One row of the campaign table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// The record's name (its subdirectory in the campaign).
    pub record: String,
    /// The criteria set.
    pub set: String,
    /// The criterion's id in the set.
    pub criterion: String,
    /// The wheel, axle or bogie side judged ("1L", "axle 2", "bogie 1
    /// left"); for one not judged, the subject it was not judged for, or
    /// empty when it was not judged for any.
    pub subject: String,
    /// The judged value, in `unit`; `None` when not judged.
    #[serde(with = "exact")]
    pub value: Option<f64>,
    /// The limit, in `unit`; `None` when not judged.
    #[serde(with = "exact")]
    pub limit: Option<f64>,
    /// How the value must stand to the limit (`<=`, `<`, `>=`, `>`).
    pub relation: String,
    /// Unit of value and limit ("" for ratios, "N", "s", "m").
    pub unit: String,
    pub result: Judgement,
    /// Where the value occurs: time \[s\] from the record's start.
    #[serde(with = "exact")]
    pub at_t_s: Option<f64>,
    /// Where the value occurs: running distance \[m\].
    #[serde(with = "exact")]
    pub at_s_m: Option<f64>,
    /// The verdict's note, or why the criterion was not judged.
    pub note: Option<String>,
}

impl Row {
    /// The `where` column: `t 12.345 s, s 410.2 m` for a judged verdict
    /// (the parts known), the reason for one not judged.
    pub fn place(&self) -> String {
        if self.result == Judgement::NotJudged {
            return self.note.clone().unwrap_or_default();
        }
        let mut parts = Vec::new();
        if let Some(t) = self.at_t_s {
            parts.push(format!("t {t:.3} s"));
        }
        if let Some(s) = self.at_s_m {
            parts.push(format!("s {s:.1} m"));
        }
        parts.join(", ")
    }

    /// How close the value is to its limit, 1 at the limit and above 1
    /// beyond it: value / limit for a maximum, limit / value for a minimum
    /// (the utilisation of `comparison.csv`); `None` when not judged or
    /// undefined (a zero limit or value).
    pub fn utilisation(&self) -> Option<f64> {
        let (v, l) = (self.value?, self.limit?);
        let u = if self.relation.starts_with('>') {
            l / v
        } else {
            v / l
        };
        u.is_finite().then_some(u.abs())
    }
}

/// The rows of one record: every verdict of every set in the order the sets
/// and their verdicts come, then each set's criteria not judged.
pub fn rows(record: &str, evaluations: &[Evaluation]) -> Vec<Row> {
    let mut out = Vec::new();
    for e in evaluations {
        out.extend(e.verdicts.iter().map(|v| verdict_row(record, v)));
        out.extend(e.skipped.iter().map(|s| Row {
            record: record.to_string(),
            set: s.preset.clone(),
            criterion: s.criterion.clone(),
            subject: s.subject.clone().unwrap_or_default(),
            value: None,
            limit: None,
            relation: String::new(),
            unit: String::new(),
            result: Judgement::NotJudged,
            at_t_s: None,
            at_s_m: None,
            note: Some(s.reason.clone()),
        }));
    }
    out
}

fn verdict_row(record: &str, v: &Verdict) -> Row {
    Row {
        record: record.to_string(),
        set: v.preset.clone(),
        criterion: v.criterion.clone(),
        subject: v.place(),
        value: Some(v.value).filter(|x| x.is_finite()),
        limit: Some(v.limit).filter(|x| x.is_finite()),
        relation: v.relation().to_string(),
        unit: v.unit.to_string(),
        result: if v.pass {
            Judgement::Pass
        } else {
            Judgement::Fail
        },
        at_t_s: v.at_t,
        at_s_m: v.at_s,
        note: v.note.clone(),
    }
}

/// Numbers kept as Rust's shortest round-trip text in the campaign's state
/// file, so that a carried-over record's rows are bit for bit those it was
/// evaluated with (a JSON number read back may differ in its last bit).
mod exact {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(v: &Option<f64>, s: S) -> Result<S::Ok, S::Error> {
        match v {
            Some(x) => s.serialize_some(&x.to_string()),
            None => s.serialize_none(),
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
        Option::<String>::deserialize(d)?
            .map(|t| t.parse().map_err(serde::de::Error::custom))
            .transpose()
    }
}
