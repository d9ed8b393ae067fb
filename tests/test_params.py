"""One path for parameters (issue 16): the bound Params and SimulationOptions classes, the
enumeration names from C++, and the controller spec. Fast (no simulation longer than 10 ms)."""

import copy
import json
import pickle
from importlib import resources

import numpy as np
import pytest
from fuzzyarm import _core, control, models, sim
from fuzzyarm.experiments import steps as experiment
from fuzzyarm.spec import ControllerSpec

BASES = ("PID", "PDGravity", "ComputedTorque", "ModifiedPDGravity", "FuzzyPDGravity")
ARMS = {2: models.pelican(), 6: models.puma560()}


def _cases():
    return [(base, n) for base in BASES for n in (2, 6)]


def _name(base):
    return getattr(_core.control, f"{base}2").name


@pytest.mark.parametrize("base,n", _cases())
def test_defaults_equal_a_fresh_controllers_params(base, n):
    arm = ARMS[n]
    cls = getattr(_core.control, f"{base}{n}")
    fresh = control.make(cls.name, arm)
    assert cls.Params.for_arm(arm).to_dict() == fresh.params
    assert control.default_params(cls.name, arm) == fresh.params
    assert fresh.parameters == cls.Params.for_arm(arm)
    assert tuple(fresh.params) == cls.Params.fields
    assert set(cls.Params.docs) == set(cls.Params.fields) and all(cls.Params.docs.values())


@pytest.mark.parametrize("base,n", _cases())
def test_dict_params_dict_round_trip(base, n):
    arm = ARMS[n]
    cls = getattr(_core.control, f"{base}{n}")
    d = cls.Params.for_arm(arm).to_dict()
    # Change every numeric field so the round trip cannot pass on defaults alone.
    for key, value in d.items():
        if isinstance(value, list):
            d[key] = [v * 0.5 + 0.25 * (i + 1) for i, v in enumerate(value)]
        elif isinstance(value, float):
            d[key] = value * 0.5 + 0.125
    p = cls.Params.from_dict(d)
    assert p.to_dict() == d
    assert cls.Params(**d) == p
    assert json.loads(json.dumps(p.to_dict())) == d
    assert pickle.loads(pickle.dumps(p)) == p
    q = copy.deepcopy(p)
    q.Kp = 1.5
    assert q.Kp == [1.5] * n and p.Kp == d["Kp"] and q != p
    assert repr(p).startswith(f"{base}{n}.Params(Kp=[")


@pytest.mark.parametrize("base,n", _cases())
def test_a_params_object_builds_the_same_controller_as_the_dict(base, n):
    arm = ARMS[n]
    cls = getattr(_core.control, f"{base}{n}")
    params = cls.Params.for_arm(arm, Kp=[2.0 + j for j in range(n)])
    a = cls(arm, params)
    b = control.make(cls.name, arm, **params.to_dict())
    assert a.params == b.params == params.to_dict()
    x = np.linspace(0.05, 0.3, n)
    np.testing.assert_array_equal(a.update(x, 0 * x, 2 * x), b.update(x, 0 * x, 2 * x))
    other = getattr(_core.control, f"{'PID' if base != 'PID' else 'PDGravity'}{n}").Params()
    with pytest.raises(TypeError, match=f"{base}{n}.Params or a dict"):
        cls(arm, other)


def test_fuzzy_defaults_depend_on_the_arm_and_are_documented():
    arm = ARMS[2]
    P = _core.control.FuzzyPDGravity2.Params
    assert P().theta == [1.0, 1.0]  # C++ Params{}
    np.testing.assert_allclose(P.for_arm(arm).theta, 0.05 * np.asarray(arm.torque_limits))
    assert "for_arm" in P.__doc__ and "theta" in P.__doc__


@pytest.mark.parametrize(
    "change,match",
    [
        ({"Kd": 3}, "unknown parameter 'Kd'; known: Kp, Kv"),
        ({"Kp": "abc"}, "parameter 'Kp' must be a number or a sequence of 2 numbers"),
        ({"Kp": [1, 2, 3]}, r"parameter 'Kp' needs 2 values \(one per joint\), got 3"),
        (
            {"tuning_mode": "paper"},
            "parameter 'tuning_mode' must be one of bounded, literal, off, got 'paper'",
        ),
        ({"alpha_max": "big"}, "parameter 'alpha_max' has the wrong type"),
        # strict booleans: 1 or 0.5 is not read as a truth value
        ({"derivative_kick": 1}, "parameter 'derivative_kick' must be True or False, got 1"),
        ({"derivative_kick": 0.5}, "parameter 'derivative_kick' must be True or False, got 0.5"),
    ],
)
def test_bad_fields_are_named(change, match):
    P = _core.control.FuzzyPDGravity2.Params
    with pytest.raises(ValueError, match=match):
        P(**change)
    with pytest.raises(ValueError, match=match):
        P.from_dict(change)
    ((key, value),) = change.items()
    if key in P.fields:  # the property setter refuses as the constructor does
        p = P()
        with pytest.raises(ValueError, match=match):
            setattr(p, key, value)
        assert p == P()


def test_validate_names_the_bad_value_as_the_constructor_does():
    arm = ARMS[2]
    P = _core.control.PDGravity2.Params
    bad = P.for_arm(arm, Kp=[30, -1])
    with pytest.raises(ValueError, match=r"Kp\[1\]"):
        bad.validate(arm)
    with pytest.raises(ValueError, match=r"Kp\[1\]"):
        _core.control.PDGravity2(arm, bad)
    P.for_arm(arm).validate(arm)


def test_enum_names_come_from_cpp_and_are_the_accepted_ones():
    F = _core.control.FuzzyPDGravity2.Params
    assert F.choices == {
        "rule_base": control.RULE_BASES,
        "inertia": control.INERTIA_ESTIMATES,
        "derivative_method": control.DISCRETIZATIONS,
        "tuning_mode": control.TUNING_MODES,
    }
    assert control.RULE_BASES == ("7", "49") and control.TUNING_MODES == ("bounded", "literal", "off")
    assert _core.control.PID6.Params.choices == {"derivative_method": control.DISCRETIZATIONS}
    for field, names in F.choices.items():
        for name in names:
            assert getattr(F(**{field: name}), field) == name
        with pytest.raises(ValueError, match=f"'{field}' must be one of {', '.join(names)}"):
            F(**{field: "nope"})
    for method in control.DISCRETIZATIONS:
        assert len(control.boundary_derivative_coefficients(1.0, 1.0, 1e-3, method)) == 2
    with pytest.raises(ValueError, match="method must be one of tustin, backward_euler, zoh"):
        control.boundary_derivative_coefficients(1.0, 1.0, 1e-3, "euler")
    assert sim.INJECTIONS == ("none", "torque", "reference")
    arm = ARMS[2]
    for injection in sim.INJECTIONS:
        assert sim.options_class(2)(injection=injection).injection == injection
        assert sim.paper_disturbance(arm, (0.3, 0.1), injection).shape == (2,)
    with pytest.raises(ValueError, match="injection must be one of none, torque, reference, got 'input'"):
        sim.paper_disturbance(arm, (0.3, 0.1), "input")


@pytest.mark.parametrize("n", [2, 6])
def test_job_options_are_the_cpp_simulation_options(n):
    O = sim.options_class(n)
    defaults = O().to_dict()
    job = sim.Job(ARMS[n], None, None)
    assert tuple(defaults) == O.fields
    for key, value in defaults.items():  # Job's keyword defaults are the C++ defaults
        np.testing.assert_array_equal(np.broadcast_to(getattr(job, key), np.shape(value)), value)
    assert job.options == O()
    job = sim.Job(
        ARMS[n],
        None,
        None,
        0.5,
        injection="torque",
        disturbance_sigma=0.25,
        seed=np.uint32(7),
        record=0,
        substeps=3,
    )
    o = job.options
    assert (o.duration, o.injection, o.disturbance_sigma, o.seed, o.record, o.substeps) == (
        0.5,
        "torque",
        [0.25] * n,
        7,
        False,
        3,
    )
    assert O.from_dict(o.to_dict()) == o
    with pytest.raises(ValueError, match="unknown simulation option 'dt'; known: duration, Ts, substeps"):
        O(dt=1e-3)
    with pytest.raises(ValueError, match="measurement_sigma_q needs"):
        sim.Job(ARMS[n], None, None, measurement_sigma_q=[0.1] * (n + 1)).options


def test_simulate_takes_the_options_object_or_a_dict_alike():
    arm = ARMS[2]
    c = control.PDGravity(arm)
    ref = sim.step((0.3, 0.1))
    opts = sim.options_class(2)(duration=0.01, injection="torque", disturbance_sigma=0.5, seed=3)
    a = _core.simulator.simulate2(arm, c, ref, opts, None, None)
    b = _core.simulator.simulate2(arm, c, ref, opts.to_dict(), None, None)
    r = sim.simulate(arm, c, ref, 0.01, injection="torque", disturbance_sigma=0.5, seed=3)
    np.testing.assert_array_equal(a.q, b.q)
    np.testing.assert_array_equal(a.q, r.q)
    assert np.any(np.asarray(a.disturbance) != 0)
    with pytest.raises(TypeError, match="options must be a SimulationOptions2 or a dict"):
        _core.simulator.simulate2(arm, c, ref, [("duration", 1.0)], None, None)


def test_simulate_batch_has_no_unused_arguments():
    import inspect

    assert list(inspect.signature(sim.simulate_batch).parameters) == ["jobs", "threads"]


def _shipped_gains():
    folder = resources.files("fuzzyarm").joinpath("data", "gains")
    return sorted((f for f in folder.iterdir() if f.name.endswith(".json")), key=lambda f: f.name)


def test_every_shipped_gains_file_round_trips_through_a_spec_byte_for_byte():
    files = _shipped_gains()
    assert len(files) >= 26
    arm = sim.scenario("certain")[0]
    for f in files:
        text = f.read_text()
        spec = ControllerSpec.from_dict(json.loads(text))
        assert spec.label is None and "label" not in spec.to_dict()
        assert json.dumps(spec.to_dict(), indent=2) + "\n" == text, f.name
        built = spec.build(arm)
        assert ControllerSpec.of(built).params == spec.parameters(arm).to_dict() == built.params
        for key, value in spec.params.items():
            assert built.params[key] == (
                value
                if isinstance(value, (list, str)) or not isinstance(built.params[key], list)
                else [float(value)] * arm.dof
            ), (f.name, key)


def test_spec_of_a_controller_and_labels_are_not_parameters():
    arm = ARMS[2]
    for name in control.CONTROLLERS:
        c = control.make(name, arm)
        spec = ControllerSpec.of(c, label="mine")
        assert spec.controller == name and spec.label == "mine" and "label" not in spec.params
        assert control.to_spec(c) == {"controller": name, "params": c.params}
    untuned = experiment.controller_spec(experiment.UNTUNED, {})
    assert untuned.label == experiment.UNTUNED and untuned.params == {"rule_base": "7"}
    assert untuned.build(arm).params == control.FuzzyPDGravity(arm).params  # the documented defaults
    with pytest.raises(TypeError, match="not a fuzzyarm controller"):
        ControllerSpec.of(object())
