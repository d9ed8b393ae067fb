"""
Controllers (C++), one class per bound joint count N, and *Any for any other count
"""
from __future__ import annotations
import fuzzyarm._core
import fuzzyarm._core.fuzzy
import numpy
import numpy.typing
import typing
__all__: list[str] = ['ComputedTorque2', 'ComputedTorque6', 'ComputedTorque7', 'ComputedTorqueAny', 'DISCRETIZATIONS', 'FuzzyPDGravity2', 'FuzzyPDGravity6', 'FuzzyPDGravity7', 'FuzzyPDGravityAny', 'INERTIA_ESTIMATES', 'ModifiedPDGravity2', 'ModifiedPDGravity6', 'ModifiedPDGravity7', 'ModifiedPDGravityAny', 'PDGravity2', 'PDGravity6', 'PDGravity7', 'PDGravityAny', 'PID2', 'PID6', 'PID7', 'PIDAny', 'RULE_BASES', 'TUNING_MODES', 'boundary_derivative_coefficients', 'boundary_derivative_response']
class PID2:
    """
    PID of eq. 12 with the boundary derivative of eq. 24; e = q_d - q.
    
    Parameters:
        Kp: proportional gain [N m/rad]
        Kv: derivative gain [N m s/rad]
        Ki: integral gain [N m/(rad s)]
        A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
        Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
        derivative_method: discretization of eq. 24
        derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
        Ts: sample time [s]
        max_hold_cycles: bad samples in a row before zero torque and a latched fault
        max_position: plausible |q| [rad] (inf: no check)
        max_velocity: plausible |qd| [rad/s] (inf: no check)
        max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
        max_velocity_step: plausible |qd change| per sample [rad/s]
    """
    class Params:
        """
        Parameters of PID2: Params(**fields) starts from the C++ defaults (Params{}); Params.for_arm(arm, **fields) from the documented defaults for an arm (they differ only for FuzzyPDGravity, whose theta is 5 % of each torque limit).
        
        Fields:
            Kp: proportional gain [N m/rad]
            Kv: derivative gain [N m s/rad]
            Ki: integral gain [N m/(rad s)]
            A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
            Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            derivative_method: discretization of eq. 24
            derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            Ts: sample time [s]
            max_hold_cycles: bad samples in a row before zero torque and a latched fault
            max_position: plausible |q| [rad] (inf: no check)
            max_velocity: plausible |qd| [rad/s] (inf: no check)
            max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            max_velocity_step: plausible |qd change| per sample [rad/s]
        """
        __hash__: typing.ClassVar[None] = None
        choices: typing.ClassVar[dict] = {'derivative_method': ('tustin', 'backward_euler', 'zoh')}
        docs: typing.ClassVar[dict] = {'Kp': 'proportional gain [N m/rad]', 'Kv': 'derivative gain [N m s/rad]', 'Ki': 'integral gain [N m/(rad s)]', 'A': 'boundary derivative A of eq. 24 (pole at A/100 rad/s)', 'Kf': 'boundary derivative gain K of eq. 24 (Kf = A: unit derivative)', 'derivative_method': 'discretization of eq. 24', 'derivative_kick': 'false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does', 'Ts': 'sample time [s]', 'max_hold_cycles': 'bad samples in a row before zero torque and a latched fault', 'max_position': 'plausible |q| [rad] (inf: no check)', 'max_velocity': 'plausible |qd| [rad/s] (inf: no check)', 'max_position_step': 'plausible |q change| per sample [rad] (< 0: max_velocity * Ts)', 'max_velocity_step': 'plausible |qd change| per sample [rad/s]'}
        fields: typing.ClassVar[tuple] = ('Kp', 'Kv', 'Ki', 'A', 'Kf', 'derivative_method', 'derivative_kick', 'Ts', 'max_hold_cycles', 'max_position', 'max_velocity', 'max_position_step', 'max_velocity_step')
        @staticmethod
        def for_arm(arm: fuzzyarm._core.Arm2, **kwargs) -> PID2.Params:
            """
            The documented defaults for `arm`, the given fields replaced.
            """
        @staticmethod
        def from_dict(values: dict) -> PID2.Params:
            """
            Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
            """
        def __copy__(self) -> PID2.Params:
            ...
        def __deepcopy__(self, arg0: typing.Any) -> PID2.Params:
            ...
        def __eq__(self, arg0: typing.Any) -> typing.Any:
            ...
        def __getstate__(self) -> dict:
            ...
        def __init__(self, **kwargs) -> None:
            """
            Every field at its default, the given ones (by name) replaced.
            """
        def __repr__(self) -> str:
            ...
        def __setstate__(self, arg0: dict) -> None:
            ...
        def copy(self) -> PID2.Params:
            ...
        def to_dict(self) -> dict:
            """
            The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
            """
        def validate(self, arm: fuzzyarm._core.Arm2) -> None:
            """
            Raises ValueError naming the first bad field, as the controller's constructor does.
            """
        @property
        def A(self) -> typing.Any:
            """
            boundary derivative A of eq. 24 (pole at A/100 rad/s)
            """
        @A.setter
        def A(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kf(self) -> typing.Any:
            """
            boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            """
        @Kf.setter
        def Kf(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ki(self) -> typing.Any:
            """
            integral gain [N m/(rad s)]
            """
        @Ki.setter
        def Ki(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kp(self) -> typing.Any:
            """
            proportional gain [N m/rad]
            """
        @Kp.setter
        def Kp(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kv(self) -> typing.Any:
            """
            derivative gain [N m s/rad]
            """
        @Kv.setter
        def Kv(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ts(self) -> typing.Any:
            """
            sample time [s]
            """
        @Ts.setter
        def Ts(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_kick(self) -> typing.Any:
            """
            false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            """
        @derivative_kick.setter
        def derivative_kick(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_method(self) -> typing.Any:
            """
            discretization of eq. 24
            """
        @derivative_method.setter
        def derivative_method(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_hold_cycles(self) -> typing.Any:
            """
            bad samples in a row before zero torque and a latched fault
            """
        @max_hold_cycles.setter
        def max_hold_cycles(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position(self) -> typing.Any:
            """
            plausible |q| [rad] (inf: no check)
            """
        @max_position.setter
        def max_position(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position_step(self) -> typing.Any:
            """
            plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            """
        @max_position_step.setter
        def max_position_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity(self) -> typing.Any:
            """
            plausible |qd| [rad/s] (inf: no check)
            """
        @max_velocity.setter
        def max_velocity(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity_step(self) -> typing.Any:
            """
            plausible |qd change| per sample [rad/s]
            """
        @max_velocity_step.setter
        def max_velocity_step(self, arg1: typing.Any) -> None:
            ...
    dof: typing.ClassVar[int] = 2
    name: typing.ClassVar[str] = 'pid'
    def __init__(self, arm: fuzzyarm._core.Arm2, params: typing.Any = {}) -> None:
        ...
    def copy(self) -> PID2:
        """
        An independent copy (same parameters and state).
        """
    def reset(self, q: typing.Any = None, qd: typing.Any = None) -> None:
        """
        Clears internal states and a latched fault. With q (and qd, default 0) the arm's state at
        the restart: the first update is checked for a step against it (max_position_step).
        """
    def update(self, q: typing.Any, qd: typing.Any, q_d: typing.Any, qd_d: typing.Any = None, qdd_d: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        One control step: torque (N,) for the measured state and the reference; never non-finite.
        """
    @property
    def integral(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def parameters(self) -> PID2.Params:
        """
        Parameters as this class's Params object (a copy).
        """
    @property
    def params(self) -> dict:
        """
        Parameters as a JSON-serializable dict (accepted back as keyword arguments).
        """
    @property
    def sample_time(self) -> float:
        ...
    @property
    def status(self) -> dict:
        """
        Status of the last update: saturation, fuzzy no-rule count, fault flags.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
class PDGravity2:
    """
    PD + gravity: tau = Kp e + Kv de + G^(q).
    
    Parameters:
        Kp: proportional gain [N m/rad]
        Kv: derivative gain on qd_d - qd [N m s/rad]
        Ts: sample time [s]
        max_hold_cycles: bad samples in a row before zero torque and a latched fault
        max_position: plausible |q| [rad] (inf: no check)
        max_velocity: plausible |qd| [rad/s] (inf: no check)
        max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
        max_velocity_step: plausible |qd change| per sample [rad/s]
    """
    class Params:
        """
        Parameters of PDGravity2: Params(**fields) starts from the C++ defaults (Params{}); Params.for_arm(arm, **fields) from the documented defaults for an arm (they differ only for FuzzyPDGravity, whose theta is 5 % of each torque limit).
        
        Fields:
            Kp: proportional gain [N m/rad]
            Kv: derivative gain on qd_d - qd [N m s/rad]
            Ts: sample time [s]
            max_hold_cycles: bad samples in a row before zero torque and a latched fault
            max_position: plausible |q| [rad] (inf: no check)
            max_velocity: plausible |qd| [rad/s] (inf: no check)
            max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            max_velocity_step: plausible |qd change| per sample [rad/s]
        """
        __hash__: typing.ClassVar[None] = None
        choices: typing.ClassVar[dict] = {}
        docs: typing.ClassVar[dict] = {'Kp': 'proportional gain [N m/rad]', 'Kv': 'derivative gain on qd_d - qd [N m s/rad]', 'Ts': 'sample time [s]', 'max_hold_cycles': 'bad samples in a row before zero torque and a latched fault', 'max_position': 'plausible |q| [rad] (inf: no check)', 'max_velocity': 'plausible |qd| [rad/s] (inf: no check)', 'max_position_step': 'plausible |q change| per sample [rad] (< 0: max_velocity * Ts)', 'max_velocity_step': 'plausible |qd change| per sample [rad/s]'}
        fields: typing.ClassVar[tuple] = ('Kp', 'Kv', 'Ts', 'max_hold_cycles', 'max_position', 'max_velocity', 'max_position_step', 'max_velocity_step')
        @staticmethod
        def for_arm(arm: fuzzyarm._core.Arm2, **kwargs) -> PDGravity2.Params:
            """
            The documented defaults for `arm`, the given fields replaced.
            """
        @staticmethod
        def from_dict(values: dict) -> PDGravity2.Params:
            """
            Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
            """
        def __copy__(self) -> PDGravity2.Params:
            ...
        def __deepcopy__(self, arg0: typing.Any) -> PDGravity2.Params:
            ...
        def __eq__(self, arg0: typing.Any) -> typing.Any:
            ...
        def __getstate__(self) -> dict:
            ...
        def __init__(self, **kwargs) -> None:
            """
            Every field at its default, the given ones (by name) replaced.
            """
        def __repr__(self) -> str:
            ...
        def __setstate__(self, arg0: dict) -> None:
            ...
        def copy(self) -> PDGravity2.Params:
            ...
        def to_dict(self) -> dict:
            """
            The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
            """
        def validate(self, arm: fuzzyarm._core.Arm2) -> None:
            """
            Raises ValueError naming the first bad field, as the controller's constructor does.
            """
        @property
        def Kp(self) -> typing.Any:
            """
            proportional gain [N m/rad]
            """
        @Kp.setter
        def Kp(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kv(self) -> typing.Any:
            """
            derivative gain on qd_d - qd [N m s/rad]
            """
        @Kv.setter
        def Kv(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ts(self) -> typing.Any:
            """
            sample time [s]
            """
        @Ts.setter
        def Ts(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_hold_cycles(self) -> typing.Any:
            """
            bad samples in a row before zero torque and a latched fault
            """
        @max_hold_cycles.setter
        def max_hold_cycles(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position(self) -> typing.Any:
            """
            plausible |q| [rad] (inf: no check)
            """
        @max_position.setter
        def max_position(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position_step(self) -> typing.Any:
            """
            plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            """
        @max_position_step.setter
        def max_position_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity(self) -> typing.Any:
            """
            plausible |qd| [rad/s] (inf: no check)
            """
        @max_velocity.setter
        def max_velocity(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity_step(self) -> typing.Any:
            """
            plausible |qd change| per sample [rad/s]
            """
        @max_velocity_step.setter
        def max_velocity_step(self, arg1: typing.Any) -> None:
            ...
    dof: typing.ClassVar[int] = 2
    name: typing.ClassVar[str] = 'pd-gravity'
    def __init__(self, arm: fuzzyarm._core.Arm2, params: typing.Any = {}) -> None:
        ...
    def copy(self) -> PDGravity2:
        """
        An independent copy (same parameters and state).
        """
    def reset(self, q: typing.Any = None, qd: typing.Any = None) -> None:
        """
        Clears internal states and a latched fault. With q (and qd, default 0) the arm's state at
        the restart: the first update is checked for a step against it (max_position_step).
        """
    def update(self, q: typing.Any, qd: typing.Any, q_d: typing.Any, qd_d: typing.Any = None, qdd_d: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        One control step: torque (N,) for the measured state and the reference; never non-finite.
        """
    @property
    def parameters(self) -> PDGravity2.Params:
        """
        Parameters as this class's Params object (a copy).
        """
    @property
    def params(self) -> dict:
        """
        Parameters as a JSON-serializable dict (accepted back as keyword arguments).
        """
    @property
    def sample_time(self) -> float:
        ...
    @property
    def status(self) -> dict:
        """
        Status of the last update: saturation, fuzzy no-rule count, fault flags.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
class ComputedTorque2:
    """
    Computed torque (eq. 13): tau = M^(q)(qdd_d + Kv de + Kp e) + N^(q, qd).
    
    Parameters:
        Kp: proportional gain [1/s^2]
        Kv: derivative gain [1/s]
        Ts: sample time [s]
        max_hold_cycles: bad samples in a row before zero torque and a latched fault
        max_position: plausible |q| [rad] (inf: no check)
        max_velocity: plausible |qd| [rad/s] (inf: no check)
        max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
        max_velocity_step: plausible |qd change| per sample [rad/s]
    """
    class Params:
        """
        Parameters of ComputedTorque2: Params(**fields) starts from the C++ defaults (Params{}); Params.for_arm(arm, **fields) from the documented defaults for an arm (they differ only for FuzzyPDGravity, whose theta is 5 % of each torque limit).
        
        Fields:
            Kp: proportional gain [1/s^2]
            Kv: derivative gain [1/s]
            Ts: sample time [s]
            max_hold_cycles: bad samples in a row before zero torque and a latched fault
            max_position: plausible |q| [rad] (inf: no check)
            max_velocity: plausible |qd| [rad/s] (inf: no check)
            max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            max_velocity_step: plausible |qd change| per sample [rad/s]
        """
        __hash__: typing.ClassVar[None] = None
        choices: typing.ClassVar[dict] = {}
        docs: typing.ClassVar[dict] = {'Kp': 'proportional gain [1/s^2]', 'Kv': 'derivative gain [1/s]', 'Ts': 'sample time [s]', 'max_hold_cycles': 'bad samples in a row before zero torque and a latched fault', 'max_position': 'plausible |q| [rad] (inf: no check)', 'max_velocity': 'plausible |qd| [rad/s] (inf: no check)', 'max_position_step': 'plausible |q change| per sample [rad] (< 0: max_velocity * Ts)', 'max_velocity_step': 'plausible |qd change| per sample [rad/s]'}
        fields: typing.ClassVar[tuple] = ('Kp', 'Kv', 'Ts', 'max_hold_cycles', 'max_position', 'max_velocity', 'max_position_step', 'max_velocity_step')
        @staticmethod
        def for_arm(arm: fuzzyarm._core.Arm2, **kwargs) -> ComputedTorque2.Params:
            """
            The documented defaults for `arm`, the given fields replaced.
            """
        @staticmethod
        def from_dict(values: dict) -> ComputedTorque2.Params:
            """
            Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
            """
        def __copy__(self) -> ComputedTorque2.Params:
            ...
        def __deepcopy__(self, arg0: typing.Any) -> ComputedTorque2.Params:
            ...
        def __eq__(self, arg0: typing.Any) -> typing.Any:
            ...
        def __getstate__(self) -> dict:
            ...
        def __init__(self, **kwargs) -> None:
            """
            Every field at its default, the given ones (by name) replaced.
            """
        def __repr__(self) -> str:
            ...
        def __setstate__(self, arg0: dict) -> None:
            ...
        def copy(self) -> ComputedTorque2.Params:
            ...
        def to_dict(self) -> dict:
            """
            The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
            """
        def validate(self, arm: fuzzyarm._core.Arm2) -> None:
            """
            Raises ValueError naming the first bad field, as the controller's constructor does.
            """
        @property
        def Kp(self) -> typing.Any:
            """
            proportional gain [1/s^2]
            """
        @Kp.setter
        def Kp(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kv(self) -> typing.Any:
            """
            derivative gain [1/s]
            """
        @Kv.setter
        def Kv(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ts(self) -> typing.Any:
            """
            sample time [s]
            """
        @Ts.setter
        def Ts(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_hold_cycles(self) -> typing.Any:
            """
            bad samples in a row before zero torque and a latched fault
            """
        @max_hold_cycles.setter
        def max_hold_cycles(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position(self) -> typing.Any:
            """
            plausible |q| [rad] (inf: no check)
            """
        @max_position.setter
        def max_position(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position_step(self) -> typing.Any:
            """
            plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            """
        @max_position_step.setter
        def max_position_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity(self) -> typing.Any:
            """
            plausible |qd| [rad/s] (inf: no check)
            """
        @max_velocity.setter
        def max_velocity(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity_step(self) -> typing.Any:
            """
            plausible |qd change| per sample [rad/s]
            """
        @max_velocity_step.setter
        def max_velocity_step(self, arg1: typing.Any) -> None:
            ...
    dof: typing.ClassVar[int] = 2
    name: typing.ClassVar[str] = 'computed-torque'
    def __init__(self, arm: fuzzyarm._core.Arm2, params: typing.Any = {}) -> None:
        ...
    def copy(self) -> ComputedTorque2:
        """
        An independent copy (same parameters and state).
        """
    def reset(self, q: typing.Any = None, qd: typing.Any = None) -> None:
        """
        Clears internal states and a latched fault. With q (and qd, default 0) the arm's state at
        the restart: the first update is checked for a step against it (max_position_step).
        """
    def update(self, q: typing.Any, qd: typing.Any, q_d: typing.Any, qd_d: typing.Any = None, qdd_d: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        One control step: torque (N,) for the measured state and the reference; never non-finite.
        """
    @property
    def parameters(self) -> ComputedTorque2.Params:
        """
        Parameters as this class's Params object (a copy).
        """
    @property
    def params(self) -> dict:
        """
        Parameters as a JSON-serializable dict (accepted back as keyword arguments).
        """
    @property
    def sample_time(self) -> float:
        ...
    @property
    def status(self) -> dict:
        """
        Status of the last update: saturation, fuzzy no-rule count, fault flags.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
class ModifiedPDGravity2:
    """
    Modified PD + gravity (eqs. 24-25): tau = Kp e + Kv de_f + G^(q).
    
    Parameters:
        Kp: proportional gain [N m/rad]
        Kv: gain on the boundary derivative [N m s/rad]
        A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
        Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
        derivative_method: discretization of eq. 24
        derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
        Ts: sample time [s]
        max_hold_cycles: bad samples in a row before zero torque and a latched fault
        max_position: plausible |q| [rad] (inf: no check)
        max_velocity: plausible |qd| [rad/s] (inf: no check)
        max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
        max_velocity_step: plausible |qd change| per sample [rad/s]
    """
    class Params:
        """
        Parameters of ModifiedPDGravity2: Params(**fields) starts from the C++ defaults (Params{}); Params.for_arm(arm, **fields) from the documented defaults for an arm (they differ only for FuzzyPDGravity, whose theta is 5 % of each torque limit).
        
        Fields:
            Kp: proportional gain [N m/rad]
            Kv: gain on the boundary derivative [N m s/rad]
            A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
            Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            derivative_method: discretization of eq. 24
            derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            Ts: sample time [s]
            max_hold_cycles: bad samples in a row before zero torque and a latched fault
            max_position: plausible |q| [rad] (inf: no check)
            max_velocity: plausible |qd| [rad/s] (inf: no check)
            max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            max_velocity_step: plausible |qd change| per sample [rad/s]
        """
        __hash__: typing.ClassVar[None] = None
        choices: typing.ClassVar[dict] = {'derivative_method': ('tustin', 'backward_euler', 'zoh')}
        docs: typing.ClassVar[dict] = {'Kp': 'proportional gain [N m/rad]', 'Kv': 'gain on the boundary derivative [N m s/rad]', 'A': 'boundary derivative A of eq. 24 (pole at A/100 rad/s)', 'Kf': 'boundary derivative gain K of eq. 24 (Kf = A: unit derivative)', 'derivative_method': 'discretization of eq. 24', 'derivative_kick': 'false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does', 'Ts': 'sample time [s]', 'max_hold_cycles': 'bad samples in a row before zero torque and a latched fault', 'max_position': 'plausible |q| [rad] (inf: no check)', 'max_velocity': 'plausible |qd| [rad/s] (inf: no check)', 'max_position_step': 'plausible |q change| per sample [rad] (< 0: max_velocity * Ts)', 'max_velocity_step': 'plausible |qd change| per sample [rad/s]'}
        fields: typing.ClassVar[tuple] = ('Kp', 'Kv', 'A', 'Kf', 'derivative_method', 'derivative_kick', 'Ts', 'max_hold_cycles', 'max_position', 'max_velocity', 'max_position_step', 'max_velocity_step')
        @staticmethod
        def for_arm(arm: fuzzyarm._core.Arm2, **kwargs) -> ModifiedPDGravity2.Params:
            """
            The documented defaults for `arm`, the given fields replaced.
            """
        @staticmethod
        def from_dict(values: dict) -> ModifiedPDGravity2.Params:
            """
            Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
            """
        def __copy__(self) -> ModifiedPDGravity2.Params:
            ...
        def __deepcopy__(self, arg0: typing.Any) -> ModifiedPDGravity2.Params:
            ...
        def __eq__(self, arg0: typing.Any) -> typing.Any:
            ...
        def __getstate__(self) -> dict:
            ...
        def __init__(self, **kwargs) -> None:
            """
            Every field at its default, the given ones (by name) replaced.
            """
        def __repr__(self) -> str:
            ...
        def __setstate__(self, arg0: dict) -> None:
            ...
        def copy(self) -> ModifiedPDGravity2.Params:
            ...
        def to_dict(self) -> dict:
            """
            The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
            """
        def validate(self, arm: fuzzyarm._core.Arm2) -> None:
            """
            Raises ValueError naming the first bad field, as the controller's constructor does.
            """
        @property
        def A(self) -> typing.Any:
            """
            boundary derivative A of eq. 24 (pole at A/100 rad/s)
            """
        @A.setter
        def A(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kf(self) -> typing.Any:
            """
            boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            """
        @Kf.setter
        def Kf(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kp(self) -> typing.Any:
            """
            proportional gain [N m/rad]
            """
        @Kp.setter
        def Kp(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kv(self) -> typing.Any:
            """
            gain on the boundary derivative [N m s/rad]
            """
        @Kv.setter
        def Kv(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ts(self) -> typing.Any:
            """
            sample time [s]
            """
        @Ts.setter
        def Ts(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_kick(self) -> typing.Any:
            """
            false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            """
        @derivative_kick.setter
        def derivative_kick(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_method(self) -> typing.Any:
            """
            discretization of eq. 24
            """
        @derivative_method.setter
        def derivative_method(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_hold_cycles(self) -> typing.Any:
            """
            bad samples in a row before zero torque and a latched fault
            """
        @max_hold_cycles.setter
        def max_hold_cycles(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position(self) -> typing.Any:
            """
            plausible |q| [rad] (inf: no check)
            """
        @max_position.setter
        def max_position(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position_step(self) -> typing.Any:
            """
            plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            """
        @max_position_step.setter
        def max_position_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity(self) -> typing.Any:
            """
            plausible |qd| [rad/s] (inf: no check)
            """
        @max_velocity.setter
        def max_velocity(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity_step(self) -> typing.Any:
            """
            plausible |qd change| per sample [rad/s]
            """
        @max_velocity_step.setter
        def max_velocity_step(self, arg1: typing.Any) -> None:
            ...
    dof: typing.ClassVar[int] = 2
    name: typing.ClassVar[str] = 'modified-pd-gravity'
    def __init__(self, arm: fuzzyarm._core.Arm2, params: typing.Any = {}) -> None:
        ...
    def copy(self) -> ModifiedPDGravity2:
        """
        An independent copy (same parameters and state).
        """
    def reset(self, q: typing.Any = None, qd: typing.Any = None) -> None:
        """
        Clears internal states and a latched fault. With q (and qd, default 0) the arm's state at
        the restart: the first update is checked for a step against it (max_position_step).
        """
    def update(self, q: typing.Any, qd: typing.Any, q_d: typing.Any, qd_d: typing.Any = None, qdd_d: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        One control step: torque (N,) for the measured state and the reference; never non-finite.
        """
    @property
    def parameters(self) -> ModifiedPDGravity2.Params:
        """
        Parameters as this class's Params object (a copy).
        """
    @property
    def params(self) -> dict:
        """
        Parameters as a JSON-serializable dict (accepted back as keyword arguments).
        """
    @property
    def sample_time(self) -> float:
        ...
    @property
    def status(self) -> dict:
        """
        Status of the last update: saturation, fuzzy no-rule count, fault flags.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
class FuzzyPDGravity2:
    """
    The paper's controller (eq. 26): tau = theta F(.) + M^(q)(qdd_d + Kp_a e + Kv_a de_f) + G^(q), online tuning of eq. 30.
    
    Parameters:
        Kp: proportional gain inside M^ [1/s^2]
        Kv: derivative gain inside M^ [1/s]
        theta: fuzzy gain updating factor of eqs. 27-29 [N m]
        rule_base: built-in rule base: 7 rules on s, or 49 rules on (e, de)
        E: error scale of the 49-rule input [rad]
        dE: error-rate scale of the 49-rule input [rad/s]
        lambda: s = de_f + lambda e of the 7-rule input [1/s]
        S_scale: scale of s for the 7-rule input [rad/s]
        inertia: M^ of eq. 26: the model's M(q), or the identity
        A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
        Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
        derivative_method: discretization of eq. 24
        derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
        tuning_mode: eq. 30 online tuning: bounded (default), literal, off
        K: eq. 30's K [1/s]
        gamma: bounded mode: alpha = min(alpha_max, 1 + gamma |s|) [s/rad]
        alpha_max: bounded mode: largest alpha
        integral_limit: bound on the error integral of eq. 30 [rad s]
        Ts: sample time [s]
        max_hold_cycles: bad samples in a row before zero torque and a latched fault
        max_position: plausible |q| [rad] (inf: no check)
        max_velocity: plausible |qd| [rad/s] (inf: no check)
        max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
        max_velocity_step: plausible |qd change| per sample [rad/s]
    """
    class Params:
        """
        Parameters of FuzzyPDGravity2: Params(**fields) starts from the C++ defaults (Params{}); Params.for_arm(arm, **fields) from the documented defaults for an arm (they differ only for FuzzyPDGravity, whose theta is 5 % of each torque limit).
        
        Fields:
            Kp: proportional gain inside M^ [1/s^2]
            Kv: derivative gain inside M^ [1/s]
            theta: fuzzy gain updating factor of eqs. 27-29 [N m]
            rule_base: built-in rule base: 7 rules on s, or 49 rules on (e, de)
            E: error scale of the 49-rule input [rad]
            dE: error-rate scale of the 49-rule input [rad/s]
            lambda: s = de_f + lambda e of the 7-rule input [1/s]
            S_scale: scale of s for the 7-rule input [rad/s]
            inertia: M^ of eq. 26: the model's M(q), or the identity
            A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
            Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            derivative_method: discretization of eq. 24
            derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            tuning_mode: eq. 30 online tuning: bounded (default), literal, off
            K: eq. 30's K [1/s]
            gamma: bounded mode: alpha = min(alpha_max, 1 + gamma |s|) [s/rad]
            alpha_max: bounded mode: largest alpha
            integral_limit: bound on the error integral of eq. 30 [rad s]
            Ts: sample time [s]
            max_hold_cycles: bad samples in a row before zero torque and a latched fault
            max_position: plausible |q| [rad] (inf: no check)
            max_velocity: plausible |qd| [rad/s] (inf: no check)
            max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            max_velocity_step: plausible |qd change| per sample [rad/s]
        """
        __hash__: typing.ClassVar[None] = None
        choices: typing.ClassVar[dict] = {'rule_base': ('7', '49'), 'inertia': ('model', 'identity'), 'derivative_method': ('tustin', 'backward_euler', 'zoh'), 'tuning_mode': ('bounded', 'literal', 'off')}
        docs: typing.ClassVar[dict] = {'Kp': 'proportional gain inside M^ [1/s^2]', 'Kv': 'derivative gain inside M^ [1/s]', 'theta': 'fuzzy gain updating factor of eqs. 27-29 [N m]', 'rule_base': 'built-in rule base: 7 rules on s, or 49 rules on (e, de)', 'E': 'error scale of the 49-rule input [rad]', 'dE': 'error-rate scale of the 49-rule input [rad/s]', 'lambda': 's = de_f + lambda e of the 7-rule input [1/s]', 'S_scale': 'scale of s for the 7-rule input [rad/s]', 'inertia': "M^ of eq. 26: the model's M(q), or the identity", 'A': 'boundary derivative A of eq. 24 (pole at A/100 rad/s)', 'Kf': 'boundary derivative gain K of eq. 24 (Kf = A: unit derivative)', 'derivative_method': 'discretization of eq. 24', 'derivative_kick': 'false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does', 'tuning_mode': 'eq. 30 online tuning: bounded (default), literal, off', 'K': "eq. 30's K [1/s]", 'gamma': 'bounded mode: alpha = min(alpha_max, 1 + gamma |s|) [s/rad]', 'alpha_max': 'bounded mode: largest alpha', 'integral_limit': 'bound on the error integral of eq. 30 [rad s]', 'Ts': 'sample time [s]', 'max_hold_cycles': 'bad samples in a row before zero torque and a latched fault', 'max_position': 'plausible |q| [rad] (inf: no check)', 'max_velocity': 'plausible |qd| [rad/s] (inf: no check)', 'max_position_step': 'plausible |q change| per sample [rad] (< 0: max_velocity * Ts)', 'max_velocity_step': 'plausible |qd change| per sample [rad/s]'}
        fields: typing.ClassVar[tuple] = ('Kp', 'Kv', 'theta', 'rule_base', 'E', 'dE', 'lambda', 'S_scale', 'inertia', 'A', 'Kf', 'derivative_method', 'derivative_kick', 'tuning_mode', 'K', 'gamma', 'alpha_max', 'integral_limit', 'Ts', 'max_hold_cycles', 'max_position', 'max_velocity', 'max_position_step', 'max_velocity_step')
        @staticmethod
        def for_arm(arm: fuzzyarm._core.Arm2, **kwargs) -> FuzzyPDGravity2.Params:
            """
            The documented defaults for `arm`, the given fields replaced.
            """
        @staticmethod
        def from_dict(values: dict) -> FuzzyPDGravity2.Params:
            """
            Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
            """
        def __copy__(self) -> FuzzyPDGravity2.Params:
            ...
        def __deepcopy__(self, arg0: typing.Any) -> FuzzyPDGravity2.Params:
            ...
        def __eq__(self, arg0: typing.Any) -> typing.Any:
            ...
        def __getstate__(self) -> dict:
            ...
        def __init__(self, **kwargs) -> None:
            """
            Every field at its default, the given ones (by name) replaced.
            """
        def __repr__(self) -> str:
            ...
        def __setstate__(self, arg0: dict) -> None:
            ...
        def copy(self) -> FuzzyPDGravity2.Params:
            ...
        def to_dict(self) -> dict:
            """
            The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
            """
        def validate(self, arm: fuzzyarm._core.Arm2) -> None:
            """
            Raises ValueError naming the first bad field, as the controller's constructor does.
            """
        @property
        def A(self) -> typing.Any:
            """
            boundary derivative A of eq. 24 (pole at A/100 rad/s)
            """
        @A.setter
        def A(self, arg1: typing.Any) -> None:
            ...
        @property
        def E(self) -> typing.Any:
            """
            error scale of the 49-rule input [rad]
            """
        @E.setter
        def E(self, arg1: typing.Any) -> None:
            ...
        @property
        def K(self) -> typing.Any:
            """
            eq. 30's K [1/s]
            """
        @K.setter
        def K(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kf(self) -> typing.Any:
            """
            boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            """
        @Kf.setter
        def Kf(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kp(self) -> typing.Any:
            """
            proportional gain inside M^ [1/s^2]
            """
        @Kp.setter
        def Kp(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kv(self) -> typing.Any:
            """
            derivative gain inside M^ [1/s]
            """
        @Kv.setter
        def Kv(self, arg1: typing.Any) -> None:
            ...
        @property
        def S_scale(self) -> typing.Any:
            """
            scale of s for the 7-rule input [rad/s]
            """
        @S_scale.setter
        def S_scale(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ts(self) -> typing.Any:
            """
            sample time [s]
            """
        @Ts.setter
        def Ts(self, arg1: typing.Any) -> None:
            ...
        @property
        def alpha_max(self) -> typing.Any:
            """
            bounded mode: largest alpha
            """
        @alpha_max.setter
        def alpha_max(self, arg1: typing.Any) -> None:
            ...
        @property
        def dE(self) -> typing.Any:
            """
            error-rate scale of the 49-rule input [rad/s]
            """
        @dE.setter
        def dE(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_kick(self) -> typing.Any:
            """
            false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            """
        @derivative_kick.setter
        def derivative_kick(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_method(self) -> typing.Any:
            """
            discretization of eq. 24
            """
        @derivative_method.setter
        def derivative_method(self, arg1: typing.Any) -> None:
            ...
        @property
        def gamma(self) -> typing.Any:
            """
            bounded mode: alpha = min(alpha_max, 1 + gamma |s|) [s/rad]
            """
        @gamma.setter
        def gamma(self, arg1: typing.Any) -> None:
            ...
        @property
        def inertia(self) -> typing.Any:
            """
            M^ of eq. 26: the model's M(q), or the identity
            """
        @inertia.setter
        def inertia(self, arg1: typing.Any) -> None:
            ...
        @property
        def integral_limit(self) -> typing.Any:
            """
            bound on the error integral of eq. 30 [rad s]
            """
        @integral_limit.setter
        def integral_limit(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_hold_cycles(self) -> typing.Any:
            """
            bad samples in a row before zero torque and a latched fault
            """
        @max_hold_cycles.setter
        def max_hold_cycles(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position(self) -> typing.Any:
            """
            plausible |q| [rad] (inf: no check)
            """
        @max_position.setter
        def max_position(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position_step(self) -> typing.Any:
            """
            plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            """
        @max_position_step.setter
        def max_position_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity(self) -> typing.Any:
            """
            plausible |qd| [rad/s] (inf: no check)
            """
        @max_velocity.setter
        def max_velocity(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity_step(self) -> typing.Any:
            """
            plausible |qd change| per sample [rad/s]
            """
        @max_velocity_step.setter
        def max_velocity_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def rule_base(self) -> typing.Any:
            """
            built-in rule base: 7 rules on s, or 49 rules on (e, de)
            """
        @rule_base.setter
        def rule_base(self, arg1: typing.Any) -> None:
            ...
        @property
        def theta(self) -> typing.Any:
            """
            fuzzy gain updating factor of eqs. 27-29 [N m]
            """
        @theta.setter
        def theta(self, arg1: typing.Any) -> None:
            ...
        @property
        def tuning_mode(self) -> typing.Any:
            """
            eq. 30 online tuning: bounded (default), literal, off
            """
        @tuning_mode.setter
        def tuning_mode(self, arg1: typing.Any) -> None:
            ...
    dof: typing.ClassVar[int] = 2
    name: typing.ClassVar[str] = 'fuzzy-pd-gravity'
    def __init__(self, arm: fuzzyarm._core.Arm2, params: typing.Any = {}, fuzzy_system: typing.Any = None, basis_sources: typing.Any = None, basis_adaptation: typing.Any = None) -> None:
        ...
    def copy(self) -> FuzzyPDGravity2:
        """
        An independent copy (same parameters and state).
        """
    def reset(self, q: typing.Any = None, qd: typing.Any = None) -> None:
        """
        Clears internal states and a latched fault. With q (and qd, default 0) the arm's state at
        the restart: the first update is checked for a step against it (max_position_step).
        """
    def update(self, q: typing.Any, qd: typing.Any, q_d: typing.Any, qd_d: typing.Any = None, qdd_d: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        One control step: torque (N,) for the measured state and the reference; never non-finite.
        """
    @property
    def basis_expansion(self) -> typing.Any:
        """
        A copy of the basis-function term's expansion with its current (adapted) consequents, or None for the Mamdani term.
        """
    @property
    def fuzzy_system(self) -> fuzzyarm._core.fuzzy.System:
        """
        A copy of the Mamdani fuzzy system (a fuzzyarm.fuzzy.System; unused with a basis term).
        """
    @property
    def fuzzy_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        tau_fuzzy of the last update [N m]
        """
    @property
    def gain_factor(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        alpha of eq. 30 in the last update
        """
    @property
    def parameters(self) -> FuzzyPDGravity2.Params:
        """
        Parameters as this class's Params object (a copy).
        """
    @property
    def params(self) -> dict:
        """
        Parameters as a JSON-serializable dict (accepted back as keyword arguments).
        """
    @property
    def sample_time(self) -> float:
        ...
    @property
    def status(self) -> dict:
        """
        Status of the last update: saturation, fuzzy no-rule count, fault flags.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
class PID6:
    """
    PID of eq. 12 with the boundary derivative of eq. 24; e = q_d - q.
    
    Parameters:
        Kp: proportional gain [N m/rad]
        Kv: derivative gain [N m s/rad]
        Ki: integral gain [N m/(rad s)]
        A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
        Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
        derivative_method: discretization of eq. 24
        derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
        Ts: sample time [s]
        max_hold_cycles: bad samples in a row before zero torque and a latched fault
        max_position: plausible |q| [rad] (inf: no check)
        max_velocity: plausible |qd| [rad/s] (inf: no check)
        max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
        max_velocity_step: plausible |qd change| per sample [rad/s]
    """
    class Params:
        """
        Parameters of PID6: Params(**fields) starts from the C++ defaults (Params{}); Params.for_arm(arm, **fields) from the documented defaults for an arm (they differ only for FuzzyPDGravity, whose theta is 5 % of each torque limit).
        
        Fields:
            Kp: proportional gain [N m/rad]
            Kv: derivative gain [N m s/rad]
            Ki: integral gain [N m/(rad s)]
            A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
            Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            derivative_method: discretization of eq. 24
            derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            Ts: sample time [s]
            max_hold_cycles: bad samples in a row before zero torque and a latched fault
            max_position: plausible |q| [rad] (inf: no check)
            max_velocity: plausible |qd| [rad/s] (inf: no check)
            max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            max_velocity_step: plausible |qd change| per sample [rad/s]
        """
        __hash__: typing.ClassVar[None] = None
        choices: typing.ClassVar[dict] = {'derivative_method': ('tustin', 'backward_euler', 'zoh')}
        docs: typing.ClassVar[dict] = {'Kp': 'proportional gain [N m/rad]', 'Kv': 'derivative gain [N m s/rad]', 'Ki': 'integral gain [N m/(rad s)]', 'A': 'boundary derivative A of eq. 24 (pole at A/100 rad/s)', 'Kf': 'boundary derivative gain K of eq. 24 (Kf = A: unit derivative)', 'derivative_method': 'discretization of eq. 24', 'derivative_kick': 'false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does', 'Ts': 'sample time [s]', 'max_hold_cycles': 'bad samples in a row before zero torque and a latched fault', 'max_position': 'plausible |q| [rad] (inf: no check)', 'max_velocity': 'plausible |qd| [rad/s] (inf: no check)', 'max_position_step': 'plausible |q change| per sample [rad] (< 0: max_velocity * Ts)', 'max_velocity_step': 'plausible |qd change| per sample [rad/s]'}
        fields: typing.ClassVar[tuple] = ('Kp', 'Kv', 'Ki', 'A', 'Kf', 'derivative_method', 'derivative_kick', 'Ts', 'max_hold_cycles', 'max_position', 'max_velocity', 'max_position_step', 'max_velocity_step')
        @staticmethod
        def for_arm(arm: fuzzyarm._core.Arm6, **kwargs) -> PID6.Params:
            """
            The documented defaults for `arm`, the given fields replaced.
            """
        @staticmethod
        def from_dict(values: dict) -> PID6.Params:
            """
            Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
            """
        def __copy__(self) -> PID6.Params:
            ...
        def __deepcopy__(self, arg0: typing.Any) -> PID6.Params:
            ...
        def __eq__(self, arg0: typing.Any) -> typing.Any:
            ...
        def __getstate__(self) -> dict:
            ...
        def __init__(self, **kwargs) -> None:
            """
            Every field at its default, the given ones (by name) replaced.
            """
        def __repr__(self) -> str:
            ...
        def __setstate__(self, arg0: dict) -> None:
            ...
        def copy(self) -> PID6.Params:
            ...
        def to_dict(self) -> dict:
            """
            The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
            """
        def validate(self, arm: fuzzyarm._core.Arm6) -> None:
            """
            Raises ValueError naming the first bad field, as the controller's constructor does.
            """
        @property
        def A(self) -> typing.Any:
            """
            boundary derivative A of eq. 24 (pole at A/100 rad/s)
            """
        @A.setter
        def A(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kf(self) -> typing.Any:
            """
            boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            """
        @Kf.setter
        def Kf(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ki(self) -> typing.Any:
            """
            integral gain [N m/(rad s)]
            """
        @Ki.setter
        def Ki(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kp(self) -> typing.Any:
            """
            proportional gain [N m/rad]
            """
        @Kp.setter
        def Kp(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kv(self) -> typing.Any:
            """
            derivative gain [N m s/rad]
            """
        @Kv.setter
        def Kv(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ts(self) -> typing.Any:
            """
            sample time [s]
            """
        @Ts.setter
        def Ts(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_kick(self) -> typing.Any:
            """
            false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            """
        @derivative_kick.setter
        def derivative_kick(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_method(self) -> typing.Any:
            """
            discretization of eq. 24
            """
        @derivative_method.setter
        def derivative_method(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_hold_cycles(self) -> typing.Any:
            """
            bad samples in a row before zero torque and a latched fault
            """
        @max_hold_cycles.setter
        def max_hold_cycles(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position(self) -> typing.Any:
            """
            plausible |q| [rad] (inf: no check)
            """
        @max_position.setter
        def max_position(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position_step(self) -> typing.Any:
            """
            plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            """
        @max_position_step.setter
        def max_position_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity(self) -> typing.Any:
            """
            plausible |qd| [rad/s] (inf: no check)
            """
        @max_velocity.setter
        def max_velocity(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity_step(self) -> typing.Any:
            """
            plausible |qd change| per sample [rad/s]
            """
        @max_velocity_step.setter
        def max_velocity_step(self, arg1: typing.Any) -> None:
            ...
    dof: typing.ClassVar[int] = 6
    name: typing.ClassVar[str] = 'pid'
    def __init__(self, arm: fuzzyarm._core.Arm6, params: typing.Any = {}) -> None:
        ...
    def copy(self) -> PID6:
        """
        An independent copy (same parameters and state).
        """
    def reset(self, q: typing.Any = None, qd: typing.Any = None) -> None:
        """
        Clears internal states and a latched fault. With q (and qd, default 0) the arm's state at
        the restart: the first update is checked for a step against it (max_position_step).
        """
    def update(self, q: typing.Any, qd: typing.Any, q_d: typing.Any, qd_d: typing.Any = None, qdd_d: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        """
        One control step: torque (N,) for the measured state and the reference; never non-finite.
        """
    @property
    def integral(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    @property
    def parameters(self) -> PID6.Params:
        """
        Parameters as this class's Params object (a copy).
        """
    @property
    def params(self) -> dict:
        """
        Parameters as a JSON-serializable dict (accepted back as keyword arguments).
        """
    @property
    def sample_time(self) -> float:
        ...
    @property
    def status(self) -> dict:
        """
        Status of the last update: saturation, fuzzy no-rule count, fault flags.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
class PDGravity6:
    """
    PD + gravity: tau = Kp e + Kv de + G^(q).
    
    Parameters:
        Kp: proportional gain [N m/rad]
        Kv: derivative gain on qd_d - qd [N m s/rad]
        Ts: sample time [s]
        max_hold_cycles: bad samples in a row before zero torque and a latched fault
        max_position: plausible |q| [rad] (inf: no check)
        max_velocity: plausible |qd| [rad/s] (inf: no check)
        max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
        max_velocity_step: plausible |qd change| per sample [rad/s]
    """
    class Params:
        """
        Parameters of PDGravity6: Params(**fields) starts from the C++ defaults (Params{}); Params.for_arm(arm, **fields) from the documented defaults for an arm (they differ only for FuzzyPDGravity, whose theta is 5 % of each torque limit).
        
        Fields:
            Kp: proportional gain [N m/rad]
            Kv: derivative gain on qd_d - qd [N m s/rad]
            Ts: sample time [s]
            max_hold_cycles: bad samples in a row before zero torque and a latched fault
            max_position: plausible |q| [rad] (inf: no check)
            max_velocity: plausible |qd| [rad/s] (inf: no check)
            max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            max_velocity_step: plausible |qd change| per sample [rad/s]
        """
        __hash__: typing.ClassVar[None] = None
        choices: typing.ClassVar[dict] = {}
        docs: typing.ClassVar[dict] = {'Kp': 'proportional gain [N m/rad]', 'Kv': 'derivative gain on qd_d - qd [N m s/rad]', 'Ts': 'sample time [s]', 'max_hold_cycles': 'bad samples in a row before zero torque and a latched fault', 'max_position': 'plausible |q| [rad] (inf: no check)', 'max_velocity': 'plausible |qd| [rad/s] (inf: no check)', 'max_position_step': 'plausible |q change| per sample [rad] (< 0: max_velocity * Ts)', 'max_velocity_step': 'plausible |qd change| per sample [rad/s]'}
        fields: typing.ClassVar[tuple] = ('Kp', 'Kv', 'Ts', 'max_hold_cycles', 'max_position', 'max_velocity', 'max_position_step', 'max_velocity_step')
        @staticmethod
        def for_arm(arm: fuzzyarm._core.Arm6, **kwargs) -> PDGravity6.Params:
            """
            The documented defaults for `arm`, the given fields replaced.
            """
        @staticmethod
        def from_dict(values: dict) -> PDGravity6.Params:
            """
            Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
            """
        def __copy__(self) -> PDGravity6.Params:
            ...
        def __deepcopy__(self, arg0: typing.Any) -> PDGravity6.Params:
            ...
        def __eq__(self, arg0: typing.Any) -> typing.Any:
            ...
        def __getstate__(self) -> dict:
            ...
        def __init__(self, **kwargs) -> None:
            """
            Every field at its default, the given ones (by name) replaced.
            """
        def __repr__(self) -> str:
            ...
        def __setstate__(self, arg0: dict) -> None:
            ...
        def copy(self) -> PDGravity6.Params:
            ...
        def to_dict(self) -> dict:
            """
            The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
            """
        def validate(self, arm: fuzzyarm._core.Arm6) -> None:
            """
            Raises ValueError naming the first bad field, as the controller's constructor does.
            """
        @property
        def Kp(self) -> typing.Any:
            """
            proportional gain [N m/rad]
            """
        @Kp.setter
        def Kp(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kv(self) -> typing.Any:
            """
            derivative gain on qd_d - qd [N m s/rad]
            """
        @Kv.setter
        def Kv(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ts(self) -> typing.Any:
            """
            sample time [s]
            """
        @Ts.setter
        def Ts(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_hold_cycles(self) -> typing.Any:
            """
            bad samples in a row before zero torque and a latched fault
            """
        @max_hold_cycles.setter
        def max_hold_cycles(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position(self) -> typing.Any:
            """
            plausible |q| [rad] (inf: no check)
            """
        @max_position.setter
        def max_position(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position_step(self) -> typing.Any:
            """
            plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            """
        @max_position_step.setter
        def max_position_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity(self) -> typing.Any:
            """
            plausible |qd| [rad/s] (inf: no check)
            """
        @max_velocity.setter
        def max_velocity(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity_step(self) -> typing.Any:
            """
            plausible |qd change| per sample [rad/s]
            """
        @max_velocity_step.setter
        def max_velocity_step(self, arg1: typing.Any) -> None:
            ...
    dof: typing.ClassVar[int] = 6
    name: typing.ClassVar[str] = 'pd-gravity'
    def __init__(self, arm: fuzzyarm._core.Arm6, params: typing.Any = {}) -> None:
        ...
    def copy(self) -> PDGravity6:
        """
        An independent copy (same parameters and state).
        """
    def reset(self, q: typing.Any = None, qd: typing.Any = None) -> None:
        """
        Clears internal states and a latched fault. With q (and qd, default 0) the arm's state at
        the restart: the first update is checked for a step against it (max_position_step).
        """
    def update(self, q: typing.Any, qd: typing.Any, q_d: typing.Any, qd_d: typing.Any = None, qdd_d: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        """
        One control step: torque (N,) for the measured state and the reference; never non-finite.
        """
    @property
    def parameters(self) -> PDGravity6.Params:
        """
        Parameters as this class's Params object (a copy).
        """
    @property
    def params(self) -> dict:
        """
        Parameters as a JSON-serializable dict (accepted back as keyword arguments).
        """
    @property
    def sample_time(self) -> float:
        ...
    @property
    def status(self) -> dict:
        """
        Status of the last update: saturation, fuzzy no-rule count, fault flags.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
class ComputedTorque6:
    """
    Computed torque (eq. 13): tau = M^(q)(qdd_d + Kv de + Kp e) + N^(q, qd).
    
    Parameters:
        Kp: proportional gain [1/s^2]
        Kv: derivative gain [1/s]
        Ts: sample time [s]
        max_hold_cycles: bad samples in a row before zero torque and a latched fault
        max_position: plausible |q| [rad] (inf: no check)
        max_velocity: plausible |qd| [rad/s] (inf: no check)
        max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
        max_velocity_step: plausible |qd change| per sample [rad/s]
    """
    class Params:
        """
        Parameters of ComputedTorque6: Params(**fields) starts from the C++ defaults (Params{}); Params.for_arm(arm, **fields) from the documented defaults for an arm (they differ only for FuzzyPDGravity, whose theta is 5 % of each torque limit).
        
        Fields:
            Kp: proportional gain [1/s^2]
            Kv: derivative gain [1/s]
            Ts: sample time [s]
            max_hold_cycles: bad samples in a row before zero torque and a latched fault
            max_position: plausible |q| [rad] (inf: no check)
            max_velocity: plausible |qd| [rad/s] (inf: no check)
            max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            max_velocity_step: plausible |qd change| per sample [rad/s]
        """
        __hash__: typing.ClassVar[None] = None
        choices: typing.ClassVar[dict] = {}
        docs: typing.ClassVar[dict] = {'Kp': 'proportional gain [1/s^2]', 'Kv': 'derivative gain [1/s]', 'Ts': 'sample time [s]', 'max_hold_cycles': 'bad samples in a row before zero torque and a latched fault', 'max_position': 'plausible |q| [rad] (inf: no check)', 'max_velocity': 'plausible |qd| [rad/s] (inf: no check)', 'max_position_step': 'plausible |q change| per sample [rad] (< 0: max_velocity * Ts)', 'max_velocity_step': 'plausible |qd change| per sample [rad/s]'}
        fields: typing.ClassVar[tuple] = ('Kp', 'Kv', 'Ts', 'max_hold_cycles', 'max_position', 'max_velocity', 'max_position_step', 'max_velocity_step')
        @staticmethod
        def for_arm(arm: fuzzyarm._core.Arm6, **kwargs) -> ComputedTorque6.Params:
            """
            The documented defaults for `arm`, the given fields replaced.
            """
        @staticmethod
        def from_dict(values: dict) -> ComputedTorque6.Params:
            """
            Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
            """
        def __copy__(self) -> ComputedTorque6.Params:
            ...
        def __deepcopy__(self, arg0: typing.Any) -> ComputedTorque6.Params:
            ...
        def __eq__(self, arg0: typing.Any) -> typing.Any:
            ...
        def __getstate__(self) -> dict:
            ...
        def __init__(self, **kwargs) -> None:
            """
            Every field at its default, the given ones (by name) replaced.
            """
        def __repr__(self) -> str:
            ...
        def __setstate__(self, arg0: dict) -> None:
            ...
        def copy(self) -> ComputedTorque6.Params:
            ...
        def to_dict(self) -> dict:
            """
            The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
            """
        def validate(self, arm: fuzzyarm._core.Arm6) -> None:
            """
            Raises ValueError naming the first bad field, as the controller's constructor does.
            """
        @property
        def Kp(self) -> typing.Any:
            """
            proportional gain [1/s^2]
            """
        @Kp.setter
        def Kp(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kv(self) -> typing.Any:
            """
            derivative gain [1/s]
            """
        @Kv.setter
        def Kv(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ts(self) -> typing.Any:
            """
            sample time [s]
            """
        @Ts.setter
        def Ts(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_hold_cycles(self) -> typing.Any:
            """
            bad samples in a row before zero torque and a latched fault
            """
        @max_hold_cycles.setter
        def max_hold_cycles(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position(self) -> typing.Any:
            """
            plausible |q| [rad] (inf: no check)
            """
        @max_position.setter
        def max_position(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position_step(self) -> typing.Any:
            """
            plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            """
        @max_position_step.setter
        def max_position_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity(self) -> typing.Any:
            """
            plausible |qd| [rad/s] (inf: no check)
            """
        @max_velocity.setter
        def max_velocity(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity_step(self) -> typing.Any:
            """
            plausible |qd change| per sample [rad/s]
            """
        @max_velocity_step.setter
        def max_velocity_step(self, arg1: typing.Any) -> None:
            ...
    dof: typing.ClassVar[int] = 6
    name: typing.ClassVar[str] = 'computed-torque'
    def __init__(self, arm: fuzzyarm._core.Arm6, params: typing.Any = {}) -> None:
        ...
    def copy(self) -> ComputedTorque6:
        """
        An independent copy (same parameters and state).
        """
    def reset(self, q: typing.Any = None, qd: typing.Any = None) -> None:
        """
        Clears internal states and a latched fault. With q (and qd, default 0) the arm's state at
        the restart: the first update is checked for a step against it (max_position_step).
        """
    def update(self, q: typing.Any, qd: typing.Any, q_d: typing.Any, qd_d: typing.Any = None, qdd_d: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        """
        One control step: torque (N,) for the measured state and the reference; never non-finite.
        """
    @property
    def parameters(self) -> ComputedTorque6.Params:
        """
        Parameters as this class's Params object (a copy).
        """
    @property
    def params(self) -> dict:
        """
        Parameters as a JSON-serializable dict (accepted back as keyword arguments).
        """
    @property
    def sample_time(self) -> float:
        ...
    @property
    def status(self) -> dict:
        """
        Status of the last update: saturation, fuzzy no-rule count, fault flags.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
class ModifiedPDGravity6:
    """
    Modified PD + gravity (eqs. 24-25): tau = Kp e + Kv de_f + G^(q).
    
    Parameters:
        Kp: proportional gain [N m/rad]
        Kv: gain on the boundary derivative [N m s/rad]
        A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
        Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
        derivative_method: discretization of eq. 24
        derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
        Ts: sample time [s]
        max_hold_cycles: bad samples in a row before zero torque and a latched fault
        max_position: plausible |q| [rad] (inf: no check)
        max_velocity: plausible |qd| [rad/s] (inf: no check)
        max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
        max_velocity_step: plausible |qd change| per sample [rad/s]
    """
    class Params:
        """
        Parameters of ModifiedPDGravity6: Params(**fields) starts from the C++ defaults (Params{}); Params.for_arm(arm, **fields) from the documented defaults for an arm (they differ only for FuzzyPDGravity, whose theta is 5 % of each torque limit).
        
        Fields:
            Kp: proportional gain [N m/rad]
            Kv: gain on the boundary derivative [N m s/rad]
            A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
            Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            derivative_method: discretization of eq. 24
            derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            Ts: sample time [s]
            max_hold_cycles: bad samples in a row before zero torque and a latched fault
            max_position: plausible |q| [rad] (inf: no check)
            max_velocity: plausible |qd| [rad/s] (inf: no check)
            max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            max_velocity_step: plausible |qd change| per sample [rad/s]
        """
        __hash__: typing.ClassVar[None] = None
        choices: typing.ClassVar[dict] = {'derivative_method': ('tustin', 'backward_euler', 'zoh')}
        docs: typing.ClassVar[dict] = {'Kp': 'proportional gain [N m/rad]', 'Kv': 'gain on the boundary derivative [N m s/rad]', 'A': 'boundary derivative A of eq. 24 (pole at A/100 rad/s)', 'Kf': 'boundary derivative gain K of eq. 24 (Kf = A: unit derivative)', 'derivative_method': 'discretization of eq. 24', 'derivative_kick': 'false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does', 'Ts': 'sample time [s]', 'max_hold_cycles': 'bad samples in a row before zero torque and a latched fault', 'max_position': 'plausible |q| [rad] (inf: no check)', 'max_velocity': 'plausible |qd| [rad/s] (inf: no check)', 'max_position_step': 'plausible |q change| per sample [rad] (< 0: max_velocity * Ts)', 'max_velocity_step': 'plausible |qd change| per sample [rad/s]'}
        fields: typing.ClassVar[tuple] = ('Kp', 'Kv', 'A', 'Kf', 'derivative_method', 'derivative_kick', 'Ts', 'max_hold_cycles', 'max_position', 'max_velocity', 'max_position_step', 'max_velocity_step')
        @staticmethod
        def for_arm(arm: fuzzyarm._core.Arm6, **kwargs) -> ModifiedPDGravity6.Params:
            """
            The documented defaults for `arm`, the given fields replaced.
            """
        @staticmethod
        def from_dict(values: dict) -> ModifiedPDGravity6.Params:
            """
            Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
            """
        def __copy__(self) -> ModifiedPDGravity6.Params:
            ...
        def __deepcopy__(self, arg0: typing.Any) -> ModifiedPDGravity6.Params:
            ...
        def __eq__(self, arg0: typing.Any) -> typing.Any:
            ...
        def __getstate__(self) -> dict:
            ...
        def __init__(self, **kwargs) -> None:
            """
            Every field at its default, the given ones (by name) replaced.
            """
        def __repr__(self) -> str:
            ...
        def __setstate__(self, arg0: dict) -> None:
            ...
        def copy(self) -> ModifiedPDGravity6.Params:
            ...
        def to_dict(self) -> dict:
            """
            The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
            """
        def validate(self, arm: fuzzyarm._core.Arm6) -> None:
            """
            Raises ValueError naming the first bad field, as the controller's constructor does.
            """
        @property
        def A(self) -> typing.Any:
            """
            boundary derivative A of eq. 24 (pole at A/100 rad/s)
            """
        @A.setter
        def A(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kf(self) -> typing.Any:
            """
            boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            """
        @Kf.setter
        def Kf(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kp(self) -> typing.Any:
            """
            proportional gain [N m/rad]
            """
        @Kp.setter
        def Kp(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kv(self) -> typing.Any:
            """
            gain on the boundary derivative [N m s/rad]
            """
        @Kv.setter
        def Kv(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ts(self) -> typing.Any:
            """
            sample time [s]
            """
        @Ts.setter
        def Ts(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_kick(self) -> typing.Any:
            """
            false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            """
        @derivative_kick.setter
        def derivative_kick(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_method(self) -> typing.Any:
            """
            discretization of eq. 24
            """
        @derivative_method.setter
        def derivative_method(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_hold_cycles(self) -> typing.Any:
            """
            bad samples in a row before zero torque and a latched fault
            """
        @max_hold_cycles.setter
        def max_hold_cycles(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position(self) -> typing.Any:
            """
            plausible |q| [rad] (inf: no check)
            """
        @max_position.setter
        def max_position(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position_step(self) -> typing.Any:
            """
            plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            """
        @max_position_step.setter
        def max_position_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity(self) -> typing.Any:
            """
            plausible |qd| [rad/s] (inf: no check)
            """
        @max_velocity.setter
        def max_velocity(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity_step(self) -> typing.Any:
            """
            plausible |qd change| per sample [rad/s]
            """
        @max_velocity_step.setter
        def max_velocity_step(self, arg1: typing.Any) -> None:
            ...
    dof: typing.ClassVar[int] = 6
    name: typing.ClassVar[str] = 'modified-pd-gravity'
    def __init__(self, arm: fuzzyarm._core.Arm6, params: typing.Any = {}) -> None:
        ...
    def copy(self) -> ModifiedPDGravity6:
        """
        An independent copy (same parameters and state).
        """
    def reset(self, q: typing.Any = None, qd: typing.Any = None) -> None:
        """
        Clears internal states and a latched fault. With q (and qd, default 0) the arm's state at
        the restart: the first update is checked for a step against it (max_position_step).
        """
    def update(self, q: typing.Any, qd: typing.Any, q_d: typing.Any, qd_d: typing.Any = None, qdd_d: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        """
        One control step: torque (N,) for the measured state and the reference; never non-finite.
        """
    @property
    def parameters(self) -> ModifiedPDGravity6.Params:
        """
        Parameters as this class's Params object (a copy).
        """
    @property
    def params(self) -> dict:
        """
        Parameters as a JSON-serializable dict (accepted back as keyword arguments).
        """
    @property
    def sample_time(self) -> float:
        ...
    @property
    def status(self) -> dict:
        """
        Status of the last update: saturation, fuzzy no-rule count, fault flags.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
class FuzzyPDGravity6:
    """
    The paper's controller (eq. 26): tau = theta F(.) + M^(q)(qdd_d + Kp_a e + Kv_a de_f) + G^(q), online tuning of eq. 30.
    
    Parameters:
        Kp: proportional gain inside M^ [1/s^2]
        Kv: derivative gain inside M^ [1/s]
        theta: fuzzy gain updating factor of eqs. 27-29 [N m]
        rule_base: built-in rule base: 7 rules on s, or 49 rules on (e, de)
        E: error scale of the 49-rule input [rad]
        dE: error-rate scale of the 49-rule input [rad/s]
        lambda: s = de_f + lambda e of the 7-rule input [1/s]
        S_scale: scale of s for the 7-rule input [rad/s]
        inertia: M^ of eq. 26: the model's M(q), or the identity
        A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
        Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
        derivative_method: discretization of eq. 24
        derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
        tuning_mode: eq. 30 online tuning: bounded (default), literal, off
        K: eq. 30's K [1/s]
        gamma: bounded mode: alpha = min(alpha_max, 1 + gamma |s|) [s/rad]
        alpha_max: bounded mode: largest alpha
        integral_limit: bound on the error integral of eq. 30 [rad s]
        Ts: sample time [s]
        max_hold_cycles: bad samples in a row before zero torque and a latched fault
        max_position: plausible |q| [rad] (inf: no check)
        max_velocity: plausible |qd| [rad/s] (inf: no check)
        max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
        max_velocity_step: plausible |qd change| per sample [rad/s]
    """
    class Params:
        """
        Parameters of FuzzyPDGravity6: Params(**fields) starts from the C++ defaults (Params{}); Params.for_arm(arm, **fields) from the documented defaults for an arm (they differ only for FuzzyPDGravity, whose theta is 5 % of each torque limit).
        
        Fields:
            Kp: proportional gain inside M^ [1/s^2]
            Kv: derivative gain inside M^ [1/s]
            theta: fuzzy gain updating factor of eqs. 27-29 [N m]
            rule_base: built-in rule base: 7 rules on s, or 49 rules on (e, de)
            E: error scale of the 49-rule input [rad]
            dE: error-rate scale of the 49-rule input [rad/s]
            lambda: s = de_f + lambda e of the 7-rule input [1/s]
            S_scale: scale of s for the 7-rule input [rad/s]
            inertia: M^ of eq. 26: the model's M(q), or the identity
            A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
            Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            derivative_method: discretization of eq. 24
            derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            tuning_mode: eq. 30 online tuning: bounded (default), literal, off
            K: eq. 30's K [1/s]
            gamma: bounded mode: alpha = min(alpha_max, 1 + gamma |s|) [s/rad]
            alpha_max: bounded mode: largest alpha
            integral_limit: bound on the error integral of eq. 30 [rad s]
            Ts: sample time [s]
            max_hold_cycles: bad samples in a row before zero torque and a latched fault
            max_position: plausible |q| [rad] (inf: no check)
            max_velocity: plausible |qd| [rad/s] (inf: no check)
            max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            max_velocity_step: plausible |qd change| per sample [rad/s]
        """
        __hash__: typing.ClassVar[None] = None
        choices: typing.ClassVar[dict] = {'rule_base': ('7', '49'), 'inertia': ('model', 'identity'), 'derivative_method': ('tustin', 'backward_euler', 'zoh'), 'tuning_mode': ('bounded', 'literal', 'off')}
        docs: typing.ClassVar[dict] = {'Kp': 'proportional gain inside M^ [1/s^2]', 'Kv': 'derivative gain inside M^ [1/s]', 'theta': 'fuzzy gain updating factor of eqs. 27-29 [N m]', 'rule_base': 'built-in rule base: 7 rules on s, or 49 rules on (e, de)', 'E': 'error scale of the 49-rule input [rad]', 'dE': 'error-rate scale of the 49-rule input [rad/s]', 'lambda': 's = de_f + lambda e of the 7-rule input [1/s]', 'S_scale': 'scale of s for the 7-rule input [rad/s]', 'inertia': "M^ of eq. 26: the model's M(q), or the identity", 'A': 'boundary derivative A of eq. 24 (pole at A/100 rad/s)', 'Kf': 'boundary derivative gain K of eq. 24 (Kf = A: unit derivative)', 'derivative_method': 'discretization of eq. 24', 'derivative_kick': 'false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does', 'tuning_mode': 'eq. 30 online tuning: bounded (default), literal, off', 'K': "eq. 30's K [1/s]", 'gamma': 'bounded mode: alpha = min(alpha_max, 1 + gamma |s|) [s/rad]', 'alpha_max': 'bounded mode: largest alpha', 'integral_limit': 'bound on the error integral of eq. 30 [rad s]', 'Ts': 'sample time [s]', 'max_hold_cycles': 'bad samples in a row before zero torque and a latched fault', 'max_position': 'plausible |q| [rad] (inf: no check)', 'max_velocity': 'plausible |qd| [rad/s] (inf: no check)', 'max_position_step': 'plausible |q change| per sample [rad] (< 0: max_velocity * Ts)', 'max_velocity_step': 'plausible |qd change| per sample [rad/s]'}
        fields: typing.ClassVar[tuple] = ('Kp', 'Kv', 'theta', 'rule_base', 'E', 'dE', 'lambda', 'S_scale', 'inertia', 'A', 'Kf', 'derivative_method', 'derivative_kick', 'tuning_mode', 'K', 'gamma', 'alpha_max', 'integral_limit', 'Ts', 'max_hold_cycles', 'max_position', 'max_velocity', 'max_position_step', 'max_velocity_step')
        @staticmethod
        def for_arm(arm: fuzzyarm._core.Arm6, **kwargs) -> FuzzyPDGravity6.Params:
            """
            The documented defaults for `arm`, the given fields replaced.
            """
        @staticmethod
        def from_dict(values: dict) -> FuzzyPDGravity6.Params:
            """
            Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
            """
        def __copy__(self) -> FuzzyPDGravity6.Params:
            ...
        def __deepcopy__(self, arg0: typing.Any) -> FuzzyPDGravity6.Params:
            ...
        def __eq__(self, arg0: typing.Any) -> typing.Any:
            ...
        def __getstate__(self) -> dict:
            ...
        def __init__(self, **kwargs) -> None:
            """
            Every field at its default, the given ones (by name) replaced.
            """
        def __repr__(self) -> str:
            ...
        def __setstate__(self, arg0: dict) -> None:
            ...
        def copy(self) -> FuzzyPDGravity6.Params:
            ...
        def to_dict(self) -> dict:
            """
            The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
            """
        def validate(self, arm: fuzzyarm._core.Arm6) -> None:
            """
            Raises ValueError naming the first bad field, as the controller's constructor does.
            """
        @property
        def A(self) -> typing.Any:
            """
            boundary derivative A of eq. 24 (pole at A/100 rad/s)
            """
        @A.setter
        def A(self, arg1: typing.Any) -> None:
            ...
        @property
        def E(self) -> typing.Any:
            """
            error scale of the 49-rule input [rad]
            """
        @E.setter
        def E(self, arg1: typing.Any) -> None:
            ...
        @property
        def K(self) -> typing.Any:
            """
            eq. 30's K [1/s]
            """
        @K.setter
        def K(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kf(self) -> typing.Any:
            """
            boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            """
        @Kf.setter
        def Kf(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kp(self) -> typing.Any:
            """
            proportional gain inside M^ [1/s^2]
            """
        @Kp.setter
        def Kp(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kv(self) -> typing.Any:
            """
            derivative gain inside M^ [1/s]
            """
        @Kv.setter
        def Kv(self, arg1: typing.Any) -> None:
            ...
        @property
        def S_scale(self) -> typing.Any:
            """
            scale of s for the 7-rule input [rad/s]
            """
        @S_scale.setter
        def S_scale(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ts(self) -> typing.Any:
            """
            sample time [s]
            """
        @Ts.setter
        def Ts(self, arg1: typing.Any) -> None:
            ...
        @property
        def alpha_max(self) -> typing.Any:
            """
            bounded mode: largest alpha
            """
        @alpha_max.setter
        def alpha_max(self, arg1: typing.Any) -> None:
            ...
        @property
        def dE(self) -> typing.Any:
            """
            error-rate scale of the 49-rule input [rad/s]
            """
        @dE.setter
        def dE(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_kick(self) -> typing.Any:
            """
            false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            """
        @derivative_kick.setter
        def derivative_kick(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_method(self) -> typing.Any:
            """
            discretization of eq. 24
            """
        @derivative_method.setter
        def derivative_method(self, arg1: typing.Any) -> None:
            ...
        @property
        def gamma(self) -> typing.Any:
            """
            bounded mode: alpha = min(alpha_max, 1 + gamma |s|) [s/rad]
            """
        @gamma.setter
        def gamma(self, arg1: typing.Any) -> None:
            ...
        @property
        def inertia(self) -> typing.Any:
            """
            M^ of eq. 26: the model's M(q), or the identity
            """
        @inertia.setter
        def inertia(self, arg1: typing.Any) -> None:
            ...
        @property
        def integral_limit(self) -> typing.Any:
            """
            bound on the error integral of eq. 30 [rad s]
            """
        @integral_limit.setter
        def integral_limit(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_hold_cycles(self) -> typing.Any:
            """
            bad samples in a row before zero torque and a latched fault
            """
        @max_hold_cycles.setter
        def max_hold_cycles(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position(self) -> typing.Any:
            """
            plausible |q| [rad] (inf: no check)
            """
        @max_position.setter
        def max_position(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position_step(self) -> typing.Any:
            """
            plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            """
        @max_position_step.setter
        def max_position_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity(self) -> typing.Any:
            """
            plausible |qd| [rad/s] (inf: no check)
            """
        @max_velocity.setter
        def max_velocity(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity_step(self) -> typing.Any:
            """
            plausible |qd change| per sample [rad/s]
            """
        @max_velocity_step.setter
        def max_velocity_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def rule_base(self) -> typing.Any:
            """
            built-in rule base: 7 rules on s, or 49 rules on (e, de)
            """
        @rule_base.setter
        def rule_base(self, arg1: typing.Any) -> None:
            ...
        @property
        def theta(self) -> typing.Any:
            """
            fuzzy gain updating factor of eqs. 27-29 [N m]
            """
        @theta.setter
        def theta(self, arg1: typing.Any) -> None:
            ...
        @property
        def tuning_mode(self) -> typing.Any:
            """
            eq. 30 online tuning: bounded (default), literal, off
            """
        @tuning_mode.setter
        def tuning_mode(self, arg1: typing.Any) -> None:
            ...
    dof: typing.ClassVar[int] = 6
    name: typing.ClassVar[str] = 'fuzzy-pd-gravity'
    def __init__(self, arm: fuzzyarm._core.Arm6, params: typing.Any = {}, fuzzy_system: typing.Any = None, basis_sources: typing.Any = None, basis_adaptation: typing.Any = None) -> None:
        ...
    def copy(self) -> FuzzyPDGravity6:
        """
        An independent copy (same parameters and state).
        """
    def reset(self, q: typing.Any = None, qd: typing.Any = None) -> None:
        """
        Clears internal states and a latched fault. With q (and qd, default 0) the arm's state at
        the restart: the first update is checked for a step against it (max_position_step).
        """
    def update(self, q: typing.Any, qd: typing.Any, q_d: typing.Any, qd_d: typing.Any = None, qdd_d: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        """
        One control step: torque (N,) for the measured state and the reference; never non-finite.
        """
    @property
    def basis_expansion(self) -> typing.Any:
        """
        A copy of the basis-function term's expansion with its current (adapted) consequents, or None for the Mamdani term.
        """
    @property
    def fuzzy_system(self) -> fuzzyarm._core.fuzzy.System:
        """
        A copy of the Mamdani fuzzy system (a fuzzyarm.fuzzy.System; unused with a basis term).
        """
    @property
    def fuzzy_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        """
        tau_fuzzy of the last update [N m]
        """
    @property
    def gain_factor(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        """
        alpha of eq. 30 in the last update
        """
    @property
    def parameters(self) -> FuzzyPDGravity6.Params:
        """
        Parameters as this class's Params object (a copy).
        """
    @property
    def params(self) -> dict:
        """
        Parameters as a JSON-serializable dict (accepted back as keyword arguments).
        """
    @property
    def sample_time(self) -> float:
        ...
    @property
    def status(self) -> dict:
        """
        Status of the last update: saturation, fuzzy no-rule count, fault flags.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
class PID7:
    """
    PID of eq. 12 with the boundary derivative of eq. 24; e = q_d - q.
    
    Parameters:
        Kp: proportional gain [N m/rad]
        Kv: derivative gain [N m s/rad]
        Ki: integral gain [N m/(rad s)]
        A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
        Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
        derivative_method: discretization of eq. 24
        derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
        Ts: sample time [s]
        max_hold_cycles: bad samples in a row before zero torque and a latched fault
        max_position: plausible |q| [rad] (inf: no check)
        max_velocity: plausible |qd| [rad/s] (inf: no check)
        max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
        max_velocity_step: plausible |qd change| per sample [rad/s]
    """
    class Params:
        """
        Parameters of PID7: Params(**fields) starts from the C++ defaults (Params{}); Params.for_arm(arm, **fields) from the documented defaults for an arm (they differ only for FuzzyPDGravity, whose theta is 5 % of each torque limit).
        
        Fields:
            Kp: proportional gain [N m/rad]
            Kv: derivative gain [N m s/rad]
            Ki: integral gain [N m/(rad s)]
            A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
            Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            derivative_method: discretization of eq. 24
            derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            Ts: sample time [s]
            max_hold_cycles: bad samples in a row before zero torque and a latched fault
            max_position: plausible |q| [rad] (inf: no check)
            max_velocity: plausible |qd| [rad/s] (inf: no check)
            max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            max_velocity_step: plausible |qd change| per sample [rad/s]
        """
        __hash__: typing.ClassVar[None] = None
        choices: typing.ClassVar[dict] = {'derivative_method': ('tustin', 'backward_euler', 'zoh')}
        docs: typing.ClassVar[dict] = {'Kp': 'proportional gain [N m/rad]', 'Kv': 'derivative gain [N m s/rad]', 'Ki': 'integral gain [N m/(rad s)]', 'A': 'boundary derivative A of eq. 24 (pole at A/100 rad/s)', 'Kf': 'boundary derivative gain K of eq. 24 (Kf = A: unit derivative)', 'derivative_method': 'discretization of eq. 24', 'derivative_kick': 'false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does', 'Ts': 'sample time [s]', 'max_hold_cycles': 'bad samples in a row before zero torque and a latched fault', 'max_position': 'plausible |q| [rad] (inf: no check)', 'max_velocity': 'plausible |qd| [rad/s] (inf: no check)', 'max_position_step': 'plausible |q change| per sample [rad] (< 0: max_velocity * Ts)', 'max_velocity_step': 'plausible |qd change| per sample [rad/s]'}
        fields: typing.ClassVar[tuple] = ('Kp', 'Kv', 'Ki', 'A', 'Kf', 'derivative_method', 'derivative_kick', 'Ts', 'max_hold_cycles', 'max_position', 'max_velocity', 'max_position_step', 'max_velocity_step')
        @staticmethod
        def for_arm(arm: fuzzyarm._core.Arm7, **kwargs) -> PID7.Params:
            """
            The documented defaults for `arm`, the given fields replaced.
            """
        @staticmethod
        def from_dict(values: dict) -> PID7.Params:
            """
            Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
            """
        def __copy__(self) -> PID7.Params:
            ...
        def __deepcopy__(self, arg0: typing.Any) -> PID7.Params:
            ...
        def __eq__(self, arg0: typing.Any) -> typing.Any:
            ...
        def __getstate__(self) -> dict:
            ...
        def __init__(self, **kwargs) -> None:
            """
            Every field at its default, the given ones (by name) replaced.
            """
        def __repr__(self) -> str:
            ...
        def __setstate__(self, arg0: dict) -> None:
            ...
        def copy(self) -> PID7.Params:
            ...
        def to_dict(self) -> dict:
            """
            The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
            """
        def validate(self, arm: fuzzyarm._core.Arm7) -> None:
            """
            Raises ValueError naming the first bad field, as the controller's constructor does.
            """
        @property
        def A(self) -> typing.Any:
            """
            boundary derivative A of eq. 24 (pole at A/100 rad/s)
            """
        @A.setter
        def A(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kf(self) -> typing.Any:
            """
            boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            """
        @Kf.setter
        def Kf(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ki(self) -> typing.Any:
            """
            integral gain [N m/(rad s)]
            """
        @Ki.setter
        def Ki(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kp(self) -> typing.Any:
            """
            proportional gain [N m/rad]
            """
        @Kp.setter
        def Kp(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kv(self) -> typing.Any:
            """
            derivative gain [N m s/rad]
            """
        @Kv.setter
        def Kv(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ts(self) -> typing.Any:
            """
            sample time [s]
            """
        @Ts.setter
        def Ts(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_kick(self) -> typing.Any:
            """
            false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            """
        @derivative_kick.setter
        def derivative_kick(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_method(self) -> typing.Any:
            """
            discretization of eq. 24
            """
        @derivative_method.setter
        def derivative_method(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_hold_cycles(self) -> typing.Any:
            """
            bad samples in a row before zero torque and a latched fault
            """
        @max_hold_cycles.setter
        def max_hold_cycles(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position(self) -> typing.Any:
            """
            plausible |q| [rad] (inf: no check)
            """
        @max_position.setter
        def max_position(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position_step(self) -> typing.Any:
            """
            plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            """
        @max_position_step.setter
        def max_position_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity(self) -> typing.Any:
            """
            plausible |qd| [rad/s] (inf: no check)
            """
        @max_velocity.setter
        def max_velocity(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity_step(self) -> typing.Any:
            """
            plausible |qd change| per sample [rad/s]
            """
        @max_velocity_step.setter
        def max_velocity_step(self, arg1: typing.Any) -> None:
            ...
    dof: typing.ClassVar[int] = 7
    name: typing.ClassVar[str] = 'pid'
    def __init__(self, arm: fuzzyarm._core.Arm7, params: typing.Any = {}) -> None:
        ...
    def copy(self) -> PID7:
        """
        An independent copy (same parameters and state).
        """
    def reset(self, q: typing.Any = None, qd: typing.Any = None) -> None:
        """
        Clears internal states and a latched fault. With q (and qd, default 0) the arm's state at
        the restart: the first update is checked for a step against it (max_position_step).
        """
    def update(self, q: typing.Any, qd: typing.Any, q_d: typing.Any, qd_d: typing.Any = None, qdd_d: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        """
        One control step: torque (N,) for the measured state and the reference; never non-finite.
        """
    @property
    def integral(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    @property
    def parameters(self) -> PID7.Params:
        """
        Parameters as this class's Params object (a copy).
        """
    @property
    def params(self) -> dict:
        """
        Parameters as a JSON-serializable dict (accepted back as keyword arguments).
        """
    @property
    def sample_time(self) -> float:
        ...
    @property
    def status(self) -> dict:
        """
        Status of the last update: saturation, fuzzy no-rule count, fault flags.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
class PDGravity7:
    """
    PD + gravity: tau = Kp e + Kv de + G^(q).
    
    Parameters:
        Kp: proportional gain [N m/rad]
        Kv: derivative gain on qd_d - qd [N m s/rad]
        Ts: sample time [s]
        max_hold_cycles: bad samples in a row before zero torque and a latched fault
        max_position: plausible |q| [rad] (inf: no check)
        max_velocity: plausible |qd| [rad/s] (inf: no check)
        max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
        max_velocity_step: plausible |qd change| per sample [rad/s]
    """
    class Params:
        """
        Parameters of PDGravity7: Params(**fields) starts from the C++ defaults (Params{}); Params.for_arm(arm, **fields) from the documented defaults for an arm (they differ only for FuzzyPDGravity, whose theta is 5 % of each torque limit).
        
        Fields:
            Kp: proportional gain [N m/rad]
            Kv: derivative gain on qd_d - qd [N m s/rad]
            Ts: sample time [s]
            max_hold_cycles: bad samples in a row before zero torque and a latched fault
            max_position: plausible |q| [rad] (inf: no check)
            max_velocity: plausible |qd| [rad/s] (inf: no check)
            max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            max_velocity_step: plausible |qd change| per sample [rad/s]
        """
        __hash__: typing.ClassVar[None] = None
        choices: typing.ClassVar[dict] = {}
        docs: typing.ClassVar[dict] = {'Kp': 'proportional gain [N m/rad]', 'Kv': 'derivative gain on qd_d - qd [N m s/rad]', 'Ts': 'sample time [s]', 'max_hold_cycles': 'bad samples in a row before zero torque and a latched fault', 'max_position': 'plausible |q| [rad] (inf: no check)', 'max_velocity': 'plausible |qd| [rad/s] (inf: no check)', 'max_position_step': 'plausible |q change| per sample [rad] (< 0: max_velocity * Ts)', 'max_velocity_step': 'plausible |qd change| per sample [rad/s]'}
        fields: typing.ClassVar[tuple] = ('Kp', 'Kv', 'Ts', 'max_hold_cycles', 'max_position', 'max_velocity', 'max_position_step', 'max_velocity_step')
        @staticmethod
        def for_arm(arm: fuzzyarm._core.Arm7, **kwargs) -> PDGravity7.Params:
            """
            The documented defaults for `arm`, the given fields replaced.
            """
        @staticmethod
        def from_dict(values: dict) -> PDGravity7.Params:
            """
            Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
            """
        def __copy__(self) -> PDGravity7.Params:
            ...
        def __deepcopy__(self, arg0: typing.Any) -> PDGravity7.Params:
            ...
        def __eq__(self, arg0: typing.Any) -> typing.Any:
            ...
        def __getstate__(self) -> dict:
            ...
        def __init__(self, **kwargs) -> None:
            """
            Every field at its default, the given ones (by name) replaced.
            """
        def __repr__(self) -> str:
            ...
        def __setstate__(self, arg0: dict) -> None:
            ...
        def copy(self) -> PDGravity7.Params:
            ...
        def to_dict(self) -> dict:
            """
            The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
            """
        def validate(self, arm: fuzzyarm._core.Arm7) -> None:
            """
            Raises ValueError naming the first bad field, as the controller's constructor does.
            """
        @property
        def Kp(self) -> typing.Any:
            """
            proportional gain [N m/rad]
            """
        @Kp.setter
        def Kp(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kv(self) -> typing.Any:
            """
            derivative gain on qd_d - qd [N m s/rad]
            """
        @Kv.setter
        def Kv(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ts(self) -> typing.Any:
            """
            sample time [s]
            """
        @Ts.setter
        def Ts(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_hold_cycles(self) -> typing.Any:
            """
            bad samples in a row before zero torque and a latched fault
            """
        @max_hold_cycles.setter
        def max_hold_cycles(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position(self) -> typing.Any:
            """
            plausible |q| [rad] (inf: no check)
            """
        @max_position.setter
        def max_position(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position_step(self) -> typing.Any:
            """
            plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            """
        @max_position_step.setter
        def max_position_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity(self) -> typing.Any:
            """
            plausible |qd| [rad/s] (inf: no check)
            """
        @max_velocity.setter
        def max_velocity(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity_step(self) -> typing.Any:
            """
            plausible |qd change| per sample [rad/s]
            """
        @max_velocity_step.setter
        def max_velocity_step(self, arg1: typing.Any) -> None:
            ...
    dof: typing.ClassVar[int] = 7
    name: typing.ClassVar[str] = 'pd-gravity'
    def __init__(self, arm: fuzzyarm._core.Arm7, params: typing.Any = {}) -> None:
        ...
    def copy(self) -> PDGravity7:
        """
        An independent copy (same parameters and state).
        """
    def reset(self, q: typing.Any = None, qd: typing.Any = None) -> None:
        """
        Clears internal states and a latched fault. With q (and qd, default 0) the arm's state at
        the restart: the first update is checked for a step against it (max_position_step).
        """
    def update(self, q: typing.Any, qd: typing.Any, q_d: typing.Any, qd_d: typing.Any = None, qdd_d: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        """
        One control step: torque (N,) for the measured state and the reference; never non-finite.
        """
    @property
    def parameters(self) -> PDGravity7.Params:
        """
        Parameters as this class's Params object (a copy).
        """
    @property
    def params(self) -> dict:
        """
        Parameters as a JSON-serializable dict (accepted back as keyword arguments).
        """
    @property
    def sample_time(self) -> float:
        ...
    @property
    def status(self) -> dict:
        """
        Status of the last update: saturation, fuzzy no-rule count, fault flags.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
class ComputedTorque7:
    """
    Computed torque (eq. 13): tau = M^(q)(qdd_d + Kv de + Kp e) + N^(q, qd).
    
    Parameters:
        Kp: proportional gain [1/s^2]
        Kv: derivative gain [1/s]
        Ts: sample time [s]
        max_hold_cycles: bad samples in a row before zero torque and a latched fault
        max_position: plausible |q| [rad] (inf: no check)
        max_velocity: plausible |qd| [rad/s] (inf: no check)
        max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
        max_velocity_step: plausible |qd change| per sample [rad/s]
    """
    class Params:
        """
        Parameters of ComputedTorque7: Params(**fields) starts from the C++ defaults (Params{}); Params.for_arm(arm, **fields) from the documented defaults for an arm (they differ only for FuzzyPDGravity, whose theta is 5 % of each torque limit).
        
        Fields:
            Kp: proportional gain [1/s^2]
            Kv: derivative gain [1/s]
            Ts: sample time [s]
            max_hold_cycles: bad samples in a row before zero torque and a latched fault
            max_position: plausible |q| [rad] (inf: no check)
            max_velocity: plausible |qd| [rad/s] (inf: no check)
            max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            max_velocity_step: plausible |qd change| per sample [rad/s]
        """
        __hash__: typing.ClassVar[None] = None
        choices: typing.ClassVar[dict] = {}
        docs: typing.ClassVar[dict] = {'Kp': 'proportional gain [1/s^2]', 'Kv': 'derivative gain [1/s]', 'Ts': 'sample time [s]', 'max_hold_cycles': 'bad samples in a row before zero torque and a latched fault', 'max_position': 'plausible |q| [rad] (inf: no check)', 'max_velocity': 'plausible |qd| [rad/s] (inf: no check)', 'max_position_step': 'plausible |q change| per sample [rad] (< 0: max_velocity * Ts)', 'max_velocity_step': 'plausible |qd change| per sample [rad/s]'}
        fields: typing.ClassVar[tuple] = ('Kp', 'Kv', 'Ts', 'max_hold_cycles', 'max_position', 'max_velocity', 'max_position_step', 'max_velocity_step')
        @staticmethod
        def for_arm(arm: fuzzyarm._core.Arm7, **kwargs) -> ComputedTorque7.Params:
            """
            The documented defaults for `arm`, the given fields replaced.
            """
        @staticmethod
        def from_dict(values: dict) -> ComputedTorque7.Params:
            """
            Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
            """
        def __copy__(self) -> ComputedTorque7.Params:
            ...
        def __deepcopy__(self, arg0: typing.Any) -> ComputedTorque7.Params:
            ...
        def __eq__(self, arg0: typing.Any) -> typing.Any:
            ...
        def __getstate__(self) -> dict:
            ...
        def __init__(self, **kwargs) -> None:
            """
            Every field at its default, the given ones (by name) replaced.
            """
        def __repr__(self) -> str:
            ...
        def __setstate__(self, arg0: dict) -> None:
            ...
        def copy(self) -> ComputedTorque7.Params:
            ...
        def to_dict(self) -> dict:
            """
            The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
            """
        def validate(self, arm: fuzzyarm._core.Arm7) -> None:
            """
            Raises ValueError naming the first bad field, as the controller's constructor does.
            """
        @property
        def Kp(self) -> typing.Any:
            """
            proportional gain [1/s^2]
            """
        @Kp.setter
        def Kp(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kv(self) -> typing.Any:
            """
            derivative gain [1/s]
            """
        @Kv.setter
        def Kv(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ts(self) -> typing.Any:
            """
            sample time [s]
            """
        @Ts.setter
        def Ts(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_hold_cycles(self) -> typing.Any:
            """
            bad samples in a row before zero torque and a latched fault
            """
        @max_hold_cycles.setter
        def max_hold_cycles(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position(self) -> typing.Any:
            """
            plausible |q| [rad] (inf: no check)
            """
        @max_position.setter
        def max_position(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position_step(self) -> typing.Any:
            """
            plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            """
        @max_position_step.setter
        def max_position_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity(self) -> typing.Any:
            """
            plausible |qd| [rad/s] (inf: no check)
            """
        @max_velocity.setter
        def max_velocity(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity_step(self) -> typing.Any:
            """
            plausible |qd change| per sample [rad/s]
            """
        @max_velocity_step.setter
        def max_velocity_step(self, arg1: typing.Any) -> None:
            ...
    dof: typing.ClassVar[int] = 7
    name: typing.ClassVar[str] = 'computed-torque'
    def __init__(self, arm: fuzzyarm._core.Arm7, params: typing.Any = {}) -> None:
        ...
    def copy(self) -> ComputedTorque7:
        """
        An independent copy (same parameters and state).
        """
    def reset(self, q: typing.Any = None, qd: typing.Any = None) -> None:
        """
        Clears internal states and a latched fault. With q (and qd, default 0) the arm's state at
        the restart: the first update is checked for a step against it (max_position_step).
        """
    def update(self, q: typing.Any, qd: typing.Any, q_d: typing.Any, qd_d: typing.Any = None, qdd_d: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        """
        One control step: torque (N,) for the measured state and the reference; never non-finite.
        """
    @property
    def parameters(self) -> ComputedTorque7.Params:
        """
        Parameters as this class's Params object (a copy).
        """
    @property
    def params(self) -> dict:
        """
        Parameters as a JSON-serializable dict (accepted back as keyword arguments).
        """
    @property
    def sample_time(self) -> float:
        ...
    @property
    def status(self) -> dict:
        """
        Status of the last update: saturation, fuzzy no-rule count, fault flags.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
class ModifiedPDGravity7:
    """
    Modified PD + gravity (eqs. 24-25): tau = Kp e + Kv de_f + G^(q).
    
    Parameters:
        Kp: proportional gain [N m/rad]
        Kv: gain on the boundary derivative [N m s/rad]
        A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
        Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
        derivative_method: discretization of eq. 24
        derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
        Ts: sample time [s]
        max_hold_cycles: bad samples in a row before zero torque and a latched fault
        max_position: plausible |q| [rad] (inf: no check)
        max_velocity: plausible |qd| [rad/s] (inf: no check)
        max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
        max_velocity_step: plausible |qd change| per sample [rad/s]
    """
    class Params:
        """
        Parameters of ModifiedPDGravity7: Params(**fields) starts from the C++ defaults (Params{}); Params.for_arm(arm, **fields) from the documented defaults for an arm (they differ only for FuzzyPDGravity, whose theta is 5 % of each torque limit).
        
        Fields:
            Kp: proportional gain [N m/rad]
            Kv: gain on the boundary derivative [N m s/rad]
            A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
            Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            derivative_method: discretization of eq. 24
            derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            Ts: sample time [s]
            max_hold_cycles: bad samples in a row before zero torque and a latched fault
            max_position: plausible |q| [rad] (inf: no check)
            max_velocity: plausible |qd| [rad/s] (inf: no check)
            max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            max_velocity_step: plausible |qd change| per sample [rad/s]
        """
        __hash__: typing.ClassVar[None] = None
        choices: typing.ClassVar[dict] = {'derivative_method': ('tustin', 'backward_euler', 'zoh')}
        docs: typing.ClassVar[dict] = {'Kp': 'proportional gain [N m/rad]', 'Kv': 'gain on the boundary derivative [N m s/rad]', 'A': 'boundary derivative A of eq. 24 (pole at A/100 rad/s)', 'Kf': 'boundary derivative gain K of eq. 24 (Kf = A: unit derivative)', 'derivative_method': 'discretization of eq. 24', 'derivative_kick': 'false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does', 'Ts': 'sample time [s]', 'max_hold_cycles': 'bad samples in a row before zero torque and a latched fault', 'max_position': 'plausible |q| [rad] (inf: no check)', 'max_velocity': 'plausible |qd| [rad/s] (inf: no check)', 'max_position_step': 'plausible |q change| per sample [rad] (< 0: max_velocity * Ts)', 'max_velocity_step': 'plausible |qd change| per sample [rad/s]'}
        fields: typing.ClassVar[tuple] = ('Kp', 'Kv', 'A', 'Kf', 'derivative_method', 'derivative_kick', 'Ts', 'max_hold_cycles', 'max_position', 'max_velocity', 'max_position_step', 'max_velocity_step')
        @staticmethod
        def for_arm(arm: fuzzyarm._core.Arm7, **kwargs) -> ModifiedPDGravity7.Params:
            """
            The documented defaults for `arm`, the given fields replaced.
            """
        @staticmethod
        def from_dict(values: dict) -> ModifiedPDGravity7.Params:
            """
            Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
            """
        def __copy__(self) -> ModifiedPDGravity7.Params:
            ...
        def __deepcopy__(self, arg0: typing.Any) -> ModifiedPDGravity7.Params:
            ...
        def __eq__(self, arg0: typing.Any) -> typing.Any:
            ...
        def __getstate__(self) -> dict:
            ...
        def __init__(self, **kwargs) -> None:
            """
            Every field at its default, the given ones (by name) replaced.
            """
        def __repr__(self) -> str:
            ...
        def __setstate__(self, arg0: dict) -> None:
            ...
        def copy(self) -> ModifiedPDGravity7.Params:
            ...
        def to_dict(self) -> dict:
            """
            The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
            """
        def validate(self, arm: fuzzyarm._core.Arm7) -> None:
            """
            Raises ValueError naming the first bad field, as the controller's constructor does.
            """
        @property
        def A(self) -> typing.Any:
            """
            boundary derivative A of eq. 24 (pole at A/100 rad/s)
            """
        @A.setter
        def A(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kf(self) -> typing.Any:
            """
            boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            """
        @Kf.setter
        def Kf(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kp(self) -> typing.Any:
            """
            proportional gain [N m/rad]
            """
        @Kp.setter
        def Kp(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kv(self) -> typing.Any:
            """
            gain on the boundary derivative [N m s/rad]
            """
        @Kv.setter
        def Kv(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ts(self) -> typing.Any:
            """
            sample time [s]
            """
        @Ts.setter
        def Ts(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_kick(self) -> typing.Any:
            """
            false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            """
        @derivative_kick.setter
        def derivative_kick(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_method(self) -> typing.Any:
            """
            discretization of eq. 24
            """
        @derivative_method.setter
        def derivative_method(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_hold_cycles(self) -> typing.Any:
            """
            bad samples in a row before zero torque and a latched fault
            """
        @max_hold_cycles.setter
        def max_hold_cycles(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position(self) -> typing.Any:
            """
            plausible |q| [rad] (inf: no check)
            """
        @max_position.setter
        def max_position(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position_step(self) -> typing.Any:
            """
            plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            """
        @max_position_step.setter
        def max_position_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity(self) -> typing.Any:
            """
            plausible |qd| [rad/s] (inf: no check)
            """
        @max_velocity.setter
        def max_velocity(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity_step(self) -> typing.Any:
            """
            plausible |qd change| per sample [rad/s]
            """
        @max_velocity_step.setter
        def max_velocity_step(self, arg1: typing.Any) -> None:
            ...
    dof: typing.ClassVar[int] = 7
    name: typing.ClassVar[str] = 'modified-pd-gravity'
    def __init__(self, arm: fuzzyarm._core.Arm7, params: typing.Any = {}) -> None:
        ...
    def copy(self) -> ModifiedPDGravity7:
        """
        An independent copy (same parameters and state).
        """
    def reset(self, q: typing.Any = None, qd: typing.Any = None) -> None:
        """
        Clears internal states and a latched fault. With q (and qd, default 0) the arm's state at
        the restart: the first update is checked for a step against it (max_position_step).
        """
    def update(self, q: typing.Any, qd: typing.Any, q_d: typing.Any, qd_d: typing.Any = None, qdd_d: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        """
        One control step: torque (N,) for the measured state and the reference; never non-finite.
        """
    @property
    def parameters(self) -> ModifiedPDGravity7.Params:
        """
        Parameters as this class's Params object (a copy).
        """
    @property
    def params(self) -> dict:
        """
        Parameters as a JSON-serializable dict (accepted back as keyword arguments).
        """
    @property
    def sample_time(self) -> float:
        ...
    @property
    def status(self) -> dict:
        """
        Status of the last update: saturation, fuzzy no-rule count, fault flags.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
class FuzzyPDGravity7:
    """
    The paper's controller (eq. 26): tau = theta F(.) + M^(q)(qdd_d + Kp_a e + Kv_a de_f) + G^(q), online tuning of eq. 30.
    
    Parameters:
        Kp: proportional gain inside M^ [1/s^2]
        Kv: derivative gain inside M^ [1/s]
        theta: fuzzy gain updating factor of eqs. 27-29 [N m]
        rule_base: built-in rule base: 7 rules on s, or 49 rules on (e, de)
        E: error scale of the 49-rule input [rad]
        dE: error-rate scale of the 49-rule input [rad/s]
        lambda: s = de_f + lambda e of the 7-rule input [1/s]
        S_scale: scale of s for the 7-rule input [rad/s]
        inertia: M^ of eq. 26: the model's M(q), or the identity
        A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
        Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
        derivative_method: discretization of eq. 24
        derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
        tuning_mode: eq. 30 online tuning: bounded (default), literal, off
        K: eq. 30's K [1/s]
        gamma: bounded mode: alpha = min(alpha_max, 1 + gamma |s|) [s/rad]
        alpha_max: bounded mode: largest alpha
        integral_limit: bound on the error integral of eq. 30 [rad s]
        Ts: sample time [s]
        max_hold_cycles: bad samples in a row before zero torque and a latched fault
        max_position: plausible |q| [rad] (inf: no check)
        max_velocity: plausible |qd| [rad/s] (inf: no check)
        max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
        max_velocity_step: plausible |qd change| per sample [rad/s]
    """
    class Params:
        """
        Parameters of FuzzyPDGravity7: Params(**fields) starts from the C++ defaults (Params{}); Params.for_arm(arm, **fields) from the documented defaults for an arm (they differ only for FuzzyPDGravity, whose theta is 5 % of each torque limit).
        
        Fields:
            Kp: proportional gain inside M^ [1/s^2]
            Kv: derivative gain inside M^ [1/s]
            theta: fuzzy gain updating factor of eqs. 27-29 [N m]
            rule_base: built-in rule base: 7 rules on s, or 49 rules on (e, de)
            E: error scale of the 49-rule input [rad]
            dE: error-rate scale of the 49-rule input [rad/s]
            lambda: s = de_f + lambda e of the 7-rule input [1/s]
            S_scale: scale of s for the 7-rule input [rad/s]
            inertia: M^ of eq. 26: the model's M(q), or the identity
            A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
            Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            derivative_method: discretization of eq. 24
            derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            tuning_mode: eq. 30 online tuning: bounded (default), literal, off
            K: eq. 30's K [1/s]
            gamma: bounded mode: alpha = min(alpha_max, 1 + gamma |s|) [s/rad]
            alpha_max: bounded mode: largest alpha
            integral_limit: bound on the error integral of eq. 30 [rad s]
            Ts: sample time [s]
            max_hold_cycles: bad samples in a row before zero torque and a latched fault
            max_position: plausible |q| [rad] (inf: no check)
            max_velocity: plausible |qd| [rad/s] (inf: no check)
            max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            max_velocity_step: plausible |qd change| per sample [rad/s]
        """
        __hash__: typing.ClassVar[None] = None
        choices: typing.ClassVar[dict] = {'rule_base': ('7', '49'), 'inertia': ('model', 'identity'), 'derivative_method': ('tustin', 'backward_euler', 'zoh'), 'tuning_mode': ('bounded', 'literal', 'off')}
        docs: typing.ClassVar[dict] = {'Kp': 'proportional gain inside M^ [1/s^2]', 'Kv': 'derivative gain inside M^ [1/s]', 'theta': 'fuzzy gain updating factor of eqs. 27-29 [N m]', 'rule_base': 'built-in rule base: 7 rules on s, or 49 rules on (e, de)', 'E': 'error scale of the 49-rule input [rad]', 'dE': 'error-rate scale of the 49-rule input [rad/s]', 'lambda': 's = de_f + lambda e of the 7-rule input [1/s]', 'S_scale': 'scale of s for the 7-rule input [rad/s]', 'inertia': "M^ of eq. 26: the model's M(q), or the identity", 'A': 'boundary derivative A of eq. 24 (pole at A/100 rad/s)', 'Kf': 'boundary derivative gain K of eq. 24 (Kf = A: unit derivative)', 'derivative_method': 'discretization of eq. 24', 'derivative_kick': 'false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does', 'tuning_mode': 'eq. 30 online tuning: bounded (default), literal, off', 'K': "eq. 30's K [1/s]", 'gamma': 'bounded mode: alpha = min(alpha_max, 1 + gamma |s|) [s/rad]', 'alpha_max': 'bounded mode: largest alpha', 'integral_limit': 'bound on the error integral of eq. 30 [rad s]', 'Ts': 'sample time [s]', 'max_hold_cycles': 'bad samples in a row before zero torque and a latched fault', 'max_position': 'plausible |q| [rad] (inf: no check)', 'max_velocity': 'plausible |qd| [rad/s] (inf: no check)', 'max_position_step': 'plausible |q change| per sample [rad] (< 0: max_velocity * Ts)', 'max_velocity_step': 'plausible |qd change| per sample [rad/s]'}
        fields: typing.ClassVar[tuple] = ('Kp', 'Kv', 'theta', 'rule_base', 'E', 'dE', 'lambda', 'S_scale', 'inertia', 'A', 'Kf', 'derivative_method', 'derivative_kick', 'tuning_mode', 'K', 'gamma', 'alpha_max', 'integral_limit', 'Ts', 'max_hold_cycles', 'max_position', 'max_velocity', 'max_position_step', 'max_velocity_step')
        @staticmethod
        def for_arm(arm: fuzzyarm._core.Arm7, **kwargs) -> FuzzyPDGravity7.Params:
            """
            The documented defaults for `arm`, the given fields replaced.
            """
        @staticmethod
        def from_dict(values: dict) -> FuzzyPDGravity7.Params:
            """
            Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
            """
        def __copy__(self) -> FuzzyPDGravity7.Params:
            ...
        def __deepcopy__(self, arg0: typing.Any) -> FuzzyPDGravity7.Params:
            ...
        def __eq__(self, arg0: typing.Any) -> typing.Any:
            ...
        def __getstate__(self) -> dict:
            ...
        def __init__(self, **kwargs) -> None:
            """
            Every field at its default, the given ones (by name) replaced.
            """
        def __repr__(self) -> str:
            ...
        def __setstate__(self, arg0: dict) -> None:
            ...
        def copy(self) -> FuzzyPDGravity7.Params:
            ...
        def to_dict(self) -> dict:
            """
            The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
            """
        def validate(self, arm: fuzzyarm._core.Arm7) -> None:
            """
            Raises ValueError naming the first bad field, as the controller's constructor does.
            """
        @property
        def A(self) -> typing.Any:
            """
            boundary derivative A of eq. 24 (pole at A/100 rad/s)
            """
        @A.setter
        def A(self, arg1: typing.Any) -> None:
            ...
        @property
        def E(self) -> typing.Any:
            """
            error scale of the 49-rule input [rad]
            """
        @E.setter
        def E(self, arg1: typing.Any) -> None:
            ...
        @property
        def K(self) -> typing.Any:
            """
            eq. 30's K [1/s]
            """
        @K.setter
        def K(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kf(self) -> typing.Any:
            """
            boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            """
        @Kf.setter
        def Kf(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kp(self) -> typing.Any:
            """
            proportional gain inside M^ [1/s^2]
            """
        @Kp.setter
        def Kp(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kv(self) -> typing.Any:
            """
            derivative gain inside M^ [1/s]
            """
        @Kv.setter
        def Kv(self, arg1: typing.Any) -> None:
            ...
        @property
        def S_scale(self) -> typing.Any:
            """
            scale of s for the 7-rule input [rad/s]
            """
        @S_scale.setter
        def S_scale(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ts(self) -> typing.Any:
            """
            sample time [s]
            """
        @Ts.setter
        def Ts(self, arg1: typing.Any) -> None:
            ...
        @property
        def alpha_max(self) -> typing.Any:
            """
            bounded mode: largest alpha
            """
        @alpha_max.setter
        def alpha_max(self, arg1: typing.Any) -> None:
            ...
        @property
        def dE(self) -> typing.Any:
            """
            error-rate scale of the 49-rule input [rad/s]
            """
        @dE.setter
        def dE(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_kick(self) -> typing.Any:
            """
            false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            """
        @derivative_kick.setter
        def derivative_kick(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_method(self) -> typing.Any:
            """
            discretization of eq. 24
            """
        @derivative_method.setter
        def derivative_method(self, arg1: typing.Any) -> None:
            ...
        @property
        def gamma(self) -> typing.Any:
            """
            bounded mode: alpha = min(alpha_max, 1 + gamma |s|) [s/rad]
            """
        @gamma.setter
        def gamma(self, arg1: typing.Any) -> None:
            ...
        @property
        def inertia(self) -> typing.Any:
            """
            M^ of eq. 26: the model's M(q), or the identity
            """
        @inertia.setter
        def inertia(self, arg1: typing.Any) -> None:
            ...
        @property
        def integral_limit(self) -> typing.Any:
            """
            bound on the error integral of eq. 30 [rad s]
            """
        @integral_limit.setter
        def integral_limit(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_hold_cycles(self) -> typing.Any:
            """
            bad samples in a row before zero torque and a latched fault
            """
        @max_hold_cycles.setter
        def max_hold_cycles(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position(self) -> typing.Any:
            """
            plausible |q| [rad] (inf: no check)
            """
        @max_position.setter
        def max_position(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position_step(self) -> typing.Any:
            """
            plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            """
        @max_position_step.setter
        def max_position_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity(self) -> typing.Any:
            """
            plausible |qd| [rad/s] (inf: no check)
            """
        @max_velocity.setter
        def max_velocity(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity_step(self) -> typing.Any:
            """
            plausible |qd change| per sample [rad/s]
            """
        @max_velocity_step.setter
        def max_velocity_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def rule_base(self) -> typing.Any:
            """
            built-in rule base: 7 rules on s, or 49 rules on (e, de)
            """
        @rule_base.setter
        def rule_base(self, arg1: typing.Any) -> None:
            ...
        @property
        def theta(self) -> typing.Any:
            """
            fuzzy gain updating factor of eqs. 27-29 [N m]
            """
        @theta.setter
        def theta(self, arg1: typing.Any) -> None:
            ...
        @property
        def tuning_mode(self) -> typing.Any:
            """
            eq. 30 online tuning: bounded (default), literal, off
            """
        @tuning_mode.setter
        def tuning_mode(self, arg1: typing.Any) -> None:
            ...
    dof: typing.ClassVar[int] = 7
    name: typing.ClassVar[str] = 'fuzzy-pd-gravity'
    def __init__(self, arm: fuzzyarm._core.Arm7, params: typing.Any = {}, fuzzy_system: typing.Any = None, basis_sources: typing.Any = None, basis_adaptation: typing.Any = None) -> None:
        ...
    def copy(self) -> FuzzyPDGravity7:
        """
        An independent copy (same parameters and state).
        """
    def reset(self, q: typing.Any = None, qd: typing.Any = None) -> None:
        """
        Clears internal states and a latched fault. With q (and qd, default 0) the arm's state at
        the restart: the first update is checked for a step against it (max_position_step).
        """
    def update(self, q: typing.Any, qd: typing.Any, q_d: typing.Any, qd_d: typing.Any = None, qdd_d: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        """
        One control step: torque (N,) for the measured state and the reference; never non-finite.
        """
    @property
    def basis_expansion(self) -> typing.Any:
        """
        A copy of the basis-function term's expansion with its current (adapted) consequents, or None for the Mamdani term.
        """
    @property
    def fuzzy_system(self) -> fuzzyarm._core.fuzzy.System:
        """
        A copy of the Mamdani fuzzy system (a fuzzyarm.fuzzy.System; unused with a basis term).
        """
    @property
    def fuzzy_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        """
        tau_fuzzy of the last update [N m]
        """
    @property
    def gain_factor(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        """
        alpha of eq. 30 in the last update
        """
    @property
    def parameters(self) -> FuzzyPDGravity7.Params:
        """
        Parameters as this class's Params object (a copy).
        """
    @property
    def params(self) -> dict:
        """
        Parameters as a JSON-serializable dict (accepted back as keyword arguments).
        """
    @property
    def sample_time(self) -> float:
        ...
    @property
    def status(self) -> dict:
        """
        Status of the last update: saturation, fuzzy no-rule count, fault flags.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
class PIDAny:
    """
    PID of eq. 12 with the boundary derivative of eq. 24; e = q_d - q.
    
    Parameters:
        Kp: proportional gain [N m/rad]
        Kv: derivative gain [N m s/rad]
        Ki: integral gain [N m/(rad s)]
        A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
        Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
        derivative_method: discretization of eq. 24
        derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
        Ts: sample time [s]
        max_hold_cycles: bad samples in a row before zero torque and a latched fault
        max_position: plausible |q| [rad] (inf: no check)
        max_velocity: plausible |qd| [rad/s] (inf: no check)
        max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
        max_velocity_step: plausible |qd change| per sample [rad/s]
    """
    class Params:
        """
        Parameters of PIDAny: Params(**fields) starts from the C++ defaults (Params{}); Params.for_arm(arm, **fields) from the documented defaults for an arm (they differ only for FuzzyPDGravity, whose theta is 5 % of each torque limit).
        
        Fields:
            Kp: proportional gain [N m/rad]
            Kv: derivative gain [N m s/rad]
            Ki: integral gain [N m/(rad s)]
            A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
            Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            derivative_method: discretization of eq. 24
            derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            Ts: sample time [s]
            max_hold_cycles: bad samples in a row before zero torque and a latched fault
            max_position: plausible |q| [rad] (inf: no check)
            max_velocity: plausible |qd| [rad/s] (inf: no check)
            max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            max_velocity_step: plausible |qd change| per sample [rad/s]
        """
        __hash__: typing.ClassVar[None] = None
        choices: typing.ClassVar[dict] = {'derivative_method': ('tustin', 'backward_euler', 'zoh')}
        docs: typing.ClassVar[dict] = {'Kp': 'proportional gain [N m/rad]', 'Kv': 'derivative gain [N m s/rad]', 'Ki': 'integral gain [N m/(rad s)]', 'A': 'boundary derivative A of eq. 24 (pole at A/100 rad/s)', 'Kf': 'boundary derivative gain K of eq. 24 (Kf = A: unit derivative)', 'derivative_method': 'discretization of eq. 24', 'derivative_kick': 'false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does', 'Ts': 'sample time [s]', 'max_hold_cycles': 'bad samples in a row before zero torque and a latched fault', 'max_position': 'plausible |q| [rad] (inf: no check)', 'max_velocity': 'plausible |qd| [rad/s] (inf: no check)', 'max_position_step': 'plausible |q change| per sample [rad] (< 0: max_velocity * Ts)', 'max_velocity_step': 'plausible |qd change| per sample [rad/s]'}
        fields: typing.ClassVar[tuple] = ('Kp', 'Kv', 'Ki', 'A', 'Kf', 'derivative_method', 'derivative_kick', 'Ts', 'max_hold_cycles', 'max_position', 'max_velocity', 'max_position_step', 'max_velocity_step')
        @staticmethod
        def for_arm(arm: fuzzyarm._core.ArmAny, **kwargs) -> PIDAny.Params:
            """
            The documented defaults for `arm`, the given fields replaced.
            """
        @staticmethod
        def from_dict(values: dict) -> PIDAny.Params:
            """
            Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
            """
        def __copy__(self) -> PIDAny.Params:
            ...
        def __deepcopy__(self, arg0: typing.Any) -> PIDAny.Params:
            ...
        def __eq__(self, arg0: typing.Any) -> typing.Any:
            ...
        def __getstate__(self) -> dict:
            ...
        def __init__(self, **kwargs) -> None:
            """
            Every field at its default, the given ones (by name) replaced.
            """
        def __repr__(self) -> str:
            ...
        def __setstate__(self, arg0: dict) -> None:
            ...
        def copy(self) -> PIDAny.Params:
            ...
        def to_dict(self) -> dict:
            """
            The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
            """
        def validate(self, arm: fuzzyarm._core.ArmAny) -> None:
            """
            Raises ValueError naming the first bad field, as the controller's constructor does.
            """
        @property
        def A(self) -> typing.Any:
            """
            boundary derivative A of eq. 24 (pole at A/100 rad/s)
            """
        @A.setter
        def A(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kf(self) -> typing.Any:
            """
            boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            """
        @Kf.setter
        def Kf(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ki(self) -> typing.Any:
            """
            integral gain [N m/(rad s)]
            """
        @Ki.setter
        def Ki(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kp(self) -> typing.Any:
            """
            proportional gain [N m/rad]
            """
        @Kp.setter
        def Kp(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kv(self) -> typing.Any:
            """
            derivative gain [N m s/rad]
            """
        @Kv.setter
        def Kv(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ts(self) -> typing.Any:
            """
            sample time [s]
            """
        @Ts.setter
        def Ts(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_kick(self) -> typing.Any:
            """
            false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            """
        @derivative_kick.setter
        def derivative_kick(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_method(self) -> typing.Any:
            """
            discretization of eq. 24
            """
        @derivative_method.setter
        def derivative_method(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_hold_cycles(self) -> typing.Any:
            """
            bad samples in a row before zero torque and a latched fault
            """
        @max_hold_cycles.setter
        def max_hold_cycles(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position(self) -> typing.Any:
            """
            plausible |q| [rad] (inf: no check)
            """
        @max_position.setter
        def max_position(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position_step(self) -> typing.Any:
            """
            plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            """
        @max_position_step.setter
        def max_position_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity(self) -> typing.Any:
            """
            plausible |qd| [rad/s] (inf: no check)
            """
        @max_velocity.setter
        def max_velocity(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity_step(self) -> typing.Any:
            """
            plausible |qd change| per sample [rad/s]
            """
        @max_velocity_step.setter
        def max_velocity_step(self, arg1: typing.Any) -> None:
            ...
    name: typing.ClassVar[str] = 'pid'
    def __init__(self, arm: fuzzyarm._core.ArmAny, params: typing.Any = {}) -> None:
        ...
    def copy(self) -> PIDAny:
        """
        An independent copy (same parameters and state).
        """
    def reset(self, q: typing.Any = None, qd: typing.Any = None) -> None:
        """
        Clears internal states and a latched fault. With q (and qd, default 0) the arm's state at
        the restart: the first update is checked for a step against it (max_position_step).
        """
    def update(self, q: typing.Any, qd: typing.Any, q_d: typing.Any, qd_d: typing.Any = None, qdd_d: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        One control step: torque (N,) for the measured state and the reference; never non-finite.
        """
    @property
    def dof(self) -> int:
        ...
    @property
    def integral(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def parameters(self) -> PIDAny.Params:
        """
        Parameters as this class's Params object (a copy).
        """
    @property
    def params(self) -> dict:
        """
        Parameters as a JSON-serializable dict (accepted back as keyword arguments).
        """
    @property
    def sample_time(self) -> float:
        ...
    @property
    def status(self) -> dict:
        """
        Status of the last update: saturation, fuzzy no-rule count, fault flags.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class PDGravityAny:
    """
    PD + gravity: tau = Kp e + Kv de + G^(q).
    
    Parameters:
        Kp: proportional gain [N m/rad]
        Kv: derivative gain on qd_d - qd [N m s/rad]
        Ts: sample time [s]
        max_hold_cycles: bad samples in a row before zero torque and a latched fault
        max_position: plausible |q| [rad] (inf: no check)
        max_velocity: plausible |qd| [rad/s] (inf: no check)
        max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
        max_velocity_step: plausible |qd change| per sample [rad/s]
    """
    class Params:
        """
        Parameters of PDGravityAny: Params(**fields) starts from the C++ defaults (Params{}); Params.for_arm(arm, **fields) from the documented defaults for an arm (they differ only for FuzzyPDGravity, whose theta is 5 % of each torque limit).
        
        Fields:
            Kp: proportional gain [N m/rad]
            Kv: derivative gain on qd_d - qd [N m s/rad]
            Ts: sample time [s]
            max_hold_cycles: bad samples in a row before zero torque and a latched fault
            max_position: plausible |q| [rad] (inf: no check)
            max_velocity: plausible |qd| [rad/s] (inf: no check)
            max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            max_velocity_step: plausible |qd change| per sample [rad/s]
        """
        __hash__: typing.ClassVar[None] = None
        choices: typing.ClassVar[dict] = {}
        docs: typing.ClassVar[dict] = {'Kp': 'proportional gain [N m/rad]', 'Kv': 'derivative gain on qd_d - qd [N m s/rad]', 'Ts': 'sample time [s]', 'max_hold_cycles': 'bad samples in a row before zero torque and a latched fault', 'max_position': 'plausible |q| [rad] (inf: no check)', 'max_velocity': 'plausible |qd| [rad/s] (inf: no check)', 'max_position_step': 'plausible |q change| per sample [rad] (< 0: max_velocity * Ts)', 'max_velocity_step': 'plausible |qd change| per sample [rad/s]'}
        fields: typing.ClassVar[tuple] = ('Kp', 'Kv', 'Ts', 'max_hold_cycles', 'max_position', 'max_velocity', 'max_position_step', 'max_velocity_step')
        @staticmethod
        def for_arm(arm: fuzzyarm._core.ArmAny, **kwargs) -> PDGravityAny.Params:
            """
            The documented defaults for `arm`, the given fields replaced.
            """
        @staticmethod
        def from_dict(values: dict) -> PDGravityAny.Params:
            """
            Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
            """
        def __copy__(self) -> PDGravityAny.Params:
            ...
        def __deepcopy__(self, arg0: typing.Any) -> PDGravityAny.Params:
            ...
        def __eq__(self, arg0: typing.Any) -> typing.Any:
            ...
        def __getstate__(self) -> dict:
            ...
        def __init__(self, **kwargs) -> None:
            """
            Every field at its default, the given ones (by name) replaced.
            """
        def __repr__(self) -> str:
            ...
        def __setstate__(self, arg0: dict) -> None:
            ...
        def copy(self) -> PDGravityAny.Params:
            ...
        def to_dict(self) -> dict:
            """
            The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
            """
        def validate(self, arm: fuzzyarm._core.ArmAny) -> None:
            """
            Raises ValueError naming the first bad field, as the controller's constructor does.
            """
        @property
        def Kp(self) -> typing.Any:
            """
            proportional gain [N m/rad]
            """
        @Kp.setter
        def Kp(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kv(self) -> typing.Any:
            """
            derivative gain on qd_d - qd [N m s/rad]
            """
        @Kv.setter
        def Kv(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ts(self) -> typing.Any:
            """
            sample time [s]
            """
        @Ts.setter
        def Ts(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_hold_cycles(self) -> typing.Any:
            """
            bad samples in a row before zero torque and a latched fault
            """
        @max_hold_cycles.setter
        def max_hold_cycles(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position(self) -> typing.Any:
            """
            plausible |q| [rad] (inf: no check)
            """
        @max_position.setter
        def max_position(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position_step(self) -> typing.Any:
            """
            plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            """
        @max_position_step.setter
        def max_position_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity(self) -> typing.Any:
            """
            plausible |qd| [rad/s] (inf: no check)
            """
        @max_velocity.setter
        def max_velocity(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity_step(self) -> typing.Any:
            """
            plausible |qd change| per sample [rad/s]
            """
        @max_velocity_step.setter
        def max_velocity_step(self, arg1: typing.Any) -> None:
            ...
    name: typing.ClassVar[str] = 'pd-gravity'
    def __init__(self, arm: fuzzyarm._core.ArmAny, params: typing.Any = {}) -> None:
        ...
    def copy(self) -> PDGravityAny:
        """
        An independent copy (same parameters and state).
        """
    def reset(self, q: typing.Any = None, qd: typing.Any = None) -> None:
        """
        Clears internal states and a latched fault. With q (and qd, default 0) the arm's state at
        the restart: the first update is checked for a step against it (max_position_step).
        """
    def update(self, q: typing.Any, qd: typing.Any, q_d: typing.Any, qd_d: typing.Any = None, qdd_d: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        One control step: torque (N,) for the measured state and the reference; never non-finite.
        """
    @property
    def dof(self) -> int:
        ...
    @property
    def parameters(self) -> PDGravityAny.Params:
        """
        Parameters as this class's Params object (a copy).
        """
    @property
    def params(self) -> dict:
        """
        Parameters as a JSON-serializable dict (accepted back as keyword arguments).
        """
    @property
    def sample_time(self) -> float:
        ...
    @property
    def status(self) -> dict:
        """
        Status of the last update: saturation, fuzzy no-rule count, fault flags.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class ComputedTorqueAny:
    """
    Computed torque (eq. 13): tau = M^(q)(qdd_d + Kv de + Kp e) + N^(q, qd).
    
    Parameters:
        Kp: proportional gain [1/s^2]
        Kv: derivative gain [1/s]
        Ts: sample time [s]
        max_hold_cycles: bad samples in a row before zero torque and a latched fault
        max_position: plausible |q| [rad] (inf: no check)
        max_velocity: plausible |qd| [rad/s] (inf: no check)
        max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
        max_velocity_step: plausible |qd change| per sample [rad/s]
    """
    class Params:
        """
        Parameters of ComputedTorqueAny: Params(**fields) starts from the C++ defaults (Params{}); Params.for_arm(arm, **fields) from the documented defaults for an arm (they differ only for FuzzyPDGravity, whose theta is 5 % of each torque limit).
        
        Fields:
            Kp: proportional gain [1/s^2]
            Kv: derivative gain [1/s]
            Ts: sample time [s]
            max_hold_cycles: bad samples in a row before zero torque and a latched fault
            max_position: plausible |q| [rad] (inf: no check)
            max_velocity: plausible |qd| [rad/s] (inf: no check)
            max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            max_velocity_step: plausible |qd change| per sample [rad/s]
        """
        __hash__: typing.ClassVar[None] = None
        choices: typing.ClassVar[dict] = {}
        docs: typing.ClassVar[dict] = {'Kp': 'proportional gain [1/s^2]', 'Kv': 'derivative gain [1/s]', 'Ts': 'sample time [s]', 'max_hold_cycles': 'bad samples in a row before zero torque and a latched fault', 'max_position': 'plausible |q| [rad] (inf: no check)', 'max_velocity': 'plausible |qd| [rad/s] (inf: no check)', 'max_position_step': 'plausible |q change| per sample [rad] (< 0: max_velocity * Ts)', 'max_velocity_step': 'plausible |qd change| per sample [rad/s]'}
        fields: typing.ClassVar[tuple] = ('Kp', 'Kv', 'Ts', 'max_hold_cycles', 'max_position', 'max_velocity', 'max_position_step', 'max_velocity_step')
        @staticmethod
        def for_arm(arm: fuzzyarm._core.ArmAny, **kwargs) -> ComputedTorqueAny.Params:
            """
            The documented defaults for `arm`, the given fields replaced.
            """
        @staticmethod
        def from_dict(values: dict) -> ComputedTorqueAny.Params:
            """
            Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
            """
        def __copy__(self) -> ComputedTorqueAny.Params:
            ...
        def __deepcopy__(self, arg0: typing.Any) -> ComputedTorqueAny.Params:
            ...
        def __eq__(self, arg0: typing.Any) -> typing.Any:
            ...
        def __getstate__(self) -> dict:
            ...
        def __init__(self, **kwargs) -> None:
            """
            Every field at its default, the given ones (by name) replaced.
            """
        def __repr__(self) -> str:
            ...
        def __setstate__(self, arg0: dict) -> None:
            ...
        def copy(self) -> ComputedTorqueAny.Params:
            ...
        def to_dict(self) -> dict:
            """
            The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
            """
        def validate(self, arm: fuzzyarm._core.ArmAny) -> None:
            """
            Raises ValueError naming the first bad field, as the controller's constructor does.
            """
        @property
        def Kp(self) -> typing.Any:
            """
            proportional gain [1/s^2]
            """
        @Kp.setter
        def Kp(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kv(self) -> typing.Any:
            """
            derivative gain [1/s]
            """
        @Kv.setter
        def Kv(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ts(self) -> typing.Any:
            """
            sample time [s]
            """
        @Ts.setter
        def Ts(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_hold_cycles(self) -> typing.Any:
            """
            bad samples in a row before zero torque and a latched fault
            """
        @max_hold_cycles.setter
        def max_hold_cycles(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position(self) -> typing.Any:
            """
            plausible |q| [rad] (inf: no check)
            """
        @max_position.setter
        def max_position(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position_step(self) -> typing.Any:
            """
            plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            """
        @max_position_step.setter
        def max_position_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity(self) -> typing.Any:
            """
            plausible |qd| [rad/s] (inf: no check)
            """
        @max_velocity.setter
        def max_velocity(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity_step(self) -> typing.Any:
            """
            plausible |qd change| per sample [rad/s]
            """
        @max_velocity_step.setter
        def max_velocity_step(self, arg1: typing.Any) -> None:
            ...
    name: typing.ClassVar[str] = 'computed-torque'
    def __init__(self, arm: fuzzyarm._core.ArmAny, params: typing.Any = {}) -> None:
        ...
    def copy(self) -> ComputedTorqueAny:
        """
        An independent copy (same parameters and state).
        """
    def reset(self, q: typing.Any = None, qd: typing.Any = None) -> None:
        """
        Clears internal states and a latched fault. With q (and qd, default 0) the arm's state at
        the restart: the first update is checked for a step against it (max_position_step).
        """
    def update(self, q: typing.Any, qd: typing.Any, q_d: typing.Any, qd_d: typing.Any = None, qdd_d: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        One control step: torque (N,) for the measured state and the reference; never non-finite.
        """
    @property
    def dof(self) -> int:
        ...
    @property
    def parameters(self) -> ComputedTorqueAny.Params:
        """
        Parameters as this class's Params object (a copy).
        """
    @property
    def params(self) -> dict:
        """
        Parameters as a JSON-serializable dict (accepted back as keyword arguments).
        """
    @property
    def sample_time(self) -> float:
        ...
    @property
    def status(self) -> dict:
        """
        Status of the last update: saturation, fuzzy no-rule count, fault flags.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class ModifiedPDGravityAny:
    """
    Modified PD + gravity (eqs. 24-25): tau = Kp e + Kv de_f + G^(q).
    
    Parameters:
        Kp: proportional gain [N m/rad]
        Kv: gain on the boundary derivative [N m s/rad]
        A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
        Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
        derivative_method: discretization of eq. 24
        derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
        Ts: sample time [s]
        max_hold_cycles: bad samples in a row before zero torque and a latched fault
        max_position: plausible |q| [rad] (inf: no check)
        max_velocity: plausible |qd| [rad/s] (inf: no check)
        max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
        max_velocity_step: plausible |qd change| per sample [rad/s]
    """
    class Params:
        """
        Parameters of ModifiedPDGravityAny: Params(**fields) starts from the C++ defaults (Params{}); Params.for_arm(arm, **fields) from the documented defaults for an arm (they differ only for FuzzyPDGravity, whose theta is 5 % of each torque limit).
        
        Fields:
            Kp: proportional gain [N m/rad]
            Kv: gain on the boundary derivative [N m s/rad]
            A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
            Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            derivative_method: discretization of eq. 24
            derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            Ts: sample time [s]
            max_hold_cycles: bad samples in a row before zero torque and a latched fault
            max_position: plausible |q| [rad] (inf: no check)
            max_velocity: plausible |qd| [rad/s] (inf: no check)
            max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            max_velocity_step: plausible |qd change| per sample [rad/s]
        """
        __hash__: typing.ClassVar[None] = None
        choices: typing.ClassVar[dict] = {'derivative_method': ('tustin', 'backward_euler', 'zoh')}
        docs: typing.ClassVar[dict] = {'Kp': 'proportional gain [N m/rad]', 'Kv': 'gain on the boundary derivative [N m s/rad]', 'A': 'boundary derivative A of eq. 24 (pole at A/100 rad/s)', 'Kf': 'boundary derivative gain K of eq. 24 (Kf = A: unit derivative)', 'derivative_method': 'discretization of eq. 24', 'derivative_kick': 'false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does', 'Ts': 'sample time [s]', 'max_hold_cycles': 'bad samples in a row before zero torque and a latched fault', 'max_position': 'plausible |q| [rad] (inf: no check)', 'max_velocity': 'plausible |qd| [rad/s] (inf: no check)', 'max_position_step': 'plausible |q change| per sample [rad] (< 0: max_velocity * Ts)', 'max_velocity_step': 'plausible |qd change| per sample [rad/s]'}
        fields: typing.ClassVar[tuple] = ('Kp', 'Kv', 'A', 'Kf', 'derivative_method', 'derivative_kick', 'Ts', 'max_hold_cycles', 'max_position', 'max_velocity', 'max_position_step', 'max_velocity_step')
        @staticmethod
        def for_arm(arm: fuzzyarm._core.ArmAny, **kwargs) -> ModifiedPDGravityAny.Params:
            """
            The documented defaults for `arm`, the given fields replaced.
            """
        @staticmethod
        def from_dict(values: dict) -> ModifiedPDGravityAny.Params:
            """
            Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
            """
        def __copy__(self) -> ModifiedPDGravityAny.Params:
            ...
        def __deepcopy__(self, arg0: typing.Any) -> ModifiedPDGravityAny.Params:
            ...
        def __eq__(self, arg0: typing.Any) -> typing.Any:
            ...
        def __getstate__(self) -> dict:
            ...
        def __init__(self, **kwargs) -> None:
            """
            Every field at its default, the given ones (by name) replaced.
            """
        def __repr__(self) -> str:
            ...
        def __setstate__(self, arg0: dict) -> None:
            ...
        def copy(self) -> ModifiedPDGravityAny.Params:
            ...
        def to_dict(self) -> dict:
            """
            The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
            """
        def validate(self, arm: fuzzyarm._core.ArmAny) -> None:
            """
            Raises ValueError naming the first bad field, as the controller's constructor does.
            """
        @property
        def A(self) -> typing.Any:
            """
            boundary derivative A of eq. 24 (pole at A/100 rad/s)
            """
        @A.setter
        def A(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kf(self) -> typing.Any:
            """
            boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            """
        @Kf.setter
        def Kf(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kp(self) -> typing.Any:
            """
            proportional gain [N m/rad]
            """
        @Kp.setter
        def Kp(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kv(self) -> typing.Any:
            """
            gain on the boundary derivative [N m s/rad]
            """
        @Kv.setter
        def Kv(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ts(self) -> typing.Any:
            """
            sample time [s]
            """
        @Ts.setter
        def Ts(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_kick(self) -> typing.Any:
            """
            false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            """
        @derivative_kick.setter
        def derivative_kick(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_method(self) -> typing.Any:
            """
            discretization of eq. 24
            """
        @derivative_method.setter
        def derivative_method(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_hold_cycles(self) -> typing.Any:
            """
            bad samples in a row before zero torque and a latched fault
            """
        @max_hold_cycles.setter
        def max_hold_cycles(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position(self) -> typing.Any:
            """
            plausible |q| [rad] (inf: no check)
            """
        @max_position.setter
        def max_position(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position_step(self) -> typing.Any:
            """
            plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            """
        @max_position_step.setter
        def max_position_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity(self) -> typing.Any:
            """
            plausible |qd| [rad/s] (inf: no check)
            """
        @max_velocity.setter
        def max_velocity(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity_step(self) -> typing.Any:
            """
            plausible |qd change| per sample [rad/s]
            """
        @max_velocity_step.setter
        def max_velocity_step(self, arg1: typing.Any) -> None:
            ...
    name: typing.ClassVar[str] = 'modified-pd-gravity'
    def __init__(self, arm: fuzzyarm._core.ArmAny, params: typing.Any = {}) -> None:
        ...
    def copy(self) -> ModifiedPDGravityAny:
        """
        An independent copy (same parameters and state).
        """
    def reset(self, q: typing.Any = None, qd: typing.Any = None) -> None:
        """
        Clears internal states and a latched fault. With q (and qd, default 0) the arm's state at
        the restart: the first update is checked for a step against it (max_position_step).
        """
    def update(self, q: typing.Any, qd: typing.Any, q_d: typing.Any, qd_d: typing.Any = None, qdd_d: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        One control step: torque (N,) for the measured state and the reference; never non-finite.
        """
    @property
    def dof(self) -> int:
        ...
    @property
    def parameters(self) -> ModifiedPDGravityAny.Params:
        """
        Parameters as this class's Params object (a copy).
        """
    @property
    def params(self) -> dict:
        """
        Parameters as a JSON-serializable dict (accepted back as keyword arguments).
        """
    @property
    def sample_time(self) -> float:
        ...
    @property
    def status(self) -> dict:
        """
        Status of the last update: saturation, fuzzy no-rule count, fault flags.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class FuzzyPDGravityAny:
    """
    The paper's controller (eq. 26): tau = theta F(.) + M^(q)(qdd_d + Kp_a e + Kv_a de_f) + G^(q), online tuning of eq. 30.
    
    Parameters:
        Kp: proportional gain inside M^ [1/s^2]
        Kv: derivative gain inside M^ [1/s]
        theta: fuzzy gain updating factor of eqs. 27-29 [N m]
        rule_base: built-in rule base: 7 rules on s, or 49 rules on (e, de)
        E: error scale of the 49-rule input [rad]
        dE: error-rate scale of the 49-rule input [rad/s]
        lambda: s = de_f + lambda e of the 7-rule input [1/s]
        S_scale: scale of s for the 7-rule input [rad/s]
        inertia: M^ of eq. 26: the model's M(q), or the identity
        A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
        Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
        derivative_method: discretization of eq. 24
        derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
        tuning_mode: eq. 30 online tuning: bounded (default), literal, off
        K: eq. 30's K [1/s]
        gamma: bounded mode: alpha = min(alpha_max, 1 + gamma |s|) [s/rad]
        alpha_max: bounded mode: largest alpha
        integral_limit: bound on the error integral of eq. 30 [rad s]
        Ts: sample time [s]
        max_hold_cycles: bad samples in a row before zero torque and a latched fault
        max_position: plausible |q| [rad] (inf: no check)
        max_velocity: plausible |qd| [rad/s] (inf: no check)
        max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
        max_velocity_step: plausible |qd change| per sample [rad/s]
    """
    class Params:
        """
        Parameters of FuzzyPDGravityAny: Params(**fields) starts from the C++ defaults (Params{}); Params.for_arm(arm, **fields) from the documented defaults for an arm (they differ only for FuzzyPDGravity, whose theta is 5 % of each torque limit).
        
        Fields:
            Kp: proportional gain inside M^ [1/s^2]
            Kv: derivative gain inside M^ [1/s]
            theta: fuzzy gain updating factor of eqs. 27-29 [N m]
            rule_base: built-in rule base: 7 rules on s, or 49 rules on (e, de)
            E: error scale of the 49-rule input [rad]
            dE: error-rate scale of the 49-rule input [rad/s]
            lambda: s = de_f + lambda e of the 7-rule input [1/s]
            S_scale: scale of s for the 7-rule input [rad/s]
            inertia: M^ of eq. 26: the model's M(q), or the identity
            A: boundary derivative A of eq. 24 (pole at A/100 rad/s)
            Kf: boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            derivative_method: discretization of eq. 24
            derivative_kick: false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            tuning_mode: eq. 30 online tuning: bounded (default), literal, off
            K: eq. 30's K [1/s]
            gamma: bounded mode: alpha = min(alpha_max, 1 + gamma |s|) [s/rad]
            alpha_max: bounded mode: largest alpha
            integral_limit: bound on the error integral of eq. 30 [rad s]
            Ts: sample time [s]
            max_hold_cycles: bad samples in a row before zero torque and a latched fault
            max_position: plausible |q| [rad] (inf: no check)
            max_velocity: plausible |qd| [rad/s] (inf: no check)
            max_position_step: plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            max_velocity_step: plausible |qd change| per sample [rad/s]
        """
        __hash__: typing.ClassVar[None] = None
        choices: typing.ClassVar[dict] = {'rule_base': ('7', '49'), 'inertia': ('model', 'identity'), 'derivative_method': ('tustin', 'backward_euler', 'zoh'), 'tuning_mode': ('bounded', 'literal', 'off')}
        docs: typing.ClassVar[dict] = {'Kp': 'proportional gain inside M^ [1/s^2]', 'Kv': 'derivative gain inside M^ [1/s]', 'theta': 'fuzzy gain updating factor of eqs. 27-29 [N m]', 'rule_base': 'built-in rule base: 7 rules on s, or 49 rules on (e, de)', 'E': 'error scale of the 49-rule input [rad]', 'dE': 'error-rate scale of the 49-rule input [rad/s]', 'lambda': 's = de_f + lambda e of the 7-rule input [1/s]', 'S_scale': 'scale of s for the 7-rule input [rad/s]', 'inertia': "M^ of eq. 26: the model's M(q), or the identity", 'A': 'boundary derivative A of eq. 24 (pole at A/100 rad/s)', 'Kf': 'boundary derivative gain K of eq. 24 (Kf = A: unit derivative)', 'derivative_method': 'discretization of eq. 24', 'derivative_kick': 'false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does', 'tuning_mode': 'eq. 30 online tuning: bounded (default), literal, off', 'K': "eq. 30's K [1/s]", 'gamma': 'bounded mode: alpha = min(alpha_max, 1 + gamma |s|) [s/rad]', 'alpha_max': 'bounded mode: largest alpha', 'integral_limit': 'bound on the error integral of eq. 30 [rad s]', 'Ts': 'sample time [s]', 'max_hold_cycles': 'bad samples in a row before zero torque and a latched fault', 'max_position': 'plausible |q| [rad] (inf: no check)', 'max_velocity': 'plausible |qd| [rad/s] (inf: no check)', 'max_position_step': 'plausible |q change| per sample [rad] (< 0: max_velocity * Ts)', 'max_velocity_step': 'plausible |qd change| per sample [rad/s]'}
        fields: typing.ClassVar[tuple] = ('Kp', 'Kv', 'theta', 'rule_base', 'E', 'dE', 'lambda', 'S_scale', 'inertia', 'A', 'Kf', 'derivative_method', 'derivative_kick', 'tuning_mode', 'K', 'gamma', 'alpha_max', 'integral_limit', 'Ts', 'max_hold_cycles', 'max_position', 'max_velocity', 'max_position_step', 'max_velocity_step')
        @staticmethod
        def for_arm(arm: fuzzyarm._core.ArmAny, **kwargs) -> FuzzyPDGravityAny.Params:
            """
            The documented defaults for `arm`, the given fields replaced.
            """
        @staticmethod
        def from_dict(values: dict) -> FuzzyPDGravityAny.Params:
            """
            Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
            """
        def __copy__(self) -> FuzzyPDGravityAny.Params:
            ...
        def __deepcopy__(self, arg0: typing.Any) -> FuzzyPDGravityAny.Params:
            ...
        def __eq__(self, arg0: typing.Any) -> typing.Any:
            ...
        def __getstate__(self) -> dict:
            ...
        def __init__(self, **kwargs) -> None:
            """
            Every field at its default, the given ones (by name) replaced.
            """
        def __repr__(self) -> str:
            ...
        def __setstate__(self, arg0: dict) -> None:
            ...
        def copy(self) -> FuzzyPDGravityAny.Params:
            ...
        def to_dict(self) -> dict:
            """
            The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
            """
        def validate(self, arm: fuzzyarm._core.ArmAny) -> None:
            """
            Raises ValueError naming the first bad field, as the controller's constructor does.
            """
        @property
        def A(self) -> typing.Any:
            """
            boundary derivative A of eq. 24 (pole at A/100 rad/s)
            """
        @A.setter
        def A(self, arg1: typing.Any) -> None:
            ...
        @property
        def E(self) -> typing.Any:
            """
            error scale of the 49-rule input [rad]
            """
        @E.setter
        def E(self, arg1: typing.Any) -> None:
            ...
        @property
        def K(self) -> typing.Any:
            """
            eq. 30's K [1/s]
            """
        @K.setter
        def K(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kf(self) -> typing.Any:
            """
            boundary derivative gain K of eq. 24 (Kf = A: unit derivative)
            """
        @Kf.setter
        def Kf(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kp(self) -> typing.Any:
            """
            proportional gain inside M^ [1/s^2]
            """
        @Kp.setter
        def Kp(self, arg1: typing.Any) -> None:
            ...
        @property
        def Kv(self) -> typing.Any:
            """
            derivative gain inside M^ [1/s]
            """
        @Kv.setter
        def Kv(self, arg1: typing.Any) -> None:
            ...
        @property
        def S_scale(self) -> typing.Any:
            """
            scale of s for the 7-rule input [rad/s]
            """
        @S_scale.setter
        def S_scale(self, arg1: typing.Any) -> None:
            ...
        @property
        def Ts(self) -> typing.Any:
            """
            sample time [s]
            """
        @Ts.setter
        def Ts(self, arg1: typing.Any) -> None:
            ...
        @property
        def alpha_max(self) -> typing.Any:
            """
            bounded mode: largest alpha
            """
        @alpha_max.setter
        def alpha_max(self, arg1: typing.Any) -> None:
            ...
        @property
        def dE(self) -> typing.Any:
            """
            error-rate scale of the 49-rule input [rad/s]
            """
        @dE.setter
        def dE(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_kick(self) -> typing.Any:
            """
            false: no derivative kick at reset; true: the filter starts from rest and sees the step as Simulink does
            """
        @derivative_kick.setter
        def derivative_kick(self, arg1: typing.Any) -> None:
            ...
        @property
        def derivative_method(self) -> typing.Any:
            """
            discretization of eq. 24
            """
        @derivative_method.setter
        def derivative_method(self, arg1: typing.Any) -> None:
            ...
        @property
        def gamma(self) -> typing.Any:
            """
            bounded mode: alpha = min(alpha_max, 1 + gamma |s|) [s/rad]
            """
        @gamma.setter
        def gamma(self, arg1: typing.Any) -> None:
            ...
        @property
        def inertia(self) -> typing.Any:
            """
            M^ of eq. 26: the model's M(q), or the identity
            """
        @inertia.setter
        def inertia(self, arg1: typing.Any) -> None:
            ...
        @property
        def integral_limit(self) -> typing.Any:
            """
            bound on the error integral of eq. 30 [rad s]
            """
        @integral_limit.setter
        def integral_limit(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_hold_cycles(self) -> typing.Any:
            """
            bad samples in a row before zero torque and a latched fault
            """
        @max_hold_cycles.setter
        def max_hold_cycles(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position(self) -> typing.Any:
            """
            plausible |q| [rad] (inf: no check)
            """
        @max_position.setter
        def max_position(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_position_step(self) -> typing.Any:
            """
            plausible |q change| per sample [rad] (< 0: max_velocity * Ts)
            """
        @max_position_step.setter
        def max_position_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity(self) -> typing.Any:
            """
            plausible |qd| [rad/s] (inf: no check)
            """
        @max_velocity.setter
        def max_velocity(self, arg1: typing.Any) -> None:
            ...
        @property
        def max_velocity_step(self) -> typing.Any:
            """
            plausible |qd change| per sample [rad/s]
            """
        @max_velocity_step.setter
        def max_velocity_step(self, arg1: typing.Any) -> None:
            ...
        @property
        def rule_base(self) -> typing.Any:
            """
            built-in rule base: 7 rules on s, or 49 rules on (e, de)
            """
        @rule_base.setter
        def rule_base(self, arg1: typing.Any) -> None:
            ...
        @property
        def theta(self) -> typing.Any:
            """
            fuzzy gain updating factor of eqs. 27-29 [N m]
            """
        @theta.setter
        def theta(self, arg1: typing.Any) -> None:
            ...
        @property
        def tuning_mode(self) -> typing.Any:
            """
            eq. 30 online tuning: bounded (default), literal, off
            """
        @tuning_mode.setter
        def tuning_mode(self, arg1: typing.Any) -> None:
            ...
    name: typing.ClassVar[str] = 'fuzzy-pd-gravity'
    def __init__(self, arm: fuzzyarm._core.ArmAny, params: typing.Any = {}, fuzzy_system: typing.Any = None, basis_sources: typing.Any = None, basis_adaptation: typing.Any = None) -> None:
        ...
    def copy(self) -> FuzzyPDGravityAny:
        """
        An independent copy (same parameters and state).
        """
    def reset(self, q: typing.Any = None, qd: typing.Any = None) -> None:
        """
        Clears internal states and a latched fault. With q (and qd, default 0) the arm's state at
        the restart: the first update is checked for a step against it (max_position_step).
        """
    def update(self, q: typing.Any, qd: typing.Any, q_d: typing.Any, qd_d: typing.Any = None, qdd_d: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        One control step: torque (N,) for the measured state and the reference; never non-finite.
        """
    @property
    def basis_expansion(self) -> typing.Any:
        """
        A copy of the basis-function term's expansion with its current (adapted) consequents, or None for the Mamdani term.
        """
    @property
    def dof(self) -> int:
        ...
    @property
    def fuzzy_system(self) -> fuzzyarm._core.fuzzy.System:
        """
        A copy of the Mamdani fuzzy system (a fuzzyarm.fuzzy.System; unused with a basis term).
        """
    @property
    def fuzzy_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        tau_fuzzy of the last update [N m]
        """
    @property
    def gain_factor(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        alpha of eq. 30 in the last update
        """
    @property
    def parameters(self) -> FuzzyPDGravityAny.Params:
        """
        Parameters as this class's Params object (a copy).
        """
    @property
    def params(self) -> dict:
        """
        Parameters as a JSON-serializable dict (accepted back as keyword arguments).
        """
    @property
    def sample_time(self) -> float:
        ...
    @property
    def status(self) -> dict:
        """
        Status of the last update: saturation, fuzzy no-rule count, fault flags.
        """
    @property
    def torque_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
def boundary_derivative_coefficients(Kf: typing.SupportsFloat | typing.SupportsIndex, A: typing.SupportsFloat | typing.SupportsIndex, Ts: typing.SupportsFloat | typing.SupportsIndex, method: str = 'tustin') -> tuple[tuple[float, float], tuple[float, float]]:
    """
    ((b0, b1), (1, a1)) of H(z) for H(s) = Kf s / (100 s + A) (eq. 24).
    """
def boundary_derivative_response(e: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], Kf: typing.SupportsFloat | typing.SupportsIndex, A: typing.SupportsFloat | typing.SupportsIndex, Ts: typing.SupportsFloat | typing.SupportsIndex, method: str = 'tustin') -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    Filters the samples e with the discretized eq. 24 from zero initial conditions.
    """
DISCRETIZATIONS: tuple = ('tustin', 'backward_euler', 'zoh')
INERTIA_ESTIMATES: tuple = ('model', 'identity')
RULE_BASES: tuple = ('7', '49')
TUNING_MODES: tuple = ('bounded', 'literal', 'off')
