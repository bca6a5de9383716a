//! Acceptance checks of the vehicle model that do not need the turnout:
//! the static K set by liners and air springs, the symmetric vehicle on
//! straight track, the settled wheel loads, a free bounce against its
//! closed-form frequency with its energy kept, and the refusal of
//! out-of-range inputs.

mod vehicle_common;

use derail_sim::vehicle::state::{body, body_base};
use derail_sim::vehicle::suspension::G;
use derail_sim::vehicle::*;
use std::sync::Arc;
use vehicle_common::{config, tables, turnout, vehicle};

/// A straight track with the turnout file's plain rail on both sides.
fn straight() -> Arc<Track> {
    let points = turnout().sides[0][0].base.clone();
    Arc::new(Track::straight(1.067, &points, -100.0, 300.0).unwrap())
}

#[test]
fn static_k_of_the_leading_axle_is_the_requested_one() {
    for k in [1.0, 1.0 / 1.5, 1.0 / 2.5] {
        let v = vehicle(config(k, 15.0), turnout());
        let st = &v.statics;
        assert!(
            (st.k(0) / k - 1.0).abs() < 0.01,
            "K = {k}: static K {}",
            st.k(0)
        );
        // The loads carry the vehicle's weight (an independent sum).
        let total: f64 = st.loads.iter().flatten().sum();
        let weight = v.model.config().params.total_mass() * G;
        assert!(
            (total / weight - 1.0).abs() < 1e-6,
            "{total} N against {weight} N"
        );
        // K is set with liners and air-spring heights, not the loads.
        let s = st.settings;
        if k == 1.0 {
            // No liner but for rounding: the left and right contact points
            // are integrals summed in mirrored order.
            assert!(
                s.liners.iter().flatten().all(|&t| t.abs() < 1e-6),
                "K = 1 with liners {:?} m",
                s.liners
            );
        } else {
            assert!(s.liners[0][0] > 0.0 && s.liners[1][1] == s.liners[0][0]);
            assert!(s.air_heights[0][0] > 0.0 && s.air_heights[1][1] == s.air_heights[0][0]);
        }
    }
}

fn c_k1() -> f64 {
    VehicleParams::default().primary_stiffness.z
}

#[test]
fn given_liners_and_air_spring_heights_set_k_with_the_documented_sign() {
    // A liner under axlebox 1L loads 1L and 2R, unloads 1R and 2L (the
    // bogie frame is rigid: the liner's warp is carried by the springs).
    let mut c = config(1.0, 15.0);
    let mut s = Settings::default();
    s.liners[0][0] = 0.005;
    c.unbalance = Unbalance::Settings(s);
    let st = vehicle(c, turnout()).statics;
    assert!(st.k(0) < 1.0 && st.k(1) > 1.0, "{:?}", st.loads);
    let base = vehicle(config(1.0, 15.0), turnout()).statics;
    let d = |a: usize, k: usize| st.loads[a][k] - base.loads[a][k];
    // The warp pattern: +, -, -, + on 1L, 1R, 2L, 2R, equal in size.
    assert!(d(0, 0) > 0.0 && d(0, 1) < 0.0 && d(1, 0) < 0.0 && d(1, 1) > 0.0);
    // The liner's warp (+ - - + on 1L 1R 2L 2R) is taken by the axlebox
    // springs (k t / 4 = 1250 N a corner for 5 mm on 1 MN/m, more where
    // the air springs resist the bogie's roll); the bogie's roll and pitch
    // modes carry less.
    let (a, b, c_, e) = (d(0, 0), d(0, 1), d(1, 0), d(1, 1));
    let warp = 0.25 * (a - b - c_ + e);
    let roll = 0.25 * (a - b + c_ - e);
    let pitch = 0.25 * (a + b - c_ - e);
    let reference = 0.25 * c_k1() * 0.005;
    assert!(
        warp > 0.5 * reference && warp < 4.0 * reference,
        "warp {warp} N against {reference} N"
    );
    assert!(
        roll.abs() < 0.4 * warp && pitch.abs() < 0.3 * warp,
        "roll {roll} N, pitch {pitch} N, warp {warp} N"
    );
}

#[test]
fn symmetric_vehicle_on_straight_track_stays_centred_with_its_static_loads() {
    let mut c = config(1.0, 15.0);
    c.start_s = 0.0;
    c.end_s = 10.0;
    let v = Vehicle::new(c, straight(), Some(tables())).unwrap();
    let tr = v.run().unwrap();
    let x = &tr.final_state;
    for b in 0..3 {
        let (q, _) = x.body(b);
        for i in [body::Y, body::ROLL, body::YAW] {
            assert!(q[i].abs() < 1e-6, "body {b} coordinate {i}: {}", q[i]);
        }
    }
    for w in 0..4 {
        let (q, _, _) = x.wheelset(w);
        assert!(
            q[0].abs() < 1e-6 && q[2].abs() < 1e-6 && q[3].abs() < 1e-6,
            "wheelset {w}: {q:?}"
        );
    }
    // Settled wheel loads (the first sample, after settling at speed)
    // equal the static ones within 0.1 %.
    for a in 0..4 {
        for k in 0..2 {
            let q = tr.wheels[a][k].q[0];
            let q0 = v.statics.loads[a][k];
            assert!(
                (q / q0 - 1.0).abs() < 1e-3,
                "wheel {a}{k}: {q} N against {q0} N"
            );
        }
    }
}

/// Bounce frequencies (rad/s) of the chain car body - bogies - wheelsets
/// on the track, `m x'' = -K x` (eigenvalues of `M^-1/2 K M^-1/2`, a
/// symmetric 3 x 3 solved by Jacobi rotations).
fn chain_frequencies(m: [f64; 3], k: [f64; 3]) -> [f64; 3] {
    // Stiffness: car body on 4 air springs k[0], bogies on 8 axleboxes
    // k[1], wheelsets on 8 wheel/track springs k[2].
    let kk = [
        [k[0], -k[0], 0.0],
        [-k[0], k[0] + k[1], -k[1]],
        [0.0, -k[1], k[1] + k[2]],
    ];
    let mut a = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            a[i][j] = kk[i][j] / (m[i] * m[j]).sqrt();
        }
    }
    for _ in 0..50 {
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q].abs() < 1e-30 {
                continue;
            }
            let th = 0.5 * (2.0 * a[p][q]).atan2(a[q][q] - a[p][p]);
            let (s, c) = th.sin_cos();
            // A <- R^T A R with R the rotation in the (p, q) plane.
            for row in a.iter_mut() {
                let (ap, aq) = (row[p], row[q]);
                row[p] = c * ap - s * aq;
                row[q] = s * ap + c * aq;
            }
            let (rp, rq) = (a[p], a[q]);
            a[p] = std::array::from_fn(|r| c * rp[r] - s * rq[r]);
            a[q] = std::array::from_fn(|r| s * rp[r] + c * rq[r]);
        }
    }
    let mut f = [a[0][0].sqrt(), a[1][1].sqrt(), a[2][2].sqrt()];
    f.sort_by(f64::total_cmp);
    f
}

#[test]
fn an_undamped_bounce_keeps_its_energy_at_the_closed_form_frequency() {
    let mut c = config(1.0, 15.0);
    c.start_s = 0.0;
    c.end_s = 20.0;
    c.friction = 0.0;
    c.solver.settle = 0.0;
    let p = &mut c.params;
    p.primary_damping = params::Xyz {
        x: 0.0,
        y: 0.0,
        z: 0.0,
    };
    p.secondary_damping = params::Xyz {
        x: 0.0,
        y: 0.0,
        z: 0.0,
    };
    p.lateral_damper = 0.0;
    let p = c.params.clone();
    let rail = c.rail;
    let v = Vehicle::new(c, straight(), Some(tables())).unwrap();
    let mut x0 = v.initial_state();
    x0.0[body_base(0) + body::Z] += 0.005;
    let tr = v.run_from(x0).unwrap();
    // The car body's height from rest: in the lowest mode it swings at
    // that mode's frequency (the bogies' mode, 6 Hz, barely moves it).
    let t = &tr.time;
    let swing = &tr.car_body[1];
    let ups: Vec<f64> = (1..swing.len())
        .filter(|&i| swing[i - 1] < 0.0 && swing[i] >= 0.0)
        .map(|i| t[i - 1] + (t[i] - t[i - 1]) * -swing[i - 1] / (swing[i] - swing[i - 1]))
        .collect();
    assert!(ups.len() >= 4, "{} crossings", ups.len());
    let period = (ups[3] - ups[0]) / 3.0;
    // Closed form: the lowest mode of the chain; the wheel/track spring
    // is the Hertz contact (1.5 Q0 / approach, the approach from the
    // static solution) in series with the rail support.
    let q0 = v.statics.loads[0][0];
    let approach = -v.statics.datum[0][0];
    let k_hertz = 1.5 * q0 / approach;
    let k_track = 1.0 / (1.0 / k_hertz + 1.0 / rail.vertical_stiffness);
    let m = [
        p.car_body.mass,
        2.0 * p.bogie.mass,
        4.0 * p.wheelset.mass + 8.0 * rail.vertical_mass,
    ];
    let k = [
        4.0 * p.secondary_stiffness.z,
        8.0 * p.primary_stiffness.z,
        8.0 * k_track,
    ];
    let w = chain_frequencies(m, k)[0];
    let expected = 2.0 * std::f64::consts::PI / w;
    assert!(
        (period / expected - 1.0).abs() < 0.01,
        "bounce period {period} s against {expected} s"
    );
    // Energy: the amplitude after three periods within 2 % of the first
    // (no damper; the rail supports' damping and the integrator's damping
    // of the fast contact modes take less).
    let amp = |from: f64, to: f64| {
        (0..t.len())
            .filter(|&i| t[i] >= from && t[i] < to)
            .map(|i| swing[i].abs())
            .fold(0.0, f64::max)
    };
    let (a0, a3) = (amp(ups[0], ups[1]), amp(ups[3], ups[3] + period));
    assert!((a3 / a0 - 1.0).abs() < 0.02, "amplitude {a0} N then {a3} N");
}

#[test]
fn out_of_range_inputs_are_refused_with_the_range() {
    let base = config(1.0, 15.0);
    let cases: Vec<(VehicleConfig, &str)> = vec![
        (
            VehicleConfig {
                speed: 1000.0,
                ..base.clone()
            },
            "speed",
        ),
        (
            {
                let mut c = base.clone();
                c.solver.time_step = 1e-9;
                c
            },
            "time step",
        ),
        (
            VehicleConfig {
                end_s: 1e9,
                ..base.clone()
            },
            "time steps",
        ),
        (
            {
                let mut c = base.clone();
                c.params.car_body.mass = -1.0;
                c
            },
            "car body mass",
        ),
        (
            {
                let mut c = base.clone();
                c.unbalance = Unbalance::TargetK {
                    k: 0.01,
                    liner_share: 0.8,
                };
                c
            },
            "static wheel load ratio",
        ),
        (
            VehicleConfig {
                friction: 2.0,
                ..base.clone()
            },
            "friction",
        ),
    ];
    for (c, needle) in cases {
        let err = Vehicle::new(c, turnout(), Some(tables()))
            .unwrap_err()
            .to_string();
        assert!(err.contains(needle), "{needle}: {err}");
        assert!(
            err.contains('[') || err.contains("at most"),
            "no range in: {err}"
        );
    }
}
