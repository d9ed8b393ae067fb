// Energies of a Chain (chain.hpp), for checks of the dynamics (energy balance, eq. 1).
#pragma once

#include <Eigen/Core>

#include "chain.hpp"
#include "crba.hpp"

namespace fuzzyarm {

// qd^T M(q) qd / 2 (after forward_kinematics).
template <int N, class S>
inline S kinetic_energy(const Chain<N, S>& chain, const ChainData<N, S>& data,
                        const typename Chain<N, S>::Vector& qd) noexcept {
  return S(0.5) * qd.dot(crba(chain, data) * qd);
}

// -sum_i m_i g . c_i(q) (after forward_kinematics): zero with every centre of mass at the base
// origin.
template <int N, class S>
inline S potential_energy(const Chain<N, S>& chain, const ChainData<N, S>& data) noexcept {
  S u = S(0);
  for (int i = 0; i < chain.joint_count(); ++i) {
    const LinkInertia<S>& l = chain.body[i];
    u -= l.mass * chain.gravity.dot(data.o[i] + data.R[i] * l.com);
  }
  return u;
}

}  // namespace fuzzyarm
