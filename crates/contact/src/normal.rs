//! The normal contact of one patch: Hertz, or an equivalent Hertzian
//! ellipse where the profiles are conformal or nearly so.
//!
//! Hertz's theory needs the undeformed gap to be quadratic over the patch,
//! `h = A x² + B y²` with `A, B > 0` ([`crate::hertz`]). Along the rolling
//! direction that holds on a wheel (`A = cos γ / (2 r)`). Across the track
//! it fails where the profiles are conformal: at a worn or conformal tread
//! or flange root the local `B` at the reference point is small or
//! negative, and Hertz's patch at that `B` is far too wide or does not
//! exist, while the real patch is bounded by the steeper gap around it.
//!
//! The region of the candidate (`geometry/patch.rs`) gives the curvature
//! of the parabola whose interpenetration has the same spread (the second
//! moment of the squared interpenetration about the reference point), the
//! *equivalent* lateral curvature `B_eq`. Where the gap is quadratic across
//! the patch, `B_eq = B`. Where the local `B` is well below `B_eq` the gap
//! steepens away from the reference point, as at a conformal patch bounded
//! by steeper flanks, and the patch is Hertz's ellipse at `(A, B_eq)`: the
//! equivalent ellipse, Piotrowski's idea of equivalent Hertzian ellipses
//! for non-Hertzian contact (J. Piotrowski, "Calculation of equivalent
//! Hertzian ellipses with an approximate non-Hertzian method for normal
//! contact problem", 3rd Reutlingen/Berlin workshop "Mehrkörperdynamik in
//! der Praxis", 1992; the interpenetration-region model behind it:
//! Piotrowski and Kik, Vehicle System Dynamics 46(1-2), 2008), with the
//! width from the region's spread and Hertz's load-approach law of that
//! ellipse.
//!
//! Which curvature, with `r = B / B_eq` ([`lateral_curvature`]):
//!
//! * `r >= 1/2` ([`HERTZ_FRACTION`]): Hertz at the local `B`. Every tread
//!   and flange patch of the Manchester benchmark at CONTACT's
//!   whole-millimetre poses has `r >= 0.91`, and no patch of the parametric
//!   presets' static elastic poses (49-150 kN per wheel, -10 to 10 mm of
//!   shift) falls below 1/2, so the validated Hertzian results
//!   (`docs/validation.md`) are unchanged;
//! * `r <= 1/4` ([`EQUIVALENT_FRACTION`], conformal `B <= 0` included):
//!   the equivalent ellipse;
//! * in between a smooth blend, so that the law is continuous in the pose
//!   and a Newton iteration on the load sees no jump.
//!
//! Its error against CONTACT's non-Hertzian solutions is in
//! `docs/validation.md` (Manchester at the conformal shifts).

use crate::error::ContactError;
use crate::hertz::{HertzContact, HertzPatch, RelativeCurvature};
use crate::material::Elastic;

/// Local lateral curvature at or above this fraction of the equivalent one:
/// Hertz's theory applies.
pub const HERTZ_FRACTION: f64 = 0.5;
/// At or below this fraction: the equivalent ellipse.
pub const EQUIVALENT_FRACTION: f64 = 0.25;

/// The lateral relative curvature in use (1/m) and the model, from the
/// local one `local` and the region's equivalent one `equivalent` (module
/// documentation). Without an equivalent curvature, the local one.
pub fn lateral_curvature(local: f64, equivalent: Option<f64>) -> (f64, PatchModel) {
    let Some(eq) = equivalent.filter(|e| e.is_finite() && *e > 0.0) else {
        return (local, PatchModel::Hertz);
    };
    let r = local / eq;
    if r >= HERTZ_FRACTION {
        return (local, PatchModel::Hertz);
    }
    if r.is_nan() || r <= EQUIVALENT_FRACTION {
        return (eq, PatchModel::EquivalentEllipse);
    }
    // Smoothstep from the equivalent curvature (w = 0) to the local one.
    let t = (r - EQUIVALENT_FRACTION) / (HERTZ_FRACTION - EQUIVALENT_FRACTION);
    let w = t * t * (3.0 - 2.0 * t);
    (eq * ((1.0 - w) + w * r), PatchModel::EquivalentEllipse)
}

/// Which model a [`NormalContact`] uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PatchModel {
    /// Hertz at the local relative curvatures.
    Hertz,
    /// Hertz's ellipse at the equivalent lateral curvature of the
    /// interpenetration region, or a blend toward it (conformal or nearly
    /// conformal profiles).
    EquivalentEllipse,
}

impl PatchModel {
    /// `"hertz"` or `"equivalent_ellipse"` (result files).
    pub fn name(self) -> &'static str {
        match self {
            PatchModel::Hertz => "hertz",
            PatchModel::EquivalentEllipse => "equivalent_ellipse",
        }
    }
}

/// The normal contact law of one patch: approach, force and ellipse.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NormalContact {
    pub model: PatchModel,
    /// The ellipse's law (Hertz at the curvatures in use).
    pub hertz: HertzContact,
}

impl NormalContact {
    /// The model for local curvatures `local` and the region's equivalent
    /// lateral curvature `equivalent` (1/m; `None` when unresolved).
    pub fn at(
        local: RelativeCurvature,
        equivalent: Option<f64>,
        material: &Elastic,
    ) -> Result<Self, ContactError> {
        let (b, model) = lateral_curvature(local.b, equivalent);
        Ok(Self {
            model,
            hertz: HertzContact::new(RelativeCurvature { a: local.a, b }, material)?,
        })
    }

    /// The relative curvatures in use (1/m).
    pub fn curvature(&self) -> RelativeCurvature {
        self.hertz.curvature()
    }

    /// Semi-axes, peak pressure and approach under normal force `n` (N, > 0).
    pub fn patch(&self, n: f64) -> Result<HertzPatch, ContactError> {
        self.hertz.patch(n)
    }

    /// Normal force (N) at an approach (m); zero when apart.
    pub fn normal_force(&self, approach: f64) -> f64 {
        self.hertz.normal_force(approach)
    }

    /// Approach (m) under normal force `n` (N).
    pub fn approach(&self, n: f64) -> f64 {
        self.hertz.approach(n)
    }

    /// Normal stiffness dN/dδ at approach δ (N/m).
    pub fn stiffness(&self, approach: f64) -> f64 {
        self.hertz.stiffness(approach)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_curvature_in_use_is_continuous_and_takes_the_right_ends() {
        let eq = 4.0;
        assert_eq!(lateral_curvature(3.0, Some(eq)), (3.0, PatchModel::Hertz));
        assert_eq!(lateral_curvature(2.0, Some(eq)), (2.0, PatchModel::Hertz));
        assert_eq!(
            lateral_curvature(-1.0, Some(eq)),
            (eq, PatchModel::EquivalentEllipse)
        );
        assert_eq!(lateral_curvature(0.5, None), (0.5, PatchModel::Hertz));
        let mut previous = lateral_curvature(-2.0, Some(eq)).0;
        for i in 0..=4000 {
            let local = -2.0 + i as f64 * 1e-3;
            let (b, _) = lateral_curvature(local, Some(eq));
            assert!(
                (b - previous).abs() < 2e-2,
                "jump at B = {local}: {previous} -> {b}"
            );
            assert!(b >= local - 1e-12, "below the local curvature at {local}");
            previous = b;
        }
    }

    #[test]
    fn a_conformal_curvature_gives_the_equivalent_ellipse() {
        let local = RelativeCurvature { a: 1.09, b: -0.28 };
        let c = NormalContact::at(local, Some(0.6), &Elastic::STEEL).unwrap();
        assert_eq!(c.model, PatchModel::EquivalentEllipse);
        let want =
            HertzContact::new(RelativeCurvature { a: 1.09, b: 0.6 }, &Elastic::STEEL).unwrap();
        assert_eq!(c.hertz, want);
        // Without a region, a conformal point has no patch law.
        assert!(NormalContact::at(local, None, &Elastic::STEEL).is_err());
    }
}
