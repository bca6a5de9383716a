//! The static pose of the wheelset on rigid, undisplaced rails: vertical
//! shift z and roll phi at which each wheel carries Q0 through the Hertz
//! contacts of the contact table (the geometry the run uses), at a given
//! lateral shift and yaw.
//!
//! The same conditions as the contact crate's `WheelsetGeometry::loaded_pose`
//! (vertical load `sum N cos(delta)` per wheel, creep forces left out),
//! solved on the table instead of the direct search: a pure vertical shift
//! changes every gap of a wheel by the same amount, so the contact set at
//! the rigid touch is found by one lookup, and Newton's method on
//! `(z, phi)` with forward differences converges in a few more (the direct
//! search costs about 20 ms per pose, this well under 1 ms).

use super::error::DynamicError;
use super::model::DynamicModel;
use derail_contact::geometry::{RailShift, Side, WheelsetPose};

/// Newton iterations and the load tolerance (fraction of Q0).
const MAX_ITERATIONS: usize = 40;
const TOLERANCE: f64 = 1e-7;

impl DynamicModel {
    /// Vertical loads of the left and right wheel at `pose` (N).
    fn vertical_loads(&self, pose: &WheelsetPose) -> Result<[f64; 2], DynamicError> {
        let material = self.config.contact.material;
        let mut loads = [0.0; 2];
        for c in self.table.contacts(pose, [RailShift::default(); 2], 0.0)? {
            let n = c.normal_contact(&material)?.normal_force(c.penetration());
            loads[(c.side == Side::Right) as usize] += n * c.contact_angle.cos();
        }
        Ok(loads)
    }

    /// The static pose at lateral shift `y` (see the module documentation).
    pub(crate) fn static_pose(&self, y: f64) -> Result<WheelsetPose, DynamicError> {
        let q0 = self.config.wheelset.static_wheel_load;
        let yaw = self.config.running.attack_angle;
        let fail = |detail: String| DynamicError::Run {
            t: -self.config.solver.settle,
            detail: format!("static pose at y = {:.2} mm: {detail}", y * 1e3),
        };
        // Touch: lower the wheelset until its closest candidate meets the rail.
        let mut pose = WheelsetPose {
            y,
            z: 0.0,
            roll: 0.0,
            yaw,
        };
        let all = self
            .table
            .contacts(&pose, [RailShift::default(); 2], f64::INFINITY)?;
        let touch = all
            .iter()
            .map(|c| c.separation / c.contact_angle.cos())
            .fold(f64::INFINITY, f64::min);
        if !touch.is_finite() {
            return Err(fail("no contact candidate on either wheel".into()));
        }
        pose.z = -touch - 1e-5;
        let residual = |p: &WheelsetPose| -> Result<[f64; 2], DynamicError> {
            let l = self.vertical_loads(p)?;
            Ok([l[0] / q0 - 1.0, l[1] / q0 - 1.0])
        };
        let (hz, hr) = (1e-8, 1e-8);
        let mut r = residual(&pose)?;
        for _ in 0..MAX_ITERATIONS {
            if r[0].abs().max(r[1].abs()) < TOLERANCE {
                return Ok(pose);
            }
            let rz = residual(&WheelsetPose {
                z: pose.z + hz,
                ..pose
            })?;
            let rr = residual(&WheelsetPose {
                roll: pose.roll + hr,
                ..pose
            })?;
            let j = [
                [(rz[0] - r[0]) / hz, (rr[0] - r[0]) / hr],
                [(rz[1] - r[1]) / hz, (rr[1] - r[1]) / hr],
            ];
            let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            if !(det.is_finite() && det != 0.0) {
                return Err(fail(
                    "singular load Jacobian (a wheel carries nothing)".into(),
                ));
            }
            let dz = (r[0] * j[1][1] - r[1] * j[0][1]) / det;
            let dr = (j[0][0] * r[1] - j[1][0] * r[0]) / det;
            // Halve the step until the residual shrinks: the Hertz law is
            // stiff and a wheel may lose its contact in a full step.
            let norm = |v: [f64; 2]| v[0].hypot(v[1]);
            let mut lambda = 1.0;
            loop {
                let trial = WheelsetPose {
                    z: pose.z - lambda * dz,
                    roll: pose.roll - lambda * dr,
                    ..pose
                };
                let rt = residual(&trial)?;
                if norm(rt) < norm(r) || lambda < 1e-4 {
                    (pose, r) = (trial, rt);
                    break;
                }
                lambda *= 0.5;
            }
        }
        Err(fail(format!(
            "loads stay {:.2e} / {:.2e} of Q0 off",
            r[0], r[1]
        )))
    }
}
