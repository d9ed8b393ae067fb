// The rigid-body algorithms as free functions over (chain, workspace) (chain.hpp): the
// articulated-body algorithm (aba.hpp) against two independent ways to the same qdd, LDLT of
// CRBA (forward_dynamics.hpp) and the Pelican's closed form (two_link.hpp); aba inverted by RNEA;
// one forward_kinematics shared by every algorithm; nothing allocates. Pinocchio's ABA is the
// outside oracle in bench/peer_pinocchio.cpp (tests/test_bench.py).
#include <doctest/doctest.h>

#include <fuzzyarm/model/aba.hpp>
#include <fuzzyarm/model/models.hpp>
#include <random>

#include "alloc_counter.hpp"

using namespace fuzzyarm;
using fuzzyarm_test::AllocationGuard;

namespace {
template <int N>
Eigen::Matrix<double, N, 1> uniform(std::mt19937& rng, double r) {
  std::uniform_real_distribution<double> u(-r, r);
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = u(rng);
  return v;
}

// The relative difference between aba and LDLT, and how well RNEA gives tau back from aba's qdd,
// worst over random states.
template <int N>
void check_aba(const Arm<N>& arm, std::mt19937& rng, double tol) {
  using V = Eigen::Matrix<double, N, 1>;
  const Chain<N>& chain = arm.chain();
  for (int k = 0; k < 100; ++k) {
    const V q = uniform<N>(rng, 3.0), qd = uniform<N>(rng, 4.0),
            tau = uniform<N>(rng, 1.0).cwiseProduct(arm.torque_limits());
    ChainData<N> data;
    forward_kinematics(chain, q, data);
    const V by_aba = aba(chain, data, qd, tau);
    const V by_ldlt = forward_dynamics_ldlt(chain, data, qd, tau);
    CHECK((by_aba - by_ldlt).norm() <= tol * (1 + by_ldlt.norm()));
    // RNEA (friction added, as Arm::inverse_dynamics does) takes aba's qdd back to tau.
    const V back = rnea(chain, data, qd, by_aba, -chain.gravity) + chain.friction_torques(qd);
    CHECK((back - tau).norm() <= tol * (1 + tau.norm()) * 10);
  }
}
}  // namespace

TEST_CASE("aba agrees with LDLT of CRBA and with RNEA") {
  std::mt19937 rng(11);
  SUBCASE("PUMA 560") {
    check_aba(*puma560(), rng, 1e-9);
  }
  SUBCASE("the Pelican as a chain, with friction") {
    std::array<JointFriction<double>, 2> fr{JointFriction<double>{0.4, 0.2, 0.05},
                                            JointFriction<double>{0.1, 0.3, 0.02}};
    check_aba(*pelican_chain()->with_friction(fr), rng, 1e-10);
  }
  SUBCASE("a prismatic joint, turned frames, a tip payload") {
    Arm<3>::Joints joints;
    joints[0].rotation = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    joints[0].translation = Eigen::Vector3d(0.1, 0.0, 0.3);
    joints[0].axis = Eigen::Vector3d(0.2, -1.0, 0.5);
    joints[1].translation = Eigen::Vector3d(0.0, 0.4, 0.1);
    joints[1].axis = Eigen::Vector3d(0, 0, -1);
    joints[1].type = JointType::Prismatic;
    joints[2].rotation = Eigen::AngleAxisd(-1.1, Eigen::Vector3d::UnitX()).toRotationMatrix();
    joints[2].translation = Eigen::Vector3d(0.3, 0.0, 0.0);
    joints[2].axis = Eigen::Vector3d(1, 1, 0);
    Arm<3>::Links links;
    for (int i = 0; i < 3; ++i)
      links[i] = LinkInertia<double>{1.0 + i, Eigen::Vector3d(0.05 * i, 0.1, -0.02),
                                     Eigen::Vector3d(0.02, 0.03 + 0.01 * i, 0.015).asDiagonal()};
    RigidTransform<double> tool;
    tool.translation = Eigen::Vector3d(0, 0, 0.12);
    auto arm =
        Arm<3>::from_joints(joints, tool, links, Eigen::Vector3d(0, 0, -9.81), Eigen::Vector3d(80, 200, 40));
    REQUIRE(arm.ok());
    check_aba(*arm, rng, 1e-10);
    check_aba(*arm->with_tip_payload(2.0), rng, 1e-10);
    std::array<JointFriction<double>, 3> fr{JointFriction<double>{0.5, 0.0, 0.01},
                                            JointFriction<double>{2.0, 1.5, 0.05},
                                            JointFriction<double>{0.1, 0.2, 0.02}};
    check_aba(*arm->with_friction(fr), rng, 1e-10);
  }
}

TEST_CASE("aba on the Pelican's chain gives the closed form's forward dynamics") {
  std::mt19937 rng(5);
  auto closed = pelican();
  auto chain_arm = pelican_chain();
  REQUIRE(closed.ok());
  REQUIRE(chain_arm.ok());
  CHECK(closed->is_closed_form());
  const TwoLinkClosedForm<double>& form = closed->closed_form();
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector2d q = uniform<2>(rng, 3.0), qd = uniform<2>(rng, 4.0), tau = uniform<2>(rng, 40.0);
    ChainData<2> data;
    forward_kinematics(chain_arm->chain(), q, data);
    const Eigen::Vector2d ours = aba(chain_arm->chain(), data, qd, tau);
    const Eigen::Vector2d closed_form = form.forward_dynamics(q, qd, tau);
    CHECK((ours - closed_form).norm() <= 1e-9 * (1 + closed_form.norm()));
  }
}

TEST_CASE("the algorithms allocate nothing, share one forward_kinematics, and run in float") {
  auto puma = puma560();
  REQUIRE(puma.ok());
  using V = Eigen::Matrix<double, 6, 1>;
  const V q = V::Constant(0.4), qd = V::Constant(-0.3), tau = V::Constant(2.0);
  const Chain<6>& chain = puma->chain();
  double sink = 0;
  {
    AllocationGuard g;
    ChainData<6> data;
    forward_kinematics(chain, q, data);
    sink += aba(chain, data, qd, tau).sum() + forward_dynamics_ldlt(chain, data, qd, tau).sum();
    sink += crba(chain, data).sum() + rnea(chain, data, qd, V::Zero(), -chain.gravity).sum();
    sink += tool_pose(chain, data).sum() + tool_jacobian(chain, data).sum() + potential_energy(chain, data) +
            kinetic_energy(chain, data, qd);
    CHECK(g.allocations() == 0);
  }
  CHECK(std::isfinite(sink));
  // The free functions are what Arm's methods return (a regression guard: Arm calls them).
  ChainData<6> data;
  forward_kinematics(chain, q, data);
  CHECK((crba(chain, data) - puma->mass_matrix(q)).norm() == 0.0);
  CHECK((tool_pose(chain, data) - puma->end_effector_pose(q)).norm() == 0.0);
  // float: the same chain cast, within float's resolution of double.
  const Arm<6, float> f = puma->cast<float>();
  ChainData<6, float> df;
  forward_kinematics(f.chain(), q.cast<float>().eval(), df);
  const V by_float = aba(f.chain(), df, qd.cast<float>().eval(), tau.cast<float>().eval()).cast<double>();
  const V by_double = aba(chain, data, qd, tau);
  CHECK((by_float - by_double).norm() <= 1e-3 * (1 + by_double.norm()));
}

namespace {
// Arm<kAnyJoints> (the run-time joint count) against the fixed-size Arm<N> of the same
// description: every dynamics and kinematics call, over random states. The loops are the same
// code; only Eigen's fixed and capped sizes differ, so they agree to rounding.
template <int N>
void check_any_count(const Arm<N>& fixed, std::mt19937& rng) {
  using V = Eigen::Matrix<double, N, 1>;
  auto any = fixed.template with_joint_count<kAnyJoints>();
  REQUIRE(any.ok());
  CHECK(any->joint_count() == N);
  CHECK_FALSE(any->is_closed_form());
  using AV = Arm<kAnyJoints>::Vector;
  auto close = [](const auto& a, const auto& b) {
    return a.rows() == b.rows() && a.cols() == b.cols() && (a - b).norm() <= 1e-11 * (1 + b.norm());
  };
  for (int k = 0; k < 50; ++k) {
    const V q = uniform<N>(rng, 3.0), qd = uniform<N>(rng, 4.0), qdd = uniform<N>(rng, 5.0),
            tau = uniform<N>(rng, 1.0).cwiseProduct(fixed.torque_limits());
    const AV aq = q, aqd = qd, aqdd = qdd, atau = tau;
    CHECK(close(any->mass_matrix(aq), fixed.mass_matrix(q)));
    CHECK(close(any->nonlinear_effects(aq, aqd), fixed.nonlinear_effects(q, qd)));
    CHECK(close(any->gravity(aq), fixed.gravity(q)));
    CHECK(close(any->inverse_dynamics(aq, aqd, aqdd), fixed.inverse_dynamics(q, qd, qdd)));
    CHECK(close(any->forward_dynamics(aq, aqd, atau), fixed.forward_dynamics(q, qd, tau)));
    CHECK(close(any->end_effector_pose(aq), fixed.end_effector_pose(q)));
    CHECK(close(any->jacobian(aq), fixed.jacobian(q)));
    CHECK(close(any->coriolis_matrix(aq), fixed.coriolis_matrix(q)));
    CHECK(close(any->centrifugal_matrix(aq), fixed.centrifugal_matrix(q)));
    CHECK(std::abs(any->potential_energy(aq) - fixed.potential_energy(q)) <=
          1e-11 * (1 + std::abs(fixed.potential_energy(q))));
    Arm<kAnyJoints>::Data data;
    forward_kinematics(any->chain(), aq, data);
    CHECK(close(aba(any->chain(), data, aqd, atau), fixed.forward_dynamics(q, qd, tau)));
  }
  // And back to the fixed count, equal to the original.
  auto back = any->template with_joint_count<N>();
  REQUIRE(back.ok());
  const V q = uniform<N>(rng, 2.0);
  CHECK(close(back->mass_matrix(q), fixed.mass_matrix(q)));
}
}  // namespace

TEST_CASE("an arm with a run-time joint count equals the fixed-size arm") {
  std::mt19937 rng(23);
  SUBCASE("PUMA 560 (6 joints)") {
    check_any_count(*puma560(), rng);
  }
  SUBCASE("the Pelican's closed form becomes its chain (2 joints)") {
    check_any_count(*pelican(), rng);
  }
  SUBCASE("one joint: the pendulum's closed form; a prismatic joint among three") {
    // One revolute joint (DH a = 0.5, centre of mass 0.25 from the axis, Izz 0.04 about it,
    // gravity along +x): M = Izz + m lc^2, G = m g lc sin q, qdd = (tau - G) / M.
    Arm<kAnyJoints>::DHTable dh1{DHParameters<double>{0.0, 0.0, 0.5, 0.0, JointType::Revolute}};
    Arm<kAnyJoints>::Links l1{
        LinkInertia<double>{2.0, Eigen::Vector3d(-0.25, 0, 0), Eigen::Vector3d(0, 0.04, 0.04).asDiagonal()}};
    auto one = Arm<kAnyJoints>::serial_chain(dh1, l1, Eigen::Vector3d(9.81, 0, 0),
                                             Arm<kAnyJoints>::Vector::Constant(1, 20.0));
    REQUIRE(one.ok());
    CHECK(one->joint_count() == 1);
    const double m_expected = 0.04 + 2.0 * 0.25 * 0.25;
    for (double q : {-2.0, -0.3, 0.0, 0.7, 2.9}) {
      const Arm<kAnyJoints>::Vector qv = Arm<kAnyJoints>::Vector::Constant(1, q),
                                    qd = Arm<kAnyJoints>::Vector::Constant(1, 1.3),
                                    tau = Arm<kAnyJoints>::Vector::Constant(1, 4.0);
      CHECK(one->mass_matrix(qv)(0, 0) == doctest::Approx(m_expected).epsilon(1e-12));
      CHECK(one->gravity(qv)[0] == doctest::Approx(2.0 * 9.81 * 0.25 * std::sin(q)).epsilon(1e-12));
      CHECK(one->forward_dynamics(qv, qd, tau)[0] ==
            doctest::Approx((4.0 - 2.0 * 9.81 * 0.25 * std::sin(q)) / m_expected).epsilon(1e-12));
      CHECK(one->coriolis_matrix(qv).cols() == 0);
    }
    Arm<3>::DHTable dh3{DHParameters<double>{0.0, 0.3, 0.0, 1.2, JointType::Revolute},
                        DHParameters<double>{0.2, 0.0, 0.4, -0.5, JointType::Prismatic},
                        DHParameters<double>{0.0, 0.1, 0.3, 0.0, JointType::Revolute}};
    Arm<3>::Links l3;
    for (int i = 0; i < 3; ++i)
      l3[i] = LinkInertia<double>{1.0 + i, Eigen::Vector3d(0.05, -0.02 * i, 0.1),
                                  Eigen::Vector3d(0.02, 0.03, 0.01 + 0.01 * i).asDiagonal()};
    auto three = Arm<3>::serial_chain(dh3, l3, Eigen::Vector3d(0, 0, -9.81), Eigen::Vector3d(50, 300, 20));
    REQUIRE(three.ok());
    check_any_count(*three, rng);
  }
}

TEST_CASE("a run-time joint count allocates nothing and names a count out of range") {
  auto any = puma560()->with_joint_count<kAnyJoints>();
  REQUIRE(any.ok());
  const Arm<kAnyJoints>::Vector q = Arm<kAnyJoints>::Vector::Constant(6, 0.4),
                                qd = Arm<kAnyJoints>::Vector::Constant(6, -0.3),
                                tau = Arm<kAnyJoints>::Vector::Constant(6, 2.0);
  double sink = 0;
  {
    AllocationGuard g;
    sink += any->forward_dynamics(q, qd, tau).sum() + any->mass_matrix(q).sum() +
            any->inverse_dynamics(q, qd, tau).sum() + any->jacobian(q).sum() +
            any->end_effector_pose(q).sum();
    Arm<kAnyJoints>::Data data;
    forward_kinematics(any->chain(), q, data);
    sink += aba(any->chain(), data, qd, tau).sum();
    CHECK(g.allocations() == 0);
  }
  CHECK(std::isfinite(sink));
  Arm<kAnyJoints>::DHTable dh{};
  Arm<kAnyJoints>::Links links{};
  for (auto& l : links)
    l = LinkInertia<double>{1.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity() * 0.01};
  auto none = Arm<kAnyJoints>::serial_chain(dh, links, Eigen::Vector3d::Zero(), Arm<kAnyJoints>::Vector(0));
  REQUIRE_FALSE(none.ok());
  CHECK(std::string(none.error().message()).find("1 to 12 joints") != std::string::npos);
  CHECK(std::string(none.error().message()).find("got 0") != std::string::npos);
  auto wrong = any->with_joint_count<7>();
  REQUIRE_FALSE(wrong.ok());
  CHECK(std::string(wrong.error().message()).find("6 joints") != std::string::npos);
}
