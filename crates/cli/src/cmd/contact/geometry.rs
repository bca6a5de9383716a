//! `derail contact geometry`: the contact points of a wheelset on two rails
//! over a range of lateral shifts, rigid or elastic (issue #3), one row per
//! contact patch. A shift whose pose cannot be solved, or a wheel without a
//! contact, is a row with its status and reason; the table goes on
//! (issue #11, section 7). CSV columns are a contract.

use anyhow::{Context, Result, bail};
use clap::Args;
use derail_contact::geometry::{
    ContactPoint, Side, TrackLayout, WheelsetGeometry, WheelsetLayout, WheelsetPose,
};
use derail_contact::profile::presets::{PRESET_NAMES, preset};
use derail_contact::profile::{Profile, ProfileKind, read_profile};
use derail_contact::{Elastic, HertzPatch, PatchModel};
use std::path::{Path, PathBuf};

#[derive(Args)]
pub struct GeometryArgs {
    /// Wheel profile: a file (.prw SIMPACK, else two columns y z in mm) or a preset
    #[arg(long, value_name = "FILE")]
    wheel: String,
    /// Rail profile: a file (.prr SIMPACK, else two columns y z in mm) or a preset
    #[arg(long, value_name = "FILE")]
    rail: String,
    /// Lateral shifts FROM:TO:STEP in mm (+ = toward the left rail)
    #[arg(long, value_name = "FROM:TO:STEP", allow_hyphen_values = true)]
    y: String,
    /// Yaw per mm of lateral shift (rad/mm; yaw = this * y)
    #[arg(
        long,
        default_value_t = 0.0,
        value_name = "RAD",
        allow_hyphen_values = true
    )]
    yaw_per_mm: f64,
    /// Track gauge (mm) [default 1435, or the preset's]
    #[arg(long, value_name = "MM")]
    gauge: Option<f64>,
    /// Depth of the gauge point below the rail top (mm) [default 14]
    #[arg(long, value_name = "MM")]
    gauge_height: Option<f64>,
    /// Flange back distance (mm) [default 1360, or the preset's]
    #[arg(long, value_name = "MM")]
    flange_back: Option<f64>,
    /// Rolling radius at the wheel profile origin (mm) [default 460, or the preset's]
    #[arg(long, value_name = "MM")]
    nominal_radius: Option<f64>,
    /// Rail inclination applied to the rail profile (rad) [default 0, or the preset's]
    #[arg(long, value_name = "RAD", allow_hyphen_values = true)]
    rail_cant: Option<f64>,
    /// Vertical load per wheel (N): solve the elastic pose (Hertz, or the
    /// equivalent ellipse of a conformal patch) instead of rigid contact
    #[arg(long, value_name = "N")]
    load: Option<f64>,
    /// Print CSV, one row per contact patch (or per shift or wheel without
    /// one: see the status column)
    #[arg(long)]
    csv: bool,
    /// Also draw the contact points on both profiles (SVG)
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
}

/// Parses `FROM:TO:STEP` (mm) into shifts in metres.
fn parse_range(text: &str) -> Result<Vec<f64>> {
    let parts: Vec<&str> = text.split(':').collect();
    let [from, to, step] = parts.as_slice() else {
        bail!("--y {text:?}: expected FROM:TO:STEP in mm, e.g. 0:10:1");
    };
    let num = |s: &str, what: &str| {
        s.trim()
            .parse::<f64>()
            .with_context(|| format!("--y {text:?}: {what} {s:?} is not a number"))
    };
    let (from, to, step) = (num(from, "FROM")?, num(to, "TO")?, num(step, "STEP")?);
    if !(step > 0.0 && step.is_finite() && from.is_finite() && to.is_finite()) {
        bail!("--y {text:?}: STEP must be > 0 and all values finite");
    }
    let n = ((to - from) / step + 1e-9).floor();
    if !(0.0..=100_000.0).contains(&n) {
        bail!("--y {text:?}: needs FROM <= TO and at most 100000 steps");
    }
    Ok((0..=n as usize)
        .map(|i| (from + i as f64 * step) * 1e-3)
        .collect())
}

/// A profile from a preset name or a file.
fn load_profile(
    spec: &str,
    kind: ProfileKind,
) -> Result<(
    Profile,
    Option<derail_contact::profile::presets::PresetPair>,
)> {
    let preset_name = match (spec, kind) {
        ("jis60", ProfileKind::Rail) => Some("shinkansen-70"),
        ("jis50n", ProfileKind::Rail) => Some("conventional-60"),
        (s, _) if PRESET_NAMES.contains(&s) => Some(s),
        _ => None,
    };
    if let Some(name) = preset_name {
        let p = preset(name)?;
        let profile = if kind == ProfileKind::Wheel {
            p.wheel.clone()
        } else {
            p.rail.clone()
        };
        return Ok((profile, Some(p)));
    }
    let path = Path::new(spec);
    if !path.is_file() {
        bail!(
            "profile {spec:?} is neither a file nor a preset ({}, jis60, jis50n)",
            PRESET_NAMES.join(", ")
        );
    }
    Ok((read_profile(path, kind)?, None))
}

pub(super) fn geometry(args: &GeometryArgs) -> Result<()> {
    let (wheel, wheel_preset) = load_profile(&args.wheel, ProfileKind::Wheel).context("--wheel")?;
    let (rail, rail_preset) = load_profile(&args.rail, ProfileKind::Rail).context("--rail")?;
    let preset = wheel_preset.or(rail_preset);
    let pick = |given: Option<f64>, from_preset: Option<f64>, default: f64| {
        given.map(|v| v * 1e-3).or(from_preset).unwrap_or(default)
    };
    let track = TrackLayout {
        gauge: pick(args.gauge, preset.as_ref().map(|p| p.gauge), 1.435),
        gauge_height: pick(
            args.gauge_height,
            preset.as_ref().map(|p| p.gauge_height),
            0.014,
        ),
        rail_cant: args
            .rail_cant
            .or(preset.as_ref().map(|p| p.rail_cant))
            .unwrap_or(0.0),
    };
    let layout = WheelsetLayout {
        flange_back: pick(
            args.flange_back,
            preset.as_ref().map(|p| p.flange_back),
            1.360,
        ),
        nominal_radius: pick(
            args.nominal_radius,
            preset.as_ref().map(|p| p.nominal_radius),
            0.460,
        ),
        datum_from_back: 0.070,
    };
    let geo = WheelsetGeometry::new(wheel, rail, track, layout)?;
    let rows: Vec<Row> = parse_range(&args.y)?
        .into_iter()
        .flat_map(|y| shift_rows(&geo, y, args.yaw_per_mm * y * 1e3, args.load))
        .collect();
    if args.csv {
        print_csv(&rows);
    } else {
        print_table(&rows);
    }
    if let Some(path) = &args.plot {
        plot(path, &geo, &rows)?;
    }
    let failed = rows.iter().filter(|r| r.status != RowStatus::Ok).count();
    if failed > 0 {
        eprintln!(
            "warning: {failed} of {} rows have no contact result (status pose_failed, no_contact or patch_failed, reason in the detail column)",
            rows.len()
        );
    }
    Ok(())
}

/// One row of the table: a contact patch, or why a shift or wheel has none.
struct Row {
    y: f64,
    yaw: f64,
    pose: Option<WheelsetPose>,
    side: Option<Side>,
    contact: Option<ContactPoint>,
    /// With `--load`: normal force (N), the patch model and its ellipse.
    loaded: Option<(f64, PatchModel, HertzPatch)>,
    status: RowStatus,
    detail: String,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum RowStatus {
    Ok,
    /// The pose could not be solved at this shift (no rows of contacts).
    PoseFailed,
    /// The wheel touches nothing at the pose.
    NoContact,
    /// The contact has no normal contact law (conformal without a region).
    PatchFailed,
}

impl RowStatus {
    fn name(self) -> &'static str {
        match self {
            RowStatus::Ok => "ok",
            RowStatus::PoseFailed => "pose_failed",
            RowStatus::NoContact => "no_contact",
            RowStatus::PatchFailed => "patch_failed",
        }
    }
}

/// The rows of one shift `y` (m) at `yaw` (rad): its pose (rigid, or
/// elastic under `load` N per wheel) and each wheel's contacts. A pose that
/// cannot be solved is one row saying why; the table goes on.
fn shift_rows(geo: &WheelsetGeometry, y: f64, yaw: f64, load: Option<f64>) -> Vec<Row> {
    let material = Elastic::STEEL;
    let row = |pose, side, status, detail: String| Row {
        y,
        yaw,
        pose,
        side,
        contact: None,
        loaded: None,
        status,
        detail,
    };
    let pose = match load {
        Some(q) => geo.loaded_pose(y, yaw, q, &material),
        None => geo.rigid_pose(y, yaw),
    };
    let pose = match pose {
        Ok(p) => p,
        Err(e) => return vec![row(None, None, RowStatus::PoseFailed, e.to_string())],
    };
    let touching = if load.is_some() { 0.0 } else { 1e-7 };
    let mut out = Vec::new();
    for side in Side::BOTH {
        let contacts = geo.side_contacts(side, &pose, touching);
        if contacts.is_empty() {
            let why = "no contact candidate within reach of the rail at this pose".to_string();
            out.push(row(Some(pose), Some(side), RowStatus::NoContact, why));
        }
        for c in contacts {
            let mut r = row(Some(pose), Some(side), RowStatus::Ok, String::new());
            r.contact = Some(c);
            if load.is_some() {
                let law = c.normal_contact(&material);
                let patch = law.and_then(|l| {
                    let n = l.normal_force(c.penetration());
                    Ok((n, l.model, l.patch(n)?))
                });
                match patch {
                    Ok(p) => r.loaded = Some(p),
                    Err(e) => (r.status, r.detail) = (RowStatus::PatchFailed, e.to_string()),
                }
            }
            out.push(r);
        }
    }
    out
}

const CSV_HEADER: &str = "side,y_mm,rail_y_mm,wheel_y_mm,contact_angle_deg,rolling_radius_mm,z_mm,roll_rad,yaw_rad,rail_z_mm,wheel_z_mm,lateral_arm_mm,lead_angle_rad,separation_mm,wheel_curvature_x_per_m,wheel_curvature_y_per_m,rail_curvature_y_per_m,normal_force_N,a_mm,b_mm,patch_model,status,detail";

fn print_csv(rows: &[Row]) {
    println!("{CSV_HEADER}");
    for r in rows {
        let f =
            |v: Option<f64>, digits: usize| v.map_or(String::new(), |v| format!("{v:.digits$}"));
        let e = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v:.6e}"));
        let (c, p, l) = (r.contact.as_ref(), r.pose.as_ref(), r.loaded.as_ref());
        let cells = [
            r.side.map_or("", Side::name).to_string(),
            format!("{:.4}", r.y * 1e3),
            f(c.map(|c| c.rail_y * 1e3), 4),
            f(c.map(|c| c.wheel_y * 1e3), 4),
            f(c.map(|c| c.contact_angle.to_degrees()), 4),
            f(c.map(|c| c.rolling_radius * 1e3), 4),
            f(p.map(|p| p.z * 1e3), 5),
            e(p.map(|p| p.roll)),
            format!("{:.6e}", r.yaw),
            f(c.map(|c| c.rail_z * 1e3), 4),
            f(c.map(|c| c.wheel_z * 1e3), 4),
            f(c.map(|c| c.lateral_arm * 1e3), 4),
            e(c.map(|c| c.lead_angle)),
            f(c.map(|c| c.separation * 1e3), 6),
            f(c.map(|c| c.wheel_curvature_x), 4),
            f(c.map(|c| c.wheel_curvature_y), 4),
            f(c.map(|c| c.rail_curvature_y), 4),
            f(l.map(|l| l.0), 1),
            f(l.map(|l| l.2.a * 1e3), 4),
            f(l.map(|l| l.2.b * 1e3), 4),
            l.map_or("", |l| l.1.name()).to_string(),
            r.status.name().to_string(),
            csv_text(&r.detail),
        ];
        println!("{}", cells.join(","));
    }
}

fn csv_text(text: &str) -> String {
    if text.contains([',', '"', '\n']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

fn print_table(rows: &[Row]) {
    println!(
        "{:>6} {:>9} {:>10} {:>10} {:>9} {:>11} {:>10} {:>18}",
        "side", "y mm", "rail y mm", "wheel y mm", "angle deg", "radius mm", "lead mrad", "patch"
    );
    for r in rows {
        let side = r.side.map_or("", Side::name);
        let Some(c) = r.contact else {
            println!(
                "{side:>6} {:>9.3} {}: {}",
                r.y * 1e3,
                r.status.name(),
                r.detail
            );
            continue;
        };
        let patch = match (&r.loaded, r.status) {
            (Some(l), _) => l.1.name(),
            (None, RowStatus::PatchFailed) => "patch_failed",
            (None, _) => "",
        };
        println!(
            "{side:>6} {:>9.3} {:>10.3} {:>10.3} {:>9.3} {:>11.3} {:>10.3} {patch:>18}",
            r.y * 1e3,
            c.rail_y * 1e3,
            c.wheel_y * 1e3,
            c.contact_angle.to_degrees(),
            c.rolling_radius * 1e3,
            c.lead_angle * 1e3
        );
    }
}

fn plot(path: &Path, geo: &WheelsetGeometry, rows: &[Row]) -> Result<()> {
    let mm = |v: Vec<(f64, f64)>| {
        v.into_iter()
            .map(|(y, z)| (y * 1e3, z * 1e3))
            .collect::<Vec<_>>()
    };
    let marks: Vec<derail_report::ContactMark> = rows
        .iter()
        .filter_map(|r| {
            let c = r.contact?;
            Some(derail_report::ContactMark {
                shift_mm: r.y * 1e3,
                side: r.side?.name().into(),
                rail_mm: (c.rail_y * 1e3, c.rail_z * 1e3),
                wheel_mm: (c.wheel_y * 1e3, c.wheel_z * 1e3),
            })
        })
        .collect();
    let title = format!(
        "contact points: {} on {}",
        geo.wheel().name,
        geo.rail().name
    );
    derail_report::write_contact_plot(
        path,
        &title,
        &mm(geo.rail().sampled(2e-4)),
        &mm(geo.wheel().sampled(2e-4)),
        &marks,
    )
    .with_context(|| format!("--plot {}", path.display()))?;
    Ok(())
}
