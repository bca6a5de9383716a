//! The fixed time step, from the fastest rates of the linearised model.
//!
//! The classical Runge-Kutta method (RK4) is stable for `h |lambda| < 2.78`
//! on the negative real axis and `h omega < 2.83` on the imaginary axis
//! (e.g. Hairer & Wanner, *Solving ODEs II*, section IV.2, stability
//! domains of explicit RK methods). The stiffest parts of the model are:
//!
//! * a rail mass on the Hertz contact spring in parallel with its support,
//!   `omega = sqrt((k_H + kG) / m_r)`, with `k_H = 1.5 N / delta` the
//!   Hertzian contact stiffness at an impact load of 3 Q0;
//! * creep damping of a rail mass: a contact in its linear range resists
//!   relative lateral velocity with `c = G c^2 C22 / V` (Kalker's linear
//!   theory), a rate `c / m_ry`, which grows as the speed falls;
//! * creep damping of the wheelset's rotation: `2 G c^2 C11 r^2 / (V I_y)`.
//!
//! The step is `min(0.1 ms, 1 / lambda_max)`, a safety factor of about 2.8
//! on the stability limit; the 0.1 ms cap resolves the 0.4-0.7 kHz contact
//! modes with more than 14 steps per period, which keeps RK4's phase and
//! amplitude errors far below the 1 % that the step-halving test allows.

use super::error::DynamicError;
use super::model::DynamicModel;
use derail_contact::KalkerCoefficients;
use derail_contact::geometry::Side;

/// Upper bound of the automatic step (s).
pub const MAX_STEP: f64 = 1e-4;

/// The fastest rates of the model at its static state (1/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rates {
    pub rail_vertical_contact: f64,
    pub rail_lateral_contact: f64,
    pub rail_creep_damping: f64,
    pub spin_creep_damping: f64,
}

impl Rates {
    pub fn max(&self) -> f64 {
        self.rail_vertical_contact
            .max(self.rail_lateral_contact)
            .max(self.rail_creep_damping)
            .max(self.spin_creep_damping)
    }
}

impl DynamicModel {
    /// The rates of [`Rates`] from the tread contact of the static centred
    /// pose.
    pub fn rates(&self) -> Result<Rates, DynamicError> {
        let c = &self.config;
        let q0 = c.wheelset.static_wheel_load;
        let pose = self.centred;
        let tread = self
            .geometry
            .side_contacts(Side::Right, &pose, 0.0)
            .into_iter()
            .min_by(|a, b| a.separation.total_cmp(&b.separation))
            .ok_or_else(|| DynamicError::Run {
                t: 0.0,
                detail: "no tread contact in the static pose".into(),
            })?;
        let hertz = tread.normal_contact(&c.contact.material)?;
        let k_h = hertz.stiffness(hertz.approach(3.0 * q0));
        let patch = hertz.patch(q0)?;
        let g = c.contact.material.shear_modulus;
        let kalker = KalkerCoefficients::interpolate(patch.a / patch.b, c.contact.material.poisson);
        let gc2 = g * patch.a * patch.b;
        let r = &c.rail;
        let v = c.running.speed;
        Ok(Rates {
            rail_vertical_contact: ((k_h + r.vertical_stiffness) / r.vertical_mass).sqrt(),
            rail_lateral_contact: ((k_h + r.lateral_stiffness) / r.lateral_mass).sqrt(),
            rail_creep_damping: gc2 * kalker.c22 / v / r.lateral_mass.min(r.vertical_mass),
            spin_creep_damping: 2.0 * gc2 * kalker.c11 * tread.rolling_radius.powi(2)
                / (v * c.wheelset.spin_inertia()),
        })
    }

    /// The time step of a run: the configured one, or
    /// `min(MAX_STEP, 1 / lambda_max)`.
    pub fn time_step(&self) -> Result<f64, DynamicError> {
        match self.config.solver.time_step {
            Some(dt) => Ok(dt),
            None => Ok(MAX_STEP.min(1.0 / self.rates()?.max())),
        }
    }
}
