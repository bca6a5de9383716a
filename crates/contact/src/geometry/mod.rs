//! Contact geometry of a rigid wheelset on two rails.
//!
//! * [`WheelsetGeometry`] places the two wheel profiles on the axle and the
//!   two rail profiles on the track ([`TrackLayout`], [`WheelsetLayout`]).
//! * [`WheelsetGeometry::contacts`] is the direct search: for a pose
//!   ([`WheelsetPose`]) it returns every contact candidate on each wheel
//!   (tread, flange root, flange: two-point contact included) as
//!   [`ContactPoint`]s.
//! * [`WheelsetGeometry::rigid_pose`] and [`WheelsetGeometry::loaded_pose`]
//!   solve the vertical position and roll for a lateral shift and yaw.
//! * [`WheelsetGeometry::creepages`] turns the wheelset's motion into
//!   Kalker's creepages at a contact.
//! * [`ContactTable`] precomputes the wheel traces over roll for one yaw so
//!   the dynamic solver can look contacts up fast.
//!
//! # Method
//! A yawed wheel touches a straight rail not below its axle but where the
//! wheel surface normal is perpendicular to the track (x component zero).
//! For every point of the wheel profile this fixes the angle θ around the
//! wheel (the *contact locus*, e.g. Shabana, Zaazaa & Sugiyama, *Railroad
//! Vehicle Dynamics*, CRC 2008, ch. 4): with `R = Rz(psi) Rx(phi)`, the
//! outward normal `(sin θ, -r', -cos θ)` in wheelset axes (r' = dr/dy along
//! the axle) must satisfy `(R n)_x = 0`, i.e.
//! `cos psi sin θ - sin phi sin psi cos θ = -r' cos phi sin psi`.
//! The locus projected on the track cross-section is compared with the rail
//! profile by the vertical gap `g(s) = z_wheel - z_rail` along the wheel
//! profile; every local minimum is a contact candidate (equal slopes), the
//! normal separation is `g cos δ`. Minima whose hump between them stays below
//! zero (one connected interpenetration) or below 1 µm are merged, keeping
//! the deeper one.

mod kinematics;
mod patch;
mod rail_section;
mod search;
mod table;
mod wheelset;

pub use kinematics::WheelsetMotion;
pub use rail_section::{BlendedRail, MAX_SECTION_SAMPLES, RailHeights, RailSection};
pub use table::{ContactTable, RailOn, RailShift, TableSettings};
pub use wheelset::WheelsetGeometry;

use crate::error::ContactError;
use crate::hertz::{HertzContact, RelativeCurvature};
use crate::material::Elastic;
use crate::normal::{NormalContact, PatchModel, lateral_curvature};

/// Left or right wheel/rail, named looking in the running direction (+x).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Side {
    Left,
    Right,
}

impl Side {
    /// +1 for the left side (at +y), -1 for the right.
    pub fn sign(self) -> f64 {
        match self {
            Side::Left => 1.0,
            Side::Right => -1.0,
        }
    }

    /// Both sides, left first.
    pub const BOTH: [Side; 2] = [Side::Left, Side::Right];

    /// `"left"` or `"right"`.
    pub fn name(self) -> &'static str {
        match self {
            Side::Left => "left",
            Side::Right => "right",
        }
    }
}

/// The track: where the rails stand.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackLayout {
    /// Gauge (m) between the gauge faces, measured `gauge_height` below the
    /// top of the rail.
    pub gauge: f64,
    /// Depth of the gauge measuring point below the rail top (m).
    pub gauge_height: f64,
    /// Rail inclination toward the track centre (rad) applied to the rail
    /// profile (0 for a profile that is already inclined, as UIC60 of the
    /// Manchester benchmark).
    pub rail_cant: f64,
}

/// The wheelset: where the wheel profiles sit on the axle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelsetLayout {
    /// Flange back (back-to-back) distance (m).
    pub flange_back: f64,
    /// Rolling radius at the wheel profile origin (m).
    pub nominal_radius: f64,
    /// Distance from the back of the flange to the profile origin (m),
    /// 0.070 for the standard profiles.
    pub datum_from_back: f64,
}

/// Pose of the wheelset in track axes (see [`crate`] for signs).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelsetPose {
    /// Lateral shift of the centre (m), + left.
    pub y: f64,
    /// Vertical shift of the centre (m), + up; 0 with the wheel profile
    /// origins at rail-origin height.
    pub z: f64,
    /// Roll about +x (rad), + lifts the left wheel.
    pub roll: f64,
    /// Yaw about +z (rad), + nose to the left.
    pub yaw: f64,
}

/// One contact candidate on one wheel. Profile coordinates are in each
/// profile's own frame ([`crate::profile`]); track quantities in track axes.
///
/// For a patch that interpenetrates, the point (positions, angle, radius,
/// curvatures) is its reference point, the squared-interpenetration centroid
/// of the connected interpenetration (see `patch.rs`),
/// and `separation` is minus the deepest interpenetration (the Hertz
/// approach). For a candidate apart from the rail, the point is where the
/// gap is smallest and `separation` that gap.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactPoint {
    pub side: Side,
    /// Contact point on the wheel profile (m, profile frame).
    pub wheel_y: f64,
    pub wheel_z: f64,
    /// Contact point on the rail profile (m, rail frame, cant applied).
    pub rail_y: f64,
    pub rail_z: f64,
    /// Contact point in track axes (m): x is the lead distance ahead of the
    /// wheelset centre.
    pub position: [f64; 3],
    /// Contact angle δ (rad), positive when the normal force on the wheel
    /// pushes it toward the track centre.
    pub contact_angle: f64,
    /// Rolling radius at the contact (m).
    pub rolling_radius: f64,
    /// Lateral arm b: axial distance from the wheelset centre (m, > 0),
    /// in wheelset axes (paper eq. 6).
    pub lateral_arm: f64,
    /// Lead angle θ of the contact ahead of the wheel's lowest point (rad),
    /// around the axle (paper eq. 7, `th`); non-zero under yaw.
    pub lead_angle: f64,
    /// Wheel curvature along the rolling direction cos γ / r (1/m, Meusnier,
    /// γ the profile inclination in wheel axes).
    pub wheel_curvature_x: f64,
    /// Wheel profile curvature (1/m, convex positive).
    pub wheel_curvature_y: f64,
    /// Rail profile curvature (1/m, convex positive); the rail is straight
    /// along the track.
    pub rail_curvature_y: f64,
    /// Normal separation (m): positive a gap, negative an interpenetration.
    pub separation: f64,
    /// Lateral relative curvature of the parabola whose interpenetration
    /// has the same spread as this candidate's (1/m; `patch.rs`; measured 1 um
    /// below the smallest gap for a candidate apart from its rail). `None`
    /// for a candidate more than 1 mm from its rail.
    pub equivalent_lateral_curvature: Option<f64>,
}

impl ContactPoint {
    /// Interpenetration (m), zero when apart.
    pub fn penetration(&self) -> f64 {
        (-self.separation).max(0.0)
    }

    /// Relative curvatures for Hertz.
    pub fn relative_curvature(&self) -> RelativeCurvature {
        RelativeCurvature::from_curvatures(
            self.wheel_curvature_x,
            self.wheel_curvature_y,
            self.rail_curvature_y,
        )
    }

    /// The Hertzian contact at this point (an error where the profiles are
    /// conformal or concave there).
    pub fn hertz(&self, material: &Elastic) -> Result<HertzContact, ContactError> {
        HertzContact::new(self.relative_curvature(), material)
    }

    /// The normal contact model of this candidate: Hertz at the local
    /// curvatures, or the equivalent ellipse of its interpenetration region
    /// where that region is narrower than the local curvature implies
    /// ([`NormalContact::at`]).
    pub fn normal_contact(&self, material: &Elastic) -> Result<NormalContact, ContactError> {
        NormalContact::at(
            self.relative_curvature(),
            self.equivalent_lateral_curvature,
            material,
        )
    }

    /// The relative curvatures [`Self::normal_contact`] uses, and its model.
    pub fn patch_curvature(&self) -> (RelativeCurvature, PatchModel) {
        let local = self.relative_curvature();
        let (b, model) = lateral_curvature(local.b, self.equivalent_lateral_curvature);
        (RelativeCurvature { a: local.a, b }, model)
    }

    /// Unit normal on the wheel (from the rail into the wheel), track axes.
    pub fn normal(&self) -> [f64; 3] {
        let (s, c) = self.contact_angle.sin_cos();
        [0.0, -self.side.sign() * s, c]
    }

    /// Unit lateral tangent `y_c = n × x` of the contact frame, track axes
    /// (toward +y for a tread contact).
    pub fn lateral_tangent(&self) -> [f64; 3] {
        let (s, c) = self.contact_angle.sin_cos();
        [0.0, c, self.side.sign() * s]
    }
}
