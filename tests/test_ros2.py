"""The ROS 2 nodes (fuzzyarm.ros2): the controller and the fake hardware as separate processes on
localhost, in lockstep simulated time, give the trajectory sim.simulate gives; joints are mapped
by name; bad commands are counted and never applied; a missing peer or joint is named.

Discovery is limited to localhost and each test takes a ROS domain of its own, so runs on one
machine do not hear each other. Rates and latencies are printed, never asserted.
"""

from __future__ import annotations

import json
import os
import random
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from fuzzyarm import ros2, sim, tuning
from fuzzyarm.spec import ControllerSpec

rclpy = pytest.importorskip("rclpy")  # the test extra installs it where the wheels exist
from rclpy.executors import SingleThreadedExecutor  # noqa: E402
from sensor_msgs.msg import JointState  # noqa: E402
from std_msgs.msg import Float64MultiArray  # noqa: E402

pytestmark = pytest.mark.slow  # separate processes exchanging thousands of messages

TARGET = (np.pi / 10, np.pi / 30)
STEPS = 1500  # 1.5 s at Ts = 1 ms: the step is reached


@pytest.fixture
def ros_env(tmp_path, monkeypatch):
    """A ROS domain of this test's own, discovery on localhost only, logs in tmp_path."""
    env = {
        "ROS_DOMAIN_ID": str(random.SystemRandom().randrange(1, 100)),
        "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST",
        "RMW_IMPLEMENTATION": "rmw_fastrtps_cpp",
        "ROS_LOG_DIR": str(tmp_path / "ros-log"),
    }
    for key, value in env.items():
        monkeypatch.setenv(key, value)
    return os.environ.copy()


_STARTED: list = []  # the nodes a test started: killed at its end, whatever it asserted


@pytest.fixture(autouse=True)
def _no_node_outlives_its_test():
    # A test that fails before _finish (an assertion, a timeout of the other node) used to leave
    # its controller running: one waited 40 minutes for a first state, a core busy meanwhile.
    yield
    while _STARTED:
        proc = _STARTED.pop()
        if proc.poll() is None:
            proc.kill()
            proc.communicate()


def _start(env, *args) -> subprocess.Popen:
    proc = subprocess.Popen(
        [sys.executable, "-m", "fuzzyarm", "ros2", *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    _STARTED.append(proc)
    return proc


def _finish(proc: subprocess.Popen, timeout: float = 120) -> tuple[int, dict, str]:
    out, err = proc.communicate(timeout=timeout)
    lines = [line for line in out.splitlines() if line.startswith("{")]
    return proc.returncode, json.loads(lines[-1]) if lines else {}, err


def _target_text() -> str:
    return ",".join(repr(float(x)) for x in TARGET)


def test_lockstep_gives_the_offline_trajectory_and_counts_every_message(ros_env, tmp_path):
    gains = tuning.load_gains()  # the shipped proposed controller
    record = tmp_path / "run.csv"
    started = time.perf_counter()
    hardware = _start(ros_env, "fake-hardware", "--steps", str(STEPS), "--record", str(record), "--quiet")
    controller = _start(ros_env, "controller", "--target", _target_text(), "--steps", str(STEPS), "--quiet")
    code_h, h, err_h = _finish(hardware)
    code_c, c, err_c = _finish(controller)
    wall = time.perf_counter() - started
    assert code_h == 0 and code_c == 0, (err_h[-3000:], err_c[-3000:])
    assert h["stopped"] == "steps" and c["stopped"] == "steps", (h, c)
    # Every message accounted for, both ways: none lost, none answered twice.
    assert h["states_sent"] == c["states_received"] == STEPS, (h, c)
    assert c["commands_sent"] == h["commands_received"] == STEPS, (h, c)
    assert h["commands_bad"] == 0 and c["states_ignored"] == 0
    # The trajectory of sim.simulate at the same gains (same controller, same RK4, same hold).
    setup = ros2.arm_setup()
    offline = sim.simulate(
        setup.arm,
        ControllerSpec.from_dict(gains).build(setup.arm),
        sim.step(TARGET),
        duration=STEPS * gains["params"]["Ts"],
        Ts=gains["params"]["Ts"],
    )
    rows = np.loadtxt(record, delimiter=",", skiprows=1)
    assert rows.shape == (STEPS, 1 + 3 * 2)
    q_ros, tau_ros = rows[:, 1:3], rows[:, 5:7]
    assert np.max(np.abs(q_ros - offline.q[:STEPS])) <= 1e-12
    assert np.max(np.abs(tau_ros - offline.torque[:STEPS])) <= 1e-9  # row k: the torque held over [k, k+1)
    # The arm reaches the step.
    error = np.abs(np.asarray(h["final_q"]) - TARGET)
    assert np.all(error < 0.02 * np.abs(TARGET)), error
    print(
        f"ROS 2 lockstep, {STEPS} periods in {wall:.1f} s wall: {h['rate_hz']:.0f} periods/s; "
        f"state to command median {h['latency']['median_us']:.0f} us, p99 {h['latency']['p99_us']:.0f} us; "
        f"update {c['compute']['median_us']:.1f} us median"
    )


def test_wall_clock_holds_the_last_command_and_reports_rate_and_latency(ros_env):
    steps = 2000
    hardware = _start(ros_env, "fake-hardware", "--clock", "wall", "--steps", str(steps), "--quiet")
    controller = _start(ros_env, "controller", "--target", _target_text(), "--timeout", "2", "--quiet")
    code_h, h, err_h = _finish(hardware)
    code_c, c, err_c = _finish(controller)
    assert code_h == 0, err_h[-3000:]
    assert code_c == 1 and c["stopped"] == "no state for 2 s", (c, err_c[-3000:])
    # On the wall clock a slow reader loses messages (keep last 16), never gains one: at most
    # one command a state.
    assert (
        h["states_sent"] == steps >= c["states_received"] >= c["commands_sent"] >= h["commands_received"] > 0
    )
    print(
        f"ROS 2 wall clock at 1 kHz: {h['rate_hz']:.0f} periods/s achieved; {c['states_received']} of "
        f"{steps} states reached the controller, {h['commands_received']} commands the plant; state to command median "
        f"{h['latency']['median_us']:.0f} us, p99 {h['latency']['p99_us']:.0f} us, max {h['latency']['max_us']:.0f} us"
    )


@pytest.fixture
def node(ros_env):
    context = rclpy.Context()
    rclpy.init(context=context)
    test_node = rclpy.create_node("fuzzyarm_test", context=context)
    yield test_node, context
    test_node.destroy_node()
    rclpy.try_shutdown(context=context)


def _spin_until(node_and_context, done, timeout=30.0) -> None:
    test_node, context = node_and_context
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(test_node)
    deadline = time.monotonic() + timeout
    while not done():
        assert time.monotonic() < deadline, "timed out"
        executor.spin_once(timeout_sec=0.01)
    executor.remove_node(test_node)


def test_the_controller_maps_joints_by_name(ros_env, node):
    test_node, _ = node
    commands: list = []
    reader = test_node.create_subscription(
        Float64MultiArray, ros2.COMMAND_TOPIC, lambda m: commands.append(m.data), 10
    )
    states = test_node.create_publisher(JointState, ros2.STATE_TOPIC, 10)
    controller = _start(ros_env, "controller", "--target", _target_text(), "--steps", "1", "--quiet")
    _spin_until(node, lambda: states.get_subscription_count() > 0 and reader.get_publisher_count() > 0)
    q, qd = np.array([0.05, -0.02]), np.array([0.1, 0.3])
    # The arm's joints in reverse order, and a joint it does not have.
    message = JointState(
        name=["gripper", "joint2", "joint1"], position=[9.0, q[1], q[0]], velocity=[9.0, qd[1], qd[0]]
    )
    states.publish(message)
    _spin_until(node, lambda: bool(commands))
    code, _, err = _finish(controller)
    assert code == 0, err[-3000:]
    setup = ros2.arm_setup()
    expected = ControllerSpec.from_dict(tuning.load_gains()).build(setup.arm)
    expected.reset(q, qd)
    assert np.array_equal(np.asarray(commands[0]), expected.update(q, qd, TARGET))


def test_a_state_without_an_arm_joint_names_it(ros_env, node):
    test_node, _ = node
    states = test_node.create_publisher(JointState, ros2.STATE_TOPIC, 10)
    controller = _start(ros_env, "controller", "--target", _target_text(), "--quiet")
    _spin_until(node, lambda: states.get_subscription_count() > 0)
    message = JointState(name=["joint1", "elbow"], position=[0.0, 0.0], velocity=[0.0, 0.0])
    deadline = time.monotonic() + 30
    while controller.poll() is None and time.monotonic() < deadline:
        states.publish(message)
        time.sleep(0.05)
    code, _, err = _finish(controller)
    assert code == 2
    assert (
        err.strip().splitlines()[-1].startswith("fuzzyarm ros2: error: /joint_states has no joint 'joint2'")
    ), err


def test_bad_commands_are_counted_and_never_applied(ros_env, node):
    test_node, _ = node
    states: list = []
    test_node.create_subscription(JointState, ros2.STATE_TOPIC, lambda m: states.append(m), 10)
    commands = test_node.create_publisher(Float64MultiArray, ros2.COMMAND_TOPIC, 10)
    hardware = _start(ros_env, "fake-hardware", "--steps", "2", "--quiet")
    _spin_until(node, lambda: len(states) >= 1 and commands.get_subscription_count() > 0)
    for bad in ([1.0, 2.0, 3.0], [float("nan"), 0.0]):
        commands.publish(Float64MultiArray(data=bad))
    commands.publish(Float64MultiArray(data=[1.0, -1.0]))
    _spin_until(node, lambda: len(states) >= 2)
    commands.publish(Float64MultiArray(data=[0.5, 0.5]))
    code, h, err = _finish(hardware)
    assert code == 0, err[-3000:]
    assert h["commands_bad"] == 2 and h["commands_received"] == 2, h
    assert list(states[1].effort) == [1.0, -1.0]  # the state after the good command shows it applied


def test_no_controller_is_named_and_exits_2(ros_env):
    code, _, err = _finish(_start(ros_env, "fake-hardware", "--steps", "5", "--timeout", "1", "--quiet"))
    assert code == 2
    assert (
        err.strip()
        .splitlines()[-1]
        .startswith(
            "fuzzyarm ros2: error: no controller on /joint_states and /effort_controller/commands within 1 s"
        )
    ), err


@pytest.mark.parametrize(
    "args, message",
    [
        (["controller"], "controller needs --target (one number a joint)"),
        (["controller", "--target", "0.1"], "--target has 1 numbers; the arm has 2 joints"),
        (["fake-hardware", "--q0", "0,0,0"], "--q0 has 3 numbers; the arm has 2 joints"),
        (["fake-hardware", "--steps", "-1"], "--steps must be >= 0, got -1"),
    ],
)
def test_bad_arguments_are_one_line_and_exit_2(ros_env, args, message):
    code, _, err = _finish(_start(ros_env, *args))
    assert code == 2
    assert err.strip().splitlines() == [f"fuzzyarm ros2: error: {message}"], err


def test_ctrl_c_stops_a_node_with_its_summary(ros_env):
    controller = _start(ros_env, "controller", "--target", _target_text())
    deadline = time.monotonic() + 30
    while "reads /joint_states" not in (line := controller.stderr.readline()):
        assert line and time.monotonic() < deadline, "the controller did not start"
    controller.send_signal(signal.SIGINT)
    code, result, err = _finish(controller)
    assert code == 0 and result["stopped"] == "interrupted", (result, err[-2000:])
    assert "Traceback" not in err
