"""The simulator from Python: batch == serial bit for bit, disturbance definition, scenarios."""

from __future__ import annotations

import numpy as np
import pytest
from fuzzyarm import control, models, sim

Q_D = np.array([np.pi / 10, np.pi / 30])


def _jobs(n=8):
    model, plant = sim.scenario("uncertain")
    jobs = []
    for i in range(n):
        name = list(control.CONTROLLERS)[i % len(control.CONTROLLERS)]
        inj = ("none", "torque", "reference")[i % 3]
        sigma = 0.0 if inj == "none" else sim.paper_disturbance(plant, Q_D, inj)
        jobs.append(
            sim.Job(
                plant,
                control.make(name, model),
                sim.step(Q_D),
                1.0,
                injection=inj,
                disturbance_sigma=sigma,
                seed=i,
                measurement_sigma_q=1e-4,
            )
        )
    return jobs


def test_batch_on_two_threads_equals_serial_bit_for_bit():
    jobs = _jobs()
    parallel = sim.simulate_batch(jobs, threads=2)
    serial = [
        sim.simulate(
            j.plant,
            j.controller,
            j.reference,
            j.duration,
            injection=j.injection,
            disturbance_sigma=j.disturbance_sigma,
            seed=j.seed,
            measurement_sigma_q=j.measurement_sigma_q,
        )
        for j in jobs
    ]
    for a, b in zip(parallel, serial):
        for name in ("q", "qd", "torque", "disturbance"):
            np.testing.assert_array_equal(np.asarray(getattr(a, name)), np.asarray(getattr(b, name)))
        np.testing.assert_array_equal(a.itae, b.itae)


def test_seeded_runs_repeat_and_differ_across_seeds():
    model, plant = sim.scenario("certain")
    c = control.PDGravity(model)
    sigma = sim.paper_disturbance(plant, Q_D, "torque")
    a = sim.simulate(plant, c, sim.step(Q_D), 0.5, injection="torque", disturbance_sigma=sigma, seed=3)
    b = sim.simulate(plant, c, sim.step(Q_D), 0.5, injection="torque", disturbance_sigma=sigma, seed=3)
    d = sim.simulate(plant, c, sim.step(Q_D), 0.5, injection="torque", disturbance_sigma=sigma, seed=4)
    np.testing.assert_array_equal(np.asarray(a.q), np.asarray(b.q))
    assert not np.array_equal(np.asarray(a.q), np.asarray(d.q))


def test_paper_disturbance_is_forty_percent_of_the_input_signal():
    _, plant = sim.scenario("certain")
    np.testing.assert_allclose(
        sim.paper_disturbance(plant, Q_D, "torque"), 0.4 * np.abs(plant.gravity(Q_D)), rtol=1e-15
    )
    np.testing.assert_allclose(sim.paper_disturbance(plant, Q_D, "reference"), 0.4 * np.abs(Q_D), rtol=1e-15)
    # The torque disturbance a run applies has that standard deviation (Tn = Ts = 1 ms).
    r = sim.simulate(
        plant,
        control.PDGravity(plant),
        sim.step(Q_D),
        20.0,
        injection="torque",
        disturbance_sigma=sim.paper_disturbance(plant, Q_D, "torque"),
        seed=11,
    )
    d = np.asarray(r.disturbance)
    n = d.shape[0]
    sd = d.std(axis=0)
    expected = 0.4 * np.abs(plant.gravity(Q_D))
    # Standard error of a standard deviation: sigma / sqrt(2 n); allow 4 of them.
    assert np.all(np.abs(sd - expected) < 4 * expected / np.sqrt(2 * n))


def test_reference_disturbance_reaches_the_controller_not_the_plant_input():
    _, plant = sim.scenario("certain")
    c = control.PDGravity(plant)
    sigma = sim.paper_disturbance(plant, Q_D, "reference")
    r = sim.simulate(plant, c, sim.step(Q_D), 0.2, injection="reference", disturbance_sigma=sigma, seed=1)
    clean = sim.simulate(plant, c, sim.step(Q_D), 0.2)
    # The nominal reference recorded is the clean step; the torques differ by Kp * noise.
    np.testing.assert_array_equal(np.asarray(r.q_ref), np.asarray(clean.q_ref))
    tau_diff = np.asarray(r.torque)[0] - np.asarray(clean.torque)[0]
    np.testing.assert_allclose(tau_diff, np.array([30.0, 30.0]) * np.asarray(r.disturbance)[0], rtol=1e-12)


def test_uncertain_scenario_is_heavier_and_more_damped():
    model, plant = sim.scenario("uncertain")
    q = np.array([0.4, 0.9])
    assert plant.mass_matrix(q)[1, 1] > model.mass_matrix(q)[1, 1]
    np.testing.assert_allclose(
        plant.gravity(q)[1] - model.gravity(q)[1], 2.0 * 9.81 * 0.26 * np.sin(q.sum()), rtol=1e-12
    )
    qd = np.array([1.0, -2.0])
    np.testing.assert_allclose(plant.friction(qd), 1.2 * model.friction(qd), rtol=1e-12)
    assert np.all(model.friction(qd) != 0)


def test_quintic_and_sinusoid_references_track_with_computed_torque():
    arm = models.pelican()
    c = control.ComputedTorque(arm)
    for ref in (sim.quintic([0, 0], Q_D, 1.0), sim.sinusoid([0.2, 0.1], [0.1, 0.05], [0.5, 1.0])):
        r = sim.simulate(arm, c, ref, 3.0)
        assert np.max(np.abs(np.asarray(r.q) - np.asarray(r.q_ref))[1000:]) < 2e-3


def test_csv_writer(tmp_path):
    arm = models.pelican()
    r = sim.simulate(arm, control.PDGravity(arm), sim.step(Q_D), 0.05)
    path = sim.write_csv(r, tmp_path / "run.csv")
    data = np.genfromtxt(path, delimiter=",", names=True)
    assert data.shape == (50,)
    np.testing.assert_allclose(data["q1"], np.asarray(r.q)[:, 0], rtol=1e-9)
    np.testing.assert_allclose(data["torque2"], np.asarray(r.torque)[:, 1], rtol=1e-9)


def test_bad_options_are_named():
    arm = models.pelican()
    c = control.PDGravity(arm)
    with pytest.raises(ValueError, match="substeps"):
        sim.simulate(arm, c, sim.step(Q_D), 1.0, substeps=0)
    with pytest.raises(ValueError, match="injection"):
        sim.simulate(arm, c, sim.step(Q_D), 1.0, injection="input")
    with pytest.raises(ValueError, match="disturbance_sigma needs 2 values"):
        sim.simulate(arm, c, sim.step(Q_D), 1.0, injection="torque", disturbance_sigma=[1, 2, 3])
    with pytest.raises(ValueError, match="scenario"):
        sim.scenario("nominal")
