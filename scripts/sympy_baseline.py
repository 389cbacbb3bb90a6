#!/usr/bin/env python3
"""SymPy baseline for the furuta benchmarks (docs/benchmarks.md).

Builds the n-link rotary (Furuta) pendulum of the furuta specs with
sympy.physics.mechanics (Kane's method) from the identical standard-DH kinematics:

    row      a    d   alpha   theta        body (frame of the row)
    theta1   a0   0   -90deg  q0           arm: m1, com (-a0, 0, 0), inertia diag(0, I1, I1)
    pivot    d0   0   -90deg  -90deg       fixed, no body
    theta_k  a_k  0   0       q_{k-1}      link k: m_{k+1}, com (l_k - a_k, 0, 0),
                                           inertia diag(0, I_{k+1}, I_{k+1})   (k = 1..N)

A = Rz(theta) Tz(d) Tx(a) Rx(alpha); frame 0 has z up, gravity g along -z0; slender bars
I1 = m1 (2 a0)^2 / 12, I_{k+1} = m_{k+1} a_k^2 / 12 (as in examples/*.yaml and
`furuta chain`); viscous friction b_j on joint j; the torque tau acts on joint 1 (q0).
Angles are the DH joint variables, so q = 0 is upright and q and q-dot mean exactly what
they mean in `furuta eval` and in the generated code (which orders the state
x = [q0, qd0, q1, qd1, ...]). Kane's method gives M(q) u' = F(q, u, tau) with u = q'.

Modes (combinable):
  --time            wall time of the pipeline "Kane (M, F) + dF/dx + cse + C printing" per N,
                    each N in a fresh Python process, printed as JSON (seconds).
  --emit DIR        writes DIR/sympy_{2,3,4}dof.{h,c}: q-double-dot for the example specs
                    (single, double, triple), with the parameters as numbers and as a struct
                    argument, then checks both C functions (compiled with cc) against
                    `furuta eval`.
  --verify          compares SymPy's q-double-dot with `furuta eval --json` at random states
                    for the example specs and the `furuta chain` specs of 1..5 links; any
                    relative difference above 1e-9 is an error (exit status 1).
--emit always runs the check of the examples it emits.
"""

import argparse
import ctypes
import json
import os
import random
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLES = {1: "furuta_single", 2: "furuta_double", 3: "furuta_triple"}
TOLERANCE = 1e-9


def fail(message):
    sys.stderr.write("sympy_baseline.py: error: " + message + "\n")
    sys.exit(1)


# --------------------------------------------------------------------------------------
# The model


class Model:
    """Kane's equations M(q) qdd = F(q, qd, tau) of the N-link pendulum, in plain symbols.

    q[i], qd[i]: sympy Symbols of the joint angles and rates (i = 0..N);
    tau: the torque on joint 1; params: name -> Symbol of every free parameter, in the order
    of the furuta Parameters struct (g, masses, a0, d0, link lengths and centres of mass,
    frictions); M: (N+1)x(N+1) Matrix, F: (N+1)x1 Matrix.
    """


def build_model(links):
    import sympy as sp
    from sympy.physics.mechanics import (KanesMethod, Point, ReferenceFrame, RigidBody,
                                         dynamicsymbols, inertia)

    n = links + 1  # degrees of freedom
    g = sp.Symbol("g")
    m = [sp.Symbol("m%d" % (j + 1)) for j in range(n)]        # m1 (arm), m2, ...
    a0, d0 = sp.symbols("a0 d0")
    a = [sp.Symbol("a%d" % k) for k in range(1, n)]            # a1 .. aN
    l = [sp.Symbol("l%d" % k) for k in range(1, n)]            # l1 .. lN
    b = [sp.Symbol("b%d" % (j + 1)) for j in range(n)]         # b1 .. b_{N+1}
    tau = sp.Symbol("tau")
    qt = dynamicsymbols("q0:%d" % n)
    ut = dynamicsymbols("u0:%d" % n)

    # (a, d, alpha, theta, joint index or None, (mass, com in the row frame, I_yy = I_zz))
    rows = [(a0, 0, -sp.pi / 2, qt[0], 0, (m[0], (-a0, 0, 0), m[0] * (2 * a0) ** 2 / 12)),
            (d0, 0, -sp.pi / 2, -sp.pi / 2, None, None)]
    for k in range(1, n):
        rows.append((a[k - 1], 0, 0, qt[k], k,
                     (m[k], (l[k - 1] - a[k - 1], 0, 0), m[k] * a[k - 1] ** 2 / 12)))

    N = ReferenceFrame("N")
    O = Point("O")
    O.set_vel(N, 0)
    parent, P = N, O
    bodies, loads = [], []
    for i, (ai, di, alpha, theta, joint, body) in enumerate(rows):
        # A_i = Rz(theta) Tz(d) Tx(a) Rx(alpha): Z turns about parent.z, F about Z.x.
        Z = ReferenceFrame("Z%d" % i)
        Z.orient_axis(parent, parent.z, theta)
        if alpha != 0:
            F = ReferenceFrame("F%d" % i)
            F.orient_axis(Z, Z.x, alpha)
        else:
            F = Z
        Pi = P.locatenew("P%d" % i, di * parent.z + ai * Z.x)
        Pi.v2pt_theory(P, N, Z)
        if body is not None:
            mass, com, I = body
            C = Pi.locatenew("C%d" % i, com[0] * F.x + com[1] * F.y + com[2] * F.z)
            C.v2pt_theory(Pi, N, F)
            bodies.append(RigidBody("B%d" % i, C, F, mass, (inertia(F, 0, I, I), C)))
            loads.append((C, -mass * g * N.z))
        if joint is not None:
            # Joint torque about the joint axis parent.z: input (joint 1) minus viscous friction,
            # on this row's body with the reaction on the body carrying the parent frame.
            T = (tau if joint == 0 else 0) - b[joint] * ut[joint]
            loads.append((F, T * parent.z))
            if parent is not N:
                loads.append((parent, -T * parent.z))
        parent, P = F, Pi

    kane = KanesMethod(N, q_ind=qt, u_ind=ut, kd_eqs=[qi.diff() - ui for qi, ui in zip(qt, ut)])
    kane.kanes_equations(bodies, loads)

    model = Model()
    model.links, model.n = links, n
    model.q = [sp.Symbol("q%d" % i) for i in range(n)]
    model.qd = [sp.Symbol("qd%d" % i) for i in range(n)]
    model.tau = tau
    names = ["g"] + ["m%d" % (j + 1) for j in range(n)] + ["a0", "d0"]
    for k in range(1, n):
        names += ["a%d" % k, "l%d" % k]
    names += ["b%d" % (j + 1) for j in range(n)]
    model.params = {s.name: s for s in [g] + m + [a0, d0] + a + l + b}
    model.params = {name: model.params[name] for name in names}
    plain = dict(zip(qt, model.q))
    plain.update(zip(ut, model.qd))
    model.M = kane.mass_matrix.xreplace(plain)
    model.F = kane.forcing.xreplace(plain)
    left = (model.M.free_symbols | model.F.free_symbols) - set(model.q) - set(model.qd) \
        - set(model.params.values()) - {tau}
    if left or model.M.atoms(sp.Derivative) or model.F.atoms(sp.Derivative):
        fail("Kane's equations kept time-dependent symbols: %s" % left)
    return model


# --------------------------------------------------------------------------------------
# Pipeline timing


def pipeline(links):
    """Runs Kane + dF/dx + cse + C printing once; returns the stage times in seconds."""
    t0 = time.perf_counter()
    import sympy as sp
    t_import = time.perf_counter() - t0

    t0 = time.perf_counter()
    model = build_model(links)
    t1 = time.perf_counter()
    x = []
    for qi, qdi in zip(model.q, model.qd):
        x += [qi, qdi]
    J = model.F.jacobian(x)
    t2 = time.perf_counter()
    exprs = list(model.M) + list(model.F) + list(J)
    replacements, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("x"))
    t3 = time.perf_counter()
    lines = ["double %s = %s;" % (s, sp.ccode(e)) for s, e in replacements]
    lines += ["out[%d] = %s;" % (i, sp.ccode(e)) for i, e in enumerate(reduced)]
    code = "\n".join(lines)
    t4 = time.perf_counter()
    return {"links": links, "dof": model.n, "import_s": t_import, "kane_s": t1 - t0,
            "jacobian_s": t2 - t1, "cse_s": t3 - t2, "ccode_s": t4 - t3, "total_s": t4 - t0,
            "cse_temporaries": len(replacements), "c_bytes": len(code)}


def time_pipelines(links_list, repeat):
    """Each run in a fresh interpreter so that SymPy's caches do not carry over."""
    import sympy
    runs = {}
    for links in links_list:
        samples = []
        for _ in range(repeat):
            out = subprocess.run([sys.executable, os.path.abspath(__file__), "--time-one",
                                  str(links)], check=True, capture_output=True, text=True)
            samples.append(json.loads(out.stdout))
        best = {key: statistics.median(s[key] for s in samples)
                for key in ("import_s", "kane_s", "jacobian_s", "cse_s", "ccode_s", "total_s")}
        best.update(links=links, dof=links + 1, runs=repeat,
                    samples_s=[s["total_s"] for s in samples],
                    cse_temporaries=samples[0]["cse_temporaries"], c_bytes=samples[0]["c_bytes"])
        runs[str(links)] = best
    return {"sympy_version": sympy.__version__, "python": sys.version.split()[0],
            "pipeline": "KanesMethod mass matrix and forcing, forcing Jacobian w.r.t. the "
                        "state, sympy.cse over all, sympy.ccode of every assignment; median "
                        "total_s over `runs` fresh processes, import time excluded",
            "links": runs}


# --------------------------------------------------------------------------------------
# Spec files: parameter values and a check that the spec is the model built here


def load_yaml(path_or_text, is_text=False):
    try:
        import yaml
    except ImportError:
        fail("PyYAML is needed to read the specs (Debian: apt-get install python3-yaml)")
    if is_text:
        return yaml.safe_load(path_or_text)
    with open(path_or_text) as f:
        return yaml.safe_load(f)


def spec_values(spec, model, where):
    """Exact (Rational) values of the model's parameters from a spec, after checking that the
    spec's DH rows and bodies evaluate to those of the model (else the comparison would be
    meaningless)."""
    import sympy as sp
    raw = spec["parameters"]
    values = {}

    def value_of(text):
        expr = sp.sympify(str(text).replace("^", "**"), locals={k: sp.Symbol(k) for k in raw},
                          rational=True)
        for _ in range(len(raw) + 1):
            free = {s.name for s in expr.free_symbols}
            if not free:
                return sp.nsimplify(expr, rational=True)
            expr = expr.subs({sp.Symbol(k): value_of_param(k) for k in free})
        fail("%s: cannot evaluate %s" % (where, text))

    def value_of_param(name):
        if name not in values:
            if name not in raw:
                fail("%s: unknown parameter %s" % (where, name))
            values[name] = value_of(raw[name]["value"] if isinstance(raw[name], dict)
                                    else raw[name])
        return values[name]

    for name in raw:
        value_of_param(name)
    missing = [name for name in model.params if name not in values]
    if missing:
        fail("%s: parameters %s missing" % (where, missing))
    n = model.n
    p = {name: values[name] for name in model.params}
    # Expected rows: (name, a, d, alpha, theta, mass, com, (Ixx, Iyy, Izz), friction)
    half = sp.pi / 2
    want = [("revolute", p["a0"], 0, -half, 0, p["m1"], (-p["a0"], 0, 0),
             (0, p["m1"] * (2 * p["a0"]) ** 2 / 12, p["m1"] * (2 * p["a0"]) ** 2 / 12), p["b1"]),
            ("fixed", p["d0"], 0, -half, -half, None, None, None, None)]
    for k in range(1, n):
        mk, ak, lk = p["m%d" % (k + 1)], p["a%d" % k], p["l%d" % k]
        want.append(("revolute", ak, 0, 0, 0, mk, (lk - ak, 0, 0),
                     (0, mk * ak ** 2 / 12, mk * ak ** 2 / 12), p["b%d" % (k + 1)]))
    rows = spec["dh"]
    if len(rows) != len(want) or spec.get("convention", "standard") != "standard":
        fail("%s: expected %d standard DH rows, found %d" % (where, len(want), len(rows)))
    if str(spec.get("gravity")) != "g":
        fail("%s: expected gravity: g" % where)

    def num(text, angle=False):
        s = str(text).strip()
        if angle and s.endswith("deg"):
            return value_of(s[:-3]) * sp.pi / 180
        return value_of(s)

    for i, (row, w) in enumerate(zip(rows, want)):
        kind, wa, wd, walpha, wtheta, wm, wcom, wI, wb = w
        got = [row.get("type"), num(row.get("a", 0)), num(row.get("d", 0)),
               num(row.get("alpha", 0), True), num(row.get("theta", 0), True)]
        ok = got == [kind, wa, wd, walpha, wtheta]
        if kind == "revolute":
            link = row.get("link", {})
            inertia = link.get("inertia", {})
            ok = ok and num(link.get("mass")) == wm \
                and tuple(num(c) for c in link.get("com", [0, 0, 0])) == wcom \
                and tuple(num(inertia.get(k, 0)) for k in ("xx", "yy", "zz")) == wI \
                and all(num(inertia.get(k, 0)) == 0 for k in ("xy", "xz", "yz")) \
                and num(row.get("friction", 0)) == wb \
                and bool(row.get("actuated", False)) == (i == 0)
        if not ok:
            fail("%s: DH row %d (%s) is not the row of the model built by this script"
                 % (where, i + 1, row.get("name")))
    return p


# --------------------------------------------------------------------------------------
# Numeric q-double-dot from SymPy's expressions, and from furuta eval


def sympy_qdd(model, values, q, qd, tau):
    """q-double-dot solving M qdd = F at one state, in 40-digit arithmetic."""
    import sympy as sp
    subs = {model.params[k]: v for k, v in values.items()}
    subs.update({s: sp.Float(repr(v), 40) for s, v in zip(model.q, q)})
    subs.update({s: sp.Float(repr(v), 40) for s, v in zip(model.qd, qd)})
    subs[model.tau] = sp.Float(repr(tau), 40)
    M = model.M.xreplace(subs).evalf(40)
    F = model.F.xreplace(subs).evalf(40)
    return [float(v) for v in M.LUsolve(F)]


def furuta_qdd(furuta, spec_path, q, qd, tau):
    fmt = lambda v: ",".join(repr(float(x)) for x in v)
    cmd = [furuta, "eval", spec_path, "--q", fmt(q), "--qd", fmt(qd), "--tau", repr(tau),
           "--json"]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        fail("`%s` failed: %s" % (" ".join(cmd), out.stderr.strip()))
    return json.loads(out.stdout)["qdd"]


def relative_difference(got, want):
    scale = max(abs(w) for w in want) or 1.0
    return max(abs(g - w) for g, w in zip(got, want)) / scale


def random_states(n, count, seed):
    import math
    rng = random.Random(seed)
    return [([rng.uniform(-math.pi, math.pi) for _ in range(n)],
             [rng.uniform(-3, 3) for _ in range(n)], rng.uniform(-2, 2)) for _ in range(count)]


def find_furuta(given):
    candidates = [given] if given else [
        os.path.join(ROOT, d, "tools", "cli", "furuta")
        for d in ("build-bench", "build", "build-release")] + [shutil.which("furuta")]
    for c in candidates:
        if c and os.path.isfile(c) and os.access(c, os.X_OK):
            return c
    fail("furuta command not found (build it, or pass --furuta PATH)")


def check_against_furuta(model, values, spec_path, furuta, label, states=3, extra=None):
    """Compares SymPy's q-double-dot (and `extra(q, qd, tau)`, e.g. the emitted C) with
    furuta eval at random states; exits on a difference above TOLERANCE."""
    worst = 0.0
    for q, qd, tau in random_states(model.n, states, seed=1000 + model.n):
        want = furuta_qdd(furuta, spec_path, q, qd, tau)
        candidates = [("SymPy", sympy_qdd(model, values, q, qd, tau))]
        if extra:
            candidates += extra(q, qd, tau)
        for name, got in candidates:
            err = relative_difference(got, want)
            worst = max(worst, err)
            if not err <= TOLERANCE:
                fail("%s: %s q-double-dot differs from `furuta eval` by %.3g (relative) at\n"
                     "  q = %s\n  qd = %s\n  tau = %r\n  %s: %s\n  furuta eval: %s"
                     % (label, name, err, q, qd, tau, name, got, want))
    sys.stderr.write("%s: %s with furuta eval (max relative difference %.2g)\n"
                     % (label, "SymPy and the emitted C agree" if extra else "SymPy agrees",
                        worst))


# --------------------------------------------------------------------------------------
# C emission


def ldlt_solve_lines(n, M, F, out, prefix):
    """Unrolled LDL^T solve of M x = F (M symmetric positive definite; names M(i, j) for
    i >= j and F(i) are C expressions): M = L D L^T with L unit lower triangular."""
    lines = []
    L, D = {}, {}
    for j in range(n):
        terms = "".join(" - %s%d%d * %s%d%d * %sd%d" % (prefix, j, k, prefix, j, k, prefix, k)
                        for k in range(j))
        lines.append("  const double %sd%d = %s%s;" % (prefix, j, M(j, j), terms))
        lines.append("  const double %sid%d = 1.0 / %sd%d;" % (prefix, j, prefix, j))
        for i in range(j + 1, n):
            terms = "".join(" - %s%d%d * %s%d%d * %sd%d" % (prefix, i, k, prefix, j, k, prefix, k)
                            for k in range(j))
            expr = "(%s%s)" % (M(i, j), terms) if terms else M(i, j)
            lines.append("  const double %s%d%d = %s * %sid%d;" % (prefix, i, j, expr, prefix, j))
    # L z = F, then L^T x = D^-1 z.
    for i in range(n):
        terms = "".join(" - %s%d%d * %sz%d" % (prefix, i, k, prefix, k) for k in range(i))
        lines.append("  const double %sz%d = %s%s;" % (prefix, i, F(i), terms))
    for i in reversed(range(n)):
        terms = "".join(" - %s%d%d * %s" % (prefix, k, i, out(k)) for k in range(i + 1, n))
        lines.append("  %s = %sz%d * %sid%d%s;" % (out(i), prefix, i, prefix, i, terms))
    return lines


def c_function(model, subs, signature):
    """Body of one q-double-dot function: cse'd M (lower triangle) and F, then the solve."""
    import sympy as sp
    n = model.n
    exprs = [model.M[i, j] for i in range(n) for j in range(i + 1)] + list(model.F)
    exprs = [e.xreplace(subs) for e in exprs]
    replacements, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("x"))
    lines = [signature + " {"]
    lines += ["  const double %s = %s;" % (s, sp.ccode(e)) for s, e in replacements]
    k = 0
    for i in range(n):
        for j in range(i + 1):
            lines.append("  const double M%d%d = %s;" % (i, j, sp.ccode(reduced[k])))
            k += 1
    for i in range(n):
        lines.append("  const double F%d = %s;" % (i, sp.ccode(reduced[k])))
        k += 1
    lines += ldlt_solve_lines(n, lambda i, j: "M%d%d" % (i, j), lambda i: "F%d" % i,
                              lambda i: "qdd[%d]" % i, "L")
    lines.append("}")
    return lines, len(replacements)


def emit(model, values, spec_rel, outdir):
    import sympy as sp
    n = model.n
    base = "sympy_%ddof" % n
    guard = base.upper() + "_H_"
    stamp = ("Generated by scripts/sympy_baseline.py with SymPy %s (sympy.physics.mechanics."
             "KanesMethod, sympy.cse, sympy.ccode) from %s. DO NOT EDIT."
             % (sp.__version__, spec_rel))
    inputs = {s: sp.Symbol("q[%d]" % i) for i, s in enumerate(model.q)}
    inputs.update({s: sp.Symbol("qd[%d]" % i) for i, s in enumerate(model.qd)})
    inputs[model.tau] = sp.Symbol("tau[0]")
    numbers = dict(inputs)
    numbers.update({model.params[k]: v for k, v in values.items()})
    args = dict(inputs)
    args.update({s: sp.Symbol("p->" + k) for k, s in model.params.items()})

    header = ["/* " + stamp + " */",
              "/* q-double-dot of the %d-link rotary pendulum (%d degrees of freedom), the"
              % (model.links, n),
              " * baseline of furuta_benchmarks: M(q) qdd = F(q, qd, tau) from Kane's method,",
              " * common subexpressions by sympy.cse, then an unrolled LDL^T solve.",
              " * q = [q0 (arm), q1, ...] are the DH joint angles of the spec (0 = upright), qd",
              " * their rates, tau[0] the torque on joint 1; SI units. */",
              "#ifndef " + guard, "#define " + guard, "",
              "#ifdef __cplusplus", 'extern "C" {', "#endif", "",
              "/* The parameters of the model, in SI units. */",
              "typedef struct {"]
    header += ["  double %s;" % k for k in model.params]
    header += ["} %s_params;" % base, "",
               "/* The values of %s. */" % spec_rel,
               "extern const %s_params %s_default_params;" % (base, base), "",
               "/* Parameters as numbers: the values of %s are written into the code. */"
               % spec_rel]
    sig_numbers = ("void %s_qdd(const double q[%d], const double qd[%d], const double tau[1], "
                   "double qdd[%d])" % (base, n, n, n))
    sig_args = ("void %s_qdd_params(const double q[%d], const double qd[%d], const double "
                "tau[1], const %s_params* p, double qdd[%d])" % (base, n, n, base, n))
    header += [sig_numbers + ";", "/* Parameters as a function argument. */", sig_args + ";",
               "", "#ifdef __cplusplus", "}", "#endif", "", "#endif /* " + guard + " */", ""]

    body_numbers, t_numbers = c_function(model, numbers, sig_numbers)
    body_args, t_args = c_function(model, args, sig_args)
    source = ["/* " + stamp + " */", '#include "%s.h"' % base, "", "#include <math.h>", "",
              "const %s_params %s_default_params = {" % (base, base)]
    source += ["  %s, /* %s */" % (sp.ccode(sp.Float(values[k], 17)), k) for k in model.params]
    source += ["};", ""] + body_numbers + [""] + body_args + [""]
    os.makedirs(outdir, exist_ok=True)
    for name, lines in ((base + ".h", header), (base + ".c", source)):
        with open(os.path.join(outdir, name), "w") as f:
            f.write("\n".join(lines))
    sys.stderr.write("wrote %s/%s.{h,c} (%d + %d cse temporaries)\n"
                     % (outdir, base, t_numbers, t_args))
    return os.path.join(outdir, base + ".c")


def compiled_c(source, model, values):
    """Compiles an emitted file into a shared library; returns a callable giving both
    functions' q-double-dot, or None when no C compiler is found."""
    cc = os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")
    if not cc:
        sys.stderr.write("no C compiler: the emitted C is not checked\n")
        return None
    tmp = tempfile.mkdtemp(prefix="sympy_baseline_")
    lib = os.path.join(tmp, "baseline.so")
    subprocess.run([cc, "-O2", "-std=c99", "-Wall", "-Werror", "-shared", "-fPIC", source,
                    "-o", lib, "-lm"], check=True)
    so = ctypes.CDLL(lib)
    n = model.n
    base = "sympy_%ddof" % n
    Vec = ctypes.c_double * n

    class Params(ctypes.Structure):
        _fields_ = [(k, ctypes.c_double) for k in model.params]

    defaults = Params.in_dll(so, base + "_default_params")
    for k in model.params:
        if getattr(defaults, k) != float(values[k]):
            fail("%s_default_params.%s = %r, expected %r" % (base, k, getattr(defaults, k),
                                                              float(values[k])))

    def run(q, qd, tau):
        out_numbers, out_args = Vec(), Vec()
        t = (ctypes.c_double * 1)(tau)
        getattr(so, base + "_qdd")(Vec(*q), Vec(*qd), t, out_numbers)
        getattr(so, base + "_qdd_params")(Vec(*q), Vec(*qd), t, ctypes.byref(defaults),
                                          out_args)
        return [("emitted C (parameters as numbers)", list(out_numbers)),
                ("emitted C (parameters as arguments)", list(out_args))]

    return run


# --------------------------------------------------------------------------------------


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--time", action="store_true", help="time the pipeline per N (JSON)")
    parser.add_argument("--links", default="1-5",
                        help="pendulum links to time, e.g. 1-5 or 1,2,3 (default 1-5)")
    parser.add_argument("--repeat", type=int, default=1,
                        help="fresh-process runs per N for --time; the median is reported")
    parser.add_argument("--emit", metavar="DIR", help="write sympy_{2,3,4}dof.{h,c} into DIR")
    parser.add_argument("--verify", action="store_true",
                        help="check SymPy against furuta eval (examples and chain specs)")
    parser.add_argument("--furuta", help="path of the furuta command (default: build trees)")
    parser.add_argument("--time-one", type=int, help=argparse.SUPPRESS)
    o = parser.parse_args()

    if o.time_one is not None:
        print(json.dumps(pipeline(o.time_one)))
        return
    if not (o.time or o.emit or o.verify):
        parser.error("nothing to do: give --time, --emit DIR and/or --verify")

    if o.emit or o.verify:
        furuta = find_furuta(o.furuta)
        for links in (1, 2, 3):
            rel = "examples/%s.yaml" % EXAMPLES[links]
            path = os.path.join(ROOT, rel)
            model = build_model(links)
            values = spec_values(load_yaml(path), model, rel)
            extra = None
            if o.emit:
                source = emit(model, values, rel, o.emit)
                extra = compiled_c(source, model, values)
            check_against_furuta(model, values, path, furuta, rel, extra=extra)
        if o.verify:
            for links in range(1, 6):
                text = subprocess.run([furuta, "chain", "--links", str(links)], check=True,
                                      capture_output=True, text=True).stdout
                label = "furuta chain --links %d" % links
                with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
                    f.write(text)
                try:
                    model = build_model(links)
                    values = spec_values(load_yaml(text, is_text=True), model, label)
                    check_against_furuta(model, values, f.name, furuta, label, states=2)
                finally:
                    os.unlink(f.name)

    if o.time:
        if "-" in o.links:
            lo, hi = o.links.split("-")
            links = list(range(int(lo), int(hi) + 1))
        else:
            links = [int(v) for v in o.links.split(",")]
        print(json.dumps(time_pipelines(links, o.repeat), indent=2))


if __name__ == "__main__":
    main()
