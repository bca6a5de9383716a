//! Criteria sets as data: the schema (serde + TOML), the built-in sets
//! shipped with the crate (`src/presets/*.toml`), and user sets.
//!
//! A set is metadata plus a list of criteria. Each criterion names a
//! [`Quantity`], an optional processing chain (a [`FilterSpec`], a
//! [`WindowSpec`]), a [`Statistic`] over the record, a [`LimitRule`], a
//! [`Comparison`], an optional [`DurationRule`] on the runs above the limit,
//! and what unloaded samples mean for it ([`UnloadedPolicy`]). The other
//! standards' presets extend these: derived quantities ([`Quantity`]),
//! order statistics ([`Statistic`]), test zones and sections ([`ZoneDef`],
//! [`ZoneStatistic`]), lower limits (`comparison = ">"`), minimum run lengths
//! in distance or time, Prud'homme and inverse-time limits; files written
//! for the first sets stay valid. A user set may `extends = "en14363"` a
//! built-in one and replace criteria or zones by id (`set_toml.rs`).
//!
//! ```toml
//! name = "rtri-dynamic"
//! confidence = "B"
//! [[criterion]]
//! id = "yq_t0"
//! quantity = "yq"
//! limit = { by_flange_angle = [{ from_deg = 60, value = 0.8 }, { from_deg = 70, value = 1.0 }] }
//! comparison = "<="
//! duration = { kind = "longest_run", max = 0.015, comparison = "<=" }
//! ```

use std::collections::HashSet;

use crate::error::{CriteriaError, Result};
use crate::formulas::filter::FilterSpec;
use crate::sets::limit_rule::LimitRule;
pub use crate::sets::quantity::{Labels, Quantity, Scope};
pub use crate::formulas::statistic::{PercentileMethod, Statistic, ZoneStatistic};
use crate::formulas::window::{Domain, WindowSpec};
use crate::sets::zones::ZoneDef;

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

/// How a value is compared with its limit; the criterion passes when it holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Comparison {
    #[serde(rename = "<=")]
    AtMost,
    #[serde(rename = "<")]
    Below,
}

impl Comparison {
    pub fn holds(self, value: f64, limit: f64) -> bool {
        match self {
            Comparison::AtMost => value <= limit,
            Comparison::Below => value < limit,
        }
    }

    pub fn symbol(self) -> &'static str {
        match self {
            Comparison::AtMost => "<=",
            Comparison::Below => "<",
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
        domain: Domain,
        /// \[s\] in time, \[m\] in distance.
        max: f64,
        comparison: Comparison,
    },
    /// The limit counts as exceeded only where the quantity stays beyond it
    /// continuously for at least `length` (\[s\] in time, \[m\] in
    /// distance): the criterion fails when a run lasts that long. FRA's "for
    /// the time duration required to travel five feet" (49 CFR 238 App. C
    /// (a)) is `domain = "distance", length = 1.524`; AAR's 50 ms is
    /// `domain = "time", length = 0.05`. A run is continuous exceedance, not
    /// a moving average (`docs/presets-sources.md` §3.1).
    MinRunLength { domain: Domain, length: f64 },
}

impl DurationRule {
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

/// Whether the limit is a maximum (the default) or a minimum of the
/// quantity; written through the comparison (`"<="`, `"<"` or `">="`, `">"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum LimitSense {
    #[default]
    Upper,
    Lower,
}

impl LimitSense {
    /// Whether `value` passes against `limit` under `comparison`.
    pub fn holds(self, comparison: Comparison, value: f64, limit: f64) -> bool {
        match self {
            LimitSense::Upper => comparison.holds(value, limit),
            LimitSense::Lower => comparison.holds(limit, value),
        }
    }

    /// The relation as written: `<=`, `<`, `>=`, `>`.
    pub fn symbol(self, comparison: Comparison) -> &'static str {
        match (self, comparison) {
            (LimitSense::Upper, c) => c.symbol(),
            (LimitSense::Lower, Comparison::AtMost) => ">=",
            (LimitSense::Lower, Comparison::Below) => ">",
        }
    }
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
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(
    from = "crate::sets::criterion_toml::CriterionToml",
    into = "crate::sets::criterion_toml::CriterionToml"
)]
pub struct Criterion {
    /// Unique within its set (e.g. `yq_t0`).
    pub id: String,
    pub description: Option<String>,
    pub quantity: Quantity,
    pub filter: Option<FilterSpec>,
    pub window: Option<WindowSpec>,
    /// Over the record, or with `zones` over each test section.
    pub statistic: Statistic,
    pub limit: LimitRule,
    pub comparison: Comparison,
    /// Whether `limit` is a maximum or a minimum (`comparison = ">"`).
    pub sense: LimitSense,
    pub duration: Option<DurationRule>,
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
    /// The criterion's confidence, falling back to its set's.
    pub fn confidence_in(&self, set: &CriteriaSet) -> Confidence {
        self.confidence.unwrap_or(set.confidence)
    }

    /// The zones it is judged in: its `zones`, or those of a by-zone limit.
    pub fn zone_names(&self) -> Vec<&str> {
        if let LimitRule::ByZone(table) = &self.limit
            && self.zones.is_empty()
        {
            return table.iter().map(|z| z.zone.as_str()).collect();
        }
        self.zones.iter().map(String::as_str).collect()
    }

    /// Whether it is judged on the values of its windows (zones, order
    /// statistics, minima) rather than on a running maximum.
    pub fn needs_window_values(&self) -> bool {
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
                crate::formulas::window::Reducer::Mean => "mean",
                crate::formulas::window::Reducer::Rms => "rms",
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

/// A named set of criteria with its provenance.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CriteriaSet {
    pub name: String,
    #[serde(default)]
    pub title: Option<String>,
    #[serde(default)]
    pub standard: Option<String>,
    #[serde(default)]
    pub edition: Option<String>,
    #[serde(default)]
    pub clause: Option<String>,
    pub confidence: Confidence,
    /// The lettering of the standard (Y/Q, Q/P or L/V) for outputs.
    #[serde(default)]
    pub labels: Labels,
    /// What about the set is not confirmed, in plain words.
    #[serde(default)]
    pub unconfirmed: Option<String>,
    /// Test zones (`[[zone]]`), referred to by the criteria's `zones`.
    #[serde(default, rename = "zone", skip_serializing_if = "Vec::is_empty")]
    pub zones: Vec<ZoneDef>,
    #[serde(rename = "criterion")]
    pub criteria: Vec<Criterion>,
}

const BUILTIN: &[(&str, &str)] = &[
    ("rtri-dynamic", include_str!("presets/rtri-dynamic.toml")),
    (
        "rtri-quasistatic",
        include_str!("presets/rtri-quasistatic.toml"),
    ),
    ("rtri-turnout", include_str!("presets/rtri-turnout.toml")),
    (
        "rtri-unbalance",
        include_str!("presets/rtri-unbalance.toml"),
    ),
    ("en14363", include_str!("presets/en14363.toml")),
    ("fra-tier2", include_str!("presets/fra-tier2.toml")),
    ("aar-chapter11", include_str!("presets/aar-chapter11.toml")),
    ("gbt5599", include_str!("presets/gbt5599.toml")),
    (
        "jnr-inverse-time",
        include_str!("presets/jnr-inverse-time.toml"),
    ),
];

/// Names of the built-in sets.
pub fn builtin_names() -> Vec<&'static str> {
    BUILTIN.iter().map(|(n, _)| *n).collect()
}

impl CriteriaSet {
    /// A built-in set by name, parsed from the TOML shipped in the crate.
    pub fn builtin(name: &str) -> Result<Self> {
        Self::from_toml_str(Self::builtin_source(name)?, name)
    }

    /// The TOML text of a built-in set, as shipped (`derail presets show`).
    pub fn builtin_source(name: &str) -> Result<&'static str> {
        BUILTIN
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, text)| *text)
            .ok_or_else(|| CriteriaError::UnknownSet {
                name: name.to_string(),
                known: builtin_names().into_iter().map(String::from).collect(),
            })
    }

    /// A set from TOML text; `origin` (a file name) names it in errors until
    /// its `name` is known. `extends = "NAME"` starts from a built-in set
    /// (`set_toml.rs`).
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Self> {
        let toml_err = |e: toml::de::Error| CriteriaError::Toml {
            set: origin.to_string(),
            message: e.to_string().trim_end().to_string(),
        };
        let plain: toml::Table = toml::from_str(text).map_err(toml_err)?;
        let set: CriteriaSet = if plain.contains_key("extends") {
            let table = crate::sets::criterion_toml::resolve_extends(text, origin, Self::builtin_source)?;
            toml::Value::Table(table).try_into().map_err(toml_err)?
        } else {
            // From the text, so that errors keep their line numbers.
            toml::from_str(text).map_err(toml_err)?
        };
        set.validate()?;
        Ok(set)
    }

    /// The set as TOML (the written form of every value, defaults included).
    pub fn to_toml(&self) -> String {
        toml::to_string(self).unwrap_or_else(|e| format!("# cannot write the set: {e}\n"))
    }

    /// The zone of this set named `name`.
    pub fn zone(&self, name: &str) -> Option<&ZoneDef> {
        self.zones.iter().find(|z| z.name == name)
    }

    /// The weakest confidence among the set and its criteria.
    pub fn weakest_confidence(&self) -> Confidence {
        let rank = |c: Confidence| match c {
            Confidence::C | Confidence::B => 0,
            Confidence::S => 1,
            Confidence::I => 2,
            Confidence::U => 3,
        };
        self.criteria
            .iter()
            .map(|c| c.confidence_in(self))
            .chain([self.confidence])
            .max_by_key(|c| rank(*c))
            .unwrap_or(self.confidence)
    }

    /// Checks what serde cannot: unique ids, usable limits, windows and
    /// filters, zones, and which processing each quantity accepts.
    pub fn validate(&self) -> Result<()> {
        let set_err = |message: String| CriteriaError::InvalidSet {
            set: self.name.clone(),
            message,
        };
        if self.name.trim().is_empty() {
            return Err(set_err("the set needs a non-empty `name`".into()));
        }
        if self.criteria.is_empty() {
            return Err(set_err("the set has no [[criterion]]".into()));
        }
        let mut zones = HashSet::new();
        for z in &self.zones {
            if let Some(p) = z.problem() {
                return Err(set_err(p));
            }
            if !zones.insert(z.name.as_str()) {
                return Err(set_err(format!("zone `{}` appears twice", z.name)));
            }
        }
        let mut seen = HashSet::new();
        for c in &self.criteria {
            if c.id.trim().is_empty() {
                return Err(set_err("every criterion needs a non-empty `id`".into()));
            }
            if !seen.insert(c.id.as_str()) {
                return Err(set_err(format!("criterion id `{}` appears twice", c.id)));
            }
            let problem = crate::sets::check::criterion_problem(c).or_else(|| {
                c.zone_names()
                    .into_iter()
                    .find(|z| !zones.contains(z))
                    .map(|z| format!("zone `{z}` is not in the set's [[zone]] table"))
            });
            if let Some(message) = problem {
                return Err(CriteriaError::InvalidCriterion {
                    set: self.name.clone(),
                    criterion: c.id.clone(),
                    message,
                });
            }
        }
        Ok(())
    }
}
