// Fixed-step classical Runge-Kutta (RK4) for the state (q, qd) of eq. 3 under a torque held
// constant over the step (zero-order hold, as a sampled controller applies it).
#pragma once

#include <Eigen/Core>

#include "arm.hpp"

namespace fuzzyarm {

// Advances (q, qd) by dt in place. Allocation-free: four forward_dynamics calls on the stack.
// Model: Arm<N, S>, TwoLinkClosedForm<S>, or any type with Scalar, Vector and forward_dynamics.
template <class Model>
void rk4_step(const Model& arm, typename Model::Vector& q, typename Model::Vector& qd,
              const typename Model::Vector& tau, typename Model::Scalar dt) noexcept {
  using V = typename Model::Vector;
  using S = typename Model::Scalar;
  const S half = dt / S(2);
  const V a1 = arm.forward_dynamics(q, qd, tau);
  const V q2 = q + half * qd, v2 = qd + half * a1;
  const V a2 = arm.forward_dynamics(q2, v2, tau);
  const V q3 = q + half * v2, v3 = qd + half * a2;
  const V a3 = arm.forward_dynamics(q3, v3, tau);
  const V q4 = q + dt * v3, v4 = qd + dt * a3;
  const V a4 = arm.forward_dynamics(q4, v4, tau);
  const S sixth = dt / S(6);
  q += sixth * (qd + S(2) * v2 + S(2) * v3 + v4);
  qd += sixth * (a1 + S(2) * a2 + S(2) * a3 + a4);
}

}  // namespace fuzzyarm
