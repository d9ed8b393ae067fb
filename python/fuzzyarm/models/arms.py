"""The arm types of the compiled core, and :data:`Arm`, any of them."""

from __future__ import annotations

from typing import Union

from .._core import (
    Arm2,
    Arm6,
    Arm7,
    ArmAny,
    DHParameters,
    JointFriction,
    JointType,
    LinkInertia,
    TwoLinkParameters,
)

Arm = Union[Arm2, Arm6, Arm7, ArmAny]


__all__ = [
    "Arm",
    "Arm2",
    "Arm6",
    "Arm7",
    "ArmAny",
    "DHParameters",
    "JointFriction",
    "JointType",
    "LinkInertia",
    "TwoLinkParameters",
]
