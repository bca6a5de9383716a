//! The wheel rise of a run (the record's rise channels `Z1L`, ...; the
//! statistics of `derail_criteria::rise_statistics`): a terminal table and
//! the `rise` list of `summary.json`.

use super::Run;
use super::text::Table;
use derail_criteria::WheelRise;
use serde_json::Value;

/// `value` scaled by `factor` with `digits` decimals, or "-".
fn cell(v: Option<f64>, factor: f64, digits: usize) -> String {
    v.map(|x| format!("{:.digits$}", x * factor))
        .unwrap_or_else(|| "-".into())
}

/// The terminal table of the rises, empty when the record has none.
pub fn table(run: &Run) -> String {
    let Some(first) = run.rises.first() else {
        return String::new();
    };
    let mut t = Table::new(&[
        "wheel",
        "rise max [mm]",
        "at t [s]",
        "at s [m]",
        "climb from t [s]",
        "from s [m]",
        "climb distance [m]",
        "climb time [s]",
        "mean rise velocity [mm/s]",
    ]);
    for r in run.rises {
        let z = &r.statistics;
        t.row(vec![
            format!("{} ({})", r.wheel, r.channel),
            cell(Some(z.max_rise_m), 1e3, 2),
            cell(Some(z.max_rise_t_s), 1.0, 3),
            cell(z.max_rise_s_m, 1.0, 2),
            cell(z.climb_start_t_s, 1.0, 3),
            cell(z.climb_start_s_m, 1.0, 2),
            cell(z.climb_distance_m, 1.0, 3),
            cell(z.climb_time_s, 1.0, 3),
            cell(z.mean_rise_velocity_m_s, 1e3, 1),
        ]);
    }
    format!(
        "\nwheel rise (climbing from a rise of {} mm)\n{}",
        first.statistics.threshold_m * 1e3,
        t.render()
    )
}

/// One wheel's entry of `summary.json`'s `rise` list: `wheel`, `channel`
/// and the fields of `derail_criteria::RiseStatistics` (m, s, m/s; `null`
/// where undefined: no climb, or no position channel for distances).
pub fn json(r: &WheelRise) -> Value {
    serde_json::to_value(r).unwrap_or(Value::Null)
}
