//! The wheelset analysis (paper Fig. 2): equilibrium of the rigid wheelset
//! in the critical pose under the axle load W, the lateral force Fy and the
//! roll moment Mx, with no torque about the axle.
//!
//! Paper equations (4)-(7) without inertia terms, in vector form (track
//! axes, forces on the wheelset; `F_i`, `M_i` from [`super::loaded`]):
//!
//! * (4) `sum F_i . e_y + Fy = 0`,
//! * (5) `sum F_i . e_z - W = 0`,
//! * (7) `sum M_i . e_a = 0` (My = 0: free rotation about the axle `e_a`;
//!   this fixes the wheelset's rotation speed kappa, hence the longitudinal
//!   creepages),
//! * (6) `Mx = -sum M_i . e_x'` about the wheelset's own longitudinal axis
//!   `e_x' = Rz(psi) e_x` (the roll moment needed; explicit).
//!
//! Projected on track axes to first order in psi and phi these are the
//! paper's scalar equations (the `- X r psi` terms of (6), the `- Y r phi`
//! and `Q r theta` terms of (7)); the tests check that.
//!
//! Unknowns: the flange normal force, the right tread normal force and
//! kappa, scaled as `N / W` and `kappa r0`; damped Newton with a
//! forward-difference Jacobian. The flanging wheel's tread carries nothing
//! (the critical state). A solution needs both normal forces positive; when
//! the flange force is driven to zero the lateral forces pull the wheelset
//! off the flanging rail and the point is [`PointStatus::NoFlangeContact`].

use super::error::SimError;
use super::geometry::CriticalGeometry;
use super::kinematics::{axle_direction, roll_axis};
use super::limits::ReferenceLimits;
use super::loaded::{ContactLoad, ContactModel, LoadedContact};
use super::model::ClimbModel;
use super::newton::{NewtonOutcome, NewtonSettings, damped_newton};
use super::state::{ClimbPoint, ContactState, CriticalState, PointStatus};
use super::vec3::{Vec3, add, dot};
use super::wheelset_limits::Branch;

/// Lower bound of a scaled normal force N / W while iterating.
pub(crate) const MIN_LOAD_SHARE: f64 = 1e-7;
/// Residual tolerance (scaled by W and W r0).
pub(crate) const TOLERANCE: f64 = 1e-10;

/// A converged solution, usable as the start of a neighbouring point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EquilibriumGuess(pub(crate) [f64; 3]);

/// The equilibrium equations of one point, ready to iterate.
#[derive(Clone, Copy)]
pub(crate) struct WheelsetSystem<'a> {
    flange: LoadedContact,
    tread: LoadedContact,
    model: ContactModel<'a>,
    axle: Vec3,
    pub(crate) axle_load: f64,
    radius: f64,
    pub(crate) fy: f64,
}

impl WheelsetSystem<'_> {
    /// The loads at scaled unknowns `u = (N_flange / W, N_tread / W, kappa r0)`.
    fn loads(&self, u: &[f64; 3]) -> Option<(ContactLoad, ContactLoad)> {
        let (w, kappa) = (self.axle_load, u[2] / self.radius);
        Some((
            self.flange.load(&self.model, u[0] * w, kappa).ok()?,
            self.tread.load(&self.model, u[1] * w, kappa).ok()?,
        ))
    }

    /// Residuals of (4), (5), (7), scaled by W and W r0; the lateral one is
    /// the net push toward the flanging rail that the flange must take.
    pub(crate) fn residual(&self, u: &[f64; 3]) -> Option<[f64; 3]> {
        let (a, b) = self.loads(u)?;
        let (f, m) = (add(a.force, b.force), add(a.moment, b.moment));
        let w = self.axle_load;
        // Without friction no creep force acts and (7) holds at any kappa:
        // take the tread's free rolling.
        let spin_balance = if self.model.friction == 0.0 {
            u[2] - self.radius * self.tread.kinematics.free_rolling()
        } else {
            dot(m, self.axle) / (w * self.radius)
        };
        Some([(f[1] + self.fy) / w, (f[2] - w) / w, spin_balance])
    }

    /// The same system under another lateral force `fy` (N).
    pub(crate) fn with_fy(&self, fy: f64) -> Self {
        Self { fy, ..*self }
    }

    pub(crate) fn newton(&self, start: [f64; 3]) -> Option<NewtonOutcome> {
        damped_newton(|u| self.residual(u), start, &SETTINGS)
    }

    /// The balance with the flange unloaded (vertical and axle moment only):
    /// its solution and the lateral residual there, i.e. the push toward the
    /// flanging rail left for the flange (must be positive for contact).
    fn without_flange(&self) -> Option<([f64; 3], f64)> {
        let reduced = |u: &[f64; 3]| {
            let r = self.residual(u)?;
            Some([u[0] - MIN_LOAD_SHARE, r[1], r[2]])
        };
        let start = [
            MIN_LOAD_SHARE,
            1.0,
            self.radius / self.tread.point.rolling_radius,
        ];
        let out = damped_newton(reduced, start, &SETTINGS)?;
        out.converged
            .then(|| (out.x, self.residual(&out.x).map_or(f64::NAN, |r| r[0])))
    }
}

pub(crate) const SETTINGS: NewtonSettings = NewtonSettings {
    tolerance: TOLERANCE,
    max_iterations: 60,
    steps: [1e-7, 1e-7, 1e-9],
    lower: [MIN_LOAD_SHARE, MIN_LOAD_SHARE, 0.5],
};

impl ClimbModel {
    /// The critical state of the wheelset in the pose `geom` under lateral
    /// force `fy` (N, + toward the flanging wheel), from `guess` or from an
    /// estimate after eq. (2). When the iteration fails, the balance without
    /// flange force tells whether the flange can be loaded at all
    /// ([`PointStatus::NoFlangeContact`] if not); if it can, the iteration is
    /// restarted from that lightly loaded state; failing that, the state is
    /// sought on the branch of states over the flange load, and an Fy beyond
    /// the largest the branch holds is [`PointStatus::Saturated`]
    /// (`wheelset_limits.rs`).
    pub fn solve_wheelset(
        &self,
        geom: &CriticalGeometry,
        fy: f64,
        guess: Option<EquilibriumGuess>,
    ) -> (ClimbPoint, Option<EquilibriumGuess>) {
        let w = self.config.axle_load;
        let limits = ReferenceLimits::at(geom, self.config.friction, Some(fy / w));
        let fail = |status, detail: String| {
            ClimbPoint::failed(geom.aoa, Some(fy), None, status, detail).with_limits(limits)
        };
        if !fy.is_finite() {
            return (
                fail(
                    PointStatus::NotConverged,
                    format!("lateral force Fy = {fy} is not finite"),
                ),
                None,
            );
        }
        let system = match self.wheelset_system(geom, fy) {
            Ok(s) => s,
            Err(e) => return (fail(PointStatus::GeometryFailed, e.to_string()), None),
        };
        let start = guess.map_or_else(|| self.equilibrium_estimate(geom, fy), |g| g.0);
        let first = system.newton(start);
        let mut out = first.filter(|o| o.converged);
        if out.is_none() {
            match system.without_flange() {
                Some((_, push)) if push <= 0.0 => {
                    let detail = format!(
                        "the tread's creep force and Fy pull the wheelset off the flanging rail (net push {:.3} kN toward it with the flange unloaded)",
                        push * self.config.axle_load / 1e3
                    );
                    return (fail(PointStatus::NoFlangeContact, detail), None);
                }
                Some((u, _)) => out = system.newton([1e-3, u[1], u[2]]).filter(|o| o.converged),
                None => {}
            }
        }
        if out.is_none() {
            match system.along_branch(start[2]) {
                Branch::Solved(o) => out = Some(o),
                Branch::Beyond(fy_max, at_max) if fy > fy_max => {
                    return (
                        self.saturated(&system, geom, fy, fy_max, &at_max, limits),
                        None,
                    );
                }
                Branch::Beyond(..) | Branch::Lost => {}
            }
        }
        let Some(out) = out else {
            let detail = first.map_or_else(
                || "the creep law could not be evaluated at the start".to_string(),
                |o| {
                    let r = o.residual;
                    format!(
                        "the equilibrium iteration did not converge (residuals {:.2e} {:.2e} {:.2e} after {} iterations; restarts from a lightly loaded flange and along the branch of states over the flange load failed too)",
                        r[0], r[1], r[2], o.iterations
                    )
                },
            );
            return (fail(PointStatus::NotConverged, detail), None);
        };
        match self.wheelset_state(&system, geom, &out) {
            Ok(state) => {
                let point = ClimbPoint {
                    aoa: geom.aoa,
                    lateral_force: Some(fy),
                    xq_imposed: None,
                    status: PointStatus::Converged,
                    limits,
                    state: Some(state),
                    detail: None,
                    iterations: out.iterations,
                };
                (point, Some(EquilibriumGuess(out.x)))
            }
            Err((status, detail)) => (fail(status, detail), None),
        }
    }

    /// The point of an Fy beyond the largest the critical state holds,
    /// `fy_max` with the solution `at_max` (`wheelset_limits.rs`).
    fn saturated(
        &self,
        system: &WheelsetSystem,
        geom: &CriticalGeometry,
        fy: f64,
        fy_max: f64,
        at_max: &NewtonOutcome,
        limits: ReferenceLimits,
    ) -> ClimbPoint {
        let detail = format!(
            "Fy = {:.3} kN exceeds the largest lateral force the critical state holds, {:.3} kN, at which the right wheel carries no load (the flanging wheel takes the whole axle load at its limit and climbs under any larger Fy whatever the roll moment); the state given is at {:.3} kN",
            fy / 1e3,
            fy_max / 1e3,
            fy_max / 1e3
        );
        let fail = |status, detail: String| {
            ClimbPoint::failed(geom.aoa, Some(fy), None, status, detail).with_limits(limits)
        };
        match self.wheelset_state(&system.with_fy(fy_max), geom, at_max) {
            Ok(state) => ClimbPoint {
                aoa: geom.aoa,
                lateral_force: Some(fy),
                xq_imposed: None,
                status: PointStatus::Saturated,
                limits,
                state: Some(state),
                detail: Some(detail),
                iterations: at_max.iterations,
            },
            Err((status, why)) => fail(status, format!("{detail}; but there: {why}")),
        }
    }

    fn wheelset_system(
        &self,
        geom: &CriticalGeometry,
        fy: f64,
    ) -> Result<WheelsetSystem<'_>, SimError> {
        let (g, material) = (&self.geometry, self.config.material);
        Ok(WheelsetSystem {
            flange: LoadedContact::new(g, geom.flange, &geom.pose, &material)?,
            tread: LoadedContact::new(g, geom.tread, &geom.pose, &material)?,
            model: self.contact_model(),
            axle: axle_direction(geom.pose.yaw, geom.pose.roll),
            axle_load: self.config.axle_load,
            radius: self.nominal_radius(),
            fy,
        })
    }

    /// The critical state at a converged solution.
    fn wheelset_state(
        &self,
        system: &WheelsetSystem,
        geom: &CriticalGeometry,
        out: &NewtonOutcome,
    ) -> Result<CriticalState, (PointStatus, String)> {
        let (a, b) = system
            .loads(&out.x)
            .expect("evaluated during the iteration");
        let flange = ContactState::new(&system.flange, &a);
        let tread = ContactState::new(&system.tread, &b);
        if flange.q <= 0.0 {
            let detail =
                "the flange contact's vertical force is not positive (wedged flange: no climb)";
            return Err((PointStatus::NoFlangeContact, detail.to_string()));
        }
        let q0 = 0.5 * self.config.axle_load;
        Ok(CriticalState {
            yq: flange.y / flange.q,
            xq: flange.x / flange.q,
            dq_q0: Some((q0 - flange.q) / q0),
            roll_moment: Some(-dot(add(a.moment, b.moment), roll_axis(geom.pose.yaw))),
            flange,
            tread: Some(tread),
            pose: geom.pose,
            placement: geom.placement,
        })
    }

    pub(crate) fn contact_model(&self) -> ContactModel<'_> {
        ContactModel {
            law: &self.law,
            friction: self.config.friction,
            material: self.config.material,
            spin: self.config.spin,
        }
    }

    /// Start of the iteration: the lateral balance of eq. (2) with creep
    /// force ratios guessed from the angle of attack (saturated beyond about
    /// 2 mrad; the flange's spin force taken as 0.4 mu at zero).
    fn equilibrium_estimate(&self, geom: &CriticalGeometry, fy: f64) -> [f64; 3] {
        let (mu, w) = (self.config.friction, self.config.axle_load);
        let share = |offset: f64| mu * (offset + geom.aoa / 2e-3).clamp(-1.0, 1.0);
        let (fl, fr) = (share(0.4), share(0.0));
        let (sl, cl) = geom.flange.contact_angle.sin_cos();
        let (sr, cr) = geom.tread.contact_angle.sin_cos();
        let (tl, tr) = (sl / cl, sr / cr);
        let ll = (tl - fl) / (1.0 + fl * tl);
        let lr = (tr + fr) / (1.0 - fr * tr);
        let ql = ((fy + lr * w) / (ll + lr)).clamp(0.02 * w, 0.98 * w);
        let kappa = 2.0 / (geom.flange.rolling_radius + geom.tread.rolling_radius);
        [
            ql / (cl + fl * sl) / w,
            (w - ql) / (cr - fr * sr) / w,
            kappa * self.nominal_radius(),
        ]
    }
}
