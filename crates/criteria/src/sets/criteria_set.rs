//! Criteria sets as data: the schema (serde + TOML), the built-in sets
//! shipped with the crate (`sets/presets/*.toml`), and user sets.
//!
//! A set is metadata plus a list of criteria ([`Criterion`],
//! `criterion.rs`). Each criterion names a quantity, an optional processing
//! chain (a filter, a window), a statistic over the record, a limit rule, a
//! comparison, an optional duration rule on the runs above the limit, and
//! what unloaded samples mean for it. The other standards' presets extend
//! these: derived quantities, order statistics, test zones and sections
//! ([`ZoneDef`]), lower limits (`comparison = ">"`), minimum run lengths in
//! distance or time, Prud'homme and inverse-time limits; files written for
//! the first sets stay valid. A user set may `extends = "en14363"` a
//! built-in one and replace criteria or zones by id (`extends.rs`).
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
use crate::sets::criterion::{Confidence, Criterion};
use crate::sets::quantity::Labels;
use crate::sets::zones::ZoneDef;

/// A named set of criteria with its provenance.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CriteriaSet {
    /// The set's name (`rtri-dynamic`), as `--criteria` takes it.
    pub name: String,
    #[serde(default)]
    /// A title for outputs.
    pub title: Option<String>,
    #[serde(default)]
    /// The standard or paper it follows.
    pub standard: Option<String>,
    #[serde(default)]
    /// The edition of that source.
    pub edition: Option<String>,
    #[serde(default)]
    /// The clauses it implements.
    pub clause: Option<String>,
    /// How sure its values are (`docs/presets-sources.md` §0).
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
    /// Its criteria (`[[criterion]]`).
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
    /// (`extends.rs`).
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Self> {
        let toml_err = |e: toml::de::Error| CriteriaError::Toml {
            set: origin.to_string(),
            message: e.to_string().trim_end().to_string(),
        };
        let plain: toml::Table = toml::from_str(text).map_err(toml_err)?;
        let set: CriteriaSet = if plain.contains_key("extends") {
            let table = crate::sets::extends::resolve_extends(text, origin, Self::builtin_source)?;
            toml::Value::Table(table).try_into().map_err(toml_err)?
        } else {
            // From the text, so that errors keep their line numbers.
            toml::from_str(text).map_err(toml_err)?
        };
        set.validate()?;
        Ok(set)
    }

    /// The zone of this set named `name`.
    pub fn zone(&self, name: &str) -> Option<&ZoneDef> {
        self.zones.iter().find(|z| z.name == name)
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

impl Criterion {
    /// The criterion's confidence, falling back to its set's.
    pub fn confidence_in(&self, set: &CriteriaSet) -> Confidence {
        self.confidence.unwrap_or(set.confidence)
    }
}
