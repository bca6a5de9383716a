//! The written form of a [`Criterion`] in a criteria set's TOML: its
//! comparison carries the limit's sense (`"<="`, `"<"`, `">="`, `">"`), and
//! keys at their defaults are left out when a set is written back.

use crate::formulas::comparison::{Comparison, LimitSense};
use crate::formulas::filter::FilterSpec;
use crate::formulas::statistic::{Statistic, ZoneStatistic};
use crate::formulas::window::WindowSpec;
use crate::sets::criterion::{Confidence, Criterion, DurationRule, UnloadedPolicy};
use crate::sets::limit_rule::LimitRule;
use crate::sets::quantity::Quantity;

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

impl serde::Serialize for Criterion {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        CriterionToml::from(self.clone()).serialize(s)
    }
}

impl<'de> serde::Deserialize<'de> for Criterion {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        CriterionToml::deserialize(d).map(Criterion::from)
    }
}
