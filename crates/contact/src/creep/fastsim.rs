//! FASTSIM, Kalker's algorithm for the simplified theory of rolling contact
//! (J.J. Kalker, "A fast algorithm for the simplified theory of rolling
//! contact", Vehicle System Dynamics 11, 1982, pp. 1-13), tuned for speed.
//!
//! The simplified theory replaces the elastic half-space by independent
//! springs: the surface displacement is `u = L q` with the flexibilities
//! [`Flexibilities`] (L1 for xi, L2 for eta, L3 for phi). In steady rolling
//! toward `+x` material enters the patch at the leading edge
//! `x_le(y) = a sqrt(1 - y²/b²)` unstressed, and along each strip `y = const`
//! the adhesion traction `q` (here: the traction on the *rail*, minus that on
//! the wheel) grows as
//!
//! `dq_x/d(-x) = xi/L1 - phi y/L3`, `dq_y/d(-x) = eta/L2 + phi x/L3`,
//!
//! and wherever `|q|` would exceed the traction bound `mu p(x, y)` it is
//! scaled back onto it (slip, direction kept). Forces on the wheel are
//! `F = -∫ q dA`, `Mz = -∫ (x q_y - y q_x) dA`.
//!
//! # Discretisation
//! A rectangular grid of `nx × ny` elements over `margin` times the
//! ellipse's bounding box (CONTACT's `pot_scale`); an element belongs to the
//! patch when its centre lies inside the ellipse. Each strip (grid row) is
//! integrated from the exact leading edge to the first element centre, then
//! centre to centre; the `x` of the spin term is taken at the midpoint of
//! each step, which integrates the linear forcing exactly.
//!
//! # Speed
//! No allocation: a strip is processed element by element keeping only the
//! running traction. Per strip constants (leading edge, x-forcing, bound
//! factor) are hoisted; the bound test compares squares, so a square root is
//! taken only for a slipping element. The plain version that stores the
//! whole field, [`super::fastsim_reference`], is the cross-check and the
//! benchmark baseline.

use super::{ContactPatch, CreepForces, CreepLaw, Creepages, Flexibilities, TractionBound};
use crate::error::ContactError;
use std::f64::consts::PI;

/// FASTSIM settings: grid and traction bound.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fastsim {
    /// Elements along the rolling direction (>= 1).
    pub nx: usize,
    /// Elements (strips) across (>= 1).
    pub ny: usize,
    /// Grid extent over the ellipse's bounding box (>= 1; CONTACT's
    /// `pot_scale`).
    pub margin: f64,
    /// Traction bound.
    pub bound: TractionBound,
}

/// Tractions on the wheel at the element centres, row-major by strip
/// (`index = j * nx + i`, `i` along x, `j` along y); zero outside the patch.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TractionField {
    pub nx: usize,
    pub ny: usize,
    /// Element size along x and y (m).
    pub dx: f64,
    pub dy: f64,
    /// Centre of element (0, 0) (m).
    pub x0: f64,
    pub y0: f64,
    /// Tangential tractions on the wheel (Pa).
    pub tx: Vec<f64>,
    pub ty: Vec<f64>,
    /// Traction bound mu p at the element (Pa).
    pub bound: Vec<f64>,
    /// True where the element slips (traction on the bound).
    pub slip: Vec<bool>,
}

/// Largest FASTSIM grid along either axis (elements).
pub const MAX_GRID_SIDE: usize = 1000;

impl Fastsim {
    /// Checked constructor with the grid over the bounding box (margin 1).
    pub fn new(nx: usize, ny: usize, bound: TractionBound) -> Result<Self, ContactError> {
        Self::with_margin(nx, ny, 1.0, bound)
    }

    /// Checked constructor with a grid margin (CONTACT's `pot_scale`).
    pub fn with_margin(
        nx: usize,
        ny: usize,
        margin: f64,
        bound: TractionBound,
    ) -> Result<Self, ContactError> {
        // A call costs and (with the field) stores nx * ny elements: the cap
        // keeps one call under about a second and the field under 60 MB,
        // far past any grid a creep force needs (CONTACT's own grids are
        // 10^2 to 10^4 elements; ours converge by 50 x 50, docs/validation.md).
        if nx == 0 || ny == 0 || nx > MAX_GRID_SIDE || ny > MAX_GRID_SIDE {
            return Err(ContactError::InvalidInput {
                name: "FASTSIM grid size",
                value: if nx == 0 || ny == 0 {
                    0.0
                } else {
                    nx.max(ny) as f64
                },
                reason: "needs 1..=1000 elements per direction (at most 10^6 elements)",
            });
        }
        if !(margin.is_finite() && margin >= 1.0) {
            return Err(ContactError::InvalidInput {
                name: "FASTSIM grid margin",
                value: margin,
                reason: "must be >= 1 (the grid covers the ellipse)",
            });
        }
        Ok(Self {
            nx,
            ny,
            margin,
            bound,
        })
    }

    /// Forces and the full traction field (the field is resized as needed).
    pub fn forces_with_field(
        &self,
        patch: &ContactPatch,
        creep: &Creepages,
        field: &mut TractionField,
    ) -> CreepForces {
        let n = self.nx * self.ny;
        field.nx = self.nx;
        field.ny = self.ny;
        for v in [&mut field.tx, &mut field.ty, &mut field.bound] {
            v.clear();
            v.resize(n, 0.0);
        }
        field.slip.clear();
        field.slip.resize(n, false);
        let mut sink = FieldSink(field);
        self.solve(patch, creep, &mut sink)
    }

    fn solve<S: ElementSink>(
        &self,
        patch: &ContactPatch,
        creep: &Creepages,
        sink: &mut S,
    ) -> CreepForces {
        let (a, b) = (patch.a, patch.b);
        let flex = Flexibilities::of(patch);
        let dx = 2.0 * self.margin * a / self.nx as f64;
        let dy = 2.0 * self.margin * b / self.ny as f64;
        let x_first = -self.margin * a + 0.5 * dx;
        let y_first = -self.margin * b + 0.5 * dy;
        sink.grid(dx, dy, x_first, y_first);
        let mu_n = patch.traction_limit();
        // Bound squared = c2 * (r2y - x²/a²)^k with k = 1 (elliptic) or 2 (parabolic).
        let (p_peak, squared_form) = match self.bound {
            TractionBound::Elliptic => (1.5 * mu_n / (PI * a * b), true),
            TractionBound::Parabolic => (2.0 * mu_n / (PI * a * b), false),
        };
        let inv_a2 = 1.0 / (a * a);
        let eta_l2 = creep.eta / flex.l2;
        let phi_l3 = creep.phi / flex.l3;
        let xi_l1 = creep.xi / flex.l1;
        let (mut sx, mut sy, mut sm) = (0.0, 0.0, 0.0);
        // Strips j and ny-1-j lie at -y and +y: same leading edge, same
        // elements, same bound. Marching them together gives the CPU two
        // independent dependency chains (the slip scaling is a long chain).
        for j in 0..self.ny.div_ceil(2) {
            let mirror = self.ny - 1 - j;
            let y = y_first + j as f64 * dy;
            let r2y = 1.0 - (y / b) * (y / b);
            if r2y <= 0.0 {
                continue;
            }
            let x_le = a * r2y.sqrt();
            // Elements with centres strictly inside (-x_le, x_le), from the front.
            let i_hi = (((x_le - x_first) / dx).ceil() as isize - 1).min(self.nx as isize - 1);
            let i_lo = (((-x_le - x_first) / dx).floor() as isize + 1).max(0);
            if i_hi < i_lo {
                continue;
            }
            let fx = [xi_l1 - phi_l3 * y, xi_l1 + phi_l3 * y];
            let mut q = [(0.0_f64, 0.0_f64); 2];
            let mut sum = [(0.0, 0.0, 0.0); 2];
            let mut x_prev = x_le;
            let mut x = x_first + i_hi as f64 * dx;
            for i in (i_lo..=i_hi).rev() {
                let h = x_prev - x;
                let gy = h * (eta_l2 + phi_l3 * 0.5 * (x_prev + x));
                let shape = r2y - x * x * inv_a2;
                let bound2 = if squared_form {
                    p_peak * p_peak * shape
                } else {
                    (p_peak * shape) * (p_peak * shape)
                };
                for k in 0..2 {
                    let (mut qx, mut qy) = (q[k].0 + h * fx[k], q[k].1 + gy);
                    let t2 = qx * qx + qy * qy;
                    let slipping = t2 > bound2;
                    if slipping {
                        let scale = (bound2 / t2).sqrt();
                        qx *= scale;
                        qy *= scale;
                    }
                    q[k] = (qx, qy);
                    sum[k].0 += qx;
                    sum[k].1 += qy;
                    sum[k].2 += x * qy;
                    if S::WANTS_ELEMENTS {
                        sink.element(
                            i as usize,
                            if k == 0 { j } else { mirror },
                            (qx, qy),
                            bound2,
                            slipping,
                        );
                    }
                }
                x_prev = x;
                x -= dx;
            }
            // The middle strip of an odd grid was marched twice: count it once.
            let weight = if mirror == j { 0.5 } else { 1.0 };
            let ys = [y, -y];
            for k in 0..2 {
                sx += weight * sum[k].0;
                sy += weight * sum[k].1;
                sm += weight * (sum[k].2 - ys[k] * sum[k].0);
            }
        }
        let da = dx * dy;
        CreepForces {
            fx: -sx * da,
            fy: -sy * da,
            mz: Some(-sm * da),
        }
    }
}

impl CreepLaw for Fastsim {
    fn forces(&self, patch: &ContactPatch, creep: &Creepages) -> CreepForces {
        self.solve(patch, creep, &mut NoSink)
    }
}

/// Receives each element's result (monomorphised away when not wanted).
trait ElementSink {
    const WANTS_ELEMENTS: bool;
    fn grid(&mut self, _dx: f64, _dy: f64, _x0: f64, _y0: f64) {}
    fn element(&mut self, _i: usize, _j: usize, _q: (f64, f64), _bound2: f64, _slip: bool) {}
}

struct NoSink;
impl ElementSink for NoSink {
    const WANTS_ELEMENTS: bool = false;
}

struct FieldSink<'a>(&'a mut TractionField);
impl ElementSink for FieldSink<'_> {
    const WANTS_ELEMENTS: bool = true;
    fn grid(&mut self, dx: f64, dy: f64, x0: f64, y0: f64) {
        (self.0.dx, self.0.dy, self.0.x0, self.0.y0) = (dx, dy, x0, y0);
    }
    fn element(&mut self, i: usize, j: usize, q: (f64, f64), bound2: f64, slip: bool) {
        let k = j * self.0.nx + i;
        self.0.tx[k] = -q.0;
        self.0.ty[k] = -q.1;
        self.0.bound[k] = bound2.max(0.0).sqrt();
        self.0.slip[k] = slip;
    }
}
