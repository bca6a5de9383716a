//! The paper's theoretical limits at a critical pose: the reference lines
//! of Figs. 2 and 3, from `derail-criteria` (paper eqs. (1) and (2)).

use super::geometry::CriticalGeometry;
use derail_criteria::{FlangeClimbCase, nadal, wheel_load_reduction_limit};

/// Nadal's limit and eq. (2) for one point; `None` where the formula has no
/// value (eq. (2) in the single-contact analysis, or outside its domain).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ReferenceLimits {
    /// Eq. (1) at the flange contact angle and mu.
    pub nadal: Option<f64>,
    /// Eq. (2) with the flange and tread contact angles, mu at both, Fy / W.
    pub eq2: Option<f64>,
}

impl ReferenceLimits {
    /// At the pose `geom` (the rigid contact angles do not depend on the
    /// loads); eq. (2) only with `fy_over_w` (the wheelset analysis).
    pub fn at(geom: &CriticalGeometry, mu: f64, fy_over_w: Option<f64>) -> Self {
        let eq2 = fy_over_w.and_then(|fy_over_w| {
            let case = FlangeClimbCase {
                flange_angle: geom.flange.contact_angle,
                mu_flange: mu,
                tread_angle: geom.tread.contact_angle,
                mu_tread: mu,
                fy_over_w,
            };
            wheel_load_reduction_limit(&case).ok()
        });
        Self {
            nadal: nadal(geom.flange.contact_angle, mu).ok(),
            eq2,
        }
    }
}
