//! A report input built by hand, with features whose place is known, and
//! a reader for the polylines of an SVG.

#![allow(dead_code)]

use derail_report::{
    AxleData, Exceedance, Interval, Peak, ReportInput, SetDescription, Source, VerdictRow,
    WheelData,
};
use std::borrow::Cow;

/// `n` samples at `fs` Hz; wheel 1L: Y = 10 kN, Q = 50 kN, Y/Q = 0.2 with
/// one sample of Y/Q = `spike` at sample `at`, unloaded for samples
/// `lift` (Y/Q undefined there); one exceedance run over 0.8 around the
/// spike. Distance at 20 m/s.
pub fn input(
    n: usize,
    fs: f64,
    at: usize,
    spike: f32,
    lift: std::ops::Range<usize>,
) -> ReportInput<'static> {
    let time: Vec<f64> = (0..n).map(|k| k as f64 / fs).collect();
    let distance: Vec<f64> = time.iter().map(|t| 20.0 * t).collect();
    let mut yq: Vec<Option<f32>> = vec![Some(0.2); n];
    yq[at] = Some(spike);
    for i in lift.clone() {
        yq[i] = None;
    }
    let t = |i: usize| i as f64 / fs;
    let span = |a: f64, b: f64| Interval {
        start_t: a,
        end_t: b,
        start_s: Some(20.0 * a),
        end_s: Some(20.0 * b),
    };
    let wheel = WheelData {
        id: "1L".into(),
        y_kn: Box::new(vec![10.0f32; n]),
        q_kn: Box::new(
            (0..n)
                .map(|i| if lift.contains(&i) { 0.0f32 } else { 50.0 })
                .collect::<Vec<_>>(),
        ),
        yq: Box::new(yq),
        yq_note: None,
        q0_kn: Some(50.0),
        limits: vec![0.8],
        means: Vec::new(),
        runs: vec![Exceedance {
            span: span(t(at) - 0.4 / fs, t(at) + 0.4 / fs),
            limit: 0.8,
            peak: Some(Peak {
                value: f64::from(spike),
                t: t(at),
                s: Some(20.0 * t(at)),
            }),
            censored: false,
        }],
        unloaded: vec![span(t(lift.start) - 0.5 / fs, t(lift.end) - 0.5 / fs)],
        peak: Some(Peak {
            value: f64::from(spike),
            t: t(at),
            s: Some(20.0 * t(at)),
        }),
        t0_run: Some(0),
        rise: None,
    };
    ReportInput {
        title: "constructed".into(),
        source: Source {
            file: "constructed.csv".into(),
            samples: n,
            duration_s: time[n - 1],
            generator: "test".into(),
            ..Source::default()
        },
        sets: vec![SetDescription {
            name: "test-set".into(),
            confidence: "I".into(),
            confidence_meaning: "test".into(),
            settings: vec![("window".into(), "none".into())],
            ..SetDescription::default()
        }],
        verdicts: vec![
            VerdictRow {
                set: "test-set".into(),
                criterion: "yq_max".into(),
                subject: "1L".into(),
                value: f64::from(spike),
                limit: 0.8,
                comparison: "<=".into(),
                pass: false,
                at_t: Some(t(at)),
                ..VerdictRow::default()
            },
            VerdictRow {
                set: "test-set".into(),
                criterion: "axle_sum_yq".into(),
                subject: "axle 1".into(),
                value: 0.4,
                limit: 1.4,
                comparison: "<".into(),
                pass: true,
                ..VerdictRow::default()
            },
        ],
        skipped: Vec::new(),
        time: Cow::Owned(time),
        distance: Some(Cow::Owned(distance)),
        wheels: vec![wheel],
        axles: vec![AxleData {
            axle: 1,
            sum: Box::new(vec![Some(0.4f32); n]),
            limits: vec![1.4],
            peak: None,
        }],
    }
}

/// The polylines of an SVG: stroke colour and points (pixels).
pub fn polylines(svg: &str) -> Vec<(String, Vec<(i32, i32)>)> {
    svg.match_indices("<polyline")
        .map(|(i, _)| {
            let tag = &svg[i..i + svg[i..].find("/>").unwrap()];
            let attr = |name: &str| {
                let key = format!("{name}=\"");
                let a = tag.find(&key).unwrap() + key.len();
                tag[a..a + tag[a..].find('"').unwrap()].to_string()
            };
            let points = attr("points")
                .split_whitespace()
                .map(|p| {
                    let (x, y) = p.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect();
            (attr("stroke"), points)
        })
        .collect()
}
