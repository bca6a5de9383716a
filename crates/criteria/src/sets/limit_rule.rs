//! The limit a criterion compares its value with, as written in a criteria
//! set, and how it becomes a number for one wheel or axle.

use crate::error::{CriteriaError, Result};
use crate::formulas::limits::{FlangeClimbCase, nadal, weinstock, wheel_load_reduction_limit};
use crate::record::WheelChannels;

/// A limit value, constant or computed from the vehicle.
///
/// In TOML: `limit = { constant = 0.8 }`,
/// `limit = { by_flange_angle = [{ from_deg = 60, value = 0.8 }, { from_deg = 70, value = 1.0 }] }`,
/// `limit = { nadal = { mu = 0.5 } }`, `limit = { weinstock = { mu = 0.3 } }`,
/// `limit = { wheel_load_reduction = { flange_angle_deg = 60, mu_flange = 0.2, tread_slope = 0.05, mu_tread = 0.2 } }`,
/// `limit = { prudhomme = { alpha = 1.0 } }`,
/// `limit = { inverse_time = { limit = 0.8, below_s = 0.05 } }`,
/// `limit = { by_zone = [{ zone = "R>400", value = 0.8 }, { zone = "250-400", value = 0.9 }] }`.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum LimitRule {
    /// The same limit for every subject (in the quantity's unit).
    Constant(f64),
    /// A step table by the wheel's flange angle: the value of the last step
    /// whose `from_deg` the angle reaches. Below the first step there is no
    /// value (an error asking for an explicit limit).
    ByFlangeAngle(Vec<FlangeStep>),
    /// Nadal's formula, paper eq. (1), at the wheel's flange angle unless
    /// `flange_angle_deg` is given.
    Nadal {
        /// Friction coefficient at the flange contact.
        mu: f64,
        #[serde(default)]
        /// Flange angle \[deg\]; `None`: the wheel's.
        flange_angle_deg: Option<f64>,
    },
    /// Weinstock's axle sum, paper eq. (3), at the smaller flange angle of the
    /// axle's two wheels (the lower limit) unless `flange_angle_deg` is given.
    Weinstock {
        /// Friction coefficient of the flanging wheel.
        mu: f64,
        #[serde(default)]
        /// Flange angle \[deg\]; `None`: the smaller of the axle's two.
        flange_angle_deg: Option<f64>,
    },
    /// The wheel load reduction limit of paper eq. (2).
    WheelLoadReduction(WheelLoadReductionLimit),
    /// Prud'homme's track shift force limit `alpha (base_kn + P0/3)` kN, P0
    /// the static axle load in kN (the sum of the axle's static wheel loads):
    /// base 10 kN (Prud'homme; EN 14363 `(sum Y)lim`, alpha = 1.0 for
    /// passenger vehicles and locomotives, 0.85 for freight wagons,
    /// `docs/presets-sources.md` §2.2, [U]); base 15 kN is the
    /// GB/T 5599 wheelset lateral force limit (§4.2, [S]).
    Prudhomme {
        /// The factor alpha (1.0 passenger, 0.85 freight).
        alpha: f64,
        #[serde(default = "prudhomme_base_kn")]
        /// The constant term \[kN\] (10 Prud'homme, 15 GB/T 5599).
        base_kn: f64,
    },
    /// The JNR duration-dependent limit (§5.1): `limit` for events lasting
    /// at least `below_s`, and `limit below_s / t` for shorter ones
    /// (0.8 and 0.04/t with below_s = 0.05 s; the 0.04 is continuity, [I]).
    /// Each run above `limit` is judged by its peak against the curve at
    /// its duration.
    InverseTime {
        /// The limit for runs at least `below_s` long.
        limit: f64,
        /// The duration \[s\] below which the limit rises as `1 / t`.
        below_s: f64,
    },
    /// A constant per test zone of the set (radius- or speed-dependent
    /// limits): the criterion is judged in each zone listed.
    ByZone(Vec<ZoneLimit>),
}

fn prudhomme_base_kn() -> f64 {
    10.0
}

/// One row of a [`LimitRule::ByZone`] table.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ZoneLimit {
    /// The zone's name.
    pub zone: String,
    /// The limit in that zone.
    pub value: f64,
}

/// What a limit may depend on, for one wheel, axle or bogie side.
#[derive(Debug, Clone, Copy)]
pub(crate) struct LimitAt<'a> {
    /// The subject's wheels (one for a wheel quantity).
    pub wheels: &'a [&'a WheelChannels],
    /// Static axle load P0 \[N\], when known.
    pub p0: Option<f64>,
    /// The test zone the value is judged in.
    pub zone: Option<&'a str>,
    /// An explicit Y/Q limit replacing flange-angle tables.
    pub yq_override: Option<f64>,
    pub criterion: &'a str,
}

/// One step of a [`LimitRule::ByFlangeAngle`] table.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlangeStep {
    /// The step applies from this flange angle on \[deg\].
    pub from_deg: f64,
    /// The limit from that angle on.
    pub value: f64,
}

/// Paper eq. (2) in the units a criteria set is written in.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelLoadReductionLimit {
    /// Flange angle of the climbing wheel \[deg\].
    pub flange_angle_deg: f64,
    /// Friction coefficient at the flange contact.
    pub mu_flange: f64,
    /// Tread slope of the other wheel, `tan a_R` (1/20 = 0.05 for a 1/20 cone).
    pub tread_slope: f64,
    /// Friction coefficient at the other wheel's tread.
    pub mu_tread: f64,
    /// Fy / W, lateral force at the axle centre over the axle load.
    #[serde(default)]
    pub fy_over_w: f64,
}

impl WheelLoadReductionLimit {
    /// The case in SI units (radians).
    pub fn case(&self) -> FlangeClimbCase {
        FlangeClimbCase {
            flange_angle: self.flange_angle_deg.to_radians(),
            mu_flange: self.mu_flange,
            tread_angle: self.tread_slope.atan(),
            mu_tread: self.mu_tread,
            fy_over_w: self.fy_over_w,
        }
    }
}

impl LimitRule {
    /// A reason why the rule is unusable, if any (checked when a set loads).
    pub(crate) fn problem(&self) -> Option<String> {
        let bad = |v: f64| !v.is_finite();
        match self {
            LimitRule::Constant(v) if bad(*v) => Some(format!("limit {v} is not finite")),
            // Every quantity a limit bounds is a magnitude (a ratio, a
            // force, a run length): a negative limit is a typo, not a rule.
            LimitRule::Constant(v) if *v < 0.0 => Some(format!(
                "key `limit`: constant = {v} is below zero; a limit of a ratio, force or run length is 0 or more"
            )),
            LimitRule::ByFlangeAngle(steps) if steps.is_empty() => {
                Some("the flange angle table is empty".into())
            }
            LimitRule::ByFlangeAngle(steps) => {
                if steps.iter().any(|s| bad(s.from_deg) || bad(s.value)) {
                    Some("the flange angle table has a value that is not finite".into())
                } else if let Some(st) = steps.iter().find(|s| !(0.0..90.0).contains(&s.from_deg)) {
                    Some(format!(
                        "key `limit.by_flange_angle`: from_deg = {} is outside 0 to below 90 deg (a flange angle)",
                        st.from_deg
                    ))
                } else if let Some(st) = steps.iter().find(|s| s.value < 0.0) {
                    Some(format!(
                        "key `limit.by_flange_angle`: value = {} (from_deg = {}) is below zero; a Y/Q limit is 0 or more",
                        st.value, st.from_deg
                    ))
                } else if steps.windows(2).any(|w| w[1].from_deg <= w[0].from_deg) {
                    Some("the flange angle table must list angles in increasing order".into())
                } else {
                    None
                }
            }
            LimitRule::Nadal {
                mu,
                flange_angle_deg,
            }
            | LimitRule::Weinstock {
                mu,
                flange_angle_deg,
            } => {
                if !(mu.is_finite() && *mu >= 0.0) {
                    Some(format!(
                        "friction coefficient mu = {mu} must be finite and >= 0"
                    ))
                } else {
                    flange_angle_deg
                        .filter(|d| !(d.is_finite() && *d > 0.0 && *d < 90.0))
                        .map(|d| {
                            format!("flange angle {d} deg must lie strictly between 0 and 90 deg")
                        })
                }
            }
            LimitRule::WheelLoadReduction(p) => wheel_load_reduction_limit(&p.case())
                .err()
                .map(|e| e.to_string()),
            LimitRule::Constant(_) => None,
            LimitRule::Prudhomme { alpha, base_kn } => {
                (!(alpha.is_finite() && *alpha > 0.0 && base_kn.is_finite() && *base_kn >= 0.0))
                    .then(|| {
                        format!("Prud'homme alpha = {alpha} and base {base_kn} kN must be positive")
                    })
            }
            LimitRule::InverseTime { limit, below_s } => (!(limit.is_finite()
                && *limit > 0.0
                && below_s.is_finite()
                && *below_s > 0.0))
                .then(|| {
                    format!("inverse-time limit {limit} and duration {below_s} s must be positive")
                }),
            LimitRule::ByZone(table) if table.is_empty() => {
                Some("the by-zone table is empty".into())
            }
            LimitRule::ByZone(table) => table
                .iter()
                .find(|z| bad(z.value))
                .map(|z| format!("zone `{}`: limit {} is not finite", z.zone, z.value)),
        }
    }

    /// The limit's value for one subject (wheel, axle or bogie side) in one
    /// zone; for an inverse-time rule, the level that defines its runs.
    pub(crate) fn value(&self, at: &LimitAt) -> Result<f64> {
        match self {
            LimitRule::Prudhomme { alpha, base_kn } => {
                let p0 = at.p0.ok_or_else(|| CriteriaError::StaticAxleLoadUnknown {
                    axle: at.wheels.first().map_or(0, |w| w.id.axle),
                    criterion: at.criterion.to_string(),
                })?;
                // alpha (base + P0[kN] / 3) kN, in newtons.
                Ok(alpha * (base_kn * 1e3 + p0 / 3.0))
            }
            LimitRule::InverseTime { limit, .. } => Ok(*limit),
            LimitRule::ByZone(table) => {
                let zone = at.zone.unwrap_or_default();
                table
                    .iter()
                    .find(|z| z.zone == zone)
                    .map(|z| z.value)
                    .ok_or_else(|| {
                        CriteriaError::InvalidConfig(format!(
                            "criterion `{}`: no by-zone limit for zone `{zone}`",
                            at.criterion
                        ))
                    })
            }
            LimitRule::Weinstock { .. } => self.for_axle(at.wheels, at.criterion),
            _ => match at.wheels {
                [w] => self.for_wheel(w, at.yq_override, at.criterion),
                wheels => self.for_axle(wheels, at.criterion),
            },
        }
    }

    /// The limit for one wheel. `yq_override` (a limit the user gave
    /// explicitly) replaces a flange-angle table.
    pub(crate) fn for_wheel(
        &self,
        wheel: &WheelChannels,
        yq_override: Option<f64>,
        criterion: &str,
    ) -> Result<f64> {
        let angle = || {
            wheel
                .flange_angle
                .ok_or_else(|| CriteriaError::FlangeAngleUnknown {
                    wheel: wheel.id,
                    criterion: criterion.to_string(),
                })
        };
        match self {
            LimitRule::Constant(v) => Ok(*v),
            LimitRule::ByFlangeAngle(steps) => match yq_override {
                Some(v) => Ok(v),
                None => flange_step_value(steps, wheel, angle()?, criterion),
            },
            LimitRule::Nadal {
                mu,
                flange_angle_deg,
            } => {
                let a = match flange_angle_deg {
                    Some(d) => d.to_radians(),
                    None => angle()?,
                };
                nadal(a, *mu)
            }
            LimitRule::Weinstock { .. } => self.for_axle(&[wheel], criterion),
            LimitRule::WheelLoadReduction(p) => wheel_load_reduction_limit(&p.case()),
            LimitRule::InverseTime { limit, .. } => Ok(*limit),
            LimitRule::Prudhomme { .. } | LimitRule::ByZone(_) => {
                Err(CriteriaError::InvalidConfig(format!(
                    "criterion `{criterion}`: this limit depends on the static axle load or the zone"
                )))
            }
        }
    }

    /// The limit for an axle quantity (axle sum, K) from the axle's wheels.
    pub(crate) fn for_axle(&self, wheels: &[&WheelChannels], criterion: &str) -> Result<f64> {
        match self {
            LimitRule::Weinstock {
                mu,
                flange_angle_deg,
            } => {
                let a = match flange_angle_deg {
                    Some(d) => d.to_radians(),
                    None => {
                        let mut min = f64::INFINITY;
                        for w in wheels {
                            let a = w.flange_angle.ok_or_else(|| {
                                CriteriaError::FlangeAngleUnknown {
                                    wheel: w.id,
                                    criterion: criterion.to_string(),
                                }
                            })?;
                            min = min.min(a);
                        }
                        min
                    }
                };
                weinstock(a, *mu)
            }
            LimitRule::Constant(v) => Ok(*v),
            _ => Err(CriteriaError::InvalidConfig(format!(
                "criterion `{criterion}`: an axle quantity takes a constant or a Weinstock limit"
            ))),
        }
    }
}

/// The value of the last step whose `from_deg` the flange angle reaches.
fn flange_step_value(
    steps: &[FlangeStep],
    wheel: &WheelChannels,
    angle: f64,
    criterion: &str,
) -> Result<f64> {
    let deg = angle.to_degrees();
    // 1e-9 deg absorbs the rounding of a degree value sent through radians.
    steps
        .iter()
        .rev()
        .find(|s| deg + 1e-9 >= s.from_deg)
        .map(|s| s.value)
        .ok_or_else(|| CriteriaError::FlangeAngleOutOfTable {
            wheel: wheel.id,
            angle_deg: deg,
            min_deg: steps.first().map_or(f64::NAN, |s| s.from_deg),
            criterion: criterion.to_string(),
        })
}
