//! One criterion of a set: what it measures, how it processes and reduces
//! the quantity, its limit and comparison, an optional rule on the runs
//! beyond the limit, and what unloaded samples mean for it; with the
//! confidence tags of the presets' sources.

use crate::formulas::comparison::{Comparison, LimitSense};
use crate::formulas::filter::FilterSpec;
use crate::formulas::statistic::{Statistic, ZoneStatistic};
use crate::formulas::window::{Domain, Reducer, WindowSpec};
use crate::sets::limit_rule::LimitRule;
use crate::sets::quantity::Quantity;

/// How sure the values of a set are (`docs/presets-sources.md` §0).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Confidence {
    /// Confirmed in the source cited.
    #[serde(alias = "confirmed")]
    C,
    /// Secondary source; the standard's text was not seen.
    #[serde(alias = "secondary")]
    S,
    /// Unconfirmed: commonly quoted, check before relying on it.
    #[serde(alias = "unconfirmed")]
    U,
    /// Inference or implementation advice.
    #[serde(alias = "inference")]
    I,
    /// From the founding paper (Ishida & Matsuo 1999).
    #[serde(alias = "paper")]
    B,
}

impl Confidence {
    /// The tag's letter, as printed beside values (`0.8 [U]`).
    pub fn letter(self) -> &'static str {
        match self {
            Confidence::C => "C",
            Confidence::S => "S",
            Confidence::U => "U",
            Confidence::I => "I",
            Confidence::B => "B",
        }
    }

    /// Whether the value is confirmed in a source (the standard's text or
    /// the founding paper); the others are marked in every output.
    pub fn is_confirmed(self) -> bool {
        matches!(self, Confidence::C | Confidence::B)
    }

    /// What the tag means, in words.
    pub fn meaning(self) -> &'static str {
        match self {
            Confidence::C => "confirmed in the source cited",
            Confidence::S => "secondary source, standard not seen",
            Confidence::U => "unconfirmed, check before relying on it",
            Confidence::I => "inference or implementation advice",
            Confidence::B => "from the founding paper (Ishida & Matsuo 1999)",
        }
    }
}

/// A rule on the runs above the limit (`duration.rs`). With one, a
/// criterion's verdict is on the runs, and its limit only defines them.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum DurationRule {
    /// The longest run (`t0` in time) must satisfy `comparison max`
    /// (paper section 4.2.2: safe while `t0 <= 15 ms`).
    LongestRun {
        #[serde(default = "time_domain")]
        /// Runs measured in time (the default) or in distance.
        domain: Domain,
        /// \[s\] in time, \[m\] in distance.
        max: f64,
        /// How the longest run is compared with `max`.
        comparison: Comparison,
    },
    /// The limit counts as exceeded only where the quantity stays beyond it
    /// continuously for at least `length` (\[s\] in time, \[m\] in
    /// distance): the criterion fails when a run lasts that long. FRA's "for
    /// the time duration required to travel five feet" (49 CFR 238 App. C
    /// (a)) is `domain = "distance", length = 1.524`; AAR's 50 ms is
    /// `domain = "time", length = 0.05`. A run is continuous exceedance, not
    /// a moving average (`docs/presets-sources.md` §3.1).
    MinRunLength {
        /// Runs measured in time or in distance.
        domain: Domain,
        /// The shortest run that fails \[s or m\].
        length: f64,
    },
}

impl DurationRule {
    /// Whether runs are measured in time or distance.
    pub fn domain(&self) -> Domain {
        match *self {
            DurationRule::LongestRun { domain, .. } | DurationRule::MinRunLength { domain, .. } => {
                domain
            }
        }
    }

    /// The longest run that passes, and how it is compared.
    pub fn bound(&self) -> (f64, Comparison) {
        match *self {
            DurationRule::LongestRun {
                max, comparison, ..
            } => (max, comparison),
            DurationRule::MinRunLength { length, .. } => (length, Comparison::Below),
        }
    }

    pub(crate) fn problem(&self) -> Option<String> {
        let (v, _) = self.bound();
        (!(v.is_finite() && v >= 0.0))
            .then(|| format!("duration limit {v} must be finite and >= 0"))
    }
}

fn time_domain() -> Domain {
    Domain::Time
}

/// What unloaded samples (Q <= q_eps) mean for a criterion's verdict.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum UnloadedPolicy {
    /// They count as exceeding the limit (paper section 4.2.2 (3)): any
    /// unloaded sample, or any window less than half loaded, fails.
    #[default]
    Exceeds,
    /// They are left out (reported, but not judged).
    Ignore,
}

/// One criterion of a set.
///
/// Read and written in the TOML form of `criterion_toml.rs`, where the
/// comparison carries the limit's sense.
#[derive(Debug, Clone, PartialEq)]
pub struct Criterion {
    /// Unique within its set (e.g. `yq_t0`).
    pub id: String,
    /// What it checks, in words.
    pub description: Option<String>,
    /// What it measures.
    pub quantity: Quantity,
    /// A low-pass on Y and Q before the quantity, if any.
    pub filter: Option<FilterSpec>,
    /// A sliding window over the quantity, if any.
    pub window: Option<WindowSpec>,
    /// Over the record, or with `zones` over each test section.
    pub statistic: Statistic,
    /// Its limit as written.
    pub limit: LimitRule,
    /// How the value is compared with the limit.
    pub comparison: Comparison,
    /// Whether `limit` is a maximum or a minimum (`comparison = ">"`).
    pub sense: LimitSense,
    /// A rule on the runs beyond the limit, if any.
    pub duration: Option<DurationRule>,
    /// What unloaded samples mean for its verdict.
    pub on_unloaded: UnloadedPolicy,
    /// When true, missing inputs skip the criterion (reported as skipped)
    /// instead of being an error.
    pub optional: bool,
    /// The set's test zones the criterion is judged in, one verdict per
    /// zone; empty: the whole record.
    pub zones: Vec<String>,
    /// How a zone's section values become its value.
    pub zone_statistic: ZoneStatistic,
    /// How sure this criterion's values are; the set's tag when absent.
    pub confidence: Option<Confidence>,
    /// The clause of the standard, when known.
    pub clause: Option<String>,
    /// What about the criterion is not confirmed (shown by `derail presets`).
    pub unconfirmed: Option<String>,
}

impl Criterion {
    /// The zones it is judged in: its `zones`, or those of a by-zone limit.
    pub(crate) fn zone_names(&self) -> Vec<&str> {
        if let LimitRule::ByZone(table) = &self.limit
            && self.zones.is_empty()
        {
            return table.iter().map(|z| z.zone.as_str()).collect();
        }
        self.zones.iter().map(String::as_str).collect()
    }

    /// Whether it is judged on the values of its windows (zones, order
    /// statistics, minima) rather than on a running maximum.
    pub(crate) fn needs_window_values(&self) -> bool {
        self.window.is_some()
            && (!self.zone_names().is_empty()
                || self.statistic != Statistic::Max
                || self.sense == LimitSense::Lower)
    }

    /// A plain label of the processing and statistic, for outputs.
    pub fn statistic_label(&self) -> String {
        let mut parts = Vec::new();
        if let Some(FilterSpec::Butterworth { order, cutoff_hz }) = self.filter {
            parts.push(format!(
                "LP {cutoff_hz} Hz (Butterworth {order}, zero-phase)"
            ));
        }
        if let Some(w) = self.window {
            let reducer = match w.reducer {
                Reducer::Mean => "mean",
                Reducer::Rms => "rms",
            };
            parts.push(format!(
                "{} {} {reducer} / {} {} steps",
                w.length,
                w.domain.unit(),
                w.step,
                w.domain.unit()
            ));
        }
        match self.duration {
            Some(DurationRule::LongestRun { domain, .. }) => {
                parts.push(format!("longest run ({})", domain.name()))
            }
            Some(DurationRule::MinRunLength { domain, length }) => parts.push(format!(
                "continuous exceedance of {length} {}",
                domain.unit()
            )),
            None if matches!(self.limit, LimitRule::InverseTime { .. }) => {
                parts.push("peak of each run against the inverse-time curve".into())
            }
            None => parts.push(self.statistic.label()),
        }
        if !self.zone_names().is_empty() {
            parts.push(match self.zone_statistic {
                ZoneStatistic::MaxOfSections if self.sense == LimitSense::Lower => {
                    "minimum of sections".into()
                }
                z => z.label(),
            });
        }
        parts.join(", ")
    }
}
