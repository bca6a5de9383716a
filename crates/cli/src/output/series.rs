//! The derived per-sample series (`series.parquet|csv`) and the sliding-mean
//! series (`smv.parquet|csv`) of the first criteria set's primary chain.
//! Undefined values (Y/Q of an unloaded wheel, an axle sum with either wheel
//! unloaded, a window less than half loaded) are written as null / empty
//! cells, never as numbers. Columns: `docs/outputs.md`.

use super::{Run, Sink};
use anyhow::{Context, Result};
use derail_criteria::running_distance;
use derail_criteria::{Ratio, WindowValue};
use std::path::PathBuf;

/// Which file format the series are written in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum SeriesFormat {
    Parquet,
    Csv,
    None,
}

impl SeriesFormat {
    pub fn extension(self) -> Option<&'static str> {
        match self {
            SeriesFormat::Parquet => Some("parquet"),
            SeriesFormat::Csv => Some("csv"),
            SeriesFormat::None => None,
        }
    }
}

pub struct SeriesFiles {
    pub dir: PathBuf,
    pub extension: &'static str,
}

/// A named column; `NaN` marks an undefined cell (written as null).
type Column = (String, Vec<f64>);

impl Sink for SeriesFiles {
    fn write(&mut self, run: &Run) -> Result<()> {
        let Some(eval) = run.evaluations.first() else {
            return Ok(());
        };
        let record = run.record;
        let mut cols: Vec<Column> = vec![("time_s".into(), record.time.clone())];
        let (_, distance) = running_distance(record)?;
        if let Some(d) = distance {
            cols.push(("distance_m".into(), d.into_owned()));
        }
        for w in eval.wheels() {
            let channels = record
                .wheel(w.id)
                .context("wheel of the evaluation missing in the record")?;
            let series = w
                .series
                .as_ref()
                .context("the evaluation was run without series")?;
            let id = w.id;
            cols.push((format!("Y_{id}_N"), channels.y.clone()));
            cols.push((format!("Q_{id}_N"), channels.q.clone()));
            cols.push((
                format!("YQ_{id}"),
                series
                    .yq
                    .iter()
                    .map(|r| r.value().unwrap_or(f64::NAN))
                    .collect(),
            ));
            if let Some(dq) = &series.dq_q0 {
                cols.push((format!("DQQ0_{id}"), dq.clone()));
            }
            cols.push((
                format!("UNLOADED_{id}"),
                series
                    .yq
                    .iter()
                    .map(|r| f64::from(u8::from(matches!(r, Ratio::Unloaded))))
                    .collect(),
            ));
        }
        // The rise channels (m), for the report's rise panels.
        for r in run.rises {
            if let Some(z) = record.aux(&r.channel) {
                cols.push((format!("Z_{}_m", r.wheel), z.values.clone()));
            }
        }
        for a in eval.axles() {
            if let Some(s) = &a.series {
                cols.push((
                    format!("SUMYQ_{}", a.axle),
                    s.iter().map(|v| v.unwrap_or(f64::NAN)).collect(),
                ));
            }
        }
        write(&self.dir.join(format!("series.{}", self.extension)), &cols)?;
        let smv = smv_columns(run);
        if !smv.is_empty() {
            write(&self.dir.join(format!("smv.{}", self.extension)), &smv)?;
        }
        Ok(())
    }
}

/// The sliding means of the first set that evaluates a window, on the grid
/// of its first window (windows of other lengths have other grids and are
/// left out of the file; their maxima are in summary.json).
fn smv_columns(run: &Run) -> Vec<Column> {
    let Some(eval) = run
        .evaluations
        .iter()
        .find(|e| e.wheels().iter().any(|w| !w.windows.is_empty()))
    else {
        return Vec::new();
    };
    let mut smv: Vec<Column> = Vec::new();
    for w in eval.wheels() {
        let Some(series) = &w.series else { continue };
        for (spec, means) in w.windows.iter().zip(&series.windows) {
            if smv.is_empty() {
                let axis = format!("centre_{}", spec.spec.domain.unit());
                smv.push((axis, means.iter().map(|m| m.centre).collect()));
            }
            let name = format!(
                "YQ_SMV_{}_{}{}",
                w.id,
                spec.spec.length,
                spec.spec.domain.unit()
            );
            let values = means
                .iter()
                .map(|m| match m.value {
                    WindowValue::Defined { mean, .. } => mean,
                    WindowValue::Undefined { .. } => f64::NAN,
                })
                .collect();
            smv.push((name, values));
        }
    }
    if let Some(len) = smv.first().map(|c| c.1.len()) {
        smv.retain(|c| c.1.len() == len);
    }
    smv
}

fn write(path: &std::path::Path, cols: &[Column]) -> Result<()> {
    let refs: Vec<(&str, &[f64])> = cols
        .iter()
        .map(|(n, v)| (n.as_str(), v.as_slice()))
        .collect();
    derail_io::write_table(path, &refs).with_context(|| format!("cannot write {}", path.display()))
}
