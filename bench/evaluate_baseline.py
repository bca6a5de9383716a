"""The baseline of the evaluate benchmark: derail's `rtri-turnout` evaluation
(issue #2) written as a competent numpy/pyarrow script.

Same definitions as `crates/criteria` (see its module docs), vectorised:

* unloaded where Q <= q_eps = 0.01 Q0; Y/Q on loaded samples only;
* maxima with their first index; dQ/Q0 = (Q0 - Q)/Q0 over all samples;
* exceedance runs: a sample exceeds when unloaded or Y - L Q > 0; run start and
  end interpolated on g = Y - L Q and h = Q - q_eps (the earlier crossing on
  entry, the later on exit); t0 = the longest run;
* unloaded time from interpolated crossings of h;
* sliding mean over distance (trapezoid, linear interpolation at the window
  edges, intervals loaded at both ends only, renormalised by the loaded
  length, undefined under half loaded), 2 m windows in 0.5 m steps;
* axle sum |Y/Q|_L + |Y/Q|_R where both wheels are loaded;
* K from the static loads in the file's metadata.

Usage: python evaluate_baseline.py RECORD.parquet [--json OUT.json] [--read-only]
Prints one JSON line with the timings (read_s, compute_s) on stdout.
"""

import json
import sys
import time

import numpy as np
import pyarrow.parquet as pq

Q_EPS_FRACTION = 0.01
YQ_MAX_LIMIT = 1.1
SMV_LIMIT = 0.8
AXLE_SUM_LIMIT = 1.4
T0_LIMIT_YQ = 0.8
T0_MAX_S = 0.150
K_LIMIT = 1.5
WINDOW_LENGTH = 2.0
WINDOW_STEP = 0.5
TOL = 1e-9


def wheels_of(columns):
    ids = []
    for name in columns:
        if name.startswith("Q") and name[1:-1].isdigit() and name[-1] in "LR":
            ids.append(name[1:])
    return sorted(ids, key=lambda i: (int(i[:-1]), i[-1]))


def crossing(a, b):
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.clip(a / (a - b), 0.0, 1.0)


def runs(t, s, y, q, q_eps, limit):
    """Maximal exceedance runs: (start_t, end_t, peak_yq) per run, censoring
    as derail does (a run open at the first/last sample takes its time)."""
    g = y - limit * q
    h = q - q_eps
    exceed = (h <= 0) | (g > 0)
    d = np.diff(exceed.astype(np.int8))
    enter = np.flatnonzero(d == 1) + 1  # first exceeding sample
    leave = np.flatnonzero(d == -1) + 1  # first sample after the run
    n = len(t)
    starts_t = np.empty(len(enter) + int(exceed[0]))
    firsts = np.empty_like(starts_t, dtype=np.int64)
    k = 0
    if exceed[0]:
        starts_t[0], firsts[0], k = t[0], 0, 1
    if len(enter):
        i = enter
        fg = np.where(g[i] > 0, crossing(g[i - 1], g[i]), 1.0)
        fh = np.where(h[i] <= 0, crossing(h[i - 1], h[i]), 1.0)
        f = np.minimum(fg, fh)
        starts_t[k:] = t[i - 1] + f * (t[i] - t[i - 1])
        firsts[k:] = i
    ends_t = np.empty(len(leave) + int(exceed[-1]))
    if len(leave):
        i = leave
        fg = np.where(g[i - 1] > 0, crossing(g[i - 1], g[i]), 0.0)
        fh = np.where(h[i - 1] <= 0, crossing(h[i - 1], h[i]), 0.0)
        f = np.maximum(fg, fh)
        ends_t[: len(leave)] = t[i - 1] + f * (t[i] - t[i - 1])
    if exceed[-1]:
        ends_t[-1] = t[n - 1]
    durations = ends_t - starts_t
    return starts_t, ends_t, durations


def unloaded_time(t, h):
    """Time with h = Q - q_eps <= 0, crossings interpolated."""
    a, b = h[:-1], h[1:]
    dt = np.diff(t)
    ua, ub = a <= 0, b <= 0
    part = np.zeros_like(dt)
    part[ua & ub] = dt[ua & ub]
    head = ua & ~ub
    part[head] = dt[head] * crossing(a[head], b[head])
    tail = ~ua & ub
    part[tail] = dt[tail] * (1.0 - crossing(a[tail], b[tail]))
    return float(part.sum())


def sliding_mean_max(s, yq, loaded):
    """Max of the 2 m / 0.5 m distance-weighted sliding mean (definition in
    crates/criteria/src/formulas/window.rs) and the number of windows."""
    ds = np.diff(s)
    both = loaded[:-1] & loaded[1:]
    f = np.where(loaded, yq, 0.0)
    area = np.where(both, 0.5 * (f[:-1] + f[1:]) * ds, 0.0)
    length = np.where(both, ds, 0.0)
    F = np.concatenate(([0.0], np.cumsum(area)))
    L = np.concatenate(([0.0], np.cumsum(length)))
    span = s[-1] - s[0]
    n = int(np.floor(max((span - WINDOW_LENGTH) / WINDOW_STEP, 0.0) + TOL)) + 1
    starts = s[0] + np.arange(n) * WINDOW_STEP
    ends = starts + WINDOW_LENGTH

    def at(e):
        i = np.searchsorted(s, e, side="left")  # first sample with s >= e
        i = np.clip(i, 1, len(s) - 1)
        j = i - 1
        x = e - s[j]
        ok = both[j] & (ds[j] > 0)
        with np.errstate(divide="ignore", invalid="ignore"):
            slope = np.where(ok, (f[i] - f[j]) / np.where(ds[j] > 0, ds[j], 1.0), 0.0)
        Fi = F[j] + np.where(ok, f[j] * x + 0.5 * slope * x * x, 0.0)
        Li = L[j] + np.where(ok, x, 0.0)
        return Fi, Li

    Fs, Ls = at(starts)
    Fs[starts <= s[0]] = 0.0
    Ls[starts <= s[0]] = 0.0
    Fe, Le = at(ends)
    loaded_len = Le - Ls
    frac = np.minimum(loaded_len / WINDOW_LENGTH, 1.0)
    defined = frac >= 0.5 - TOL
    with np.errstate(divide="ignore", invalid="ignore"):
        mean = np.where(defined, (Fe - Fs) / loaded_len, -np.inf)
    return (float(mean.max()) if defined.any() else None), n


def evaluate(table, meta):
    t = table.column("time").to_numpy()
    if "distance" in table.column_names:
        s = table.column("distance").to_numpy()
    else:
        v = table.column("speed").to_numpy()
        s = np.concatenate(([0.0], np.cumsum(0.5 * (v[:-1] + v[1:]) * np.diff(t))))
    out = {"wheels": {}, "axles": {}, "verdicts": []}
    loaded_of, yq_of = {}, {}
    for wid in wheels_of(table.column_names):
        y = table.column("Y" + wid).to_numpy()
        q = table.column("Q" + wid).to_numpy()
        q0 = float(meta[f"derail.q0.{wid}"])
        q_eps = Q_EPS_FRACTION * q0
        loaded = q > q_eps
        with np.errstate(divide="ignore", invalid="ignore"):
            yq = np.where(loaded, y / q, -np.inf)
        imax = int(np.argmax(yq))
        qmin = int(np.argmin(q))
        _, _, dur = runs(t, s, y, q, q_eps, T0_LIMIT_YQ)
        smv, _ = sliding_mean_max(s, yq, loaded)
        out["wheels"][wid] = {
            "yq_max": float(yq[imax]),
            "yq_max_t_s": float(t[imax]),
            "yq_max_s_m": float(s[imax]),
            "dq_q0_max": (q0 - float(q[qmin])) / q0,
            "t0_s": float(dur.max()) if len(dur) else 0.0,
            "events": int(len(dur)),
            "unloaded_s": unloaded_time(t, q - q_eps),
            "yq_smv_max": smv,
        }
        loaded_of[wid], yq_of[wid] = loaded, yq
        w = out["wheels"][wid]
        out["verdicts"] += [
            (wid, "yq_max", w["yq_max"] < YQ_MAX_LIMIT),
            (wid, "yq_smv", smv is not None and smv < SMV_LIMIT),
            (wid, "yq_t0", w["t0_s"] < T0_MAX_S),
        ]
    axles = sorted({int(w[:-1]) for w in out["wheels"]})
    for a in axles:
        l, r = f"{a}L", f"{a}R"
        both = loaded_of[l] & loaded_of[r]
        total = np.where(both, np.abs(yq_of[l]) + np.abs(yq_of[r]), -np.inf)
        i = int(np.argmax(total))
        ql, qr = float(meta[f"derail.static_load.{l}"]), float(meta[f"derail.static_load.{r}"])
        k = max(ql, qr) / min(ql, qr)
        out["axles"][str(a)] = {"sum_abs_yq_max": float(total[i]), "sum_abs_yq_max_t_s": float(t[i]), "k_ratio": k}
        out["verdicts"] += [(a, "axle_sum_yq", float(total[i]) < AXLE_SUM_LIMIT), (a, "k_ratio", k <= K_LIMIT)]
    out["pass"] = all(v[2] for v in out["verdicts"])
    out["verdicts"] = [list(v) for v in out["verdicts"]]
    return out


def main():
    path = sys.argv[1]
    read_only = "--read-only" in sys.argv
    t_start = time.perf_counter()
    table = pq.read_table(path)
    read_s = time.perf_counter() - t_start
    # derail's key-value metadata sits in the Parquet footer (not in the
    # Arrow schema); reading it costs a footer parse, counted in compute.
    if read_only:
        print(json.dumps({"read_s": read_s, "rows": table.num_rows}))
        return
    t_compute = time.perf_counter()
    kv = pq.ParquetFile(path).metadata.metadata or {}
    meta = {k.decode(): v.decode() for k, v in kv.items()}
    result = evaluate(table, meta)
    compute_s = time.perf_counter() - t_compute
    if "--json" in sys.argv:
        with open(sys.argv[sys.argv.index("--json") + 1], "w") as f:
            json.dump(result, f, indent=1)
    print(json.dumps({"read_s": read_s, "compute_s": compute_s, "total_s": time.perf_counter() - t_start}))


if __name__ == "__main__":
    main()
