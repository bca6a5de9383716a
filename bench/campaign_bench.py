"""Issue #13 section 3 benchmark: a campaign of N records of 5 minutes
(8 wheels, 5 kHz: 1.5e6 samples, about 200 MB each) evaluated by one
`derail evaluate DIR/ --out campaign/` against the same records evaluated
one `derail evaluate RECORD --out DIR` at a time (the baseline, same
command), for Parquet and MDF4.

Reported per format (medians over --reps; singles and campaign alternate
which goes first):
* the sum of the single runs' wall times S and CPU times (user + sys);
* the campaign's wall time C, its CPU time and its peak resident memory;
* the ideal campaign time on `jobs` cores, S_cpu / jobs (the work of the
  single runs spread perfectly), and C over it (goal <= 1.1), and C against
  S / jobs (the speed-up over the single runs' wall time);
* the same campaign with --jobs 1 (the scaling from one worker to `jobs`
  under the same load, which on a shared machine says more than the
  ideal computed from CPU time);
* the re-run into the same campaign (every record unchanged: skipped).

The records are `derail synth` records (D distinct seeds, hard-linked to N
names), kept in --data (default /tmp/derail-bench-campaign), never in the
repository. The machine's load average is printed with every measurement.

Usage: python3 bench/campaign_bench.py [--records 50] [--distinct 5]
       [--reps 3] [--jobs 2] [--formats parquet,mf4] [--data DIR]
"""

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import time

DERAIL = os.path.join(os.path.dirname(__file__), "..", "target", "release", "derail")


def measure(cmd):
    """Wall [s], CPU (user + sys) [s], peak RSS [bytes], exit code."""
    t = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, ru = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t
    err = p.stderr.read().decode()
    p.stderr.close()
    code = os.waitstatus_to_exitcode(status)
    if code not in (0, 1):
        sys.exit(f"{' '.join(cmd)} exited {code}: {err}")
    return wall, ru.ru_utime + ru.ru_stime, ru.ru_maxrss * 1024, code


def make_records(data, fmt, n, distinct):
    d = os.path.join(data, fmt)
    os.makedirs(d, exist_ok=True)
    for k in range(distinct):
        src = os.path.join(data, f"seed{k}.{fmt}")
        if not os.path.exists(src):
            subprocess.run([DERAIL, "synth", "--out", src, "--duration", "300",
                            "--rate", "5000", "--axles", "4", "--seed", str(k + 1)],
                           check=True, stdout=subprocess.DEVNULL)
    for i in range(n):
        dst = os.path.join(d, f"run{i + 1:03d}.{fmt}")
        if not os.path.exists(dst):
            os.link(os.path.join(data, f"seed{i % distinct}.{fmt}"), dst)
    return d


def singles(d, out):
    wall = cpu = peak = 0.0
    for name in sorted(os.listdir(d)):
        target = os.path.join(out, "single")
        w, c, m, _ = measure([DERAIL, "evaluate", os.path.join(d, name), "--out", target])
        shutil.rmtree(target)
        wall += w
        cpu += c
        peak = max(peak, m)
    return wall, cpu, peak


def load():
    return "%.1f" % os.getloadavg()[0]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--records", type=int, default=50)
    ap.add_argument("--distinct", type=int, default=5)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--formats", default="parquet,mf4")
    ap.add_argument("--data", default="/tmp/derail-bench-campaign")
    a = ap.parse_args()
    rows = []
    for fmt in a.formats.split(","):
        d = make_records(a.data, fmt, a.records, a.distinct)
        out = os.path.join(a.data, f"out-{fmt}")
        shutil.rmtree(out, ignore_errors=True)
        os.makedirs(out)
        camp = os.path.join(out, "campaign")
        runs = []
        for rep in range(a.reps):
            order = ["singles", "campaign", "campaign1"]
            if rep % 2:
                order.reverse()
            r = {}
            for what in order:
                before = load()
                if what == "singles":
                    r["S"], r["S_cpu"], r["S_peak"] = singles(d, out)
                elif what == "campaign1":
                    r["C1"], _, r["C1_peak"], _ = measure(
                        [DERAIL, "evaluate", d + "/", "--out", camp, "--force", "--jobs", "1"])
                else:
                    r["C"], r["C_cpu"], r["C_peak"], _ = measure(
                        [DERAIL, "evaluate", d + "/", "--out", camp, "--force",
                         "--jobs", str(a.jobs)])
                r[f"load_{what}"] = f"{before}-{load()}"
            runs.append(r)
            print(f"{fmt} rep {rep + 1}: " + ", ".join(
                f"{k} {v:.2f}" if isinstance(v, float) else f"{k} {v}"
                for k, v in r.items()), flush=True)
        skip = measure([DERAIL, "evaluate", d + "/", "--out", camp, "--jobs", str(a.jobs)])
        shutil.rmtree(out)
        med = {k: statistics.median(r[k] for r in runs)
               for k in ["S", "S_cpu", "S_peak", "C", "C_cpu", "C_peak", "C1", "C1_peak"]}
        ideal = med["S_cpu"] / a.jobs
        rows.append((fmt, med, ideal, skip, [r["C"] / (r["S_cpu"] / a.jobs) for r in runs],
                     [(r["load_singles"], r["load_campaign"]) for r in runs],
                     [r["C1"] / r["C"] for r in runs]))
    print()
    print(f"{a.records} records of 5 min (1.5e6 samples x 8 wheels), {a.distinct} distinct; "
          f"--jobs {a.jobs}; medians of {a.reps} repetitions")
    print()
    print("| format | sum of single runs, wall (CPU) | campaign wall (CPU) | ideal: single CPU / jobs "
          "| campaign / ideal (runs) | campaign / (single wall / jobs) | peak memory: single, campaign "
          "| re-run, all unchanged | campaign --jobs 1 (peak) | speed-up jobs 1 / jobs (runs) "
          "| load (singles, campaign) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for fmt, m, ideal, skip, ratios, loads, scaling in rows:
        print(f"| {fmt} | {m['S']:.1f} s ({m['S_cpu']:.1f} s) | {m['C']:.1f} s ({m['C_cpu']:.1f} s) "
              f"| {ideal:.1f} s | {statistics.median(ratios):.2f} ({', '.join('%.2f' % x for x in ratios)}) "
              f"| {m['C'] / (m['S'] / a.jobs):.2f} | {m['S_peak'] / 1e6:.0f} MB, {m['C_peak'] / 1e6:.0f} MB "
              f"| {skip[0]:.1f} s | {m['C1']:.1f} s ({m['C1_peak'] / 1e6:.0f} MB) "
              f"| {statistics.median(scaling):.2f} ({', '.join('%.2f' % x for x in scaling)}) "
              f"| {'; '.join(f'{s}, {c}' for s, c in loads)} |")


if __name__ == "__main__":
    main()
