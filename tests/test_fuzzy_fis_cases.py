"""What MATLAB and Octave accept in .fis files beyond the plain format: Octave's hedges and NOT on
antecedents and consequents, numeric fields written as expressions, variables without terms, an
empty Sugeno output range, duplicate term names, and two ANFIS-like Sugeno systems (49 rules).

The files are tests/data/fis/*_case_* (written by make_corpus.py, nothing copied from MATLAB or
Octave). Each is checked against an independent evaluation of the documented semantics written
here in numpy (its own .fis reader and membership functions; nothing of fuzzyarm's engine):
MATLAB's evalfis (101-point centroid grid, both ends; wtaver / wtsum) with Octave's hedges
(fuzzy-logic-toolkit's evalmf: an entry k.dd is term k with the power p = dd / 10, on an antecedent
degree mu^p, on a Mamdani consequent set mu(y)^p before implication; its eval_rules_sugeno: a
Sugeno consequent's weight w^(1/p); NOT is 1 - that). Then against fuzzylite 6 where it reads the
file (its importer's hedges are its own: "extremely" is another curve and consequent hedges act on
the rule's degree, so only antecedent somewhat / very / very very are common ground), and through
save_fis and back.
"""

from __future__ import annotations

import ast
import math
import operator
import re
import subprocess
import warnings
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT
from fuzzyarm import fuzzy
from test_fuzzy_fuzzylite import HAVE_FL, oracle  # noqa: F401  (fixture: builds tests/fuzzylite_oracle)

DATA = ROOT / "tests" / "data" / "fis"
CASES = sorted(DATA.glob("*_case_*.fis"))
FL_CELLS = 100  # fuzzylite's default resolution (compared with our midpoint mode at the same N)


# ---- the independent evaluation -------------------------------------------------------------

_OPS = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv}


def _value(node) -> float:
    """Numbers, pi, + - * / and parentheses, as MATLAB evaluates a numeric field."""
    if isinstance(node, ast.Expression):
        return _value(node.body)
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
        return float(node.value)
    if isinstance(node, ast.Name) and node.id == "pi":
        return math.pi
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        v = _value(node.operand)
        return -v if isinstance(node.op, ast.USub) else v
    if isinstance(node, ast.BinOp) and type(node.op) in _OPS:
        return _OPS[type(node.op)](_value(node.left), _value(node.right))
    raise ValueError(ast.dump(node))


def _vector(text: str) -> list[float]:
    """MATLAB's element split: a binary operator with spaces on both sides joins ("1 - 2" is one
    element), a sign after a space without one behind it starts an element ("1 -2" is two)."""
    body = text.strip()[1:-1]
    body = re.sub(r"\s*([*/])\s*", r"\1", body)
    body = re.sub(r"\s+([+-])\s+", r"\1", body)
    return [_value(ast.parse(w, mode="eval")) for w in re.split(r"[\s,]+", body.strip()) if w]


def read_fis(text: str) -> dict:
    sys_: dict = {"inputs": [], "outputs": [], "rules": []}
    section = None
    for raw in text.splitlines():
        line = re.sub(r"\s+%.*$", "", raw).strip()
        if not line or line[0] in "#%":
            continue
        if line.startswith("["):
            section = line[1:-1]
            if section.startswith(("Input", "Output")):
                key = "inputs" if section.startswith("Input") else "outputs"
                sys_[key].append({"mfs": {}})
                current = sys_[key][-1]
            continue
        if section == "Rules":
            left, rest = line.split(",", 1)
            cons, rest = rest.split("(", 1)
            weight, conn = rest.split(")")
            sys_["rules"].append(
                {
                    "ant": [float(v) for v in left.split()],
                    "con": [float(v) for v in cons.split()],
                    "weight": _value(ast.parse(weight, mode="eval")),
                    "or": conn.strip(" :") == "2",
                }
            )
            continue
        key, value = (p.strip() for p in line.split("=", 1))
        if section == "System":
            sys_[key] = value.strip("'\"")
        elif key == "Range":
            current["range"] = _vector(value)
        elif key == "Name":
            current["name"] = value.strip("'\"")
        elif key.startswith("MF"):
            m = re.match(r"""['"](.*?)['"]\s*:\s*['"](\w+)['"]\s*,\s*(\[.*\])""", value)
            current["mfs"][int(key[2:])] = (m.group(1), m.group(2), _vector(m.group(3)))
    # Old files pad every vector with zeros to one length: keep the leading parameters.
    count = {
        "trimf": 3,
        "trapmf": 4,
        "gaussmf": 2,
        "gbellmf": 3,
        "constant": 1,
        "linear": len(sys_["inputs"]) + 1,
    }
    for v in sys_["inputs"] + sys_["outputs"]:
        v["terms"] = [(n, kind, p[: count[kind]]) for n, kind, p in (v["mfs"][k] for k in sorted(v["mfs"]))]
    return sys_


def mf(kind: str, p: list[float], x: np.ndarray) -> np.ndarray:
    x = np.atleast_1d(np.asarray(x, dtype=float))
    if kind == "trimf":  # MATLAB's trimf, vertical sides (a = b or b = c) included
        a, b, c = p
        y = np.zeros_like(x)
        if a != b:
            i = (a < x) & (x < b)
            y[i] = (x[i] - a) / (b - a)
        if b != c:
            i = (b < x) & (x < c)
            y[i] = (c - x[i]) / (c - b)
        y[x == b] = 1.0
        return y
    if kind == "trapmf":
        a, b, c, d = p
        rise, fall = np.ones_like(x), np.ones_like(x)
        rise[x < a] = 0.0
        if a != b:
            i = (a <= x) & (x < b)
            rise[i] = (x[i] - a) / (b - a)
        fall[x > d] = 0.0
        if c != d:
            i = (c < x) & (x <= d)
            fall[i] = (d - x[i]) / (d - c)
        return np.minimum(rise, fall)
    if kind == "gaussmf":
        s, c = p
        return np.exp(-((x - c) ** 2) / (2 * s * s))
    if kind == "gbellmf":
        a, b, c = p
        return 1.0 / (1.0 + np.abs((x - c) / a) ** (2 * b))
    raise ValueError(kind)


def entry(code: float) -> tuple[int, float, bool]:
    """(term index, hedge power or 0, NOT) of a rule entry, as Octave's get_mf_index_and_hedge."""
    a = abs(code)
    index = int(a)
    return index, round(100 * (a - index)) / 10, code < 0


def reference(fis: dict, X: np.ndarray, cut: float = 0.0, by_name: bool = False) -> np.ndarray:
    """MATLAB's evaluation with Octave's hedges. cut > 0 drops rules of degree below it (what
    fuzzylite does at 1e-6); by_name resolves every term to the first of its name (fuzzylite's
    reading of duplicate names)."""

    def term(var, k):
        t = var["terms"][k - 1]
        if by_name:
            t = next(u for u in var["terms"] if u[0] == t[0])
        return t

    and_ = np.minimum if fis["AndMethod"] == "min" else np.multiply
    or_ = np.maximum if fis["OrMethod"] == "max" else (lambda a, b: a + b - a * b)
    Y = []
    for x in X:
        degrees = []
        for r in fis["rules"]:
            acc = None
            for i, code in enumerate(r["ant"]):
                k, p, neg = entry(code)
                if k == 0:
                    continue
                _, kind, params = term(fis["inputs"][i], k)
                m = float(mf(kind, params, x[i])[0])
                m = m**p if p else m
                m = 1 - m if neg else m
                acc = m if acc is None else (or_ if r["or"] else and_)(acc, m)
            degrees.append(acc * r["weight"])
        row = []
        for o, out in enumerate(fis["outputs"]):
            lo, hi = out["range"]
            used = [
                (w, r["con"][o]) for w, r in zip(degrees, fis["rules"]) if w > 0 and w >= cut and r["con"][o]
            ]
            if fis["Type"] == "sugeno":
                num = den = 0.0
                for w, code in used:
                    k, p, neg = entry(code)
                    _, kind, params = term(out, k)
                    z = params[-1] + (float(np.dot(params[:-1], x)) if kind == "linear" else 0.0)
                    h = w ** (1 / p) if p else w
                    h = 1 - h if neg else h
                    num, den = num + h * z, den + h
                if not used or (fis["DefuzzMethod"] == "wtaver" and den == 0):
                    row.append((lo + hi) / 2)
                else:
                    row.append(num / den if fis["DefuzzMethod"] == "wtaver" else num)
                continue
            y = np.linspace(lo, hi, 101)
            agg = np.zeros_like(y)
            for w, code in used:
                k, p, neg = entry(code)
                _, kind, params = term(out, k)
                s = mf(kind, params, y)
                s = s**p if p else s
                s = 1 - s if neg else s
                implied = np.minimum(w, s) if fis["ImpMethod"] == "min" else w * s
                agg = (
                    np.maximum(agg, implied)
                    if fis["AggMethod"] == "max"
                    else agg + implied
                    if fis["AggMethod"] == "sum"
                    else agg + implied - agg * implied
                )
            row.append(float(np.sum(y * agg) / np.sum(agg)) if np.sum(agg) > 0 else (lo + hi) / 2)
        Y.append(row)
    return np.array(Y)


def load(path: Path):
    """The file's system; duplicate names warn once per name, nothing else warns."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        fs = fuzzy.load_fis(path)
    said = sorted(str(w.message) for w in caught)
    if "duplicate" in path.name:
        assert [m.split(":")[0] for m in said] == [
            "input 'x1' has 2 terms named 'MF2'",
            "output 'y' has 2 terms named 'MF1'",
        ], said
        assert all(m.endswith("they are kept by index; a rule in words cannot name them") for m in said)
    else:
        assert said == []
    return fs


def inputs(fs, n: int, seed: int) -> np.ndarray:
    """Uniform on each input range widened by 30% (out-of-range inputs evaluate as given)."""
    rng = np.random.default_rng(seed)
    return np.array(
        [
            rng.uniform(lo - 0.3 * (hi - lo), hi + 0.3 * (hi - lo), n)
            for lo, hi in map(fs.range, fs.input_names)
        ]
    ).T


def spans(fs) -> np.ndarray:
    return np.array([max(fs.range(n)[1] - fs.range(n)[0], 1.0) for n in fs.output_names])


# ---- the tests ------------------------------------------------------------------------------


def test_every_case_is_in_the_corpus():
    names = " ".join(p.stem for p in CASES)
    for case in (
        "hedges_mamdani",
        "hedges_antecedents",
        "hedges_sugeno",
        "expressions",
        "zero_terms",
        "sugeno_empty_range",
        "duplicate_names",
        "anfis_like_1",
        "anfis_like_2",
    ):
        assert f"_case_{case}" in names, case
    text = "\n".join(p.read_text() for p in CASES)
    for code in (".05", ".2 ", ".3", ".4", ".15", "-2.05", "-3.3"):  # the four hedges, a power, NOT
        assert code in text, code
    assert "Range=[-pi/4 pi/4]" in text and "NumMFs=0" in text and "Range=[0 0]" in text


@pytest.mark.parametrize("path", CASES, ids=[p.stem.split("_case_")[1] for p in CASES])
def test_case_matches_the_independent_evaluation(path):
    fs = load(path)
    X = inputs(fs, 300, seed=sum(path.name.encode()))
    ref = reference(read_fis(path.read_text()), X)
    ours = fs.evaluate_batch(X)
    err = np.max(np.abs(ours - ref) / spans(fs))
    print(f"{path.name}: max |fuzzyarm - independent| / range {err:.1e} over {len(X)} inputs")
    assert err < 1e-12
    # The outputs vary (the rules fire), and the cases do what they are named for.
    assert np.ptp(ours) > 0.05 * spans(fs).min()
    # save_fis writes the same codes, and the file reads back to the same outputs bit for bit.
    text = fs.to_fis()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # duplicate names: load() checked the warnings
        again = fuzzy.System.from_fis(text)
    assert again.to_fis() == text
    assert np.array_equal(again.evaluate_batch(X), ours)
    # float runs the same paths within its precision.
    assert np.max(np.abs(fs.evaluate_batch(X, scalar="float") - ours) / spans(fs)) < 1e-4


def test_hedge_codes_are_written_back_as_read():
    fs = load(DATA / "30_octave_case_hedges_mamdani.fis")
    rules = fs.to_fis().split("[Rules]\n")[1].splitlines()
    assert rules[:3] == ["1.05 2, 1 (1) : 1", "2.2 -3, 2.3 (1) : 1", "3.3 1.4, 3 (0.8) : 2"]
    assert rules[4] == "2 3.15, 1.4 (1) : 1"
    assert fs.hedges[1] == ([20, 0], [30])
    assert fuzzy.rule_text(fs, 1) == "if x1 is very x12 and x2 is not x23 then y is extremely y2"
    assert fuzzy.rule_text(fs, 3) == "if x1 is not very x11 then y is not somewhat y2"
    assert fuzzy.rule_text(fs, 4) == "if x1 is x12 and x2 is x23^1.5 then y is very very y1"


def test_hedges_in_fixed_point_and_headers():
    """The four named hedges run in Q16.16 (within its resolution of the double result); a power
    of its own is refused there and by the header writer, naming the rule."""
    fs = fuzzy.System("hedged", defuzz="centroid")
    tri = {"lo": ("trimf", [-1, -1, 1]), "hi": ("trimf", [-1, 1, 1])}
    fs.add_input("x", (-1, 1), tri)
    fs.add_input("v", (-1, 1), tri)
    fs.add_output("y", (-1, 1), tri)
    fs.add_rule("if x is extremely lo and v is somewhat hi then y is very lo")
    fs.add_rule("if x is not very very hi or v is very lo then y is extremely hi")
    fs.add_rule("if x is hi then y is somewhat hi")
    assert fs.hedges == [([30, 5], [20]), ([40, 20], [30]), ([0, 0], [5])]
    X = np.random.default_rng(3).uniform(-1, 1, (200, 2))
    fixed, double = fs.evaluate_batch(X, scalar="fixed"), fs.evaluate_batch(X)
    assert np.max(np.abs(fixed - double)) < 2e-3
    assert "rule_ant_hedge" in fs.header_source("hedged", "fixed")
    # A hedged output set is not piecewise linear: exact integration refuses it, naming the rule.
    fs.configure(integration="exact")
    with pytest.raises(ValueError, match=r"rule 1 hedges output 'y'.*use matlab or midpoint integration"):
        fs.evaluate([0.1, 0.2])
    custom = load(DATA / "30_octave_case_hedges_mamdani.fis")
    for call in (
        lambda: custom.evaluate_batch(X, scalar="fixed"),
        lambda: custom.header_source("h", "double"),
    ):
        with pytest.raises(ValueError, match=r"rule 5 input 'x2' has a hedge of power 1\.5"):
            call()


def test_duplicate_names_are_kept_by_index_and_a_rule_in_words_says_why_not():
    fs = load(DATA / "36_old_case_duplicate_names.fis")
    assert [t[0] for t in fs.terms("x1")] == ["MF1", "MF2", "MF2"]
    with pytest.raises(
        ValueError, match=r"input 'x1' has 2 terms named 'MF2', so the name does not say which"
    ):
        fs.add_rule("if x1 is MF2 then y is MF3")
    fs.add_rule("if x1 is MF1 then y is MF3")  # a unique name still works
    with pytest.raises(ValueError, match="already has a term named 'MF1'"):
        fs.add_term("x1", "MF1", "trimf", [0, 1, 2])


def test_zero_terms_and_empty_range():
    fs = load(DATA / "34_new_case_zero_terms.fis")
    assert fs.terms("unused") == []
    sug = load(DATA / "35_new_case_sugeno_empty_range.fis")
    assert sug.range("z") == (0.0, 0.0)
    bad = (DATA / "34_new_case_zero_terms.fis").read_text().replace("1 0 1, 1 (1) : 1", "1 1 1, 1 (1) : 1")
    with pytest.raises(ValueError, match=r"line \d+: rule input 2 index 1: input 'unused' has no terms"):
        fuzzy.System.from_fis(bad)
    mam = (DATA / "34_new_case_zero_terms.fis").read_text().replace("Range=[0 10]", "Range=[0 0]")
    with pytest.raises(ValueError, match=r"line \d+: Range is empty: need min < max \(only a Sugeno output"):
        fuzzy.System.from_fis(mam)


@pytest.mark.parametrize(
    "old, new, message",
    [
        ("Range=[-pi/4 pi/4]", "Range=[-pi/4 sin(1)]", r"Range must be \[min max\], got \[-pi/4 sin\(1\)\]"),
        ("Range=[-pi/4 pi/4]", "Range=[-pi/4 pi/]", r"Range must be \[min max\]"),
        ("[-pi/4 -pi/4 0 0]", "[-pi/4 -pi/4 0 (1]", r"parameters of 'neg' must be \[numbers\]"),
        ("1 1, 1 (1) : 1", "1.5x 1, 1 (1) : 1", r"rule antecedent '1.5x' is not a term index"),
        ("1 1, 1 (1) : 1", "0.3 1, 1 (1) : 1", r"rule antecedent '0.3' has a hedge but no term index"),
        ("1 1, 1 (1) : 1", "1 1, 1.999 (1) : 1", r"rule consequent '1.999' has a hedge fraction"),
        ("1 1, 1 (1) : 1", "1 1, 1 (1/x) : 1", r"rule weight '1/x' is not a number"),
    ],
)
def test_what_stays_refused_names_the_line_and_field(old, new, message):
    text = (DATA / "33_old_case_expressions.fis").read_text()
    assert old in text
    line = text[: text.index(old)].count("\n") + 1
    with pytest.raises(ValueError, match=rf"^line {line}: {message}"):
        fuzzy.System.from_fis(text.replace(old, new, 1))


# ---- fuzzylite, where it reads the file -----------------------------------------------------

# What fuzzylite 6 does with each case (checked below, so a change in fuzzylite shows).
FUZZYLITE = {
    "hedges_mamdani": "refuses",  # a hedge of power 1.5: "no hedge defined in FIS format"
    "hedges_antecedents": "agrees",
    "hedges_sugeno": "differs",  # its consequent hedges act on the rule degree
    "expressions": "refuses",  # it reads numbers only
    "zero_terms": "agrees",
    "sugeno_empty_range": "agrees",
    "duplicate_names": "by name",  # a rule on the second 'MF2' uses the first
    "anfis_like_1": "cuts rules below 1e-6",
    "anfis_like_2": "cuts rules below 1e-6",
}


@pytest.mark.slow  # builds the fuzzylite oracle
@pytest.mark.parametrize("path", CASES, ids=[p.stem.split("_case_")[1] for p in CASES])
def test_case_against_fuzzylite(request, tmp_path, path):
    if not HAVE_FL:
        pytest.skip("fuzzylite headers/library not installed (Debian libfuzzylite-dev)")
    from test_fuzzy_matlab_corpus import for_fuzzylite

    oracle = request.getfixturevalue("oracle")
    case = path.stem.split("_case_")[1]
    fs = load(path)
    if fs.type == "mamdani":
        fs.configure(integration="midpoint", resolution=FL_CELLS)
    X = inputs(fs, 300, seed=sum(path.name.encode()) + 1)
    rows = "\n".join(" ".join(repr(float(v)) for v in r) for r in X) + "\n"
    verdict = FUZZYLITE[case]
    given = path
    if verdict != "refuses":  # the variants fuzzylite misreads, rewritten as the corpus test does
        given = tmp_path / path.name
        given.write_text(for_fuzzylite(path.read_text()))
    p = subprocess.run(
        [str(oracle), str(given), str(FL_CELLS), "degrees"],
        input=rows,
        capture_output=True,
        text=True,
        timeout=120,
    )
    if verdict == "refuses":
        assert p.stdout.startswith("ERROR"), p.stdout[:200]
        print(f"{path.name}: fuzzylite refuses it: {p.stdout.strip()[:120]}")
        return
    assert p.returncode == 0 and not p.stdout.startswith("ERROR"), p.stdout + p.stderr
    ref, deg = [], []
    for line in p.stdout.strip().splitlines():
        a, b = line.split("|")
        ref.append([float(v) for v in a.split()])
        deg.append([float(v) for v in b.split()])
    ref, deg = np.array(ref), np.array(deg)
    ours = fs.evaluate_batch(X)
    fired = np.isfinite(ref).all(axis=1)
    diff = np.max(np.abs(ours - ref)[fired] / spans(fs), initial=0.0)
    if verdict == "cuts rules below 1e-6":
        # fuzzylite's Rule::trigger fires a rule only if Op::isGt(degree, 0), i.e. degree >= 1e-6
        # (its macheps): the independent evaluation with that cut is fuzzylite's result, the one
        # without it is ours (test above), and the difference is those rules alone.
        fis = read_fis(path.read_text())
        cut = reference(fis, X, cut=1e-6)
        near = np.any(np.abs(deg - 1e-6) < 1e-12, axis=1)  # degrees too close to the cut to call
        keep = fired & ~near
        assert np.max(np.abs(ref - cut)[keep] / spans(fs), initial=0.0) < 1e-9
        dropped = np.mean(np.any((deg > 0) & (deg < 1e-6), axis=1))
        print(
            f"{path.name}: fuzzylite cuts rules below 1e-6 in {100 * dropped:.0f}% of the inputs; max |fuzzyarm - "
            f"fuzzylite| / range {diff:.1e}; fuzzylite = the independent evaluation with that cut to "
            f"{np.max(np.abs(ref - cut)[keep] / spans(fs), initial=0.0):.0e}"
        )
        assert diff > 1e-7, "the cut shows in these systems"
        return
    tiny = np.any((deg > 0) & (deg <= 1e-5), axis=1)  # fuzzylite's 1e-6 cut, as in the corpus test
    keep = fired & ~tiny
    err = np.max(np.abs(ours - ref)[keep] / spans(fs), initial=0.0)
    print(f"{path.name}: fuzzylite {verdict}; {int(keep.sum())} rows compared, max |diff| / range {err:.1e}")
    assert keep.sum() >= 150
    if verdict == "agrees":
        assert err < 1e-9
    elif verdict == "by name":
        # The same file with each duplicate made a copy of the first term of its name.
        text = path.read_text()
        for old, new in (
            ("'MF2':'trimf',[0 1 2 0]", "'MF2':'trimf',[-1 0 1 0]"),
            ("'MF1':'trimf',[3 5 7 0]", "'MF1':'trimf',[0 2 4 0]"),
        ):
            assert old in text
            text = text.replace(old, new)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # the duplicates, made equal
            by_name = fuzzy.System.from_fis(text)
        by_name.configure(integration="midpoint", resolution=FL_CELLS)
        assert err > 1e-3
        assert np.max(np.abs(by_name.evaluate_batch(X) - ref)[keep] / spans(fs), initial=0.0) < 1e-9
    else:  # differs: its own hedge semantics
        assert err > 1e-3
