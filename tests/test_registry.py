"""One experiment framework: every controller and every budget defined once, in the registry;
an entry added there is tuned alike and compared in all three experiments."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import pytest
from fuzzyarm import sim, tuning
from fuzzyarm.experiments import gains, industrial, registry, steps, tracking


def test_the_budgets_are_the_registry_s_with_today_s_values():
    assert registry.EXPERIMENTS["steps"].budget == registry.Budget(swarm=20, iterations=30)
    assert registry.EXPERIMENTS["tracking"].budget == registry.Budget(swarm=20, iterations=30)
    assert registry.EXPERIMENTS["industrial"].budget == registry.Budget(swarm=12, iterations=15)
    assert gains.BUDGET == registry.EXPERIMENTS["steps"].budget.as_dict()
    assert industrial.BUDGET == registry.EXPERIMENTS["industrial"].budget.as_dict()


def test_each_experiment_lists_the_registry_s_entries():
    assert (*gains.TUNED, *gains.ABLATION_RETUNED) == registry.labels("steps")
    assert tuple(tracking.CONTROLLERS) == registry.labels("tracking")
    assert tuple(industrial.CONTROLLERS) == registry.labels("industrial")
    for label in registry.labels("steps"):
        e = registry.entry(label)
        assert gains.file_name(label, 0.1) == f"{e.key}_w0.1.json"
        assert steps.controller_spec(label, {}, defaults=True).controller == e.controller
    assert steps.PROPOSED == tracking.PROPOSED == industrial.PROPOSED == registry.PROPOSED
    # one label, one meaning: the tracking group's theta = 0 law is the retuned one
    assert tracking.NO_TERM == registry.RETUNED


def test_the_shipped_files_were_made_with_the_registry_s_bounds_and_budget():
    pelican = sim.scenario("certain")[0].torque_limits
    for label, w in gains.entries():
        doc = gains.load(label, w)
        free = registry.entry(label).free_params(pelican, "joint")
        assert [tuning.Param(**p) for p in doc["problem"]["free"]] == free, label
        assert {k: doc["budget"][k] for k in ("method", "seed", "swarm", "iterations")} == gains.BUDGET
        assert doc["command"] == gains.command_text(
            label, w, f"python/fuzzyarm/data/gains/{gains.file_name(label, w)}"
        )
    table = tracking.load_table()
    for label in tracking.CONTROLLERS:
        assert table[label].extra["free"] == [p.label for p in tracking.free_params(label)], label
    for arm in industrial.ARMS:
        arm_setup = industrial.setup(arm)
        table = industrial.load_table(industrial.gains_dir(arm))
        for label in industrial.CONTROLLERS:
            assert table[label].extra["free"] == [
                p.label for p in industrial.free_params(label, arm_setup)
            ], (
                arm,
                label,
            )
            assert {
                k: table[label].extra["budget"][k] for k in ("method", "seed", "swarm", "iterations")
            } == industrial.BUDGET


def test_the_pelican_bounds_come_from_its_torque_limits_alone():
    # the tuner holds no robot's constants: a 10:1 arm gives the Pelican's boxes, another arm others
    a = tuning.default_free_params("pd-gravity", torque_limits=(150.0, 15.0))
    b = tuning.default_free_params("pd-gravity", torque_limits=(40.0, 20.0, 10.0))
    assert [(p.label, p.lower, p.upper) for p in a] == [
        ("Kp[0]", 1.0, 1e4),
        ("Kv[0]", 0.1, 1e3),
        ("Kp[1]", 0.1, 1e3),
        ("Kv[1]", 0.1 * 0.1, 1e3 * 0.1),
    ]
    assert [p.label for p in b] == ["Kp[0]", "Kv[0]", "Kp[1]", "Kv[1]", "Kp[2]", "Kv[2]"]
    assert b[4].upper == pytest.approx(1e4 / 4)
    by_parameter = tuning.default_free_params(
        "pd-gravity", torque_limits=(40.0, 20.0, 10.0), order="parameter"
    )
    assert [p.label for p in by_parameter] == ["Kp[0]", "Kp[1]", "Kp[2]", "Kv[0]", "Kv[1]", "Kv[2]"]
    fuzzy = tuning.default_free_params("fuzzy-pd-gravity", torque_limits=(40.0, 20.0, 10.0))
    assert [(p.label, p.upper) for p in fuzzy if p.name == "theta"] == [
        ("theta[0]", 40.0),
        ("theta[1]", 20.0),
        ("theta[2]", 10.0),
    ]
    with pytest.raises(ValueError, match="torque_limits must be finite and > 0"):
        tuning.default_free_params("pd-gravity", torque_limits=(150.0, 0.0))
    with pytest.raises(ValueError, match="order is 'joints'"):
        tuning.default_free_params("pd-gravity", torque_limits=(1.0,), order="joints")
    with pytest.raises(TypeError):
        tuning.default_free_params("pd-gravity")  # the arm's limits are not optional


def test_register_refuses_a_taken_label_or_key():
    with pytest.raises(ValueError, match="registered already"):
        registry.register(registry.ControllerEntry("PD+G", "pd-gravity", "other-key"))
    with pytest.raises(ValueError, match="key 'pd-gravity' is taken"):
        registry.register(registry.ControllerEntry("PD+G again", "pd-gravity", "pd-gravity"))
    with pytest.raises(ValueError, match="unknown controller 'pd'"):
        registry.ControllerEntry("x", "pd", "x")
    with pytest.raises(ValueError, match="unknown experiments"):
        registry.ControllerEntry("x", "pid", "x", experiments=("step",))
    with pytest.raises(ValueError, match="unknown controller label 'nope'"):
        registry.entry("nope")


# Registered before the experiments are imported, in a process of its own: the one place.
TWIN = """
import json, pathlib, sys
from fuzzyarm.experiments import registry
registry.register(registry.ControllerEntry("PD+G twin", "pd-gravity", "pd-gravity-twin"))
from fuzzyarm.experiments import gains, industrial, report, steps, tracking

out = sys.argv[1]
tiny = {"swarm": 2, "iterations": 1}
result = {}
# the Pelican steps: tuned by tune-all (every effort weight), then compared
files = gains.tune_all(out, only=["PD+G twin"], budget=tiny)
table = steps.load_gains([out])
cases = steps.build_cases(seeds=1, groups=("paper",), controllers=["PD+G twin", "PD+G"])
rows, _, _ = steps.simulate_cases(cases, table)
summary = steps.summarize(rows)
result["steps"] = {
    "files": [f.name for f in files],
    "doc": gains.load("PD+G twin", 0.0, out),
    "table": report.condition_table(summary, "small", "certain", ["PD+G twin", "PD+G"]),
}
# fast tracking
doc = tracking.tune("PD+G twin", budget=tiny)
folder = pathlib.Path(out) / "tracking"
folder.mkdir()
(folder / tracking.file_name("PD+G twin")).write_text(json.dumps(doc))
ttable = tracking.load_table([out])  # the shipped files, and the twin's from the folder
trows = tracking.simulate_cases(tracking.build_cases(1, ["PD+G twin", "PD+G"]), ttable)
result["tracking"] = {"doc": doc, "table": tracking.summary_table(trows)}
# an industrial arm
arm = industrial.setup("ur5")
industrial.tune_all(arm, pathlib.Path(out) / "ur5", tiny)  # every controller of the arm, alike
atable = industrial.load_table(pathlib.Path(out) / "ur5")
adoc = atable["PD+G twin"].to_dict()
arows = industrial.run(arm, atable, seeds=2)
result["industrial"] = {"doc": adoc, "table": industrial.markdown(arm, arows, atable).splitlines()}
print(json.dumps(result, default=str))
"""


@pytest.mark.slow
def test_an_entry_added_in_one_place_is_tuned_alike_in_all_three_experiments(tmp_path):
    run = subprocess.run(
        [sys.executable, "-c", textwrap.dedent(TWIN), str(tmp_path)], capture_output=True, text=True
    )
    assert run.returncode == 0, run.stderr[-3000:]
    got = json.loads(run.stdout)
    pelican = sim.scenario("certain")[0].torque_limits
    # steps: a file per effort weight, made by the same tuner from the registry's bounds
    assert got["steps"]["files"] == [f"pd-gravity-twin_w{w:g}.json" for w in gains.EFFORT_WEIGHTS]
    doc = got["steps"]["doc"]
    assert doc["free"] == [p.label for p in registry.entry("PD+G").free_params(pelican)]
    assert doc["budget"]["swarm"] == 2 and doc["budget"]["iterations"] == 1
    assert "--swarm 2 --iterations 1" in doc["command"]
    assert any(line.startswith("| PD+G twin |") for line in got["steps"]["table"])
    # tracking: the same free set as PD+G's there, the experiment's cost and swarm
    assert got["tracking"]["doc"]["free"] == [p.label for p in tracking.free_params("PD+G")]
    assert got["tracking"]["doc"]["budget"]["evaluations"] == 2 * 2
    assert any(line.startswith("| PD+G twin |") for line in got["tracking"]["table"])
    # industrial: the arm's bounds
    assert got["industrial"]["doc"]["free"] == [
        p.label for p in industrial.free_params("PD+G", industrial.setup("ur5"))
    ]
    assert any(line.startswith("| PD+G twin |") for line in got["industrial"]["table"])


@pytest.mark.slow
def test_tune_all_as_a_function_writes_what_the_command_line_writes(tmp_path):
    from fuzzyarm import cli

    tiny = {"swarm": 3, "iterations": 2}
    (made,) = gains.tune_all(tmp_path / "function", only=["MPD+G"], weights=(0.1,), budget=tiny)
    path = tmp_path / "command" / gains.file_name("MPD+G", 0.1)
    path.parent.mkdir()
    assert cli.main(gains.tune_command("MPD+G", 0.1, path, tiny) + ["--quiet"]) == 0
    a, b = (json.loads(p.read_text()) for p in (made, path))
    for doc in (a, b):
        doc["budget"].pop("wall_time_s")
    assert a["command"] == b["command"].replace("/command/", "/function/")
    a["command"] = a["budget"]["command_canonical"] = b["command"]
    assert a == b  # the same tuner, problem, budget and numbers, bit for bit
