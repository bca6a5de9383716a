//! `derail evaluate RUNS/ --out campaign/` (several records, a directory or
//! a glob): every record evaluated as `derail evaluate RECORD --out
//! campaign/NAME` would, in parallel (as many at once as there are workers
//! and as fit in memory, `campaign::gate`), and the campaign's own files
//! beside them: `campaign.csv`, `campaign.parquet`, `summary.json`,
//! `index.html` (`docs/outputs.md`, "Campaigns").
//!
//! The campaign directory is one result directory (`output::result_dir`):
//! written whole into its staging directory and renamed into place, or not
//! at all. A record that cannot be read does not stop the campaign; it is
//! listed with its error and the exit code is 2 (else 1 if a verdict fails,
//! else 0). Re-running into the same directory carries over each record
//! whose input and settings are unchanged (`campaign::state`).

use super::Outcome;
use super::evaluate::{EvaluateArgs, evaluate_record, load_sets_with_origin, read_options};
use crate::campaign::gate::{CSV_DECODED_PER_BYTE, Gate, PEAK_PER_DECODED};
use crate::campaign::rows::{Judgement, Row, rows};
use crate::campaign::state::{Entry, STATE, State, Status, carry, settings_hash};
use crate::campaign::{inputs, names, page, tables, worst};
use crate::output::result_dir::Staged;
use crate::set_origin::SetOrigin;
use crate::work_size::{bytes_text, memory_budget};
use anyhow::{Context, Result, bail};
use derail_criteria::{CriteriaSet, Position, Record};
use derail_io::ReadOptions;
use indicatif::ProgressBar;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

/// What every record's evaluation shares.
struct Shared<'a> {
    args: &'a EvaluateArgs,
    sets: &'a [CriteriaSet],
    origins: &'a [SetOrigin],
    options: &'a ReadOptions,
    /// The campaign directory as it was (the earlier records to carry over).
    target: &'a Path,
    staging: &'a Path,
    earlier: Option<&'a State>,
    settings: &'a str,
    gate: &'a Gate,
    bar: &'a ProgressBar,
    progress: Mutex<Progress>,
}

#[derive(Default)]
struct Progress {
    done: usize,
    failed: usize,
    bytes: u64,
}

pub fn run(args: EvaluateArgs) -> Result<Outcome> {
    let Some(out) = args.out.clone() else {
        let what = match args.records.as_slice() {
            [one] if one.is_dir() => format!("{}: is a directory, which makes", one.display()),
            [one] => format!("{}: is a pattern, which makes", one.display()),
            _ => "several records make".into(),
        };
        bail!("{what} a campaign; a campaign needs --out DIR for its results");
    };
    if args.json {
        bail!("--json prints one record's summary; a campaign writes DIR/summary.json");
    }
    if args.plots.is_some() {
        bail!(
            "--plots is for one record; a campaign's records have their charts in NAME/report.html (--report)"
        );
    }
    if args.jobs == Some(0) {
        bail!("-j 0: at least one record at a time is needed");
    }
    let (sets, origins): (Vec<CriteriaSet>, Vec<SetOrigin>) =
        load_sets_with_origin(&args.criteria)?.into_iter().unzip();
    let options = read_options(&args)?;
    let records = inputs::expand(&args.records, &out)?;
    let names = names::unique_names(&records);
    let staged = Staged::begin(&out, "evaluate")?;
    let earlier = if args.force || args.no_hash {
        None
    } else {
        State::load(&out)
    };
    let settings = settings_key(&args)?;
    let gate = Gate::new(memory_budget().map(|(b, _)| b));
    let bar = crate::progress::bar(records.len() as f64, "records");
    let started = Instant::now();
    let ctx = Shared {
        args: &args,
        sets: &sets,
        origins: &origins,
        options: &options,
        target: &out,
        staging: staged.path(),
        earlier: earlier.as_ref(),
        settings: &settings,
        gate: &gate,
        bar: &bar,
        progress: Mutex::new(Progress::default()),
    };
    let workers = args
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .min(records.len());
    let entries = evaluate_all(&ctx, &records, &names, workers, started);
    bar.finish_and_clear();
    let failed: Vec<&Entry> = entries
        .iter()
        .filter(|e| e.status == Status::Failed)
        .collect();
    if failed.len() == entries.len() {
        bail!(
            "no record of the campaign could be read; the first, {}: {}",
            failed[0].file,
            failed[0].error.as_deref().unwrap_or_default()
        );
    }
    write_campaign(staged.path(), &entries, &sets, &out)?;
    staged.commit()?;
    for e in &failed {
        eprintln!(
            "error: record {} not evaluated: {}",
            e.file,
            e.error.as_deref().unwrap_or_default()
        );
    }
    let count = |s: Status| entries.iter().filter(|e| e.status == s).count();
    let all_rows = entries.iter().flat_map(|e| &e.rows);
    let verdicts_failed = all_rows
        .clone()
        .filter(|r| r.result == Judgement::Fail)
        .count();
    let judged = all_rows
        .clone()
        .filter(|r| r.result != Judgement::NotJudged)
        .count();
    let not_judged = all_rows
        .clone()
        .filter(|r| r.result == Judgement::NotJudged)
        .count();
    println!(
        "campaign: {} records ({} evaluated, {} unchanged, {} not readable) in {:.2} s on {workers} workers; {} of {} verdicts fail, {} not judged; results in {}",
        entries.len(),
        count(Status::Evaluated),
        count(Status::Unchanged),
        failed.len(),
        started.elapsed().as_secs_f64(),
        verdicts_failed,
        judged,
        not_judged,
        out.display()
    );
    // As one run's result (`output::RunResult`), over the whole campaign.
    Ok(if !failed.is_empty() {
        Outcome::Incomplete
    } else if verdicts_failed > 0 || (args.strict && not_judged > 0) {
        Outcome::Fail
    } else if judged == 0 {
        Outcome::NotJudged
    } else {
        Outcome::Pass
    })
}

/// The settings' hash: the arguments that shape a record's results and
/// the contents of the files they name.
fn settings_key(args: &EvaluateArgs) -> Result<String> {
    let parts = [
        ("criteria", args.criteria.join(",")),
        ("q0", format!("{:?}", args.q0)),
        ("flange_angle", format!("{:?}", args.flange_angle)),
        ("yq_limit", format!("{:?}", args.yq_limit)),
        ("unloaded_fraction", format!("{:?}", args.unloaded_fraction)),
        ("unloaded_newtons", format!("{:?}", args.unloaded_newtons)),
        ("static_stretch", format!("{:?}", args.static_stretch)),
        ("track_channel", format!("{:?}", args.track_channel)),
        ("series", format!("{:?}", args.series)),
        ("report", args.report.to_string()),
        ("strict", args.strict.to_string()),
    ];
    let mut files: Vec<&Path> = Vec::new();
    files.extend(args.channels.as_deref());
    files.extend(args.sections.as_deref());
    files.extend(args.criteria.iter().map(Path::new).filter(|p| p.is_file()));
    settings_hash(&parts, &files)
}

/// Every record on `workers` threads; the entries in the records' order.
fn evaluate_all(
    ctx: &Shared,
    records: &[PathBuf],
    names: &[String],
    workers: usize,
    started: Instant,
) -> Vec<Entry> {
    let next = AtomicUsize::new(0);
    let slots: Vec<Mutex<Option<Entry>>> = records.iter().map(|_| Mutex::new(None)).collect();
    std::thread::scope(|s| {
        for _ in 0..workers.max(1) {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    if i >= records.len() {
                        break;
                    }
                    let entry = one_record(ctx, &records[i], &names[i]);
                    tick(ctx, &entry, started);
                    *slots[i].lock().unwrap_or_else(|e| e.into_inner()) = Some(entry);
                }
            });
        }
    });
    slots
        .into_iter()
        .map(|m| {
            m.into_inner()
                .unwrap_or_else(|e| e.into_inner())
                .expect("every record is evaluated")
        })
        .collect()
}

/// Advances the bar: records done, failed, and the throughput.
fn tick(ctx: &Shared, entry: &Entry, started: Instant) {
    let mut p = ctx.progress.lock().unwrap_or_else(|e| e.into_inner());
    p.done += 1;
    p.failed += usize::from(entry.status == Status::Failed);
    p.bytes += entry.bytes;
    let s = started.elapsed().as_secs_f64().max(1e-9);
    ctx.bar.set_message(format!(
        "({} failed; {:.2} records/s, {:.0} MB/s)",
        p.failed,
        p.done as f64 / s,
        p.bytes as f64 / 1e6 / s
    ));
    ctx.bar.inc(1);
}

/// One record: carried over when unchanged, else read, evaluated and
/// written into its subdirectory; a failure becomes an entry with its error.
fn one_record(ctx: &Shared, path: &Path, name: &str) -> Entry {
    let started = Instant::now();
    let mut entry = Entry {
        name: name.to_string(),
        file: path.display().to_string(),
        path: inputs::canonical(path).display().to_string(),
        sha256: None,
        settings: ctx.settings.to_string(),
        status: Status::Evaluated,
        error: None,
        rows: Vec::new(),
        speed_kmh: None,
        report: ctx.args.report,
        bytes: 0,
        seconds: 0.0,
    };
    let dir = ctx.staging.join(name);
    let result = (|| -> Result<()> {
        entry.bytes = std::fs::metadata(path)
            .with_context(|| format!("{}: cannot read the file", path.display()))?
            .len();
        if let Some(earlier) = ctx.earlier
            && carried(ctx, earlier, path, &dir, &mut entry)?
        {
            return Ok(());
        }
        let need = memory_need(path, ctx.options, entry.bytes)?;
        let _held = ctx.gate.take(need).map_err(|budget| {
            anyhow::anyhow!(
                "{}: evaluating it would need about {} of memory, more than the {} available",
                path.display(),
                bytes_text(need),
                bytes_text(budget)
            )
        })?;
        std::fs::create_dir(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
        let done = evaluate_record(
            ctx.args,
            (ctx.sets, ctx.origins),
            ctx.options,
            path,
            Some(&dir),
            None,
            None,
        )?;
        for w in &done.warnings {
            ctx.bar.suspend(|| eprintln!("warning: {name}: {w}"));
        }
        entry.sha256 = done.loaded.provenance.sha256.clone();
        entry.speed_kmh = mean_speed_kmh(&done.loaded.record);
        entry.rows = rows(name, &done.evaluations);
        Ok(())
    })();
    release_freed_memory();
    if let Err(e) = result {
        std::fs::remove_dir_all(&dir).ok();
        entry.status = Status::Failed;
        entry.error = Some(format!("{e:#}"));
        entry.rows.clear();
        entry.report = false;
    }
    entry.seconds = started.elapsed().as_secs_f64();
    entry
}

/// Hands the heap a record freed back to the system. glibc keeps freed
/// memory in each thread's arena, so without this the process's resident
/// size would grow past what the records it holds need (measured: 1.34 GB
/// for two 5-minute records at once, each 0.46 GB alone).
fn release_freed_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: malloc_trim only returns free pages of the heap to the system.
    unsafe {
        libc::malloc_trim(0);
    }
}

/// Carries the record over from the earlier campaign when its input and
/// settings are unchanged; says whether it did.
fn carried(
    ctx: &Shared,
    earlier: &State,
    path: &Path,
    dir: &Path,
    entry: &mut Entry,
) -> Result<bool> {
    let sha = derail_io::sha256_file(path)?;
    let Some(old) = earlier.unchanged(&entry.path, &sha, ctx.settings) else {
        return Ok(false);
    };
    let from = ctx.target.join(&old.name);
    if !from.is_dir() {
        return Ok(false);
    }
    carry(&from, dir)?;
    entry.sha256 = Some(sha);
    entry.status = Status::Unchanged;
    entry.speed_kmh = old.speed_kmh;
    entry.report = old.report;
    entry.rows = old
        .rows
        .iter()
        .map(|r| Row {
            record: entry.name.clone(),
            ..r.clone()
        })
        .collect();
    Ok(true)
}

/// The memory a record's evaluation peaks at [bytes]: its decoded channels
/// ([`derail_io::estimate`]; for CSV, which cannot tell before parsing, a
/// bound from the file's size) times the measured peak per decoded byte.
fn memory_need(path: &Path, options: &ReadOptions, file_bytes: u64) -> Result<f64> {
    let estimate = derail_io::estimate(path, options)?;
    let decoded = match estimate.decoded_bytes {
        Some(b) => b as f64,
        None => file_bytes as f64 * CSV_DECODED_PER_BYTE,
    };
    Ok(decoded * PEAK_PER_DECODED)
}

/// The mean running speed over the record [km/h], from its speed channel
/// or its distance; `None` without either.
fn mean_speed_kmh(record: &Record) -> Option<f64> {
    let v = match &record.position {
        Position::Speed(v) if !v.is_empty() => v.iter().sum::<f64>() / v.len() as f64,
        Position::Distance(s) if s.len() > 1 => {
            (s[s.len() - 1] - s[0]) / record.duration().max(f64::MIN_POSITIVE)
        }
        _ => return None,
    };
    (v.is_finite() && v > 0.0).then_some(v * 3.6)
}

/// The campaign's own files, beside the records' subdirectories.
fn write_campaign(dir: &Path, entries: &[Entry], sets: &[CriteriaSet], out: &Path) -> Result<()> {
    let all: Vec<Row> = entries.iter().flat_map(|e| e.rows.clone()).collect();
    tables::write_csv(&dir.join("campaign.csv"), &all)?;
    tables::write_parquet(&dir.join("campaign.parquet"), &all)?;
    let set_names = sets
        .iter()
        .map(|s| s.name.as_str())
        .collect::<Vec<_>>()
        .join(",");
    let summary = serde_json::to_string_pretty(&worst::summary(entries, &set_names))? + "\n";
    crate::output::atomic::write(&dir.join("summary.json"), summary.as_bytes())?;
    let title = out.file_name().map_or_else(
        || out.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    );
    let input = page::page_input(&title, &set_names, entries);
    let html = derail_report::campaign_html(&input).context("building index.html")?;
    crate::output::atomic::write(&dir.join("index.html"), html.as_bytes())?;
    State {
        derail_version: env!("CARGO_PKG_VERSION").to_string(),
        records: entries.to_vec(),
    }
    .write(dir)
    .with_context(|| format!("writing {STATE}"))
}
