//! What serde cannot check in a criterion: usable limits, windows, filters
//! and durations, and which processing and limits each quantity takes.

use crate::sets::criterion::Criterion;

use crate::sets::quantity::Quantity;

use crate::formulas::comparison::LimitSense;
use crate::formulas::filter::{FilterSpec, MAX_ORDER};
use crate::formulas::statistic::Statistic;
use crate::formulas::window::Reducer;
use crate::sets::limit_rule::LimitRule;

/// Why the criterion cannot be evaluated, if it cannot.
pub(crate) fn criterion_problem(c: &Criterion) -> Option<String> {
    if let Some(p) = c.limit.problem() {
        return Some(p);
    }
    if let Some(p) = c.window.and_then(|w| w.problem()) {
        return Some(p);
    }
    if let Some(FilterSpec::Butterworth { order, cutoff_hz }) = c.filter
        && (order == 0 || order > MAX_ORDER || !(cutoff_hz.is_finite() && cutoff_hz > 0.0))
    {
        return Some(format!(
            "filter order {order} must be 1..={MAX_ORDER} and cut-off {cutoff_hz} Hz positive"
        ));
    }
    if let Some(p) = c.duration.and_then(|d| d.problem()) {
        return Some(p);
    }
    if let Some(p) = c.statistic.problem() {
        return Some(p);
    }
    if let crate::formulas::statistic::ZoneStatistic::MeanPlusKSigma(k) = c.zone_statistic
        && !(k.is_finite() && k >= 0.0)
    {
        return Some(format!("mean_plus_k_sigma k = {k} must be finite and >= 0"));
    }
    limit_problem(c)
        .or_else(|| processing_problem(c))
        .or_else(|| statistic_problem(c))
}

/// The kinds of limit each quantity takes.
fn limit_problem(c: &Criterion) -> Option<String> {
    use LimitRule::*;
    let q = c.quantity.name();
    let allowed = match c.quantity {
        Quantity::Yq => matches!(
            c.limit,
            Constant(_) | ByFlangeAngle(_) | Nadal { .. } | InverseTime { .. } | ByZone(_)
        ),
        Quantity::DqQ0 => matches!(c.limit, Constant(_) | WheelLoadReduction(_) | ByZone(_)),
        Quantity::AxleSumYq => matches!(c.limit, Constant(_) | Weinstock { .. }),
        Quantity::KRatio => matches!(c.limit, Constant(_)),
        Quantity::TrackShiftForce => matches!(c.limit, Constant(_) | Prudhomme { .. } | ByZone(_)),
        Quantity::NetAxleLv
        | Quantity::TruckSideLv
        | Quantity::TruckSideVertical
        | Quantity::WheelVerticalLoadRatio => matches!(c.limit, Constant(_) | ByZone(_)),
    };
    if !allowed {
        return Some(format!("quantity `{q}` does not take this kind of limit"));
    }
    if let (Quantity::KRatio, Constant(v)) = (c.quantity, &c.limit)
        && *v < 1.0
    {
        return Some(format!(
            "key `limit`: constant = {v} is below 1; K = max(QL0, QR0) / min(QL0, QR0) is at least 1"
        ));
    }
    if let ByZone(_) = c.limit
        && !c.zones.is_empty()
    {
        return Some("a by-zone limit names its zones; leave out `zones`".into());
    }
    if let InverseTime { .. } = c.limit
        && (c.window.is_some() || c.duration.is_some() || !c.zone_names().is_empty())
    {
        return Some(
            "an inverse-time limit judges each run itself: it takes no window, duration rule or zones"
                .into(),
        );
    }
    None
}

/// Windows, durations, filters and limit senses each quantity accepts.
fn processing_problem(c: &Criterion) -> Option<String> {
    let q = c.quantity.name();
    let windowable = !matches!(c.quantity, Quantity::KRatio | Quantity::AxleSumYq);
    if c.window.is_some() && (!windowable || c.duration.is_some()) {
        return Some(format!(
            "a window applies to a quantity other than `k_ratio` and `axle_sum_yq`, without a duration rule (quantity `{q}`)"
        ));
    }
    if c.duration.is_some() && !windowable {
        return Some(format!("a duration rule does not apply to `{q}`"));
    }
    if c.window.is_some_and(|w| w.reducer == Reducer::Rms) && c.quantity == Quantity::Yq {
        return Some(
            "an rms window applies to the derived quantities; Y/Q windows are means".into(),
        );
    }
    if c.filter.is_some() && c.quantity == Quantity::KRatio {
        return Some("`k_ratio` is static and takes no filter".into());
    }
    if c.sense == LimitSense::Lower
        && (c.quantity.is_paper_index()
            || c.quantity.two_sided()
            || c.quantity == Quantity::TruckSideLv)
    {
        return Some(format!(
            "quantity `{q}` takes an upper limit (`<=` or `<`), not a lower one"
        ));
    }
    if c.quantity == Quantity::KRatio && !c.zone_names().is_empty() {
        return Some("`k_ratio` is static and takes no zones".into());
    }
    None
}

/// Statistics that need the window values, and the direction of extremes.
fn statistic_problem(c: &Criterion) -> Option<String> {
    let zoned = !c.zone_names().is_empty();
    if (c.statistic.is_order_statistic() || zoned) && c.window.is_none() {
        return Some(
            "percentiles, medians and zones are taken over the values of a window; give one".into(),
        );
    }
    if c.duration.is_some() && (zoned || c.statistic != Statistic::Max) {
        return Some("a duration rule judges runs over the record: no statistic or zones".into());
    }
    match (c.sense, c.statistic) {
        (LimitSense::Lower, Statistic::Max) if c.duration.is_none() => Some(
            "a lower limit (`>=`, `>`) is judged on `statistic = \"min\"` or a low percentile"
                .into(),
        ),
        (LimitSense::Upper, Statistic::Min) => Some(
            "an upper limit (`<=`, `<`) is judged on a maximum or a high percentile, not `min`"
                .into(),
        ),
        _ => None,
    }
}
