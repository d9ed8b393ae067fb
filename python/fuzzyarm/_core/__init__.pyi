"""
fuzzyarm C++ core
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
from . import fuzzy
from . import control
from . import sim
from . import simulator
__all__: list[str] = ['Arm2', 'Arm6', 'Arm7', 'ArmAny', 'BOUND_DOFS', 'DHParameters', 'ErrorKind', 'JointFriction', 'JointType', 'LinkInertia', 'MAX_JOINTS', 'TwoLinkParameters', 'control', 'fuzzy', 'pelican', 'pelican_chain', 'puma560', 'sim', 'simulator']
class ErrorKind:
    """
    What went wrong, as an Error of the C++ core says it: the `kind` attribute of the ValueError (MemoryError for out_of_memory) raised for it. Argument checks of the bindings and of the Python layer (types, shapes, names) carry none.
    
    Members:
    
      none
    
      invalid_value
    
      size_mismatch
    
      parse_error
    
      limit_exceeded
    
      unsupported
    
      system_call
    
      deadline_missed
    
      out_of_memory
    """
    __members__: typing.ClassVar[dict[str, ErrorKind]]
    deadline_missed: typing.ClassVar[ErrorKind]
    invalid_value: typing.ClassVar[ErrorKind]
    limit_exceeded: typing.ClassVar[ErrorKind]
    none: typing.ClassVar[ErrorKind]
    out_of_memory: typing.ClassVar[ErrorKind]
    parse_error: typing.ClassVar[ErrorKind]
    size_mismatch: typing.ClassVar[ErrorKind]
    system_call: typing.ClassVar[ErrorKind]
    unsupported: typing.ClassVar[ErrorKind]
    @typing.overload
    def __eq__(self, other: ErrorKind) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: ErrorKind) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class JointType:
    """
    Members:
    
      Revolute
    
      Prismatic
    """
    Prismatic: typing.ClassVar[JointType]
    Revolute: typing.ClassVar[JointType]
    __members__: typing.ClassVar[dict[str, JointType]]
    @typing.overload
    def __eq__(self, other: JointType) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: JointType) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class DHParameters:
    """
    One standard-DH row (eqs. 5-10); q adds to theta or d.
    """
    def __init__(self, theta_offset: typing.Any = 0.0, d: typing.Any = 0.0, a: typing.Any = 0.0, alpha: typing.Any = 0.0, type: typing.Any = JointType.Revolute) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def a(self) -> float:
        ...
    @property
    def alpha(self) -> float:
        ...
    @property
    def d(self) -> float:
        ...
    @property
    def theta_offset(self) -> float:
        ...
    @property
    def type(self) -> JointType:
        ...
class LinkInertia:
    """
    Mass (kg), centre of mass (m, shape (3,)) and inertia about it (kg m^2, shape (3, 3)), both in the link's own DH frame (Corke's convention).
    """
    def __init__(self, mass: typing.Any, com: typing.Any, inertia: typing.Any) -> None:
        ...
    @property
    def com(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        ...
    @property
    def mass(self) -> float:
        ...
class JointFriction:
    """
    tau_f = viscous*qd + coulomb*tanh(qd/velocity_scale); all >= 0 (velocity_scale > 0).
    """
    def __init__(self, viscous: typing.Any = 0.0, coulomb: typing.Any = 0.0, velocity_scale: typing.Any = 0.01) -> None:
        ...
    @property
    def coulomb(self) -> float:
        ...
    @property
    def velocity_scale(self) -> float:
        ...
    @property
    def viscous(self) -> float:
        ...
class TwoLinkParameters:
    """
    Planar two-link arm of Kelly, Santibanez, Loria (2005): q = 0 hangs down, gravity g along base +x.
    """
    def __init__(self, m1: typing.Any, m2: typing.Any, l1: typing.Any, l2: typing.Any, lc1: typing.Any, lc2: typing.Any, I1: typing.Any, I2: typing.Any, g: typing.Any = 9.81, torque_limits: typing.Any = [150.0, 15.0], friction: typing.Any = None) -> None:
        ...
    @property
    def I1(self) -> float:
        ...
    @property
    def I2(self) -> float:
        ...
    @property
    def friction(self) -> list[JointFriction]:
        ...
    @property
    def g(self) -> float:
        ...
    @property
    def l1(self) -> float:
        ...
    @property
    def l2(self) -> float:
        ...
    @property
    def lc1(self) -> float:
        ...
    @property
    def lc2(self) -> float:
        ...
    @property
    def m1(self) -> float:
        ...
    @property
    def m2(self) -> float:
        ...
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
class Arm2:
    """
    Immutable 2-joint arm: M(q) qdd + N(q, qd) = tau (eq. 1). Vectors are float arrays of shape (2,). Make one with serial_chain() or two_link() or fuzzyarm.models.
    """
    dof: typing.ClassVar[int] = 2
    @staticmethod
    def from_joints(placements: typing.Any, axes: typing.Any, types: collections.abc.Sequence[JointType], tool: typing.Any, links: collections.abc.Sequence[LinkInertia], gravity: typing.Any, torque_limits: typing.Any, friction: typing.Any = None) -> Arm2:
        """
        Chain of URDF-style joints: placements (N, 4, 4), joint i's frame in link i-1's (the base's for i = 0) at q = 0 (a URDF <origin>); axes (N, 3), each joint's axis in its own frame (any non-zero length); types, JointType per joint; tool (4, 4), the tool frame in the last link's frame; links, each link's inertia in its joint's frame. No fixed joints: merge them first (fuzzyarm.models.from_urdf does).
        """
    @staticmethod
    def serial_chain(dh_rows: collections.abc.Sequence[DHParameters], links: collections.abc.Sequence[LinkInertia], gravity: typing.Any, torque_limits: typing.Any, friction: typing.Any = None) -> Arm2:
        """
        General standard-DH chain (eqs. 5-10): recursive Newton-Euler for N(q, qd) and tau, composite rigid bodies for M(q). gravity: gravitational acceleration in the base frame, shape (3,).
        """
    @staticmethod
    def two_link(params: TwoLinkParameters) -> Arm2:
        """
        Closed-form planar two-link arm (eq. 2 written out, Kelly et al. 2005).
        """
    def __repr__(self) -> str:
        ...
    def centrifugal_matrix(self, q: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        """
        C(q) of eq. 2, shape (N, N); column j multiplies qd_j^2.
        """
    def coriolis_centrifugal(self, q: typing.Any, qd: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        B(q)[qd qd] + C(q)[qd^2] of eq. 2, shape (N,); stacks of shape (k, N) give (k, N).
        """
    def coriolis_matrix(self, q: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        B(q) of eq. 2, shape (N, N(N-1)/2); columns multiply qd_j qd_k for j < k in row-major order.
        """
    def dynamics_terms_batch(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qdd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> dict:
        """
        The terms of eq. 1 for n samples, looped in C++ (GIL released): q, qd, qdd of shape (n, N) give a dict of (n, N) arrays: inertial = M(q) qdd, coriolis_centrifugal = B(q)[qd qd] + C(q)[qd^2] (eq. 2), gravity = G(q), friction = F(qd); their sum is the inverse dynamics.
        """
    def end_effector_pose(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        T_N^0 of eq. 10: the last DH frame in the base frame, shape (4, 4); a stack (k, N) gives (k, 4, 4).
        """
    def forward_dynamics(self, q: typing.Any, qd: typing.Any, tau: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        qdd = M^-1 (tau - N) (eq. 3, LDLT solve), shape (N,). ValueError where M(q) is singular or ill-conditioned (smallest LDLT pivot below 1e-10 of M's largest diagonal entry) or qdd is not finite. Stacks (k, N) give (k, N), looped in C++ without the GIL; the error names the row.
        """
    def friction(self, qd: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Joint friction viscous*qd + coulomb*tanh(qd/velocity_scale), shape (N,); zero unless set; a stack (k, N) gives (k, N).
        """
    def gravity(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        G(q) of eq. 2, shape (N,): the torque that holds the arm still; a stack (k, N) gives (k, N).
        """
    def header_source(self, ident: str) -> str:
        """
        C++ header that rebuilds this arm with Arm::from_joints (namespace fuzzyarm_generated::<ident>, make<S>()), for builds with no URDF parser; see fuzzyarm.models.to_header.
        """
    def inverse_dynamics(self, q: typing.Any, qd: typing.Any, qdd: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        tau = M(q) qdd + N(q, qd) (eq. 1), shape (N,); stacks (k, N) give (k, N), looped in C++ without the GIL (like the Robotics Toolbox's rne(Q, QD, QDD)).
        """
    def jacobian(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Geometric Jacobian of the last DH frame in the base frame, shape (6, N): linear rows 0-2, angular 3-5; a stack (k, N) gives (k, 6, N).
        """
    def kinetic_energy(self, q: typing.Any, qd: typing.Any) -> float:
        """
        1/2 qd^T M(q) qd (J).
        """
    def link_poses(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        T_i^0 for i = 1..N (eq. 10), shape (N, 4, 4).
        """
    def mass_matrix(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        M(q) of eq. 1, shape (N, N), symmetric positive definite. A stack q of shape (k, N) gives shape (k, N, N), looped in C++ without the GIL.
        """
    def nonlinear_effects(self, q: typing.Any, qd: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        N(q, qd) of eq. 1 = B[qd qd] + C[qd^2] + G + friction, shape (N,); stacks (k, N) give (k, N), looped in C++ without the GIL.
        """
    def potential_energy(self, q: typing.Any) -> float:
        """
        -sum m_i g . c_i(q) (J), zero with every centre of mass at the base origin.
        """
    def rk4_step(self, q: typing.Any, qd: typing.Any, tau: typing.Any, dt: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]]:
        """
        One fixed-step RK4 step of eq. 3 under constant tau; returns (q, qd). ValueError where M(q) is singular or the result is not finite (never a silent NaN).
        """
    def with_friction(self, friction: typing.Any) -> Arm2:
        """
        Copy with the given per-joint JointFriction list.
        """
    def with_scaled_inertia(self, mass_scale: typing.Any) -> Arm2:
        """
        Copy with every mass and inertia tensor multiplied by mass_scale.
        """
    def with_tip_payload(self, mass: typing.Any) -> Arm2:
        """
        Copy with a point mass (kg) at the origin of the last DH frame.
        """
    @property
    def dh_rows(self) -> typing.Any:
        """
        The DH rows the arm was built from, or None for an arm built from joints (from_joints).
        """
    @property
    def gravity_vector(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def is_closed_form(self) -> bool:
        ...
    @property
    def joint_friction(self) -> list[JointFriction]:
        ...
    @property
    def joint_inertias(self) -> list[LinkInertia]:
        """
        Each link's inertia in its joint's frame (the frames of joint_placements).
        """
    @property
    def joint_placements(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (N, 4, 4): joint i's frame in joint i-1's (the base's for i = 0) at q = 0, as the dynamics hold it: every joint turns about or slides along its local +z. With joint_types, joint_inertias and tool_pose, the whole chain (what to_urdf writes).
        """
    @property
    def joint_types(self) -> list[JointType]:
        ...
    @property
    def links(self) -> list[LinkInertia]:
        ...
    @property
    def tool_pose(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        (4, 4): the tool frame (end_effector_pose's) in the last joint's frame of joint_placements.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def two_link_parameters(self) -> typing.Any:
        ...
class Arm6:
    """
    Immutable 6-joint arm: M(q) qdd + N(q, qd) = tau (eq. 1). Vectors are float arrays of shape (6,). Make one with serial_chain() or fuzzyarm.models.
    """
    dof: typing.ClassVar[int] = 6
    @staticmethod
    def from_joints(placements: typing.Any, axes: typing.Any, types: collections.abc.Sequence[JointType], tool: typing.Any, links: collections.abc.Sequence[LinkInertia], gravity: typing.Any, torque_limits: typing.Any, friction: typing.Any = None) -> Arm6:
        """
        Chain of URDF-style joints: placements (N, 4, 4), joint i's frame in link i-1's (the base's for i = 0) at q = 0 (a URDF <origin>); axes (N, 3), each joint's axis in its own frame (any non-zero length); types, JointType per joint; tool (4, 4), the tool frame in the last link's frame; links, each link's inertia in its joint's frame. No fixed joints: merge them first (fuzzyarm.models.from_urdf does).
        """
    @staticmethod
    def serial_chain(dh_rows: collections.abc.Sequence[DHParameters], links: collections.abc.Sequence[LinkInertia], gravity: typing.Any, torque_limits: typing.Any, friction: typing.Any = None) -> Arm6:
        """
        General standard-DH chain (eqs. 5-10): recursive Newton-Euler for N(q, qd) and tau, composite rigid bodies for M(q). gravity: gravitational acceleration in the base frame, shape (3,).
        """
    def __repr__(self) -> str:
        ...
    def centrifugal_matrix(self, q: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        """
        C(q) of eq. 2, shape (N, N); column j multiplies qd_j^2.
        """
    def coriolis_centrifugal(self, q: typing.Any, qd: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        B(q)[qd qd] + C(q)[qd^2] of eq. 2, shape (N,); stacks of shape (k, N) give (k, N).
        """
    def coriolis_matrix(self, q: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 15]"]:
        """
        B(q) of eq. 2, shape (N, N(N-1)/2); columns multiply qd_j qd_k for j < k in row-major order.
        """
    def dynamics_terms_batch(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qdd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> dict:
        """
        The terms of eq. 1 for n samples, looped in C++ (GIL released): q, qd, qdd of shape (n, N) give a dict of (n, N) arrays: inertial = M(q) qdd, coriolis_centrifugal = B(q)[qd qd] + C(q)[qd^2] (eq. 2), gravity = G(q), friction = F(qd); their sum is the inverse dynamics.
        """
    def end_effector_pose(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        T_N^0 of eq. 10: the last DH frame in the base frame, shape (4, 4); a stack (k, N) gives (k, 4, 4).
        """
    def forward_dynamics(self, q: typing.Any, qd: typing.Any, tau: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        qdd = M^-1 (tau - N) (eq. 3, LDLT solve), shape (N,). ValueError where M(q) is singular or ill-conditioned (smallest LDLT pivot below 1e-10 of M's largest diagonal entry) or qdd is not finite. Stacks (k, N) give (k, N), looped in C++ without the GIL; the error names the row.
        """
    def friction(self, qd: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Joint friction viscous*qd + coulomb*tanh(qd/velocity_scale), shape (N,); zero unless set; a stack (k, N) gives (k, N).
        """
    def gravity(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        G(q) of eq. 2, shape (N,): the torque that holds the arm still; a stack (k, N) gives (k, N).
        """
    def header_source(self, ident: str) -> str:
        """
        C++ header that rebuilds this arm with Arm::from_joints (namespace fuzzyarm_generated::<ident>, make<S>()), for builds with no URDF parser; see fuzzyarm.models.to_header.
        """
    def inverse_dynamics(self, q: typing.Any, qd: typing.Any, qdd: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        tau = M(q) qdd + N(q, qd) (eq. 1), shape (N,); stacks (k, N) give (k, N), looped in C++ without the GIL (like the Robotics Toolbox's rne(Q, QD, QDD)).
        """
    def jacobian(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Geometric Jacobian of the last DH frame in the base frame, shape (6, N): linear rows 0-2, angular 3-5; a stack (k, N) gives (k, 6, N).
        """
    def kinetic_energy(self, q: typing.Any, qd: typing.Any) -> float:
        """
        1/2 qd^T M(q) qd (J).
        """
    def link_poses(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        T_i^0 for i = 1..N (eq. 10), shape (N, 4, 4).
        """
    def mass_matrix(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        M(q) of eq. 1, shape (N, N), symmetric positive definite. A stack q of shape (k, N) gives shape (k, N, N), looped in C++ without the GIL.
        """
    def nonlinear_effects(self, q: typing.Any, qd: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        N(q, qd) of eq. 1 = B[qd qd] + C[qd^2] + G + friction, shape (N,); stacks (k, N) give (k, N), looped in C++ without the GIL.
        """
    def potential_energy(self, q: typing.Any) -> float:
        """
        -sum m_i g . c_i(q) (J), zero with every centre of mass at the base origin.
        """
    def rk4_step(self, q: typing.Any, qd: typing.Any, tau: typing.Any, dt: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]]:
        """
        One fixed-step RK4 step of eq. 3 under constant tau; returns (q, qd). ValueError where M(q) is singular or the result is not finite (never a silent NaN).
        """
    def with_friction(self, friction: typing.Any) -> Arm6:
        """
        Copy with the given per-joint JointFriction list.
        """
    def with_scaled_inertia(self, mass_scale: typing.Any) -> Arm6:
        """
        Copy with every mass and inertia tensor multiplied by mass_scale.
        """
    def with_tip_payload(self, mass: typing.Any) -> Arm6:
        """
        Copy with a point mass (kg) at the origin of the last DH frame.
        """
    @property
    def dh_rows(self) -> typing.Any:
        """
        The DH rows the arm was built from, or None for an arm built from joints (from_joints).
        """
    @property
    def gravity_vector(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def is_closed_form(self) -> bool:
        ...
    @property
    def joint_friction(self) -> list[JointFriction]:
        ...
    @property
    def joint_inertias(self) -> list[LinkInertia]:
        """
        Each link's inertia in its joint's frame (the frames of joint_placements).
        """
    @property
    def joint_placements(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (N, 4, 4): joint i's frame in joint i-1's (the base's for i = 0) at q = 0, as the dynamics hold it: every joint turns about or slides along its local +z. With joint_types, joint_inertias and tool_pose, the whole chain (what to_urdf writes).
        """
    @property
    def joint_types(self) -> list[JointType]:
        ...
    @property
    def links(self) -> list[LinkInertia]:
        ...
    @property
    def tool_pose(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        (4, 4): the tool frame (end_effector_pose's) in the last joint's frame of joint_placements.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
class Arm7:
    """
    Immutable 7-joint arm: M(q) qdd + N(q, qd) = tau (eq. 1). Vectors are float arrays of shape (7,). Make one with serial_chain() or fuzzyarm.models.
    """
    dof: typing.ClassVar[int] = 7
    @staticmethod
    def from_joints(placements: typing.Any, axes: typing.Any, types: collections.abc.Sequence[JointType], tool: typing.Any, links: collections.abc.Sequence[LinkInertia], gravity: typing.Any, torque_limits: typing.Any, friction: typing.Any = None) -> Arm7:
        """
        Chain of URDF-style joints: placements (N, 4, 4), joint i's frame in link i-1's (the base's for i = 0) at q = 0 (a URDF <origin>); axes (N, 3), each joint's axis in its own frame (any non-zero length); types, JointType per joint; tool (4, 4), the tool frame in the last link's frame; links, each link's inertia in its joint's frame. No fixed joints: merge them first (fuzzyarm.models.from_urdf does).
        """
    @staticmethod
    def serial_chain(dh_rows: collections.abc.Sequence[DHParameters], links: collections.abc.Sequence[LinkInertia], gravity: typing.Any, torque_limits: typing.Any, friction: typing.Any = None) -> Arm7:
        """
        General standard-DH chain (eqs. 5-10): recursive Newton-Euler for N(q, qd) and tau, composite rigid bodies for M(q). gravity: gravitational acceleration in the base frame, shape (3,).
        """
    def __repr__(self) -> str:
        ...
    def centrifugal_matrix(self, q: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 7]"]:
        """
        C(q) of eq. 2, shape (N, N); column j multiplies qd_j^2.
        """
    def coriolis_centrifugal(self, q: typing.Any, qd: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        B(q)[qd qd] + C(q)[qd^2] of eq. 2, shape (N,); stacks of shape (k, N) give (k, N).
        """
    def coriolis_matrix(self, q: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 21]"]:
        """
        B(q) of eq. 2, shape (N, N(N-1)/2); columns multiply qd_j qd_k for j < k in row-major order.
        """
    def dynamics_terms_batch(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qdd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> dict:
        """
        The terms of eq. 1 for n samples, looped in C++ (GIL released): q, qd, qdd of shape (n, N) give a dict of (n, N) arrays: inertial = M(q) qdd, coriolis_centrifugal = B(q)[qd qd] + C(q)[qd^2] (eq. 2), gravity = G(q), friction = F(qd); their sum is the inverse dynamics.
        """
    def end_effector_pose(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        T_N^0 of eq. 10: the last DH frame in the base frame, shape (4, 4); a stack (k, N) gives (k, 4, 4).
        """
    def forward_dynamics(self, q: typing.Any, qd: typing.Any, tau: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        qdd = M^-1 (tau - N) (eq. 3, LDLT solve), shape (N,). ValueError where M(q) is singular or ill-conditioned (smallest LDLT pivot below 1e-10 of M's largest diagonal entry) or qdd is not finite. Stacks (k, N) give (k, N), looped in C++ without the GIL; the error names the row.
        """
    def friction(self, qd: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Joint friction viscous*qd + coulomb*tanh(qd/velocity_scale), shape (N,); zero unless set; a stack (k, N) gives (k, N).
        """
    def gravity(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        G(q) of eq. 2, shape (N,): the torque that holds the arm still; a stack (k, N) gives (k, N).
        """
    def header_source(self, ident: str) -> str:
        """
        C++ header that rebuilds this arm with Arm::from_joints (namespace fuzzyarm_generated::<ident>, make<S>()), for builds with no URDF parser; see fuzzyarm.models.to_header.
        """
    def inverse_dynamics(self, q: typing.Any, qd: typing.Any, qdd: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        tau = M(q) qdd + N(q, qd) (eq. 1), shape (N,); stacks (k, N) give (k, N), looped in C++ without the GIL (like the Robotics Toolbox's rne(Q, QD, QDD)).
        """
    def jacobian(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Geometric Jacobian of the last DH frame in the base frame, shape (6, N): linear rows 0-2, angular 3-5; a stack (k, N) gives (k, 6, N).
        """
    def kinetic_energy(self, q: typing.Any, qd: typing.Any) -> float:
        """
        1/2 qd^T M(q) qd (J).
        """
    def link_poses(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        T_i^0 for i = 1..N (eq. 10), shape (N, 4, 4).
        """
    def mass_matrix(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        M(q) of eq. 1, shape (N, N), symmetric positive definite. A stack q of shape (k, N) gives shape (k, N, N), looped in C++ without the GIL.
        """
    def nonlinear_effects(self, q: typing.Any, qd: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        N(q, qd) of eq. 1 = B[qd qd] + C[qd^2] + G + friction, shape (N,); stacks (k, N) give (k, N), looped in C++ without the GIL.
        """
    def potential_energy(self, q: typing.Any) -> float:
        """
        -sum m_i g . c_i(q) (J), zero with every centre of mass at the base origin.
        """
    def rk4_step(self, q: typing.Any, qd: typing.Any, tau: typing.Any, dt: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]]:
        """
        One fixed-step RK4 step of eq. 3 under constant tau; returns (q, qd). ValueError where M(q) is singular or the result is not finite (never a silent NaN).
        """
    def with_friction(self, friction: typing.Any) -> Arm7:
        """
        Copy with the given per-joint JointFriction list.
        """
    def with_scaled_inertia(self, mass_scale: typing.Any) -> Arm7:
        """
        Copy with every mass and inertia tensor multiplied by mass_scale.
        """
    def with_tip_payload(self, mass: typing.Any) -> Arm7:
        """
        Copy with a point mass (kg) at the origin of the last DH frame.
        """
    @property
    def dh_rows(self) -> typing.Any:
        """
        The DH rows the arm was built from, or None for an arm built from joints (from_joints).
        """
    @property
    def gravity_vector(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def is_closed_form(self) -> bool:
        ...
    @property
    def joint_friction(self) -> list[JointFriction]:
        ...
    @property
    def joint_inertias(self) -> list[LinkInertia]:
        """
        Each link's inertia in its joint's frame (the frames of joint_placements).
        """
    @property
    def joint_placements(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (N, 4, 4): joint i's frame in joint i-1's (the base's for i = 0) at q = 0, as the dynamics hold it: every joint turns about or slides along its local +z. With joint_types, joint_inertias and tool_pose, the whole chain (what to_urdf writes).
        """
    @property
    def joint_types(self) -> list[JointType]:
        ...
    @property
    def links(self) -> list[LinkInertia]:
        ...
    @property
    def tool_pose(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        (4, 4): the tool frame (end_effector_pose's) in the last joint's frame of joint_placements.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
class ArmAny:
    """
    Immutable N-joint arm (any N from 1 to 12): M(q) qdd + N(q, qd) = tau (eq. 1). Vectors are float arrays of shape (N,). Make one with serial_chain() or fuzzyarm.models.
    """
    @staticmethod
    def from_joints(placements: typing.Any, axes: typing.Any, types: collections.abc.Sequence[JointType], tool: typing.Any, links: collections.abc.Sequence[LinkInertia], gravity: typing.Any, torque_limits: typing.Any, friction: typing.Any = None) -> ArmAny:
        """
        Chain of URDF-style joints: placements (N, 4, 4), joint i's frame in link i-1's (the base's for i = 0) at q = 0 (a URDF <origin>); axes (N, 3), each joint's axis in its own frame (any non-zero length); types, JointType per joint; tool (4, 4), the tool frame in the last link's frame; links, each link's inertia in its joint's frame. No fixed joints: merge them first (fuzzyarm.models.from_urdf does).
        """
    @staticmethod
    def serial_chain(dh_rows: collections.abc.Sequence[DHParameters], links: collections.abc.Sequence[LinkInertia], gravity: typing.Any, torque_limits: typing.Any, friction: typing.Any = None) -> ArmAny:
        """
        General standard-DH chain (eqs. 5-10): recursive Newton-Euler for N(q, qd) and tau, composite rigid bodies for M(q). gravity: gravitational acceleration in the base frame, shape (3,).
        """
    def __repr__(self) -> str:
        ...
    def centrifugal_matrix(self, q: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        C(q) of eq. 2, shape (N, N); column j multiplies qd_j^2.
        """
    def coriolis_centrifugal(self, q: typing.Any, qd: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        B(q)[qd qd] + C(q)[qd^2] of eq. 2, shape (N,); stacks of shape (k, N) give (k, N).
        """
    def coriolis_matrix(self, q: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        B(q) of eq. 2, shape (N, N(N-1)/2); columns multiply qd_j qd_k for j < k in row-major order.
        """
    def dynamics_terms_batch(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qdd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> dict:
        """
        The terms of eq. 1 for n samples, looped in C++ (GIL released): q, qd, qdd of shape (n, N) give a dict of (n, N) arrays: inertial = M(q) qdd, coriolis_centrifugal = B(q)[qd qd] + C(q)[qd^2] (eq. 2), gravity = G(q), friction = F(qd); their sum is the inverse dynamics.
        """
    def end_effector_pose(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        T_N^0 of eq. 10: the last DH frame in the base frame, shape (4, 4); a stack (k, N) gives (k, 4, 4).
        """
    def forward_dynamics(self, q: typing.Any, qd: typing.Any, tau: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        qdd = M^-1 (tau - N) (eq. 3, LDLT solve), shape (N,). ValueError where M(q) is singular or ill-conditioned (smallest LDLT pivot below 1e-10 of M's largest diagonal entry) or qdd is not finite. Stacks (k, N) give (k, N), looped in C++ without the GIL; the error names the row.
        """
    def friction(self, qd: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Joint friction viscous*qd + coulomb*tanh(qd/velocity_scale), shape (N,); zero unless set; a stack (k, N) gives (k, N).
        """
    def gravity(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        G(q) of eq. 2, shape (N,): the torque that holds the arm still; a stack (k, N) gives (k, N).
        """
    def header_source(self, ident: str) -> str:
        """
        C++ header that rebuilds this arm with Arm::from_joints (namespace fuzzyarm_generated::<ident>, make<S>()), for builds with no URDF parser; see fuzzyarm.models.to_header.
        """
    def inverse_dynamics(self, q: typing.Any, qd: typing.Any, qdd: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        tau = M(q) qdd + N(q, qd) (eq. 1), shape (N,); stacks (k, N) give (k, N), looped in C++ without the GIL (like the Robotics Toolbox's rne(Q, QD, QDD)).
        """
    def jacobian(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Geometric Jacobian of the last DH frame in the base frame, shape (6, N): linear rows 0-2, angular 3-5; a stack (k, N) gives (k, 6, N).
        """
    def kinetic_energy(self, q: typing.Any, qd: typing.Any) -> float:
        """
        1/2 qd^T M(q) qd (J).
        """
    def link_poses(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        T_i^0 for i = 1..N (eq. 10), shape (N, 4, 4).
        """
    def mass_matrix(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        M(q) of eq. 1, shape (N, N), symmetric positive definite. A stack q of shape (k, N) gives shape (k, N, N), looped in C++ without the GIL.
        """
    def nonlinear_effects(self, q: typing.Any, qd: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        N(q, qd) of eq. 1 = B[qd qd] + C[qd^2] + G + friction, shape (N,); stacks (k, N) give (k, N), looped in C++ without the GIL.
        """
    def potential_energy(self, q: typing.Any) -> float:
        """
        -sum m_i g . c_i(q) (J), zero with every centre of mass at the base origin.
        """
    def rk4_step(self, q: typing.Any, qd: typing.Any, tau: typing.Any, dt: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        """
        One fixed-step RK4 step of eq. 3 under constant tau; returns (q, qd). ValueError where M(q) is singular or the result is not finite (never a silent NaN).
        """
    def with_friction(self, friction: typing.Any) -> ArmAny:
        """
        Copy with the given per-joint JointFriction list.
        """
    def with_scaled_inertia(self, mass_scale: typing.Any) -> ArmAny:
        """
        Copy with every mass and inertia tensor multiplied by mass_scale.
        """
    def with_tip_payload(self, mass: typing.Any) -> ArmAny:
        """
        Copy with a point mass (kg) at the origin of the last DH frame.
        """
    @property
    def dh_rows(self) -> typing.Any:
        """
        The DH rows the arm was built from, or None for an arm built from joints (from_joints).
        """
    @property
    def dof(self) -> int:
        ...
    @property
    def gravity_vector(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def is_closed_form(self) -> bool:
        ...
    @property
    def joint_friction(self) -> list[JointFriction]:
        ...
    @property
    def joint_inertias(self) -> list[LinkInertia]:
        """
        Each link's inertia in its joint's frame (the frames of joint_placements).
        """
    @property
    def joint_placements(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (N, 4, 4): joint i's frame in joint i-1's (the base's for i = 0) at q = 0, as the dynamics hold it: every joint turns about or slides along its local +z. With joint_types, joint_inertias and tool_pose, the whole chain (what to_urdf writes).
        """
    @property
    def joint_types(self) -> list[JointType]:
        ...
    @property
    def links(self) -> list[LinkInertia]:
        ...
    @property
    def tool_pose(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        (4, 4): the tool frame (end_effector_pose's) in the last joint's frame of joint_placements.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
def pelican() -> Arm2:
    """
    The Pelican, closed form (Kelly et al. 2005, Table 5.1).
    """
def pelican_chain() -> Arm2:
    """
    The Pelican through the DH/RNEA/CRBA path.
    """
def puma560() -> Arm6:
    """
    PUMA 560, Corke's mdl_puma560 (standard DH).
    """
BOUND_DOFS: tuple = (2, 6, 7)
MAX_JOINTS: int = 12
__version__: str = '0.1.0'
