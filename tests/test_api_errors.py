"""Every bad argument a user can give from Python is a ValueError or TypeError naming it, never a
raw pybind11 cast message ("Unable to cast", "incompatible function arguments"), and numbers may
be numpy scalars or 0-d arrays (issue 14 point 5)."""

from __future__ import annotations

import numpy as np
import pytest
from fuzzyarm import control, models, sim

ARM = models.pelican()
LINK = {"mass": 1.0, "com": [0, 0, 0], "inertia": np.eye(3)}
RAW = ("Unable to cast", "incompatible function arguments", "incompatible constructor arguments")


def ctrl():
    return control.PDGravity(ARM)


def run(**options):
    return sim.simulate(ARM, ctrl(), sim.step([0.1, 0.1]), 0.01, **options)


def chain(**kw):
    args = {
        "dh_rows": [(0, 0, 1, 0)] * 2,
        "links": [LINK] * 2,
        "gravity": [0, 0, -9.81],
        "torque_limits": [1, 1],
    }
    return models.serial_chain(**{**args, **kw})


def two_link(**kw):
    args = dict(m1=1, m2=1, l1=1, l2=1, lc1=0.5, lc2=0.5, I1=0.1, I2=0.1)
    return models.two_link(**{**args, **kw})


# (call, exception type, text the message must contain: the argument's name)
BAD = {
    # controllers
    "arm None": (lambda: control.PDGravity(None), TypeError, "arm"),
    "arm a name": (lambda: control.FuzzyPDGravity("pelican"), TypeError, "arm"),
    "make arm None": (lambda: control.make("pid", None), TypeError, "arm"),
    "default_params arm": (lambda: control.default_params("pid", 2), TypeError, "arm"),
    "Kp text": (lambda: control.PDGravity(ARM, Kp="big"), ValueError, "Kp"),
    "Kp None": (lambda: control.PDGravity(ARM, Kp=None), ValueError, "Kp"),
    "Kp 2-D": (lambda: control.PDGravity(ARM, Kp=np.ones((2, 2))), ValueError, "Kp"),
    "Kp 0-d text": (lambda: control.PDGravity(ARM, Kp=np.array("x")), ValueError, "Kp"),
    "Ts text": (lambda: control.PDGravity(ARM, Ts="fast"), ValueError, "Ts"),
    "max_hold_cycles float": (lambda: control.PID(ARM, max_hold_cycles=2.5), ValueError, "max_hold_cycles"),
    "derivative_kick text": (lambda: control.PID(ARM, derivative_kick="yes"), ValueError, "derivative_kick"),
    "alpha_max text": (lambda: control.FuzzyPDGravity(ARM, alpha_max="x"), ValueError, "alpha_max"),
    "fuzzy_system int": (lambda: control.FuzzyPDGravity(ARM, fuzzy_system=1), TypeError, "fuzzy_system"),
    "update q short": (lambda: ctrl().update([0], [0, 0], [0, 0]), ValueError, "q has shape (1,)"),
    "update q long": (lambda: ctrl().update([0, 0, 0], [0, 0], [0, 0]), ValueError, "q has shape (3,)"),
    "update q 2-D": (lambda: ctrl().update(np.zeros((2, 2)), [0, 0], [0, 0]), ValueError, "q has shape"),
    "update q scalar": (lambda: ctrl().update(0.0, [0, 0], [0, 0]), ValueError, "q has shape ()"),
    "update q None": (lambda: ctrl().update(None, [0, 0], [0, 0]), TypeError, "q must be"),
    "update q text": (lambda: ctrl().update("ab", [0, 0], [0, 0]), TypeError, "q must be"),
    "update q texts": (lambda: ctrl().update(["a", "b"], [0, 0], [0, 0]), TypeError, "q must be"),
    "update qd short": (lambda: ctrl().update([0, 0], [0], [0, 0]), ValueError, "qd has shape"),
    "update q_d short": (lambda: ctrl().update([0, 0], [0, 0], [0]), ValueError, "q_d has shape"),
    "update qd_d short": (lambda: ctrl().update([0, 0], [0, 0], [0, 0], [1]), ValueError, "qd_d has shape"),
    "update qdd_d text": (lambda: ctrl().update([0, 0], [0, 0], [0, 0], qdd_d="x"), TypeError, "qdd_d"),
    "reset q short": (lambda: ctrl().reset([0]), ValueError, "q has shape"),
    "reset qd short": (lambda: ctrl().reset([0, 0], [0]), ValueError, "qd has shape"),
    "reset qd without q": (lambda: ctrl().reset(qd=[0, 0]), ValueError, "qd"),
    "boundary Kf text": (lambda: control.boundary_derivative_coefficients("x", 1, 1e-3), TypeError, "Kf"),
    "boundary method int": (
        lambda: control.boundary_derivative_coefficients(1, 1, 1e-3, 3),
        TypeError,
        "method",
    ),
    "boundary e 2-D": (
        lambda: control.boundary_derivative_response(np.ones((2, 2)), 1, 1, 1e-3),
        ValueError,
        "e",
    ),
    # simulation
    "seed negative": (lambda: run(seed=-1), ValueError, "seed"),
    "seed float": (lambda: run(seed=1.5), TypeError, "seed"),
    "seed text": (lambda: run(seed="a"), TypeError, "seed"),
    "duration text": (lambda: sim.simulate(ARM, ctrl(), sim.step([0.1, 0.1]), "1s"), ValueError, "duration"),
    "disturbance_sigma dict": (lambda: run(disturbance_sigma={"a": 1}), ValueError, "disturbance_sigma"),
    "disturbance_sigma 3": (lambda: run(disturbance_sigma=[1, 2, 3]), ValueError, "disturbance_sigma"),
    "injection int": (lambda: run(injection=1), ValueError, "injection"),
    "q0 short": (lambda: run(q0=[0]), ValueError, "q0"),
    "plant None": (lambda: sim.simulate(None, ctrl(), sim.step([0.1, 0.1]), 0.01), TypeError, "plant"),
    "controller None": (lambda: sim.simulate(ARM, None, sim.step([0.1, 0.1]), 0.01), TypeError, "controller"),
    "reference list": (lambda: sim.simulate(ARM, ctrl(), [0.1, 0.1], 0.01), TypeError, "reference"),
    "reference 6 joints": (
        lambda: sim.simulate(ARM, ctrl(), sim.step([0.1] * 6), 0.01),
        TypeError,
        "reference",
    ),
    "unknown option": (lambda: run(sed=1), TypeError, "sed"),
    "batch not a Job": (lambda: sim.simulate_batch([1]), TypeError, "jobs[0]"),
    "batch threads": (
        lambda: sim.simulate_batch([sim.Job(ARM, ctrl(), sim.step([0.1, 0.1]))], -1),
        ValueError,
        "threads",
    ),
    "step text": (lambda: sim.step("ab"), TypeError, "q_target"),
    "step 13 joints": (lambda: sim.step([0.1] * 13), ValueError, "q_target"),
    "step scalar": (lambda: sim.step(0.1), ValueError, "q_target"),
    "quintic duration text": (lambda: sim.quintic([0, 0], [1, 1], "x"), TypeError, "duration"),
    "sinusoid frequency text": (lambda: sim.sinusoid([0, 0], [1, 1], "x"), TypeError, "frequency"),
    "disturbance target short": (lambda: sim.paper_disturbance(ARM, [0.1], "torque"), ValueError, "q_target"),
    "disturbance injection int": (lambda: sim.paper_disturbance(ARM, [0.1, 0.1], 1), TypeError, "injection"),
    "disturbance plant None": (lambda: sim.paper_disturbance(None, [0.1, 0.1]), TypeError, "plant"),
    "noise seed negative": (
        lambda: sim.band_limited_noise([0, 1e-3], 1e-3, sigma=[1.0], seed=-1),
        ValueError,
        "seed",
    ),
    "noise seed text": (
        lambda: sim.band_limited_noise([0, 1e-3], 1e-3, sigma=[1.0], seed="a"),
        TypeError,
        "seed",
    ),
    "noise sample_time text": (
        lambda: sim.band_limited_noise([0, 1e-3], "x", sigma=[1.0]),
        TypeError,
        "sample_time",
    ),
    "noise sigma text": (lambda: sim.band_limited_noise([0, 1e-3], 1e-3, sigma="x"), TypeError, "sigma"),
    # models
    "friction a dict": (lambda: ARM.with_friction({"viscous": 0.1}), TypeError, "friction"),
    "friction numbers": (lambda: ARM.with_friction([0.1, 0.2]), TypeError, "friction[0]"),
    "friction short": (lambda: ARM.with_friction([{"viscous": 0.1}]), ValueError, "friction"),
    "friction unknown key": (
        lambda: ARM.with_friction([{"viscous": 0.1, "drag": 1}] * 2),
        ValueError,
        "drag",
    ),
    "friction value text": (
        lambda: ARM.with_friction([{"viscous": "x"}] * 2),
        TypeError,
        "friction[0]['viscous']",
    ),
    "JointFriction text": (lambda: models.JointFriction(viscous="x"), TypeError, "viscous"),
    "DHParameters text": (lambda: models.DHParameters("x", 0, 0, 0), TypeError, "theta_offset"),
    "DHParameters type text": (lambda: models.DHParameters(0, 0, 0, 0, "revolute"), TypeError, "type"),
    "LinkInertia mass text": (lambda: models.LinkInertia("x", [0, 0, 0], np.eye(3)), TypeError, "mass"),
    "with_tip_payload text": (lambda: ARM.with_tip_payload("x"), TypeError, "mass"),
    "with_scaled_inertia None": (lambda: ARM.with_scaled_inertia(None), TypeError, "mass_scale"),
    "rk4_step dt text": (lambda: ARM.rk4_step([0, 0], [0, 0], [0, 0], "x"), TypeError, "dt"),
    "mass_matrix short": (lambda: ARM.mass_matrix([0]), ValueError, "q"),
    "two_link m1 text": (lambda: two_link(m1="x"), TypeError, "m1"),
    "two_link m1 None": (lambda: two_link(m1=None), TypeError, "m1"),
    "two_link limits text": (lambda: two_link(torque_limits="ab"), TypeError, "torque_limits"),
    "two_link friction dict": (lambda: two_link(friction={"viscous": 0.1}), TypeError, "friction"),
    "TwoLinkParameters text": (
        lambda: models.TwoLinkParameters(1, 1, 1, 1, 0.5, 0.5, "x", 0.1),
        TypeError,
        "I1",
    ),
    "chain friction dict": (lambda: chain(friction={"viscous": 0.1}), TypeError, "friction"),
    "chain friction numbers": (lambda: chain(friction=[0.1, 0.1]), TypeError, "friction[0]"),
    "chain dh_rows None": (lambda: chain(dh_rows=None), TypeError, "dh_rows"),
    "chain mass text": (lambda: chain(links=[{**LINK, "mass": "x"}] * 2), TypeError, "links[0]['mass']"),
    "chain dh value text": (lambda: chain(dh_rows=[(0, "x", 1, 0)] * 2), TypeError, "dh_rows[0][1]"),
    "chain gravity short": (lambda: chain(gravity=[0, 0]), ValueError, "gravity"),
    "sample_reference keyword": (
        lambda: sim.sample_reference("step", [0, 1], q0=[0, 0], qf=[1, 1]),
        TypeError,
        "unknown keyword(s) ['qf']; missing keyword(s) ['q_f']",
    ),
    "sample_reference missing": (
        lambda: sim.sample_reference("sinusoid", [0, 1], offset=[0, 0], amplitude=[1, 1]),
        TypeError,
        "missing keyword(s) ['frequency']",
    ),
    "sample_reference text": (
        lambda: sim.sample_reference("quintic", [0, 1], q0=[0, 0], q_f=[1, "a"], duration=1),
        TypeError,
        "q_f",
    ),
    "options_class 2.5": (lambda: sim.options_class(2.5), ValueError, "2.5"),
}


@pytest.mark.parametrize("call, error, name", BAD.values(), ids=BAD.keys())
def test_a_bad_argument_is_an_error_naming_it(call, error, name):
    with pytest.raises(error) as err:
        call()
    message = str(err.value)
    assert name in message, message
    assert not any(raw in message for raw in RAW), message


# Numbers where the API takes a number: numpy scalars and 0-d arrays work as Python numbers do.
NUMPY_NUMBERS = {"float64": np.float64, "int64": np.int64, "0-d": np.array}


@pytest.mark.parametrize("number", NUMPY_NUMBERS.values(), ids=NUMPY_NUMBERS.keys())
def test_numpy_numbers_are_numbers(number):
    assert control.PDGravity(ARM, Kp=number(3)).params["Kp"] == [3.0, 3.0]
    assert control.PID(ARM, max_hold_cycles=np.int64(4)).params["max_hold_cycles"] == 4
    assert control.FuzzyPDGravity(ARM, alpha_max=number(3)).params["alpha_max"] == 3.0
    assert ARM.with_tip_payload(number(1)).mass_matrix([0, 0])[0, 0] > ARM.mass_matrix([0, 0])[0, 0]
    assert models.JointFriction(viscous=number(2)).viscous == 2.0
    assert two_link(m1=number(2)).two_link_parameters.m1 == 2.0
    res = sim.simulate(
        ARM, ctrl(), sim.step([0.1, 0.1]), number(1) / 100, seed=np.int64(2), substeps=np.int64(3)
    )
    assert len(res.t) == 10
    noise = sim.band_limited_noise(
        [0, 1e-3], number(1) / 1000, sigma=[1.0], seed=np.int64(1), stream=np.array(2)
    )
    assert noise.shape == (2, 1)


def test_sample_reference_takes_one_number_for_every_joint_as_sinusoid_does():
    t = np.linspace(0.0, 1.0, 11)
    one = sim.sample_reference("sinusoid", t, offset=[0.1, 0.2], amplitude=0.5, frequency=1.0, phase=0.3)
    each = sim.sample_reference(
        "sinusoid", t, offset=[0.1, 0.2], amplitude=[0.5, 0.5], frequency=[1.0, 1.0], phase=[0.3, 0.3]
    )
    for a, b in zip(one, each):
        np.testing.assert_array_equal(a, b)
    np.testing.assert_allclose(one[0][:, 1], 0.2 + 0.5 * np.sin(2 * np.pi * t + 0.3), atol=1e-12)


def test_friction_as_dicts_is_the_same_as_joint_friction():
    # A list of dicts is accepted as models.serial_chain always took it.
    as_dicts = ARM.with_friction([{"viscous": 0.2}, {"viscous": 0.05, "coulomb": 0.1}])
    as_objects = ARM.with_friction([models.JointFriction(viscous=0.2), models.JointFriction(0.05, 0.1)])
    assert [(f.viscous, f.coulomb, f.velocity_scale) for f in as_dicts.joint_friction] == [
        (f.viscous, f.coulomb, f.velocity_scale) for f in as_objects.joint_friction
    ]


def test_update_takes_any_array_like_and_nan_is_a_fault_not_an_error():
    c = ctrl()
    tau = c.update(np.array([0, 0]), (0.0, 0.0), np.zeros(2, np.float32), qd_d=[0, 0])
    assert tau.shape == (2,)
    c.update([np.nan, 0], [0, 0], [0.1, 0.1])  # the safety stage's case, not an argument error
    assert c.status["fault"]
