//! The "bad input" suite of issue #11: every case runs `derail` in its own
//! directory holding the fixtures below and checks the exit code, that
//! stderr names what it must (and not what it must not), and, for a refused
//! run (exit 2), that the directory is exactly as before: nothing written,
//! no staging directory or partial file left.
//!
//! One table, grouped by the sections (`§2` work sizes, `§4`
//! nonsense, `§5` one run per result directory, `§6` messages, `§3` what
//! is judged: NOT JUDGED, --strict, exit 3, K, unloaded wheels); a case is a
//! row. A
//! case may prepare its directory (`setup`) and check more than the exit
//! code and stderr (`check`).

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

/// A case's own check of what the run left and printed.
type Check = fn(&Path, &Output) -> Result<(), String>;

struct Case {
    name: &'static str,
    section: &'static str,
    args: &'static [&'static str],
    env: &'static [(&'static str, &'static str)],
    code: i32,
    /// Each must appear in stderr.
    says: &'static [&'static str],
    /// None may appear in stderr.
    never: &'static [&'static str],
    setup: Option<fn(&Path)>,
    check: Option<Check>,
}

const fn case(
    section: &'static str,
    name: &'static str,
    args: &'static [&'static str],
    code: i32,
    says: &'static [&'static str],
) -> Case {
    Case {
        name,
        section,
        args,
        env: &[],
        code,
        says,
        never: &[],
        setup: None,
        check: None,
    }
}

impl Case {
    const fn env(mut self, env: &'static [(&'static str, &'static str)]) -> Self {
        self.env = env;
        self
    }
    const fn never(mut self, never: &'static [&'static str]) -> Self {
        self.never = never;
        self
    }
    const fn setup(mut self, f: fn(&Path)) -> Self {
        self.setup = Some(f);
        self
    }
    const fn check(mut self, f: Check) -> Self {
        self.check = Some(f);
        self
    }
}

/// Never in any message: a panic, clap's misreading of a negative number.
const ALWAYS_NEVER: &[&str] = &["panicked", "RUST_BACKTRACE", "unexpected argument '-"];

const CASES: &[Case] = &[
    // §3: a user file keeping a built-in name is recorded as that file.
    case(
        "3",
        "a user file named like a built-in set is not the built-in",
        &["evaluate", "clean.csv", "--q0", "58800", "--flange-angle", "70", "--criteria", "mine.toml", "--out", "out"],
        1,
        &[],
    )
    .setup(user_set)
    .check(origin_is_the_file),
    case(
        "3",
        "a user file's semantic error names the file",
        &["evaluate", "clean.csv", "--criteria", "dup_id.toml"],
        2,
        &["dup_id.toml", "criteria set `rtri-dynamic`", "appears twice"],
    )
    .setup(user_set),
    // §4: a set's limits out of their physical range.
    case(
        "4",
        "a set's negative constant limit",
        &["evaluate", "clean.csv", "--criteria", "neg_limit.toml"],
        2,
        &["neg_limit.toml", "criteria set `rtri-unbalance`", "criterion `k_ratio`", "key `limit`", "-1"],
    )
    .setup(user_set),
    case(
        "4",
        "a flange-angle table value below zero",
        &["evaluate", "clean.csv", "--criteria", "neg_table.toml"],
        2,
        &["neg_table.toml", "criteria set `rtri-dynamic`", "criterion `yq_t0`", "key `limit.by_flange_angle`", "value = -0.8"],
    )
    .setup(user_set),
    case(
        "4",
        "a flange angle of 200 deg in a table",
        &["evaluate", "clean.csv", "--criteria", "deg200.toml"],
        2,
        &["deg200.toml", "criteria set `rtri-dynamic`", "criterion `yq_t0`", "key `limit.by_flange_angle`", "from_deg = 200"],
    )
    .setup(user_set),
    // §4: plausibility warnings (the run goes on).
    case(
        "4",
        "a record coarser than half a duration limit",
        &["evaluate", "slow.csv", "--q0", "58800", "--flange-angle", "70", "--out", "out"],
        0,
        &["samples 0.05 s apart cannot resolve the duration limit 0.015 s of criterion `yq_t0` of set `rtri-dynamic`", "134 Hz or more"],
    )
    .check(|d, _| summary_warns(d, &["cannot resolve the duration limit 0.015 s"])),
    case(
        "4",
        "a record shorter than a duration limit",
        &["evaluate", "short.csv", "--q0", "58800", "--flange-angle", "70", "--out", "out"],
        0,
        &["the record covers 0.004 s, less than the duration limit 0.015 s of criterion `yq_t0` of set `rtri-dynamic`"],
    )
    .check(|d, _| summary_warns(d, &["less than the duration limit 0.015 s"])),
    // §3: what is judged. The synthetic record has a `curvature` column
    // (no unit in a CSV: not read), so EN 14363's five zoned criteria
    // cannot be judged; rtri-dynamic judges its 4 wheels.
    case(
        "3",
        "a set that judges nothing is not a FAIL",
        &[
            "evaluate",
            "clean.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
            "--criteria",
            "en14363",
            "--out",
            "out",
        ],
        3,
        &[],
    )
    .check(nothing_judged),
    case(
        "3",
        "--strict: not judged counts as failing",
        &[
            "evaluate",
            "clean.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
            "--criteria",
            "en14363",
            "--strict",
        ],
        1,
        &[],
    )
    .check(strict_fails),
    case(
        "3",
        "PASS over what was judged, NOT JUDGED beside it",
        &[
            "evaluate",
            "clean.csv",
            "--q0",
            "58800",
            "--yq-limit",
            "10",
            "--criteria",
            "rtri-dynamic,en14363",
            "--out",
            "out",
            "--report",
        ],
        0,
        &[],
    )
    .check(pass_beside_not_judged),
    case(
        "3",
        "--strict with a partial judgement",
        &[
            "evaluate",
            "clean.csv",
            "--q0",
            "58800",
            "--yq-limit",
            "10",
            "--criteria",
            "rtri-dynamic,en14363",
            "--strict",
        ],
        1,
        &[],
    )
    .check(strict_partial),
    case(
        "3",
        "the skip note names the unit and the channel map",
        &[
            "evaluate",
            "clean.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
            "--criteria",
            "en14363",
        ],
        3,
        &[],
    )
    .check(skip_note_says_unit),
    case(
        "3",
        "a wheel unloaded throughout fails rtri-dynamic",
        &[
            "evaluate",
            "unloaded.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
            "--out",
            "out",
        ],
        1,
        &[],
    )
    .never(&["error"])
    .check(unloaded_fails_every_set),
    case(
        "3",
        "a wheel unloaded throughout fails every set alike",
        &[
            "evaluate",
            "unloaded.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
            "--criteria",
            "all",
            "--out",
            "out",
        ],
        1,
        &[],
    )
    .never(&["error"])
    .check(unloaded_fails_every_set),
    case(
        "3",
        "K from the nominal Q0 is not judged",
        &[
            "evaluate",
            "unbalanced.csv",
            "--criteria",
            "rtri-unbalance",
            "--q0",
            "60000",
            "--out",
            "out",
        ],
        3,
        &[],
    )
    .check(k_not_judged),
    case(
        "3",
        "K from a stretch is judged",
        &[
            "evaluate",
            "unbalanced.csv",
            "--criteria",
            "rtri-unbalance",
            "--q0",
            "60000",
            "--static-stretch",
            "0:30",
            "--out",
            "out",
        ],
        1,
        &[],
    )
    .check(k_from_stretch),
    case(
        "3",
        "K from measured static loads in the channel map",
        &[
            "evaluate",
            "unbalanced.csv",
            "--channels",
            "unbalanced.toml",
            "--criteria",
            "rtri-unbalance",
            "--out",
            "out",
        ],
        1,
        &[],
    )
    .check(k_from_stretch),
    // §2: work sizes checked before anything is allocated.
    case(
        "2",
        "synth duration 1e12",
        &["synth", "--out", "z.parquet", "--duration", "1e12"],
        2,
        &["1e12 s", "memory"],
    ),
    case(
        "2",
        "synth rate 1e12",
        &["synth", "--out", "z.parquet", "--rate", "1e12"],
        2,
        &["1e12 Hz", "memory"],
    ),
    case(
        "2",
        "synth a million axles",
        &["synth", "--out", "z.parquet", "--axles", "1000000"],
        2,
        &["--axles 1000000", "1 to 1000"],
    ),
    case(
        "2",
        "synth no axle",
        &["synth", "--out", "z.parquet", "--axles", "0"],
        2,
        &["--axles 0"],
    ),
    case(
        "2",
        "synth over the memory budget",
        &[
            "synth",
            "--out",
            "z.csv",
            "--duration",
            "3600",
            "--rate",
            "5000",
            "--axles",
            "8",
        ],
        2,
        &["DERAIL_MEMORY_LIMIT=100M", "GB"],
    )
    .env(&[("DERAIL_MEMORY_LIMIT", "100M")]),
    case(
        "2",
        "synth negative duration",
        &["synth", "--out", "z.csv", "--duration", "-1"],
        2,
        &["--duration -1"],
    ),
    case(
        "2",
        "synth duration NaN",
        &["synth", "--out", "z.csv", "--duration", "NaN"],
        2,
        &["--duration NaN"],
    ),
    case(
        "2",
        "simulate time step 1e-9",
        &[
            "simulate",
            "fig10b.toml",
            "--set",
            "solver.time_step_s=1e-9",
            "--out",
            "out",
        ],
        2,
        &["fig10b.toml", "2.1e9 steps", "at most 1e8 steps"],
    ),
    case(
        "2",
        "simulate time step 1e-8",
        &[
            "simulate",
            "fig10b.toml",
            "--set",
            "solver.time_step_s=1e-8",
            "--out",
            "out",
        ],
        2,
        &["2.1e8 steps"],
    ),
    case(
        "2",
        "simulate time step 1e-12 in the file",
        &["simulate", "tiny_step.toml", "--out", "out"],
        2,
        &["tiny_step.toml", "steps of 1e-12 s"],
    ),
    case(
        "2",
        "simulate duration 1e9",
        &[
            "simulate",
            "fig10b.toml",
            "--set",
            "duration_s=1e9",
            "--out",
            "out",
        ],
        2,
        &["duration_s", "1e9 s", "3600"],
    ),
    case(
        "2",
        "simulate recorded samples past the cap",
        &[
            "simulate",
            "fig10b.toml",
            "--set",
            "solver.time_step_s=1e-6",
            "--set",
            "duration_s=60",
            "--out",
            "out",
        ],
        2,
        &["6e7 steps", "at most 2e7"],
    )
    .never(&["outside the physical range"]),
    case(
        "2",
        "simulate over the memory budget",
        &["simulate", "fig10b.toml", "--out", "out"],
        2,
        &["recorded samples", "DERAIL_MEMORY_LIMIT=1M"],
    )
    .env(&[("DERAIL_MEMORY_LIMIT", "1M")]),
    case(
        "2",
        "sweep step 1e-9",
        &["sweep", "fig13_fine.toml", "--out", "out"],
        2,
        &[
            "fig13_fine.toml",
            "running.speed_kmh",
            "at most 100000 cases",
        ],
    ),
    case(
        "2",
        "sweep of a million cases",
        &["sweep", "million.toml", "--out", "out"],
        2,
        &["1.000e6 cases", "at most 100000"],
    ),
    case(
        "2",
        "sweep over the memory budget",
        &["sweep", "fig13.toml", "--out", "out", "-j", "2"],
        2,
        &["2 runs", "DERAIL_MEMORY_LIMIT=1M"],
    )
    .env(&[("DERAIL_MEMORY_LIMIT", "1M")]),
    case(
        "2",
        "sweep no thread",
        &["sweep", "fig13.toml", "--out", "out", "-j", "0"],
        2,
        &["-j 0"],
    ),
    case(
        "2",
        "climb-limit past 100 000 points",
        &[
            "climb-limit",
            "--wheel",
            "shinkansen-70",
            "--aoa",
            "0:100:0.0001",
            "--out",
            "c.csv",
        ],
        2,
        &["100000 points"],
    ),
    // §4: nonsense refused with its range, mistakes warned about.
    case(
        "4",
        "yq limit -1 with =",
        &["evaluate", "clean.csv", "--yq-limit=-1"],
        2,
        &["--yq-limit", "above 0 to 10"],
    ),
    case(
        "4",
        "yq limit -1 as a separate value",
        &["evaluate", "clean.csv", "--yq-limit", "-1"],
        2,
        &["-1 is out of range"],
    ),
    case(
        "4",
        "yq limit 0",
        &["evaluate", "clean.csv", "--yq-limit", "0"],
        2,
        &["above 0 to 10"],
    ),
    case(
        "4",
        "yq limit 1e295",
        &["evaluate", "clean.csv", "--yq-limit", "1e295"],
        2,
        &["1e295 is out of range"],
    ),
    case(
        "4",
        "unloaded fraction 2",
        &["evaluate", "clean.csv", "--unloaded-fraction", "2"],
        2,
        &["--unloaded-fraction", "from 0 to below 1"],
    ),
    case(
        "4",
        "unloaded fraction 1",
        &["evaluate", "clean.csv", "--unloaded-fraction", "1"],
        2,
        &["below 1"],
    ),
    case(
        "4",
        "unloaded fraction -0.1",
        &["evaluate", "clean.csv", "--unloaded-fraction", "-0.1"],
        2,
        &["below 1"],
    ),
    case(
        "4",
        "unloaded newtons -5",
        &["evaluate", "clean.csv", "--unloaded-newtons", "-5"],
        2,
        &["-5 is out of range", "from 0 to 1e6"],
    ),
    case(
        "4",
        "q0 negative",
        &["evaluate", "clean.csv", "--q0", "-58800"],
        2,
        &["--q0", "above 0 to 1e6"],
    ),
    case(
        "4",
        "q0 zero",
        &["evaluate", "clean.csv", "--q0", "0"],
        2,
        &["above 0 to 1e6"],
    ),
    case(
        "4",
        "flange angle 95",
        &["evaluate", "clean.csv", "--flange-angle", "95"],
        2,
        &["--flange-angle", "below 90"],
    ),
    case(
        "4",
        "flange angle -70",
        &["evaluate", "clean.csv", "--flange-angle", "-70"],
        2,
        &["above 0 and below 90"],
    ),
    case(
        "4",
        "axle 0",
        &[
            "evaluate",
            "axle0.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
        ],
        2,
        &["axle0.csv", "\"Y0L\"", "axles are numbered from 1"],
    ),
    case(
        "4",
        "unused Y2r warned",
        &[
            "evaluate",
            "unused.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
            "--out",
            "out",
        ],
        1,
        &["warning: unused.csv: column \"Y2r\"", "column \"Y02L\""],
    )
    .check(|dir, _| summary_warns(dir, &["Y2r", "Y02L"])),
    case(
        "4",
        "Q0 a factor 1000 off",
        &[
            "evaluate",
            "clean.csv",
            "--q0",
            "58.8",
            "--flange-angle",
            "70",
            "--out",
            "out",
        ],
        1,
        &["warning: clean.csv: wheel 1L", "times Q0 = 58.8 N"],
    )
    .check(|dir, _| summary_warns(dir, &["times Q0 = 58.8 N"])),
    case(
        "4",
        "speed in km/h",
        &[
            "evaluate",
            "kmh.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
            "--out",
            "out",
        ],
        1,
        &["warning: kmh.csv: the speed reaches 300 m/s", "km/h"],
    )
    .check(|dir, _| summary_warns(dir, &["speed reaches 300 m/s"])),
    case(
        "4",
        "time in ms",
        &[
            "evaluate",
            "ms.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
        ],
        0,
        &["warning: ms.csv: the record covers", "time in ms"],
    ),
    case(
        "4",
        "no warning on a clean record",
        &[
            "evaluate",
            "clean.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
            "--out",
            "out",
        ],
        1,
        &[],
    )
    .never(&["warning"])
    .check(|dir, _| {
        let s = summary(dir)?;
        (s["warnings"] == serde_json::json!([]))
            .then_some(())
            .ok_or(format!("warnings: {}", s["warnings"]))
    }),
    case(
        "4",
        "simulate Fy 1e300",
        &[
            "simulate",
            "fig10b.toml",
            "--set",
            "loads.fy.constant_n=1e300",
            "--out",
            "out",
        ],
        2,
        &["loads.fy", "1e300 N", "+-588000 N"],
    ),
    case(
        "4",
        "simulate negative speed",
        &[
            "simulate",
            "fig10b.toml",
            "--set",
            "running.speed_kmh=-5",
            "--out",
            "out",
        ],
        2,
        &["running.speed_kmh", "-5 km/h", "1 to 800 km/h"],
    ),
    case(
        "4",
        "simulate wheelset of 1e9 kg",
        &[
            "simulate",
            "fig10b.toml",
            "--set",
            "wheelset.mass_kg=1e9",
            "--out",
            "out",
        ],
        2,
        &["wheelset.mass_kg", "100 to 20000 kg"],
    ),
    case(
        "4",
        "simulate Q0 of 5 N",
        &[
            "simulate",
            "fig10b.toml",
            "--set",
            "wheelset.static_wheel_load_n=5",
            "--out",
            "out",
        ],
        2,
        &["wheelset.static_wheel_load_n", "5 N"],
    ),
    case(
        "4",
        "simulate roll moment of dQ/Q0 = 50",
        &[
            "simulate",
            "fig10b.toml",
            "--set",
            "loads.mx.static_dq_q0=50",
            "--out",
            "out",
        ],
        2,
        &["loads.mx", "dQ/Q0 of 2"],
    ),
    case(
        "4",
        "simulate rail stiffness 1 N/m",
        &[
            "simulate",
            "fig10b.toml",
            "--set",
            "rail.vertical_stiffness_n_per_m=1",
            "--out",
            "out",
        ],
        2,
        &["rail.vertical_stiffness_n_per_m", "100000 to 1e10"],
    ),
    case(
        "4",
        "sweep of a bad base scenario",
        &[
            "sweep",
            "fig13.toml",
            "--set",
            "running.friction=5",
            "--out",
            "out",
        ],
        2,
        &["fig13.toml", "friction"],
    ),
    case(
        "4",
        "limits nadal flange angle 95",
        &["limits", "nadal", "--flange-angle", "95", "--mu", "0.3"],
        2,
        &["below 90"],
    ),
    case(
        "4",
        "limits nadal negative mu",
        &["limits", "nadal", "--flange-angle", "70", "--mu", "-0.3"],
        2,
        &["-0.3 is out of range", "coefficient of friction"],
    ),
    case(
        "4",
        "limits dq mu-left 5",
        &[
            "limits",
            "dq",
            "--flange-angle",
            "70",
            "--tread-slope",
            "1/40",
            "--mu-left",
            "5",
            "--mu-right",
            "0.3",
        ],
        2,
        &["5 is out of range"],
    ),
    case(
        "4",
        "criteria file with an out-of-order flange-angle table names the file",
        &[
            "evaluate",
            "clean.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
            "--criteria",
            "unordered_set.toml",
        ],
        2,
        &[
            "unordered_set.toml",
            "criterion `yq_t0`",
            "increasing order",
        ],
    ),
    // §5: a result directory holds exactly one run.
    case(
        "5",
        "out is a user's directory",
        &[
            "evaluate",
            "clean.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
            "--out",
            "mine",
        ],
        2,
        &["mine", "not a derail result directory"],
    ),
    case(
        "5",
        "out is a file",
        &[
            "evaluate",
            "clean.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
            "--out",
            "afile",
        ],
        2,
        &["afile", "not a directory"],
    ),
    case(
        "5",
        "out under /dev/null",
        &[
            "evaluate",
            "clean.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
            "--out",
            "/dev/null/x",
        ],
        2,
        &["/dev/null/x"],
    ),
    case(
        "5",
        "plots under /dev/null",
        &[
            "evaluate",
            "clean.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
            "--out",
            "out",
            "--report",
            "--plots",
            "/dev/null/x",
        ],
        2,
        &["/dev/null/x"],
    ),
    case(
        "5",
        "plots where a result file is",
        &[
            "evaluate",
            "clean.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
            "--out",
            "out",
            "--plots",
            "out/summary.json",
        ],
        2,
        &["summary.json"],
    ),
    case(
        "5",
        "bad record with out",
        &[
            "evaluate",
            "blank.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
            "--out",
            "out",
        ],
        2,
        &["blank.csv"],
    ),
    case(
        "5",
        "a re-run replaces the earlier run whole",
        &[
            "evaluate",
            "clean.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
            "--out",
            "res",
            "--series",
            "none",
        ],
        1,
        &["replaced the earlier derail result in res"],
    )
    .setup(earlier_result)
    .check(|dir, _| {
        let res = dir.join("res");
        for gone in ["report.html", "series.parquet"] {
            if res.join(gone).exists() {
                return Err(format!("{gone} of the earlier run is still there"));
            }
        }
        res.join("summary.json")
            .is_file()
            .then_some(())
            .ok_or("no summary.json".into())
    }),
    case(
        "5",
        "simulate into a file",
        &["simulate", "fig10b.toml", "--out", "afile"],
        2,
        &["afile", "not a directory"],
    ),
    case(
        "5",
        "simulate refused after a failed setup",
        &[
            "simulate",
            "fig10b.toml",
            "--set",
            "running.speed_kmh=0",
            "--out",
            "out",
        ],
        2,
        &["running.speed_kmh"],
    ),
    case(
        "5",
        "sweep into a user's directory",
        &["sweep", "fig13.toml", "--out", "mine"],
        2,
        &["not a derail result directory"],
    ),
    case(
        "5",
        "sweep without a sweep section",
        &["sweep", "fig10b.toml", "--out", "out"],
        2,
        &["no [sweep] section"],
    ),
    case(
        "5",
        "demo into a user's directory",
        &["demo", "--out", "mine"],
        2,
        &["not a derail result directory"],
    ),
    case(
        "5",
        "report plots under /dev/null",
        &["report", "res", "--plots", "/dev/null/x"],
        2,
        &["/dev/null/x"],
    )
    .setup(earlier_result),
    case(
        "5",
        "report plots into a user's directory",
        &["report", "res", "--plots", "mine"],
        2,
        &["not a derail result directory"],
    )
    .setup(earlier_result),
    case(
        "5",
        "report of a directory without results",
        &["report", "mine"],
        2,
        &["summary.json"],
    ),
    case(
        "5",
        "synth truth that cannot be written",
        &[
            "synth",
            "--out",
            "z.csv",
            "--duration",
            "1",
            "--truth",
            "/dev/null/t.json",
        ],
        2,
        &["/dev/null"],
    ),
    case(
        "5",
        "synth into a directory",
        &["synth", "--out", "dir.csv", "--duration", "1"],
        2,
        &["dir.csv"],
    ),
    case(
        "5",
        "climb-limit into a directory",
        &[
            "climb-limit",
            "--wheel",
            "shinkansen-70",
            "--aoa",
            "0",
            "--out",
            "mine",
        ],
        2,
        &["mine"],
    ),
    // §6: messages name the file and the place.
    case(
        "6",
        "line after a blank line",
        &[
            "evaluate",
            "blank.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
        ],
        2,
        &["blank.csv", "data row 20 (line 22 of the file)"],
    ),
    case(
        "6",
        "line after a quoted line break",
        &[
            "evaluate",
            "quoted.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
        ],
        2,
        &[
            "column \"speed\", data row 30 (line 32 of the file)",
            "\"abc\"",
        ],
    ),
    case(
        "6",
        "time not increasing after blank lines",
        &[
            "evaluate",
            "dup.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
        ],
        2,
        &[
            "data row 24 (line 27 of the file)",
            "data row 25 (line 28 of the file)",
        ],
    ),
    case(
        "6",
        "Latin-1 header",
        &["evaluate", "latin1.csv"],
        2,
        &["latin1.csv: the header (line 1)", "UTF-8"],
    )
    .never(&["data row 1"]),
    case(
        "6",
        "UTF-16 file",
        &["evaluate", "utf16.csv"],
        2,
        &["utf16.csv", "UTF-16"],
    ),
    case(
        "6",
        "Parquet file named .csv",
        &["evaluate", "parquet.csv"],
        2,
        &["parquet.csv", "Parquet file", ".parquet"],
    ),
    case(
        "6",
        "directory as input",
        &["evaluate", "dir.csv"],
        2,
        &["dir.csv: is a directory"],
    )
    .never(&["os error"]),
    case(
        "6",
        "directory without extension as input",
        &["evaluate", "mine"],
        2,
        &["mine: is a directory"],
    ),
    case(
        "6",
        "missing file",
        &["evaluate", "nothere.csv"],
        2,
        &["nothere.csv: file not found"],
    ),
    case(
        "6",
        "empty file",
        &["evaluate", "empty.csv"],
        2,
        &["empty.csv"],
    ),
    case(
        "6",
        "uneven sampling names file and set",
        &[
            "evaluate",
            "uneven.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
            "--criteria",
            "all",
        ],
        2,
        &["uneven.csv: criteria set `", "uniform sampling"],
    ),
    case(
        "6",
        "filter cut-off names file and set",
        &[
            "evaluate",
            "slow.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
            "--criteria",
            "all",
        ],
        2,
        &["slow.csv: criteria set `", "cut-off"],
    ),
    case(
        "6",
        "flange angle outside a table names the file",
        &[
            "evaluate",
            "clean.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "30",
        ],
        2,
        &["clean.csv: criteria set `rtri-dynamic`", "30.00 deg"],
    ),
    case(
        "6",
        "simulate says each message once",
        &[
            "simulate",
            "fig10b.toml",
            "--set",
            "wheelset.mass_kg=-1",
            "--out",
            "out",
        ],
        2,
        &["wheelset.mass_kg"],
    )
    .check(|_, o| once(o, "outside the physical range")),
    case(
        "6",
        "simulate model message once",
        &[
            "simulate",
            "fig10b.toml",
            "--set",
            "solver.output_every=0",
            "--out",
            "out",
        ],
        2,
        &["output every"],
    )
    .check(|_, o| once(o, "output every")),
    case(
        "6",
        "a huge number prints short",
        &["evaluate", "clean.csv", "--q0", "1e295"],
        2,
        &["1e295"],
    )
    .check(|_, o| short_stderr(o)),
    case(
        "6",
        "a huge angle prints short",
        &["limits", "nadal", "--flange-angle", "1e295", "--mu", "0.3"],
        2,
        &["1e295"],
    )
    .check(|_, o| short_stderr(o)),
    case(
        "2",
        "a FASTSIM grid past its cap is refused before it is allocated",
        &[
            "contact", "creep", "--a", "0.006", "--b", "0.004", "--fn", "80000", "--xi", "0.001",
            "--grid", "100000",
        ],
        2,
        &["FASTSIM grid size", "100000", "1..=1000"],
    )
    .check(|_, o| short_stderr(o)),
    case(
        "6",
        "negative normal force is read as a number",
        &[
            "contact",
            "hertz",
            "--wheel-radius",
            "0.46",
            "--wheel-transverse-radius",
            "inf",
            "--rail-transverse-radius",
            "0.3",
            "--fn",
            "-10000",
        ],
        2,
        &["--fn", "-10000"],
    ),
    case(
        "6",
        "negative wheel radius is read as a number",
        &[
            "contact",
            "hertz",
            "--wheel-radius",
            "-0.46",
            "--wheel-transverse-radius",
            "inf",
            "--rail-transverse-radius",
            "0.3",
            "--fn",
            "10000",
        ],
        2,
        &["curvature"],
    ),
    case(
        "6",
        "scenario key unknown",
        &[
            "simulate",
            "fig10b.toml",
            "--set",
            "running.sped_kmh=5",
            "--out",
            "out",
        ],
        2,
        &["fig10b.toml", "unknown field `sped_kmh`"],
    ),
];

/// The fixture files, made once per test run: clean records from `derail
/// synth` and copies spoiled in one known way each.
fn fixtures() -> &'static Path {
    static DIR: OnceLock<tempfile::TempDir> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        let run = |args: &[&str]| {
            let o = derail(d, args, &[]);
            assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        };
        run(&["synth", "--out", "clean.csv", "--duration", "2", "--rate", "500"]);
        run(&["synth", "--out", "clean.parquet", "--duration", "1", "--rate", "200"]);
        run(&["synth", "--out", "slow.csv", "--duration", "10", "--rate", "20"]);
        let clean = std::fs::read_to_string(d.join("clean.csv")).unwrap();
        let lines: Vec<&str> = clean.lines().collect();
        let write = |name: &str, lines: &[String]| {
            std::fs::write(d.join(name), lines.join("\n") + "\n").unwrap();
        };
        let own = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        // A blank line (line 11), then row 20 (line 22) has one field.
        let mut blank = own(&lines[..10]);
        blank.push(String::new());
        blank.extend(own(&lines[10..20]));
        blank.push("x".into());
        blank.extend(own(&lines[21..50]));
        write("blank.csv", &blank);
        // Row 3 has a quoted time with a line break; row 30 (line 32) "abc".
        let mut quoted = own(&lines[..50]);
        let (t, rest) = quoted[3].split_once(',').unwrap();
        quoted[3] = format!("\"{t}\n\",{rest}");
        quoted[30] = quoted[30].replacen("20.0", "abc", 1);
        write("quoted.csv", &quoted);
        // Two blank lines (11, 12); row 25 (line 28) repeats row 24's time.
        let mut dup = own(&lines[..10]);
        dup.extend([String::new(), String::new()]);
        dup.extend(own(&lines[10..25]));
        dup.push(lines[24].to_string());
        dup.extend(own(&lines[26..50]));
        write("dup.csv", &dup);
        let header = lines[0];
        let renamed = |from: &str, to: &str| {
            let mut v = own(&lines);
            v[0] = header.replacen(from, to, 1);
            v
        };
        write("axle0.csv", &renamed("Y1L", "Y0L"));
        // Three rows: 4 ms of record.
        write("short.csv", &own(&lines[..4]));
        // Wheel 1L unloaded at every sample (Q = 0).
        let q1l = header.split(',').position(|c| c == "Q1L").unwrap();
        let cells = |l: &str| l.split(',').map(str::to_string).collect::<Vec<_>>();
        let unloaded: Vec<String> = lines
            .iter()
            .enumerate()
            .map(|(i, l)| {
                let mut c = cells(l);
                if i > 0 {
                    c[q1l] = "0.0".into();
                }
                c.join(",")
            })
            .collect();
        write("unloaded.csv", &unloaded);
        // Left wheels 80 kN, right wheels 40 kN from start to end, Y 1 kN:
        // K = 80 / 40 = 2.000 on both axles.
        let unbalanced: Vec<String> = lines
            .iter()
            .enumerate()
            .map(|(i, l)| {
                let mut c = cells(l);
                if i > 0 {
                    for (k, name) in header.split(',').enumerate() {
                        match (name.chars().next(), name.ends_with('L')) {
                            (Some('Q'), true) => c[k] = "80000.0".into(),
                            (Some('Q'), false) => c[k] = "40000.0".into(),
                            (Some('Y'), _) => c[k] = "1000.0".into(),
                            _ => {}
                        }
                    }
                }
                c.join(",")
            })
            .collect();
        write("unbalanced.csv", &unbalanced);
        let mut map = String::from(
            "time = { column = \"time\", unit = \"s\" }\nspeed = { column = \"speed\", unit = \"m/s\" }\n[defaults]\nq0 = \"60 kN\"\nflange_angle = \"70 deg\"\n",
        );
        for axle in 1..=2 {
            for (side, load) in [("L", "80 kN"), ("R", "40 kN")] {
                map.push_str(&format!(
                    "[[wheel]]\nid = \"{axle}{side}\"\ny = {{ column = \"Y{axle}{side}\", unit = \"N\" }}\nq = {{ column = \"Q{axle}{side}\", unit = \"N\" }}\nstatic_load = \"{load}\"\n"
                ));
            }
        }
        std::fs::write(d.join("unbalanced.toml"), map).unwrap();
        let mut unused = own(&lines);
        unused[0] = format!("{header},Y2r,Y02L");
        for l in unused.iter_mut().skip(1) {
            l.push_str(",1.0,2.0");
        }
        write("unused.csv", &unused);
        // Speed column 20 m/s rewritten as 300 (km/h read as m/s).
        let kmh: Vec<String> = lines
            .iter()
            .enumerate()
            .map(|(i, l)| if i == 0 { l.to_string() } else { l.replacen(",20.0,", ",300.0,", 1) })
            .collect();
        write("kmh.csv", &kmh);
        // Distance over a time axis in ms read as s... here: a time axis
        // 1000 times too short with a distance column.
        let ms: Vec<String> = lines
            .iter()
            .enumerate()
            .map(|(i, l)| {
                if i == 0 {
                    return l.replacen("speed", "distance", 1);
                }
                let (t, rest) = l.split_once(',').unwrap();
                let (_, rest) = rest.split_once(',').unwrap();
                let t: f64 = t.parse().unwrap();
                format!("{},{},{rest}", t * 1e-3, t * 20.0)
            })
            .collect();
        write("ms.csv", &ms);
        // Every third row left out: not uniformly sampled.
        let uneven: Vec<String> = lines
            .iter()
            .enumerate()
            .filter(|(i, _)| *i == 0 || i % 3 != 0)
            .map(|(_, l)| l.to_string())
            .collect();
        write("uneven.csv", &uneven);
        let mut latin = clean.replacen("time", "time_s\u{b0}", 1).into_bytes();
        let pos = latin.windows(2).position(|w| w == [0xC2, 0xB0]).unwrap();
        latin.splice(pos..pos + 2, [0xB0]);
        std::fs::write(d.join("latin1.csv"), latin).unwrap();
        let utf16: Vec<u8> = [0xFF, 0xFE]
            .into_iter()
            .chain(lines[..20].join("\n").encode_utf16().flat_map(u16::to_le_bytes))
            .collect();
        std::fs::write(d.join("utf16.csv"), utf16).unwrap();
        std::fs::copy(d.join("clean.parquet"), d.join("parquet.csv")).unwrap();
        std::fs::write(d.join("empty.csv"), "").unwrap();
        std::fs::create_dir(d.join("dir.csv")).unwrap();
        std::fs::create_dir(d.join("mine")).unwrap();
        std::fs::write(d.join("mine/keep.txt"), "a user's file").unwrap();
        std::fs::write(d.join("afile"), "a user's file").unwrap();
        // A criteria set whose flange-angle table is out of order (a
        // semantic error: the message must name the file, not only the set).
        let presets = Path::new(env!("CARGO_MANIFEST_DIR")).join("../criteria/src/sets/presets");
        let dynamic = std::fs::read_to_string(presets.join("rtri-dynamic.toml")).unwrap();
        assert!(dynamic.contains("from_deg = 60.0"));
        let unordered = dynamic.replace("from_deg = 60.0", "from_deg = 75.0");
        std::fs::write(d.join("unordered_set.toml"), unordered).unwrap();
        // Scenarios: the repository's, and copies made too large.
        let scenarios = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
        for s in ["fig10b.toml", "fig13.toml"] {
            std::fs::copy(scenarios.join(s), d.join(s)).unwrap();
        }
        let fig13 = std::fs::read_to_string(d.join("fig13.toml")).unwrap();
        std::fs::write(d.join("fig13_fine.toml"), fig13.replace("step = 50.0", "step = 1e-9")).unwrap();
        let base = fig13.split("[sweep]").next().unwrap();
        let million = format!(
            "{base}[sweep]\n[[sweep.axis]]\nkey = \"running.speed_kmh\"\nfrom = 1.0\nto = 1000.0\nstep = 1.0\n\
             [[sweep.axis]]\nkey = \"running.attack_angle_mrad\"\nfrom = 0.0\nto = 9.99\nstep = 0.01\n"
        );
        std::fs::write(d.join("million.toml"), million).unwrap();
        let fig10b = std::fs::read_to_string(d.join("fig10b.toml")).unwrap();
        std::fs::write(
            d.join("tiny_step.toml"),
            format!("{fig10b}\n[solver]\ntime_step_s = 1e-12\n"),
        )
        .unwrap();
        dir
    })
    .path()
}

/// A result directory `res` of an earlier run with a report and series.
fn earlier_result(dir: &Path) {
    let o = derail(
        dir,
        &[
            "evaluate",
            "clean.csv",
            "--q0",
            "58800",
            "--flange-angle",
            "70",
            "--out",
            "res",
            "--report",
        ],
        &[],
    );
    assert_eq!(
        o.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(dir.join("res/report.html").is_file());
}

fn derail(dir: &Path, args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_derail"));
    c.args(args)
        .current_dir(dir)
        .env_remove("DERAIL_MEMORY_LIMIT");
    for (k, v) in env {
        c.env(k, v);
    }
    c.output().expect("run derail")
}

fn summary(dir: &Path) -> Result<serde_json::Value, String> {
    let text = std::fs::read_to_string(dir.join("out/summary.json"))
        .map_err(|e| format!("summary.json: {e}"))?;
    serde_json::from_str(&text).map_err(|e| e.to_string())
}

fn summary_warns(dir: &Path, needles: &[&str]) -> Result<(), String> {
    let s = summary(dir)?;
    let warnings = s["warnings"].as_array().ok_or("no warnings list")?;
    for n in needles {
        if !warnings
            .iter()
            .any(|w| w.as_str().is_some_and(|w| w.contains(n)))
        {
            return Err(format!("summary.json warnings lack {n:?}: {warnings:?}"));
        }
    }
    Ok(())
}

/// User criteria files: rtri-dynamic's own text under its own name, and
/// copies spoiled in one known way each.
fn user_set(d: &Path) {
    let presets = Path::new(env!("CARGO_MANIFEST_DIR")).join("../criteria/src/sets/presets");
    let dynamic = std::fs::read_to_string(presets.join("rtri-dynamic.toml")).unwrap();
    let unbalance = std::fs::read_to_string(presets.join("rtri-unbalance.toml")).unwrap();
    let write = |name: &str, text: String| std::fs::write(d.join(name), text).unwrap();
    write("mine.toml", dynamic.clone());
    let criterion = &dynamic[dynamic.find("[[criterion]]").unwrap()..];
    write("dup_id.toml", format!("{dynamic}\n{criterion}"));
    write(
        "neg_limit.toml",
        unbalance.replace("constant = 1.5", "constant = -1.0"),
    );
    write(
        "neg_table.toml",
        dynamic.replace("value = 0.8", "value = -0.8"),
    );
    write(
        "deg200.toml",
        dynamic.replace("from_deg = 70.0", "from_deg = 200.0"),
    );
}

/// The set's origin is the file: its path and the SHA-256 of its bytes
/// (computed here with a second implementation: `sha256sum`).
fn origin_is_the_file(d: &Path, o: &Output) -> Result<(), String> {
    let s = summary(d)?;
    let origin = &s["sets"][0]["origin"];
    let sum = Command::new("sha256sum")
        .arg(d.join("mine.toml"))
        .output()
        .map_err(|e| e.to_string())?;
    let expect = String::from_utf8_lossy(&sum.stdout)
        .split_whitespace()
        .next()
        .unwrap_or("")
        .to_string();
    if origin["kind"] != "file"
        || origin["path"] != "mine.toml"
        || origin["sha256"] != expect.as_str()
        || origin["shadows_builtin"] != true
    {
        return Err(format!("origin {origin}, sha256sum {expect}"));
    }
    stdout_has(o, &["from user file mine.toml", "not the built-in set"])
}

fn stdout_has(o: &Output, needles: &[&str]) -> Result<(), String> {
    let out = String::from_utf8_lossy(&o.stdout);
    match needles.iter().find(|n| !out.contains(*n)) {
        Some(n) => Err(format!("stdout lacks {n:?}:\n{out}")),
        None => Ok(()),
    }
}

fn stdout_lacks(o: &Output, needles: &[&str]) -> Result<(), String> {
    let out = String::from_utf8_lossy(&o.stdout);
    match needles.iter().find(|n| out.contains(*n)) {
        Some(n) => Err(format!("stdout has {n:?}")),
        None => Ok(()),
    }
}

/// summary.json's `result` and `counts` (judged, passed, failed, not judged).
fn counts_are(dir: &Path, result: &str, counts: [u64; 4]) -> Result<(), String> {
    let s = summary(dir)?;
    let c = &s["counts"];
    let got =
        ["judged", "passed", "failed", "not_judged"].map(|k| c[k].as_u64().unwrap_or(u64::MAX));
    if s["result"] != result || got != counts {
        return Err(format!(
            "result {} counts {c}, expected {result} {counts:?}",
            s["result"]
        ));
    }
    let statuses = s["skipped"].as_array().map_or(0, |a| {
        a.iter().filter(|v| v["status"] == "not_judged").count()
    });
    (statuses as u64 == counts[3])
        .then_some(())
        .ok_or(format!("{statuses} skipped entries say not_judged"))
}

fn nothing_judged(d: &Path, o: &Output) -> Result<(), String> {
    stdout_has(
        o,
        &["result: NOT JUDGED (no criterion could be judged: 5 not judged"],
    )?;
    stdout_lacks(o, &["PASS", "FAIL"])?;
    counts_are(d, "NOT JUDGED", [0, 0, 0, 5])?;
    (summary(d)?["pass"] == false)
        .then_some(())
        .ok_or("pass is not false".into())
}

fn strict_fails(_: &Path, o: &Output) -> Result<(), String> {
    stdout_has(
        o,
        &["result: FAIL (--strict: not judged counts as failing;"],
    )
}

fn pass_beside_not_judged(d: &Path, o: &Output) -> Result<(), String> {
    // 4 wheels judged by yq_t0 at Y/Q 10 (never exceeded), 5 not judged.
    stdout_has(
        o,
        &[
            "result: PASS (0 of 4 judged verdicts fail; 5 not judged)",
            "NOT JUDGED",
        ],
    )?;
    counts_are(d, "PASS", [4, 4, 0, 5])?;
    let s = summary(d)?;
    let statuses: Vec<&str> = s["verdicts"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|v| v["status"].as_str())
        .collect();
    (statuses == ["passed"; 4] && s["pass"] == true && s["sets"][1]["result"] == "NOT JUDGED")
        .then_some(())
        .ok_or(format!(
            "statuses {statuses:?}, pass {}, sets {}",
            s["pass"], s["sets"]
        ))?;
    let html = std::fs::read_to_string(d.join("out/report.html")).map_err(|e| e.to_string())?;
    [
        "PASS (5 not judged)",
        "<td>NOT JUDGED</td>",
        "Not judged (5:",
    ]
    .iter()
    .find(|n| !html.contains(*n))
    .map_or(Ok(()), |n| Err(format!("report.html lacks {n:?}")))
}

fn strict_partial(_: &Path, o: &Output) -> Result<(), String> {
    stdout_has(
        o,
        &[
            "result: FAIL (--strict: not judged counts as failing; 0 of 4 judged verdicts fail; 5 not judged)",
        ],
    )
}

fn skip_note_says_unit(_: &Path, o: &Output) -> Result<(), String> {
    stdout_has(
        o,
        &[
            "the file's column `curvature` is not read because the file gives no unit for it",
            "channel map",
            "[[aux]]",
        ],
    )
}

fn unloaded_fails_every_set(d: &Path, o: &Output) -> Result<(), String> {
    // Every verdict of wheel 1L fails, in every set that judges it.
    let s = summary(d)?;
    let of_1l: Vec<&serde_json::Value> = s["verdicts"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|v| v["wheel"] == "1L" && v["bogie"].is_null())
        .collect();
    if of_1l.is_empty() || of_1l.iter().any(|v| v["pass"] != false) {
        return Err(format!("verdicts of 1L: {of_1l:?}"));
    }
    let not_judged_1l = s["skipped"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|v| v["subject"] == "1L")
        .count();
    (not_judged_1l == 0)
        .then_some(())
        .ok_or("1L not judged somewhere".to_string())?;
    stdout_has(o, &["result: FAIL"])
}

fn k_not_judged(d: &Path, o: &Output) -> Result<(), String> {
    stdout_has(
        o,
        &[
            "axle 1: no measured static wheel loads; give them in the channel map or --static-stretch",
            "NOT JUDGED",
        ],
    )?;
    stdout_lacks(o, &["1.000"])?;
    counts_are(d, "NOT JUDGED", [0, 0, 0, 2])?;
    let s = summary(d)?;
    (s["axles"][0]["k_ratio"].is_null())
        .then_some(())
        .ok_or(format!("k_ratio {}", s["axles"][0]["k_ratio"]))
}

fn k_from_stretch(d: &Path, o: &Output) -> Result<(), String> {
    // 80 kN / 40 kN = 2.000 > 1.5 on both axles.
    stdout_has(o, &["2.000"])?;
    counts_are(d, "FAIL", [2, 0, 2, 0])?;
    let s = summary(d)?;
    let k: Vec<f64> = s["verdicts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v["value"].as_f64().unwrap())
        .collect();
    (k == [2.0, 2.0]).then_some(()).ok_or(format!("K {k:?}"))
}

fn once(o: &Output, needle: &str) -> Result<(), String> {
    let n = String::from_utf8_lossy(&o.stderr).matches(needle).count();
    (n == 1)
        .then_some(())
        .ok_or(format!("{needle:?} appears {n} times"))
}

fn short_stderr(o: &Output) -> Result<(), String> {
    let longest = String::from_utf8_lossy(&o.stderr)
        .split_whitespace()
        .map(str::len)
        .max()
        .unwrap_or(0);
    (longest < 40)
        .then_some(())
        .ok_or(format!("a word of {longest} characters"))
}

/// Every path under `dir` (relative), to see what a run left.
fn listing(dir: &Path) -> BTreeSet<PathBuf> {
    let mut out = BTreeSet::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() && !p.is_symlink() {
                stack.push(p.clone());
            }
            out.insert(p.strip_prefix(dir).unwrap().to_path_buf());
        }
    }
    out
}

fn copy_fixtures(to: &Path) {
    let from = fixtures();
    for p in listing(from) {
        let (src, dst) = (from.join(&p), to.join(&p));
        if src.is_dir() {
            std::fs::create_dir_all(&dst).unwrap();
        } else {
            std::fs::create_dir_all(dst.parent().unwrap()).unwrap();
            std::fs::copy(&src, &dst).unwrap();
        }
    }
}

fn run_case(c: &Case) -> Result<(), String> {
    let dir = tempfile::tempdir().unwrap();
    copy_fixtures(dir.path());
    if let Some(setup) = c.setup {
        setup(dir.path());
    }
    let before = listing(dir.path());
    let o = derail(dir.path(), c.args, c.env);
    let stderr = String::from_utf8_lossy(&o.stderr);
    let mut problems = Vec::new();
    if o.status.code() != Some(c.code) {
        problems.push(format!("exit {:?}, expected {}", o.status.code(), c.code));
    }
    for s in c.says {
        if !stderr.contains(s) {
            problems.push(format!("stderr lacks {s:?}"));
        }
    }
    for s in c.never.iter().chain(ALWAYS_NEVER) {
        if stderr.contains(s) {
            problems.push(format!("stderr has {s:?}"));
        }
    }
    let after = listing(dir.path());
    if c.code == 2 && after != before {
        let new: Vec<_> = after.symmetric_difference(&before).collect();
        problems.push(format!("a refused run changed the directory: {new:?}"));
    }
    if let Some(stale) = after
        .iter()
        .find(|p| p.to_string_lossy().contains(".partial"))
    {
        problems.push(format!("stale {}", stale.display()));
    }
    if let Some(check) = c.check
        && let Err(e) = check(dir.path(), &o)
    {
        problems.push(e);
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "§{} {}: {}\n  derail {}\n  stderr: {}",
            c.section,
            c.name,
            problems.join("; "),
            c.args.join(" "),
            stderr.trim()
        ))
    }
}

#[test]
fn bad_input_is_refused_clearly_and_leaves_nothing() {
    assert!(CASES.len() >= 60, "{} cases", CASES.len());
    fixtures();
    let failures: Vec<String> = std::thread::scope(|s| {
        let chunks: Vec<_> = CASES.chunks(CASES.len().div_ceil(4)).collect();
        let handles: Vec<_> = chunks
            .into_iter()
            .map(|chunk| {
                s.spawn(move || {
                    chunk
                        .iter()
                        .filter_map(|c| run_case(c).err())
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap())
            .collect()
    });
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n{}",
        failures.len(),
        CASES.len(),
        failures.join("\n")
    );
}

#[test]
fn every_section_has_cases() {
    for section in ["2", "3", "4", "5", "6"] {
        let n = CASES.iter().filter(|c| c.section == section).count();
        assert!(n >= 5, "§{section}: {n} cases");
    }
}
