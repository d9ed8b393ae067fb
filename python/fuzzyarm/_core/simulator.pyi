"""
Closed-loop simulation (C++)
"""
from __future__ import annotations
import fuzzyarm._core
import numpy
import numpy.typing
import typing
__all__: list[str] = ['INJECTIONS', 'Reference2', 'Reference6', 'Reference7', 'ReferenceAny', 'SimulationOptions2', 'SimulationOptions6', 'SimulationOptions7', 'SimulationOptionsAny', 'SimulationResult2', 'SimulationResult6', 'SimulationResult7', 'SimulationResultAny', 'disturbance_scale2', 'disturbance_scale6', 'disturbance_scale7', 'disturbance_scaleAny', 'simulate2', 'simulate6', 'simulate7', 'simulateAny', 'simulate_batch2', 'simulate_batch6', 'simulate_batch7', 'simulate_batchAny']
class SimulationOptions2:
    """
    Options of one closed-loop run (SimulationOptions<2> in C++), with their C++ defaults.
    
    Fields:
        duration: simulated time [s]
        Ts: control period [s]
        substeps: RK4 steps per control period (an integer in [1, 10000])
        injection: where the band-limited disturbance enters
        disturbance_sigma: disturbance standard deviation per joint [N m] or [rad]
        disturbance_Tn: disturbance sample (hold) time [s]
        measurement_sigma_q: position measurement noise per joint [rad]
        measurement_sigma_qd: velocity measurement noise per joint [rad/s]
        seed: seed of the noise streams (an integer >= 0)
        divergence_limit: |q| or |qd| beyond this ends the run: diverged
        record: False: summary only (for tuning), nothing per sample is stored
    """
    __hash__: typing.ClassVar[None] = None
    choices: typing.ClassVar[dict] = {'injection': ('none', 'torque', 'reference')}
    docs: typing.ClassVar[dict] = {'duration': 'simulated time [s]', 'Ts': 'control period [s]', 'substeps': 'RK4 steps per control period (an integer in [1, 10000])', 'injection': 'where the band-limited disturbance enters', 'disturbance_sigma': 'disturbance standard deviation per joint [N m] or [rad]', 'disturbance_Tn': 'disturbance sample (hold) time [s]', 'measurement_sigma_q': 'position measurement noise per joint [rad]', 'measurement_sigma_qd': 'velocity measurement noise per joint [rad/s]', 'seed': 'seed of the noise streams (an integer >= 0)', 'divergence_limit': '|q| or |qd| beyond this ends the run: diverged', 'record': 'False: summary only (for tuning), nothing per sample is stored'}
    fields: typing.ClassVar[tuple] = ('duration', 'Ts', 'substeps', 'injection', 'disturbance_sigma', 'disturbance_Tn', 'measurement_sigma_q', 'measurement_sigma_qd', 'seed', 'divergence_limit', 'record')
    @staticmethod
    def from_dict(values: dict) -> SimulationOptions2:
        """
        Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
        """
    def __copy__(self) -> SimulationOptions2:
        ...
    def __deepcopy__(self, arg0: typing.Any) -> SimulationOptions2:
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
    def copy(self) -> SimulationOptions2:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
        """
    @property
    def Ts(self) -> typing.Any:
        """
        control period [s]
        """
    @Ts.setter
    def Ts(self, arg1: typing.Any) -> None:
        ...
    @property
    def disturbance_Tn(self) -> typing.Any:
        """
        disturbance sample (hold) time [s]
        """
    @disturbance_Tn.setter
    def disturbance_Tn(self, arg1: typing.Any) -> None:
        ...
    @property
    def disturbance_sigma(self) -> typing.Any:
        """
        disturbance standard deviation per joint [N m] or [rad]
        """
    @disturbance_sigma.setter
    def disturbance_sigma(self, arg1: typing.Any) -> None:
        ...
    @property
    def divergence_limit(self) -> typing.Any:
        """
        |q| or |qd| beyond this ends the run: diverged
        """
    @divergence_limit.setter
    def divergence_limit(self, arg1: typing.Any) -> None:
        ...
    @property
    def duration(self) -> typing.Any:
        """
        simulated time [s]
        """
    @duration.setter
    def duration(self, arg1: typing.Any) -> None:
        ...
    @property
    def injection(self) -> typing.Any:
        """
        where the band-limited disturbance enters
        """
    @injection.setter
    def injection(self, arg1: typing.Any) -> None:
        ...
    @property
    def measurement_sigma_q(self) -> typing.Any:
        """
        position measurement noise per joint [rad]
        """
    @measurement_sigma_q.setter
    def measurement_sigma_q(self, arg1: typing.Any) -> None:
        ...
    @property
    def measurement_sigma_qd(self) -> typing.Any:
        """
        velocity measurement noise per joint [rad/s]
        """
    @measurement_sigma_qd.setter
    def measurement_sigma_qd(self, arg1: typing.Any) -> None:
        ...
    @property
    def record(self) -> typing.Any:
        """
        False: summary only (for tuning), nothing per sample is stored
        """
    @record.setter
    def record(self, arg1: typing.Any) -> None:
        ...
    @property
    def seed(self) -> typing.Any:
        """
        seed of the noise streams (an integer >= 0)
        """
    @seed.setter
    def seed(self, arg1: typing.Any) -> None:
        ...
    @property
    def substeps(self) -> typing.Any:
        """
        RK4 steps per control period (an integer in [1, 10000])
        """
    @substeps.setter
    def substeps(self, arg1: typing.Any) -> None:
        ...
class Reference2:
    """
    A reference trajectory (q_d, qd_d, qdd_d) of t.
    """
    @staticmethod
    def quintic(q0: typing.Any, q_target: typing.Any, duration: typing.SupportsFloat | typing.SupportsIndex) -> Reference2:
        """
        Quintic point-to-point move, zero velocity and acceleration at both ends.
        """
    @staticmethod
    def sinusoid(offset: typing.Any, amplitude: typing.Any, frequency: typing.Any, phase: typing.Any) -> Reference2:
        """
        offset + amplitude sin(2 pi frequency t + phase).
        """
    @staticmethod
    def step(q0: typing.Any, q_target: typing.Any) -> Reference2:
        """
        Step from q0 to q_target at t = 0.
        """
    def at(self, t: typing.SupportsFloat | typing.SupportsIndex) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]]:
        """
        (q_d, qd_d, qdd_d) at time t.
        """
    @property
    def kind(self) -> str:
        ...
class SimulationResult2:
    """
    Trajectories (per control sample) and summary.
    """
    @property
    def cancelled(self) -> bool:
        ...
    @property
    def coriolis_centrifugal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def disturbance(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def diverged(self) -> bool:
        ...
    @property
    def fault(self) -> typing.Annotated[numpy.typing.NDArray[numpy.uint8], "[m, 1]"]:
        ...
    @property
    def fault_samples(self) -> int:
        ...
    @property
    def final_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def final_q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def final_qd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def fuzzy_no_rule(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        ...
    @property
    def fuzzy_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def iae(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def ise(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def itae(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def peak_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def q_ref(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def qd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def qd_ref(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def qdd_ref(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def rms_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def samples(self) -> int:
        ...
    @property
    def saturated_mask(self) -> typing.Annotated[numpy.typing.NDArray[numpy.uint32], "[m, 1]"]:
        ...
    @property
    def saturated_samples(self) -> int:
        ...
    @property
    def t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def torque_total_variation(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
class SimulationOptions6:
    """
    Options of one closed-loop run (SimulationOptions<6> in C++), with their C++ defaults.
    
    Fields:
        duration: simulated time [s]
        Ts: control period [s]
        substeps: RK4 steps per control period (an integer in [1, 10000])
        injection: where the band-limited disturbance enters
        disturbance_sigma: disturbance standard deviation per joint [N m] or [rad]
        disturbance_Tn: disturbance sample (hold) time [s]
        measurement_sigma_q: position measurement noise per joint [rad]
        measurement_sigma_qd: velocity measurement noise per joint [rad/s]
        seed: seed of the noise streams (an integer >= 0)
        divergence_limit: |q| or |qd| beyond this ends the run: diverged
        record: False: summary only (for tuning), nothing per sample is stored
    """
    __hash__: typing.ClassVar[None] = None
    choices: typing.ClassVar[dict] = {'injection': ('none', 'torque', 'reference')}
    docs: typing.ClassVar[dict] = {'duration': 'simulated time [s]', 'Ts': 'control period [s]', 'substeps': 'RK4 steps per control period (an integer in [1, 10000])', 'injection': 'where the band-limited disturbance enters', 'disturbance_sigma': 'disturbance standard deviation per joint [N m] or [rad]', 'disturbance_Tn': 'disturbance sample (hold) time [s]', 'measurement_sigma_q': 'position measurement noise per joint [rad]', 'measurement_sigma_qd': 'velocity measurement noise per joint [rad/s]', 'seed': 'seed of the noise streams (an integer >= 0)', 'divergence_limit': '|q| or |qd| beyond this ends the run: diverged', 'record': 'False: summary only (for tuning), nothing per sample is stored'}
    fields: typing.ClassVar[tuple] = ('duration', 'Ts', 'substeps', 'injection', 'disturbance_sigma', 'disturbance_Tn', 'measurement_sigma_q', 'measurement_sigma_qd', 'seed', 'divergence_limit', 'record')
    @staticmethod
    def from_dict(values: dict) -> SimulationOptions6:
        """
        Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
        """
    def __copy__(self) -> SimulationOptions6:
        ...
    def __deepcopy__(self, arg0: typing.Any) -> SimulationOptions6:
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
    def copy(self) -> SimulationOptions6:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
        """
    @property
    def Ts(self) -> typing.Any:
        """
        control period [s]
        """
    @Ts.setter
    def Ts(self, arg1: typing.Any) -> None:
        ...
    @property
    def disturbance_Tn(self) -> typing.Any:
        """
        disturbance sample (hold) time [s]
        """
    @disturbance_Tn.setter
    def disturbance_Tn(self, arg1: typing.Any) -> None:
        ...
    @property
    def disturbance_sigma(self) -> typing.Any:
        """
        disturbance standard deviation per joint [N m] or [rad]
        """
    @disturbance_sigma.setter
    def disturbance_sigma(self, arg1: typing.Any) -> None:
        ...
    @property
    def divergence_limit(self) -> typing.Any:
        """
        |q| or |qd| beyond this ends the run: diverged
        """
    @divergence_limit.setter
    def divergence_limit(self, arg1: typing.Any) -> None:
        ...
    @property
    def duration(self) -> typing.Any:
        """
        simulated time [s]
        """
    @duration.setter
    def duration(self, arg1: typing.Any) -> None:
        ...
    @property
    def injection(self) -> typing.Any:
        """
        where the band-limited disturbance enters
        """
    @injection.setter
    def injection(self, arg1: typing.Any) -> None:
        ...
    @property
    def measurement_sigma_q(self) -> typing.Any:
        """
        position measurement noise per joint [rad]
        """
    @measurement_sigma_q.setter
    def measurement_sigma_q(self, arg1: typing.Any) -> None:
        ...
    @property
    def measurement_sigma_qd(self) -> typing.Any:
        """
        velocity measurement noise per joint [rad/s]
        """
    @measurement_sigma_qd.setter
    def measurement_sigma_qd(self, arg1: typing.Any) -> None:
        ...
    @property
    def record(self) -> typing.Any:
        """
        False: summary only (for tuning), nothing per sample is stored
        """
    @record.setter
    def record(self, arg1: typing.Any) -> None:
        ...
    @property
    def seed(self) -> typing.Any:
        """
        seed of the noise streams (an integer >= 0)
        """
    @seed.setter
    def seed(self, arg1: typing.Any) -> None:
        ...
    @property
    def substeps(self) -> typing.Any:
        """
        RK4 steps per control period (an integer in [1, 10000])
        """
    @substeps.setter
    def substeps(self, arg1: typing.Any) -> None:
        ...
class Reference6:
    """
    A reference trajectory (q_d, qd_d, qdd_d) of t.
    """
    @staticmethod
    def quintic(q0: typing.Any, q_target: typing.Any, duration: typing.SupportsFloat | typing.SupportsIndex) -> Reference6:
        """
        Quintic point-to-point move, zero velocity and acceleration at both ends.
        """
    @staticmethod
    def sinusoid(offset: typing.Any, amplitude: typing.Any, frequency: typing.Any, phase: typing.Any) -> Reference6:
        """
        offset + amplitude sin(2 pi frequency t + phase).
        """
    @staticmethod
    def step(q0: typing.Any, q_target: typing.Any) -> Reference6:
        """
        Step from q0 to q_target at t = 0.
        """
    def at(self, t: typing.SupportsFloat | typing.SupportsIndex) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]]:
        """
        (q_d, qd_d, qdd_d) at time t.
        """
    @property
    def kind(self) -> str:
        ...
class SimulationResult6:
    """
    Trajectories (per control sample) and summary.
    """
    @property
    def cancelled(self) -> bool:
        ...
    @property
    def coriolis_centrifugal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 6]"]:
        ...
    @property
    def disturbance(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 6]"]:
        ...
    @property
    def diverged(self) -> bool:
        ...
    @property
    def fault(self) -> typing.Annotated[numpy.typing.NDArray[numpy.uint8], "[m, 1]"]:
        ...
    @property
    def fault_samples(self) -> int:
        ...
    @property
    def final_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    @property
    def final_q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    @property
    def final_qd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    @property
    def fuzzy_no_rule(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        ...
    @property
    def fuzzy_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 6]"]:
        ...
    @property
    def iae(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    @property
    def ise(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    @property
    def itae(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    @property
    def peak_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    @property
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 6]"]:
        ...
    @property
    def q_ref(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 6]"]:
        ...
    @property
    def qd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 6]"]:
        ...
    @property
    def qd_ref(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 6]"]:
        ...
    @property
    def qdd_ref(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 6]"]:
        ...
    @property
    def rms_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    @property
    def samples(self) -> int:
        ...
    @property
    def saturated_mask(self) -> typing.Annotated[numpy.typing.NDArray[numpy.uint32], "[m, 1]"]:
        ...
    @property
    def saturated_samples(self) -> int:
        ...
    @property
    def t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 6]"]:
        ...
    @property
    def torque_total_variation(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
class SimulationOptions7:
    """
    Options of one closed-loop run (SimulationOptions<7> in C++), with their C++ defaults.
    
    Fields:
        duration: simulated time [s]
        Ts: control period [s]
        substeps: RK4 steps per control period (an integer in [1, 10000])
        injection: where the band-limited disturbance enters
        disturbance_sigma: disturbance standard deviation per joint [N m] or [rad]
        disturbance_Tn: disturbance sample (hold) time [s]
        measurement_sigma_q: position measurement noise per joint [rad]
        measurement_sigma_qd: velocity measurement noise per joint [rad/s]
        seed: seed of the noise streams (an integer >= 0)
        divergence_limit: |q| or |qd| beyond this ends the run: diverged
        record: False: summary only (for tuning), nothing per sample is stored
    """
    __hash__: typing.ClassVar[None] = None
    choices: typing.ClassVar[dict] = {'injection': ('none', 'torque', 'reference')}
    docs: typing.ClassVar[dict] = {'duration': 'simulated time [s]', 'Ts': 'control period [s]', 'substeps': 'RK4 steps per control period (an integer in [1, 10000])', 'injection': 'where the band-limited disturbance enters', 'disturbance_sigma': 'disturbance standard deviation per joint [N m] or [rad]', 'disturbance_Tn': 'disturbance sample (hold) time [s]', 'measurement_sigma_q': 'position measurement noise per joint [rad]', 'measurement_sigma_qd': 'velocity measurement noise per joint [rad/s]', 'seed': 'seed of the noise streams (an integer >= 0)', 'divergence_limit': '|q| or |qd| beyond this ends the run: diverged', 'record': 'False: summary only (for tuning), nothing per sample is stored'}
    fields: typing.ClassVar[tuple] = ('duration', 'Ts', 'substeps', 'injection', 'disturbance_sigma', 'disturbance_Tn', 'measurement_sigma_q', 'measurement_sigma_qd', 'seed', 'divergence_limit', 'record')
    @staticmethod
    def from_dict(values: dict) -> SimulationOptions7:
        """
        Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
        """
    def __copy__(self) -> SimulationOptions7:
        ...
    def __deepcopy__(self, arg0: typing.Any) -> SimulationOptions7:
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
    def copy(self) -> SimulationOptions7:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
        """
    @property
    def Ts(self) -> typing.Any:
        """
        control period [s]
        """
    @Ts.setter
    def Ts(self, arg1: typing.Any) -> None:
        ...
    @property
    def disturbance_Tn(self) -> typing.Any:
        """
        disturbance sample (hold) time [s]
        """
    @disturbance_Tn.setter
    def disturbance_Tn(self, arg1: typing.Any) -> None:
        ...
    @property
    def disturbance_sigma(self) -> typing.Any:
        """
        disturbance standard deviation per joint [N m] or [rad]
        """
    @disturbance_sigma.setter
    def disturbance_sigma(self, arg1: typing.Any) -> None:
        ...
    @property
    def divergence_limit(self) -> typing.Any:
        """
        |q| or |qd| beyond this ends the run: diverged
        """
    @divergence_limit.setter
    def divergence_limit(self, arg1: typing.Any) -> None:
        ...
    @property
    def duration(self) -> typing.Any:
        """
        simulated time [s]
        """
    @duration.setter
    def duration(self, arg1: typing.Any) -> None:
        ...
    @property
    def injection(self) -> typing.Any:
        """
        where the band-limited disturbance enters
        """
    @injection.setter
    def injection(self, arg1: typing.Any) -> None:
        ...
    @property
    def measurement_sigma_q(self) -> typing.Any:
        """
        position measurement noise per joint [rad]
        """
    @measurement_sigma_q.setter
    def measurement_sigma_q(self, arg1: typing.Any) -> None:
        ...
    @property
    def measurement_sigma_qd(self) -> typing.Any:
        """
        velocity measurement noise per joint [rad/s]
        """
    @measurement_sigma_qd.setter
    def measurement_sigma_qd(self, arg1: typing.Any) -> None:
        ...
    @property
    def record(self) -> typing.Any:
        """
        False: summary only (for tuning), nothing per sample is stored
        """
    @record.setter
    def record(self, arg1: typing.Any) -> None:
        ...
    @property
    def seed(self) -> typing.Any:
        """
        seed of the noise streams (an integer >= 0)
        """
    @seed.setter
    def seed(self, arg1: typing.Any) -> None:
        ...
    @property
    def substeps(self) -> typing.Any:
        """
        RK4 steps per control period (an integer in [1, 10000])
        """
    @substeps.setter
    def substeps(self, arg1: typing.Any) -> None:
        ...
class Reference7:
    """
    A reference trajectory (q_d, qd_d, qdd_d) of t.
    """
    @staticmethod
    def quintic(q0: typing.Any, q_target: typing.Any, duration: typing.SupportsFloat | typing.SupportsIndex) -> Reference7:
        """
        Quintic point-to-point move, zero velocity and acceleration at both ends.
        """
    @staticmethod
    def sinusoid(offset: typing.Any, amplitude: typing.Any, frequency: typing.Any, phase: typing.Any) -> Reference7:
        """
        offset + amplitude sin(2 pi frequency t + phase).
        """
    @staticmethod
    def step(q0: typing.Any, q_target: typing.Any) -> Reference7:
        """
        Step from q0 to q_target at t = 0.
        """
    def at(self, t: typing.SupportsFloat | typing.SupportsIndex) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]]:
        """
        (q_d, qd_d, qdd_d) at time t.
        """
    @property
    def kind(self) -> str:
        ...
class SimulationResult7:
    """
    Trajectories (per control sample) and summary.
    """
    @property
    def cancelled(self) -> bool:
        ...
    @property
    def coriolis_centrifugal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 7]"]:
        ...
    @property
    def disturbance(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 7]"]:
        ...
    @property
    def diverged(self) -> bool:
        ...
    @property
    def fault(self) -> typing.Annotated[numpy.typing.NDArray[numpy.uint8], "[m, 1]"]:
        ...
    @property
    def fault_samples(self) -> int:
        ...
    @property
    def final_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    @property
    def final_q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    @property
    def final_qd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    @property
    def fuzzy_no_rule(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        ...
    @property
    def fuzzy_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 7]"]:
        ...
    @property
    def iae(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    @property
    def ise(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    @property
    def itae(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    @property
    def peak_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    @property
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 7]"]:
        ...
    @property
    def q_ref(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 7]"]:
        ...
    @property
    def qd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 7]"]:
        ...
    @property
    def qd_ref(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 7]"]:
        ...
    @property
    def qdd_ref(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 7]"]:
        ...
    @property
    def rms_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    @property
    def samples(self) -> int:
        ...
    @property
    def saturated_mask(self) -> typing.Annotated[numpy.typing.NDArray[numpy.uint32], "[m, 1]"]:
        ...
    @property
    def saturated_samples(self) -> int:
        ...
    @property
    def t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 7]"]:
        ...
    @property
    def torque_total_variation(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
class SimulationOptionsAny:
    """
    Options of one closed-loop run (SimulationOptions<Any> in C++), with their C++ defaults.
    
    Fields:
        duration: simulated time [s]
        Ts: control period [s]
        substeps: RK4 steps per control period (an integer in [1, 10000])
        injection: where the band-limited disturbance enters
        disturbance_sigma: disturbance standard deviation per joint [N m] or [rad]
        disturbance_Tn: disturbance sample (hold) time [s]
        measurement_sigma_q: position measurement noise per joint [rad]
        measurement_sigma_qd: velocity measurement noise per joint [rad/s]
        seed: seed of the noise streams (an integer >= 0)
        divergence_limit: |q| or |qd| beyond this ends the run: diverged
        record: False: summary only (for tuning), nothing per sample is stored
    """
    __hash__: typing.ClassVar[None] = None
    choices: typing.ClassVar[dict] = {'injection': ('none', 'torque', 'reference')}
    docs: typing.ClassVar[dict] = {'duration': 'simulated time [s]', 'Ts': 'control period [s]', 'substeps': 'RK4 steps per control period (an integer in [1, 10000])', 'injection': 'where the band-limited disturbance enters', 'disturbance_sigma': 'disturbance standard deviation per joint [N m] or [rad]', 'disturbance_Tn': 'disturbance sample (hold) time [s]', 'measurement_sigma_q': 'position measurement noise per joint [rad]', 'measurement_sigma_qd': 'velocity measurement noise per joint [rad/s]', 'seed': 'seed of the noise streams (an integer >= 0)', 'divergence_limit': '|q| or |qd| beyond this ends the run: diverged', 'record': 'False: summary only (for tuning), nothing per sample is stored'}
    fields: typing.ClassVar[tuple] = ('duration', 'Ts', 'substeps', 'injection', 'disturbance_sigma', 'disturbance_Tn', 'measurement_sigma_q', 'measurement_sigma_qd', 'seed', 'divergence_limit', 'record')
    @staticmethod
    def from_dict(values: dict) -> SimulationOptionsAny:
        """
        Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.
        """
    def __copy__(self) -> SimulationOptionsAny:
        ...
    def __deepcopy__(self, arg0: typing.Any) -> SimulationOptionsAny:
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
    def copy(self) -> SimulationOptionsAny:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a JSON-serializable dict (vectors as lists, enumerations as names).
        """
    @property
    def Ts(self) -> typing.Any:
        """
        control period [s]
        """
    @Ts.setter
    def Ts(self, arg1: typing.Any) -> None:
        ...
    @property
    def disturbance_Tn(self) -> typing.Any:
        """
        disturbance sample (hold) time [s]
        """
    @disturbance_Tn.setter
    def disturbance_Tn(self, arg1: typing.Any) -> None:
        ...
    @property
    def disturbance_sigma(self) -> typing.Any:
        """
        disturbance standard deviation per joint [N m] or [rad]
        """
    @disturbance_sigma.setter
    def disturbance_sigma(self, arg1: typing.Any) -> None:
        ...
    @property
    def divergence_limit(self) -> typing.Any:
        """
        |q| or |qd| beyond this ends the run: diverged
        """
    @divergence_limit.setter
    def divergence_limit(self, arg1: typing.Any) -> None:
        ...
    @property
    def duration(self) -> typing.Any:
        """
        simulated time [s]
        """
    @duration.setter
    def duration(self, arg1: typing.Any) -> None:
        ...
    @property
    def injection(self) -> typing.Any:
        """
        where the band-limited disturbance enters
        """
    @injection.setter
    def injection(self, arg1: typing.Any) -> None:
        ...
    @property
    def measurement_sigma_q(self) -> typing.Any:
        """
        position measurement noise per joint [rad]
        """
    @measurement_sigma_q.setter
    def measurement_sigma_q(self, arg1: typing.Any) -> None:
        ...
    @property
    def measurement_sigma_qd(self) -> typing.Any:
        """
        velocity measurement noise per joint [rad/s]
        """
    @measurement_sigma_qd.setter
    def measurement_sigma_qd(self, arg1: typing.Any) -> None:
        ...
    @property
    def record(self) -> typing.Any:
        """
        False: summary only (for tuning), nothing per sample is stored
        """
    @record.setter
    def record(self, arg1: typing.Any) -> None:
        ...
    @property
    def seed(self) -> typing.Any:
        """
        seed of the noise streams (an integer >= 0)
        """
    @seed.setter
    def seed(self, arg1: typing.Any) -> None:
        ...
    @property
    def substeps(self) -> typing.Any:
        """
        RK4 steps per control period (an integer in [1, 10000])
        """
    @substeps.setter
    def substeps(self, arg1: typing.Any) -> None:
        ...
class ReferenceAny:
    """
    A reference trajectory (q_d, qd_d, qdd_d) of t.
    """
    @staticmethod
    def quintic(q0: typing.Any, q_target: typing.Any, duration: typing.SupportsFloat | typing.SupportsIndex) -> ReferenceAny:
        """
        Quintic point-to-point move, zero velocity and acceleration at both ends.
        """
    @staticmethod
    def sinusoid(offset: typing.Any, amplitude: typing.Any, frequency: typing.Any, phase: typing.Any) -> ReferenceAny:
        """
        offset + amplitude sin(2 pi frequency t + phase).
        """
    @staticmethod
    def step(q0: typing.Any, q_target: typing.Any) -> ReferenceAny:
        """
        Step from q0 to q_target at t = 0.
        """
    def at(self, t: typing.SupportsFloat | typing.SupportsIndex) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        """
        (q_d, qd_d, qdd_d) at time t.
        """
    @property
    def kind(self) -> str:
        ...
class SimulationResultAny:
    """
    Trajectories (per control sample) and summary.
    """
    @property
    def cancelled(self) -> bool:
        ...
    @property
    def coriolis_centrifugal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def disturbance(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def diverged(self) -> bool:
        ...
    @property
    def fault(self) -> typing.Annotated[numpy.typing.NDArray[numpy.uint8], "[m, 1]"]:
        ...
    @property
    def fault_samples(self) -> int:
        ...
    @property
    def final_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def final_q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def final_qd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def fuzzy_no_rule(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        ...
    @property
    def fuzzy_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def iae(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def ise(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def itae(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def peak_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def q_ref(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def qd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def qd_ref(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def qdd_ref(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def rms_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def samples(self) -> int:
        ...
    @property
    def saturated_mask(self) -> typing.Annotated[numpy.typing.NDArray[numpy.uint32], "[m, 1]"]:
        ...
    @property
    def saturated_samples(self) -> int:
        ...
    @property
    def t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def torque_total_variation(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
def disturbance_scale2(plant: fuzzyarm._core.Arm2, q_home: typing.Any, q_target: typing.Any, injection: str) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
    """
    U_i of the paper's 40 % disturbance: |G_i(q_target)| (torque) or |q_target - q_home| (reference).
    """
def disturbance_scale6(plant: fuzzyarm._core.Arm6, q_home: typing.Any, q_target: typing.Any, injection: str) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
    """
    U_i of the paper's 40 % disturbance: |G_i(q_target)| (torque) or |q_target - q_home| (reference).
    """
def disturbance_scale7(plant: fuzzyarm._core.Arm7, q_home: typing.Any, q_target: typing.Any, injection: str) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
    """
    U_i of the paper's 40 % disturbance: |G_i(q_target)| (torque) or |q_target - q_home| (reference).
    """
def disturbance_scaleAny(plant: fuzzyarm._core.ArmAny, q_home: typing.Any, q_target: typing.Any, injection: str) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    U_i of the paper's 40 % disturbance: |G_i(q_target)| (torque) or |q_target - q_home| (reference).
    """
def simulate2(plant: fuzzyarm._core.Arm2, controller: typing.Any, reference: Reference2, options: typing.Any = {}, q0: typing.Any = None, qd0: typing.Any = None) -> SimulationResult2:
    ...
def simulate6(plant: fuzzyarm._core.Arm6, controller: typing.Any, reference: Reference6, options: typing.Any = {}, q0: typing.Any = None, qd0: typing.Any = None) -> SimulationResult6:
    ...
def simulate7(plant: fuzzyarm._core.Arm7, controller: typing.Any, reference: Reference7, options: typing.Any = {}, q0: typing.Any = None, qd0: typing.Any = None) -> SimulationResult7:
    ...
def simulateAny(plant: fuzzyarm._core.ArmAny, controller: typing.Any, reference: ReferenceAny, options: typing.Any = {}, q0: typing.Any = None, qd0: typing.Any = None) -> SimulationResultAny:
    ...
def simulate_batch2(jobs: list, threads: typing.Any = 0) -> list[SimulationResult2]:
    """
    Runs jobs (objects with plant, controller, reference, options, q0, qd0: sim.Job) on a C++ thread pool (0: all cores).
    """
def simulate_batch6(jobs: list, threads: typing.Any = 0) -> list[SimulationResult6]:
    """
    Runs jobs (objects with plant, controller, reference, options, q0, qd0: sim.Job) on a C++ thread pool (0: all cores).
    """
def simulate_batch7(jobs: list, threads: typing.Any = 0) -> list[SimulationResult7]:
    """
    Runs jobs (objects with plant, controller, reference, options, q0, qd0: sim.Job) on a C++ thread pool (0: all cores).
    """
def simulate_batchAny(jobs: list, threads: typing.Any = 0) -> list[SimulationResultAny]:
    """
    Runs jobs (objects with plant, controller, reference, options, q0, qd0: sim.Job) on a C++ thread pool (0: all cores).
    """
INJECTIONS: tuple = ('none', 'torque', 'reference')
