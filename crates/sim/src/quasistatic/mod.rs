//! The quasi-static flange-climb limit (paper section 3.1; docs/paper.md
//! section 3).
//!
//! A rigid wheelset runs at constant speed with a fixed angle of attack psi
//! (yaw; + heads the left wheel toward its rail), under the axle load W and
//! a lateral force Fy at its mass centre (+ toward the left rail), a roll
//! moment Mx, and no torque about the axle. The left wheel is the flanging
//! wheel. In the critical state of incipient climb it touches its rail at
//! one point on the flange flank, its tread just unloaded; the right wheel
//! rests on its tread. Dropping the inertia terms of equations (4)-(7)
//! leaves nonlinear equations for that state, whose creep forces come from
//! FASTSIM (or Kalker's linear theory with Polach's saturation), all from
//! `derail-contact`.
//!
//! * [`ClimbModel::critical_geometry`]: the rigid pose and its contacts
//!   ([`geometry`]),
//! * [`ClimbModel::solve_wheelset`]: equilibrium of the wheelset, paper
//!   Fig. 2 ([`wheelset`]),
//! * [`ClimbModel::solve_single_contact`]: the flange contact alone at a
//!   given normal force with X/Q imposed, paper Fig. 3 ([`single_contact`]),
//! * [`ClimbModel::wheelset_sweep`], [`ClimbModel::single_contact_sweep`]:
//!   sweeps ([`sweep`]).
//!
//! Creepages follow from the rigid-body motion ([`kinematics`]); the
//! modelling choices are listed in `docs/validation.md`.

mod config;
mod error;
pub mod geometry;
pub mod kinematics;
pub mod limits;
mod loaded;
mod model;
mod newton;
mod pose_solver;
pub mod single_contact;
mod state;
pub mod sweep;
pub(crate) mod vec3;
pub mod wheelset;
mod wheelset_limits;

pub use config::{ClimbConfig, CreepModel, WheelPreset};
pub use error::SimError;
pub use geometry::{CriticalGeometry, FlangePlacement};
pub use kinematics::ContactKinematics;
pub use limits::ReferenceLimits;
pub use model::{ClimbModel, FLANK_INSET, FlankTarget};
pub use state::{ClimbPoint, ContactState, CriticalState, PointStatus};
pub use sweep::SweepOptions;
pub use wheelset::EquilibriumGuess;
