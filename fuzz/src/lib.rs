//! What every fuzz target shares: a scratch directory per process, the
//! input cut into the files a user would give, and the `derail` command
//! line run exactly as a user runs it (`derail_cli::run`, the function the
//! binary calls), so that a reader which accepts garbage that then breaks
//! the evaluation, a sink or the report is caught too.
//!
//! Input layout of the targets that take options: the first byte holds
//! option bits ([`EvaluateOptions`]), the rest is the file; targets that
//! take two files separate them by the first NUL byte (text formats never
//! hold one). `scripts/fuzz` writes the seeds in this layout.
//!
//! Invariants checked beside "no panic, no abort, no hang, no unbounded
//! allocation" (libFuzzer's own): a run that fails leaves no result
//! directory and no staging directory behind (issue #11 §5), and its
//! message is not empty.

use std::ffi::{OsStr, OsString};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// The scratch directory of this process: `$TMPDIR/derail-fuzz-<pid>`
/// (`scripts/fuzz` points TMPDIR at a RAM disk and removes it afterwards).
pub fn scratch() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = std::env::temp_dir().join(format!("derail-fuzz-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("scratch directory");
        dir
    })
}

/// Writes `bytes` to the scratch file `name` and returns its path.
pub fn write(name: &str, bytes: &[u8]) -> PathBuf {
    let path = scratch().join(name);
    std::fs::write(&path, bytes).expect("scratch file");
    path
}

/// A scratch path that does not exist (a result directory to be written).
pub fn fresh_dir(name: &str) -> PathBuf {
    let path = scratch().join(name);
    if path.exists() {
        std::fs::remove_dir_all(&path).expect("old result directory");
    }
    path
}

/// The option byte and the rest; `None` for an empty input.
pub fn options_and_body(data: &[u8]) -> Option<(u8, &[u8])> {
    data.split_first().map(|(o, rest)| (*o, rest))
}

/// The two files of a two-file input: before and after the first NUL;
/// without one the second is `None` (the target uses its default file).
pub fn two_files(body: &[u8]) -> (&[u8], Option<&[u8]>) {
    match body.iter().position(|b| *b == 0) {
        Some(i) => (&body[..i], Some(&body[i + 1..])),
        None => (body, None),
    }
}

/// Runs `derail ARGS...`; returns whether it succeeded (exit 0 or 1).
/// A failure must leave nothing in `out` (when given) and say why.
pub fn derail(args: &[OsString], out: Option<&Path>) -> bool {
    let argv = std::iter::once(OsString::from("derail")).chain(args.iter().cloned());
    let result = derail_cli::run(argv);
    if std::env::var_os("DERAIL_FUZZ_DEBUG").is_some() {
        // Triage: what ran and how it ended (`DERAIL_FUZZ_DEBUG=1 TARGET FILE`).
        let end = match &result {
            Ok(outcome) => format!("{outcome:?}"),
            Err(e) => format!("error: {}", derail_cli::message(e)),
        };
        eprintln!("derail {args:?}\n  -> {end}");
    }
    match result {
        Ok(_) => true,
        Err(err) => {
            let message = derail_cli::message(&err);
            assert!(!message.trim().is_empty(), "an error without a message");
            if let Some(out) = out {
                assert!(
                    !out.exists(),
                    "a failed run left {} behind: {message}",
                    out.display()
                );
                assert_no_staging(out);
            }
            false
        }
    }
}

/// No `.NAME.partial-*` staging directory beside `out`.
fn assert_no_staging(out: &Path) {
    let (Some(parent), Some(name)) = (out.parent(), out.file_name()) else {
        return;
    };
    let prefix = format!(".{}.partial", name.to_string_lossy());
    let left: Vec<String> = std::fs::read_dir(parent)
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with(&prefix))
        .collect();
    assert!(left.is_empty(), "staging left behind: {left:?}");
}

/// Arguments from string slices and paths.
pub fn args<I, T>(items: I) -> Vec<OsString>
where
    I: IntoIterator<Item = T>,
    T: Into<OsString>,
{
    items.into_iter().map(Into::into).collect()
}

/// The options of `derail evaluate` a target's option byte turns on.
///
/// bit 0: `--q0 60000 --flange-angle 70` (a CSV has no metadata for them);
/// bit 1: `--out DIR` (summary.json, events.csv, comparison.csv, series);
/// bit 2: with `--out`: `--series csv`, without: `--json`;
/// bit 3: with `--out`: `--report`;
/// bit 4: `--static-stretch 0:0.5`;
/// bit 5: `--unloaded-newtons 500 --yq-limit 0.8`;
/// bit 6: for `--criteria all`: the paper's sets only (`rtri-dynamic,
///   rtri-quasistatic,rtri-unbalance`), which judge records too short or
///   too slowly sampled for the windows and filters of the other presets
///   (those make the whole run an error);
/// bit 7: with `--report`: `--plots DIR/plots` (SVG and PNG charts), only
///   when `DERAIL_FUZZ_PLOTS` is set: a PNG chart takes a second, so
///   `scripts/fuzz` replays each corpus with them after fuzzing.
#[derive(Debug, Clone, Copy)]
pub struct EvaluateOptions(pub u8);

impl EvaluateOptions {
    fn bit(self, n: u8) -> bool {
        self.0 & (1 << n) != 0
    }

    /// `derail evaluate RECORD --criteria CRITERIA` with the options;
    /// returns the arguments and the result directory, if any.
    pub fn argv(self, record: &Path, criteria: &OsStr) -> (Vec<OsString>, Option<PathBuf>) {
        let criteria = match criteria.to_str() {
            Some("all") if self.bit(6) => "rtri-dynamic,rtri-quasistatic,rtri-unbalance".as_ref(),
            _ => criteria,
        };
        let mut argv = args(["evaluate".as_ref(), record.as_os_str()]);
        argv.extend(args(["--criteria".as_ref(), criteria]));
        if self.bit(0) {
            argv.extend(args(["--q0", "60000", "--flange-angle", "70"]));
        }
        let out = self.bit(1).then(|| fresh_dir("out"));
        match &out {
            Some(dir) => {
                argv.extend(args(["--out".as_ref(), dir.as_os_str()]));
                if self.bit(2) {
                    argv.extend(args(["--series", "csv"]));
                }
                if self.bit(3) {
                    argv.push("--report".into());
                    if self.bit(7) && std::env::var_os("DERAIL_FUZZ_PLOTS").is_some() {
                        argv.push("--plots".into());
                        argv.push(dir.join("plots").into());
                    }
                }
            }
            None if self.bit(2) => argv.push("--json".into()),
            None => {}
        }
        if self.bit(4) {
            argv.extend(args(["--static-stretch", "0:0.5"]));
        }
        if self.bit(5) {
            argv.extend(args(["--unloaded-newtons", "500", "--yq-limit", "0.8"]));
        }
        (argv, out)
    }
}

/// `derail evaluate` of `record` against `criteria` (`all`, names or a
/// file) with the options of `options` and `extra` arguments (a channel
/// map, a sections table).
pub fn evaluate(
    options: EvaluateOptions,
    record: &Path,
    criteria: &OsStr,
    extra: &[OsString],
) -> bool {
    let (mut argv, out) = options.argv(record, criteria);
    argv.extend(extra.iter().cloned());
    derail(&argv, out.as_deref())
}

/// A record file through `derail evaluate RECORD --criteria all`: the
/// input's first byte holds the options ([`EvaluateOptions`]), the rest is
/// the file, written as `name` (its extension picks the reader).
pub fn record(data: &[u8], name: &str) {
    let Some((options, body)) = options_and_body(data) else {
        return;
    };
    let path = write(name, body);
    evaluate(EvaluateOptions(options), &path, "all".as_ref(), &[]);
}

/// A small record in the default channel names (2 axles, 1 s at 100 Hz:
/// `derail synth --duration 1 --rate 100`, numbers cut to 5 digits): the
/// record of the targets that fuzz another file (channel maps, criteria
/// sets, sections) when the input brings none.
pub const DEFAULT_RECORD_CSV: &[u8] = include_bytes!("default_record.csv");

/// The record part of a two-file input written as `record.csv`: the
/// input's own, or [`DEFAULT_RECORD_CSV`].
pub fn record_or_default(record: Option<&[u8]>) -> PathBuf {
    write("record.csv", record.unwrap_or(DEFAULT_RECORD_CSV))
}
