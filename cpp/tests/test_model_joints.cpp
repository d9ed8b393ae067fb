// Arm::from_joints (URDF-style joints with any axis). The oracle for the numbers is Pinocchio, in
// tests/test_model_from_urdf.py; here: the same physical arm described three ways (DH rows, its
// exported joint chain, and that chain with every joint frame turned so its axis is no longer z)
// gives the same dynamics, the description is validated with messages that name the joint, and
// the per-step methods allocate nothing.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <fuzzyarm/model/integrator.hpp>
#include <fuzzyarm/model/models.hpp>
#include <random>

#include "alloc_counter.hpp"

using namespace fuzzyarm;
using fuzzyarm_test::AllocationGuard;

namespace {
bool contains(const Error& e, const char* what) {
  return std::strstr(e.message(), what) != nullptr;
}

Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

// The joint chain an arm's dynamics run on, as from_joints takes it, with joint i's frame turned
// by turn[i] (axis, link inertia, next placement and tool follow): the same physical arm.
template <int N>
Result<Arm<N>> rebuilt_from_joints(const Arm<N>& arm,
                                   const std::array<Eigen::Matrix3d, std::size_t(N)>& turn) {
  typename Arm<N>::Joints joints;
  typename Arm<N>::Links links;
  Eigen::Matrix3d previous = Eigen::Matrix3d::Identity();
  for (int i = 0; i < N; ++i) {
    const RigidTransform<double>& p = arm.joint_placement(i);
    joints[i].rotation = previous.transpose() * p.rotation * turn[i];
    joints[i].translation = previous.transpose() * p.translation;
    joints[i].axis = turn[i].transpose() * Eigen::Vector3d::UnitZ() * 2.5;  // any length
    joints[i].type = arm.joint_type(i);
    const LinkInertia<double>& b = arm.joint_inertia(i);
    links[i].mass = b.mass;
    links[i].com = turn[i].transpose() * b.com;
    links[i].inertia = turn[i].transpose() * b.inertia * turn[i];
    previous = turn[i];
  }
  const RigidTransform<double> tool{previous.transpose() * arm.tool().rotation,
                                    previous.transpose() * arm.tool().translation};
  return Arm<N>::from_joints(joints, tool, links, arm.gravity_vector(), arm.torque_limits(),
                             arm.joint_friction());
}

template <int N>
void check_same_arm(const Arm<N>& a, const Arm<N>& b, std::mt19937& rng, double tol) {
  using V = Eigen::Matrix<double, N, 1>;
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int k = 0; k < 50; ++k) {
    V q, qd, qdd;
    for (int i = 0; i < N; ++i) q[i] = u(rng), qd[i] = u(rng), qdd[i] = u(rng);
    CHECK((a.mass_matrix(q) - b.mass_matrix(q)).norm() <= tol * (1 + a.mass_matrix(q).norm()));
    CHECK((a.gravity(q) - b.gravity(q)).norm() <= tol * (1 + a.gravity(q).norm()));
    const V ta = a.inverse_dynamics(q, qd, qdd), tb = b.inverse_dynamics(q, qd, qdd);
    CHECK((ta - tb).norm() <= tol * (1 + ta.norm()));
    CHECK((a.forward_dynamics(q, qd, ta) - b.forward_dynamics(q, qd, ta)).norm() <=
          tol * (1 + qdd.norm()) * 1e3);
    CHECK((a.end_effector_pose(q) - b.end_effector_pose(q)).norm() <= tol);
    CHECK((a.jacobian(q) - b.jacobian(q)).norm() <= tol * (1 + a.jacobian(q).norm()));
    CHECK(std::abs(a.potential_energy(q) - b.potential_energy(q)) <=
          tol * (1 + std::abs(a.potential_energy(q))));
  }
}
}  // namespace

TEST_CASE("a DH arm rebuilt from its joint chain, with turned joint frames, is the same arm") {
  std::mt19937 rng(7);
  std::array<Eigen::Matrix3d, 6> turn6;
  auto puma = puma560();
  REQUIRE(puma.ok());
  SUBCASE("axes along z, as exported") {
    turn6.fill(Eigen::Matrix3d::Identity());
    auto same = rebuilt_from_joints(*puma, turn6);
    REQUIRE(same.ok());
    CHECK_FALSE(same->has_dh());
    check_same_arm(*puma, *same, rng, 1e-12);
  }
  SUBCASE("every joint frame turned (axes anywhere, one exactly -z)") {
    for (auto& t : turn6) t = random_rotation(rng);
    turn6[2] = Eigen::Vector3d(1, -1, -1).asDiagonal();  // axis -z: the half-turn branch
    auto same = rebuilt_from_joints(*puma, turn6);
    REQUIRE(same.ok());
    check_same_arm(*puma, *same, rng, 1e-10);
    // The variations act on the tool and links as given: a payload at the tool origin is the same.
    check_same_arm(*puma->with_tip_payload(1.5), *same->with_tip_payload(1.5), rng, 1e-10);
    check_same_arm(*puma->with_scaled_inertia(1.3), *same->with_scaled_inertia(1.3), rng, 1e-10);
  }
  SUBCASE("a prismatic joint, and the Pelican's closed form") {
    std::array<Eigen::Matrix3d, 2> turn2{random_rotation(rng), random_rotation(rng)};
    auto pel = pelican();
    REQUIRE(pel.ok());
    auto same = rebuilt_from_joints(*pel, turn2);
    REQUIRE(same.ok());
    check_same_arm(*pel, *same, rng, 1e-10);
    Arm<2>::DHTable dh{DHParameters<double>{0.3, 0.1, 0.4, M_PI / 2},
                       DHParameters<double>{0.0, 0.2, 0.1, -M_PI / 3, JointType::Prismatic}};
    Arm<2>::Links links;
    links[0] =
        LinkInertia<double>{2.0, Eigen::Vector3d(0.1, 0.02, -0.03), Eigen::Matrix3d::Identity() * 0.02};
    links[1] = LinkInertia<double>{1.0, Eigen::Vector3d(0.0, 0.05, 0.1),
                                   Eigen::Vector3d(0.01, 0.012, 0.004).asDiagonal()};
    auto slider = Arm<2>::serial_chain(dh, links, Eigen::Vector3d(-9.81, 0, 0), Eigen::Vector2d(50, 80));
    REQUIRE(slider.ok());
    auto same_slider = rebuilt_from_joints(*slider, turn2);
    REQUIRE(same_slider.ok());
    CHECK(same_slider->joint_type(1) == JointType::Prismatic);
    check_same_arm(*slider, *same_slider, rng, 1e-10);
  }
}

TEST_CASE("from_joints validates the description and names the joint") {
  auto puma = puma560();
  REQUIRE(puma.ok());
  std::array<Eigen::Matrix3d, 6> id;
  id.fill(Eigen::Matrix3d::Identity());
  typename Arm<6>::Joints joints;
  typename Arm<6>::Links links;
  for (int i = 0; i < 6; ++i) {
    joints[i] =
        JointPlacement<double>{puma->joint_placement(i).rotation, puma->joint_placement(i).translation,
                               Eigen::Vector3d::UnitZ(), puma->joint_type(i)};
    links[i] = puma->joint_inertia(i);
  }
  const RigidTransform<double> tool = puma->tool();
  const Eigen::Vector3d g(0, 0, -9.81);
  const auto lim = puma->torque_limits();
  REQUIRE(Arm<6>::from_joints(joints, tool, links, g, lim).ok());
  auto bad = joints;
  bad[2].axis.setZero();
  CHECK(contains(Arm<6>::from_joints(bad, tool, links, g, lim).error(), "joint 3 axis is (0, 0, 0)"));
  bad = joints;
  bad[4].rotation(0, 0) = 1.5;
  CHECK(
      contains(Arm<6>::from_joints(bad, tool, links, g, lim).error(), "joint 5 rotation is not a rotation"));
  bad = joints;
  bad[0].rotation = -Eigen::Matrix3d::Identity();  // orthonormal but a reflection
  CHECK(
      contains(Arm<6>::from_joints(bad, tool, links, g, lim).error(), "joint 1 rotation is not a rotation"));
  bad = joints;
  bad[1].translation[2] = std::nan("");
  CHECK(contains(Arm<6>::from_joints(bad, tool, links, g, lim).error(), "joint 2 translation[2] is nan"));
  bad = joints;
  bad[3].translation[0] = 1e200;
  CHECK(contains(Arm<6>::from_joints(bad, tool, links, g, lim).error(),
                 "translation coordinate of joint 4 is 1e200"));
  RigidTransform<double> bad_tool = tool;
  bad_tool.rotation *= 2.0;
  CHECK(contains(Arm<6>::from_joints(joints, bad_tool, links, g, lim).error(),
                 "tool rotation is not a rotation"));
  auto bad_links = links;
  bad_links[5].mass = -1.0;
  CHECK(contains(Arm<6>::from_joints(joints, tool, bad_links, g, lim).error(), "link 6 mass is -1"));
  bad_links = links;
  bad_links[1].inertia(0, 0) = -1.0;
  CHECK(contains(Arm<6>::from_joints(joints, tool, bad_links, g, lim).error(),
                 "link 2 inertia is not positive"));
}

TEST_CASE("a joint chain's per-step methods allocate nothing; float cast agrees") {
  std::mt19937 rng(3);
  auto puma = puma560();
  REQUIRE(puma.ok());
  std::array<Eigen::Matrix3d, 6> turn;
  for (auto& t : turn) t = random_rotation(rng);
  auto arm = rebuilt_from_joints(*puma, turn);
  REQUIRE(arm.ok());
  using V = Eigen::Matrix<double, 6, 1>;
  V q = V::Constant(0.3), qd = V::Constant(-0.2), tau = V::Constant(0.1);
  std::array<Eigen::Matrix4d, 6> poses;
  double sink = 0;
  {
    AllocationGuard g;
    sink += arm->mass_matrix(q).sum() + arm->nonlinear_effects(q, qd).sum() + arm->gravity(q).sum();
    sink +=
        arm->forward_dynamics(q, qd, tau).sum() + arm->end_effector_pose(q).sum() + arm->jacobian(q).sum();
    arm->link_poses(q, poses);
    rk4_step(*arm, q, qd, tau, 1e-3);
    CHECK(g.allocations() == 0);
  }
  CHECK(std::isfinite(sink));
  const Arm<6, float> f = arm->cast<float>();
  const Eigen::Matrix<float, 6, 1> qf = q.cast<float>();
  CHECK((f.mass_matrix(qf).cast<double>() - arm->mass_matrix(q)).norm() <= 1e-4 * arm->mass_matrix(q).norm());
  CHECK((f.gravity(qf).cast<double>() - arm->gravity(q)).norm() <= 1e-4 * (1 + arm->gravity(q).norm()));
}
