//! Wheel/rail contact mechanics for derail: profiles, contact geometry of a
//! wheelset on two rails, Hertz's normal contact, Kalker's linear creep theory,
//! FASTSIM (Kalker's simplified theory) and Polach's fast saturation law.
//!
//! Pure numerics: functions take plain structs and return plain structs; the
//! only I/O is reading profile files ([`profile::read_profile`]).
//!
//! # Units
//! SI throughout (m, N, Pa, rad). Profile files are read in millimetres and
//! converted at the edge.
//!
//! # Frames and signs (stated once, used everywhere)
//! * **Track axes** follow `derail_criteria::convention`: `x` forward, `y` to
//!   the left, `z` up. The wheelset pose ([`geometry::WheelsetPose`]) is its
//!   lateral shift `y` (+ left), vertical shift `z` (+ up, zero when both wheel
//!   profile origins are at rail-origin height), roll `phi` about `+x`
//!   (positive lifts the left wheel) and yaw `psi` about `+z` (positive turns
//!   the nose to the left).
//! * **Profile coordinates** ([`profile::Profile`]): each profile in its own
//!   frame, `y` positive toward the *field side* (away from the flange or the
//!   gauge face), `z` positive *up*, origin at the wheel's tread datum (70 mm
//!   from the back of the flange for the standard profiles) or at the rail's
//!   reference point. The same numbers describe a left and a right wheel; the
//!   right side is the mirror image. (CONTACT's `ycp_w`, `ycp_r` columns use
//!   this frame for the right side and its mirror for the left side, and `z`
//!   down.)
//! * **Contact frame** of one patch ([`geometry::ContactPoint`]): `x_c` along
//!   the rolling direction, `n` the rail's outward normal (pointing into the
//!   wheel), `y_c = n × x_c` in the tangent plane, toward `+y` of the track
//!   for a tread contact. Right-handed.
//! * **Creepages** ([`creep::Creepages`]): `xi = (v_wheel - v_rail)·x_c / V`,
//!   `eta = (v_wheel - v_rail)·y_c / V` (dimensionless), spin
//!   `phi = (w_wheel - w_rail)·n / V` (1/m), with `V` the rolling speed.
//! * **Creep forces** ([`creep::CreepForces`]): forces and the spin moment
//!   exerted **on the wheel**, in the contact frame: `Fx`, `Fy` (N), `Mz`
//!   (N m) about `n` through the patch centre. Small-creepage limit
//!   (Kalker's linear theory, `c² = a b`):
//!   `Fx = -G c² C11 xi`, `Fy = -G c² C22 eta - G c³ C23 phi`,
//!   `Mz = G c³ C23 eta - G c⁴ C33 phi`. These are the signs of CONTACT's
//!   `creep_hertz_*.csv` rows (a proper rotation of CONTACT's frame into ours
//!   leaves the law unchanged), checked by the tests.
//! * **Contact angle** `delta` of a patch: the angle of the normal from the
//!   vertical, positive when the normal force on the wheel pushes it toward
//!   the track centre (the tread cone and a flange contact both give
//!   `delta > 0`).

pub mod creep;
pub mod elliptic;
pub mod error;
pub mod geometry;
pub mod hertz;
pub mod kalker;
pub mod material;
pub mod normal;
pub mod profile;
mod roots;

pub use creep::{ContactPatch, CreepForces, CreepLaw, CreepMethod, Creepages, TractionBound};
pub use error::ContactError;
pub use hertz::{HertzContact, HertzPatch, RelativeCurvature};
pub use kalker::KalkerCoefficients;
pub use material::Elastic;
pub use normal::{NormalContact, PatchModel};
