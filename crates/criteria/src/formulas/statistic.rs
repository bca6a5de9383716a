//! Statistics of a processed quantity: over the record (maximum, minimum),
//! over the values of one test section (percentile, median), and over the
//! sections of one test zone (EN 14363's maximum of sections or the
//! one-dimensional `mean + k s`).
//!
//! # Percentiles
//! The percentile algorithm of EN 14363 was not found
//! (`docs/presets-sources.md` §2.3, tag [X]), so the method is
//! named in every set and every output:
//!
//! * `hyndman-fan-7` (the default; R's type 7, NumPy's `linear`): with the
//!   `n` values sorted, `h = (n - 1) p / 100`, and the value
//!   `x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h])` (0-based).
//!   Hyndman & Fan, "Sample quantiles in statistical packages", The American
//!   Statistician 50(4), 1996, definition 7.
//! * `nearest-rank`: the value of rank `ceil(p n / 100)` (1-based, at least
//!   1), which is always one of the values (Hyndman & Fan definition 1 for
//!   p > 0).
//!
//! Both are exact: the order statistics are found by selection
//! (`select_nth_unstable_by`, O(n)), not by sorting or by a sketch.

use serde::de::Error as _;

/// How percentiles are taken (see the module docs).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, Default, serde::Serialize, serde::Deserialize,
)]
pub enum PercentileMethod {
    #[default]
    #[serde(rename = "hyndman-fan-7", alias = "linear")]
    /// Hyndman & Fan definition 7 (linear between order statistics).
    HyndmanFan7,
    #[serde(rename = "nearest-rank")]
    /// The value of rank `ceil(p n / 100)`.
    NearestRank,
}

impl PercentileMethod {
    /// The name used in criteria sets and outputs.
    pub fn name(self) -> &'static str {
        match self {
            PercentileMethod::HyndmanFan7 => "hyndman-fan-7",
            PercentileMethod::NearestRank => "nearest-rank",
        }
    }
}

/// The statistic of the (processed) quantity: over the record, or, with
/// zones, over each test section.
///
/// In TOML: `statistic = "max"` (the default), `"min"`, `"median"`, or
/// `statistic = { percentile = 99.85, method = "hyndman-fan-7" }`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Statistic {
    /// The maximum (over loaded samples, or over defined windows).
    #[default]
    Max,
    /// The minimum (for quantities with a lower limit).
    Min,
    /// The 50 % value, Hyndman-Fan 7 (the mean of the two middle values of
    /// an even count).
    Median,
    /// The `p` % value by `method`.
    Percentile {
        /// The percentage, 0 to 100.
        p: f64,
        /// How the value between order statistics is taken.
        method: PercentileMethod,
    },
}

impl Statistic {
    /// A short label for outputs, e.g. "p99.85 (hyndman-fan-7)".
    pub fn label(&self) -> String {
        match self {
            Statistic::Max => "max".into(),
            Statistic::Min => "min".into(),
            Statistic::Median => "median (hyndman-fan-7)".into(),
            Statistic::Percentile { p, method } => format!("p{p} ({})", method.name()),
        }
    }

    /// Whether the statistic needs all values (not a running extreme).
    pub(crate) fn is_order_statistic(&self) -> bool {
        matches!(self, Statistic::Median | Statistic::Percentile { .. })
    }

    pub(crate) fn problem(&self) -> Option<String> {
        match self {
            Statistic::Percentile { p, .. } if !(p.is_finite() && (0.0..=100.0).contains(p)) => {
                Some(format!("percentile {p} must lie in 0..=100"))
            }
            _ => None,
        }
    }

    /// The statistic of `values` (reordered in place); `None` when empty.
    /// For a two-sided quantity the value is the larger magnitude of the
    /// two tails: `max |x|`, or the larger of `|P_p|` and `|P_(100-p)|`.
    pub fn of(&self, values: &mut [f64], two_sided: bool) -> Option<f64> {
        if values.is_empty() {
            return None;
        }
        let fold = |init: f64, pick: fn(f64, f64) -> f64| values.iter().copied().fold(init, pick);
        Some(match *self {
            Statistic::Max if two_sided => fold(0.0, |a, x| a.max(x.abs())),
            Statistic::Max => fold(f64::NEG_INFINITY, f64::max),
            Statistic::Min => fold(f64::INFINITY, f64::min),
            Statistic::Median => percentile(values, 50.0, PercentileMethod::HyndmanFan7),
            Statistic::Percentile { p, method } => {
                let upper = percentile(values, p, method);
                if two_sided {
                    upper.abs().max(percentile(values, 100.0 - p, method).abs())
                } else {
                    upper
                }
            }
        })
    }
}

/// The `p` % value of `values` (non-empty, reordered in place) by `method`.
pub fn percentile(values: &mut [f64], p: f64, method: PercentileMethod) -> f64 {
    let n = values.len();
    let kth = |v: &mut [f64], k: usize| *v.select_nth_unstable_by(k, f64::total_cmp).1;
    match method {
        PercentileMethod::NearestRank => {
            let rank = ((p / 100.0) * n as f64).ceil().max(1.0) as usize;
            kth(values, rank.min(n) - 1)
        }
        PercentileMethod::HyndmanFan7 => {
            let h = (n - 1) as f64 * p / 100.0;
            let lo = (h.floor() as usize).min(n - 1);
            let x_lo = kth(values, lo);
            if lo + 1 >= n {
                return x_lo;
            }
            // After selecting `lo`, the next order statistic is the smallest
            // of the values above it.
            let x_hi = values[lo + 1..]
                .iter()
                .copied()
                .fold(f64::INFINITY, f64::min);
            x_lo + (h - lo as f64) * (x_hi - x_lo)
        }
    }
}

/// How the section values of one test zone become the zone's value.
///
/// In TOML: `zone_statistic = "max_of_sections"` (the default),
/// `zone_statistic = { mean_plus_k_sigma = 3.0 }` or `"pooled"`.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum ZoneStatistic {
    /// The largest section value (the smallest for a lower limit), without
    /// extrapolation (`docs/presets-sources.md` §2.3, [I]).
    #[default]
    MaxOfSections,
    /// EN 14363's one-dimensional statistical method: `x + k s` over the
    /// section values (`x - k s` for a lower limit), `s` the sample standard
    /// deviation (n - 1); needs at least two sections. k = 3.0 for safety and
    /// track loading is the commonly quoted value (§2.3, [U]).
    MeanPlusKSigma(f64),
    /// Every window of the zone together, one statistic per zone (no
    /// sections), e.g. the 99.85 % value of all 2 m values in a radius band.
    Pooled,
}

impl ZoneStatistic {
    /// A short label for outputs.
    pub fn label(&self) -> String {
        match self {
            ZoneStatistic::MaxOfSections => "maximum of sections".into(),
            ZoneStatistic::MeanPlusKSigma(k) => format!("one-dimensional mean + {k} s"),
            ZoneStatistic::Pooled => "pooled over the zone".into(),
        }
    }

    /// The zone value from its section values; `Err` names why there is
    /// none. `lower` flips the direction (minimum, `mean - k s`).
    pub fn of(&self, sections: &[f64], lower: bool) -> Result<f64, String> {
        let n = sections.len();
        if n == 0 {
            return Err("no section".into());
        }
        match *self {
            ZoneStatistic::Pooled => Err("a pooled zone has no section values".into()),
            ZoneStatistic::MaxOfSections if lower => {
                Ok(sections.iter().copied().fold(f64::INFINITY, f64::min))
            }
            ZoneStatistic::MaxOfSections => {
                Ok(sections.iter().copied().fold(f64::NEG_INFINITY, f64::max))
            }
            ZoneStatistic::MeanPlusKSigma(_) if n < 2 => Err(format!(
                "{n} section: the one-dimensional method needs at least 2"
            )),
            ZoneStatistic::MeanPlusKSigma(k) => {
                let mean = sections.iter().sum::<f64>() / n as f64;
                let var = sections.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
                let ks = k * var.sqrt();
                Ok(if lower { mean - ks } else { mean + ks })
            }
        }
    }
}

// Statistic in TOML: a name or a table.
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(untagged)]
enum StatisticToml {
    Name(String),
    Percentile {
        percentile: f64,
        #[serde(default)]
        method: PercentileMethod,
    },
}

impl serde::Serialize for Statistic {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let t = match *self {
            Statistic::Max => StatisticToml::Name("max".into()),
            Statistic::Min => StatisticToml::Name("min".into()),
            Statistic::Median => StatisticToml::Name("median".into()),
            Statistic::Percentile { p, method } => StatisticToml::Percentile {
                percentile: p,
                method,
            },
        };
        t.serialize(s)
    }
}

impl<'de> serde::Deserialize<'de> for Statistic {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        match StatisticToml::deserialize(d)? {
            StatisticToml::Name(n) => match n.as_str() {
                "max" => Ok(Statistic::Max),
                "min" => Ok(Statistic::Min),
                "median" => Ok(Statistic::Median),
                other => Err(D::Error::custom(format!(
                    "unknown statistic `{other}`: expected \"max\", \"min\", \"median\" or {{ percentile = P, method = \"hyndman-fan-7\" | \"nearest-rank\" }}"
                ))),
            },
            StatisticToml::Percentile { percentile, method } => Ok(Statistic::Percentile {
                p: percentile,
                method,
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentiles_by_hand() {
        // 1..=10: type 7 at p: h = 9 p / 100; 99.85 -> h = 8.9865, so
        // 9 + 0.9865 * (10 - 9) = 9.9865. Nearest rank: ceil(9.985) = 10.
        let mut v: Vec<f64> = (1..=10).rev().map(f64::from).collect();
        let hf = PercentileMethod::HyndmanFan7;
        assert!((percentile(&mut v, 99.85, hf) - 9.9865).abs() < 1e-12);
        assert_eq!(
            percentile(&mut v, 99.85, PercentileMethod::NearestRank),
            10.0
        );
        assert_eq!(percentile(&mut v, 50.0, hf), 5.5);
        assert_eq!(percentile(&mut v, 0.0, hf), 1.0);
        assert_eq!(percentile(&mut v, 100.0, hf), 10.0);
        assert_eq!(percentile(&mut v, 0.15, PercentileMethod::NearestRank), 1.0);
        assert_eq!(percentile(&mut [4.0], 37.0, hf), 4.0);
        // Two-sided: -7 dominates 3 at both 0.15 / 99.85 %.
        let mut w = vec![-7.0, 1.0, 3.0];
        let s = Statistic::Percentile {
            p: 100.0,
            method: hf,
        };
        assert_eq!(s.of(&mut w, true), Some(7.0));
        assert_eq!(Statistic::Max.of(&mut w, true), Some(7.0));
        assert_eq!(Statistic::Max.of(&mut [], false), None);
    }

    #[test]
    fn zone_statistics_by_hand() {
        let s = [1.0, 2.0, 3.0];
        assert_eq!(ZoneStatistic::MaxOfSections.of(&s, false), Ok(3.0));
        assert_eq!(ZoneStatistic::MaxOfSections.of(&s, true), Ok(1.0));
        // mean 2, s = 1: 2 + 3 * 1.
        assert_eq!(ZoneStatistic::MeanPlusKSigma(3.0).of(&s, false), Ok(5.0));
        assert_eq!(ZoneStatistic::MeanPlusKSigma(3.0).of(&s, true), Ok(-1.0));
        assert!(
            ZoneStatistic::MeanPlusKSigma(3.0)
                .of(&[1.0], false)
                .is_err()
        );
    }
}
