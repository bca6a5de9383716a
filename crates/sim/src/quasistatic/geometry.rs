//! The rigid pose of the critical state: the flanging (left) wheel touches
//! its rail at one point on the flank, its tread unloaded (just lifted or
//! touching); the right wheel rests on its tread.
//!
//! # Where on the flank: the onset of climb
//! The paper's critical state is the flanging wheel about to climb on one
//! flange contact. A wheel pushed against its rail first touches in two
//! points, tread and flange; as the flange takes the load the tread unloads
//! and lifts. Where the two-point contact lies in the throat (the
//! Shinkansen preset for |psi| below about 20 mrad: 59.9 deg, 8.0 mm below
//! the datum at psi = 0),
//! the contact angle, hence the Y/Q the flange can hold, still grows as the
//! wheel rises: that rise is stable and is not yet the climb Nadal's limit
//! describes. The limit state is the first pose in which the flange contact
//! has reached the flange angle: the root-side end of the straight flank
//! (moved [`super::FLANK_INSET`] inside it, so the Hertz patch lies
//! on the flank; [`super::FlankTarget`]), with the tread lifted as little as
//! that takes ([`FlangePlacement::FlankStart`], 0.04-1.26 mm for the
//! Shinkansen preset). Further toward the tip the wheel is already climbing
//! (and the flange contact's rolling radius, hence its longitudinal slip,
//! grows). Where the two-point contact already lies on the flank past the
//! target point (a strongly yawed wheel, whose flange contact leads and sits
//! lower), that two-point contact is the pose
//! ([`FlangePlacement::TwoPoint`], tread touching but unloaded). The two
//! choices meet continuously.
//!
//! # Solver
//! The pose equations and their globalised Newton iteration are in
//! [`super::pose_solver`]. A pose is sought from the caller's start (a
//! neighbouring solution along a sweep), else from a cold start; the lift
//! from the two-point contact to the flank target is solved directly and,
//! if that fails, by continuation from the two-point solution in the
//! height of the flange contact (steps of at most 1 mm, halved on failure).
//! The flank target is a smooth function of the flange angle, so this finds
//! the pose at every angle of a family where the direct iteration finds its
//! neighbours (`tests/quasistatic_domain.rs` sweeps the domain).

use super::error::SimError;
use super::model::ClimbModel;
use super::pose_solver::{Candidates, Conditions, POSE_TOL, vertical_gap};
use derail_contact::geometry::{ContactPoint, WheelsetPose};

/// Largest change of the flange contact's height per continuation step (m).
const CONTINUATION_STEP: f64 = 1e-3;
/// Continuation gives up below this step (m).
const MIN_CONTINUATION_STEP: f64 = 1e-6;

/// How the critical pose was fixed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FlangePlacement {
    /// Flange contact just inside the root-side end of the flank (the
    /// flank target), tread lifted.
    FlankStart,
    /// Tread and flange both touching (tread unloaded), flange contact on the
    /// flank below the target.
    TwoPoint,
}

/// The rigid geometry of the critical state at one angle of attack.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CriticalGeometry {
    /// Angle of attack = wheelset yaw (rad), + heads the left (flanging)
    /// wheel toward its rail.
    pub aoa: f64,
    pub pose: WheelsetPose,
    /// The flanging wheel's flange contact.
    pub flange: ContactPoint,
    /// The non-flanging (right) wheel's tread contact.
    pub tread: ContactPoint,
    /// Vertical gap under the flanging wheel's tread (m, >= 0).
    pub tread_clearance: f64,
    pub placement: FlangePlacement,
    /// Pose iterations used.
    pub iterations: usize,
}

/// The critical geometry of a solved pose.
fn critical(
    aoa: f64,
    pose: WheelsetPose,
    c: &Candidates,
    placement: FlangePlacement,
    iterations: usize,
) -> CriticalGeometry {
    CriticalGeometry {
        aoa,
        pose,
        flange: c.flange,
        tread: c.right,
        tread_clearance: c
            .left_tread
            .map_or(f64::INFINITY, |t| vertical_gap(&t).max(0.0)),
        placement,
        iterations,
    }
}

impl ClimbModel {
    /// The critical pose at angle of attack `aoa` (rad), starting from
    /// `start` (a neighbouring solution) and, failing that, from the
    /// flank/rail match.
    pub fn critical_geometry(
        &self,
        aoa: f64,
        start: Option<&WheelsetPose>,
    ) -> Result<CriticalGeometry, SimError> {
        let fail = |detail: String| SimError::Geometry {
            aoa_mrad: aoa * 1e3,
            detail,
        };
        if !(aoa.is_finite() && aoa.abs() < 0.2) {
            return Err(fail(format!(
                "the angle of attack {aoa} rad is outside +-200 mrad"
            )));
        }
        let warm = start.map(|p| WheelsetPose { yaw: aoa, ..*p });
        let mut error = String::new();
        for from in warm.into_iter().chain([self.initial_pose(aoa)]) {
            match self.critical_from(aoa, from) {
                Ok(g) => return Ok(g),
                Err(e) => error = e,
            }
        }
        Err(fail(error))
    }

    /// The critical pose from one start: the two-point contact first; where
    /// its flange contact lies on the flank past the target it is the
    /// critical pose, otherwise the wheel is lifted from it until the
    /// contact reaches the target.
    fn critical_from(&self, aoa: f64, start: WheelsetPose) -> Result<CriticalGeometry, String> {
        let mut iterations = 0;
        let mut two_point = start;
        let mut lift_from = None;
        if let Ok((c, it)) = self.solve_pose(&mut two_point, Conditions::TwoPoint) {
            iterations += it;
            if c.flange.wheel_z <= self.flank.wheel_z {
                let placement = FlangePlacement::TwoPoint;
                return Ok(critical(aoa, two_point, &c, placement, iterations));
            }
            lift_from = Some((two_point, c.flange.wheel_z));
        }
        let target = Conditions::FlangeAt(self.flank.wheel_z);
        let mut pose = lift_from.map_or(start, |(p, _)| p);
        let (c, it) = match (self.solve_pose(&mut pose, target), lift_from) {
            (Ok(done), _) => done,
            (Err(_), Some((from, height))) => {
                pose = from;
                self.lift_by_continuation(&mut pose, height)?
            }
            (Err(e), None) => return Err(e),
        };
        iterations += it;
        if let Some(t) = c.left_tread.filter(|t| vertical_gap(t) < -POSE_TOL) {
            return Err(format!(
                "the flange contact cannot reach the flank target without the tread penetrating its rail by {:.3} mm, and no two-point contact was found",
                -vertical_gap(&t) * 1e3
            ));
        }
        let placement = FlangePlacement::FlankStart;
        Ok(critical(aoa, pose, &c, placement, iterations))
    }

    /// From the two-point pose `pose`, whose flange contact's wheel point
    /// lies at height `from` (m), to the flank target by continuation in
    /// that height.
    fn lift_by_continuation(
        &self,
        pose: &mut WheelsetPose,
        from: f64,
    ) -> Result<(Candidates, usize), String> {
        let target = self.flank.wheel_z;
        let (mut reached, mut step) = (from, CONTINUATION_STEP);
        let mut iterations = 0;
        loop {
            let next = if (target - reached).abs() <= step {
                target
            } else {
                reached + step * (target - reached).signum()
            };
            let mut trial = *pose;
            match self.solve_pose(&mut trial, Conditions::FlangeAt(next)) {
                Ok((c, it)) => {
                    iterations += it;
                    *pose = trial;
                    reached = next;
                    if next == target {
                        return Ok((c, iterations));
                    }
                }
                Err(e) if step < MIN_CONTINUATION_STEP => {
                    return Err(format!(
                        "continuation from the two-point contact stopped {:.3} mm short of the flank target: {e}",
                        (reached - target).abs() * 1e3
                    ));
                }
                Err(_) => step *= 0.5,
            }
        }
    }

    /// Cold start: the flank middle put on its rail point, the climb shared
    /// by a rise of the centre and a roll (no yaw effects).
    fn initial_pose(&self, aoa: f64) -> WheelsetPose {
        let f = self.flank;
        let g = &self.geometry;
        let y = g.rail_origin() + f.rail_y - (g.wheel_origin() + f.middle_y);
        let climb = f.rail_z - f.middle_z;
        WheelsetPose {
            y,
            z: 0.5 * climb,
            roll: 0.5 * climb / g.wheel_origin(),
            yaw: aoa,
        }
    }
}
