//! What an evaluation returns: plain structs carrying everything
//! `summary.json`, `events.csv` and the derived series need. Undefined values
//! are `None` (or an explicit state), never NaN.

use crate::sets::criterion::Confidence;

use crate::sets::quantity::{Labels, Quantity};

use crate::formulas::comparison::{Comparison, LimitSense};
use crate::formulas::duration::{Run, RunSummary};
use crate::formulas::filter::{FilterSpec, Sos};
use crate::formulas::indices::{Ratio, UnloadedThreshold};
use crate::formulas::position::PositionSource;
use crate::formulas::rise::RiseStatistics;
use crate::formulas::unbalance::StaticLoadSource;
use crate::formulas::window::{WindowMean, WindowSpec, WindowSummary};
use crate::record::{Side, WheelId};
use crate::sets::sections::ZoneSections;
use crate::vehicle::Bogie;

/// The rise of one wheel whose record carries a rise channel
/// (`formulas/rise.rs` defines the statistics).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct WheelRise {
    /// The wheel.
    pub wheel: WheelId,
    /// The record's channel the rise came from (`Z1L`).
    pub channel: String,
    /// Its statistics (\[m\], \[s\], \[m/s\]).
    #[serde(flatten)]
    pub statistics: RiseStatistics,
}

/// A maximum at one sample.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SamplePeak {
    /// The value at the sample (in the quantity's unit).
    pub value: f64,
    /// The sample (0-based).
    pub index: usize,
    /// Time \[s\].
    pub t: f64,
    /// Running distance \[m\], when known.
    pub s: Option<f64>,
}

/// The runs of one wheel over one Y/Q limit, with the criteria that use it.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct WheelRuns {
    /// The ids of the criteria whose limit this is.
    pub criteria: Vec<String>,
    #[serde(flatten)]
    /// The runs (times in \[s\], distances in \[m\]).
    pub summary: RunSummary,
}

/// The derived series of one wheel (only when asked for).
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize)]
pub struct WheelSeries {
    /// Y/Q per sample, unloaded as an explicit state.
    pub yq: Vec<Ratio>,
    /// dQ/Q0 per sample, when Q0 is known.
    pub dq_q0: Option<Vec<f64>>,
    /// One sliding-mean series per entry of [`WheelResult::windows`].
    pub windows: Vec<Vec<WindowMean>>,
}

/// The indices of one wheel over the whole record.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct WheelResult {
    /// The wheel.
    pub id: WheelId,
    /// Static wheel load Q0 \[N\], when known.
    pub q0: Option<f64>,
    /// Unloaded threshold actually used \[N\].
    pub q_eps: f64,
    /// Maximum Y/Q over loaded samples; `None` only if no sample is loaded.
    pub yq_max: Option<SamplePeak>,
    /// Maximum dQ/Q0 (all samples); `None` when Q0 is unknown.
    pub dq_q0_max: Option<SamplePeak>,
    /// Samples with the wheel unloaded (`Q <= q_eps`).
    pub unloaded_samples: usize,
    /// Time with the wheel unloaded \[s\] (interpolated crossings of q_eps).
    pub unloaded_s: f64,
    /// One summary per distinct window of the criteria (in
    /// [`ConfigUsed::windows`] order restricted to this chain).
    pub windows: Vec<WindowSummary>,
    /// Runs per Y/Q limit. The first entry is the set's `t0`: the first
    /// criterion with a duration rule, else the first instantaneous one.
    pub runs: Vec<WheelRuns>,
    /// The per-sample series, when asked for ([`crate::EvalConfig::series`]).
    pub series: Option<WheelSeries>,
    /// The values of each window (same order as `windows`) whose criteria
    /// judge them by zones or order statistics; `None` for the others.
    #[serde(skip)]
    pub window_values: Vec<Option<Vec<WindowMean>>>,
}

impl WheelResult {
    /// Maximum of the first distance-domain sliding mean, if any.
    pub fn yq_smv_max(&self) -> Option<f64> {
        self.windows
            .iter()
            .find(|w| w.spec.domain == crate::formulas::window::Domain::Distance)
            .or(self.windows.first())
            .and_then(|w| w.max.map(|m| m.mean))
    }

    /// `t0` \[s\] of the set (see [`WheelResult::runs`]).
    pub fn t0_s(&self) -> Option<f64> {
        self.runs.first().map(|r| r.summary.t0_s)
    }
}

/// Static wheel loads of an axle and where they came from.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[serde(tag = "source", rename_all = "snake_case")]
pub enum StaticLoadOrigin {
    /// The wheels' given Q0.
    Given,
    /// Measured static wheel loads given with the record
    /// ([`crate::EvalConfig::measured_static_loads`]).
    Measured,
    /// Mean wheel loads over the caller's stretch `from_s..=to_s` \[s\].
    Stretch {
        /// Start of the stretch \[s\].
        from_s: f64,
        /// End of the stretch \[s\].
        to_s: f64,
    },
    /// Mean wheel loads over the longest standstill found in the record \[s\].
    Stationary {
        /// Start of the standstill \[s\].
        from_s: f64,
        /// End of the standstill \[s\].
        to_s: f64,
    },
}

/// Static wheel load unbalance K of an axle.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Unbalance {
    /// K = max(QL0, QR0) / min(QL0, QR0), at least 1.
    pub k: f64,
    /// Static load of the left wheel \[N\].
    pub ql0: f64,
    /// Static load of the right wheel \[N\].
    pub qr0: f64,
    /// Where the static loads came from.
    pub origin: StaticLoadOrigin,
}

/// The indices of one axle over the whole record.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct AxleResult {
    /// The axle's number.
    pub axle: u32,
    /// Maximum of |Y/Q|_L + |Y/Q|_R where both wheels are loaded; `None`
    /// when the axle lacks a wheel or is never fully loaded.
    pub sum_abs_yq_max: Option<SamplePeak>,
    /// Samples / time \[s\] with either wheel unloaded (left out of the max).
    pub either_unloaded_samples: usize,
    /// Time \[s\] with either wheel unloaded (interpolated).
    pub either_unloaded_s: f64,
    /// K, when the static loads are known.
    pub k: Option<Unbalance>,
    /// The axle sum per sample (`None` where either wheel is unloaded).
    pub series: Option<Vec<Option<f64>>>,
}

/// A filter as applied: the spec, the sampling rate, the sections.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FilterUsed {
    /// The filter as the criteria set writes it.
    pub spec: FilterSpec,
    /// The record's sampling rate \[Hz\].
    pub fs_hz: f64,
    /// The second-order sections designed for that rate.
    pub sos: Sos,
    /// Samples of odd extension at each end.
    pub padlen: usize,
    /// Always "zero-phase forward-backward, applied to Y and Q before the ratio".
    pub applied: &'static str,
}

/// What a derived channel belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SignalSubject {
    /// A wheel (dQ/Q0, vertical load ratio).
    Wheel(WheelId),
    /// An axle by number (track shift force, net axle L/V).
    Axle(u32),
    /// One side of one bogie.
    TruckSide {
        /// The bogie's number.
        bogie: u32,
        /// The side.
        side: Side,
    },
}

impl std::fmt::Display for SignalSubject {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SignalSubject::Wheel(w) => write!(f, "{w}"),
            SignalSubject::Axle(a) => write!(f, "axle {a}"),
            SignalSubject::TruckSide { bogie, side } => {
                write!(f, "bogie {bogie} {}", side.word())
            }
        }
    }
}

/// The runs of a derived channel beyond one limit.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SignalRuns {
    /// The ids of the criteria whose limit this is.
    pub criteria: Vec<String>,
    /// Whether the limit is a maximum or a minimum.
    pub sense: LimitSense,
    /// How the value is compared with the limit.
    pub comparison: Comparison,
    #[serde(flatten)]
    /// The runs beyond the limit (times in \[s\], distances in \[m\]; a run's peak is its value furthest beyond).
    pub summary: RunSummary,
}

/// A derived channel over the whole record.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SignalResult {
    /// The derived quantity.
    pub quantity: Quantity,
    /// The wheel, axle or bogie side it is computed for.
    pub subject: SignalSubject,
    /// The wheels it is computed from (the leading one first).
    pub wheels: Vec<WheelId>,
    /// The static axle load \[N\] that normalises it, when it has one.
    pub p0: Option<f64>,
    /// The largest defined value (in the quantity's unit).
    pub max: Option<SamplePeak>,
    /// The smallest defined value.
    pub min: Option<SamplePeak>,
    /// Samples and time \[s\] with the denominator unloaded (truck-side L/V).
    pub unloaded_samples: usize,
    /// Time \[s\] with the denominator unloaded (interpolated).
    pub unloaded_s: f64,
    /// The runs beyond each distinct limit of its criteria.
    pub runs: Vec<SignalRuns>,
    /// The sliding windows of its criteria.
    pub windows: Vec<WindowSummary>,
    /// The values of each window, for the section statistics.
    #[serde(skip)]
    pub window_values: Vec<Vec<WindowMean>>,
}

/// The indices of all wheels and axles under one processing chain (one
/// filter setting). `chains[0]` of an [`Evaluation`] is the primary one.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ChainResult {
    /// The filter of the chain; `None`: the raw signals.
    pub filter: Option<FilterUsed>,
    /// Every wheel, in record order.
    pub wheels: Vec<WheelResult>,
    /// Every axle, by number.
    pub axles: Vec<AxleResult>,
    /// The derived channels of the chain's criteria (track shift force,
    /// truck-side L/V, ...), each over the whole record.
    pub signals: Vec<SignalResult>,
}

/// The settings the evaluation actually used.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ConfigUsed {
    /// When a wheel counted as unloaded.
    pub unloaded: UnloadedThreshold,
    /// The user's explicit Y/Q limit replacing flange-angle tables.
    pub yq_limit_override: Option<f64>,
    /// Where the running distance came from.
    pub position: PositionSource,
    /// Every window of the criteria, each once.
    pub windows: Vec<WindowSpec>,
    /// Where the static loads of K came from.
    pub static_loads: StaticLoadSource,
}

/// Which wheel or axle a verdict is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Subject {
    /// A wheel (or, with a bogie, the leading wheel of a truck side).
    Wheel(WheelId),
    /// An axle by number.
    Axle(u32),
}

/// One criterion judged for one wheel or axle.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Verdict {
    /// The criteria set (`preset` in summary.json).
    pub preset: String,
    /// The criterion's id.
    pub criterion: String,
    /// The wheel or axle judged.
    pub subject: Subject,
    /// What the criterion measures.
    pub quantity: Quantity,
    /// The judged value: the statistic, or the longest run for a duration rule.
    pub value: f64,
    /// The limit, in the unit of `value`.
    pub limit: f64,
    /// How `value` is compared with `limit`.
    pub comparison: Comparison,
    /// Whether the criterion holds (unloaded samples counted as its policy says).
    pub pass: bool,
    /// Unit of value and limit ("" for ratios, "s" or "m" for runs).
    pub unit: &'static str,
    /// For a duration rule: the Y/Q limit that defines the runs.
    pub threshold: Option<f64>,
    /// Where the value occurs (time \[s\], distance \[m\]) when it has a place.
    pub at_t: Option<f64>,
    /// Running distance \[m\] where the value occurs, when it has one.
    pub at_s: Option<f64>,
    /// Why a value within its limit still fails (unloaded samples), etc.
    pub note: Option<String>,
    /// Whether `limit` is a maximum or a minimum ([`Verdict::relation`]).
    pub sense: LimitSense,
    /// The test zone the verdict is about (`None`: the whole record).
    pub zone: Option<String>,
    /// How the value was obtained ("LP 20 Hz, 2 m mean / 0.5 m steps,
    /// p99.85 (hyndman-fan-7), maximum of sections").
    pub statistic: String,
    /// How sure the criterion's values are (the criterion's tag, else its set's).
    pub confidence: Confidence,
    /// For a truck-side quantity: the bogie (the subject is the leading
    /// wheel of that side).
    pub bogie: Option<u32>,
}

impl Verdict {
    /// The relation the value must bear to the limit: `<=`, `<`, `>=`, `>`.
    pub fn relation(&self) -> &'static str {
        self.sense.symbol(self.comparison)
    }

    /// What the verdict is about: "1L", "axle 2", "bogie 1 left".
    pub fn place(&self) -> String {
        match (self.subject, self.bogie) {
            (Subject::Wheel(w), Some(b)) => format!("bogie {b} {}", w.side.word()),
            (Subject::Wheel(w), None) => w.to_string(),
            (Subject::Axle(a), _) => format!("axle {a}"),
        }
    }
}

/// A criterion not judged: an input it needs is missing (an optional
/// input, the static wheel loads of K, the track geometry of a zone), or
/// its value is undefined for one wheel or axle (a wheel unloaded
/// throughout under a rule that does not count unloaded time). Never a
/// PASS or a FAIL.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Skipped {
    /// The criteria set.
    pub preset: String,
    /// The criterion's id.
    pub criterion: String,
    /// Why it was not judged.
    pub reason: String,
    /// The wheel, axle or bogie side it was not judged for ("1L",
    /// "axle 2"); `None`: not judged for any.
    pub subject: Option<String>,
}

/// Provenance of the criteria set.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SetInfo {
    /// The set's name (`rtri-dynamic`).
    pub name: String,
    /// Its title.
    pub title: Option<String>,
    /// The standard or paper it follows.
    pub standard: Option<String>,
    /// The edition of that source.
    pub edition: Option<String>,
    /// The clauses it implements.
    pub clause: Option<String>,
    /// How sure its values are.
    pub confidence: Confidence,
    /// The lettering of the standard (Y/Q, Q/P, L/V).
    pub labels: Labels,
    /// What about the set is not confirmed.
    pub unconfirmed: Option<String>,
}

/// Everything one evaluation of a record against a criteria set produced.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Evaluation {
    /// The criteria set.
    pub set: SetInfo,
    /// Samples in the record.
    pub samples: usize,
    /// Duration covered by the record \[s\].
    pub duration_s: f64,
    /// The settings actually used.
    pub config: ConfigUsed,
    /// One per distinct filter setting; `chains[0]` is the primary one (the
    /// first criterion's). Empty for a set of static criteria only.
    pub chains: Vec<ChainResult>,
    /// K per axle, when known (also copied into each chain's axles).
    pub unbalance: Vec<(u32, Unbalance)>,
    /// Every criterion judged for every wheel, axle, bogie side and zone.
    pub verdicts: Vec<Verdict>,
    /// The criteria not judged, with why.
    pub skipped: Vec<Skipped>,
    /// The sections of every test zone the set's criteria use.
    pub zones: Vec<ZoneSections>,
    /// The bogie layout the truck-side quantities used.
    pub bogies: Vec<Bogie>,
}

/// One exceedance event (a row of events.csv).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Event<'a> {
    /// The wheel.
    pub wheel: WheelId,
    /// The Y/Q limit the run exceeds.
    pub limit: f64,
    /// The criteria using that limit.
    pub criteria: &'a [String],
    /// The chain's filter, if any.
    pub filter: Option<&'a FilterUsed>,
    /// The run (times in \[s\], distances in \[m\]).
    pub run: &'a Run,
}

impl Evaluation {
    /// Wheels of the primary chain.
    pub fn wheels(&self) -> &[WheelResult] {
        self.chains.first().map_or(&[], |c| &c.wheels)
    }

    /// Axles of the primary chain.
    pub fn axles(&self) -> &[AxleResult] {
        self.chains.first().map_or(&[], |c| &c.axles)
    }

    /// Whether every verdict passes (and there is at least one). Criteria
    /// not judged ([`Evaluation::skipped`]) are neither: see
    /// [`Evaluation::fails`].
    pub fn passes(&self) -> bool {
        !self.verdicts.is_empty() && self.verdicts.iter().all(|v| v.pass)
    }

    /// Whether a judged verdict fails.
    pub fn fails(&self) -> bool {
        self.verdicts.iter().any(|v| !v.pass)
    }

    /// Every exceedance event of every chain, wheel and limit, in order.
    pub fn events(&self) -> Vec<Event<'_>> {
        let mut out = Vec::new();
        for chain in &self.chains {
            for w in &chain.wheels {
                for r in &w.runs {
                    out.extend(r.summary.runs.iter().map(|run| Event {
                        wheel: w.id,
                        limit: r.summary.limit,
                        criteria: &r.criteria,
                        filter: chain.filter.as_ref(),
                        run,
                    }));
                }
            }
        }
        out
    }
}
