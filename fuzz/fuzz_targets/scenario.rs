//! A scenario file (TOML) through `derail simulate SCENARIO --out DIR`, or
//! `derail sweep SCENARIO --out DIR -j 1` when it has a `[sweep]` section
//! (bit 0 of the first byte adds `--plot`; bit 1 sends a scenario that does
//! not parse to `sweep` rather than `simulate`).
//!
//! The run is bounded: a scenario that the CLI would accept and run for
//! more than [`MAX_STEPS`] integration steps in all (every case of a sweep
//! counted, each with its own step and duration) is only parsed, set up,
//! sized and expanded into its cases, the CLI's steps before the run;
//! everything smaller runs whole, through the evaluation of its record and
//! the summary.
#![no_main]

use derail_fuzz::{args, derail, fresh_dir, options_and_body, write};
use derail_sim::dynamic::DynamicModel;
use derail_sim::scenario::Scenario;
use libfuzzer_sys::fuzz_target;

/// Integration steps (all cases of a sweep together) run per input.
const MAX_STEPS: f64 = 3000.0;
/// Cases of a sweep sized one by one (more cannot fit in the steps).
const MAX_CASES: usize = 64;

fuzz_target!(|data: &[u8]| {
    let Some((options, body)) = options_and_body(data) else {
        return;
    };
    let file = write("scenario.toml", body);
    let origin = file.display().to_string();
    let parsed = std::str::from_utf8(body)
        .ok()
        .and_then(|text| Scenario::from_toml_str(text, &origin).ok());
    let command = match &parsed {
        // Refused while it is read: the CLI stops there too.
        None if options & 2 != 0 => "sweep",
        None => "simulate",
        Some(s) if s.sweep.is_some() => "sweep",
        Some(_) => "simulate",
    };
    if parsed.is_some_and(|s| steps(&s) > MAX_STEPS) {
        return;
    }
    let out = fresh_dir("out");
    let mut argv = args([
        command.as_ref(),
        file.as_os_str(),
        "--out".as_ref(),
        out.as_os_str(),
    ]);
    if command == "sweep" {
        argv.extend(args(["-j", "1"]));
    }
    if options & 1 != 0 {
        argv.push("--plot".into());
    }
    derail(&argv, Some(&out));
});

/// The steps the CLI would integrate for `scenario`: 0 when it refuses the
/// run before integrating (model set-up, size checks), infinite past what
/// is sized here.
fn steps(scenario: &Scenario) -> f64 {
    let one = |s: &Scenario| {
        DynamicModel::new(s.config.clone())
            .and_then(|m| m.work())
            .map_or(0.0, |w| w.steps)
    };
    let base = one(scenario);
    let Some(sweep) = &scenario.sweep else {
        return base;
    };
    if base == 0.0 {
        return 0.0;
    }
    let cases = sweep.cases();
    if cases.len() > MAX_CASES {
        return f64::INFINITY;
    }
    cases
        .iter()
        .map(|c| scenario.case(c).map_or(0.0, |s| one(&s)))
        .sum()
}
