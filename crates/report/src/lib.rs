//! derail's reports: charts (SVG, PNG) and the self-contained HTML report
//! (`derail report DIR`, `derail evaluate --report`).
//!
//! Plots take plain data (numbers in the units their axes show, or borrowed
//! SI values with the explicit factor to the axis unit, [`decimate::Scaled`])
//! so this crate does not depend on the numerical crates: the cli crate turns
//! an evaluation into a [`ReportInput`].
//!
//! * [`write_report`] writes `report.html`: the verdict table, the
//!   configuration used, and per wheel the stacked Y, Q, Y/Q charts against
//!   time and distance with limits, exceedance runs, unloaded spans and the
//!   governing peak, zooms on the worst events, per axle the axle sum. One
//!   file, everything inline, nothing fetched.
//! * [`write_plots`] writes the same charts as SVG and PNG files.
//! * Building blocks for other charts (the simulation commands' figures):
//!   [`chart::TimeChart`] (stacked panels on one abscissa, drawn on any
//!   plotters backend by [`chart::draw_chart`]) and [`decimate`] (min/max per
//!   pixel column, every peak kept). See `docs/report.md`.
//! * [`field_plot`]: the paper's Figs. 5 and 7 over several records
//!   (`derail report DIR...`).

pub mod campaign;
pub mod chart;
pub mod climb_plot;
pub mod contact_plot;
pub mod decimate;
mod error;
pub mod field_plot;
mod format;
mod html;
mod input;
mod output;
pub mod sim_plot;
mod tables;
mod views;

pub use campaign::{
    CampaignInput, CampaignRecord, Cell, CellResult, CriterionColumn, campaign_html,
    write_campaign_page,
};
pub use contact_plot::{ContactMark, PlotError, write_contact_plot};
pub use error::ReportError;
pub use input::{
    Axis, AxleData, Exceedance, Interval, MeanSeries, Peak, ReportInput, RiseData, Series,
    SetDescription, SkippedRow, Source, VerdictRow, WheelData,
};
pub use output::{PlotFormat, report_html, write_plots, write_report};
pub use views::{ChartInfo, palette};
