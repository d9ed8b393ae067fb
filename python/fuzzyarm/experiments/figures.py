"""Figures of ``fuzzyarm reproduce`` (matplotlib, Agg backend, PNG).

Every controller keeps its own colour and line style, so a line lying under another stays
visible (the proposed controller is drawn thick and solid, the baselines dashed or dotted).
Each PNG is written to a temporary name and renamed when complete.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

STYLE = {  # label -> (color, linestyle, linewidth, zorder)
    "Fuzzy MPD+G (7)": ("tab:blue", "-", 2.4, 6),
    "Fuzzy MPD+G (49)": ("tab:cyan", (0, (5, 2)), 1.6, 5),
    "PD+G": ("tab:red", (0, (3, 1.5)), 1.6, 4),
    "CTC": ("tab:green", (0, (1, 1)), 1.8, 4),
    "MPD+G": ("tab:orange", (0, (6, 2, 1, 2)), 1.4, 3),
    "PID": ("tab:gray", (0, (4, 1, 1, 1, 1, 1)), 1.4, 3),
    "Fuzzy MPD+G (7), untuned defaults": ("tab:purple", (0, (2, 2)), 1.2, 2),
}


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _style(label: str) -> dict:
    color, ls, lw, z = STYLE.get(label, ("k", "-", 1.0, 1))
    return {"color": color, "linestyle": ls, "lw": lw, "zorder": z}


def save(fig, path: Path) -> Path:
    """Writes the figure to ``path`` through a temporary name in the same folder
    (:func:`fuzzyarm.outputs.atomic_path`)."""
    from .. import outputs

    with outputs.atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    return path


def _panel(ax, by_case: Mapping, key: tuple, joint: int, what: str = "q") -> None:
    ref_drawn = False
    for case, result in by_case.items():
        if (case.step, case.plant, case.disturbance) != key:
            continue
        t = np.asarray(result.t)
        if what == "q":
            if not ref_drawn:
                ax.plot(t, np.asarray(result.q_ref)[:, joint], "k", lw=0.8, label="reference", zorder=10)
                ref_drawn = True
            y = np.asarray(result.q)[:, joint]
        else:
            y = np.asarray(result.torque)[:, joint]
        ax.plot(t, y, label=case.controller, **_style(case.controller))
    ax.grid(True, alpha=0.3)


def _figure(out: Path, name: str, by_case: Mapping, columns: list, what: str, suptitle: str) -> Path:
    plt = _plt()
    fig, axes = plt.subplots(2, len(columns), figsize=(5.5 * len(columns), 6.8), sharex=True, squeeze=False)
    for c, (title, key) in enumerate(columns):
        for j in range(2):
            ax = axes[j][c]
            _panel(ax, by_case, key, j, what)
            ax.set_title(f"{title}: joint {j + 1}", fontsize=10)
            ax.set_ylabel("q [rad]" if what == "q" else "torque [N m]")
            if j == 1:
                ax.set_xlabel("t [s]")
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(4, len(labels)), fontsize=9, frameon=False)
    fig.suptitle(suptitle)
    fig.tight_layout(rect=(0, 0.09, 1, 0.97))
    path = save(fig, out / name)
    plt.close(fig)
    return path


def pareto_figure(out: Path, points: Mapping[str, list], proposed: str) -> Path:
    """ITAE per unit step against effort, one curve per controller (a point per effort weight)."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7.5, 5.2))
    for label, pts in points.items():
        x = [p[1] for p in pts]
        y = [p[2] for p in pts]
        st = _style(label)
        ax.plot(x, y, marker="o", ms=4, label=label, **st)
        ax.annotate(
            f"w={pts[0][0]:g}",
            (x[0], y[0]),
            fontsize=7,
            color=st["color"],
            xytext=(3, 3),
            textcoords="offset points",
        )
    ax.set_xlabel("effort: sum over joints of RMS torque / torque limit")
    ax.set_ylabel("ITAE per unit step (mean over held-out cases)")
    ax.set_yscale("log")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(
        f"Every controller tuned under effort weights {', '.join(f'{p[0]:g}' for p in next(iter(points.values())))}"
    )
    fig.tight_layout()
    path = save(fig, out / "pareto.png")
    plt.close(fig)
    return path


def fuzzy_term_figure(out: Path, by_case: Mapping, proposed: str) -> Path | None:
    """tau_fuzzy of the proposed controller against the plant's true B + C (eq. 29), large step."""
    found = [
        (c, r)
        for c, r in by_case.items()
        if c.controller == proposed
        and c.step == "large"
        and c.plant == "certain"
        and c.disturbance == "none"
        and hasattr(r, "fuzzy_torque")
    ]
    if not found:
        return None
    _, r = found[0]
    plt = _plt()
    fig, axes = plt.subplots(2, 1, figsize=(7.5, 5.5), sharex=True)
    t = np.asarray(r.t)
    for j, ax in enumerate(axes):
        ax.plot(t, np.asarray(r.fuzzy_torque)[:, j], color="tab:blue", lw=1.8, label="tau_fuzzy (eq. 26)")
        ax.plot(
            t,
            np.asarray(r.coriolis_centrifugal)[:, j],
            color="tab:red",
            lw=1.4,
            linestyle="--",
            label="true B + C of the plant",
        )
        ax.set_ylabel(f"joint {j + 1} [N m]")
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    axes[1].set_xlabel("t [s]")
    axes[1].set_xlim(0, 1.0)
    fig.suptitle("Eq. 29 says tau_fuzzy = B + C: large step, certain plant, tuned proposed controller")
    fig.tight_layout()
    path = save(fig, out / "fuzzy_term.png")
    plt.close(fig)
    return path


def fuzzy_surface_figure(out: Path, by_case: Mapping, proposed: str, controller) -> Path | None:
    """The fuzzy torque of the tuned proposed controller over (e, de_f), both joints, with the
    trajectories of its undisturbed steps on the certain plant drawn on it."""
    runs = {
        f"step {c.step}": r
        for c, r in by_case.items()
        if c.controller == proposed and c.plant == "certain" and c.disturbance == "none"
    }
    if not runs:
        return None
    from ..fuzzy import plots as fuzzyplot

    fig = fuzzyplot.controller_surface(
        controller, joint=(0, 1), result=dict(sorted(runs.items())), points=201
    )
    return save(fig, out / "fuzzy_surface.png")


def reproduce_figures(
    out: Path,
    by_case: Mapping[Any, Any],
    steps: Mapping[str, tuple],
    proposed: str,
    pareto: Mapping[str, list] | None = None,
    proposed_controller: Any = None,
) -> list:
    """fig2_tracking.png, fig3_disturbance.png, torques.png, uncertain.png, pareto.png,
    fuzzy_term.png and (given the proposed controller) fuzzy_surface.png."""
    files = [
        _figure(
            out,
            "fig2_tracking.png",
            by_case,
            [(f"step {s}", (s, "certain", "none")) for s in steps],
            "q",
            "Figure 2: every controller tuned alike (certain plant, no disturbance)",
        ),
        _figure(
            out,
            "fig3_disturbance.png",
            by_case,
            [
                ("40 % torque disturbance (ours)", ("small", "certain", "torque")),
                ("40 % reference disturbance (paper)", ("small", "certain", "reference")),
            ],
            "q",
            "Figure 3: 40 % band-limited white noise, one draw (seed 1000), tuned controllers",
        ),
        _figure(
            out,
            "torques.png",
            by_case,
            [
                ("no disturbance", ("small", "certain", "none")),
                ("40 % torque disturbance", ("small", "certain", "torque")),
            ],
            "torque",
            "Control torques, small step, certain plant",
        ),
        _figure(
            out,
            "uncertain.png",
            by_case,
            [(f"step {s}, uncertain", (s, "uncertain", "none")) for s in steps],
            "q",
            "Uncertain plant (+2 kg payload, +20 % friction), no disturbance",
        ),
    ]
    if pareto:
        files.append(pareto_figure(out, pareto, proposed))
    fz = fuzzy_term_figure(out, by_case, proposed)
    if fz is not None:
        files.append(fz)
    if proposed_controller is not None:
        surface = fuzzy_surface_figure(out, by_case, proposed, proposed_controller)
        if surface is not None:
            files.append(surface)
    return files
