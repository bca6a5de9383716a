//! The errors of the evaluation core, each with enough context (wheel, axle,
//! criterion, sample index) for the CLI to print a message a test engineer can
//! act on without reading the code.

use crate::record::WheelId;

/// Result alias of this crate.
pub type Result<T, E = CriteriaError> = std::result::Result<T, E>;

/// Everything that can stop an evaluation. Nothing is guessed: a missing input
/// a criterion needs is one of these, never a silent pass.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CriteriaError {
    #[error("the record has no samples")]
    /// The record has no samples.
    EmptyRecord,

    #[error("rise channel {channel}: {detail}")]
    /// A wheel's rise channel (`Z1L`) that cannot be read as a rise.
    RiseChannel {
        /// The channel's name.
        channel: String,
        /// What is wrong with it.
        detail: String,
    },

    #[error("the record has no wheel channels")]
    /// The record has no wheel channels.
    NoWheels,

    #[error("{}channel {channel} has {len} samples, the time base has {expected}", wheel_prefix(.wheel))]
    /// A channel has another number of samples than the time base.
    LengthMismatch {
        /// The wheel it concerns.
        wheel: Option<WheelId>,
        /// The channel (`Y`, `Q`, `time`, `distance`, `speed`).
        channel: &'static str,
        /// Samples in the channel.
        len: usize,
        /// Samples in the time base.
        expected: usize,
    },

    #[error("{}channel {channel}, sample {index}: value {value} is not a finite number", wheel_prefix(.wheel))]
    /// A channel holds a value that is not a finite number.
    NonFinite {
        /// The wheel it concerns.
        wheel: Option<WheelId>,
        /// The channel (`Y`, `Q`, `time`, `distance`, `speed`).
        channel: &'static str,
        /// The sample (0-based).
        index: usize,
        /// The value found.
        value: f64,
    },

    #[error(
        "time base, sample {index}: t = {t} s does not increase on the previous sample (t = {prev} s)"
    )]
    /// The time base does not increase strictly.
    TimeNotIncreasing {
        /// The sample (0-based).
        index: usize,
        /// Time at the previous sample \[s\].
        prev: f64,
        /// Time at the sample \[s\].
        t: f64,
    },

    #[error(
        "distance channel, sample {index}: s = {s} m is below the previous sample's {prev} m (distance must not decrease)"
    )]
    /// The distance channel decreases.
    DistanceDecreasing {
        /// The sample (0-based).
        index: usize,
        /// Distance at the previous sample \[m\].
        prev: f64,
        /// Distance at the sample \[m\].
        s: f64,
    },

    #[error("speed channel, sample {index}: v = {v} m/s is negative (speed must be >= 0)")]
    /// The speed channel is negative.
    SpeedNegative {
        /// The sample (0-based).
        index: usize,
        /// The speed \[m/s\].
        v: f64,
    },

    #[error(
        "wheel {wheel}: static wheel load Q0 unknown; give --q0 or set q0 in the channel map (needed for {needed_for})"
    )]
    /// A wheel's static load Q0 is needed but not given.
    Q0Unknown {
        /// The wheel it concerns.
        wheel: WheelId,
        /// What needed it.
        needed_for: String,
    },

    #[error("wheel {wheel}: static wheel load Q0 = {q0} N must be a positive, finite number")]
    /// A wheel's static load Q0 is not a positive, finite number.
    Q0Invalid {
        /// The wheel it concerns.
        wheel: WheelId,
        /// The static load given \[N\].
        q0: f64,
    },

    #[error(
        "wheel {wheel}: flange angle unknown; criterion `{criterion}` sets its Y/Q limit by flange angle; give --flange-angle, set flange_angle in the channel map, or give an explicit Y/Q limit"
    )]
    /// A limit by flange angle, for a wheel whose flange angle is not given.
    FlangeAngleUnknown {
        /// The wheel it concerns.
        wheel: WheelId,
        /// The criterion's id.
        criterion: String,
    },

    #[error(
        "wheel {wheel}: flange angle {angle_deg:.2} deg is outside the table of criterion `{criterion}` (it starts at {min_deg} deg); give an explicit Y/Q limit"
    )]
    /// A wheel's flange angle lies below a limit table's first angle.
    FlangeAngleOutOfTable {
        /// The wheel it concerns.
        wheel: WheelId,
        /// The wheel's flange angle \[deg\].
        angle_deg: f64,
        /// The table's first angle \[deg\].
        min_deg: f64,
        /// The criterion's id.
        criterion: String,
    },

    #[error(
        "criterion `{criterion}` needs running distance, but the record has neither a distance nor a speed channel"
    )]
    /// A criterion needs running distance, the record has neither distance nor speed.
    NoPosition {
        /// The criterion's id.
        criterion: String,
    },

    #[error(
        "the record spans {record_length} {unit} of {domain}, shorter than one {window_length} {unit} window"
    )]
    /// The record is shorter than one window.
    RecordShorterThanWindow {
        /// `time` or `distance`.
        domain: &'static str,
        /// `s` or `m`.
        unit: &'static str,
        /// What the record spans \[s or m\].
        record_length: f64,
        /// The window's length \[s or m\].
        window_length: f64,
    },

    #[error(
        "time base, sample {index}: interval {dt} s differs from the mean interval {mean_dt} s by more than 1 %; filters need uniform sampling"
    )]
    /// A filter needs uniform sampling; an interval departs from the mean.
    NonUniformSampling {
        /// The sample (0-based).
        index: usize,
        /// The interval before the sample \[s\].
        dt: f64,
        /// The mean interval \[s\].
        mean_dt: f64,
    },

    #[error(
        "Butterworth low-pass, order {order}, cut-off {cutoff_hz} Hz at sampling rate {fs_hz} Hz: {reason}"
    )]
    /// A Butterworth low-pass cannot be designed as asked.
    FilterDesign {
        /// The filter's order.
        order: usize,
        /// The cut-off \[Hz\].
        cutoff_hz: f64,
        /// The sampling rate \[Hz\].
        fs_hz: f64,
        /// Why.
        reason: &'static str,
    },

    #[error(
        "zero-phase filtering needs more than {padlen} samples (3 x (order + 1)), the record has {samples}"
    )]
    /// The record is too short for the zero-phase filter's padding.
    TooShortForFilter {
        /// Samples in the record.
        samples: usize,
        /// Samples of odd extension at each end.
        padlen: usize,
    },

    #[error(
        "wheel {wheel}: unloaded (Q <= {q_eps} N) at every sample, so Y/Q is undefined throughout; check the wheel load channel and its sign"
    )]
    /// A wheel is unloaded at every sample.
    AlwaysUnloaded {
        /// The wheel it concerns.
        wheel: WheelId,
        /// The unloaded threshold \[N\].
        q_eps: f64,
    },

    #[error(
        "wheel {wheel}: criterion `{criterion}`: every window is less than half loaded, so the sliding mean is undefined throughout"
    )]
    /// Every window of a criterion is less than half loaded.
    NoDefinedWindow {
        /// The wheel it concerns.
        wheel: WheelId,
        /// The criterion's id.
        criterion: String,
    },

    #[error(
        "axle {axle}: criterion `{criterion}` needs both wheels, the record has only the {present} one"
    )]
    /// An axle criterion needs both wheels of an axle.
    AxleIncomplete {
        /// The axle's number.
        axle: u32,
        /// The criterion's id.
        criterion: String,
        /// The wheel the record has (`left` or `right`).
        present: &'static str,
    },

    #[error(
        "axle {axle}: both wheels unloaded or one unloaded at every sample, so the axle sum is undefined throughout"
    )]
    /// An axle sum is undefined at every sample.
    AxleSumUndefined {
        /// The axle's number.
        axle: u32,
    },

    #[error("axle {axle}: static wheel loads unknown for criterion `{criterion}`: {reason}")]
    /// The static wheel loads of K are unknown.
    StaticLoadsUnknown {
        /// The axle's number.
        axle: u32,
        /// The criterion's id.
        criterion: String,
        /// Why.
        reason: String,
    },

    #[error(
        "axle {axle}: static axle load unknown for criterion `{criterion}`; give the static wheel loads (q0 or static_load in the channel map, or --q0)"
    )]
    /// A criterion needs the static axle load, which is unknown.
    StaticAxleLoadUnknown {
        /// The axle's number.
        axle: u32,
        /// The criterion's id.
        criterion: String,
    },

    #[error(
        "criterion `{criterion}` needs the curve radius: the record has no `curvature` [1/m], `radius` or `curve_radius` [m] auxiliary channel{detail}; name one with --track-channel or give a section table with --sections"
    )]
    /// A zoned criterion needs the curve radius, which the record does not give.
    NoTrackGeometry {
        /// The criterion's id.
        criterion: String,
        /// What was found instead (may be empty).
        detail: String,
    },

    #[error(
        "criterion `{criterion}` needs the speed (a zone condition on v), but the record has neither a speed nor a distance channel"
    )]
    /// A zone condition on the speed, and the record has no speed or distance.
    NoSpeed {
        /// The criterion's id.
        criterion: String,
    },

    #[error("invalid input to {what}: {reason}")]
    /// A theoretical limit's input lies outside its domain.
    InvalidLimitInput {
        /// The formula.
        what: &'static str,
        /// Why.
        reason: String,
    },

    #[error("invalid evaluation settings: {0}")]
    /// The evaluation's settings cannot be used (the message says why).
    InvalidConfig(String),

    #[error("criteria set `{set}`: {message}")]
    /// A criteria set's TOML does not parse or does not fit the schema.
    Toml {
        /// The set's name, or its file until the name is known.
        set: String,
        /// What is wrong.
        message: String,
    },

    #[error("criteria set `{set}`, criterion `{criterion}`: {message}")]
    /// A criterion of a set cannot be evaluated as written.
    InvalidCriterion {
        /// The set's name, or its file until the name is known.
        set: String,
        /// The criterion's id.
        criterion: String,
        /// What is wrong.
        message: String,
    },

    #[error("criteria set `{set}`: {message}")]
    /// A criteria set is not usable as a whole.
    InvalidSet {
        /// The set's name, or its file until the name is known.
        set: String,
        /// What is wrong.
        message: String,
    },

    #[error("unknown criteria set `{name}`; built-in sets: {}", .known.join(", "))]
    /// No built-in criteria set has this name.
    UnknownSet {
        /// The name asked for.
        name: String,
        /// The built-in sets' names.
        known: Vec<String>,
    },
}

/// An error of [`crate::evaluate_sets`], with the set it arose in when it
/// belongs to one (a record-level error belongs to none).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}{error}", set.as_ref().map(|s| format!("criteria set `{s}`: ")).unwrap_or_default())]
pub struct SetsError {
    /// The set the error arose in; `None` for an error of the record.
    pub set: Option<String>,
    /// Part of the message already, so not a `source` (a report of the
    /// chain would print it twice).
    pub error: CriteriaError,
}

impl From<CriteriaError> for SetsError {
    fn from(error: CriteriaError) -> Self {
        Self { set: None, error }
    }
}

fn wheel_prefix(wheel: &Option<WheelId>) -> String {
    match wheel {
        Some(w) => format!("wheel {w}: "),
        None => String::new(),
    }
}
