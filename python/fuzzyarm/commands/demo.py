"""``fuzzyarm demo``: the Pelican's M, N, G at a fixed state (a first check of an install)."""

from __future__ import annotations

import argparse

# The demo state: shoulder 0.5 rad and elbow 1.0 rad from hanging straight down, moving at
# (1.0, -0.5) rad/s.
DEMO_Q = (0.5, 1.0)
DEMO_QD = (1.0, -0.5)


def run(args: argparse.Namespace) -> int:
    """Print the Pelican arm's inertia matrix M(q), nonlinear term N(q, qd) (eq. 1) and gravity
    torque G(q) (eq. 2) at q = (0.5, 1.0) rad, qd = (1.0, -0.5) rad/s (closed form, Kelly et al. 2005)."""
    import numpy as np

    from .. import models

    arm = models.pelican()
    q, qd = np.array(DEMO_Q), np.array(DEMO_QD)
    with np.printoptions(precision=6, suppress=True):
        print("Pelican two-link arm (Kelly, Santibanez, Loria 2005), closed form of eq. 2")
        print(f"q  = {q} rad (0 = hanging down), qd = {qd} rad/s")
        print(f"M(q) [kg m^2] =\n{arm.mass_matrix(q)}")
        print(f"N(q, qd) [N m] = {arm.nonlinear_effects(q, qd)}")
        print(f"G(q) [N m] = {arm.gravity(q)}")
    return 0


def register(commands) -> None:
    p = commands.add_parser(
        "demo", help="print the Pelican's M, N, G at a fixed state", description=run.__doc__
    )
    p.set_defaults(handler=run)
