//! `report.html` and the standalone charts (`derail evaluate --report`,
//! `--plots DIR`): built from memory (`crate::report_input`) rather than by
//! reading the result files back.

use super::{Run, Sink};
use anyhow::{Context, Result};
use std::path::PathBuf;

pub struct ReportHtml {
    /// `DIR/report.html`, when asked for.
    pub page: Option<PathBuf>,
    /// Directory for every chart as SVG and PNG, when asked for.
    pub plots: Option<PathBuf>,
}

impl Sink for ReportHtml {
    fn write(&mut self, run: &Run) -> Result<()> {
        let source = run.provenance.file.display().to_string();
        let mut input = crate::report_input::from_evaluation(run.record, run.evaluations, &source)?;
        input.source.sha256 = run.provenance.sha256.clone();
        for (i, set) in input.sets.iter_mut().enumerate() {
            set.settings
                .insert(0, ("origin".into(), run.origin(i).describe()));
        }
        crate::report_input::add_rises(&mut input, run.record, run.rises);
        if let Some(path) = &self.page {
            derail_report::write_report(&input, path)
                .with_context(|| format!("writing {}", path.display()))?;
        }
        if let Some(dir) = &self.plots {
            let formats = [
                derail_report::PlotFormat::Svg,
                derail_report::PlotFormat::Png,
            ];
            derail_report::write_plots(&input, dir, &formats)
                .with_context(|| format!("writing charts into {}", dir.display()))?;
        }
        Ok(())
    }
}
