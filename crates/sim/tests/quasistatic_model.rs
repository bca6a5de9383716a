//! The quasi-static model's parts against closed forms: kinematics at the
//! flange, the frictionless limit, the balances written in the record
//! convention, the critical pose, warm starts, the X/Q search, bad input.

use derail_contact::geometry::Side;
use derail_contact::profile::presets;
use derail_sim::quasistatic::{
    ClimbConfig, ClimbModel, ContactKinematics, CreepModel, CriticalState, FLANK_INSET,
    FlangePlacement, PointStatus, SimError, SweepOptions, WheelPreset,
};

fn model(preset: WheelPreset, edit: impl FnOnce(&mut ClimbConfig)) -> ClimbModel {
    let mut c = ClimbConfig::for_preset(preset);
    edit(&mut c);
    ClimbModel::new(c).expect("model")
}

fn converged(model: &ClimbModel, aoa: f64, fy: f64) -> CriticalState {
    let geom = model.critical_geometry(aoa, None).unwrap();
    let (p, _) = model.solve_wheelset(&geom, fy, None);
    assert_eq!(
        p.status,
        PointStatus::Converged,
        "aoa {aoa} Fy {fy}: {:?}",
        p.detail
    );
    p.state.unwrap()
}

#[test]
fn flange_creepages_follow_the_closed_forms() {
    // Free rolling, derived for a wheel of revolution touching at cone (or
    // flank) angle a in wheelset axes at lead theta, sin(theta) = tan a tan psi:
    // eta = -tan psi / cos a (the lateral slip of the yawed wheel plus the
    // vertical slip of the leading contact point, resolved along the flank),
    // spin = -+ kappa sin a, a the cone angle in wheelset axes (the flank
    // angle; d_R + phi on the right tread); in the track cross-section the
    // angle is d = a + phi at the left flange (phi the roll). Exact at zero
    // roll; roll enters at O(phi psi).
    let m = model(WheelPreset::Shinkansen70, |_| {});
    for aoa in [-0.02, 0.0, 0.01, 0.05] {
        let g = m.critical_geometry(aoa, None).unwrap();
        for (c, flange) in [(g.flange, true), (g.tread, false)] {
            let k = ContactKinematics::new(m.geometry(), &c, &g.pose).unwrap();
            let free = k.creepages(k.free_rolling(), true);
            assert!(free.xi.abs() < 1e-12);
            // The leading point lies higher by r (1 - cos theta): kappa r cos theta cos psi = 1.
            let kr = k.free_rolling() * c.rolling_radius * c.lead_angle.cos() * aoa.cos();
            assert!((kr - 1.0).abs() < 1e-3, "kappa r cos theta cos psi = {kr}");
            let (a, cone, sign) = if flange {
                (c.contact_angle - g.pose.roll, m.flank().angle, -1.0)
            } else {
                (
                    c.contact_angle + g.pose.roll,
                    c.contact_angle + g.pose.roll,
                    1.0,
                )
            };
            let eta = -aoa.tan() / a.cos();
            let spin = sign * cone.sin() * k.free_rolling();
            assert!(
                (free.eta - eta).abs() < 0.005 * eta.abs() + 1e-7,
                "aoa {aoa} flange {flange}: eta {} vs {eta}",
                free.eta
            );
            assert!(
                (free.phi - spin).abs() < 0.005 * spin.abs(),
                "aoa {aoa} flange {flange}: spin {} vs {spin}",
                free.phi
            );
        }
    }
}

#[test]
fn frictionless_limit_is_tan_a_and_eq2_with_mu_zero() {
    // mu = 0: only normal forces; Y/Q = tan d at the flange, and lateral and
    // vertical balance give (dQ/Q0) = (tL - tR)/(tL + tR) - 2 Fy/(W (tL + tR)),
    // eq. (2) with mu = 0, for the contact angles of the pose.
    let m = model(WheelPreset::Shinkansen70, |c| c.friction = 0.0);
    let w = m.config().axle_load;
    for aoa in [0.0, 0.01] {
        for fy in [0.0, 25e3, 50e3] {
            let s = converged(&m, aoa, fy);
            let tl = s.flange.contact_angle.tan();
            let tr = s.tread.unwrap().contact_angle.tan();
            assert!((s.yq / tl - 1.0).abs() < 1e-9, "Y/Q {} vs tan a {tl}", s.yq);
            let dq = (tl - tr) / (tl + tr) - 2.0 * fy / (w * (tl + tr));
            assert!(
                (s.dq_q0.unwrap() - dq).abs() < 1e-8,
                "dQ/Q0 {} vs {dq}",
                s.dq_q0.unwrap()
            );
        }
    }
}

#[test]
fn balances_hold_in_the_record_convention() {
    // Paper (4), (5) with the forces the wheels exert on the rails:
    // Y_L = Y_R + Fy and Q_L + Q_R = W; (6) about the wheelset's own x axis
    // gives Mx, written out here in scalar form from the contact positions.
    let m = model(WheelPreset::Shinkansen70, |_| {});
    let w = m.config().axle_load;
    for aoa in [0.0, 0.01, 0.04] {
        let g = m.critical_geometry(aoa, None).unwrap();
        for fy in [0.0, 50e3] {
            let (p, _) = m.solve_wheelset(&g, fy, None);
            let s = p.state.unwrap();
            let (l, r) = (s.flange, s.tread.unwrap());
            assert!(
                (l.y - r.y - fy).abs() < 1e-7 * w,
                "lateral: {} - {} != {fy}",
                l.y,
                r.y
            );
            assert!(
                (l.q + r.q - w).abs() < 1e-7 * w,
                "vertical: {} + {} != {w}",
                l.q,
                r.q
            );
            let centre = [0.0, g.pose.y, m.nominal_radius() + g.pose.z];
            // Moment about the centre of one contact's force on the wheelset.
            let moment = |pos: [f64; 3], f: [f64; 3], n: [f64; 3], mz: f64| {
                let rho = [pos[0] - centre[0], pos[1] - centre[1], pos[2] - centre[2]];
                [
                    rho[1] * f[2] - rho[2] * f[1] + mz * n[0],
                    rho[2] * f[0] - rho[0] * f[2] + mz * n[1],
                    rho[0] * f[1] - rho[1] * f[0] + mz * n[2],
                ]
            };
            let (sl, cl) = l.contact_angle.sin_cos();
            let (sr, cr) = r.contact_angle.sin_cos();
            let ml = moment(
                g.flange.position,
                [-l.x, -l.y, l.q],
                [0.0, -sl, cl],
                l.creep_forces.mz.unwrap(),
            );
            let mr = moment(
                g.tread.position,
                [-r.x, r.y, r.q],
                [0.0, sr, cr],
                r.creep_forces.mz.unwrap(),
            );
            let m_total: [f64; 3] = std::array::from_fn(|i| ml[i] + mr[i]);
            let total = aoa.cos() * m_total[0] + aoa.sin() * m_total[1];
            // (7) with My = 0: no moment about the axle
            // (-cos phi sin psi, cos phi cos psi, sin phi).
            let (sf, cf) = g.pose.roll.sin_cos();
            let about_axle =
                -cf * aoa.sin() * m_total[0] + cf * aoa.cos() * m_total[1] + sf * m_total[2];
            assert!(
                about_axle.abs() < 1e-8 * w * m.nominal_radius(),
                "moment about the axle {about_axle} N m"
            );
            assert!(
                (s.roll_moment.unwrap() + total).abs() < 1e-9 * w,
                "Mx {} vs {}",
                s.roll_moment.unwrap(),
                -total
            );
        }
    }
}

#[test]
fn critical_pose_touches_on_the_flank_with_the_tread_lifted() {
    let m = model(WheelPreset::Shinkansen70, |_| {});
    let flank = m.flank();
    assert!((flank.angle.to_degrees() - 70.0).abs() < 0.01 && flank.length > 5e-3);
    for aoa in [-0.05, -0.01, 0.0, 0.003, 0.02, 0.05] {
        let g = m.critical_geometry(aoa, None).unwrap();
        assert!(g.flange.separation.abs() < 1e-9 && g.tread.separation.abs() < 1e-9);
        assert!(g.tread_clearance >= 0.0);
        // Contact locus on a flank of angle a (Shabana et al. 2008, ch. 4,
        // at small roll): the contact leads by sin(theta) = tan a tan psi,
        // and the normal seen in the track cross-section is steeper,
        // tan d = tan a / (cos psi cos theta), plus the roll that lifts the
        // left wheel.
        let theta = g.flange.lead_angle;
        assert!(
            (theta.sin() - flank.angle.tan() * aoa.tan()).abs() < 2e-3 * (1.0 + theta.abs()),
            "aoa {aoa}: lead {theta}"
        );
        let d = (flank.angle.tan() / (aoa.cos() * theta.cos())).atan() + g.pose.roll;
        assert!(
            (g.flange.contact_angle - d).abs() < 2e-4,
            "aoa {aoa}: {} vs {}",
            g.flange.contact_angle.to_degrees(),
            d.to_degrees()
        );
        // The onset of climb: the flange contact at the flank target,
        // FLANK_INSET of arc inside the flank's root-side end, the tread
        // lifted by less than the flank's own rise over the inset plus the
        // throat's; or, where the two-point contact is already past the
        // target, that two-point contact.
        match g.placement {
            FlangePlacement::FlankStart => {
                assert!((g.flange.wheel_z - flank.wheel_z).abs() < 1e-7);
                let below_root = -flank.wheel_z - flank.root_depth;
                assert!(
                    (below_root - FLANK_INSET * flank.angle.sin()).abs() < 0.05e-3,
                    "target {below_root} below the flank root"
                );
                assert!(g.tread_clearance > 0.0 && g.tread_clearance < 2e-3);
            }
            FlangePlacement::TwoPoint => {
                assert!(g.flange.wheel_z <= flank.wheel_z);
                assert!(g.tread_clearance < 1e-9);
            }
        }
        assert_eq!(
            g.placement,
            if aoa.abs() > 0.03 {
                FlangePlacement::TwoPoint
            } else {
                FlangePlacement::FlankStart
            },
            "aoa {aoa}"
        );
    }
    // The flange-contact radius override: r = 0.439 m at zero angle of attack.
    let c = model(WheelPreset::Conventional60, |c| {
        c.flange_contact_radius = Some(0.439)
    });
    let g = c.critical_geometry(0.0, None).unwrap();
    assert!(
        (g.flange.rolling_radius - 0.439).abs() < 1e-6,
        "{}",
        g.flange.rolling_radius
    );
    // A flange angle override moves the contact to the new flank.
    let o = model(WheelPreset::Shinkansen70, |c| {
        c.flange_angle = Some(65f64.to_radians())
    });
    assert!((o.flank().angle.to_degrees() - 65.0).abs() < 0.01);
}

#[test]
fn two_point_contact_at_zero_aoa_lies_in_the_throat() {
    // Why the critical pose lifts the tread at small psi: pushed against its
    // rail the Shinkansen wheel first touches in two points, the flange one
    // in the throat, at a contact angle well below the flank's and above the
    // flank's root. Found here with the contact crate alone: the rigid pose
    // (both wheels touching) at the lateral shift where the left wheel's
    // tread and flange gaps are equal, by bisection.
    let m = model(WheelPreset::Shinkansen70, |_| {});
    let g = m.geometry();
    let flank = m.flank();
    let crit = m.critical_geometry(0.0, None).unwrap();
    // Tread and flange candidates (the flange one is absent while the
    // flange is far from its rail: no local minimum of the gap there).
    let left = |y: f64| {
        let pose = g.rigid_pose(y, 0.0).unwrap();
        let c = g.side_contacts(Side::Left, &pose, f64::INFINITY);
        let tread = *c.iter().find(|c| c.contact_angle < 0.5).unwrap();
        (tread, c.iter().rfind(|c| c.contact_angle > 0.5).copied())
    };
    let gap_difference = |y: f64| match left(y) {
        (t, Some(f)) => f.separation / f.contact_angle.cos() - t.separation / t.contact_angle.cos(),
        (_, None) => f64::INFINITY,
    };
    let (mut lo, mut hi) = (crit.pose.y - 2e-3, crit.pose.y);
    assert!(gap_difference(lo) > 0.0 && gap_difference(hi) < 0.0);
    for _ in 0..50 {
        let mid = 0.5 * (lo + hi);
        if gap_difference(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let flange = left(0.5 * (lo + hi)).1.unwrap();
    assert!(
        flange.contact_angle < flank.angle - 5f64.to_radians(),
        "two-point flange contact at {:.2} deg",
        flange.contact_angle.to_degrees()
    );
    assert!(-flange.wheel_z < flank.root_depth);
}

#[test]
fn flange_patch_lies_on_the_straight_flank() {
    // The contact sits FLANK_INSET inside the flank's root end (or lower):
    // the Hertz patch, b across the flank, must not reach the throat, whose
    // curvature it does not have.
    let m = model(WheelPreset::Shinkansen70, |_| {});
    let aoas: Vec<f64> = (-10..=10).map(|i| i as f64 * 5e-3).collect();
    let points = m.wheelset_sweep(&aoas, &[0.0, 25e3, 50e3, 80e3], SweepOptions::default());
    let mut largest: f64 = 0.0;
    for p in points.iter().filter_map(|p| p.state) {
        largest = largest.max(p.flange.semi_axes[1]);
    }
    assert!(
        largest > 0.5e-3 && largest < FLANK_INSET,
        "largest lateral semi-axis b = {largest} m"
    );
}

#[test]
fn warm_starts_and_threads_change_the_cost_not_the_answer() {
    let m = model(WheelPreset::Shinkansen70, |_| {});
    let aoas: Vec<f64> = (-6..=10).map(|i| i as f64 * 2e-3).collect();
    let fys = [0.0, 50e3];
    let fast = m.wheelset_sweep(&aoas, &fys, SweepOptions::default());
    let plain = m.wheelset_sweep(
        &aoas,
        &fys,
        SweepOptions {
            warm_start: false,
            parallel: false,
        },
    );
    assert_eq!(fast.len(), aoas.len() * fys.len());
    for (a, b) in fast.iter().zip(&plain) {
        assert_eq!(
            (a.aoa, a.lateral_force, a.status),
            (b.aoa, b.lateral_force, b.status)
        );
        // To the iteration tolerances: the pose places the flange contact's
        // wheel point within 1e-8 m of its target, from either start; where
        // Y/Q is steepest (8.2 at -10 mrad, Fy = 50 kN, an almost unloaded
        // flange that slides longitudinally) 2e-9 m of it, through the
        // rolling radius and so the flange's longitudinal creepage, moves
        // Y/Q by 1.2e-6 of itself.
        if let (Some(x), Some(y)) = (a.state, b.state) {
            assert!(
                (x.yq - y.yq).abs() < 1e-5 * x.yq
                    && (x.dq_q0.unwrap() - y.dq_q0.unwrap()).abs() < 1e-6,
                "aoa {}, Fy {:?}: Y/Q {} / {}, dQ/Q0 {:?} / {:?}",
                a.aoa,
                a.lateral_force,
                x.yq,
                y.yq,
                x.dq_q0,
                y.dq_q0
            );
        }
    }
    // Ordered by Fy, then angle of attack.
    assert_eq!(fast[aoas.len()].lateral_force, Some(50e3));
    assert_eq!(fast[1].aoa, aoas[1]);
}

#[test]
fn imposed_xq_search_is_consistent() {
    let m = model(WheelPreset::Conventional60, |_| {});
    let g = m.critical_geometry(0.002, None).unwrap();
    // X/Q = 0 is xi = 0: Fx is odd in xi at fixed lateral and spin creepage.
    let p = m.solve_single_contact(&g, 0.0);
    let s = p.state.unwrap();
    assert!(
        s.flange.creepages.xi == 0.0
            && s.flange.creep_forces.fx.abs() < 1e-9 * s.flange.normal_force
    );
    assert!((s.flange.normal_force - 30e3).abs() < 1e-9);
    // Driving and braking at small X/Q: nearly symmetric (the creepages
    // scale with the wheel's rotation, which differs by xi).
    for xq in [0.1, 0.3, 0.5] {
        let up = m.solve_single_contact(&g, xq).state.unwrap();
        let down = m.solve_single_contact(&g, -xq).state.unwrap();
        assert!((up.xq - xq).abs() < 1e-8 && (down.xq + xq).abs() < 1e-8);
        assert!(
            (up.yq / down.yq - 1.0).abs() < 0.005,
            "X/Q {xq}: {} vs {}",
            up.yq,
            down.yq
        );
    }
    // Braking to the locked wheel (xi = 1): no rotation, no lateral or spin
    // creepage, so Fy = 0 and Y/Q = tan a, X/Q -> mu / cos a.
    let p = m.solve_single_contact(&g, 0.9);
    assert_eq!(p.status, PointStatus::Saturated);
    let s = p.state.unwrap();
    assert_eq!(s.flange.creepages.xi, 1.0);
    assert!((s.yq / s.flange.contact_angle.tan() - 1.0).abs() < 1e-3);
    // Without spin at zero angle of attack nothing acts laterally.
    let n = model(WheelPreset::Conventional60, |c| c.spin = false);
    let g0 = n.critical_geometry(0.0, None).unwrap();
    for xq in [0.0, 0.4] {
        let s = n.solve_single_contact(&g0, xq).state.unwrap();
        assert!((s.yq / s.flange.contact_angle.tan() - 1.0).abs() < 1e-9);
    }
}

#[test]
fn linear_saturated_law_is_selectable() {
    // Polach's law stays between Nadal and tan a (its force is bounded by
    // mu N) and differs visibly from FASTSIM at the spinning flange.
    let p = model(WheelPreset::Shinkansen70, |c| {
        c.creep = CreepModel::LinearSaturated
    });
    let f = model(WheelPreset::Shinkansen70, |_| {});
    for aoa in [0.0, 0.01, 0.05] {
        let (sp, sf) = (converged(&p, aoa, 25e3), converged(&f, aoa, 25e3));
        let a = sp.flange.contact_angle;
        let nadal = (a.tan() - 0.3) / (1.0 + 0.3 * a.tan());
        assert!(sp.yq > nadal && sp.yq < a.tan(), "aoa {aoa}: {}", sp.yq);
        if aoa == 0.05 {
            assert!(
                sp.yq > 1.03 * sf.yq,
                "Polach {} vs FASTSIM {}",
                sp.yq,
                sf.yq
            );
        }
    }
}

#[test]
fn preset_wheel_builds_the_preset() {
    for preset in WheelPreset::ALL {
        let built = presets::preset_wheel(preset.name())
            .unwrap()
            .build("check")
            .unwrap();
        let pair = presets::preset(preset.name()).unwrap();
        assert_eq!(
            built.sampled(1e-4),
            pair.wheel.sampled(1e-4),
            "{}",
            preset.name()
        );
    }
}

#[test]
fn bad_input_is_refused_with_its_name() {
    let err = |edit: fn(&mut ClimbConfig)| {
        let mut c = ClimbConfig::for_preset(WheelPreset::Shinkansen70);
        edit(&mut c);
        ClimbModel::new(c).unwrap_err().to_string()
    };
    assert!(err(|c| c.friction = -0.1).contains("friction"));
    assert!(err(|c| c.friction = f64::NAN).contains("friction"));
    assert!(err(|c| c.axle_load = 0.0).contains("axle load"));
    assert!(err(|c| c.flange_angle = Some(0.2)).contains("flange angle"));
    assert!(err(|c| c.flange_contact_radius = Some(5.0)).contains("radius"));
    assert!(err(|c| c.tread_slope = Some(-0.01)).contains("tread slope"));
    assert!(matches!(
        WheelPreset::from_name("tgv"),
        Err(SimError::UnknownPreset(_))
    ));
    let m = model(WheelPreset::Shinkansen70, |_| {});
    assert!(
        m.critical_geometry(0.5, None)
            .unwrap_err()
            .to_string()
            .contains("500.00 mrad")
    );
    let g = m.critical_geometry(0.0, None).unwrap();
    assert_eq!(
        m.solve_wheelset(&g, f64::NAN, None).0.status,
        PointStatus::NotConverged
    );
}
