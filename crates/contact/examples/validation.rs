//! Regenerates the tables of `docs/validation.md` from the reference
//! data in `tests/data/contact/`:
//! `cargo run -p derail-contact --release --example validation`.

#[path = "../tests/common/mod.rs"]
mod common;

use common::{Row, benchmark_geometry, median, num, read_csv};
use derail_contact::creep::{Fastsim, Polach};
use derail_contact::geometry::{Side, WheelsetPose};
use derail_contact::{
    ContactPatch, CreepLaw, Creepages, Elastic, HertzContact, KalkerCoefficients,
    RelativeCurvature, TractionBound,
};

fn main() {
    hertz();
    kalker();
    fastsim_classic();
    fastsim_exact();
    fastsim_8x4();
    manchester();
    conformal();
}

fn radius(t: &str) -> f64 {
    if t == "inf" {
        f64::INFINITY
    } else {
        t.parse().unwrap()
    }
}

fn hertz() {
    println!("### Hertz (`hertz_cases.csv`)\n");
    println!(
        "| case | a ours (mm) | a ref | b ours (mm) | b ref | p0 ours (MPa) | p0 ref | approach ours (µm) | approach ref | max deviation |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    for r in read_csv("hertz_cases.csv") {
        let m = Elastic::new(num(&r, "g_Pa"), num(&r, "nu")).unwrap();
        let c = RelativeCurvature::from_radii(
            num(&r, "wheel_rolling_radius_m"),
            radius(&r["wheel_transverse_radius_m"]),
            radius(&r["rail_transverse_radius_m"]),
        );
        let p = HertzContact::new(c, &m)
            .unwrap()
            .patch(num(&r, "fn_N"))
            .unwrap();
        let dev = [
            (p.a, "a_x_m"),
            (p.b, "b_y_m"),
            (p.p0, "p0_Pa"),
            (p.approach, "approach_m"),
        ]
        .iter()
        .map(|(v, k)| (v / num(&r, k) - 1.0).abs())
        .fold(0.0, f64::max);
        println!(
            "| {} | {:.5} | {:.5} | {:.5} | {:.5} | {:.2} | {:.2} | {:.4} | {:.4} | {:.1e} |",
            r["case"],
            p.a * 1e3,
            num(&r, "a_x_m") * 1e3,
            p.b * 1e3,
            num(&r, "b_y_m") * 1e3,
            p.p0 * 1e-6,
            num(&r, "p0_Pa") * 1e-6,
            p.approach * 1e6,
            num(&r, "approach_m") * 1e6,
            dev
        );
    }
}

fn kalker() {
    let rows = read_csv("kalker_coefficients.csv");
    let worst = rows
        .iter()
        .map(|r| {
            let k = KalkerCoefficients::new(num(r, "a_over_b"), 1.0, num(r, "nu")).unwrap();
            [
                (k.c11, "c11"),
                (k.c22, "c22"),
                (k.c23, "c23"),
                (k.c33, "c33"),
            ]
            .iter()
            .map(|(v, c)| (v / num(r, c) - 1.0).abs())
            .fold(0.0, f64::max)
        })
        .fold(0.0, f64::max);
    println!(
        "\n### Kalker's coefficients\n\nAll {} entries of `kalker_coefficients.csv` (nu = 0, 0.25, 0.5): largest deviation {:.1e}.\n",
        rows.len(),
        worst
    );
    println!(
        "Interpolated to nu = 0.28 against CONTACT (`kalker_coefficients_contact.csv`; exact = CONTACT's full-adhesion solution, table = CONTACT's `linrol`):\n"
    );
    println!(
        "| a/b | C11 ours | exact | table | C22 ours | exact | table | C23 ours | exact | table |"
    );
    println!("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    for r in read_csv("kalker_coefficients_contact.csv")
        .iter()
        .filter(|r| r["nu"] == "0.28")
    {
        let k = KalkerCoefficients::new(num(r, "a_over_b"), 1.0, 0.28).unwrap();
        let cell = |ours: f64, c: &str| {
            format!(
                "{ours:.4} | {:.4} | {:.4}",
                num(r, &format!("{c}_contact80")),
                num(r, &format!("{c}_linrol"))
            )
        };
        println!(
            "| {} | {} | {} | {} |",
            r["a_over_b"],
            cell(k.c11, "C11"),
            cell(k.c22, "C22"),
            cell(k.c23, "C23")
        );
    }
}

struct Case {
    patch: ContactPatch,
    creep: Creepages,
    row: Row,
}

fn cases(file: &str, solver: &str) -> Vec<Case> {
    let m = Elastic::from_young(210e9, 0.28).unwrap();
    read_csv(file)
        .into_iter()
        .filter(|r| {
            r["solver"] == solver
                || (solver.ends_with('*') && r["solver"].starts_with(solver.trim_end_matches('*')))
        })
        .map(|r| Case {
            patch: ContactPatch::new(
                num(&r, "a_mm") * 1e-3,
                num(&r, "b_mm") * 1e-3,
                num(&r, "N"),
                num(&r, "mu"),
                m,
            )
            .unwrap(),
            creep: Creepages::new(num(&r, "cx"), num(&r, "cy"), num(&r, "phi_per_m")).unwrap(),
            row: r,
        })
        .collect()
}

/// (median, max, where the max is) of |Fx - ref|, |Fy - ref| in % of mu N.
fn deviations(
    cs: &[Case],
    law: &dyn CreepLaw,
    filter: impl Fn(&Case) -> bool,
) -> (f64, f64, String) {
    let mut d = Vec::new();
    let mut worst = (0.0, String::new());
    for c in cs.iter().filter(|c| filter(c)) {
        let f = law.forces(&c.patch, &c.creep);
        let mu_n = c.patch.traction_limit();
        for (ours, key) in [(f.fx, "Fx"), (f.fy, "Fy")] {
            let e = (ours - num(&c.row, &format!("{key}_N"))).abs() / mu_n * 100.0;
            if e > worst.0 {
                worst = (
                    e,
                    format!(
                        "{key} at cx {}, cy {}, phi {}",
                        c.creep.xi, c.creep.eta, c.creep.phi
                    ),
                );
            }
            d.push(e);
        }
    }
    (median(&d), worst.0, worst.1)
}

fn fastsim_classic() {
    println!("\n### FASTSIM against CONTACT's classic FASTSIM (50x50, pot_scale 1.05)\n");
    println!("Deviation of Fx and Fy over the 45 creepage combinations, % of mu N.\n");
    println!("| load | bound | median | max | max at |");
    println!("|---|---|---:|---:|---|");
    for (file, load) in [
        ("creep_hertz_30kN.csv", "30 kN"),
        ("creep_hertz_100kN.csv", "100 kN"),
    ] {
        for (bound, name) in [
            (TractionBound::Elliptic, "elliptic"),
            (TractionBound::Parabolic, "parabolic"),
        ] {
            let cs = cases(file, &format!("FASTSIM_classic_noblend_{name}_bound*"));
            let law = Fastsim::with_margin(50, 50, 1.05, bound).unwrap();
            let (med, max, at) = deviations(&cs, &law, |_| true);
            println!("| {load} | {name} | {med:.2} | {max:.2} | {at} |");
        }
    }
}

fn fastsim_exact() {
    println!("\n### FASTSIM and Polach against Kalker's exact theory (CONTACT, 100x100)\n");
    println!(
        "Deviation of Fx and Fy from `EXACT_CONTACT` 100x100 over the 45 combinations per load, % of mu N, as our grid is refined (grid over the ellipse's bounding box). CONTACT's own classic FASTSIM (50x50) is shown for comparison.\n"
    );
    println!("| load | law | grid | median | max | max at |");
    println!("|---|---|---|---:|---:|---|");
    for (file, load) in [
        ("creep_hertz_30kN.csv", "30 kN"),
        ("creep_hertz_100kN.csv", "100 kN"),
    ] {
        let exact: Vec<Case> = cases(file, "EXACT_CONTACT")
            .into_iter()
            .filter(|c| c.row["grid"] == "100x100")
            .collect();
        for (bound, name) in [
            (TractionBound::Elliptic, "elliptic"),
            (TractionBound::Parabolic, "parabolic"),
        ] {
            for n in [10, 20, 50, 100, 200] {
                let law = Fastsim::new(n, n, bound).unwrap();
                let (med, max, at) = deviations(&exact, &law, |_| true);
                println!("| {load} | FASTSIM {name} | {n}x{n} | {med:.2} | {max:.2} | {at} |");
            }
            // CONTACT's classic FASTSIM rows against its exact rows.
            let classic = cases(file, &format!("FASTSIM_classic_noblend_{name}_bound*"));
            let mut d = Vec::new();
            for (c, e) in classic.iter().zip(&exact) {
                let mu_n = c.patch.traction_limit();
                d.push((num(&c.row, "Fx_N") - num(&e.row, "Fx_N")).abs() / mu_n * 100.0);
                d.push((num(&c.row, "Fy_N") - num(&e.row, "Fy_N")).abs() / mu_n * 100.0);
            }
            println!(
                "| {load} | CONTACT classic FASTSIM {name} | 50x50 | {:.2} | {:.2} |",
                median(&d),
                d.iter().cloned().fold(0.0, f64::max)
            );
        }
        let (med, max, at) = deviations(&exact, &Polach, |_| true);
        let (med0, max0, at0) = deviations(&exact, &Polach, |c| c.creep.phi == 0.0);
        println!("| {load} | Polach (all rows) | - | {med:.2} | {max:.2} | {at} |");
        println!("| {load} | Polach (no spin) | - | {med0:.2} | {max0:.2} | {at0} |");
    }
}

fn fastsim_8x4() {
    println!(
        "\n### The 8 x 4 mm ellipse with lateral creepage and spin (`fastsim_hertz_8x4.csv`)\n"
    );
    println!("Fx = 0 in every case. Grid over 1.1 a by 1.1 b as CONTACT's.\n");
    println!(
        "| case | method | grid | Fy ref (N) | Fy ours (N) | Mz ref (N mm) | Mz ours (N mm) | dFy (% mu N) |"
    );
    println!("|---|---|---|---:|---:|---:|---:|---:|");
    let m = Elastic::new(82e9, 0.28).unwrap();
    for r in read_csv("fastsim_hertz_8x4.csv") {
        let method = &r["method"];
        let bound = if method.contains("parabolic") {
            TractionBound::Parabolic
        } else if method == "fastsim_elliptic" {
            TractionBound::Elliptic
        } else {
            println!(
                "| {} | {method} (not ours) | {}x{} | {:.0} | | {:.0} | | |",
                r["case"],
                r["mx"],
                r["my"],
                num(&r, "fy_N"),
                num(&r, "mz_Nmm")
            );
            continue;
        };
        let patch = ContactPatch::new(8e-3, 4e-3, num(&r, "fn_N"), num(&r, "mu"), m).unwrap();
        // Case 8 reverses the rolling direction: mirror x (xi -> -xi, phi -> -phi, Mz -> -Mz).
        let reversed = num(&r, "chi_rad") > 1.0;
        let sgn = if reversed { -1.0 } else { 1.0 };
        let creep = Creepages::new(
            sgn * num(&r, "cksi"),
            num(&r, "ceta"),
            sgn * num(&r, "cphi_per_mm") * 1e3,
        )
        .unwrap();
        let n: usize = r["mx"].parse().unwrap();
        let f = Fastsim::with_margin(n, n, 1.1, bound)
            .unwrap()
            .forces(&patch, &creep);
        let mz = sgn * f.mz.unwrap() * 1e3;
        let mu_n = patch.traction_limit();
        println!(
            "| {} | {method} | {n}x{n} | {:.0} | {:.0} | {:.0} | {:.0} | {:.2} |",
            r["case"],
            num(&r, "fy_N"),
            f.fy,
            num(&r, "mz_Nmm"),
            mz,
            (f.fy - num(&r, "fy_N")).abs() / mu_n * 100.0
        );
    }
}

fn manchester() {
    println!("\n### Manchester contact benchmark A-2.2 (S1002 on UIC60)\n");
    println!(
        "Wheelset pose (z, roll, yaw) from the reference; positions in each profile's own frame (mm, y toward the field side; CONTACT's left-side values negated), contact angle positive toward the track centre (deg). `n` = our interpenetrating patches on that wheel.\n"
    );
    println!(
        "| side | y_ws | rail y ref | ours | d | wheel y ref | ours | d | angle ref | ours | d | n |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    let geo = benchmark_geometry();
    for r in read_csv("mbench_a22_contact.csv") {
        let side = if r["side"] == "left" {
            Side::Left
        } else {
            Side::Right
        };
        let mirror = if side == Side::Left { -1.0 } else { 1.0 };
        let pose = WheelsetPose {
            y: -num(&r, "y_ws_mm") * 1e-3,
            z: -num(&r, "z_ws_mm") * 1e-3,
            roll: num(&r, "roll_ws_rad"),
            yaw: -num(&r, "yaw_ws_rad"),
        };
        let cs = geo.side_contacts(side, &pose, 0.0);
        let (rail, wheel, angle) = (
            mirror * num(&r, "ycp_r_mm"),
            mirror * num(&r, "ycp_w_mm"),
            (-mirror * num(&r, "delta_tr_rad")).to_degrees(),
        );
        let c = cs
            .iter()
            .min_by(|a, b| {
                (a.rail_y * 1e3 - rail)
                    .abs()
                    .partial_cmp(&(b.rail_y * 1e3 - rail).abs())
                    .unwrap()
            })
            .unwrap();
        println!(
            "| {} | {} | {rail:.3} | {:.3} | {:+.3} | {wheel:.3} | {:.3} | {:+.3} | {angle:.3} | {:.3} | {:+.3} | {} |",
            r["side"],
            r["y_ws_mm"],
            c.rail_y * 1e3,
            c.rail_y * 1e3 - rail,
            c.wheel_y * 1e3,
            c.wheel_y * 1e3 - wheel,
            c.contact_angle.to_degrees(),
            c.contact_angle.to_degrees() - angle,
            cs.len()
        );
    }
    println!(
        "\nOur elastic equilibrium (Hertz; the equivalent ellipse where a patch is conformal) for 10 kN per wheel against CONTACT's pose:\n"
    );
    println!("| y_ws | z_ws ref (mm) | ours | roll ref (mrad) | ours |");
    println!("|---:|---:|---:|---:|---:|");
    for r in read_csv("mbench_a22_contact.csv")
        .iter()
        .filter(|r| r["side"] == "left")
    {
        let p = geo
            .loaded_pose(
                -num(r, "y_ws_mm") * 1e-3,
                -num(r, "yaw_ws_rad"),
                1e4,
                &Elastic::STEEL,
            )
            .unwrap();
        println!(
            "| {} | {:.4} | {:.4} | {:.4} | {:.4} |",
            r["y_ws_mm"],
            num(r, "z_ws_mm"),
            -p.z * 1e3,
            num(r, "roll_ws_rad") * 1e3,
            p.roll * 1e3
        );
    }
}

/// The elastic pose through the conformal shifts of A-2.2 (issue #11): the
/// patch model and the ellipse of each wheel's loaded patch.
fn conformal() {
    println!(
        "\nOur elastic pose (10 kN per wheel) through the conformal shifts, each wheel's loaded patch:\n"
    );
    println!(
        "| y (mm) | z (mm) | roll (mrad) | wheel | rail y (mm) | angle (deg) | B (1/m) | B_eq (1/m) | model | penetration (µm) | N (N) | a (mm) | b (mm) | p0 (MPa) |"
    );
    println!("|---:|---:|---:|---|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|");
    let geo = benchmark_geometry();
    let m = Elastic::STEEL;
    for i in -10..=0 {
        let y = i as f64 * 1e-4;
        let pose = geo.loaded_pose(y, 0.0024 * y * 1e3, 1e4, &m).unwrap();
        for c in geo.contacts(&pose, 0.0) {
            let law = c.normal_contact(&m).unwrap();
            let n = law.normal_force(c.penetration());
            let p = law.patch(n).unwrap();
            println!(
                "| {:.1} | {:.4} | {:.4} | {} | {:.2} | {:.2} | {:.3} | {:.3} | {} | {:.2} | {:.0} | {:.2} | {:.2} | {:.0} |",
                y * 1e3,
                pose.z * 1e3,
                pose.roll * 1e3,
                c.side.name(),
                c.rail_y * 1e3,
                c.contact_angle.to_degrees(),
                c.relative_curvature().b,
                c.equivalent_lateral_curvature.unwrap_or(f64::NAN),
                law.model.name(),
                c.penetration() * 1e6,
                n,
                p.a * 1e3,
                p.b * 1e3,
                p.p0 * 1e-6
            );
        }
    }
}
