//! A wheel or rail profile file through `derail contact geometry --wheel W
//! --rail R --y Y:Y:1`, the other profile being the Manchester benchmark's
//! (S1002 wheel, UIC60 rail, `tests/data/contact`). One shift per input: a
//! pose takes about 40 ms (0.15 s under the sanitizer).
//!
//! First byte: bits 0-1 the file: 0 a SIMPACK wheel `.prw`, 1 a SIMPACK
//! rail `.prr`, 2 a two-column wheel, 3 a two-column rail; bit 2
//! `--load 10000` (the elastic pose, Hertz patches); bit 3 `--csv`; bit 4
//! `--plot FILE.svg`; bit 5 `--yaw-per-mm 0.0024`; bit 6 the rail cant of
//! the Manchester case, `--rail-cant 0.025`; bit 7 the shift: 7 mm (flange
//! contact on the left wheel) instead of 0.
#![no_main]

use derail_fuzz::{args, derail, options_and_body, write};
use libfuzzer_sys::fuzz_target;

const S1002: &[u8] = include_bytes!("../../tests/data/contact/MBench_S1002_v3.prw");
const UIC60: &[u8] = include_bytes!("../../tests/data/contact/MBench_UIC60_v3.prr");

fuzz_target!(|data: &[u8]| {
    let Some((options, body)) = options_and_body(data) else {
        return;
    };
    let (file, wheel) = match options & 3 {
        0 => ("profile.prw", true),
        1 => ("profile.prr", false),
        2 => ("wheel.txt", true),
        _ => ("rail.txt", false),
    };
    let fuzzed = write(file, body);
    let other = if wheel {
        write("other.prr", UIC60)
    } else {
        write("other.prw", S1002)
    };
    let (w, r) = if wheel {
        (&fuzzed, &other)
    } else {
        (&other, &fuzzed)
    };
    let mut argv = args([
        "contact".as_ref(),
        "geometry".as_ref(),
        "--wheel".as_ref(),
        w.as_os_str(),
        "--rail".as_ref(),
        r.as_os_str(),
        "--y".as_ref(),
        if options & 128 != 0 { "7:7:1" } else { "0:0:1" }.as_ref(),
    ]);
    if options & 4 != 0 {
        argv.extend(args(["--load", "10000"]));
    }
    if options & 8 != 0 {
        argv.push("--csv".into());
    }
    if options & 16 != 0 {
        argv.push("--plot".into());
        argv.push(derail_fuzz::scratch().join("contact.svg").into());
    }
    if options & 32 != 0 {
        argv.extend(args(["--yaw-per-mm", "0.0024"]));
    }
    if options & 64 != 0 {
        argv.extend(args(["--rail-cant", "0.025"]));
    }
    derail(&argv, None);
});
