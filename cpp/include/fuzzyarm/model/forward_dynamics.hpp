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
inline typename Chain<N, S>::Vector forward_dynamics_ldlt(const Chain<N, S>& chain,
                                                          const ChainData<N, S>& data,
                                                          const typename Chain<N, S>::Vector& qd,
                                                          const typename Chain<N, S>::Vector& tau) noexcept {
  using Vector = typename Chain<N, S>::Vector;
  using Matrix = typename Chain<N, S>::Matrix;
  const Matrix m = crba(chain, data);
  const Vector rhs = tau - (rnea(chain, data, qd, Vector::Zero(chain.joint_count()), -chain.gravity) +
                            chain.friction_torques(qd));
  const Eigen::LDLT<Matrix> ldlt(m);
  return ldlt.solve(rhs);
}

}  // namespace fuzzyarm
