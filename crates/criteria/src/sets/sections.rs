//! Test sections of a record: where it lies in each test zone of a set
//! (EN 14363 zones by curve radius, GB/T 5599 limits by radius and speed),
//! cut into sections whose values the zone statistics combine.
//!
//! # Curve radius
//! From an auxiliary channel: `curvature` \[1/m\] (the radius is
//! `1 / |curvature|`, tangent where it is 0), or `radius` / `curve_radius`
//! \[m\] (`|radius|`, tangent where it is written as 0, the usual way of
//! writing tangents in a radius channel). `EvalConfig::track_channel` names
//! another channel; its unit decides which it is. Or from a section table
//! the user gives ([`TrackSection`]): then those sections are used as they
//! are, each in every zone whose condition its radius and mean speed meet.
//!
//! # Automatic sections
//! Each maximal stretch of samples inside a zone (its condition holds at
//! every sample) of length `len` \[m\] becomes `max(1, round(len / L))`
//! sections of equal length, `L` the zone's `section_length`; a stretch
//! shorter than the zone's `min_section_length` (default `L / 2`) forms none
//! and is counted as not evaluated. Without `section_length` a stretch is
//! one section.

use std::borrow::Cow;

use rayon::prelude::*;

use crate::record::Record;
use crate::sets::zones::{Condition, Variable, ZoneDef};

/// A piece of track the user describes: from `start_m` to `end_m` of running
/// distance, with its curve radius (`None` on tangent track).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TrackSection {
    /// Start \[m\] of running distance.
    pub start_m: f64,
    /// End \[m\].
    pub end_m: f64,
    /// Curve radius \[m\]; `None` on tangent track.
    pub radius_m: Option<f64>,
}

/// One test section: its zone and where it lies, in distance and time.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Section {
    /// Start in running distance \[m\].
    pub start_s: f64,
    /// End in running distance \[m\].
    pub end_s: f64,
    /// Start in time \[s\].
    pub start_t: f64,
    /// End in time \[s\].
    pub end_t: f64,
}

impl Section {
    /// Whether a window centred at `centre` (in `domain`) belongs to it.
    pub fn holds(&self, centre: f64, domain: crate::formulas::window::Domain) -> bool {
        let (a, b) = match domain {
            crate::formulas::window::Domain::Distance => (self.start_s, self.end_s),
            crate::formulas::window::Domain::Time => (self.start_t, self.end_t),
        };
        centre >= a && centre < b
    }
}

/// The sections of one zone over a record.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ZoneSections {
    /// The zone's name.
    pub zone: String,
    /// Its condition as written.
    pub condition: String,
    /// Its sections in the record, in order.
    pub sections: Vec<Section>,
    /// Length \[m\] of the stretches in the zone too short to form a section.
    pub not_evaluated_m: f64,
    /// "channel `curvature`", "section table", ...
    pub source: String,
}

/// The curve radius at every sample.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Radius<'a> {
    Curvature(&'a [f64]),
    Radius(&'a [f64]),
}

impl Radius<'_> {
    /// The radii of samples `lo..lo + out.len()`: `1 / |curvature|` (which
    /// is `inf` at 0), or `|radius|` with 0 read as tangent.
    fn fill(&self, lo: usize, out: &mut [f64]) {
        match *self {
            Radius::Curvature(k) => {
                for (o, k) in out.iter_mut().zip(&k[lo..]) {
                    *o = 1.0 / k.abs();
                }
            }
            Radius::Radius(r) => {
                for (o, r) in out.iter_mut().zip(&r[lo..]) {
                    let a = r.abs();
                    *o = if a == 0.0 { f64::INFINITY } else { a };
                }
            }
        }
    }
}

/// What sections are built from: the record's radius and speed, or the
/// user's table.
pub(crate) struct Track<'a> {
    pub t: &'a [f64],
    pub s: Option<&'a [f64]>,
    /// The radius, or why it is unknown.
    pub radius: Result<(Radius<'a>, String), String>,
    pub speed: Option<Cow<'a, [f64]>>,
    pub table: Option<&'a [TrackSection]>,
}

impl<'a> Track<'a> {
    pub(crate) fn new(
        record: &'a Record,
        s: Option<&'a [f64]>,
        channel: Option<&str>,
        table: Option<&'a [TrackSection]>,
        unread: &[String],
    ) -> Self {
        Self {
            t: &record.time,
            s,
            radius: radius_channel(record, channel).map_err(|why| match unread.first() {
                Some(col) if why.is_empty() && channel.is_none() => unread_note(col),
                _ => why,
            }),
            speed: crate::formulas::position::speed(record),
            table,
        }
    }

    /// Why the zone's sections cannot be built, if they cannot.
    pub(crate) fn problem(&self, condition: &Condition) -> Option<(bool, String)> {
        if self.s.is_none() {
            return Some((false, "no running distance".into()));
        }
        if self.table.is_some() {
            return None;
        }
        if condition.uses(Variable::Radius)
            && let Err(why) = &self.radius
        {
            return Some((true, why.clone()));
        }
        if condition.uses(Variable::Speed) && self.speed.is_none() {
            return Some((false, "no speed".into()));
        }
        None
    }

    /// The sections of each of `zones` (the caller checked
    /// [`Track::problem`] for each), found in one sweep over the record.
    pub(crate) fn sections(&self, zones: &[&ZoneDef]) -> Vec<ZoneSections> {
        let Some(s) = self.s.filter(|_| !zones.is_empty()) else {
            return Vec::new();
        };
        match self.table {
            Some(table) => zones
                .iter()
                .map(|z| self.sections_of_table(z, s, table))
                .collect(),
            None => self.automatic(zones, s),
        }
    }

    fn sections_of_table(&self, zone: &ZoneDef, s: &[f64], table: &[TrackSection]) -> ZoneSections {
        let sections = table
            .iter()
            .filter_map(|sec| {
                let (start_t, end_t) = (
                    time_at(s, self.t, sec.start_m),
                    time_at(s, self.t, sec.end_m),
                );
                let v = (sec.end_m - sec.start_m) / (end_t - start_t);
                let r = sec.radius_m.map_or(f64::INFINITY, f64::abs);
                zone.condition.holds(r, v).then_some(Section {
                    start_s: sec.start_m,
                    end_s: sec.end_m,
                    start_t,
                    end_t,
                })
            })
            .collect();
        ZoneSections {
            zone: zone.name.clone(),
            condition: zone.condition.text.clone(),
            sections,
            not_evaluated_m: 0.0,
            source: "section table".into(),
        }
    }

    fn automatic(&self, zones: &[&ZoneDef], s: &[f64]) -> Vec<ZoneSections> {
        let radius = self.radius.as_ref().ok();
        let speed = self.speed.as_deref();
        let needs_radius = zones.iter().any(|z| z.condition.uses(Variable::Radius));
        // One chunk of samples: its radii once, then each zone's mask.
        let masks = |lo: usize, hi: usize, out: &mut [Vec<bool>], r: &mut [f64]| {
            if needs_radius {
                match radius {
                    Some((rad, _)) => rad.fill(lo, r),
                    None => r.fill(f64::INFINITY),
                }
            }
            for (zone, m) in zones.iter().zip(out.iter_mut()) {
                m.fill(true);
                for c in &zone.condition.clauses {
                    match c.variable {
                        Variable::Radius => c.apply(r, m),
                        Variable::Speed => {
                            c.apply(&speed.expect("checked by Track::problem")[lo..hi], m)
                        }
                    }
                }
            }
        };
        let source = radius.map_or_else(|| "speed".to_string(), |(_, name)| name.clone());
        stretches(s.len(), zones.len(), masks)
            .into_iter()
            .zip(zones)
            .map(|(runs, zone)| self.cut(zone, s, runs, source.clone()))
            .collect()
    }

    /// The sections of a zone from its stretches (see the module docs).
    fn cut(
        &self,
        zone: &ZoneDef,
        s: &[f64],
        runs: Vec<(usize, usize)>,
        source: String,
    ) -> ZoneSections {
        let mut out = ZoneSections {
            zone: zone.name.clone(),
            condition: zone.condition.text.clone(),
            sections: Vec::new(),
            not_evaluated_m: 0.0,
            source,
        };
        for (a, b) in runs {
            let len = s[b] - s[a];
            if len <= 0.0 || len < zone.min_length() {
                out.not_evaluated_m += len;
                continue;
            }
            let k = zone
                .section_length
                .map_or(1, |l| ((len / l).round() as usize).max(1));
            let piece = len / k as f64;
            for j in 0..k {
                let (x0, x1) = (s[a] + j as f64 * piece, s[a] + (j + 1) as f64 * piece);
                let x1 = if j + 1 == k { s[b] } else { x1 };
                out.sections.push(Section {
                    start_s: x0,
                    end_s: x1,
                    start_t: time_at(s, self.t, x0),
                    end_t: time_at(s, self.t, x1),
                });
            }
        }
        out
    }
}

/// For each of `k` zones, the maximal runs `[a, b]` of sample indices
/// inside it, from the masks `masks(lo, hi, out, scratch)` fills for chunks
/// of samples (in parallel), joined across chunk edges.
fn stretches(
    n: usize,
    k: usize,
    masks: impl Fn(usize, usize, &mut [Vec<bool>], &mut [f64]) + Sync,
) -> Vec<Vec<(usize, usize)>> {
    const CHUNK: usize = 1 << 16;
    let parts: Vec<Vec<Vec<(usize, usize)>>> = (0..n.div_ceil(CHUNK))
        .into_par_iter()
        .map_init(
            || (vec![vec![false; CHUNK]; k], vec![0.0; CHUNK]),
            |(inside, scratch), c| {
                let (lo, hi) = (c * CHUNK, ((c + 1) * CHUNK).min(n));
                inside.iter_mut().for_each(|m| m.resize(hi - lo, false));
                masks(lo, hi, inside, &mut scratch[..hi - lo]);
                inside.iter().map(|m| runs_of(m, lo)).collect()
            },
        )
        .collect();
    (0..k)
        .map(|z| {
            let mut joined: Vec<(usize, usize)> = Vec::new();
            for &(a, b) in parts.iter().flat_map(|p| &p[z]) {
                match joined.last_mut() {
                    Some(last) if last.1 + 1 == a => last.1 = b,
                    _ => joined.push((a, b)),
                }
            }
            joined
        })
        .collect()
}

/// The runs of `true` in `mask`, as sample indices from `lo`.
fn runs_of(mask: &[bool], lo: usize) -> Vec<(usize, usize)> {
    // Most chunks lie wholly inside or outside a zone.
    let inside = mask.iter().filter(|&&m| m).count();
    if inside == 0 {
        return Vec::new();
    }
    if inside == mask.len() {
        return vec![(lo, lo + mask.len() - 1)];
    }
    let mut out = Vec::new();
    let mut open = None;
    for (k, &m) in mask.iter().enumerate() {
        match (m, open) {
            (true, None) => open = Some(lo + k),
            (false, Some(a)) => {
                out.push((a, lo + k - 1));
                open = None;
            }
            _ => {}
        }
    }
    if let Some(a) = open {
        out.push((a, lo + mask.len() - 1));
    }
    out
}

/// The time at running distance `x` (linear between samples; clamped).
fn time_at(s: &[f64], t: &[f64], x: f64) -> f64 {
    let i = s.partition_point(|&v| v < x);
    if i == 0 {
        return t[0];
    }
    if i >= s.len() {
        return t[t.len() - 1];
    }
    let (s0, s1) = (s[i - 1], s[i]);
    if s1 <= s0 {
        return t[i];
    }
    t[i - 1] + (x - s0) / (s1 - s0) * (t[i] - t[i - 1])
}

/// Why a file's column named like a track channel is no curve radius: its
/// unit is unknown (it says whether it is a curvature or a radius).
fn unread_note(col: &str) -> String {
    format!(
        ": the file's column `{col}` is not read because the file gives no unit for it (a CSV \
         column never does), so it is unknown whether it is a curvature [1/m] or a radius [m]; \
         give its unit in a channel map (--channels MAP.toml with [[aux]] name = \"{col}\", \
         column = \"{col}\", unit = \"1/m\" or \"m\"; docs/channel-map.md)"
    )
}

/// The record's radius channel: `channel` when named, else `curvature`,
/// `radius` or `curve_radius`; its unit says whether it is a curvature.
fn radius_channel<'a>(
    record: &'a Record,
    channel: Option<&str>,
) -> Result<(Radius<'a>, String), String> {
    let found = match channel {
        Some(name) => record.aux(name).ok_or_else(|| {
            format!(" (the channel `{name}` named for the track is not in the record)")
        })?,
        None => ["curvature", "radius", "curve_radius"]
            .iter()
            .find_map(|n| record.aux(n))
            .ok_or_else(String::new)?,
    };
    // A channel of another length has no radius for some samples (and
    // indexing it by sample would run off its end): unusable, like a wrong
    // unit, so the zoned criteria say why instead of misreading the track.
    if found.values.len() != record.len() {
        return Err(format!(
            " (`{}` has {} samples, the record's time base {})",
            found.name,
            found.values.len(),
            record.len()
        ));
    }
    let label = format!("channel `{}`", found.name);
    match found.unit.as_str() {
        "1/m" => Ok((Radius::Curvature(&found.values), label)),
        "m" => Ok((Radius::Radius(&found.values), label)),
        u => Err(format!(
            " (`{}` has unit `{u}`, neither 1/m for a curvature nor m for a radius)",
            found.name
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stretches_join_across_chunks() {
        let inside = |i: usize| (60_000..140_000).contains(&i) || i == 200_000;
        let masks = |lo: usize, _: usize, out: &mut [Vec<bool>], _: &mut [f64]| {
            out[0]
                .iter_mut()
                .enumerate()
                .for_each(|(k, m)| *m = inside(lo + k));
            out[1].fill(true);
        };
        assert_eq!(
            stretches(300_000, 2, masks),
            vec![
                vec![(60_000, 139_999), (200_000, 200_000)],
                vec![(0, 299_999)]
            ]
        );
    }

    #[test]
    fn time_is_interpolated_along_distance() {
        let s = [0.0, 1.0, 1.0, 3.0];
        let t = [0.0, 1.0, 2.0, 3.0];
        assert_eq!(time_at(&s, &t, 0.5), 0.5);
        assert_eq!(time_at(&s, &t, 2.0), 2.5);
        assert_eq!(time_at(&s, &t, 9.0), 3.0);
    }
}
