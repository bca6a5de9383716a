//! The single-contact analysis (paper Fig. 3): the flange contact alone at a
//! given normal force N, with the longitudinal force ratio X/Q imposed.
//!
//! # How X/Q is imposed
//! As driving or braking would: by the wheel's rotation speed. The
//! creepages stay those of the rigid yawed wheel ([`super::kinematics`]),
//! affine in `kappa = Omega / V`; the longitudinal creepage xi fixes kappa,
//! and xi is searched so that the contact's `X/Q = -Fx_track / Fz_track`
//! (wheel-on-rail X over Q) equals the target. X > 0 (braking: the wheel
//! pushes the rail forward) needs xi > 0. The search covers `|xi| <= 1`:
//! from free rolling to the locked wheel (xi = 1: no rotation, so no lateral
//! or spin creepage left) when braking, and to a wheel turning at twice the
//! rolling speed (xi = -1) when driving. The first root from xi = 0 is taken
//! (the state reached first as the torque grows).
//!
//! # A wedged flange
//! Where the lateral creep force points down the flank (negative angle of
//! attack) and the contact slides, the contact force on the wheel points
//! down once `mu tan(delta) >= 1`: the flange holds the wheel on its rail
//! whatever Y, and there is no critical state of climb. Such a point is
//! [`PointStatus::NoFlangeContact`] with that reason, as the wheelset
//! analysis reports a wedged flange.
//!
//! # Beyond what the contact can transmit
//! |X/Q| is bounded: at full longitudinal saturation `|X| -> mu N`, the
//! lateral creep force vanishes and `|X/Q| -> mu / cos a` (0.6 at 60 deg,
//! mu = 0.3) while `Y/Q -> tan a`. A target above the largest |X/Q| over the
//! search range is reported as [`PointStatus::Saturated`] with the state of
//! that largest |X/Q| (the achieved X/Q is in the state), never as a
//! silently different number.

use super::geometry::CriticalGeometry;
use super::limits::ReferenceLimits;
use super::loaded::{ContactLoad, LoadedContact};
use super::model::ClimbModel;
use super::newton::illinois;
use super::state::{ClimbPoint, ContactState, CriticalState, PointStatus};

/// Scan of |xi| for the first bracket: 0, then 1e-6 doubling up to 1.
const SCAN_START: f64 = 1e-6;
const SCAN_DOUBLINGS: i32 = 20;
/// Convergence of the X/Q root (absolute in X/Q) and of xi.
const XQ_TOL: f64 = 1e-10;
const XI_TOL: f64 = 1e-14;

impl ClimbModel {
    /// The flange contact of `geom` at the configured normal force with
    /// `X/Q = xq` imposed.
    pub fn solve_single_contact(&self, geom: &CriticalGeometry, xq: f64) -> ClimbPoint {
        let limits = ReferenceLimits::at(geom, self.config.friction, None);
        let fail = |status, detail: String| {
            ClimbPoint::failed(geom.aoa, None, Some(xq), status, detail).with_limits(limits)
        };
        if !xq.is_finite() {
            return fail(
                PointStatus::NotConverged,
                format!("imposed X/Q = {xq} is not finite"),
            );
        }
        let material = self.config.material;
        let flange = match LoadedContact::new(&self.geometry, geom.flange, &geom.pose, &material) {
            Ok(f) => f,
            Err(e) => return fail(PointStatus::GeometryFailed, e.to_string()),
        };
        let model = self.contact_model();
        let n = self.config.flange_normal_force;
        let mut evaluations = 0;
        let mut eval = |xi: f64| -> Option<(ContactLoad, f64)> {
            evaluations += 1;
            let kappa = flange.kinematics.kappa_for_xi(xi);
            let load = flange.load(&model, n, kappa).ok()?;
            (load.force[2] > 0.0).then(|| (load, -load.force[0] / load.force[2]))
        };
        let dir = if xq < 0.0 { -1.0 } else { 1.0 };
        let target = xq.abs();
        let scan: Vec<f64> = std::iter::once(0.0)
            .chain((0..=SCAN_DOUBLINGS).map(|k| dir * SCAN_START * 2f64.powi(k)))
            .map(|xi: f64| xi.clamp(-1.0, 1.0))
            .collect();
        let mut values = Vec::with_capacity(scan.len());
        for &xi in &scan {
            match eval(xi) {
                Some((_, v)) => values.push(dir * v),
                None if flange
                    .load(&model, n, flange.kinematics.kappa_for_xi(xi))
                    .is_ok() =>
                {
                    return fail(PointStatus::NoFlangeContact, wedged(xi, values.len()));
                }
                None => {
                    return fail(
                        PointStatus::NotConverged,
                        format!("the creep law could not be evaluated at xi = {xi}"),
                    );
                }
            }
        }
        let (xi, status, detail) = match values.iter().position(|&v| v >= target) {
            Some(0) => (0.0, PointStatus::Converged, None),
            Some(k) => {
                let g = |xi: f64| eval(xi).map_or(f64::NAN, |(_, v)| dir * v - target);
                let bracket = (
                    scan[k - 1],
                    scan[k],
                    values[k - 1] - target,
                    values[k] - target,
                );
                (
                    illinois(g, bracket, XQ_TOL, XI_TOL),
                    PointStatus::Converged,
                    None,
                )
            }
            None => {
                let k = (0..values.len())
                    .max_by(|&i, &j| values[i].total_cmp(&values[j]))
                    .expect("scan is not empty");
                let lo = scan[k.saturating_sub(1)];
                let hi = scan[(k + 1).min(scan.len() - 1)];
                let xi = golden_max(
                    |xi| eval(xi).map_or(f64::NEG_INFINITY, |(_, v)| dir * v),
                    lo,
                    hi,
                );
                let best = eval(xi).map_or(f64::NAN, |(_, v)| v);
                if dir * best >= target {
                    // The curve passes the target between two scan points,
                    // near its peak: the first root lies between the scan
                    // point before the peak (below the target) and the peak.
                    let before = (0..scan.len())
                        .rev()
                        .find(|&i| scan[i].abs() < xi.abs())
                        .unwrap_or(0);
                    let bracket = (
                        scan[before],
                        xi,
                        values[before] - target,
                        dir * best - target,
                    );
                    let g = |xi: f64| eval(xi).map_or(f64::NAN, |(_, v)| dir * v - target);
                    (
                        illinois(g, bracket, XQ_TOL, XI_TOL),
                        PointStatus::Converged,
                        None,
                    )
                } else {
                    let detail = format!(
                        "imposed X/Q = {xq} exceeds the largest the contact transmits, {best:.4} (at xi = {xi:.4})"
                    );
                    (xi, PointStatus::Saturated, Some(detail))
                }
            }
        };
        let Some((load, _)) = eval(xi) else {
            return fail(
                PointStatus::NotConverged,
                format!("the flange contact carries no vertical force at xi = {xi}"),
            );
        };
        let flange_state = ContactState::new(&flange, &load);
        let state = CriticalState {
            yq: flange_state.y / flange_state.q,
            xq: flange_state.x / flange_state.q,
            dq_q0: None,
            roll_moment: None,
            flange: flange_state,
            tread: None,
            pose: geom.pose,
            placement: geom.placement,
        };
        ClimbPoint {
            aoa: geom.aoa,
            lateral_force: None,
            xq_imposed: Some(xq),
            status,
            limits,
            state: Some(state),
            detail,
            iterations: evaluations,
        }
    }
}

/// Why a flange contact whose vertical force is not positive at creepage
/// `xi` (the `reached`-th point of the scan from free rolling) has no
/// critical state.
fn wedged(xi: f64, reached: usize) -> String {
    let when = if reached == 0 {
        "at free rolling (xi = 0)".to_string()
    } else {
        format!("at xi = {xi}, before the imposed X/Q is reached")
    };
    format!(
        "the flange contact carries no vertical force {when}: its creep force down the flank at least cancels the lift of the normal force (a wedged flange, mu tan(delta) >= 1 when sliding), so the wheel cannot climb"
    )
}

/// Maximum of a unimodal `f` on [lo, hi] (either order) by golden section.
fn golden_max(mut f: impl FnMut(f64) -> f64, lo: f64, hi: f64) -> f64 {
    let (mut a, mut b) = (lo.min(hi), lo.max(hi));
    let ratio = 0.5 * (5f64.sqrt() - 1.0);
    let mut x1 = b - ratio * (b - a);
    let mut x2 = a + ratio * (b - a);
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..80 {
        if b - a < 1e-12 {
            break;
        }
        if f1 >= f2 {
            (b, x2, f2) = (x2, x1, f1);
            x1 = b - ratio * (b - a);
            f1 = f(x1);
        } else {
            (a, x1, f1) = (x1, x2, f2);
            x2 = a + ratio * (b - a);
            f2 = f(x2);
        }
    }
    // The ends may be better than the interior (a monotonic X/Q).
    let mid = 0.5 * (a + b);
    [lo, hi, mid]
        .into_iter()
        .max_by(|&p, &q| f(p).total_cmp(&f(q)))
        .expect("three candidates")
}
