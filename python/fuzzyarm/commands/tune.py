"""``fuzzyarm tune``: offline gain tuning on the Pelican (see :mod:`fuzzyarm.tuning`).

Example (each shipped file in ``python/fuzzyarm/data/gains/`` holds the exact command that
wrote it, written by ``fuzzyarm tune-all``)::

    fuzzyarm tune --controller fuzzy-pd-gravity --rule-base 7 --scenario certain \
        --scenario uncertain --scenario disturbed --target pi/10,pi/30 --target pi/2,pi/4 \
        --seeds 1,2 --swarm 20 --iterations 30 --out gains.json

``--method gdo`` is accepted as an alias of ``pso``: the paper calls its particle swarm
"gradient descent optimization" although it uses no gradient; ``--method gradient`` is a real
projected gradient descent (central differences, Armijo backtracking).
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import shlex
import sys
import time

from .. import control, sim  # the enumeration names, as C++ spells them
from ..cli import Progress, UsageError, choices_text, int_at_least

METHODS = ("pso", "gdo", "gradient")
# Case.parse's names: a plant, "disturbed" (= certain+torque) or <plant>+<injection>
SCENARIOS = (
    *sim.SCENARIOS,
    "disturbed",
    *(f"{plant}+{inj}" for plant in sim.SCENARIOS for inj in sim.INJECTIONS if inj != "none"),
)
# The controller parameters that take a name, for --fix's help
NAMED_PARAMETERS = {
    "rule_base": control.RULE_BASES,
    "derivative_method": control.DISCRETIZATIONS,
    "tuning_mode": control.TUNING_MODES,
    "inertia": control.INERTIA_ESTIMATES,
}
DEFAULT_FRACTION = 0.40


def _floats(text: str) -> tuple:
    try:
        vals = tuple(eval_number(t) for t in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected comma-separated numbers (pi allowed, e.g. pi/10), got {text!r}"
        ) from None
    return vals


def eval_number(token: str) -> float:
    """A number, or a multiple/fraction of pi: ``0.5``, ``pi/10``, ``3*pi/4``, ``-pi``."""
    t = token.strip().replace(" ", "").lower()
    if "pi" not in t:
        return float(t)
    num, _, den = t.partition("/")
    coef = num.replace("*pi", "").replace("pi", "")
    factor = {"": 1.0, "+": 1.0, "-": -1.0}.get(coef)
    if factor is None:
        factor = float(coef)
    divisor = float(den) if den else 1.0
    if divisor == 0:
        raise ValueError(f"division by zero in {token!r}")
    return factor * math.pi / divisor


def canonical_command(args: argparse.Namespace) -> str:
    """The command line that reproduces ``args`` (every option spelled out)."""
    parts = ["fuzzyarm", "tune", "--controller", args.controller]
    for s in args.scenario or ["certain", "uncertain", "disturbed"]:
        parts += ["--scenario", s]
    for t in args.target or [(math.pi / 10, math.pi / 30), (math.pi / 2, math.pi / 4)]:
        parts += ["--target", ",".join(repr(float(v)) for v in t)]
    parts += [
        "--seeds",
        ",".join(str(s) for s in args.seeds),
        "--fraction",
        repr(args.fraction),
        "--duration",
        repr(args.duration),
    ]
    if args.rule_base is not None:
        parts += ["--rule-base", args.rule_base]
    for name, value in args.fix or []:
        parts += ["--fix", f"{name}={value}"]
    parts += [
        "--effort-weight",
        repr(args.effort_weight),
        "--saturation-weight",
        repr(args.saturation_weight),
        "--method",
        args.method,
        "--seed",
        str(args.seed),
        "--swarm",
        str(args.swarm),
        "--iterations",
        str(args.iterations),
        "--polish",
        str(args.polish),
    ]
    if args.no_defaults:
        parts.append("--no-defaults")
    if args.dask:
        parts += ["--dask", args.dask]
    parts += ["--out", args.out]
    return " ".join(shlex.quote(p) for p in parts)


def _fixed_param(text: str) -> tuple:
    """``NAME=VALUE``: a controller parameter held fixed (a number, or a choice such as ``off``)."""
    name, sep, value = text.partition("=")
    if not sep or not name.strip() or not value.strip():
        raise argparse.ArgumentTypeError(f"expected NAME=VALUE (e.g. theta=0), got {text!r}")
    return name.strip(), value.strip()


def _fixed_value(value: str):
    try:
        return eval_number(value)
    except ValueError:
        return {"true": True, "false": False}.get(value.lower(), value)


def _ints(text: str) -> tuple:
    try:
        return tuple(int(t) for t in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected comma-separated integers, got {text!r}") from None


def _seeds(text: str) -> tuple:
    seeds = _ints(text)
    if any(s < 0 for s in seeds):
        raise argparse.ArgumentTypeError(f"seeds must be >= 0, got {text!r}")
    return seeds


def _positive(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"must be positive and finite, got {text!r}")
    return value


def _nonnegative(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not (math.isfinite(value) and value >= 0):
        raise argparse.ArgumentTypeError(f"must be finite and >= 0, got {text!r}")
    return value


# The Pelican has two joints: each --target is one value per joint.
PELICAN_JOINTS = 2


def register(commands) -> None:
    p = commands.add_parser(
        "tune",
        help="tune controller gains by particle swarm / gradient descent",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument(
        "--controller",
        default="fuzzy-pd-gravity",
        choices=tuple(control.CONTROLLERS),
        help="controller: %(choices)s (default fuzzy-pd-gravity)",
    )
    p.add_argument(
        "--scenario",
        action="append",
        default=None,
        choices=SCENARIOS,
        metavar="SCENARIO",
        help="%(choices)s (disturbed = certain+torque); repeatable (default: certain, uncertain, disturbed)",
    )
    p.add_argument(
        "--target",
        action="append",
        type=_floats,
        default=None,
        help="step target q_d, comma-separated rad (pi/10 allowed); repeatable "
        "(default: pi/10,pi/30 and pi/2,pi/4)",
    )
    p.add_argument(
        "--seeds", type=_seeds, default=(1, 2), help="noise seeds of the disturbed scenarios (default 1,2)"
    )
    p.add_argument(
        "--fraction",
        type=_nonnegative,
        default=DEFAULT_FRACTION,
        help=f"disturbance sigma / input signal (default {DEFAULT_FRACTION:.2f})",
    )
    p.add_argument("--duration", type=_positive, default=2.0, help="simulated seconds per run (default 2)")
    p.add_argument(
        "--rule-base",
        choices=control.RULE_BASES,
        default=None,
        help="fuzzy-pd-gravity rule base: %(choices)s (default 7)",
    )
    p.add_argument(
        "--fix",
        action="append",
        type=_fixed_param,
        default=None,
        metavar="NAME=VALUE",
        help="hold a controller parameter fixed (not tuned), e.g. theta=0; repeatable. Named values: "
        + "; ".join(f"{name} {choices_text(values)}" for name, values in NAMED_PARAMETERS.items()),
    )
    p.add_argument(
        "--effort-weight", type=_nonnegative, default=0.0, help="weight of sum rms_torque/tau_max (default 0)"
    )
    p.add_argument(
        "--saturation-weight",
        type=_nonnegative,
        default=10.0,
        help="penalty per unit fraction of saturated samples (default 10)",
    )
    p.add_argument(
        "--method",
        choices=METHODS,
        default="pso",
        help="%(choices)s: gdo is the paper's name for pso; gradient is projected, with Armijo steps",
    )
    p.add_argument("--seed", type=int_at_least(0), default=0, help="optimizer seed (default 0)")
    p.add_argument("--swarm", type=int_at_least(1), default=16, help="particles (default 16)")
    p.add_argument(
        "--iterations",
        type=int_at_least(0),
        default=20,
        help="generations / gradient iterations (default 20)",
    )
    p.add_argument(
        "--polish", type=int_at_least(0), default=0, help="gradient iterations after PSO (default 0)"
    )
    p.add_argument("--no-defaults", action="store_true", help="do not start a particle at the default gains")
    p.add_argument("--threads", type=int_at_least(0), default=0, help="C++ threads per batch (0: all cores)")
    p.add_argument(
        "--dask",
        metavar="ADDRESS",
        default=None,
        help="distribute the batches over a Dask cluster (e.g. tcp://scheduler:8786)",
    )
    p.add_argument(
        "--chunks",
        type=int_at_least(1),
        default=None,
        help="tasks per generation with --dask (default: 2 per worker)",
    )
    p.add_argument("--out", default="gains.json", help="output JSON (default gains.json)")
    p.add_argument("--quiet", action="store_true", help="no progress line")
    p.set_defaults(handler=run)


def _dask_client(address: str):
    try:
        from distributed import Client
    except ImportError:
        raise UsageError("--dask needs the distributed package (pip install distributed)") from None
    try:
        return Client(address)
    except (OSError, ValueError, TypeError) as exc:  # unreachable (a timeout too) or malformed
        raise UsageError(f"--dask {address}: {exc}") from None


def run(args: argparse.Namespace) -> int:
    from .. import outputs, tuning
    from ..experiments import steps as step_experiment

    for t in args.target or []:
        if len(t) != PELICAN_JOINTS:
            raise UsageError(
                f"--target needs {PELICAN_JOINTS} values (one per Pelican joint), got "
                f"{len(t)}: {','.join(repr(v) for v in t)}"
            )
    if args.chunks is not None and not args.dask:
        raise UsageError("--chunks splits the batches over a Dask cluster; it needs --dask")
    if args.polish and args.method == "gradient":
        raise UsageError("--polish runs gradient steps after pso; with --method gradient, raise --iterations")
    try:  # before the work: a bad --out must not cost a whole tuning run
        outputs.check_writable(args.out)
    except outputs.OutputError as exc:
        raise UsageError(str(exc)) from None

    canonical = canonical_command(args)
    # the command as typed when run as `fuzzyarm tune ...`, else (called through cli.main(argv)) the canonical one
    typed = sys.argv[1:]
    command = "fuzzyarm " + " ".join(shlex.quote(a) for a in typed) if typed[:1] == ["tune"] else canonical
    fixed = {} if args.rule_base is None else {"rule_base": args.rule_base}
    fixed.update({name: _fixed_value(value) for name, value in args.fix or []})
    targets = args.target or [(math.pi / 10, math.pi / 30), (math.pi / 2, math.pi / 4)]
    scenarios = args.scenario or ["certain", "uncertain", "disturbed"]
    try:
        problem = step_experiment.tuning_problem(
            targets,
            scenarios,
            args.seeds,
            controller=args.controller,
            fixed=fixed,
            duration=args.duration,
            effort_weight=args.effort_weight,
            saturation_weight=args.saturation_weight,
        )
        problem = dataclasses.replace(
            problem, cases=[dataclasses.replace(c, fraction=args.fraction) for c in problem.cases]
        )
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    if args.method == "gdo":
        print(
            "note: --method gdo is the paper's name ('gradient descent optimization') for what is a "
            "particle swarm (eqs. 19-23); running pso",
            file=sys.stderr,
        )
    client = executor = None
    chunks = args.chunks
    if args.dask:
        client = _dask_client(args.dask)
        executor = client.get_executor()
        if chunks is None:
            chunks = max(1, 2 * len(client.scheduler_info().get("workers", {})))
    per = problem.simulations_per_candidate
    t0 = time.perf_counter()
    unit = "iterations" if args.method == "gradient" else "generations"
    steps = args.iterations + (args.polish if args.method != "gradient" else 0)  # the polish reports too
    bar = Progress("tune", steps, unit, quiet=args.quiet)

    def progress(gen: int, best: float, evaluations: int) -> None:
        dt = time.perf_counter() - t0
        rate = evaluations * per / dt if dt > 0 else float("nan")
        bar.update(gen, f"best cost {best:.6g}, {evaluations * per} simulations, {rate:.0f} sim/s")

    try:
        res = tuning.tune(
            problem,
            method=args.method,
            # PSO options: tuning.tune refuses them with the gradient method
            seed=None if args.method == "gradient" else args.seed,
            swarm=None if args.method == "gradient" else args.swarm,
            iterations=args.iterations,
            polish=args.polish,
            include_defaults=not args.no_defaults,
            executor=executor,
            chunks=chunks,
            threads=args.threads,
            callback=progress,
        )
    finally:
        bar.close()  # before an "interrupted" line, which must start a line of its own
        if client is not None:
            client.close()
    budget = {
        "method": args.method,
        "seed": args.seed,
        "swarm": args.swarm,
        "iterations": args.iterations,
        "polish": args.polish,
        "simulations_per_candidate": per,
        "dask": args.dask,
    }
    with outputs.atomic_path(args.out) as tmp:  # an interrupted save never leaves a truncated gains file
        tuning.save_gains(tmp, problem, res, command, dict(budget, command_canonical=canonical))
    print(
        f"best cost {res.cost:.6g} after {res.simulations} simulations in {res.wall_time:.1f} s -> {args.out}"
    )
    return 0
