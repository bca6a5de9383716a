//! The value of a windowed criterion from its window values: over the whole
//! record, or per test zone from the values of each of its sections (EN
//! 14363: the 99.85 % value of the 2 m means of each section, then the
//! maximum of sections or `mean + k s` over them).
//!
//! A window belongs to the section its centre lies in. Windows less than
//! half loaded have no value (`window.rs`); those that lost any length to
//! unloaded samples are counted, and under `on_unloaded = "exceeds"` they
//! fail the verdict of their zone (an unloaded sample is Y/Q = +inf).

use crate::sets::criterion::Criterion;

use crate::formulas::comparison::LimitSense;
use crate::formulas::statistic::{PercentileMethod, Statistic, ZoneStatistic};
use crate::formulas::window::{Domain, WindowMean, WindowValue};
use crate::sets::sections::{Section, ZoneSections};

/// A criterion's value over a zone (or the record).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ZoneValue {
    pub value: f64,
    /// Where it occurs: the extreme window's centre, or the governing
    /// section's start, in the window's domain.
    pub at: Option<f64>,
    /// Sections (1 for the whole record) with at least one defined window.
    pub sections: usize,
    /// Windows holding unloaded samples (partly or less than half loaded).
    pub unloaded: usize,
    /// The governing section, for the note.
    pub section: Option<Section>,
}

/// Whether unloaded samples took any of the window's length.
fn touched(w: &WindowMean) -> bool {
    match w.value {
        WindowValue::Defined {
            loaded_fraction, ..
        } => loaded_fraction < 1.0,
        WindowValue::Undefined { .. } => true,
    }
}

fn defined(w: &WindowMean) -> Option<f64> {
    match w.value {
        WindowValue::Defined { mean, .. } => Some(mean),
        WindowValue::Undefined { .. } => None,
    }
}

/// The statistic of the windows `values` over the record; `Err` says why
/// there is none.
fn over_windows(c: &Criterion, values: &[WindowMean]) -> Result<(f64, Option<f64>, usize), String> {
    let two_sided = c.quantity.two_sided();
    let unloaded = values.iter().filter(|w| touched(w)).count();
    let mut vals: Vec<f64> = values.iter().filter_map(defined).collect();
    let value = c
        .statistic
        .of(&mut vals, two_sided)
        .ok_or_else(|| "no window with a value".to_string())?;
    // An extreme has a place: the window that holds it.
    let at = match c.statistic {
        Statistic::Max | Statistic::Min => values
            .iter()
            .find(|w| defined(w).is_some_and(|v| v == value || (two_sided && v.abs() == value)))
            .map(|w| w.centre),
        _ => None,
    };
    Ok((value, at, unloaded))
}

/// How many sections of `zone` hold the centre of one of the windows
/// `values`. When none does (a band the record only touches between two
/// window centres, e.g. a 1 m stretch above 160 km/h with GB/T 5599's 2 m
/// values advanced by 2 m, `docs/presets-sources.md` §4.2, whose
/// bands have no minimum section length), the criterion has nothing to
/// judge in the zone: like a zone with no section, it is skipped there
/// (reported), not an error that stops every set's evaluation; so is the
/// one-dimensional method when fewer than two sections hold a window.
pub(crate) fn sections_with_windows(
    values: &[WindowMean],
    domain: Domain,
    zone: &ZoneSections,
) -> usize {
    zone.sections
        .iter()
        .filter(|sec| {
            let (a, b) = match domain {
                Domain::Distance => (sec.start_s, sec.end_s),
                Domain::Time => (sec.start_t, sec.end_t),
            };
            values.partition_point(|w| w.centre < a) < values.partition_point(|w| w.centre < b)
        })
        .count()
}

/// The two signed tails of a two-sided quantity's windows: the `p` and
/// `100 - p` % values (or the maximum and minimum); `None` for a one-sided
/// quantity or no defined window.
fn tails(c: &Criterion, values: &[WindowMean]) -> Option<(f64, f64)> {
    if !c.quantity.two_sided() {
        return None;
    }
    let mut vals: Vec<f64> = values.iter().filter_map(defined).collect();
    if vals.is_empty() {
        return None;
    }
    Some(match c.statistic {
        Statistic::Median => {
            let m = crate::formulas::statistic::percentile(
                &mut vals,
                50.0,
                PercentileMethod::HyndmanFan7,
            );
            (m, m)
        }
        Statistic::Percentile { p, method } => (
            crate::formulas::statistic::percentile(&mut vals, p, method),
            crate::formulas::statistic::percentile(&mut vals, 100.0 - p, method),
        ),
        _ => (
            vals.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            vals.iter().copied().fold(f64::INFINITY, f64::min),
        ),
    })
}

/// The criterion's value over `zone` (every window when `None`).
pub(crate) fn zone_value(
    c: &Criterion,
    values: &[WindowMean],
    domain: Domain,
    zone: Option<&ZoneSections>,
) -> Result<ZoneValue, String> {
    let Some(zone) = zone else {
        let (value, at, unloaded) = over_windows(c, values)?;
        return Ok(ZoneValue {
            value,
            at,
            sections: 1,
            unloaded,
            section: None,
        });
    };
    let lower = c.sense == LimitSense::Lower;
    let centre_of = |w: &WindowMean| w.centre;
    let mut section_values = Vec::new();
    let mut unloaded = 0;
    let mut pooled = Vec::new();
    let mut section_tails = Vec::new();
    for sec in &zone.sections {
        let (a, b) = match domain {
            Domain::Distance => (sec.start_s, sec.end_s),
            Domain::Time => (sec.start_t, sec.end_t),
        };
        let lo = values.partition_point(|w| centre_of(w) < a);
        let hi = values.partition_point(|w| centre_of(w) < b);
        let inside = &values[lo..hi];
        if c.zone_statistic == ZoneStatistic::Pooled {
            pooled.extend_from_slice(inside);
            continue;
        }
        if let Some(t) = tails(c, inside) {
            section_tails.push(t);
        }
        match over_windows(c, inside) {
            Ok((v, _, u)) => {
                unloaded += u;
                section_values.push((v, sec));
            }
            Err(_) => unloaded += inside.iter().filter(|w| touched(w)).count(),
        }
    }
    if c.zone_statistic == ZoneStatistic::Pooled {
        let (value, at, unloaded) = over_windows(c, &pooled)?;
        return Ok(ZoneValue {
            value,
            at,
            sections: zone.sections.len(),
            unloaded,
            section: None,
        });
    }
    let vals: Vec<f64> = section_values.iter().map(|(v, _)| *v).collect();
    let value = match c.zone_statistic {
        // A signed quantity (sum Y) has two tails; `mean + k s` is taken for
        // each over its own section values (the 99.85 % values, and the
        // 0.15 % values with `mean - k s`), and the larger magnitude is the
        // zone's value (spec §2.3, §9.5). Over the sections' magnitudes it
        // would mix a section pushed left with one pushed right.
        ZoneStatistic::MeanPlusKSigma(_) if c.quantity.two_sided() => {
            let (ups, lows): (Vec<f64>, Vec<f64>) = section_tails.iter().copied().unzip();
            let up = c.zone_statistic.of(&ups, false)?;
            let low = c.zone_statistic.of(&lows, true)?;
            up.abs().max(low.abs())
        }
        _ => c.zone_statistic.of(&vals, lower)?,
    };
    let section = section_values
        .iter()
        .find(|(v, _)| *v == value)
        .map(|(_, s)| (*s).clone());
    Ok(ZoneValue {
        value,
        at: section.as_ref().map(|s| match domain {
            Domain::Distance => s.start_s,
            Domain::Time => s.start_t,
        }),
        sections: vals.len(),
        unloaded,
        section,
    })
}
