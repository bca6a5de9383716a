//! Results: the critical state of one sweep point and how it was reached.

use super::geometry::FlangePlacement;
use super::limits::ReferenceLimits;
use super::loaded::{ContactLoad, LoadedContact};
use derail_contact::geometry::{Side, WheelsetPose};
use derail_contact::{CreepForces, Creepages};

/// How a sweep point ended. Only `Converged` and `Saturated` carry a state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PointStatus {
    /// The critical state was found.
    Converged,
    /// The imposed load exceeds what the critical state can take; the state
    /// is the saturated one. Single-contact analysis: X/Q beyond the largest
    /// |X/Q| the contact transmits (the state of that largest one).
    /// Wheelset analysis: Fy beyond the largest the critical state holds
    /// before the right wheel unloads (the state at that Fy).
    Saturated,
    /// No climb possible: the lateral forces pull the wheelset off the
    /// flanging rail (no equilibrium with the flange pressed on it), or the
    /// flange contact cannot carry a vertical load (wedged: its creep force
    /// down the flank at least cancels the lift of its normal force).
    NoFlangeContact,
    /// The equilibrium iteration did not converge.
    NotConverged,
    /// The critical pose could not be found.
    GeometryFailed,
}

impl PointStatus {
    /// The name written in result files.
    pub fn name(self) -> &'static str {
        match self {
            PointStatus::Converged => "converged",
            PointStatus::Saturated => "saturated",
            PointStatus::NoFlangeContact => "no_flange_contact",
            PointStatus::NotConverged => "not_converged",
            PointStatus::GeometryFailed => "geometry_failed",
        }
    }
}

/// One loaded contact at the critical state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactState {
    /// Contact angle in track axes (rad).
    pub contact_angle: f64,
    /// Wheel rolling radius at the contact (m).
    pub rolling_radius: f64,
    /// Lead angle theta around the axle (rad) and lead distance ahead of the
    /// wheelset centre (m).
    pub lead_angle: f64,
    pub lead: f64,
    /// Normal force N (N) and the Hertz semi-axes a (rolling direction), b (m).
    pub normal_force: f64,
    pub semi_axes: [f64; 2],
    pub creepages: Creepages,
    /// Creep forces on the wheel, contact frame (N, N m).
    pub creep_forces: CreepForces,
    /// Forces of the wheel on the rail, record convention
    /// (`derail_criteria::convention`): X along +x, Y toward the wheel's own
    /// rail (outward), Q pressing the rail down (N).
    pub x: f64,
    pub y: f64,
    pub q: f64,
}

impl ContactState {
    pub(crate) fn new(contact: &LoadedContact, load: &ContactLoad) -> Self {
        let p = &contact.point;
        let f = load.force;
        let outward = match p.side {
            Side::Left => -f[1],
            Side::Right => f[1],
        };
        Self {
            contact_angle: p.contact_angle,
            rolling_radius: p.rolling_radius,
            lead_angle: p.lead_angle,
            lead: p.position[0],
            normal_force: load.normal_force,
            semi_axes: [load.patch.a, load.patch.b],
            creepages: load.creepages,
            creep_forces: load.creep,
            x: -f[0],
            y: outward,
            q: f[2],
        }
    }
}

/// The critical state of incipient flange climb at one sweep point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CriticalState {
    /// Y/Q of the flanging wheel: the limit derailment quotient.
    pub yq: f64,
    /// X/Q of the flanging wheel.
    pub xq: f64,
    /// dQ/Q0 = (Q0 - Q_L)/Q0, Q0 = W/2 (wheelset analysis only).
    pub dq_q0: Option<f64>,
    /// Roll moment Mx about the wheelset's longitudinal axis that holds the
    /// state (N m, + lifts the left wheel; wheelset analysis only).
    pub roll_moment: Option<f64>,
    pub flange: ContactState,
    /// The non-flanging wheel's tread contact (wheelset analysis only).
    pub tread: Option<ContactState>,
    pub pose: WheelsetPose,
    pub placement: FlangePlacement,
}

/// One point of a sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct ClimbPoint {
    /// Angle of attack (rad).
    pub aoa: f64,
    /// Lateral force Fy at the mass centre (N, + toward the flanging wheel);
    /// `None` for the single-contact analysis.
    pub lateral_force: Option<f64>,
    /// Imposed X/Q (single-contact analysis).
    pub xq_imposed: Option<f64>,
    pub status: PointStatus,
    /// Nadal's value and eq. (2) at the point's pose (whenever the pose
    /// exists, whatever the status).
    pub limits: ReferenceLimits,
    /// Present for `Converged` and `Saturated`.
    pub state: Option<CriticalState>,
    /// Why a point has no state, or what saturated.
    pub detail: Option<String>,
    /// Equilibrium iterations (or creep-law evaluations of the X/Q search).
    pub iterations: usize,
}

impl ClimbPoint {
    pub(crate) fn failed(
        aoa: f64,
        lateral_force: Option<f64>,
        xq_imposed: Option<f64>,
        status: PointStatus,
        detail: String,
    ) -> Self {
        Self {
            aoa,
            lateral_force,
            xq_imposed,
            status,
            limits: ReferenceLimits::default(),
            state: None,
            detail: Some(detail),
            iterations: 0,
        }
    }

    pub(crate) fn with_limits(mut self, limits: ReferenceLimits) -> Self {
        self.limits = limits;
        self
    }
}
