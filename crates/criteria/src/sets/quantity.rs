//! What a criterion measures, what it belongs to (a wheel, an axle, one side
//! of a bogie), and the names the standards give it.
//!
//! # One quantity, several labels
//! The derailment quotient is `Y/Q` in Europe, `Q/P` in Japan and China
//! (where `Q` is the *lateral* force and `P` the wheel load) and `L/V` in the
//! USA (`docs/presets-sources.md` §1.1; Ishida & Matsuo 1999,
//! section 2). Inside derail it is one quantity on the channels of
//! [`crate::convention`]; a criteria set may name it by any of the symbols
//! (`quantity = "yq"`, `"Y/Q"`, `"Q/P"` or `"L/V"`), and
//! [`Quantity::symbol`] gives the label of each lettering for output.

/// The lettering of a standard family (`labels` in a criteria set).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Labels {
    /// EN / UIC and the paper: Y lateral, Q vertical.
    #[default]
    Eu,
    /// JNR / RTRI: Q lateral, P vertical.
    Jp,
    /// GB / TB: Q (or H) lateral, P vertical.
    Cn,
    /// FRA / AAR: L lateral, V vertical.
    Us,
}

/// What a criterion measures. Forces are those of [`crate::convention`]:
/// per wheel, `Y > 0` pushes the flange toward its rail and `Q > 0` presses
/// the rail down; track-axis sums are positive to the left.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// Derailment quotient Y/Q of each wheel (paper index (1)); `L/V` (US)
    /// and `Q/P` (JP, CN) are the same quantity.
    #[serde(
        alias = "Y/Q",
        alias = "Q/P",
        alias = "L/V",
        alias = "derailment_quotient"
    )]
    Yq,
    /// Wheel load reduction ratio dQ/Q0 = (Q0 - Q)/Q0 of each wheel (paper
    /// index (2); `dP/P0` in Japan and China).
    #[serde(alias = "dQ/Q0", alias = "dP/P", alias = "wheel_load_reduction")]
    DqQ0,
    /// Axle sum |Y/Q|_L + |Y/Q|_R of each axle (paper index (3)).
    AxleSumYq,
    /// Static wheel load unbalance K of each axle (paper section 3.2).
    KRatio,
    /// Track shift force of an axle in track axes, `sum Y = Y_L - Y_R` \[N\]
    /// (EN 14363 `(sum Y)2m`; GB/T 5599 wheelset lateral force `H`).
    #[serde(alias = "sum_y", alias = "H", alias = "wheelset_lateral_force")]
    TrackShiftForce,
    /// Net axle L/V: the track shift force over the static axle load P0
    /// (49 CFR 238 App. C (a)(2)).
    NetAxleLv,
    /// Truck-side L/V: sum of Y over sum of Q of the wheels on one side of
    /// one bogie (49 CFR 238 App. C (a)(5)).
    TruckSideLv,
    /// Truck-side vertical: sum of Q of the wheels on one side of one bogie
    /// over the bogie's mean static axle load (49 CFR 238 App. C (a)(4)).
    TruckSideVertical,
    /// Wheel vertical load ratio Q / Q_static of each wheel (49 CFR 238
    /// App. C (a)(3); Q_static the measured static load, else Q0).
    WheelVerticalLoadRatio,
}

/// What a quantity is computed for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Scope {
    /// One wheel.
    Wheel,
    /// One axle.
    Axle,
    /// One side of one bogie.
    TruckSide,
}

impl Quantity {
    /// The name used in criteria sets and output files.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::Yq => "yq",
            Quantity::DqQ0 => "dq_q0",
            Quantity::AxleSumYq => "axle_sum_yq",
            Quantity::KRatio => "k_ratio",
            Quantity::TrackShiftForce => "track_shift_force",
            Quantity::NetAxleLv => "net_axle_lv",
            Quantity::TruckSideLv => "truck_side_lv",
            Quantity::TruckSideVertical => "truck_side_vertical",
            Quantity::WheelVerticalLoadRatio => "wheel_vertical_load_ratio",
        }
    }

    /// Whether the quantity belongs to an axle rather than a wheel.
    pub(crate) fn is_axle(self) -> bool {
        self.scope() == Scope::Axle
    }

    /// What the quantity is computed for.
    pub(crate) fn scope(self) -> Scope {
        match self {
            Quantity::Yq | Quantity::DqQ0 | Quantity::WheelVerticalLoadRatio => Scope::Wheel,
            Quantity::AxleSumYq
            | Quantity::KRatio
            | Quantity::TrackShiftForce
            | Quantity::NetAxleLv => Scope::Axle,
            Quantity::TruckSideLv | Quantity::TruckSideVertical => Scope::TruckSide,
        }
    }

    /// Whether the quantity is signed in track axes, so that both tails are
    /// judged (its magnitude against the limit): the lateral sums of an axle.
    pub fn two_sided(self) -> bool {
        matches!(self, Quantity::TrackShiftForce | Quantity::NetAxleLv)
    }

    /// Whether the quantity is one of the paper's, computed by the fused
    /// Y/Q pass (`kernel.rs`); the others are derived channels
    /// (`signal_pass.rs`).
    pub(crate) fn is_paper_index(self) -> bool {
        matches!(
            self,
            Quantity::Yq | Quantity::DqQ0 | Quantity::AxleSumYq | Quantity::KRatio
        )
    }

    /// Unit of the quantity's values ("" for ratios).
    pub fn unit(self) -> &'static str {
        match self {
            Quantity::TrackShiftForce => "N",
            _ => "",
        }
    }

    /// The quantity's symbol in the lettering of `labels`.
    pub fn symbol(self, labels: Labels) -> &'static str {
        use Labels::*;
        match (self, labels) {
            (Quantity::Yq, Eu) => "Y/Q",
            (Quantity::Yq, Jp | Cn) => "Q/P",
            (Quantity::Yq, Us) => "L/V",
            (Quantity::DqQ0, Eu) => "dQ/Q0",
            (Quantity::DqQ0, Jp | Cn) => "dP/P",
            (Quantity::DqQ0, Us) => "dV/V0",
            (Quantity::AxleSumYq, Us) => "sum|L/V|",
            (Quantity::AxleSumYq, Jp | Cn) => "sum|Q/P|",
            (Quantity::AxleSumYq, Eu) => "sum|Y/Q|",
            (Quantity::KRatio, _) => "K",
            (Quantity::TrackShiftForce, Cn) => "H",
            (Quantity::TrackShiftForce, Us) => "net axle L",
            (Quantity::TrackShiftForce, _) => "sum Y",
            (Quantity::NetAxleLv, _) => "net axle L/V",
            (Quantity::TruckSideLv, _) => "truck-side L/V",
            (Quantity::TruckSideVertical, _) => "truck-side V/P0",
            (Quantity::WheelVerticalLoadRatio, Us) => "V/Vst",
            (Quantity::WheelVerticalLoadRatio, Jp | Cn) => "P/P0",
            (Quantity::WheelVerticalLoadRatio, Eu) => "Q/Q0",
        }
    }

    /// A plain description, the same for every lettering.
    pub fn describe(self) -> &'static str {
        match self {
            Quantity::Yq => "derailment quotient (Y/Q = Q/P = L/V)",
            Quantity::DqQ0 => "wheel load reduction (dQ/Q0 = dP/P)",
            Quantity::AxleSumYq => "axle sum of |Y/Q|",
            Quantity::KRatio => "static wheel load unbalance K",
            Quantity::TrackShiftForce => "track shift force (sum Y = H) [N]",
            Quantity::NetAxleLv => "net axle L/V (sum Y / P0)",
            Quantity::TruckSideLv => "truck-side L/V",
            Quantity::TruckSideVertical => "truck-side vertical (sum V / P0)",
            Quantity::WheelVerticalLoadRatio => "wheel vertical load ratio (V/Vst)",
        }
    }
}
