//! From the evaluation core's results to the report's plain input
//! (`derail evaluate --report`): the record's forces shown in kN, Y/Q with
//! its unloaded state, runs and unloaded spans with their exact times, the
//! settings used as text. The per-sample series are borrowed, not copied:
//! an hour at 5 kHz on 8 wheels is 2 GB of them.
//!
//! Self-contained on purpose (it only uses `derail_criteria` and
//! `derail_report`): the report crate's benchmark includes this very file,
//! so the benchmark measures the path `derail evaluate --report` takes.

// The settings as text. The path is spelled out, relative to this file,
// because the report benchmark and the cli tests include this file with
// `#[path]`, which would look for the module beside it instead.
#[path = "report_input/settings.rs"]
mod settings;

use derail_criteria::{
    ChainResult, Evaluation, FilterUsed, Ratio, Record, RiseStatistics, Subject, WheelChannels,
    WheelResult, WheelRise, WindowSpec, WindowValue, axle_sum, derailment_quotient,
    running_distance,
};
use derail_report::decimate::{Blocks, Decimated, Samples, Scaled, blocks_by, decimate_blocks_by};
use derail_report::{
    Axis, AxleData, Exceedance, Interval, MeanSeries, Peak, ReportError, ReportInput, RiseData,
    Series, SkippedRow, Source, VerdictRow, WheelData,
};
use rayon::prelude::*;
use settings::{filter_text, set_description};
use std::borrow::Cow;

/// The report input of `evaluations` (one per criteria set, all of
/// `record`). Series, runs and limits come from the primary chain of the
/// first evaluation that has one; the other sets add their runs and limits
/// where their primary chain has the same filter. Without the evaluation's
/// series (`EvalConfig::series`), Y/Q and the axle sums are recomputed from
/// the record, which is only possible for an unfiltered chain.
pub fn from_evaluation<'a>(
    record: &'a Record,
    evaluations: &'a [Evaluation],
    source: &str,
) -> Result<ReportInput<'a>, ReportError> {
    let fail = |m: String| ReportError::Input(m);
    let (_, distance) = running_distance(record).map_err(|e| fail(e.to_string()))?;
    let primary = evaluations.iter().find_map(|e| e.chains.first());
    let wheels = match primary {
        Some(chain) => {
            let same: Vec<&'a ChainResult> = evaluations
                .iter()
                .filter_map(|e| e.chains.first())
                .filter(|c| c.filter == chain.filter)
                .collect();
            record
                .wheels
                .par_iter()
                .filter_map(|ch| {
                    let results: Vec<&'a WheelResult> = same
                        .iter()
                        .filter_map(|c| c.wheels.iter().find(|w| w.id == ch.id))
                        .collect();
                    (!results.is_empty()).then(|| {
                        wheel(
                            record,
                            ch,
                            &results,
                            chain.filter.as_ref(),
                            distance.as_deref(),
                        )
                    })
                })
                .collect::<Result<Vec<_>, _>>()?
        }
        None => Vec::new(),
    };
    let axles = primary.map_or(Ok(Vec::new()), |c| axles(record, c, evaluations))?;
    Ok(ReportInput {
        title: source.to_string(),
        source: Source {
            file: source.to_string(),
            sha256: None,
            samples: record.len(),
            duration_s: record.duration(),
            generator: format!("derail {}", env!("CARGO_PKG_VERSION")),
        },
        sets: evaluations.iter().map(set_description).collect(),
        verdicts: evaluations
            .iter()
            .flat_map(|e| e.verdicts.iter().map(verdict_row))
            .collect(),
        skipped: evaluations
            .iter()
            .flat_map(|e| {
                e.skipped.iter().map(|s| SkippedRow {
                    set: s.preset.clone(),
                    criterion: s.criterion.clone(),
                    reason: s.reason.clone(),
                    subject: s.subject.clone(),
                })
            })
            .collect(),
        time: Cow::Borrowed(&record.time),
        distance,
        wheels,
        axles,
    })
}

/// Y/Q per sample as the report draws it: loaded values, unloaded gaps.
struct Ratios<'a>(Cow<'a, [Ratio]>);

impl Samples for Ratios<'_> {
    fn len(&self) -> usize {
        self.0.len()
    }

    fn blocks(&self) -> Option<Blocks> {
        Some(blocks_by(&self.0, Ratio::value))
    }

    fn decimate_with(
        &self,
        blocks: Option<&Blocks>,
        x: &[f64],
        range: std::ops::Range<f64>,
        buckets: usize,
    ) -> Decimated {
        decimate_blocks_by(x, &self.0, Ratio::value, blocks, range, buckets)
    }
}

/// The Y/Q of a wheel per sample: the evaluation's series, or recomputed
/// from the record (paper index (1), [`derailment_quotient`]) when the chain
/// is unfiltered.
fn ratios<'r>(
    ch: &WheelChannels,
    result: &'r WheelResult,
    filter: Option<&FilterUsed>,
) -> Result<Cow<'r, [Ratio]>, ReportError> {
    if let Some(s) = &result.series {
        return Ok(Cow::Borrowed(&s.yq));
    }
    if filter.is_some() {
        return Err(ReportError::Input(format!(
            "wheel {}: the evaluation kept no series and its chain is filtered, so Y/Q cannot be redrawn; \
             evaluate with series for a report",
            result.id
        )));
    }
    Ok(Cow::Owned(
        ch.y.par_iter()
            .zip(&ch.q)
            .map(|(&y, &q)| derailment_quotient(y, q, result.q_eps))
            .collect(),
    ))
}

fn wheel<'a>(
    record: &'a Record,
    ch: &'a WheelChannels,
    results: &[&'a WheelResult],
    filter: Option<&FilterUsed>,
    distance: Option<&[f64]>,
) -> Result<WheelData<'a>, ReportError> {
    let main = results[0];
    let yq = ratios(ch, main, filter)?;
    let kn = |v: &'a [f64]| -> Series<'a> {
        Box::new(Scaled {
            values: v,
            factor: 1e-3,
        })
    };
    let mut limits: Vec<f64> = Vec::new();
    let mut runs = Vec::new();
    let mut t0_run = None;
    for r in results.iter().flat_map(|w| &w.runs) {
        if limits.contains(&r.summary.limit) {
            continue;
        }
        if limits.is_empty() {
            let longest = r.summary.longest();
            t0_run = longest.and_then(|l| {
                r.summary
                    .runs
                    .iter()
                    .position(|x| std::ptr::eq(x, l))
                    .map(|i| i + runs.len())
            });
        }
        limits.push(r.summary.limit);
        runs.extend(r.summary.runs.iter().map(|run| Exceedance {
            span: Interval {
                start_t: run.start_t,
                end_t: run.end_t,
                start_s: run.start_s,
                end_s: run.end_s,
            },
            limit: r.summary.limit,
            peak: run.peak.map(|p| Peak {
                value: p.yq,
                t: p.t,
                s: p.s,
            }),
            censored: run.censored_start || run.censored_end,
        }));
    }
    let mut means: Vec<MeanSeries> = Vec::new();
    for w in results {
        let Some(series) = &w.series else { continue };
        for (summary, m) in w.windows.iter().zip(&series.windows) {
            let mean = mean_series(&summary.spec, m);
            if !means.iter().any(|x| x.label == mean.label) {
                means.push(mean);
            }
        }
    }
    Ok(WheelData {
        id: ch.id.to_string(),
        y_kn: kn(&ch.y),
        q_kn: kn(&ch.q),
        yq_note: filter.map(|f| filter_text(f, false)),
        q0_kn: main.q0.map(|q| q * 1e-3),
        limits,
        means,
        runs,
        unloaded: unloaded_spans(&record.time, distance, &ch.q, Some(main.q_eps), |i| {
            yq[i].is_unloaded()
        }),
        peak: main.yq_max.map(|p| Peak {
            value: p.value,
            t: p.t,
            s: p.s,
        }),
        t0_run,
        yq: Box::new(Ratios(yq)),
        rise: None,
    })
}

/// Adds each wheel's rise (`derail_criteria::wheel_rises` of `record`) to
/// its charts: the record's rise channel in mm, the largest rise and the
/// climb start.
pub fn add_rises<'a>(input: &mut ReportInput<'a>, record: &'a Record, rises: &[WheelRise]) {
    for r in rises {
        let id = r.wheel.to_string();
        let (Some(w), Some(aux)) = (
            input.wheels.iter_mut().find(|w| w.id == id),
            record.aux(&r.channel),
        ) else {
            continue;
        };
        w.rise = Some(rise_data(
            Box::new(Scaled {
                values: &aux.values,
                factor: 1e3,
            }),
            &r.statistics,
        ));
    }
}

/// A wheel's rise for the report: `z_mm` and the statistics' peak and
/// climb start in mm.
pub fn rise_data<'a>(z_mm: Series<'a>, z: &RiseStatistics) -> RiseData<'a> {
    RiseData {
        z_mm,
        peak: Peak {
            value: z.max_rise_m * 1e3,
            t: z.max_rise_t_s,
            s: z.max_rise_s_m,
        },
        climb_start: z.climb_start_t_s.map(|t| Peak {
            value: z.threshold_m * 1e3,
            t,
            s: z.climb_start_s_m,
        }),
    }
}

fn mean_series(spec: &WindowSpec, means: &[derail_criteria::WindowMean]) -> MeanSeries {
    let u = spec.domain.unit();
    MeanSeries {
        label: format!("{} {u} sliding mean", spec.length),
        axis: match spec.domain {
            derail_criteria::Domain::Time => Axis::Time,
            derail_criteria::Domain::Distance => Axis::Distance,
        },
        centres: means.iter().map(|m| m.centre).collect(),
        values: means
            .iter()
            .map(|m| match m.value {
                WindowValue::Defined { mean, .. } => Some(mean as f32),
                WindowValue::Undefined { .. } => None,
            })
            .collect(),
    }
}

/// The stretches where the wheel is unloaded (`unloaded[i]`), each edge
/// where the wheel load crosses `q_eps`: linear interpolation of
/// `Q - q_eps` between the two samples that straddle the change, as the run
/// definition of `derail_criteria::exceedance_runs` does. When `q_eps` is unknown, or
/// the record's Q does not cross there (a filtered chain decides on filtered
/// Q), the edge is the midpoint between the samples.
pub fn unloaded_spans(
    time: &[f64],
    distance: Option<&[f64]>,
    q: &[f64],
    q_eps: Option<f64>,
    unloaded: impl Fn(usize) -> bool,
) -> Vec<Interval> {
    let edge = |i: usize| {
        // Between samples i - 1 and i.
        let f = q_eps.map_or(0.5, |eps| {
            let (a, b) = (q[i - 1] - eps, q[i] - eps);
            if (a > 0.0) != (b > 0.0) && a != b {
                a / (a - b)
            } else {
                0.5
            }
        });
        let at = |v: &[f64]| v[i - 1] + f * (v[i] - v[i - 1]);
        (at(time), distance.map(at))
    };
    let mut out = Vec::new();
    let mut start: Option<(f64, Option<f64>)> = None;
    for i in 0..time.len() {
        match (unloaded(i), start) {
            (true, None) => {
                start = Some(if i == 0 {
                    (time[0], distance.map(|d| d[0]))
                } else {
                    edge(i)
                })
            }
            (false, Some((start_t, start_s))) => {
                let (end_t, end_s) = edge(i);
                out.push(Interval {
                    start_t,
                    end_t,
                    start_s,
                    end_s,
                });
                start = None;
            }
            _ => {}
        }
    }
    if let (Some((start_t, start_s)), Some(n)) = (start, time.len().checked_sub(1)) {
        out.push(Interval {
            start_t,
            end_t: time[n],
            start_s,
            end_s: distance.map(|d| d[n]),
        });
    }
    out
}

fn axles<'a>(
    record: &'a Record,
    chain: &'a ChainResult,
    evaluations: &[Evaluation],
) -> Result<Vec<AxleData<'a>>, ReportError> {
    chain
        .axles
        .par_iter()
        .map(|a| {
            let sum: Series<'a> = match &a.series {
                Some(s) => Box::new(&s[..]),
                None => Box::new(recomputed_axle_sum(record, chain, a.axle)?),
            };
            let mut limits: Vec<f64> = evaluations
                .iter()
                .flat_map(|e| &e.verdicts)
                .filter(|v| {
                    v.subject == Subject::Axle(a.axle)
                        && v.quantity == derail_criteria::Quantity::AxleSumYq
                })
                .map(|v| v.limit)
                .collect();
            limits.dedup();
            Ok(AxleData {
                axle: a.axle,
                sum,
                limits,
                peak: a.sum_abs_yq_max.map(|p| Peak {
                    value: p.value,
                    t: p.t,
                    s: p.s,
                }),
            })
        })
        .collect()
}

/// The axle sum per sample (paper index (3), [`axle_sum`]) from both
/// wheels' Y/Q, for an evaluation without series.
fn recomputed_axle_sum(
    record: &Record,
    chain: &ChainResult,
    axle: u32,
) -> Result<Vec<Option<f64>>, ReportError> {
    let pick = |side| {
        let id = derail_criteria::WheelId::new(axle, side);
        let ch = record.wheel(id)?;
        let res = chain.wheels.iter().find(|w| w.id == id)?;
        Some(ratios(ch, res, chain.filter.as_ref()))
    };
    Ok(
        match (
            pick(derail_criteria::Side::Left),
            pick(derail_criteria::Side::Right),
        ) {
            (Some(l), Some(r)) => {
                let (l, r) = (l?, r?);
                l.par_iter()
                    .zip(&r[..])
                    .map(|(&l, &r)| axle_sum(l, r))
                    .collect()
            }
            _ => vec![None; record.len()],
        },
    )
}

fn verdict_row(v: &derail_criteria::Verdict) -> VerdictRow {
    VerdictRow {
        // The criterion's confidence tag beside its set: an unconfirmed
        // value is never shown unmarked (issue #7).
        set: format!("{} [{}]", v.preset, v.confidence.letter()),
        criterion: criterion_label(
            &v.criterion,
            v.threshold,
            v.zone.as_deref(),
            v.bogie.map(|_| v.place()).as_deref(),
        ),
        subject: match v.subject {
            Subject::Wheel(id) => id.to_string(),
            Subject::Axle(a) => format!("axle {a}"),
        },
        value: v.value,
        limit: v.limit,
        comparison: v.relation().into(),
        unit: v.unit.into(),
        pass: v.pass,
        at_t: v.at_t,
        at_s: v.at_s,
        note: v.note.clone(),
    }
}

/// "yq_t0 (runs above 1)", "yq_2m (zone 3)", "truck_side_lv (bogie 1 left)":
/// the same label from an evaluation and from its summary.json.
pub fn criterion_label(
    id: &str,
    threshold: Option<f64>,
    zone: Option<&str>,
    truck_side: Option<&str>,
) -> String {
    let mut parts = Vec::new();
    if let Some(th) = threshold {
        parts.push(format!("runs above {th}"));
    }
    if let Some(z) = zone {
        parts.push(format!("zone {z}"));
    }
    parts.extend(truck_side.map(str::to_string));
    if parts.is_empty() {
        id.to_string()
    } else {
        format!("{id} ({})", parts.join(", "))
    }
}
