//! Test zones as data: named conditions on the curve radius `R` and the
//! speed `v` (EN 14363 zones 1-4 by radius, GB/T 5599 limits by radius and
//! by speed), written the way a test engineer reads them:
//!
//! ```toml
//! [[zone]]
//! name = "3"
//! description = "small radius curves"
//! condition = "400 m <= R < 600 m"
//! section_length = 100.0
//! ```
//!
//! A condition is one or more clauses joined by `and`; a clause bounds `R`
//! (metres) or `v` (`km/h` or `m/s`) from one or both sides, e.g.
//! `R >= 250 m`, `250 m <= R < 400 m`, `v <= 160 km/h`. Tangent track has
//! `R = inf`, so it satisfies every lower bound on `R` (EN's zone 1 is
//! "tangent and very large radius"). The zone boundaries of the standards
//! are partly unconfirmed (`docs/presets-sources.md` §2.3), which is
//! why they are data a user can override, not code.

use std::fmt;

/// The quantity a clause bounds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Variable {
    /// Curve radius \[m\], `inf` on tangent track.
    Radius,
    /// Forward speed \[m/s\].
    Speed,
}

/// One side of a bound: the value (SI) and whether it is included.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Edge {
    pub(crate) value: f64,
    pub(crate) inclusive: bool,
}

/// `lower (<|<=) variable (<|<=) upper`, either side optional.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Clause {
    pub(crate) variable: Variable,
    pub(crate) lower: Option<Edge>,
    pub(crate) upper: Option<Edge>,
}

impl Clause {
    pub(crate) fn holds(&self, x: f64) -> bool {
        let above = self
            .lower
            .is_none_or(|b| x > b.value || (b.inclusive && x == b.value));
        let below = self
            .upper
            .is_none_or(|b| x < b.value || (b.inclusive && x == b.value));
        above && below
    }

    /// `mask[i] &= self.holds(x[i])`, in a loop the compiler vectorises.
    pub(crate) fn apply(&self, x: &[f64], mask: &mut [bool]) {
        let edge = |e: Option<Edge>, inf: f64| e.map_or((inf, true), |e| (e.value, e.inclusive));
        let ((lo, lo_in), (hi, hi_in)) = (
            edge(self.lower, f64::NEG_INFINITY),
            edge(self.upper, f64::INFINITY),
        );
        for (m, &v) in mask.iter_mut().zip(x) {
            let above = (v > lo) | (lo_in & (v == lo));
            let below = (v < hi) | (hi_in & (v == hi));
            *m &= above & below;
        }
    }
}

/// A condition on (R, v): every clause holds. Kept with its text, which is
/// how it is written back and shown.
#[derive(Debug, Clone, PartialEq)]
pub struct Condition {
    /// The condition as written (`"400 m <= R < 600 m"`).
    pub text: String,
    pub(crate) clauses: Vec<Clause>,
}

impl Condition {
    /// Whether a sample or section with radius `r` \[m\] and speed `v`
    /// \[m/s\] satisfies the condition.
    pub fn holds(&self, r: f64, v: f64) -> bool {
        self.clauses.iter().all(|c| match c.variable {
            Variable::Radius => c.holds(r),
            Variable::Speed => c.holds(v),
        })
    }

    /// Whether a clause bounds `variable`.
    pub(crate) fn uses(&self, variable: Variable) -> bool {
        self.clauses.iter().any(|c| c.variable == variable)
    }

    /// Parses `text` (see the module docs).
    pub fn parse(text: &str) -> Result<Self, String> {
        let clauses = text
            .split(" and ")
            .map(|c| parse_clause(c.trim()).map_err(|e| format!("condition `{text}`: {e}")))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            text: text.trim().to_string(),
            clauses,
        })
    }
}

impl fmt::Display for Condition {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.text)
    }
}

impl TryFrom<String> for Condition {
    type Error = String;
    fn try_from(s: String) -> Result<Self, String> {
        Self::parse(&s)
    }
}

impl From<Condition> for String {
    fn from(c: Condition) -> String {
        c.text
    }
}

impl serde::Serialize for Condition {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.text)
    }
}

impl<'de> serde::Deserialize<'de> for Condition {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let text = String::deserialize(d)?;
        Condition::parse(&text).map_err(serde::de::Error::custom)
    }
}

#[derive(Debug, Clone, PartialEq)]
enum Token {
    Var(Variable),
    Value(f64),
    Op { less: bool, inclusive: bool },
}

fn tokens(clause: &str) -> Result<Vec<Token>, String> {
    let words: Vec<&str> = clause.split_whitespace().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < words.len() {
        let w = words[i];
        let tok = match w {
            "R" | "radius" => Token::Var(Variable::Radius),
            "v" | "speed" => Token::Var(Variable::Speed),
            "<" | "<=" | ">" | ">=" => Token::Op {
                less: w.starts_with('<'),
                inclusive: w.ends_with('='),
            },
            _ => {
                let value: f64 = if w == "inf" {
                    f64::INFINITY
                } else {
                    w.parse()
                        .map_err(|_| format!("`{w}` is neither R, v, a number nor <, <=, >, >="))?
                };
                let unit = words.get(i + 1).copied();
                let factor = match unit {
                    Some("m") => 1.0,
                    Some("km/h") => 1.0 / 3.6,
                    Some("m/s") => 1.0,
                    _ => {
                        return Err(format!(
                            "the value {w} needs its unit (m for R, km/h or m/s for v)"
                        ));
                    }
                };
                i += 1;
                Token::Value(value * factor)
            }
        };
        out.push(tok);
        i += 1;
    }
    Ok(out)
}

fn parse_clause(clause: &str) -> Result<Clause, String> {
    let t = tokens(clause)?;
    let var_at = t.iter().position(|x| matches!(x, Token::Var(_)));
    let Some(k) = var_at else {
        return Err(format!("`{clause}` names neither R nor v"));
    };
    let Token::Var(variable) = t[k] else {
        unreachable!()
    };
    let mut clause_out = Clause {
        variable,
        lower: None,
        upper: None,
    };
    // value op var (left side) and var op value (right side).
    let mut set = |less_means_upper: bool, op: &Token, value: &Token| -> Result<(), String> {
        let (Token::Op { less, inclusive }, Token::Value(v)) = (op, value) else {
            return Err(format!("`{clause}` is not of the form `a <= R < b`"));
        };
        let b = Some(Edge {
            value: *v,
            inclusive: *inclusive,
        });
        if *less == less_means_upper {
            clause_out.upper = b;
        } else {
            clause_out.lower = b;
        }
        Ok(())
    };
    match (k, t.len() - k - 1) {
        (0, 2) => set(true, &t[1], &t[2])?,
        (2, 0) => set(false, &t[1], &t[0])?,
        (2, 2) => {
            set(false, &t[1], &t[0])?;
            set(true, &t[3], &t[4])?;
        }
        _ => return Err(format!("`{clause}` is not of the form `a <= R < b`")),
    }
    if let (Some(lo), Some(hi)) = (clause_out.lower, clause_out.upper)
        && lo.value > hi.value
    {
        return Err(format!("`{clause}` holds for no value"));
    }
    Ok(clause_out)
}

/// One test zone of a criteria set (`[[zone]]`).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ZoneDef {
    /// The zone's name, referred to by criteria (`zones = ["2"]`).
    pub name: String,
    #[serde(default)]
    /// What the zone is, in words.
    pub description: Option<String>,
    /// Where a record lies in it.
    pub condition: Condition,
    /// Length of a test section \[m\]: each stretch of the record inside the
    /// zone is cut into `max(1, round(length / section_length))` sections
    /// of equal length. Without it each stretch is one section.
    #[serde(default)]
    pub section_length: Option<f64>,
    /// Stretches shorter than this \[m\] form no section (default: half the
    /// section length, or 0).
    #[serde(default)]
    pub min_section_length: Option<f64>,
}

impl ZoneDef {
    pub(crate) fn problem(&self) -> Option<String> {
        let bad = |v: Option<f64>| v.is_some_and(|x| !(x.is_finite() && x >= 0.0));
        if self.name.trim().is_empty() {
            Some("every zone needs a non-empty `name`".into())
        } else if bad(self.section_length) || self.section_length == Some(0.0) {
            Some(format!(
                "zone `{}`: section_length must be positive",
                self.name
            ))
        } else if bad(self.min_section_length) {
            Some(format!(
                "zone `{}`: min_section_length must be >= 0",
                self.name
            ))
        } else {
            None
        }
    }

    /// The shortest stretch that forms a section \[m\].
    pub(crate) fn min_length(&self) -> f64 {
        self.min_section_length
            .unwrap_or_else(|| self.section_length.map_or(0.0, |l| 0.5 * l))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conditions_parse_and_hold() {
        let c = Condition::parse("250 m <= R < 400 m").unwrap();
        assert!(c.holds(250.0, 0.0) && c.holds(399.9, 0.0));
        assert!(!c.holds(400.0, 0.0) && !c.holds(249.9, 0.0) && !c.holds(f64::INFINITY, 0.0));
        let c = Condition::parse("R >= 3000 m").unwrap();
        assert!(c.holds(f64::INFINITY, 0.0) && c.holds(3000.0, 0.0) && !c.holds(2999.0, 0.0));
        let c = Condition::parse("R > 400 m and v <= 160 km/h").unwrap();
        assert!(c.holds(401.0, 160.0 / 3.6) && !c.holds(400.0, 10.0));
        assert!(!c.holds(500.0, 160.1 / 3.6));
        assert!(c.uses(Variable::Speed) && c.uses(Variable::Radius));
        let c = Condition::parse("160 km/h < v").unwrap();
        assert!(c.holds(0.0, 50.0) && !c.holds(0.0, 160.0 / 3.6));
    }

    #[test]
    fn bad_conditions_say_why() {
        for (text, says) in [
            ("R >= 250", "needs its unit"),
            ("x >= 250 m", "neither R, v"),
            ("R >= 250 m >= 3 m", "not of the form"),
            ("400 m <= R < 250 m", "holds for no value"),
            ("250 m", "names neither R nor v"),
        ] {
            let e = Condition::parse(text).unwrap_err();
            assert!(e.contains(says), "{text}: {e}");
        }
    }
}
