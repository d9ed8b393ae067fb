// The model the rigid-body algorithms run on and their workspace, in Pinocchio's shape: Chain is
// the model (what does not change with the state), ChainData the workspace (what the algorithms
// compute and reuse: the joint frames at q). The algorithms are
// free functions, one header each, over (chain, data):
//   kinematics.hpp  forward_kinematics (the frames, eqs. 8-9), tool_pose (eq. 10), link_pose,
//                   tool_jacobian
//   rnea.hpp        rnea: inverse dynamics, N(q, qd) and G(q) (eqs. 1-2)
//   crba.hpp        crba: M(q) (eq. 1)
//   aba.hpp         aba: forward dynamics by the articulated-body algorithm (eq. 3)
//   forward_dynamics.hpp  forward_dynamics_ldlt: eq. 3 by CRBA, RNEA and an LDLT solve
//   energy.hpp      kinetic_energy, potential_energy
// Arm (arm.hpp) builds a Chain from DH rows or URDF joints, validates it once, and calls these.
//
// Joint i (0-based) is placed on joint i-1's frame (the base's for i = 0) by placement[i] at
// q = 0 and turns about (revolute) or slides along (prismatic) its own +z; body[i] is link i's
// inertia in joint i's frame; tool is the tool frame in the last joint's frame; link_frame[i] is
// the frame link i was described in (its DH frame, or the URDF joint frame) in joint i's frame.
//
// N is the joint count, or kAnyJoints for one set at run time (joint_count(), at most
// kMaxJoints; core/joint_count.hpp). Everything here is fixed-size either way: a ChainData on the
// stack is the whole workspace, no allocation.
#pragma once

#include <Eigen/Core>
#include <array>
#include <type_traits>

#include "../core/joint_count.hpp"
#include "joint.hpp"
#include "link.hpp"

namespace fuzzyarm {

namespace detail {
// Every model number must be small enough that the dynamics' products of a few of them stay
// finite: a mass of 1e300 would make M, N and the RNEA overflow to inf or NaN at run time.
template <class S>
constexpr double max_model_magnitude() noexcept {
  return std::is_same<S, float>::value ? 1e15 : 1e100;
}
}  // namespace detail

template <int N, class S = double>
struct Chain {
  static_assert(valid_joint_count<N>, "a chain has at least one joint");
  using Scalar = S;
  static constexpr int dof = N;  // kAnyJoints for a run-time count
  using Vector = JointVector<S, N>;
  using Matrix = JointMatrix<S, N>;
  using Vector3 = Eigen::Matrix<S, 3, 1>;
  using Matrix3 = Eigen::Matrix<S, 3, 3>;
  using Transform = RigidTransform<S>;

  JointArray<Transform, N> placement{};
  JointArray<JointType, N> type{};
  JointArray<LinkInertia<S>, N> body{};
  JointArray<Transform, N> link_frame{};
  Transform tool{};
  Vector3 gravity = Vector3::Zero();  // the gravitational acceleration in the base frame
  JointArray<JointFriction<S>, N> friction{};
  JointCount<N> joints{};  // the run-time count (kAnyJoints); empty for a fixed N

  // The joint count: N, or the run-time count.
  constexpr int joint_count() const noexcept { return joints.value(); }

  // F(qd): the joint friction torques (zero unless friction was set).
  Vector friction_torques(const Vector& qd) const noexcept {
    const int n = joint_count();
    Vector f(n);
    for (int i = 0; i < n; ++i) f[i] = friction_torque(friction[i], qd[i]);
    return f;
  }
};

// The workspace: joint i's frame in the base at the q of the last forward_kinematics (R[i]
// column 2 is its axis, o[i] a point on it). Algorithms keep any other scratch on the stack, so
// that a caller that needs only M or G (a controller on a Cortex-M) does not reserve the
// articulated-body algorithm's 6 x 6 matrices.
template <int N, class S = double>
struct ChainData {
  JointArray<Eigen::Matrix<S, 3, 3>, N> R;
  JointArray<Eigen::Matrix<S, 3, 1>, N> o;
};

}  // namespace fuzzyarm
