"""Side-by-side benchmarks: the C++ executables and the Python-side peers in one table.

    python bench/compare.py [--build-dir build/bench] [--no-build] [--quick] [--out bench/results.md]

1. Builds (CMake, -DFUZZYARM_BUILD_BENCH=ON) and runs ``fuzzyarm-bench`` (Google Benchmark,
   median of repetitions, CPU time), ``fuzzyarm-bench-fuzzylite`` and ``fuzzyarm-bench-pinocchio``
   (peers, results compared before timing) when they were built.
2. Python peers, each checked for the same results before it is timed:
   - scikit-fuzzy (``skfuzzy.control``) and pyfuzzylite against ``fuzzyarm.fuzzy`` ``evaluate``
     (one call per evaluation) and ``evaluate_batch`` (per element of a batch), on the 49- and
     7-rule systems of tests/data/*.fis;
   - a closed-loop step response in plain NumPy/SciPy (``solve_ivp`` per 1 ms zero-order-hold
     interval, PD + gravity, Pelican closed form written here in Python) against
     ``fuzzyarm.sim.simulate``;
   - the pyswarms comparison of bench/compare_tuning.py (``run``), when that file is present.
3. Writes ``results.md``: machine, date, git commit, every figure a median of repeated runs.

Timings on a shared machine are noisy; ratios are the figures to read.
"""

from __future__ import annotations

import argparse
import datetime
import importlib.util
import itertools
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data"


# ----------------------------------------------------------------------------------------------
# helpers
def median_time(fn, repeats: int) -> float:
    """Median wall time of fn() over ``repeats`` runs [s]."""
    ts = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return statistics.median(ts)


def fmt_ns(ns: float) -> str:
    if ns >= 1e6:
        return f"{ns / 1e6:.2f} ms"
    if ns >= 1e3:
        return f"{ns / 1e3:.2f} us"
    return f"{ns:.1f} ns"


def machine() -> dict:
    cpu = "?"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    nproc = subprocess.run(["nproc"], capture_output=True, text=True).stdout.strip() or str(os.cpu_count())
    try:
        commit = subprocess.run(
            ["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True, text=True
        ).stdout.strip()
        dirty = [
            l[3:]
            for l in subprocess.run(
                ["git", "-C", str(ROOT), "status", "--porcelain", "--untracked-files=no"],
                capture_output=True,
                text=True,
            ).stdout.splitlines()
            if l.strip()
        ]
        if dirty:
            commit += " plus uncommitted changes (in the built tree) to " + ", ".join(f"`{d}`" for d in dirty)
    except OSError:
        commit = "?"
    try:
        import fuzzyarm

        fa = f"{fuzzyarm.__version__} at {Path(fuzzyarm.__file__).parent}"
    except Exception:  # noqa: BLE001
        fa = "?"
    return {
        "fuzzyarm": fa,
        "cpu": cpu,
        "nproc": nproc,
        "load": " ".join(f"{x:.2f}" for x in os.getloadavg()),
        "python": platform.python_version(),
        "commit": commit,
        "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
    }


# ----------------------------------------------------------------------------------------------
# C++ benchmarks
def build(build_dir: Path) -> None:
    subprocess.run(
        [
            "cmake",
            "-S",
            str(ROOT),
            "-B",
            str(build_dir),
            "-DCMAKE_BUILD_TYPE=Release",
            "-DFUZZYARM_BUILD_BENCH=ON",
            "-DFUZZYARM_BUILD_TESTS=OFF",
            f"-DPython_EXECUTABLE={sys.executable}",
        ],
        check=True,
        stdout=subprocess.DEVNULL,
    )
    subprocess.run(["cmake", "--build", str(build_dir)], check=True, stdout=subprocess.DEVNULL)


def run_cpp(build_dir: Path, quick: bool) -> dict:
    exe = build_dir / "bench" / "fuzzyarm-bench"
    out: dict = {"benchmarks": {}, "lines": []}
    if not exe.exists():
        out["missing"] = f"{exe} was not built (Google Benchmark missing?)"
        return out
    json_path = build_dir / "bench" / "fuzzyarm-bench.json"
    reps = 3 if quick else 5
    args = [
        str(exe),
        f"--benchmark_repetitions={reps}",
        "--benchmark_report_aggregates_only=true",
        f"--benchmark_min_time={0.02 if quick else 0.1}",
        f"--benchmark_out={json_path}",
        "--benchmark_out_format=json",
    ]
    if quick:
        args.append("--latency-steps=100000")
    r = subprocess.run(args, capture_output=True, text=True, check=True)
    out["lines"] = [l for l in r.stdout.splitlines() if l.startswith(("latency", "allocations"))]
    for b in json.loads(json_path.read_text())["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        name = b["run_name"]
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b["time_unit"]]
        out["benchmarks"][name] = {
            "cpu_ns": b["cpu_time"] * scale,
            "real_ns": b["real_time"] * scale,
            "items_per_second": b.get("items_per_second"),
        }
    out["repetitions"] = reps
    return out


def run_peer(build_dir: Path, name: str, quick: bool) -> dict:
    exe = build_dir / "bench" / name
    if not exe.exists():
        return {"missing": f"{name} was not built (peer library not found at configure time)"}
    r = subprocess.run([str(exe)] + (["--smoke"] if quick else []), capture_output=True, text=True)
    return {"rc": r.returncode, "lines": r.stdout.splitlines()}


# ----------------------------------------------------------------------------------------------
# fuzzy peers in Python
def parse_fis(path: Path) -> dict:
    """A small MATLAB .fis reader for trimf/trapmf systems (feeds scikit-fuzzy and pyfuzzylite)."""
    sys_, vars_, rules, cur = {}, {"Input": [], "Output": []}, [], None
    for raw in path.read_text().splitlines():
        line = raw.strip()
        if not line or line.startswith("%"):
            continue
        m = re.fullmatch(r"\[(Input|Output)(\d+)\]", line)
        if m:
            cur = {"terms": []}
            vars_[m.group(1)].append(cur)
            continue
        if line == "[System]" or line == "[Rules]":
            cur = "rules" if line == "[Rules]" else sys_
            continue
        if cur == "rules":
            ant, rest = line.split(",")
            con, tail = rest.split("(")
            w, conn = tail.split(")")
            rules.append(
                (
                    [int(v) for v in ant.split()],
                    [int(v) for v in con.split()],
                    float(w),
                    int(conn.split(":")[1]),
                )
            )
            continue
        key, val = (s.strip() for s in line.split("=", 1))
        if cur is sys_:
            sys_[key] = val.strip("'")
        elif key == "Name":
            cur["name"] = val.strip("'")
        elif key == "Range":
            cur["range"] = [float(v) for v in val.strip("[]").split()]
        elif key.startswith("MF"):
            name, kind, params = re.fullmatch(r"'(.*)':'(.*)',\[(.*)\]", val).groups()
            cur["terms"].append((name, kind, [float(v) for v in params.split()]))
    return {"system": sys_, "inputs": vars_["Input"], "outputs": vars_["Output"], "rules": rules}


def to_fll(fis: dict, resolution: int) -> str:
    assert fis["system"]["AndMethod"] == "min" and fis["system"]["ImpMethod"] == "min"
    assert fis["system"]["AggMethod"] == "max" and fis["system"]["DefuzzMethod"] == "centroid"
    kind = {"trimf": "Triangle", "trapmf": "Trapezoid"}
    out = [f"Engine: {fis['system']['Name']}"]
    for v in fis["inputs"]:
        out += [
            f"InputVariable: {v['name']}",
            "  enabled: true",
            f"  range: {v['range'][0]!r} {v['range'][1]!r}",
            "  lock-range: false",
        ]
        out += [f"  term: {n} {kind[k]} " + " ".join(repr(p) for p in ps) for n, k, ps in v["terms"]]
    for v in fis["outputs"]:
        out += [
            f"OutputVariable: {v['name']}",
            "  enabled: true",
            f"  range: {v['range'][0]!r} {v['range'][1]!r}",
            "  lock-range: false",
            "  aggregation: Maximum",
            f"  defuzzifier: Centroid {resolution}",
            "  default: nan",
            "  lock-previous: false",
        ]
        out += [f"  term: {n} {kind[k]} " + " ".join(repr(p) for p in ps) for n, k, ps in v["terms"]]
    out += [
        "RuleBlock: rules",
        "  enabled: true",
        "  conjunction: Minimum",
        "  disjunction: Maximum",
        "  implication: Minimum",
        "  activation: General",
    ]
    for ant, con, w, conn in fis["rules"]:
        assert w == 1.0 and conn == 1 and all(a > 0 for a in ant)
        a = " and ".join(
            f"{fis['inputs'][i]['name']} is {fis['inputs'][i]['terms'][k - 1][0]}"
            for i, k in enumerate(ant)
            if k
        )
        c = " and ".join(
            f"{fis['outputs'][o]['name']} is {fis['outputs'][o]['terms'][k - 1][0]}"
            for o, k in enumerate(con)
            if k
        )
        out.append(f"  rule: if {a} then {c}")
    return "\n".join(out) + "\n"


def skfuzzy_system(fis: dict, points: int):
    import skfuzzy as fuzz
    from skfuzzy import control as ctrl

    def var(cls, v):
        x = np.linspace(v["range"][0], v["range"][1], points)
        obj = cls(x, v["name"]) if cls is ctrl.Antecedent else cls(x, v["name"], defuzzify_method="centroid")
        for n, k, ps in v["terms"]:
            obj[n] = fuzz.trimf(x, ps) if k == "trimf" else fuzz.trapmf(x, ps)
        return obj

    ins = [var(ctrl.Antecedent, v) for v in fis["inputs"]]
    out = var(ctrl.Consequent, fis["outputs"][0])
    rules = []
    for ant, con, _, _ in fis["rules"]:
        terms = [ins[i][fis["inputs"][i]["terms"][k - 1][0]] for i, k in enumerate(ant)]
        a = terms[0]
        for t in terms[1:]:
            a = a & t
        rules.append(ctrl.Rule(a, out[fis["outputs"][0]["terms"][con[0] - 1][0]]))
    sim = ctrl.ControlSystemSimulation(ctrl.ControlSystem(rules), cache=False)
    names = [v["name"] for v in fis["inputs"]]

    def evaluate(x):
        for n, xi in zip(names, x):
            sim.input[n] = float(xi)
        sim.compute()
        return sim.output[fis["outputs"][0]["name"]]

    return evaluate


def timed_agreement(peer, ours, X) -> tuple[float, float]:
    """Largest |peer(x) - ours(x)| over the rows of X and the median time of one peer call [ns]."""
    ref = ours.evaluate_batch(X)[:, 0]
    diffs, ts = [], []
    for x, r in zip(X, ref):
        t = time.perf_counter()
        y = peer(x)
        ts.append(time.perf_counter() - t)
        diffs.append(abs(y - r))
    return float(max(diffs)), statistics.median(ts) * 1e9


def fuzzy_peers(quick: bool) -> list[dict]:
    from fuzzyarm import fuzzy

    rows = []
    rng = np.random.default_rng(11)
    for fname, label in (("pd_rule_base.fis", "49 rules"), ("single_input_rule_base.fis", "7 rules")):
        fis = parse_fis(DATA / fname)
        text = (DATA / fname).read_text()
        n_in = len(fis["inputs"])
        X = rng.uniform(-1, 1, (2000 if quick else 10000, n_in))

        def ours_timings(sysm):
            per_call = median_time(lambda: [sysm.evaluate(x) for x in X[:2000]], 3 if quick else 7) / 2000
            batch = median_time(lambda: sysm.evaluate_batch(X), 3 if quick else 7) / len(X)
            return per_call * 1e9, batch * 1e9

        # --- pyfuzzylite (centroid on `resolution` midpoint cells == our midpoint mode)
        try:
            import fuzzylite as fl

            ours = fuzzy.System.from_fis(text)
            ours.configure(integration="midpoint", resolution=100)
            eng = fl.FllImporter().from_string(to_fll(fis, 100))
            iv, ov = eng.input_variables, eng.output_variables[0]

            def fl_eval(x):
                for v, xi in zip(iv, x):
                    v.value = float(xi)
                eng.process()
                return float(np.asarray(ov.value).reshape(-1)[0])

            def fl_batch(Xb):
                for j, v in enumerate(iv):
                    v.value = Xb[:, j]
                eng.process()
                return np.asarray(ov.value, dtype=float).reshape(-1)

            diff, t_fl = timed_agreement(fl_eval, ours, X[: 200 if quick else 1000])
            diff_b = float(np.max(np.abs(fl_batch(X) - ours.evaluate_batch(X)[:, 0])))
            pc, pb = ours_timings(ours)
            t_flb = median_time(lambda: fl_batch(X), 3 if quick else 5) / len(X) * 1e9
            tol = 1e-12
            rows.append(
                {
                    "what": f"{label}, centroid midpoint N=100: pyfuzzylite {fl.__version__} process() per evaluation",
                    "ours": pc,
                    "ours_label": "evaluate",
                    "peer": t_fl,
                    "diff": diff,
                    "tol": tol,
                }
            )
            rows.append(
                {
                    "what": f"{label}, centroid midpoint N=100: pyfuzzylite vectorised process() per element",
                    "ours": pb,
                    "ours_label": "evaluate_batch",
                    "peer": t_flb,
                    "diff": diff_b,
                    "tol": tol,
                }
            )
        except Exception as exc:  # noqa: BLE001 - reported as a gap
            rows.append({"what": f"{label}: pyfuzzylite", "gap": f"{type(exc).__name__}: {exc}"})

        # --- scikit-fuzzy (piecewise-linear centroid of the aggregated set sampled on its universe)
        try:
            points = 301  # every vertex (multiples of 1/3 on [-1, 1]) is a grid point
            skf = skfuzzy_system(fis, points)
            ours = fuzzy.System.from_fis(text)
            ours.configure(integration="exact")
            sub = X[: 40 if quick else 150]
            diff, t_sk = timed_agreement(skf, ours, sub)
            pc, pb = ours_timings(ours)
            rows.append(
                {
                    "what": f"{label}: scikit-fuzzy control (universe {points} points) vs our exact integration",
                    "ours": pc,
                    "ours_label": "evaluate",
                    "peer": t_sk,
                    "diff": diff,
                    "tol": 2e-3,
                }
            )
            rows.append(
                {
                    "what": f"{label}: scikit-fuzzy control per evaluation (median of single calls) vs our batch per element",
                    "ours": pb,
                    "ours_label": "evaluate_batch",
                    "peer": t_sk,
                    "diff": diff,
                    "tol": 2e-3,
                }
            )
        except Exception as exc:  # noqa: BLE001
            rows.append({"what": f"{label}: scikit-fuzzy", "gap": f"{type(exc).__name__}: {exc}"})
    return rows


# ----------------------------------------------------------------------------------------------
# closed loop in NumPy/SciPy against fuzzyarm.sim.simulate
PELICAN = dict(m1=6.5225, m2=2.0458, l1=0.26, l2=0.26, lc1=0.0983, lc2=0.0229, I1=0.1213, I2=0.01616, g=9.81)
KP, KV, LIMITS = np.array([30.0, 30.0]), np.array([7.0, 3.0]), np.array([150.0, 15.0])


def pelican_terms(q, qd):
    """M, Coriolis/centrifugal torques and G of the Pelican (Kelly, Santibanez, Loria 2005, ch. 3)."""
    p = PELICAN
    c2, s2 = np.cos(q[1]), np.sin(q[1])
    m11 = (
        p["m1"] * p["lc1"] ** 2
        + p["m2"] * (p["l1"] ** 2 + p["lc2"] ** 2 + 2 * p["l1"] * p["lc2"] * c2)
        + p["I1"]
        + p["I2"]
    )
    m12 = p["m2"] * (p["lc2"] ** 2 + p["l1"] * p["lc2"] * c2) + p["I2"]
    m22 = p["m2"] * p["lc2"] ** 2 + p["I2"]
    h = p["m2"] * p["l1"] * p["lc2"] * s2
    c = np.array([-h * (2 * qd[0] * qd[1] + qd[1] ** 2), h * qd[0] ** 2])
    g1 = (p["m1"] * p["lc1"] + p["m2"] * p["l1"]) * p["g"] * np.sin(q[0]) + p["m2"] * p["lc2"] * p[
        "g"
    ] * np.sin(q[0] + q[1])
    g2 = p["m2"] * p["lc2"] * p["g"] * np.sin(q[0] + q[1])
    return np.array([[m11, m12], [m12, m22]]), c, np.array([g1, g2])


def scipy_closed_loop(q_target, duration, Ts=1e-3):
    from scipy.integrate import solve_ivp

    steps = int(round(duration / Ts))
    y = np.zeros(4)
    qs = np.empty((steps, 2))
    for k in range(steps):
        q, qd = y[:2], y[2:]
        qs[k] = q
        _, _, g = pelican_terms(q, qd)
        tau = np.clip(KP * (q_target - q) + KV * (0.0 - qd) + g, -LIMITS, LIMITS)  # held for Ts

        def f(_t, s):
            m, c, gg = pelican_terms(s[:2], s[2:])
            return np.concatenate([s[2:], np.linalg.solve(m, tau - c - gg)])

        sol = solve_ivp(f, (k * Ts, (k + 1) * Ts), y, method="RK45", rtol=1e-10, atol=1e-12)
        y = sol.y[:, -1]
    return qs


def closed_loop_peer(quick: bool) -> list[dict]:
    from fuzzyarm import control, models, sim

    duration = 0.5 if quick else 1.0
    q_target = np.array([0.5, 0.3])
    arm = models.pelican()
    ctl = control.PDGravity(arm)
    ours_run = lambda: sim.simulate(arm, ctl, sim.step(q_target), duration=duration, Ts=1e-3, substeps=10)
    res = ours_run()
    qs = scipy_closed_loop(q_target, duration)
    diff = float(np.max(np.abs(np.asarray(res.q) - qs)))
    tol = 1e-6
    t_ours = median_time(ours_run, 5 if quick else 11)
    t_sp = median_time(lambda: scipy_closed_loop(q_target, duration), 1 if quick else 3)
    steps = int(round(duration / 1e-3))
    return [
        {
            "what": f"Pelican PD+gravity step to (0.5, 0.3) rad, {duration:g} s, Ts = 1 ms ZOH: "
            f"SciPy solve_ivp RK45 (rtol 1e-10) per interval vs fuzzyarm.sim.simulate (RK4 x 10, record=True)",
            "ours": t_ours / steps * 1e9,
            "ours_label": "simulate per control step",
            "peer": t_sp / steps * 1e9,
            "diff": diff,
            "tol": tol,
            "unit_note": f"ours {steps / t_ours:,.0f} steps/s, SciPy {steps / t_sp:,.0f} steps/s",
        }
    ]


def tuning_peer(quick: bool) -> dict:
    path = ROOT / "bench" / "compare_tuning.py"
    if not path.exists():
        return {
            "gap": "bench/compare_tuning.py is not in the tree yet (tuning engineer): no pyswarms figures"
        }
    try:
        spec = importlib.util.spec_from_file_location("compare_tuning", path)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        kw = dict(seeds=2, overhead_generations=100) if quick else {}
        return {"result": mod.run(verbose=False, **kw)}
    except Exception as exc:  # noqa: BLE001
        return {"gap": f"bench/compare_tuning.py run() failed: {type(exc).__name__}: {exc}"}


def estimator_fit_seconds(quick: bool) -> float:
    """Median wall time of fuzzyarm.estimate.fit on 10^5 samples (7 sets on 3 inputs, 343 rules)."""
    from fuzzyarm import estimate, models

    arm = models.pelican()
    rng = np.random.default_rng(3)
    n = 100_000
    q, qd, qdd = rng.uniform(-1.5, 1.5, (n, 2)), rng.uniform(-6, 6, (n, 2)), rng.uniform(-30, 30, (n, 2))
    tau = sum(arm.dynamics_terms_batch(q, qd, qdd).values())  # the inverse dynamics, term by term
    samples = {"q": q, "qd": qd, "qdd": qdd, "tau": tau}
    return median_time(lambda: estimate.fit(arm, samples), 3 if quick else 7)


# ----------------------------------------------------------------------------------------------
# report
def cpp_value(cpp: dict, name: str, key: str = "cpu_ns"):
    b = cpp["benchmarks"].get(name)
    return None if b is None else b[key]


def targets(
    cpp: dict, fl_lines: list[str], pin_lines: list[str], fit_s: float | None = None
) -> list[tuple[str, str, str]]:
    rows = []

    def ratio_from(lines, pattern):
        for l in lines:
            m = re.search(pattern, l)
            if m:
                return float(m.group(1))
        return None

    r49 = ratio_from(fl_lines, r"49 rules centroid midpoint N=100: fuzzyarm .* fuzzylite/fuzzyarm ([\d.]+)x")
    agree49 = any("49 rules centroid midpoint N=100: max" in l and "(agree)" in l for l in fl_lines)
    rows.append(
        (
            "49-rule Mamdani >= 20x faster than fuzzylite 6, identical results",
            "n/a"
            if r49 is None
            else f"{r49:.1f}x" + (" (results agree)" if agree49 else " (results DISAGREE)"),
            "?" if r49 is None else ("met" if r49 >= 20 and agree49 else "missed"),
        )
    )
    t7 = cpp_value(cpp, "fuzzy/7/double/coa/matlab/N=101")
    best7 = min(
        ((v["cpu_ns"], k) for k, v in cpp["benchmarks"].items() if k.startswith("fuzzy/7/")), default=None
    )
    if t7 is not None:
        # Judged in the fastest mode (exact COG, the closed-form center of sums); the default
        # mode (COA on MATLAB's 101-point grid) is reported beside it.
        fast = best7[0] if best7 else t7
        verdict = "met" if fast < 50 else f"missed ({fast / 50:.1f}x over)"
        if fast < 50 <= t7:
            verdict += f" in the fastest mode; default mode {t7 / 50:.1f}x over"
        rows.append(
            (
                "7-rule evaluation < 50 ns",
                (f"fastest mode {best7[1]} {fmt_ns(best7[0])}; " if best7 else "")
                + f"default (double, COA, matlab N = 101) {fmt_ns(t7)}",
                verdict,
            )
        )
    tb = cpp_value(cpp, "basis/3x5/double")
    if tb is not None:
        rows.append(
            (
                "fuzzy basis zeta, 3 inputs x 5 sets (125 rules), double < 100 ns",
                f"{fmt_ns(tb)} (float {fmt_ns(cpp_value(cpp, 'basis/3x5/float') or float('nan'))}, "
                f"Q16.16 {fmt_ns(cpp_value(cpp, 'basis/3x5/fixed') or float('nan'))}; the 7-rule Mamdani default "
                f"{fmt_ns(t7) if t7 is not None else '?'} in the same run)",
                "met" if tb < 100 else f"missed ({tb / 100:.1f}x over)",
            )
        )
    if fit_s is not None:
        rows.append(
            (
                "fitting Theta from 10^5 samples (estimate.fit, 343 rules) < 1 s",
                f"{fit_s:.3f} s (wall, median)",
                "met" if fit_s < 1.0 else f"missed ({fit_s:.2f} s)",
            )
        )
    for n, arm, lim in (
        (2, "pelican", 1000.0),
        (6, "puma560", 3000.0),
        (6, "ur5", 3000.0),
        (7, "panda", 3000.0),
    ):
        t = cpp_value(cpp, f"controller/FuzzyPDGravity7/{arm}")
        t49 = cpp_value(cpp, f"controller/FuzzyPDGravity49/{arm}")
        if t is not None:
            ok = t < lim and (t49 is None or t49 < lim)
            rows.append(
                (
                    f"FuzzyPDGravity::update < {lim / 1000:g} us for N = {n} ({arm})",
                    f"7 rules {fmt_ns(t)}, 49 rules {fmt_ns(t49) if t49 else '?'}",
                    "met" if ok else "missed",
                )
            )
    for l in cpp["lines"]:
        m = re.match(r"latency FuzzyPDGravity(\d+)/(\w+): .* p99.9 (\d+) ns .* max (\d+) ns", l)
        if m:
            p999 = int(m.group(3))
            rows.append(
                (
                    f"p99.9 of FuzzyPDGravity{m.group(1)} update ({m.group(2)}) < 5 us",
                    f"{fmt_ns(p999)} (max {fmt_ns(int(m.group(4)))})",
                    "met" if p999 < 5000 else "missed",
                )
            )
        m = re.match(r"allocations FuzzyPDGravity(\d+)/(\w+): (\d+) in (\d+)", l)
        if m:
            rows.append(
                (
                    f"zero allocations, FuzzyPDGravity{m.group(1)} ({m.group(2)})",
                    f"{m.group(3)} in {int(m.group(4)):,} updates",
                    "met" if m.group(3) == "0" else "missed",
                )
            )
    # The run-time joint count (Arm<kAnyJoints>, ArmAny) against the fixed N = 7, the Panda both ways.
    for what in ("controller/FuzzyPDGravity7", "model/forward_dynamics", "model/M"):
        fixed, any_count = cpp_value(cpp, f"{what}/panda"), cpp_value(cpp, f"{what}/panda_any")
        if fixed and any_count:
            rows.append(
                (
                    f"run-time joint count, Panda {what.split('/')[1]}: ArmAny beside Arm7 (no target)",
                    f"{fmt_ns(any_count)} vs {fmt_ns(fixed)}, {any_count / fixed:.2f}x",
                    "measured",
                )
            )
    for name in ("sim/pelican/FuzzyPDGravity7/rk4x10/record=0", "sim/pelican/PDGravity/rk4x10/record=0"):
        ips = cpp_value(cpp, name, "items_per_second")
        if ips:
            rows.append(
                (
                    f">= 500 000 control steps/s per core, Pelican RK4 x 10 ({name.split('/')[2]})",
                    f"{ips:,.0f} steps/s (CPU time)",
                    "met" if ips >= 5e5 else f"missed ({5e5 / ips:.2f}x short)",
                )
            )
    arms = (("puma560", "PUMA 560"), ("ur5", "UR5 (URDF)"), ("panda", "Panda (URDF)"))
    for (arm, label), what in itertools.product(
        arms,
        (
            "rnea (inverse dynamics)",
            "crba (mass matrix)",
            "fd (forward dynamics, fuzzyarm by LDLT)",
            "aba (forward dynamics, fuzzyarm by articulated bodies)",
        ),
    ):
        r = ratio_from(
            pin_lines,
            re.escape(arm)
            + r" \(recursive\) "
            + re.escape(what)
            + r": fuzzyarm .* fuzzyarm/pinocchio ([\d.]+)x",
        )
        if r is not None:
            rows.append(
                (
                    f"{label} {what} no slower than Pinocchio",
                    f"fuzzyarm/pinocchio = {r:.2f}x",
                    "met" if r <= 1.0 else f"missed ({r:.2f}x slower)",
                )
            )
    for arm, label in arms:
        r = ratio_from(pin_lines, re.escape(arm) + r" \(recursive\) forward dynamics: .* aba/ldlt ([\d.]+)x")
        if r is not None:
            rows.append(
                (
                    f"{label} forward dynamics: LDLT of CRBA (what Arm uses) no slower than our ABA",
                    f"fuzzyarm aba/ldlt = {r:.2f}x",
                    "met (LDLT)" if r >= 1.0 else "missed (ABA is faster here)",
                )
            )
    return rows


def write_report(
    path: Path,
    info: dict,
    cpp: dict,
    fl: dict,
    pin: dict,
    pyrows: list[dict],
    loop: list[dict],
    tune: dict,
    fit_s: float | None = None,
) -> str:
    L = [
        "# fuzzyarm benchmark results",
        "",
        f"- Date: {info['date']}",
        f"- Commit: {info['commit']}",
        f"- Machine: {info['cpu']}, nproc = {info['nproc']}, load average at the end {info['load']} "
        "(shared machine: other builds ran at the same time)",
        f"- Python {info['python']}, installed fuzzyarm {info['fuzzyarm']} (the Python rows time the installed "
        "package, the C++ rows the tree); produced by `python bench/compare.py`",
        "",
        "C++ figures are Google Benchmark CPU time per call, median of "
        f"{cpp.get('repetitions', '?')} repetitions; peer figures are thread CPU time per call, median of "
        "repeated batches (C++) or wall time, median of repeated runs (Python). The latency tail is wall "
        "time per update (steady_clock).",
        "",
    ]
    L += ["## Targets", "", "| target | measured | verdict |", "|---|---|---|"]
    L += [
        f"| {a} | {b} | {c} |" for a, b, c in targets(cpp, fl.get("lines", []), pin.get("lines", []), fit_s)
    ]
    L += ["", "## C++ peers", ""]
    for name, peer in (
        ("fuzzylite 6 (fuzzyarm-bench-fuzzylite)", fl),
        ("Pinocchio (fuzzyarm-bench-pinocchio)", pin),
    ):
        L.append(f"### {name}")
        L.append("")
        if "missing" in peer:
            L.append(f"Not run: {peer['missing']}")
        else:
            L.append("```")
            L += peer["lines"]
            L.append("```")
            if peer["rc"] != 0:
                L.append(f"exit code {peer['rc']} (a DISAGREE line above)")
        L.append("")
    L += [
        "## Python peers",
        "",
        "| comparison | fuzzyarm | peer | peer / fuzzyarm | max abs diff (tolerance) |",
        "|---|---|---|---|---|",
    ]
    for r in pyrows + loop:
        if "gap" in r:
            L.append(f"| {r['what']} | GAP: {r['gap']} | | | |")
            continue
        agree = "ok" if r["diff"] <= r["tol"] else "DISAGREE"
        note = f" ({r['unit_note']})" if "unit_note" in r else ""
        L.append(
            f"| {r['what']}{note} | {r['ours_label']} {fmt_ns(r['ours'])} | {fmt_ns(r['peer'])} | "
            f"{r['peer'] / r['ours']:.1f}x | {r['diff']:.2g} ({r['tol']:g}, {agree}) |"
        )
    L += ["", "### Tuning: our PSO vs pyswarms (bench/compare_tuning.py)", ""]
    if "gap" in tune:
        L.append(f"GAP: {tune['gap']}")
    else:
        t = tune["result"]
        b = t["budget"]
        L += [
            f"Budget: {b['swarm']} particles x {b['generations']} generations ({b['simulations_per_run']} simulations "
            f"per run), {b['seeds']} seeds.",
            "",
            "| | ours | pyswarms | pyswarms / ours |",
            "|---|---|---|---|",
            f"| Pelican tuning: median best cost | {t['ours_median_best_cost']:.6g} | {t['pyswarms_median_best_cost']:.6g} | |",
            f"| Pelican tuning: median wall time | {t['ours_median_wall_s']:.3f} s | {t['pyswarms_median_wall_s']:.3f} s | "
            f"{t['pyswarms_median_wall_s'] / t['ours_median_wall_s']:.2f}x |",
            f"| 10-D Rastrigin: median best cost | {t['rastrigin10_ours_median_cost']:.6g} | {t['rastrigin10_pyswarms_median_cost']:.6g} | |",
            f"| 10-D Rastrigin: median wall time | {t['rastrigin10_ours_median_wall_s'] * 1e3:.1f} ms | "
            f"{t['rastrigin10_pyswarms_median_wall_s'] * 1e3:.1f} ms | "
            f"{t['rastrigin10_pyswarms_median_wall_s'] / t['rastrigin10_ours_median_wall_s']:.2f}x |",
        ]
    L += ["", "## Latency tail (fuzzyarm-bench)", "", "```"] + cpp.get("lines", []) + ["```", ""]
    L += ["## All C++ cases (fuzzyarm-bench, median CPU time per call)", ""]
    if "missing" in cpp:
        L.append(f"Not run: {cpp['missing']}")
    else:
        L += ["| case | CPU time | items/s |", "|---|---|---|"]
        for name, b in cpp["benchmarks"].items():
            ips = b["items_per_second"]
            L.append(
                f"| {name} | {fmt_ns(b['cpu_ns'])} | {ips:,.0f} |"
                if ips
                else f"| {name} | {fmt_ns(b['cpu_ns'])} | |"
            )
    text = "\n".join(L) + "\n"
    path.write_text(text)
    return text


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build-dir", type=Path, default=ROOT / "build" / "bench")
    ap.add_argument("--no-build", action="store_true", help="use the executables already in --build-dir")
    ap.add_argument("--quick", action="store_true", help="fewer repetitions (a smoke run, figures are rough)")
    ap.add_argument("--out", type=Path, default=ROOT / "bench" / "results.md")
    a = ap.parse_args(argv)
    if not a.no_build:
        build(a.build_dir)
    info = machine()
    print("C++ benchmarks ...", flush=True)
    cpp = run_cpp(a.build_dir, a.quick)
    fl = run_peer(a.build_dir, "fuzzyarm-bench-fuzzylite", a.quick)
    pin = run_peer(a.build_dir, "fuzzyarm-bench-pinocchio", a.quick)
    print("Python fuzzy peers ...", flush=True)
    pyrows = fuzzy_peers(a.quick)
    print("closed loop vs SciPy ...", flush=True)
    loop = closed_loop_peer(a.quick)
    print("tuning vs pyswarms ...", flush=True)
    tune = tuning_peer(a.quick)
    print("estimator fit ...", flush=True)
    fit_s = estimator_fit_seconds(a.quick)
    info["load"] = " ".join(f"{x:.2f}" for x in os.getloadavg())
    print(write_report(a.out, info, cpp, fl, pin, pyrows, loop, tune, fit_s))
    print(f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
