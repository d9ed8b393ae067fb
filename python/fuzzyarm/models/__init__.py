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

from .arms import (
    Arm,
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
from .factories import (
    ROBOT_TIPS,
    ROBOT_URDFS,
    panda,
    pelican,
    pelican_chain,
    puma560,
    serial_chain,
    two_link,
    ur5,
)
from .header import to_header
from .urdf_in import UrdfChain, from_urdf, read_urdf
from .urdf_out import PRISMATIC_RANGE, REVOLUTE_RANGE, VELOCITY_LIMIT, to_urdf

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
