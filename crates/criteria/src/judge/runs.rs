//! Judging against a duration rule: the longest exceedance run of a wheel
//! or a derived channel against its minimum run length or time (t0), and
//! JNR's inverse-time limit on each run of a wheel.

use crate::sets::criterion::{Criterion, DurationRule};

use crate::evaluation::WheelResult;
use crate::formulas::comparison::LimitSense;
use crate::formulas::duration::Run;
use crate::formulas::window::Domain;
use crate::judge::judgement::{Judgement, counts_unloaded};

pub(crate) fn wheel_runs(w: &WheelResult, limit: f64) -> &[Run] {
    w.runs
        .iter()
        .find(|r| r.summary.limit == limit)
        .map(|r| r.summary.runs.as_slice())
        .unwrap_or_default()
}

/// The longest run against a duration rule (t0, minimum run length).
pub(crate) fn judge_runs(
    c: &Criterion,
    runs: &[Run],
    limit: f64,
    rule: DurationRule,
    what: &str,
) -> Judgement {
    let (domain, (max, comparison)) = (rule.domain(), rule.bound());
    let length = |r: &Run| match domain {
        Domain::Time => r.duration(),
        Domain::Distance => r.length_m().unwrap_or(0.0),
    };
    let longest = runs.iter().max_by(|a, b| length(a).total_cmp(&length(b)));
    let censored = longest.is_some_and(|r| r.censored_start || r.censored_end);
    let beyond = match c.sense {
        LimitSense::Upper => "above",
        LimitSense::Lower => "below",
    };
    let mut note = format!("{} runs {beyond} {what} {limit}", runs.len());
    if let Some(peak) = longest.and_then(|r| r.peak) {
        note.push_str(&format!(", the longest peaks at {:.3}", peak.yq));
    }
    if censored {
        note = "the longest run touches the record's start or end; it may be longer".to_string();
    }
    Judgement {
        value: longest.map_or(0.0, length),
        limit: max,
        comparison,
        unit: domain.unit(),
        threshold: Some(limit),
        at: longest.map_or((None, None), |r| (Some(r.start_t), r.start_s)),
        unloaded_note: None,
        note: Some(note),
        sense: LimitSense::Upper,
    }
}

/// JNR's inverse-time limit: each run above `base` against
/// `base below_s / t` at its duration `t` (`base` from `below_s` on); the
/// verdict is the run nearest to, or furthest beyond, its curve.
pub(crate) fn judge_inverse_time(
    c: &Criterion,
    w: &WheelResult,
    limit: f64,
    base: f64,
    below_s: f64,
) -> Judgement {
    let runs = wheel_runs(w, limit);
    let allowed = |t: f64| {
        if t >= below_s {
            base
        } else {
            base * below_s / t
        }
    };
    // Unloaded time in a run counts as Y/Q = +inf (paper section 4.2.2 (3),
    // spec §9.3), so such a run exceeds any finite curve and governs, whatever
    // the other runs' peaks; a run without a loaded sample is unloaded
    // throughout.
    let counts = counts_unloaded(c);
    let severity = |r: &Run| match r.peak {
        Some(_) if counts && r.unloaded_s > 0.0 => f64::INFINITY,
        Some(p) => p.yq / allowed(r.duration()),
        None => f64::INFINITY,
    };
    let governing = runs
        .iter()
        .max_by(|a, b| severity(a).total_cmp(&severity(b)));
    let mut j = match governing {
        Some(r) => {
            let lim = allowed(r.duration());
            let value = r.peak.map_or(lim, |p| p.yq);
            let mut j = Judgement::plain(value, lim, c, (Some(r.start_t), r.start_s));
            j.note = Some(format!(
                "{} runs above {base}; governing run {:.1} ms, limit {base} x {below_s} s / t = {lim:.3}{}",
                runs.len(),
                r.duration() * 1e3,
                if r.censored_start || r.censored_end {
                    " (touches the record's end)"
                } else {
                    ""
                }
            ));
            if r.peak.is_none() || (r.unloaded_s > 0.0 && counts) {
                j.unloaded_note = Some(format!(
                    "the wheel is unloaded for {:.3} ms of that run (counted as exceeding)",
                    r.unloaded_s * 1e3
                ));
            }
            j
        }
        None => {
            let value = w.yq_max.map_or(0.0, |p| p.value);
            let at = w.yq_max.map_or((None, None), |p| (Some(p.t), p.s));
            let mut j = Judgement::plain(value, base, c, at);
            j.note = Some(format!("no run above {base}"));
            j
        }
    };
    j.threshold = Some(limit);
    j
}
