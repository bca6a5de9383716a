//! A precomputed contact table for fast lookup in time integration.
//!
//! For one yaw angle the wheel contact loci (see [`super`]) are tabulated
//! over roll in wheelset axes, at fixed wheel-profile samples; the rail
//! profile is tabulated on a uniform lateral grid (value and slope, cubic
//! Hermite). In wheelset axes the locus depends on roll only through the lead
//! angle (not at all without yaw), so a lookup interpolates it linearly in
//! roll, then applies the exact roll and yaw rotation, shifts it by the
//! wheelset's lateral and vertical position relative to each rail (so
//! elastically displaced rails cost nothing extra), forms
//! the vertical gap at every sample, and finds and merges its minima exactly
//! as the direct search does; each minimum is refined by a parabola through
//! its three samples. The lateral shift is therefore not tabulated at all
//! (exact for any y), and two-point contact and jumps of the contact point
//! are found as sharply as by the direct search.

use super::patch::sampled_region;
use super::rail_section::{RailHeights, RailSection};
use super::search::merged_minima;
use super::wheelset::{Attitude, LocusPoint};
use super::{ContactPoint, Side, WheelsetGeometry, WheelsetPose};
use crate::error::ContactError;

/// Coarse sampling stride of a lookup (samples).
const STRIDE: usize = 4;
/// Bound on how far the vertical gap can dip below its chord over one
/// stride (m): (stride · wheel step)² · κ / 8 with κ up to 1/(2.5 mm) for
/// the sharpest flange tip on a gauge corner, at the default 0.2 mm step.
const COARSE_MARGIN: f64 = 5e-5;

/// Grid settings of a [`ContactTable`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TableSettings {
    /// Roll range covered (rad).
    pub roll_min: f64,
    pub roll_max: f64,
    /// Roll step (rad).
    pub roll_step: f64,
    /// Wheel profile sampling step (m of arc).
    pub wheel_step: f64,
    /// Rail grid step (m).
    pub rail_step: f64,
}

impl Default for TableSettings {
    /// +-40 mrad of roll in 2 mrad steps, 0.2 mm wheel samples, 0.05 mm rail grid.
    fn default() -> Self {
        Self {
            roll_min: -0.04,
            roll_max: 0.04,
            roll_step: 0.002,
            wheel_step: 2e-4,
            rail_step: 5e-5,
        }
    }
}

/// Lateral and vertical displacement of one rail (m, track axes).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RailShift {
    pub lateral: f64,
    pub vertical: f64,
}

/// Tabulated loci and rail for one wheelset geometry and one yaw angle.
#[derive(Debug, Clone)]
pub struct ContactTable {
    geometry: WheelsetGeometry,
    yaw: f64,
    settings: TableSettings,
    rolls: usize,
    samples: usize,
    /// Wheel profile arc between samples (m).
    ds: f64,
    /// [side][roll][sample] locus in wheelset axes.
    loci: [Vec<LocusPoint>; 2],
    /// The same loci's coordinates only, packed for the gap scan.
    coords: [Vec<[f64; 3]>; 2],
    rail: RailSection,
}

impl ContactTable {
    /// Tabulates `geometry` at `yaw` (rad) over the roll range of `settings`.
    pub fn build(
        geometry: &WheelsetGeometry,
        yaw: f64,
        settings: TableSettings,
    ) -> Result<Self, ContactError> {
        let bad = |name, value, reason| ContactError::InvalidInput {
            name,
            value,
            reason,
        };
        if !(settings.roll_step > 0.0 && settings.roll_max > settings.roll_min) {
            return Err(bad(
                "table roll step",
                settings.roll_step,
                "needs roll_max > roll_min and a positive step",
            ));
        }
        if !(settings.wheel_step > 0.0 && settings.rail_step > 0.0) {
            return Err(bad(
                "table sampling step",
                settings.wheel_step.min(settings.rail_step),
                "must be > 0",
            ));
        }
        let rolls =
            ((settings.roll_max - settings.roll_min) / settings.roll_step).ceil() as usize + 1;
        let length = geometry.wheel.spline().length();
        let samples = (length / settings.wheel_step).ceil() as usize + 1;
        let ds = length / (samples - 1) as f64;
        let loci = Side::BOTH.map(|side| {
            let mut v = Vec::with_capacity(rolls * samples);
            for j in 0..rolls {
                let roll = settings.roll_min + j as f64 * settings.roll_step;
                v.extend(
                    (0..samples).map(|k| geometry.local_locus(side, k as f64 * ds, roll, yaw)),
                );
            }
            v
        });
        let coords = [0, 1].map(|k| loci[k].iter().map(|p| [p.x, p.y, p.z]).collect());
        Ok(Self {
            coords,
            rail: RailSection::new(&geometry.rail, settings.rail_step)?,
            geometry: geometry.clone(),
            yaw,
            settings,
            rolls,
            samples,
            ds,
            loci,
        })
    }

    /// The yaw angle the table was built for (rad).
    pub fn yaw(&self) -> f64 {
        self.yaw
    }

    /// The geometry the table was built from.
    pub fn geometry(&self) -> &WheelsetGeometry {
        &self.geometry
    }

    /// Contact candidates of both wheels (left first) with separation up to
    /// `max_separation` (m); the pose's yaw is ignored (the table's is used),
    /// `rails` are the displacements of the left and right rail.
    pub fn contacts(
        &self,
        pose: &WheelsetPose,
        rails: [RailShift; 2],
        max_separation: f64,
    ) -> Result<Vec<ContactPoint>, ContactError> {
        let mut out = Vec::new();
        let mut gaps = Vec::new();
        for (k, side) in Side::BOTH.into_iter().enumerate() {
            self.side_contacts_into(side, pose, rails[k], max_separation, &mut gaps, &mut out)?;
        }
        Ok(out)
    }

    /// Appends the candidates of one wheel to `out`; `gaps` is scratch space
    /// kept by the caller so repeated lookups do not allocate it.
    pub fn side_contacts_into(
        &self,
        side: Side,
        pose: &WheelsetPose,
        rail: RailShift,
        max_separation: f64,
        gaps: &mut Vec<f64>,
        out: &mut Vec<ContactPoint>,
    ) -> Result<(), ContactError> {
        let origin = self.geometry.rail_origin;
        let on = RailOn {
            heights: &self.rail,
            origin,
            shift: rail,
        };
        self.side_contacts_on(side, pose, on, max_separation, gaps, out)
    }

    /// As [`Self::side_contacts_into`] against a rail of the caller's: its
    /// cross-section `rail.heights` (profile frame) with its origin
    /// `rail.origin` from the track centre (m, > 0 on either side) and
    /// displaced by `rail.shift`. The table's loci (wheel, roll, yaw) are
    /// used as they are; a rail that differs per side or along the track
    /// (a switch) is looked up without a table of its own.
    pub fn side_contacts_on<R: RailHeights>(
        &self,
        side: Side,
        pose: &WheelsetPose,
        rail: RailOn<'_, R>,
        max_separation: f64,
        gaps: &mut Vec<f64>,
        out: &mut Vec<ContactPoint>,
    ) -> Result<(), ContactError> {
        let RailOn {
            heights,
            origin,
            shift: rail,
        } = rail;
        let (j, t) = self.roll_cell(pose.roll)?;
        let which = (side == Side::Right) as usize;
        let (lo, mid, hi) = (
            j * self.samples,
            (j + 1) * self.samples,
            (j + 2) * self.samples,
        );
        let (a, b) = (&self.loci[which][lo..mid], &self.loci[which][mid..hi]);
        let (ca, cb) = (&self.coords[which][lo..mid], &self.coords[which][mid..hi]);
        let sigma = side.sign();
        let place = Placement {
            att: Attitude::new(pose.roll, self.yaw),
            y: pose.y - rail.lateral,
            z: self.geometry.wheelset.nominal_radius + pose.z - rail.vertical,
        };
        let gap = |k: usize| {
            let (p, q) = (&ca[k], &cb[k]);
            let local = [
                p[0] + t * (q[0] - p[0]),
                p[1] + t * (q[1] - p[1]),
                p[2] + t * (q[2] - p[2]),
            ];
            let (y, z) = place.att.apply_yz(local);
            heights
                .height(sigma * (place.y + y) - origin)
                .map_or(f64::INFINITY, |h| place.z + z - h)
        };
        // Coarse pass every STRIDE samples; the samples between are computed
        // only where the gap may come within reach of `max_separation` (a
        // vertical gap of max_separation / cos 80° plus the largest dip of the
        // gap below its chord over a stride), else filled by the chord, which
        // adds no minimum.
        let reach = max_separation.max(0.0) / 80f64.to_radians().cos() + COARSE_MARGIN;
        gaps.clear();
        gaps.resize(self.samples, f64::INFINITY);
        let last = self.samples - 1;
        let mut c = 0;
        gaps[0] = gap(0);
        while c < last {
            let e = (c + STRIDE).min(last);
            gaps[e] = gap(e);
            let (g0, g1) = (gaps[c], gaps[e]);
            let inner = &mut gaps[c + 1..e];
            if g0.min(g1) <= reach {
                for (k, g) in inner.iter_mut().enumerate() {
                    *g = gap(c + 1 + k);
                }
            } else if g0.is_finite() && g1.is_finite() {
                let slope = (g1 - g0) / (e - c) as f64;
                for (k, g) in inner.iter_mut().enumerate() {
                    *g = g0 + slope * (k + 1) as f64;
                }
            }
            c = e;
        }
        let first = out.len();
        for i in merged_minima(gaps) {
            let (u_min, g_min) = cubic_minimum(gaps, i);
            let at = |u| self.contact_at(side, (a, b, t), u, &place, (heights, origin));
            let Some(deepest) = at(u_min) else {
                continue;
            };
            // The gap from the cubic through the samples, not from the chord
            // between two samples (whose sagitta is a fraction of a µm).
            let cos = deepest.contact_angle.cos();
            let separation = g_min * cos;
            if separation > max_separation {
                continue;
            }
            let region = sampled_region(gaps, u_min, g_min, self.ds, cos);
            let mut c = if region.reference == u_min {
                deepest
            } else {
                match at(region.reference) {
                    Some(c) => c,
                    None => continue,
                }
            };
            c.separation = separation;
            c.equivalent_lateral_curvature =
                Some(region.lateral_curvature).filter(|b| b.is_finite());
            out.push(c);
        }
        out[first..].sort_by(|p, q| {
            q.wheel_y
                .partial_cmp(&p.wheel_y)
                .unwrap_or(std::cmp::Ordering::Equal)
        });
        Ok(())
    }

    /// Roll cell index and weight, or an error outside the table.
    fn roll_cell(&self, roll: f64) -> Result<(usize, f64), ContactError> {
        let u = (roll - self.settings.roll_min) / self.settings.roll_step;
        if !(u >= 0.0 && u <= (self.rolls - 1) as f64) {
            return Err(ContactError::InvalidInput {
                name: "wheelset roll (contact table)",
                value: roll,
                reason: "outside the roll range the table was built for",
            });
        }
        let j = (u as usize).min(self.rolls - 2);
        Ok((j, u - j as f64))
    }

    /// The contact at fractional sample `u` of the loci `a` and `b` mixed
    /// by `t` (roll), on the rail `heights` with its origin at `origin`.
    fn contact_at<R: RailHeights>(
        &self,
        side: Side,
        (a, b, t): (&[LocusPoint], &[LocusPoint], f64),
        u: f64,
        place: &Placement,
        (heights, origin): (&R, f64),
    ) -> Option<ContactPoint> {
        let k = (u.floor() as usize).min(self.samples - 2);
        let w = u - k as f64;
        let at = |v: &[LocusPoint], k: usize| v[k];
        let mix = |f: fn(&LocusPoint) -> f64| {
            let lo = f(&at(a, k)) + t * (f(&at(b, k)) - f(&at(a, k)));
            let hi = f(&at(a, k + 1)) + t * (f(&at(b, k + 1)) - f(&at(a, k + 1)));
            lo + w * (hi - lo)
        };
        let local = LocusPoint {
            x: mix(|p| p.x),
            y: mix(|p| p.y),
            z: mix(|p| p.z),
            theta: mix(|p| p.theta),
            wheel_y: mix(|p| p.wheel_y),
            wheel_z: mix(|p| p.wheel_z),
            wheel_slope: mix(|p| p.wheel_slope),
            wheel_curvature: mix(|p| p.wheel_curvature),
        };
        let p = local.placed(&place.att, place.y, place.z);
        let rail_y = side.sign() * p.y - origin;
        let (rz, slope, curvature) = heights.point(rail_y)?;
        Some(
            self.geometry
                .describe(side, &p, rail_y, rz, slope, curvature, p.z - rz),
        )
    }
}

/// A rail for [`ContactTable::side_contacts_on`]: its cross-section, the
/// lateral position of its profile origin from the track centre (m) and its
/// displacement (m).
#[derive(Debug, Clone, Copy)]
pub struct RailOn<'a, R: RailHeights> {
    pub heights: &'a R,
    pub origin: f64,
    pub shift: RailShift,
}

/// Where the wheelset stands relative to one rail.
struct Placement {
    att: Attitude,
    /// Wheelset centre relative to the rail's displaced position (m).
    y: f64,
    z: f64,
}

/// Minimum near sample `i` of the cubic through four samples around it
/// (i-1..=i+1 and the next one on the side of the parabola's vertex),
/// found by Newton from the parabola's vertex; error O(h⁴).
fn cubic_minimum(g: &[f64], i: usize) -> (f64, f64) {
    let n = g.len();
    if i == 0 || i + 1 >= n || !(g[i - 1].is_finite() && g[i + 1].is_finite()) {
        return (i as f64, g[i]);
    }
    let (a, b, c) = (g[i - 1], g[i], g[i + 1]);
    let curv = a - 2.0 * b + c;
    if curv <= 0.0 {
        return (i as f64, b);
    }
    let d0 = (0.5 * (a - c) / curv).clamp(-1.0, 1.0);
    // Fourth point: two steps out on the vertex side, if it exists.
    let far = if d0 >= 0.0 { i + 2 } else { i.wrapping_sub(2) };
    if far >= n || !g[far].is_finite() {
        return (i as f64 + d0, b - 0.25 * (a - c) * d0);
    }
    let xf = far as f64 - i as f64;
    // Newton form through x = -1, 0, 1, xf.
    let f01 = b - a; // [x-1, x0]
    let f12 = c - b;
    let f012 = 0.5 * (f12 - f01);
    let f2f = (g[far] - c) / (xf - 1.0);
    let f12f = (f2f - f12) / (xf - 0.0);
    let f012f = (f12f - f012) / (xf + 1.0);
    let p = |x: f64| a + f01 * (x + 1.0) + f012 * (x + 1.0) * x + f012f * (x + 1.0) * x * (x - 1.0);
    let dp = |x: f64| f01 + f012 * (2.0 * x + 1.0) + f012f * (3.0 * x * x - 1.0);
    let ddp = |x: f64| 2.0 * f012 + 6.0 * f012f * x;
    let mut x = d0;
    for _ in 0..8 {
        let h = ddp(x);
        if h <= 0.0 {
            break;
        }
        x = (x - dp(x) / h).clamp(-1.0, 1.0);
    }
    (i as f64 + x, p(x))
}
