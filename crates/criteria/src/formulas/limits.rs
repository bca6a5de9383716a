//! Theoretical limits of the derailment indices (Ishida & Matsuo 1999,
//! section 2, equations (1) to (3); restated in `docs/paper.md` §1).
//!
//! Angles are in radians, friction coefficients dimensionless. Every function
//! checks its domain and returns an error rather than a meaningless number
//! (a negative denominator, an angle outside (0, 90 deg)).

use crate::error::{CriteriaError, Result};

fn check_angle(what: &'static str, angle: f64) -> Result<()> {
    if angle.is_finite() && angle > 0.0 && angle < std::f64::consts::FRAC_PI_2 {
        Ok(())
    } else {
        Err(CriteriaError::InvalidLimitInput {
            what,
            reason: format!(
                "contact angle {} deg must lie strictly between 0 and 90 deg",
                angle.to_degrees()
            ),
        })
    }
}

fn check_mu(what: &'static str, mu: f64) -> Result<()> {
    if mu.is_finite() && mu >= 0.0 {
        Ok(())
    } else {
        Err(CriteriaError::InvalidLimitInput {
            what,
            reason: format!("friction coefficient {mu} must be finite and >= 0"),
        })
    }
}

/// Nadal's single-wheel limit, paper eq. (1):
/// `(Y/Q)_lim = (tan a - mu) / (1 + mu tan a)`,
/// with `a` the flange contact angle \[rad\] and `mu` the friction coefficient
/// at the flange contact. This is also `lambda_L` of eq. (2).
pub fn nadal(flange_angle: f64, mu: f64) -> Result<f64> {
    check_angle("Nadal's formula (eq. 1)", flange_angle)?;
    check_mu("Nadal's formula (eq. 1)", mu)?;
    let t = flange_angle.tan();
    Ok((t - mu) / (1.0 + mu * t))
}

/// Weinstock's axle-sum limit, paper eq. (3):
/// `(sum |Y/Q|)_lim = (tan a - mu) / (1 + mu tan a) + mu`,
/// Nadal's value of the flanging wheel plus the friction of the other wheel.
pub fn weinstock(flange_angle: f64, mu: f64) -> Result<f64> {
    check_angle("Weinstock's criterion (eq. 3)", flange_angle)?;
    check_mu("Weinstock's criterion (eq. 3)", mu)?;
    Ok(nadal(flange_angle, mu)? + mu)
}

/// The lateral/vertical force ratio the non-flanging wheel's tread contact can
/// carry while it slides outward, paper eq. (2):
/// `lambda_R = (tan a_R + mu_R) / (1 - mu_R tan a_R)`.
pub fn lambda_non_flanging(contact_angle: f64, mu: f64) -> Result<f64> {
    const WHAT: &str = "lambda_R of eq. (2)";
    check_angle(WHAT, contact_angle)?;
    check_mu(WHAT, mu)?;
    let t = contact_angle.tan();
    let den = 1.0 - mu * t;
    if den <= 0.0 {
        return Err(CriteriaError::InvalidLimitInput {
            what: WHAT,
            reason: format!("1 - mu_R tan a_R = {den} must be positive"),
        });
    }
    Ok((t + mu) / den)
}

/// The case of eq. (2): the left wheel climbs its rail (docs/paper.md §1).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlangeClimbCase {
    /// Flange contact angle of the climbing (left) wheel, a_L \[rad\].
    pub flange_angle: f64,
    /// Friction coefficient at the flange contact, mu_L.
    pub mu_flange: f64,
    /// Contact angle of the other wheel's tread, a_R \[rad\] (tan a_R = 1/20
    /// for a conical 1/20 tread).
    pub tread_angle: f64,
    /// Friction coefficient at that tread contact, mu_R.
    pub mu_tread: f64,
    /// Lateral force at the axle mass centre over the axle load, Fy / W;
    /// positive pushes the wheelset toward the climbing wheel.
    pub fy_over_w: f64,
}

/// Limit of the wheel load reduction ratio, paper eq. (2):
/// `(dQ/Q0)_lim = (lL - lR)/(lL + lR) - 2 Fy / (W (lL + lR))`,
/// `lL` = Nadal of the flanging wheel ([`nadal`]), `lR` = [`lambda_non_flanging`].
/// With `Fy = 0` this is Kunieda's formula. Derivation (docs/paper.md §1):
/// lateral balance `lL QL = Fy + lR QR` with `QL = Q0 - dQ`, `QR = Q0 + dQ`,
/// `W = 2 Q0`.
pub fn wheel_load_reduction_limit(case: &FlangeClimbCase) -> Result<f64> {
    if !case.fy_over_w.is_finite() {
        return Err(CriteriaError::InvalidLimitInput {
            what: "eq. (2)",
            reason: format!("Fy/W = {} must be finite", case.fy_over_w),
        });
    }
    let ll = nadal(case.flange_angle, case.mu_flange)?;
    let lr = lambda_non_flanging(case.tread_angle, case.mu_tread)?;
    let sum = ll + lr;
    if sum <= 0.0 {
        return Err(CriteriaError::InvalidLimitInput {
            what: "eq. (2)",
            reason: format!("lambda_L + lambda_R = {sum} must be positive"),
        });
    }
    Ok((ll - lr) / sum - 2.0 * case.fy_over_w / sum)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_outside_the_open_quadrant_are_rejected() {
        assert!(nadal(0.0, 0.3).is_err());
        assert!(nadal(std::f64::consts::FRAC_PI_2, 0.3).is_err());
        assert!(nadal(1.0, -0.1).is_err());
        assert!(nadal(f64::NAN, 0.3).is_err());
    }

    #[test]
    fn a_steep_sliding_tread_without_equilibrium_is_rejected() {
        // mu tan a >= 1: the tread cannot hold any lateral force.
        assert!(lambda_non_flanging(80f64.to_radians(), 0.5).is_err());
    }
}
