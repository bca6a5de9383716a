//! Criteria sets as data: the schema of a set and of a criterion, their
//! TOML form and its checks, limit rules, quantities, test zones and the
//! record's sections in them, and the built-in presets (`presets/*.toml`).
//!
//! * `criteria_set.rs`: a set, its built-in presets, loading and checking;
//! * `criterion.rs`: one criterion (quantity, processing, limit, rule);
//! * `criterion_toml.rs`: a criterion as written in TOML;
//! * `extends.rs`: user sets that extend a built-in one;
//! * `check.rs`: what serde cannot check in a criterion;
//! * `limit_rule.rs`: the limit as written, and its value per subject;
//! * `quantity.rs`: what a criterion measures, and its labels;
//! * `zones.rs`, `sections.rs`: test zones, and where a record lies in them.

pub(crate) mod check;
pub(crate) mod criteria_set;
pub(crate) mod criterion;
pub(crate) mod criterion_toml;
pub(crate) mod extends;
pub(crate) mod limit_rule;
pub(crate) mod quantity;
pub(crate) mod sections;
pub(crate) mod zones;
