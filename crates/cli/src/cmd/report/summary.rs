//! The parts of `summary.json` the report shows besides the wheels' and
//! axles' series: the verdicts, the sets with their settings flattened to
//! text, the skipped criteria, and the governing values with their places.

use anyhow::{Context, Result, bail};
use derail_report::{Peak, SetDescription, SkippedRow, VerdictRow};
use serde_json::Value;
use std::path::Path;

/// A governing value with its place: `KEY`, `KEY_t_s`, `KEY_s_m`.
pub(super) fn peak(obj: &Value, key: &str) -> Option<Peak> {
    Some(Peak {
        value: obj[key].as_f64()?,
        t: obj[format!("{key}_t_s")].as_f64()?,
        s: obj[format!("{key}_s_m")].as_f64(),
    })
}

/// The verdicts, with the Y/Q threshold of a duration rule kept in
/// `criterion` as `evaluate --report` shows it.
pub(super) fn verdicts(summary: &Value, path: &Path) -> Result<Vec<VerdictRow>> {
    let mut out = Vec::new();
    for (i, v) in summary["verdicts"]
        .as_array()
        .into_iter()
        .flatten()
        .enumerate()
    {
        let field = |k: &str| {
            v[k].as_f64().with_context(|| {
                format!("{}: verdict {}: no number \"{k}\"", path.display(), i + 1)
            })
        };
        let subject = match (&v["wheel"], &v["axle"]) {
            (Value::String(w), _) => w.clone(),
            (_, Value::Number(a)) => format!("axle {a}"),
            _ => bail!(
                "{}: verdict {}: neither \"wheel\" nor \"axle\"",
                path.display(),
                i + 1
            ),
        };
        let criterion = v["criterion"].as_str().unwrap_or("?").to_string();
        let set = v["preset"].as_str().unwrap_or("");
        out.push(VerdictRow {
            set: match v["confidence"].as_str() {
                Some(tag) => format!("{set} [{tag}]"),
                None => set.into(),
            },
            criterion: crate::report_input::criterion_label(
                &criterion,
                v["threshold"].as_f64(),
                v["zone"].as_str(),
                v["bogie"].as_u64().and(v["subject"].as_str()),
            ),
            subject,
            value: field("value")?,
            limit: field("limit")?,
            comparison: v["relation"]
                .as_str()
                .or(v["comparison"].as_str())
                .unwrap_or("<=")
                .into(),
            unit: v["unit"].as_str().unwrap_or("").into(),
            pass: v["pass"]
                .as_bool()
                .with_context(|| format!("{}: verdict {}: no \"pass\"", path.display(), i + 1))?,
            at_t: v["at_t_s"].as_f64().or(v["at_t"].as_f64()),
            at_s: v["at_s_m"].as_f64().or(v["at_s"].as_f64()),
            note: v["note"].as_str().map(str::to_string),
        });
    }
    Ok(out)
}

/// The sets of `config.sets`, each with its settings flattened.
pub(super) fn sets(summary: &Value) -> Vec<SetDescription> {
    let text = |v: &Value| v.as_str().map(str::to_string);
    summary["config"]["sets"]
        .as_array()
        .into_iter()
        .flatten()
        .map(|set| {
            let mut settings: Vec<(String, String)> = set["evaluation"]
                .as_object()
                .into_iter()
                .flatten()
                .map(|(k, v)| (k.replace('_', " "), compact(v)))
                .filter(|(_, v)| !v.is_empty())
                .collect();
            let filters = compact(&set["filters"]);
            settings.push((
                "filters (per chain)".into(),
                if filters.is_empty() {
                    "none".into()
                } else {
                    filters
                },
            ));
            let q_eps: Vec<String> = set["unloaded_threshold_N"]
                .as_array()
                .into_iter()
                .flatten()
                .map(|w| format!("{} {} N", compact(&w["wheel"]), compact(&w["q_eps_N"])))
                .collect();
            settings.push(("q_eps per wheel".into(), q_eps.join(", ")));
            SetDescription {
                name: text(&set["name"]).unwrap_or_default(),
                title: text(&set["title"]),
                standard: text(&set["standard"]),
                edition: text(&set["edition"]),
                clause: text(&set["clause"]),
                confidence: text(&set["confidence"]).unwrap_or_default(),
                confidence_meaning: text(&set["confidence_meaning"]).unwrap_or_default(),
                settings,
            }
        })
        .collect()
}

pub(super) fn skipped(summary: &Value) -> Vec<SkippedRow> {
    let text = |v: &Value| v.as_str().unwrap_or("").to_string();
    summary["skipped"]
        .as_array()
        .into_iter()
        .flatten()
        .map(|s| SkippedRow {
            set: text(&s["preset"]),
            criterion: text(&s["criterion"]),
            reason: text(&s["reason"]),
            subject: s["subject"].as_str().map(str::to_string),
        })
        .collect()
}

/// A JSON value as one line of text: strings bare, objects as `key value`
/// pairs, arrays comma-separated, nulls left out.
fn compact(v: &Value) -> String {
    match v {
        Value::Null => String::new(),
        Value::String(s) => s.clone(),
        Value::Array(items) => items
            .iter()
            .map(compact)
            .filter(|s| !s.is_empty())
            .collect::<Vec<_>>()
            .join(", "),
        Value::Object(m) => m
            .iter()
            .filter(|(_, v)| !v.is_null())
            .map(|(k, v)| format!("{} {}", k.replace('_', " "), compact(v)))
            .collect::<Vec<_>>()
            .join(" "),
        other => other.to_string(),
    }
}
