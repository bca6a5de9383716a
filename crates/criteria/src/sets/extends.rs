//! Criteria sets that extend a built-in one (`extends = "NAME"`).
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

use crate::error::{CriteriaError, Result};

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
