//! `derail demo`: the main job on sample data, end to end. Writes a
//! synthetic record with known features (`derail synth`), evaluates it
//! against the paper's dynamic criterion, and leaves the result directory
//! (summary.json, events.csv, series, report) for inspection. The same
//! record is also written as ASAM MDF4 (`DIR/record.mf4`, what a DAQ
//! writes) and evaluated from that file too, so a new user sees the DAQ
//! format work; the two must agree.

use super::Outcome;
use super::evaluate::{EvaluateArgs, run_in};
use super::synth::{describe, truth_json, write};
use crate::output::result_dir::Staged;
use crate::output::series::SeriesFormat;
use anyhow::Result;
use derail_io::synth::SynthSpec;
use std::path::PathBuf;

#[derive(clap::Args, Debug, Clone)]
pub struct DemoArgs {
    /// Result directory
    #[arg(long, value_name = "DIR", default_value = "demo-out")]
    pub out: PathBuf,
    /// Criteria sets to evaluate (comma list; `all` for every built-in set)
    #[arg(
        long,
        value_name = "SET[,SET...]",
        default_value = "rtri-dynamic",
        value_delimiter = ','
    )]
    pub criteria: Vec<String>,
}

pub fn run(args: DemoArgs) -> Result<Outcome> {
    // One result directory, written whole (crate::output::result_dir).
    let out = Staged::begin(&args.out, "demo")?;
    let spec = SynthSpec::default();
    let record = out.path().join("record.parquet");
    let shown = args.out.join("record.parquet");
    let truth = write(&spec, &record)?;
    let text = serde_json::to_string_pretty(&truth_json(&spec, &truth))? + "\n";
    crate::output::atomic::write(&out.path().join("planted.json"), text.as_bytes())?;
    println!(
        "sample record: {} ({} samples at {} Hz)",
        shown.display(),
        truth.samples,
        truth.sample_rate
    );
    println!("{}\n", describe(&truth));
    let mdf_args = EvaluateArgs {
        records: vec![out.path().join("record.mf4")],
        channels: None,
        criteria: args.criteria.clone(),
        out: None,
        q0: None,
        flange_angle: None,
        yq_limit: None,
        unloaded_fraction: None,
        unloaded_newtons: None,
        static_stretch: None,
        sections: None,
        track_channel: None,
        climb_rise: derail_criteria::DEFAULT_CLIMB_RISE * 1e3,
        series: SeriesFormat::None,
        report: false,
        plots: None,
        json: false,
        no_hash: false,
        timings: false,
        strict: false,
        force: false,
        jobs: None,
    };
    let eval_args = EvaluateArgs {
        records: vec![record],
        channels: None,
        criteria: args.criteria,
        out: Some(args.out.clone()),
        q0: None,
        flange_angle: None,
        yq_limit: None,
        unloaded_fraction: None,
        unloaded_newtons: None,
        static_stretch: None,
        sections: None,
        track_channel: None,
        climb_rise: derail_criteria::DEFAULT_CLIMB_RISE * 1e3,
        series: SeriesFormat::Parquet,
        report: true,
        plots: None,
        json: false,
        no_hash: false,
        timings: false,
        strict: false,
        force: false,
        jobs: None,
    };
    let outcome = run_in(&eval_args, Some(&out), Some(&shown))?;
    write(&spec, &mdf_args.records[0])?;
    let shown_mdf = args.out.join("record.mf4");
    println!(
        "\nThe same record as ASAM MDF4, the format DAQs write ({}), evaluated from that file:\n",
        shown_mdf.display()
    );
    let mdf_outcome = run_in(&mdf_args, None, Some(&shown_mdf))?;
    if mdf_outcome != outcome {
        anyhow::bail!(
            "the MDF4 copy of the demo record was judged differently from the Parquet one"
        );
    }
    out.commit()?;
    println!("results in {}", args.out.display());
    println!(
        "\nThe demo record is built to fail the dynamic criterion: its planted pulse stays over the \
         limit longer than 15 ms ({}). Open {} in a browser.",
        if outcome == Outcome::Fail {
            "it does"
        } else {
            "unexpectedly it does not"
        },
        args.out.join("report.html").display()
    );
    Ok(Outcome::Pass)
}
