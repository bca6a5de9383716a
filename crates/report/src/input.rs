//! What a report is made of: plain data, in the units its charts and tables
//! show (s, m, kN, dimensionless ratios). Undefined values are `None`.
//!
//! The cli crate builds a [`ReportInput`] from an evaluation in memory
//! (`derail evaluate --report`) or from the files of a results directory
//! (`derail report DIR`); this crate only draws it.

use crate::decimate::Samples;
use crate::error::ReportError;
use std::borrow::Cow;
use std::cmp::Ordering;

/// A per-sample series, owned or borrowed from the caller: e.g. a
/// `Vec<Option<f32>>`, or a [`crate::decimate::Scaled`] view of the record's
/// newtons on a kN axis. `None` values are undefined (gaps).
pub type Series<'a> = Box<dyn Samples + 'a>;

/// Everything one report shows.
#[derive(Debug)]
pub struct ReportInput<'a> {
    /// Heading of the page.
    pub title: String,
    pub source: Source,
    /// The criteria sets evaluated, with the settings they used.
    pub sets: Vec<SetDescription>,
    pub verdicts: Vec<VerdictRow>,
    pub skipped: Vec<SkippedRow>,
    /// Time of every sample [s], strictly increasing.
    pub time: Cow<'a, [f64]>,
    /// Running distance of every sample [m], non-decreasing, when known.
    pub distance: Option<Cow<'a, [f64]>>,
    pub wheels: Vec<WheelData<'a>>,
    pub axles: Vec<AxleData<'a>>,
}

/// Where the data came from.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Source {
    /// The record file (or a description of the data).
    pub file: String,
    pub sha256: Option<String>,
    pub samples: usize,
    pub duration_s: f64,
    /// The program and version that evaluated it (e.g. "derail 0.1.0").
    pub generator: String,
}

/// A criteria set as evaluated.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SetDescription {
    pub name: String,
    pub title: Option<String>,
    pub standard: Option<String>,
    pub edition: Option<String>,
    pub clause: Option<String>,
    /// The confidence mark of the set's values (e.g. "B") and its meaning.
    pub confidence: String,
    pub confidence_meaning: String,
    /// The settings actually used (filters, windows, thresholds, ...), as
    /// name and value.
    pub settings: Vec<(String, String)>,
}

/// One criterion judged for one wheel or axle.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct VerdictRow {
    pub set: String,
    pub criterion: String,
    /// "1L", "axle 2", ...
    pub subject: String,
    pub value: f64,
    pub limit: f64,
    /// "<=" or "<".
    pub comparison: String,
    /// Unit of value and limit ("" for ratios, "s", "m").
    pub unit: String,
    pub pass: bool,
    /// Where the value occurs [s], [m].
    pub at_t: Option<f64>,
    pub at_s: Option<f64>,
    pub note: Option<String>,
}

/// A criterion left out, and why.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SkippedRow {
    pub set: String,
    pub criterion: String,
    pub reason: String,
    /// The wheel, axle or bogie side; `None`: not judged for any.
    pub subject: Option<String>,
}

/// A stretch of the record.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Interval {
    pub start_t: f64,
    pub end_t: f64,
    pub start_s: Option<f64>,
    pub end_s: Option<f64>,
}

/// A value at a place.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    pub value: f64,
    pub t: f64,
    pub s: Option<f64>,
}

/// An exceedance run: Y/Q above `limit` or the wheel unloaded.
#[derive(Debug, Clone, PartialEq)]
pub struct Exceedance {
    pub span: Interval,
    pub limit: f64,
    /// Highest loaded Y/Q in the run; `None` when unloaded throughout.
    pub peak: Option<Peak>,
    /// The run touches the start or end of the record.
    pub censored: bool,
}

/// The abscissa a sliding mean is defined on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axis {
    Time,
    Distance,
}

/// A sliding-mean series on its own grid (window centres).
#[derive(Debug, Clone, PartialEq)]
pub struct MeanSeries {
    /// E.g. "2 m sliding mean".
    pub label: String,
    pub axis: Axis,
    /// Window centres [s or m], increasing.
    pub centres: Vec<f64>,
    /// `None` for a window without a defined mean.
    pub values: Vec<Option<f32>>,
}

/// One wheel: its channels on the record's time base and its events.
#[derive(Debug)]
pub struct WheelData<'a> {
    /// "1L", "2R", ...
    pub id: String,
    /// Lateral force Y [kN] and wheel load Q [kN] per sample.
    pub y_kn: Series<'a>,
    pub q_kn: Series<'a>,
    /// Y/Q per sample, `None` where the wheel is unloaded.
    pub yq: Series<'a>,
    /// How Y/Q was obtained when not from the raw Y and Q (a filter).
    pub yq_note: Option<String>,
    /// Static wheel load Q0 [kN], when known.
    pub q0_kn: Option<f64>,
    /// The Y/Q limits of the criteria; the first is the one `t0` is
    /// measured over.
    pub limits: Vec<f64>,
    pub means: Vec<MeanSeries>,
    pub runs: Vec<Exceedance>,
    /// Where the wheel is unloaded (exact crossings of the threshold).
    pub unloaded: Vec<Interval>,
    /// The highest loaded Y/Q.
    pub peak: Option<Peak>,
    /// The run that sets `t0` (an index into `runs`).
    pub t0_run: Option<usize>,
    /// The wheel's rise above its rail, when the record has a rise channel.
    pub rise: Option<RiseData<'a>>,
}

/// A wheel's rise, drawn in a panel under Y/Q.
#[derive(Debug)]
pub struct RiseData<'a> {
    /// Rise z [mm] per sample.
    pub z_mm: Series<'a>,
    /// The largest rise [mm] and where.
    pub peak: Peak,
    /// The climb start: `value` is the threshold [mm]; `None` without a climb.
    pub climb_start: Option<Peak>,
}

/// One axle: the axle sum |Y/Q|_L + |Y/Q|_R per sample.
#[derive(Debug)]
pub struct AxleData<'a> {
    pub axle: u32,
    /// `None` where either wheel is unloaded.
    pub sum: Series<'a>,
    pub limits: Vec<f64>,
    pub peak: Option<Peak>,
}

impl ReportInput<'_> {
    /// Checks that every series fits the time base and the abscissae are
    /// ordered; the error names the wheel or axle and the series.
    pub fn check(&self) -> Result<(), ReportError> {
        let n = self.time.len();
        let bad = |what: String| Err(ReportError::Input(what));
        if n < 2 {
            return bad(format!("{n} samples: a chart needs at least two"));
        }
        if let Some(i) = self
            .time
            .windows(2)
            .position(|w| w[1].partial_cmp(&w[0]) != Some(Ordering::Greater))
        {
            return bad(format!(
                "time is not strictly increasing at sample {} ({} s after {} s)",
                i + 1,
                self.time[i + 1],
                self.time[i]
            ));
        }
        if let Some(d) = &self.distance {
            if d.len() != n {
                return bad(format!("distance has {} samples, time {n}", d.len()));
            }
            if let Some(i) = d
                .windows(2)
                .position(|w| w[1].partial_cmp(&w[0]).is_none_or(|o| o == Ordering::Less))
            {
                return bad(format!("distance decreases at sample {}", i + 1));
            }
        }
        for w in &self.wheels {
            for (name, len) in [
                ("Y", w.y_kn.len()),
                ("Q", w.q_kn.len()),
                ("Y/Q", w.yq.len()),
                ("rise", w.rise.as_ref().map_or(n, |r| r.z_mm.len())),
            ] {
                if len != n {
                    return bad(format!(
                        "wheel {}: {name} has {len} samples, time {n}",
                        w.id
                    ));
                }
            }
            for m in &w.means {
                if m.centres.len() != m.values.len() {
                    return bad(format!(
                        "wheel {}: {} has {} centres and {} values",
                        w.id,
                        m.label,
                        m.centres.len(),
                        m.values.len()
                    ));
                }
            }
            if w.t0_run.is_some_and(|i| i >= w.runs.len()) {
                return bad(format!(
                    "wheel {}: t0 run beyond its {} runs",
                    w.id,
                    w.runs.len()
                ));
            }
        }
        for a in &self.axles {
            if a.sum.len() != n {
                return bad(format!(
                    "axle {}: axle sum has {} samples, time {n}",
                    a.axle,
                    a.sum.len()
                ));
            }
        }
        Ok(())
    }

    /// Whether every verdict passes (and there is at least one).
    pub fn passes(&self) -> bool {
        !self.verdicts.is_empty() && self.verdicts.iter().all(|v| v.pass)
    }
}
