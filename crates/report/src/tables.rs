//! The tables of the page: verdicts, skipped criteria, settings.

use crate::format::{esc, ms, num, secs};
use crate::input::{SkippedRow, VerdictRow};
use std::fmt::Write as _;

/// Criterion, wheel/axle, value, limit, PASS/FAIL, where; one row per
/// verdict, failures coloured.
pub(crate) fn verdict_table(rows: &[VerdictRow]) -> String {
    if rows.is_empty() {
        return "<p>No criterion was judged.</p>\n".into();
    }
    let mut h = String::from(
        "<table class=\"verdicts\"><thead><tr><th>set</th><th>criterion</th><th>wheel / axle</th>\
         <th>value</th><th>limit</th><th>result</th><th>where</th><th>note</th></tr></thead><tbody>\n",
    );
    for v in rows {
        let (class, result) = if v.pass {
            ("pass", "PASS")
        } else {
            ("fail", "FAIL")
        };
        let _ = writeln!(
            h,
            "<tr class=\"{class}\"><td>{}</td><td>{}</td><td><a href=\"#{}\">{}</a></td>\
             <td class=\"num\">{}</td><td class=\"num\">{} {}</td><td class=\"res\">{result}</td>\
             <td>{}</td><td>{}</td></tr>",
            esc(&v.set),
            esc(&v.criterion),
            subject_anchor(v),
            esc(&v.subject),
            esc(&quantity(v.value, &v.unit)),
            esc(&v.comparison),
            esc(&quantity(v.limit, &v.unit)),
            esc(&place(v.at_t, v.at_s)),
            esc(v.note.as_deref().unwrap_or("")),
        );
    }
    h.push_str("</tbody></table>\n");
    h
}

pub(crate) fn skipped_table(rows: &[SkippedRow]) -> String {
    let mut h = String::from(
        "<table><thead><tr><th>set</th><th>criterion</th><th>subject</th><th>result</th><th>reason</th></tr></thead><tbody>\n",
    );
    for s in rows {
        let _ = writeln!(
            h,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>NOT JUDGED</td><td>{}</td></tr>",
            esc(&s.set),
            esc(&s.criterion),
            esc(s.subject.as_deref().unwrap_or("-")),
            esc(&s.reason)
        );
    }
    h.push_str("</tbody></table>\n");
    h
}

pub(crate) fn settings_table(settings: &[(String, String)]) -> String {
    if settings.is_empty() {
        return String::new();
    }
    let mut h = String::from("<table class=\"settings\"><tbody>\n");
    for (k, v) in settings {
        let _ = writeln!(h, "<tr><th>{}</th><td>{}</td></tr>", esc(k), esc(v));
    }
    h.push_str("</tbody></table>\n");
    h
}

/// A value with its unit: durations in ms below a second.
fn quantity(v: f64, unit: &str) -> String {
    match unit {
        "s" => ms(v),
        "" => num(v),
        u => format!("{} {u}", num(v)),
    }
}

fn place(t: Option<f64>, s: Option<f64>) -> String {
    match (t, s) {
        (Some(t), Some(s)) => format!("t = {} s, s = {} m", secs(t), secs(s)),
        (Some(t), None) => format!("t = {} s", secs(t)),
        (None, Some(s)) => format!("s = {} m", secs(s)),
        (None, None) => String::new(),
    }
}

/// The anchor of a verdict's subject ("1L" or "axle 2").
fn subject_anchor(v: &VerdictRow) -> String {
    match v.subject.strip_prefix("axle ") {
        Some(a) => format!("axle-{}", esc(a.trim())),
        None => format!("wheel-{}", esc(&v.subject)),
    }
}
