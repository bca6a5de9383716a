//! `derail contact ...`: Hertz, creep forces and contact geometry for
//! engineers and scripts (issue #3). Units at the command line are the
//! issue's: Hertz and creep in SI (m, N, Pa), geometry in mm; JSON and CSV
//! field names are contracts.

mod geometry;

use super::Outcome;
use anyhow::{Context, Result};
use clap::{Args, Subcommand, ValueEnum};
use derail_contact::creep::{Fastsim, Linear, Polach};
use derail_contact::{
    ContactPatch, CreepLaw, CreepMethod, Creepages, Elastic, HertzContact, RelativeCurvature,
    TractionBound,
};
use serde_json::json;

#[derive(Args)]
pub struct ContactArgs {
    #[command(subcommand)]
    command: ContactCommand,
}

#[derive(Subcommand)]
enum ContactCommand {
    /// Hertz contact: semi-axes, peak pressure and approach from radii and load
    Hertz(Box<HertzArgs>),
    /// Creep forces of one elliptic patch (linear theory, FASTSIM or Polach)
    Creep(Box<CreepArgs>),
    /// Contact points of a wheelset on two rails over a range of lateral shifts
    Geometry(Box<geometry::GeometryArgs>),
}

/// Elastic constants shared by the commands.
#[derive(Args)]
struct MaterialArgs {
    /// Shear modulus G (Pa)
    #[arg(long = "g", default_value_t = 82.0e9, value_name = "PA")]
    shear_modulus: f64,
    /// Poisson's ratio
    #[arg(long = "nu", default_value_t = 0.28, value_name = "NU")]
    poisson: f64,
}

impl MaterialArgs {
    fn material(&self) -> Result<Elastic> {
        Ok(Elastic::new(self.shear_modulus, self.poisson)?)
    }
}

#[derive(Args)]
struct HertzArgs {
    /// Wheel rolling radius (m)
    #[arg(long, value_name = "M")]
    wheel_radius: f64,
    /// Wheel transverse (profile) radius (m); negative = concave, `inf` = straight
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    wheel_transverse_radius: f64,
    /// Rail transverse (profile) radius (m); negative = concave, `inf` = straight
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    rail_transverse_radius: f64,
    /// Normal force (N)
    #[arg(long = "fn", value_name = "N")]
    normal_force: f64,
    #[command(flatten)]
    material: MaterialArgs,
    /// Print JSON (a, b, p0, approach in SI units)
    #[arg(long)]
    json: bool,
}

#[derive(Clone, Copy, ValueEnum)]
enum Method {
    Linear,
    Fastsim,
    Polach,
}

#[derive(Clone, Copy, ValueEnum)]
enum Bound {
    Elliptic,
    Parabolic,
}

#[derive(Args)]
struct CreepArgs {
    /// Semi-axis along the rolling direction (m)
    #[arg(long = "a", value_name = "M")]
    a: f64,
    /// Lateral semi-axis (m)
    #[arg(long = "b", value_name = "M")]
    b: f64,
    /// Normal force (N)
    #[arg(long = "fn", value_name = "N")]
    normal_force: f64,
    #[command(flatten)]
    material: MaterialArgs,
    /// Coefficient of friction
    #[arg(long, default_value_t = 0.3, value_name = "MU")]
    mu: f64,
    /// Longitudinal creepage
    #[arg(
        long,
        default_value_t = 0.0,
        value_name = "X",
        allow_hyphen_values = true
    )]
    xi: f64,
    /// Lateral creepage
    #[arg(
        long,
        default_value_t = 0.0,
        value_name = "E",
        allow_hyphen_values = true
    )]
    eta: f64,
    /// Spin creepage (1/m)
    #[arg(
        long,
        default_value_t = 0.0,
        value_name = "PER_M",
        allow_hyphen_values = true
    )]
    phi: f64,
    /// FASTSIM grid: N x N elements over the ellipse's bounding box (1 to 1000)
    #[arg(long, default_value_t = 20, value_name = "N")]
    grid: usize,
    /// FASTSIM traction bound
    #[arg(long, value_enum, default_value = "elliptic")]
    bound: Bound,
    /// Creep law
    #[arg(long, value_enum, default_value = "fastsim")]
    method: Method,
    /// Print JSON (fx, fy in N, mz in N m; forces on the wheel, contact frame)
    #[arg(long)]
    json: bool,
}

pub fn run(args: ContactArgs) -> Result<Outcome> {
    match args.command {
        ContactCommand::Hertz(a) => hertz(&a),
        ContactCommand::Creep(a) => creep(&a),
        ContactCommand::Geometry(a) => geometry::geometry(&a),
    }
    .map(|()| Outcome::Pass)
}

fn hertz(args: &HertzArgs) -> Result<()> {
    let material = args.material.material()?;
    let curvature = RelativeCurvature::from_radii(
        args.wheel_radius,
        args.wheel_transverse_radius,
        args.rail_transverse_radius,
    );
    let patch = HertzContact::new(curvature, &material)
        .context("Hertz contact from --wheel-radius, --wheel-transverse-radius, --rail-transverse-radius")?
        .patch(args.normal_force)
        .context("--fn")?;
    if args.json {
        let v = json!({
            "a": patch.a, "b": patch.b, "p0": patch.p0, "approach": patch.approach,
            "fn": patch.normal_force, "curvature_a": curvature.a, "curvature_b": curvature.b,
            "units": {"a": "m", "b": "m", "p0": "Pa", "approach": "m", "fn": "N", "curvature_a": "1/m", "curvature_b": "1/m"},
        });
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        println!("semi-axis a (rolling) {:.4} mm", patch.a * 1e3);
        println!("semi-axis b (lateral) {:.4} mm", patch.b * 1e3);
        println!("peak pressure p0      {:.1} MPa", patch.p0 * 1e-6);
        println!("approach              {:.4} mm", patch.approach * 1e3);
    }
    Ok(())
}

fn creep(args: &CreepArgs) -> Result<()> {
    let material = args.material.material()?;
    let patch = ContactPatch::new(args.a, args.b, args.normal_force, args.mu, material)?;
    let creep = Creepages::new(args.xi, args.eta, args.phi)?;
    let bound = match args.bound {
        Bound::Elliptic => TractionBound::Elliptic,
        Bound::Parabolic => TractionBound::Parabolic,
    };
    let (law, name) = match args.method {
        Method::Linear => (CreepMethod::Linear(Linear), "linear"),
        Method::Fastsim => (
            CreepMethod::Fastsim(Fastsim::new(args.grid, args.grid, bound).context("--grid")?),
            "fastsim",
        ),
        Method::Polach => (CreepMethod::Polach(Polach), "polach"),
    };
    let f = law.forces(&patch, &creep);
    if args.json {
        let v = json!({
            "method": name, "fx": f.fx, "fy": f.fy, "mz": f.mz,
            "fx_over_mu_fn": f.fx / patch.traction_limit(), "fy_over_mu_fn": f.fy / patch.traction_limit(),
            "units": {"fx": "N", "fy": "N", "mz": "N m"},
            "convention": "forces on the wheel in the contact frame (x rolling direction, y lateral, z normal)",
        });
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        println!("method {name}");
        println!(
            "Fx {:.2} N ({:.4} mu N)",
            f.fx,
            f.fx / patch.traction_limit()
        );
        println!(
            "Fy {:.2} N ({:.4} mu N)",
            f.fy,
            f.fy / patch.traction_limit()
        );
        match f.mz {
            Some(mz) => println!("Mz {mz:.4} N m"),
            None => println!("Mz not modelled by {name}"),
        }
    }
    Ok(())
}
