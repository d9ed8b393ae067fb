"""
Fuzzy inference engine (paper eqs. 14-18)
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['BasisExpansion', 'System', 'pd_rule_base', 'single_input_rule_base']
class System:
    """
    A fuzzy inference system (Mamdani or Sugeno).
    
    Build it with add_input/add_output/add_rule, then evaluate(x) or evaluate_batch(X).
    Operators: and_method and implication take the t-norms min|prod|bounded_prod|drastic_prod|
    einstein_prod|hamacher_prod|nilpotent_min (implication also kleene_dienes); or_method and
    aggregation the s-norms max|probor|bounded_sum|drastic_sum|einstein_sum|hamacher_sum|
    nilpotent_max (aggregation also sum and min); MATLAB/Octave/fuzzylite spellings are accepted
    (bounded_difference, einstein_product, nilpotent_maximum, ...). Or a paper preset (max-min,
    sum-min, max-bounded-product, max-drastic-product, max-bounded-sum, max-algebraic-sum, min-max). defuzz cog (eq. 17, center of sums) | coa (eq. 18, centroid of the
    aggregated set) | bisector | mom | som | lom | wtaver | wtsum; integration matlab (N points with
    both ends) | midpoint (N cells) | exact. input_policy: clamp (default for systems built here)
    inputs outside their range to it, or evaluate them as given (MATLAB; default of from_fis/
    load_fis); evaluate_report counts them in inputs_out_of_range. Sugeno outputs are not clamped
    to their range (MATLAB: it is informational).
    """
    @staticmethod
    def from_fis(text: str) -> System:
        ...
    def __init__(self, name: str = 'fuzzy', type: str = 'mamdani', preset: str | None = None, and_method: str | None = None, or_method: str | None = None, implication: str | None = None, aggregation: str | None = None, defuzz: str | None = None, integration: str = 'matlab', resolution: typing.SupportsInt | typing.SupportsIndex = 101) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def add_input(self, name: str, range: tuple[typing.SupportsFloat | typing.SupportsIndex, typing.SupportsFloat | typing.SupportsIndex], terms: typing.Any = None) -> None:
        """
        Add an input; terms is {name: (kind, [params])}.
        """
    def add_output(self, name: str, range: tuple[typing.SupportsFloat | typing.SupportsIndex, typing.SupportsFloat | typing.SupportsIndex], terms: typing.Any = None, default: typing.SupportsFloat | typing.SupportsIndex | None = None) -> None:
        """
        Add an output; default is its value when no rule fires (None: middle of the range).
        """
    def add_rule(self, text: str) -> None:
        """
        Add 'if e is NB and de is not PS then u is NM [with 0.5]'.
        """
    def add_rule_row(self, antecedent: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], consequent: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], weight: typing.SupportsFloat | typing.SupportsIndex = 1.0, connective: str = 'and') -> None:
        """
        Add a MATLAB-style rule row (1-based term indices, negative = NOT, 0 = unused).
        """
    def add_term(self, variable: str, name: str, kind: str, params: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    def configure(self, type: str | None = None, preset: str | None = None, and_method: str | None = None, or_method: str | None = None, implication: str | None = None, aggregation: str | None = None, defuzz: str | None = None, integration: str | None = None, resolution: typing.SupportsInt | typing.SupportsIndex | None = None, input_policy: str | None = None) -> None:
        """
        Change operators / defuzzifier / integration / input policy in place.
        """
    def copy(self) -> System:
        ...
    def evaluate(self, x: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> numpy.typing.NDArray[numpy.float64]:
        """
        Outputs (num_outputs,) for one input vector.
        """
    def evaluate_batch(self, X: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], scalar: str = 'double', return_counts: bool = False) -> typing.Any:
        """
        Outputs (n, num_outputs) for inputs X (n, num_inputs), looped in C++ (GIL released). scalar: double | float | fixed (Q16.16). return_counts adds (n,) outputs_without_rule.
        """
    def evaluate_report(self, x: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> tuple[numpy.typing.NDArray[numpy.float64], dict]:
        """
        (outputs, report dict: outputs_without_rule, inputs_clamped, inputs_out_of_range, inputs_invalid, rules_fired).
        """
    def explain(self, x: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], points: typing.SupportsInt | typing.SupportsIndex = 201) -> dict:
        """
        Why the output is what it is (MATLAB ruleview), as a dict: inputs (as used), degrees (per input, per term), strengths (per rule, weight included), outputs (evaluate's), report; Mamdani: grid (n_out, points), implied (n_out, n_rules, points), aggregated (n_out, points); Sugeno: rule_values (n_out, n_rules) and rule_weights (n_out, n_rules: the weight each value enters the average with, the strength hedged / negated as the consequent says).
        """
    def header_source(self, ident: str, scalar: str = 'double') -> str:
        """
        C++ header with constexpr tables (namespace fuzzyarm_generated::<ident>).
        """
    def membership(self, variable: str, x: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
        """
        Degrees (len(x), num_terms) of every term of a variable at the points x (MATLAB evalmf).
        """
    def range(self, variable: str) -> tuple[float, float]:
        ...
    def terms(self, variable: str) -> list:
        """
        [(name, kind, params)] of a variable.
        """
    def to_fis(self) -> str:
        """
        MATLAB .fis text.
        """
    def validate(self) -> None:
        """
        Raise ValueError if the system is invalid.
        """
    @property
    def aggregation(self) -> str:
        ...
    @property
    def and_method(self) -> str:
        ...
    @property
    def defuzz(self) -> str:
        ...
    @property
    def hedges(self) -> list:
        """
        [(antecedent_codes, consequent_codes)] per rule: Octave's hedge codes, the hundredths of a .fis rule entry (5 somewhat, 20 very, 30 extremely, 40 very very; another code c is the power c / 10); 0: no hedge.
        """
    @property
    def implication(self) -> str:
        ...
    @property
    def input_names(self) -> list[str]:
        ...
    @property
    def input_policy(self) -> str:
        """
        Inputs outside their range: 'clamp' to it or 'evaluate' as given (MATLAB).
        """
    @input_policy.setter
    def input_policy(self, arg1: str) -> None:
        ...
    @property
    def integration(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def num_inputs(self) -> int:
        ...
    @property
    def num_outputs(self) -> int:
        ...
    @property
    def num_rules(self) -> int:
        ...
    @property
    def or_method(self) -> str:
        ...
    @property
    def output_names(self) -> list[str]:
        ...
    @property
    def resolution(self) -> int:
        ...
    @property
    def rules(self) -> list:
        """
        [(antecedent, consequent, weight, connective)] MATLAB-style rows.
        """
    @property
    def type(self) -> str:
        ...
class BasisExpansion:
    """
    Fuzzy basis functions (Wang and Mendel 1992), eqs. 27-28:
    y_i(x) = theta_i^T zeta(x), one rule per cell of a grid of triangular sets on each input.
    
    Each input k has a uniform triangular partition of [low_k, high_k] with terms_k >= 2 peaks, so
    at most two sets per input are nonzero, with degrees 1 - f and f, and at most 2^d of the
    prod(terms_k) rules fire; the normalization of eq. 28 is exactly 1. Inputs outside their range
    are clamped to it (the end sets are shoulders). Rule index: input 0 varies slowest (numpy's
    C order over the grid). theta has shape (num_outputs, num_rules) and starts at zero.
    """
    def __init__(self, axes: typing.Any, num_outputs: typing.Any, theta: typing.Any = None) -> None:
        """
        axes: one (low, high, terms) per input; num_outputs >= 1; theta: (num_outputs, num_rules) or None (zeros). ValueError/TypeError naming a bad value.
        """
    def activations_batch(self, X: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> tuple[numpy.typing.NDArray[numpy.int32], numpy.typing.NDArray[numpy.float64]]:
        """
        The rules that fire at each row of X (n, num_inputs) and their activations zeta (eq. 28): (rules, zeta), both (n, 2**num_inputs); unused slots have rule -1 and zeta 0.
        """
    def evaluate_batch(self, X: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], scalar: str = 'double') -> numpy.typing.NDArray[numpy.float64]:
        """
        theta zeta(x) (eq. 27) for each row of X (n, num_inputs): (n, num_outputs), in the scalar type a controller would run (double, float or Q16.16 'fixed').
        """
    def header_source(self, name: str, scalar: str = 'fixed') -> str:
        """
        A self-contained C++ header of the expansion's tables and a constexpr BasisView named `view` in namespace fuzzyarm_generated::<name>, for heap-free firmware (fuzzy/basis_header.hpp); the firmware calls fuzzyarm::fuzzy::basis_evaluate(view, x, y).
        """
    def normal_equations(self, X: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], Y: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        Z^T Z (num_rules, num_rules) and Z^T Y (num_rules, num_outputs) of the regressor matrix Z (n, num_rules) whose row i is zeta(X[i]): the normal equations of theta^T = argmin |Z theta^T - Y|^2, accumulated over the firing rules only, without forming Z.
        """
    def out_of_range(self, X: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.bool]:
        """
        Per row of X: whether an input lies outside its range (and is clamped to it).
        """
    @property
    def axes(self) -> list[tuple[float, float, int]]:
        """
        One (low, high, terms) per input.
        """
    @property
    def num_inputs(self) -> int:
        ...
    @property
    def num_outputs(self) -> int:
        ...
    @property
    def num_rules(self) -> int:
        ...
    @property
    def theta(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The consequents, (num_outputs, num_rules); a copy. Assigning checks the shape and finiteness.
        """
    @theta.setter
    def theta(self, arg1: typing.Any) -> None:
        ...
def pd_rule_base(preset: str = 'max-min', defuzz: str = 'coa', integration: str = 'matlab', resolution: typing.SupportsInt | typing.SupportsIndex = 101) -> System:
    """
    The paper's 49-rule PD system: e, de, u on [-1, 1], seven triangles NB..PB, u = clip(i + j).
    """
def single_input_rule_base(preset: str = 'max-min', defuzz: str = 'coa', integration: str = 'matlab', resolution: typing.SupportsInt | typing.SupportsIndex = 101) -> System:
    """
    The paper's 7-rule system: e -> u, NB -> NB ... PB -> PB.
    """
