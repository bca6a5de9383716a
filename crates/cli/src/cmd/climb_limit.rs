//! `derail climb-limit`: the quasi-static flange-climb limit of the paper's
//! section 3.1 (issue #4). Without `--xq` it runs the wheelset analysis of
//! Fig. 2 over angle of attack and Fy; with `--xq` the single-contact
//! analysis of Fig. 3 over angle of attack and imposed X/Q. Units at the
//! command line are the issue's: mrad, kN, N, m, deg; the CSV columns are a
//! contract (docs/validation.md lists them).

use super::Outcome;
use anyhow::{Context, Result, bail};
use clap::{Args, ValueEnum};
use derail_report::climb_plot::{ClimbCurve, Fig2Data, write_fig2_plot, write_fig3_plot};
use derail_sim::quasistatic::{
    ClimbConfig, ClimbModel, ClimbPoint, ContactState, CreepModel, PointStatus, SweepOptions,
    WheelPreset,
};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

#[derive(Args)]
pub struct ClimbLimitArgs {
    // Boxed: the options are large beside the other subcommands' arguments.
    #[command(flatten)]
    options: Box<Options>,
}

#[derive(Args)]
struct Options {
    /// Wheel preset: shinkansen-70 (70 deg flange, 1/40 tread) or
    /// conventional-60 (60 deg flange, 1/20 tread)
    #[arg(long, value_name = "PRESET")]
    wheel: String,
    /// Angles of attack (mrad, + heads the flanging left wheel toward its
    /// rail): FROM:TO:STEP or a comma list
    #[arg(long, value_name = "SPEC", allow_hyphen_values = true)]
    aoa: String,
    /// Lateral forces Fy at the mass centre (kN, + toward the flanging
    /// wheel), wheelset analysis; default 0
    #[arg(long, value_name = "SPEC", allow_hyphen_values = true)]
    fy: Option<String>,
    /// Imposed X/Q of the flange contact: runs the single-contact analysis
    /// (paper Fig. 3) instead of the wheelset one
    #[arg(long, value_name = "SPEC", allow_hyphen_values = true)]
    xq: Option<String>,
    /// Flange flank angle (deg), overriding the preset
    #[arg(long, allow_hyphen_values = true, value_name = "DEG")]
    flange_angle: Option<f64>,
    /// Coefficient of friction (preset: 0.3)
    #[arg(long, allow_hyphen_values = true, value_name = "MU")]
    mu: Option<f64>,
    /// Tread conicity, e.g. 0.025 for 1/40, overriding the preset
    #[arg(long, allow_hyphen_values = true, value_name = "S")]
    tread_slope: Option<f64>,
    /// Wheel radius at the flange contact at zero angle of attack (m)
    #[arg(long, allow_hyphen_values = true, value_name = "M")]
    radius: Option<f64>,
    /// Vertical load at the mass centre, the axle load W (N, downward,
    /// given positive); Q0 = W/2
    #[arg(long, allow_hyphen_values = true, value_name = "N")]
    fz: Option<f64>,
    /// Flange normal force of the single-contact analysis (N; preset 30000)
    #[arg(long, allow_hyphen_values = true, value_name = "N")]
    normal_force: Option<f64>,
    /// Creep force law: FASTSIM, or Kalker's linear theory saturated by
    /// Polach's law
    #[arg(long, value_enum, default_value = "fastsim")]
    creep: CreepArg,
    /// Drop the spin creepage (to see its effect)
    #[arg(long)]
    no_spin: bool,
    /// Result CSV, one row per point
    #[arg(long, value_name = "FILE.csv")]
    out: PathBuf,
    /// SVG on the paper's axes (Fig. 2 or Fig. 3 style)
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
}

#[derive(Clone, Copy, ValueEnum)]
enum CreepArg {
    Fastsim,
    LinearSaturated,
}

pub fn run(args: ClimbLimitArgs) -> Result<Outcome> {
    let args = *args.options;
    let config = config(&args)?;
    let aoas = parse_spec("--aoa", &args.aoa, 1e-3)?;
    let model = ClimbModel::new(config).context("setting up the climb-limit model")?;
    let points = match &args.xq {
        Some(xq) => {
            if args.fy.is_some() {
                bail!(
                    "--fy belongs to the wheelset analysis; --xq selects the single-contact analysis (paper Fig. 3), which has no Fy"
                );
            }
            let xqs = parse_spec("--xq", xq, 1.0)?;
            model.single_contact_sweep(&aoas, &xqs, SweepOptions::default())
        }
        None => {
            let fys = parse_spec("--fy", args.fy.as_deref().unwrap_or("0"), 1e3)?;
            model.wheelset_sweep(&aoas, &fys, SweepOptions::default())
        }
    };
    write_atomically(&args.out, &csv(&points))?;
    if let Some(plot) = &args.plot {
        write_plot(plot, &model, &points, args.xq.is_some())?;
    }
    summarise(&args.out, &points);
    Ok(Outcome::Pass)
}

fn config(args: &Options) -> Result<ClimbConfig> {
    let preset = WheelPreset::from_name(&args.wheel).context("--wheel")?;
    let mut c = ClimbConfig::for_preset(preset);
    c.flange_angle = args.flange_angle.map(f64::to_radians).or(c.flange_angle);
    c.tread_slope = args.tread_slope.or(c.tread_slope);
    c.flange_contact_radius = args.radius.or(c.flange_contact_radius);
    c.friction = args.mu.unwrap_or(c.friction);
    c.axle_load = args.fz.unwrap_or(c.axle_load);
    c.flange_normal_force = args.normal_force.unwrap_or(c.flange_normal_force);
    c.spin = !args.no_spin;
    c.creep = match args.creep {
        CreepArg::Fastsim => CreepModel::DEFAULT_FASTSIM,
        CreepArg::LinearSaturated => CreepModel::LinearSaturated,
    };
    c.validate().context("climb-limit options")?;
    Ok(c)
}

/// `FROM:TO:STEP` (inclusive, STEP may be negative) or `A,B,C`, times `scale`.
fn parse_spec(flag: &str, text: &str, scale: f64) -> Result<Vec<f64>> {
    let num = |s: &str| -> Result<f64> {
        let v: f64 = s
            .trim()
            .parse()
            .with_context(|| format!("{flag} {text:?}: {s:?} is not a number"))?;
        if !v.is_finite() {
            bail!("{flag} {text:?}: {s:?} is not finite");
        }
        Ok(v)
    };
    let values = if text.contains(':') {
        let parts: Vec<&str> = text.split(':').collect();
        let [from, to, step] = parts.as_slice() else {
            bail!("{flag} {text:?}: expected FROM:TO:STEP or a comma list");
        };
        let (from, to, step) = (num(from)?, num(to)?, num(step)?);
        let n = (to - from) / step;
        if step == 0.0 || !(-1e-9..=100_000.0).contains(&n) {
            bail!(
                "{flag} {text:?}: STEP must be non-zero, point from FROM toward TO, and give at most 100000 points"
            );
        }
        let n = (n + 1e-9).floor() as usize;
        // Rounded to 1e-9 of the user's unit: 0.05 * 11 prints as 0.55.
        (0..=n)
            .map(|i| ((from + i as f64 * step) * 1e9).round() / 1e9)
            .collect()
    } else {
        text.split(',').map(num).collect::<Result<Vec<f64>>>()?
    };
    Ok(values.into_iter().map(|v| v * scale).collect())
}

const HEADER: &str = "aoa_mrad,fy_kN,xq,yq_limit,dq_q0_limit,status,xq_result,nadal,eq2,mx_kNm,\
roll_mrad,shift_mm,placement,\
flange_angle_deg,flange_radius_m,flange_lead_mm,flange_N_kN,flange_X_kN,flange_Y_kN,flange_Q_kN,\
flange_Fx_kN,flange_Fy_kN,flange_Mz_Nm,flange_xi,flange_eta,flange_spin_per_m,flange_a_mm,flange_b_mm,\
tread_angle_deg,tread_N_kN,tread_X_kN,tread_Y_kN,tread_Q_kN,\
tread_Fx_kN,tread_Fy_kN,tread_Mz_Nm,tread_xi,tread_eta,tread_spin_per_m,iterations,detail";

/// The CSV text: empty cells where a value does not exist.
fn csv(points: &[ClimbPoint]) -> String {
    let mut out = String::from(HEADER);
    out.push('\n');
    for p in points {
        let s = p.state.as_ref();
        let xq = p.xq_imposed.or(s.map(|s| s.xq));
        let mut cells: Vec<String> = vec![
            num(Some(p.aoa * 1e3)),
            num(p.lateral_force.map(|f| f / 1e3)),
            num(xq),
            num(s.map(|s| s.yq)),
            num(s.and_then(|s| s.dq_q0)),
            p.status.name().to_string(),
            num(s.map(|s| s.xq)),
            num(p.limits.nadal),
            num(p.limits.eq2),
            num(s.and_then(|s| s.roll_moment).map(|m| m / 1e3)),
            num(s.map(|s| s.pose.roll * 1e3)),
            num(s.map(|s| s.pose.y * 1e3)),
            s.map_or(String::new(), |s| format!("{:?}", s.placement)),
        ];
        cells.extend(contact_cells(s.map(|s| &s.flange), true));
        cells.extend(contact_cells(s.and_then(|s| s.tread.as_ref()), false));
        cells.push(p.iterations.to_string());
        cells.push(quoted(p.detail.as_deref().unwrap_or("")));
        let _ = writeln!(out, "{}", cells.join(","));
    }
    out
}

fn contact_cells(c: Option<&ContactState>, flange: bool) -> Vec<String> {
    let f = |g: fn(&ContactState) -> f64| num(c.map(g));
    let mut cells = vec![f(|c| c.contact_angle.to_degrees())];
    if flange {
        cells.extend([f(|c| c.rolling_radius), f(|c| c.lead * 1e3)]);
    }
    cells.extend([
        f(|c| c.normal_force / 1e3),
        f(|c| c.x / 1e3),
        f(|c| c.y / 1e3),
        f(|c| c.q / 1e3),
        f(|c| c.creep_forces.fx / 1e3),
        f(|c| c.creep_forces.fy / 1e3),
        num(c.and_then(|c| c.creep_forces.mz)),
        f(|c| c.creepages.xi),
        f(|c| c.creepages.eta),
        f(|c| c.creepages.phi),
    ]);
    if flange {
        cells.extend([f(|c| c.semi_axes[0] * 1e3), f(|c| c.semi_axes[1] * 1e3)]);
    }
    cells
}

fn num(v: Option<f64>) -> String {
    v.filter(|v| v.is_finite())
        .map_or(String::new(), |v| format!("{v}"))
}

fn quoted(text: &str) -> String {
    if text.contains([',', '"', '\n']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// Writes to a temporary name beside `path`, then renames: a half-written
/// file never looks like a result, and a failed write leaves no temporary.
fn write_atomically(path: &Path, text: &str) -> Result<()> {
    crate::output::atomic::write(path, text.as_bytes())
}

fn write_plot(path: &Path, model: &ClimbModel, points: &[ClimbPoint], fig3: bool) -> Result<()> {
    let c = model.config();
    let title = format!(
        "{}: flange {:.0} deg, mu = {}, {}{}",
        c.wheel.name(),
        model.flank().angle.to_degrees(),
        c.friction,
        c.creep.name(),
        if c.spin { "" } else { ", no spin" }
    );
    let curve = |label: String,
                 pts: &[&ClimbPoint],
                 x: fn(&ClimbPoint) -> f64,
                 y: &dyn Fn(&ClimbPoint) -> Option<f64>| {
        ClimbCurve {
            label,
            points: pts.iter().map(|p| (x(p), y(p))).collect(),
        }
    };
    // Fig. 3 draws a saturated point at its imposed X/Q (the limit stays
    // that of the largest X/Q transmitted); Fig. 2 leaves a saturated Fy
    // out: its state belongs to the largest Fy the state holds, not to the
    // curve's.
    let state = |p: &ClimbPoint| {
        let drawn =
            p.status == PointStatus::Converged || (fig3 && p.status == PointStatus::Saturated);
        p.state.filter(|_| drawn)
    };
    let groups = group(points, |p| {
        if fig3 {
            p.aoa
        } else {
            p.lateral_force.unwrap_or(0.0)
        }
    });
    // Nadal's value at each x, from the first point there with a state.
    let nadal = |x: fn(&ClimbPoint) -> f64| {
        let mut pts: Vec<(f64, Option<f64>)> = Vec::new();
        for p in points {
            if let Some(v) = p.limits.nadal.filter(|_| !pts.iter().any(|q| q.0 == x(p))) {
                pts.push((x(p), Some(v)));
            }
        }
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        ClimbCurve {
            label: "Nadal".into(),
            points: pts,
        }
    };
    if fig3 {
        let x = |p: &ClimbPoint| p.xq_imposed.unwrap_or(f64::NAN);
        let curves: Vec<ClimbCurve> = groups
            .iter()
            .map(|(aoa, g)| {
                curve(format!("psi = {:.0} mrad", aoa * 1e3), g, x, &|p| {
                    state(p).map(|s| s.yq)
                })
            })
            .collect();
        write_fig3_plot(path, &title, &curves, &nadal(x))?;
    } else {
        let x = |p: &ClimbPoint| p.aoa * 1e3;
        let per_fy = |y: &dyn Fn(&ClimbPoint) -> Option<f64>, what: &str| -> Vec<ClimbCurve> {
            groups
                .iter()
                .map(|(fy, g)| curve(format!("{what}Fy = {:.0} kN", fy / 1e3), g, x, y))
                .collect()
        };
        let data = Fig2Data {
            yq: per_fy(&|p| state(p).map(|s| s.yq), ""),
            nadal: nadal(x),
            dq_q0_percent: per_fy(&|p| state(p).and_then(|s| s.dq_q0).map(|v| 100.0 * v), ""),
            eq2_percent: per_fy(&|p| p.limits.eq2.map(|v| 100.0 * v), "eq. (2), "),
        };
        write_fig2_plot(path, &title, &data)?;
    }
    Ok(())
}

/// Points grouped by `key` in order of first appearance.
fn group(points: &[ClimbPoint], key: impl Fn(&ClimbPoint) -> f64) -> Vec<(f64, Vec<&ClimbPoint>)> {
    let mut out: Vec<(f64, Vec<&ClimbPoint>)> = Vec::new();
    for p in points {
        let k = key(p);
        match out.iter_mut().find(|(g, _)| *g == k) {
            Some((_, v)) => v.push(p),
            None => out.push((k, vec![p])),
        }
    }
    out
}

fn summarise(out: &Path, points: &[ClimbPoint]) {
    let count = |s: PointStatus| points.iter().filter(|p| p.status == s).count();
    println!(
        "wrote {} points to {}: {} converged, {} saturated, {} without flange contact",
        points.len(),
        out.display(),
        count(PointStatus::Converged),
        count(PointStatus::Saturated),
        count(PointStatus::NoFlangeContact)
    );
    let failed = count(PointStatus::NotConverged) + count(PointStatus::GeometryFailed);
    if failed > 0 {
        eprintln!(
            "warning: {failed} points have no result (status not_converged or geometry_failed in the CSV, reason in its detail column)"
        );
    }
}
