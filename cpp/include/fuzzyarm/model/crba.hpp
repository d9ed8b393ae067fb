// The composite-rigid-body algorithm on a Chain (chain.hpp): M(q) of eq. 1, symmetric positive
// definite for a validated chain.
#pragma once

#include <Eigen/Core>

#include "chain.hpp"

namespace fuzzyarm {

namespace detail {
// |v|^2 E - v v^T: the inertia of a unit point mass at v about the origin.
template <class S>
inline Eigen::Matrix<S, 3, 3> point_inertia(const Eigen::Matrix<S, 3, 1>& v) noexcept {
  return v.squaredNorm() * Eigen::Matrix<S, 3, 3>::Identity() - v * v.transpose();
}
}  // namespace detail

// Reads the frames of forward_kinematics(chain, q, data). Composite bodies are accumulated from
// the tip about the base origin: mass, first moment sum m c and second moment
// sum (I + m (|c|^2 E - c c^T)). Column i of M is the generalized momentum of the composite
// i..N moved by a unit rate of joint i.
template <int N, class S>
inline typename Chain<N, S>::Matrix crba(const Chain<N, S>& chain, const ChainData<N, S>& data) noexcept {
  using Vector3 = Eigen::Matrix<S, 3, 1>;
  using Matrix3 = Eigen::Matrix<S, 3, 3>;
  const int n = chain.joint_count();
  typename Chain<N, S>::Matrix m(n, n);
  S mc = S(0);
  Vector3 hc = Vector3::Zero();
  Matrix3 jc = Matrix3::Zero();
  for (int i = n - 1; i >= 0; --i) {
    const LinkInertia<S>& l = chain.body[i];
    const Vector3 c = data.o[i] + data.R[i] * l.com;
    mc += l.mass;
    hc += l.mass * c;
    jc += data.R[i] * l.inertia * data.R[i].transpose() + l.mass * detail::point_inertia<S>(c);
    const Vector3 z = data.R[i].col(2);
    Vector3 lin, ang0;  // linear momentum; angular momentum about the base origin
    if (chain.type[i] == JointType::Revolute) {
      const Vector3& op = data.o[i];
      lin = z.cross(hc - mc * op);
      ang0 = jc * z - hc.cross(z.cross(op));
    } else {
      lin = mc * z;
      ang0 = hc.cross(z);
    }
    for (int j = 0; j <= i; ++j) {
      const Vector3 zj = data.R[j].col(2);
      const S v = chain.type[j] == JointType::Revolute ? zj.dot(ang0 - data.o[j].cross(lin)) : zj.dot(lin);
      m(j, i) = v;
      m(i, j) = v;
    }
  }
  return m;
}

}  // namespace fuzzyarm
