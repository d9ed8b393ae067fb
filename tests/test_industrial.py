"""The paper's experiment on industrial arms (issue 13 point 6): fuzzyarm.experiments.industrial and
``fuzzyarm reproduce --arm``."""

from __future__ import annotations

import json
import math
import re
import subprocess
import sys

import numpy as np
import pytest
from conftest import ROOT
from fuzzyarm import models
from fuzzyarm.cli import main
from fuzzyarm.experiments import gains, industrial, registry
from test_model_from_urdf import EDGE_URDF


@pytest.mark.parametrize("name", industrial.ARMS)
def test_each_arm_steps_every_joint_inside_its_limits(name):
    arm = industrial.setup(name)
    assert arm.model.dof == len(arm.home) == len(arm.target)
    assert np.all(np.abs(arm.step) > 0.05)  # every joint moves
    assert np.all(np.abs(arm.step) <= industrial.STEP_MAX + 1e-15)
    assert np.all((arm.home >= arm.lower) & (arm.home <= arm.upper))
    assert np.all((arm.target >= arm.lower) & (arm.target <= arm.upper))
    limits = np.asarray(arm.model.torque_limits)
    for f, tau in zip(arm.model.joint_friction, limits):  # the file's damping, else the default
        assert f.viscous > 0
        if name != "panda":
            assert f.viscous == pytest.approx(industrial.DEFAULT_VISCOUS_PER_TORQUE * tau)
    model, heavy = arm.plants()["uncertain"]
    mass = sum(link.mass for link in model.joint_inertias)
    extra = sum(link.mass for link in heavy.joint_inertias) - mass
    assert extra == pytest.approx(industrial.UNCERTAIN_PAYLOAD_SHARE * mass)


def test_on_the_pelican_the_bounds_are_the_pelican_tunings():
    """The per-joint spans scale by the torque limits: on the Pelican (150 and 15 N m) the arms'
    boxes are the step tuning's (gains.tuning_problem), in another order of the search vector."""
    pel = models.pelican()
    fake = industrial.ArmSetup("pelican", "pelican", pel, -np.ones(2), np.ones(2), np.zeros(2), np.ones(2))
    for label in industrial.CONTROLLERS:
        ours = sorted((p.label, p.lower, p.upper, p.log) for p in industrial.free_params(label, fake))
        theirs = sorted((p.label, p.lower, p.upper, p.log) for p in gains.tuning_problem(label).free)
        assert [(a, g) for a, _, _, g in ours] == [(a, g) for a, _, _, g in theirs], label
        np.testing.assert_allclose(
            [(lo, hi) for _, lo, hi, _ in ours], [(lo, hi) for _, lo, hi, _ in theirs], rtol=1e-12
        )


@pytest.mark.parametrize("name", industrial.ARMS)
def test_every_shipped_gains_file_reproduces_its_cost(name):
    folder = industrial.gains_dir(name)
    assert folder is not None, (
        f"no shipped gains for {name}: fuzzyarm tune-all --arm {name} --out python/fuzzyarm/data/gains"
    )
    table = industrial.load_table(folder)
    arm = industrial.setup(name)
    for label, spec in table.items():
        info = spec.extra  # what the tuner recorded beside the gains
        assert info["arm"] == name and info["command"].startswith(f"fuzzyarm tune-all --arm {name} ")
        assert info["budget"]["swarm"] == industrial.BUDGET["swarm"], label  # tuned alike
        assert info["budget"]["iterations"] == industrial.BUDGET["iterations"], label
        (cost,) = industrial.tuning_cost(label, arm, [spec])
        assert cost == pytest.approx(info["cost"], rel=1e-9, abs=1e-12), (name, label)


def test_reproduce_arm_ur5_writes_its_report(tmp_path, capsys):
    assert main(["reproduce", "--arm", "ur5", "--seeds", "2", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert out.count("Verdict:") == 5
    text = (tmp_path / "arm_ur5.md").read_text()
    assert text.startswith("# The paper's experiment on the ur5")
    rows = json.loads((tmp_path / "arm_ur5.json").read_text())["rows"]
    assert len(rows) == (len(industrial.CONTROLLERS) + 1) * 2 * 3
    assert all(math.isfinite(r["itae_per_unit"]) and not r["diverged"] for r in rows)


@pytest.mark.slow
def test_the_results_page_quotes_a_fresh_ur5_run():
    arm = industrial.setup("ur5")
    rows = industrial.run(arm, industrial.load_table(industrial.gains_dir("ur5")), seeds=20)
    excerpt = industrial.readme_excerpt(arm, rows)
    page = (ROOT / "docs" / "results.md").read_text()
    block = re.search(r"<!-- arm:begin -->\n(.*?)<!-- arm:end -->", page, re.S)
    assert block is not None
    assert block.group(1) == excerpt, (
        "docs/results.md's industrial-arm block is stale: run fuzzyarm reproduce --arm ur5"
    )
    # The prose under the block ("How to read it") says, without numbers: the proposed
    # controller's PD part alone (theta = 0) is far worse, it beats computed torque on both
    # plants, and it uses the least torque of the tuned controllers.
    clean = {(r["controller"], r["plant"]): r for r in rows if r["seed"] is None}
    verdicts = {c.claim: c for c in industrial.claims(rows)}
    assert verdicts[f"{industrial.PROPOSED} is better than computed torque"].verdict == "holds"
    for plant in industrial.PLANTS:
        mine = clean[(industrial.PROPOSED, plant)]
        assert clean[(industrial.ABLATION, plant)]["itae_per_unit"] > 10 * mine["itae_per_unit"]
        others = [
            clean[(label, plant)]["rms_torque_share"]
            for label in industrial.CONTROLLERS
            if label != industrial.PROPOSED
        ]
        assert mine["rms_torque_share"] < min(others), plant
    tuned = industrial.load_table(industrial.gains_dir("ur5"))[industrial.PROPOSED].params
    assert tuned["S_scale"][0] < 1.0  # the small S_scale the prose names


def test_reproduce_arm_with_a_urdf_file_tunes_first(tmp_path, monkeypatch, capsys):
    """A URDF without shipped gains: every controller is tuned alike, then run (a small budget)."""
    path = tmp_path / "edge.urdf"
    path.write_text(EDGE_URDF)
    monkeypatch.setattr(industrial, "BUDGET", {"method": "pso", "seed": 0, "swarm": 3, "iterations": 1})
    out = tmp_path / "out"
    assert main(["reproduce", "--arm", str(path), "--tip", "tool0", "--seeds", "2", "--out", str(out)]) == 0
    assert sorted(p.name for p in (out / "gains").iterdir()) == sorted(
        f"{registry.entry(label).key}.json" for label in industrial.CONTROLLERS
    )
    report = (out / "arm_edge.md").read_text()
    assert report.startswith("# The paper's experiment on the edge")
    capsys.readouterr()
    # Those gains again (--gains): no tuning, the same report.
    monkeypatch.setattr(industrial, "tune_all", lambda *a, **k: pytest.fail("tuned again"))
    again = tmp_path / "again"
    argv = ["reproduce", "--arm", str(path), "--tip", "tool0", "--seeds", "2", "--gains", str(out / "gains")]
    assert main([*argv, "--out", str(again)]) == 0
    assert (again / "arm_edge.md").read_text() == report


def test_a_file_is_not_a_shipped_arm_by_its_name(tmp_path):
    """A Panda URDF saved as ur5.urdf is a 7-joint arm homed at the middle of its limits."""
    copy = tmp_path / "ur5.urdf"
    copy.write_text(models.ROBOT_URDFS["panda"].read_text())
    arm = industrial.setup(copy, tip="panda_hand_tcp")
    assert arm.model.dof == 7
    np.testing.assert_allclose(arm.home, 0.5 * (arm.lower + arm.upper))
    with pytest.raises(ValueError, match="--tip goes with --arm PATH.urdf"):
        industrial.setup("ur5", tip="wrist_1_link")


@pytest.mark.parametrize(
    "argv, message",
    [
        (["reproduce", "--arm", "nowhere"], "is neither ur5, panda, puma560 nor a URDF file"),
        (["reproduce", "--arm", "ur5", "--default-gains"], "takes no --default-gains"),
        (["reproduce", "--arm", "ur5", "--tip", "tool0"], "--tip goes with --arm PATH.urdf"),
        (["reproduce", "--arm", "ur5", "--gains", "a", "--gains", "b"], "--arm takes one --gains"),
        (["reproduce", "--tip", "tool0"], "--tip goes with --arm"),
        (["tune-all", "--arm", "ur5", "--tracking"], "takes no --only or --tracking"),
        (["tune-all", "--tip", "x"], "--tip goes with --arm"),
    ],
)
def test_arm_usage_errors_are_one_line(argv, message, tmp_path, capsys):
    code = main(argv + ["--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and message in err, err


def test_tune_all_arm_from_the_shell_fails_fast_on_a_bad_out():
    proc = subprocess.run(
        [sys.executable, "-m", "fuzzyarm", "tune-all", "--arm", "ur5", "--out", "/proc/none"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode == 2 and proc.stderr.count("\n") == 1, proc.stderr
