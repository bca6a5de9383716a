//! Wheel/rail contact forces of the dynamic model, from the contact
//! geometry held between lookups ([`super::held`]).
//!
//! # Forces (track axes, forces on the wheel)
//! Normal force from the contact crate's normal contact law (Hertz, or the
//! equivalent ellipse of a conformal patch, whose semi-axes then also feed
//! the creep law) at the interpenetration `-s`,
//! zero when `s >= 0` (no contact damping: a lifted wheel carries exactly
//! nothing, and the force returns continuously, as `d^1.5`, on landing).
//! Creepages from the rigid-body slip (contact crate,
//! `WheelsetGeometry::creepages`) with the rail's velocity at the contact,
//! in which the running surface's height rate `V dh/dx` (irregularity,
//! protuberance) counts as a rail velocity: a wheel that follows the
//! surface does not slip. Creep forces from the creep law in the contact
//! frame. Wrench on the wheel: `F = N n + Fx e_x + Fy y_c`,
//! `M = rho x F + Mz n` about the wheelset centre; the rail gets `-F`.
//! The surface slope along x (below 2e-2) is not tilted into the contact
//! frame: its longitudinal part of the normal force is neglected.

use super::excitation::RailSurface;
pub use super::held::ContactCache;
use super::held::Moved;
use super::lookup::ContactLookup;
use super::state::State;
use super::vector::{add, cross, scale};
use derail_contact::creep::Fastsim;
use derail_contact::geometry::{
    ContactPoint, Side, WheelsetGeometry, WheelsetMotion, WheelsetPose,
};
use derail_contact::{ContactPatch, CreepForces, CreepLaw, CreepMethod, Creepages, Elastic};

/// Everything the contact forces depend on besides the state.
pub(crate) struct ContactWorld<'a> {
    /// Where the candidates come from (the wheelset model: its table).
    pub lookup: &'a dyn ContactLookup,
    pub geometry: &'a WheelsetGeometry,
    pub law: &'a CreepMethod,
    /// Redistribute FASTSIM's elements to near-square cells per patch.
    pub shape_grid: bool,
    pub friction: f64,
    pub material: Elastic,
    pub surface: &'a RailSurface,
    pub speed: f64,
    pub yaw: f64,
    /// `yaw.sin_cos()`, computed once.
    pub yaw_sin_cos: (f64, f64),
    /// Yaw rate of the wheelset about the vertical (rad/s; 0 for the
    /// wheelset model's constant yaw).
    pub yaw_rate: f64,
    /// Contact angles at or above this are flange contacts (rad).
    pub flange_split: f64,
}

impl ContactWorld<'_> {
    /// The wheelset's longitudinal (roll) axis `Rz(psi) e_x`.
    pub(crate) fn roll_axis(&self) -> [f64; 3] {
        [self.yaw_sin_cos.1, self.yaw_sin_cos.0, 0.0]
    }
}

/// The wrench one wheel's contacts put on the wheelset, and their loads.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct WheelForces {
    /// Force on the wheel (N, track axes).
    pub force: [f64; 3],
    /// Moment about the wheelset centre (N m, track axes).
    pub moment: [f64; 3],
    /// Sum of normal forces of the tread and of the flange contacts (N).
    pub tread_normal: f64,
    pub flange_normal: f64,
    /// Contact angle of the most loaded contact (rad), `None` when lifted.
    pub contact_angle: Option<f64>,
}

impl ContactCache {
    /// The wrenches of both wheels' contacts (left, right) at state `s`,
    /// time `t`, from the candidates [`Self::update`] carried to it.
    pub(crate) fn forces(
        &self,
        world: &ContactWorld,
        s: &State,
    ) -> Result<[WheelForces; 2], String> {
        let frame = Frame::new(world, s);
        Ok([
            self.wheel_forces(world, &frame, s, Side::Left, None)?,
            self.wheel_forces(world, &frame, s, Side::Right, None)?,
        ])
    }

    /// Every loaded contact at state `s`, time `t`, in detail, from the
    /// candidates held (no lookup).
    pub(crate) fn details(
        &mut self,
        world: &ContactWorld,
        s: &State,
        t: f64,
    ) -> Result<Vec<ContactDetail>, String> {
        self.carry_all(world, s, t);
        let frame = Frame::new(world, s);
        let mut out = Vec::new();
        for side in Side::BOTH {
            self.wheel_forces(world, &frame, s, side, Some(&mut out))?;
        }
        Ok(out)
    }

    fn wheel_forces(
        &self,
        world: &ContactWorld,
        frame: &Frame,
        s: &State,
        side: Side,
        mut details: Option<&mut Vec<ContactDetail>>,
    ) -> Result<WheelForces, String> {
        let k = (side == Side::Right) as usize;
        let held = &self.sides[k];
        let rail = s.rail(side);
        let d_roll = s.roll() - held.roll;
        let mut out = WheelForces::default();
        let mut most = 0.0;
        for (c, m) in held.contacts.iter().zip(&self.moved[k]) {
            let Moved {
                arm,
                separation,
                slope,
                drift,
                ..
            } = *m;
            if separation >= 0.0 {
                continue;
            }
            let hertz = c.hertz.ok_or_else(|| {
                format!(
                    "{} wheel: the contact at {:.1} deg has no normal contact law (conformal profiles without an interpenetration region)",
                    side.name(),
                    c.point.contact_angle.to_degrees()
                )
            })?;
            let n = hertz.normal_force(-separation);
            if n <= 0.0 {
                continue;
            }
            let mut point = c.point;
            point.contact_angle += side.sign() * d_roll;
            point.position = add(frame.centre, arm);
            let rail_velocity = [
                0.0,
                rail.lateral_rate + world.speed * drift,
                rail.vertical_rate + world.speed * slope,
            ];
            let creep = world
                .geometry
                .creepages(&point, &frame.pose, &frame.motion, rail_velocity)
                .map_err(|e| format!("{} wheel creepages: {e}", side.name()))?;
            let patch = hertz
                .patch(n)
                .map_err(|e| format!("{} wheel contact patch: {e}", side.name()))?;
            let forces = if world.friction > 0.0 {
                let cp = ContactPatch {
                    a: patch.a,
                    b: patch.b,
                    normal_force: n,
                    friction: world.friction,
                    material: world.material,
                };
                creep_forces(world, &cp, &creep)
            } else {
                Default::default()
            };
            // The normal and the lateral tangent of the contact frame, as
            // `ContactPoint::normal` and `lateral_tangent` have them.
            let (sd, cd) = point.contact_angle.sin_cos();
            let sigma = side.sign();
            let normal = [0.0, -sigma * sd, cd];
            let lateral = [0.0, cd, sigma * sd];
            let f = add(
                add(scale(n, normal), [forces.fx, 0.0, 0.0]),
                scale(forces.fy, lateral),
            );
            let m = add(cross(arm, f), scale(forces.mz.unwrap_or(0.0), normal));
            out.force = add(out.force, f);
            out.moment = add(out.moment, m);
            if c.flange {
                out.flange_normal += n;
            } else {
                out.tread_normal += n;
            }
            if let Some(d) = details.as_deref_mut() {
                d.push(ContactDetail {
                    point,
                    side,
                    flange: c.flange,
                    contact_angle: point.contact_angle,
                    rolling_radius: point.rolling_radius,
                    lead: point.position[0],
                    normal_force: n,
                    semi_axes: [patch.a, patch.b],
                    creepages: creep,
                    creep_forces: forces,
                });
            }
            if n > most {
                most = n;
                out.contact_angle = Some(point.contact_angle);
            }
        }
        Ok(out)
    }
}

/// The creep law at one patch. With `shape_grid`, FASTSIM's `nx ny`
/// elements are laid out as `nx' = sqrt(nx ny a / b)` by
/// `ny' = sqrt(nx ny b / a)` (rounded, at least 3 each): cells about square
/// on the patch. A flange patch is long and narrow (a/b of 3-5), and the
/// lateral force from spin converges with the element length along x
/// (`docs/validation.md`), which a square layout of the same count
/// halves.
fn creep_forces(world: &ContactWorld, patch: &ContactPatch, creep: &Creepages) -> CreepForces {
    match world.law {
        CreepMethod::Fastsim(f) if world.shape_grid => {
            let cells = (f.nx * f.ny) as f64;
            let ratio = patch.a / patch.b;
            let nx = ((cells * ratio).sqrt().round() as usize).max(3);
            let ny = ((cells / ratio).sqrt().round() as usize).max(3);
            Fastsim { nx, ny, ..*f }.forces(patch, creep)
        }
        law => law.forces(patch, creep),
    }
}

/// One loaded contact in detail (for inspection and the validation notes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactDetail {
    /// The held contact point moved to the state (track axes).
    pub point: ContactPoint,
    pub side: Side,
    pub flange: bool,
    /// Contact angle (rad), rolling radius (m), lead ahead of the centre (m).
    pub contact_angle: f64,
    pub rolling_radius: f64,
    pub lead: f64,
    pub normal_force: f64,
    /// Semi-axes a (rolling direction) and b (m) of the patch ellipse (Hertz
    /// or the equivalent ellipse).
    pub semi_axes: [f64; 2],
    pub creepages: Creepages,
    pub creep_forces: CreepForces,
}

/// What every contact of one evaluation shares: the pose and the
/// wheelset's velocities.
struct Frame {
    pose: WheelsetPose,
    centre: [f64; 3],
    motion: WheelsetMotion,
}

impl Frame {
    fn new(world: &ContactWorld, s: &State) -> Self {
        let pose = WheelsetPose {
            y: s.y(),
            z: s.z(),
            roll: s.roll(),
            yaw: world.yaw,
        };
        let centre = [0.0, s.y(), world.geometry.layout().nominal_radius + s.z()];
        let motion = wheelset_motion(world, s, world.roll_axis());
        Self {
            pose,
            centre,
            motion,
        }
    }
}

/// Velocities of the wheelset: forward V, lateral and vertical rates, roll
/// rate about `roll_axis`, rotation about the axle `Rz(psi) Rx(phi) e_y`
/// and the yaw rate about the vertical.
fn wheelset_motion(world: &ContactWorld, s: &State, roll_axis: [f64; 3]) -> WheelsetMotion {
    let (sp, cp) = world.yaw_sin_cos;
    let (sf, cf) = s.roll().sin_cos();
    let axle = [-cf * sp, cf * cp, sf];
    WheelsetMotion {
        speed: world.speed,
        velocity: [world.speed, s.vy(), s.vz()],
        angular_velocity: add(
            add(scale(s.roll_rate(), roll_axis), scale(s.spin(), axle)),
            [0.0, 0.0, world.yaw_rate],
        ),
    }
}
