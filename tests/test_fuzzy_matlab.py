"""Issue 17 from Python: input_policy, the report, Sugeno outputs outside their range, the new norm
names, and the errors a MATLAB user sees for a bad old-format file. Hand-computed values; the
cross-check against fuzzylite is tests/test_fuzzy_matlab_corpus.py."""

from __future__ import annotations

import numpy as np
import pytest
from fuzzyarm import fuzzy


def sugeno():
    fs = fuzzy.System("s", type="sugeno", and_method="prod")
    fs.add_input("x", (0, 1), {"lo": ("trapmf", [-2, -1, 0, 1]), "hi": ("trimf", [0, 1, 2])})
    fs.add_output("z", (0, 1), {"z1": ("linear", [2.0, -1.0]), "z2": ("constant", [3.0])})
    fs.add_rule("if x is lo then z is z1")
    fs.add_rule("if x is hi then z is z2")
    return fs


def test_sugeno_output_leaves_its_range_and_policy_decides_out_of_range_inputs():
    fs = sugeno()
    assert fs.input_policy == "clamp"  # systems built here clamp, as before
    # x = 0.5: (0.5 * 0 + 0.5 * 3) / 1 = 1.5, outside [0, 1]; x = 0: z1 = -1.
    assert fs.evaluate([0.5])[0] == pytest.approx(1.5, abs=1e-15)
    assert fs.evaluate([0.0])[0] == -1.0
    y, rep = fs.evaluate_report([-0.5])  # clamped to 0
    assert y[0] == -1.0 and rep["inputs_clamped"] == 1 and rep["inputs_out_of_range"] == 1
    fs.input_policy = "evaluate"
    y, rep = fs.evaluate_report([-0.5])  # lo = 1 at -0.5: z1 = 2 * -0.5 - 1
    assert y[0] == -2.0 and rep["inputs_clamped"] == 0 and rep["inputs_out_of_range"] == 1
    fs.configure(input_policy="clamp")
    assert fs.evaluate([-0.5])[0] == -1.0
    with pytest.raises(ValueError, match="unknown input_policy .* 'saturate'"):
        fs.input_policy = "saturate"
    # Fixed point saturates its inputs whatever the policy.
    fs.input_policy = "evaluate"
    assert fs.evaluate_batch(np.array([[-0.5]]), scalar="fixed")[0, 0] == pytest.approx(-1.0, abs=1e-4)


def test_fis_files_default_to_evaluate_and_round_trip_the_policy(tmp_path):
    fs = sugeno()
    text = fs.to_fis()
    assert "%fuzzyarm InputPolicy='clamp'" in text
    assert fuzzy.System.from_fis(text).input_policy == "clamp"
    plain = text.replace("%fuzzyarm InputPolicy='clamp'\n", "")
    back = fuzzy.System.from_fis(plain)
    assert back.input_policy == "evaluate" and back.evaluate([-0.5])[0] == -2.0
    assert fuzzy.pd_rule_base().input_policy == "clamp"


T_ROLES, S_ROLES = ("and_method", "implication"), ("or_method", "aggregation")


@pytest.mark.parametrize(
    "name, ours, roles",
    [
        ("einstein_product", "einstein_prod", T_ROLES),
        ("hamacher_product", "hamacher_prod", T_ROLES),
        ("nilpotent_minimum", "nilpotent_min", T_ROLES),
        ("bounded_difference", "bounded_prod", T_ROLES),
        ("drastic_product", "drastic_prod", T_ROLES),
        ("einstein_sum", "einstein_sum", S_ROLES),
        ("hamacher_sum", "hamacher_sum", S_ROLES),
        ("nilpotent_maximum", "nilpotent_max", S_ROLES),
        ("bounded_sum", "bounded_sum", S_ROLES),
        ("drastic_sum", "drastic_sum", S_ROLES),
    ],
)
def test_norm_names(name, ours, roles):
    """Octave / fuzzylite spellings are accepted in both roles of their family."""
    fs = fuzzy.System("n", **{role: name for role in roles})
    assert all(getattr(fs, role) == ours for role in roles)
    with pytest.raises(ValueError, match=f"unknown {roles[0]} '{name}x'"):
        fs.configure(**{roles[0]: name + "x"})


def test_hamacher_and_by_hand_and_fixed_refusal():
    fs = fuzzy.System("h", type="sugeno", and_method="hamacher_product", defuzz="wtsum")
    fs.add_input("a", (0, 1), {"t": ("trimf", [0, 0, 1])})
    fs.add_input("b", (0, 1), {"t": ("trimf", [0, 1, 1])})
    fs.add_output("z", (0, 1), {"one": ("constant", [1.0])})
    fs.add_rule("if a is t and b is t then z is one")
    # a = 0.5, b = 0.5: 0.25 / (0.5 + 0.5 - 0.25) = 1/3.
    assert fs.evaluate([0.5, 0.5])[0] == pytest.approx(1 / 3, abs=1e-15)
    with pytest.raises(ValueError, match="norm 'hamacher_prod' divides per sample"):
        fs.evaluate_batch(np.array([[0.5, 0.5]]), scalar="fixed")


def test_padded_vector_errors_name_file_line_and_mf(tmp_path):
    fs = sugeno()
    p = tmp_path / "old.fis"
    p.write_text(fs.to_fis().replace("MF2='hi':'trimf',[0 1 2]", "MF2='hi':'trimf',[0 1 2 0]"))
    assert fuzzy.load_fis(p).terms("x")[1][2] == [0.0, 1.0, 2.0]
    p.write_text(fs.to_fis().replace("MF2='hi':'trimf',[0 1 2]", "MF2='hi':'trimf',[0 1 2 7]"))
    with pytest.raises(
        ValueError,
        match=r"old.fis: line 20: input 'x' MF2 'hi' \(trimf\) has 4 parameters \[0 1 2 7\], "
        r"needs 3: extra parameters must be 0",
    ):
        fuzzy.load_fis(p)


def test_save_fis_writes_numbers_as_matlab_and_a_second_save_changes_nothing(tmp_path):
    """[0 10], not [0 1e+01]: numbers are the shortest exact form without an exponent where plain
    digits do it (issue 14, point 4), so a saved, version-controlled file stays as it is."""
    fs = fuzzy.System("m")
    fs.add_input("e", (0, 10), {"a": ("trimf", [0, 5, 10]), "b": ("trimf", [0.0001, 100, 123456789])})
    fs.add_output("u", (-100, 100), {"a": ("trimf", [-100, 0, 1e20]), "b": ("gaussmf", [1e-05, 2.5])})
    fs.add_rule("if e is a then u is a")
    fs.add_rule("if e is b then u is b")
    first = tmp_path / "m.fis"
    fuzzy.save_fis(fs, first)
    text = first.read_text()
    for line in ("Range=[0 10]", "MF1='a':'trimf',[0 5 10]", "MF2='b':'trimf',[0.0001 100 123456789]"):
        assert line in text, text
    for line in ("Range=[-100 100]", "MF1='a':'trimf',[-100 0 1e+20]", "MF2='b':'gaussmf',[1e-05 2.5]"):
        assert line in text, text  # beyond plain digits, the exponent form (MATLAB's num2str)
    second = tmp_path / "again.fis"
    fuzzy.save_fis(fuzzy.load_fis(first), second)
    assert second.read_text() == text
