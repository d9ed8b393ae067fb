"""Fuzzy design tools (issue 14): System.membership / System.explain, the plots of
fuzzyarm.fuzzy.plots, the `fuzzyarm fis` command, and the FuzzyPDGravity fuzzy-system seam.

Oracles: scikit-fuzzy's membership functions and rule arithmetic written out in numpy (explain),
evaluate / evaluate_batch (what the plots must show), the controller's recorded fuzzy torque
(what the controller surface must show)."""

from __future__ import annotations

import csv
import io
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fuzzyarm import cli, control, fuzzy, models, sim
from fuzzyarm.fuzzy import plots as fuzzyplot

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "tests" / "data"
TIPPER = DATA / "tipper.fis"
CORPUS = sorted((DATA / "fis").glob("*.fis"))


def is_sugeno(path: Path) -> bool:
    return re.search(r"Type\s*=\s*['\"]sugeno", path.read_text()) is not None


rng = np.random.default_rng(14)


def random_inputs(system, n):
    lo = np.array([system.range(v)[0] for v in system.input_names])
    hi = np.array([system.range(v)[1] for v in system.input_names])
    return lo + (hi - lo) * rng.random((n, system.num_inputs))


# ---- membership and explain -------------------------------------------------------------------


def test_membership_matches_scikit_fuzzy_on_the_tipper():
    skfuzzy = pytest.importorskip("skfuzzy")
    fs = fuzzy.load_fis(TIPPER)
    x = np.linspace(-1, 11, 241)  # beyond the range too: degrees are the functions', not clamped
    service = fs.membership("service", x)
    for k, mean in enumerate((0, 5, 10)):
        np.testing.assert_allclose(service[:, k], skfuzzy.gaussmf(x, mean, 1.5), atol=1e-15)
    food = fs.membership("food", x)
    np.testing.assert_allclose(food[:, 0], skfuzzy.trapmf(x, [0, 0, 1, 3]), atol=1e-15)
    np.testing.assert_allclose(food[:, 1], skfuzzy.trapmf(x, [7, 9, 10, 10]), atol=1e-15)
    y = np.linspace(0, 30, 301)
    np.testing.assert_allclose(fs.membership("tip", y)[:, 1], skfuzzy.trimf(y, [10, 15, 20]), atol=1e-15)
    assert fs.membership("food", [np.nan]).tolist() == [[0.0, 0.0]]


def test_membership_refuses_sugeno_outputs_and_unknown_variables():
    sg = fuzzy.load_fis(DATA / "fis" / "23_new_sugeno1_wtaver.fis")
    with pytest.raises(ValueError, match="Sugeno output"):
        sg.membership(sg.output_names[0], [0.0])
    with pytest.raises(ValueError, match="no variable named 'nope'"):
        sg.membership("nope", [0.0])
    with pytest.raises(ValueError, match="1-D"):
        sg.membership(sg.input_names[0], np.zeros((2, 2)))


def test_explain_of_the_49_rule_base_is_the_rule_arithmetic_written_out():
    """Strengths min(mu_e, mu_de), implied sets min(w, mu_u), aggregated max (the paper's
    max-min), against numpy on the skfuzzy triangles; the output is evaluate's."""
    skfuzzy = pytest.importorskip("skfuzzy")
    fs = fuzzy.pd_rule_base()
    peaks = np.linspace(-1, 1, 7)
    tri = [[max(-1, c - 1 / 3), c, min(1, c + 1 / 3)] for c in peaks]
    grid = np.linspace(-1, 1, 101)
    for x in random_inputs(fs, 20):
        ex = fs.explain(x, points=101)
        mu_e = np.array([skfuzzy.trimf(np.array([x[0]]), t)[0] for t in tri])
        mu_de = np.array([skfuzzy.trimf(np.array([x[1]]), t)[0] for t in tri])
        np.testing.assert_allclose(ex["degrees"][0], mu_e, atol=1e-12)
        np.testing.assert_allclose(ex["degrees"][1], mu_de, atol=1e-12)
        agg = np.zeros_like(grid)
        for r, (ant, con, _w, _c) in enumerate(fs.rules):
            w = min(mu_e[ant[0] - 1], mu_de[ant[1] - 1])
            assert ex["strengths"][r] == pytest.approx(w, abs=1e-12)
            implied = np.minimum(w, skfuzzy.trimf(grid, tri[con[0] - 1])) if w > 0 else 0 * grid
            np.testing.assert_allclose(ex["implied"][0, r], implied, atol=1e-12)
            agg = np.maximum(agg, implied)
        np.testing.assert_allclose(ex["aggregated"][0], agg, atol=1e-12)
        assert ex["outputs"][0] == fs.evaluate(x)[0]
        assert ex["report"]["rules_fired"] == int((ex["strengths"] > 0).sum())


@pytest.mark.parametrize("path", [p for p in CORPUS if not is_sugeno(p)], ids=lambda p: p.name)
def test_explain_on_the_engine_grid_gives_the_engine_centroid(path):
    """For every Mamdani file of the corpus (every norm, curved shapes, several outputs): the
    centroid of explain's aggregated set on the engine's own grid is evaluate's output. explain
    computes every rule and grid point; the engine only candidate rules and supports."""
    fs = fuzzy.load_fis(path)
    fs.configure(defuzz="coa", integration="matlab", resolution=101)
    checked = 0
    for x in random_inputs(fs, 30):
        ex = fs.explain(x, points=101)
        y = fs.evaluate(x)
        for o in range(fs.num_outputs):
            f = ex["aggregated"][o]
            if f.sum() > 0:
                assert (ex["grid"][o] * f).sum() / f.sum() == pytest.approx(y[o], rel=1e-12, abs=1e-12)
                checked += 1
        assert ex["report"]["rules_fired"] == int((ex["strengths"] > 0).sum())
    assert checked > 0


def test_explain_matches_exact_integration_and_center_of_sums():
    fs = fuzzy.pd_rule_base(defuzz="coa", integration="exact")
    for x in random_inputs(fs, 10):
        ex = fs.explain(x, points=200001)
        f, g = ex["aggregated"][0], ex["grid"][0]

        def trapezoid(v, g=g):
            return float(((v[1:] + v[:-1]) / 2 * np.diff(g)).sum())

        assert trapezoid(g * f) / trapezoid(f) == pytest.approx(fs.evaluate(x)[0], abs=1e-8)
    cog = fuzzy.pd_rule_base(preset="sum-min", defuzz="cog", integration="matlab")
    for x in random_inputs(cog, 10):
        ex = cog.explain(x, points=101)
        f, g = ex["aggregated"][0], ex["grid"][0]
        assert f.max() <= 2.0 and (g * f).sum() / f.sum() == pytest.approx(cog.evaluate(x)[0], abs=1e-12)


def test_explain_of_sugeno_files_gives_the_weighted_average():
    for path in [p for p in CORPUS if is_sugeno(p)]:
        fs = fuzzy.load_fis(path)
        for x in random_inputs(fs, 10):
            ex = fs.explain(x)
            y = fs.evaluate(x)
            for o in range(fs.num_outputs):
                z, w = ex["rule_values"][o], ex["rule_weights"][o]
                if not fs.hedges or all(not any(c) for _, c in fs.hedges):
                    assert np.array_equal(w, ex["strengths"])  # weights are the strengths
                has = ~np.isnan(z) & (w > 0)
                if not has.any():
                    continue
                expected = (w[has] * z[has]).sum()
                if fs.defuzz == "wtaver":
                    expected /= w[has].sum()
                assert expected == pytest.approx(y[o], rel=1e-12, abs=1e-12), path.name


def test_explain_errors_name_the_bad_value():
    fs = fuzzy.pd_rule_base()
    with pytest.raises(ValueError, match="need 2 inputs, got 3"):
        fs.explain([0, 0, 0])
    with pytest.raises(ValueError, match=r"points must be in \[2, 1000000\], got 1"):
        fs.explain([0, 0], points=1)
    ex = fs.explain([np.nan, 0.0])
    assert ex["report"]["inputs_invalid"] == 1 and not (ex["strengths"] > 0).any()


# ---- plots ------------------------------------------------------------------------------------


def _is_png(path: Path) -> bool:
    return path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_plotmf_draws_the_engine_degrees_and_marks_the_inputs(tmp_path):
    fs = fuzzy.load_fis(TIPPER)
    fig = fuzzyplot.plotmf(fs, x=[3, 8], path=tmp_path / "mf.png")
    assert _is_png(tmp_path / "mf.png")
    axes = fig.axes[:3]  # service, food, tip (colour bars none)
    for ax, name in zip(axes, ["service", "food", "tip"]):
        lines = [ln for ln in ax.get_lines() if ln.get_gid() != fuzzyplot.VALUE_GID]
        assert len(lines) == len(fs.terms(name))
        x = lines[0].get_xdata()
        np.testing.assert_array_equal(
            np.column_stack([ln.get_ydata() for ln in lines]), fs.membership(name, x)
        )
    marks = [ln.get_xdata()[0] for ax in axes for ln in ax.get_lines() if ln.get_gid() == fuzzyplot.VALUE_GID]
    assert marks == [3, 8]
    assert "poor 0.14" in axes[0].get_title()  # gaussmf(3; 0, 1.5) = exp(-2) = 0.135
    with pytest.raises(ValueError, match="no variable named 'tips'"):
        fuzzyplot.plotmf(fs, "tips")
    with pytest.raises(ValueError, match="must have 2 values"):
        fuzzyplot.plotmf(fs, x=[3])


def test_gensurf_shows_evaluate_batch_on_its_grid(tmp_path):
    fs = fuzzy.load_fis(TIPPER)
    fig = fuzzyplot.gensurf(fs, points=21, path=tmp_path / "s.png")
    assert _is_png(tmp_path / "s.png")
    mesh = fig.axes[0].collections[0]
    g = np.linspace(0, 10, 21)
    expected = np.array([[fs.evaluate([a, b])[0] for a in g] for b in g])
    np.testing.assert_allclose(np.asarray(mesh.get_array()).reshape(21, 21), expected, rtol=0, atol=1e-12)
    x, y = fuzzyplot.surface_data(fuzzy.single_input_rule_base(), points=11)
    np.testing.assert_allclose(y, [fuzzy.single_input_rule_base().evaluate([v])[0] for v in x])
    with pytest.raises(ValueError, match="input index 2 out of range"):
        fuzzyplot.surface_data(fs, inputs=(0, 2))
    with pytest.raises(ValueError, match="one or two different inputs"):
        fuzzyplot.surface_data(fs, inputs=(1, 1))


@pytest.mark.parametrize("source", ["builtin49", "tipper", "sugeno"])
def test_ruleview_rows_are_the_firing_rules_and_it_marks_evaluate(tmp_path, source):
    fs = {
        "builtin49": fuzzy.pd_rule_base,
        "tipper": lambda: fuzzy.load_fis(TIPPER),
        "sugeno": lambda: fuzzy.load_fis(DATA / "fis" / "23_new_sugeno1_wtaver.fis"),
    }[source]()
    x = random_inputs(fs, 1)[0]
    fig = fuzzyplot.ruleview(fs, x, path=tmp_path / "r.png")
    assert _is_png(tmp_path / "r.png")
    fired = int((fs.explain(x)["strengths"] > 0).sum())
    cols = fs.num_inputs + fs.num_outputs
    assert len(fig.axes) == (fired + 1) * cols
    assert f"{fired} of {fs.num_rules} rules fire" in fig._suptitle.get_text()
    marked = [
        ln.get_xdata()[0] for ax in fig.axes for ln in ax.get_lines() if ln.get_gid() == fuzzyplot.OUTPUT_GID
    ]
    np.testing.assert_array_equal(marked, fs.evaluate(x))
    all_rules = fuzzyplot.ruleview(fs, x, rules="all")
    assert len(all_rules.axes) == (min(fs.num_rules, 30) + 1) * cols
    with pytest.raises(ValueError, match="rule index 99 out of range"):
        fuzzyplot.ruleview(fs, x, rules=[99])


def test_ruleview_all_says_when_it_caps_the_rules():
    """rules="all" draws at most the first 30 rules; the title says so when it does."""
    fs = fuzzy.pd_rule_base()  # 49 rules
    x = random_inputs(fs, 1)[0]
    fired = int((fs.explain(x)["strengths"] > 0).sum())
    cols = fs.num_inputs + fs.num_outputs
    fig = fuzzyplot.ruleview(fs, x, rules="all")
    assert len(fig.axes) == (30 + 1) * cols
    title = fig._suptitle.get_text()
    assert title == f"{fs.name}: {fired} of 49 rules fire (first 30 of 49 rules shown)"
    texts = [t.get_text() for t in fig.findobj(lambda a: hasattr(a, "get_text"))]
    assert any("first 30 of 49 rules" in t for t in texts)
    # Not capped: no such note (the tipper's 3 rules; 31 indices, drawn in full).
    tipper = fuzzy.load_fis(TIPPER)
    assert "first" not in fuzzyplot.ruleview(tipper, [3, 8], rules="all")._suptitle.get_text()
    indices = np.arange(31)
    fig = fuzzyplot.ruleview(fs, x, rules=indices)
    assert len(fig.axes) == (31 + 1) * cols and "first" not in fig._suptitle.get_text()
    assert "first" not in fuzzyplot.ruleview(fs, x)._suptitle.get_text()  # the few fired rules


def test_controller_surface_is_what_the_controller_computes_along_a_run(tmp_path):
    """The trajectory drawn on the surface is (e, de_f) as the controller computed them: the
    surface's function evaluated there equals the fuzzy torque the simulation recorded."""
    arm = models.pelican()
    for rule_base in ("7", "49"):
        c = control.FuzzyPDGravity(arm, rule_base=rule_base)
        result = sim.simulate(arm, c, sim.step([np.pi / 10, np.pi / 30]), duration=0.5)
        fig = fuzzyplot.controller_surface(c, joint=0, result=result, points=31, path=tmp_path / "c.png")
        assert _is_png(tmp_path / "c.png")
        p = c.params
        for j in (0, 1):
            e, de_f = fuzzyplot.operating_trajectory(c, result, j)
            if rule_base == "7":
                X = ((de_f + p["lambda"][j] * e) / p["S_scale"][j]).reshape(-1, 1)
            else:
                X = np.column_stack([e / p["E"][j], de_f / p["dE"][j]])
            recorded = np.asarray(result.fuzzy_torque)[:, j]
            np.testing.assert_allclose(
                p["theta"][j] * c.fuzzy_system.evaluate_batch(X)[:, 0], recorded, rtol=1e-9, atol=1e-12
            )
        e_grid, de_grid, T = fuzzyplot.controller_surface_data(c, joint=1, points=5)
        k, i = 1, 3
        x = (
            [(de_grid[k] + p["lambda"][1] * e_grid[i]) / p["S_scale"][1]]
            if rule_base == "7"
            else [e_grid[i] / p["E"][1], de_grid[k] / p["dE"][1]]
        )
        assert T[k, i] == pytest.approx(p["theta"][1] * c.fuzzy_system.evaluate(x)[0], abs=1e-12)
        assert [ln.get_gid() for ln in fig.axes[0].get_lines()].count("trajectory") == 1
    for bad in ((0.5, -0.5), (0.0, 1.0, 7), (0.0, np.nan)):
        with pytest.raises(ValueError, match=r"e_range must be \(low, high\) with low < high"):
            fuzzyplot.controller_surface_data(c, e_range=bad)
    with pytest.raises(ValueError, match="de_range must be"):
        fuzzyplot.controller_surface(c, de_range=(1.0, 1.0))


# ---- the controller's fuzzy-system seam -------------------------------------------------------


def test_fuzzy_pd_gravity_takes_fis_loaded_and_python_built_systems():
    arm = models.pelican()
    default = control.FuzzyPDGravity(arm)
    from_file = control.FuzzyPDGravity(arm, fuzzy_system=fuzzy.load_fis(DATA / "single_input_rule_base.fis"))
    built = fuzzy.System("halved", preset="max-min", defuzz="coa")
    built.add_input("s", (-1, 1), {"N": ("trimf", [-1, -1, 0]), "P": ("trimf", [0, 1, 1])})
    built.add_output("u", (-1, 1), {"N": ("trimf", [-0.5, -0.5, 0]), "P": ("trimf", [0, 0.5, 0.5])})
    built.add_rule("if s is N then u is N")
    built.add_rule("if s is P then u is P")
    custom = control.FuzzyPDGravity(arm, fuzzy_system=built)
    q, qd, q_d = np.array([0.1, -0.2]), np.array([0.3, 0.1]), np.array([0.4, 0.2])
    np.testing.assert_array_equal(from_file.update(q, qd, q_d), default.update(q, qd, q_d))
    custom.update(q, qd, q_d)
    assert custom.fuzzy_system.to_fis() == built.to_fis()
    assert 0 < abs(custom.fuzzy_torque[0]) <= 0.5 * custom.params["theta"][0]
    assert default.fuzzy_system.num_rules == 7
    copy = default.fuzzy_system
    copy.add_rule("if e is NB then u is PB")  # a copy: the controller keeps its 7 rules
    assert default.fuzzy_system.num_rules == 7
    with pytest.raises(TypeError, match="fuzzy_system must be a fuzzyarm.fuzzy.System .* got str"):
        control.FuzzyPDGravity(arm, fuzzy_system="rules.fis")
    with pytest.raises(ValueError, match="1 output"):
        two_out = fuzzy.load_fis(DATA / "fis" / "22_old_three_in_two_out.fis")
        control.FuzzyPDGravity(arm, fuzzy_system=two_out)


# ---- the fis command --------------------------------------------------------------------------


def run_cli(capsys, *argv):
    code = cli.main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_fis_show_describes_the_tipper_and_the_49_rule_base(capsys):
    code, out, _ = run_cli(capsys, "fis", "show", str(TIPPER))
    assert code == 0
    assert "'tipper', mamdani, 2 inputs, 1 outputs, 3 rules" in out
    assert "1. if service is poor or food is rancid then tip is cheap" in out
    assert "excellent = gaussmf [1.5 10]" in out and "inputs outside their range: evaluate" in out
    code, out, _ = run_cli(capsys, "fis", "show", "builtin:49")
    rules = [ln for ln in out.splitlines() if re.match(r"\s+\d+\. if ", ln)]
    assert code == 0 and len(rules) == 49
    assert "49. if e is PB and de is PB then u is PB" in out


def test_fis_eval_prints_evaluate_for_a_vector_and_a_csv(capsys, tmp_path):
    code, out, _ = run_cli(capsys, "fis", "eval", str(TIPPER), "3", "8")
    assert code == 0 and out == f"tip = {float(fuzzy.load_fis(TIPPER).evaluate([3, 8])[0])!r}\n"
    rows = random_inputs(fuzzy.load_fis(TIPPER), 5)
    table = tmp_path / "in.csv"
    table.write_text("service,food\n" + "".join(f"{float(a)!r},{float(b)!r}\n" for a, b in rows))
    code, out, _ = run_cli(capsys, "fis", "eval", str(TIPPER), "--csv", str(table))
    got = list(csv.reader(io.StringIO(out)))
    assert code == 0 and got[0] == ["service", "food", "tip"]
    expected = fuzzy.load_fis(TIPPER).evaluate_batch(rows)[:, 0]
    np.testing.assert_array_equal([float(r[2]) for r in got[1:]], expected)
    code, out, err = run_cli(capsys, "fis", "eval", "builtin:7", "-0.3")
    assert code == 0 and float(out.split("=")[1]) == fuzzy.single_input_rule_base().evaluate([-0.3])[0]
    code, _, err = run_cli(capsys, "fis", "eval", "builtin:49", "2", "0")
    assert code == 0 and "1 input(s) outside their range (clamped)" in err


def test_fis_plot_writes_the_three_figures(capsys, tmp_path):
    code, out, _ = run_cli(capsys, "fis", "plot", str(TIPPER), "--at", "3,8", "--out", str(tmp_path / "figs"))
    assert code == 0
    files = [Path(line) for line in out.splitlines()]
    assert [f.name for f in files] == ["membership.png", "ruleview.png", "surface.png"]
    assert all(_is_png(f) for f in files)


@pytest.mark.slow
def test_fis_header_writes_a_header_that_compiles_and_evaluates_as_the_host(capsys, tmp_path):
    hpp = tmp_path / "pd49.hpp"
    code, out, _ = run_cli(capsys, "fis", "header", "builtin:49", "--scalar", "float", "--out", str(hpp))
    assert code == 0 and Path(out.strip()) == hpp
    src = tmp_path / "use.cpp"
    src.write_text(
        '#include <cstdio>\n#include "pd49.hpp"\n'
        "int main() {\n  float in[2] = {0.3f, -0.2f}, out[1];\n"
        '  fuzzyarm_generated::pd49::view.evaluate(in, out);\n  std::printf("%.9g", out[0]);\n}\n'
    )
    exe = tmp_path / "use"
    cxx = os.environ.get("CXX", "c++")
    build = subprocess.run(
        [
            cxx,
            "-std=c++17",
            "-O0",
            f"-I{ROOT / 'cpp' / 'include'}",
            f"-I{tmp_path}",
            str(src),
            "-o",
            str(exe),
        ],
        capture_output=True,
        text=True,
    )
    assert build.returncode == 0, build.stderr[-3000:]
    host = fuzzy.pd_rule_base().evaluate_batch(np.array([[0.3, -0.2]], dtype=np.float32), scalar="float")
    assert float(subprocess.run([str(exe)], capture_output=True, text=True).stdout) == pytest.approx(
        host[0, 0], rel=1e-6
    )


@pytest.mark.parametrize(
    "argv, message",
    [
        (["fis", "show", "missing.fis"], "missing.fis: no such file"),
        (
            ["fis", "show", "builtin:12"],
            "builtin:12: no such file (the built-in rule bases are builtin:7 and builtin:49)",
        ),
        (["fis", "eval", str(TIPPER), "3"], "fis eval needs 2 values (service, food), got 1"),
        (
            ["fis", "header", str(TIPPER), "--scalar", "fixed", "--out", "{tmp}/t.hpp"],
            "fixed point supports only piecewise-linear inputs",
        ),
        (["fis", "header", str(TIPPER), "--out", "{tmp}/no/such/dir/t.hpp"], "does not exist"),
        (["fis", "header", str(TIPPER), "--out", "{tmp}/t.hpp", "--name", "9lives"], "not a C++ identifier"),
        (["fis", "eval", str(TIPPER), "--csv", "{tmp}/bad.csv"], "bad.csv: row 1: not numbers"),
        (["fis", "show", "{tmp}/binary.fis"], "binary.fis: not a text .fis file"),
        (["fis", "show", "{tmp}/broken.fis"], "broken.fis"),
    ],
)
def test_fis_user_errors_are_one_line_and_exit_code_2(tmp_path, argv, message):
    (tmp_path / "bad.csv").write_text("service,food\nthree,8\n")
    (tmp_path / "binary.fis").write_bytes(b"\x89PNG\r\n\x1a\n\x00\xff")
    (tmp_path / "broken.fis").write_text("[System]\nName='x'\nNumInputs=banana\n")
    args = [a.replace("{tmp}", str(tmp_path)) for a in argv]
    proc = subprocess.run([sys.executable, "-m", "fuzzyarm", *args], capture_output=True, text=True)
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.count("\n") == 1 and "Traceback" not in proc.stderr, proc.stderr
    assert proc.stderr.startswith("fuzzyarm fis: error: ") and message in proc.stderr, proc.stderr
    assert proc.stdout == ""


# ---- .fis round trip --------------------------------------------------------------------------


@pytest.mark.parametrize("name", ["tipper.fis", "pd_rule_base.fis", "single_input_rule_base.fis"])
def test_fis_files_round_trip_byte_for_byte(tmp_path, name):
    """A MATLAB-style file (no %fuzzyarm lines where MATLAB's evaluation is meant) read and
    written again is unchanged."""
    again = tmp_path / name
    fuzzy.save_fis(fuzzy.load_fis(DATA / name), again)
    assert again.read_bytes() == (DATA / name).read_bytes()
    midpoint = fuzzy.load_fis(DATA / name)
    midpoint.configure(integration="midpoint", resolution=201)
    text = midpoint.to_fis()
    assert "%fuzzyarm Integration='midpoint'" in text and "%fuzzyarm Resolution=201" in text
    back = fuzzy.System.from_fis(text)
    assert (back.integration, back.resolution) == ("midpoint", 201)


# ---- what MATLAB and Octave accept beyond the plain format ----------------------------------

CASES = [p for p in CORPUS if "_case_" in p.name]


@pytest.mark.slow  # three figures for each corpus case: about 21 s; CI runs it
def test_fis_show_and_plot_handle_every_case(capsys, tmp_path, recwarn):
    """Hedged rules in words, a variable without terms, an empty Sugeno range, duplicate names,
    49-rule systems: `fis show` describes each and `fis plot` draws its three figures."""
    assert len(CASES) == 9
    shown = {}
    for path in CASES:
        code, out, _ = run_cli(capsys, "fis", "show", str(path))
        assert code == 0
        shown[path.name.split("_case_")[1]] = out
        code, out, _ = run_cli(capsys, "fis", "plot", str(path), "--out", str(tmp_path / path.stem))
        assert code == 0 and len(out.splitlines()) == 3
        assert all(_is_png(Path(f)) for f in out.splitlines())
    assert "2. if x1 is very x12 and x2 is not x23 then y is extremely y2" in shown["hedges_mamdani.fis"]
    assert "5. if x1 is x12 and x2 is x23^1.5 then y is very very y1" in shown["hedges_mamdani.fis"]
    assert "4. if x1 is not x11 and x2 is very very x22 then z is not l1" in shown["hedges_sugeno.fis"]
    assert "input 2 'unused' on [0, 1]:\n  (no terms: no rule uses it)" in shown["zero_terms.fis"]
    assert "output 1 'z' on [0, 0]:" in shown["sugeno_empty_range.fis"]
    assert "input 1 'angle' on [-0.785398, 0.785398]:" in shown["expressions.fis"]
    assert "MF2 = trimf [-1 0 1]\n  MF2 = trimf [0 1 2]" in shown["duplicate_names.fis"]
    assert "49. if in1 is in1mf7 and in2 is in2mf7 then out1 is out1mf49" in shown["anfis_like_1.fis"]
    # The duplicate names warn when read (once per name), and nothing else warns.
    assert sorted({str(w.message).split(":")[0] for w in recwarn}) == [
        "input 'x1' has 2 terms named 'MF2'",
        "output 'y' has 2 terms named 'MF1'",
    ]
