//! The random records and the every-index criteria set of
//! `tests/engine_equals_formulas.rs`.

use derail_criteria::{CriteriaSet, Position, Record, Side, WheelChannels, WheelId};
use proptest::prelude::*;

/// A small deterministic generator (xorshift64*), uniform in [0, 1).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

/// The random record's shape.
#[derive(Debug, Clone)]
pub struct Shape {
    seed: u64,
    /// Sampling rate [Hz].
    pub rate: f64,
    samples: usize,
    axles: u32,
    /// Unloaded spans per wheel.
    lifts: usize,
    distance_channel: bool,
}

pub fn shapes() -> impl Strategy<Value = Shape> {
    (
        any::<u64>(),
        prop::sample::select(vec![500.0, 1000.0, 2000.0, 5000.0]),
        2_000usize..40_000,
        1u32..=4,
        0usize..4,
        any::<bool>(),
    )
        .prop_map(
            |(seed, rate, samples, axles, lifts, distance_channel)| Shape {
                seed: seed | 1,
                rate,
                samples,
                axles,
                lifts,
                distance_channel,
            },
        )
}

/// A record of `shape`: per wheel a load around its Q0 with a slow wave,
/// noise and unloaded spans (to zero or below, with ramps through the
/// unloaded threshold), and a lateral force whose Y/Q wanders across the
/// criteria's limits; a speed around 20 m/s that may stop.
pub fn record(shape: &Shape) -> Record {
    let mut rng = Rng(shape.seed);
    let n = shape.samples;
    let time: Vec<f64> = (0..n).map(|i| i as f64 / shape.rate).collect();
    let mut wheels = Vec::new();
    for axle in 1..=shape.axles {
        for side in [Side::Left, Side::Right] {
            let q0 = rng.range(50e3, 70e3);
            let (f1, f2) = (rng.range(0.2, 3.0), rng.range(5.0, 40.0));
            let (a1, a2) = (rng.range(0.05, 0.4), rng.range(0.0, 0.3));
            let (yq_mean, yq_amp) = (rng.range(0.1, 0.6), rng.range(0.1, 0.7));
            let mut q: Vec<f64> = time
                .iter()
                .map(|&t| {
                    let wave = a1 * (2.0 * std::f64::consts::PI * f1 * t).sin()
                        + a2 * (2.0 * std::f64::consts::PI * f2 * t).cos();
                    q0 * (1.0 + wave) + rng.range(-500.0, 500.0)
                })
                .collect();
            for _ in 0..shape.lifts {
                let at = (rng.next() * n as f64) as usize;
                let len = 1 + (rng.next() * 0.02 * shape.rate) as usize;
                let ramp = (rng.next() * 0.01 * shape.rate) as usize;
                let floor = rng.range(-2e3, 0.0);
                let from = at.saturating_sub(ramp);
                let to = (at + len + ramp).min(n);
                for (k, qk) in q.iter_mut().enumerate().take(to).skip(from) {
                    let edge = if k < at {
                        (at - k) as f64 / (ramp + 1) as f64
                    } else if k >= at + len {
                        (k + 1 - at - len) as f64 / (ramp + 1) as f64
                    } else {
                        0.0
                    };
                    *qk = floor + edge * (*qk - floor);
                }
            }
            let y: Vec<f64> = time
                .iter()
                .zip(&q)
                .map(|(&t, &q)| {
                    let yq = yq_mean + yq_amp * (2.0 * std::f64::consts::PI * f1 * 1.7 * t).sin();
                    yq * q.max(q0 * 0.2) + rng.range(-2e3, 2e3)
                })
                .collect();
            wheels.push(WheelChannels {
                id: WheelId::new(axle, side),
                y,
                q,
                x: None,
                q0: Some(q0),
                flange_angle: Some(70f64.to_radians()),
            });
        }
    }
    let stop = (rng.next() * n as f64) as usize;
    let speed: Vec<f64> = time
        .iter()
        .enumerate()
        .map(|(i, &t)| {
            if (stop..stop + n / 20).contains(&i) {
                0.0
            } else {
                20.0 + 5.0 * (0.3 * t).sin()
            }
        })
        .collect();
    let position = if shape.distance_channel {
        let mut s = vec![0.0];
        for i in 1..n {
            s.push(s[i - 1] + 0.5 * (speed[i - 1] + speed[i]) / shape.rate);
        }
        Position::Distance(s)
    } else {
        Position::Speed(speed)
    };
    Record {
        time,
        position,
        wheels,
        aux: Vec::new(),
    }
}

/// The limits of one case.
#[derive(Debug, Clone)]
pub struct Limits {
    yq: f64,
    yq_peak: f64,
    sum_y: f64,
    net_lv: f64,
    side_lv: f64,
    side_v: f64,
    vertical: f64,
    dq: f64,
}

pub fn limits() -> impl Strategy<Value = Limits> {
    (
        0.3f64..0.9,
        0.6f64..1.2,
        15e3f64..45e3,
        0.05f64..0.4,
        0.3f64..0.9,
        0.3f64..0.9,
        0.05f64..0.6,
        0.3f64..0.9,
    )
        .prop_map(
            |(yq, yq_peak, sum_y, net_lv, side_lv, side_v, vertical, dq)| Limits {
                yq,
                yq_peak,
                sum_y,
                net_lv,
                side_lv,
                side_v,
                vertical,
                dq,
            },
        )
}

/// A set with a criterion on every index: Y/Q runs (t0) and peak, Y/Q
/// windows in distance and in time, dQ/Q0, the axle sum, K, and every
/// derived quantity with runs (upper, lower and two-sided limits, in time
/// and distance) and windows (mean and rms); `filter` adds a low-pass to
/// every criterion but K.
pub fn every_index(l: &Limits, name: &str, filter: Option<f64>) -> CriteriaSet {
    let f = filter.map_or(String::new(), |fc| {
        format!("filter = {{ kind = \"butterworth\", order = 4, cutoff_hz = {fc} }}\n")
    });
    let c = |id: &str, body: &str| format!("[[criterion]]\nid = \"{id}\"\n{f}{body}\n");
    let run = |domain: &str, length: f64| {
        format!(
            "duration = {{ kind = \"min_run_length\", domain = \"{domain}\", length = {length} }}"
        )
    };
    let mut text = format!("name = \"{name}\"\nconfidence = \"I\"\n");
    for (id, body) in [
        (
            "yq_t0",
            format!(
                "quantity = \"yq\"\nlimit = {{ constant = {} }}\ncomparison = \"<=\"\nduration = {{ kind = \"longest_run\", domain = \"time\", max = 0.015, comparison = \"<=\" }}",
                l.yq
            ),
        ),
        (
            "yq_peak",
            format!(
                "quantity = \"yq\"\nlimit = {{ constant = {} }}\ncomparison = \"<=\"",
                l.yq_peak
            ),
        ),
        (
            "yq_2m",
            format!(
                "quantity = \"yq\"\nwindow = {{ domain = \"distance\", length = 2.0, step = 0.5 }}\nlimit = {{ constant = {} }}\ncomparison = \"<=\"",
                l.yq
            ),
        ),
        (
            "yq_50ms",
            format!(
                "quantity = \"yq\"\nwindow = {{ domain = \"time\", length = 0.05, step = 0.02 }}\nlimit = {{ constant = {} }}\ncomparison = \"<=\"",
                l.yq
            ),
        ),
        (
            "dq",
            format!(
                "quantity = \"dq_q0\"\nlimit = {{ constant = {} }}\ncomparison = \"<=\"",
                l.dq
            ),
        ),
        (
            "dq_runs",
            format!(
                "quantity = \"dq_q0\"\nlimit = {{ constant = {} }}\ncomparison = \"<\"\n{}",
                l.dq,
                run("time", 0.01)
            ),
        ),
        (
            "dq_2m",
            format!(
                "quantity = \"dq_q0\"\nwindow = {{ domain = \"distance\", length = 2.0, step = 2.0 }}\nlimit = {{ constant = {} }}\ncomparison = \"<=\"",
                l.dq
            ),
        ),
        (
            "axle_sum",
            "quantity = \"axle_sum_yq\"\nlimit = { constant = 1.5 }\ncomparison = \"<=\""
                .to_string(),
        ),
        (
            "sum_y_runs",
            format!(
                "quantity = \"track_shift_force\"\nlimit = {{ constant = {} }}\ncomparison = \"<=\"\n{}",
                l.sum_y,
                run("distance", 1.524)
            ),
        ),
        (
            "sum_y_rms",
            format!(
                "quantity = \"track_shift_force\"\nwindow = {{ domain = \"distance\", length = 2.0, step = 0.5, reducer = \"rms\" }}\nlimit = {{ constant = {} }}\ncomparison = \"<=\"",
                l.sum_y
            ),
        ),
        (
            "net_lv",
            format!(
                "quantity = \"net_axle_lv\"\nlimit = {{ constant = {} }}\ncomparison = \"<\"\n{}",
                l.net_lv,
                run("time", 0.02)
            ),
        ),
        (
            "side_lv",
            format!(
                "quantity = \"truck_side_lv\"\nlimit = {{ constant = {} }}\ncomparison = \"<=\"\n{}",
                l.side_lv,
                run("distance", 1.524)
            ),
        ),
        (
            "side_lv_2m",
            format!(
                "quantity = \"truck_side_lv\"\nwindow = {{ domain = \"time\", length = 0.1, step = 0.05 }}\nlimit = {{ constant = {} }}\ncomparison = \"<=\"",
                l.side_lv
            ),
        ),
        (
            "side_v",
            format!(
                "quantity = \"truck_side_vertical\"\nlimit = {{ constant = {} }}\ncomparison = \">\"\n{}",
                l.side_v,
                run("distance", 1.524)
            ),
        ),
        (
            "vertical",
            format!(
                "quantity = \"wheel_vertical_load_ratio\"\nlimit = {{ constant = {} }}\ncomparison = \">=\"\n{}",
                l.vertical,
                run("time", 0.01)
            ),
        ),
        (
            "vertical_min",
            format!(
                "quantity = \"wheel_vertical_load_ratio\"\nlimit = {{ constant = {} }}\ncomparison = \">\"\nstatistic = \"min\"",
                l.vertical
            ),
        ),
    ] {
        text.push_str(&c(id, &body));
    }
    if filter.is_none() {
        text.push_str("[[criterion]]\nid = \"k\"\nquantity = \"k_ratio\"\nlimit = { constant = 1.5 }\ncomparison = \"<=\"\n");
    }
    CriteriaSet::from_toml_str(&text, name).expect("the test's set is valid")
}
