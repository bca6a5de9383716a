//! A criteria set (TOML) judging a record:
//! `derail evaluate RECORD.csv --criteria SET.toml` with the options of the
//! first byte; the set and the record are separated by a NUL (without one
//! the record is the default-named sample record).
#![no_main]

use derail_fuzz::{
    EvaluateOptions, evaluate, options_and_body, record_or_default, two_files, write,
};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((options, body)) = options_and_body(data) else {
        return;
    };
    let (set, record) = two_files(body);
    let set = write("set.toml", set);
    let record = record_or_default(record);
    evaluate(EvaluateOptions(options), &record, set.as_os_str(), &[]);
});
