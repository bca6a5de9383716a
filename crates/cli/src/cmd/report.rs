//! `derail report DIR`: the self-contained HTML report (and with `--plots`
//! the same charts as SVG and PNG files) of a results directory written by
//! `derail evaluate` (`docs/outputs.md`): `summary.json`, `events.csv`,
//! `series.parquet|csv` and, when present, `smv.parquet|csv`. Over several
//! directories, `derail report DIR DIR... --out FILE`: the paper's Figs. 5
//! and 7 over their records (`report/campaign.rs`).

mod campaign;
mod summary;

use super::Outcome;
use crate::output::result_dir::Staged;
use crate::report_input::unloaded_spans;
use anyhow::{Context, Result, bail};
use clap::{Args, ValueEnum};
use derail_io::table_reader::{ColumnKind, Table, read_table, table_columns};
use derail_report::{
    Axis, AxleData, Exceedance, Interval, MeanSeries, Peak, PlotFormat, ReportInput, RiseData,
    Source, WheelData, write_plots, write_report,
};
use serde_json::Value;
use std::borrow::Cow;
use std::path::{Path, PathBuf};
use summary::{peak, sets, skipped, verdicts};

#[derive(Args)]
pub struct ReportArgs {
    /// Results directory of `derail evaluate` (summary.json, events.csv,
    /// series.*); several: Figs. 5 and 7 over their records (needs --out)
    #[arg(required = true, num_args = 1..)]
    dirs: Vec<PathBuf>,
    /// Where to write the page [default: DIR/report.html; required with
    /// several directories]
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    /// Also write every chart as standalone files into this directory
    #[arg(long, value_name = "DIR")]
    plots: Option<PathBuf>,
    /// File formats of --plots (Figs. 5 and 7 over several directories are
    /// SVG only)
    #[arg(long, value_delimiter = ',', default_value = "svg,png")]
    plot_formats: Vec<PlotFormatArg>,
}

#[derive(Clone, Copy, ValueEnum)]
enum PlotFormatArg {
    Svg,
    Png,
}

pub fn run(args: ReportArgs) -> Result<Outcome> {
    if args.dirs.len() > 1 {
        return run_campaign(&args);
    }
    let dir = &args.dirs[0];
    // The charts directory is checked first and written whole; the page is
    // written under a temporary name and renamed last, so a failure leaves
    // neither (§5 of issue #11).
    let plots = args
        .plots
        .as_deref()
        .map(|d| Staged::begin(d, "report --plots"))
        .transpose()?;
    let input = read_results(dir)?;
    let out = args.out.clone().unwrap_or_else(|| dir.join("report.html"));
    let pending = PendingFile::new(&out);
    let bytes = write_report(&input, &pending.path)
        .with_context(|| format!("writing {}", out.display()))?;
    let mut files = 0;
    if let Some(dir) = &plots {
        let formats: Vec<PlotFormat> = args
            .plot_formats
            .iter()
            .map(|f| match f {
                PlotFormatArg::Svg => PlotFormat::Svg,
                PlotFormatArg::Png => PlotFormat::Png,
            })
            .collect();
        files = write_plots(&input, dir.path(), &formats)?.len();
    }
    if let Some(dir) = plots {
        dir.commit()?;
    }
    pending.commit()?;
    eprintln!("wrote {} ({:.1} kB)", out.display(), bytes as f64 / 1e3);
    if let Some(dir) = &args.plots {
        eprintln!("wrote {files} chart files into {}", dir.display());
    }
    Ok(Outcome::Pass)
}

/// Figs. 5 and 7 over several result directories: the page at `--out`
/// (with both figures inline), and with `--plots DIR` `fig7.svg` and
/// `fig5.svg` there. Nothing is written when a directory cannot be read.
fn run_campaign(args: &ReportArgs) -> Result<Outcome> {
    let Some(out) = &args.out else {
        bail!(
            "{} result directories: give --out FILE for the page of Figs. 5 and 7",
            args.dirs.len()
        );
    };
    let plots = args
        .plots
        .as_deref()
        .map(|d| Staged::begin(d, "report --plots"))
        .transpose()?;
    let c = campaign::read(&args.dirs)?;
    let title = format!("{} records: wheel rise (Figs. 5 and 7)", args.dirs.len());
    let fig7 = derail_report::field_plot::fig7_svg(&format!("Fig. 7: {title}"), &c.fig7)?;
    let fig5 = (!c.fig5.is_empty())
        .then(|| derail_report::field_plot::fig5_svg(&format!("Fig. 5: {title}"), &c.fig5))
        .transpose()?;
    if let Some(dir) = &plots {
        let write = |name: &str, svg: &str| {
            let p = dir.path().join(name);
            std::fs::write(&p, svg).with_context(|| format!("cannot write {}", p.display()))
        };
        write("fig7.svg", &fig7)?;
        if let Some(f) = &fig5 {
            write("fig5.svg", f)?;
        }
    }
    let html = campaign::page(&title, &c, &fig7, fig5.as_deref());
    let pending = PendingFile::new(out);
    std::fs::write(&pending.path, &html)
        .with_context(|| format!("cannot write {}", out.display()))?;
    if let Some(dir) = plots {
        dir.commit()?;
    }
    pending.commit()?;
    eprintln!(
        "wrote {} (Fig. 7: {} points of {} directories; Fig. 5: {} curves)",
        out.display(),
        c.fig7.len(),
        args.dirs.len(),
        c.fig5.len()
    );
    for n in &c.notes {
        eprintln!("note: {n}");
    }
    Ok(Outcome::Pass)
}

/// A file written under a temporary sibling name and renamed into place by
/// [`PendingFile::commit`]; dropped before, the temporary file is removed.
struct PendingFile {
    path: PathBuf,
    target: PathBuf,
    done: bool,
}

impl PendingFile {
    fn new(target: &Path) -> Self {
        let mut path = crate::output::atomic::temp_path(target);
        path.set_extension("pending");
        Self {
            path,
            target: target.to_path_buf(),
            done: false,
        }
    }

    fn commit(mut self) -> Result<()> {
        std::fs::rename(&self.path, &self.target)
            .with_context(|| format!("cannot write {}", self.target.display()))?;
        self.done = true;
        Ok(())
    }
}

impl Drop for PendingFile {
    fn drop(&mut self) {
        if !self.done {
            std::fs::remove_file(&self.path).ok();
        }
    }
}

/// The first of `names` present in `dir`.
fn find(dir: &Path, names: &[&str]) -> Option<PathBuf> {
    names.iter().map(|n| dir.join(n)).find(|p| p.is_file())
}

/// Reads a results directory into a report input.
pub fn read_results(dir: &Path) -> Result<ReportInput<'static>> {
    let summary_path = dir.join("summary.json");
    let text = std::fs::read_to_string(&summary_path).with_context(|| {
        format!(
            "{}: cannot read the summary of `derail evaluate`",
            summary_path.display()
        )
    })?;
    let summary: Value = serde_json::from_str(&text)
        .with_context(|| format!("{}: not valid JSON", summary_path.display()))?;
    let Some(series_path) = find(dir, &["series.parquet", "series.csv"]) else {
        bail!(
            "{}: no series.parquet or series.csv; run `derail evaluate` with --series parquet|csv for a report",
            dir.display()
        );
    };
    let columns = table_columns(&series_path)?;
    let base = read_table(&series_path, &[("time_s", ColumnKind::Number)])?;
    let time = required(&base, "time_s")?;
    let distance = match columns.iter().any(|c| c == "distance_m") {
        true => Some(required(
            &read_table(&series_path, &[("distance_m", ColumnKind::Number)])?,
            "distance_m",
        )?),
        false => None,
    };
    let verdicts = verdicts(&summary, &summary_path)?;
    let events = events(dir)?;
    let means = means(dir)?;
    let mut wheels = Vec::new();
    for w in summary["wheels"].as_array().into_iter().flatten() {
        let id = w["id"]
            .as_str()
            .context("summary.json: a wheel without \"id\"")?
            .to_string();
        let ctx = WheelContext {
            summary: w,
            rise: summary["rise"]
                .as_array()
                .into_iter()
                .flatten()
                .find(|r| r["wheel"].as_str() == Some(id.as_str())),
            events: &events,
            means: &means,
        };
        wheels.push(wheel(&series_path, &time, distance.as_deref(), &id, &ctx)?);
    }
    let mut axles = Vec::new();
    for a in summary["axles"].as_array().into_iter().flatten() {
        let axle = a["axle"]
            .as_u64()
            .context("summary.json: an axle without \"axle\"")? as u32;
        let name = format!("SUMYQ_{axle}");
        if !columns.contains(&name) {
            continue;
        }
        let t = read_table(&series_path, &[(&name, ColumnKind::Number)])?;
        let subject = format!("axle {axle}");
        axles.push(AxleData {
            axle,
            sum: Box::new(optional_f32(&t, &name)),
            limits: verdicts
                .iter()
                .filter(|v| v.subject == subject)
                .map(|v| v.limit)
                .fold(Vec::new(), push_new),
            peak: peak(a, "sum_abs_yq_max"),
        });
    }
    let input = &summary["input"];
    let file = input["file"].as_str().unwrap_or("record").to_string();
    Ok(ReportInput {
        title: file.clone(),
        source: Source {
            file,
            sha256: input["sha256"].as_str().map(str::to_string),
            samples: input["samples"].as_u64().unwrap_or(time.len() as u64) as usize,
            duration_s: input["duration_s"]
                .as_f64()
                .unwrap_or(time[time.len() - 1] - time[0]),
            generator: format!(
                "derail {}",
                summary["derail_version"]
                    .as_str()
                    .unwrap_or("(unknown version)")
            ),
        },
        sets: sets(&summary),
        verdicts,
        skipped: skipped(&summary),
        time: Cow::Owned(time),
        distance: distance.map(Cow::Owned),
        wheels,
        axles,
    })
}

/// A column that must have a value in every row.
fn required(t: &Table, name: &str) -> Result<Vec<f64>> {
    let v = t
        .numbers(name)
        .with_context(|| format!("{}: no column {name}", t.file.display()))?;
    v.iter()
        .enumerate()
        .map(|(i, x)| {
            x.with_context(|| format!("{}: {name}, data row {}: empty", t.file.display(), i + 1))
        })
        .collect()
}

fn optional_f32(t: &Table, name: &str) -> Vec<Option<f32>> {
    t.numbers(name)
        .unwrap_or_default()
        .iter()
        .map(|v| v.map(|v| v as f32))
        .collect()
}

fn push_new(mut acc: Vec<f64>, v: f64) -> Vec<f64> {
    if !acc.contains(&v) {
        acc.push(v);
    }
    acc
}

/// events.csv, one exceedance per row, with its wheel.
fn events(dir: &Path) -> Result<Vec<(String, Exceedance)>> {
    let Some(path) = find(dir, &["events.csv"]) else {
        return Ok(Vec::new());
    };
    let n = ColumnKind::Number;
    let t = read_table(
        &path,
        &[
            ("wheel", ColumnKind::Text),
            ("limit", n),
            ("start_t_s", n),
            ("end_t_s", n),
            ("start_s_m", n),
            ("end_s_m", n),
            ("peak_yq", n),
            ("peak_t_s", n),
            ("peak_s_m", n),
            ("censored", n),
        ],
    )?;
    let col = |k: &str| t.numbers(k).unwrap_or_default();
    let need = |k: &str, i: usize| {
        col(k)[i].with_context(|| format!("{}: {k}, data row {}: empty", path.display(), i + 1))
    };
    let wheels = t.texts("wheel").unwrap_or_default();
    let mut out = Vec::new();
    for (i, wheel) in wheels.iter().enumerate() {
        let wheel = wheel
            .clone()
            .with_context(|| format!("{}: wheel, data row {}: empty", path.display(), i + 1))?;
        let peak = match (col("peak_yq")[i], col("peak_t_s")[i]) {
            (Some(value), Some(t)) => Some(Peak {
                value,
                t,
                s: col("peak_s_m")[i],
            }),
            _ => None,
        };
        out.push((
            wheel,
            Exceedance {
                span: Interval {
                    start_t: need("start_t_s", i)?,
                    end_t: need("end_t_s", i)?,
                    start_s: col("start_s_m")[i],
                    end_s: col("end_s_m")[i],
                },
                limit: need("limit", i)?,
                peak,
                censored: col("censored")[i] == Some(1.0),
            },
        ));
    }
    Ok(out)
}

/// smv.parquet|csv: window centres (`centre_m` or `centre_s`) and per
/// wheel a column `YQ_SMV_<wheel>_<length><unit>`.
fn means(dir: &Path) -> Result<Vec<(String, MeanSeries)>> {
    let Some(path) = find(dir, &["smv.parquet", "smv.csv"]) else {
        return Ok(Vec::new());
    };
    let columns = table_columns(&path)?;
    let Some((centre, axis, unit)) = [
        ("centre_m", Axis::Distance, "m"),
        ("centre_s", Axis::Time, "s"),
    ]
    .into_iter()
    .find(|(c, ..)| columns.iter().any(|x| x == c)) else {
        bail!(
            "{}: no window centre column (centre_m or centre_s); it has {}",
            path.display(),
            columns.join(", ")
        );
    };
    let wheels: Vec<&String> = columns
        .iter()
        .filter(|c| c.starts_with("YQ_SMV_"))
        .collect();
    let mut select = vec![(centre, ColumnKind::Number)];
    select.extend(wheels.iter().map(|c| (c.as_str(), ColumnKind::Number)));
    let t = read_table(&path, &select)?;
    let centres = required(&t, centre)?;
    let mut out = Vec::new();
    for c in wheels {
        // YQ_SMV_1L_2m: wheel, then the window length with its unit.
        let rest = c.trim_start_matches("YQ_SMV_");
        let Some((id, length)) = rest.rsplit_once('_') else {
            bail!(
                "{}: column {c}: expected YQ_SMV_<wheel>_<length>{unit}",
                path.display()
            );
        };
        let label = format!("{} {unit} sliding mean", length.trim_end_matches(unit));
        out.push((
            id.to_string(),
            MeanSeries {
                label,
                axis,
                centres: centres.clone(),
                values: optional_f32(&t, c),
            },
        ));
    }
    Ok(out)
}

struct WheelContext<'a> {
    summary: &'a Value,
    /// The wheel's entry of summary.json's `rise`, when it has one.
    rise: Option<&'a Value>,
    events: &'a [(String, Exceedance)],
    means: &'a [(String, MeanSeries)],
}

fn wheel(
    series: &Path,
    time: &[f64],
    distance: Option<&[f64]>,
    id: &str,
    cx: &WheelContext,
) -> Result<WheelData<'static>> {
    let names = [
        format!("Y_{id}_N"),
        format!("Q_{id}_N"),
        format!("YQ_{id}"),
        format!("UNLOADED_{id}"),
    ];
    let n = ColumnKind::Number;
    let t = read_table(
        series,
        &[
            (&names[0], n),
            (&names[1], n),
            (&names[2], n),
            (&names[3], n),
        ],
    )?;
    let q = required(&t, &names[1])?;
    let kn = |v: &[f64]| v.iter().map(|x| (x * 1e-3) as f32).collect::<Vec<f32>>();
    let unloaded: Vec<bool> = t
        .numbers(&names[3])
        .unwrap_or_default()
        .iter()
        .map(|v| *v == Some(1.0))
        .collect();
    let unloaded_at = |i: usize| unloaded.get(i).copied().unwrap_or(false);
    let q_eps = cx.summary["q_eps_N"].as_f64();
    let runs: Vec<Exceedance> = cx
        .events
        .iter()
        .filter(|e| e.0 == id)
        .map(|e| e.1.clone())
        .collect();
    // The limit t0 is measured over first, then those of the events.
    let limits = cx.summary["t0_limit"]
        .as_f64()
        .into_iter()
        .chain(runs.iter().map(|r| r.limit))
        .fold(Vec::new(), push_new);
    let t0_run = limits.first().and_then(|l| {
        runs.iter()
            .enumerate()
            .filter(|(_, r)| r.limit == *l)
            .max_by(|a, b| {
                (a.1.span.end_t - a.1.span.start_t).total_cmp(&(b.1.span.end_t - b.1.span.start_t))
            })
            .map(|(i, _)| i)
    });
    Ok(WheelData {
        id: id.to_string(),
        y_kn: Box::new(kn(&required(&t, &names[0])?)),
        q_kn: Box::new(kn(&q)),
        yq: Box::new(optional_f32(&t, &names[2])),
        yq_note: None,
        q0_kn: cx.summary["q0_N"].as_f64().map(|q| q * 1e-3),
        limits,
        means: cx
            .means
            .iter()
            .filter(|m| m.0 == id)
            .map(|m| m.1.clone())
            .collect(),
        unloaded: unloaded_spans(time, distance, &q, q_eps, unloaded_at),
        runs,
        peak: peak(cx.summary, "yq_max"),
        t0_run,
        rise: rise(series, id, cx.rise)?,
    })
}

/// The rise of a wheel: the column `Z_<wheel>_m` of the series (m, drawn
/// in mm) and its summary entry (peak, climb start).
fn rise(series: &Path, id: &str, summary: Option<&Value>) -> Result<Option<RiseData<'static>>> {
    let Some(z) = summary else { return Ok(None) };
    let name = format!("Z_{id}_m");
    if !table_columns(series)?.contains(&name) {
        return Ok(None);
    }
    let t = read_table(series, &[(&name, ColumnKind::Number)])?;
    let mm: Vec<f32> = required(&t, &name)?
        .iter()
        .map(|v| (v * 1e3) as f32)
        .collect();
    let (Some(max), Some(t)) = (z["max_rise_m"].as_f64(), z["max_rise_t_s"].as_f64()) else {
        return Ok(None);
    };
    let mm_peak = Peak {
        value: max * 1e3,
        t,
        s: z["max_rise_s_m"].as_f64(),
    };
    let climb_start = z["climb_start_t_s"].as_f64().map(|t| Peak {
        value: z["threshold_m"].as_f64().unwrap_or(f64::NAN) * 1e3,
        t,
        s: z["climb_start_s_m"].as_f64(),
    });
    Ok(Some(RiseData {
        z_mm: Box::new(mm),
        peak: mm_peak,
        climb_start,
    }))
}
