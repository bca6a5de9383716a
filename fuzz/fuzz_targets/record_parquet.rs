//! A Parquet record through `derail evaluate RECORD.parquet --criteria all` with the
//! options of the first byte (`derail_fuzz::EvaluateOptions`).
#![no_main]

use derail_fuzz::{EvaluateOptions, evaluate, options_and_body, write};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((options, body)) = options_and_body(data) else {
        return;
    };
    let record = write("record.parquet", body);
    evaluate(EvaluateOptions(options), &record, "all".as_ref(), &[]);
});
