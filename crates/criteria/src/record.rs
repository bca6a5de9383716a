//! A record of wheel/rail forces in derail's convention (see [`crate::convention`]).
//!
//! This is the in-memory form every reader produces and every evaluation
//! consumes: plain vectors in SI units, already signed by the convention.

use std::fmt;

/// Which wheel of an axle, looking in the running direction.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// The left wheel, looking in the running direction.
    Left,
    /// The right wheel.
    Right,
}

impl Side {
    /// The letter used in channel names and wheel ids ("L" / "R").
    pub fn letter(self) -> char {
        match self {
            Side::Left => 'L',
            Side::Right => 'R',
        }
    }

    /// The word used in `summary.json` ("left" / "right").
    pub fn word(self) -> &'static str {
        match self {
            Side::Left => "left",
            Side::Right => "right",
        }
    }

    /// The factor that turns a lateral force in track axes (+y to the left)
    /// into this wheel's `Y` of [`crate::convention`] (positive toward its
    /// own rail), and back: +1 for the left wheel, -1 for the right one.
    pub fn track_lateral_sign(self) -> f64 {
        match self {
            Side::Left => 1.0,
            Side::Right => -1.0,
        }
    }

    /// The other side.
    pub fn other(self) -> Side {
        match self {
            Side::Left => Side::Right,
            Side::Right => Side::Left,
        }
    }
}

/// A wheel named by its axle number (1-based, as on the vehicle) and side,
/// displayed as `"1L"`, `"2R"`, ...
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct WheelId {
    /// Axle number, 1-based from the leading end.
    pub axle: u32,
    /// Side of the axle.
    pub side: Side,
}

impl WheelId {
    /// The wheel on `side` of `axle`.
    pub fn new(axle: u32, side: Side) -> Self {
        Self { axle, side }
    }
}

/// Serialised as its display form (`"1L"`), as in `summary.json`.
impl serde::Serialize for WheelId {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_str(self)
    }
}

impl fmt::Display for WheelId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}{}", self.axle, self.side.letter())
    }
}

/// The force channels of one wheel, sampled on the record's time base.
#[derive(Debug, Clone, PartialEq)]
pub struct WheelChannels {
    /// The wheel.
    pub id: WheelId,
    /// Lateral force Y [N], positive pushing the flange toward its rail.
    pub y: Vec<f64>,
    /// Wheel load Q [N], positive pressing the rail down.
    pub q: Vec<f64>,
    /// Longitudinal force X [N], positive in the running direction (optional).
    pub x: Option<Vec<f64>>,
    /// Static wheel load Q0 [N], when known (channel map or `--q0`).
    pub q0: Option<f64>,
    /// Flange angle [rad] of this wheel's profile, when known.
    pub flange_angle: Option<f64>,
}

/// Where along the track each sample was taken.
#[derive(Debug, Clone, PartialEq)]
pub enum Position {
    /// Running distance [m], non-decreasing.
    Distance(Vec<f64>),
    /// Forward speed [m/s], non-negative; distance is its time integral.
    Speed(Vec<f64>),
    /// Neither is known: distance windows are unavailable.
    None,
}

/// A named auxiliary channel (curve radius, wheel rise, ...), SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct AuxChannel {
    /// The channel's name (`curvature`, `radius`, ...).
    pub name: String,
    /// Its SI unit (`1/m`, `m`, ...).
    pub unit: String,
    /// One value per sample of the time base.
    pub values: Vec<f64>,
}

/// A whole record: one strictly increasing time base and the channels on it.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    /// Time [s], strictly increasing.
    pub time: Vec<f64>,
    /// Where along the track each sample was taken.
    pub position: Position,
    /// The wheels' force channels.
    pub wheels: Vec<WheelChannels>,
    /// Auxiliary channels (track geometry, ...).
    pub aux: Vec<AuxChannel>,
}

impl Record {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// Whether the record has no samples.
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    /// Duration covered by the samples [s] (0 for fewer than two samples).
    pub fn duration(&self) -> f64 {
        match (self.time.first(), self.time.last()) {
            (Some(a), Some(b)) => b - a,
            _ => 0.0,
        }
    }

    /// The channels of wheel `id`.
    pub fn wheel(&self, id: WheelId) -> Option<&WheelChannels> {
        self.wheels.iter().find(|w| w.id == id)
    }

    /// The auxiliary channel called `name`.
    pub fn aux(&self, name: &str) -> Option<&AuxChannel> {
        self.aux.iter().find(|c| c.name == name)
    }

    /// The wheels of an axle, left then right, either possibly missing.
    pub(crate) fn axle_wheels(
        &self,
        axle: u32,
    ) -> (Option<&WheelChannels>, Option<&WheelChannels>) {
        let find = |side| {
            self.wheels
                .iter()
                .find(|w| w.id.axle == axle && w.id.side == side)
        };
        (find(Side::Left), find(Side::Right))
    }

    /// Axle numbers present, ascending, each once.
    pub fn axles(&self) -> Vec<u32> {
        let mut a: Vec<u32> = self.wheels.iter().map(|w| w.id.axle).collect();
        a.sort_unstable();
        a.dedup();
        a
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wheel_id_displays_as_channel_suffix() {
        assert_eq!(WheelId::new(2, Side::Right).to_string(), "2R");
        assert_eq!(WheelId::new(10, Side::Left).to_string(), "10L");
    }
}
