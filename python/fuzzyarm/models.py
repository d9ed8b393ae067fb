"""Arm models: the paper's robot (the Pelican two-link arm), a PUMA 560, and any serial chain of
a URDF file (:func:`from_urdf`).

Every arm has 1 to 12 joints (``fuzzyarm._core.MAX_JOINTS``): an ``Arm2``, ``Arm6`` or ``Arm7``
for the counts compiled as fixed sizes (``fuzzyarm._core.BOUND_DOFS``, the fast paths), an
``ArmAny`` (the same code with a run-time joint count, ``dof`` on the instance) for every other
count. Each is immutable, with numpy in and out (vectors of shape ``(N,)``, or stacks ``(k, N)``
of states for the dynamics and kinematics):

* ``mass_matrix(q)`` -> ``(N, N)``, ``M(q)`` of eq. 1
* ``coriolis_centrifugal(q, qd)`` -> ``B(q)[qd qd] + C(q)[qd^2]`` of eq. 2
  (``coriolis_matrix(q)`` and ``centrifugal_matrix(q)`` give ``B`` and ``C`` themselves)
* ``gravity(q)`` -> ``G(q)`` of eq. 2; ``friction(qd)``
* ``nonlinear_effects(q, qd)`` -> ``N(q, qd)`` of eq. 1 (Coriolis + centrifugal + gravity + friction)
* ``inverse_dynamics(q, qd, qdd)`` (eq. 1), ``forward_dynamics(q, qd, tau)`` (eq. 3)
* ``end_effector_pose(q)`` -> ``(4, 4)`` (eq. 10), ``link_poses(q)`` -> ``(N, 4, 4)``,
  ``jacobian(q)`` -> ``(6, N)`` geometric, base frame, linear rows first
* ``rk4_step(q, qd, tau, dt)`` -> ``(q, qd)`` one fixed RK4 step under constant torque
* ``with_tip_payload(mass)``, ``with_scaled_inertia(scale)``, ``with_friction(list)``

:func:`to_urdf` writes an arm as URDF (Pinocchio, yourdfpy and ROS tools read it). To rebuild an
arm in another tool by hand, read the chain the dynamics run on: ``joint_placements`` (joint
``i``'s frame in joint ``i - 1``'s at ``q = 0``; every joint turns about or slides along its
local z), ``joint_types``, ``joint_inertias`` (each link in its joint's frame) and
``tool_pose``; with ``gravity_vector``, ``torque_limits``, ``joint_friction``. Arms built from
DH rows also keep ``dh_rows`` (standard DH, eqs. 5-10; joint ``i`` moves about ``z_{i-1}``) and
``links`` (each in its DH frame); the closed form keeps ``two_link_parameters``.

Bad input raises ``ValueError`` (a bad value or shape) or ``TypeError`` (not a number, not a
sequence) naming the field and its value.
"""

from __future__ import annotations

import dataclasses
import io
import logging
import math
import os
import re
import xml.etree.ElementTree as ET
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, Union

import numpy as np

from . import _checks, _core
from ._core import (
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
    "pelican",
    "pelican_chain",
    "two_link",
    "puma560",
    "serial_chain",
    "to_urdf",
    "to_header",
    "from_urdf",
    "read_urdf",
    "UrdfChain",
    "ur5",
    "panda",
    "ROBOT_URDFS",
    "ROBOT_TIPS",
    "REVOLUTE_RANGE",
    "PRISMATIC_RANGE",
    "VELOCITY_LIMIT",
]


def pelican() -> Arm2:
    """The Pelican two-link arm in closed form (eq. 2 written out).

    Parameters from Kelly, Santibanez, Loria, *Control of Robot Manipulators in Joint Space*,
    Springer 2005, Table 5.1: l1 = l2 = 0.26 m, lc1 = 0.0983 m, lc2 = 0.0229 m,
    m1 = 6.5225 kg, m2 = 2.0458 kg, I1 = 0.1213 kg m^2, I2 = 0.01616 kg m^2, g = 9.81 m/s^2,
    torque limits (150, 15) N m. q = 0 hangs straight down; gravity acts along base +x.
    No friction, no motor inertia.

    Returns
    -------
    fuzzyarm.models.Arm2
        The arm (closed form: ``is_closed_form`` is true).
    """
    return _core.pelican()


def pelican_chain() -> Arm2:
    """The same Pelican through the general DH / Newton-Euler / composite-rigid-body path.

    DH rows (eqs. 5-10): a_i = l_i, alpha_i = d_i = 0; each link a slender rod with centre of
    mass (lc_i - l_i, 0, 0) and inertia diag(0, I_i, I_i) in its DH frame.

    Returns
    -------
    fuzzyarm.models.Arm2
        The arm (a serial chain, with the dynamics of :func:`pelican`).
    """
    return _core.pelican_chain()


def two_link(
    m1: float,
    m2: float,
    l1: float,
    l2: float,
    lc1: float,
    lc2: float,
    I1: float,
    I2: float,
    g: float = 9.81,
    torque_limits: Sequence[float] = (150.0, 15.0),
    friction: Sequence[JointFriction] | None = None,
) -> Arm2:
    """A closed-form planar two-link arm in the convention of Kelly et al. (2005), eq. 2.

    Parameters
    ----------
    m1, m2 : float
        The links' masses [kg].
    l1, l2 : float
        The links' lengths [m].
    lc1, lc2 : float
        From joint i to the centre of mass of link i [m].
    I1, I2 : float
        The links' moments of inertia about their centre of mass [kg m^2].
    g : float, optional
        Gravitational acceleration along base +x [m/s^2]. Default: ``9.81``.
    torque_limits : list of float, optional
        The joints' torque limits [N m], shape ``(2,)``. Default: ``(150.0, 15.0)``.
    friction : list of fuzzyarm.models.JointFriction or None, optional
        Two ``JointFriction`` (or mappings with keys ``viscous``, ``coulomb``,
        ``velocity_scale``), one per joint. Default: ``None``, no friction.

    Returns
    -------
    fuzzyarm.models.Arm2
        The arm.

    Raises
    ------
    ValueError
        A bad value (e.g. a negative mass) or shape, naming the field.
    TypeError
        A value that is not a number, or ``friction`` that is not a list.
    """
    n = _checks.number
    params = TwoLinkParameters(
        n(m1, "m1"),
        n(m2, "m2"),
        n(l1, "l1"),
        n(l2, "l2"),
        n(lc1, "lc1"),
        n(lc2, "lc2"),
        n(I1, "I1"),
        n(I2, "I2"),
        n(g, "g"),
        _checks.floats(torque_limits, "torque_limits"),
        None if friction is None else _friction_list(friction, 2),
    )
    return Arm2.two_link(params)


def puma560() -> Arm6:
    """Unimation PUMA 560, standard DH, with the inertial parameters tabulated in P. Corke's
    Robotics Toolbox for MATLAB, ``models/mdl_puma560.m`` (Corke and Armstrong-Helouvry, ICRA
    1994, after Armstrong, Khatib and Burdick, ICRA 1986), d1 = 0. Motor inertia, gearing and
    friction are zero here. Torque limits (97.6, 186.4, 89.4, 24.2, 20.1, 21.3) N m: the
    maximum joint torques of Armstrong, Khatib and Burdick (1986), Table 7. Gravity
    (0, 0, -9.81) m/s^2.

    Returns
    -------
    fuzzyarm.models.Arm6
        The arm.
    """
    return _core.puma560()


def _joint_type(value: Any, where: str) -> JointType:
    if isinstance(value, JointType):
        return value
    if isinstance(value, str) and value.lower() in ("revolute", "r"):
        return JointType.Revolute
    if isinstance(value, str) and value.lower() in ("prismatic", "p"):
        return JointType.Prismatic
    raise ValueError(f"{where}.type is {value!r}; must be 'revolute' or 'prismatic'")


def _dh_row(row: Any, i: int) -> DHParameters:
    try:
        return _dh_row_unchecked(row, i)
    except ValueError as err:
        if str(err).startswith("dh_rows["):
            raise
        raise _checks.with_context(err, f"dh_rows[{i}]: {err}") from None


def _dh_row_unchecked(row: Any, i: int) -> DHParameters:
    where = f"dh_rows[{i}]"
    if isinstance(row, DHParameters):
        return row
    if isinstance(row, Mapping):
        unknown = set(row) - {"theta_offset", "d", "a", "alpha", "type"}
        if unknown:
            raise ValueError(f"{where} has unknown keys {sorted(unknown)}")
        kw = {
            k: _checks.number(row[k], f"{where}['{k}']")
            for k in ("theta_offset", "d", "a", "alpha")
            if k in row
        }
        return DHParameters(**kw, type=_joint_type(row.get("type", JointType.Revolute), where))
    if isinstance(row, Sequence) and len(row) in (4, 5):
        kind = _joint_type(row[4], where) if len(row) == 5 else JointType.Revolute
        theta_offset, d, a, alpha = (_checks.number(row[k], f"{where}[{k}]") for k in range(4))
        return DHParameters(theta_offset, d, a, alpha, kind)
    raise ValueError(
        f"{where} must be a DHParameters, a mapping or (theta_offset, d, a, alpha[, type]); got {row!r}"
    )


def _link(link: Any, i: int) -> LinkInertia:
    if isinstance(link, LinkInertia):
        return link
    if isinstance(link, Mapping):
        try:
            return LinkInertia(
                _checks.number(link["mass"], f"links[{i}]['mass']"), link["com"], link["inertia"]
            )
        except KeyError as missing:
            raise ValueError(f"links[{i}] lacks key {missing}") from None
        except ValueError as err:
            raise _checks.with_context(err, f"links[{i}]: {err}") from None
    raise ValueError(f"links[{i}] must be a LinkInertia or a mapping with mass, com, inertia; got {link!r}")


def _friction(entry: Any, i: int) -> JointFriction:
    if isinstance(entry, JointFriction):
        return entry
    if isinstance(entry, Mapping):
        unknown = set(entry) - {"viscous", "coulomb", "velocity_scale"}
        if unknown:
            raise ValueError(f"friction[{i}] has unknown keys {sorted(unknown)}")
        return JointFriction(**{k: _checks.number(v, f"friction[{i}]['{k}']") for k, v in entry.items()})
    raise TypeError(f"friction[{i}] must be a JointFriction or a mapping; got {entry!r}")


def _friction_list(friction: Any, n: int) -> list[JointFriction]:
    """One JointFriction (or mapping) per joint; a bare mapping or number is a TypeError."""
    if isinstance(friction, (Mapping, str, bytes)) or not isinstance(friction, Sequence):
        raise TypeError(
            f"friction must be a list of {n} JointFriction (or mappings), one per joint; got {friction!r}"
        )
    if len(friction) != n:
        raise ValueError(f"friction has {len(friction)} entries; this arm needs {n}")
    return [_friction(f, i) for i, f in enumerate(friction)]


def serial_chain(
    dh_rows: Sequence[Any],
    links: Sequence[Any],
    gravity: Sequence[float],
    torque_limits: Sequence[float],
    friction: Sequence[Any] | None = None,
) -> Arm:
    """A general standard-DH arm (eqs. 5-10) evaluated by recursive Newton-Euler and the
    composite-rigid-body algorithm.

    1 to 12 joints: Arm2, Arm6 or Arm7 for those counts (fixed-size code), ArmAny for the others.

    Parameters
    ----------
    dh_rows : list
        N rows, each a :class:`DHParameters`, a mapping with keys ``theta_offset``, ``d``,
        ``a``, ``alpha``, ``type`` (any of them may be left out) or a tuple
        ``(theta_offset, d, a, alpha[, type])``; ``type`` is ``"revolute"`` (the default) or
        ``"prismatic"`` (or ``"r"``, ``"p"``, or a :class:`JointType`).
    links : list
        N :class:`LinkInertia` or mappings ``{"mass", "com", "inertia"}`` (centre of mass and
        inertia about it in the link's DH frame).
    gravity : list of float
        Gravitational acceleration in the base frame [m/s^2], shape ``(3,)``.
    torque_limits : list of float
        The joints' torque limits [N m], shape ``(N,)``.
    friction : list or None, optional
        N :class:`JointFriction` or mappings, one per joint. Default: ``None``, no friction.

    Returns
    -------
    fuzzyarm.models.Arm
        The arm, by its number of joints.

    Raises
    ------
    ValueError
        A joint count beyond 1 to 12, ``links`` (or ``friction``) of another length than
        ``dh_rows``, or a bad entry, naming it.
    TypeError
        ``dh_rows`` or ``links`` that is not a sequence, or a value of the wrong type.
    """
    for arg, name in ((dh_rows, "dh_rows"), (links, "links")):
        if isinstance(arg, (Mapping, str, bytes)) or not isinstance(arg, Sequence):
            raise TypeError(f"{name} must be a sequence with one entry per joint, got {type(arg).__name__}")
    n = len(dh_rows)
    cls = _checks.arm_class(n, "dh_rows")
    if len(links) != n:
        raise ValueError(f"links has {len(links)} entries but dh_rows has {n} rows")
    rows = [_dh_row(r, i) for i, r in enumerate(dh_rows)]
    inertias = [_link(link, i) for i, link in enumerate(links)]
    fr = None if friction is None else _friction_list(friction, n)
    return cls.serial_chain(
        rows,
        inertias,
        _checks.floats(gravity, "gravity"),
        _checks.floats(torque_limits, "torque_limits"),
        fr,
    )


# --------------------------------------------------------------------------- URDF out

REVOLUTE_RANGE = 2 * math.pi  # [rad]: +- the position limits written for a revolute joint
PRISMATIC_RANGE = 10.0  # [m]: +- those of a prismatic joint (the model carries no position limits)
VELOCITY_LIMIT = 1e3  # [rad/s or m/s]: the velocity limit written (URDF requires one; unused here)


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


_INERTIA_ENTRIES = (
    ("x", "x", 0, 0),
    ("x", "y", 0, 1),
    ("x", "z", 0, 2),
    ("y", "y", 1, 1),
    ("y", "z", 1, 2),
    ("z", "z", 2, 2),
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

_MOVABLE = {
    "revolute": JointType.Revolute,
    "continuous": JointType.Revolute,
    "prismatic": JointType.Prismatic,
}
_PSD_TOLERANCE = 1e-9  # [kg m^2] relative: a URDF inertia's smallest eigenvalue may be this far below 0


@dataclasses.dataclass(frozen=True)
class UrdfChain:
    """What :func:`read_urdf` reads: the arm and what the file says beside the dynamics.

    Parameters
    ----------
    arm : fuzzyarm.models.Arm
        The chain's dynamics (``dh_rows`` is None: a joint chain).
    joint_names : tuple of str
        The movable joints, base to tip (one per ``q`` entry).
    base : str
        The link the chain starts at.
    tip : str
        The link it ends at: ``end_effector_pose`` is this link's frame.
    lower : numpy.ndarray
        Position limits per joint, shape ``(N,)`` (rad or m); ``-inf`` for a continuous joint or
        one without limits.
    upper : numpy.ndarray
        The upper limits, as ``lower``; ``inf`` where there is none.
    velocity : numpy.ndarray
        Velocity limits per joint, shape ``(N,)``; ``inf`` where the file gives none.
    merged : tuple of str
        Links whose inertia was merged into a chain link: those behind fixed joints, and any
        branch off the chain, at its joints' zero position.
    """

    arm: Any
    joint_names: tuple[str, ...]
    base: str
    tip: str
    lower: np.ndarray
    upper: np.ndarray
    velocity: np.ndarray
    merged: tuple[str, ...]


def _load_urdf(source: Any):
    try:
        import yourdfpy
    except ImportError as err:  # pragma: no cover - yourdfpy is a dependency
        raise ImportError("from_urdf needs yourdfpy: pip install yourdfpy") from err
    text = isinstance(source, str) and source.lstrip().startswith("<")
    if not text:
        if not isinstance(source, (str, os.PathLike)):
            raise TypeError(f"urdf must be a path or URDF text, got {type(source).__name__}")
        if not os.path.isfile(source):
            raise ValueError(f"URDF file {os.fspath(source)!r} does not exist")
    stream = io.BytesIO(source.encode()) if text else os.fspath(source)
    where = "the URDF text" if text else repr(os.fspath(source))
    logger = logging.getLogger("yourdfpy")
    level = logger.level
    logger.setLevel(logging.CRITICAL)  # it logs and retries on malformed XML; we raise instead
    try:
        urdf = yourdfpy.URDF.load(
            stream, build_scene_graph=False, load_meshes=False, load_collision_meshes=False
        )
    except Exception as err:  # yourdfpy raises whatever lxml or its parser met
        raise ValueError(f"cannot read {where} as URDF: {err}") from None
    finally:
        logger.setLevel(level)
    if urdf.robot is None or not urdf.robot.links:
        raise ValueError(f"{where} has no <link>")
    return urdf.robot, where


def _inertia_of(link, where: str) -> tuple[float, np.ndarray, np.ndarray]:
    """(mass, com, inertia about the com) of a URDF link in its own frame; zero if it has none."""
    inertial = link.inertial
    if inertial is None:
        return 0.0, np.zeros(3), np.zeros((3, 3))
    mass = 0.0 if inertial.mass is None else float(inertial.mass)
    origin = np.eye(4) if inertial.origin is None else np.asarray(inertial.origin, dtype=float)
    inertia = np.zeros((3, 3)) if inertial.inertia is None else np.asarray(inertial.inertia, dtype=float)
    if not math.isfinite(mass) or mass < 0:
        raise ValueError(f"{where}: link {link.name!r} has mass {mass}; must be finite and >= 0")
    if not np.all(np.isfinite(inertia)) or not np.all(np.isfinite(origin)):
        raise ValueError(f"{where}: link {link.name!r} has a non-finite inertial value")
    rot = origin[:3, :3]
    inertia = rot @ inertia @ rot.T
    lowest = float(np.linalg.eigvalsh(0.5 * (inertia + inertia.T))[0])
    if lowest < -_PSD_TOLERANCE * max(1.0, float(np.abs(inertia).max())):
        raise ValueError(
            f"{where}: link {link.name!r} has an inertia that is not positive semidefinite "
            f"(smallest eigenvalue {lowest:.6g} kg m^2)"
        )
    return mass, origin[:3, 3].copy(), inertia


def _add_inertia(acc: list, mass: float, com: np.ndarray, inertia: np.ndarray, pose: np.ndarray) -> None:
    """Adds a body (mass, com, inertia about com, in a frame at ``pose``) to acc = [m, m c, J_origin]."""
    if mass == 0 and not np.any(inertia):
        return
    rot, pos = pose[:3, :3], pose[:3, 3]
    c = rot @ com + pos
    acc[0] += mass
    acc[1] += mass * c
    acc[2] += rot @ inertia @ rot.T + mass * (c @ c * np.eye(3) - np.outer(c, c))


def _origin_of(joint) -> np.ndarray:
    return np.eye(4) if joint.origin is None else np.asarray(joint.origin, dtype=float)


def read_urdf(
    urdf: Any,
    base: str | None = None,
    tip: str | None = None,
    *,
    gravity: Any = (0.0, 0.0, -9.81),
    torque_limits: Any = None,
    friction: Any = None,
) -> UrdfChain:
    """The serial chain between two links of a URDF, with its limits; see :func:`from_urdf`.

    Parameters
    ----------
    urdf, base, tip, gravity, torque_limits, friction
        As for :func:`from_urdf`.

    Returns
    -------
    UrdfChain
        The arm, the joint names, the position and velocity limits and the merged links.

    Raises
    ------
    ValueError, TypeError
        As for :func:`from_urdf`.
    """
    robot, where = _load_urdf(urdf)
    links = {}
    for link in robot.links:
        if link.name in links:
            raise ValueError(f"{where}: link {link.name!r} is defined twice")
        links[link.name] = link
    parent_joint: dict[str, Any] = {}  # child link -> its joint
    children: dict[str, list] = {name: [] for name in links}
    for joint in robot.joints:
        for role, name in (("parent", joint.parent), ("child", joint.child)):
            if name not in links:
                raise ValueError(
                    f"{where}: joint {joint.name!r} names {role} link {name!r}, which is not defined"
                )
        if joint.child in parent_joint:
            raise ValueError(
                f"{where}: link {joint.child!r} is the child of two joints "
                f"({parent_joint[joint.child].name!r} and {joint.name!r}); a URDF is a tree"
            )
        parent_joint[joint.child] = joint
        children[joint.parent].append(joint)
    roots = [name for name in links if name not in parent_joint]
    if not roots:
        raise ValueError(f"{where}: the joints form a cycle (every link has a parent joint)")
    # A cycle not through a root: some link never reached from the roots.
    reached, stack = set(roots), list(roots)
    while stack:
        for joint in children[stack.pop()]:
            reached.add(joint.child)
            stack.append(joint.child)
    if len(reached) != len(links):
        cycle = sorted(set(links) - reached)
        raise ValueError(f"{where}: the joints form a cycle through link(s) {', '.join(map(repr, cycle))}")
    if base is None:
        if len(roots) > 1:
            raise ValueError(f"{where}: {len(roots)} root links ({', '.join(map(repr, roots))}); pass base=")
        base = roots[0]
    if base not in links:
        raise ValueError(f"{where}: base link {base!r} is not defined")
    if tip is None:
        tip = _default_tip(base, children, where)
    if tip not in links:
        raise ValueError(f"{where}: tip link {tip!r} is not defined")
    path = []  # joints from base to tip
    name = tip
    while name != base:
        if name not in parent_joint:
            raise ValueError(f"{where}: tip link {tip!r} is not below base link {base!r}")
        path.append(parent_joint[name])
        name = parent_joint[name].parent
    path.reverse()
    on_path = {base} | {j.child for j in path}

    # Walk base to tip. pose: the current link's frame in the frame of the last movable joint's
    # child (the base before the first). acc: the inertia rigidly attached to that body so far.
    placements: list[np.ndarray] = []
    axes: list[np.ndarray] = []
    types: list[JointType] = []
    bodies: list[LinkInertia] = []
    names: list[str] = []
    child_links: list[str] = []  # each movable joint's child: the chain link its inertia starts from
    merged: list[str] = []
    lower, upper, velocity, efforts, damping = [], [], [], [], []
    acc: list = [0.0, np.zeros(3), np.zeros((3, 3))]
    pose = np.eye(4)

    def attach(link_name: str, link_pose: np.ndarray, include_branches: bool) -> None:
        """The link's inertia, and that of every branch off the path below it (at q = 0)."""
        _add_inertia(acc, *_inertia_of(links[link_name], where), link_pose)
        if not include_branches:
            return
        for joint in children[link_name]:
            if joint.child in on_path:
                continue
            stack = [(joint, link_pose @ _origin_of(joint))]
            while stack:
                j, child_pose = stack.pop()
                if j.type in ("floating", "planar"):
                    raise ValueError(
                        f"{where}: joint {j.name!r} is {j.type}; only a serial chain can be read"
                    )
                if names:
                    merged.append(j.child)
                _add_inertia(acc, *_inertia_of(links[j.child], where), child_pose)
                stack.extend((k, child_pose @ _origin_of(k)) for k in children[j.child])

    attach(
        base, pose, include_branches=False
    )  # the base does not move: its inertia and branches play no part
    for joint in path:
        origin = pose @ _origin_of(joint)
        if joint.type == "fixed":
            pose = origin
            if names:  # before the first movable joint, the link is part of the base
                merged.append(joint.child)
            attach(joint.child, pose, include_branches=True)
            continue
        if joint.type not in _MOVABLE:
            raise ValueError(
                f"{where}: joint {joint.name!r} is {joint.type}; only revolute, continuous, prismatic and fixed joints can be in the chain"
            )
        if joint.mimic is not None:
            raise ValueError(
                f"{where}: joint {joint.name!r} mimics another joint; mimic joints are not supported in the chain"
            )
        if names:
            bodies.append(_body_of(acc))
        axis = np.array([1.0, 0.0, 0.0]) if joint.axis is None else np.asarray(joint.axis, dtype=float)
        if not np.all(np.isfinite(axis)) or not np.any(axis != 0):  # no norm: 1e-200 would underflow
            raise ValueError(
                f"{where}: joint {joint.name!r} has axis {axis.tolist()}; must be finite and non-zero"
            )
        placements.append(origin)
        axes.append(axis)
        types.append(_MOVABLE[joint.type])
        names.append(joint.name)
        child_links.append(joint.child)
        limit = joint.limit
        continuous = joint.type == "continuous"
        lo = None if limit is None or continuous else limit.lower
        hi = None if limit is None or continuous else limit.upper
        lower.append(-math.inf if lo is None else float(lo))
        upper.append(math.inf if hi is None else float(hi))
        velocity.append(math.inf if limit is None or not limit.velocity else float(limit.velocity))
        efforts.append(None if limit is None or not limit.effort else float(limit.effort))
        dyn = joint.dynamics
        damping.append(
            (
                0.0 if dyn is None or dyn.damping is None else float(dyn.damping),
                0.0 if dyn is None or dyn.friction is None else float(dyn.friction),
            )
        )
        acc = [0.0, np.zeros(3), np.zeros((3, 3))]
        pose = np.eye(4)
        attach(joint.child, pose, include_branches=True)
    if not names:
        raise ValueError(f"{where}: no movable joint between {base!r} and {tip!r}")
    bodies.append(_body_of(acc))
    n = len(names)
    if not 1 <= n <= _checks.MAX_JOINTS:
        raise ValueError(
            f"{where}: the chain {base!r} -> {tip!r} has {n} movable joints ({', '.join(names)}); "
            f"an arm has {_checks.JOINTS_TEXT} joints"
        )
    if torque_limits is None:
        missing = [names[i] for i, e in enumerate(efforts) if e is None]
        if missing:
            raise ValueError(
                f"{where}: joint(s) {', '.join(map(repr, missing))} give no effort limit; pass torque_limits="
            )
        torque_limits = efforts
    if friction is None:
        friction = [JointFriction(viscous=d, coulomb=c) for d, c in damping]
    try:
        arm = _checks.arm_class(n).from_joints(
            np.array(placements), np.array(axes), types, pose, bodies, gravity, torque_limits, friction
        )
    except ValueError as err:  # the chain's numbering -> the file's names
        raise _checks.with_context(err, f"{where}: {_named(str(err), names, child_links)}") from None
    return UrdfChain(
        arm=arm,
        joint_names=tuple(names),
        base=base,
        tip=tip,
        lower=np.array(lower),
        upper=np.array(upper),
        velocity=np.array(velocity),
        merged=tuple(merged),
    )


def _named(message: str, joints: list[str], links: list[str]) -> str:
    """An Arm error with the chain's numbers (joint 2, link 2: 1-based; placements[1]: 0-based)
    replaced by the URDF's joint and link names."""
    message = re.sub(r"\b(placements|axes)\[(\d+)\]", lambda m: f"joint {joints[int(m[2])]!r}", message)
    message = re.sub(r"\bjoint (\d+)\b", lambda m: f"joint {joints[int(m[1]) - 1]!r}", message)
    message = re.sub(
        r"\blink (\d+)\b", lambda m: f"link {links[int(m[1]) - 1]!r} (with what is merged into it)", message
    )
    return message + ("" if "joint '" in message or "link '" in message else f" (joints {', '.join(joints)})")


_TOOL_NAMES = ("tool0", "tool", "tcp")  # ROS-Industrial's tool frame first (REP 199)


def _default_tip(base: str, children: dict, where: str) -> str:
    """The leaf below base with the most movable joints above it; of a tie, the tool frame."""
    leaves: dict[str, int] = {}
    stack = [(base, 0)]
    while stack:
        name, depth = stack.pop()
        if not children[name]:
            leaves[name] = depth
        stack.extend((j.child, depth + (j.type != "fixed")) for j in children[name])
    deepest = max(leaves.values())
    candidates = sorted(name for name, depth in leaves.items() if depth == deepest)
    if len(candidates) == 1:
        return candidates[0]
    for tool in _TOOL_NAMES:
        if tool in candidates:
            return tool
    raise ValueError(
        f"{where}: below link {base!r}, {len(candidates)} leaf links end a chain of {deepest} movable "
        f"joints ({', '.join(map(repr, candidates))}) and none is named {' or '.join(_TOOL_NAMES)}; "
        "pass tip= to say which one the chain ends at"
    )


def _body_of(acc: list) -> LinkInertia:
    """A LinkInertia (about the centre of mass) from acc = [m, m c, J about the frame origin]."""
    mass, first, second = acc
    com = first / mass if mass > 0 else np.zeros(3)
    inertia = second - mass * (com @ com * np.eye(3) - np.outer(com, com))
    return LinkInertia(mass, com, 0.5 * (inertia + inertia.T))


def from_urdf(
    urdf: Any,
    base: str | None = None,
    tip: str | None = None,
    *,
    gravity: Any = (0.0, 0.0, -9.81),
    torque_limits: Any = None,
    friction: Any = None,
) -> Arm:
    """The serial chain between two links of a URDF file, as an arm.

    The file is read by yourdfpy (no hand-written XML reader). The chain runs from ``base`` (by
    default the root link) to ``tip``: by default the leaf below the base with the most movable
    joints above it, and of several such (a tool frame beside a flange), the one named ``tool0``
    (ROS-Industrial's tool frame), ``tool`` or ``tcp``; pass ``tip`` where that does not decide
    (e.g. a gripper's two fingers). Joints keep their URDF placements
    (``<origin xyz rpy>``, any ``<axis>``), so no DH form is needed. Fixed joints are merged:
    the links behind them add their inertia to the moving link they are attached to, and the
    tip's frame is the tool frame (``end_effector_pose``, ``jacobian``). Branches off the chain
    (a second finger, a sensor) are merged into the chain link they hang from at their joints'
    zero position, as if locked there; the base and what hangs from it do not move and are
    left out. Torque limits come from ``<limit effort>`` and friction from ``<dynamics
    damping friction>`` (viscous, Coulomb) unless given.

    Parameters
    ----------
    urdf : str or os.PathLike
        A URDF file, or URDF text (a string that starts with ``<``).
    base, tip : str, optional
        Link names; defaults as above.
    gravity : array_like, optional
        Gravitational acceleration in the base link's frame, shape ``(3,)`` (URDF has none).
        Default ``(0, 0, -9.81)``.
    torque_limits : array_like, optional
        Per joint, shape ``(N,)``; default the file's effort limits (every joint must have one).
    friction : list, optional
        Per joint ``JointFriction`` or dicts, as :func:`serial_chain`; default from the file.

    Returns
    -------
    fuzzyarm.models.Arm
        ``Arm2``, ``Arm6``, ``Arm7`` or ``ArmAny`` (any other count from 1 to 12); ``dh_rows`` is
        None.

    Raises
    ------
    ValueError
        Naming the bad element: a file that is not URDF, a joint naming a missing link, a link
        that is the child of two joints, a cycle, a negative mass, an inertia that is not
        positive semidefinite, a floating, planar or mimic joint in the chain, a missing effort
        limit, a base or tip that is not defined or not on one chain, or more than 12 movable joints.
    TypeError
        ``urdf`` is neither a path nor text.
    """
    return read_urdf(urdf, base, tip, gravity=gravity, torque_limits=torque_limits, friction=friction).arm


# --------------------------------------------------------------------------- shipped robots

_ROBOTS_DIR = Path(__file__).resolve().parent / "data" / "robots"
ROBOT_URDFS: dict[str, Path] = {"ur5": _ROBOTS_DIR / "ur5.urdf", "panda": _ROBOTS_DIR / "panda.urdf"}
"""The URDFs shipped with fuzzyarm: example-robot-data's UR5 and Franka Panda, stripped to links,
joints and inertias (their headers name the source and licence)."""
ROBOT_TIPS: dict[str, str | None] = {"ur5": None, "panda": "panda_hand_tcp"}
"""The tip link each shipped robot's chain ends at (None: from_urdf's default, UR5's ``tool0``)."""


def ur5() -> Arm6:
    """Universal Robots UR5, from the shipped URDF: base ``world`` to ``tool0``, efforts 150 / 28 N m.

    Returns
    -------
    fuzzyarm.models.Arm6
        The arm (a joint chain; no friction in the file).
    """
    arm = from_urdf(ROBOT_URDFS["ur5"], tip=ROBOT_TIPS["ur5"])
    assert isinstance(arm, Arm6)
    return arm


def panda() -> Arm7:
    """Franka Emika Panda, from the shipped URDF: ``panda_link0`` to ``panda_hand_tcp``.

    The fingers are merged into the hand, closed (their joints at 0). Efforts 87 / 12 N m and
    viscous friction 0.003 N m s/rad per joint, from the file.

    Returns
    -------
    fuzzyarm.models.Arm7
        The arm (a joint chain).
    """
    arm = from_urdf(ROBOT_URDFS["panda"], tip=ROBOT_TIPS["panda"])
    assert isinstance(arm, Arm7)
    return arm
