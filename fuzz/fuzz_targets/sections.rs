//! A table of test sections (`--sections`) for the zoned criteria:
//! `derail evaluate RECORD.csv --sections SECTIONS --criteria
//! en14363,gbt5599` with the options of the first byte. The table is
//! Parquet when it starts with Parquet's magic `PAR1`, else CSV; it and the
//! record are separated by a NUL (without one the record is the
//! default-named sample record). A Parquet table holds NUL bytes, so it
//! always comes with the default record.
#![no_main]

use derail_fuzz::{
    EvaluateOptions, args, evaluate, options_and_body, record_or_default, two_files, write,
};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((options, body)) = options_and_body(data) else {
        return;
    };
    let (table, record) = if body.starts_with(b"PAR1") {
        (write("sections.parquet", body), record_or_default(None))
    } else {
        let (table, record) = two_files(body);
        (write("sections.csv", table), record_or_default(record))
    };
    let extra = args(["--sections".as_ref(), table.as_os_str()]);
    evaluate(
        EvaluateOptions(options),
        &record,
        "en14363,gbt5599".as_ref(),
        &extra,
    );
});
