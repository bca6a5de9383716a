//! The pose equations of the critical state and their globalised Newton
//! iteration.
//!
//! Unknowns: lateral shift y, vertical shift z and roll phi of the wheelset
//! (yaw = angle of attack, given). Conditions ([`Conditions`]) on vertical
//! gaps `g = separation / cos(delta)` of the contact crate's direct search
//! ([`WheelsetGeometry::side_contacts`](derail_contact::geometry::WheelsetGeometry::side_contacts)):
//! `g = 0` at the flange contact and at the right tread, and either `g = 0`
//! at the left tread (two-point contact) or the flange contact's wheel point
//! at a given height on the flank.
//!
//! # Iteration
//! Newton steps with the Jacobian of the local contact geometry: a wheel
//! shifted by (dY, dZ) changes the gap at a contact of slope `tan d` by
//! `dZ - tan d dY` (left; `+` for the right wheel), and on a straight flank
//! the contact slides along it, so the wheel point's height changes by
//! `-tan d dY`; a roll `dphi` moves a wheel point at arm b, depth r by
//! `(r dphi, +-b dphi)`. Globalised (Dennis & Schnabel, *Numerical Methods
//! for Unconstrained Optimization and Nonlinear Equations*, SIAM 1996,
//! ch. 6):
//!
//! * each step is capped (1 mm, 2 mrad: a trust region in which the contact
//!   set is that of the current pose), then backtracked until the merit
//!   `sum max(|f_i| - tol_i / 10, 0)²` (all three residuals in metres; the
//!   dead band keeps a residual that is already at the accuracy of the
//!   contact search, about 1e-9 m for the wheel point, from steering the
//!   steps) falls by a sufficient amount (Armijo, `1e-4`);
//! * where the local Jacobian is off (the flange contact in the curved
//!   throat, not on the straight flank the Jacobian assumes): when no
//!   backtracked step lowers the merit, or a full Newton step lowers it by
//!   less than half, the Jacobian is replaced by forward differences of the
//!   residuals from then on;
//! * the caller continues from a neighbouring solution when a pose cannot be
//!   reached directly (`geometry.rs`).

use super::model::ClimbModel;
use super::newton::solve3;
use derail_contact::geometry::{ContactPoint, Side, WheelsetPose};

/// Convergence of the pose: gaps (m), and the flange contact's wheel point
/// (m; the contact search locates it to about 1e-9 m).
pub(crate) const POSE_TOL: f64 = 1e-10;
const WHEEL_POINT_TOL: f64 = 1e-8;
pub(crate) const MAX_POSE_ITERATIONS: usize = 40;
/// Largest step per iteration: lateral/vertical (m), roll (rad).
const MAX_SHIFT_STEP: f64 = 1e-3;
const MAX_ROLL_STEP: f64 = 2e-3;
/// Backtracking: halvings of a step before it is given up.
const MAX_HALVINGS: usize = 12;
/// Forward-difference steps of the fallback Jacobian: y, z (m), roll (rad).
const FD_STEPS: [f64; 3] = [1e-7, 1e-7, 1e-7];

/// Which pose is solved for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Conditions {
    /// Tread and flange of the flanging wheel both touching.
    TwoPoint,
    /// The flange contact's wheel point at this profile height (m), the
    /// flanging wheel's tread free.
    FlangeAt(f64),
}

/// The contacts the pose conditions look at, at one pose.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Candidates {
    pub flange: ContactPoint,
    pub left_tread: Option<ContactPoint>,
    pub right: ContactPoint,
}

/// Vertical gap of a candidate (m, negative when interpenetrating).
pub(crate) fn vertical_gap(c: &ContactPoint) -> f64 {
    c.separation / c.contact_angle.cos()
}

/// One evaluated pose: its candidates, residuals and local Jacobian.
struct Evaluated {
    pose: WheelsetPose,
    candidates: Candidates,
    residual: [f64; 3],
    jacobian: [[f64; 3]; 3],
}

/// The residuals' tolerances: the first condition, the two gaps (m).
fn tolerances(conditions: Conditions) -> [f64; 3] {
    let first = match conditions {
        Conditions::TwoPoint => POSE_TOL,
        Conditions::FlangeAt(_) => WHEEL_POINT_TOL,
    };
    [first, POSE_TOL, POSE_TOL]
}

fn merit(f: &[f64; 3], conditions: Conditions) -> f64 {
    let tol = tolerances(conditions);
    (0..3)
        .map(|i| (f[i].abs() - 0.1 * tol[i]).max(0.0).powi(2))
        .sum()
}

fn converged(f: &[f64; 3], conditions: Conditions) -> bool {
    let tol = tolerances(conditions);
    (0..3).all(|i| f[i].abs() < tol[i])
}

impl ClimbModel {
    /// Solves the pose `conditions` from `pose` (updated to the solution);
    /// the candidates there and the iterations used.
    pub(crate) fn solve_pose(
        &self,
        pose: &mut WheelsetPose,
        conditions: Conditions,
    ) -> Result<(Candidates, usize), String> {
        let mut at = self.evaluate(*pose, conditions)?;
        let mut differenced = false;
        for it in 0..MAX_POSE_ITERATIONS {
            if converged(&at.residual, conditions) {
                *pose = at.pose;
                return Ok((at.candidates, it));
            }
            let jacobian = if differenced {
                self.difference_jacobian(&at, conditions)?
            } else {
                at.jacobian
            };
            match self.line_search(&at, &jacobian, conditions) {
                Some((next, full)) => {
                    let ratio = merit(&next.residual, conditions) / merit(&at.residual, conditions);
                    differenced |= full && ratio > 0.25;
                    at = next;
                }
                None if !differenced => differenced = true,
                None => {
                    *pose = at.pose;
                    return Err(format!(
                        "the pose iteration stalled after {it} iterations: no step along the Newton direction lowers the residuals [{:.2e}, {:.2e}, {:.2e}] m (last y = {:.3} mm, roll = {:.3} mrad)",
                        at.residual[0],
                        at.residual[1],
                        at.residual[2],
                        at.pose.y * 1e3,
                        at.pose.roll * 1e3
                    ));
                }
            }
        }
        *pose = at.pose;
        Err(format!(
            "the pose did not converge in {MAX_POSE_ITERATIONS} iterations (residuals [{:.2e}, {:.2e}, {:.2e}] m, last y = {:.3} mm, roll = {:.3} mrad)",
            at.residual[0],
            at.residual[1],
            at.residual[2],
            pose.y * 1e3,
            pose.roll * 1e3
        ))
    }

    /// The capped Newton step from `at`, halved until the merit falls
    /// sufficiently, and whether it was the full Newton step; `None` if it
    /// never falls.
    fn line_search(
        &self,
        at: &Evaluated,
        jacobian: &[[f64; 3]; 3],
        conditions: Conditions,
    ) -> Option<(Evaluated, bool)> {
        let f = at.residual;
        let step = solve3(jacobian, &[-f[0], -f[1], -f[2]])?;
        let cap = (MAX_SHIFT_STEP / step[0].abs().max(step[1].abs()))
            .min(MAX_ROLL_STEP / step[2].abs())
            .min(1.0);
        let m0 = merit(&f, conditions);
        let mut lambda = cap;
        for halvings in 0..=MAX_HALVINGS {
            let trial = WheelsetPose {
                y: at.pose.y + lambda * step[0],
                z: at.pose.z + lambda * step[1],
                roll: at.pose.roll + lambda * step[2],
                ..at.pose
            };
            if let Ok(next) = self.evaluate(trial, conditions)
                && merit(&next.residual, conditions) < (1.0 - 1e-4 * lambda) * m0
            {
                return Some((next, halvings == 0 && cap == 1.0));
            }
            lambda *= 0.5;
        }
        None
    }

    /// Forward differences of the residuals at `at` (columns y, z, roll).
    fn difference_jacobian(
        &self,
        at: &Evaluated,
        conditions: Conditions,
    ) -> Result<[[f64; 3]; 3], String> {
        let mut jac = [[0.0; 3]; 3];
        for (j, &h) in FD_STEPS.iter().enumerate() {
            let mut p = at.pose;
            match j {
                0 => p.y += h,
                1 => p.z += h,
                _ => p.roll += h,
            }
            let r = self.evaluate(p, conditions)?.residual;
            for i in 0..3 {
                jac[i][j] = (r[i] - at.residual[i]) / h;
            }
        }
        Ok(jac)
    }

    fn evaluate(&self, pose: WheelsetPose, conditions: Conditions) -> Result<Evaluated, String> {
        let candidates = self.candidates(&pose)?;
        let (residual, jacobian) = self.pose_system(&candidates, conditions)?;
        Ok(Evaluated {
            pose,
            candidates,
            residual,
            jacobian,
        })
    }

    /// Residuals and local Jacobian (rows: first condition, left gap, right
    /// gap; columns: y, z, roll) of the pose conditions.
    fn pose_system(
        &self,
        c: &Candidates,
        conditions: Conditions,
    ) -> Result<([f64; 3], [[f64; 3]; 3]), String> {
        let left_row = |p: &ContactPoint| {
            let t = p.contact_angle.tan();
            [-t, 1.0, p.lateral_arm - t * p.rolling_radius]
        };
        let r = &c.right;
        let tr = r.contact_angle.tan();
        let right_row = [tr, 1.0, -r.lateral_arm + tr * r.rolling_radius];
        let (first, first_row) = match conditions {
            Conditions::TwoPoint => {
                let tread = c.left_tread.ok_or_else(|| {
                    "the flanging wheel has no tread contact candidate".to_string()
                })?;
                (vertical_gap(&tread), left_row(&tread))
            }
            Conditions::FlangeAt(wheel_z) => {
                let t = c.flange.contact_angle.tan();
                (
                    c.flange.wheel_z - wheel_z,
                    [-t, 0.0, -t * c.flange.rolling_radius],
                )
            }
        };
        Ok((
            [first, vertical_gap(&c.flange), vertical_gap(r)],
            [first_row, left_row(&c.flange), right_row],
        ))
    }

    /// The left wheel's flange candidate closest to its rail,
    /// its field-most (tread) candidate, and the right wheel's closest one.
    pub(crate) fn candidates(&self, pose: &WheelsetPose) -> Result<Candidates, String> {
        let g = &self.geometry;
        let left = g.side_contacts(Side::Left, pose, f64::INFINITY);
        let right = g.side_contacts(Side::Right, pose, f64::INFINITY);
        let flank = self.flank;
        // The flange contact: of the candidates with contact angles of at
        // least half the flank's, the one closest to (or deepest into) the
        // rail. A yawed wheel can show two, in the throat and, leading, on
        // the flank; the other one must then be clear of the rail.
        let steep = |c: &&ContactPoint| c.contact_angle >= 0.5 * flank.angle;
        let flange = *left
            .iter()
            .filter(steep)
            .min_by(|a, b| a.separation.total_cmp(&b.separation))
            .ok_or_else(|| {
                let angles: Vec<String> = left
                    .iter()
                    .map(|c| format!("{:.1}", c.contact_angle.to_degrees()))
                    .collect();
                format!(
                    "no flange contact: the flanging wheel's contact candidates have contact angles of [{}] deg, none near the flank's {:.1} deg",
                    angles.join(", "),
                    flank.angle.to_degrees()
                )
            })?;
        let left_tread = left
            .first()
            .copied()
            .filter(|t| t.contact_angle < 0.5 * flank.angle);
        let right = *right
            .iter()
            .min_by(|a, b| a.separation.total_cmp(&b.separation))
            .ok_or_else(|| "the right wheel has no contact candidate".to_string())?;
        Ok(Candidates {
            flange,
            left_tread,
            right,
        })
    }
}
