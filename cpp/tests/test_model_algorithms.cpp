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
