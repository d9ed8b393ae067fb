"""Arm models: the paper's robot (the Pelican two-link arm) and a PUMA 560.

Every arm is a ``fuzzyarm._core.Arm2`` or ``Arm6``: immutable, with numpy in and out
(vectors of shape ``(N,)``):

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
arm in another tool by hand, read ``dh_rows`` (standard DH,
eqs. 5-10; joint ``i`` moves about ``z_{i-1}``), ``links`` (mass, centre of mass and inertia
about it in the link's DH frame), ``gravity_vector``, ``torque_limits``, ``joint_friction`` and,
for the closed form, ``two_link_parameters``.

Bad input raises ``ValueError`` (a bad value or shape) or ``TypeError`` (not a number, not a
sequence) naming the field and its value.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Mapping, Sequence
from typing import Any, Union

import numpy as np

from . import _checks, _core
from ._core import Arm2, Arm6, DHParameters, JointFriction, JointType, LinkInertia, TwoLinkParameters

Arm = Union[Arm2, Arm6]
_ARMS: dict[int, Any] = {2: Arm2, 6: Arm6}

__all__ = [
    "Arm",
    "Arm2",
    "Arm6",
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
        raise ValueError(f"dh_rows[{i}]: {err}") from None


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
            raise ValueError(f"links[{i}]: {err}") from None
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

    Only N = 2 (Arm2) and N = 6 (Arm6) joints are bound.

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
    fuzzyarm.models.Arm2 or fuzzyarm.models.Arm6
        The arm, by its number of joints.

    Raises
    ------
    ValueError
        A number of joints other than 2 or 6, ``links`` (or ``friction``) of another length than
        ``dh_rows``, or a bad entry, naming it.
    TypeError
        ``dh_rows`` or ``links`` that is not a sequence, or a value of the wrong type.
    """
    for arg, name in ((dh_rows, "dh_rows"), (links, "links")):
        if isinstance(arg, (Mapping, str, bytes)) or not isinstance(arg, Sequence):
            raise TypeError(f"{name} must be a sequence with one entry per joint, got {type(arg).__name__}")
    n = len(dh_rows)
    if n not in _ARMS:
        raise ValueError(f"dh_rows has {n} rows; only 2 and 6 joints are bound (Arm2, Arm6)")
    if len(links) != n:
        raise ValueError(f"links has {len(links)} entries but dh_rows has {n} rows")
    rows = [_dh_row(r, i) for i, r in enumerate(dh_rows)]
    inertias = [_link(link, i) for i, link in enumerate(links)]
    fr = None if friction is None else _friction_list(friction, n)
    return _ARMS[n].serial_chain(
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


def _dh_placement(row: DHParameters) -> tuple[np.ndarray, np.ndarray]:
    """(R, p) of Rz(theta_offset) Tz(d) Tx(a) Rx(alpha): DH frame i seen from joint i's moving frame."""
    ct, st = math.cos(row.theta_offset), math.sin(row.theta_offset)
    ca, sa = math.cos(row.alpha), math.sin(row.alpha)
    rot = np.array([[ct, -st * ca, st * sa], [st, ct * ca, -ct * sa], [0.0, sa, ca]])
    return rot, np.array([row.a * ct, row.a * st, row.d])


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

    The chain is ``base_link``, then ``joint<i>`` / ``link<i>`` for each DH row, then a fixed
    ``tool_joint`` to a massless ``tool`` link: the last DH frame (``end_effector_pose``). Joint
    ``i`` turns (or slides) about the z axis of its parent link's frame, which is DH frame
    ``i - 1``; its origin is the fixed part of row ``i - 1``, Rz(theta_offset) Tz(d) Tx(a)
    Rx(alpha). Link ``i``'s inertial origin is its centre of mass, with its inertia axes those of
    DH frame ``i``. Written beside the dynamics, since URDF requires them: effort limits are the
    torque limits; the model has no position or velocity limits, so +- :data:`REVOLUTE_RANGE`
    (+- :data:`PRISMATIC_RANGE` for a prismatic joint) and :data:`VELOCITY_LIMIT` are written;
    viscous friction is URDF's ``damping`` and Coulomb friction its ``friction`` (the smoothing
    ``velocity_scale`` has no URDF field and is left out). Numbers are written with ``repr``, so
    they read back exactly.

    Parameters
    ----------
    arm : fuzzyarm.models.Arm2 or fuzzyarm.models.Arm6
        The arm (closed form or DH chain: both expose ``dh_rows`` and ``links``).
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
    if not isinstance(arm, (Arm2, Arm6)):
        raise TypeError(f"arm must be a fuzzyarm Arm2 or Arm6, got {type(arm).__name__}")
    if not isinstance(name, str):
        raise TypeError(f"name must be a string, got {name!r}")
    robot = ET.Element("robot", name=name)
    ET.SubElement(robot, "link", name="base_link")
    parent = "base_link"
    placement = (np.eye(3), np.zeros(3))
    frictions = arm.joint_friction
    limits = np.asarray(arm.torque_limits, dtype=float)
    for i, (row, link) in enumerate(zip(arm.dh_rows, arm.links), start=1):
        revolute = row.type == JointType.Revolute
        joint = ET.SubElement(robot, "joint", name=f"joint{i}", type="revolute" if revolute else "prismatic")
        ET.SubElement(joint, "parent", link=parent)
        ET.SubElement(joint, "child", link=f"link{i}")
        _origin(joint, *placement)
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
        rot, pos = _dh_placement(row)
        inertia = np.asarray(link.inertia, dtype=float)
        if link.mass > 0 or np.any(inertia):  # a massless link may still have rotational inertia (PUMA 560)
            inertial = ET.SubElement(body, "inertial")
            _origin(inertial, rot, rot @ np.asarray(link.com, dtype=float) + pos)
            ET.SubElement(inertial, "mass", value=repr(float(link.mass)))
            entries = {f"i{a}{b}": repr(float(inertia[r, c])) for a, b, r, c in _INERTIA_ENTRIES}
            ET.SubElement(inertial, "inertia", entries)
        parent, placement = f"link{i}", (rot, pos)
    tool = ET.SubElement(robot, "joint", name="tool_joint", type="fixed")
    ET.SubElement(tool, "parent", link=parent)
    ET.SubElement(tool, "child", link="tool")
    _origin(tool, *placement)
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
