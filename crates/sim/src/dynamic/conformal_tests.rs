//! A conformal patch through the dynamic model's contact path (issue #11,
//! section 7): the Manchester benchmark at y = -0.5 mm, where the right
//! wheel's patch has a negative relative lateral curvature at its reference
//! point and Hertz's theory has no ellipse, run through the contact table
//! lookup, the held geometry ([`ContactCache`]) and the force evaluation of
//! [`super::contact`]. Before the equivalent ellipse this stopped the run
//! ("the contact ... is not Hertzian (conformal profiles)"); now the wheel
//! is loaded as the direct search's elastic pose says, and the creep laws
//! get the ellipse's semi-axes.

use super::contact::{ContactCache, ContactWorld};
use super::excitation::RailSurface;
use super::params::RefreshTolerance;
use super::state::{State, ix};
use derail_contact::creep::{Fastsim, Polach};
use derail_contact::geometry::{ContactTable, Side, TableSettings, WheelsetGeometry};
use derail_contact::{CreepMethod, Elastic, PatchModel, TractionBound};
use std::path::Path;

fn benchmark() -> WheelsetGeometry {
    let folder = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/data/contact");
    derail_contact::profile::presets::manchester(&folder)
        .and_then(|p| p.geometry())
        .expect("the Manchester profiles in tests/data/contact")
}

#[test]
fn a_conformal_patch_is_loaded_through_the_dynamic_contact_path() {
    let geometry = benchmark();
    let material = Elastic::STEEL;
    let (y, yaw, load) = (-0.5e-3, -0.0012, 10_000.0);
    let pose = geometry.loaded_pose(y, yaw, load, &material).unwrap();
    // The direct search's conformal patch on the right wheel.
    let direct = geometry.side_contacts(Side::Right, &pose, 0.0);
    let conformal = direct
        .iter()
        .find(|c| c.relative_curvature().b < 0.0)
        .expect("a conformal patch on the right wheel");
    let law = conformal.normal_contact(&material).unwrap();
    assert_eq!(law.model, PatchModel::EquivalentEllipse);
    let want_n = law.normal_force(conformal.penetration());
    let want = law.patch(want_n).unwrap();

    let table = ContactTable::build(&geometry, yaw, TableSettings::default()).unwrap();
    let mut s = State::zero();
    s.0[ix::Y] = pose.y;
    s.0[ix::Z] = pose.z;
    s.0[ix::ROLL] = pose.roll;
    let speed = 20.0;
    s.0[ix::SPIN] = speed / geometry.layout().nominal_radius;
    let surface = RailSurface::default();
    for law in [
        CreepMethod::Fastsim(Fastsim::new(8, 8, TractionBound::Parabolic).unwrap()),
        CreepMethod::Polach(Polach),
    ] {
        let world = ContactWorld {
            lookup: &table,
            geometry: &geometry,
            law: &law,
            shape_grid: true,
            friction: 0.3,
            material,
            surface: &surface,
            speed,
            yaw,
            yaw_sin_cos: yaw.sin_cos(),
            yaw_rate: 0.0,
            flange_split: 35f64.to_radians(),
        };
        let mut cache = ContactCache::new(RefreshTolerance::EVERY_STEP);
        cache.update(&world, &s, 0.0).unwrap();
        let forces = cache.forces(&world, &s).unwrap();
        let details = cache.details(&world, &s, 0.0).unwrap();
        for (k, side) in Side::BOTH.into_iter().enumerate() {
            // Each wheel carries its 10 kN, as at the direct search's pose.
            let q = forces[k].force[2];
            assert!((q / load - 1.0).abs() < 0.02, "{side:?}: Q = {q} N");
        }
        let d = details
            .iter()
            .find(|d| d.side == Side::Right && (d.point.rail_y - conformal.rail_y).abs() < 1e-3)
            .expect("the conformal patch in the dynamic path");
        assert!(
            (d.normal_force / want_n - 1.0).abs() < 0.02,
            "N {}",
            d.normal_force
        );
        assert!(
            (d.semi_axes[0] / want.a - 1.0).abs() < 0.02,
            "a {}",
            d.semi_axes[0]
        );
        assert!(
            (d.semi_axes[1] / want.b - 1.0).abs() < 0.02,
            "b {}",
            d.semi_axes[1]
        );
        let f = d.creep_forces;
        let traction = f.fx.hypot(f.fy) / (0.3 * d.normal_force);
        assert!(
            traction.is_finite() && traction <= 1.0 + 1e-3 && traction > 0.0,
            "creep force {traction} mu N"
        );
    }
}
