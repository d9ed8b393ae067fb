"""The fast-tracking group (issue 12, point 5): motions where B + C matters, every controller
tuned alike on them, the learned basis term offline and online, and claims with intervals."""

from __future__ import annotations

import json
import math
import re
import subprocess
import sys

import numpy as np
import pytest
from fuzzyarm import sim, tuning
from fuzzyarm.experiments import gains, tracking
from fuzzyarm.experiments import steps as experiment
from fuzzyarm.spec import ControllerSpec

ALL_MOTIONS = {**tracking.TRAIN_MOTIONS, **tracking.EXCITATION_MOTIONS, **tracking.HELD_OUT_MOTIONS}


def _rms(x):
    return np.sqrt(np.mean(np.asarray(x) ** 2, axis=0))


def test_motions_lie_on_the_basis_grid_and_the_held_out_ones_are_new():
    t = np.arange(0.0, tracking.FIT_DURATION, 1e-3)
    for name, motion in ALL_MOTIONS.items():
        q, qd, _ = motion.sample(t)
        x = np.column_stack([q[:, 1], qd[:, 0], qd[:, 1]])
        lo = np.array([g[0] for g in tracking.GRID])
        hi = np.array([g[1] for g in tracking.GRID])
        assert np.all(x >= lo) and np.all(x <= hi), name
    seen = {*tracking.TRAIN_MOTIONS.values(), *tracking.EXCITATION_MOTIONS.values()}
    assert not seen & set(tracking.HELD_OUT_MOTIONS.values())
    # a sinusoid starts on its reference; a quintic at rest
    q0, qd0 = tracking.HELD_OUT_MOTIONS["sine h1"].initial_state()
    assert np.any(qd0 != 0)
    q0, qd0 = tracking.HELD_OUT_MOTIONS["quintic h"].initial_state()
    assert np.all(q0 == 0) and np.all(qd0 == 0)


def test_b_plus_c_is_a_real_share_of_the_torque_on_the_held_out_motions():
    """What makes the group worth running: on the paper's steps B + C is under 0.006 N m."""
    model, plant = experiment.plants()["certain"]
    t = np.arange(0.0, tracking.DURATION, 1e-3)
    for name, motion in tracking.HELD_OUT_MOTIONS.items():
        q, qd, qdd = motion.sample(t)
        terms = plant.dynamics_terms_batch(q, qd, qdd)
        tau = sum(terms.values())
        share = _rms(terms["coriolis_centrifugal"]) / _rms(tau)
        assert share[1] > 0.1, (name, share)  # joint 2: 15 to 45 %
        assert np.abs(terms["coriolis_centrifugal"]).max() > 0.2, name  # [N m]


def test_the_offline_fit_learns_b_plus_c_and_friction_from_the_plants_own_log():
    """Fitted from a log of PD + gravity (no B + C model in it) on the training and excitation
    motions; checked against the plant's true B + C + friction on the held-out sinusoids."""
    fitted = tracking.fit_for("certain")
    assert fitted.inputs == list(tracking.INPUTS) and fitted.expansion.num_rules == tracking.SETS**3
    _, plant = experiment.plants()["certain"]
    t = np.arange(0.0, tracking.DURATION, 1e-3)
    for name in ("sine h1", "sine h2"):
        q, qd, _ = tracking.HELD_OUT_MOTIONS[name].sample(t)
        terms = plant.dynamics_terms_batch(q, qd, np.zeros_like(qd))
        truth = terms["coriolis_centrifugal"] + terms["friction"]
        relative = _rms(fitted.predict(q, qd) - truth) / _rms(truth)
        assert np.all(relative < 0.10), (name, relative)


def test_every_tracking_controller_is_tuned_alike_and_its_cost_reproduces():
    table = tracking.load_table()
    assert set(table) == set(tracking.CONTROLLERS)
    budgets = set()
    for label, doc in table.items():
        free = tracking.free_params(label)
        # the step tuning's bounds for every parameter both have
        step_free = {
            p.label: p for p in tuning.default_free_params(*_name_rule(label), torque_limits=PELICAN_LIMITS)
        }
        for p in free:
            if p.label in step_free:
                assert (p.lower, p.upper, p.log) == (
                    step_free[p.label].lower,
                    step_free[p.label].upper,
                    step_free[p.label].log,
                ), (label, p.label)
        info = doc.extra  # what the tuner recorded beside the gains
        tuned = tuning.tuned_values(doc.to_dict())  # read from params (and basis): each value is stored once
        assert list(tuned) == [p.label for p in free], label
        assert info["bounds_hit"] == tuning.bounds_hit(free, [p.to_search(tuned[p.label]) for p in free])
        budgets.add(
            json.dumps({k: info["budget"][k] for k in ("seed", "swarm", "iterations", "evaluations")})
        )
        assert {k: info["budget"][k] for k in ("seed", "swarm", "iterations")} == {
            k: gains.BUDGET[k] for k in ("seed", "swarm", "iterations")
        }
        assert info["command"].startswith("fuzzyarm tune-all --tracking --only "), label
        # the same build: bit for bit; another compiler may change the last bits
        assert tracking.tuning_cost(label, [doc])[0] == pytest.approx(info["cost"], rel=1e-9), label
    assert len(budgets) == 1  # the same number of evaluations for everyone


PELICAN_LIMITS = sim.scenario("certain")[0].torque_limits


def _name_rule(label):
    name, fixed, _ = tracking.CONTROLLERS[label]
    return name, fixed.get("rule_base", "7"), fixed


def test_free_sets_leave_out_what_has_no_effect():
    labels = {label: [p.label for p in tracking.free_params(label)] for label in tracking.CONTROLLERS}
    assert "theta[0]" in labels[tracking.PROPOSED] and "S_scale" in labels[tracking.PROPOSED]
    for label in (tracking.OFFLINE, tracking.ONLINE):
        assert not {"theta[0]", "theta[1]", "S_scale"} & set(labels[label])
    assert "lambda" not in labels[tracking.OFFLINE] and "lambda" in labels[tracking.ONLINE]
    assert labels[tracking.ONLINE][-1] == "adaptation_gain"


def test_tune_starts_from_the_defaults_and_keeps_the_best():
    doc = tracking.tune(tracking.ONLINE, budget={"swarm": 3, "iterations": 1})
    defaults = tracking.default_table()[tracking.ONLINE]  # the first particle
    assert doc["cost"] <= tracking.tuning_cost(tracking.ONLINE, [defaults])[0]
    assert tracking.tuning_cost(tracking.ONLINE, [ControllerSpec.from_dict(doc)])[0] == doc["cost"]
    assert doc["budget"]["evaluations"] == 6 and doc["basis"]["mode"] == "online"
    assert tracking.ADAPTATION_GAIN.lower <= doc["basis"]["adaptation_gain"] <= tracking.ADAPTATION_GAIN.upper
    with pytest.raises(ValueError, match="unknown tracking controller 'PID'"):
        tracking.tune("PID")


def test_load_table_names_a_bad_file(tmp_path):
    folder = tmp_path / "tracking"
    folder.mkdir()
    (folder / tracking.file_name("CTC")).write_text(json.dumps(tracking.load_table()["PD+G"].to_dict()))
    with pytest.raises(ValueError, match=r"computed-torque.json is not the tracking gains of 'CTC'"):
        tracking.load_table([tmp_path])
    (folder / tracking.file_name("CTC")).write_text("{")
    with pytest.raises(ValueError, match="computed-torque.json is not JSON"):
        tracking.load_table([tmp_path])
    good = dict(tracking.load_table()["CTC"].to_dict(), cost=1.0)
    (folder / tracking.file_name("CTC")).write_text(json.dumps(good))
    assert (
        tracking.load_table([tmp_path])["CTC"].extra["cost"] == 1.0
    )  # a folder's file replaces the shipped one
    bad = dict(tracking.load_table()[tracking.OFFLINE].to_dict(), basis={"mode": "online"})
    (folder / tracking.file_name(tracking.OFFLINE)).write_text(json.dumps(bad))
    with pytest.raises(ValueError, match="basis mode must be 'offline'"):
        tracking.load_table([tmp_path])


def test_tune_all_tracking_command_line_errors(tmp_path):
    def run(*argv):
        return subprocess.run(
            [sys.executable, "-m", "fuzzyarm", "tune-all", *argv], capture_output=True, text=True
        )

    proc = run("--tracking", "--only", "PID", "--out", str(tmp_path))
    assert proc.returncode == 2 and "--tracking --only takes a tracking label" in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1
    proc = run("--only", tracking.OFFLINE, "--out", str(tmp_path))
    assert proc.returncode == 2 and "the others need --tracking" in proc.stderr
    blocker = tmp_path / "file"
    blocker.write_text("")
    proc = run("--tracking", "--out", str(blocker))
    assert (
        proc.returncode == 2
        and "cannot create output folder" in proc.stderr
        and "Not a directory" in proc.stderr
    )


@pytest.fixture(scope="module")
def small_run():
    cases = tracking.build_cases(3)
    return cases, tracking.simulate_cases(cases, tracking.load_table())


def test_tracking_cases_and_rows(small_run):
    cases, rows = small_run
    per_controller = len(tracking.HELD_OUT_MOTIONS) * len(tracking.PLANTS) * (1 + 3)
    assert len(cases) == len(rows) == per_controller * len(tracking.LABELS)
    assert {r["controller"] for r in rows} == set(tracking.LABELS)
    for r in rows:
        assert math.isfinite(r["itae_per_unit"]) and r["itae_per_unit"] > 0 and not r["diverged"], r
        assert r["torque_variation"] > 0, r
        fuzzy = r["controller"] not in ("PD+G", "CTC")
        assert math.isfinite(r["estimate_error_1"]) == fuzzy, r
        if r["controller"] in (tracking.NO_TERM, tracking.NO_TERM_AT_OFFLINE_GAINS):
            assert r["estimate_error_1"] == 1.0 and r["estimate_error_2"] == 1.0  # tau_fuzzy = 0
    # paired draws: the same seeds for every controller
    seeds = {(r["controller"], r["step"], r["plant"]): set() for r in rows if r["disturbance"] == "torque"}
    for r in rows:
        if r["disturbance"] == "torque":
            seeds[(r["controller"], r["step"], r["plant"])].add(r["seed"])
    assert len({frozenset(s) for s in seeds.values()}) == 1


def test_the_learned_term_cuts_the_error_of_the_same_law_on_held_out_motions(small_run):
    """Both tuned alike: the offline term against the law with no term at all. On the plants the
    tuner saw, the whole interval is below 1; with 3 kg at the tip (never seen), the mean."""
    _, rows = small_run
    for plant in tracking.PLANTS:
        ci = experiment.paired_ratio(
            rows, tracking.OFFLINE, tracking.NO_TERM, "itae_per_unit", group="tracking", plant=plant
        )
        assert (ci.high if plant in ("certain", "uncertain") else ci.value) < 1.0, (plant, ci)


def test_the_tuned_online_law_stays_in_its_bound():
    """With its tuned gain, undisturbed and under the torque noise, |tau_fuzzy| never exceeds the
    projection's bound (the activations sum to 1, so |Theta zeta| <= max |theta|). That the law
    learns B + C at a moderate gain is tests/test_estimate.py's; the tuned gain makes it a
    learned feedback, which claim 3 reports."""
    from fuzzyarm import sim

    doc = tracking.load_table()[tracking.ONLINE]
    _, plant = experiment.plants()["certain"]
    for name in ("sine h1", "sine h2", "quintic h"):
        motion = tracking.HELD_OUT_MOTIONS[name]
        q0, qd0 = motion.initial_state()
        for noise in (0.0, motion.disturbance_sigma(plant, tracking.DURATION)):
            ctl = tracking.build_controller(tracking.ONLINE, doc, "certain")
            res = sim.simulate(
                plant,
                ctl,
                motion.reference(),
                tracking.DURATION,
                q0=q0,
                qd0=qd0,
                injection="torque",
                disturbance_sigma=noise,
                seed=5,
            )
            tf = np.asarray(res.fuzzy_torque)
            assert np.isfinite(tf).all() and np.abs(tf).max() <= tracking.ONLINE_BOUND + 1e-9, name
            assert np.abs(tf).max() > 0.1  # it did adapt


def test_claims_have_verdicts_from_motion_level_intervals(small_run):
    from fuzzyarm import stats
    from fuzzyarm.experiments import verdicts

    _, rows = small_run
    items = tracking.claims(rows)
    assert len(items) == 4
    for it in items:
        assert it.verdict in {"holds", "fails", "inconclusive", "mixed", "-"}, it
        assert it.evidence and all(e.ratio.n > 1 for e in it.evidence)  # intervals over motions
        for e in it.evidence:  # every row has a finite ratio and interval over the motions
            assert 0 < e.ratio.low <= e.ratio.value <= e.ratio.high < math.inf, (it.claim, e)
        text = "\n".join(verdicts.claim_markdown(it))
        assert not re.search(r"\b(never|nan|inf)\b|[:,(] -[ ,;.)]", text), text  # no undefined value
    ratio = lambda a, b, plants: tracking.motion_ratio(rows, a, b, plants=plants)  # noqa: E731
    # 1: within 10 % of computed torque on the certain plant, undisturbed and under noise
    gap = [
        stats.verdict_within(
            tracking.motion_ratio(rows, tracking.OFFLINE, "CTC", plants=("certain",), disturbance=d)
        )
        for d in ("none", "torque")
    ]
    assert items[0].verdict == stats.combined_verdict(gap)
    # 2: better than the Mamdani term on every plant
    better = [stats.verdict(ratio(tracking.OFFLINE, tracking.PROPOSED, (p,))) for p in tracking.PLANTS]
    assert items[1].verdict == stats.combined_verdict(better)
    # 3: online within 10 % of offline on every plant
    online = [stats.verdict_within(ratio(tracking.ONLINE, tracking.OFFLINE, (p,))) for p in tracking.PLANTS]
    assert items[2].verdict == stats.combined_verdict(online)
    text = tracking.markdown(rows, tracking.load_table(), "ours", 3)
    for label in tracking.LABELS:
        assert f"| {label} |" in text
    with pytest.raises(ValueError, match="missing: .*CTC"):
        tracking.claims([r for r in rows if r["controller"] != "CTC"])


def test_motion_ratio_takes_the_motion_as_its_unit():
    """Synthetic rows: a / b is 2 on every draw of half the motions and 1/2 on the others, so the
    geometric mean is 1 and the interval over motions is wide, however many draws there are."""
    motions = list(tracking.HELD_OUT_MOTIONS)
    rows = []
    for k, m in enumerate(motions):
        for seed in range(50):
            for c, v in (("a", 2.0 if k % 2 else 0.5), ("b", 1.0)):
                rows.append(
                    {
                        "group": "tracking",
                        "step": m,
                        "plant": "certain",
                        "disturbance": "torque",
                        "reading": "amplitude",
                        "Tn": 1e-3,
                        "seed": seed,
                        "effort_weight": 0.0,
                        "controller": c,
                        "itae_per_unit": v * (1 + 0.01 * seed),
                    }
                )
    ci = tracking.motion_ratio(rows, "a", "b", plants=("certain",))
    assert ci.n == len(motions) and ci.value == pytest.approx(1.0)
    assert ci.low < 0.6 and ci.high > 1.6  # over motions, not over the 300 draws


def test_bad_arguments_are_named():
    with pytest.raises(ValueError, match="motion kind is 'spline'"):
        tracking.Motion("spline", ())
    with pytest.raises(ValueError, match=r"a quintic motion takes \['duration', 'q0', 'q_f'\]"):
        tracking.Motion("quintic", (("q0", (0, 0)),))
    with pytest.raises(ValueError, match="unknown plant 'moon'"):
        tracking.fit_for("moon")
    with pytest.raises(ValueError, match="unknown integrator 'bullet'"):
        tracking.fit_for("certain", "bullet")
    with pytest.raises(ValueError, match="seeds must be an integer >= 0"):
        tracking.build_cases(-1)
    with pytest.raises(ValueError, match=r"unknown tracking controller\(s\) \['LQR'\]"):
        tracking.build_cases(1, ["LQR"])
    with pytest.raises(ValueError, match=re.escape("unknown tracking controller(s) ['PD+G ']")):
        tracking.tune_all("/nonexistent", only=["PD+G "])


def test_mujoco_tracking_rows_agree_with_ours():
    """The MuJoCo path of the group: the basis term is fitted from MuJoCo's own log, and the
    runs agree with our integrator's."""
    pytest.importorskip("mujoco")
    table = tracking.load_table()
    cases = [
        c
        for c in tracking.build_cases(1, ("PD+G", tracking.OFFLINE))
        if c.step == "sine h1" and c.plant == "certain"
    ]
    assert len(cases) == 4
    ours = tracking.simulate_cases(cases, table)
    theirs = tracking.simulate_cases(cases, table, "mujoco")
    fit_ours, fit_theirs = tracking.fit_for("certain"), tracking.fit_for("certain", "mujoco")
    # Theta of rarely visited cells is barely determined by either log; along a motion the two
    # fits agree
    q, qd, _ = tracking.HELD_OUT_MOTIONS["sine h1"].sample(np.arange(0.0, tracking.DURATION, 1e-3))
    a, b = fit_ours.predict(q, qd), fit_theirs.predict(q, qd)
    assert np.all(_rms(a - b) < 0.02 * _rms(a)), (_rms(a - b), _rms(a))
    for a, b in zip(ours, theirs):
        assert b["itae_per_unit"] == pytest.approx(a["itae_per_unit"], rel=1e-3), a
        assert b["effort"] == pytest.approx(a["effort"], rel=1e-3), a
