//! The contact geometry held between lookups.
//!
//! The contact crate's [`ContactTable`] finds every contact candidate of a
//! wheel (tread, flange, two-point contact) for the wheelset pose relative
//! to its displaced rail. A lookup costs a few microseconds per wheel, more
//! than the rest of a force evaluation, so a wheel's candidates are looked
//! up again only when its motion relative to its rail since the last lookup
//! exceeds [`RefreshTolerance`] (checked at every Runge-Kutta stage, so a
//! fast-sliding contact is followed within a step). Between lookups
//! each candidate is carried as a point of the wheel: its arm from the
//! wheelset centre turns with the roll increment, and its normal separation
//! is updated to first order in the relative motion,
//!
//! `s = s0 + n0 . (dC_rel + R(dphi) rho0 - rho0)`,
//!
//! with `n0` the contact normal, `dC_rel` the translation of the wheelset
//! centre relative to the rail (surface height at the contact's own x
//! included) and `rho0` the arm. This is the derivative of the minimum gap
//! (envelope theorem: the contact point is where the gap is stationary), so
//! the separation error is second order. What the first order misses is
//! the contact point sliding along the profiles and its normal turning;
//! [`slide_limit`] bounds both from the curvatures. A pure vertical
//! relative motion does not move the candidates at all (every gap changes
//! by the same amount); the vertical tolerance only brings in candidates
//! from beyond the search margin. The test `dynamic_contact_hold`
//! compares with a lookup at every step.
//!
//! A lookup ([`super::lookup`]) may also hand over candidates computed at a
//! yaw near the wheelset's (the vehicle model's tables on a yaw grid) and
//! on a rail that rises along the track under each of them (a switch's
//! tongue rail): the yaw difference turns the arms about the vertical and
//! the rise moves the rail surface under the point, both to first order,
//! while the wheel stays in the ranges the lookup gave. For the wheelset
//! model both are zero and nothing changes.

use super::contact::ContactWorld;
use super::lookup::{CandidateMotion, Lookup};
use super::params::RefreshTolerance;
use super::state::State;
use super::vector::{Vec3, add, dot, rotate, sub};
use derail_contact::NormalContact;
use derail_contact::geometry::{ContactPoint, RailShift, Side, WheelsetPose};

/// Candidates farther from their rail than this are not held (m): more
/// than the default tolerances let a gap close between two lookups
/// (0.1 mm vertical + 0.1 mm lateral + 0.2 mrad x 0.75 m of roll).
pub(crate) const SEARCH_MARGIN: f64 = 0.4e-3;
/// Candidates nearer their rail than this (m) are watched for sliding.
const WATCH_SEPARATION: f64 = 2e-4;
/// Relative curvatures this close (relative) share a Hertz shape.
const SAME_SHAPE: f64 = 1e-3;

/// A candidate held between lookups.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Held {
    pub point: ContactPoint,
    /// The normal contact law (Hertz, or the equivalent ellipse of a
    /// conformal patch); `None` where none can be built (an error only if
    /// the candidate comes into contact).
    pub hertz: Option<NormalContact>,
    /// Contact point minus wheelset centre at the lookup (m).
    arm: Vec3,
    /// Normal and lateral tangent at the lookup (track axes).
    normal: Vec3,
    tangent: Vec3,
    pub flange: bool,
    /// Tangential relative motion (m) after which the point is stale.
    slide_limit: f64,
    /// How the rail under the point moves along the track, and the yaw
    /// the point's geometry belongs to ([`super::lookup`]).
    motion: CandidateMotion,
}

/// One wheel's candidates, and where the wheelset stood relative to that
/// wheel's rail at their lookup.
#[derive(Debug, Clone, Default)]
pub(crate) struct SideHeld {
    pub contacts: Vec<Held>,
    /// `y - u_y` and `z - u_z - h(x_centre)` at the lookup (m).
    rel_y: f64,
    rel_z: f64,
    /// Wheelset roll at the lookup (rad).
    pub roll: f64,
    /// Running distance of the wheelset centre at the lookup (m), and what
    /// the lookup said of its candidates.
    x: f64,
    lookup: Option<Lookup>,
    valid: bool,
}

/// A held contact point at the current state.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Moved {
    /// Arm from the wheelset centre, turned with the roll (m).
    pub arm: Vec3,
    /// Normal separation to first order, `s0 + n0 . D` (m), and the
    /// tangential part of `D`, the displacement of the wheel point relative
    /// to the rail since the lookup (m).
    pub separation: f64,
    pub tangential: f64,
    /// Running-surface slope dh/dx at the contact (-), and the rail's
    /// lateral drift per metre of running there (-).
    pub slope: f64,
    pub drift: f64,
}

/// How far the wheel may move along the contact tangent (relative to the
/// rail, in the cross-section) before a held contact point is stale.
///
/// Two profile curves in contact, curvatures `kr` (rail) and `kw` (wheel),
/// convex positive: a relative tangential shift `d` moves the contact along
/// the wheel profile by `sw = kr d / (kr + kw)` and turns the common normal
/// by `kr kw d / (kr + kw)` (first order). Held, the point keeps its normal
/// and its rolling radius, which the slide changes by `sw sin(delta)`. The
/// limit keeps the normal within `tol.normal_rotation` and the radius
/// within `tol.radius`. On a straight flank or a conical tread (`kw = 0`)
/// the normal does not turn and a tread contact (`sin delta` about 1/40)
/// may slide far; near-conformal pairs (wheel throat on the gauge corner,
/// `kr + kw` small) are looked up again after micrometres.
fn slide_limit(p: &ContactPoint, tol: &RefreshTolerance) -> f64 {
    let (kr, kw) = (p.rail_curvature_y, p.wheel_curvature_y);
    let sum = kr + kw;
    if sum.is_nan() || sum <= 0.0 {
        return 0.0;
    }
    let by_normal = if kr * kw != 0.0 {
        tol.normal_rotation * sum / (kr * kw).abs()
    } else {
        f64::INFINITY
    };
    let per_slide = p.contact_angle.sin().abs() * kr.abs() / sum;
    let by_radius = if per_slide > 0.0 {
        tol.radius / per_slide
    } else {
        f64::INFINITY
    };
    by_normal.min(by_radius)
}

/// Relative lateral and vertical position of the wheelset centre to `side`'s
/// rail (surface height at `x` included).
fn relative(world: &ContactWorld, s: &State, side: Side, x: f64) -> (f64, f64) {
    let rail = s.rail(side);
    let (h, _) = world.surface.height_slope(side, x);
    (s.y() - rail.lateral, s.z() - rail.vertical - h)
}

impl Held {
    /// This point at state `s`: `turn` is the sine and cosine of the roll
    /// since its lookup about `roll_axis`.
    pub(crate) fn moved(
        &self,
        held: &SideHeld,
        world: &ContactWorld,
        s: &State,
        side: Side,
        t: f64,
        (roll_axis, turn): (Vec3, (f64, f64)),
    ) -> Moved {
        let rail = s.rail(side);
        let x = world.speed * t;
        let (h, slope) = world.surface.height_slope(side, x + self.point.position[0]);
        let m = self.motion;
        let run = x - held.x;
        let shift = [
            0.0,
            s.y() - rail.lateral - m.drift * run - held.rel_y,
            s.z() - rail.vertical - h - m.rise * run - held.rel_z,
        ];
        let mut arm = rotate(roll_axis, turn, self.arm);
        let yaw = world.yaw - m.yaw;
        if yaw != 0.0 {
            arm = rotate([0.0, 0.0, 1.0], yaw.sin_cos(), arm);
        }
        let delta = add(shift, sub(arm, self.arm));
        Moved {
            arm,
            separation: self.point.separation + dot(self.normal, delta),
            tangential: dot(self.tangent, delta),
            slope: slope + m.rise,
            drift: m.drift,
        }
    }
}

impl SideHeld {
    /// The roll axis and the sine and cosine of the roll since this wheel's
    /// lookup (a series: the increment is below the roll tolerance, a
    /// fraction of a milliradian, where five terms are exact in f64).
    pub(crate) fn turn(&self, world: &ContactWorld, s: &State) -> (Vec3, (f64, f64)) {
        let x = s.roll() - self.roll;
        let x2 = x * x;
        let sin_cos = if x.abs() < 1e-3 {
            (
                x * (1.0 - x2 / 6.0 * (1.0 - x2 / 20.0)),
                1.0 - x2 / 2.0 * (1.0 - x2 / 12.0),
            )
        } else {
            x.sin_cos()
        };
        (world.roll_axis(), sin_cos)
    }

    /// Every held candidate carried to state `s`, into `out`.
    fn carry(&self, world: &ContactWorld, s: &State, t: f64, side: Side, out: &mut Vec<Moved>) {
        let turning = self.turn(world, s);
        out.clear();
        out.extend(
            self.contacts
                .iter()
                .map(|c| c.moved(self, world, s, side, t, turning)),
        );
    }

    /// Whether the wheelset moved too far from this wheel's lookup; `moved`
    /// are the candidates carried to `s`.
    fn stale(
        &self,
        world: &ContactWorld,
        s: &State,
        t: f64,
        side: Side,
        tol: &RefreshTolerance,
        moved: &[Moved],
    ) -> bool {
        if !self.valid || (s.roll() - self.roll).abs() > tol.roll {
            return true;
        }
        if let Some(l) = self.lookup {
            let x = world.speed * t;
            let inside = |v: f64, (lo, hi): (f64, f64)| v >= lo && v <= hi;
            if !inside(world.yaw, l.yaw_range) || !inside(x, l.x_range) {
                return true;
            }
        }
        let (ry, rz) = relative(world, s, side, world.speed * t);
        if (ry - self.rel_y).abs() > tol.lateral || (rz - self.rel_z).abs() > tol.vertical {
            return true;
        }
        self.contacts
            .iter()
            .zip(moved)
            .any(|(c, m)| m.separation < WATCH_SEPARATION && m.tangential.abs() > c.slide_limit)
    }
}

/// The held contact geometry of both wheels.
#[derive(Debug, Clone)]
pub struct ContactCache {
    pub(crate) sides: [SideHeld; 2],
    /// Each wheel's candidates carried to the state last evaluated.
    pub(crate) moved: [Vec<Moved>; 2],
    tolerance: RefreshTolerance,
    lookups: usize,
    gaps: Vec<f64>,
    found: Vec<ContactPoint>,
    motions: Vec<CandidateMotion>,
}

impl ContactCache {
    pub fn new(tolerance: RefreshTolerance) -> Self {
        Self {
            sides: Default::default(),
            moved: Default::default(),
            tolerance,
            lookups: 0,
            gaps: Vec::new(),
            found: Vec::new(),
            motions: Vec::new(),
        }
    }

    /// Wheel geometry lookups done so far.
    pub fn lookups(&self) -> usize {
        self.lookups
    }

    /// Carries each wheel's candidates to state `s` ([`Self::moved`]),
    /// looking the wheel's geometry up again first where it moved beyond the
    /// tolerance.
    pub(crate) fn update(&mut self, world: &ContactWorld, s: &State, t: f64) -> Result<(), String> {
        for (k, side) in Side::BOTH.into_iter().enumerate() {
            self.sides[k].carry(world, s, t, side, &mut self.moved[k]);
            if self.sides[k].stale(world, s, t, side, &self.tolerance, &self.moved[k]) {
                self.refresh(world, s, t, side)?;
                self.sides[k].carry(world, s, t, side, &mut self.moved[k]);
            }
        }
        Ok(())
    }

    /// Carries the candidates to `s` without looking anything up.
    pub(crate) fn carry_all(&mut self, world: &ContactWorld, s: &State, t: f64) {
        for (k, side) in Side::BOTH.into_iter().enumerate() {
            self.sides[k].carry(world, s, t, side, &mut self.moved[k]);
        }
    }

    fn refresh(
        &mut self,
        world: &ContactWorld,
        s: &State,
        t: f64,
        side: Side,
    ) -> Result<(), String> {
        let x = world.speed * t;
        let pose = WheelsetPose {
            y: s.y(),
            z: s.z(),
            roll: s.roll(),
            yaw: world.yaw,
        };
        let rail = s.rail(side);
        let (h, _) = world.surface.height_slope(side, x);
        let shift = RailShift {
            lateral: rail.lateral,
            vertical: rail.vertical + h,
        };
        self.found.clear();
        self.motions.clear();
        let lookup = world
            .lookup
            .side_candidates(
                side,
                &pose,
                shift,
                x,
                SEARCH_MARGIN,
                &mut self.gaps,
                &mut self.found,
                &mut self.motions,
            )
            .map_err(|e| format!("{} wheel contact geometry: {e}", side.name()))?;
        let (rel_y, rel_z) = relative(world, s, side, x);
        // The table places the wheelset relative to the displaced rail, and
        // so its contact positions: take the arms from that centre.
        let r0 = world.geometry.layout().nominal_radius;
        let centre = [0.0, rel_y, r0 + s.z() - shift.vertical];
        let held = &mut self.sides[(side == Side::Right) as usize];
        let previous = std::mem::take(&mut held.contacts);
        held.contacts = self
            .found
            .iter()
            .zip(&self.motions)
            .map(|(p, &motion)| Held {
                point: *p,
                hertz: hertz_shape(p, &previous, world),
                arm: sub(p.position, centre),
                normal: p.normal(),
                tangent: p.lateral_tangent(),
                flange: p.contact_angle >= world.flange_split,
                slide_limit: slide_limit(p, &self.tolerance),
                motion,
            })
            .collect();
        (held.rel_y, held.rel_z, held.roll, held.valid) = (rel_y, rel_z, s.roll(), true);
        (held.x, held.lookup) = (x, Some(lookup));
        self.lookups += 1;
        Ok(())
    }
}

/// The normal contact law of `p`: a held candidate's when the relative
/// curvatures it uses are the same (a tread on one arc of the rail head
/// keeps them), else built anew (elliptic integrals, about a microsecond).
fn hertz_shape(p: &ContactPoint, previous: &[Held], world: &ContactWorld) -> Option<NormalContact> {
    let (c, model) = p.patch_curvature();
    let close = |a: f64, b: f64| (a - b).abs() <= SAME_SHAPE * a.abs().max(b.abs());
    previous
        .iter()
        .filter_map(|h| h.hertz)
        .find(|h| h.model == model && close(h.curvature().a, c.a) && close(h.curvature().b, c.b))
        .or_else(|| p.normal_contact(&world.material).ok())
}
