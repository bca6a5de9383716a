//! Warnings (not errors) about inputs that are most likely a mistake
//! (issue #11 §4): a column that looks like a wheel force but is used by no
//! channel, a static wheel load Q0 a factor of 30 or more off the mean
//! measured wheel load (N against kN), and a time axis that makes the
//! running speed impossible for a railway vehicle (ms against s, mm against
//! m, km/h against m/s), a record too short for a criterion's window or
//! duration limit, samples too far apart to resolve a duration limit
//! (1 Hz data for a 15 ms rule), and a default rise column (`Z1L`) that was
//! not read for want of a unit. Each is printed on stderr and listed in
//! summary.json's `warnings`; the evaluation itself is unchanged.

use crate::numbers::readable;
use derail_criteria::{CriteriaSet, Domain, Position, Record};
use derail_io::LoadedRecord;
use derail_io::names::looks_like_force_channel;
use std::path::Path;

/// Q0 and the mean wheel load further apart than this factor are warned
/// about: a wheel's mean load stays within a factor 2-3 of Q0 even under
/// strong unbalance, and a unit mistake is a factor 1000.
const LOAD_FACTOR: f64 = 30.0;
/// Faster than any railway vehicle has run (the record is 160 m/s): a mean
/// speed above it means the time or distance has the wrong unit.
const MAX_SPEED_M_S: f64 = 170.0;

/// Every warning about `loaded`, read from the file `record`, in a fixed
/// order.
pub fn record_warnings(record: &Path, loaded: &LoadedRecord) -> Vec<String> {
    let mut out = unused_force_columns(record, loaded);
    out.extend(unread_rise_columns(record, loaded));
    out.extend(load_factor(loaded));
    out.extend(speed(loaded));
    out
}

fn unused_force_columns(record: &Path, loaded: &LoadedRecord) -> Vec<String> {
    let file = record.display();
    unread_columns(record, loaded)
        .into_iter()
        .filter(|c| looks_like_force_channel(c))
        .map(|c| {
            format!(
                "{file}: column \"{c}\" looks like a wheel force but is not used: the default \
                 names are Y<axle><L|R>, Q<axle><L|R>, X<axle><L|R> with axles from 1 (Y1L); \
                 rename it or map it with --channels"
            )
        })
        .collect()
}

/// The file's columns named like a track channel (`curvature`, `radius`,
/// `curve_radius`) that are not in the record: read without a unit, they
/// are left out (`derail_criteria::EvalConfig::unread_track_columns`).
pub fn unread_track_columns(record: &Path, loaded: &LoadedRecord) -> Vec<String> {
    unread_columns(record, loaded)
        .into_iter()
        .filter(|c| ["curvature", "radius", "curve_radius"].contains(&c.as_str()))
        .collect()
}

/// The file's columns (trimmed) that feed no channel; none when the format
/// has no column table (MDF4, TDMS, MAT).
fn unread_columns(record: &Path, loaded: &LoadedRecord) -> Vec<String> {
    let Ok(columns) = derail_io::table_reader::table_columns(record) else {
        return Vec::new();
    };
    let read = |c: &str| loaded.provenance.channels.iter().any(|r| r.column == c);
    columns
        .iter()
        .map(|c| c.trim())
        .filter(|c| !read(c))
        .map(str::to_string)
        .collect()
}

/// A default rise column (`Z1L`) of a wheel of the record that was not
/// read: the file gave no unit for it (CSV; Parquet without derail's
/// metadata), and a rise in mm is not guessed to be one in m.
fn unread_rise_columns(record: &Path, loaded: &LoadedRecord) -> Vec<String> {
    let file = record.display();
    let unread = unread_columns(record, loaded);
    loaded
        .record
        .wheels
        .iter()
        .map(|w| (w.id, derail_criteria::rise_channel(w.id)))
        .filter(|(_, z)| unread.contains(z) && loaded.record.aux(z).is_none())
        .map(|(id, z)| {
            format!(
                "{file}: column \"{z}\" is the rise of wheel {id} by its name, but the file gives \
                 no unit for it: it is not read (no rise is reported); give its unit in a \
                 channel map, rise = {{ column = \"{z}\", unit = \"mm\" }} in wheel {id}'s table \
                 (docs/channel-map.md)"
            )
        })
        .collect()
}

fn load_factor(loaded: &LoadedRecord) -> Vec<String> {
    let file = loaded.provenance.file.display();
    let mut out = Vec::new();
    for w in &loaded.record.wheels {
        let Some(q0) = w.q0.filter(|q| *q > 0.0) else {
            continue;
        };
        let mean = w.q.iter().sum::<f64>() / w.q.len().max(1) as f64;
        if mean.is_nan() || mean <= 0.0 {
            continue;
        }
        let ratio = mean / q0;
        if !(1.0 / LOAD_FACTOR..=LOAD_FACTOR).contains(&ratio) {
            out.push(format!(
                "{file}: wheel {}: the mean wheel load {} N is {} times Q0 = {} N: \
                 is one of them in kN (a unit mistake in --q0, the channel map or the file)?",
                w.id,
                readable(mean.round()),
                significant(ratio),
                readable(q0)
            ));
        }
    }
    out
}

fn speed(loaded: &LoadedRecord) -> Option<String> {
    let file = loaded.provenance.file.display();
    let r = &loaded.record;
    let duration = r.duration();
    match &r.position {
        Position::Distance(s) if duration > 0.0 => {
            let covered = s.last()? - s.first()?;
            let v = covered / duration;
            (v > MAX_SPEED_M_S).then(|| {
                format!(
                    "{file}: the record covers {} m in {} s, a mean speed of {} m/s ({} km/h), \
                     faster than any railway vehicle: is the time in ms or the distance in mm?",
                    readable(covered),
                    readable(duration),
                    readable(v.round()),
                    readable((v * 3.6).round())
                )
            })
        }
        Position::Speed(v) => {
            let max = v.iter().copied().fold(0.0, f64::max);
            (max > MAX_SPEED_M_S).then(|| {
                format!(
                    "{file}: the speed reaches {} m/s ({} km/h), faster than any railway \
                     vehicle: is the speed in km/h but read as m/s (give its unit in the channel map)?",
                    readable(max),
                    readable((max * 3.6).round())
                )
            })
        }
        _ => None,
    }
}

/// Three significant digits (`992`, `0.00101`, `1.01e6`).
fn significant(v: f64) -> String {
    let rounded: f64 = format!("{v:.2e}").parse().unwrap_or(v);
    readable(rounded)
}

/// Warnings about each criterion of `sets` that the record cannot judge
/// meaningfully: shorter than its window or its duration limit, or sampled
/// more coarsely than half its duration limit (a run's length is then
/// mostly interpolation between samples).
pub fn set_warnings(loaded: &LoadedRecord, sets: &[CriteriaSet]) -> Vec<String> {
    let file = loaded.provenance.file.display();
    let r = &loaded.record;
    let mut out = Vec::new();
    for set in sets {
        for c in &set.criteria {
            let who = format!("criterion `{}` of set `{}`", c.id, set.name);
            if let Some(w) = c.window
                && let Some(extent) = extent(r, w.domain)
                && extent < w.length
            {
                out.push(format!(
                    "{file}: the record covers {} {u}, less than the {} {u} window of {who}: no window fits in it",
                    significant(extent),
                    significant(w.length),
                    u = w.domain.unit()
                ));
            }
            let Some(rule) = c.duration else { continue };
            let (limit, domain) = (rule.bound().0, rule.domain());
            let u = domain.unit();
            if let Some(extent) = extent(r, domain)
                && extent < limit
            {
                out.push(format!(
                    "{file}: the record covers {} {u}, less than the duration limit {} {u} of {who}: no run in it can reach the limit",
                    significant(extent),
                    significant(limit)
                ));
            } else if let Some(step) = step(r, domain)
                && limit > 0.0
                && step > limit / 2.0
            {
                let rate = match domain {
                    Domain::Time => {
                        format!("; record at {} Hz or more", readable((2.0 / limit).ceil()))
                    }
                    Domain::Distance => String::new(),
                };
                out.push(format!(
                    "{file}: samples {} {u} apart cannot resolve the duration limit {} {u} of {who}: a run's length is mostly interpolation between samples{rate}",
                    significant(step),
                    significant(limit)
                ));
            }
        }
    }
    out
}

/// How much time \[s\] or running distance \[m\] the record covers
/// (distance only from a distance or speed channel).
fn extent(r: &Record, domain: Domain) -> Option<f64> {
    match domain {
        Domain::Time => Some(r.duration()),
        Domain::Distance => match &r.position {
            Position::Distance(s) => Some(s.last()? - s.first()?),
            Position::Speed(v) => Some(
                r.time
                    .windows(2)
                    .zip(v.windows(2))
                    .map(|(t, v)| (t[1] - t[0]) * (v[0] + v[1]) / 2.0)
                    .sum(),
            ),
            _ => None,
        },
    }
}

/// The mean sample spacing \[s or m\], for two samples or more.
fn step(r: &Record, domain: Domain) -> Option<f64> {
    (r.len() >= 2).then(|| extent(r, domain).map(|e| e / (r.len() - 1) as f64))?
}
