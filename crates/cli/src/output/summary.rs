//! `summary.json`: the governing values per wheel and axle, the configuration
//! actually used and every verdict. The keys listed in `docs/outputs.md` (and
//! issue #2) are stable; new keys may be added. Undefined values are `null`.

use super::{Counts, Run, RunResult, Sink, atomic};
use anyhow::Result;
use derail_criteria::{AxleResult, Evaluation, Skipped, Subject, Verdict, WheelResult};
use serde_json::{Value, json};
use std::path::PathBuf;

pub struct SummaryJson {
    pub path: PathBuf,
}

impl Sink for SummaryJson {
    fn write(&mut self, run: &Run) -> Result<()> {
        let mut text = serde_json::to_string_pretty(&summary(run))?;
        text.push('\n');
        atomic::write(&self.path, text.as_bytes())
    }
}

/// The whole summary document of a run.
pub fn summary(run: &Run) -> Value {
    let p = run.provenance;
    let first = run.evaluations.first();
    let verdicts: Vec<Value> = run
        .evaluations
        .iter()
        .flat_map(|e| e.verdicts.iter().map(move |v| verdict(e, v)))
        .collect();
    let (failed, total) = run.verdict_counts();
    json!({
        "derail_version": env!("CARGO_PKG_VERSION"),
        "criteria_set": run.set_names(),
        "pass": run.passes(),
        "result": run.result().word(),
        "strict": run.strict,
        "counts": run.counts(),
        "verdicts_failed": failed,
        "verdicts_total": total,
        "input": {
            "file": p.file.display().to_string(),
            "format": p.format,
            "sha256": p.sha256,
            "bytes": p.bytes,
            "samples": run.record.len(),
            "duration_s": run.record.duration(),
            "channel_map": p.channel_map.as_ref().map(|m| m.display().to_string()),
        },
        "config": config(run),
        "wheels": first.map(|e| e.wheels().iter().map(wheel).collect::<Vec<_>>()).unwrap_or_default(),
        "axles": first.map(|e| e.axles().iter().map(axle).collect::<Vec<_>>()).unwrap_or_default(),
        "verdicts": verdicts,
        "skipped": run.evaluations.iter().flat_map(|e| &e.skipped).map(not_judged).collect::<Vec<_>>(),
        "rise": run.rises.iter().map(super::rise::json).collect::<Vec<_>>(),
        "warnings": run.warnings,
        "sets": run.evaluations.iter().enumerate().map(|(i, e)| set_detail(e, run, i)).collect::<Vec<_>>(),
    })
}

/// Every setting that shaped the numbers: per set its metadata, filters
/// (with their second-order sections), windows, thresholds; and how each
/// column of the file became a channel.
fn config(run: &Run) -> Value {
    let p = run.provenance;
    json!({
        "sets": run.evaluations.iter().enumerate().map(|(i, e)| json!({
            "name": e.set.name,
            "origin": run.origin(i).to_json(),
            "title": e.set.title,
            "standard": e.set.standard,
            "edition": e.set.edition,
            "clause": e.set.clause,
            "confidence": e.set.confidence,
            "confidence_meaning": e.set.confidence.meaning(),
            "unconfirmed": e.set.unconfirmed,
            "evaluation": e.config,
            "filters": e.chains.iter().map(|c| &c.filter).collect::<Vec<_>>(),
            "unloaded_threshold_N": e.wheels().iter().map(|w| json!({"wheel": w.id, "q_eps_N": w.q_eps})).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
        "channels": p.channels,
        "wheel_parameters": p.wheels,
        "notes": p.notes,
    })
}

/// A criterion not judged: set, criterion, subject (`null`: not judged for
/// any), reason, and `status` "not_judged".
fn not_judged(s: &Skipped) -> Value {
    json!({
        "preset": s.preset,
        "criterion": s.criterion,
        "subject": s.subject,
        "reason": s.reason,
        "status": "not_judged",
    })
}

fn set_detail(e: &Evaluation, run: &Run, i: usize) -> Value {
    let (counts, strict) = (Counts::of(std::slice::from_ref(e)), run.strict);
    json!({
        "name": e.set.name,
        "origin": run.origin(i).to_json(),
        "confidence": e.set.confidence,
        "pass": counts.result(strict) == RunResult::Pass,
        "result": counts.result(strict).word(),
        "counts": counts,
        "bogies": e.bogies,
        "zones": e.zones,
        "wheels": e.wheels().iter().map(wheel).collect::<Vec<_>>(),
        "axles": e.axles().iter().map(axle).collect::<Vec<_>>(),
    })
}

/// One wheel's governing values (primary chain of the set).
pub fn wheel(w: &WheelResult) -> Value {
    let smv = w
        .windows
        .iter()
        .find(|s| s.spec.domain == derail_criteria::Domain::Distance)
        .or(w.windows.first());
    let t0_run = w.runs.first().and_then(|r| r.summary.longest());
    json!({
        "id": w.id,
        "axle": w.id.axle,
        "side": w.id.side.word(),
        "q0_N": w.q0,
        "q_eps_N": w.q_eps,
        "yq_max": w.yq_max.map(|p| p.value),
        "yq_max_t_s": w.yq_max.map(|p| p.t),
        "yq_max_s_m": w.yq_max.and_then(|p| p.s),
        "yq_smv_max": w.yq_smv_max(),
        "yq_smv_window": smv.map(|s| s.spec),
        "yq_smv_max_centre": smv.and_then(|s| s.max.map(|m| m.centre)),
        "dq_q0_max": w.dq_q0_max.map(|p| p.value),
        "dq_q0_max_t_s": w.dq_q0_max.map(|p| p.t),
        "t0_s": w.t0_s(),
        "t0_limit": w.runs.first().map(|r| r.summary.limit),
        "t0_start_t_s": t0_run.map(|r| r.start_t),
        "t0_censored": t0_run.map(|r| r.censored_start || r.censored_end),
        "t0_events": w.runs.first().map(|r| r.summary.runs.len()),
        "unloaded_s": w.unloaded_s,
        "unloaded_samples": w.unloaded_samples,
        "events": w.runs.iter().map(|r| r.summary.runs.len()).sum::<usize>(),
    })
}

pub fn axle(a: &AxleResult) -> Value {
    json!({
        "axle": a.axle,
        "sum_abs_yq_max": a.sum_abs_yq_max.map(|p| p.value),
        "sum_abs_yq_max_t_s": a.sum_abs_yq_max.map(|p| p.t),
        "sum_abs_yq_max_s_m": a.sum_abs_yq_max.and_then(|p| p.s),
        "either_unloaded_s": a.either_unloaded_s,
        "k_ratio": a.k.map(|k| k.k),
        "k_static_loads_N": a.k.map(|k| json!({"left": k.ql0, "right": k.qr0, "origin": k.origin})),
    })
}

fn verdict(e: &Evaluation, v: &Verdict) -> Value {
    let (wheel, axle) = match v.subject {
        Subject::Wheel(id) => (Some(id.to_string()), None),
        Subject::Axle(a) => (None, Some(a)),
    };
    json!({
        "preset": v.preset,
        "preset_confidence": e.set.confidence,
        "confidence": v.confidence,
        "confirmed": v.confidence.is_confirmed(),
        "criterion": v.criterion,
        "quantity": v.quantity,
        "wheel": wheel,
        "axle": axle,
        "value": v.value,
        "limit": v.limit,
        "comparison": v.comparison,
        "relation": v.relation(),
        "subject": v.place(),
        "bogie": v.bogie,
        "zone": v.zone,
        "statistic": v.statistic,
        "unit": v.unit,
        "pass": v.pass,
        "status": if v.pass { "passed" } else { "failed" },
        "threshold": v.threshold,
        "at_t_s": v.at_t,
        "at_s_m": v.at_s,
        "note": v.note,
    })
}
