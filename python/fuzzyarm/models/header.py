"""An arm written as a C++ header of constants (:func:`to_header`), for firmware without a parser."""

from __future__ import annotations

from .. import _checks
from .arms import (
    Arm,
)

# --------------------------------------------------------------------------- C++ header out


def to_header(arm: Arm, name: str) -> str:
    """A C++ header that rebuilds the arm, for a build with no URDF parser (firmware, benchmarks).

    The header defines ``fuzzyarm_generated::<name>::kDof`` and
    ``template <class S = double> fuzzyarm::Result<fuzzyarm::Arm<N, S>> make() noexcept``, which
    calls ``Arm::from_joints`` with the chain the dynamics run on (``joint_placements``,
    ``joint_types``, ``joint_inertias``, ``tool_pose``), the torque limits, gravity and friction.
    Numbers have 17 significant digits: ``make<double>()`` is this arm exactly (the same M, N and
    G bit for bit); ``make<float>()`` rounds each number once. A closed-form arm is written as
    its equivalent chain. The header needs only ``fuzzyarm/model/arm.hpp``.

    Parameters
    ----------
    arm : fuzzyarm.models.Arm
        Any arm.
    name : str
        The namespace, a C++ identifier (e.g. ``"ur5"``).

    Returns
    -------
    str
        The header's text.

    Raises
    ------
    ValueError
        ``name`` is not a C++ identifier.
    TypeError
        ``arm`` is not a fuzzyarm arm, or ``name`` is not a string.
    """
    _checks.dof_of(arm)
    if not isinstance(name, str):
        raise TypeError(f"name must be a string, got {name!r}")
    return str(arm.header_source(name))


# --------------------------------------------------------------------------- URDF in
