"""MuJoCo as an oracle: its own model (CRBA, RNE, RK4) of the MJCF that fuzzyarm.sim.mujoco writes
against our closed form and DH chain, and the closed loop against fuzzyarm.sim.simulate."""

from __future__ import annotations

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco")

import fuzzyarm.control as fc  # noqa: E402
import fuzzyarm.metrics as fmet  # noqa: E402
import fuzzyarm.models as fm  # noqa: E402
import fuzzyarm.sim as fs  # noqa: E402
from fuzzyarm.sim import mujoco as fmj  # noqa: E402

pytestmark = pytest.mark.slow  # docs/DESIGN.md: what the quick loop leaves out

Q_D = (np.pi / 10, np.pi / 30)
STATES = 200


def random_two_link(seed: int):
    rng = np.random.default_rng(seed)
    l1, l2 = rng.uniform(0.2, 0.6, 2)
    return fm.two_link(
        m1=rng.uniform(0.5, 8.0),
        m2=rng.uniform(0.5, 4.0),
        l1=l1,
        l2=l2,
        lc1=rng.uniform(0.1, 0.9) * l1,
        lc2=rng.uniform(0.1, 0.9) * l2,
        I1=rng.uniform(0.005, 0.2),
        I2=rng.uniform(0.002, 0.05),
        g=rng.uniform(9.0, 10.0),
        torque_limits=(150.0, 15.0),
    )


def physical_inertia(rng):
    """(mass, com, inertia about the com) of a random cloud of point masses: always physical."""
    pts = rng.normal(size=(6, 3)) * 0.1
    w = rng.uniform(0.1, 1.0, 6)
    r = pts - (w[:, None] * pts).sum(0) / w.sum()
    inertia = sum(wi * (ri @ ri * np.eye(3) - np.outer(ri, ri)) for wi, ri in zip(w, r))
    return {"mass": float(w.sum()), "com": rng.normal(size=3) * 0.1, "inertia": inertia}


def spatial_chain(seed: int, second: str = "revolute"):
    """A non-planar 2-joint DH chain (alpha, d, theta offsets all non-zero), gravity off-axis."""
    rng = np.random.default_rng(seed)
    rows = [
        dict(theta_offset=0.3, d=0.1, a=0.25, alpha=1.1),
        dict(theta_offset=-0.4, d=0.05, a=0.2, alpha=-0.7, type=second),
    ]
    return fm.serial_chain(
        rows, [physical_inertia(rng), physical_inertia(rng)], [0.5, -9.0, -3.0], [50.0, 50.0]
    )


ARMS = {
    "pelican": fm.pelican,
    "two_link_random": lambda: random_two_link(7),
    "pelican_chain": fm.pelican_chain,
    "pelican_payload": lambda: fm.pelican().with_tip_payload(2.0),
    "spatial_chain": lambda: spatial_chain(11),
    "spatial_prismatic": lambda: spatial_chain(12, "prismatic"),
    "ur5_urdf": fm.ur5,  # joint chains (from_urdf): bodies from joint_placements
    "panda_urdf": lambda: fm.panda().with_friction([{}] * 7),
}


def random_states(arm, seed: int):
    rng = np.random.default_rng(seed)
    for _ in range(STATES):
        yield rng.uniform(-np.pi, np.pi, arm.dof), rng.uniform(-4.0, 4.0, arm.dof)


@pytest.mark.parametrize("name", list(ARMS))
def test_mass_matrix_bias_and_tip_match_mujoco(name):
    arm = ARMS[name]()
    model = fmj.build_model(arm)
    data = mujoco.MjData(model)
    M = np.zeros((arm.dof, arm.dof))
    tip = model.site("tip").id
    worst_m = worst_b = worst_x = 0.0
    for q, qd in random_states(arm, 3):
        data.qpos[:], data.qvel[:] = q, qd
        mujoco.mj_forward(model, data)
        mujoco.mj_fullM(model, data, M)
        worst_m = max(worst_m, np.max(np.abs(M - arm.mass_matrix(q))))
        # qfrc_bias = C(q, qd) qd + G(q): our N(q, qd) minus friction (zero here).
        worst_b = max(
            worst_b, np.max(np.abs(data.qfrc_bias - (arm.nonlinear_effects(q, qd) - arm.friction(qd))))
        )
        pose = arm.end_effector_pose(q)
        worst_x = max(
            worst_x,
            np.max(np.abs(data.site_xpos[tip] - pose[:3, 3])),
            np.max(np.abs(data.site_xmat[tip].reshape(3, 3) - pose[:3, :3])),
        )
    assert worst_m < 1e-6, f"{name}: max |M_mujoco - M| = {worst_m}"
    assert worst_b < 1e-6, f"{name}: max |qfrc_bias - (C qd + G)| = {worst_b}"
    assert worst_x < 1e-9, f"{name}: max tip pose difference = {worst_x}"


def test_viscous_friction_is_joint_damping():
    arm = fm.pelican().with_friction([fm.JointFriction(viscous=0.2), fm.JointFriction(viscous=0.05)])
    model = fmj.build_model(arm)
    np.testing.assert_array_equal(model.dof_damping, [0.2, 0.05])
    np.testing.assert_array_equal(model.dof_armature, [0.0, 0.0])
    data = mujoco.MjData(model)
    for q, qd in random_states(arm, 4):
        data.qpos[:], data.qvel[:] = q, qd
        mujoco.mj_forward(model, data)
        # MuJoCo's passive force is applied: N = bias - passive.
        np.testing.assert_allclose(
            data.qfrc_bias - data.qfrc_passive, arm.nonlinear_effects(q, qd), rtol=0, atol=1e-9
        )


def test_model_options_and_inertial_parameters():
    p = fm.pelican().two_link_parameters
    model = fmj.build_model(fm.pelican(), timestep=1e-4)
    assert model.opt.integrator == mujoco.mjtIntegrator.mjINT_RK4
    assert model.opt.timestep == 1e-4
    np.testing.assert_array_equal(model.opt.gravity, [p.g, 0.0, 0.0])
    np.testing.assert_array_equal(model.body_mass[1:], [p.m1, p.m2])  # geoms add no mass
    np.testing.assert_allclose(model.body_ipos[1:, 0], [p.lc1, p.lc2], rtol=0, atol=1e-15)
    assert model.nu == 2 and not model.actuator_ctrllimited.any()
    assert fmj.mujoco is mujoco  # the module's `import mujoco` is the MuJoCo package, not itself


def _rms(a, b) -> float:
    return float(np.sqrt(np.mean((np.asarray(a) - np.asarray(b)) ** 2)))


@pytest.mark.parametrize("viscous", [(0.0, 0.0), fs.NOMINAL_VISCOUS_FRICTION])
def test_pd_gravity_step_matches_our_simulator(viscous):
    arm = fm.pelican().with_friction([fm.JointFriction(viscous=b) for b in viscous])
    controller = fc.PDGravity(arm)
    reference = fs.step(Q_D)
    ours = fs.simulate(arm, controller, reference, 2.5)
    theirs = fmj.simulate_mujoco(arm, controller, reference, 2.5)
    assert theirs.q.shape == np.asarray(ours.q).shape == (2500, 2)
    np.testing.assert_array_equal(theirs.t, ours.t)
    rms = _rms(theirs.q, ours.q)
    print(f"viscous {viscous}: joint RMS difference MuJoCo vs fuzzyarm.sim = {rms:.3e} rad")
    assert rms < 1e-3
    assert rms < 1e-9, f"identical RK4 and ZOH should agree to rounding, got {rms}"
    np.testing.assert_allclose(theirs.torque, ours.torque, rtol=0, atol=1e-9)
    np.testing.assert_array_equal(theirs.q_ref, ours.q_ref)
    # The step really happened: the arm left home and reached the target.
    assert np.all(np.abs(theirs.final_q - Q_D) < 2e-3), theirs.final_q
    np.testing.assert_allclose(theirs.final_error, ours.final_error, rtol=0, atol=1e-9)
    np.testing.assert_allclose(theirs.itae, ours.itae, rtol=1e-9)
    np.testing.assert_allclose(theirs.rms_torque, ours.rms_torque, rtol=1e-9)
    assert theirs.samples == ours.samples and not theirs.diverged


def test_comparison_detects_a_different_plant():
    """The 1e-3 criterion separates plants: a 2 kg payload on MuJoCo's plant exceeds it."""
    model = fm.pelican()
    controller = fc.PDGravity(model)
    reference = fs.step(Q_D)
    ours = fs.simulate(model, controller, reference, 2.5)
    theirs = fmj.simulate_mujoco(model.with_tip_payload(2.0), controller, reference, 2.5)
    assert _rms(theirs.q, ours.q) > 1e-3


def test_itae_is_the_trapezoid_of_metrics():
    arm = fm.pelican()
    res = fmj.run_mujoco(arm, fc.PDGravity(arm), fs.step(Q_D), 1.0)
    metrics = fmet.step_metrics(res.t, res.q, res.q_ref, res.torque)
    np.testing.assert_allclose(res.itae, [j["itae"] for j in metrics["joints"]], rtol=1e-12)
    np.testing.assert_allclose(res.iae, [j["iae"] for j in metrics["joints"]], rtol=1e-12)
    np.testing.assert_allclose(res.peak_torque, [j["peak_torque"] for j in metrics["joints"]], rtol=1e-12)


@pytest.mark.parametrize("injection", ["torque", "reference"])
def test_disturbance_and_measurement_noise_match_our_simulator(injection):
    model, plant = fs.scenario("certain")
    controller = fc.FuzzyPDGravity(model)
    reference = fs.step(Q_D)
    sigma = fs.paper_disturbance(plant, Q_D, injection)
    opts = dict(
        injection=injection,
        disturbance_sigma=sigma,
        measurement_sigma_q=1e-4,
        measurement_sigma_qd=1e-3,
        seed=5,
        q0=(0.01, -0.02),
        qd0=(0.1, 0.0),
    )
    ours = fs.simulate(plant, controller, reference, 1.5, **opts)
    theirs = fmj.simulate_mujoco(plant, controller, reference, 1.5, **opts)
    assert np.max(np.abs(theirs.disturbance)) > 0.1 * np.max(sigma)
    np.testing.assert_array_equal(theirs.disturbance, ours.disturbance)
    rms = _rms(theirs.q, ours.q)
    print(f"{injection} disturbance, fuzzy PD+G: joint RMS difference = {rms:.3e} rad")
    assert rms < 1e-9


def test_caller_controller_is_not_stepped():
    arm = fm.pelican()
    controller = fc.ModifiedPDGravity(arm)
    reference = fs.step(Q_D)
    first = fmj.run_mujoco(arm, controller, reference, 0.2)
    second = fmj.run_mujoco(arm, controller, reference, 0.2)
    np.testing.assert_array_equal(first.torque, second.torque)


def test_divergence_ends_the_run():
    """A state beyond divergence_limit stops the run, at the same sample as our simulator."""
    arm = fm.pelican()
    controller, reference = fc.PDGravity(arm), fs.step((0.5, 0.0))
    ours = fs.simulate(arm, controller, reference, 3.0, divergence_limit=0.3)
    res = fmj.run_mujoco(arm, controller, reference, 3.0, divergence_limit=0.3)
    assert res.diverged and ours.diverged
    assert res.samples == ours.samples < 3000 and res.q.shape == (res.samples, 2)
    final_state = np.concatenate([res.final_q, res.final_qd])
    assert np.max(np.abs(final_state)) > 0.3 >= max(np.max(np.abs(res.q)), np.max(np.abs(res.qd)))
    np.testing.assert_allclose(final_state, np.concatenate([ours.final_q, ours.final_qd]), rtol=0, atol=1e-12)


def test_rejects_coulomb_friction():
    arm = fm.pelican().with_friction([fm.JointFriction(viscous=0.1, coulomb=0.3), fm.JointFriction()])
    with pytest.raises(ValueError, match=r"joint_friction\[0\]\.coulomb is 0\.3"):
        fmj.mjcf(arm)
    with pytest.raises(ValueError, match="coulomb"):
        fmj.run_mujoco(arm, fc.PDGravity(arm), fs.step(Q_D), 0.1)


def test_rejects_non_physical_inertia_of_a_spatial_link():
    # Corke's PUMA 560 link 3: principal moments 0.0125 + 0.066 < 0.086 (triangle inequality).
    with pytest.raises(ValueError, match=r"links\[2\]\.inertia has principal moments"):
        fmj.mjcf(fm.puma560())


def test_rejects_zero_inertia_about_the_joint_axis():
    links = [dict(mass=1.0, com=[-0.15, 0, 0], inertia=np.zeros((3, 3)))] * 2
    point_masses = fm.serial_chain([(0, 0, 0.3, 0), (0, 0, 0.3, 0)], links, [9.81, 0, 0], [10, 10])
    with pytest.raises(ValueError, match=r"links\[0\] has zero moment of inertia"):
        fmj.mjcf(point_masses)
    with pytest.raises(ValueError, match=r"two_link_parameters\.I1 is 0\.0"):
        fmj.mjcf(fm.two_link(1.0, 1.0, 0.3, 0.3, 0.1, 0.1, 0.0, 0.1))


def test_rejects_bad_options():
    arm = fm.pelican()
    c, r = fc.PDGravity(arm), fs.step(Q_D)
    with pytest.raises(ValueError, match="Ts must be positive"):
        fmj.run_mujoco(arm, c, r, 1.0, Ts=0.0)
    with pytest.raises(ValueError, match="substeps must be an integer >= 1, got 0"):
        fmj.run_mujoco(arm, c, r, 1.0, substeps=0)
    with pytest.raises(ValueError, match="injection is 'sensor'"):
        fmj.run_mujoco(arm, c, r, 1.0, injection="sensor")
    with pytest.raises(ValueError, match="q0 needs 2 values"):
        fmj.run_mujoco(arm, c, r, 1.0, q0=[0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="timestep must be positive"):
        fmj.mjcf(arm, timestep=-1e-4)


def test_model_name_is_escaped_in_the_xml():
    """A name with quotes, markup, an ampersand or a line break reads back exactly."""
    import xml.etree.ElementTree as ET

    arm = fm.pelican()
    for name in ('a "b" <c> & d\'e', "x\ny\tz", "</mujoco><!--", "fuzzyarm"):
        xml = fmj.mjcf(arm, name=name)
        assert ET.fromstring(xml).get("model") == name
        model = mujoco.MjModel.from_xml_string(xml)
        assert bytes(model.names).split(b"\0")[0].decode("utf-8") == name
    assert fmj.mjcf(arm).startswith('<mujoco model="fuzzyarm">\n')  # the default is unchanged
    with pytest.raises(ValueError, match=r"name 'a\\x00b' holds '\\x00'"):
        fmj.mjcf(arm, name="a\x00b")
    with pytest.raises(TypeError, match="name must be a str, got int 3"):
        fmj.mjcf(arm, name=3)


def test_one_sample_run_has_the_rms_torque_of_its_sample():
    arm = fm.pelican()
    res = fmj.run_mujoco(arm, fc.PDGravity(arm), fs.step(Q_D), 1e-3)
    assert res.samples == 1
    assert np.all(np.abs(res.torque[0]) > 0)
    np.testing.assert_array_equal(res.rms_torque, np.abs(res.torque[0]))
    # Two samples and more: the trapezoid over the span, as before.
    res = fmj.run_mujoco(arm, fc.PDGravity(arm), fs.step(Q_D), 3e-3)
    tau2 = res.torque**2
    trapz = 0.5 * 1e-3 * (tau2[:-1] + tau2[1:]).sum(axis=0)
    np.testing.assert_allclose(res.rms_torque, np.sqrt(trapz / 2e-3), rtol=1e-15)


def test_fault_is_uint8_as_our_simulators():
    """q0 beyond the controller's position bounds: every sample is rejected, flagged 1."""
    arm = fm.pelican()
    controller, reference = fc.PDGravity(arm), fs.step(Q_D)
    ours = fs.simulate(arm, controller, reference, 3e-3, q0=(500.0, 0.0))
    theirs = fmj.run_mujoco(arm, controller, reference, 3e-3, q0=(500.0, 0.0))
    assert np.asarray(ours.fault).dtype == theirs.fault.dtype == np.uint8
    np.testing.assert_array_equal(theirs.fault, [1, 1, 1])
    np.testing.assert_array_equal(theirs.fault, ours.fault)
    assert theirs.fault_samples == ours.fault_samples == 3
