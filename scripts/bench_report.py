#!/usr/bin/env python3
"""Runs furuta_benchmarks and prints markdown tables of the median times per call, with the
ratios against the baselines of the same run (docs/benchmarks.md).

    python3 scripts/bench_report.py [--binary build-bench/bench/furuta_benchmarks]
                                    [--suite dynamics|runtime|all]
                                    [--repetitions 10] [--min-time 0.1] [--time cpu|real]
                                    [--no-interleave] [--json-out raw.json]
                                    [--json-in raw.json]

--suite selects the benchmarks run: "dynamics" (the default) the generated models
(bench/furuta_benchmarks.cpp: families forward, jacobians), "runtime" the control library
(bench/runtime_benchmarks.cpp: dare, ekf, loop, realtime, batch; defaults 3 repetitions of
at least 0.5 s, and the batch benchmarks take about a minute per repetition), "all" both.
The tables printed are those of the families present in the data.

Benchmarks are named <family>/<model>/<variant> (see bench/furuta_benchmarks.cpp). Ratios
are "times faster": baseline median / variant median, so > 1 means faster than the
baseline. The repetitions of all benchmarks are randomly interleaved
(--benchmark_enable_random_interleaving), so that a change of machine load during the run
spreads over all variants instead of hitting a few. Forward dynamics is compared with SymPy's q-double-dot (parameters as numbers and
as arguments) and with RigidBodyModel's CRBA; f with both Jacobians with RigidBodyModel
(CRBA) plus forward differences. The runtime families are compared with the baselines of
bench/runtime_benchmarks.cpp: a plain fixed-point Riccati iteration (DARE), the linear
Kalman filter (EKF), CVODE alone (closed-loop sample), one worker thread (batch); the
real-time benchmarks and the batch are reported in wall time, the others per --time.
"""

import argparse
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODELS = ["single", "double", "triple"]
DOF = {"single": 2, "double": 3, "triple": 4}

FORWARD = [
    ("sympy_numbers", "SymPy q̈, parameters as numbers"),
    ("sympy_params", "SymPy q̈, parameters as arguments"),
    ("generated_dynamics", "generated `dynamics`"),
    ("generated_forward_dynamics", "generated `forward_dynamics`"),
    ("baked_dynamics", "generated `dynamics`, baked parameters"),
    ("baked_forward_dynamics", "generated `forward_dynamics`, baked parameters"),
    ("rbc_crba", "RigidBodyModel CRBA + RNEA + Cholesky"),
    ("rbc_aba", "RigidBodyModel ABA"),
    ("trig_floor", "(floor: sin and cos of the pendulum angles only)"),
]
JACOBIANS = [
    ("generated_dynamics_jacobians", "generated `dynamics_jacobians`"),
    ("baked_dynamics_jacobians", "generated `dynamics_jacobians`, baked parameters"),
    ("rbc_crba_fd", "RigidBodyModel CRBA + forward differences"),
    ("rbc_aba_fd", "RigidBodyModel ABA + forward differences"),
]
# Targets of docs/benchmarks.md, ns per call: forward dynamics, f with both Jacobians.
TARGET_FORWARD = {"single": 25, "double": 60, "triple": 110}
TARGET_JACOBIANS = {"single": 100, "double": 300, "triple": 700}
TARGET_SPEEDUP = 1.5

RUNTIME_FAMILIES = ["dare", "ekf", "loop", "realtime", "batch"]
RUNTIME_STATES = {"single": 4, "double": 6}
DARE = [
    ("fixed_point", "plain fixed-point Riccati iteration — **baseline**"),
    ("solve_dare", "`solve_dare` + K"),
    ("dlqr", "`dlqr` (K and the closed-loop eigenvalues)"),
]
EKF = [
    ("kalman", "linear `KalmanFilter` on the upright (Φ, Γ) — **baseline**"),
    ("ekf", "`ExtendedKalmanFilter` (the scenarios' EKF)"),
]
LOOP = [
    ("cvode_sample", "CVODE over T alone, replaying the run's x(k), τ(k) — **baseline**"),
    ("closed_loop_sample", "measure + EKF + LQR + `Plant::step`"),
]
REALTIME = [
    ("run_10s", "one 10 s run of `sensor-noise` (σ_v = 0.01 rad)", 10.0),
    ("scenario_sensor_noise", "`run_scenario(\"sensor-noise\")`, generated model", 30.0),
    ("scenario_sensor_noise_tape", "`run_scenario(\"sensor-noise\")`, `ProgramModel`", 30.0),
]
BATCH = [("threads1", 1), ("threads2", 2)]
BATCH_RUNS = 1000
# Targets of docs/benchmarks.md: one EKF step of the single pendulum, µs; simulated seconds
# per wall second of the 10 s LQR + EKF run.
TARGET_EKF_US = {"single": 2.0}
TARGET_REALTIME = 2000.0
WPILIB_DARE_US = 15.7  # published: 5 states, 3.6 GHz x86 (not run here)


SUITE_FILTER = {
    "dynamics": "^(forward|jacobians)/",
    "runtime": "^(%s)/" % "|".join(RUNTIME_FAMILIES),
    "all": ".",
}


def run(binary, suite, repetitions, min_time, interleave, json_out):
    cmd = [binary, "--benchmark_format=json", "--benchmark_repetitions=%d" % repetitions,
           "--benchmark_min_time=%g" % min_time, "--benchmark_report_aggregates_only=true",
           "--benchmark_filter=%s" % SUITE_FILTER[suite],
           "--benchmark_enable_random_interleaving=%s" % ("true" if interleave else "false")]
    sys.stderr.write("running: %s\n" % " ".join(cmd))
    out = subprocess.run(cmd, check=True, stdout=subprocess.PIPE, text=True)
    if json_out:
        with open(json_out, "w") as f:
            f.write(out.stdout)
    return json.loads(out.stdout)


def medians(data, field):
    """({(family, model, variant): median time in ns}, {same key: coefficient of variation})
    from the aggregates (or, for a run without repetitions, the single measurement)."""
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
    result, cv = {}, {}
    for b in data["benchmarks"]:
        parts = b.get("run_name", b["name"]).split("/")
        if len(parts) != 3:
            continue
        key = tuple(parts)
        aggregate = b.get("aggregate_name") if b.get("run_type") == "aggregate" else None
        if aggregate == "cv":
            cv[key] = b[field]
        elif aggregate == "median" or (aggregate is None and key not in result):
            result[key] = b[field] * scale[b.get("time_unit", "ns")]
    return result, cv


def fmt_ns(t):
    return "%.0f" % t if t >= 100 else "%.1f" % t


def fmt_cv(cv, key):
    return "%.1f %%" % (100 * cv[key]) if key in cv else "–"


def fmt_ratio(base, t):
    return "%.2f×" % (base / t) if base and t else "–"


def runtime_results(data, time):
    """{(family, model, variant): {"t": median ns, "cv": cv of the time, counter: median}} for
    the runtime families, and {key: error message} for the benchmarks that stopped. realtime
    and batch use the wall time, the others `time` ("cpu" or "real")."""
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
    keys = {"name", "run_name", "run_type", "repetitions", "repetition_index", "threads",
            "iterations", "real_time", "cpu_time", "time_unit", "aggregate_name",
            "aggregate_unit", "family_index", "per_family_instance_index", "error_occurred",
            "error_message", "label"}
    result, errors = {}, {}
    for b in data["benchmarks"]:
        parts = b.get("run_name", b["name"]).split("/")
        if len(parts) < 3 or parts[0] not in RUNTIME_FAMILIES:
            continue
        key = tuple(parts[:3])
        if b.get("error_occurred"):
            errors[key] = b.get("error_message", "?")
            continue
        field = "real_time" if parts[0] in ("realtime", "batch") else time + "_time"
        aggregate = b.get("aggregate_name") if b.get("run_type") == "aggregate" else None
        r = result.setdefault(key, {})
        if aggregate == "cv":
            r["cv"] = b[field]
            r["cpu_cv"] = b["cpu_time"]
        elif aggregate == "median" or (aggregate is None and "t" not in r):
            r["t"] = b[field] * scale[b.get("time_unit", "ns")]
            r["cpu"] = b["cpu_time"] * scale[b.get("time_unit", "ns")]
            r["real"] = b["real_time"] * scale[b.get("time_unit", "ns")]
            for k, v in b.items():
                if k not in keys and isinstance(v, (int, float)):
                    r[k] = v
    return result, errors


def fmt_us(t_ns):
    us = t_ns / 1e3
    return "%.0f" % us if us >= 100 else "%.1f" % us if us >= 10 else "%.2f" % us


def fmt_rcv(r):
    return "%.1f %%" % (100 * r["cv"]) if "cv" in r else "–"


def print_runtime(data, time):
    res, errors = runtime_results(data, time)
    if not res and not errors:
        return
    for key, message in sorted(errors.items()):
        print("**%s stopped: %s**" % ("/".join(key), message))
        print()

    if any(k[0] == "dare" for k in res):
        print("### DARE: the LQR design about upright, µs per solve")
        print()
        print("| model | states | variant | median µs | cv | vs fixed point | steps | "
              "K vs fixed point (relative) |")
        print("|---|---|---|---:|---:|---:|---|---:|")
        for m in RUNTIME_STATES:
            base = res.get(("dare", m, "fixed_point"), {}).get("t")
            for variant, label in DARE:
                r = res.get(("dare", m, variant))
                if not r:
                    continue
                if variant == "fixed_point":
                    steps = "%d iterations" % r.get("riccati_iterations", 0)
                elif variant == "solve_dare":
                    steps = "%d doubling + %d Newton" % (r.get("doubling_steps", 0),
                                                         r.get("newton_steps", 0))
                else:
                    steps = "as `solve_dare`"
                diff = ("%.1e" % r["K_rel_diff"]) if variant != "fixed_point" and \
                    "K_rel_diff" in r else "–"
                print("| %s | %d | %s | %s | %s | %s | %s | %s |" % (
                    m, RUNTIME_STATES[m], label, fmt_us(r["t"]), fmt_rcv(r),
                    fmt_ratio(base, r["t"]), steps, diff))
        print()
        print("For orientation: WPILib publishes %.1f µs for a 5-state DARE on a 3.6 GHz x86 "
              "(not run here)." % WPILIB_DARE_US)
        print()

    if any(k[0] == "ekf" for k in res):
        print("### One estimator sample (correct + predict), µs")
        print()
        print("| model | states | variant | median µs | cv | vs linear Kalman filter |")
        print("|---|---|---|---:|---:|---:|")
        for m in RUNTIME_STATES:
            base = res.get(("ekf", m, "kalman"), {}).get("t")
            for variant, label in EKF:
                r = res.get(("ekf", m, variant))
                if r:
                    print("| %s | %d | %s | %s | %s | %s |" % (
                        m, RUNTIME_STATES[m], label, fmt_us(r["t"]), fmt_rcv(r),
                        fmt_ratio(base, r["t"])))
        print()

    if any(k[0] == "loop" for k in res):
        print("### One closed-loop sample near upright (single pendulum), µs")
        print()
        print("| variant | median µs | cv | vs CVODE alone | real-time factor (CPU) | notes |")
        print("|---|---:|---:|---:|---:|---|")
        base = res.get(("loop", "single", "cvode_sample"), {}).get("t")
        for variant, label in LOOP:
            r = res.get(("loop", "single", variant))
            if not r:
                continue
            if variant == "cvode_sample":
                notes = "%.1f steps, %.1f right-hand sides, %.1f Jacobians per sample" % (
                    r.get("cvode_steps", 0), r.get("rhs_evals", 0), r.get("jac_evals", 0))
            else:
                notes = "of which plant %.1f µs, controller %.2f µs (clock readings)" % (
                    r.get("plant_us", 0), r.get("controller_us", 0))
            print("| %s | %s | %s | %s | %.0f× | %s |" % (
                label, fmt_us(r["t"]), fmt_rcv(r), fmt_ratio(base, r["t"]),
                r.get("realtime_factor", 0), notes))
        print()

    if any(k[0] == "realtime" for k in res):
        print("### Simulated seconds per wall second (single pendulum)")
        print()
        print("| what | simulated s per call | median wall ms | cv | real-time factor | "
              "target |")
        print("|---|---:|---:|---:|---:|---|")
        for variant, label, sim in REALTIME:
            r = res.get(("realtime", "single", variant))
            if r:
                print("| %s | %g | %.1f | %s | %.0f× | ≥ %.0f× |" % (
                    label, sim, r["t"] / 1e6, fmt_rcv(r), r.get("realtime_factor", 0),
                    TARGET_REALTIME))
        print()

    if any(k[0] == "batch" for k in res):
        print("### A batch of %d seeded 10 s runs (single pendulum)" % BATCH_RUNS)
        print()
        print("| workers | median wall s | cv | runs per s | real-time factor | "
              "speed-up vs 1 worker | process CPU / wall | runs that stayed up |")
        print("|---:|---:|---:|---:|---:|---:|---:|---:|")
        base = res.get(("batch", "single", "threads1"), {}).get("t")
        for variant, workers in BATCH:
            r = res.get(("batch", "single", variant))
            if r:
                print("| %d | %.1f | %s | %.1f | %.0f× | %s | %.2f | %d / %d |" % (
                    workers, r["t"] / 1e9, fmt_rcv(r), BATCH_RUNS / (r["t"] / 1e9),
                    r.get("realtime_factor", 0), fmt_ratio(base, r["t"]),
                    r["cpu"] / r["real"], r.get("runs_stayed_up", 0), BATCH_RUNS))
        print()

    rows = []
    for m, target in TARGET_EKF_US.items():
        r = res.get(("ekf", m, "ekf"))
        if r:
            rows.append(("one EKF step, %s pendulum" % m, "≤ %g µs" % target,
                         "%s µs" % fmt_us(r["t"]), r["t"] / 1e3 <= target))
    r = res.get(("realtime", "single", "run_10s"))
    if r:
        rows.append(("10 s LQR + EKF run (sensor noise), simulated s per wall s",
                     "≥ %.0f×" % TARGET_REALTIME, "%.0f×" % r.get("realtime_factor", 0),
                     r.get("realtime_factor", 0) >= TARGET_REALTIME))
    if rows:
        print("### Against the targets (runtime)")
        print()
        print("| quantity | target | measured | met |")
        print("|---|---|---|---|")
        for quantity, target, measured, met in rows:
            print("| %s | %s | %s | %s |" % (quantity, target, measured,
                                           "yes" if met else "**no**"))
        print()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--binary", default=os.path.join(ROOT, "build-bench", "bench",
                                                         "furuta_benchmarks"))
    parser.add_argument("--suite", choices=sorted(SUITE_FILTER), default="dynamics",
                        help="which benchmarks to run (default: dynamics)")
    parser.add_argument("--repetitions", type=int,
                        help="default 10 (dynamics, all) or 3 (runtime)")
    parser.add_argument("--min-time", type=float,
                        help="--benchmark_min_time per repetition, s (default 0.1, or 0.5 "
                             "for runtime)")
    parser.add_argument("--time", choices=["cpu", "real"], default="cpu",
                        help="which time to report (default: CPU time per iteration)")
    parser.add_argument("--no-interleave", action="store_true",
                        help="run the repetitions of each benchmark back to back")
    parser.add_argument("--json-out", help="also save the raw benchmark JSON here")
    parser.add_argument("--json-in", help="report on a saved JSON instead of running")
    o = parser.parse_args()

    if o.json_in:
        with open(o.json_in) as f:
            data = json.load(f)
    else:
        runtime = o.suite == "runtime"
        repetitions = o.repetitions if o.repetitions is not None else 3 if runtime else 10
        min_time = o.min_time if o.min_time is not None else 0.5 if runtime else 0.1
        data = run(o.binary, o.suite, repetitions, min_time, not o.no_interleave, o.json_out)
    t, cv = medians(data, o.time + "_time")
    ctx = data.get("context", {})
    print("Run %s on %s CPUs at %s MHz, load average %s; median %s time over %s repetitions."
          % (ctx.get("date", "?"), ctx.get("num_cpus", "?"), ctx.get("mhz_per_cpu", "?"),
             ", ".join("%.2f" % v for v in ctx.get("load_avg", [])) or "?", o.time,
             max([b.get("repetitions", 1) for b in data["benchmarks"]] or [1])))
    print()

    print_runtime(data, o.time)
    if any(k[0] in ("forward", "jacobians") for k in t):
        print_dynamics(t, cv)


def print_dynamics(t, cv):
    print("### Forward dynamics (q̈, or f(x, u)), ns per call")
    print()
    print("Ratios: baseline median / variant median (> 1: faster than the baseline); "
          "cv: coefficient of variation over the repetitions.")
    print()
    print("| model | DOF | variant | median ns | cv | vs SymPy (numbers) | vs SymPy (arguments) "
          "| vs RigidBodyModel CRBA |")
    print("|---|---|---|---:|---:|---:|---:|---:|")
    for m in MODELS:
        base_n = t.get(("forward", m, "sympy_numbers"))
        base_p = t.get(("forward", m, "sympy_params"))
        base_r = t.get(("forward", m, "rbc_crba"))
        for variant, label in FORWARD:
            v = t.get(("forward", m, variant))
            if v is None:
                continue
            print("| %s | %d | %s | %s | %s | %s | %s | %s |" % (
                m, DOF[m], label, fmt_ns(v), fmt_cv(cv, ("forward", m, variant)),
                fmt_ratio(base_n, v), fmt_ratio(base_p, v), fmt_ratio(base_r, v)))
    print()

    print("### f(x, u) with both Jacobians A = ∂f/∂x, B = ∂f/∂u, ns per call")
    print()
    print("| model | DOF | variant | median ns | cv | vs RigidBodyModel CRBA + differences |")
    print("|---|---|---|---:|---:|---:|")
    for m in MODELS:
        base = t.get(("jacobians", m, "rbc_crba_fd"))
        for variant, label in JACOBIANS:
            v = t.get(("jacobians", m, variant))
            if v is None:
                continue
            print("| %s | %d | %s | %s | %s | %s |" % (
                m, DOF[m], label, fmt_ns(v), fmt_cv(cv, ("jacobians", m, variant)),
                fmt_ratio(base, v)))
    print()

    print("### Against the targets")
    print()
    print("Like for like: the shipped code (parameters in a struct) against SymPy's code with "
          "the parameters as arguments, the baked code against SymPy's with numbers.")
    print()
    print("| model | quantity | target | measured | met |")
    print("|---|---|---|---|---|")
    for m in MODELS:
        rows = []
        for ours, theirs, label in (("generated_dynamics", "sympy_params", "parameters in a struct"),
                                    ("baked_dynamics", "sympy_numbers", "baked parameters")):
            v, b = t.get(("forward", m, ours)), t.get(("forward", m, theirs))
            if v and b:
                rows.append(("forward dynamics, %s: speed-up over SymPy" % label,
                             "≥ %.1f×" % TARGET_SPEEDUP, "%.2f× (%s vs %s ns)"
                             % (b / v, fmt_ns(v), fmt_ns(b)), b / v >= TARGET_SPEEDUP))
                rows.append(("forward dynamics, %s: time" % label,
                             "≤ %d ns" % TARGET_FORWARD[m], "%s ns" % fmt_ns(v),
                             v <= TARGET_FORWARD[m]))
        for ours, label in (("generated_dynamics_jacobians", "parameters in a struct"),
                            ("baked_dynamics_jacobians", "baked parameters")):
            v = t.get(("jacobians", m, ours))
            if v:
                rows.append(("f + both Jacobians, %s: time" % label,
                             "≤ %d ns" % TARGET_JACOBIANS[m], "%s ns" % fmt_ns(v),
                             v <= TARGET_JACOBIANS[m]))
        for quantity, target, measured, met in rows:
            print("| %s | %s | %s | %s | %s |" % (m, quantity, target, measured,
                                                 "yes" if met else "**no**"))


if __name__ == "__main__":
    main()
