"""End to end: `fuzzyarm reproduce`, the fair experiment, its claims and the README's quote of them."""

from __future__ import annotations

import csv
import json
import math
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from fuzzyarm import control, sim, tuning
from fuzzyarm.experiments import claims, gains, report, reproduce, verdicts
from fuzzyarm.experiments import steps as experiment

pytestmark = pytest.mark.slow  # docs/DESIGN.md: what the quick loop leaves out

ROOT = Path(__file__).resolve().parents[1]
FILES = (
    "runs.csv",
    "results.csv",
    "results.md",
    "claims.md",
    "tracking.csv",
    "tracking.md",
    "fig2_tracking.png",
    "fig3_disturbance.png",
    "torques.png",
    "uncertain.png",
    "pareto.png",
    "fuzzy_term.png",
    "fuzzy_surface.png",
)


@pytest.fixture(scope="module")
def fresh_run(tmp_path_factory):
    """The whole experiment once, in process (the command line's own path is the next test's)."""
    out = tmp_path_factory.mktemp("reproduce") / "results"
    messages: list[str] = []
    result = reproduce.run(out, progress=messages.append)
    assert messages  # progress
    return out, result


def test_the_command_runs_the_experiment_and_reports_its_time(tmp_path):
    """`fuzzyarm reproduce` end to end, as a user starts it; two draws a case, no figures."""
    out = tmp_path / "results"
    proc = subprocess.run(
        [sys.executable, "-m", "fuzzyarm", "reproduce", "--out", str(out), "--seeds", "2", "--no-plots"],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr
    assert "[reproduce]" in proc.stderr  # progress
    assert re.search(r"\d+ runs in [\d.]+ s", proc.stdout)
    assert (out / "claims.md").stat().st_size > 0 and (out / "manifest.json").exists()


def test_reproduce_writes_tables_claims_and_figures(fresh_run):
    out, _ = fresh_run
    for name in FILES:
        assert (out / name).stat().st_size > 0, name
    assert not list(out.glob(".*.tmp"))  # every file renamed into place
    with (out / "runs.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert tuple(rows[0].keys()) == report.RUN_COLUMNS
    assert len(rows) == len(experiment.build_cases())
    labels = {r["controller"] for r in rows}
    assert labels == set(experiment.CONTROLLERS)
    # the ablations the issue names are rows of the run
    for label in (
        "Fuzzy MPD+G (7), theta = 0",
        "Fuzzy MPD+G (7), alpha literal eq. 30",
        "Fuzzy MPD+G (7), alpha off",
        "Fuzzy MPD+G (7), derivative kick",
        experiment.RETUNED,
    ):
        assert label in labels
    # every disturbed condition of the paper's cases has 20 paired draws, the same seeds for everyone
    seeds = {}
    for r in rows:
        if r["group"] == "paper" and r["disturbance"] != "none":
            seeds.setdefault((r["step"], r["plant"], r["disturbance"], r["controller"]), set()).add(r["seed"])
    assert {len(s) for s in seeds.values()} == {experiment.SEEDS}
    assert len({frozenset(s) for s in seeds.values()}) == 1


def test_tables_have_no_bare_inf_or_nan(fresh_run):
    out, _ = fresh_run
    for name in ("results.md", "claims.md", "tracking.md"):
        text = (out / name).read_text()
        assert not re.search(r"\b(inf|nan|NaN)\b", text), name
    assert "never" in (out / "results.md").read_text()  # the legend's word is used where a run never settles


@pytest.fixture(scope="module")
def second_run(fresh_run):
    """The tests that read the run's rows share the one run (it took 40 s a run on 2 cores)."""
    return fresh_run


def test_a_fresh_run_gives_the_shipped_tables_byte_for_byte(fresh_run):
    """Fixed seeds: a run today writes what the run that made docs/results wrote."""
    out, result = fresh_run
    shipped = ROOT / "docs" / "results"
    for name in ("runs.csv", "results.csv", "results.md", "tracking.csv", "tracking.md", "claims.md"):
        assert (out / name).read_bytes() == (shipped / name).read_bytes(), name
    assert result["seconds"] > 0


def test_claims_without_the_pareto_sweep_or_eq29_records(second_run):
    """What a MuJoCo run gives (no Pareto group, no tau_fuzzy records): those claims say so."""
    _, result = second_run
    rows = [r for r in result["rows"] if r["group"] in ("paper", "held-out")]
    items = {c.claim: c for c in claims.claims(rows, [], experiment.load_gains())}
    eq29 = items["The fuzzy term estimates the Coriolis/centrifugal torques B + C (eq. 29)."]
    assert eq29.verdict == "-" and eq29.evidence == () and "Not measured" in eq29.notes[0]
    equal = [c for k, c in items.items() if "same effort weight" in k][0]
    assert equal.verdict == "-" and equal.evidence == () and "not run on this plant" in equal.notes[0]


def test_mujoco_plant_gives_the_same_rows(second_run):
    """The MuJoCo path of reproduce on a few cases: the same metrics as our integrator."""
    pytest.importorskip("mujoco")
    _, result = second_run
    cases = [
        c
        for c in result["cases"]
        if c.group == "paper"
        and c.step == "small"
        and c.plant == "certain"
        and c.controller in ("PD+G", experiment.PROPOSED)
        and c.seed in (None, experiment.SEED_BASE)
    ]
    assert len(cases) == 6
    table = experiment.load_gains()
    ours, _, _ = experiment.simulate_cases(cases, table)
    theirs, diags, _ = experiment.simulate_cases(cases, table, plant="mujoco")
    assert diags == []  # MuJoCo does not record tau_fuzzy and B + C
    for a, b in zip(ours, theirs):
        assert (a["controller"], a["disturbance"]) == (b["controller"], b["disturbance"])
        # PD + gravity is smooth: the two integrators agree to round-off. The tuned proposed
        # controller's fuzzy term is nearly a sign function of s, so round-off differences
        # between the integrators switch it on different samples: agreement to 1 %.
        rel = 1e-6 if a["controller"] == "PD+G" else 1e-2
        assert b["itae"] == pytest.approx(a["itae"], rel=rel), a
        assert b["rms_torque"] == pytest.approx(a["rms_torque"], rel=rel), a


def test_readme_shows_the_verdicts_of_a_fresh_run(fresh_run):
    """The README's table of verdicts is made from a fresh run's claims, as claims.md's own table is,
    with its links into docs/results/claims.md; the shipped claims.md is the fresh one."""
    out, result = fresh_run
    readme = (ROOT / "README.md").read_text()
    m = re.search(r"<!-- verdicts:begin -->\n(.*?)<!-- verdicts:end -->", readme, re.S)
    assert m, "README has no table of verdicts"
    assert m.group(1) == verdicts.readme_table(result["claims"], "docs/results/claims.md"), (
        "README's table of verdicts differs from a fresh run: copy the table at the top of "
        "docs/results/claims.md, each link prefixed with docs/results/claims.md"
    )
    fresh = (out / "claims.md").read_text()
    assert verdicts.readme_table(result["claims"], "") in fresh
    assert (ROOT / "docs" / "results" / "claims.md").read_text() == fresh


def test_claims_have_verdicts_computed_from_intervals(fresh_run):
    out, result = fresh_run
    text = (out / "claims.md").read_text()
    found = re.findall(r"^\*\*Verdict: (\w+|-)\*\*", text, re.M)
    assert len(found) == len(result["claims"]) >= 9
    assert set(found) <= set(verdicts.VERDICTS)
    # an evidence row: measure | condition | ratio | [low, high] | n | verdict
    assert re.search(r"\| \d\.\d+ \| \[\d\.\d+, \d\.\d+\] \| \d+ \| (holds|fails|inconclusive) \|", text)
    for item in result["claims"]:  # each claim's section, under the id the tables link to
        assert f"\n## {item.title}\n" in text
        if item.evidence:  # judged by its rows (eq. 29 alone, with no rows, by a measured threshold)
            assert item.verdict == verdicts.verdict_of(item.evidence), item.claim


def test_every_shipped_gains_file_reproduces_its_cost():
    for (label, w), spec in gains.load_all().items():
        problem = tuning.TuningProblem.from_dict(spec["problem"])
        assert problem.effort_weight == w, label
        controller, fixed = gains.TUNED.get(label) or gains.ABLATION_RETUNED[label]
        assert problem.controller == controller and all(
            spec["params"][k] == v or [v] * 2 == spec["params"][k] for k, v in fixed.items()
        ), label
        # same build: bit for bit; a rebuilt core may change the last bits
        assert problem.evaluate_params([spec["params"]])[0] == pytest.approx(spec["cost"], rel=1e-9), (
            label,
            w,
        )
        assert spec["command"].startswith("fuzzyarm tune"), label
        assert spec["bounds_hit"] == tuning.bounds_hit(
            problem.free, [p.to_search(tuning.tuned_values(spec)[p.label]) for p in problem.free]
        ), label
        # the same tuner, cost, cases and budget for everyone
        assert {k: spec["budget"][k] for k in gains.BUDGET} == gains.BUDGET, label
        assert spec["problem"]["cases"] == gains.load("PD+G", 0.0)["problem"]["cases"], label


def test_tuning_pd_gravity_from_scratch_reaches_the_shipped_cost(tmp_path):
    """The documented command (in the file) run again: the same cost (bit for bit on one build;
    within 1 % if the core was built with another compiler)."""
    shipped = gains.load("PD+G", 0.0)
    argv = gains.tune_command("PD+G", 0.0, tmp_path / "pd.json")
    from fuzzyarm import cli

    assert cli.main(argv + ["--quiet"]) == 0
    again = tuning.load_gains(tmp_path / "pd.json")
    assert again["cost"] == pytest.approx(shipped["cost"], rel=1e-2)
    assert shipped["command"].split(" --out ")[0] == again["command"].split(" --out ")[0]


def test_gains_for_any_controller(tmp_path):
    spec = dict(gains.load("PD+G", 0.0))
    spec["params"] = dict(spec["params"], Kp=[11.0, 3.0])
    path = tmp_path / "pd.json"
    path.write_text(json.dumps(spec))
    table = experiment.load_gains([path])
    assert table[("PD+G", 0.0)].params["Kp"] == [11.0, 3.0]
    assert table[(experiment.PROPOSED, 0.0)] == gains.load_spec(experiment.PROPOSED, 0.0)
    both = tmp_path / "all.json"
    both.write_text(
        json.dumps({"controllers": {"CTC": dict(gains.load("CTC", 0.0), params={"Kp": 50.0, "Kv": 9.0})}})
    )
    assert experiment.load_gains([both])[("CTC", 0.0)].params == {"Kp": 50.0, "Kv": 9.0}
    folder = tmp_path / "folder"
    folder.mkdir()
    shutil.copy(path, folder / gains.file_name("PD+G", 0.0))
    assert experiment.load_gains([folder])[("PD+G", 0.0)].params["Kp"] == [11.0, 3.0]
    name, params = experiment.controller_params("PD+G", table)
    assert control.make(name, sim.scenario("certain")[0], **params).params["Kp"] == [11.0, 3.0]


@pytest.mark.parametrize(
    "content,message",
    [
        ("{}", "no 'controller' entry"),
        ("[1, 2]", "not a gains object"),
        ('{"controller": "pid", "params": {}}', "no gains in 'params'"),
        ("not json", "cannot read --gains"),
    ],
)
def test_gains_files_without_gains_are_refused(tmp_path, content, message):
    bad = tmp_path / "gains.json"
    bad.write_text(content)
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "fuzzyarm",
            "reproduce",
            "--out",
            str(tmp_path / "o"),
            "--gains",
            str(bad),
            "--no-plots",
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 2
    assert message in proc.stderr and proc.stderr.count("\n") == 1
    assert not (tmp_path / "o").exists()  # refused before any work


def test_power_reading_of_the_disturbance():
    model, plant = sim.scenario("certain")
    q = (0.3, 0.1)
    U = sim.paper_disturbance(plant, q, "torque", 1.0)
    amp = experiment.disturbance_sigma(plant, q, "torque", "amplitude", 1e-3)
    power = experiment.disturbance_sigma(plant, q, "torque", "power", 1e-2)
    assert amp == pytest.approx(0.4 * U)
    assert power**2 * 1e-2 == pytest.approx(0.4 * U**2)  # variance = Simulink power / Tn


def test_an_unknown_plant_is_refused_not_run_on_mujoco():
    # any plant but "ours" used to run MuJoCo
    with pytest.raises(ValueError, match="unknown plant 'bullet'; choose one of ours, mujoco"):
        experiment._simulate([], "bullet")
    case = experiment.Run("paper", "small", "certain", "none", "-", experiment.DEFAULT_TN, None, "PD+G")
    with pytest.raises(ValueError, match="unknown plant 'bullet'"):
        experiment.simulate_cases([case], experiment.load_gains(), plant="bullet")
    with pytest.raises(ValueError, match="unknown plant 'Ours'"):
        experiment.simulate_cases([], {}, plant="Ours")  # refused even with nothing to run


def test_mean_of_runs_keeps_the_sign_of_infinite_runs():
    inf, nan = float("inf"), float("nan")
    assert experiment.mean_of_runs([-inf]) == -inf  # was +inf
    assert experiment.mean_of_runs([-inf, 2.0, nan, -inf]) == -inf
    assert experiment.mean_of_runs([inf, 2.0, nan]) == inf
    assert math.isnan(experiment.mean_of_runs([inf, -inf, 1.0]))
    # the rest as before: NaN left out, NaN when nothing is left
    assert experiment.mean_of_runs([1.0, nan, 2.0]) == 1.5
    assert math.isnan(experiment.mean_of_runs([nan])) and math.isnan(experiment.mean_of_runs([]))


def test_formatting_for_people():
    assert report.fmt(float("inf")) == "never"
    assert report.fmt(float("nan")) == "-"
    assert report.fmt(1e-17) == "0" and report.fmt(3e-12) == "0" and report.fmt(2e-9) == "2e-09"
    assert report.fmt(0.012345) == "0.0123"


def test_the_pareto_table_places_each_point_under_its_weight():
    w = gains.EFFORT_WEIGHTS
    lines = report.pareto_table({"A": [(w[0], 1.0, 2.0), (w[-1], 3.0, 4.0)]})
    assert lines[2] == "| A | 2, 1 |" + " - |" * (len(w) - 2) + " 4, 3 |"


def test_manifest_is_written_last_and_matches(fresh_run):
    from fuzzyarm import outputs

    out, _ = fresh_run
    manifest = json.loads((out / "manifest.json").read_text())
    assert {f["path"] for f in manifest["files"]} == set(FILES)
    assert manifest["arguments"]["seeds"] == experiment.SEEDS
    assert outputs.verify_manifest(out) == []


def test_an_interrupted_run_leaves_no_half_file_and_no_manifest(tmp_path, monkeypatch):
    """Ctrl-C while the figures are written: the files already written are complete, the one
    being written never appears under its final name, and the folder has no manifest."""
    from fuzzyarm import outputs
    from fuzzyarm.experiments import figures as plotting

    out = tmp_path / "r"
    reproduce.run(out, seeds=2, plots=False)  # a complete earlier run: its manifest must go
    assert outputs.verify_manifest(out) == []

    def interrupted(fig, path):
        with outputs.atomic_path(path) as tmp:
            tmp.write_bytes(b"\x89PNG half")
            raise KeyboardInterrupt

    monkeypatch.setattr(plotting, "save", interrupted)
    with pytest.raises(KeyboardInterrupt):
        reproduce.run(out, seeds=2, plots=True)
    assert not (out / "fig2_tracking.png").exists()
    assert not list(out.glob(".*"))  # no temporary left behind
    assert (out / "claims.md").read_text().count("Verdict") >= 9  # complete
    assert outputs.verify_manifest(out) == ["no manifest.json: the run did not finish"]


def test_an_unwritable_out_fails_before_any_work(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    proc = subprocess.run(
        [sys.executable, "-m", "fuzzyarm", "reproduce", "--out", str(blocker / "sub")],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 2
    assert "simulating" not in proc.stderr and proc.stderr.count("\n") == 1, proc.stderr


def test_the_results_page_quotes_the_tracking_tables_of_a_fresh_run(second_run):
    from fuzzyarm.experiments import tracking

    again, result = second_run
    excerpt = tracking.readme_excerpt(result["tracking_rows"])
    page = (ROOT / "docs" / "results.md").read_text()
    m = re.search(r"<!-- tracking:begin -->\n(.*?)<!-- tracking:end -->", page, re.S)
    assert m, "docs/results.md has no tracking block"
    assert m.group(1) == excerpt, (
        "docs/results.md's tracking tables differ from a fresh run: copy them from tracking.md"
    )
    assert excerpt in (again / "tracking.md").read_text()
    assert (ROOT / "docs" / "results" / "tracking.md").read_text() == (again / "tracking.md").read_text()
