//! The dynamic model: a rigid wheelset on two elastically supported rails
//! (paper section 4.2, Fig. 9), its equations of motion, the initial state
//! and the wheel rise.
//!
//! # Equations of motion (track axes; forces on the wheelset)
//! Paper eqs. (4)-(7) in vector form, `F_s`, `M_s` the wrench of wheel `s`'s
//! contacts about the wheelset centre ([`super::contact`]):
//!
//! * (4) `m_w y'' = F_L.e_y + F_R.e_y + Fy(t)`,
//! * (5) `m_w z'' = F_L.e_z + F_R.e_z - W` (Fz = -W, gravity included),
//! * (6) `m_w i_wx^2 phi'' = (M_L + M_R).e_r + Mx(t)` about the wheelset's
//!   longitudinal axis `e_r = Rz(psi) e_x`,
//! * (7) `m_w i_wy^2 Omega' = (M_L + M_R).e_a` about the axle
//!   `e_a = Rz(psi) Rx(phi) e_y` (My = 0).
//!
//! `e_r` and `e_a` are orthogonal and the gyroscopic moment
//! `I_y Omega phi' (e_r x e_a)` points along the yaw axis, which the
//! constant-yaw constraint takes; so (6) and (7) are exact projections.
//! The quasi-static solver solves the same equations without the inertia
//! terms; projected on track axes to first order in psi and phi they are the
//! paper's scalar equations.
//!
//! Each rail `s` (mass `m_r`, paper Fig. 9), displacements from the
//! unloaded rail: `m_ry u_y'' = -F_s.e_y - kGy u_y - CGy u_y'` and
//! `m_rz u_z'' = -F_s.e_z - kGz u_z - CGz u_z'`.

use super::contact::{ContactCache, ContactWorld, WheelForces};
use super::error::DynamicError;
use super::excitation::{Loads, RailSurface};
use super::params::{ContactSettings, RailSupport, Running, SolverSettings, WheelsetParams};
use super::state::{RailMotion, State, ix};
use super::vector::{add, dot};
use crate::quasistatic::{ClimbConfig, ClimbModel};
use derail_contact::CreepMethod;
use derail_contact::geometry::{ContactTable, Side, TableSettings, WheelsetGeometry, WheelsetPose};
use derail_contact::profile::presets;
use std::collections::HashMap;
use std::sync::{Arc, Mutex};

/// Everything one dynamic run depends on.
#[derive(Debug, Clone, PartialEq)]
pub struct DynamicConfig {
    pub wheelset: WheelsetParams,
    pub running: Running,
    pub rail: RailSupport,
    pub contact: ContactSettings,
    pub loads: Loads,
    pub surface: RailSurface,
    pub solver: SolverSettings,
    /// Simulated time from t = 0 (s), after the settling phase.
    pub duration: f64,
    /// Lateral shift of the wheelset when settling starts (m, + left).
    pub initial_lateral: f64,
}

impl DynamicConfig {
    /// Checks every number.
    pub fn validate(&self) -> Result<(), DynamicError> {
        self.wheelset.validate()?;
        self.running.validate()?;
        self.rail.validate()?;
        self.solver.validate()?;
        self.surface.validate()?;
        self.loads.lateral.validate("lateral force Fy (N)")?;
        self.loads.roll_moment.validate("roll moment Mx (N m)")?;
        super::params::check("duration (s)", self.duration, false)?;
        if !(self.initial_lateral.is_finite() && self.initial_lateral.abs() < 0.02) {
            return Err(DynamicError::InvalidInput {
                name: "initial lateral shift (m)",
                value: self.initial_lateral,
                reason: "must lie within +-20 mm",
            });
        }
        Ok(())
    }
}

/// Time constant of the dynamic relaxation in the first half of settling (s).
const RELAX_TIME: f64 = 5e-3;

/// Roll range of the contact table (rad): a 35 mm rise of one wheel rolls
/// the wheelset by about 25 mrad.
const TABLE_ROLL: f64 = 0.05;
/// Roll step of the table (rad). In wheelset axes a wheel's contact locus
/// depends on roll only through the lead angle, which yaw brings in as
/// `sin(phi) sin(psi)` (contact crate, `geometry::table`): at |psi| <= 50
/// mrad that is linear in roll to 1e-6 rad over 10 mrad, so the table's
/// linear interpolation in roll is exact to that order (and exact at zero
/// yaw), at a fifth of the default table's cost.
const TABLE_ROLL_STEP: f64 = 0.01;

/// Contact tables shared between the cases of a sweep (one per preset and
/// angle of attack; building one takes tens of milliseconds).
#[derive(Debug, Default)]
pub struct TableCache(Mutex<HashMap<(&'static str, u64), Arc<ContactTable>>>);

impl TableCache {
    fn get(&self, model: &ClimbModel, yaw: f64) -> Result<Arc<ContactTable>, DynamicError> {
        let key = (model.config().wheel.name(), yaw.to_bits());
        if let Some(t) = self.0.lock().ok().and_then(|m| m.get(&key).cloned()) {
            return Ok(t);
        }
        let settings = TableSettings {
            roll_min: -TABLE_ROLL,
            roll_max: TABLE_ROLL,
            roll_step: TABLE_ROLL_STEP,
            ..TableSettings::default()
        };
        let table = Arc::new(ContactTable::build(model.geometry(), yaw, settings)?);
        if let Ok(mut m) = self.0.lock() {
            m.insert(key, table.clone());
        }
        Ok(table)
    }
}

/// A configured dynamic model, ready to run.
#[derive(Debug, Clone)]
pub struct DynamicModel {
    pub(crate) config: DynamicConfig,
    pub(crate) geometry: WheelsetGeometry,
    pub(crate) table: Arc<ContactTable>,
    pub(crate) law: CreepMethod,
    /// Nominal flange angle of the wheel profile (rad).
    pub(crate) flange_angle: f64,
    /// The static centred pose on rigid rails (Q0 per wheel).
    pub(crate) centred: WheelsetPose,
    /// Wheel datum heights above their rails at the static centred pose (m).
    rise_datum: [f64; 2],
    pub(crate) flange_tip: super::derail::FlangeOverCrown,
}

impl DynamicModel {
    /// Builds the geometry (through the quasi-static solver's model, so both
    /// see the same wheelset) and the contact table.
    pub fn new(config: DynamicConfig) -> Result<Self, DynamicError> {
        Self::with_tables(config, &TableCache::default())
    }

    /// As [`DynamicModel::new`], taking the contact table from `tables`.
    pub fn with_tables(config: DynamicConfig, tables: &TableCache) -> Result<Self, DynamicError> {
        config.validate()?;
        let climb = ClimbModel::new(ClimbConfig {
            friction: config.running.friction,
            axle_load: config.wheelset.axle_load(),
            creep: config.contact.creep,
            material: config.contact.material,
            flange_contact_radius: None,
            ..ClimbConfig::for_preset(config.wheelset.preset)
        })?;
        let table = tables.get(&climb, config.running.attack_angle)?;
        let flange_angle = presets::preset_wheel(config.wheelset.preset.name())
            .map_err(crate::quasistatic::SimError::from)?
            .flange_angle;
        let mut model = Self {
            law: config.contact.creep.method()?,
            geometry: climb.geometry().clone(),
            table,
            flange_angle,
            centred: WheelsetPose::default(),
            rise_datum: [0.0; 2],
            flange_tip: super::derail::FlangeOverCrown::of(climb.geometry()),
            config,
        };
        model.centred = model.static_pose(0.0)?;
        model.rise_datum = Side::BOTH.map(|side| model.datum_height(&model.centred, side));
        Ok(model)
    }

    pub fn config(&self) -> &DynamicConfig {
        &self.config
    }

    pub fn geometry(&self) -> &WheelsetGeometry {
        &self.geometry
    }

    /// Nominal flange angle of the wheel (rad), written into the record.
    pub fn flange_angle(&self) -> f64 {
        self.flange_angle
    }

    pub(crate) fn world(&self) -> ContactWorld<'_> {
        ContactWorld {
            lookup: &*self.table,
            geometry: &self.geometry,
            law: &self.law,
            shape_grid: self.config.contact.shape_grid,
            friction: self.config.running.friction,
            material: self.config.contact.material,
            surface: &self.config.surface,
            speed: self.config.running.speed,
            yaw: self.config.running.attack_angle,
            yaw_sin_cos: self.config.running.attack_angle.sin_cos(),
            yaw_rate: 0.0,
            flange_split: 0.5 * self.flange_angle,
        }
    }

    /// Height of `side`'s wheel datum point (the profile origin, at arm
    /// `l_w` and radius `r0`) above the rail origin height, for `pose`
    /// relative to undisplaced rails: `z + sigma l_w sin phi + r0 (1 - cos phi)`.
    fn datum_height(&self, pose: &WheelsetPose, side: Side) -> f64 {
        let l = self.geometry.wheel_origin();
        let r0 = self.geometry.layout().nominal_radius;
        pose.z + side.sign() * l * pose.roll.sin() + r0 * (1.0 - pose.roll.cos())
    }

    /// Height of `side`'s wheel datum point above its rail (m): above the
    /// rail mass displacement plus the running-surface height under the
    /// wheelset centre, from the static centred state. The wheel rise Z of
    /// a run is this height less its value at t = 0 ([`super::Trace`]).
    pub fn wheel_height(&self, s: &State, t: f64, side: Side) -> f64 {
        let pose = WheelsetPose {
            y: s.y(),
            z: s.z(),
            roll: s.roll(),
            yaw: self.config.running.attack_angle,
        };
        let (h, _) = self
            .config
            .surface
            .height_slope(side, self.config.running.speed * t);
        let k = (side == Side::Right) as usize;
        self.datum_height(&pose, side) - s.rail(side).vertical - h - self.rise_datum[k]
    }

    /// The start of settling: the static pose at the initial lateral shift,
    /// each rail deflected statically by its wheel's contact force, the
    /// wheelset rolling freely at the load-weighted rolling radius.
    pub fn initial_state(&self) -> Result<State, DynamicError> {
        let pose = if self.config.initial_lateral == 0.0 {
            self.centred
        } else {
            self.static_pose(self.config.initial_lateral)?
        };
        let material = self.config.contact.material;
        let mut force = [[0.0; 3]; 2];
        let (mut nr, mut n_sum) = (0.0, 0.0);
        for c in self.geometry.contacts(&pose, 0.0) {
            let n = c.normal_contact(&material)?.normal_force(c.penetration());
            let k = (c.side == Side::Right) as usize;
            force[k] = add(force[k], c.normal().map(|v| n * v));
            nr += n * c.rolling_radius;
            n_sum += n;
        }
        if n_sum <= 0.0 {
            return Err(DynamicError::Run {
                t: -self.config.solver.settle,
                detail: "the static pose has no loaded contact".into(),
            });
        }
        let rail = &self.config.rail;
        let mut s = State::zero();
        let mut rails = [RailMotion::default(); 2];
        for (k, side) in Side::BOTH.into_iter().enumerate() {
            rails[k].lateral = -force[k][1] / rail.lateral_stiffness;
            rails[k].vertical = -force[k][2] / rail.vertical_stiffness;
            s.set_rail(side, rails[k]);
        }
        let l = self.geometry.wheel_origin();
        s.0[ix::Y] = pose.y + 0.5 * (rails[0].lateral + rails[1].lateral);
        s.0[ix::Z] = pose.z + 0.5 * (rails[0].vertical + rails[1].vertical);
        s.0[ix::ROLL] = pose.roll + (rails[0].vertical - rails[1].vertical) / (2.0 * l);
        s.0[ix::SPIN] = self.config.running.speed / (nr / n_sum);
        Ok(s)
    }

    /// The loaded contacts at state `s`, time `t` (a fresh geometry lookup).
    pub fn contact_details(
        &self,
        s: &State,
        t: f64,
    ) -> Result<Vec<super::contact::ContactDetail>, DynamicError> {
        self.held_contact_details((s, t), (s, t))
    }

    /// The loaded contacts at state `s`, time `t`, from the geometry looked
    /// up at `lookup` and held (`dynamic::held`) to `s`: how far the held
    /// geometry drifts from a fresh lookup.
    pub fn held_contact_details(
        &self,
        lookup: (&State, f64),
        (s, t): (&State, f64),
    ) -> Result<Vec<super::contact::ContactDetail>, DynamicError> {
        let world = self.world();
        let mut cache = ContactCache::new(super::params::RefreshTolerance {
            lateral: f64::INFINITY,
            roll: f64::INFINITY,
            vertical: f64::INFINITY,
            normal_rotation: f64::INFINITY,
            radius: f64::INFINITY,
        });
        let failed = |detail: String| DynamicError::Run { t, detail };
        cache.update(&world, lookup.0, lookup.1).map_err(failed)?;
        cache.details(&world, s, t).map_err(failed)
    }

    /// Time derivative of the state and the wheels' wrenches at `t`.
    pub(crate) fn derivatives(
        &self,
        world: &ContactWorld,
        cache: &ContactCache,
        t: f64,
        s: &State,
    ) -> Result<(State, [WheelForces; 2]), String> {
        let wheels = cache.forces(world, s)?;
        let c = &self.config;
        let (f, m) = (
            add(wheels[0].force, wheels[1].force),
            add(wheels[0].moment, wheels[1].moment),
        );
        let (sp, cp) = world.yaw_sin_cos;
        let (sf, cf) = s.roll().sin_cos();
        let roll_axis = [cp, sp, 0.0];
        let axle = [-cf * sp, cf * cp, sf];
        let w = &c.wheelset;
        let mut d = State::zero();
        d.0[ix::Y] = s.vy();
        d.0[ix::Z] = s.vz();
        d.0[ix::ROLL] = s.roll_rate();
        d.0[ix::VY] = (f[1] + c.loads.lateral.value(t)) / w.mass;
        d.0[ix::VZ] = (f[2] - w.axle_load()) / w.mass;
        d.0[ix::VROLL] = (dot(m, roll_axis) + c.loads.roll_moment.value(t)) / w.roll_inertia();
        if t < -0.5 * c.solver.settle {
            // Dynamic relaxation during the first half of settling: the
            // wheelset's lateral, vertical and roll rates decay with time
            // constant RELAX_TIME on top of the physics, so it comes to its
            // (steady, creeping) equilibrium quickly; the second half is
            // free, so t = 0 starts from the model's own equilibrium.
            for i in [ix::VY, ix::VZ, ix::VROLL] {
                d.0[i] -= s.0[i] / RELAX_TIME;
            }
        }
        d.0[ix::SPIN] = dot(m, axle) / w.spin_inertia();
        for (k, side) in Side::BOTH.into_iter().enumerate() {
            d.set_rail(
                side,
                rail_acceleration(&c.rail, s.rail(side), wheels[k].force),
            );
        }
        Ok((d, wheels))
    }
}

/// The rail's rates and accelerations under the reaction `-force`.
pub(crate) fn rail_acceleration(p: &RailSupport, r: RailMotion, force: [f64; 3]) -> RailMotion {
    RailMotion {
        lateral: r.lateral_rate,
        vertical: r.vertical_rate,
        lateral_rate: (-force[1]
            - p.lateral_stiffness * r.lateral
            - p.lateral_damping * r.lateral_rate)
            / p.lateral_mass,
        vertical_rate: (-force[2]
            - p.vertical_stiffness * r.vertical
            - p.vertical_damping * r.vertical_rate)
            / p.vertical_mass,
    }
}
