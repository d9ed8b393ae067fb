"""fuzzyarm.tuning: PSO with constriction (eqs. 19-23), projected gradient descent, the batched
controller-tuning cost, executors (Dask LocalCluster), the CLI and the shipped gains.

Budgets are small (2 cores): the whole file runs in well under 3 minutes."""

from __future__ import annotations

import json
import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from fuzzyarm import control, sim, tuning
from fuzzyarm.experiments import steps

# ----------------------------------------------------------------------------- test functions

SHIFT = np.array([1.234, -2.5, 0.7, 3.1, -0.4, 2.2, -3.3, 0.1, 4.0, -1.1])


def sphere(X):  # minimum 0 at SHIFT (off the box centre, so no centre bias helps)
    X = np.atleast_2d(X)
    return np.sum((X - SHIFT[: X.shape[1]]) ** 2, axis=1)


def rosenbrock(X):  # minimum 0 at (1, ..., 1)
    X = np.atleast_2d(X)
    return np.sum(100.0 * (X[:, 1:] - X[:, :-1] ** 2) ** 2 + (1.0 - X[:, :-1]) ** 2, axis=1)


def rastrigin(X):  # minimum 0 at 0; local minima near every integer point
    X = np.atleast_2d(X)
    return 10.0 * X.shape[1] + np.sum(X**2 - 10.0 * np.cos(2.0 * np.pi * X), axis=1)


def box(d, half=5.12):
    return np.full(d, -half), np.full(d, half)


# ----------------------------------------------------------------------------- constriction


def test_constriction_value_and_paper_sign():
    phi = 4.1
    expected = 2.0 / abs(2.0 - phi - math.sqrt(phi**2 - 4.0 * phi))
    assert tuning.constriction(2.05, 2.05) == pytest.approx(0.7298437881, abs=1e-10)
    assert tuning.constriction(2.05, 2.05) == pytest.approx(expected, rel=1e-15)
    # eq. 21 as printed (no absolute value) is negative for every phi > 4
    for c in (2.05, 2.5, 3.0):
        assert tuning.paper_constriction(c, c) < 0
        assert tuning.paper_constriction(c, c) == pytest.approx(-tuning.constriction(c, c), rel=1e-15)
    with pytest.raises(ValueError, match="phi = 4.0"):
        tuning.constriction(2.0, 2.0)


# ----------------------------------------------------------------------------- PSO on test functions


@pytest.mark.parametrize("d", [2, 5, 10])
def test_pso_sphere(d):
    # budget 30 particles x 301 generations; tolerance 1e-8 on every seed
    for seed in range(5):
        res = tuning.pso(sphere, box(d), swarm=30, iterations=300, seed=seed)
        assert res.cost < 1e-8, (d, seed, res.cost)
        assert np.allclose(res.x, SHIFT[:d], atol=1e-4)
        assert res.evaluations == 30 * 301 == res.simulations


def test_pso_rosenbrock():
    # 2-D: 30 x 301 evaluations reach 1e-8 on every seed
    for seed in range(5):
        res = tuning.pso(rosenbrock, box(2), swarm=30, iterations=300, seed=seed)
        assert res.cost < 1e-8 and np.allclose(res.x, 1.0, atol=1e-3), (seed, res.cost)
    # 5-D: the constricted gbest swarm finds the valley (< 0.05 with 40 x 1001 evaluations) ...
    res = tuning.pso(rosenbrock, box(5), swarm=40, iterations=1000, seed=0)
    assert res.cost < 0.05
    # ... and gradient descent polishes it to the optimum
    pol = tuning.gradient_descent(rosenbrock, box(5), x0=res.x, max_iterations=3000)
    assert pol.cost < 1e-10 and np.allclose(pol.x, 1.0, atol=1e-4)


def test_pso_rastrigin():
    # 2-D: global optimum on every seed (30 x 201 evaluations)
    for seed in range(5):
        res = tuning.pso(rastrigin, box(2), swarm=30, iterations=200, seed=seed)
        assert res.cost < 1e-8 and np.allclose(res.x, 0.0, atol=1e-4), (seed, res.cost)
    # 5-D (11^5 local minima in the box): 40 x 401 evaluations; the best seed reaches the global
    # optimum, the median is within two of the lowest local minima (cost 0.995 each)
    costs = [tuning.pso(rastrigin, box(5), swarm=40, iterations=400, seed=s).cost for s in range(5)]
    assert min(costs) < 1e-3
    assert float(np.median(costs)) < 2.0


# ----------------------------------------------------------------------------- gradient descent


@pytest.mark.parametrize("d", [2, 5, 10])
def test_gradient_descent_smooth(d):
    res = tuning.gradient_descent(sphere, box(d), x0=np.full(d, -4.0), max_iterations=100)
    assert res.cost < 1e-12 and np.allclose(res.x, SHIFT[:d], atol=1e-6)
    res = tuning.gradient_descent(rosenbrock, box(d), x0=np.full(d, -1.2), max_iterations=5000)
    assert res.cost < 1e-8, res.cost
    assert np.allclose(res.x, 1.0, atol=1e-3)
    assert res.evaluations == res.simulations
    assert all(b <= a for a, b in zip(res.history, res.history[1:]))  # Armijo: monotone


def test_gradient_descent_projects_onto_bounds():
    # the unconstrained optimum SHIFT[:2] = (1.234, -2.5) lies outside [0, 1]^2: KKT point (1, 0)
    res = tuning.gradient_descent(
        sphere, (np.zeros(2), np.ones(2)), x0=np.array([0.2, 0.9]), max_iterations=200
    )
    assert np.allclose(res.x, [1.0, 0.0], atol=1e-9)
    assert res.cost == pytest.approx(0.234**2 + 2.5**2, rel=1e-9)


def test_gradient_descent_budget_cap():
    res = tuning.gradient_descent(
        rosenbrock, box(3), x0=np.full(3, -1.2), max_iterations=10**6, max_evaluations=500
    )
    assert res.evaluations <= 500


# ----------------------------------------------------------------------------- PSO rules


class Recorder:
    """A batched cost that records every point it was asked for."""

    def __init__(self, f):
        self.f, self.calls = f, []

    def __call__(self, X):
        self.calls.append(np.array(X, copy=True))
        return self.f(X, len(self.calls))


def test_personal_best_kept_unless_strictly_better():
    init = np.array([[0.1, 0.2], [0.3, 0.4], [0.5, 0.6]])
    # equal costs forever: no memory is ever replaced, the global best stays particle 0's start
    rec = Recorder(lambda X, k: np.zeros(len(X)))
    res = tuning.pso(rec, (np.zeros(2), np.ones(2)), swarm=3, iterations=5, seed=1, init=init)
    assert np.array_equal(res.x, init[0]) and res.history == [0.0] * 6
    # costs worsen each generation: the memory keeps the initial positions
    rec = Recorder(lambda X, k: k + np.arange(len(X), dtype=float))
    res = tuning.pso(rec, (np.zeros(2), np.ones(2)), swarm=3, iterations=5, seed=1, init=init)
    assert np.array_equal(res.x, init[0]) and res.cost == 1.0
    # costs improve each generation: the best is particle 0 of the last generation
    rec = Recorder(lambda X, k: -k + np.arange(len(X), dtype=float))
    res = tuning.pso(rec, (np.zeros(2), np.ones(2)), swarm=3, iterations=5, seed=1, init=init)
    assert np.array_equal(res.x, rec.calls[-1][0]) and res.cost == -6.0
    assert len(rec.calls) == 6 and all(c.shape == (3, 2) for c in rec.calls)  # one batch per generation


def test_pso_history_is_monotone_and_nonfinite_costs_never_win():
    def f(X):
        c = sphere(X)
        return np.where(X[:, 0] > 1.0, np.nan, c)  # the true optimum (x0 = 1.234) returns NaN

    res = tuning.pso(f, box(2), swarm=20, iterations=100, seed=3)
    assert math.isfinite(res.cost) and res.x[0] <= 1.0
    assert res.x[0] == pytest.approx(1.0, abs=1e-3)
    assert all(b <= a for a, b in zip(res.history, res.history[1:]))


@pytest.mark.parametrize("mode", ["reflect", "clamp"])
def test_bounds_are_respected(mode):
    # optimum (10, -10, 0.25) outside the box in x0, x1: the constrained optimum is (1, -1, 0.25)
    lo, hi = np.array([-1.0, -1.0, 0.0]), np.array([1.0, 1.0, 0.5])
    for seed in range(3):
        rec = Recorder(lambda X, k: np.sum((X - np.array([10.0, -10.0, 0.25])) ** 2, axis=1))
        res = tuning.pso(
            rec, (lo, hi), swarm=10, iterations=400, seed=seed, bounds_mode=mode, velocity_fraction=1.0
        )
        pts = np.vstack(rec.calls)
        assert np.all(pts >= lo) and np.all(pts <= hi)
        assert np.allclose(res.x[:2], [1.0, -1.0], atol=1e-6)
        if mode == "reflect":
            assert res.x[2] == pytest.approx(0.25, abs=1e-3)
        # (clamp zeroes the velocity at a bound; a swarm may stall there, the documented drawback)


def test_reflect_rule():
    lo, hi = np.zeros(4), np.ones(4)
    x, v = tuning.optimizers._reflect(
        np.array([1.2, -0.3, 2.5, 0.4]), np.array([1.0, -1.0, 2.0, 0.1]), lo, hi
    )
    assert np.allclose(x, [0.8, 0.3, 0.5, 0.4])
    assert np.array_equal(v, [-1.0, 1.0, 2.0, 0.1])  # flipped after one crossing, not after two


def test_determinism_per_seed():
    a = tuning.pso(rastrigin, box(3), swarm=10, iterations=20, seed=7)
    b = tuning.pso(rastrigin, box(3), swarm=10, iterations=20, seed=7)
    c = tuning.pso(rastrigin, box(3), swarm=10, iterations=20, seed=8)
    assert np.array_equal(a.x, b.x) and a.history == b.history
    assert not np.array_equal(a.x, c.x)


def test_optimizer_errors_name_bad_values():
    with pytest.raises(ValueError, match=r"dimension 1 .*\[2.0, 1.0\]"):
        tuning.pso(sphere, (np.array([0.0, 2.0]), np.array([1.0, 1.0])))
    with pytest.raises(ValueError, match="swarm must be a positive integer, got 0"):
        tuning.pso(sphere, box(2), swarm=0)
    with pytest.raises(ValueError, match="bounds_mode"):
        tuning.pso(sphere, box(2), bounds_mode="wrap")
    with pytest.raises(ValueError, match="init"):
        tuning.pso(sphere, box(2), swarm=4, init=np.array([[9.0, 0.0]]))
    with pytest.raises(ValueError, match="backtrack must be in"):
        tuning.gradient_descent(sphere, box(2), backtrack=1.5)


# ----------------------------------------------------------------------------- tuning problem

TARGETS = ((math.pi / 10, math.pi / 30), (math.pi / 2, math.pi / 4))


def small_problem(scenarios=("certain", "uncertain", "disturbed"), seeds=(1,), targets=TARGETS, duration=1.5):
    return steps.tuning_problem(targets, scenarios, seeds, duration=duration)


def test_problem_validation_messages():
    with pytest.raises(ValueError, match="'Kq' is not a parameter of fuzzy-pd-gravity"):
        steps.tuning_problem(free=[tuning.Param("Kq", 1.0, 2.0)])
    with pytest.raises(ValueError, match=r"Kp .*log scale.*got 0.0"):
        tuning.Param("Kp", 0.0, 10.0, log=True)
    with pytest.raises(ValueError, match=r"theta\[1\].*\[3.0, 1.0\]"):
        tuning.Param("theta", 3.0, 1.0, joint=1)
    with pytest.raises(ValueError, match="has no joint 5"):
        steps.tuning_problem(free=[tuning.Param("theta", 0.0, 1.0, joint=5)])
    with pytest.raises(ValueError, match="'windy'"):
        tuning.Case.parse("windy", (0.1, 0.1))


def test_problem_round_trip_and_decode():
    p = small_problem()
    q = tuning.TuningProblem.from_dict(json.loads(json.dumps(p.to_dict())))
    assert q.to_dict() == p.to_dict()
    assert p.labels == ["Kp", "Kv", "K", "gamma", "theta[0]", "theta[1]", "lambda", "S_scale", "A"]
    x = p.encode(p.base_params())
    params = p.decode(x)
    for key, val in p.base_params().items():
        assert params[key] == (val if isinstance(val, str) else pytest.approx(val, rel=1e-12)), key
    lo, hi = p.bounds
    params = p.decode(hi)
    # the default bounds' upper corner (wide bounds: theta up to each joint's torque limit)
    assert params["Kp"] == pytest.approx([1e5, 1e5]) and params["theta"] == pytest.approx([150.0, 15.0])
    control.make("fuzzy-pd-gravity", sim.scenario("certain")[0], **params)  # a valid controller
    # 2 targets x (certain + uncertain + disturbed x 1 seed)
    assert p.simulations_per_candidate == 6


def test_cost_matches_its_definition():
    p = small_problem(scenarios=("certain", "disturbed"), seeds=(1, 2), targets=TARGETS[:1])
    params = p.base_params()
    model, plant = sim.scenario("certain")
    ctl = control.make("fuzzy-pd-gravity", model, **params)
    q = np.array(TARGETS[0])
    sigma = sim.paper_disturbance(plant, q, "torque", 0.4)
    runs = [sim.simulate(plant, ctl, sim.step(q), 1.5)] + [
        sim.simulate(plant, ctl, sim.step(q), 1.5, injection="torque", disturbance_sigma=sigma, seed=s)
        for s in (1, 2)
    ]

    def per_run(r):
        sat = np.any(np.asarray(r.saturated_mask), axis=1).mean() if np.ndim(r.saturated_mask) == 2 else 0.0
        return float(np.sum(np.asarray(r.itae) / q)) + 10.0 * sat

    expected = 0.5 * (per_run(runs[0]) + 0.5 * (per_run(runs[1]) + per_run(runs[2])))
    assert p.evaluate_params([params])[0] == pytest.approx(expected, rel=1e-9)


def test_divergence_is_penalised():
    # Kv at its floor with huge Kp and no filter damping: an unstable loop must cost >= the penalty
    p = steps.tuning_problem(
        TARGETS[1:],
        ("certain",),
        duration=1.0,
        free=[tuning.Param("Kp", 1.0, 1e7, log=True), tuning.Param("Kv", 0.0, 1.0)],
        fixed={"tuning_mode": "off", "theta": 0.0},
        divergence_limit=50.0,
    )
    good, bad = p.cost_function()(np.array([[2.0, 0.5], [7.0, 0.0]]))
    assert good < 10 and bad >= 1e3


def test_batch_cost_is_chunking_independent():
    p = small_problem(scenarios=("certain", "disturbed"), targets=TARGETS[:1])
    lo, hi = p.bounds
    X = lo + np.random.default_rng(5).random((5, len(lo))) * (hi - lo)
    serial = p.cost_function()(X)
    with ThreadPoolExecutor(2) as ex:
        chunked = p.cost_function(executor=ex, chunks=3)(X)
    assert np.array_equal(serial, chunked)


def test_gradient_tuning_takes_its_step_options():
    # fd_step and initial_step are tune()'s defaults for the gradient method, not fixed values:
    # passing one used to be "got multiple values for keyword argument".
    p = small_problem()
    res = tuning.tune(p, method="gradient", iterations=1, fd_step=1e-2, initial_step=0.1)
    assert res.method == "gradient" and np.isfinite(res.cost)


def tiny_problem(controller="pd-gravity"):
    # one undisturbed step, 0.5 s: one simulation per candidate
    return steps.tuning_problem(TARGETS[:1], ("certain",), (1,), controller=controller, duration=0.5)


def test_evaluate_spec_refuses_a_spec_of_another_controller():
    p = tiny_problem()
    with pytest.raises(ValueError, match="controller 'pid', the problem tunes 'pd-gravity'"):
        tuning.evaluate_spec(p, {"controller": "pid", "params": {}})
    # a spec of its own controller, and bare parameters, are costed as before (two simulations)
    cost = p.evaluate_params([p.base_params()])[0]
    assert tuning.evaluate_spec(p, {"controller": "pd-gravity", "params": {}}) == cost
    assert tuning.evaluate_spec(p, {}) == cost


def test_gradient_tuning_refuses_pso_options():
    p = tiny_problem()
    with pytest.raises(ValueError, match=r"PSO options.*got seed=3$"):
        tuning.tune(p, method="gradient", seed=3, iterations=0)
    with pytest.raises(ValueError, match=r"PSO options.*got seed=0, swarm=16"):
        tuning.tune(p, method="gradient", seed=0, swarm=16, iterations=0)  # the old defaults too
    res = tuning.tune(p, method="gradient", iterations=0)  # the start point: one simulation
    assert res.method == "gradient" and res.simulations == 1


def test_cli_tune_with_the_gradient_method(tmp_path):
    # the CLI always has a --seed and a --swarm; it passes neither to the gradient method
    from fuzzyarm import cli

    out = tmp_path / "g.json"
    argv = ["tune", "--controller", "pd-gravity", "--method", "gradient", "--scenario", "certain"]
    argv += ["--target", "pi/10,pi/30", "--duration", "0.5", "--iterations", "0", "--quiet"]
    assert cli.main(argv + ["--out", str(out)]) == 0
    doc = json.loads(out.read_text())
    assert doc["budget"]["method"] == "gradient" and doc["budget"]["simulations"] == 1


def test_tuning_improves_itae_on_held_out_seeds():
    p = small_problem()
    res = tuning.tune(p, method="pso", seed=0, swarm=8, iterations=4)
    default = p.base_params()
    assert res.cost <= p.evaluate_params([default])[0]
    assert res.simulations == 8 * 5 * p.simulations_per_candidate
    # held out: seeds never used in tuning, on the disturbed and uncertain-disturbed plants
    held = steps.tuning_problem(TARGETS, ("disturbed", "uncertain+torque"), (101, 102, 103), duration=1.5)

    def itae(params):
        jobs = tuning.problem._jobs_for(held, params)
        return sum(float(np.sum(r.itae)) for r in sim.simulate_batch(jobs))

    assert itae(res.params) < itae(default)


# ----------------------------------------------------------------------------- Dask


def test_dask_local_cluster_equals_serial(tmp_path):
    distributed = pytest.importorskip("distributed")
    p = small_problem(scenarios=("certain", "disturbed"), targets=TARGETS[:1], duration=1.0)
    serial = tuning.tune(p, seed=4, swarm=6, iterations=2)
    with (
        distributed.LocalCluster(
            n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        remote = tuning.tune(
            p, seed=4, swarm=6, iterations=2, executor=client.get_executor(), chunks=4, threads=1
        )
        from fuzzyarm import cli

        argv = [
            "tune",
            "--scenario",
            "certain",
            "--target",
            "pi/10,pi/30",
            "--duration",
            "0.5",
            "--swarm",
            "4",
            "--iterations",
            "1",
            "--quiet",
        ]
        assert cli.main(argv + ["--dask", cluster.scheduler_address, "--out", str(tmp_path / "d.json")]) == 0
    assert cli.main(argv + ["--out", str(tmp_path / "s.json")]) == 0
    d, s = (json.loads((tmp_path / n).read_text()) for n in ("d.json", "s.json"))
    assert (
        d["params"] == s["params"]
        and d["cost"] == s["cost"]
        and d["budget"]["dask"] == cluster.scheduler_address
    )
    assert np.array_equal(serial.x, remote.x)
    assert serial.cost == remote.cost and serial.history == remote.history
    assert serial.simulations == remote.simulations


# ----------------------------------------------------------------------------- pyswarms


def test_pso_no_worse_than_pyswarms_same_budget():
    ps = pytest.importorskip("pyswarms")
    p = small_problem(scenarios=("certain", "uncertain"), targets=TARGETS[1:], duration=1.5)
    lo, hi = p.bounds
    swarm, gens = 8, 6  # both: 8 particles x 6 batched evaluations of the same cost
    chi = tuning.constriction()
    ours, theirs = [], []
    for seed in range(5):
        f = p.cost_function()
        ours.append(tuning.pso(f, (lo, hi), swarm=swarm, iterations=gens - 1, seed=seed).cost)
        assert f.evaluations == swarm * gens
        g = p.cost_function()
        np.random.seed(seed)
        opt = ps.single.GlobalBestPSO(
            n_particles=swarm,
            dimensions=len(lo),
            options={"c1": chi * 2.05, "c2": chi * 2.05, "w": chi},
            bounds=(lo, hi),
        )
        cost, _ = opt.optimize(g, iters=gens, verbose=False)
        assert g.evaluations == swarm * gens
        theirs.append(cost)
    assert np.median(ours) <= np.median(theirs), (ours, theirs)


# ----------------------------------------------------------------------------- CLI and gains


def test_cli_tune_writes_a_usable_spec(tmp_path, capsys):
    from fuzzyarm import cli

    out = tmp_path / "g.json"
    rc = cli.main(
        [
            "tune",
            "--method",
            "gdo",
            "--scenario",
            "certain",
            "--scenario",
            "disturbed",
            "--target",
            "pi/10,pi/30",
            "--seeds",
            "1",
            "--duration",
            "1.0",
            "--swarm",
            "4",
            "--iterations",
            "1",
            "--out",
            str(out),
        ]
    )
    assert rc == 0
    err = capsys.readouterr().err
    assert "gradient descent optimization" in err and "sim/s" in err and "best cost" in err
    doc = json.loads(out.read_text())
    assert doc["command"].startswith("fuzzyarm tune") and "--swarm 4" in doc["command"]
    assert doc["budget"]["simulations"] == 4 * 2 * 2
    ctl = control.from_spec(doc, sim.scenario("certain")[0])
    assert control.to_spec(ctl)["params"]["Kp"] == doc["params"]["Kp"]
    # the recorded cost is reproducible from the recorded problem, bit for bit
    problem = tuning.TuningProblem.from_dict(doc["problem"])
    assert problem.evaluate_params([doc["params"]])[0] == doc["cost"]
    assert tuning.load_gains(out)["params"] == doc["params"]


def test_cli_rejects_bad_scenario(tmp_path, capsys):
    from fuzzyarm import cli

    assert cli.main(["tune", "--scenario", "windy", "--out", str(tmp_path / "x.json")]) == 2
    assert "'windy'" in capsys.readouterr().err


def test_shipped_gains():
    doc = tuning.load_gains()
    assert doc["controller"] == "fuzzy-pd-gravity"
    assert doc["command"].startswith("fuzzyarm tune")
    control.from_spec(doc, sim.scenario("certain")[0])
    problem = tuning.TuningProblem.from_dict(doc["problem"])
    assert {tuple(c.q_target) for c in problem.cases} == set(TARGETS)
    assert {(c.plant, c.injection) for c in problem.cases} == {
        ("certain", "none"),
        ("uncertain", "none"),
        ("certain", "torque"),
    }
    # same cost up to rounding (a rebuilt C++ core may change the last bits; same build: bit for bit)
    assert problem.evaluate_params([doc["params"]])[0] == pytest.approx(doc["cost"], rel=1e-9)
    assert doc["cost"] < problem.evaluate_params([problem.base_params()])[0]
    with pytest.raises(ValueError, match="not a gains file"):
        bad = dict(doc)
        del bad["params"]
        import pathlib
        import tempfile

        path = pathlib.Path(tempfile.mkdtemp()) / "bad.json"
        path.write_text(json.dumps(bad))
        tuning.load_gains(path)


def test_the_polish_reports_its_progress():
    calls = []
    res = tuning.tune(tiny_problem(), swarm=2, iterations=1, polish=2, callback=lambda *a: calls.append(a))
    steps = [c[0] for c in calls]
    assert steps[:2] == [0, 1] and max(steps) > 1, calls  # the PSO's generations, then the polish's
    assert all(b >= a for a, b in zip(steps, steps[1:]))
    best = [c[1] for c in calls]
    assert all(b <= a for a, b in zip(best, best[1:])) and best[-1] == pytest.approx(res.cost)
    evaluations = [c[2] for c in calls]
    assert evaluations == sorted(evaluations) and evaluations[-1] <= res.evaluations
