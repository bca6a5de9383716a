//! Dynamic wheel climb and wheel jump (paper section 4.2, Figs. 9-13;
//! docs/paper.md section 4): the rigid wheelset of equations (4)-(7) with
//! inertia, at constant forward speed and yaw, on two rails each supported
//! elastically laterally and vertically, so that a wheel can lift, jump and
//! land.
//!
//! * [`DynamicConfig`] / [`DynamicModel`]: parameters ([`params`]) and loads
//!   and rail surface ([`excitation`]), the equations of motion ([`model`]);
//! * [`contact`]: the wheel/rail forces (contact crate: table lookup, Hertz,
//!   FASTSIM or Polach) with the geometry held between lookups;
//! * [`integrate`]: fixed-step RK4 ([`stability`] picks the step), the
//!   recorded [`Trace`];
//! * [`record`]: the trace as a criteria-core record (what `derail evaluate`
//!   reads); [`summary`]: the run evaluated by the criteria core (t0, Y/Q),
//!   rise, start of climb, effective time duration.
//!
//! Units SI, signs `derail_criteria::convention` (track axes x forward, y
//! left, z up; the left wheel is the flanging wheel).

#[cfg(test)]
mod conformal_tests;
pub mod contact;
pub mod derail;
pub mod error;
pub mod excitation;
mod held;
pub mod integrate;
pub mod lookup;
pub mod model;
pub mod params;
pub mod record;
pub mod stability;
pub mod state;
mod statics;
pub mod summary;
mod vector;

pub use contact::{ContactCache, ContactDetail, WheelForces};
pub use error::DynamicError;
pub use excitation::{Irregularity, Loads, Protuberance, Pulse, RailSurface, Rails, Ramp, Signal};
pub use integrate::{RunEnd, RunWork, Trace, WheelTrace};
pub use lookup::{CandidateMotion, ContactLookup, Lookup};
pub use model::{DynamicConfig, DynamicModel, TableCache};
pub use params::{
    ContactSettings, RailSupport, RefreshTolerance, Running, SolverSettings, WheelsetParams,
};
pub use state::{RailMotion, State};
pub use summary::{RunStatus, RunSummary, climb_start};
