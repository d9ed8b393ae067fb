"""Arms built in code: the paper's Pelican, a two-link arm, the PUMA 560, any chain of DH rows,
and the shipped UR5 and Panda (read from their URDF files)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from .. import _checks, _core
from .arms import (
    Arm,
    Arm2,
    Arm6,
    Arm7,
    DHParameters,
    JointFriction,
    JointType,
    LinkInertia,
    TwoLinkParameters,
)
from .urdf_in import from_urdf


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


_ROBOTS_DIR = Path(__file__).resolve().parent.parent / "data" / "robots"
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
