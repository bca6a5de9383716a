//! The terminal table: governing values per wheel and axle of each set, then
//! every verdict with PASS/FAIL and where it occurs, and every criterion not
//! judged with NOT JUDGED and why; the result line over what was judged.

use super::text::{Table, amount};
use super::{Run, Sink};
use anyhow::Result;
use derail_criteria::{Evaluation, Skipped, Verdict};
use std::io::Write;

pub struct TerminalTable<W: Write> {
    pub out: W,
}

/// A number with `digits` decimals, or "-" when undefined.
pub fn num(v: Option<f64>, digits: usize) -> String {
    v.map(|x| format!("{x:.digits$}"))
        .unwrap_or_else(|| "-".into())
}

fn ms(v: Option<f64>) -> String {
    v.map(|x| format!("{:.1}", x * 1e3))
        .unwrap_or_else(|| "-".into())
}

fn wheels_table(e: &Evaluation) -> String {
    let mut t = Table::new(&[
        "wheel",
        "Y/Q max",
        "at t [s]",
        "at s [m]",
        "smv max",
        "dQ/Q0 max",
        "t0 [ms]",
        "over",
        "unloaded [ms]",
        "events",
    ]);
    for w in e.wheels() {
        t.row(vec![
            w.id.to_string(),
            num(w.yq_max.map(|p| p.value), 3),
            num(w.yq_max.map(|p| p.t), 3),
            num(w.yq_max.and_then(|p| p.s), 1),
            num(w.yq_smv_max(), 3),
            num(w.dq_q0_max.map(|p| p.value), 3),
            ms(w.t0_s()),
            num(w.runs.first().map(|r| r.summary.limit), 2),
            ms(Some(w.unloaded_s)),
            w.runs
                .iter()
                .map(|r| r.summary.runs.len())
                .sum::<usize>()
                .to_string(),
        ]);
    }
    t.render()
}

fn axles_table(e: &Evaluation) -> String {
    let mut t = Table::new(&[
        "axle",
        "sum|Y/Q| max",
        "at t [s]",
        "either unloaded [ms]",
        "K",
    ]);
    for a in e.axles() {
        t.row(vec![
            a.axle.to_string(),
            num(a.sum_abs_yq_max.map(|p| p.value), 3),
            num(a.sum_abs_yq_max.map(|p| p.t), 3),
            ms(Some(a.either_unloaded_s)),
            num(a.k.map(|k| k.k), 3),
        ]);
    }
    t.render()
}

fn verdict_cells(v: &Verdict) -> Vec<String> {
    let mut place = Vec::new();
    if let Some(z) = &v.zone {
        place.push(format!("zone {z}"));
    }
    if let Some(t) = v.at_t {
        place.push(format!("t={t:.3} s"));
    }
    if let Some(s) = v.at_s {
        place.push(format!("s={s:.1} m"));
    }
    // A value within its limit that fails says why (unloaded samples), as
    // does an undefined one (a wheel unloaded throughout, +inf).
    if !v.pass && (v.sense.holds(v.comparison, v.value, v.limit) || !v.value.is_finite()) {
        place.extend(v.note.clone());
    }
    vec![
        format!("{} [{}]", v.preset, v.confidence.letter()),
        v.criterion.clone(),
        v.place(),
        amount(v.value, v.unit),
        format!("{} {}", v.relation(), amount(v.limit, v.unit)),
        if v.pass { "PASS".into() } else { "FAIL".into() },
        place.join(", "),
    ]
}

/// A criterion not judged, as a row of the verdict table: its reason in
/// the last column.
fn not_judged_cells(e: &Evaluation, s: &Skipped) -> Vec<String> {
    vec![
        format!("{} [{}]", s.preset, e.set.confidence.letter()),
        s.criterion.clone(),
        s.subject.clone().unwrap_or_else(|| "-".into()),
        "-".into(),
        "-".into(),
        "NOT JUDGED".into(),
        s.reason.clone(),
    ]
}

impl<W: Write> Sink for TerminalTable<W> {
    fn write(&mut self, run: &Run) -> Result<()> {
        let p = run.provenance;
        writeln!(
            self.out,
            "{}: {} samples, {:.3} s",
            p.file.display(),
            run.record.len(),
            run.record.duration()
        )?;
        let mut verdicts = Table::new(&[
            "set [confidence]",
            "criterion",
            "subject",
            "value",
            "limit",
            "result",
            "where",
        ]);
        for (i, e) in run.evaluations.iter().enumerate() {
            writeln!(
                self.out,
                "\n== {} [{:?}: {}]{}",
                e.set.name,
                e.set.confidence,
                e.set.confidence.meaning(),
                e.set
                    .title
                    .as_deref()
                    .map(|t| format!(" {t}"))
                    .unwrap_or_default()
            )?;
            if let origin @ crate::set_origin::SetOrigin::File { .. } = run.origin(i) {
                writeln!(self.out, "from {}", origin.describe())?;
            }
            if !e.wheels().is_empty() {
                write!(self.out, "{}", wheels_table(e))?;
                write!(self.out, "{}", axles_table(e))?;
            }
            if let Some(u) = e
                .set
                .unconfirmed
                .as_deref()
                .filter(|_| !e.set.confidence.is_confirmed())
            {
                writeln!(self.out, "unconfirmed: {u}")?;
            }
            for v in &e.verdicts {
                verdicts.row(verdict_cells(v));
            }
            for s in &e.skipped {
                verdicts.row(not_judged_cells(e, s));
            }
        }
        write!(self.out, "{}", super::rise::table(run))?;
        writeln!(self.out, "\nverdicts")?;
        write!(self.out, "{}", verdicts.render())?;
        if run.evaluations.len() > 1 {
            writeln!(self.out, "\nside by side")?;
            write!(self.out, "{}", super::comparison::render(run))?;
            writeln!(self.out, "{}", super::comparison::LEGEND)?;
        }
        let counts = run.counts();
        writeln!(
            self.out,
            "\nresult: {} ({})",
            run.result().word(),
            counts.describe(run.strict)
        )?;
        Ok(())
    }
}
