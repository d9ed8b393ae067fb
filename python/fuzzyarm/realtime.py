"""The 1 kHz loop on this machine, measured: ``fuzzyarm realtime`` (docs/DESIGN.md, "The realtime
loop").

Each configuration (SCHED_FIFO or SCHED_OTHER, idle or with a CPU hog) runs two programs one
after the other on the same machine: ``cyclictest`` (Debian's rt-tests), the floor any periodic
thread here can reach, and ``realtime_loop`` (examples/realtime_loop.cpp, shipped in the wheel),
FuzzyPDGravity at 1 kHz against the Pelican simulated in another process over UDP loopback.
The loop's wake-up latency is what cyclictest measures; compute is the update's time; the
round trip is from the plant sending state k to its receiving command k.

Python only starts programs and reads their output; the loop is C++.
"""

from __future__ import annotations

import contextlib
import dataclasses
import json
import os
import platform
import re
import shutil
import subprocess
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path

import numpy as np

__all__ = ["Configuration", "CONFIGURATIONS", "loop_program", "run_loop", "run_cyclictest", "measure"]


@dataclasses.dataclass(frozen=True)
class Configuration:
    """One measured setting.

    Parameters
    ----------
    policy : str
        ``"fifo"`` (SCHED_FIFO at priority 80, as ``cyclictest -p80``) or ``"other"``.
    load : bool
        A CPU hog (``stress-ng --cpu 1``) runs beside it.
    """

    policy: str
    load: bool

    @property
    def label(self) -> str:
        """``fifo-idle``, ``other-loaded``..."""
        return f"{self.policy}-{'loaded' if self.load else 'idle'}"


CONFIGURATIONS = tuple(Configuration(p, load) for load in (False, True) for p in ("fifo", "other"))
PRIORITY = 80


def loop_program() -> Path:
    """The ``realtime_loop`` program the wheel installs beside the package.

    Returns
    -------
    pathlib.Path
        Its path (it may not exist in a build without it; the caller checks).
    """
    from . import _core  # the program is installed beside the compiled module (an editable
    # install keeps the Python files in the source tree, the built files elsewhere)

    for folder in (Path(_core.__file__).resolve().parent, Path(__file__).resolve().parent):
        if (folder / "realtime_loop").exists():
            return folder / "realtime_loop"
    return Path(_core.__file__).resolve().parent / "realtime_loop"


def _summaries(stdout: str) -> dict[str, dict]:
    out = {}
    for line in stdout.splitlines():
        if line.startswith("{"):
            d = json.loads(line)
            out[d["role"]] = d
    return out


def run_loop(program: Path, seconds: float, policy: str, logs: Path | None = None) -> dict:
    """One run of the loop against its plant process.

    Parameters
    ----------
    program : pathlib.Path
        ``realtime_loop``.
    seconds : float
        The run's duration.
    policy : str
        ``"fifo"`` or ``"other"``, for both processes.
    logs : pathlib.Path or None
        A folder for the per-period CSV logs of both sides (``control.csv``, ``plant.csv``).

    Returns
    -------
    dict
        ``{"control": {...}, "plant": {...}, "returncode": int, "stderr": str}``; the two
        summaries are the JSON lines the program prints (counters and statistics in us).
    """
    priority = str(PRIORITY if policy == "fifo" else 0)
    cmd = [
        str(program),
        "run",
        "--seconds",
        f"{seconds:g}",
        "--priority",
        priority,
        "--plant-priority",
        priority,
    ]
    if logs is not None:
        cmd += ["--log", str(logs / "control.csv"), "--plant-log", str(logs / "plant.csv")]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=seconds + 60)
    out: dict = dict(_summaries(proc.stdout))
    out["returncode"], out["stderr"] = proc.returncode, proc.stderr
    return out


def run_cyclictest(seconds: float, policy: str) -> dict:
    """``cyclictest -m -t1 -i1000 -h2000 -q`` for ``seconds``, at ``-p80`` or ``--policy=other``.

    Parameters
    ----------
    seconds : float
        Its duration (``-D``).
    policy : str
        ``"fifo"`` or ``"other"``.

    Returns
    -------
    dict
        ``min, mean, max`` and ``p99, p999`` (from its histogram, 1 us bins up to 2 ms) in us,
        ``overflows`` (wake-ups later than 2 ms), ``histogram`` (counts per us), ``command``.
    """
    exe = shutil.which("cyclictest")
    if exe is None:
        raise FileNotFoundError("cyclictest is not installed (Debian: apt-get install rt-tests)")
    cmd = [exe, "-m", "-t1", "-i1000", "-h2000", "-q", f"-D{max(1, round(seconds))}"]
    cmd += [f"-p{PRIORITY}"] if policy == "fifo" else ["--policy=other"]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=seconds + 60)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({proc.returncode}): {proc.stderr.strip()}")
    return parse_cyclictest(proc.stdout) | {"command": " ".join(["cyclictest", *cmd[1:]])}


def parse_cyclictest(text: str) -> dict:
    """The histogram and summary lines of ``cyclictest -h N -q``.

    Parameters
    ----------
    text : str
        Its standard output.

    Returns
    -------
    dict
        As :func:`run_cyclictest`.
    """
    counts = {}
    for line in text.splitlines():
        m = re.match(r"^(\d+)\s+(\d+)\s*$", line)
        if m:
            counts[int(m.group(1))] = int(m.group(2))

    def field(name: str) -> float:
        m = re.search(rf"^# {name}:\s+(\d+)", text, re.MULTILINE)
        if not m:
            raise ValueError(f"cyclictest printed no '# {name}' line")
        return float(m.group(1))

    hist = np.zeros(max(counts, default=0) + 1, dtype=np.int64)
    for us, n in counts.items():
        hist[us] = n
    overflows = int(field("Histogram Overflows"))
    total = int(hist.sum()) + overflows
    cumulative = np.cumsum(hist)

    def percentile(p: float) -> float:
        i = int(np.searchsorted(cumulative, p * total))
        return float(i) if i < len(hist) else float("inf")  # inf: among the overflows

    return {
        "min": field("Min Latencies"),
        "mean": field("Avg Latencies"),
        "max": field("Max Latencies"),
        "p99": percentile(0.99),
        "p999": percentile(0.999),
        "count": total,
        "overflows": overflows,
        "histogram": hist.tolist(),
    }


@contextlib.contextmanager
def _hog(load: bool) -> Iterator[None]:
    """``stress-ng --cpu 1`` (one CPU hog) while the block runs, when ``load``."""
    if not load:
        yield
        return
    exe = shutil.which("stress-ng")
    if exe is None:
        raise FileNotFoundError("stress-ng is not installed (Debian: apt-get install stress-ng)")
    hog = subprocess.Popen(
        [exe, "--cpu", "1", "--quiet"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
    )
    try:
        yield
    finally:
        hog.terminate()
        hog.wait(timeout=10)


def measure(
    seconds: float,
    out: Path,
    program: Path | None = None,
    configurations: Sequence[Configuration] = CONFIGURATIONS,
    progress: Callable[[str], None] = lambda message: None,
) -> dict:
    """Runs cyclictest and the loop in each configuration, writes the logs under ``out``.

    Parameters
    ----------
    seconds : float
        Duration of each of the two runs of each configuration.
    out : pathlib.Path
        The output folder (``<label>/control.csv`` and ``plant.csv`` are written there).
    program : pathlib.Path or None
        ``realtime_loop``; default :func:`loop_program`.
    configurations : tuple of Configuration
        What to run. Default: all four.
    progress : callable
        Called with a line of text before each run.

    Returns
    -------
    dict
        ``{"kernel": ..., "realtime_kernel": bool, "runs": {label: {"cyclictest": ..., "loop":
        ...}}}``.
    """
    program = loop_program() if program is None else program
    if not program.exists():
        raise FileNotFoundError(f"{program}: no realtime_loop program (build examples/ or install the wheel)")
    result: dict = {
        "kernel": platform.release(),
        "realtime_kernel": Path("/sys/kernel/realtime").exists(),
        "cpus": len(os.sched_getaffinity(0)),
        "seconds": seconds,
        "runs": {},
    }
    for config in configurations:
        logs = out / config.label
        logs.mkdir(parents=True, exist_ok=True)
        progress(f"{config.label}: cyclictest for {seconds:g} s")
        with _hog(config.load):  # a fresh hog for each program, only while it runs
            floor = run_cyclictest(seconds, config.policy)
        progress(f"{config.label}: the loop for {seconds:g} s")
        with _hog(config.load):
            loop = run_loop(program, seconds, config.policy, logs)
            # The 1-minute load average at the loop's end: what else the machine was running
            # (the hog counts 1), so a reader can tell a quiet run from a shared one.
            load_average = os.getloadavg()[0]
        result["runs"][config.label] = {"cyclictest": floor, "loop": loop, "load_average": load_average}
    return result


def _row(name: str, s: dict | None) -> str:
    if not s:
        return f"| {name} | - | - | - | - | - |"
    return (
        f"| {name} | {s['min']:.0f} | {s['mean']:.1f} | {s['p99']:.0f} | {s['p999']:.0f} | {s['max']:.0f} |"
    )


def _triple(s: dict | None, keys: tuple[str, ...] = ("p99", "p999", "max")) -> str:
    return " / ".join(f"{s[k]:.0f}" for k in keys) if s else "-"


def summary(result: dict) -> str:
    """The report in one table (docs/realtime.md quotes it): per configuration, the wake-up latency of
    cyclictest and of the loop (p99 / p99.9 / max), the update's compute time, the round trip,
    the periods held and the machine's load average.

    Parameters
    ----------
    result : dict
        From :func:`measure`.

    Returns
    -------
    str
        Markdown: a sentence saying what was measured where, then the table.
    """
    rt = "a PREEMPT_RT kernel" if result["realtime_kernel"] else "a kernel without PREEMPT_RT"
    lines = [
        f"{result['seconds']:g} s a configuration on {result['cpus']} CPUs, {rt} ({result['kernel']}); "
        "microseconds, p99 / p99.9 / max (inf: beyond cyclictest's 2 ms histogram); held: periods "
        "whose command missed the plant's deadline; load: the 1-minute load average at the loop's end.",
        "",
        "| configuration | cyclictest wake-up | loop wake-up | update() mean / max | round trip p99 / max | held | load |",
        "|---|---|---|---|---|---|---|",
    ]
    for label, run in result["runs"].items():
        c, p = run["loop"].get("control", {}), run["loop"].get("plant", {})
        compute = c.get("compute_us")
        load = run.get("load_average")
        lines.append(
            f"| {label} | {_triple(run['cyclictest'])} | {_triple(c.get('latency_us'))} | "
            + (f"{compute['mean']:.1f} / {compute['max']:.0f}" if compute else "-")
            + f" | {_triple(p.get('round_trip_us'), ('p99', 'max'))} | {p.get('held', 0)} of {p.get('states', 0)} | "
            + ("-" if load is None else f"{load:.1f}")
            + " |"
        )
    return "\n".join(lines) + "\n"


def markdown(result: dict) -> str:
    """The report's text: per configuration, cyclictest beside the loop's latency, compute and
    round trip, and the loop's counters.

    Parameters
    ----------
    result : dict
        From :func:`measure`.

    Returns
    -------
    str
        Markdown.
    """
    rt = (
        "a PREEMPT_RT kernel"
        if result["realtime_kernel"]
        else "not a PREEMPT_RT kernel (no /sys/kernel/realtime)"
    )
    lines = [
        "# The 1 kHz loop on this machine",
        "",
        f"Kernel {result['kernel']}, {rt}, {result['cpus']} CPUs; each run {result['seconds']:g} s. "
        'Times in microseconds. docs/DESIGN.md, "The realtime loop", says how to read this.',
        "",
        "## Summary",
        "",
        summary(result).rstrip("\n"),
    ]
    for label, run in result["runs"].items():
        c, p = run["loop"].get("control", {}), run["loop"].get("plant", {})
        lines += [
            "",
            f"## {label}",
            "",
            "| | min | mean | p99 | p99.9 | max |",
            "|---|---|---|---|---|---|",
            _row(f"cyclictest wake-up ({run['cyclictest']['overflows']} later than 2 ms)", run["cyclictest"]),
            _row("loop wake-up (controller)", c.get("latency_us")),
            _row("loop wake-up (plant)", p.get("latency_us")),
            _row("update() compute", c.get("compute_us")),
            _row("state delay (plant send to controller receive)", c.get("state_delay_us")),
            _row("round trip (plant: state k out, command k in)", p.get("round_trip_us")),
            "",
            f"Controller: {c.get('policy', '?')} {c.get('fallback', '')}; {c.get('received', 0)} states applied, "
            f"{c.get('missing', 0)} missing ({c.get('late', 0)} late), {c.get('bad_total', 0)} bad, "
            f"{c.get('overruns', 0)} overruns, {c.get('allocations_in_loop', '?')} allocations in the loop. "
            f"Plant: {p.get('applied', 0)} commands applied, {p.get('held', 0)} periods held, "
            f"{p.get('late_commands', 0)} commands late. Exit code {run['loop']['returncode']}.",
        ]
    return "\n".join(lines) + "\n"


def figure(result: dict, path: Path) -> None:
    """Histograms of the wake-up latency: cyclictest and the loop, one panel a configuration.

    Parameters
    ----------
    result : dict
        From :func:`measure`.
    path : pathlib.Path
        The PNG to write.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    runs = result["runs"]
    fig, axes = plt.subplots(len(runs), 1, figsize=(8, 2.6 * len(runs)), squeeze=False)
    for ax, (label, run) in zip(axes[:, 0], runs.items()):
        hist = np.asarray(run["cyclictest"]["histogram"], dtype=float)
        if hist.size:
            ax.step(np.arange(hist.size), np.maximum(hist, 0.5), where="post", label="cyclictest")
        csv = path.parent / label / "control.csv"
        if csv.exists():
            data = np.genfromtxt(csv, delimiter=",", names=True)
            lat = np.atleast_1d(data["latency_ns"]) / 1e3
            edges = np.arange(0, max(2000.0, float(lat.max()) + 1) + 1)
            counts, _ = np.histogram(lat, bins=edges)
            ax.step(edges[:-1], np.maximum(counts, 0.5), where="post", label="loop (controller)")
        ax.set_yscale("log")
        ax.set_xscale("symlog", linthresh=100)
        ax.set_ylim(bottom=0.8)
        ax.set_xlim(left=0)
        ax.set_title(label)
        ax.set_ylabel("wake-ups")
        ax.legend(loc="upper right")
    axes[-1, 0].set_xlabel("wake-up latency [us]")
    fig.tight_layout()
    fig.savefig(path, dpi=110, format="png")
    plt.close(fig)


def main_text(result: dict) -> str:
    """One line a configuration for the terminal.

    Parameters
    ----------
    result : dict
        From :func:`measure`.

    Returns
    -------
    str
        The lines.
    """
    out = []
    for label, run in result["runs"].items():
        ct, c = run["cyclictest"], run["loop"].get("control", {}).get("latency_us") or {}
        out.append(
            f"{label}: cyclictest max {ct['max']:.0f} us (p99.9 {ct['p999']:.0f}), "
            f"loop max {c.get('max', float('nan')):.0f} us (p99.9 {c.get('p999', float('nan')):.0f})"
        )
    return "\n".join(out)
