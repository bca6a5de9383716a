//! Criteria sets in TOML: the written form of a [`Criterion`] (its
//! comparison carries the limit's sense: `"<="`, `"<"`, `">="`, `">"`), and
//! user sets that extend a built-in one.
//!
//! # Extending a built-in set
//! ```toml
//! extends = "en14363"
//! name = "en14363-freight"
//! confidence = "U"
//! [[criterion]]                 # replaces the criterion with this id
//! id = "sum_y_2m"
//! quantity = "track_shift_force"
//! ...
//! limit = { prudhomme = { alpha = 0.85 } }
//! ```
//! Top-level keys of the file replace the base set's; each `[[criterion]]`
//! replaces the base criterion of the same `id` or is appended; each
//! `[[zone]]` replaces the base zone of the same `name` or is appended.

use crate::sets::criteria_set::{
    Comparison, Confidence, Criterion, DurationRule, LimitSense, Quantity, UnloadedPolicy,
};
use crate::error::{CriteriaError, Result};
use crate::formulas::filter::FilterSpec;
use crate::sets::limit_rule::LimitRule;
use crate::formulas::statistic::{Statistic, ZoneStatistic};
use crate::formulas::window::WindowSpec;

/// A comparison as written, with the limit's sense.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub(crate) enum Relation {
    #[serde(rename = "<=")]
    AtMost,
    #[serde(rename = "<")]
    Below,
    #[serde(rename = ">=")]
    AtLeast,
    #[serde(rename = ">")]
    Above,
}

impl Relation {
    fn split(self) -> (Comparison, LimitSense) {
        match self {
            Relation::AtMost => (Comparison::AtMost, LimitSense::Upper),
            Relation::Below => (Comparison::Below, LimitSense::Upper),
            Relation::AtLeast => (Comparison::AtMost, LimitSense::Lower),
            Relation::Above => (Comparison::Below, LimitSense::Lower),
        }
    }

    fn join(c: Comparison, s: LimitSense) -> Self {
        match (c, s) {
            (Comparison::AtMost, LimitSense::Upper) => Relation::AtMost,
            (Comparison::Below, LimitSense::Upper) => Relation::Below,
            (Comparison::AtMost, LimitSense::Lower) => Relation::AtLeast,
            (Comparison::Below, LimitSense::Lower) => Relation::Above,
        }
    }
}

fn is_default<T: Default + PartialEq>(v: &T) -> bool {
    *v == T::default()
}

/// The TOML form of a [`Criterion`].
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct CriterionToml {
    id: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    description: Option<String>,
    quantity: Quantity,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    filter: Option<FilterSpec>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    window: Option<WindowSpec>,
    #[serde(default, skip_serializing_if = "is_default")]
    statistic: Statistic,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    zones: Vec<String>,
    #[serde(default, skip_serializing_if = "is_default")]
    zone_statistic: ZoneStatistic,
    limit: LimitRule,
    comparison: Relation,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    duration: Option<DurationRule>,
    #[serde(default)]
    on_unloaded: UnloadedPolicy,
    #[serde(default, skip_serializing_if = "is_default")]
    optional: bool,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    confidence: Option<Confidence>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    clause: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    unconfirmed: Option<String>,
}

impl From<CriterionToml> for Criterion {
    fn from(t: CriterionToml) -> Self {
        let (comparison, sense) = t.comparison.split();
        Criterion {
            id: t.id,
            description: t.description,
            quantity: t.quantity,
            filter: t.filter,
            window: t.window,
            statistic: t.statistic,
            limit: t.limit,
            comparison,
            sense,
            duration: t.duration,
            on_unloaded: t.on_unloaded,
            optional: t.optional,
            zones: t.zones,
            zone_statistic: t.zone_statistic,
            confidence: t.confidence,
            clause: t.clause,
            unconfirmed: t.unconfirmed,
        }
    }
}

impl From<Criterion> for CriterionToml {
    fn from(c: Criterion) -> Self {
        CriterionToml {
            comparison: Relation::join(c.comparison, c.sense),
            id: c.id,
            description: c.description,
            quantity: c.quantity,
            filter: c.filter,
            window: c.window,
            statistic: c.statistic,
            zones: c.zones,
            zone_statistic: c.zone_statistic,
            limit: c.limit,
            duration: c.duration,
            on_unloaded: c.on_unloaded,
            optional: c.optional,
            confidence: c.confidence,
            clause: c.clause,
            unconfirmed: c.unconfirmed,
        }
    }
}

/// The TOML table of a set, with `extends = "NAME"` resolved against
/// `base` (a lookup of built-in sets' text).
pub(crate) fn resolve_extends(
    text: &str,
    origin: &str,
    base: impl Fn(&str) -> Result<&'static str>,
) -> Result<toml::Table> {
    let parse = |t: &str, o: &str| -> Result<toml::Table> {
        toml::from_str(t).map_err(|e| CriteriaError::Toml {
            set: o.to_string(),
            message: e.to_string().trim_end().to_string(),
        })
    };
    let mut table = parse(text, origin)?;
    let Some(parent) = table.remove("extends") else {
        return Ok(table);
    };
    let Some(name) = parent.as_str() else {
        return Err(CriteriaError::InvalidSet {
            set: origin.to_string(),
            message: "`extends` must name a built-in set".into(),
        });
    };
    let mut merged = parse(base(name)?, name)?;
    for (key, value) in table {
        match (key.as_str(), value) {
            ("criterion", toml::Value::Array(items)) => {
                merge_by(&mut merged, "criterion", "id", items)
            }
            ("zone", toml::Value::Array(items)) => merge_by(&mut merged, "zone", "name", items),
            (_, value) => {
                merged.insert(key, value);
            }
        }
    }
    Ok(merged)
}

/// Replaces the entries of `merged[array]` whose `key` matches one of
/// `items`, appends the others.
fn merge_by(merged: &mut toml::Table, array: &str, key: &str, items: Vec<toml::Value>) {
    let list = merged
        .entry(array)
        .or_insert_with(|| toml::Value::Array(Vec::new()));
    let Some(list) = list.as_array_mut() else {
        return;
    };
    for item in items {
        let id = item.get(key).cloned();
        match list
            .iter_mut()
            .find(|x| id.is_some() && x.get(key) == id.as_ref())
        {
            Some(slot) => *slot = item,
            None => list.push(item),
        }
    }
}
