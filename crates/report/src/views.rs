//! The charts of a report, built from a [`ReportInput`]: per wheel the
//! stacked Y, Q, Y/Q charts (and the wheel rise under Y/Q, when the record
//! has it) against time and against distance and the zooms
//! on its worst events (the run that sets t0, the peak Y/Q); per axle the
//! axle sum against time and distance.

use crate::chart::{Band, Level, Line, Mark, Panel, RGBColor, TimeChart, Ys};
use crate::decimate::Summarised;
use crate::format::{ms, num, secs};
use crate::input::{Axis, AxleData, Interval, Peak, ReportInput, WheelData};
use rayon::prelude::*;
use std::ops::Range;

/// What a chart shows, for its caption, its file name and its place.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ChartInfo {
    /// Unique, usable as a file name and an HTML id: `wheel-1L-time`,
    /// `wheel-1L-distance`, `wheel-1L-zoom-t0`, `wheel-1L-zoom-peak`,
    /// `axle-1-time`, `axle-1-distance`.
    pub id: String,
    /// The section it belongs to: "wheel 1L", "axle 1".
    pub group: String,
    pub caption: String,
    /// Half-width charts (the zooms) sit side by side.
    pub half: bool,
}

const FULL: (u32, u32) = (1100, 600);
const HALF: (u32, u32) = (545, 520);
const AXLE: (u32, u32) = (1100, 300);

/// The colours of the data lines: distinct and saturated, so that a check
/// of a rendered page can tell drawn data from text, grid and limits.
pub mod palette {
    use crate::chart::RGBColor;
    pub const Y: RGBColor = RGBColor(31, 92, 170);
    pub const Q: RGBColor = RGBColor(34, 139, 34);
    pub const YQ: RGBColor = RGBColor(0, 110, 120);
    pub const MEAN: RGBColor = RGBColor(230, 120, 0);
    pub const RISE: RGBColor = RGBColor(140, 60, 20);
    /// Every data colour.
    pub const DATA: [RGBColor; 5] = [Y, Q, YQ, MEAN, RISE];
}
use palette::{
    MEAN as MEAN_COLOUR, Q as Q_COLOUR, RISE as RISE_COLOUR, Y as Y_COLOUR, YQ as YQ_COLOUR,
};
const LIMIT_COLOURS: [RGBColor; 3] = [
    RGBColor(214, 39, 40),
    RGBColor(150, 30, 110),
    RGBColor(120, 60, 20),
];
const RUN_COLOUR: RGBColor = RGBColor(214, 39, 40);
const UNLOADED_COLOUR: RGBColor = RGBColor(110, 70, 190);
const Q0_COLOUR: RGBColor = RGBColor(130, 130, 130);
const PEAK_COLOUR: RGBColor = RGBColor(150, 0, 0);

/// Shortest zoom half-width [s]: 0.1 s shows a few 70 Hz periods around
/// a 15 ms event.
const ZOOM_HALF_S: f64 = 0.1;
/// A zoom is at least this many times wider than its event.
const ZOOM_PER_EVENT: f64 = 6.0;

/// Builds every chart of `input` and hands each to `render`, wheels and axles
/// in parallel; the results come back in report order.
pub fn render_charts<R: Send>(
    input: &ReportInput,
    render: impl Fn(&ChartInfo, &TimeChart) -> R + Sync,
) -> Vec<(ChartInfo, R)> {
    let wheels = input.wheels.par_iter().map(|w| {
        let view = WheelView::new(input, w);
        view.charts()
            .iter()
            .map(|(info, chart)| (info.clone(), render(info, chart)))
            .collect::<Vec<_>>()
    });
    let axles = input.axles.par_iter().map(|a| {
        let sum = Summarised::new(&*a.sum);
        axle_charts(input, a, &sum)
            .iter()
            .map(|(info, chart)| (info.clone(), render(info, chart)))
            .collect::<Vec<_>>()
    });
    let mut out: Vec<Vec<(ChartInfo, R)>> = wheels.collect();
    out.extend(axles.collect::<Vec<_>>());
    out.into_iter().flatten().collect()
}

/// A sliding mean with its window centres on both abscissae.
struct PlacedMean<'a> {
    label: String,
    on_time: Vec<f64>,
    on_distance: Option<Vec<f64>>,
    values: &'a [Option<f32>],
}

/// A wheel with its series summarised (one pass each, shared by all its
/// charts) and its sliding means placed.
struct WheelView<'a> {
    input: &'a ReportInput<'a>,
    wheel: &'a WheelData<'a>,
    y: Summarised<'a>,
    q: Summarised<'a>,
    yq: Summarised<'a>,
    rise: Option<Summarised<'a>>,
    means: Vec<PlacedMean<'a>>,
}

impl<'a> WheelView<'a> {
    fn new(input: &'a ReportInput<'a>, wheel: &'a WheelData<'a>) -> Self {
        let time = &input.time[..];
        let means = wheel
            .means
            .iter()
            .map(|m| {
                let (t, s) = match (m.axis, input.distance.as_deref()) {
                    (Axis::Time, d) => (
                        m.centres.clone(),
                        d.map(|d| interpolate(&m.centres, time, d)),
                    ),
                    (Axis::Distance, Some(d)) => {
                        (interpolate(&m.centres, d, time), Some(m.centres.clone()))
                    }
                    (Axis::Distance, None) => (Vec::new(), None),
                };
                PlacedMean {
                    label: m.label.clone(),
                    on_time: t,
                    on_distance: s,
                    values: &m.values[..],
                }
            })
            .filter(|m| !m.on_time.is_empty())
            .collect();
        Self {
            input,
            wheel,
            y: Summarised::new(&*wheel.y_kn),
            q: Summarised::new(&*wheel.q_kn),
            yq: Summarised::new(&*wheel.yq),
            rise: wheel.rise.as_ref().map(|r| Summarised::new(&*r.z_mm)),
            means,
        }
    }

    fn charts(&self) -> Vec<(ChartInfo, TimeChart<'_>)> {
        let w = self.wheel;
        let time = &self.input.time[..];
        let full = time[0]..time[time.len() - 1];
        let info = |kind: &str, caption: String, half: bool| ChartInfo {
            id: format!("wheel-{}-{kind}", w.id),
            group: format!("wheel {}", w.id),
            caption,
            half,
        };
        let mut out = vec![(
            info(
                "time",
                format!("Wheel {}: Y, Q and Y/Q against time", w.id),
                false,
            ),
            self.chart(
                Axis::Time,
                full.clone(),
                format!("wheel {} against time", w.id),
                FULL,
            ),
        )];
        if self.input.distance.is_some() {
            let d = self.input.distance.as_deref().unwrap_or_default();
            out.push((
                info(
                    "distance",
                    format!("Wheel {}: Y, Q and Y/Q against running distance", w.id),
                    false,
                ),
                self.chart(
                    Axis::Distance,
                    d[0]..d[d.len() - 1].max(d[0] + 1e-9),
                    format!("wheel {} against distance", w.id),
                    FULL,
                ),
            ));
        }
        if let Some(run) = w.t0_run.map(|i| &w.runs[i]) {
            let caption = format!(
                "Wheel {}: zoom on the longest run above {} (t0 = {}), from {} s",
                w.id,
                num(run.limit),
                ms(run.span.end_t - run.span.start_t),
                secs(run.span.start_t)
            );
            let range = zoom(time, run.span.start_t, run.span.end_t);
            let mut chart =
                self.chart(Axis::Time, range, format!("wheel {}: t0 event", w.id), HALF);
            if let Some(p) = chart.panels.last_mut() {
                p.marks.push(Mark {
                    label: format!("t0 {}", ms(run.span.end_t - run.span.start_t)),
                    x: 0.5 * (run.span.start_t + run.span.end_t),
                    y: run.limit,
                    colour: RUN_COLOUR,
                });
            }
            out.push((info("zoom-t0", caption, true), chart));
        }
        if let Some(peak) = w.peak {
            let caption = format!(
                "Wheel {}: zoom on the peak Y/Q {} at {} s",
                w.id,
                num(peak.value),
                secs(peak.t)
            );
            let range = zoom(time, peak.t, peak.t);
            let chart = self.chart(Axis::Time, range, format!("wheel {}: peak Y/Q", w.id), HALF);
            out.push((info("zoom-peak", caption, true), chart));
        }
        out
    }

    /// The three stacked panels over `range` of `axis`.
    fn chart(
        &self,
        axis: Axis,
        range: Range<f64>,
        title: String,
        size: (u32, u32),
    ) -> TimeChart<'_> {
        let w = self.wheel;
        let x = self.abscissa(axis);
        let unloaded: Vec<Band> = w
            .unloaded
            .iter()
            .filter_map(|i| band(i, axis, "unloaded", UNLOADED_COLOUR))
            .collect();
        let line = |label: &str, y, colour| Line {
            label: label.into(),
            x: None,
            y,
            colour,
            width: 1,
        };
        let y_panel = Panel {
            y_label: "Y (kN)".into(),
            lines: vec![line("Y", Ys::Series(&self.y), Y_COLOUR)],
            bands: unloaded.clone(),
            ..Panel::default()
        };
        let q_panel = Panel {
            y_label: "Q (kN)".into(),
            lines: vec![line("Q", Ys::Series(&self.q), Q_COLOUR)],
            levels: w
                .q0_kn
                .map(|q0| Level {
                    label: format!("Q0 {} kN", num(q0)),
                    value: q0,
                    colour: Q0_COLOUR,
                })
                .into_iter()
                .collect(),
            bands: unloaded.clone(),
            ..Panel::default()
        };
        let yq_label = match &w.yq_note {
            Some(note) => format!("Y/Q ({note})"),
            None => "Y/Q".into(),
        };
        let mut lines = vec![line(&yq_label, Ys::Series(&self.yq), YQ_COLOUR)];
        for m in &self.means {
            let centres = match axis {
                Axis::Time => Some(&m.on_time[..]),
                Axis::Distance => m.on_distance.as_deref(),
            };
            if let Some(c) = centres {
                lines.push(Line {
                    label: m.label.clone(),
                    x: Some(c),
                    y: Ys::OptF32(m.values),
                    colour: MEAN_COLOUR,
                    width: 2,
                });
            }
        }
        let mut bands: Vec<Band> = w
            .runs
            .iter()
            .filter_map(|r| band(&r.span, axis, "exceedance runs", RUN_COLOUR))
            .collect();
        bands.extend(unloaded);
        let yq_panel = Panel {
            y_label: "Y/Q".into(),
            lines,
            levels: limit_levels(&w.limits),
            bands,
            marks: w
                .peak
                .and_then(|p| peak_mark(p, axis, "max Y/Q"))
                .into_iter()
                .collect(),
            y_range: None,
        };
        let mut panels = vec![y_panel, q_panel, yq_panel];
        panels.extend(self.rise_panel(axis));
        TimeChart {
            title,
            x_label: x_label(axis),
            x,
            x_range: range,
            size,
            panels,
        }
    }

    /// The rise z under Y/Q, its climb threshold drawn and the climb start
    /// and the largest rise marked.
    fn rise_panel(&self, axis: Axis) -> Option<Panel<'_>> {
        let (rise, z) = (self.wheel.rise.as_ref()?, self.rise.as_ref()?);
        let mut marks: Vec<Mark> = peak_mark(rise.peak, axis, "max rise").into_iter().collect();
        let levels = rise
            .climb_start
            .map(|c| Level {
                label: format!("climb from {} mm", num(c.value)),
                value: c.value,
                colour: RUN_COLOUR,
            })
            .into_iter()
            .collect();
        if let Some(c) = rise.climb_start {
            marks.extend(peak_mark(c, axis, "climb start"));
        }
        Some(Panel {
            y_label: "rise z (mm)".into(),
            lines: vec![Line {
                label: "z".into(),
                x: None,
                y: Ys::Series(z),
                colour: RISE_COLOUR,
                width: 1,
            }],
            levels,
            marks,
            ..Panel::default()
        })
    }

    fn abscissa(&self, axis: Axis) -> &'a [f64] {
        match axis {
            Axis::Distance => self.input.distance.as_deref().unwrap_or(&self.input.time),
            Axis::Time => &self.input.time,
        }
    }
}

fn axle_charts<'a>(
    input: &'a ReportInput<'a>,
    a: &'a AxleData<'a>,
    sum: &'a Summarised<'a>,
) -> Vec<(ChartInfo, TimeChart<'a>)> {
    let mut axes = vec![(Axis::Time, &input.time[..])];
    axes.extend(input.distance.as_deref().map(|d| (Axis::Distance, d)));
    axes.into_iter()
        .map(|(axis, x)| {
            let kind = if axis == Axis::Time {
                "time"
            } else {
                "distance"
            };
            let info = ChartInfo {
                id: format!("axle-{}-{kind}", a.axle),
                group: format!("axle {}", a.axle),
                caption: format!(
                    "Axle {}: axle-sum Y/Q against {}",
                    a.axle,
                    if axis == Axis::Time {
                        "time"
                    } else {
                        "running distance"
                    }
                ),
                half: false,
            };
            let panel = Panel {
                y_label: "|Y/Q|L + |Y/Q|R".into(),
                lines: vec![Line {
                    label: "axle sum".into(),
                    x: None,
                    y: Ys::Series(sum),
                    colour: YQ_COLOUR,
                    width: 1,
                }],
                levels: limit_levels(&a.limits),
                marks: a
                    .peak
                    .and_then(|p| peak_mark(p, axis, "max sum"))
                    .into_iter()
                    .collect(),
                ..Panel::default()
            };
            let chart = TimeChart {
                title: format!("axle {} against {kind}", a.axle),
                x_label: x_label(axis),
                x,
                x_range: x[0]..x[x.len() - 1].max(x[0] + 1e-9),
                size: AXLE,
                panels: vec![panel],
            };
            (info, chart)
        })
        .collect()
}

fn x_label(axis: Axis) -> String {
    match axis {
        Axis::Time => "time (s)".into(),
        Axis::Distance => "running distance (m)".into(),
    }
}

fn limit_levels(limits: &[f64]) -> Vec<Level> {
    limits
        .iter()
        .enumerate()
        .map(|(i, &v)| Level {
            label: format!("limit {}", num(v)),
            value: v,
            colour: LIMIT_COLOURS[i % LIMIT_COLOURS.len()],
        })
        .collect()
}

fn band(i: &Interval, axis: Axis, label: &str, colour: RGBColor) -> Option<Band> {
    let (from, to) = match axis {
        Axis::Time => (i.start_t, i.end_t),
        Axis::Distance => (i.start_s?, i.end_s?),
    };
    Some(Band {
        label: label.into(),
        from,
        to,
        colour,
    })
}

fn peak_mark(p: Peak, axis: Axis, what: &str) -> Option<Mark> {
    let (x, place) = match axis {
        Axis::Time => (p.t, format!("{} s", secs(p.t))),
        Axis::Distance => (p.s?, format!("{} m", secs(p.s?))),
    };
    Some(Mark {
        label: format!("{what} {} at {place}", num(p.value)),
        x,
        y: p.value,
        colour: PEAK_COLOUR,
    })
}

/// A time range around the event `from..=to`, at least [`ZOOM_HALF_S`] on
/// each side and [`ZOOM_PER_EVENT`] times the event, kept inside the record.
fn zoom(time: &[f64], from: f64, to: f64) -> Range<f64> {
    let (first, last) = (time[0], time[time.len() - 1]);
    let half = (ZOOM_PER_EVENT * (to - from) / 2.0).max(ZOOM_HALF_S);
    let mid = 0.5 * (from + to);
    let width = (2.0 * half).min(last - first);
    let start = (mid - 0.5 * width).clamp(first, last - width);
    start..start + width
}

/// Linear interpolation of `to` at `at` on the abscissa `from`
/// (non-decreasing; on a flat stretch the first sample is taken), clamped to
/// the ends.
pub(crate) fn interpolate(at: &[f64], from: &[f64], to: &[f64]) -> Vec<f64> {
    at.iter()
        .map(|&v| {
            let i = from.partition_point(|&f| f < v);
            if i == 0 {
                to[0]
            } else if i >= from.len() {
                to[to.len() - 1]
            } else {
                let (a, b) = (from[i - 1], from[i]);
                let f = if b > a { (v - a) / (b - a) } else { 1.0 };
                to[i - 1] + f * (to[i] - to[i - 1])
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolation_maps_distance_to_time() {
        let t = [0.0, 1.0, 2.0, 3.0];
        let s = [0.0, 10.0, 10.0, 40.0];
        assert_eq!(
            interpolate(&[5.0, 25.0, -1.0, 50.0], &s, &t),
            vec![0.5, 2.5, 0.0, 3.0]
        );
        // On the standstill (10 m from 1 s to 2 s) the first time is taken.
        assert_eq!(interpolate(&[10.0], &s, &t), vec![1.0]);
    }

    #[test]
    fn zooms_stay_inside_the_record() {
        let t: Vec<f64> = (0..=1000).map(|i| f64::from(i) * 0.01).collect();
        let close = |r: Range<f64>, a: f64, b: f64| {
            (r.start - a).abs() < 1e-12 && (r.end - b).abs() < 1e-12
        };
        assert!(close(zoom(&t, 5.0, 5.0), 4.9, 5.1));
        let r = zoom(&t, 0.01, 0.02);
        assert_eq!(r.start, 0.0);
        assert!((r.end - 0.2).abs() < 1e-12);
        // 6 times a 1 s event, centred on it.
        assert!(close(zoom(&t, 4.0, 5.0), 1.5, 7.5));
    }
}
