//! `derail sweep SCENARIO --out DIR [-j N] [--plot] [--set KEY=VALUE]...`
//! (issue #5): every case of the scenario's `[sweep]` run in parallel
//! (rayon, `-j` threads), a progress bar on a terminal, one row per case in
//! `DIR/sweep.parquet` and `DIR/sweep.csv` (columns: `case`, the axis keys,
//! `max_rise_m, t0_s, yq_max, effective_duration_s, climb_start_t_s,
//! climb_start_mx_Nm, status`), and `DIR/sweep.json` (counts, failed cases
//! with their messages, timing). `--plot` draws the sweep's chart: the
//! paper's Fig. 11 (rise against t0) or Fig. 13 (effective duration
//! against speed), as the scenario's `sweep.plot` says.
//!
//! A vehicle scenario (`model = "vehicle"`, issue #15) sweeps passages of
//! one vehicle through its track ([`super::vehicle`]); `sweep.plot =
//! "fig6"` draws the paper's Fig. 6.
//!
//! Exit code 0 when the sweep ran (failed cases are status 3 in the table
//! and listed in sweep.json), 2 on bad input or when every case failed.

use super::Outcome;
use super::scenario_cli::{SweepArgs, failures, print_done, worker_pool, write_tables};
use super::simulate::load_scenario;
use crate::output::result_dir::Staged;
use crate::progress;
use anyhow::{Context, Result, bail};
use derail_report::sim_plot::{Fig11Point, Fig13Point, write_fig11_plot, write_fig13_plot};
use derail_sim::dynamic::DynamicModel;
use derail_sim::scenario::vehicle::is_vehicle;
use derail_sim::scenario::{Scenario, SweepPlot};
use derail_sim::sweep::{CaseOutcome, run_sweep, table};
use serde_json::json;
use std::path::Path;
use std::time::Instant;

pub fn run(args: SweepArgs) -> Result<Outcome> {
    let text = std::fs::read_to_string(&args.scenario)
        .with_context(|| format!("reading {}", args.scenario.display()))?;
    if is_vehicle(&text) == Some(true) {
        return super::vehicle::sweep(&args);
    }
    let out = Staged::begin(&args.out, "sweep")?;
    let scenario = load_scenario(&args.scenario, &args.set)?;
    let Some(sweep) = &scenario.sweep else {
        bail!(
            "{}: the scenario has no [sweep] section (use `derail simulate` for one run)",
            args.scenario.display()
        );
    };
    let cases: usize = sweep.axes.iter().map(|a| a.values.len()).product();
    let pool = worker_pool(args.jobs)?;
    // The base case's size, times the cases that run at once (a case that
    // sets a smaller step itself is refused by the model's caps).
    let base = DynamicModel::new(scenario.config.clone())
        .with_context(|| format!("setting up the model of {}", args.scenario.display()))?;
    super::simulate::check_work(&base, &args.scenario, pool.current_num_threads())?;
    let bar = progress::bar(cases as f64, "cases");
    let start = Instant::now();
    let outcomes = pool.install(|| run_sweep(&scenario, &|| bar.inc(1)))?;
    let wall = start.elapsed().as_secs_f64();
    bar.finish_and_clear();
    let failures = failures(
        outcomes
            .iter()
            .map(|o| (o.case.index, o.result.as_ref().err())),
    )?;
    write_tables(out.path(), &table(&outcomes))?;
    write_json(
        &out.path().join("sweep.json"),
        &scenario,
        &outcomes,
        wall,
        pool.current_num_threads(),
    )?;
    let chart = if args.plot {
        Some(draw(out.path(), &scenario, &outcomes)?)
    } else {
        None
    };
    out.commit()?;
    if let Some(name) = chart {
        eprintln!("wrote {}", args.out.join(name).display());
    }
    print_done(
        &scenario.name,
        &failures,
        outcomes.len(),
        wall,
        pool.current_num_threads(),
        &args.out,
    );
    Ok(Outcome::Pass)
}

fn write_json(
    path: &Path,
    scenario: &Scenario,
    outcomes: &[CaseOutcome],
    wall: f64,
    threads: usize,
) -> Result<()> {
    let count = |code: f64| {
        outcomes
            .iter()
            .filter(|o| {
                o.result
                    .as_ref()
                    .map_or(code == derail_sim::sweep::FAILED, |s| {
                        s.status.code() == code
                    })
            })
            .count()
    };
    let failures: Vec<_> = outcomes
        .iter()
        .filter_map(|o| {
            o.result
                .as_ref()
                .err()
                .map(|e| json!({ "case": o.case.index, "error": e }))
        })
        .collect();
    let doc = json!({
        "derail_version": env!("CARGO_PKG_VERSION"),
        "scenario": { "name": scenario.name, "description": scenario.description, "file": scenario.origin },
        "axes": scenario.sweep.as_ref().map(|s| s.axes.iter().map(|a| json!({ "key": a.key, "values": a.values })).collect::<Vec<_>>()),
        "cases": outcomes.len(),
        "status_codes": { "0": "no climb", "1": "climbed", "2": "derailed", "3": "failed" },
        "counts": { "no_climb": count(0.0), "climbed": count(1.0), "derailed": count(2.0), "failed": count(3.0) },
        "failures": failures,
        "performance": { "wall_s": wall, "threads": threads, "cases_per_s": outcomes.len() as f64 / wall },
    });
    std::fs::write(path, serde_json::to_string_pretty(&doc)? + "\n")
        .with_context(|| format!("writing {}", path.display()))
}

/// Draws the sweep's chart into `out`; returns its file name.
fn draw(out: &Path, scenario: &Scenario, outcomes: &[CaseOutcome]) -> Result<&'static str> {
    let kind = scenario
        .sweep
        .as_ref()
        .and_then(|s| s.plot)
        .with_context(|| {
            format!(
                "--plot: the scenario {} sets no sweep.plot (fig11 or fig13)",
                scenario.origin
            )
        })?;
    let name = match kind {
        SweepPlot::Fig11 => "fig11.svg",
        SweepPlot::Fig13 => "fig13.svg",
        SweepPlot::Fig6 => bail!(
            "--plot: sweep.plot = \"fig6\" draws vehicle sweeps; {} is a wheelset scenario",
            scenario.origin
        ),
    };
    let path = out.join(name);
    let title = format!("{}: {}", scenario.name, scenario.description);
    let axis = |o: &CaseOutcome, key: &str| {
        o.case
            .values
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| *v)
    };
    let base = &scenario.config;
    match kind {
        SweepPlot::Fig11 => {
            let points: Vec<Fig11Point> = outcomes
                .iter()
                .filter_map(|o| {
                    let s = o.result.as_ref().ok()?;
                    Some(Fig11Point {
                        t0_s: s.t0_s,
                        rise_mm: s.max_rise_m * 1e3,
                        speed_kmh: axis(o, "running.speed_kmh").unwrap_or(base.running.speed * 3.6),
                    })
                })
                .collect();
            write_fig11_plot(&path, &title, &points)?;
        }
        SweepPlot::Fig13 => {
            let points: Vec<Fig13Point> = outcomes
                .iter()
                .filter_map(|o| {
                    let s = o.result.as_ref().ok()?;
                    Some(Fig13Point {
                        speed_kmh: axis(o, "running.speed_kmh").unwrap_or(base.running.speed * 3.6),
                        q0_kn: axis(o, "wheelset.static_wheel_load_n")
                            .unwrap_or(base.wheelset.static_wheel_load)
                            / 1e3,
                        effective_s: s.effective_duration_s,
                    })
                })
                .collect();
            write_fig13_plot(&path, &title, &points)?;
        }
        SweepPlot::Fig6 => unreachable!("a wheelset sweep with plot fig6 is refused above"),
    }
    Ok(name)
}
