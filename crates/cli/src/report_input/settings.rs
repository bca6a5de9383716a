//! The settings an evaluation used, as the report's text: per set the
//! unloaded threshold, position source, static wheel loads, windows,
//! filters per chain, q_eps per wheel and K per axle.
//!
//! Part of the report input adapter (`report_input.rs`), and like it only
//! uses `derail_criteria` and `derail_report`.

use derail_criteria::{
    Evaluation, FilterUsed, PositionSource, StaticLoadOrigin, StaticLoadSource, UnloadedThreshold,
    WindowSpec,
};
use derail_report::SetDescription;

pub(super) fn set_description(e: &Evaluation) -> SetDescription {
    let c = &e.config;
    let mut settings = vec![
        ("unloaded threshold".to_string(), unloaded_text(c.unloaded)),
        ("position".into(), position_text(c.position).into()),
        (
            "static wheel loads".into(),
            static_load_text(c.static_loads),
        ),
    ];
    if let Some(l) = c.yq_limit_override {
        settings.push((
            "Y/Q limit (override of the flange-angle table)".into(),
            l.to_string(),
        ));
    }
    for w in &c.windows {
        settings.push(("window".into(), window_text(w)));
    }
    for (i, chain) in e.chains.iter().enumerate() {
        let name = if i == 0 {
            "filter (primary chain)".to_string()
        } else {
            format!("filter (chain {})", i + 1)
        };
        settings.push((
            name,
            chain.filter.as_ref().map_or_else(
                || "none (instantaneous values)".into(),
                |f| filter_text(f, true),
            ),
        ));
    }
    if let Some(chain) = e.chains.first() {
        let q_eps: Vec<String> = chain
            .wheels
            .iter()
            .map(|w| format!("{} {:.0} N", w.id, w.q_eps))
            .collect();
        settings.push(("q_eps per wheel".into(), q_eps.join(", ")));
    }
    for (axle, k) in &e.unbalance {
        settings.push((
            format!("K axle {axle}"),
            format!(
                "{:.3} (Ql0 {:.0} N, Qr0 {:.0} N, {})",
                k.k,
                k.ql0,
                k.qr0,
                origin_text(k.origin)
            ),
        ));
    }
    SetDescription {
        name: e.set.name.clone(),
        title: e.set.title.clone(),
        standard: e.set.standard.clone(),
        edition: e.set.edition.clone(),
        clause: e.set.clause.clone(),
        confidence: format!("{:?}", e.set.confidence),
        confidence_meaning: e.set.confidence.meaning().into(),
        settings,
    }
}

fn unloaded_text(u: UnloadedThreshold) -> String {
    match u {
        UnloadedThreshold::FractionOfQ0(f) => format!("Q <= {}% of Q0", f * 100.0),
        UnloadedThreshold::Newtons(n) => format!("Q <= {n} N"),
    }
}

fn position_text(p: PositionSource) -> &'static str {
    match p {
        PositionSource::DistanceChannel => "distance channel",
        PositionSource::SpeedIntegrated => "speed channel integrated over time (trapezoid rule)",
        PositionSource::Unavailable => "none: distance windows and positions unavailable",
    }
}

fn static_load_text(s: StaticLoadSource) -> String {
    match s {
        StaticLoadSource::Auto => {
            "auto (given stretch, else given Q0, else longest standstill)".into()
        }
        StaticLoadSource::Given => "given Q0".into(),
        StaticLoadSource::Stretch { from_s, to_s } => format!("mean over {from_s} s .. {to_s} s"),
        StaticLoadSource::Stationary => "mean over the longest standstill".into(),
    }
}

fn origin_text(o: StaticLoadOrigin) -> String {
    match o {
        StaticLoadOrigin::Given => "given Q0".into(),
        StaticLoadOrigin::Measured => "measured static wheel loads".into(),
        StaticLoadOrigin::Stretch { from_s, to_s } => format!("mean over {from_s} s .. {to_s} s"),
        StaticLoadOrigin::Stationary { from_s, to_s } => {
            format!("standstill {from_s:.3} s .. {to_s:.3} s")
        }
    }
}

fn window_text(w: &WindowSpec) -> String {
    let u = w.domain.unit();
    format!(
        "{} {u} sliding mean, {} {u} steps ({})",
        w.length,
        w.step,
        w.domain.name()
    )
}

pub(super) fn filter_text(f: &FilterUsed, long: bool) -> String {
    let derail_criteria::FilterSpec::Butterworth { order, cutoff_hz } = f.spec;
    if long {
        format!(
            "Butterworth low-pass order {order}, {cutoff_hz} Hz at fs {} Hz, {} sections, {}",
            f.fs_hz,
            f.sos.sections.len(),
            f.applied
        )
    } else {
        format!("Butterworth {order}, {cutoff_hz} Hz, zero-phase")
    }
}
