"""Benchmark of issue #13: `derail evaluate` on a 1-hour, 8-wheel, 5 kHz
record written by asammdf with transposed-deflate compression (and the same
record written by npTDMS), whole process, against asammdf (npTDMS) reading
the same channels into numpy arrays in-process (`formats_baseline.py`).

Run it through `scripts/bench-formats` (venv, build, data). Every run is a
fresh process, the commands alternate (derail, baseline, derail, ...) and
the tables give medians. Peak memory is the child's maximum resident set
(getrusage), against the decoded size of the channels derail needs
(derail_io::estimate's rule: one f64 per sample and channel).
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DERAIL = ROOT / "target" / "release" / "derail"
PY = sys.executable
BASELINE = ROOT / "bench" / "formats_baseline.py"
DATA = ROOT / "bench-data"
# The synthetic record's static load and flange angle: the TDMS copy carries
# no derail metadata, so both runs are given them.
STATIC = ["--q0", "58800", "--flange-angle", "70"]


def run_rss(cmd):
    """Like run, with the child's own peak RSS from wait4."""
    start = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    out = p.stdout.read()
    err = p.stderr.read()
    _, status, ru = os.wait4(p.pid, 0)
    wall = time.perf_counter() - start
    code = os.waitstatus_to_exitcode(status)
    if code not in (0, 1):
        sys.exit(f"failed ({code}): {' '.join(map(str, cmd))}\n{err.decode()}")
    return wall, ru.ru_maxrss * 1024, out.decode(), err.decode()


def make_data(formats):
    """The benchmark records of `formats` (made on first use)."""
    DATA.mkdir(exist_ok=True)
    raw = DATA / "hour_raw.mf4"
    mf4 = DATA / "hour.mf4"
    tdms = DATA / "hour.tdms"
    wanted = [f for f, name in ((mf4, "mf4"), (tdms, "tdms")) if name in formats]
    if not raw.exists() and not all(f.exists() for f in wanted):
        print(f"generating {raw} (derail synth --benchmark, derail's MDF4 writer) ...", flush=True)
        subprocess.run([DERAIL, "synth", "--benchmark", "--out", raw], check=True, capture_output=True)
    if mf4 in wanted and not mf4.exists():
        print(f"writing {mf4} with asammdf (compression=2: transposed deflate) ...", flush=True)
        code = ("import sys; from asammdf import MDF; "
                "MDF(sys.argv[1]).save(sys.argv[2], overwrite=True, compression=2)")
        subprocess.run([PY, "-c", code, raw, mf4], check=True)
    if tdms in wanted and not tdms.exists():
        print(f"writing {tdms} with npTDMS (segments of 1e6 samples) ...", flush=True)
        code = """
import sys
from asammdf import MDF
from nptdms import TdmsWriter, ChannelObject
mdf = MDF(sys.argv[1])
names = [c.name for c in mdf.groups[0].channels]
sigs = {n: mdf.get(n).samples for n in names}
n = len(sigs[names[0]])
with TdmsWriter(sys.argv[2]) as w:
    for a in range(0, n, 1_000_000):
        w.write_segment([ChannelObject("record", k, v[a:a + 1_000_000]) for k, v in sigs.items()])
"""
        subprocess.run([PY, "-c", code, raw, tdms], check=True)
    # The uncompressed source is not benchmarked: free its page cache.
    if raw.exists():
        raw.unlink()
    return mf4, tdms


def channel_names(record):
    """The channels derail reads (time, position, forces), from its own summary."""
    out = tempfile.mkdtemp(prefix="derail-fmt-")
    run_rss([DERAIL, "evaluate", record, "--out", out, "--series", "none", "--no-hash", *STATIC])
    s = json.loads((Path(out) / "summary.json").read_text())
    return [c["column"] for c in s["config"]["channels"]], s


def bench(record, reps):
    names, s = channel_names(record)
    samples = s["input"]["samples"]
    decoded = 8 * samples * len(names)
    out = tempfile.mkdtemp(prefix="derail-fmt-")
    derail_cmd = [DERAIL, "evaluate", record, "--criteria", "rtri-dynamic", "--out", out, "--series", "none",
                  "--no-hash", "--timings", *STATIC]
    base_cmd = [PY, BASELINE, str(record), *[n for n in names if n != "time"]]
    rows = {"derail": [], "derail_read": [], "derail_rss": [], "base": [], "base_wall": [], "base_rss": []}
    for _ in range(reps):
        wall, rss, _, err = run_rss(derail_cmd)
        line = next(l for l in err.splitlines() if l.startswith("timings:"))
        rows["derail"].append(wall)
        rows["derail_read"].append(float(line.split("read ")[1].split(" s")[0]))
        rows["derail_rss"].append(rss)
        wall, rss, outp, _ = run_rss(base_cmd)
        r = json.loads(outp.strip().splitlines()[-1])
        assert r["channels"] == len(names) and r["samples"] == samples, (r, names, samples)
        rows["base"].append(r["read_s"])
        rows["base_wall"].append(wall)
        rows["base_rss"].append(rss)
    med = {k: statistics.median(v) for k, v in rows.items()}
    return names, samples, decoded, med


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--formats", default="mf4,tdms", help="comma list: mf4, tdms")
    args = ap.parse_args()
    mf4, tdms = DATA / "hour.mf4", DATA / "hour.tdms"
    for f in make_data(args.formats.split(",")):
        with open(f, "rb") as h:  # page cache: every run reads from memory
            while h.read(1 << 24):
                pass
    import asammdf, nptdms
    for record, who in [(mf4, f"asammdf {asammdf.__version__} MDF(path).select(channels)"),
                        (tdms, f"npTDMS {nptdms.__version__} TdmsFile.read(path) + channel[:]")]:
        if record.suffix[1:] not in args.formats.split(","):
            continue
        names, samples, decoded, med = bench(record, args.reps)
        size = record.stat().st_size
        print(f"\nrecord: {record.name} ({size / 1e9:.2f} GB on disk, {samples} samples x {len(names)} channels, "
              f"decoded {decoded / 1e9:.2f} GB); reps: {args.reps}\n")
        print("| what | median |")
        print("|---|---|")
        print(f"| derail evaluate --criteria rtri-dynamic --series none, whole process | {med['derail']:.3f} s |")
        print(f"| &nbsp; of which reading + checking the record | {med['derail_read']:.3f} s |")
        print(f"| {who}, in-process | {med['base']:.3f} s |")
        print(f"| &nbsp; the same, whole Python process (with imports) | {med['base_wall']:.3f} s |")
        print(f"| derail peak resident memory | {med['derail_rss'] / 1e9:.2f} GB |")
        print(f"| baseline peak resident memory | {med['base_rss'] / 1e9:.2f} GB |")
        print()
        print("| ratio | value | target |")
        print("|---|---|---|")
        print(f"| baseline read alone / derail whole evaluation | {med['base'] / med['derail']:.2f} | >= 2 |")
        print(f"| derail peak memory / decoded channels | {med['derail_rss'] / decoded:.3f} | <= 1.25 |")


if __name__ == "__main__":
    main()
