#!/usr/bin/env python3
"""Generation and compile times (docs/benchmarks.md).

For 1..5 pendulum links (2..6 degrees of freedom), in one run:
  - the whole-process wall time of `furuta generate` on the `furuta chain --links N` spec,
    median of --runs runs (hyperfine if installed, else timed here);
  - the SymPy pipeline time for the same degrees of freedom, from
    `scripts/sympy_baseline.py --time` (Kane + dF/dx + cse + C printing, median of
    --sympy-repeat fresh processes, interpreter start and `import sympy` excluded);
  - their ratio;
  - the compile time (g++ -O2 -std=c++17 -c, median of --runs) and the size of each
    generated .cpp.

    python3 scripts/bench_generate.py [--furuta PATH] [--links 1-5] [--runs 5]
                                      [--sympy-repeat 3] [--sympy-python python3]
                                      [--json-out FILE]
Prints markdown tables; --json-out also saves every number.
"""

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# Targets for `furuta generate` (s), from docs/benchmarks.md; None: none stated.
TARGET_GENERATE = {1: 0.07, 2: 0.25, 3: 0.8, 4: None, 5: 5.0}
TARGET_SPEEDUP = 5.0


def find_furuta(given):
    candidates = [given] if given else [
        os.path.join(ROOT, d, "tools", "cli", "furuta")
        for d in ("build-bench", "build", "build-release")] + [shutil.which("furuta")]
    for c in candidates:
        if c and os.path.isfile(c) and os.access(c, os.X_OK):
            return c
    sys.exit("bench_generate.py: furuta command not found (build it, or pass --furuta PATH)")


def median_wall_time(cmd, runs, workdir):
    """Median wall time of `cmd` (a list) over `runs` runs, after one warm-up run."""
    hyperfine = shutil.which("hyperfine")
    if hyperfine:
        out = os.path.join(workdir, "hyperfine.json")
        subprocess.run([hyperfine, "--warmup", "1", "--runs", str(runs), "--style", "none",
                        "--export-json", out, "-N", subprocess.list2cmdline(cmd)],
                       check=True, stdout=subprocess.DEVNULL)
        with open(out) as f:
            result = json.load(f)["results"][0]
        return result["median"], result["times"], "hyperfine"
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        times.append(time.perf_counter() - t0)
    return statistics.median(times), times, "python"


def parse_links(text):
    if "-" in text:
        lo, hi = text.split("-")
        return list(range(int(lo), int(hi) + 1))
    return [int(v) for v in text.split(",")]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--furuta", help="path of the furuta command (default: build trees)")
    parser.add_argument("--links", default="1-5", help="pendulum links, e.g. 1-5 or 1,3")
    parser.add_argument("--runs", type=int, default=5,
                        help="runs per timing of furuta generate and g++ (median; >= 5)")
    parser.add_argument("--sympy-repeat", type=int, default=3,
                        help="fresh-process runs of the SymPy pipeline per N (median)")
    parser.add_argument("--sympy-python", default=sys.executable,
                        help="Python interpreter with SymPy (default: this one)")
    parser.add_argument("--cxx", default=os.environ.get("CXX", "g++"))
    parser.add_argument("--json-out", help="save all numbers as JSON")
    o = parser.parse_args()
    if o.runs < 5:
        parser.error("--runs must be at least 5")
    furuta = find_furuta(o.furuta)
    links_list = parse_links(o.links)
    work = tempfile.mkdtemp(prefix="furuta_bench_generate_")
    results = {"furuta": furuta, "cxx": o.cxx, "links": {}}
    try:
        for links in links_list:
            spec = os.path.join(work, "chain%d.yaml" % links)
            subprocess.run([furuta, "chain", "--links", str(links), "-o", spec], check=True)
            outdir = os.path.join(work, "out%d" % links)
            gen_cmd = [furuta, "generate", spec, "-o", outdir, "-q"]
            gen, gen_times, tool = median_wall_time(gen_cmd, o.runs, work)
            cpp = os.path.join(outdir, "furuta_chain%d.cpp" % links)
            obj = os.path.join(work, "chain%d.o" % links)
            cc_cmd = [o.cxx, "-O2", "-std=c++17", "-c", cpp, "-o", obj]
            cc, cc_times, _ = median_wall_time(cc_cmd, o.runs, work)
            results["links"][str(links)] = {
                "dof": links + 1, "generate_s": gen, "generate_samples_s": gen_times,
                "timer": tool, "compile_s": cc, "compile_samples_s": cc_times,
                "cpp_bytes": os.path.getsize(cpp),
                "hpp_bytes": os.path.getsize(os.path.join(outdir, "furuta_chain%d.hpp" % links)),
                "object_bytes": os.path.getsize(obj)}
            sys.stderr.write("links %d: furuta generate %.3f s, g++ -O2 %.2f s\n"
                             % (links, gen, cc))

        sympy_cmd = [o.sympy_python, os.path.join(ROOT, "scripts", "sympy_baseline.py"),
                     "--time", "--links", ",".join(str(v) for v in links_list),
                     "--repeat", str(o.sympy_repeat)]
        sys.stderr.write("running: %s\n" % " ".join(sympy_cmd))
        sympy = json.loads(subprocess.run(sympy_cmd, check=True, stdout=subprocess.PIPE,
                                          text=True).stdout)
        results["sympy"] = sympy
        version = subprocess.run([o.cxx, "--version"], check=True, stdout=subprocess.PIPE,
                                 text=True).stdout.splitlines()[0]
        results["cxx_version"] = version
    finally:
        shutil.rmtree(work, ignore_errors=True)

    print("### `furuta generate` against the SymPy pipeline (s, wall time)")
    print()
    print("`furuta generate`: whole process, median of %d runs (%s). SymPy %s: Kane + ∂F/∂x + "
          "cse + C printing, median of %d fresh processes, interpreter start and "
          "`import sympy` (about %.1f s) not included."
          % (o.runs, results["links"][str(links_list[0])]["timer"], sympy["sympy_version"],
             o.sympy_repeat, statistics.median(
                 v["import_s"] for v in sympy["links"].values())))
    print()
    print("| links | DOF | furuta generate | target | SymPy %s pipeline | of which Kane "
          "| of which ∂F/∂x | SymPy / furuta | met (≥ %g× and target) |"
          % (".".join(sympy["sympy_version"].split(".")[:2]), TARGET_SPEEDUP))
    print("|---|---|---:|---:|---:|---:|---:|---:|---|")
    for links in links_list:
        r = results["links"][str(links)]
        s = sympy["links"][str(links)]
        ratio = s["total_s"] / r["generate_s"]
        target = TARGET_GENERATE.get(links)
        met = ratio >= TARGET_SPEEDUP and (target is None or r["generate_s"] <= target)
        print("| %d | %d | %.3f | %s | %.2f | %.2f | %.2f | %.1f× | %s |" % (
            links, links + 1, r["generate_s"], "≤ %g" % target if target else "–",
            s["total_s"], s["kane_s"], s["jacobian_s"], ratio, "yes" if met else "**no**"))
    print()
    print("(Stage columns are medians of their own; they need not add up to the total's median.)")
    print()
    print("### Compiling the generated code (`%s -O2 -std=c++17 -c`, %s)" % (o.cxx, version))
    print()
    print("| links | DOF | .cpp bytes | .hpp bytes | compile s (median of %d) | object bytes |"
          % o.runs)
    print("|---|---|---:|---:|---:|---:|")
    for links in links_list:
        r = results["links"][str(links)]
        print("| %d | %d | %d | %d | %.2f | %d |" % (links, links + 1, r["cpp_bytes"],
                                                     r["hpp_bytes"], r["compile_s"],
                                                     r["object_bytes"]))
    if o.json_out:
        with open(o.json_out, "w") as f:
            json.dump(results, f, indent=2)


if __name__ == "__main__":
    main()
