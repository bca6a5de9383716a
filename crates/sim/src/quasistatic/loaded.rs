//! One loaded contact of the critical state: its patch (Hertz, or the
//! contact crate's equivalent ellipse where the profiles are conformal),
//! creepages, creep forces, and the force and moment it puts on the
//! wheelset.
//!
//! Rail-on-wheel force in track axes (contact crate frames):
//! `F = N n + Fx e_x + Fy y_c`, with `n` the normal into the wheel and `y_c`
//! the lateral tangent (up the flank at the left flange contact); its moment
//! about the wheelset centre `rho x F + Mz n` (Mz the spin moment of the creep
//! law, zero when the law has none).

use super::error::SimError;
use super::kinematics::ContactKinematics;
use super::vec3::{Vec3, add, combine, cross, scale};
use derail_contact::geometry::{ContactPoint, WheelsetGeometry, WheelsetPose};
use derail_contact::{
    ContactPatch, CreepForces, CreepLaw, CreepMethod, Creepages, Elastic, HertzPatch, NormalContact,
};

/// A contact point prepared for repeated force evaluation.
#[derive(Debug, Clone, Copy)]
pub(crate) struct LoadedContact {
    pub point: ContactPoint,
    /// Normal contact law: Hertz, or the equivalent ellipse of a conformal
    /// patch.
    normal_law: NormalContact,
    /// From the wheelset centre to the contact (m, track axes).
    pub rho: Vec3,
    pub normal: Vec3,
    pub lateral: Vec3,
    pub kinematics: ContactKinematics,
}

/// One evaluation of a loaded contact.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ContactLoad {
    pub normal_force: f64,
    pub patch: HertzPatch,
    pub creepages: Creepages,
    pub creep: CreepForces,
    /// Rail-on-wheel force (N) and its moment about the wheelset centre
    /// (N m), track axes.
    pub force: Vec3,
    pub moment: Vec3,
}

/// What the contacts share: the creep law, friction, material, spin switch.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ContactModel<'a> {
    pub law: &'a CreepMethod,
    pub friction: f64,
    pub material: Elastic,
    pub spin: bool,
}

impl LoadedContact {
    /// Prepares `point` of the wheelset at `pose`.
    pub fn new(
        geometry: &WheelsetGeometry,
        point: ContactPoint,
        pose: &WheelsetPose,
        material: &Elastic,
    ) -> Result<Self, SimError> {
        let centre = [0.0, pose.y, geometry.layout().nominal_radius + pose.z];
        let p = point.position;
        Ok(Self {
            point,
            normal_law: point.normal_contact(material)?,
            rho: [p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]],
            normal: point.normal(),
            lateral: point.lateral_tangent(),
            kinematics: ContactKinematics::new(geometry, &point, pose)?,
        })
    }

    /// The contact loaded with normal force `n` (N, > 0) at wheelset
    /// rotation `kappa` (1/m).
    pub fn load(&self, m: &ContactModel, n: f64, kappa: f64) -> Result<ContactLoad, SimError> {
        let patch = self.normal_law.patch(n)?;
        let contact = ContactPatch::from_hertz(&patch, m.friction, m.material)?;
        let creepages = self.kinematics.creepages(kappa, m.spin);
        let creep = m.law.forces(&contact, &creepages);
        Ok(self.with_forces(n, patch, creepages, creep))
    }

    /// Assembles the wrench for given creep forces.
    pub fn with_forces(
        &self,
        n: f64,
        patch: HertzPatch,
        creepages: Creepages,
        creep: CreepForces,
    ) -> ContactLoad {
        let force = combine(
            n,
            self.normal,
            creep.fx,
            [1.0, 0.0, 0.0],
            creep.fy,
            self.lateral,
        );
        let spin_moment = scale(creep.mz.unwrap_or(0.0), self.normal);
        ContactLoad {
            normal_force: n,
            patch,
            creepages,
            creep,
            force,
            moment: add(cross(self.rho, force), spin_moment),
        }
    }
}
