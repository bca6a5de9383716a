//! One module per subcommand.

pub mod campaign;
pub mod climb_limit;
pub mod contact;
pub mod demo;
pub mod evaluate;
pub mod limits;
pub mod presets;
pub mod report;
pub mod scenario_cli;
pub mod simulate;
pub mod sweep;
pub mod synth;
pub mod vehicle;

use std::process::ExitCode;

/// What a command found, mapped to the exit code scripts rely on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// The command succeeded and every criterion evaluated passes (exit 0).
    Pass,
    /// At least one judged criterion fails, or, with `--strict`, one could
    /// not be judged (exit 1).
    Fail,
    /// No criterion could be judged at all (exit 3): neither a pass nor a
    /// failure of the vehicle, and not bad input either.
    NotJudged,
    /// The command wrote its results, but some of its inputs could not be
    /// read (a campaign's unreadable records; exit 2).
    Incomplete,
}

impl Outcome {
    pub fn exit_code(self) -> ExitCode {
        match self {
            Outcome::Pass => ExitCode::SUCCESS,
            Outcome::Fail => ExitCode::from(1),
            Outcome::NotJudged => ExitCode::from(3),
            Outcome::Incomplete => ExitCode::from(2),
        }
    }
}
