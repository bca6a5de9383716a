//! The field tests' figures over several records (`derail report DIR...`;
//! Ishida & Matsuo 1999, section 3.2.2, `docs/paper.md`):
//!
//! * [`fig7_svg`]: Fig. 7, the height of wheel rise z against the
//!   maxima of four indices, one point per record and wheel, in four panels
//!   on the paper's axes: Y/Q (0..4), the (Y/Q) sliding mean (0..2), t0 over
//!   Y/Q 0.8 (0..400 ms) and the axle sum |Y/Q| (0..3), z 0..30 mm;
//! * [`fig5_svg`]: Fig. 5, the rise z against the running distance
//!   from the climb start (0..10 m, 0..30 mm), one line per record and wheel
//!   that climbed, from the climb start to the largest rise.
//!
//! An axis grows past the paper's range when the data do, so that no point
//! is hidden. Each record has one colour, listed in a legend beside the
//! panels (squares, so a chart's circles are its points).

use crate::contact_plot::PlotError;
use plotters::prelude::*;

/// One record and wheel of Fig. 7: its largest rise (mm) and the maxima of
/// the four indices (`None` where the record does not give one: the point
/// is left out of that panel).
#[derive(Debug, Clone, PartialEq)]
pub struct Fig7Point {
    /// The record (its result directory), the series of its colour.
    pub record: String,
    /// "1R", ...
    pub wheel: String,
    pub rise_mm: f64,
    pub yq_max: Option<f64>,
    pub yq_smv_max: Option<f64>,
    /// t0 over Y/Q 0.8 (s).
    pub t0_s: Option<f64>,
    /// The axle sum |Y/Q| of the wheel's axle.
    pub axle_sum_max: Option<f64>,
}

/// One record and wheel of Fig. 5: the running distance from the climb
/// start (m) and the rise (mm), from the climb start to the largest rise.
#[derive(Debug, Clone, PartialEq)]
pub struct Fig5Curve {
    pub record: String,
    pub wheel: String,
    pub distance_m: Vec<f64>,
    pub rise_mm: Vec<f64>,
}

/// The paper's rise axis of Figs. 5 and 7 (mm).
pub const RISE_MAX_MM: f64 = 30.0;
/// The paper's distance axis of Fig. 5 (m).
pub const FIG5_DISTANCE_MAX_M: f64 = 10.0;

fn draw_err(path: &str, e: impl std::fmt::Display) -> PlotError {
    PlotError::Draw {
        path: path.to_string(),
        message: e.to_string(),
    }
}

/// The records in first-seen order, for their colours.
fn records<'a>(names: impl Iterator<Item = &'a str>) -> Vec<&'a str> {
    let mut out: Vec<&str> = Vec::new();
    for n in names {
        if !out.contains(&n) {
            out.push(n);
        }
    }
    out
}

fn colour(k: usize) -> RGBAColor {
    Palette99::pick(k).to_rgba()
}

/// An axis from 0 to the paper's `max`, or 5 % past the data's largest.
fn upper(max: f64, data: impl Iterator<Item = f64>) -> f64 {
    data.filter(|v| v.is_finite())
        .fold(max, |a, v| if v > a { v * 1.05 } else { a })
}

/// Fig. 7 as SVG text (1000 x 800 px): four panels of rise against an
/// index, one filled circle per record, wheel and defined index.
pub fn fig7_svg(title: &str, points: &[Fig7Point]) -> Result<String, PlotError> {
    let path = "Fig. 7";
    if points.is_empty() {
        return Err(PlotError::Empty {
            path: path.to_string(),
            what: "no record has a rise channel",
        });
    }
    type Pick = fn(&Fig7Point) -> Option<f64>;
    let panels: [(&str, f64, Pick); 4] = [
        ("maximum Y/Q", 4.0, |p| p.yq_max),
        ("maximum (Y/Q) sliding mean", 2.0, |p| p.yq_smv_max),
        ("t0 over Y/Q 0.8 (ms)", 400.0, |p| p.t0_s.map(|t| t * 1e3)),
        ("maximum axle sum |Y/Q|", 3.0, |p| p.axle_sum_max),
    ];
    let names = records(points.iter().map(|p| p.record.as_str()));
    let z_max = upper(RISE_MAX_MM, points.iter().map(|p| p.rise_mm));
    let mut svg = String::new();
    {
        let size = (1000 + LEGEND_WIDTH, 800);
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| draw_err(path, e))?;
        let root = root
            .titled(title, ("sans-serif", 18))
            .map_err(|e| draw_err(path, e))?;
        let (plots, side) = root.split_horizontally(1000);
        let entries: Vec<(String, RGBAColor)> = names
            .iter()
            .enumerate()
            .map(|(k, n)| (n.to_string(), colour(k)))
            .collect();
        side_legend(&side, &entries, path)?;
        for (area, (label, x_paper, pick)) in plots.split_evenly((2, 2)).iter().zip(panels) {
            let x_max = upper(x_paper, points.iter().filter_map(pick));
            let mut chart = ChartBuilder::on(area)
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(56)
                .build_cartesian_2d(0.0..x_max, 0.0..z_max)
                .map_err(|e| draw_err(path, e))?;
            chart
                .configure_mesh()
                .x_desc(label)
                .y_desc("height of wheel rise z (mm)")
                .light_line_style(WHITE)
                .draw()
                .map_err(|e| draw_err(path, e))?;
            for (k, name) in names.iter().enumerate() {
                let c = colour(k);
                let at: Vec<(f64, f64)> = points
                    .iter()
                    .filter(|p| p.record == *name)
                    .filter_map(|p| pick(p).map(|x| (x, p.rise_mm)))
                    .collect();
                chart
                    .draw_series(at.iter().map(|&xy| Circle::new(xy, 4, c.filled())))
                    .map_err(|e| draw_err(path, e))?;
            }
        }
        root.present().map_err(|e| draw_err(path, e))?;
    }
    Ok(svg)
}

/// Fig. 5 as SVG text (800 x 600 px and the legend): one line per record and wheel that
/// climbed, rise against the distance from its climb start.
pub fn fig5_svg(title: &str, curves: &[Fig5Curve]) -> Result<String, PlotError> {
    let path = "Fig. 5";
    if curves.is_empty() {
        return Err(PlotError::Empty {
            path: path.to_string(),
            what: "no wheel climbed",
        });
    }
    let names = records(curves.iter().map(|c| c.record.as_str()));
    let x_max = upper(
        FIG5_DISTANCE_MAX_M,
        curves.iter().flat_map(|c| c.distance_m.iter().copied()),
    );
    let z_max = upper(
        RISE_MAX_MM,
        curves.iter().flat_map(|c| c.rise_mm.iter().copied()),
    );
    let mut svg = String::new();
    {
        let size = (800 + LEGEND_WIDTH, 600);
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| draw_err(path, e))?;
        let (plot, side) = root.split_horizontally(800);
        let entries: Vec<(String, RGBAColor)> = curves
            .iter()
            .map(|c| {
                let k = names.iter().position(|n| *n == c.record).unwrap_or(0);
                (format!("{} {}", c.record, c.wheel), colour(k))
            })
            .collect();
        side_legend(&side, &entries, path)?;
        let mut chart = ChartBuilder::on(&plot)
            .caption(title, ("sans-serif", 18))
            .margin(16)
            .x_label_area_size(48)
            .y_label_area_size(64)
            .build_cartesian_2d(0.0..x_max, 0.0..z_max)
            .map_err(|e| draw_err(path, e))?;
        chart
            .configure_mesh()
            .x_desc("running distance from the climb start x (m)")
            .y_desc("height of wheel rise z (mm)")
            .light_line_style(WHITE)
            .draw()
            .map_err(|e| draw_err(path, e))?;
        for c in curves {
            let k = names.iter().position(|n| *n == c.record).unwrap_or(0);
            let col = colour(k);
            let xy = c.distance_m.iter().copied().zip(c.rise_mm.iter().copied());
            chart
                .draw_series(LineSeries::new(xy, col.stroke_width(2)))
                .map_err(|e| draw_err(path, e))?;
        }
        root.present().map_err(|e| draw_err(path, e))?;
    }
    Ok(svg)
}

/// Width of the legend beside the panels (px).
const LEGEND_WIDTH: u32 = 300;

/// The legend beside the panels: a square of each colour and its text, one
/// line each, as many as fit (then how many more).
fn side_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    entries: &[(String, RGBAColor)],
    path: &str,
) -> Result<(), PlotError> {
    let line = 16;
    let fit = (area.dim_in_pixel().1 as usize).saturating_sub(60) / line;
    for (i, (text, c)) in entries.iter().take(fit).enumerate() {
        let y = 50 + (i * line) as i32;
        area.draw(&Rectangle::new([(8, y), (18, y + 10)], c.filled()))
            .map_err(|e| draw_err(path, e))?;
        area.draw(&Text::new(text.clone(), (24, y - 1), ("sans-serif", 12)))
            .map_err(|e| draw_err(path, e))?;
    }
    if entries.len() > fit {
        let more = format!("... and {} more", entries.len() - fit);
        area.draw(&Text::new(
            more,
            (8, 50 + (fit * line) as i32),
            ("sans-serif", 12),
        ))
        .map_err(|e| draw_err(path, e))?;
    }
    Ok(())
}
