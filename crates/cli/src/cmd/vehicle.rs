//! `derail simulate` and `derail sweep` on vehicle scenarios (`model =
//! "vehicle"`, issue #15): one vehicle through the track file the scenario
//! names.
//!
//! * simulate: `DIR/record.parquet` holds every wheel's Y, Q, X and rise
//!   `Z<axle><L|R>` (m); `DIR/summary.json` the rise statistics per wheel
//!   (`max_rise_m`, `climb_start_s_m`, `climb_distance_m`,
//!   `mean_rise_velocity_m_s`, `derailed`), the static wheel loads and K,
//!   and the `rtri-turnout` verdicts; `--plot` draws Q, Y, Y/Q, Z and the
//!   angle of attack of the scenario's reported wheel (`wheel`, default 1R)
//!   against its running distance to `DIR/chart.svg`.
//! * sweep: the table's columns after the axes are the reported wheel's
//!   `max_rise_m, climb_start_s_m, climb_distance_m,
//!   mean_rise_velocity_m_s, derailed, yq_max`, then `static_k_axle1,
//!   status`; `--plot` with `sweep.plot = "fig6"` draws the paper's Fig. 6
//!   (mean rise velocity against speed, a line per K) to `DIR/fig6.svg`.
//!
//! Both write their directory whole or not at all, as the wheelset
//! scenarios do.

use super::Outcome;
use super::scenario_cli::{
    SimulateArgs, SweepArgs, failures, parse_settings, print_done, worker_pool, write_tables,
};
use crate::output::result_dir::Staged;
use crate::progress;
use anyhow::{Context, Result, bail};
use derail_io::{WriteOptions, write_record};
use derail_report::sim_plot::{Fig6Point, PassageData, write_fig6_plot, write_passage_plot};
use derail_sim::scenario::SweepPlot;
use derail_sim::scenario::vehicle::VehicleScenario;
use derail_sim::sweep::vehicle::{VehicleCaseOutcome, run_vehicle_sweep, vehicle_table};
use derail_sim::vehicle::{PassageSummary, Track, Vehicle, VehicleTrace};
use serde_json::{Value, json};
use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

/// Bytes one recorded sample of a passage costs: the trace's 8 wheels x 7
/// channels and 17 more, the record made of it (about 70 channels) and the
/// evaluation's derived series (about 40), 8 bytes each.
const BYTES_PER_SAMPLE: f64 = 8.0 * 180.0;

/// Reads a vehicle scenario with its `--set` settings and its track file
/// (relative to the scenario file).
pub(crate) fn load(path: &Path, set: &[String]) -> Result<(VehicleScenario, Arc<Track>)> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let mut scenario = VehicleScenario::from_toml_str(&text, &path.display().to_string())?;
    let settings = parse_settings(set)?;
    if !settings.is_empty() {
        scenario = scenario.with_settings(&settings)?;
    }
    let track_path = path
        .parent()
        .unwrap_or_else(|| Path::new("."))
        .join(&scenario.track);
    let track_text = std::fs::read_to_string(&track_path).with_context(|| {
        format!(
            "reading the track file {} (key `track` of {})",
            track_path.display(),
            path.display()
        )
    })?;
    let track = Track::from_toml_str(&track_text, &track_path.display().to_string())?;
    Ok((scenario, Arc::new(track)))
}

/// The memory `parallel` passages of `scenario` need, refused past what
/// the machine has (the step and sample caps are the model's).
fn check_memory(scenario: &VehicleScenario, file: &Path, parallel: usize) -> Result<()> {
    let c = &scenario.config;
    let (steps, _) = c.steps();
    let samples = steps as f64 / c.solver.output_every as f64 + 2.0;
    crate::work_size::check_memory(
        &format!(
            "{}: {parallel} passages of {} recorded samples each",
            file.display(),
            crate::numbers::readable(samples.round())
        ),
        samples * BYTES_PER_SAMPLE * parallel as f64,
    )
}

/// `1R` -> (axle index 0, side 1).
fn wheel_index(name: &str) -> (usize, usize) {
    let b = name.as_bytes();
    let a = (b.first().copied().unwrap_or(b'1').saturating_sub(b'1') as usize).min(3);
    (a, (b.get(1) == Some(&b'R')) as usize)
}

/// `derail simulate` on a vehicle scenario.
pub fn simulate(args: &SimulateArgs) -> Result<Outcome> {
    let out = Staged::begin(&args.out, "simulate")?;
    let (scenario, track) = load(&args.scenario, &args.set)?;
    let setup = Instant::now();
    let vehicle = Vehicle::new(scenario.config.clone(), track, None)
        .with_context(|| format!("setting up the vehicle of {}", args.scenario.display()))?;
    check_memory(&scenario, &args.scenario, 1)?;
    let setup = setup.elapsed().as_secs_f64();
    let start = Instant::now();
    let trace = vehicle
        .run()
        .with_context(|| format!("simulating {}", args.scenario.display()))?;
    let wall = start.elapsed().as_secs_f64();
    let (summary, eval) = vehicle.summarize(&trace)?;
    write_record(
        &out.path().join("record.parquet"),
        &vehicle.to_record(&trace),
        &WriteOptions::default(),
    )?;
    let c = &scenario.config;
    // The passage's running time (the settling before it, at twice the
    // step, is part of the wall time).
    let passage = trace.time.last().copied().unwrap_or(0.0);
    let mut doc = serde_json::to_value(&summary).unwrap_or(Value::Null);
    if let Value::Object(map) = &mut doc {
        map.insert("derail_version".into(), json!(env!("CARGO_PKG_VERSION")));
        map.insert(
            "scenario".into(),
            json!({ "name": scenario.name, "description": scenario.description,
                    "file": args.scenario.display().to_string(), "track": scenario.track,
                    "speed_kmh": c.speed * 3.6, "friction": c.friction,
                    "start_s_m": c.start_s, "end_s_m": c.end_s }),
        );
        map.insert("criteria_set".into(), json!(eval.set.name));
        map.insert(
            "yq_max".into(),
            json!(
                eval.wheels()
                    .iter()
                    .map(|w| json!({ "id": w.id.to_string(), "yq_max": w.yq_max.map(|p| p.value) }))
                    .collect::<Vec<_>>()
            ),
        );
        map.insert(
            "verdicts".into(),
            serde_json::to_value(&eval.verdicts).unwrap_or(Value::Null),
        );
        map.insert(
            "performance".into(),
            json!({ "setup_s": setup, "passage_s": passage, "settle_s": c.solver.settle, "wall_s": wall,
                    "real_time_ratio": passage / (setup + wall) }),
        );
    }
    let text = serde_json::to_string_pretty(&doc)? + "\n";
    crate::output::atomic::write(&out.path().join("summary.json"), text.as_bytes())?;
    let wheel = &scenario.sweep_wheel;
    if args.plot {
        draw_passage(&out.path().join("chart.svg"), &scenario, &trace, &summary)
            .with_context(|| format!("drawing {}", args.out.join("chart.svg").display()))?;
    }
    out.commit()?;
    if args.plot {
        eprintln!("wrote {}", args.out.join("chart.svg").display());
    }
    let r = summary.wheel(wheel);
    eprintln!(
        "{}: {} ({:.2} s passage in {:.3} s with {} s of settling and {:.3} s of set-up, {:.1}x real time); K of axle 1 = {:.4}; wheel {wheel}: max rise {:.2} mm, mean rise velocity {}; wrote {} and {}",
        scenario.name,
        serde_json::to_value(summary.status)?.as_str().unwrap_or(""),
        passage,
        wall,
        c.solver.settle,
        setup,
        passage / (setup + wall),
        summary.static_k[0],
        r.map_or(f64::NAN, |r| r.max_rise_m * 1e3),
        r.and_then(|r| r.mean_rise_velocity_m_s)
            .map_or("none (no climb)".to_string(), |v| format!("{v:.4} m/s")),
        args.out.join("record.parquet").display(),
        args.out.join("summary.json").display()
    );
    Ok(Outcome::Pass)
}

fn draw_passage(
    path: &Path,
    scenario: &VehicleScenario,
    trace: &VehicleTrace,
    summary: &PassageSummary,
) -> Result<()> {
    let wheel = &scenario.sweep_wheel;
    let (a, k) = wheel_index(wheel);
    let w = &trace.wheels[a][k];
    let distance: Vec<f64> = trace
        .distance
        .iter()
        .map(|s| s - trace.axle_offsets[a])
        .collect();
    let title = format!("{}: {}", scenario.name, scenario.description);
    write_passage_plot(
        path,
        &title,
        &PassageData {
            distance: &distance,
            q: &w.q,
            y: &w.y,
            rise: &w.rise,
            attack: &trace.attack[a],
            wheel,
            yq_limits: &[0.8, 1.1],
            climb_start_s: summary.wheel(wheel).and_then(|r| r.climb_start_s_m),
        },
    )?;
    Ok(())
}

/// `derail sweep` on a vehicle scenario.
pub fn sweep(args: &SweepArgs) -> Result<Outcome> {
    let out = Staged::begin(&args.out, "sweep")?;
    let (scenario, track) = load(&args.scenario, &args.set)?;
    let Some(sweep) = &scenario.sweep else {
        bail!(
            "{}: the scenario has no [sweep] section (use `derail simulate` for one run)",
            args.scenario.display()
        );
    };
    let cases = sweep.cases().len();
    let pool = worker_pool(args.jobs)?;
    check_memory(&scenario, &args.scenario, pool.current_num_threads())?;
    let bar = progress::bar(cases as f64, "cases");
    let start = Instant::now();
    let outcomes = pool.install(|| run_vehicle_sweep(&scenario, track, &|| bar.inc(1)))?;
    let wall = start.elapsed().as_secs_f64();
    bar.finish_and_clear();
    let failures = failures(
        outcomes
            .iter()
            .map(|o| (o.case.index, o.result.as_ref().err())),
    )?;
    write_tables(out.path(), &vehicle_table(&outcomes, &scenario.sweep_wheel))?;
    let count = |code: f64| {
        outcomes
            .iter()
            .filter(|o| {
                o.result
                    .as_ref()
                    .map_or(code == derail_sim::sweep::FAILED, |(s, _)| {
                        s.status.code() == code
                    })
            })
            .count()
    };
    let doc = json!({
        "derail_version": env!("CARGO_PKG_VERSION"),
        "scenario": { "name": scenario.name, "description": scenario.description, "file": scenario.origin, "track": scenario.track },
        "wheel": scenario.sweep_wheel,
        "axes": sweep.axes.iter().map(|a| json!({ "key": a.key, "values": a.values })).collect::<Vec<_>>(),
        "cases": outcomes.len(),
        "status_codes": { "0": "no wheel climbed", "1": "a wheel climbed", "2": "a wheel derailed", "3": "failed" },
        "counts": { "no_climb": count(0.0), "climbed": count(1.0), "derailed": count(2.0), "failed": count(3.0) },
        "failures": failures.iter().map(|(i, e)| json!({ "case": i, "error": e })).collect::<Vec<_>>(),
        "performance": { "wall_s": wall, "threads": pool.current_num_threads(), "cases_per_s": outcomes.len() as f64 / wall },
    });
    let text = serde_json::to_string_pretty(&doc)? + "\n";
    crate::output::atomic::write(&out.path().join("sweep.json"), text.as_bytes())?;
    if args.plot {
        draw_fig6(out.path(), &scenario, &outcomes)?;
    }
    out.commit()?;
    if args.plot {
        eprintln!("wrote {}", args.out.join("fig6.svg").display());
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

fn draw_fig6(
    out: &Path,
    scenario: &VehicleScenario,
    outcomes: &[VehicleCaseOutcome],
) -> Result<()> {
    match scenario.sweep.as_ref().and_then(|s| s.plot) {
        Some(SweepPlot::Fig6) => {}
        _ => bail!(
            "--plot: the vehicle scenario {} sets no sweep.plot = \"fig6\"",
            scenario.origin
        ),
    }
    let wheel = &scenario.sweep_wheel;
    let c = &scenario.config;
    let points: Vec<Fig6Point> = outcomes
        .iter()
        .filter_map(|o| {
            let (s, _) = o.result.as_ref().ok()?;
            let w = s.wheel(wheel)?;
            let speed = o
                .case
                .values
                .iter()
                .find(|(k, _)| k == "running.speed_kmh")
                .map_or(c.speed * 3.6, |(_, v)| *v);
            Some(Fig6Point {
                speed_kmh: speed,
                k: (s.static_k[0] * 1e4).round() / 1e4,
                mean_rise_velocity: w.mean_rise_velocity_m_s,
                derailed: w.derailed,
            })
        })
        .collect();
    let title = format!(
        "{}: {} (wheel {wheel})",
        scenario.name, scenario.description
    );
    write_fig6_plot(&out.join("fig6.svg"), &title, &points)?;
    Ok(())
}
