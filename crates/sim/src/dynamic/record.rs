//! A simulated run as a record of the criteria core
//! (`derail_criteria::Record`): the form `derail evaluate` reads.
//!
//! Channels: `time`, `speed` (constant V), per wheel `Y1L`, `Q1L`, `X1L`,
//! `Y1R`, `Q1R`, `X1R` in the record convention, with Q0 and the nominal
//! flange angle per wheel; auxiliary channels (SI):
//!
//! | name | unit | meaning |
//! |---|---|---|
//! | `Z1L`, `Z1R` | m | wheel rise Z (the rise channels of `derail evaluate`): height above the rail less its value at t = 0 ([`super::DynamicModel::wheel_height`]) |
//! | `fy` | N | applied lateral force Fy, + toward the left rail |
//! | `mx` | N m | applied roll moment Mx, + lifting the left wheel |
//! | `lateral_shift` | m | wheelset lateral shift y, + left |
//! | `roll` | rad | wheelset roll phi, + lifting the left wheel |
//! | `tread_load_1L`, `flange_load_1L`, `tread_load_1R`, `flange_load_1R` | N | normal forces of the tread and flange contacts |

use super::integrate::Trace;
use derail_criteria::{AuxChannel, Position, Record, Side, WheelChannels, WheelId};

/// The name of the auxiliary rise channel of `side` (`Z1L`, `Z1R`): the
/// default name [`derail_criteria::rise_channel`] reads.
pub fn rise_channel(side: Side) -> String {
    derail_criteria::rise_channel(WheelId::new(1, side))
}

impl Trace {
    /// The record of this run; `q0` (N) and `flange_angle` (rad) are stored
    /// with both wheels, `speed` (m/s) as the position channel.
    pub fn to_record(&self, q0: f64, flange_angle: f64, speed: f64) -> Record {
        let sides = [Side::Left, Side::Right];
        let wheels = sides
            .iter()
            .zip(&self.wheels)
            .map(|(&side, w)| WheelChannels {
                id: WheelId::new(1, side),
                y: w.y.clone(),
                q: w.q.clone(),
                x: Some(w.x.clone()),
                q0: Some(q0),
                flange_angle: Some(flange_angle),
            })
            .collect();
        let aux = |name: String, unit: &str, values: &[f64]| AuxChannel {
            name,
            unit: unit.to_string(),
            values: values.to_vec(),
        };
        let mut channels = Vec::new();
        for (&side, w) in sides.iter().zip(&self.wheels) {
            channels.push(aux(rise_channel(side), "m", &w.rise));
        }
        channels.push(aux("fy".into(), "N", &self.lateral_force));
        channels.push(aux("mx".into(), "N m", &self.roll_moment));
        channels.push(aux("lateral_shift".into(), "m", &self.lateral_shift));
        channels.push(aux("roll".into(), "rad", &self.roll));
        for (&side, w) in sides.iter().zip(&self.wheels) {
            let l = side.letter();
            channels.push(aux(format!("tread_load_1{l}"), "N", &w.tread_normal));
            channels.push(aux(format!("flange_load_1{l}"), "N", &w.flange_normal));
        }
        Record {
            time: self.time.clone(),
            position: Position::Speed(vec![speed; self.len()]),
            wheels,
            aux: channels,
        }
    }
}
