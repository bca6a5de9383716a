//! The derived quantities of the other standards at one sample, from the
//! wheels' `Y` and `Q` \[N\] in the convention of [`crate::convention`]
//! (`Y` positive toward the wheel's own rail, `Q` pressing it down). Each
//! is a fraction `num / den`: the runs beyond a limit are found on the
//! margin `num - limit den` without a division (`margin.rs`), and a
//! denominator that can vanish (the wheel loads of a bogie side) makes the
//! value undefined there instead of huge.
//!
//! | quantity | `num` | `den` | source |
//! |---|---|---|---|
//! | track shift force `sum Y` \[N\] | `Y_L - Y_R` (track axes) | 1 | EN 14363 `(sum Y)2m`; GB/T 5599 `H` |
//! | net axle L/V | `Y_L - Y_R` | static axle load P0 | 49 CFR 238 App. C (a)(2) |
//! | truck-side L/V | sum of `Y` on one side of a bogie | sum of `Q` there | App. C (a)(5) |
//! | truck-side vertical | sum of `Q` on one side of a bogie | mean static axle load of the bogie | App. C (a)(4) |
//! | wheel vertical load ratio | `Q` | static wheel load | App. C (a)(3) |
//! | wheel load reduction dQ/Q0 | `Q0 - Q` | Q0 | paper index (2) |
//!
//! The two wheels on one rail push the same way (each `Y` is positive
//! toward its own rail), so a truck side's lateral forces add up; across an
//! axle the track shift force is the difference, positive to the left.
//! The evaluation computes the same fractions in vector lanes
//! (`engine/signals.rs`, `engine/signal_pass.rs`).

/// A derived quantity at one sample: `num / den`, in the quantity's units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fraction {
    /// The numerator: a force or a sum of forces \[N\].
    pub num: f64,
    /// The denominator: 1, a static load \[N\] or a sum of wheel loads \[N\].
    pub den: f64,
}

impl Fraction {
    /// The value `num / den`.
    pub fn value(self) -> f64 {
        self.num / self.den
    }
}

/// Track shift force of an axle in track axes, `sum Y = Y_L - Y_R` \[N\]
/// (the right wheel's `Y` points to the right, so it enters negated).
pub fn track_shift_force(y_left: f64, y_right: f64) -> Fraction {
    Fraction {
        num: y_left - y_right,
        den: 1.0,
    }
}

/// Net axle L/V: the track shift force over the static axle load `p0` \[N\].
pub fn net_axle_lv(y_left: f64, y_right: f64, p0: f64) -> Fraction {
    Fraction {
        num: y_left - y_right,
        den: p0,
    }
}

/// Truck-side L/V: the sum of the lateral forces `y` \[N\] of the wheels on
/// one side of one bogie over the sum of their loads `q` \[N\] (undefined
/// where that sum is at or below the side's unloaded threshold).
pub fn truck_side_lv(y: &[f64], q: &[f64]) -> Fraction {
    Fraction {
        num: sum(y),
        den: sum(q),
    }
}

/// Truck-side vertical: the sum of the loads `q` \[N\] on one side of one
/// bogie over the mean static axle load `p0` \[N\] of the bogie's axles.
pub fn truck_side_vertical(q: &[f64], p0: f64) -> Fraction {
    Fraction {
        num: sum(q),
        den: p0,
    }
}

/// Wheel vertical load ratio: the load `q` over the wheel's static load
/// `q_static` \[N\] (measured, else Q0).
pub fn wheel_vertical_load_ratio(q: f64, q_static: f64) -> Fraction {
    Fraction {
        num: q,
        den: q_static,
    }
}

/// The wheel load reduction dQ/Q0 as a fraction, `(Q0 - Q) / Q0` (paper
/// index (2); [`crate::formulas::indices::wheel_load_reduction`] is its
/// value), for the criteria that window, zone or time it.
pub fn wheel_load_reduction_fraction(q: f64, q0: f64) -> Fraction {
    Fraction {
        num: q0 - q,
        den: q0,
    }
}

/// The forces in order, the first one first (as the lanes add them).
fn sum(v: &[f64]) -> f64 {
    match v.split_first() {
        Some((&first, rest)) => rest.iter().fold(first, |acc, x| acc + x),
        None => 0.0,
    }
}
