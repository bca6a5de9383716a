//! The precomputed contact table agrees with the direct search, and the
//! pose solvers behave: rigid contact touches both rails, the loaded pose
//! carries the load and lands near CONTACT's (z, roll) for.

mod common;

use common::{benchmark_geometry, num, read_csv};
use derail_contact::Elastic;
use derail_contact::geometry::{ContactTable, RailShift, Side, TableSettings, WheelsetPose};

/// Lookup vs direct search over lateral shifts -12..12 mm and rolls at a
/// yaw of 10 mrad, including rail displacements: the same candidates; for
/// those within 50 µm of contact the separation agrees within 0.05 µm, the
/// positions within 0.01 mm and the angle within 0.02 deg; farther candidates
/// (up to 1 mm apart) within 0.25% of their separation, 0.02 mm and 0.05 deg.
#[test]
fn table_agrees_with_direct_search() {
    let geo = benchmark_geometry();
    let yaw = 0.01;
    let table = ContactTable::build(&geo, yaw, TableSettings::default()).unwrap();
    let (mut near, mut far) = ([0.0f64; 3], [0.0f64; 3]);
    let mut compared = 0;
    for iy in -24..=24 {
        for roll in [-0.013, -0.004, 0.0, 0.0071, 0.019] {
            let y = iy as f64 * 0.5e-3;
            let rigid = geo.rigid_pose(y, yaw).unwrap();
            let pose = WheelsetPose {
                z: rigid.z - 3e-5,
                roll: rigid.roll + roll * 0.1,
                ..rigid
            };
            let rails = [
                RailShift {
                    lateral: 2e-4,
                    vertical: -1e-5,
                },
                RailShift {
                    lateral: -1e-4,
                    vertical: 0.0,
                },
            ];
            // The direct search with the rails shifted = wheelset shifted the other way.
            for (k, side) in Side::BOTH.into_iter().enumerate() {
                let shifted = WheelsetPose {
                    y: pose.y - rails[k].lateral,
                    z: pose.z - rails[k].vertical,
                    ..pose
                };
                let direct = geo.side_contacts(side, &shifted, 1e-3);
                let mut looked = Vec::new();
                table
                    .side_contacts_into(side, &pose, rails[k], 1e-3, &mut Vec::new(), &mut looked)
                    .unwrap();
                assert_eq!(
                    direct.len(),
                    looked.len(),
                    "y {y} roll {}: {side:?} candidates {direct:?} vs {looked:?}",
                    pose.roll
                );
                for (d, l) in direct.iter().zip(&looked) {
                    let (worst, scale) = if d.separation < 5e-5 {
                        (&mut near, 1.0)
                    } else {
                        (&mut far, d.separation / 4e-5)
                    };
                    worst[0] = worst[0].max((d.separation - l.separation).abs() / scale);
                    worst[1] = worst[1].max(
                        (d.rail_y - l.rail_y)
                            .abs()
                            .max((d.wheel_y - l.wheel_y).abs()),
                    );
                    worst[2] = worst[2].max((d.contact_angle - l.contact_angle).abs());
                    compared += 1;
                }
            }
        }
    }
    for (name, w) in [("near", near), ("far", far)] {
        eprintln!(
            "{compared} candidates, {name}: max |d separation| {:.3} µm (per 40 µm for far), |d position| {:.4} mm, |d angle| {:.4} deg",
            w[0] * 1e6,
            w[1] * 1e3,
            w[2].to_degrees()
        );
    }
    assert!(
        near[0] < 5e-8 && near[1] < 1e-5 && near[2] < 0.02f64.to_radians(),
        "near: {near:?}"
    );
    assert!(
        far[0] < 1e-7 && far[1] < 2e-5 && far[2] < 0.05f64.to_radians(),
        "far: {far:?}"
    );
}

/// The rigid pose touches both rails (smallest separation zero on each side).
#[test]
fn rigid_pose_touches_both_rails() {
    let geo = benchmark_geometry();
    for y in [-8e-3, -3e-3, 0.0, 2e-3, 6.5e-3] {
        let pose = geo.rigid_pose(y, 0.0).unwrap();
        for side in Side::BOTH {
            let min = geo
                .side_contacts(side, &pose, 1.0)
                .iter()
                .map(|c| c.separation)
                .fold(f64::INFINITY, f64::min);
            assert!(min.abs() < 1e-8, "y {y}: {side:?} separation {min}");
        }
    }
}

/// With 10 kN per wheel our Hertzian equilibrium lands close to CONTACT's
/// non-Hertzian one: z within 5 µm and roll within 0.01 mrad on the tread;
/// where the right wheel flanges (y_ws >= 7 mm; a conformal, non-elliptic
/// patch in CONTACT) z within 50 µm and roll within 0.1 mrad.
#[test]
fn loaded_pose_is_close_to_contact() {
    let geo = benchmark_geometry();
    let material = Elastic::STEEL;
    for row in read_csv("mbench_a22_contact.csv")
        .iter()
        .filter(|r| r["side"] == "left")
    {
        let y_ws = num(row, "y_ws_mm");
        let pose = geo
            .loaded_pose(-y_ws * 1e-3, -num(row, "yaw_ws_rad"), 10_000.0, &material)
            .unwrap();
        let loads = geo.vertical_loads(&pose, &material).unwrap();
        assert!(
            (loads[0] - 1e4).abs() < 1.0 && (loads[1] - 1e4).abs() < 1.0,
            "y_ws {y_ws}: loads {loads:?}"
        );
        let dz = pose.z + num(row, "z_ws_mm") * 1e-3;
        let droll = pose.roll - num(row, "roll_ws_rad");
        eprintln!(
            "y_ws {y_ws}: dz {:+.4} mm, droll {:+.4} mrad",
            dz * 1e3,
            droll * 1e3
        );
        let (z_tol, roll_tol) = if y_ws >= 7.0 {
            (5e-5, 1e-4)
        } else {
            (5e-6, 1e-5)
        };
        assert!(
            dz.abs() < z_tol && droll.abs() < roll_tol,
            "y_ws {y_ws}: dz {dz}, droll {droll}"
        );
    }
}

/// The contact table handles the conformal poses of as the direct
/// search does (issue #11, section 7): at the elastic pose of shifts where
/// a patch is conformal, the same candidates, the same patch model, the
/// lateral curvature in use within 3 % and the normal force within 2 % (the
/// table's equivalent curvature comes from its samples through a cubic).
#[test]
fn the_table_treats_conformal_patches_as_the_direct_search() {
    use derail_contact::PatchModel;
    let geo = benchmark_geometry();
    let material = Elastic::STEEL;
    let mut equivalent = 0;
    for y_mm in [-0.7, -0.5, -0.3, 0.3, 0.5] {
        let y: f64 = y_mm * 1e-3;
        let yaw = 0.0024 * y_mm;
        let pose = geo.loaded_pose(y, yaw, 10_000.0, &material).unwrap();
        let table = ContactTable::build(&geo, yaw, TableSettings::default()).unwrap();
        let looked = table
            .contacts(&pose, [RailShift::default(); 2], 0.0)
            .unwrap();
        let direct = geo.contacts(&pose, 0.0);
        assert_eq!(direct.len(), looked.len(), "y {y_mm} mm");
        for (d, l) in direct.iter().zip(&looked) {
            let (dc, dm) = d.patch_curvature();
            let (lc, lm) = l.patch_curvature();
            assert_eq!(dm, lm, "y {y_mm} mm, {:?}: patch model", d.side);
            assert!(
                (lc.b / dc.b - 1.0).abs() < 0.03,
                "y {y_mm}: B {} vs {}",
                lc.b,
                dc.b
            );
            let n = |c: &derail_contact::geometry::ContactPoint| {
                c.normal_contact(&material)
                    .unwrap()
                    .normal_force(c.penetration())
            };
            assert!(
                (n(l) / n(d) - 1.0).abs() < 0.02,
                "y {y_mm}: N {} vs {}",
                n(l),
                n(d)
            );
            equivalent += (dm == PatchModel::EquivalentEllipse) as usize;
        }
    }
    assert!(
        equivalent >= 5,
        "only {equivalent} conformal patches compared"
    );
}
