"""URDF in (issue 13 point 3): models.from_urdf against Pinocchio built from the same file.

For every test robot, 200 random states: M, N, G, inverse dynamics, the tool pose and the
Jacobian agree with Pinocchio's (its own URDF parser; fixed joints merged by it, off-chain
branches locked at 0 by buildReducedModel, as from_urdf documents). The robots: the UR5 and the
Franka Panda of example-robot-data (and the stripped copies fuzzyarm ships), the Pelican and the
PUMA 560 written as URDF, and a hand-written URDF with the edge cases (fixed joints inside the
chain, rpy offsets, axes off z and not unit, a continuous and a prismatic joint, a tool frame, a
fixed and a movable branch off the chain). Then the errors for broken files, each naming the bad
element, and a 7-joint controller in closed loop."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest
from fuzzyarm import control, models, sim
from fuzzyarm.experiments import industrial
from urdf_strip import ROBOTS, SHIPPED, example_robot_data, strip

N_STATES = 200
TOL = 1e-9

EDGE_URDF = """<?xml version="1.0"?>
<robot name="edge">
  <link name="world"/>
  <joint name="mount" type="fixed">
    <parent link="world"/><child link="base"/>
    <origin xyz="0.1 -0.2 0.3" rpy="0.1 0.2 0.3"/>
  </joint>
  <link name="base">
    <inertial><mass value="5"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
  <joint name="j1" type="continuous">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.2" rpy="0.3 -0.4 0.5"/>
    <axis xyz="0.2 0.3 2.0"/>
    <limit effort="80" lower="-2" upper="2" velocity="3"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <link name="l1">
    <inertial>
      <origin xyz="0.05 0.01 0.1" rpy="0.2 0.1 -0.3"/>
      <mass value="2.5"/>
      <inertia ixx="0.03" ixy="0.001" ixz="-0.002" iyy="0.025" iyz="0.0015" izz="0.02"/>
    </inertial>
  </link>
  <joint name="l1_to_spacer" type="fixed">
    <parent link="l1"/><child link="spacer"/>
    <origin xyz="0.0 0.1 0.3" rpy="0 1.2 0"/>
  </joint>
  <link name="spacer">
    <inertial>
      <origin xyz="0.02 0 0"/><mass value="0.7"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.004"/>
    </inertial>
  </link>
  <joint name="camera_mount" type="fixed">
    <parent link="l1"/><child link="camera"/>
    <origin xyz="0.05 -0.05 0.1" rpy="0 0 1"/>
  </joint>
  <link name="camera">
    <inertial><origin xyz="0.01 0 0"/><mass value="0.3"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
  </link>
  <joint name="j2" type="prismatic">
    <parent link="spacer"/><child link="l2"/>
    <origin xyz="0.1 0 0.05" rpy="-0.7 0 0.2"/>
    <axis xyz="1 1 0"/>
    <limit effort="200" lower="-0.3" upper="0.4" velocity="1"/>
  </joint>
  <link name="l2">
    <inertial>
      <origin xyz="0 0.05 0.02" rpy="0 0.5 0"/><mass value="1.5"/>
      <inertia ixx="0.01" ixy="0.0005" ixz="0" iyy="0.012" iyz="0.001" izz="0.008"/>
    </inertial>
  </link>
  <joint name="j3" type="fixed">
    <parent link="l2"/><child link="l3"/>
    <origin xyz="0 0.2 0" rpy="1.5707963267948966 0 0"/>
  </joint>
  <link name="l3">
    <inertial><origin xyz="0.1 0 0"/><mass value="1.0"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="finger" type="prismatic">
    <parent link="l3"/><child link="finger_link"/>
    <origin xyz="0.2 0.02 0"/><axis xyz="0 1 0"/>
    <limit effort="10" lower="0" upper="0.04" velocity="0.1"/>
  </joint>
  <link name="finger_link">
    <inertial><origin xyz="0 0.01 0"/><mass value="0.2"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="l3"/><child link="tool0"/>
    <origin xyz="0.25 0 0.03" rpy="0 -1.5707963267948966 0"/>
  </joint>
  <link name="tool0"/>
</robot>
"""


def _pinocchio(urdf: str, chain: models.UrdfChain, from_file: bool):
    model = pin.buildModelFromUrdf(urdf) if from_file else pin.buildModelFromXML(urdf)
    locked = [model.getJointId(n) for n in model.names[1:] if n not in chain.joint_names]
    if locked:  # branches off the chain, at their joints' zero position, as from_urdf merges them
        model = pin.buildReducedModel(model, locked, pin.neutral(model))  # neutral: 0 for these joints
    assert tuple(model.names[1:]) == chain.joint_names
    if chain.base != model.frames[1].name:  # a base below the root: none of our test robots
        raise AssertionError(f"base {chain.base}")
    return model, model.createData()


def _pin_q(model, q: np.ndarray) -> np.ndarray:
    """Pinocchio's configuration for our joint values: a continuous joint is (cos q, sin q)."""
    out = np.empty(model.nq)
    for joint, value in zip(model.joints[1:], q):
        if joint.nq == 2:
            out[joint.idx_q : joint.idx_q + 2] = math.cos(value), math.sin(value)
        else:
            out[joint.idx_q] = value
    return out


def _rel(a, b) -> float:
    return float(np.linalg.norm(np.asarray(a) - np.asarray(b)) / max(np.linalg.norm(b), 1.0))


def _compare(urdf: str, chain: models.UrdfChain, from_file: bool, seed: int = 5) -> dict:
    arm = chain.arm
    model, data = _pinocchio(urdf, chain, from_file)
    tool = model.getFrameId(chain.tip)
    rng = np.random.default_rng(seed)
    n = arm.dof
    lo = np.where(np.isfinite(chain.lower), chain.lower, -math.pi)
    hi = np.where(np.isfinite(chain.upper), chain.upper, math.pi)
    worst = dict.fromkeys(("M", "N", "G", "tau", "pose", "J"), 0.0)
    for _ in range(N_STATES):
        q = rng.uniform(lo, hi)
        qd, qdd = rng.uniform(-2, 2, n), rng.uniform(-3, 3, n)
        qp = _pin_q(model, q)
        friction = arm.friction(qd)
        m = pin.crba(model, data, qp)
        m = np.triu(m) + np.triu(m, 1).T
        worst["M"] = max(worst["M"], _rel(arm.mass_matrix(q), m))
        worst["N"] = max(
            worst["N"],
            _rel(arm.nonlinear_effects(q, qd) - friction, pin.nonLinearEffects(model, data, qp, qd)),
        )
        worst["G"] = max(worst["G"], _rel(arm.gravity(q), pin.computeGeneralizedGravity(model, data, qp)))
        tau = pin.rnea(model, data, qp, qd, qdd)
        worst["tau"] = max(worst["tau"], _rel(arm.inverse_dynamics(q, qd, qdd) - friction, tau))
        pin.framesForwardKinematics(model, data, qp)
        worst["pose"] = max(
            worst["pose"], float(np.abs(arm.end_effector_pose(q) - data.oMf[tool].homogeneous).max())
        )
        jac = pin.computeFrameJacobian(model, data, qp, tool, pin.LOCAL_WORLD_ALIGNED)
        # (eigenpy hands a one-joint model's 6 x 1 Jacobian over as a vector; ours is (6, N))
        worst["J"] = max(worst["J"], _rel(arm.jacobian(q), np.reshape(jac, (6, n))))
    print(chain.tip, {k: f"{v:.2e}" for k, v in worst.items()})
    assert max(worst.values()) < TOL, worst
    return worst


def _robot_file(name: str, source: str):
    if source == "shipped":
        return models.ROBOT_URDFS[name]
    path = example_robot_data(ROBOTS[name][0])
    if path is None:
        pytest.skip("example-robot-data is not installed")
    return path


@pytest.mark.parametrize("source", ["example-robot-data", "shipped"])
@pytest.mark.parametrize("name", ["ur5", "panda"])
def test_industrial_arms_agree_with_pinocchio(name, source):
    path = _robot_file(name, source)
    chain = models.read_urdf(path, tip=models.ROBOT_TIPS[name])
    assert chain.arm.dof == {"ur5": 6, "panda": 7}[name]
    assert chain.arm.dh_rows is None
    _compare(str(path), chain, from_file=True)
    np.testing.assert_array_equal(
        chain.arm.torque_limits, [150, 150, 150, 28, 28, 28] if name == "ur5" else [87] * 4 + [12] * 3
    )


def test_the_shipped_urdfs_are_example_robot_datas_stripped():
    for name, (relative, _, _) in ROBOTS.items():
        source = example_robot_data(relative)
        if source is None:
            pytest.skip("example-robot-data is not installed")
        assert (SHIPPED / f"{name}.urdf").read_text() == strip(source.read_bytes(), name), name


def test_ur5_and_panda_helpers():
    ur5, panda = models.ur5(), models.panda()
    assert isinstance(ur5, models.Arm6) and isinstance(panda, models.Arm7)
    chain = models.read_urdf(models.ROBOT_URDFS["ur5"])
    assert chain.tip == "tool0" and chain.base == "world"  # the tool frame wins over ee_link
    assert chain.joint_names[0] == "shoulder_pan_joint" and "ee_link" in chain.merged
    pchain = models.read_urdf(models.ROBOT_URDFS["panda"], tip="panda_hand_tcp")
    assert {"panda_leftfinger", "panda_rightfinger", "panda_hand"} <= set(pchain.merged)
    assert [f.viscous for f in panda.joint_friction] == [0.003] * 7
    with pytest.raises(ValueError, match="panda_leftfinger.*panda_rightfinger.*pass tip="):
        models.from_urdf(models.ROBOT_URDFS["panda"])  # two fingers tie: the tip must be named


@pytest.mark.parametrize("name", ["pelican", "pelican_chain", "puma560"])
def test_our_arms_written_as_urdf_read_back(name):
    arm = getattr(models, name)()
    text = models.to_urdf(arm)
    chain = models.read_urdf(text, gravity=arm.gravity_vector)
    assert chain.tip == "tool" and chain.arm.dof == arm.dof
    model, data = _pinocchio(text, chain, from_file=False)
    model.gravity.linear = arm.gravity_vector
    data = model.createData()
    rng = np.random.default_rng(2)
    for _ in range(N_STATES):
        q, qd, qdd = rng.uniform(-3, 3, (3, arm.dof))
        for ours in (arm, chain.arm):
            np.testing.assert_allclose(
                ours.inverse_dynamics(q, qd, qdd) - ours.friction(qd),
                pin.rnea(model, data, q, qd, qdd),
                rtol=1e-9,
                atol=1e-9,
            )
        np.testing.assert_allclose(chain.arm.mass_matrix(q), arm.mass_matrix(q), rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(chain.arm.end_effector_pose(q), arm.end_effector_pose(q), atol=1e-12)
        np.testing.assert_allclose(chain.arm.jacobian(q), arm.jacobian(q), atol=1e-12)
    np.testing.assert_array_equal(chain.arm.torque_limits, arm.torque_limits)


def test_edge_cases_agree_with_pinocchio():
    # By default the deepest leaf: the finger, below 3 movable joints (a prismatic one among
    # them), held with a run-time joint count (ArmAny) and checked against Pinocchio as well.
    finger = models.read_urdf(EDGE_URDF)
    assert finger.tip == "finger_link" and len(finger.joint_names) == 3
    assert isinstance(finger.arm, models.ArmAny) and finger.arm.dof == 3
    _compare(EDGE_URDF, finger, from_file=False)
    chain = models.read_urdf(EDGE_URDF, tip="tool0")
    assert chain.joint_names == ("j1", "j2")  # the finger is a branch: merged, locked at 0
    assert chain.tip == "tool0" and chain.base == "world"
    assert set(chain.merged) == {"spacer", "camera", "l3", "finger_link", "tool0"}
    assert chain.arm.dof == 2
    np.testing.assert_array_equal(chain.lower, [-math.inf, -0.3])  # a continuous joint has no limits
    np.testing.assert_array_equal(chain.upper, [math.inf, 0.4])
    np.testing.assert_array_equal(chain.velocity, [3, 1])
    assert chain.arm.joint_types[1] == models.JointType.Prismatic
    assert (chain.arm.joint_friction[0].viscous, chain.arm.joint_friction[0].coulomb) == (0.5, 0.1)
    _compare(EDGE_URDF, chain, from_file=False)


def test_a_seven_joint_arm_in_closed_loop():
    """The Panda under PD + gravity and FuzzyPDGravity: a step on every joint settles, finite."""
    arm = models.panda()
    q0 = np.array([0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8])
    target = q0 + np.array([0.2, 0.15, -0.2, 0.25, 0.3, -0.2, 0.3])
    # Gains from M(q0)'s diagonal (natural frequency 20 rad/s, damping ratio 1): one set of
    # numbers for every joint of the Panda would be unstable at 1 kHz on its light wrist.
    inertia = np.diag(arm.mass_matrix(q0))
    gains = {"Kp": (400 * inertia).tolist(), "Kv": (40 * inertia).tolist()}
    for ctrl in (control.PDGravity(arm, **gains), control.FuzzyPDGravity(arm, **gains)):
        result = sim.simulate(arm, ctrl, sim.step(target, q0=q0), duration=4.0, q0=q0)
        assert np.all(np.isfinite(result.torque)) and np.all(np.isfinite(result.q))
        assert np.abs(result.q[-1] - target).max() < 0.02, (type(ctrl).__name__, result.q[-1] - target)
    # A batch call is the single calls, stacked.
    rng = np.random.default_rng(0)
    q, qd = rng.uniform(-1, 1, (2, 5, 7))
    np.testing.assert_array_equal(arm.mass_matrix(q), np.stack([arm.mass_matrix(x) for x in q]))
    np.testing.assert_array_equal(
        arm.nonlinear_effects(q, qd), np.stack([arm.nonlinear_effects(a, b) for a, b in zip(q, qd)])
    )


# ---- broken files --------------------------------------------------------------------------


def _edit(old: str, new: str) -> str:
    assert old in EDGE_URDF
    return EDGE_URDF.replace(old, new, 1)


BROKEN = [
    ("<robot", "cannot read the URDF text as URDF"),
    (
        _edit('<child link="l2"/>', '<child link="l2x"/>'),
        "joint 'j2' names child link 'l2x', which is not defined",
    ),
    (_edit('<parent link="l2"/>', '<parent link="nowhere"/>'), "joint 'j3' names parent link 'nowhere'"),
    (
        _edit(
            "</robot>",
            '<joint name="back" type="fixed"><parent link="l3"/><child link="l1"/></joint></robot>',
        ),
        "link 'l1' is the child of two joints ('j1' and 'back')",
    ),
    (
        _edit(
            "</robot>",
            '<joint name="loop" type="fixed"><parent link="l3"/><child link="world"/></joint></robot>',
        ),
        "the joints form a cycle",
    ),
    (_edit('<mass value="2.5"/>', '<mass value="-2.5"/>'), "link 'l1' has mass -2.5"),
    (
        _edit('ixx="0.002" ixy="0" ixz="0" iyy="0.01"', 'ixx="-0.002" ixy="0" ixz="0" iyy="0.01"'),
        "link 'l3' has an inertia that is not positive semidefinite",
    ),
    (_edit('<axis xyz="1 1 0"/>', '<axis xyz="0 0 0"/>'), "joint 'j2' has axis [0.0, 0.0, 0.0]"),
    (_edit('effort="80"', 'effort="-5"'), "torque limit of joint 'j1' is -5"),  # Arm's check, URDF names
    (_edit('<dynamics damping="0.5"', '<dynamics damping="-1"'), "friction of joint 'j1': viscous is -1"),
    (_edit('name="j2" type="prismatic"', 'name="j2" type="floating"'), "joint 'j2' is floating"),
    (
        _edit('<limit effort="80" lower="-2" upper="2" velocity="3"/>', ""),
        "joint(s) 'j1' give no effort limit; pass torque_limits=",
    ),
    (
        _edit('<link name="tool0"/>', '<link name="tool0"/><link name="orphan"/>'),
        "2 root links ('world', 'orphan'); pass base=",
    ),
]


@pytest.mark.parametrize("text, message", BROKEN, ids=[m[:40] for _, m in BROKEN])
def test_a_broken_urdf_names_the_bad_element(text, message):
    with pytest.raises(ValueError) as err:
        models.from_urdf(text, tip="tool0")
    assert message in str(err.value), str(err.value)


def test_bad_arguments_name_themselves(tmp_path):
    with pytest.raises(ValueError, match="does not exist"):
        models.from_urdf(tmp_path / "missing.urdf")
    with pytest.raises(TypeError, match="urdf must be a path or URDF text"):
        models.from_urdf(3)
    with pytest.raises(ValueError, match="tip link 'nope' is not defined"):
        models.from_urdf(EDGE_URDF, tip="nope")
    with pytest.raises(ValueError, match="tip link 'camera' is not below base link 'l2'"):
        models.from_urdf(EDGE_URDF, base="l2", tip="camera")
    with pytest.raises(ValueError, match="base link 'nope' is not defined"):
        models.from_urdf(EDGE_URDF, base="nope")
    with pytest.raises(ValueError, match="no movable joint between 'world' and 'base'"):
        models.from_urdf(EDGE_URDF, tip="base")
    # one movable joint is an arm too (the run-time joint count, ArmAny)
    one = models.from_urdf(EDGE_URDF, tip="l1")
    assert isinstance(one, models.ArmAny) and one.dof == 1
    # torque_limits and friction given: the file's are not needed
    arm = models.from_urdf(
        _edit('<limit effort="80" lower="-2" upper="2" velocity="3"/>', ""),
        tip="tool0",
        torque_limits=[1, 2],
        friction=[{}] * 2,
    )
    np.testing.assert_array_equal(arm.torque_limits, [1, 2])
    assert arm.joint_friction[0].viscous == 0.0


def test_an_axis_of_any_length_is_its_direction():
    """1e200 and 1e-200 would overflow / underflow a plain norm (a silent z axis once)."""
    reference = models.from_urdf(_edit('<axis xyz="1 1 0"/>', '<axis xyz="1 1 0"/>'), tip="tool0")
    q = np.array([0.4, 0.1])
    for scale in ("1e200", "1e-200"):
        arm = models.from_urdf(_edit('<axis xyz="1 1 0"/>', f'<axis xyz="{scale} {scale} 0"/>'), tip="tool0")
        np.testing.assert_allclose(arm.end_effector_pose(q), reference.end_effector_pose(q), atol=1e-12)
        np.testing.assert_allclose(arm.mass_matrix(q), reference.mass_matrix(q), rtol=1e-12)


# ---- any joint count (issue 13 point 2) ----------------------------------------------------


def _chain_urdf(n: int, seed: int = 3) -> str:
    """A URDF chain of n movable joints (every third prismatic), with rpy offsets, axes off z,
    offset centres of mass and full inertia tensors, ending in a fixed tool frame."""
    rng = np.random.default_rng(seed + n)
    parts = [f'<?xml version="1.0"?>\n<robot name="chain{n}">\n  <link name="base"/>']
    for i in range(n):
        kind = "prismatic" if i % 3 == 2 else "revolute"
        xyz = " ".join(f"{v:.4f}" for v in rng.uniform(-0.2, 0.3, 3))
        rpy = " ".join(f"{v:.4f}" for v in rng.uniform(-1.0, 1.0, 3))
        axis = " ".join(f"{v:.4f}" for v in rng.uniform(-1.0, 1.0, 3) + [0, 0, 1.5])
        com = " ".join(f"{v:.4f}" for v in rng.uniform(-0.05, 0.1, 3))
        mass = rng.uniform(0.5, 3.0)
        d = rng.uniform(0.01, 0.05, 3)
        parts.append(
            f'  <joint name="j{i + 1}" type="{kind}">\n'
            f'    <parent link="{"base" if i == 0 else f"l{i}"}"/><child link="l{i + 1}"/>\n'
            f'    <origin xyz="{xyz}" rpy="{rpy}"/><axis xyz="{axis}"/>\n'
            f'    <limit effort="{50 + 10 * i}" lower="-1.5" upper="1.5" velocity="2"/>\n'
            f'    <dynamics damping="{0.1 * (i + 1):.2f}" friction="0.05"/>\n  </joint>\n'
            f'  <link name="l{i + 1}">\n    <inertial>\n'
            f'      <origin xyz="{com}" rpy="0.1 0.2 0.3"/><mass value="{mass:.4f}"/>\n'
            f'      <inertia ixx="{d[0]:.5f}" ixy="0.001" ixz="0" iyy="{d[1]:.5f}" iyz="-0.0005" izz="{d[2]:.5f}"/>\n'
            "    </inertial>\n  </link>"
        )
    parts.append(
        f'  <joint name="tool_joint" type="fixed"><parent link="l{n}"/><child link="tool0"/>\n'
        '    <origin xyz="0 0 0.1" rpy="0 0.3 0"/></joint>\n  <link name="tool0"/>\n</robot>\n'
    )
    return "\n".join(parts)


@pytest.mark.parametrize("n", [1, 3, 4, 5, 8, 12])
def test_any_joint_count_agrees_with_pinocchio(n):
    """Counts without fixed-size code run through ArmAny, the same algorithms with a run-time
    joint count: 200 random states against Pinocchio built from the same URDF text."""
    chain = models.read_urdf(_chain_urdf(n))
    assert chain.arm.dof == n and len(chain.joint_names) == n
    assert isinstance(chain.arm, models.ArmAny)
    worst = _compare(_chain_urdf(n), chain, from_file=False)
    assert max(worst.values()) < TOL, worst
    # A stack of states is the single calls, stacked.
    rng = np.random.default_rng(n)
    q, qd = rng.uniform(-1, 1, (2, 4, n))
    np.testing.assert_array_equal(chain.arm.mass_matrix(q), np.stack([chain.arm.mass_matrix(x) for x in q]))
    np.testing.assert_array_equal(
        chain.arm.nonlinear_effects(q, qd),
        np.stack([chain.arm.nonlinear_effects(a, b) for a, b in zip(q, qd)]),
    )


def test_a_fixed_size_arm_and_its_run_time_sized_copy_agree():
    """The PUMA 560 as Arm6 (fixed-size code) and as ArmAny (the same chain, run-time count)."""
    fixed = models.puma560()
    any_count = models.ArmAny.serial_chain(
        fixed.dh_rows, fixed.links, fixed.gravity_vector, fixed.torque_limits, fixed.joint_friction
    )
    rng = np.random.default_rng(1)
    q, qd, qdd = rng.uniform(-2, 2, (3, 50, 6))
    for name, args in (
        ("mass_matrix", (q,)),
        ("nonlinear_effects", (q, qd)),
        ("jacobian", (q,)),
        ("inverse_dynamics", (q, qd, qdd)),
        ("end_effector_pose", (q,)),
    ):
        np.testing.assert_allclose(
            getattr(any_count, name)(*args), getattr(fixed, name)(*args), rtol=1e-12, atol=1e-12, err_msg=name
        )
    # and in closed loop, through the compiled classes (fuzzyarm's own factories give ArmAny
    # only for counts without fixed-size code): the same run to rounding.
    from fuzzyarm import _core

    target = np.array([0.2, -0.3, 0.25, 0.1, -0.1, 0.2])
    inertia = np.diag(fixed.mass_matrix(target))
    params = {"Kp": (100 * inertia).tolist(), "Kv": (20 * inertia).tolist()}
    options = {
        "duration": 1.0,
        "injection": "torque",
        "seed": 2,
        "disturbance_sigma": (0.4 * np.abs(fixed.gravity(target))).tolist(),
    }
    # (Smooth laws: the Mamdani term's kinks turn rounding into 1e-5 rad over a second on this
    # arm, so the fuzzy controller's equality is the C++ test's, over 50 ms.)
    for law in ("PDGravity", "ComputedTorque"):
        ran_fixed = _core.simulator.simulate6(
            fixed,
            getattr(_core.control, f"{law}6")(fixed, params),
            _core.simulator.Reference6.step(np.zeros(6), target),
            options,
        )
        ran_any = _core.simulator.simulateAny(
            any_count,
            getattr(_core.control, f"{law}Any")(any_count, params),
            _core.simulator.ReferenceAny.step(np.zeros(6), target),
            options,
        )
        np.testing.assert_allclose(ran_any.q, ran_fixed.q, atol=1e-9, err_msg=law)
        np.testing.assert_allclose(ran_any.torque, ran_fixed.torque, atol=1e-6, err_msg=law)
    # The Python layer takes the arm's class: an ArmAny of 6 joints gets the *Any controller.
    assert type(control.PDGravity(any_count)).__name__ == "PDGravityAny"


@pytest.mark.parametrize("n", [1, 4, 5])
def test_every_controller_closes_the_loop_on_any_joint_count(n):
    """Each of the five controllers steps every joint of an n-joint arm and settles; a batch
    equals the single runs."""
    arm = models.from_urdf(_chain_urdf(n))
    target = np.linspace(0.3, -0.2, n)
    inertia = np.diag(arm.mass_matrix(target))
    gains = {"Kp": (100 * inertia).tolist(), "Kv": (20 * inertia).tolist()}
    controllers = {
        "pid": control.PID(arm, **gains, Ki=(50 * inertia).tolist()),
        "pd-gravity": control.PDGravity(arm, **gains),
        "modified-pd-gravity": control.ModifiedPDGravity(arm, **gains),
        "computed-torque": control.ComputedTorque(arm),
        "fuzzy-pd-gravity": control.FuzzyPDGravity(arm),
    }
    jobs = []
    for name, ctrl in controllers.items():
        assert ctrl.dof == n
        result = sim.simulate(arm, ctrl, sim.step(target), duration=4.0)
        assert not result.diverged and np.all(np.isfinite(result.torque)), name
        # PID has no gravity model: its integral is still removing the sag after 4 s
        settled = 0.1 if name == "pid" else 0.02
        assert np.abs(result.final_error).max() < settled, (name, result.final_error)
        jobs.append(sim.Job(arm, ctrl, sim.step(target), 4.0))
    for single, batched in zip(
        [sim.simulate(j.plant, j.controller, j.reference, 4.0) for j in jobs], sim.simulate_batch(jobs)
    ):
        np.testing.assert_array_equal(single.q, batched.q)


def test_an_any_count_arm_reports_its_own_joints(tmp_path):
    """Its descriptions have its joint count of entries (not the 12 of the capacity): the
    uncertain scenario, the industrial setup and the exports read them."""
    arm = models.from_urdf(_chain_urdf(4))
    assert len(arm.links) == len(arm.joint_friction) == len(arm.joint_types) == 4
    assert arm.joint_placements.shape == (4, 4, 4) and arm.dh_rows is None
    dh = models.serial_chain(
        [(0, 0.1, 0.3, 0.5)] * 3,
        [{"mass": 1.0, "com": [0.1, 0.0, 0.0], "inertia": np.eye(3) * 0.01}] * 3,
        [0, 0, -9.81],
        [20, 20, 20],
    )
    assert isinstance(dh, models.ArmAny) and len(dh.dh_rows) == 3 and len(dh.links) == 3
    path = tmp_path / "chain3.urdf"
    path.write_text(_chain_urdf(3))
    setup = industrial.setup(path)
    assert setup.model.dof == 3 and isinstance(setup.model, models.ArmAny)
    model, plant = sim.scenario("uncertain", arm)
    assert plant.dof == 4
    np.testing.assert_allclose(
        [f.viscous for f in plant.joint_friction], [1.2 * f.viscous for f in arm.joint_friction]
    )
    assert (
        plant.links[-1].mass > arm.links[-1].mass
        or plant.joint_inertias[-1].mass > arm.joint_inertias[-1].mass
    )


def test_any_joint_count_errors_name_the_bad_value():
    with pytest.raises(ValueError, match="13 movable joints.*an arm has 1 to 12 joints"):
        models.read_urdf(_chain_urdf(13))
    arm = models.from_urdf(_chain_urdf(4))
    with pytest.raises(ValueError, match="Kp has 3 values; the arm has 4 joints"):
        control.PDGravity(arm, Kp=[1.0, 2.0, 3.0])
    ctrl = control.PDGravity(arm)
    with pytest.raises(ValueError, match=r"q has shape \(5,\); expected \(4,\)"):
        ctrl.update(np.zeros(5), np.zeros(4), np.zeros(4))
    with pytest.raises(ValueError, match=r"q must have shape \(4,\)"):
        arm.mass_matrix(np.zeros(3))
    with pytest.raises(ValueError, match="reference has 3 joints; the plant has 4"):
        sim.simulate(arm, ctrl, sim.step([0.1, 0.2, 0.3]), duration=0.1)
    with pytest.raises(ValueError, match="disturbance_sigma"):
        sim.simulate(arm, ctrl, sim.step([0.1] * 4), duration=0.1, disturbance_sigma=[0.1, 0.2])
