//! Direct contact search and the vertical/roll equilibrium of the wheelset.

use super::patch::GapFunction;
use super::wheelset::LocusPoint;
use super::{ContactPoint, Side, WheelsetGeometry, WheelsetPose};
use crate::error::{ContactError, positive};
use crate::material::Elastic;
use crate::roots::illinois;

/// Sampling step of the wheel profile in the direct search (m of arc).
const SEARCH_STEP: f64 = 2e-4;
/// Candidates apart from their rail by more than this (m) get no equivalent
/// curvature (their patch law is Hertz at the local curvatures until a
/// search nearer contact provides it): 1 mm, beyond the 0.4 mm within which
/// the dynamic model holds candidates between lookups. It saves the
/// region's integrals on the far candidates a full search returns.
const EQUIVALENT_REACH: f64 = 1e-3;
/// Humps lower than this between two minima do not separate them (m).
const MERGE_HUMP: f64 = 1e-6;

impl WheelsetGeometry {
    /// Every contact candidate of both wheels at `pose` with a normal
    /// separation up to `max_separation` (m), left wheel first, each side
    /// ordered from the field side toward the flange.
    pub fn contacts(&self, pose: &WheelsetPose, max_separation: f64) -> Vec<ContactPoint> {
        let mut out = Vec::new();
        for side in Side::BOTH {
            out.extend(self.side_contacts(side, pose, max_separation));
        }
        out
    }

    /// Contact candidates of one wheel (see [`WheelsetGeometry::contacts`]).
    pub fn side_contacts(
        &self,
        side: Side,
        pose: &WheelsetPose,
        max_separation: f64,
    ) -> Vec<ContactPoint> {
        let length = self.wheel.spline().length();
        let n = (length / SEARCH_STEP).ceil() as usize;
        let step = length / n as f64;
        let gaps: Vec<f64> = (0..=n)
            .map(|i| self.vertical_gap(side, i as f64 * step, pose))
            .collect();
        let function = GapFunction {
            gap: |s: f64| self.vertical_gap(side, s, pose),
            samples: &gaps,
            step,
        };
        let mut out: Vec<ContactPoint> = merged_minima(&gaps)
            .into_iter()
            .filter_map(|i| {
                let lo = i.saturating_sub(1) as f64 * step;
                let hi = (i + 1).min(n) as f64 * step;
                let s_min = golden_minimum(function.gap, lo, hi);
                let mut deepest = self.contact_at(side, s_min, pose)?;
                if deepest.separation > max_separation {
                    return None;
                }
                let cos_delta = deepest.contact_angle.cos();
                let g_min = deepest.separation / cos_delta;
                if deepest.separation >= 0.0 {
                    deepest.equivalent_lateral_curvature = (deepest.separation <= EQUIVALENT_REACH)
                        .then(|| function.equivalent_curvature(s_min, g_min, cos_delta));
                    return Some(deepest);
                }
                let region = function.region(s_min, g_min, cos_delta);
                let mut c = self.contact_at(side, region.reference, pose)?;
                c.separation = deepest.separation;
                c.equivalent_lateral_curvature = Some(region.lateral_curvature);
                Some(c)
            })
            .collect();
        // Field side first: decreasing wheel profile y.
        out.sort_by(|a, b| {
            b.wheel_y
                .partial_cmp(&a.wheel_y)
                .unwrap_or(std::cmp::Ordering::Equal)
        });
        out
    }

    /// Vertical gap z_wheel - z_rail at wheel parameter `s` (m); +inf where
    /// the locus point is beside the rail profile.
    pub(crate) fn vertical_gap(&self, side: Side, s: f64, pose: &WheelsetPose) -> f64 {
        let p = self.locus(side, s, pose);
        match self.rail.at_y(self.rail_y(side, p.y)) {
            Some(r) => p.z - r.z,
            None => f64::INFINITY,
        }
    }

    #[doc(hidden)]
    pub fn probe_contact(&self, side: Side, s: f64, pose: &WheelsetPose) -> Option<ContactPoint> {
        self.contact_at(side, s, pose)
    }

    /// The full contact description at wheel parameter `s`.
    pub(crate) fn contact_at(
        &self,
        side: Side,
        s: f64,
        pose: &WheelsetPose,
    ) -> Option<ContactPoint> {
        let p: LocusPoint = self.locus(side, s, pose);
        let rail_y = self.rail_y(side, p.y);
        let r = self.rail.at_y(rail_y)?;
        let gap = p.z - r.z;
        Some(self.describe(side, &p, rail_y, r.z, r.slope, r.convex_curvature, gap))
    }

    /// Assembles a [`ContactPoint`] from a locus point and the rail data there.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn describe(
        &self,
        side: Side,
        p: &LocusPoint,
        rail_y: f64,
        rail_z: f64,
        rail_slope: f64,
        rail_curvature: f64,
        vertical_gap: f64,
    ) -> ContactPoint {
        let delta = rail_slope.atan();
        let radius = self.wheelset.nominal_radius - p.wheel_z;
        ContactPoint {
            side,
            wheel_y: p.wheel_y,
            wheel_z: p.wheel_z,
            rail_y,
            rail_z,
            position: [p.x, p.y, p.z],
            contact_angle: delta,
            rolling_radius: radius,
            lateral_arm: self.wheel_origin + p.wheel_y,
            lead_angle: p.theta,
            wheel_curvature_x: 1.0 / (radius * (1.0 + p.wheel_slope * p.wheel_slope).sqrt()),
            wheel_curvature_y: p.wheel_curvature,
            rail_curvature_y: rail_curvature,
            separation: vertical_gap * delta.cos(),
            equivalent_lateral_curvature: None,
        }
    }

    /// Smallest vertical gap of one wheel at `pose` (m).
    fn min_gap(&self, side: Side, pose: &WheelsetPose) -> f64 {
        let length = self.wheel.spline().length();
        let n = (length / SEARCH_STEP).ceil() as usize;
        let step = length / n as f64;
        let gap = |s: f64| self.vertical_gap(side, s, pose);
        let i = (0..=n)
            .map(|i| (i, gap(i as f64 * step)))
            .min_by(|a, b| a.1.partial_cmp(&b.1).unwrap_or(std::cmp::Ordering::Equal))
            .map_or(0, |m| m.0);
        let lo = i.saturating_sub(1) as f64 * step;
        let hi = (i + 1).min(n) as f64 * step;
        gap(golden_minimum(gap, lo, hi))
    }

    /// The rigid pose: vertical shift and roll at which both wheels touch
    /// their rails (zero interpenetration) for lateral shift `y` and yaw.
    pub fn rigid_pose(&self, y: f64, yaw: f64) -> Result<WheelsetPose, ContactError> {
        let lift = |roll: f64| {
            let pose = WheelsetPose {
                y,
                z: 0.0,
                roll,
                yaw,
            };
            (
                -self.min_gap(Side::Left, &pose),
                -self.min_gap(Side::Right, &pose),
            )
        };
        // Raising the left wheel (roll > 0) makes the left wheel need less
        // lift: f(roll) = zL - zR decreases with roll.
        let f = |roll: f64| {
            let (l, r) = lift(roll);
            l - r
        };
        let (lo, hi) = (-0.1, 0.1);
        let (flo, fhi) = (f(lo), f(hi));
        if !(flo.is_finite() && fhi.is_finite() && flo > 0.0 && fhi < 0.0) {
            return Err(ContactError::NoConvergence {
                what: "rigid contact roll",
                detail: format!(
                    "no wheel/rail contact on both sides at y = {:.2} mm",
                    y * 1e3
                ),
            });
        }
        // f is continuous, with kinks where a wheel's contact jumps: a
        // bracketing regula falsi, some 10-20 evaluations (bisection took 60).
        let roll = illinois(|r| -f(r), lo, hi, 1e-13);
        let (zl, zr) = lift(roll);
        Ok(WheelsetPose {
            y,
            z: 0.5 * (zl + zr),
            roll,
            yaw,
        })
    }

    /// Vertical contact force on each wheel (N) from the normal contact law
    /// of every interpenetrating candidate (Hertz, or the equivalent ellipse
    /// of a conformal patch: [`ContactPoint::normal_contact`]):
    /// `sum N_i cos δ_i` (creep forces omitted).
    pub fn vertical_loads(
        &self,
        pose: &WheelsetPose,
        material: &Elastic,
    ) -> Result<[f64; 2], ContactError> {
        let mut loads = [0.0; 2];
        for c in self.contacts(pose, 0.0) {
            let n = c.normal_contact(material)?.normal_force(c.penetration());
            loads[(c.side == Side::Right) as usize] += n * c.contact_angle.cos();
        }
        Ok(loads)
    }

    /// The elastic pose: vertical shift and roll at which each wheel carries
    /// the vertical load `wheel_load` (N) through Hertzian contacts, for
    /// lateral shift `y` and yaw (Newton from the rigid pose).
    pub fn loaded_pose(
        &self,
        y: f64,
        yaw: f64,
        wheel_load: f64,
        material: &Elastic,
    ) -> Result<WheelsetPose, ContactError> {
        positive("wheel load", wheel_load)?;
        let mut pose = self.rigid_pose(y, yaw)?;
        // Start a little below the rigid pose: both sides penetrate.
        pose.z -= 1e-5;
        let residual = |p: &WheelsetPose| -> Result<[f64; 2], ContactError> {
            let l = self.vertical_loads(p, material)?;
            Ok([l[0] - wheel_load, l[1] - wheel_load])
        };
        let (hz, hr) = (1e-8, 1e-8);
        let norm = |r: [f64; 2]| r[0].hypot(r[1]);
        let mut r0 = residual(&pose)?;
        for _ in 0..60 {
            if norm(r0) < 1e-6 * wheel_load {
                return Ok(pose);
            }
            let rz = residual(&WheelsetPose {
                z: pose.z + hz,
                ..pose
            })?;
            let rr = residual(&WheelsetPose {
                roll: pose.roll + hr,
                ..pose
            })?;
            let j = [
                [(rz[0] - r0[0]) / hz, (rr[0] - r0[0]) / hr],
                [(rz[1] - r0[1]) / hz, (rr[1] - r0[1]) / hr],
            ];
            let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            if det == 0.0 || !det.is_finite() {
                break;
            }
            let dz = (r0[0] * j[1][1] - r0[1] * j[0][1]) / det;
            let dr = (j[0][0] * r0[1] - j[1][0] * r0[0]) / det;
            // Backtracking: the force law is stiff and the contact set may
            // change within a step, so halve until the residual shrinks.
            let mut lambda = 1.0;
            loop {
                let trial = WheelsetPose {
                    z: pose.z - lambda * dz,
                    roll: pose.roll - lambda * dr,
                    ..pose
                };
                let rt = residual(&trial)?;
                if norm(rt) < norm(r0) || lambda < 1e-4 {
                    pose = trial;
                    r0 = rt;
                    break;
                }
                lambda *= 0.5;
            }
        }
        let r = residual(&pose)?;
        Err(ContactError::NoConvergence {
            what: "loaded wheelset pose",
            detail: format!(
                "at y = {:.2} mm the wheel loads stay {:.0} N / {:.0} N off {:.0} N",
                y * 1e3,
                r[0],
                r[1],
                wheel_load
            ),
        })
    }
}

/// Indices of local minima of `g`, after merging neighbours that are not
/// separated by a real hump (see the module documentation).
pub(crate) fn merged_minima(g: &[f64]) -> Vec<usize> {
    let n = g.len();
    let mut minima: Vec<usize> = (0..n)
        .filter(|&i| {
            g[i].is_finite()
                && (i == 0 || g[i] < g[i - 1] || (g[i] == g[i - 1] && i > 1 && g[i - 1] < g[i - 2]))
                && (i + 1 == n || g[i] <= g[i + 1])
        })
        .collect();
    let mut k = 0;
    while k + 1 < minima.len() {
        let (i, j) = (minima[k], minima[k + 1]);
        let hump = g[i..=j].iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        let higher = g[i].max(g[j]);
        if hump < higher.max(0.0) + MERGE_HUMP || (hump <= 0.0) {
            let drop = if g[i] <= g[j] { k + 1 } else { k };
            minima.remove(drop);
        } else {
            k += 1;
        }
    }
    minima
}

/// Golden-section minimum of a unimodal function on [lo, hi].
fn golden_minimum(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let ratio = 0.5 * (5f64.sqrt() - 1.0);
    let mut x1 = hi - ratio * (hi - lo);
    let mut x2 = lo + ratio * (hi - lo);
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..60 {
        if hi - lo < 1e-10 {
            break;
        }
        if f1 <= f2 {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - ratio * (hi - lo);
            f1 = f(x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + ratio * (hi - lo);
            f2 = f(x2);
        }
    }
    0.5 * (lo + hi)
}
