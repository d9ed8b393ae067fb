"""Reliability under misuse (issue 15): each case of the issue, reproduced on 82813f0, as a
regression test. Crashes and hangs run in a subprocess so a regression fails the test instead
of killing the test session."""

from __future__ import annotations

import json
import math
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest
from fuzzyarm import _core, control, fuzzy, models, sim

PELICAN = models.pelican()
TARGET = (math.pi / 10, math.pi / 30)


def _interrupt(argv: list, after: float, wait_for_line: str | None = None) -> tuple:
    """Starts argv, sends SIGINT ``after`` seconds (after its first line ``wait_for_line``),
    and returns (returncode, stdout, stderr); 30-60 s bound the wait (liveness, not timing).
    The child gets SIGINT's default disposition, as a program started from a terminal does: a
    runner that starts the suite with SIGINT ignored (a shell's background job, nohup-style CI)
    would pass SIG_IGN down, and Python then installs no KeyboardInterrupt handler at all."""
    restore = signal.getsignal(signal.SIGINT) == signal.SIG_IGN
    p = subprocess.Popen(
        argv,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=(lambda: signal.signal(signal.SIGINT, signal.SIG_DFL)) if restore else None,
    )
    try:
        if wait_for_line is not None:
            assert p.stdout.readline().strip() == wait_for_line
        time.sleep(after)
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=60)
    finally:
        if p.poll() is None:
            p.kill()
    return p.returncode, out, err


def _run_python(code: str, timeout: float = 120) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True, timeout=timeout
    )


# --- 1. thread safety of fuzzy.System: builder calls during GIL-released batches -------------


def test_builder_calls_during_evaluate_batch_do_not_crash():
    # On 82813f0: SIGSEGV (3 of 3 runs of this script): configure() freed the compiled tables
    # (20001-point sets, so the allocator returns them to the system) under running batches.
    out = _run_python("""
        import threading, numpy as np
        from fuzzyarm import fuzzy
        s = fuzzy.pd_rule_base()
        X = np.random.default_rng(0).uniform(-1, 1, (5000, 2))
        stop = threading.Event(); bad = []; errors = []
        def evaluate():
            while not stop.is_set():
                try:
                    Y = s.evaluate_batch(X)
                except Exception as e:
                    errors.append(repr(e)); return
                if Y.shape != (5000, 1) or not np.isfinite(Y).all(): bad.append(Y.shape)
        threads = [threading.Thread(target=evaluate) for _ in range(3)]
        for t in threads: t.start()
        for k in range(400):
            s.configure(defuzz=("coa", "cog", "mom")[k % 3], resolution=(101, 20001)[k % 2])
            s.evaluate([0.1, 0.2])  # compile the new tables now, under the GIL
        stop.set()
        for t in threads: t.join()
        print("ok", len(bad), len(errors))
    """)
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.split() == ["ok", "0", "0"]


# --- 2. bounded, cancellable runs ----------------------------------------------------------


def test_huge_recorded_run_is_a_memory_error_not_an_abort():
    # On 82813f0: std::bad_alloc in a noexcept path, rc 134.
    out = _run_python("""
        import resource
        resource.setrlimit(resource.RLIMIT_AS, (4 << 30, 4 << 30))
        from fuzzyarm import control, models, sim
        arm = models.pelican(); c = control.PDGravity(arm); ref = sim.step([0.3, 0.1])
        for call in (lambda: sim.simulate(arm, c, ref, 1e5),
                     lambda: sim.simulate_batch([sim.Job(arm, c, ref, duration=2e4)] * 8)):
            try:
                call()
            except MemoryError as e:
                print("MemoryError:", e)
    """)
    assert out.returncode == 0, out.stderr[-2000:]
    lines = out.stdout.strip().splitlines()
    assert len(lines) == 2 and all(line.startswith("MemoryError:") for line in lines), out.stdout
    assert "MB" in lines[0] and "record=False" in lines[0]


def test_limits_on_substeps_and_duration_say_why():
    c = control.PDGravity(PELICAN)
    ref = sim.step(TARGET)
    # On 82813f0 this ran for ever: a subprocess, so a regression fails instead of hanging.
    out = _run_python(
        """
        from fuzzyarm import control, models, sim
        arm = models.pelican()
        try:
            sim.simulate(arm, control.PDGravity(arm), sim.step([0.3, 0.1]), 0.01, substeps=2**31 - 1)
        except ValueError as e:
            print(e)
    """,
        timeout=60,
    )
    assert "substeps must be in [1, 10000]" in out.stdout, out.stderr[-2000:]
    with pytest.raises(ValueError, match="more than the limit"):
        sim.simulate(PELICAN, c, ref, 2e6, record=False)
    with pytest.raises(ValueError, match="shorter than one control sample"):
        sim.simulate(PELICAN, c, ref, 4e-4)


_SIGINT_SCRIPT = """
    import sys, time
    import numpy as np
    from fuzzyarm import control, fuzzy, models, sim
    arm = models.pelican(); c = control.PDGravity(arm); ref = sim.step([0.3, 0.1])
    what = sys.argv[1]
    print("started", flush=True)
    t0 = time.perf_counter()
    try:
        if what == "simulate":
            sim.simulate(arm, c, ref, 1e6, record=False)
        elif what == "simulate_batch":
            sim.simulate_batch([sim.Job(arm, c, ref, duration=1e5, record=False)] * 4, threads=2)
        elif what == "evaluate_batch":
            s = fuzzy.pd_rule_base(resolution=20001)  # minutes without Ctrl-C
            s.evaluate_batch(np.zeros((5_000_000, 2)))
    except KeyboardInterrupt:
        print("KeyboardInterrupt after", round(time.perf_counter() - t0, 2), flush=True)
        sys.exit(3)
    print("finished", flush=True)
"""


@pytest.mark.parametrize("what", ["simulate", "simulate_batch", "evaluate_batch"])
def test_ctrl_c_stops_long_runs(what):
    # On 82813f0 a long simulate ignored Ctrl-C for minutes; the runs here would take minutes.
    rc, out, err = _interrupt([sys.executable, "-c", textwrap.dedent(_SIGINT_SCRIPT), what], 1.0, "started")
    assert rc == 3, (out, err[-2000:])
    assert out.startswith("KeyboardInterrupt")


def test_ctrl_c_stops_tuning_and_writes_nothing(tmp_path):
    out_file = tmp_path / "gains.json"
    rc, out, err = _interrupt(
        [
            sys.executable,
            "-m",
            "fuzzyarm",
            "tune",
            "--duration",
            "500",
            "--swarm",
            "2",
            "--iterations",
            "1",
            "--quiet",
            "--out",
            str(out_file),
        ],
        3.0,
    )
    assert rc == 130, err[-2000:]
    assert "interrupted" in err and "Traceback" not in err
    assert not out_file.exists() and list(tmp_path.iterdir()) == []


# --- 4. plausibility stage -----------------------------------------------------------------


def _smooth(k):
    t = k * 1e-3
    q = 0.3 * np.sin(2 * np.pi * t) * np.ones(2)
    return q, 0.3 * 2 * np.pi * np.cos(2 * np.pi * t) * np.ones(2)


@pytest.mark.parametrize("glitch", [1e10, 1e300])
def test_one_glitch_is_rejected_and_leaves_the_filter_clean(glitch):
    # On 82813f0: no fault, saturated torque, filter state polluted for 175 (3,500) samples.
    glitched = control.ModifiedPDGravity(PELICAN)
    clean = control.ModifiedPDGravity(PELICAN)
    for k in range(1500):
        q, qd = _smooth(k)
        qg = q.copy()
        if k == 500:
            qg[0] = glitch
        a = glitched.update(qg, qd, TARGET)
        b = clean.update(q if k != 500 else np.array([np.nan, q[1]]), qd, TARGET)
        assert np.array_equal(a, b)
        if k == 500:
            st = glitched.status
            assert st["fault"] and st["implausible"] == ["position", "position_step"]
            assert st["implausible_joint"] == 0
            assert np.isfinite(a).all()


def test_plausibility_bounds_are_parameters_with_errors_naming_them():
    c = control.PID(PELICAN, max_velocity=[5, 5])
    assert c.params["max_velocity"] == [5.0, 5.0]
    assert c.params["max_position_step"] == [-1.0, -1.0]  # the default: max_velocity * Ts = 5 mrad
    c.update([0, 0], [0, 0], TARGET)
    c.update([0, 0], [0, 6], TARGET)
    assert c.status["fault"] and c.status["implausible"] == ["velocity"]
    assert c.status["implausible_joint"] == 1
    c.update([0.004, 0], [0, 0], TARGET)
    assert not c.status["fault"]
    c.update([0.004, 0.01], [0, 0], TARGET)
    assert c.status["implausible"] == ["position_step"] and c.status["implausible_joint"] == 1
    with pytest.raises(ValueError, match=r"max_position\[0\] must be > 0"):
        control.PID(PELICAN, max_position=[-1, 1])
    off = control.PID(PELICAN, max_position=math.inf, max_position_step=math.inf)
    off.update([1e10, 0], [0, 0], TARGET)
    assert not off.status["fault"]


# --- 5. contracts --------------------------------------------------------------------------


def test_controller_ts_must_match_the_simulation():
    # On 82813f0: a 10 ms controller in a 1 ms simulation was accepted and ran 5x worse.
    c = control.PDGravity(PELICAN, Ts=0.01)
    with pytest.raises(
        ValueError, match=r"controller's Ts = 0.01 s differs from the simulation's Ts = 0.001"
    ):
        sim.simulate(PELICAN, c, sim.step(TARGET), 1.0)
    with pytest.raises(ValueError, match="job 0: the controller's Ts"):
        sim.simulate_batch([sim.Job(PELICAN, c, sim.step(TARGET), duration=0.1)])
    assert sim.simulate(PELICAN, c, sim.step(TARGET), 1.0, Ts=0.01).samples == 100


@pytest.mark.parametrize(
    "key,value,error",
    [
        ("substeps", 1.5, TypeError),
        ("seed", 1.5, TypeError),
        ("seed", -1, ValueError),
        ("substeps", True, TypeError),
        ("substeps", 0, ValueError),
    ],
)
def test_integer_arguments_must_be_integers(key, value, error):
    # On 82813f0: 1.5 was truncated silently; a negative seed raised "RuntimeError: Unable to cast".
    with pytest.raises(error, match=key):
        sim.simulate(PELICAN, control.PDGravity(PELICAN), sim.step(TARGET), 0.01, **{key: value})
    # The compiled layer refuses them too when called directly.
    opts = {"duration": 0.01, key: value}
    with pytest.raises(error, match=key):
        _core.simulator.simulate2(PELICAN, control.PDGravity(PELICAN), sim.step(TARGET), opts, None, None)


def test_numpy_integers_are_integers():
    r = sim.simulate(
        PELICAN, control.PDGravity(PELICAN), sim.step(TARGET), 0.01, substeps=np.int64(5), seed=np.uint32(3)
    )
    assert r.samples == 10


# --- 6. numerics ---------------------------------------------------------------------------


@pytest.mark.parametrize("bound", [1e300, 1e101])
def test_extreme_fuzzy_ranges_are_refused_at_construction(bound):
    # On 82813f0: +-1e300 ranges gave NaN or 0 while the report said a rule fired.
    s = fuzzy.System()
    s.add_input(
        "e", (-bound, bound), {"N": ("trimf", [-bound, -bound, 0]), "P": ("trimf", [0, bound, bound])}
    )
    s.add_output(
        "u", (-bound, bound), {"N": ("trimf", [-bound, -bound, 0]), "P": ("trimf", [0, bound, bound])}
    )
    s.add_rule("if e is N then u is N")
    s.add_rule("if e is P then u is P")
    with pytest.raises(ValueError, match="overflow|magnitude"):
        s.validate()
    with pytest.raises(ValueError):
        s.evaluate([0.5 * bound])


def test_fuzzy_report_never_contradicts_the_output():
    # The largest accepted magnitudes evaluate to finite outputs in double; float refuses what it cannot hold.
    for bound in (1e100, 1e15, 1.0):
        s = fuzzy.System()
        s.add_input(
            "e", (-bound, bound), {"N": ("trimf", [-bound, -bound, 0]), "P": ("trimf", [0, bound, bound])}
        )
        s.add_output(
            "u", (-bound, bound), {"N": ("trimf", [-bound, -bound, 0]), "P": ("trimf", [0, bound, bound])}
        )
        s.add_rule("if e is N then u is N")
        s.add_rule("if e is P then u is P")
        for x in np.linspace(-bound, bound, 7):
            y, report = s.evaluate_report([x])
            assert np.isfinite(y).all()
            assert (report["rules_fired"] > 0) == (report["outputs_without_rule"] == 0)
        if bound > 1e16:
            with pytest.raises(ValueError, match="overflows this scalar type"):
                s.evaluate_batch(np.zeros((1, 1)), scalar="float")
        else:
            assert np.isfinite(s.evaluate_batch(np.linspace(-bound, bound, 9)[:, None], scalar="float")).all()


def _singular_away_from_zero():
    # Link 1 massless, link 2 a point mass: det M = m2^2 l1^2 lc2^2 sin^2(theta2). With a
    # theta offset of pi/2 on joint 2, M is positive definite at q = 0 and singular at q2 = -pi/2.
    dh = [(0.0, 0.0, 0.5, 0.0), (math.pi / 2, 0.0, 0.5, 0.0)]
    links = [
        {"mass": 1e-12, "com": [0, 0, 0], "inertia": np.zeros((3, 3))},
        {"mass": 1.0, "com": [0, 0, 0], "inertia": np.zeros((3, 3))},
    ]
    return models.serial_chain(dh, links, [0, -9.81, 0], [10, 10])


def test_forward_dynamics_flags_a_singular_mass_matrix():
    # On 82813f0: forward dynamics returned -1e33 with no flag.
    arm = _singular_away_from_zero()
    assert np.isfinite(arm.forward_dynamics([0, 0], [0, 0], [1, 1])).all()
    with pytest.raises(ValueError, match="singular or ill-conditioned at q"):
        arm.forward_dynamics([0, -math.pi / 2], [0, 0], [1, 1])
    with pytest.raises(ValueError, match="singular"):
        arm.rk4_step([0, -math.pi / 2], [0, 0], [1, 1], 1e-3)


def test_rk4_with_huge_inputs_is_flagged():
    # On 82813f0: rk4_step with finite huge inputs returned NaN silently.
    with pytest.raises(ValueError, match="not finite"):
        PELICAN.rk4_step([0, 0], [1e200, 1e200], [1e308, -1e308], 1e-3)
    q, qd = PELICAN.rk4_step([0.1, 0.2], [0, 0], [1, 1], 1e-3)
    assert np.isfinite(q).all() and np.isfinite(qd).all()


# --- 7. error hygiene ----------------------------------------------------------------------


@pytest.mark.parametrize("value", [np.float32(30.0), np.float64(30.0), np.int64(30), [np.float32(30), 30]])
def test_numpy_scalar_gains_are_accepted(value):
    c = control.PDGravity(PELICAN, Kp=value)
    assert c.params["Kp"] == [30.0, 30.0]


@pytest.mark.parametrize(
    "value,error", [("abc", ValueError), ([1, 2, 3], ValueError), ({"a": 1}, ValueError), (None, ValueError)]
)
def test_bad_gains_name_the_parameter(value, error):
    with pytest.raises(error, match="Kp"):
        control.PDGravity(PELICAN, Kp=value)


@pytest.mark.parametrize(
    "spec,error,match",
    [
        ({}, ValueError, "no 'controller' key"),
        ({"params": {}}, ValueError, "no 'controller' key"),
        ({"controller": "pd-gravity", "params": [1, 2]}, TypeError, "'params' must be a dict"),
        ({"controller": 3}, TypeError, "must be a name"),
        ("pd-gravity", TypeError, "is a dict"),
        ({"controller": "nope"}, ValueError, "unknown controller"),
    ],
)
def test_from_spec_errors(spec, error, match):
    with pytest.raises(error, match=match):
        control.from_spec(spec, PELICAN)


def _cli(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "fuzzyarm", *args], capture_output=True, text=True, timeout=120, cwd=cwd
    )


@pytest.mark.parametrize(
    "args,match",
    [
        (["tune", "--target", "1,2,3"], "--target needs 2 values"),
        (["tune", "--threads", "-1"], "--threads: must be >= 0"),
        (["tune", "--seeds", "-1"], "seeds must be >= 0"),
        (["tune", "--swarm", "0"], "--swarm: must be >= 1"),
        (["tune", "--duration", "-1"], "--duration: must be positive"),
        (["tune", "--out", "missing/dir/x.json"], "does not exist"),
    ],
)
def test_cli_user_errors_are_one_line_and_exit_2(args, match, tmp_path):
    # On 82813f0: tracebacks, or (--out missing/dir) the whole tuning ran and then failed.
    out = _cli("tune", "--iterations", "1", "--swarm", "2", *args[1:], cwd=tmp_path)
    assert out.returncode == 2, out.stderr[-2000:]
    assert "Traceback" not in out.stderr
    assert match in out.stderr
    assert len(out.stderr.strip().splitlines()) == 1, out.stderr
    assert list(tmp_path.iterdir()) == []


def test_tune_writes_its_gains_atomically(tmp_path):
    out = _cli(
        "tune",
        "--duration",
        "0.05",
        "--swarm",
        "2",
        "--iterations",
        "1",
        "--target",
        "0.3,0.1",
        "--scenario",
        "certain",
        "--quiet",
        "--out",
        str(tmp_path / "g.json"),
    )
    assert out.returncode == 0, out.stderr[-2000:]
    assert [p.name for p in tmp_path.iterdir()] == ["g.json"]  # no temporary left beside it
    spec = json.loads((tmp_path / "g.json").read_text())
    assert control.from_spec(spec, PELICAN).params["Kp"] == spec["params"]["Kp"]


def test_load_fis_of_a_binary_file_is_a_value_error(tmp_path):
    # On 82813f0: UnicodeDecodeError reached the user.
    path = tmp_path / "x.fis"
    path.write_bytes(b"[System]\nName='x'\n\xff\xfe\x00garbage")
    with pytest.raises(ValueError, match=r"x.fis: not a text .fis file \(byte 0xff at offset 18"):
        fuzzy.load_fis(path)
