//! The static wheel loads of each axle and its unbalance K (paper sections
//! 3.2 and 5), from where the configuration says: measured loads given with
//! the record, the wheels' given Q0, the mean over a stretch of the record,
//! or the mean over its longest standstill (`formulas/unbalance.rs`).

use std::borrow::Cow;
use std::collections::BTreeMap;

use crate::evaluation::{StaticLoadOrigin, Unbalance};
use crate::formulas::position::speed;
use crate::formulas::unbalance::{
    StaticLoadSource, mean_over, stationary_stretch, stretch_samples, unbalance_ratio,
};
use crate::record::{Record, WheelChannels, WheelId};

/// Why K is not judged when no static load was measured (issue #11 §3).
pub(crate) const NOT_MEASURED: &str =
    "no measured static wheel loads; give them in the channel map or --static-stretch";

/// K per axle, or why it is unknown.
pub(crate) type UnbalanceMap = BTreeMap<u32, std::result::Result<Unbalance, String>>;

/// K per axle, or why it is unknown. Under `Auto`: the measured static
/// loads, else the mean over the longest standstill (only when a criterion
/// needs K); never the nominal Q0.
pub(crate) fn static_unbalance(
    record: &Record,
    source: StaticLoadSource,
    measured_loads: &[(WheelId, f64)],
    needs_k: bool,
) -> UnbalanceMap {
    let measured = |w: &WheelChannels| {
        measured_loads
            .iter()
            .find(|(id, _)| *id == w.id)
            .map(|(_, v)| *v)
    };
    let mut speed_cache = None;
    let mut out = BTreeMap::new();
    for axle in record.axles() {
        let k = match record.axle_wheels(axle) {
            (Some(l), Some(r)) => {
                if let (StaticLoadSource::Auto | StaticLoadSource::Given, Some(ql0), Some(qr0)) =
                    (source, measured(l), measured(r))
                {
                    let k = unbalance_ratio(ql0, qr0).map(|k| Unbalance {
                        k,
                        ql0,
                        qr0,
                        origin: StaticLoadOrigin::Measured,
                    });
                    out.insert(axle, k.map_err(|e| e.to_string()));
                    continue;
                }
                // The nominal Q0 is never taken for a static load under
                // `Auto`: equal Q0 on both wheels gives K = 1 whatever the
                // vehicle (issue #11 §3). A standstill is measured.
                let source = match source {
                    StaticLoadSource::Auto if needs_k => StaticLoadSource::Stationary,
                    other => other,
                };
                static_loads(record, l, r, source, &mut speed_cache)
            }
            (l, _) => Err(format!(
                "the axle has no {} wheel",
                if l.is_some() { "right" } else { "left" }
            )),
        };
        out.insert(axle, k);
    }
    out
}

fn static_loads<'a>(
    record: &'a Record,
    l: &WheelChannels,
    r: &WheelChannels,
    source: StaticLoadSource,
    speed_cache: &mut Option<Option<Cow<'a, [f64]>>>,
) -> std::result::Result<Unbalance, String> {
    let t = &record.time;
    let from_stretch = |first: usize, last: usize| {
        (
            mean_over(t, &l.q, first, last),
            mean_over(t, &r.q, first, last),
        )
    };
    let (ql0, qr0, origin) = match source {
        StaticLoadSource::Auto => return Err(NOT_MEASURED.into()),
        StaticLoadSource::Given => match (l.q0, r.q0) {
            (Some(a), Some(b)) => (a, b, StaticLoadOrigin::Given),
            _ => return Err("q0 is not given for both wheels".into()),
        },
        StaticLoadSource::Stretch { from_s, to_s } => {
            let (first, last) = stretch_samples(t, from_s, to_s)
                .ok_or_else(|| format!("no sample lies in the stretch {from_s} s to {to_s} s"))?;
            let (a, b) = from_stretch(first, last);
            (a, b, StaticLoadOrigin::Stretch { from_s, to_s })
        }
        StaticLoadSource::Stationary => {
            let v = speed_cache.get_or_insert_with(|| speed(record));
            let v = v.as_ref().ok_or_else(|| {
                format!("{NOT_MEASURED} (the record has no speed or distance channel to find a standstill in)")
            })?;
            let (first, last) = stationary_stretch(t, v).ok_or_else(|| {
                format!("{NOT_MEASURED} (the record has no standstill: speed below 0.1 m/s for at least 1 s)")
            })?;
            let (a, b) = from_stretch(first, last);
            (
                a,
                b,
                StaticLoadOrigin::Stationary {
                    from_s: t[first],
                    to_s: t[last],
                },
            )
        }
    };
    let k = unbalance_ratio(ql0, qr0).map_err(|e| e.to_string())?;
    Ok(Unbalance {
        k,
        ql0,
        qr0,
        origin,
    })
}
