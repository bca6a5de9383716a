//! What `derail simulate`, `derail sweep` and their vehicle forms
//! ([`super::vehicle`]) share: the command-line arguments, `--set KEY=VALUE`
//! parsing, the worker pool and the sweep's tables and closing lines. Its
//! own file so that the wheelset commands can hand a vehicle scenario to
//! `vehicle.rs` and `vehicle.rs` can use these without importing them back.

use anyhow::{Context, Result, bail};
use derail_io::write_table;
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct SimulateArgs {
    /// Scenario file (TOML), e.g. scenarios/fig10b.toml
    #[arg(value_name = "SCENARIO.toml")]
    pub(crate) scenario: PathBuf,
    /// Output directory (created if needed): record.parquet, summary.json.
    /// Written whole or not at all; an earlier derail result there is
    /// replaced, any other non-empty directory refused. A run is refused
    /// past 1e8 steps or 2e7 recorded samples, or when it would not fit in
    /// the memory available (docs/limits.md)
    #[arg(long, value_name = "DIR")]
    pub(crate) out: PathBuf,
    /// Draw Q, Y, Y/Q, dQ/Q0, Z and Mx against time (paper Fig. 10) to
    /// DIR/chart.svg
    #[arg(long)]
    pub(crate) plot: bool,
    /// Override a scenario key, e.g. --set running.speed_kmh=300 (repeatable)
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub(crate) set: Vec<String>,
}

#[derive(clap::Args)]
pub struct SweepArgs {
    /// Scenario file with a [sweep] section, e.g. scenarios/fig11.toml
    #[arg(value_name = "SCENARIO.toml")]
    pub(crate) scenario: PathBuf,
    /// Output directory (created if needed): sweep.parquet, sweep.csv,
    /// sweep.json. Written whole or not at all; an earlier derail result
    /// there is replaced, any other non-empty directory refused. A sweep has
    /// at most 100 000 cases (docs/limits.md)
    #[arg(long, value_name = "DIR")]
    pub(crate) out: PathBuf,
    /// Worker threads (default: all cores)
    #[arg(short = 'j', long = "jobs", value_name = "N")]
    pub(crate) jobs: Option<usize>,
    /// Draw the sweep's chart (paper Fig. 11 or 13, as the scenario's
    /// sweep.plot says) to DIR/fig11.svg or DIR/fig13.svg
    #[arg(long)]
    pub(crate) plot: bool,
    /// Override a scenario key for every case (repeatable)
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub(crate) set: Vec<String>,
}

/// `--set KEY=VALUE` arguments as pairs.
pub(crate) fn parse_settings(set: &[String]) -> Result<Vec<(String, String)>> {
    set.iter()
        .map(|s| match s.split_once('=') {
            Some((k, v)) if !k.trim().is_empty() => Ok((k.trim().to_string(), v.to_string())),
            _ => bail!("--set {s:?}: expected KEY=VALUE, e.g. running.speed_kmh=300"),
        })
        .collect()
}

/// The failed cases as (index, error), from each case's index and error;
/// refuses the sweep (exit 2) when every case failed.
pub(crate) fn failures<'a>(
    cases: impl Iterator<Item = (usize, Option<&'a String>)>,
) -> Result<Vec<(usize, &'a str)>> {
    let mut all = 0;
    let mut failed = Vec::new();
    for (index, error) in cases {
        all += 1;
        if let Some(e) = error {
            failed.push((index, e.as_str()));
        }
    }
    if all > 0 && failed.len() == all {
        bail!("every case failed; the first: {}", failed[0].1);
    }
    Ok(failed)
}

/// The closing lines of a sweep: a warning per failed case (its index and
/// error), then the cases, the time and where the tables went.
pub(crate) fn print_done(
    name: &str,
    failures: &[(usize, &str)],
    cases: usize,
    wall: f64,
    threads: usize,
    out: &Path,
) {
    for (index, error) in failures {
        eprintln!("warning: case {index} failed: {error}");
    }
    eprintln!(
        "{name}: {cases} cases in {wall:.2} s on {threads} threads ({:.2} cases/s), {} failed; wrote sweep.parquet, sweep.csv, sweep.json in {}",
        cases as f64 / wall,
        failures.len(),
        out.display()
    );
}

/// The worker threads (`-j`, default: all cores).
pub(crate) fn worker_pool(jobs: Option<usize>) -> Result<rayon::ThreadPool> {
    if jobs == Some(0) {
        bail!("-j 0: at least one worker thread is needed");
    }
    rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.unwrap_or(0))
        .build()
        .context("starting the worker threads")
}

/// `sweep.parquet` and `sweep.csv` in `out`.
pub(crate) fn write_tables(out: &Path, columns: &[(String, Vec<f64>)]) -> Result<()> {
    let refs: Vec<(&str, &[f64])> = columns
        .iter()
        .map(|(k, v)| (k.as_str(), v.as_slice()))
        .collect();
    for name in ["sweep.parquet", "sweep.csv"] {
        write_table(&out.join(name), &refs)?;
    }
    Ok(())
}
