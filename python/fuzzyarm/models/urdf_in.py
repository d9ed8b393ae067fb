"""A serial chain read from URDF (:func:`read_urdf`, :func:`from_urdf`), checked and named."""

from __future__ import annotations

import dataclasses
import io
import logging
import math
import os
import re
from typing import Any

import numpy as np

from .. import _checks
from .arms import (
    Arm,
    JointFriction,
    JointType,
    LinkInertia,
)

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
