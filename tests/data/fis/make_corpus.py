"""Writes the .fis corpus of tests/test_fuzzy_matlab_corpus.py (run from anywhere; output next to
this script). The files are ours, written in the variants MATLAB and Octave produce: MATLAB's
current format, MATLAB's old format (every parameter vector zero-padded to one length, CRLF line
ends), Octave's fuzzy-logic-toolkit spacing ("MF1 = 'Low' : 'trapmf', [-1 0 2 4]", keys in another
order, '#' comments) and double quotes. Together they use every membership function type, every
t-norm and s-norm fuzzylite and Octave define, Mamdani and Sugeno (constant and linear
consequents, wtaver and wtsum). Deterministic: re-running rewrites the same bytes.
Rules negate antecedents but no consequents: MATLAB complements the output MF (1 - mu), fuzzylite
hedges the rule's degree (1 - w), so a negated consequent has no common reference.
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
    def vec(p):
        p = list(p) + [0.0] * (pad - len(p))
        return "[" + " ".join(num(x) for x in p) + "]"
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
            head = [f"Name{eq}{q}{v['name']}{q}", f"Range{eq}[{num(v['range'][0])} {num(v['range'][1])}]",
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
    return out


def main() -> None:
    for old in HERE.glob("*.fis"):
        old.unlink()
    for k, (s, style) in enumerate(corpus()):
        (HERE / f"{k + 1:02d}_{style}_{s['name']}.fis").write_bytes(render(s, style).encode())


if __name__ == "__main__":
    main()
