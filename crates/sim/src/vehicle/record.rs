//! A passage as a criteria-core record: what `derail evaluate` reads, so a
//! simulated run is judged by the same code as a measured one.
//!
//! Channels: `time`, `distance` (the leading axle's running distance, m;
//! axle a stands `axle_offsets[a]` behind it), per wheel `Y<a><L|R>`,
//! `Q<a><L|R>`, `X<a><L|R>` (N, record convention) with the wheel's
//! static load Q0 from the static solution and the nominal flange angle;
//! auxiliary channels (SI):
//!
//! | name | unit | meaning |
//! |---|---|---|
//! | `Z1L` .. `Z4R` | m | wheel rise: height of the wheel above its rail less that at rest |
//! | `attack_1` .. `attack_4` | rad | wheelset yaw relative to the rails (+ nose left) |
//! | `lateral_1` .. `lateral_4` | m | wheelset lateral shift between the gauge lines (+ left) |
//! | `body_y`, `body_z` | m | car body lateral shift and height change from rest, track frame |
//! | `body_roll`, `body_pitch`, `body_yaw` | rad | car body angles, track frame |
//! | `tread_load_1L`, `flange_load_1L`, ... | N | normal forces of the tread and flange contacts |

use super::build::Vehicle;
use super::run::VehicleTrace;
use derail_criteria::{AuxChannel, Position, Record, Side, WheelChannels, WheelId};

/// The rise channel of wheel `side` of axle `axle` (1-4): `Z1L` .. `Z4R`.
pub fn rise_channel(axle: usize, side: usize) -> String {
    let side = if side == 0 { Side::Left } else { Side::Right };
    derail_criteria::rise_channel(WheelId::new(axle as u32, side))
}

impl Vehicle {
    /// The record of `trace`.
    pub fn to_record(&self, trace: &VehicleTrace) -> Record {
        let sides = [Side::Left, Side::Right];
        let mut wheels = Vec::with_capacity(8);
        let aux = |name: String, unit: &str, values: &[f64]| AuxChannel {
            name,
            unit: unit.to_string(),
            values: values.to_vec(),
        };
        let mut channels = Vec::new();
        for a in 0..4 {
            for (k, &side) in sides.iter().enumerate() {
                let w = &trace.wheels[a][k];
                wheels.push(WheelChannels {
                    id: WheelId::new(a as u32 + 1, side),
                    y: w.y.clone(),
                    q: w.q.clone(),
                    x: Some(w.x.clone()),
                    q0: Some(self.statics.loads[a][k]),
                    flange_angle: Some(self.model.flange_angle()),
                });
                channels.push(aux(rise_channel(a + 1, k), "m", &w.rise));
            }
        }
        for a in 0..4 {
            channels.push(aux(format!("attack_{}", a + 1), "rad", &trace.attack[a]));
            channels.push(aux(format!("lateral_{}", a + 1), "m", &trace.lateral[a]));
        }
        for (i, (name, unit)) in [
            ("body_y", "m"),
            ("body_z", "m"),
            ("body_roll", "rad"),
            ("body_pitch", "rad"),
            ("body_yaw", "rad"),
        ]
        .into_iter()
        .enumerate()
        {
            channels.push(aux(name.into(), unit, &trace.car_body[i]));
        }
        for a in 0..4 {
            for k in 0..2 {
                let w = &trace.wheels[a][k];
                let id = format!("{}{}", a + 1, if k == 0 { "L" } else { "R" });
                channels.push(aux(format!("tread_load_{id}"), "N", &w.tread_normal));
                channels.push(aux(format!("flange_load_{id}"), "N", &w.flange_normal));
            }
        }
        Record {
            time: trace.time.clone(),
            position: Position::Distance(trace.distance.clone()),
            wheels,
            aux: channels,
        }
    }
}
