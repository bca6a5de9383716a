"""Benchmark of issue #7: `derail evaluate --criteria all` (every built-in
preset: the four RTRI sets, EN 14363, FRA Tier II, AAR Chapter XI, GB/T 5599,
JNR inverse-time) against the single `rtri-dynamic` set, on the 1-hour,
8-wheel, 5 kHz record of issue #2 (`bench-data/hour.parquet`).

Run it through `scripts/bench-presets`. Each run is a fresh process; runs of
the two commands are counterbalanced (A B B A ...) so that machine noise and
order effects hit both alike; the table
gives medians of the wall time (what the user waits for, read included) and
of the evaluation phase alone (`--timings`), and their ratios. The target is
all / rtri-dynamic < 3 on the wall time. A section table (`--sections`) puts
the run in every EN 14363 / GB/T 5599 zone, so the zoned criteria are judged.
"""

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DERAIL = ROOT / "target" / "release" / "derail"


def sections_table(path, length_m):
    """Test sections over the whole run, so that EN 14363's and GB/T 5599's
    zoned criteria are all judged (the benchmark record has no curvature
    channel): per kilometre 500 m tangent, then 150 m each of R 1500, 500,
    300 and 50 m of R 200 (zones 2, 3, 4 and below 250 m)."""
    pattern = [(500, None), (150, 1500), (150, 500), (150, 300), (50, 200)]
    rows, s = ["start_m,end_m,radius_m"], 0.0
    while s < length_m:
        for length, radius in pattern:
            rows.append(f"{s},{s + length},{'' if radius is None else radius}")
            s += length
    path.write_text("\n".join(rows) + "\n")


def run(record, criteria, out, sections):
    cmd = [str(DERAIL), "evaluate", str(record), "--criteria", criteria,
           "--series", "none", "--no-hash", "--timings", "--out", str(out),
           "--sections", str(sections)]
    start = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - start
    if p.returncode not in (0, 1):
        sys.exit(f"failed: {' '.join(cmd)}\n{p.stderr}")
    line = next(l for l in p.stderr.splitlines() if l.startswith("timings:"))
    fields = dict(x.strip().split(" ", 1) for x in line[len("timings:"):].split(",")[:4])
    return wall, float(fields["evaluate"].split()[0]), float(fields["read"].split()[0])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--record", default=str(ROOT / "bench-data" / "hour.parquet"))
    ap.add_argument("--reps", type=int, default=6)
    args = ap.parse_args()
    record = Path(args.record)
    if not record.exists():
        sys.exit(f"{record} is missing: make it with `derail synth --benchmark --out {record}`")
    sets = ["rtri-dynamic", "all"]
    times = {s: [] for s in sets}
    with tempfile.TemporaryDirectory() as tmp:
        sections = Path(tmp) / "sections.csv"
        sections_table(sections, 20.0 * 3600 + 1000)  # synth --benchmark: 1 h at 20 m/s
        run(record, "rtri-dynamic", Path(tmp) / "warm", sections)  # page cache
        # Counterbalanced (A B B A A B ...): each command follows the other
        # as often as itself. On this project's VM a read right after the
        # other command's run is reproducibly faster or slower (the kernel's
        # handling of the memory the previous process freed), and plain
        # alternation put that bias on one command only.
        for i in range(args.reps):
            for s in (sets if i % 2 == 0 else sets[::-1]):
                times[s].append(run(record, s, Path(tmp) / f"{s}-{i}", sections))
                print(f"rep {i + 1} {s}: wall {times[s][-1][0]:.2f} s", file=sys.stderr)
    med = {s: [statistics.median(t[k] for t in times[s]) for k in range(3)] for s in sets}
    print(f"record: {record} ({record.stat().st_size / 1e9:.2f} GB), {args.reps} runs each, medians\n")
    print("| criteria | wall [s] | read [s] | evaluate [s] |")
    print("|---|---|---|---|")
    for s in sets:
        w, e, r = med[s]
        print(f"| `{s}` | {w:.2f} | {r:.2f} | {e:.2f} |")
    w_ratio = med["all"][0] / med["rtri-dynamic"][0]
    e_ratio = med["all"][1] / med["rtri-dynamic"][1]
    print(f"\nall / rtri-dynamic: wall {w_ratio:.2f}x (target < 3: {'met' if w_ratio < 3 else 'NOT met'}), "
          f"evaluation phase alone {e_ratio:.2f}x")


if __name__ == "__main__":
    main()
