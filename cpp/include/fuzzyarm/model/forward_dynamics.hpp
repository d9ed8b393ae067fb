// Forward dynamics of a Chain (chain.hpp) as eq. 3 reads, qdd = M(q)^-1 (tau - N(q, qd)), by
// CRBA, RNEA and an LDLT solve (no explicit inverse), friction included. For N <= 7 it is faster
// than the articulated-body algorithm (aba.hpp) here: bench/peer_pinocchio.cpp times both.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "chain.hpp"
#include "crba.hpp"
#include "rnea.hpp"

namespace fuzzyarm {

// Reads the frames of forward_kinematics(chain, q, data).
template <int N, class S>
inline Eigen::Matrix<S, N, 1> forward_dynamics_ldlt(const Chain<N, S>& chain, const ChainData<N, S>& data,
                                                    const typename Chain<N, S>::Vector& qd,
                                                    const typename Chain<N, S>::Vector& tau) noexcept {
  using Vector = Eigen::Matrix<S, N, 1>;
  const Eigen::Matrix<S, N, N> m = crba(chain, data);
  const Vector rhs =
      tau - (rnea(chain, data, qd, Vector::Zero(), -chain.gravity) + chain.friction_torques(qd));
  const Eigen::LDLT<Eigen::Matrix<S, N, N>> ldlt(m);
  return ldlt.solve(rhs);
}

}  // namespace fuzzyarm
