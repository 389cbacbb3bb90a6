#!/usr/bin/env python3
"""Compares two builds of furuta_benchmarks in one run: the baseline binary (e.g. built from
an earlier commit) and the candidate, alternating between them round by round so that a
change of machine load hits both alike. Prints a markdown table of the median time per
benchmark and the ratio baseline / candidate (> 1: the candidate is faster).

    python3 scripts/bench_compare.py BASELINE CANDIDATE [--rounds 6] [--min-time 0.05]
                                     [--filter REGEX] [--time cpu|real] [--json-out F]

The default filter takes the per-call families (forward, jacobians, dare, ekf, loop) and the
single 10 s runs of the real-time family; the 1000-run batch is left out (a minute per run).
"""

import argparse
import json
import statistics
import subprocess
import sys

DEFAULT_FILTER = "^(forward|jacobians|dare|ekf|loop)/|^realtime/single/run_10s"


def run(binary, flt, min_time):
    cmd = [binary, "--benchmark_format=json", "--benchmark_filter=%s" % flt,
           "--benchmark_min_time=%g" % min_time, "--benchmark_repetitions=1"]
    out = subprocess.run(cmd, check=True, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                         text=True)
    return json.loads(out.stdout)


def times(data, field):
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
    result = {}
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate":
            continue
        name = b.get("run_name", b["name"])
        result[name] = b[field] * scale[b["time_unit"]]
    return result


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("baseline")
    ap.add_argument("candidate")
    ap.add_argument("--rounds", type=int, default=6)
    ap.add_argument("--min-time", type=float, default=0.05)
    ap.add_argument("--filter", default=DEFAULT_FILTER)
    ap.add_argument("--time", choices=["cpu", "real"], default="cpu")
    ap.add_argument("--json-out")
    a = ap.parse_args()
    field = "cpu_time" if a.time == "cpu" else "real_time"
    samples = {"baseline": {}, "candidate": {}}
    for r in range(a.rounds):
        order = ["baseline", "candidate"] if r % 2 == 0 else ["candidate", "baseline"]
        for which in order:
            binary = a.baseline if which == "baseline" else a.candidate
            sys.stderr.write("round %d/%d: %s\n" % (r + 1, a.rounds, which))
            for name, t in times(run(binary, a.filter, a.min_time), field).items():
                samples[which].setdefault(name, []).append(t)
    if a.json_out:
        with open(a.json_out, "w") as f:
            json.dump(samples, f, indent=1)
    names = [n for n in samples["baseline"] if n in samples["candidate"]]
    print("| benchmark | baseline, ns | candidate, ns | baseline / candidate |")
    print("|---|---:|---:|---:|")
    ratios = []
    for n in names:
        b = statistics.median(samples["baseline"][n])
        c = statistics.median(samples["candidate"][n])
        ratios.append(b / c)
        print("| `%s` | %.4g | %.4g | %.3f |" % (n, b, c, b / c))
    if ratios:
        print("\n%d benchmarks, %d rounds each: ratio median %.3f, min %.3f, max %.3f"
              % (len(ratios), a.rounds, statistics.median(ratios), min(ratios), max(ratios)))


if __name__ == "__main__":
    main()
