//! Small dense solvers: a 3x3 linear solve, a damped Newton iteration with
//! a forward-difference Jacobian (the equilibrium has three unknowns) and a
//! bracketing root finder.

/// Solves `a x = b` by Gaussian elimination with partial pivoting; `None`
/// when `a` is singular to working precision.
pub(crate) fn solve3(a: &[[f64; 3]; 3], b: &[f64; 3]) -> Option<[f64; 3]> {
    let mut m = [[0.0; 4]; 3];
    for i in 0..3 {
        m[i][..3].copy_from_slice(&a[i]);
        m[i][3] = b[i];
    }
    let scale = a.iter().flatten().fold(0.0_f64, |s, v| s.max(v.abs()));
    for col in 0..3 {
        let pivot = (col..3).max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))?;
        // Also refuses NaN pivots.
        if m[pivot][col].abs().partial_cmp(&(1e-14 * scale)) != Some(std::cmp::Ordering::Greater) {
            return None;
        }
        m.swap(col, pivot);
        let pivot_row = m[col];
        for row in m.iter_mut().skip(col + 1) {
            let f = row[col] / pivot_row[col];
            for (v, p) in row.iter_mut().zip(pivot_row).skip(col) {
                *v -= f * p;
            }
        }
    }
    let mut x = [0.0; 3];
    for i in (0..3).rev() {
        let tail: f64 = (i + 1..3).map(|k| m[i][k] * x[k]).sum();
        x[i] = (m[i][3] - tail) / m[i][i];
    }
    Some(x)
}

/// Root of `g` in the bracket `(a, b, g(a), g(b))` with `g(a) < 0 <= g(b)`
/// by the Illinois variant of regula falsi (Dowell & Jarratt, BIT 11,
/// 1971): stops at `|g| < g_tol` or a bracket narrower than `x_tol`, or
/// where `g` cannot be evaluated (not finite), at the last point tried.
pub(crate) fn illinois(
    mut g: impl FnMut(f64) -> f64,
    (mut a, mut b, mut ga, mut gb): (f64, f64, f64, f64),
    g_tol: f64,
    x_tol: f64,
) -> f64 {
    let mut side = 0;
    for _ in 0..100 {
        let c = (a * gb - b * ga) / (gb - ga);
        let gc = g(c);
        if !gc.is_finite() || gc.abs() < g_tol || (b - a).abs() < x_tol {
            return c;
        }
        if gc < 0.0 {
            (a, ga) = (c, gc);
            if side == -1 {
                gb *= 0.5;
            }
            side = -1;
        } else {
            (b, gb) = (c, gc);
            if side == 1 {
                ga *= 0.5;
            }
            side = 1;
        }
    }
    0.5 * (a + b)
}

/// Settings of [`damped_newton`].
#[derive(Debug, Clone, Copy)]
pub(crate) struct NewtonSettings {
    /// Converged when every residual is below this.
    pub tolerance: f64,
    pub max_iterations: usize,
    /// Forward-difference steps per unknown.
    pub steps: [f64; 3],
    /// Lower bounds of the unknowns (steps are cut back to stay above).
    pub lower: [f64; 3],
}

/// How a Newton run ended.
#[derive(Debug, Clone, Copy)]
pub(crate) struct NewtonOutcome {
    pub x: [f64; 3],
    pub residual: [f64; 3],
    pub iterations: usize,
    pub converged: bool,
}

fn norm(r: &[f64; 3]) -> f64 {
    r.iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// Newton's method on `f(x) = 0` with a backtracking line search on |f|;
/// `f` returns `None` where it cannot be evaluated (treated as a failed
/// trial point).
pub(crate) fn damped_newton(
    mut f: impl FnMut(&[f64; 3]) -> Option<[f64; 3]>,
    x0: [f64; 3],
    s: &NewtonSettings,
) -> Option<NewtonOutcome> {
    let clamp = |x: [f64; 3]| std::array::from_fn(|i| x[i].max(s.lower[i]));
    let mut x = clamp(x0);
    let mut r = f(&x)?;
    for it in 0..s.max_iterations {
        if r.iter().all(|v| v.abs() < s.tolerance) {
            return Some(NewtonOutcome {
                x,
                residual: r,
                iterations: it,
                converged: true,
            });
        }
        let mut jac = [[0.0; 3]; 3];
        for (j, &h) in s.steps.iter().enumerate() {
            let mut xh = x;
            xh[j] += h;
            let rh = f(&xh)?;
            for i in 0..3 {
                jac[i][j] = (rh[i] - r[i]) / h;
            }
        }
        let Some(dx) = solve3(&jac, &[-r[0], -r[1], -r[2]]) else {
            break;
        };
        let mut lambda = 1.0;
        let accepted = loop {
            let trial = clamp(std::array::from_fn(|i| x[i] + lambda * dx[i]));
            if let Some(rt) = f(&trial).filter(|rt| norm(rt) < (1.0 - 1e-4 * lambda) * norm(&r)) {
                break Some((trial, rt));
            }
            lambda *= 0.5;
            if lambda < 1e-6 {
                break None;
            }
        };
        match accepted {
            Some((xt, rt)) => (x, r) = (xt, rt),
            None => {
                return Some(NewtonOutcome {
                    x,
                    residual: r,
                    iterations: it + 1,
                    converged: false,
                });
            }
        }
    }
    let converged = r.iter().all(|v| v.abs() < s.tolerance);
    Some(NewtonOutcome {
        x,
        residual: r,
        iterations: s.max_iterations,
        converged,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_permuted_system() {
        // Needs pivoting: zero in the first pivot position.
        let a = [[0.0, 2.0, 1.0], [1.0, 1.0, 0.0], [3.0, 0.0, 1.0]];
        let x_true = [1.0, -2.0, 0.5];
        let b: [f64; 3] = std::array::from_fn(|i| (0..3).map(|k| a[i][k] * x_true[k]).sum());
        let x = solve3(&a, &b).unwrap();
        for i in 0..3 {
            assert!((x[i] - x_true[i]).abs() < 1e-14);
        }
        assert!(solve3(&[[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 1.0, 1.0]], &b).is_none());
    }

    #[test]
    fn newton_finds_the_root_of_a_coupled_system() {
        // x^2 + y^2 + z^2 = 3, x = y, y = z^3: root (1, 1, 1) from (2, 0.5, 1.5).
        let f = |x: &[f64; 3]| {
            Some([
                x[0] * x[0] + x[1] * x[1] + x[2] * x[2] - 3.0,
                x[0] - x[1],
                x[1] - x[2].powi(3),
            ])
        };
        let s = NewtonSettings {
            tolerance: 1e-12,
            max_iterations: 50,
            steps: [1e-7; 3],
            lower: [0.0; 3],
        };
        let out = damped_newton(f, [2.0, 0.5, 1.5], &s).unwrap();
        assert!(out.converged);
        for v in out.x {
            assert!((v - 1.0).abs() < 1e-9, "{:?}", out.x);
        }
    }
}
