//! `derail`: safety of railway vehicles against derailment.
//!
//! A thin shell: each subcommand parses its arguments, calls the library
//! crates and writes their plain results. Exit codes: 0 every judged
//! criterion passes (or the command succeeded), 1 a judged criterion fails
//! (with `evaluate --strict` also: one could not be judged), 2 bad input or
//! usage (clap's own usage errors also exit 2), 3 `evaluate` could judge no
//! criterion at all.
//!
//! The command line is a library so that the fuzz targets (`fuzz/`) run
//! exactly the commands a user runs ([`run`]); the binary is [`main`].

mod campaign;
mod cmd;
mod numbers;
mod output;
mod plausibility;
mod progress;
mod report_input;
mod set_origin;
mod track_sections;
mod work_size;

pub use cmd::Outcome;

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};
use std::ffi::OsString;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "derail",
    version,
    about = "Safety of railway vehicles against derailment",
    long_about = "Evaluate measured or simulated wheel/rail forces against derailment criteria \
                  (Y/Q, dQ/Q0, axle sum, time duration t0, sliding means, wheel load unbalance), \
                  compute wheel/rail contact mechanics, and simulate wheel-climb derailment.\n\n\
                  Exit codes: 0 every judged criterion passes, 1 a judged criterion fails \
                  (evaluate --strict: also one that could not be judged), 2 bad input or usage, \
                  3 no criterion could be judged at all. A criterion that cannot be judged (a \
                  missing input, a value undefined throughout) is reported as NOT JUDGED with its \
                  reason, never as PASS or FAIL."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Evaluate a wheel/rail force record against derailment criteria
    Evaluate(cmd::evaluate::EvaluateArgs),
    /// Theoretical limits: Nadal (1), Weinstock (3), dQ/Q0 (2)
    Limits(cmd::limits::LimitsArgs),
    /// List the criteria presets (RTRI, EN 14363, FRA, AAR, GB/T 5599, JNR) or show one
    Presets(cmd::presets::PresetsArgs),
    /// Write a realistic sample record with known features
    Synth(cmd::synth::SynthArgs),
    /// Run the main job on sample data: synth, evaluate, report
    Demo(cmd::demo::DemoArgs),
    /// Wheel/rail contact mechanics: Hertz, creep forces, contact geometry
    Contact(cmd::contact::ContactArgs),
    /// Quasi-static wheel-climb limit (paper Figs. 2 and 3)
    ClimbLimit(cmd::climb_limit::ClimbLimitArgs),
    /// Simulate one dynamic wheelset scenario (paper Figs. 10, 11, 13)
    Simulate(cmd::scenario_cli::SimulateArgs),
    /// Run a scenario's parameter sweep in parallel
    Sweep(cmd::scenario_cli::SweepArgs),
    /// Self-contained HTML report (and SVG/PNG charts) of a results directory
    Report(cmd::report::ReportArgs),
}

/// The `derail` binary: parses the process's arguments, runs the command
/// and maps its outcome to the exit code (an error is printed, exit 2).
pub fn main() -> ExitCode {
    let matches = negative_numbers(Cli::command()).get_matches();
    let cli = match Cli::from_arg_matches(&matches) {
        Ok(cli) => cli,
        Err(e) => e.exit(),
    };
    match dispatch(cli.command) {
        Ok(outcome) => outcome.exit_code(),
        Err(err) => {
            eprintln!("error: {}", message(&err));
            ExitCode::from(2)
        }
    }
}

/// Runs one command line (`argv[0]` is the program name) as the binary
/// does, but returns instead of exiting: a usage error (and `--help`) is an
/// `Err` here, where the binary prints it and exits 2 (0 for `--help`).
pub fn run<I, T>(argv: I) -> anyhow::Result<Outcome>
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let matches = negative_numbers(Cli::command()).try_get_matches_from(argv)?;
    dispatch(Cli::from_arg_matches(&matches)?.command)
}

fn dispatch(command: Command) -> anyhow::Result<Outcome> {
    match command {
        Command::Evaluate(args) if campaign::inputs::is_campaign(&args.records) => {
            cmd::campaign::run(args)
        }
        Command::Evaluate(args) => cmd::evaluate::run(args),
        Command::Limits(args) => cmd::limits::run(args),
        Command::Presets(args) => cmd::presets::run(args),
        Command::Synth(args) => cmd::synth::run(args),
        Command::Demo(args) => cmd::demo::run(args),
        Command::Contact(args) => cmd::contact::run(args),
        Command::ClimbLimit(args) => cmd::climb_limit::run(args),
        Command::Simulate(args) => cmd::simulate::run(args),
        Command::Sweep(args) => cmd::sweep::run(args),
        Command::Report(args) => cmd::report::run(args),
    }
}

/// Every option of every subcommand takes negative numbers as values
/// (`--fn -10000`, `--wheel-radius -0.46`, `--yq-limit -1`, which is then
/// refused for its range rather than misread as an option).
fn negative_numbers(cmd: clap::Command) -> clap::Command {
    cmd.mut_args(|a| {
        if a.get_action().takes_values() {
            a.allow_negative_numbers(true)
        } else {
            a
        }
    })
    .mut_subcommands(negative_numbers)
}

/// The error and its causes, each said once: a cause whose text the message
/// already holds (a wrapper that prints its source) is not repeated.
pub fn message(err: &anyhow::Error) -> String {
    let mut text = String::new();
    for cause in err.chain() {
        let part = cause.to_string();
        if text.contains(&part) {
            continue;
        }
        if !text.is_empty() {
            text.push_str(": ");
        }
        text.push_str(&part);
    }
    final_names(&text)
}

/// A message about a file being written names its final path, not the
/// staging name it had (`.res.partial-PID/x` -> `res/x`; `output::result_dir`).
fn final_names(text: &str) -> String {
    let tag = format!(".partial-{}", std::process::id());
    let mut out = text.to_string();
    while let Some(i) = out.find(&tag) {
        out.replace_range(i..i + tag.len(), "");
        let start = out[..i]
            .rfind(|c: char| c == '/' || c.is_whitespace() || c == '"')
            .map_or(0, |k| k + 1);
        if out[start..].starts_with('.') {
            out.remove(start);
        }
    }
    out
}
