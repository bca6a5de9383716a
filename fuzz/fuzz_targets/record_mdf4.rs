//! A MDF4 (ASAM MDF 4.x) record through `derail evaluate RECORD.mf4 --criteria all`
//! with the options of the first byte (`derail_fuzz::EvaluateOptions`).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| derail_fuzz::record(data, "record.mf4"));
