//! When the wheelset iteration of [`super::wheelset`] does not converge:
//! the two physical bounds of the critical state, and continuation in Fy
//! between them.
//!
//! The critical state (flange at its limit, flanging tread unloaded, right
//! tread carrying the rest of W) exists for a band of lateral forces Fy:
//!
//! * below it the lateral forces pull the wheelset off the flanging rail:
//!   [`PointStatus::NoFlangeContact`](super::PointStatus::NoFlangeContact)
//!   (`WheelsetSystem::without_flange`);
//! * above it the right wheel unloads: the flanging wheel carries the whole
//!   axle load at its limit Y/Q and cannot react more, so a larger Fy climbs
//!   the wheel whatever the roll moment (no Mx can load the flanging wheel
//!   beyond W without lifting the other one). The largest Fy of the state,
//!   [`WheelsetSystem::tread_unloaded`], is found by solving (4), (5), (7)
//!   with the right tread's normal force at zero and Fy unknown; a larger
//!   Fy is reported
//!   [`PointStatus::Saturated`](super::PointStatus::Saturated) with that
//!   state, as the single-contact analysis reports an X/Q beyond the largest
//!   it transmits.
//!
//! Inside the band the states form one smooth branch when parametrised by
//! the flange's normal force N_f, whereas Fy along it need not be monotonic:
//! where the right tread saturates longitudinally, Fy(N_f) can pass a local
//! maximum (a fold) and rise again, so that a Newton iteration or a
//! continuation in Fy from below stops at the fold although the state
//! exists beyond it. A point whose direct iteration fails is therefore
//! found on that branch ([`WheelsetSystem::along_branch`]): N_f/W is
//! stepped up from a light flange load (each state solved for the tread
//! load, Fy and the rotation, started from the previous one) until Fy
//! crosses the target, and the crossing is refined in N_f. The branch ends
//! where the right tread unloads; an Fy above the largest along it is
//! saturated.

use super::newton::{NewtonOutcome, NewtonSettings, damped_newton, illinois};
use super::wheelset::{MIN_LOAD_SHARE, SETTINGS, TOLERANCE, WheelsetSystem};

impl WheelsetSystem<'_> {
    /// The largest lateral force (N) the critical state holds, with the
    /// solution there (the right tread unloaded), from the scaled start
    /// `kappa_r0` of the rotation.
    pub(crate) fn tread_unloaded(&self, kappa_r0: f64) -> Option<(f64, NewtonOutcome)> {
        let w = self.axle_load;
        // Unknowns: flange N / W, Fy / W, kappa r0.
        let reduced = |v: &[f64; 3]| {
            self.with_fy(v[1] * w)
                .residual(&[v[0], MIN_LOAD_SHARE, v[2]])
        };
        let settings = NewtonSettings {
            lower: [MIN_LOAD_SHARE, -1e3, SETTINGS.lower[2]],
            ..SETTINGS
        };
        let out = damped_newton(reduced, [1.0, self.fy / w, kappa_r0], &settings)?;
        out.converged.then(|| {
            let x = [out.x[0], MIN_LOAD_SHARE, out.x[2]];
            (out.x[1] * w, NewtonOutcome { x, ..out })
        })
    }

    /// The state on the branch at flange load `nf` (scaled N_f / W), from
    /// `start` (scaled tread load, Fy / W, kappa r0): its unknowns in the
    /// order of [`Self::residual`] and Fy (N).
    fn at_flange_load(&self, nf: f64, start: [f64; 3]) -> Option<(NewtonOutcome, f64)> {
        let w = self.axle_load;
        let reduced = |v: &[f64; 3]| self.with_fy(v[1] * w).residual(&[nf, v[0], v[2]]);
        let settings = NewtonSettings {
            lower: [MIN_LOAD_SHARE, -1e3, SETTINGS.lower[2]],
            ..SETTINGS
        };
        let out = damped_newton(reduced, start, &settings)?;
        out.converged.then(|| {
            let x = [nf, out.x[0], out.x[2]];
            (NewtonOutcome { x, ..out }, out.x[1] * w)
        })
    }

    /// This system's Fy found on the branch of states parametrised by the
    /// flange load (module documentation), from the scaled rotation
    /// `kappa_r0`.
    pub(crate) fn along_branch(&self, kappa_r0: f64) -> Branch {
        let target = self.fy;
        let mut start = [1.0, target / self.axle_load, kappa_r0];
        let mut previous: Option<(f64, f64, [f64; 3])> = None;
        let mut highest: Option<(f64, NewtonOutcome)> = None;
        let mut iterations = 0;
        for nf in branch_loads() {
            let Some((out, fy)) = self.at_flange_load(nf, start) else {
                break;
            };
            iterations += out.iterations;
            if out.x[1] <= 2.0 * MIN_LOAD_SHARE {
                break; // the right tread has unloaded: the end of the branch
            }
            let reduced = [out.x[1], fy / self.axle_load, out.x[2]];
            if let Some((nf0, fy0, start0)) = previous
                && (fy0 - target) * (fy - target) <= 0.0
            {
                return match self.refine(nf0, fy0, start0, nf, fy) {
                    Some(o) => Branch::Solved(NewtonOutcome {
                        iterations: iterations + o.iterations,
                        ..o
                    }),
                    None => Branch::Lost,
                };
            }
            if highest.as_ref().is_none_or(|(h, _)| fy > *h) {
                highest = Some((fy, out));
            }
            previous = Some((nf, fy, reduced));
            start = reduced;
        }
        match (self.tread_unloaded(kappa_r0), highest) {
            (Some((end, at_end)), Some((h, _))) if end >= h => Branch::Beyond(end, at_end),
            (_, Some((h, at))) => Branch::Beyond(h, at),
            (Some((end, at_end)), None) => Branch::Beyond(end, at_end),
            (None, None) => Branch::Lost,
        }
    }

    /// The state at this system's Fy between flange loads `a` (Fy `fa`,
    /// reduced start `start`) and `b` (`fb`), bracketing it: Illinois in
    /// the flange load, each state started from the last, then Newton on the
    /// full system from there.
    fn refine(&self, a: f64, fa: f64, start: [f64; 3], b: f64, fb: f64) -> Option<NewtonOutcome> {
        let target = self.fy;
        let (mut best, mut last) = (start, None);
        {
            let g = |nf: f64| match self.at_flange_load(nf, best) {
                Some((out, fy)) => {
                    best = [out.x[1], fy / self.axle_load, out.x[2]];
                    last = Some(out);
                    fy - target
                }
                None => f64::NAN,
            };
            let (ga, gb) = (fa - target, fb - target);
            let bracket = if ga < 0.0 {
                (a, b, ga, gb)
            } else {
                (b, a, gb, ga)
            };
            illinois(g, bracket, TOLERANCE * self.axle_load, 1e-12);
        }
        self.newton(last?.x).filter(|o| o.converged)
    }
}

/// How a search along the branch ended.
pub(crate) enum Branch {
    /// The state at the target Fy.
    Solved(NewtonOutcome),
    /// The target lies above every Fy of the branch: the largest (N) and
    /// its state.
    Beyond(f64, NewtonOutcome),
    /// The branch could not be followed.
    Lost,
}

/// Flange loads N_f / W visited along the branch: light ones first (the
/// branch starts where the flange takes load), then in steps of 0.02 W up
/// to 3 W (where the flange contact's normal force exceeds the axle load by
/// far; the branch ends earlier, where the right tread unloads).
fn branch_loads() -> impl Iterator<Item = f64> {
    [1e-4, 1e-3, 3e-3]
        .into_iter()
        .chain((0..150).map(|k| 0.01 + 0.02 * k as f64))
}
