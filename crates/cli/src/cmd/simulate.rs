//! `derail simulate SCENARIO --out DIR [--plot] [--set KEY=VALUE]...`
//! (issue #5): one dynamic run of a scenario file, evaluated by the criteria
//! core. Writes `DIR/record.parquet` (the format `derail evaluate` reads:
//! default channel names, Q0 and flange angle in the metadata) and
//! `DIR/summary.json`; `--plot` draws the paper's Fig. 10 chart to
//! `DIR/chart.svg`.
//!
//! A vehicle scenario (`model = "vehicle"`, issue #15) runs one vehicle
//! through its track file ([`super::vehicle`]).
//!
//! Exit code 0 when the run and its evaluation complete (the verdicts are
//! in summary.json; `derail evaluate DIR/record.parquet` judges them with
//! the usual pass/fail code), 2 on bad input or a failed run.

use super::Outcome;
use super::scenario_cli::{SimulateArgs, parse_settings};
use crate::numbers::readable;
use crate::output::result_dir::Staged;
use crate::progress;
use anyhow::{Context, Result};
use derail_criteria::Evaluation;
use derail_io::{WriteOptions, write_record};
use derail_sim::dynamic::{DynamicModel, RunSummary, RunWork, Trace};
use derail_sim::scenario::Scenario;
use derail_sim::scenario::vehicle::is_vehicle;
use serde_json::{Value, json};
use std::path::Path;
use std::time::Instant;

pub fn run(args: SimulateArgs) -> Result<Outcome> {
    let text = std::fs::read_to_string(&args.scenario)
        .with_context(|| format!("reading {}", args.scenario.display()))?;
    if is_vehicle(&text) == Some(true) {
        return super::vehicle::simulate(&args);
    }
    let out = Staged::begin(&args.out, "simulate")?;
    let scenario = load_scenario(&args.scenario, &args.set)?;
    let model = DynamicModel::new(scenario.config.clone())
        .with_context(|| format!("setting up the model of {}", args.scenario.display()))?;
    let work = check_work(&model, &args.scenario, 1)?;
    let bar = progress::bar(work.steps, "steps");
    let start = Instant::now();
    let trace = model
        .run_with_progress(&|f| bar.set_position((f * work.steps) as u64))
        .with_context(|| format!("simulating {}", args.scenario.display()))?;
    bar.finish_and_clear();
    let wall = start.elapsed().as_secs_f64();
    let (summary, eval) = model.summarize(&trace)?;
    let c = &scenario.config;
    let record = trace.to_record(
        c.wheelset.static_wheel_load,
        model.flange_angle(),
        c.running.speed,
    );
    write_record(
        &out.path().join("record.parquet"),
        &record,
        &WriteOptions::default(),
    )?;
    let simulated = trace.time.last().copied().unwrap_or(0.0) + c.solver.settle;
    let doc = summary_json(
        &scenario,
        &args.scenario,
        &summary,
        &eval,
        &trace,
        wall,
        simulated,
    );
    let text = serde_json::to_string_pretty(&doc)? + "\n";
    crate::output::atomic::write(&out.path().join("summary.json"), text.as_bytes())?;
    if args.plot {
        let title = format!("{}: {}", scenario.name, scenario.description);
        derail_report::sim_plot::write_fig10_plot(
            &out.path().join("chart.svg"),
            &title,
            &fig10_data(&trace, &summary, c.wheelset.static_wheel_load),
        )
        .with_context(|| format!("drawing {}", args.out.join("chart.svg").display()))?;
    }
    out.commit()?;
    if args.plot {
        eprintln!("wrote {}", args.out.join("chart.svg").display());
    }
    eprintln!(
        "{}: {} ({:.2} s simulated in {:.3} s, {:.1}x real time); max rise {:.2} mm, t0 {:.1} ms; wrote {} and {}",
        scenario.name,
        serde_json::to_value(summary.status)?.as_str().unwrap_or(""),
        simulated,
        wall,
        simulated / wall,
        summary.max_rise_m * 1e3,
        summary.t0_s * 1e3,
        args.out.join("record.parquet").display(),
        args.out.join("summary.json").display()
    );
    Ok(Outcome::Pass)
}

/// The run's size, refused past the model's caps or the memory of
/// `parallel` runs at once; a run of more than about a minute is announced
/// with its size (a progress bar follows on a terminal).
pub(crate) fn check_work(model: &DynamicModel, file: &Path, parallel: usize) -> Result<RunWork> {
    let work = model
        .work()
        .with_context(|| format!("{}", file.display()))?;
    crate::work_size::check_memory(
        &format!(
            "{}: {} runs of {} recorded samples each",
            file.display(),
            parallel,
            readable(work.samples.round())
        ),
        work.bytes() * parallel as f64,
    )?;
    if work.steps > LONG_RUN_STEPS {
        eprintln!(
            "{}: {} steps of {} s, {} samples recorded (about {} of memory); this takes minutes",
            file.display(),
            readable(work.steps),
            readable(work.time_step),
            readable(work.samples.round()),
            crate::work_size::bytes_text(work.bytes())
        );
    }
    Ok(work)
}

/// Steps past which a run is announced: about a minute at the 1e5 steps/s
/// measured (derail_sim::dynamic::integrate::MAX_STEPS).
const LONG_RUN_STEPS: f64 = 6e6;

/// Reads and parses a scenario file and applies `--set KEY=VALUE` settings.
pub(crate) fn load_scenario(path: &Path, set: &[String]) -> Result<Scenario> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let scenario = Scenario::from_toml_str(&text, &path.display().to_string())?;
    let settings = parse_settings(set)?;
    if settings.is_empty() {
        return Ok(scenario);
    }
    Ok(scenario.with_settings(&settings)?)
}

fn summary_json(
    scenario: &Scenario,
    file: &Path,
    summary: &RunSummary,
    eval: &Evaluation,
    trace: &Trace,
    wall: f64,
    simulated: f64,
) -> Value {
    let mut doc = serde_json::to_value(summary).unwrap_or(Value::Null);
    let wheels: Vec<Value> = eval
        .wheels()
        .iter()
        .zip(&trace.wheels)
        .map(|(w, t)| {
            json!({
                "id": w.id.to_string(),
                "yq_max": w.yq_max.map(|p| p.value),
                "t0_s": w.t0_s(),
                "unloaded_s": w.unloaded_s,
                "dq_q0_max": w.dq_q0_max.map(|p| p.value),
                "max_rise_m": t.rise.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            })
        })
        .collect();
    if let Value::Object(map) = &mut doc {
        map.insert("derail_version".into(), json!(env!("CARGO_PKG_VERSION")));
        map.insert(
            "scenario".into(),
            json!({ "name": scenario.name, "description": scenario.description, "file": file.display().to_string() }),
        );
        map.insert("criteria_set".into(), json!(eval.set.name));
        map.insert("wheels".into(), Value::Array(wheels));
        map.insert(
            "verdicts".into(),
            serde_json::to_value(&eval.verdicts).unwrap_or(Value::Null),
        );
        map.insert(
            "performance".into(),
            json!({ "simulated_s": simulated, "wall_s": wall, "real_time_ratio": simulated / wall }),
        );
    }
    doc
}

fn fig10_data<'a>(
    trace: &'a Trace,
    summary: &RunSummary,
    q0: f64,
) -> derail_report::sim_plot::Fig10Data<'a> {
    let w = &trace.wheels[0];
    derail_report::sim_plot::Fig10Data {
        time: &trace.time,
        q: &w.q,
        y: &w.y,
        rise: &w.rise,
        roll_moment: &trace.roll_moment,
        q0,
        yq_limit: summary.yq_limit,
        climb_start: summary.climb_start_t_s,
    }
}
