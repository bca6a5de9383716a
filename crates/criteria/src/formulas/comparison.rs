//! How a value is compared with its limit: the relation a criterion writes
//! (`"<="`, `"<"`, `">="`, `">"`) as a comparison and a sense. A runs' rule,
//! a derived quantity's margin and a verdict all use the same two.

/// How a value is compared with its limit; the criterion passes when it holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Comparison {
    #[serde(rename = "<=")]
    /// `<=`: the value may reach the limit.
    AtMost,
    #[serde(rename = "<")]
    /// `<`: the value must stay short of it.
    Below,
}

impl Comparison {
    /// Whether `value` holds against `limit` (as a maximum).
    pub fn holds(self, value: f64, limit: f64) -> bool {
        match self {
            Comparison::AtMost => value <= limit,
            Comparison::Below => value < limit,
        }
    }

    /// `<=` or `<`.
    pub fn symbol(self) -> &'static str {
        match self {
            Comparison::AtMost => "<=",
            Comparison::Below => "<",
        }
    }
}

/// Whether the limit is a maximum (the default) or a minimum of the
/// quantity; written through the comparison (`"<="`, `"<"` or `">="`, `">"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum LimitSense {
    #[default]
    /// A maximum: the value must stay at or below it.
    Upper,
    /// A minimum: the value must stay at or above it (`>=`, `>`).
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
