//! The quasi-static climb solver over its domain (issue #11, section 7):
//! flange angles 55-80 deg, friction 0.1-0.6, both wheel presets, angles of
//! attack from -20 to 40 mrad, Fy from 0 to 50 kN and imposed X/Q from -0.5
//! to 0.5. Every point converges or has a physical status; none fails
//! numerically (`not_converged`, `geometry_failed`, or a model that cannot
//! be set up). Each physical status is checked against what it claims:
//!
//! * `saturated` (wheelset): the right wheel carries no load, the flanging
//!   wheel the whole axle load; (single contact): the achieved X/Q is below
//!   the imposed one, the creep force at most mu N and X/Q within the bound
//!   `mu / (cos d - mu sin d)` that a creep force of mu N allows;
//! * `no_flange_contact` (single contact): a wedged flange, which needs
//!   `mu tan(delta) >= 1`; (wheelset): a reason is given.
//!
//! The coarse grid runs in the suite (a few seconds); the full grid (0.1 deg
//! steps, 3012 models) is `scripts/climb-domain-sweep`, which runs the
//! ignored test `full_grid` and prints the counts (`docs/validation.md`).

use derail_sim::quasistatic::{
    ClimbConfig, ClimbModel, ClimbPoint, PointStatus, SweepOptions, WheelPreset,
};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::time::Instant;

const AOAS_MRAD: [f64; 6] = [-20.0, -5.0, 0.0, 2.0, 10.0, 40.0];
const FYS_N: [f64; 3] = [0.0, 25e3, 50e3];
const XQS: [f64; 3] = [-0.5, 0.0, 0.5];

/// What one model of the grid gave: point statuses by analysis, or why the
/// model could not be set up, and every claim that did not hold.
#[derive(Default)]
struct Tally {
    counts: BTreeMap<(&'static str, &'static str), usize>,
    failures: Vec<String>,
}

impl Tally {
    fn merge(mut self, other: Tally) -> Tally {
        for (k, v) in other.counts {
            *self.counts.entry(k).or_default() += v;
        }
        self.failures.extend(other.failures);
        self
    }
}

fn sweep_model(preset: WheelPreset, flange_deg: f64, mu: f64) -> Tally {
    let mut tally = Tally::default();
    let tag = format!("{} {flange_deg:.1} deg, mu {mu}", preset.name());
    let mut config = ClimbConfig::for_preset(preset);
    config.flange_angle = Some(flange_deg.to_radians());
    config.friction = mu;
    let model = match ClimbModel::new(config) {
        Ok(m) => m,
        Err(e) => {
            *tally.counts.entry(("model", "setup_failed")).or_default() += 1;
            tally.failures.push(format!("{tag}: model: {e}"));
            return tally;
        }
    };
    let aoas: Vec<f64> = AOAS_MRAD.iter().map(|a| a * 1e-3).collect();
    let opt = SweepOptions {
        warm_start: true,
        parallel: false,
    };
    let w = model.config().axle_load;
    for p in model.wheelset_sweep(&aoas, &FYS_N, opt) {
        *tally
            .counts
            .entry(("wheelset", p.status.name()))
            .or_default() += 1;
        if let Err(why) = check_wheelset(&p, w) {
            tally.failures.push(format!("{tag}: {}: {why}", where_(&p)));
        }
    }
    for p in model.single_contact_sweep(&aoas, &XQS, opt) {
        *tally
            .counts
            .entry(("single_contact", p.status.name()))
            .or_default() += 1;
        if let Err(why) = check_single(&p, mu) {
            tally.failures.push(format!("{tag}: {}: {why}", where_(&p)));
        }
    }
    tally
}

fn where_(p: &ClimbPoint) -> String {
    format!(
        "aoa {:.0} mrad, Fy {:?} N, X/Q {:?} ({})",
        p.aoa * 1e3,
        p.lateral_force,
        p.xq_imposed,
        p.status.name()
    )
}

fn numerical(p: &ClimbPoint) -> Result<(), String> {
    match p.status {
        PointStatus::NotConverged | PointStatus::GeometryFailed => {
            Err(format!("numerical failure: {:?}", p.detail))
        }
        _ => Ok(()),
    }
}

fn check_wheelset(p: &ClimbPoint, axle_load: f64) -> Result<(), String> {
    numerical(p)?;
    match p.status {
        PointStatus::Converged => {
            let s = p.state.ok_or("converged without a state")?;
            let tread = s.tread.ok_or("no tread contact")?;
            let q = s.flange.q + tread.q;
            if (q / axle_load - 1.0).abs() > 1e-6 {
                return Err(format!("wheel loads {q} N do not carry W = {axle_load} N"));
            }
            Ok(())
        }
        PointStatus::Saturated => {
            let s = p.state.ok_or("saturated without a state")?;
            let tread = s.tread.ok_or("no tread contact")?;
            if tread.normal_force > 1e-4 * axle_load || (s.flange.q / axle_load - 1.0).abs() > 1e-4
            {
                return Err(format!(
                    "saturated, but the right tread carries {} N and the flange {} N of W = {axle_load} N",
                    tread.normal_force, s.flange.q
                ));
            }
            Ok(())
        }
        PointStatus::NoFlangeContact => match p.detail {
            Some(_) if p.state.is_none() => Ok(()),
            _ => Err("no flange contact without a reason, or with a state".into()),
        },
        _ => unreachable!("numerical statuses were refused above"),
    }
}

fn check_single(p: &ClimbPoint, mu: f64) -> Result<(), String> {
    numerical(p)?;
    let delta = |p: &ClimbPoint| p.state.map(|s| s.flange.contact_angle);
    match p.status {
        PointStatus::Converged => {
            let s = p.state.ok_or("converged without a state")?;
            let xq = p.xq_imposed.ok_or("no imposed X/Q")?;
            if (s.xq - xq).abs() > 1e-8 {
                return Err(format!("X/Q {} instead of the imposed {xq}", s.xq));
            }
            Ok(())
        }
        PointStatus::Saturated => {
            // Short of the imposed X/Q, with the creep force at most mu N
            // (FASTSIM's 200 x 20 grid sums the parabolic traction bound to
            // mu N within 0.03 %) and X/Q within its bound for a creep force
            // of mu N: X <= mu N, Q >= N (cos d - mu sin d).
            let s = p.state.ok_or("saturated without a state")?;
            let xq = p.xq_imposed.ok_or("no imposed X/Q")?.abs();
            let f = s.flange.creep_forces;
            let n = s.flange.normal_force;
            let (sd, cd) = delta(p).unwrap().sin_cos();
            let bound = mu / (cd - mu * sd);
            let traction = f.fx.hypot(f.fy) / (mu * n);
            let grid = 1.0 + 1e-3;
            if !(s.xq.abs() < xq && s.xq.abs() <= bound * grid && traction <= grid) {
                return Err(format!(
                    "saturated at X/Q {} for the imposed {xq} (bound {bound}), creep force {traction} mu N",
                    s.xq
                ));
            }
            Ok(())
        }
        PointStatus::NoFlangeContact => {
            // Wedged: needs mu tan(delta) >= 1 at the contact angle of the pose.
            let d = p.detail.as_deref().unwrap_or("");
            let tan = contact_tan(p, mu).ok_or("no Nadal value (no pose) at a wedged point")?;
            if !(d.contains("wedged") && mu * tan >= 0.999) {
                return Err(format!(
                    "wedged needs mu tan(delta) >= 1, the contact has {}: {d}",
                    mu * tan
                ));
            }
            Ok(())
        }
        _ => unreachable!("numerical statuses were refused above"),
    }
}

/// tan(delta) at the flange contact of a point without a state, from
/// Nadal's value at its pose: `L = (t - mu)/(1 + mu t)` gives
/// `t = (L + mu)/(1 - mu L)`.
fn contact_tan(p: &ClimbPoint, mu: f64) -> Option<f64> {
    let l = p.limits.nadal?;
    Some((l + mu) / (1.0 - mu * l))
}

fn run(angles: &[f64], mus: &[f64]) -> (Tally, f64) {
    let t = Instant::now();
    let jobs: Vec<(WheelPreset, f64, f64)> = WheelPreset::ALL
        .iter()
        .flat_map(|&p| {
            angles
                .iter()
                .flat_map(move |&a| mus.iter().map(move |&m| (p, a, m)))
        })
        .collect();
    let tally = jobs
        .par_iter()
        .map(|&(p, a, m)| sweep_model(p, a, m))
        .reduce(Tally::default, Tally::merge);
    (tally, t.elapsed().as_secs_f64())
}

fn report(tally: &Tally, seconds: f64) {
    let total: usize = tally.counts.values().sum();
    eprintln!("{total} results in {seconds:.1} s");
    for ((analysis, status), n) in &tally.counts {
        eprintln!("  {analysis:15} {status:18} {n:7}");
    }
    for f in tally.failures.iter().take(40) {
        eprintln!("FAILED {f}");
    }
}

/// The coarse grid of the suite: 6 flange angles (the 65 deg
/// among them), 3 friction coefficients, both presets.
#[test]
fn every_point_of_the_coarse_grid_converges_or_has_a_physical_status() {
    let angles = [55.0, 60.0, 65.0, 70.0, 75.0, 80.0];
    let (tally, seconds) = run(&angles, &[0.1, 0.4, 0.6]);
    report(&tally, seconds);
    assert!(
        tally.failures.is_empty(),
        "{} failures, first: {}",
        tally.failures.len(),
        tally.failures[0]
    );
    // The grid reaches every physical status, so the checks above ran.
    for key in [
        ("wheelset", "converged"),
        ("wheelset", "no_flange_contact"),
        ("wheelset", "saturated"),
        ("single_contact", "converged"),
        ("single_contact", "saturated"),
        ("single_contact", "no_flange_contact"),
    ] {
        assert!(
            tally.counts.get(&key).is_some_and(|&n| n > 0),
            "{key:?} never occurs"
        );
    }
}

/// Issue #11's report: `climb-limit --wheel conventional-60 --flange-angle
/// 65 --mu 0.4 --aoa 0,40 --fy 0` failed ("the pose did not converge in 40
/// iterations") while 64.9 and 65.1 deg worked: the contact point the pose
/// condition holds jumped by 5e-8 m whenever a search sample entered the
/// few-micrometre patch (fixed in the contact crate's `patch.rs`). Around it
/// in 0.01 deg steps every pose now converges, in few iterations.
#[test]
fn the_reported_flange_angle_and_its_neighbours_solve() {
    for i in -10..=10 {
        let flange_deg = 65.0 + 0.01 * i as f64;
        let mut config = ClimbConfig::for_preset(WheelPreset::Conventional60);
        config.flange_angle = Some(flange_deg.to_radians());
        config.friction = 0.4;
        let model = ClimbModel::new(config).unwrap_or_else(|e| panic!("{flange_deg}: {e}"));
        for aoa in [0.0, 0.04] {
            let geom = model
                .critical_geometry(aoa, None)
                .unwrap_or_else(|e| panic!("{flange_deg} deg: {e}"));
            assert!(
                geom.iterations <= 20,
                "{flange_deg} deg: {} iterations",
                geom.iterations
            );
            let (p, _) = model.solve_wheelset(&geom, 0.0, None);
            assert_eq!(
                p.status,
                PointStatus::Converged,
                "{flange_deg}: {:?}",
                p.detail
            );
        }
    }
}

/// The full grid: 55-80 deg in 0.1 deg steps, mu 0.1-0.6 in 0.1 steps
/// (`scripts/climb-domain-sweep`).
#[test]
#[ignore = "the full domain sweep, minutes: scripts/climb-domain-sweep"]
fn full_grid() {
    let angles: Vec<f64> = (0..=250).map(|i| 55.0 + 0.1 * i as f64).collect();
    let mus: Vec<f64> = (1..=6).map(|i| 0.1 * i as f64).collect();
    let (tally, seconds) = run(&angles, &mus);
    report(&tally, seconds);
    assert!(
        tally.failures.is_empty(),
        "{} failures",
        tally.failures.len()
    );
}

/// The full grid found imposed X/Q values reported saturated although the
/// contact transmits them: X/Q(xi) peaked just above the target between two
/// points of the creepage scan, whose values all lay below it. The root next
/// to the peak is now found; the X/Q is the imposed one.
#[test]
fn an_xq_reached_only_near_the_peak_converges() {
    for (preset, flange_deg, mu, aoa_mrad, xq) in [
        (WheelPreset::Shinkansen70, 65.0, 0.2, -5.0, 0.5),
        (WheelPreset::Conventional60, 77.2, 0.1, -20.0, 0.5),
        (WheelPreset::Conventional60, 64.9, 0.2, -5.0, -0.5),
    ] {
        let mut config = ClimbConfig::for_preset(preset);
        config.flange_angle = Some(f64::to_radians(flange_deg));
        config.friction = mu;
        let model = ClimbModel::new(config).unwrap();
        let geom = model.critical_geometry(aoa_mrad * 1e-3, None).unwrap();
        let p = model.solve_single_contact(&geom, xq);
        assert_eq!(
            p.status,
            PointStatus::Converged,
            "{flange_deg} deg: {:?}",
            p.detail
        );
        assert!((p.state.unwrap().xq - xq).abs() < 1e-8);
    }
}
