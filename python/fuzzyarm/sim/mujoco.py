"""MuJoCo as an independent plant: an MJCF model of our arms and a closed loop against it.

:func:`mjcf` writes an MJCF model of a fuzzyarm arm (``Arm2`` closed form or any standard-DH
chain) from its parameters; :func:`run_mujoco` (alias :func:`simulate_mujoco`, the name
``fuzzyarm reproduce --plant mujoco`` calls) runs one of our C++ controllers against MuJoCo's
own dynamics and RK4 integrator. MuJoCo shares no code with our model, so agreement with
:func:`fuzzyarm.sim.simulate` checks our equations of motion and our integrator.

Model conventions (all exact, no approximation):

* closed form (``arm.is_closed_form``, Kelly et al. 2005, eq. 2): revolute joints about z,
  link ``i`` along its body x axis (q = 0 hangs straight down), centre of mass at
  ``(lc_i, 0, 0)``, gravity ``(g, 0, 0)`` (base +x). Only the moment of inertia about z enters
  a planar arm's dynamics, so the inertia tensor is written ``I_i * identity`` (MuJoCo needs a
  positive definite tensor; the x and y moments do not change M, C or G).
* DH chain: body ``i`` sits at DH frame ``i-1`` rotated by the joint's ``theta_offset``; the
  joint (hinge or slide) is about that body's z axis; the centre of mass and the inertia
  tensor given in DH frame ``i`` are moved into the body by ``Tz(d_i) Tx(a_i) Rx(alpha_i)``
  (``fullinertia``). A link whose angular velocity can only be about one axis (every revolute
  joint before it parallel to its own) may have a singular tensor (a slender rod, the PUMA's
  first link); it is replaced by ``(n' I n) * identity`` about that axis ``n``, which gives
  the same dynamics. Any other singular or non-physical tensor is refused.
* explicit ``<inertial>`` elements only (``inertiafromgeom="false"``; the geoms are
  visual, massless and collision-free); contacts and constraints disabled; armature 0;
  ``damping`` = our viscous friction; motor actuators with gear 1 and no control limit
  (our controllers saturate the torque themselves); ``integrator="RK4"``.
* Coulomb friction is refused: our model uses ``coulomb * tanh(qd / velocity_scale)``, which
  MuJoCo's ``frictionloss`` (a dry-friction constraint solved by the constraint solver) does
  not reproduce. Remove it (``arm.with_friction(...)`` with ``coulomb=0``) to compare.

Import note: this module is ``fuzzyarm.sim.mujoco``; ``import mujoco`` below is an absolute import
(Python 3), so it loads the MuJoCo package, not this file.
"""

from __future__ import annotations

import dataclasses
import math
import re
from collections.abc import Iterable, Sequence
from typing import Any
from xml.sax.saxutils import quoteattr

import mujoco
import numpy as np

from .. import _core
from . import INJECTIONS  # where a disturbance enters, as C++ names them

__all__ = ["mjcf", "build_model", "run_mujoco", "simulate_mujoco", "MujocoResult", "INJECTIONS"]


def _f(x: float) -> str:
    """A float written so that it reads back bit for bit."""
    return repr(float(x))


def _vec_str(v: Iterable[float]) -> str:
    return " ".join(_f(x) for x in v)


def _rot_x(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _quat_xz(alpha: float, theta: float) -> np.ndarray:
    """Quaternion (w, x, y, z) of Rx(alpha) Rz(theta)."""
    qx = np.array([math.cos(alpha / 2), math.sin(alpha / 2), 0.0, 0.0])
    qz = np.array([math.cos(theta / 2), 0.0, 0.0, math.sin(theta / 2)])
    out = np.zeros(4)
    mujoco.mju_mulQuat(out, qx, qz)
    return out


def _check_friction(arm) -> list[float]:
    damping = []
    for i, f in enumerate(arm.joint_friction):
        if f.coulomb != 0.0:
            raise ValueError(
                f"joint_friction[{i}].coulomb is {f.coulomb}: our Coulomb term coulomb * tanh(qd / "
                f"{f.velocity_scale}) has no MuJoCo equivalent (frictionloss is a dry-friction "
                f"constraint); build the MuJoCo plant from an arm without Coulomb friction"
            )
        if not (math.isfinite(f.viscous) and f.viscous >= 0.0):
            raise ValueError(
                f"joint_friction[{i}].viscous is {f.viscous}; MuJoCo damping must be finite and >= 0"
            )
        damping.append(float(f.viscous))
    return damping


def _check_inertia(inertia: np.ndarray, i: int) -> None:
    w = np.linalg.eigvalsh(0.5 * (inertia + inertia.T))
    tol = 1e-12 * max(1.0, float(np.max(np.abs(w))))
    if w[0] <= tol or w[0] + w[1] < w[2] - tol:
        raise ValueError(
            f"links[{i}].inertia has principal moments {w.tolist()}: MuJoCo needs positive moments with "
            f"A + B >= C, and this link can rotate about more than one axis, so the tensor cannot be "
            f"replaced without changing the dynamics"
        )


def _body_inertia(inertia: np.ndarray, i: int, R_body: np.ndarray, axes_world: list) -> np.ndarray:
    """The inertia MuJoCo gets for link i (in its body frame, oriented R_body at q = 0).

    A tensor MuJoCo cannot take (not positive, or A + B < C) is refused, unless every revolute
    axis so far is parallel at q = 0: they then stay parallel in every configuration (rotations
    about parallel axes keep them parallel), the link only ever spins about that axis, and its
    moment about the axis alone stands in for the tensor.
    """
    inertia = 0.5 * (inertia + inertia.T)
    single_axis = bool(axes_world) and all(
        np.linalg.norm(np.cross(axes_world[0], a)) < 1e-12 for a in axes_world
    )
    try:
        _check_inertia(inertia, i)
    except ValueError:
        if not single_axis:
            raise
        n = R_body.T @ axes_world[0]
        izz = float(n @ inertia @ n)
        if not izz > 0.0:
            raise ValueError(
                f"links[{i}] has zero moment of inertia about its rotation axis ({izz}); "
                f"MuJoCo needs a positive inertia on every moving body"
            ) from None
        inertia = izz * np.eye(3)
    return inertia


def _geom(frm: Sequence[float], to: Sequence[float]) -> str:
    if np.allclose(frm, to):
        return ""
    return (
        f'<geom type="capsule" fromto="{_vec_str(frm)} {_vec_str(to)}" size="0.015" '
        f'contype="0" conaffinity="0" mass="0" rgba="0.4 0.5 0.8 1"/>'
    )


def _closed_form_bodies(arm, damping: list[float]) -> tuple[list[str], list[str], np.ndarray]:
    p = arm.two_link_parameters
    for name in ("m1", "m2", "I1", "I2"):
        v = getattr(p, name)
        if not (math.isfinite(v) and v > 0.0):
            raise ValueError(
                f"two_link_parameters.{name} is {v}; a MuJoCo body needs positive mass and inertia"
            )
    links = [(p.m1, p.l1, p.lc1, p.I1), (p.m2, p.l2, p.lc2, p.I2)]
    opens, closes = [], []
    for i, (m, length, lc, inertia) in enumerate(links):
        pos = "0 0 0" if i == 0 else f"{_f(links[i - 1][1])} 0 0"
        opens.append(
            f'<body name="link{i + 1}" pos="{pos}">'
            f'<joint name="joint{i + 1}" type="hinge" axis="0 0 1" pos="0 0 0" damping="{_f(damping[i])}" '
            f'armature="0"/>'
            f'<inertial pos="{_f(lc)} 0 0" mass="{_f(m)}" diaginertia="{_f(inertia)} {_f(inertia)} {_f(inertia)}"/>'
            + _geom((0, 0, 0), (length, 0, 0))
        )
        closes.append("</body>")
    opens[-1] += f'<site name="tip" pos="{_f(p.l2)} 0 0"/>'
    return opens, closes, np.array([p.g, 0.0, 0.0])


def _chain_bodies(arm, damping: list[float]) -> tuple[list[str], list[str], np.ndarray]:
    rows, links = list(arm.dh_rows), list(arm.links)
    revolute = _core.JointType.Revolute
    opens, closes = [], []
    # Base-frame axes of the revolute joints so far, expressed in the current body frame: a
    # link's angular velocity lies in their span.
    axes_world: list[np.ndarray] = []
    R_body = np.eye(3)  # body i orientation in the base frame at q = 0
    for i, (row, link) in enumerate(zip(rows, links)):
        if i == 0:
            pos, quat = np.zeros(3), _quat_xz(0.0, row.theta_offset)
            R_body = _rot_z(row.theta_offset)
        else:
            prev = rows[i - 1]
            pos, quat = np.array([prev.a, 0.0, prev.d]), _quat_xz(prev.alpha, row.theta_offset)
            R_body = R_body @ _rot_x(prev.alpha) @ _rot_z(row.theta_offset)
        is_rev = row.type == revolute
        if is_rev:
            axes_world.append(R_body[:, 2])
        R_dh = _rot_x(row.alpha)
        com = np.array([row.a, 0.0, row.d]) + R_dh @ np.asarray(link.com, dtype=float)
        inertia = R_dh @ np.asarray(link.inertia, dtype=float) @ R_dh.T
        inertia = _body_inertia(inertia, i, R_body, axes_world)
        if not (math.isfinite(link.mass) and link.mass >= 0.0):
            raise ValueError(f"links[{i}].mass is {link.mass}")
        full = (inertia[0, 0], inertia[1, 1], inertia[2, 2], inertia[0, 1], inertia[0, 2], inertia[1, 2])
        kind = "hinge" if is_rev else "slide"
        opens.append(
            f'<body name="link{i + 1}" pos="{_vec_str(pos)}" quat="{_vec_str(quat)}">'
            f'<joint name="joint{i + 1}" type="{kind}" axis="0 0 1" pos="0 0 0" damping="{_f(damping[i])}" '
            f'armature="0"/>'
            f'<inertial pos="{_vec_str(com)}" mass="{_f(link.mass)}" fullinertia="{_vec_str(full)}"/>'
            + _geom((0, 0, 0), (0, 0, row.d))
            + _geom((0, 0, row.d), (row.a, 0, row.d))
        )
        closes.append("</body>")
    last = rows[-1]
    opens[-1] += (
        f'<site name="tip" pos="{_vec_str([last.a, 0.0, last.d])}" '
        f'quat="{_vec_str(_quat_xz(last.alpha, 0.0))}"/>'
    )
    return opens, closes, np.asarray(arm.gravity_vector, dtype=float)


def _quat(rot: np.ndarray) -> np.ndarray:
    out = np.zeros(4)
    mujoco.mju_mat2Quat(out, np.ascontiguousarray(rot, dtype=float).ravel())
    return out


def _joint_chain_bodies(arm, damping: list[float]) -> tuple[list[str], list[str], np.ndarray]:
    """A joint chain (``from_urdf``): body i is joint i's frame, placed as ``joint_placements``."""
    placements = np.asarray(arm.joint_placements, dtype=float)
    revolute = _core.JointType.Revolute
    opens, closes = [], []
    axes_world: list[np.ndarray] = []  # as in _chain_bodies: the revolute axes so far, at q = 0
    R_body = np.eye(3)
    for i, (kind, link) in enumerate(zip(arm.joint_types, arm.joint_inertias)):
        R_body = R_body @ placements[i, :3, :3]
        if kind == revolute:
            axes_world.append(R_body[:, 2])
        inertia = np.asarray(link.inertia, dtype=float)
        inertia = _body_inertia(inertia, i, R_body, axes_world)
        full = (inertia[0, 0], inertia[1, 1], inertia[2, 2], inertia[0, 1], inertia[0, 2], inertia[1, 2])
        next_pos = placements[i + 1, :3, 3] if i + 1 < len(placements) else np.asarray(arm.tool_pose)[:3, 3]
        opens.append(
            f'<body name="link{i + 1}" pos="{_vec_str(placements[i, :3, 3])}" quat="{_vec_str(_quat(placements[i, :3, :3]))}">'
            f'<joint name="joint{i + 1}" type="{"hinge" if kind == revolute else "slide"}" axis="0 0 1" '
            f'pos="0 0 0" damping="{_f(damping[i])}" armature="0"/>'
            f'<inertial pos="{_vec_str(link.com)}" mass="{_f(link.mass)}" fullinertia="{_vec_str(full)}"/>'
            + _geom((0.0, 0.0, 0.0), [float(x) for x in next_pos])
        )
        closes.append("</body>")
    tool = np.asarray(arm.tool_pose, dtype=float)
    opens[-1] += f'<site name="tip" pos="{_vec_str(tool[:3, 3])}" quat="{_vec_str(_quat(tool[:3, :3]))}"/>'
    return opens, closes, np.asarray(arm.gravity_vector, dtype=float)


# Characters XML 1.0 cannot hold at all, not even as a character reference (and lone surrogates).
_NOT_XML = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ud800-\udfff\ufffe\uffff]")


def _rot_z(t: float) -> np.ndarray:
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def mjcf(arm, timestep: float = 1e-4, name: str = "fuzzyarm") -> str:
    """The MJCF text of ``arm`` (see the module doc for the conventions).

    Joints are named ``joint1..N``, bodies ``link1..N``, the motors ``motor1..N``; a site
    ``tip`` marks the end-effector frame (DH frame N).

    Parameters
    ----------
    arm : fuzzyarm.models.Arm
        The arm: closed form (``arm.is_closed_form``), a standard-DH chain, or a joint chain
        (:func:`fuzzyarm.models.from_urdf`; its bodies are the joint frames of
        ``joint_placements``).
    timestep : float, optional
        MuJoCo's integration step [s] (our ``Ts / substeps``), positive and finite. Default:
        ``1e-4``.
    name : str, optional
        The model's name (``<mujoco model="...">``), written as an XML attribute value with
        ``&``, ``<``, ``>``, quotes, tabs and line breaks escaped, so MuJoCo reads back exactly
        ``name``. Default: ``"fuzzyarm"``.

    Returns
    -------
    str
        The MJCF (XML) text, every number written so that it reads back bit for bit.

    Raises
    ------
    ValueError
        Naming the parameter MuJoCo cannot represent exactly: Coulomb friction, a negative or
        non-finite viscous friction, a singular inertia of a spatially rotating link (or a zero
        moment about the axis of a link that rotates about one), non-positive mass or inertia
        of a closed-form link, a negative or non-finite mass of a chain link; or a
        ``timestep`` that is not positive and finite; or a ``name`` holding a character that
        XML cannot represent (a control character other than tab, line feed and carriage return,
        a lone surrogate, U+FFFE or U+FFFF).
    TypeError
        ``name`` is not a str.
    """
    if not (math.isfinite(timestep) and timestep > 0.0):
        raise ValueError(f"timestep must be positive and finite, got {timestep}")
    if not isinstance(name, str):
        raise TypeError(f"name must be a str, got {type(name).__name__} {name!r}")
    bad = _NOT_XML.search(name)
    if bad:
        raise ValueError(f"name {name!r} holds {bad.group()!r}, a character XML cannot represent")
    damping = _check_friction(arm)
    if getattr(arm, "is_closed_form", False):
        opens, closes, gravity = _closed_form_bodies(arm, damping)
    elif arm.dh_rows is None:
        opens, closes, gravity = _joint_chain_bodies(arm, damping)
    else:
        opens, closes, gravity = _chain_bodies(arm, damping)
    n = len(opens)
    motors = "".join(f'<motor name="motor{i + 1}" joint="joint{i + 1}" gear="1"/>' for i in range(n))
    return (
        f"<mujoco model={quoteattr(name)}>\n"
        f'  <compiler angle="radian" inertiafromgeom="false" balanceinertia="false" autolimits="true"/>\n'
        f'  <option integrator="RK4" timestep="{_f(timestep)}" gravity="{_vec_str(gravity)}">\n'
        f'    <flag contact="disable" constraint="disable" gravity="enable"/>\n'
        f"  </option>\n"
        f"  <worldbody>\n    " + "".join(opens) + "".join(reversed(closes)) + "\n  </worldbody>\n"
        f"  <actuator>{motors}</actuator>\n"
        f"</mujoco>\n"
    )


def build_model(arm, timestep: float = 1e-4) -> mujoco.MjModel:
    """``mujoco.MjModel`` compiled from :func:`mjcf`; MuJoCo's own compile errors become
    ``ValueError``.

    Parameters
    ----------
    arm : fuzzyarm.models.Arm
        The arm (see :func:`mjcf`).
    timestep : float, optional
        MuJoCo's integration step [s]. Default: ``1e-4``.

    Returns
    -------
    mujoco.MjModel
        The compiled model.

    Raises
    ------
    ValueError
        :func:`mjcf` refuses the arm, or MuJoCo rejects the model.
    """
    xml = mjcf(arm, timestep)
    try:
        return mujoco.MjModel.from_xml_string(xml)
    except Exception as err:  # MuJoCo raises ValueError or its own FatalError
        raise ValueError(f"MuJoCo rejected the model of this arm: {err}") from None


@dataclasses.dataclass
class MujocoResult:
    """Arrays of shape (samples, dof) at t_k = k Ts, as :func:`fuzzyarm.sim.simulate`'s result:
    the true state at t_k, the nominal reference, the controller's torque (held over
    [t_k, t_k+1)), the disturbance at t_k; per-sample controller status; summary integrals
    over the samples (trapezoid, t_0 = 0), per joint. :func:`run_mujoco` makes it; its fields:

    Parameters
    ----------
    t : numpy.ndarray
        Sample times t_k = k Ts [s], shape ``(samples,)``.
    q, qd : numpy.ndarray
        The true joint positions [rad] and velocities [rad/s] at t_k, shape ``(samples, dof)``.
    q_ref, qd_ref, qdd_ref : numpy.ndarray
        The nominal reference and its derivatives at t_k (without a reference disturbance),
        shape ``(samples, dof)``.
    torque : numpy.ndarray
        The controller's torque [N m], held over [t_k, t_k+1), shape ``(samples, dof)``.
    disturbance : numpy.ndarray
        The disturbance at t_k ([N m] at the torque, [rad] at the reference, zeros without),
        shape ``(samples, dof)``.
    saturated_mask : numpy.ndarray
        The controller's saturation bit mask per sample, shape ``(samples,)``, ``uint32``.
    fault : numpy.ndarray
        The controller's fault flag per sample, shape ``(samples,)``, ``uint8`` as the C++
        simulator's result: 1 when the controller reported a fault at that sample, else 0.
    fuzzy_no_rule : numpy.ndarray
        The controller's ``fuzzy_no_rule`` status per sample, shape ``(samples,)``, ``int32``.
    samples : int
        Recorded samples (fewer than ``duration / Ts`` when the run diverged).
    diverged : bool
        The state left ``divergence_limit`` (or became non-finite); the run ended early.
    final_q, final_qd : numpy.ndarray
        The state at the end of the last period, shape ``(dof,)``.
    final_error : numpy.ndarray
        The reference at ``samples * Ts`` minus ``final_q`` [rad], shape ``(dof,)``.
    iae, ise, itae : numpy.ndarray
        Integrals of ``|e|``, ``e^2`` and ``t |e|`` of the error e = q_ref - q over the samples
        (trapezoid), shape ``(dof,)``.
    peak_torque : numpy.ndarray
        The largest ``|torque|`` [N m] per joint, shape ``(dof,)``.
    rms_torque : numpy.ndarray
        The RMS torque [N m], shape ``(dof,)``: ``sqrt(trapz(tau^2) / span)`` over the samples'
        span; for a single sample (no span), that sample's ``|tau|``.
    torque_total_variation : numpy.ndarray
        The sum of ``|torque_{k+1} - torque_k|`` [N m] per joint, shape ``(dof,)``.
    saturated_samples : int
        Samples with a saturated joint.
    fault_samples : int
        Samples with the fault flag.
    xml : str
        The MJCF text of the model that was run (left out of ``repr``). Default: ``""``.
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    q_ref: np.ndarray
    qd_ref: np.ndarray
    qdd_ref: np.ndarray
    torque: np.ndarray
    disturbance: np.ndarray
    saturated_mask: np.ndarray
    fault: np.ndarray
    fuzzy_no_rule: np.ndarray
    samples: int
    diverged: bool
    final_q: np.ndarray
    final_qd: np.ndarray
    final_error: np.ndarray
    iae: np.ndarray
    ise: np.ndarray
    itae: np.ndarray
    peak_torque: np.ndarray
    rms_torque: np.ndarray
    torque_total_variation: np.ndarray
    saturated_samples: int
    fault_samples: int
    xml: str = dataclasses.field(repr=False, default="")


def _vec(x: Any, n: int, name: str) -> np.ndarray:
    v = np.full(n, float(x)) if np.ndim(x) == 0 else np.asarray(x, dtype=float)
    if v.shape != (n,):
        raise ValueError(f"{name} needs {n} values, got shape {v.shape}")
    if not np.all(np.isfinite(v)):
        raise ValueError(f"{name} must be finite, got {v.tolist()}")
    return v


def _trapz(t: np.ndarray, y: np.ndarray) -> np.ndarray:
    if len(t) < 2:
        return np.zeros(y.shape[1])
    dt = np.diff(t)[:, None]
    return np.sum(0.5 * dt * (y[:-1] + y[1:]), axis=0)


def run_mujoco(
    arm,
    controller,
    reference,
    duration: float = 3.0,
    Ts: float = 1e-3,
    substeps: int = 10,
    q0: Any = None,
    qd0: Any = None,
    injection: str = "none",
    disturbance_sigma: Any = 0.0,
    disturbance_Tn: float = 1e-3,
    measurement_sigma_q: Any = 0.0,
    measurement_sigma_qd: Any = 0.0,
    seed: int = 0,
    divergence_limit: float = 1e3,
) -> MujocoResult:
    """One closed-loop run of our C++ ``controller`` against MuJoCo's model of ``arm``.

    The same loop as :func:`fuzzyarm.sim.simulate`: at t_k = k Ts the controller sees the
    true state (plus measurement noise) and the reference (plus a ``reference`` disturbance);
    its torque is held for one period while MuJoCo takes ``substeps`` RK4 steps of
    ``Ts / substeps`` (``ctrl`` set once per period; a ``torque`` disturbance is added at each
    substep, as in our simulator). Disturbance and measurement noise come from
    ``fuzzyarm._core.sim.band_limited_noise`` with our simulator's seeds and streams (0
    disturbance, 1 position, 2 velocity noise), so both plants see the same noise samples.

    This is the one place where Python steps a loop sample by sample: MuJoCo's Python API has
    no closed-loop callback into our C++ controller. It costs about 0.16 ms per control
    sample on the Pelican (0.5 s for a 3 s run, against 0.016 s for our C++ loop). The
    controller is copied; the caller's instance is not stepped. A state with ``|q|`` or
    ``|qd|`` above ``divergence_limit`` (or non-finite) ends the run early (``diverged``).

    Parameters
    ----------
    arm : fuzzyarm.models.Arm
        The plant, as MuJoCo models it (see :func:`mjcf`).
    controller : fuzzyarm.control.Controller
        The controller, for as many joints as ``arm``.
    reference : ``fuzzyarm._core.simulator.Reference2`` or ``Reference6``
        From :func:`fuzzyarm.sim.step`, :func:`fuzzyarm.sim.quintic` or
        :func:`fuzzyarm.sim.sinusoid`.
    duration : float, optional
        Simulated time [s]: ``round(duration / Ts)`` samples. Default: ``3.0``.
    Ts : float, optional
        Control period [s]. Default: ``1e-3``.
    substeps : int, optional
        MuJoCo RK4 steps per control period, >= 1. Default: ``10``.
    q0, qd0 : array_like or None, optional
        Initial joint positions [rad] and velocities [rad/s], shape ``(dof,)`` or one number for
        every joint. Default: ``None``, zeros.
    injection : str, optional
        Where the disturbance enters, one of :data:`fuzzyarm.sim.INJECTIONS`. Default: ``"none"``.
    disturbance_sigma : float or array_like, optional
        Disturbance standard deviation per joint ([N m] or [rad]), >= 0. Default: ``0.0``.
    disturbance_Tn : float, optional
        Hold time of the disturbance samples [s]. Default: ``1e-3``.
    measurement_sigma_q : float or array_like, optional
        Position measurement noise per joint [rad], >= 0, held for one period. Default: ``0.0``.
    measurement_sigma_qd : float or array_like, optional
        Velocity measurement noise per joint [rad/s], >= 0, held for one period. Default:
        ``0.0``.
    seed : int, optional
        Seed of the noise streams. Default: ``0``.
    divergence_limit : float, optional
        ``|q|`` or ``|qd|`` beyond it ends the run. Default: ``1e3``.

    Returns
    -------
    fuzzyarm.sim.mujoco.MujocoResult
        The recorded run and its summary.

    Raises
    ------
    ValueError
        ``duration``, ``Ts`` or ``disturbance_Tn`` not positive and finite, ``substeps`` not an
        integer >= 1, an unknown ``injection``, ``divergence_limit`` not positive, a controller
        for another number of joints, a vector of the wrong length, non-finite or (a sigma)
        negative, or an arm that :func:`mjcf` or MuJoCo refuses.
    """
    if not (math.isfinite(duration) and duration > 0):
        raise ValueError(f"duration must be positive and finite, got {duration}")
    if not (math.isfinite(Ts) and Ts > 0):
        raise ValueError(f"Ts must be positive and finite, got {Ts}")
    if int(substeps) != substeps or substeps < 1:
        raise ValueError(f"substeps must be an integer >= 1, got {substeps}")
    substeps = int(substeps)
    if injection not in INJECTIONS:
        raise ValueError(f"injection is {injection!r}; choose one of {', '.join(INJECTIONS)}")
    if not (math.isfinite(disturbance_Tn) and disturbance_Tn > 0):
        raise ValueError(f"disturbance_Tn must be positive and finite, got {disturbance_Tn}")
    if not divergence_limit > 0:
        raise ValueError(f"divergence_limit must be positive, got {divergence_limit}")
    n = int(arm.dof)
    if int(controller.dof) != n:
        raise ValueError(f"the controller has {controller.dof} joints but the arm has {n}")
    sig_d = _vec(disturbance_sigma, n, "disturbance_sigma")
    sig_q = _vec(measurement_sigma_q, n, "measurement_sigma_q")
    sig_qd = _vec(measurement_sigma_qd, n, "measurement_sigma_qd")
    for name, s in (
        ("disturbance_sigma", sig_d),
        ("measurement_sigma_q", sig_q),
        ("measurement_sigma_qd", sig_qd),
    ):
        if np.any(s < 0):
            raise ValueError(f"{name} must be >= 0, got {s.tolist()}")
    q = np.zeros(n) if q0 is None else _vec(q0, n, "q0")
    qd = np.zeros(n) if qd0 is None else _vec(qd0, n, "qd0")

    h = Ts / substeps
    xml = mjcf(arm, h)
    try:
        model = mujoco.MjModel.from_xml_string(xml)
    except Exception as err:
        raise ValueError(f"MuJoCo rejected the model of this arm: {err}") from None
    data = mujoco.MjData(model)
    data.qpos[:] = q
    data.qvel[:] = qd
    mujoco.mj_forward(model, data)

    steps = int(round(duration / Ts))
    times = np.arange(steps, dtype=float) * Ts
    noise = _core.sim.band_limited_noise
    zeros = np.zeros((steps, n))
    d_ref = noise(times, disturbance_Tn, sig_d, None, int(seed), 0) if injection == "reference" else zeros
    if injection == "torque":  # read at every substep t_k + j h, as our simulator does
        sub_t = (times[:, None] + np.arange(substeps, dtype=float)[None, :] * h).ravel()
        d_tau = noise(sub_t, disturbance_Tn, sig_d, None, int(seed), 0).reshape(steps, substeps, n)
    else:
        d_tau = None
    measure = bool(np.any(sig_q) or np.any(sig_qd))
    n_q = noise(times, Ts, sig_q, None, int(seed), 1) if measure else zeros
    n_qd = noise(times, Ts, sig_qd, None, int(seed), 2) if measure else zeros

    ctl = controller.copy()
    ctl.reset(q, qd)
    rec = {
        k: np.zeros((steps, n)) for k in ("q", "qd", "q_ref", "qd_ref", "qdd_ref", "torque", "disturbance")
    }
    sat = np.zeros(steps, dtype=np.uint32)
    fault = np.zeros(steps, dtype=np.uint8)
    no_rule = np.zeros(steps, dtype=np.int32)
    samples, diverged = 0, False
    for k in range(steps):
        t = times[k]
        q_d, qd_d, qdd_d = (np.asarray(x, dtype=float) for x in reference.at(t))
        q = data.qpos.copy()
        qd = data.qvel.copy()
        tau = np.asarray(ctl.update(q + n_q[k], qd + n_qd[k], q_d + d_ref[k], qd_d, qdd_d), dtype=float)
        status = ctl.status
        rec["q"][k], rec["qd"][k], rec["torque"][k] = q, qd, tau
        rec["q_ref"][k], rec["qd_ref"][k], rec["qdd_ref"][k] = q_d, qd_d, qdd_d
        rec["disturbance"][k] = d_tau[k, 0] if d_tau is not None else d_ref[k]
        sat[k], fault[k], no_rule[k] = status["saturated_mask"], status["fault"], status["fuzzy_no_rule"]
        samples = k + 1
        if d_tau is None:
            data.ctrl[:] = tau
            mujoco.mj_step(model, data, substeps)
        else:
            for j in range(substeps):
                data.ctrl[:] = tau + d_tau[k, j]
                mujoco.mj_step(model, data)
        state = np.concatenate([data.qpos, data.qvel])
        if not np.all(np.abs(state) <= divergence_limit):
            diverged = True
            break
    for key in rec:
        rec[key] = rec[key][:samples]
    t_rec = times[:samples]
    abs_err = np.abs(rec["q_ref"] - rec["q"])
    tau_rec = rec["torque"]
    final_q, final_qd = data.qpos.copy(), data.qvel.copy()
    if samples > 1:
        rms_torque = np.sqrt(_trapz(t_rec, tau_rec**2) / (t_rec[-1] - t_rec[0]))
    else:  # one sample, no span to average over: its RMS is its own |tau|
        rms_torque = np.sqrt(np.sum(tau_rec**2, axis=0))
    return MujocoResult(
        t=t_rec,
        **rec,
        saturated_mask=sat[:samples],
        fault=fault[:samples],
        fuzzy_no_rule=no_rule[:samples],
        samples=samples,
        diverged=diverged,
        final_q=final_q,
        final_qd=final_qd,
        final_error=np.asarray(reference.at(samples * Ts)[0], dtype=float) - final_q,
        iae=_trapz(t_rec, abs_err),
        ise=_trapz(t_rec, abs_err**2),
        itae=_trapz(t_rec, (t_rec - t_rec[0])[:, None] * abs_err),
        peak_torque=np.max(np.abs(tau_rec), axis=0),
        rms_torque=rms_torque,
        torque_total_variation=np.sum(np.abs(np.diff(tau_rec, axis=0)), axis=0),
        saturated_samples=int(np.count_nonzero(sat[:samples])),
        fault_samples=int(np.count_nonzero(fault[:samples])),
        xml=xml,
    )


def simulate_mujoco(plant, controller, reference, duration: float = 3.0, **options) -> MujocoResult:
    """:func:`run_mujoco` under :func:`fuzzyarm.sim.simulate`'s signature.

    ``plant`` first; options ``Ts, substeps, q0, qd0, injection, disturbance_sigma,
    disturbance_Tn, measurement_sigma_q, measurement_sigma_qd, seed, divergence_limit``;
    ``record`` is accepted and ignored: everything is recorded. This is what ``fuzzyarm
    reproduce --plant mujoco`` calls.

    Parameters
    ----------
    plant : fuzzyarm.models.Arm
        The plant, as MuJoCo models it (see :func:`mjcf`).
    controller : fuzzyarm.control.Controller
        The controller, for as many joints as ``plant``.
    reference : ``fuzzyarm._core.simulator.Reference2`` or ``Reference6``
        From :func:`fuzzyarm.sim.step`, :func:`fuzzyarm.sim.quintic` or
        :func:`fuzzyarm.sim.sinusoid`.
    duration : float, optional
        Simulated time [s]. Default: ``3.0``.
    **options : dict
        The keywords of :func:`run_mujoco` after ``duration`` (and ``record``, ignored).

    Returns
    -------
    fuzzyarm.sim.mujoco.MujocoResult
        The recorded run and its summary.

    Raises
    ------
    ValueError
        As :func:`run_mujoco`.
    TypeError
        An unknown option.
    """
    options.pop("record", None)
    return run_mujoco(plant, controller, reference, duration, **options)
