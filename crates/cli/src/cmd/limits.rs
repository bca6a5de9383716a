//! `derail limits`: the theoretical limits of the paper's section 2.
//!
//! Angles are given in degrees at the command line and converted to radians
//! here; forces in newtons. The value is printed alone on stdout (or as JSON
//! with `--json`) so scripts can use it.

use super::Outcome;
use anyhow::{Context, Result, bail};
use derail_criteria::{FlangeClimbCase, nadal, weinstock, wheel_load_reduction_limit};

#[derive(clap::Args)]
pub struct LimitsArgs {
    #[command(subcommand)]
    limit: Limit,
}

#[derive(clap::Subcommand)]
enum Limit {
    /// Nadal's single-wheel Y/Q limit, paper eq. (1): (tan a - mu) / (1 + mu tan a)
    Nadal(AngleMu),
    /// Weinstock's axle-sum limit, paper eq. (3): Nadal + mu
    Weinstock(AngleMu),
    /// Limit of the wheel load reduction ratio dQ/Q0, paper eq. (2) (Kunieda's formula when Fy = 0)
    Dq(DqArgs),
}

#[derive(clap::Args)]
struct AngleMu {
    /// Flange contact angle [deg] (above 0, below 90)
    #[arg(long, value_name = "DEG", value_parser = crate::numbers::parse_flange_angle)]
    flange_angle: f64,
    /// Friction coefficient at the flange contact (0 to 2)
    #[arg(long, value_name = "MU", value_parser = crate::numbers::parse_friction)]
    mu: f64,
    /// Print a JSON object instead of the bare value
    #[arg(long)]
    json: bool,
}

#[derive(clap::Args)]
struct DqArgs {
    /// Flange contact angle of the climbing wheel [deg] (above 0, below 90)
    #[arg(long, value_name = "DEG", value_parser = crate::numbers::parse_flange_angle)]
    flange_angle: f64,
    /// Tread slope of the other wheel, tan a_R: a number (0.05) or a ratio (1/20)
    #[arg(long, value_name = "S", value_parser = parse_slope)]
    tread_slope: f64,
    /// Friction coefficient of both contacts (overridden by --mu-left / --mu-right)
    #[arg(
        long,
        value_name = "MU",
        required_unless_present_all = ["mu_left", "mu_right"],
        value_parser = crate::numbers::parse_friction
    )]
    mu: Option<f64>,
    /// Friction coefficient at the climbing (left) wheel's flange, mu_L
    #[arg(long, value_name = "MU", value_parser = crate::numbers::parse_friction)]
    mu_left: Option<f64>,
    /// Friction coefficient at the other (right) wheel's tread, mu_R
    #[arg(long, value_name = "MU", value_parser = crate::numbers::parse_friction)]
    mu_right: Option<f64>,
    /// Lateral force at the axle mass centre [N], positive toward the climbing wheel
    #[arg(
        long,
        value_name = "N",
        default_value_t = 0.0,
        allow_negative_numbers = true
    )]
    fy: f64,
    /// Axle load W [N] (twice the static wheel load Q0); needed when Fy != 0
    #[arg(long, value_name = "N")]
    axle_load: Option<f64>,
    /// Print a JSON object instead of the bare value
    #[arg(long)]
    json: bool,
}

fn parse_slope(s: &str) -> Result<f64, String> {
    let value = match s.split_once('/') {
        Some((num, den)) => {
            let num: f64 = num
                .trim()
                .parse()
                .map_err(|_| format!("`{s}` is not a ratio like 1/20"))?;
            let den: f64 = den
                .trim()
                .parse()
                .map_err(|_| format!("`{s}` is not a ratio like 1/20"))?;
            num / den
        }
        None => s
            .trim()
            .parse()
            .map_err(|_| format!("`{s}` is not a number"))?,
    };
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(format!(
            "tread slope `{s}` must be a positive, finite number"
        ))
    }
}

pub fn run(args: LimitsArgs) -> Result<Outcome> {
    match args.limit {
        Limit::Nadal(a) => {
            let v = nadal(a.flange_angle.to_radians(), a.mu)?;
            print_value(
                "nadal",
                v,
                a.json,
                &[("flange_angle_deg", a.flange_angle), ("mu", a.mu)],
            );
        }
        Limit::Weinstock(a) => {
            let v = weinstock(a.flange_angle.to_radians(), a.mu)?;
            print_value(
                "weinstock",
                v,
                a.json,
                &[("flange_angle_deg", a.flange_angle), ("mu", a.mu)],
            );
        }
        Limit::Dq(d) => run_dq(d)?,
    }
    Ok(Outcome::Pass)
}

fn run_dq(d: DqArgs) -> Result<()> {
    let mu_l = d.mu_left.or(d.mu).context("give --mu or --mu-left")?;
    let mu_r = d.mu_right.or(d.mu).context("give --mu or --mu-right")?;
    let fy_over_w = match (d.fy, d.axle_load) {
        (0.0, _) => 0.0,
        (_, None) => bail!("--fy is not zero, so eq. (2) needs the axle load: give --axle-load N"),
        (_, Some(w)) if !(w.is_finite() && w > 0.0) => bail!("--axle-load {w} N must be positive"),
        (fy, Some(w)) => fy / w,
    };
    let case = FlangeClimbCase {
        flange_angle: d.flange_angle.to_radians(),
        mu_flange: mu_l,
        tread_angle: d.tread_slope.atan(),
        mu_tread: mu_r,
        fy_over_w,
    };
    let v = wheel_load_reduction_limit(&case)?;
    let inputs = [
        ("flange_angle_deg", d.flange_angle),
        ("tread_slope", d.tread_slope),
        ("mu_left", mu_l),
        ("mu_right", mu_r),
        ("fy_N", d.fy),
        ("axle_load_N", d.axle_load.unwrap_or(f64::NAN)),
    ];
    print_value("dq_q0", v, d.json, &inputs);
    Ok(())
}

fn print_value(name: &str, value: f64, json: bool, inputs: &[(&str, f64)]) {
    if json {
        let mut obj = serde_json::Map::new();
        obj.insert("limit".into(), name.into());
        obj.insert("value".into(), value.into());
        for (k, v) in inputs {
            // Absent optional inputs are null, not NaN.
            let v = if v.is_finite() {
                serde_json::Value::from(*v)
            } else {
                serde_json::Value::Null
            };
            obj.insert((*k).into(), v);
        }
        println!("{}", serde_json::Value::Object(obj));
    } else {
        println!("{value:.6}");
    }
}
