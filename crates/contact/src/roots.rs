//! A bracketing root finder for the geometry's one-dimensional searches.

/// Root of `f` between `inside` (`f < 0`) and `outside` (`f >= 0`, possibly
/// `+inf` where `f` is not defined): the Illinois variant of regula falsi
/// (Dowell & Jarratt, BIT 11, 1971), bisecting while the outer value is not
/// finite; the bracket is kept throughout, so a kink or a jump of `f`
/// cannot throw it out. Stops when the bracket is narrower than `x_tol` or
/// `f` vanishes; returns the middle of the last bracket.
pub(crate) fn illinois(
    mut f: impl FnMut(f64) -> f64,
    inside: f64,
    outside: f64,
    x_tol: f64,
) -> f64 {
    let (mut a, mut b) = (inside, outside);
    let (mut fa, mut fb) = (f(a).min(0.0), f(b));
    let mut side = 0i8;
    for _ in 0..200 {
        if (b - a).abs() < x_tol {
            break;
        }
        let c = if fb.is_finite() && fb > fa {
            (a * fb - b * fa) / (fb - fa)
        } else {
            0.5 * (a + b)
        };
        let fc = f(c);
        if fc == 0.0 {
            return c;
        }
        if fc < 0.0 {
            (a, fa) = (c, fc);
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            (b, fb) = (c, fc);
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
    }
    0.5 * (a + b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_roots_through_kinks_and_undefined_ends() {
        let r = illinois(|x| x * x * x - 2.0, 0.0, 3.0, 1e-14);
        assert!((r - 2f64.cbrt()).abs() < 1e-13);
        // A kink at the root's side and +inf beyond 2.
        let f = |x: f64| {
            if x > 2.0 {
                f64::INFINITY
            } else if x < 0.7 {
                x - 0.7
            } else {
                5.0 * (x - 0.7)
            }
        };
        assert!((illinois(f, 0.0, 3.0, 1e-14) - 0.7).abs() < 1e-13);
        // Decreasing: inside on the right.
        assert!((illinois(|x| 1.0 - x, 2.0, 0.0, 1e-14) - 1.0).abs() < 1e-13);
    }
}
