//! The dynamic simulation's paper charts (`derail simulate --plot`,
//! `derail sweep --plot`; Ishida & Matsuo 1999, Figs. 10, 11 and 13):
//!
//! * [`write_fig10_plot`]: Q, Y, Y/Q, dQ/Q0, wheel rise Z and Mx of the
//!   flanging wheel against time, stacked ([`crate::chart::TimeChart`]),
//!   the Y/Q limit drawn, unloaded spans shaded, the start of climb marked;
//! * [`write_fig11_plot`]: height of wheel rise against t0, log-log, one
//!   marker per speed, with the 15 ms and 1 mm lines of the criterion;
//! * [`write_fig13_plot`]: effective time duration against running speed,
//!   one series per static wheel load Q0;
//! * [`write_fig6_plot`]: the vehicle sweep's mean rise velocity against
//!   running speed, one line per static wheel load ratio K, on the paper's
//!   axes.
//!
//! Plain data in, in the units the axes show (kN, mm, km/h) or SI where
//! stated.

use crate::chart::{Band, Level, Line, Mark, Panel, RGBColor, TimeChart, Ys, write_chart_svg};
use crate::contact_plot::PlotError;
use crate::error::ReportError;
use plotters::coord::{CoordTranslate, Shift};
use plotters::prelude::*;
use std::path::Path;

/// The channels of Fig. 10 (SI: s, N, m, N m), one value per sample.
#[derive(Debug, Clone, Copy)]
pub struct Fig10Data<'a> {
    pub time: &'a [f64],
    /// Wheel load Q and lateral force Y of the flanging wheel (N).
    pub q: &'a [f64],
    pub y: &'a [f64],
    /// Wheel rise Z of the flanging wheel (m).
    pub rise: &'a [f64],
    /// Applied roll moment Mx (N m).
    pub roll_moment: &'a [f64],
    /// Static wheel load Q0 (N), for dQ/Q0.
    pub q0: f64,
    /// The Y/Q limit of t0, drawn on the Y/Q panel.
    pub yq_limit: Option<f64>,
    /// Start of climb (s), marked on the Z panel.
    pub climb_start: Option<f64>,
}

const BLUE: RGBColor = RGBColor(31, 90, 180);
const RED: RGBColor = RGBColor(200, 40, 40);
const GREY: RGBColor = RGBColor(120, 120, 120);

fn draw_err(path: &Path, e: impl std::fmt::Display) -> PlotError {
    PlotError::Draw {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

/// A white SVG canvas of `size` px at `path`: where each sweep chart starts.
fn white_svg(
    path: &Path,
    size: (u32, u32),
) -> Result<DrawingArea<SVGBackend<'_>, Shift>, PlotError> {
    let root = SVGBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(|e| draw_err(path, e))?;
    Ok(root)
}

/// Spans with Q = 0 (the wheel lifted), from sample to sample.
fn unloaded_bands(t: &[f64], q: &[f64]) -> Vec<Band> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, &v) in q.iter().enumerate() {
        match (v <= 0.0, start) {
            (true, None) => start = Some(t[i]),
            (false, Some(s)) => {
                out.push(Band {
                    label: "Q = 0".into(),
                    from: s,
                    to: t[i],
                    colour: GREY,
                });
                start = None;
            }
            _ => {}
        }
    }
    if let (Some(s), Some(&end)) = (start, t.last()) {
        out.push(Band {
            label: "Q = 0".into(),
            from: s,
            to: end,
            colour: GREY,
        });
    }
    out
}

fn line<'a>(label: &str, y: Ys<'a>) -> Line<'a> {
    Line {
        label: label.into(),
        x: None,
        y,
        colour: BLUE,
        width: 1,
    }
}

fn panel_of<'a>(label: &str, line: Line<'a>, bands: &[Band]) -> Panel<'a> {
    Panel {
        y_label: label.into(),
        lines: vec![line],
        bands: bands.to_vec(),
        ..Panel::default()
    }
}

/// Writes the Fig. 10 chart (SVG, 1000 x 1300 px).
pub fn write_fig10_plot(path: &Path, title: &str, d: &Fig10Data) -> Result<(), ReportError> {
    let n = d.time.len();
    if n < 2
        || [d.q.len(), d.y.len(), d.rise.len(), d.roll_moment.len()]
            .iter()
            .any(|&l| l != n)
    {
        return Err(ReportError::Input(format!(
            "Fig. 10 chart {}: channels of unequal length or fewer than two samples",
            path.display()
        )));
    }
    let kn = |v: &[f64]| v.iter().map(|x| x / 1e3).collect::<Vec<_>>();
    let (q_kn, y_kn, mx_knm) = (kn(d.q), kn(d.y), kn(d.roll_moment));
    let yq: Vec<Option<f64>> =
        d.y.iter()
            .zip(d.q)
            .map(|(y, q)| (*q > 0.0).then(|| y / q))
            .collect();
    let dq: Vec<f64> = d.q.iter().map(|q| (d.q0 - q) / d.q0).collect();
    let bands = unloaded_bands(d.time, d.q);
    let panel = |label: &str, l| panel_of(label, l, &bands);
    let mut yq_panel = panel("Y/Q", line("Y/Q flanging wheel", Ys::OptF64(&yq)));
    if let Some(limit) = d.yq_limit {
        yq_panel.levels.push(Level {
            label: format!("limit {limit}"),
            value: limit,
            colour: RED,
        });
    }
    let mut rise_panel = panel("Z (m)", line("wheel rise Z", Ys::F64(d.rise)));
    if let Some(t) = d.climb_start {
        let i = d.time.partition_point(|&x| x < t).min(n - 1);
        rise_panel.marks.push(Mark {
            label: format!("climb starts, {t:.3} s"),
            x: t,
            y: d.rise[i],
            colour: RED,
        });
    }
    let chart = TimeChart {
        title: title.into(),
        x_label: "time (s)".into(),
        x: d.time,
        x_range: d.time[0]..d.time[n - 1],
        size: (1000, 1300),
        panels: vec![
            panel("Q (kN)", line("Q flanging wheel", Ys::F64(&q_kn))),
            panel("Y (kN)", line("Y flanging wheel", Ys::F64(&y_kn))),
            yq_panel,
            panel("dQ/Q0", line("dQ/Q0", Ys::F64(&dq))),
            rise_panel,
            panel("Mx (kN m)", line("roll moment Mx", Ys::F64(&mx_knm))),
        ],
    };
    write_chart_svg(&chart, path).map(|_| ())
}

/// The series legend in the upper left, then the file written.
fn legend_and_present<'a, DB, CT>(
    chart: &mut ChartContext<'a, DB, CT>,
    root: &DrawingArea<DB, Shift>,
    path: &Path,
) -> Result<(), PlotError>
where
    DB: DrawingBackend + 'a,
    CT: CoordTranslate,
{
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperLeft)
        .draw()
        .map_err(|e| draw_err(path, e))?;
    root.present().map_err(|e| draw_err(path, e))
}

/// One case of Fig. 11: t0 (s), rise (mm) and speed (km/h, the marker).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fig11Point {
    pub t0_s: f64,
    pub rise_mm: f64,
    pub speed_kmh: f64,
}

/// Log-log axes of Fig. 11: values below the axis minimum are drawn on it.
const T0_RANGE: (f64, f64) = (1e-3, 1.0);
const RISE_RANGE: (f64, f64) = (0.1, 100.0);

/// Writes Fig. 11 (SVG, 800 x 700 px): rise against t0 on log-log axes,
/// marker by speed, the 15 ms and 1 mm lines of the criterion dashed.
/// Cases with t0 or rise below the axis minimum sit on the axis.
pub fn write_fig11_plot(path: &Path, title: &str, points: &[Fig11Point]) -> Result<(), PlotError> {
    if points.is_empty() {
        return Err(PlotError::Empty {
            path: path.display().to_string(),
            what: "no case to plot",
        });
    }
    let root = white_svg(path, (800, 700))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 18))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(64)
        .build_cartesian_2d(
            (T0_RANGE.0..T0_RANGE.1).log_scale(),
            (RISE_RANGE.0..RISE_RANGE.1).log_scale(),
        )
        .map_err(|e| draw_err(path, e))?;
    chart
        .configure_mesh()
        .x_desc("time duration of Y/Q t0 (s), Q = 0 time counted")
        .y_desc("height of wheel rise z (mm)")
        .draw()
        .map_err(|e| draw_err(path, e))?;
    let dashed =
        |a: (f64, f64), b: (f64, f64)| DashedLineSeries::new([a, b], 6, 4, RED.stroke_width(1));
    chart
        .draw_series(dashed((0.015, RISE_RANGE.0), (0.015, RISE_RANGE.1)))
        .map_err(|e| draw_err(path, e))?
        .label("t0 = 15 ms, rise = 1 mm")
        .legend(|(x, y)| PathElement::new([(x, y), (x + 16, y)], RED));
    chart
        .draw_series(dashed((T0_RANGE.0, 1.0), (T0_RANGE.1, 1.0)))
        .map_err(|e| draw_err(path, e))?;
    let mut speeds: Vec<f64> = points.iter().map(|p| p.speed_kmh).collect();
    speeds.sort_by(f64::total_cmp);
    speeds.dedup();
    let clamp = |p: &Fig11Point| {
        (
            p.t0_s.clamp(T0_RANGE.0, T0_RANGE.1),
            p.rise_mm.clamp(RISE_RANGE.0, RISE_RANGE.1),
        )
    };
    for (k, &v) in speeds.iter().enumerate() {
        let colour = Palette99::pick(k).to_rgba();
        let at: Vec<(f64, f64)> = points
            .iter()
            .filter(|p| p.speed_kmh == v)
            .map(clamp)
            .collect();
        // Hollow, filled and small filled circles, as the paper's three markers.
        let (size, style) = match k % 3 {
            0 => (4, colour.stroke_width(1)),
            1 => (4, colour.filled()),
            _ => (2, colour.filled()),
        };
        let series = chart
            .draw_series(at.iter().map(|&c| Circle::new(c, size, style)))
            .map_err(|e| draw_err(path, e))?;
        series
            .label(format!("{v:.0} km/h"))
            .legend(move |(x, y)| Circle::new((x + 8, y), size, style));
    }
    legend_and_present(&mut chart, &root, path)
}

/// One case of Fig. 13: speed (km/h), static wheel load (kN, the series)
/// and effective time duration (s), `None` when the wheel did not climb.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fig13Point {
    pub speed_kmh: f64,
    pub q0_kn: f64,
    pub effective_s: Option<f64>,
}

/// Writes Fig. 13 (SVG, 800 x 600 px): effective time duration against
/// speed, one line with markers per Q0; cases without a climb are left out.
pub fn write_fig13_plot(path: &Path, title: &str, points: &[Fig13Point]) -> Result<(), PlotError> {
    let drawn: Vec<&Fig13Point> = points.iter().filter(|p| p.effective_s.is_some()).collect();
    if drawn.is_empty() {
        return Err(PlotError::Empty {
            path: path.display().to_string(),
            what: "no case climbed",
        });
    }
    let v_max = drawn
        .iter()
        .map(|p| p.speed_kmh)
        .fold(0.0, f64::max)
        .max(100.0)
        * 1.05;
    let t_max = drawn
        .iter()
        .filter_map(|p| p.effective_s)
        .fold(0.0, f64::max)
        .max(0.01)
        * 1.15;
    let root = white_svg(path, (800, 600))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 18))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(64)
        .build_cartesian_2d(0.0..v_max, 0.0..t_max)
        .map_err(|e| draw_err(path, e))?;
    chart
        .configure_mesh()
        .x_desc("running speed (km/h)")
        .y_desc("effective time duration (s)")
        .draw()
        .map_err(|e| draw_err(path, e))?;
    let mut loads: Vec<f64> = drawn.iter().map(|p| p.q0_kn).collect();
    loads.sort_by(f64::total_cmp);
    loads.dedup();
    for (k, &q0) in loads.iter().enumerate() {
        let colour = Palette99::pick(k).to_rgba();
        let mut xy: Vec<(f64, f64)> = drawn
            .iter()
            .filter(|p| p.q0_kn == q0)
            .filter_map(|p| p.effective_s.map(|t| (p.speed_kmh, t)))
            .collect();
        xy.sort_by(|a, b| a.0.total_cmp(&b.0));
        chart
            .draw_series(LineSeries::new(xy.iter().copied(), colour.stroke_width(1)))
            .map_err(|e| draw_err(path, e))?
            .label(format!("Q0 = {q0:.1} kN"))
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 16, y)], colour));
        chart
            .draw_series(xy.iter().map(|&c| Circle::new(c, 4, colour.filled())))
            .map_err(|e| draw_err(path, e))?;
    }
    legend_and_present(&mut chart, &root, path)
}

/// One case of Fig. 6: running speed (km/h), the leading axle's static
/// wheel load ratio K = Q_R / Q_L (the series), and the reported wheel's
/// mean rise velocity (m/s, `None` when it did not climb) and whether it
/// derailed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fig6Point {
    pub speed_kmh: f64,
    pub k: f64,
    pub mean_rise_velocity: Option<f64>,
    pub derailed: bool,
}

/// The paper's axes of Fig. 6: 0..40 km/h, 0..0.10 m/s.
pub const FIG6_SPEED_MAX: f64 = 40.0;
pub const FIG6_VELOCITY_MAX: f64 = 0.10;

/// K as the paper writes it: `1/1`, `1/1.5`, `1/2.5` for K <= 1.
pub fn k_label(k: f64) -> String {
    if k > 0.0 && k <= 1.0 {
        let inv = 1.0 / k;
        let text = format!("{inv:.2}");
        let text = text.trim_end_matches('0').trim_end_matches('.');
        format!("K = 1/{text}")
    } else {
        format!("K = {k:.3}")
    }
}

/// Writes Fig. 6 (SVG, 800 x 600 px) on the paper's axes: one line with
/// markers per K through the cases that climbed; a derailed case is drawn
/// as a cross, a case that did not climb as a hollow marker on the speed
/// axis, a value above 0.10 m/s as a triangle on the upper edge.
pub fn write_fig6_plot(path: &Path, title: &str, points: &[Fig6Point]) -> Result<(), PlotError> {
    if points.is_empty() {
        return Err(PlotError::Empty {
            path: path.display().to_string(),
            what: "no case ran",
        });
    }
    let root = white_svg(path, (800, 600))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 18))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(64)
        .build_cartesian_2d(0.0..FIG6_SPEED_MAX, 0.0..FIG6_VELOCITY_MAX)
        .map_err(|e| draw_err(path, e))?;
    chart
        .configure_mesh()
        .x_desc("running speed v (km/h)")
        .y_desc("mean velocity of wheel rise z/t (m/s)")
        .light_line_style(WHITE)
        .draw()
        .map_err(|e| draw_err(path, e))?;
    let mut ks: Vec<f64> = points.iter().map(|p| p.k).collect();
    ks.sort_by(|a, b| b.total_cmp(a));
    ks.dedup_by(|a, b| (*a - *b).abs() < 1e-6);
    let top = FIG6_VELOCITY_MAX * 0.985;
    const COLOURS: [RGBColor; 4] = [
        RGBColor(31, 90, 180),
        RGBColor(40, 150, 60),
        RGBColor(200, 40, 40),
        RGBColor(120, 60, 160),
    ];
    for (i, &k) in ks.iter().enumerate() {
        let colour = COLOURS[i % COLOURS.len()].to_rgba();
        let mut series: Vec<&Fig6Point> =
            points.iter().filter(|p| (p.k - k).abs() < 1e-6).collect();
        series.sort_by(|a, b| a.speed_kmh.total_cmp(&b.speed_kmh));
        let xy: Vec<(f64, f64)> = series
            .iter()
            .filter_map(|p| p.mean_rise_velocity.map(|v| (p.speed_kmh, v.min(top))))
            .collect();
        chart
            .draw_series(LineSeries::new(xy.iter().copied(), colour.stroke_width(2)))
            .map_err(|e| draw_err(path, e))?
            .label(k_label(k))
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 16, y)], colour.stroke_width(2)));
        for p in &series {
            let (x, v) = (p.speed_kmh, p.mean_rise_velocity);
            let marker: Vec<DynElement<SVGBackend, (f64, f64)>> = match v {
                None => vec![Circle::new((x, 0.0), 4, colour.stroke_width(1)).into_dyn()],
                Some(v) if v > top => {
                    vec![TriangleMarker::new((x, top), 6, colour.filled()).into_dyn()]
                }
                Some(v) if p.derailed => {
                    vec![Cross::new((x, v), 6, colour.stroke_width(2)).into_dyn()]
                }
                Some(v) => vec![Circle::new((x, v), 4, colour.filled()).into_dyn()],
            };
            chart.draw_series(marker).map_err(|e| draw_err(path, e))?;
        }
    }
    legend_and_present(&mut chart, &root, path)
}

/// The channels of one wheel of a vehicle passage (SI: m, N, rad), one
/// value per sample.
#[derive(Debug, Clone, Copy)]
pub struct PassageData<'a> {
    /// The wheel's running distance (m).
    pub distance: &'a [f64],
    pub q: &'a [f64],
    pub y: &'a [f64],
    /// Wheel rise Z (m) and the wheelset's yaw relative to the rails (rad).
    pub rise: &'a [f64],
    pub attack: &'a [f64],
    /// The wheel's name (`1R`), Y/Q limits drawn on the Y/Q panel, and the
    /// running distance where the climb started, marked on the Z panel.
    pub wheel: &'a str,
    pub yq_limits: &'a [f64],
    pub climb_start_s: Option<f64>,
}

/// Writes a passage chart (SVG, 1000 x 1100 px): Q, Y, Y/Q, rise Z and
/// angle of attack of one wheel against its running distance.
pub fn write_passage_plot(path: &Path, title: &str, d: &PassageData) -> Result<(), ReportError> {
    let n = d.distance.len();
    if n < 2
        || [d.q.len(), d.y.len(), d.rise.len(), d.attack.len()]
            .iter()
            .any(|&l| l != n)
    {
        return Err(ReportError::Input(format!(
            "passage chart {}: channels of unequal length or fewer than two samples",
            path.display()
        )));
    }
    let scaled = |v: &[f64], k: f64| v.iter().map(|x| x * k).collect::<Vec<_>>();
    let (q_kn, y_kn, z_mm, att) = (
        scaled(d.q, 1e-3),
        scaled(d.y, 1e-3),
        scaled(d.rise, 1e3),
        scaled(d.attack, 1e3),
    );
    let yq: Vec<Option<f64>> =
        d.y.iter()
            .zip(d.q)
            .map(|(y, q)| (*q > 0.0).then(|| y / q))
            .collect();
    let bands = unloaded_bands(d.distance, d.q);
    let w = d.wheel;
    let panel = |label: &str, l| panel_of(label, l, &bands);
    let mut yq_panel = panel("Y/Q", line(&format!("Y/Q {w}"), Ys::OptF64(&yq)));
    for &limit in d.yq_limits {
        yq_panel.levels.push(Level {
            label: format!("{limit}"),
            value: limit,
            colour: RED,
        });
    }
    let mut rise_panel = panel("Z (mm)", line(&format!("wheel rise Z{w}"), Ys::F64(&z_mm)));
    if let Some(s) = d.climb_start_s {
        let i = d.distance.partition_point(|&x| x < s).min(n - 1);
        rise_panel.marks.push(Mark {
            label: format!("climb starts, s = {s:.2} m"),
            x: s,
            y: z_mm[i],
            colour: RED,
        });
    }
    let chart = TimeChart {
        title: title.into(),
        x_label: "running distance of the wheel (m, 0 at the tongue tip)".into(),
        x: d.distance,
        x_range: d.distance[0]..d.distance[n - 1],
        size: (1000, 1100),
        panels: vec![
            panel("Q (kN)", line(&format!("Q{w}"), Ys::F64(&q_kn))),
            panel("Y (kN)", line(&format!("Y{w}"), Ys::F64(&y_kn))),
            yq_panel,
            rise_panel,
            panel(
                "attack (mrad)",
                line("wheelset yaw to the rails", Ys::F64(&att)),
            ),
        ],
    };
    write_chart_svg(&chart, path).map(|_| ())
}
