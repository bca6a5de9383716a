//! A channel map (TOML) and the record it maps:
//! `derail evaluate RECORD.csv --channels MAP.toml --criteria all` with the
//! options of the first byte; the map and the record are separated by a NUL
//! (without one the record is the default-named sample record).
#![no_main]

use derail_fuzz::{
    EvaluateOptions, args, evaluate, options_and_body, record_or_default, two_files, write,
};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((options, body)) = options_and_body(data) else {
        return;
    };
    let (map, record) = two_files(body);
    let map = write("map.toml", map);
    let record = record_or_default(record);
    let extra = args(["--channels".as_ref(), map.as_os_str()]);
    evaluate(EvaluateOptions(options), &record, "all".as_ref(), &extra);
});
