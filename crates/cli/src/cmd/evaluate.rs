//! `derail evaluate RECORD`: read a record, evaluate it against one or more
//! criteria sets, print the governing values and verdicts, and write the
//! result directory (`docs/outputs.md`). Nothing is written when the input is
//! bad: reading and evaluating finish before the first file is created.

use super::Outcome;
use crate::output::comparison::ComparisonCsv;
use crate::output::events::EventsCsv;
use crate::output::report::ReportHtml;
use crate::output::result_dir::Staged;
use crate::output::series::{SeriesFiles, SeriesFormat};
use crate::output::summary::SummaryJson;
use crate::output::table::TerminalTable;
use crate::output::{Run, RunResult, Sink};
use crate::set_origin::SetOrigin;
use anyhow::{Context, Result, bail};
use derail_criteria::{
    CriteriaSet, EvalConfig, Evaluation, StaticLoadSource, UnloadedThreshold, builtin_names,
    evaluate_sets,
};
use derail_io::{ChannelMap, LoadedRecord, ReadOptions, read_record};
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(clap::Args, Debug, Clone)]
pub struct EvaluateArgs {
    /// The record: .csv, .parquet/.pq, .mf4/.mdf (ASAM MDF4), .tdms (NI TDMS) or
    /// .mat (MATLAB v5/v7/v7.3); docs/formats.md. Several records, a
    /// directory of records or a quoted glob ('RUNS/**/*.tdms') make a
    /// campaign: each record into its own subdirectory of --out, with
    /// campaign.csv, campaign.parquet, summary.json and index.html
    /// (docs/outputs.md, "Campaigns")
    #[arg(value_name = "RECORD", required = true, num_args = 1..)]
    pub records: Vec<PathBuf>,
    /// Channel map (TOML): column names, units, signs, wheels, static loads
    /// (docs/channel-map.md). Without it the default names apply: time,
    /// distance or speed, Y1L, Q1L, Y1R, ... in newtons
    #[arg(long, value_name = "MAP.toml")]
    pub channels: Option<PathBuf>,
    /// Criteria sets: `all` (every built-in set, side by side), or a comma
    /// list of built-in names and/or TOML files (`derail presets` lists the
    /// built-in sets)
    #[arg(
        long,
        value_name = "SET[,SET...]",
        default_value = "rtri-dynamic",
        value_delimiter = ','
    )]
    pub criteria: Vec<String>,
    /// Result directory (created if missing); without it only the table is
    /// printed. Written whole or not at all: an earlier derail result there
    /// is replaced as a whole, any other non-empty directory is refused
    /// (docs/outputs.md)
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Static wheel load Q0 [N] of every wheel (overrides the map and the
    /// file; above 0 to 1e6 N)
    #[arg(long, value_name = "NEWTONS", value_parser = parse_q0)]
    pub q0: Option<f64>,
    /// Flange angle [deg] of every wheel (overrides the map and the file;
    /// above 0 to below 90)
    #[arg(long, value_name = "DEG", value_parser = crate::numbers::parse_flange_angle)]
    pub flange_angle: Option<f64>,
    /// Explicit Y/Q limit replacing the flange-angle tables of the sets
    /// (above 0, at most 10)
    #[arg(long, value_name = "LIMIT", value_parser = parse_yq_limit)]
    pub yq_limit: Option<f64>,
    /// A wheel is unloaded when Q <= this fraction of Q0 (default 0.01;
    /// from 0 to below 1)
    #[arg(
        long,
        value_name = "FRACTION",
        conflicts_with = "unloaded_newtons",
        value_parser = parse_fraction
    )]
    pub unloaded_fraction: Option<f64>,
    /// A wheel is unloaded when Q <= this many newtons (instead of a
    /// fraction of Q0; from 0 to 1e6)
    #[arg(long, value_name = "NEWTONS", value_parser = parse_newtons)]
    pub unloaded_newtons: Option<f64>,
    /// Static wheel loads for K: mean over this time stretch FROM:TO [s]
    /// (default: the measured static loads of the channel map or the file,
    /// else the mean over the longest standstill, speed below 0.1 m/s for
    /// 1 s or more; never the nominal Q0: without any, K is not judged)
    #[arg(long, value_name = "FROM:TO", value_parser = parse_stretch)]
    pub static_stretch: Option<(f64, f64)>,
    /// Test sections for the zoned criteria (EN 14363, GB/T 5599): a CSV or
    /// Parquet table with start_m, end_m, radius_m (empty on tangent track),
    /// used instead of sections found from a radius or curvature channel
    #[arg(long, value_name = "FILE")]
    pub sections: Option<PathBuf>,
    /// The auxiliary channel with the curve radius [m] or curvature [1/m]
    /// (default: one named curvature, radius or curve_radius)
    #[arg(long, value_name = "NAME")]
    pub track_channel: Option<String>,
    /// The wheel rise [mm] past which a wheel counts as climbing, for the
    /// rise channels (Z1L, ...): climb start, distance and mean rise
    /// velocity (the paper's 1 mm; above 0 to 100)
    #[arg(long, value_name = "MM", default_value_t = 1.0, value_parser = parse_climb_rise)]
    pub climb_rise: f64,
    /// Also write the derived per-sample series into DIR (series.*, smv.*)
    /// in this format. Default none: on a long record they cost more time
    /// and disk than the evaluation and its input (docs/outputs.md); the
    /// report draws its charts from memory without them
    #[arg(long, value_enum, default_value_t = SeriesFormat::None)]
    pub series: SeriesFormat,
    /// Also write DIR/report.html (self-contained HTML report)
    #[arg(long, requires = "out")]
    pub report: bool,
    /// Also write every chart of the report as SVG and PNG into this directory
    #[arg(long, value_name = "DIR", requires = "out")]
    pub plots: Option<PathBuf>,
    /// Print summary.json to stdout instead of the table
    #[arg(long)]
    pub json: bool,
    /// Do not hash the input file (summary.json's sha256 becomes null)
    #[arg(long)]
    pub no_hash: bool,
    /// Print the time spent reading, evaluating and writing to stderr
    #[arg(long)]
    pub timings: bool,
    /// Count a criterion that could not be judged (a missing input, a value
    /// undefined throughout) as a failure: exit 1 instead of 0 (or 3 when
    /// nothing at all could be judged). Without it the result is PASS or
    /// FAIL over the judged verdicts, with the NOT JUDGED count beside it
    #[arg(long)]
    pub strict: bool,
    /// Campaign: evaluate every record again, also those whose input and
    /// settings are unchanged since the campaign in --out was written
    #[arg(long)]
    pub force: bool,
    /// Campaign: records evaluated at once (default: the cores; fewer when
    /// their decoded channels would not fit in the memory available)
    #[arg(short = 'j', long = "jobs", value_name = "N")]
    pub jobs: Option<usize>,
}

/// A static wheel load: a 40 t axle load is 2e5 N per wheel.
fn parse_q0(s: &str) -> Result<f64, String> {
    crate::numbers::in_range(s, 0.0, 1e6, true, "a static wheel load in newtons")
}

/// A Y/Q limit is a positive ratio; Nadal's limit reaches 10 only at a
/// flange angle above 85 deg without friction.
fn parse_yq_limit(s: &str) -> Result<f64, String> {
    crate::numbers::in_range(s, 0.0, 10.0, true, "a Y/Q limit")
}

/// From 0 to below 1: `Q <= 1 Q0` would call every wheel at rest unloaded.
fn parse_fraction(s: &str) -> Result<f64, String> {
    match crate::numbers::in_range(s, 0.0, 1.0, false, "a fraction of Q0") {
        Ok(v) if v < 1.0 => Ok(v),
        _ => Err(format!(
            "`{s}` is out of range: a fraction of Q0 must be from 0 to below 1"
        )),
    }
}

fn parse_climb_rise(s: &str) -> Result<f64, String> {
    crate::numbers::in_range(s, 0.0, 100.0, true, "a climb rise in mm")
}

fn parse_newtons(s: &str) -> Result<f64, String> {
    crate::numbers::in_range(s, 0.0, 1e6, false, "an unloaded threshold in newtons")
}

fn parse_stretch(s: &str) -> Result<(f64, f64), String> {
    let (a, b) = s
        .split_once(':')
        .ok_or_else(|| format!("`{s}` is not FROM:TO"))?;
    let a: f64 = a
        .trim()
        .parse()
        .map_err(|_| format!("`{a}` is not a number"))?;
    let b: f64 = b
        .trim()
        .parse()
        .map_err(|_| format!("`{b}` is not a number"))?;
    if a.is_finite() && b.is_finite() && a < b {
        Ok((a, b))
    } else {
        Err(format!("`{s}`: FROM must be below TO"))
    }
}

/// A criteria set named on the command line: built-in, or a TOML file.
pub fn load_set(name: &str) -> Result<CriteriaSet> {
    Ok(load_set_with_origin(name)?.0)
}

/// A criteria set and where it came from. A file's errors (its TOML and
/// its semantic checks) name the file.
pub fn load_set_with_origin(name: &str) -> Result<(CriteriaSet, SetOrigin)> {
    let path = Path::new(name);
    if name.ends_with(".toml") || path.exists() {
        let bytes = std::fs::read(path)
            .with_context(|| format!("cannot read criteria set {}", path.display()))?;
        let text = String::from_utf8(bytes).map_err(|_| {
            anyhow::anyhow!("{}: the criteria set is not UTF-8 text", path.display())
        })?;
        let set = CriteriaSet::from_toml_str(&text, name).map_err(|e| {
            let msg = e.to_string();
            if msg.contains(name) {
                anyhow::anyhow!(msg)
            } else {
                anyhow::anyhow!("{}: {msg}", path.display())
            }
        })?;
        let origin = SetOrigin::file(path.to_path_buf(), text.as_bytes(), &set.name);
        return Ok((set, origin));
    }
    let set = CriteriaSet::builtin(name).map_err(|_| {
        anyhow::anyhow!(
            "unknown criteria set `{name}` (built-in: {}; or give a .toml file)",
            builtin_names().join(", ")
        )
    })?;
    Ok((set, SetOrigin::Builtin))
}

/// The sets of `--criteria` (`all`: every built-in set) and where each
/// came from.
pub fn load_sets_with_origin(names: &[String]) -> Result<Vec<(CriteriaSet, SetOrigin)>> {
    let mut sets: Vec<(CriteriaSet, SetOrigin)> = Vec::new();
    for name in names.iter().map(|n| n.trim()).filter(|n| !n.is_empty()) {
        let more = if name == "all" {
            builtin_names()
                .into_iter()
                .map(load_set_with_origin)
                .collect::<Result<Vec<_>>>()?
        } else {
            vec![load_set_with_origin(name)?]
        };
        for (s, origin) in more {
            if sets.iter().any(|(o, _)| o.name == s.name) {
                bail!("criteria set `{}` is given twice", s.name);
            }
            sets.push((s, origin));
        }
    }
    if sets.is_empty() {
        bail!("--criteria names no set");
    }
    Ok(sets)
}

pub fn eval_config(
    args: &EvaluateArgs,
    record: &Path,
    loaded: &LoadedRecord,
    series: bool,
) -> EvalConfig {
    EvalConfig {
        measured_static_loads: loaded.static_loads(),
        unloaded: match (args.unloaded_fraction, args.unloaded_newtons) {
            (_, Some(n)) => UnloadedThreshold::Newtons(n),
            (Some(f), None) => UnloadedThreshold::FractionOfQ0(f),
            (None, None) => UnloadedThreshold::default(),
        },
        yq_limit: args.yq_limit,
        static_loads: match args.static_stretch {
            Some((from_s, to_s)) => StaticLoadSource::Stretch { from_s, to_s },
            None => StaticLoadSource::Auto,
        },
        series,
        // Bogie membership from the channel map's [[bogie]] tables; without
        // them the core's default pairs (axles 1-2, 3-4, ...).
        bogies: (!loaded.provenance.bogies.is_empty()).then(|| loaded.provenance.bogies.clone()),
        track_channel: args.track_channel.clone(),
        sections: None,
        unread_track_columns: crate::plausibility::unread_track_columns(record, loaded),
    }
}

/// The reading options of the arguments (the channel map read from its file).
pub fn read_options(args: &EvaluateArgs) -> Result<ReadOptions> {
    let channel_map = args
        .channels
        .as_deref()
        .map(ChannelMap::from_file)
        .transpose()?;
    Ok(ReadOptions {
        channel_map,
        q0: args.q0,
        flange_angle: args.flange_angle.map(f64::to_radians),
        wheels: None,
        skip_sha256: args.no_hash,
    })
}

pub fn read(record: &Path, options: &ReadOptions) -> Result<LoadedRecord> {
    Ok(read_record(record, options)?)
}

/// Evaluates every set in one pass per filter setting (`evaluate_sets`).
pub fn evaluate_all(
    loaded: &LoadedRecord,
    sets: &[CriteriaSet],
    config: &EvalConfig,
) -> Result<Vec<Evaluation>> {
    evaluate_sets(&loaded.record, sets, config).map_err(|e| {
        // The core's message names what it knows (a wheel, a criterion), not
        // always the file or the set (sampling, filter cut-off): the set is
        // found by evaluating each alone, on this error path only.
        let file = loaded.provenance.file.display();
        let msg = e.to_string();
        let set = sets
            .iter()
            .find(|s| evaluate_sets(&loaded.record, std::slice::from_ref(*s), config).is_err());
        match set {
            Some(s) if !msg.contains(&format!("`{}`", s.name)) => {
                anyhow::anyhow!("{file}: criteria set `{}`: {msg}", s.name)
            }
            _ => anyhow::anyhow!("{file}: {msg}"),
        }
    })
}

pub fn run(args: EvaluateArgs) -> Result<Outcome> {
    // The targets are checked before any work: a directory that would be
    // refused costs no reading, and a failed run leaves nothing (§5).
    let out = args
        .out
        .as_deref()
        .map(|d| Staged::begin(d, "evaluate"))
        .transpose()?;
    let outcome = run_in(&args, out.as_ref(), None)?;
    if let Some(out) = out {
        out.commit()?;
        if !args.json {
            println!("results in {}", out_name(&args));
        }
    }
    Ok(outcome)
}

fn out_name(args: &EvaluateArgs) -> String {
    args.out
        .as_deref()
        .map(|d| d.display().to_string())
        .unwrap_or_default()
}

/// Evaluates and writes the result files into `out` (staged by the caller,
/// who commits it); `--plots` outside `out` is staged and committed here,
/// before the caller's commit. `record_as` is the record's path to show in
/// the results when it is read from inside the staging directory (demo).
pub fn run_in(
    args: &EvaluateArgs,
    out: Option<&Staged>,
    record_as: Option<&Path>,
) -> Result<Outcome> {
    let plots = match (&args.plots, out) {
        (Some(p), Some(o)) => match o.inside(p) {
            Some(inner) => Some(PlotsDir::Inside(inner)),
            None => Some(PlotsDir::Own(Staged::begin(p, "evaluate --plots")?)),
        },
        _ => None,
    };
    let (sets, origins): (Vec<CriteriaSet>, Vec<SetOrigin>) =
        load_sets_with_origin(&args.criteria)?.into_iter().unzip();
    let options = read_options(args)?;
    let record = args
        .records
        .first()
        .context("derail evaluate needs a record")?;
    let done = evaluate_record(
        args,
        (&sets, &origins),
        &options,
        record,
        out.map(Staged::path),
        plots.as_ref().map(PlotsDir::path),
        record_as,
    )?;
    for w in &done.warnings {
        eprintln!("warning: {w}");
    }
    if let Some(PlotsDir::Own(p)) = plots {
        p.commit()?;
    }
    let run = done.run(&sets, &origins, args.strict);
    if args.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&crate::output::summary::summary(&run))?
        );
    } else {
        TerminalTable {
            out: std::io::stdout().lock(),
        }
        .write(&run)?;
    }
    if args.timings {
        let t = &done.timings;
        eprintln!(
            "timings: read {:.3} s, evaluate {:.3} s, write {:.3} s, total {:.3} s ({} samples x {} wheels)",
            t.read_s,
            t.evaluate_s,
            t.write_s,
            t.read_s + t.evaluate_s + t.write_s,
            done.loaded.record.len(),
            done.loaded.record.wheels.len()
        );
    }
    Ok(match run.result() {
        RunResult::Pass => Outcome::Pass,
        RunResult::Fail => Outcome::Fail,
        RunResult::NotJudged => Outcome::NotJudged,
    })
}

/// One record read, evaluated and (into `dir`) written.
pub struct Evaluated {
    pub loaded: LoadedRecord,
    pub evaluations: Vec<Evaluation>,
    /// Each wheel's rise statistics, from its rise channel (issue #15 §3).
    pub rises: Vec<derail_criteria::WheelRise>,
    /// The plausibility warnings about the input (not yet printed).
    pub warnings: Vec<String>,
    pub timings: Timings,
}

/// Seconds spent in each step of one record.
#[derive(Debug, Clone, Copy, Default)]
pub struct Timings {
    pub read_s: f64,
    pub evaluate_s: f64,
    pub write_s: f64,
}

impl Evaluated {
    /// The run as the sinks see it.
    pub fn run<'a>(
        &'a self,
        sets: &'a [CriteriaSet],
        origins: &'a [SetOrigin],
        strict: bool,
    ) -> Run<'a> {
        Run {
            rises: &self.rises,
            record: &self.loaded.record,
            provenance: &self.loaded.provenance,
            evaluations: &self.evaluations,
            sets,
            warnings: &self.warnings,
            strict,
            origins,
        }
    }
}

/// Reads `record`, evaluates it against `sets` and writes its result files
/// into `dir` (and the charts into `plots`), printing nothing: what one
/// `derail evaluate` and each record of a campaign do.
pub fn evaluate_record(
    args: &EvaluateArgs,
    (sets, origins): (&[CriteriaSet], &[SetOrigin]),
    options: &ReadOptions,
    record: &Path,
    dir: Option<&Path>,
    plots: Option<&Path>,
    record_as: Option<&Path>,
) -> Result<Evaluated> {
    let started = Instant::now();
    // The reader's errors name the file, the channel and the row.
    let mut loaded = read(record, options)?;
    if let Some(shown) = record_as {
        loaded.provenance.file = shown.to_path_buf();
    }
    let read_s = started.elapsed().as_secs_f64();
    let mut warnings = crate::plausibility::record_warnings(record, &loaded);
    warnings.extend(crate::plausibility::set_warnings(&loaded, sets));
    let want_series = dir.is_some() && (args.series != SeriesFormat::None || args.report);
    let mut config = eval_config(args, record, &loaded, want_series);
    config.sections = args
        .sections
        .as_deref()
        .map(crate::track_sections::read_sections)
        .transpose()?;
    let evaluated = Instant::now();
    let evaluations = evaluate_all(&loaded, sets, &config)?;
    let rises = derail_criteria::wheel_rises(&loaded.record, args.climb_rise * 1e-3)
        .map_err(|e| anyhow::anyhow!("{}: {e}", loaded.provenance.file.display()))?;
    let evaluate_s = evaluated.elapsed().as_secs_f64();
    let done = Evaluated {
        loaded,
        evaluations,
        rises,
        warnings,
        timings: Timings::default(),
    };
    let written = Instant::now();
    if let Some(dir) = dir {
        write_dir(dir, plots, args, &done.run(sets, origins, args.strict))?;
    }
    Ok(Evaluated {
        timings: Timings {
            read_s,
            evaluate_s,
            write_s: written.elapsed().as_secs_f64(),
        },
        ..done
    })
}

/// Where `--plots` goes: inside the result directory, or its own directory.
enum PlotsDir {
    Inside(PathBuf),
    Own(Staged),
}

impl PlotsDir {
    fn path(&self) -> &Path {
        match self {
            PlotsDir::Inside(p) => p,
            PlotsDir::Own(s) => s.path(),
        }
    }
}

fn write_dir(dir: &Path, plots: Option<&Path>, args: &EvaluateArgs, run: &Run) -> Result<()> {
    let mut sinks: Vec<Box<dyn Sink>> = vec![
        Box::new(SummaryJson {
            path: dir.join("summary.json"),
        }),
        Box::new(EventsCsv {
            path: dir.join("events.csv"),
        }),
        Box::new(ComparisonCsv {
            path: dir.join("comparison.csv"),
        }),
    ];
    if let Some(ext) = args.series.extension() {
        sinks.push(Box::new(SeriesFiles {
            dir: dir.to_path_buf(),
            extension: ext,
        }));
    }
    if args.report || plots.is_some() {
        sinks.push(Box::new(ReportHtml {
            page: args.report.then(|| dir.join("report.html")),
            plots: plots.map(Path::to_path_buf),
        }));
    }
    for sink in &mut sinks {
        sink.write(run)?;
    }
    Ok(())
}
