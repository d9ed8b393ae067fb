"""An arm written as URDF (:func:`to_urdf`), for Pinocchio, yourdfpy and the ROS tools."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import numpy as np

from .. import _checks
from .arms import (
    Arm,
    JointType,
)

REVOLUTE_RANGE = 2 * math.pi  # [rad]: +- the position limits written for a revolute joint
PRISMATIC_RANGE = 10.0  # [m]: +- those of a prismatic joint (the model carries no position limits)
VELOCITY_LIMIT = 1e3  # [rad/s or m/s]: the velocity limit written (URDF requires one; unused here)


# The six entries of a symmetric 3 x 3 inertia, as URDF names them: (axis, axis, row, column).
_INERTIA_ENTRIES = (
    ("x", "x", 0, 0),
    ("x", "y", 0, 1),
    ("x", "z", 0, 2),
    ("y", "y", 1, 1),
    ("y", "z", 1, 2),
    ("z", "z", 2, 2),
)


def _rpy(rot: np.ndarray) -> tuple[float, float, float]:
    """URDF's roll, pitch, yaw of a rotation matrix: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    pitch = math.atan2(-rot[2, 0], math.hypot(rot[0, 0], rot[1, 0]))
    if math.hypot(rot[0, 0], rot[1, 0]) > 1e-12:
        return math.atan2(rot[2, 1], rot[2, 2]), pitch, math.atan2(rot[1, 0], rot[0, 0])
    return math.atan2(-rot[1, 2], rot[1, 1]), pitch, 0.0  # gimbal lock: the yaw folds into the roll


def _numbers(values) -> str:
    return " ".join(repr(float(v) + 0.0) for v in values)  # repr reads back exactly; + 0.0: no "-0.0"


def _origin(parent: ET.Element, rot: np.ndarray, pos: np.ndarray) -> None:
    ET.SubElement(parent, "origin", xyz=_numbers(pos), rpy=_numbers(_rpy(rot)))


def to_urdf(arm: Arm, name: str = "fuzzyarm_arm") -> str:
    """The arm as URDF text: a check against Pinocchio is then three lines.

    ::

        model = pinocchio.buildModelFromXML(models.to_urdf(arm))
        model.gravity.linear = arm.gravity_vector  # URDF has no gravity
        data = model.createData()

    The chain is ``base_link``, then ``joint<i>`` / ``link<i>`` for each joint, then a fixed
    ``tool_joint`` to a massless ``tool`` link (``end_effector_pose``). It is the chain the
    dynamics run on (``joint_placements``, ``joint_types``, ``joint_inertias``, ``tool_pose``):
    joint ``i``'s origin is its placement on link ``i - 1`` and it turns (or slides) about its
    own z axis; for a DH arm that placement is the fixed part of row ``i - 1``, Rz(theta_offset)
    Tz(d) Tx(a) Rx(alpha). Link ``i``'s inertial origin is its centre of mass, in joint ``i``'s
    axes. Written beside the dynamics, since URDF requires them: effort limits are the
    torque limits; the model has no position or velocity limits, so +- :data:`REVOLUTE_RANGE`
    (+- :data:`PRISMATIC_RANGE` for a prismatic joint) and :data:`VELOCITY_LIMIT` are written;
    viscous friction is URDF's ``damping`` and Coulomb friction its ``friction`` (the smoothing
    ``velocity_scale`` has no URDF field and is left out). Numbers are written with ``repr``, so
    they read back exactly.

    Parameters
    ----------
    arm : fuzzyarm.models.Arm
        Any arm: closed form, DH chain or joint chain (:func:`from_urdf`).
    name : str, optional
        The robot's name (XML-escaped). Default: ``"fuzzyarm_arm"``.

    Returns
    -------
    str
        The URDF document.

    Raises
    ------
    TypeError
        ``arm`` is not a fuzzyarm arm, or ``name`` is not a string.
    """
    _checks.dof_of(arm)
    if not isinstance(name, str):
        raise TypeError(f"name must be a string, got {name!r}")
    robot = ET.Element("robot", name=name)
    ET.SubElement(robot, "link", name="base_link")
    parent = "base_link"
    frictions = arm.joint_friction
    limits = np.asarray(arm.torque_limits, dtype=float)
    placements = np.asarray(arm.joint_placements, dtype=float)
    for i, (kind, link) in enumerate(zip(arm.joint_types, arm.joint_inertias), start=1):
        revolute = kind == JointType.Revolute
        joint = ET.SubElement(robot, "joint", name=f"joint{i}", type="revolute" if revolute else "prismatic")
        ET.SubElement(joint, "parent", link=parent)
        ET.SubElement(joint, "child", link=f"link{i}")
        _origin(joint, placements[i - 1, :3, :3], placements[i - 1, :3, 3])
        ET.SubElement(joint, "axis", xyz="0 0 1")
        span = REVOLUTE_RANGE if revolute else PRISMATIC_RANGE
        ET.SubElement(
            joint,
            "limit",
            effort=repr(float(limits[i - 1])),
            velocity=repr(VELOCITY_LIMIT),
            lower=repr(-span),
            upper=repr(span),
        )
        f = frictions[i - 1]
        if f.viscous or f.coulomb:
            ET.SubElement(joint, "dynamics", damping=repr(float(f.viscous)), friction=repr(float(f.coulomb)))
        body = ET.SubElement(robot, "link", name=f"link{i}")
        inertia = np.asarray(link.inertia, dtype=float)
        if link.mass > 0 or np.any(inertia):  # a massless link may still have rotational inertia (PUMA 560)
            inertial = ET.SubElement(body, "inertial")
            _origin(inertial, np.eye(3), np.asarray(link.com, dtype=float))
            ET.SubElement(inertial, "mass", value=repr(float(link.mass)))
            entries = {f"i{a}{b}": repr(float(inertia[r, c])) for a, b, r, c in _INERTIA_ENTRIES}
            ET.SubElement(inertial, "inertia", entries)
        parent = f"link{i}"
    tool = ET.SubElement(robot, "joint", name="tool_joint", type="fixed")
    ET.SubElement(tool, "parent", link=parent)
    ET.SubElement(tool, "child", link="tool")
    tool_pose = np.asarray(arm.tool_pose, dtype=float)
    _origin(tool, tool_pose[:3, :3], tool_pose[:3, 3])
    ET.SubElement(robot, "link", name="tool")
    ET.indent(robot)
    return '<?xml version="1.0"?>\n' + ET.tostring(robot, encoding="unicode") + "\n"
