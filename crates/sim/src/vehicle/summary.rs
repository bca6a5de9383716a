//! What a passage amounts to, per wheel: the rise and the paper's mean
//! rise velocity (section 3.2.2, Figs. 5 and 6), whether it derailed; and
//! the record judged by the criteria core's `rtri-turnout` set.
//!
//! Definitions (also in `docs/validation.md`):
//! * `max_rise_m`: the largest rise Z of the wheel (its height above its
//!   rail less that at rest), with its time and the wheel's running
//!   distance there (`max_rise_s_m`).
//! * `climb_start_s_m` (`_t_s`): where the rise last passed the climb
//!   threshold (default 1 mm) upward before its maximum, interpolated
//!   between samples; none when the rise stays below it.
//! * `climb_distance_m` (`climb_time_s`): from there to the maximum.
//! * `mean_rise_velocity_m_s`: the rise gained over that time,
//!   `(max_rise - threshold) / climb_time` (the paper's z / t).
//! * `derailed`: the run stopped with this wheel's flange over the crown
//!   of its rail (or its rise past the stop rise).

use super::build::Vehicle;
use super::error::VehicleError;
use super::run::{VehicleEnd, VehicleTrace};
use derail_criteria::{CriteriaSet, EvalConfig, Evaluation, evaluate};

/// The rise statistics of one wheel.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct WheelRise {
    pub wheel: String,
    pub max_rise_m: f64,
    pub max_rise_t_s: f64,
    pub max_rise_s_m: f64,
    pub climb_start_t_s: Option<f64>,
    pub climb_start_s_m: Option<f64>,
    pub climb_distance_m: Option<f64>,
    pub climb_time_s: Option<f64>,
    pub mean_rise_velocity_m_s: Option<f64>,
    pub derailed: bool,
}

/// Rise statistics of a series `rise` (m) sampled at `time` (s), with the
/// wheel's running distance `distance` (m), for `threshold` (m): the
/// criteria core's definition ([`derail_criteria::rise_statistics`]), which
/// `derail evaluate` applies to the record's rise channels too.
pub fn rise_statistics(
    wheel: &str,
    time: &[f64],
    distance: &[f64],
    rise: &[f64],
    threshold: f64,
    derailed: bool,
) -> WheelRise {
    let r = derail_criteria::rise_statistics(time, Some(distance), rise, threshold);
    let nan = f64::NAN;
    WheelRise {
        wheel: wheel.to_string(),
        max_rise_m: r.map_or(nan, |r| r.max_rise_m),
        max_rise_t_s: r.map_or(nan, |r| r.max_rise_t_s),
        max_rise_s_m: r.and_then(|r| r.max_rise_s_m).unwrap_or(nan),
        climb_start_t_s: r.and_then(|r| r.climb_start_t_s),
        climb_start_s_m: r.and_then(|r| r.climb_start_s_m),
        climb_distance_m: r.and_then(|r| r.climb_distance_m),
        climb_time_s: r.and_then(|r| r.climb_time_s),
        mean_rise_velocity_m_s: r.and_then(|r| r.mean_rise_velocity_m_s),
        derailed,
    }
}

/// How a passage ended, for tables: 0 no wheel climbed, 1 one climbed, 2
/// one derailed (3: a failed sweep case).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PassageStatus {
    NoClimb,
    Climbed,
    Derailed,
}

impl PassageStatus {
    pub fn code(self) -> f64 {
        match self {
            PassageStatus::NoClimb => 0.0,
            PassageStatus::Climbed => 1.0,
            PassageStatus::Derailed => 2.0,
        }
    }
}

/// The summary of one passage (`summary.json`, a sweep row).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PassageSummary {
    pub status: PassageStatus,
    pub wheels: Vec<WheelRise>,
    /// Static wheel loads `[axle][left, right]` (N) and K = Q_R / Q_L per
    /// axle.
    pub static_loads_n: [[f64; 2]; 4],
    pub static_k: [f64; 4],
    /// Liners `[axle][left, right]` and air-spring height offsets
    /// `[bogie][left, right]` that set the unbalance (m).
    pub liners_m: [[f64; 2]; 4],
    pub air_spring_heights_m: [[f64; 2]; 2],
    pub derailed_t_s: Option<f64>,
    pub time_step_s: f64,
    pub steps: usize,
    pub geometry_lookups: usize,
    pub jacobians: usize,
}

impl PassageSummary {
    /// The statistics of wheel `name` (`1R`).
    pub fn wheel(&self, name: &str) -> Option<&WheelRise> {
        self.wheels.iter().find(|w| w.wheel == name)
    }
}

impl Vehicle {
    /// The passage's summary and its evaluation by `rtri-turnout`.
    pub fn summarize(
        &self,
        trace: &VehicleTrace,
    ) -> Result<(PassageSummary, Evaluation), VehicleError> {
        if trace.is_empty() {
            return Err(VehicleError::Run {
                t: 0.0,
                detail: "the run recorded no sample".into(),
            });
        }
        let threshold = self.model.config.solver.climb_rise;
        let mut wheels = Vec::with_capacity(8);
        for a in 0..4 {
            let distance: Vec<f64> = trace
                .distance
                .iter()
                .map(|s| s - trace.axle_offsets[a])
                .collect();
            for k in 0..2 {
                let name = format!("{}{}", a + 1, if k == 0 { "L" } else { "R" });
                let derailed = matches!(trace.end, VehicleEnd::Derailed { axle, side, .. } if axle == a + 1 && side == k);
                wheels.push(rise_statistics(
                    &name,
                    &trace.time,
                    &distance,
                    &trace.wheels[a][k].rise,
                    threshold,
                    derailed,
                ));
            }
        }
        let status = if matches!(trace.end, VehicleEnd::Derailed { .. }) {
            PassageStatus::Derailed
        } else if wheels.iter().any(|w| w.climb_start_t_s.is_some()) {
            PassageStatus::Climbed
        } else {
            PassageStatus::NoClimb
        };
        let set = CriteriaSet::builtin("rtri-turnout")?;
        let eval = evaluate(&self.to_record(trace), &set, &EvalConfig::default())?;
        let st = &self.statics;
        Ok((
            PassageSummary {
                status,
                wheels,
                static_loads_n: st.loads,
                static_k: std::array::from_fn(|a| st.k(a)),
                liners_m: st.settings.liners,
                air_spring_heights_m: st.settings.air_heights,
                derailed_t_s: match trace.end {
                    VehicleEnd::Derailed { t, .. } => Some(t),
                    VehicleEnd::Completed => None,
                },
                time_step_s: trace.time_step,
                steps: trace.steps,
                geometry_lookups: trace.lookups,
                jacobians: trace.jacobians,
            },
            eval,
        ))
    }
}
