//! Manchester contact benchmark A-2.2 (S1002 on UIC60) against CONTACT's
//! solution `mbench_a22_contact.csv`: contact positions on rail and wheel
//! within 0.5 mm, contact angles within 0.5 deg, at every lateral shift, with
//! the wheelset pose (z, roll, yaw) taken from the reference.
//!
//! Frame mapping (CONTACT: y right, z down; ours: y left, z up): our
//! y = -y_ws, z = -z_ws, yaw = -yaw_ws, roll = roll_ws (same axis x). Our
//! profile coordinates equal CONTACT's ycp_r/ycp_w on the right side and
//! their negatives on the left (CONTACT mirrors the left profiles); our
//! contact angle (positive toward the track centre) is delta_tr on the left
//! and -delta_tr on the right.

mod common;

use common::{benchmark_geometry, num, read_csv};
use derail_contact::geometry::{Side, WheelsetPose};

#[test]
fn contact_locations_match_contact_at_every_shift() {
    let geo = benchmark_geometry();
    let mut failures = Vec::new();
    for row in read_csv("mbench_a22_contact.csv") {
        let side = if row["side"] == "left" {
            Side::Left
        } else {
            Side::Right
        };
        let mirror = if side == Side::Left { -1.0 } else { 1.0 };
        let pose = WheelsetPose {
            y: -num(&row, "y_ws_mm") * 1e-3,
            z: -num(&row, "z_ws_mm") * 1e-3,
            roll: num(&row, "roll_ws_rad"),
            yaw: -num(&row, "yaw_ws_rad"),
        };
        let contacts = geo.side_contacts(side, &pose, 0.0);
        let want_rail = mirror * num(&row, "ycp_r_mm");
        let want_wheel = mirror * num(&row, "ycp_w_mm");
        let want_angle = -mirror * num(&row, "delta_tr_rad");
        let Some(c) = contacts.iter().min_by(|a, b| {
            (a.rail_y * 1e3 - want_rail)
                .abs()
                .partial_cmp(&(b.rail_y * 1e3 - want_rail).abs())
                .unwrap()
        }) else {
            failures.push(format!(
                "{} y_ws={}: no contact found",
                row["side"], row["y_ws_mm"]
            ));
            continue;
        };
        let d_rail = c.rail_y * 1e3 - want_rail;
        let d_wheel = c.wheel_y * 1e3 - want_wheel;
        let d_angle = (c.contact_angle - want_angle).to_degrees();
        eprintln!(
            "{:5} y_ws={:>4}: rail {:8.3} ({:+.3}) wheel {:8.3} ({:+.3}) angle {:7.3} deg ({:+.3}) pen {:.4} mm, {} patch(es)",
            row["side"],
            row["y_ws_mm"],
            c.rail_y * 1e3,
            d_rail,
            c.wheel_y * 1e3,
            d_wheel,
            c.contact_angle.to_degrees(),
            d_angle,
            c.penetration() * 1e3,
            contacts.len()
        );
        if d_rail.abs() > 0.5 || d_wheel.abs() > 0.5 || d_angle.abs() > 0.5 {
            failures.push(format!("{} y_ws={}: d_rail {d_rail:+.3} mm, d_wheel {d_wheel:+.3} mm, d_angle {d_angle:+.3} deg, {} patches", row["side"], row["y_ws_mm"], contacts.len()));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The flange contact (contact angle above 45 deg) first appears on the
/// right wheel between y_ws = 6 and 7 mm, as in the reference.
#[test]
fn flange_contact_appears_at_the_reference_shift() {
    let geo = benchmark_geometry();
    let rows = read_csv("mbench_a22_contact.csv");
    let mut first_ours = None;
    let mut first_ref = None;
    for row in rows.iter().filter(|r| r["side"] == "right") {
        let y = num(row, "y_ws_mm");
        let pose = WheelsetPose {
            y: -y * 1e-3,
            z: -num(row, "z_ws_mm") * 1e-3,
            roll: num(row, "roll_ws_rad"),
            yaw: -num(row, "yaw_ws_rad"),
        };
        let flange = geo
            .side_contacts(Side::Right, &pose, 0.0)
            .iter()
            .any(|c| c.contact_angle > 45f64.to_radians());
        if flange && first_ours.is_none() {
            first_ours = Some(y);
        }
        if num(row, "delta_tr_rad").abs() > 45f64.to_radians() && first_ref.is_none() {
            first_ref = Some(y);
        }
    }
    assert_eq!(first_ref, Some(7.0), "reference flange shift");
    assert_eq!(first_ours, first_ref);
}

/// Issue #11, section 7: the elastic pose of A-2.2 (10 kN per wheel, yaw
/// 2.4 mrad per mm of shift) solves at every shift from -10 to +10 mm in
/// 0.1 mm steps, with a loaded contact on both wheels and each wheel
/// carrying its 10 kN. Around y = -0.5 mm (CONTACT's y_ws = 0.5 mm) the right
/// wheel's patch is conformal (the relative lateral curvature at its
/// reference point is negative) and takes the equivalent ellipse; at
/// CONTACT's whole-millimetre shifts the contact points of our own elastic
/// pose stay within 0.5 mm and 0.5 deg of CONTACT's.
#[test]
fn the_elastic_pose_solves_at_every_tenth_of_a_millimetre() {
    use derail_contact::{Elastic, PatchModel};
    let geo = benchmark_geometry();
    let material = Elastic::STEEL;
    let reference = read_csv("mbench_a22_contact.csv");
    let shifts: Vec<i32> = (-100..=100).collect();
    // Two threads: each pose takes some 30 ms.
    let results: Vec<(i32, Result<Vec<String>, String>)> = std::thread::scope(|scope| {
        let halves: Vec<_> = shifts
            .chunks(shifts.len().div_ceil(2))
            .map(|chunk| {
                let (geo, reference) = (&geo, &reference);
                scope.spawn(move || {
                    chunk
                        .iter()
                        .map(|&i| (i, check_shift(geo, &material, reference, i)))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        halves
            .into_iter()
            .flat_map(|h| h.join().expect("thread"))
            .collect()
    });
    let mut failures = Vec::new();
    let mut equivalent = Vec::new();
    for (i, r) in results {
        match r {
            Ok(models) => {
                if models
                    .iter()
                    .any(|m| m == PatchModel::EquivalentEllipse.name())
                {
                    equivalent.push(i as f64 * 0.1);
                }
            }
            Err(e) => failures.push(format!("y = {:.1} mm: {e}", i as f64 * 0.1)),
        }
    }
    eprintln!("equivalent ellipse at y = {equivalent:?} mm");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    for y in [-0.5, 0.5] {
        assert!(
            equivalent.iter().any(|&e| (e - y).abs() < 1e-9),
            "the conformal patch at y = {y} mm is not an equivalent ellipse"
        );
    }
}

/// One shift `i` tenths of a mm: the pose, both wheels loaded, loads
/// balanced, and at whole-mm shifts the CONTACT comparison. Returns the
/// patch models in use.
fn check_shift(
    geo: &derail_contact::geometry::WheelsetGeometry,
    material: &derail_contact::Elastic,
    reference: &[common::Row],
    i: i32,
) -> Result<Vec<String>, String> {
    let y = i as f64 * 1e-4;
    let yaw = 0.0024 * y * 1e3;
    let pose = geo
        .loaded_pose(y, yaw, 10_000.0, material)
        .map_err(|e| e.to_string())?;
    let mut models = Vec::new();
    for side in Side::BOTH {
        let contacts = geo.side_contacts(side, &pose, 0.0);
        let mut vertical = 0.0;
        for c in &contacts {
            let law = c.normal_contact(material).map_err(|e| e.to_string())?;
            let n = law.normal_force(c.penetration());
            vertical += n * c.contact_angle.cos();
            models.push(law.model.name().to_string());
        }
        if contacts.is_empty() || (vertical - 1e4).abs() > 1.0 {
            return Err(format!(
                "{side:?}: {} contacts carrying {vertical:.1} N",
                contacts.len()
            ));
        }
        if i % 10 != 0 {
            continue;
        }
        // CONTACT's y_ws = -y; its left profile coordinates are mirrored.
        let y_ws = -i as f64 / 10.0;
        let Some(row) = reference
            .iter()
            .find(|r| r["side"] == side.name() && (num(r, "y_ws_mm") - y_ws).abs() < 1e-9)
        else {
            continue;
        };
        let mirror = if side == Side::Left { -1.0 } else { 1.0 };
        let want_rail = mirror * num(row, "ycp_r_mm");
        let want_angle = -mirror * num(row, "delta_tr_rad");
        let c = contacts
            .iter()
            .min_by(|a, b| {
                (a.rail_y * 1e3 - want_rail)
                    .abs()
                    .total_cmp(&(b.rail_y * 1e3 - want_rail).abs())
            })
            .expect("not empty");
        let (d_rail, d_angle) = (
            c.rail_y * 1e3 - want_rail,
            (c.contact_angle - want_angle).to_degrees(),
        );
        if d_rail.abs() > 0.5 || d_angle.abs() > 0.5 {
            return Err(format!(
                "{side:?} at our elastic pose: rail y off CONTACT's by {d_rail:+.3} mm, angle by {d_angle:+.3} deg"
            ));
        }
    }
    Ok(models)
}

/// Through the conformal band (y = -0.9 .. -0.1 mm) in 0.01 mm steps: the
/// elastic pose solves at every shift and its height changes by at most
/// 1.5 um per step (the equivalent ellipse varies continuously with the
/// pose; a width taken from a level set of the gap jumped, and the pose
/// failed at -0.48 mm).
#[test]
fn the_elastic_pose_is_continuous_through_the_conformal_band() {
    let geo = benchmark_geometry();
    let material = derail_contact::Elastic::STEEL;
    let mut previous: Option<f64> = None;
    for i in -90..=-10 {
        let y = i as f64 * 1e-5;
        let pose = geo
            .loaded_pose(y, 0.0024 * y * 1e3, 10_000.0, &material)
            .unwrap_or_else(|e| panic!("y = {:.2} mm: {e}", y * 1e3));
        if let Some(z) = previous {
            assert!(
                (pose.z - z).abs() < 1.5e-6,
                "y = {:.2} mm: z jumps by {:.2} um",
                y * 1e3,
                (pose.z - z) * 1e6
            );
        }
        previous = Some(pose.z);
    }
}
