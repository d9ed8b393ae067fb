"""Writes the .fis corpus of tests/test_fuzzy_matlab_corpus.py (run from anywhere; output next to
this script). The files are ours, written in the variants MATLAB and Octave produce: MATLAB's
current format, MATLAB's old format (every parameter vector zero-padded to one length, CRLF line
ends), Octave's fuzzy-logic-toolkit spacing ("MF1 = 'Low' : 'trapmf', [-1 0 2 4]", keys in another
order, '#' comments) and double quotes. Together they use every membership function type, every
t-norm and s-norm fuzzylite and Octave define, Mamdani and Sugeno (constant and linear
consequents, wtaver and wtsum). Deterministic: re-running rewrites the same bytes.
Rules negate antecedents but no consequents: MATLAB complements the output MF (1 - mu), fuzzylite
hedges the rule's degree (1 - w), so a negated consequent has no common reference.

The files named *_case_* hold what MATLAB and Octave accept beyond that (tests/test_fuzzy_fis_cases.py
evaluates them independently): Octave's hedges and NOT on antecedents and consequents, numeric
fields written as expressions (Range=[-pi/4 pi/4]), a variable without terms (NumMFs=0), a Sugeno
output with an empty range, duplicate term names, and two ANFIS-like Sugeno systems (49 rules,
gbellmf inputs, one linear consequent per rule).
"""
from __future__ import annotations

import random
from pathlib import Path

HERE = Path(__file__).resolve().parent

TNORMS = ["min", "prod", "bounded_difference", "drastic_product", "einstein_product", "hamacher_product",
          "nilpotent_minimum"]
SNORMS = ["max", "probor", "bounded_sum", "drastic_sum", "einstein_sum", "hamacher_sum", "nilpotent_maximum"]
CURVED = ["gbellmf", "gaussmf", "gauss2mf", "sigmf", "smf", "zmf", "pimf"]


def num(v: float) -> str:
    return repr(round(v, 6)).rstrip("0").rstrip(".") if "." in repr(round(v, 6)) else repr(round(v, 6))


def mf(kind: str, c: float, w: float, side: int) -> list[float]:
    """Parameters of a term of `kind` centred at c with half-width w; side -1/0/1 = left/mid/right
    (sigmf/smf/zmf are shoulders and need a side). Tails are wide on purpose: at the test inputs
    (ranges widened by 30%) curved memberships stay above 1e-4, clear of fuzzylite's 1e-6 tests."""
    if kind == "trimf":
        return [c - w, c, c + w]
    if kind in ("trapmf", "pimf"):
        return [c - w, c - w / 3, c + w / 3, c + w]
    if kind == "gbellmf":
        return [w / 2, 2.0, c]
    if kind == "gaussmf":
        return [w / 1.5, c]
    if kind == "gauss2mf":
        return [w / 1.5, c - w / 4, w / 2, c + w / 4]
    if kind == "sigmf":
        return [(-2.5 if side < 0 else 2.5) / w, c]
    if kind == "smf":
        return [c - w, c + w]
    if kind == "zmf":
        return [c - w, c + w]
    raise ValueError(kind)


def variable(name: str, lo: float, hi: float, kinds: list[str]) -> dict:
    n = len(kinds)
    w = (hi - lo) / (n - 1) if n > 1 else (hi - lo) / 2
    terms = []
    for k, kind in enumerate(kinds):
        c = lo + k * w if n > 1 else (lo + hi) / 2
        side = -1 if k == 0 else (1 if k == n - 1 else 0)
        if kind == "zmf":
            side = -1
        if kind == "smf":
            side = 1
        terms.append((f"{name}{k + 1}", kind, mf(kind, c, w, side)))
    return {"name": name, "range": (lo, hi), "terms": terms}


def rules_for(rng: random.Random, n_terms_in: list[int], n_terms_out: list[int], n: int, allow_not_out: bool) -> list[str]:
    rows = []
    for _ in range(n):
        ant = [rng.choice([k for k in range(1, t + 1)] + [-1, 0]) if len(n_terms_in) > 1 else rng.randint(1, t)
               for t in n_terms_in]
        if all(a == 0 for a in ant):
            ant[0] = 1
        con = [rng.randint(1, t) for t in n_terms_out]
        if allow_not_out and rng.random() < 0.15:
            con[0] = -con[0]
        weight = rng.choice([1, 1, 1, 0.5, 0.8])
        conn = 2 if rng.random() < 0.3 else 1
        rows.append(" ".join(str(a) for a in ant) + ", " + " ".join(str(c) for c in con) + f" ({num(weight)}) : {conn}")
    return rows


def render(s: dict, style: str) -> str:
    q = '"' if style == "quotes" else "'"
    eq = " = " if style == "octave" else "="
    pad = 0
    if style == "old":
        pad = max(len(p) for v in s["inputs"] + s["outputs"] for (_, _, p) in v["terms"])
    def vec(p, padded=True):
        p = list(p) + [0.0] * ((pad if padded else 0) - len(p))
        return "[" + " ".join(x if isinstance(x, str) else num(x) for x in p) + "]"  # str: an expression
    system = [("Name", q + s["name"] + q), ("Type", q + s["type"] + q), ("Version", "2.0"),
              ("NumInputs", str(len(s["inputs"]))), ("NumOutputs", str(len(s["outputs"]))),
              ("NumRules", str(len(s["rules"]))), ("AndMethod", q + s["and"] + q), ("OrMethod", q + s["or"] + q),
              ("ImpMethod", q + s["imp"] + q), ("AggMethod", q + s["agg"] + q), ("DefuzzMethod", q + s["defuzz"] + q)]
    if style == "old":
        system = [kv for kv in system if kv[0] != "Version"]  # old releases wrote no Version key
    if style == "octave":
        system = system[:1] + system[6:] + system[1:6]  # methods before counts: any key order
    lines = []
    if style in ("octave", "quotes"):
        lines.append("# written by tests/data/fis/make_corpus.py" if style == "octave" else "% written by make_corpus.py")
    lines.append("[System]")
    lines += [f"{k}{eq}{v}" for k, v in system]
    for io, key in ((0, "inputs"), (1, "outputs")):
        for i, v in enumerate(s[key]):
            lines.append("")
            lines.append(f"[{'Input' if io == 0 else 'Output'}{i + 1}]")
            head = [f"Name{eq}{q}{v['name']}{q}", f"Range{eq}{vec(v['range'], padded=False)}",
                    f"NumMFs{eq}{len(v['terms'])}"]
            mfs = []
            for k, (tn, kind, p) in enumerate(v["terms"]):
                if style == "octave":
                    mfs.append(f"MF{k + 1} = {q}{tn}{q} : {q}{kind}{q}, {vec(p)}")
                else:
                    mfs.append(f"MF{k + 1}={q}{tn}{q}:{q}{kind}{q},{vec(p)}")
            if style == "octave":
                # Name, Range, NumMFs after the MF lines: any key order. (MF lines stay in their
                # order: fuzzylite places them by position, MATLAB and fuzzyarm by number.)
                lines += mfs + head[::-1] + ["# keys above in another order"]
            elif style == "quotes":
                lines += head + [m + "   % trailing comment" for m in mfs]
            else:
                lines += head + mfs
    lines.append("")
    lines.append("[Rules]")
    lines += s["rules"]
    nl = "\r\n" if style == "old" and s.get("crlf") else "\n"
    return nl.join(lines) + nl


def mamdani(rng, name, in_kinds, out_kinds, and_, or_, imp, agg, style, ranges=None, n_rules=8, n_out=1, allow_not=False):
    ranges = ranges or [(-1.0, 1.0)] * len(in_kinds)
    s = {"name": name, "type": "mamdani", "and": and_, "or": or_, "imp": imp, "agg": agg, "defuzz": "centroid",
         "inputs": [variable(f"x{i + 1}", *ranges[i], k) for i, k in enumerate(in_kinds)],
         "outputs": [variable(f"y{o + 1}", 0.0, 10.0 * (o + 1), out_kinds) for o in range(n_out)]}
    s["rules"] = rules_for(rng, [len(k) for k in in_kinds], [len(out_kinds)] * n_out, n_rules, allow_not)
    return s, style


def sugeno(rng, name, in_kinds, consequents, and_, or_, defuzz, style, n_rules=6):
    ins = [variable(f"x{i + 1}", -1.0, 1.0, k) for i, k in enumerate(in_kinds)]
    outs = {"name": "z", "range": (0.0, 1.0), "terms": consequents}  # [0 1]: outputs leave it (informational)
    s = {"name": name, "type": "sugeno", "and": and_, "or": or_, "imp": "prod", "agg": "sum", "defuzz": defuzz,
         "inputs": ins, "outputs": [outs]}
    s["rules"] = rules_for(rng, [len(k) for k in in_kinds], [len(consequents)], n_rules, False)
    return s, style


def corpus() -> list[tuple[dict, str]]:
    rng = random.Random(17)
    PL3 = ["trimf", "trapmf", "trimf"]
    out: list[tuple[dict, str]] = []
    styles = ["new", "old", "octave", "quotes"]
    # Every t-norm as AND and as implication, every s-norm as OR and aggregation (piecewise-linear
    # outputs where fuzzylite's 1e-6 tolerance in drastic/nilpotent tests would otherwise bite).
    for k, t in enumerate(TNORMS):
        s_ = SNORMS[k]
        agg = "sum" if k == 0 else s_
        out_kinds = PL3 if t in ("drastic_product", "nilpotent_minimum") or s_ in ("drastic_sum", "nilpotent_maximum") \
            else ["gaussmf", "gbellmf", "trapmf"]
        out.append(mamdani(rng, f"norm_{t}", [["trimf", "trapmf", "trimf"], ["trapmf", "trimf", "trapmf"]], out_kinds,
                           t, s_, t, agg, styles[k % 4]))
    # The same operators mixed differently (AND from one family member, implication from another).
    for k in range(7):
        t_and, t_imp, s_or, s_agg = TNORMS[k], TNORMS[(k + 3) % 7], SNORMS[(k + 2) % 7], SNORMS[(k + 5) % 7]
        pl = {"drastic_product", "nilpotent_minimum"} & {t_imp} or {"drastic_sum", "nilpotent_maximum"} & {s_agg}
        out_kinds = PL3 if pl else ["zmf", "pimf", "smf"]
        out.append(mamdani(rng, f"mix{k + 1}_{t_and}_{t_imp}", [["zmf", "gaussmf", "smf"], ["sigmf", "gbellmf", "sigmf"]],
                           out_kinds, t_and, s_or, t_imp, s_agg, styles[(k + 1) % 4]))
    # Every membership function type as an input and as an output, MATLAB's own operators.
    for k, kind in enumerate(CURVED):
        out.append(mamdani(rng, f"shape_{kind}", [[kind, kind, kind] if kind not in ("sigmf", "smf", "zmf") else
                                                   ["zmf" if kind != "sigmf" else "sigmf", "trimf", "smf" if kind != "sigmf" else "sigmf"]],
                           [kind, "gauss2mf", kind] if kind not in ("sigmf", "smf", "zmf") else ["zmf", "gauss2mf", "smf"],
                           "min", "max", "min", "max", styles[k % 4], ranges=[(0.0, 4.0)], n_rules=3, allow_not=False))
    # Two outputs, three inputs (MATLAB's prod/probor).
    out.append(mamdani(rng, "three_in_two_out", [PL3, ["gaussmf", "gaussmf", "gaussmf"], ["trapmf", "pimf"]],
                       ["trimf", "gaussmf", "trapmf", "gbellmf"], "prod", "probor", "prod", "max", "old", n_rules=10, n_out=2))
    # Sugeno: constant and linear consequents, weighted average and weighted sum.
    lin2 = [("c1", "constant", [0.25]), ("l1", "linear", [1.5, -0.75, 0.5]), ("l2", "linear", [-2.0, 1.0, 1.0]),
            ("c2", "constant", [2.5])]
    for k, (a, o, d, st) in enumerate([("prod", "probor", "wtaver", "new"), ("min", "max", "wtaver", "old"),
                                       ("einstein_product", "hamacher_sum", "wtaver", "octave"),
                                       ("prod", "probor", "wtsum", "quotes"), ("hamacher_product", "einstein_sum", "wtsum", "old"),
                                       ("nilpotent_minimum", "bounded_sum", "wtaver", "new")]):
        out.append(sugeno(rng, f"sugeno{k + 1}_{d}", [["trimf", "gaussmf", "trimf"], ["trapmf", "gbellmf", "sigmf"]], lin2,
                          a, o, d, st))
    lin1 = [("c", "constant", [-0.5]), ("l", "linear", [3.0, 0.2])]
    out.append(sugeno(rng, "sugeno_one_input", [["zmf", "pimf", "smf"]], lin1, "prod", "probor", "wtaver", "octave", n_rules=3))
    for s, st in out:
        if st == "old" and s["name"].startswith("norm_"):
            s["crlf"] = True
    return out + cases(random.Random(32))


def system(name, type_, inputs, outputs, rules, and_="min", or_="max", imp="min", agg="max", defuzz=None):
    return {"name": name, "type": type_, "and": and_, "or": or_, "imp": imp, "agg": agg,
            "defuzz": defuzz or ("centroid" if type_ == "mamdani" else "wtaver"), "inputs": inputs,
            "outputs": outputs, "rules": rules}


def anfis_like(rng: random.Random, name: str) -> dict:
    """Two inputs of seven gbellmf terms, 49 rules (every pair), one linear consequent per rule with
    coefficients as large as a trained system's: the rules far from the input fire below 1e-6."""
    ins = []
    for i, (lo, hi) in enumerate([(-3.0, 3.0), (0.0, 12.0)]):
        step = (hi - lo) / 6
        ins.append({"name": f"in{i + 1}", "range": (lo, hi),
                    "terms": [(f"in{i + 1}mf{k + 1}", "gbellmf",
                               [round(step * rng.uniform(0.45, 0.7), 4), round(rng.uniform(1.2, 2.4), 3),
                                round(lo + k * step + rng.uniform(-0.1, 0.1) * step, 4)]) for k in range(7)]})
    terms = [(f"out1mf{r + 1}", "linear", [round(rng.gauss(0, 25), 4), round(rng.gauss(0, 8), 4),
                                            round(rng.gauss(0, 60), 4)]) for r in range(49)]
    rules = [f"{a + 1} {b + 1}, {7 * a + b + 1} (1) : 1" for a in range(7) for b in range(7)]
    return system(name, "sugeno", ins, [{"name": "out1", "range": (-40.0, 40.0), "terms": terms}], rules,
                  and_="prod", or_="probor", imp="prod", agg="sum")


def tri3(v, lo, hi):
    return variable(v, lo, hi, ["trimf", "trapmf", "trimf"])


def gau3(v, lo, hi):
    return variable(v, lo, hi, ["gaussmf", "gbellmf", "gaussmf"])


def cases(rng: random.Random) -> list[tuple[dict, str]]:
    """What MATLAB and Octave accept beyond the corpus above (see the module doc)."""
    out = []
    # Octave's hedges: .05 somewhat, .2 very, .3 extremely, .4 very very, .15 a power (1.5) of its
    # own; a minus sign is NOT. On antecedents and on (Mamdani) consequents.
    out.append((system("case_hedges_mamdani", "mamdani", [tri3("x1", -1.0, 1.0), gau3("x2", 0.0, 4.0)],
                       [tri3("y", 0.0, 10.0)],
                       ["1.05 2, 1 (1) : 1", "2.2 -3, 2.3 (1) : 1", "3.3 1.4, 3 (0.8) : 2",
                        "-1.2 0, -2.05 (1) : 1", "2 3.15, 1.4 (1) : 1", "3.4 2.05, 2 (1) : 2",
                        "-3.3 -1, 3.2 (1) : 1"]), "octave"))
    # Hedges fuzzylite's importer reads with Octave's meaning: somewhat, very, very very on
    # antecedents (its "extremely" is another curve, its consequent hedges act on the degree).
    out.append((system("case_hedges_antecedents", "mamdani", [gau3("x1", -1.0, 1.0), tri3("x2", 0.0, 4.0)],
                       [gau3("y", 0.0, 10.0)],
                       ["1.05 2, 1 (1) : 1", "2.2 -3, 2 (1) : 1", "3.4 1.2, 3 (0.8) : 2", "-1.2 0, 2 (1) : 1",
                        "2.05 3.4, 1 (1) : 1", "3 -2.2, 3 (1) : 1"], and_="prod", or_="probor", imp="prod",
                       agg="max"), "new"))
    # Sugeno: a hedged consequent raises the rule's weight to 1/p, NOT takes 1 - that (Octave).
    lin = [("c1", "constant", [0.5]), ("l1", "linear", [1.5, -0.75, 0.5]), ("l2", "linear", [-2.0, 1.0, 1.0])]
    out.append((system("case_hedges_sugeno", "sugeno", [tri3("x1", -1.0, 1.0), gau3("x2", 0.0, 4.0)],
                       [{"name": "z", "range": (-5.0, 5.0), "terms": lin}],
                       ["1.2 2, 1.3 (1) : 1", "2 -3.05, 2.2 (1) : 1", "3.3 1, 3.05 (0.7) : 2",
                        "-1 2.4, -2 (1) : 1", "2.05 0, 3.4 (1) : 1", "3 3, -1.3 (1) : 1"],
                       and_="prod", or_="probor", imp="prod", agg="sum"), "octave"))
    # Old files write expressions in numeric fields; MATLAB evaluates them.
    ex_in = {"name": "angle", "range": ("-pi/4", "pi/4"),
             "terms": [("neg", "trimf", ["-pi/4", "-pi/4", 0.0]), ("zero", "trimf", ["-pi/8", 0.0, "pi / 8"]),
                       ("pos", "trimf", [0.0, "2*pi/8", "(pi/4)"])]}
    ex_in2 = {"name": "rate", "range": (-1.0, "1/2 + 1/2"),
              "terms": [("slow", "trapmf", ["-1", "-1", "-1/3", "1/3"]),
                        ("fast", "trapmf", ["-1/3", "1/3", 1.0, "2 - 1"])]}
    ex_out = {"name": "torque", "range": (0.0, "2*pi"),
              "terms": [("lo", "trimf", [0.0, 0.0, "pi"]), ("mid", "trimf", ["pi/2", "pi", "3*pi/2"]),
                        ("hi", "trimf", ["pi", "2*pi", "2*pi"])]}
    out.append((system("case_expressions", "mamdani", [ex_in, ex_in2], [ex_out],
                       ["1 1, 1 (1) : 1", "2 0, 2 (1) : 1", "3 2, 3 (1) : 1", "3 1, 2 (0.5) : 1", "1 2, 2 (1) : 2"],
                       and_="prod", or_="max", imp="prod", agg="sum"), "old"))
    # A variable without terms, which no rule uses (Simulink demos write NumMFs=0).
    out.append((system("case_zero_terms", "mamdani",
                       [tri3("x1", -1.0, 1.0), {"name": "unused", "range": (0.0, 1.0), "terms": []},
                        gau3("x3", 0.0, 4.0)],
                       [tri3("y", 0.0, 10.0)],
                       ["1 0 1, 1 (1) : 1", "2 0 2, 2 (1) : 1", "3 0 3, 3 (1) : 1", "1 0 -3, 2 (1) : 2"]), "new"))
    # A Sugeno output whose range is empty: its values come from the consequents alone.
    out.append((system("case_sugeno_empty_range", "sugeno", [tri3("x1", -1.0, 1.0), gau3("x2", 0.0, 4.0)],
                       [{"name": "z", "range": (0.0, 0.0), "terms": lin}],
                       ["1 1, 1 (1) : 1", "2 2, 2 (1) : 1", "3 3, 3 (1) : 1", "1 3, 2 (0.5) : 2"],
                       and_="prod", or_="probor", imp="prod", agg="sum"), "new"))
    # Duplicate term names (MATLAB refers to terms by index).
    dup = {"name": "x1", "range": (-1.0, 1.0),
           "terms": [("MF1", "trimf", [-2.0, -1.0, 0.0]), ("MF2", "trimf", [-1.0, 0.0, 1.0]),
                     ("MF2", "trimf", [0.0, 1.0, 2.0])]}
    out.append((system("case_duplicate_names", "mamdani", [dup, tri3("x2", 0.0, 4.0)],
                       [{"name": "y", "range": (0.0, 10.0),
                         "terms": [("MF1", "trimf", [0.0, 2.0, 4.0]), ("MF1", "trimf", [3.0, 5.0, 7.0]),
                                   ("MF3", "trimf", [6.0, 8.0, 10.0])]}],
                       ["1 1, 1 (1) : 1", "2 2, 2 (1) : 1", "3 3, 3 (1) : 1", "3 1, 2 (1) : 1"]), "old"))
    # Trained-Sugeno-like systems, where fuzzylite's cut of rules at 1e-6 shows.
    out.append((anfis_like(rng, "case_anfis_like_1"), "new"))
    out.append((anfis_like(rng, "case_anfis_like_2"), "old"))
    return out


def main() -> None:
    for old in HERE.glob("*.fis"):
        old.unlink()
    for k, (s, style) in enumerate(corpus()):
        (HERE / f"{k + 1:02d}_{style}_{s['name']}.fis").write_bytes(render(s, style).encode())


if __name__ == "__main__":
    main()
