"""Fault campaign (issue 15): randomized sequences of valid and invalid calls from several
threads at once: builder changes and batch evaluations on ONE shared fuzzy system, closed-loop
simulations with good and bad options, controller updates with glitches and NaN. Checked: no
crash, only ValueError/TypeError as errors, no NaN torque, no torque beyond the limits, and
bit-identical results where determinism is promised (a simulation repeated, a batch evaluated
twice on an unchanged system). Bounded by a fixed case count (a few seconds), printed."""

from __future__ import annotations

import math
import threading

import numpy as np
from fuzzyarm import control, fuzzy, models, sim

THREADS = 4
CASES_PER_THREAD = 1000
PELICAN = models.pelican()
LIMITS = np.array([150.0, 15.0])  # the Pelican's torque limits [N m]
CONTROLLERS = ("pid", "pd-gravity", "computed-torque", "modified-pd-gravity", "fuzzy-pd-gravity")
USER_ERRORS = (ValueError, TypeError)


def _bad_number(rng):
    return rng.choice([math.nan, math.inf, -math.inf, 1e300, -1e300, 1e10, 0.0, -1.0])


def _torque_ok(tau) -> bool:
    tau = np.asarray(tau)
    return bool(np.isfinite(tau).all() and (np.abs(tau) <= LIMITS * (1 + 1e-12)).all())


class Campaign:
    def __init__(self):
        self.shared = fuzzy.pd_rule_base()
        self.lock = threading.Lock()
        self.counts: dict[str, int] = {}
        self.failures: list[str] = []

    def note(self, kind: str) -> None:
        with self.lock:
            self.counts[kind] = self.counts.get(kind, 0) + 1

    def fail(self, kind: str, failure: str) -> None:
        with self.lock:
            if len(self.failures) < 20:
                self.failures.append(f"{kind}: {failure}")

    # --- the actions ---
    def builder(self, rng):
        s = self.shared
        choice = rng.integers(6)
        try:
            if choice == 0:
                s.configure(defuzz=str(rng.choice(["coa", "cog", "mom", "bisector", "nonsense"])))
            elif choice == 1:
                s.configure(resolution=int(rng.choice([11, 101, 201, 0, -5])))
            elif choice == 2:
                s.configure(preset=str(rng.choice(["max-min", "sum-min", "max-drastic-product", "bad"])))
            elif choice == 3:  # terms cannot be removed: change a copy, evaluate it
                t = s.copy()
                t.add_term(
                    "e", f"t{rng.integers(1 << 30)}", "trimf", [-1.0, 0.0, float(rng.choice([1.0, -2.0]))]
                )
                t.evaluate_batch(rng.uniform(-1, 1, (10, 2)))
            elif choice == 4:
                s.add_rule(
                    str(rng.choice(["if e is NB then u is PB", "if e is nothing then u is PB", "garbage"]))
                )
            else:
                s.validate()
        except USER_ERRORS:
            pass
        self.note("builder")

    def evaluate(self, rng):
        X = rng.uniform(-1.5, 1.5, (int(rng.integers(1, 3000)), 2))
        if rng.random() < 0.2:
            X[rng.integers(X.shape[0]), rng.integers(2)] = _bad_number(rng)
        try:
            Y = self.shared.evaluate_batch(X, scalar=str(rng.choice(["double", "float", "fixed"])))
        except USER_ERRORS:  # the shared system may be invalid at this moment (another thread's change)
            self.note("evaluate_batch (refused)")
            return
        if Y.shape[0] != X.shape[0] or not np.isfinite(Y).all():
            self.fail("evaluate_batch", f"shape {Y.shape} or non-finite output")
        self.note("evaluate_batch")

    def evaluate_deterministic(self, rng):
        s = fuzzy.pd_rule_base(defuzz=str(rng.choice(["coa", "cog", "mom"])))
        X = rng.uniform(-1.2, 1.2, (2000, 2))
        a, b = s.evaluate_batch(X), s.evaluate_batch(X)
        if not np.array_equal(a, b):
            self.fail("evaluate_batch twice", "results differ")
        self.note("evaluate_batch twice")

    def simulate(self, rng):
        name = str(rng.choice(CONTROLLERS))
        options = {
            "Ts": 1e-3,
            "substeps": int(rng.integers(1, 12)),
            "seed": int(rng.integers(0, 1000)),
            "injection": str(rng.choice(["none", "torque", "reference"])),
            "disturbance_sigma": [0.5, 0.05],
            "measurement_sigma_q": float(rng.choice([0.0, 1e-4])),
            "record": True,
        }
        duration = float(rng.uniform(0.01, 0.15))
        bad = rng.random() < 0.3
        if bad:  # one invalid option or argument
            key = str(rng.choice(["substeps", "seed", "Ts", "duration", "disturbance_sigma", "injection"]))
            value = {
                "substeps": rng.choice([0, 1.5, 10**6]),
                "seed": rng.choice([-1, 2.5]),
                "Ts": _bad_number(rng),
                "duration": rng.choice([1e-5, -1.0, math.nan]),
                "disturbance_sigma": [math.nan, 1.0],
                "injection": "sideways",
            }[key]
            if key == "duration":
                duration = float(value)
            else:
                options[key] = value.item() if hasattr(value, "item") else value
        target = rng.uniform(-1.0, 1.0, 2)
        try:
            c = control.make(name, PELICAN)
            r = sim.simulate(PELICAN, c, sim.step(target), duration, **options)
        except USER_ERRORS:
            self.note("simulate (refused)")
            return
        if not _torque_ok(r.torque):
            self.fail("simulate", f"{name}: torque non-finite or beyond limits")
        if rng.random() < 0.3:  # determinism: the same job again, bit for bit
            again = sim.simulate(PELICAN, control.make(name, PELICAN), sim.step(target), duration, **options)
            if not (np.array_equal(r.torque, again.torque) and np.array_equal(r.q, again.q)):
                self.fail("simulate", f"{name}: a repeated run differs")
        self.note("simulate")

    def updates(self, rng):
        c = control.make(str(rng.choice(CONTROLLERS)), PELICAN)
        q = np.zeros(2)
        for k in range(int(rng.integers(50, 400))):
            q = q + rng.normal(0, 1e-3, 2)
            qm, qd = q.copy(), rng.normal(0, 0.1, 2)
            roll = rng.random()
            if roll < 0.05:
                qm[rng.integers(2)] = _bad_number(rng)  # glitch: NaN, inf or a huge finite value
            elif roll < 0.08:
                qd[rng.integers(2)] = _bad_number(rng)
            elif roll < 0.09:
                c.reset()
            tau = c.update(qm, qd, [0.3, 0.1])
            if not _torque_ok(tau):
                self.fail("controller update", f"torque {tau} at sample {k}")
                break
        self.note("controller update")

    def run_thread(self, seed: int):
        rng = np.random.default_rng(seed)
        actions = (self.builder, self.evaluate, self.evaluate_deterministic, self.simulate, self.updates)
        weights = np.array([3, 3, 1, 2, 2], dtype=float)
        for _ in range(CASES_PER_THREAD):
            action = actions[rng.choice(len(actions), p=weights / weights.sum())]
            try:
                action(rng)
            except Exception as exc:  # anything but a documented user error is a failure
                self.fail(action.__name__, f"{type(exc).__name__}: {exc}")
                self.note(action.__name__ + " (failed)")


def test_fault_campaign():
    campaign = Campaign()
    threads = [threading.Thread(target=campaign.run_thread, args=(1000 + i,)) for i in range(THREADS)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    total = sum(campaign.counts.values())
    print(
        f"fault campaign: {total} cases on {THREADS} threads: "
        + ", ".join(f"{k} {v}" for k, v in sorted(campaign.counts.items()))
    )
    assert campaign.failures == []
    assert total == THREADS * CASES_PER_THREAD
    # Both the accepted and the refused paths were reached.
    assert campaign.counts.get("simulate", 0) > 0 and campaign.counts.get("simulate (refused)", 0) > 0
    assert campaign.counts.get("evaluate_batch", 0) > 0
