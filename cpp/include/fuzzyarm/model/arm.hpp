// The arm model: kinematics and rigid-body dynamics of a serial chain, eqs. 1-10.
//
//   M(q) qdd + N(q, qd) = tau                                 (eq. 1)
//   N(q, qd) = B(q)[qd qd] + C(q)[qd^2] + G(q) + F(qd)        (eq. 2, plus joint friction F)
//   qdd = M(q)^-1 (tau - N(q, qd))                            (eq. 3, solved by LDLT of M)
//
// Every chain is held one way: per joint, its placement on the previous joint's frame (a rigid
// transform at q = 0, with the joint axis along the local z, as Pinocchio and URDF do), its type,
// and its link's inertia in that joint frame, plus a tool frame on the last link. Three factories
// build it:
// - serial_chain(): standard DH rows (dh.hpp). Row i becomes the placement of joint i + 1.
// - from_joints(): URDF-style joints (joint.hpp), each with its own axis; fixed joints are merged
//   by the caller (fuzzyarm.models.from_urdf).
// - two_link(): the planar two-link arm of Kelly, Santibanez and Loria, "Control of Robot
//   Manipulators in Joint Space" (Springer 2005), with M, B, C, G written out in closed form.
//   Convention: q = 0 hangs straight down, gravity points along +x of the base frame, both joints
//   turn about +z. The same object holds the equivalent DH chain (a_i = l_i, alpha_i = d_i = 0)
//   for kinematics and for rebuilding the arm in other tools.
// The chain itself is a Chain (chain.hpp), Pinocchio's Model; the algorithms are free functions
// over (chain, workspace), one header each: kinematics.hpp, rnea.hpp (N, G, inverse dynamics),
// crba.hpp (M), forward_dynamics.hpp (eq. 3 by LDLT), aba.hpp (eq. 3 by the articulated-body
// algorithm), energy.hpp. Arm builds and validates the chain and calls them. The closed form of
// two_link() is its own model type, TwoLinkClosedForm (two_link.hpp), which Arm<2> calls instead.
//
// An Arm is immutable once made. Every per-step method is const noexcept and allocation-free.
// Torque limits are stored for controllers and simulators; the dynamics never saturate.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <type_traits>

#include "../core/result.hpp"
#include "chain.hpp"
#include "checks.hpp"
#include "crba.hpp"
#include "dh.hpp"
#include "energy.hpp"
#include "forward_dynamics.hpp"
#include "joint.hpp"
#include "kinematics.hpp"
#include "link.hpp"
#include "rnea.hpp"
#include "two_link.hpp"

namespace fuzzyarm {

namespace detail {
template <class S>
inline bool finite(S v) noexcept {
  using std::isfinite;
  return isfinite(v);
}
template <class Derived>
inline bool all_finite(const Eigen::MatrixBase<Derived>& m) noexcept {
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      if (!finite(m(r, c))) return false;
  return true;
}
}  // namespace detail

template <int N, class S = double>
class Arm {
  static_assert(valid_joint_count<N>, "an arm has at least one joint");
  static_assert(std::is_floating_point_v<S>, "Arm needs a floating-point scalar");

 public:
  using Model = Chain<N, S>;  // the chain the algorithms run on; its types are the arm's
  using Data = ChainData<N, S>;
  using Scalar = S;
  static constexpr int dof = N;  // kAnyJoints: counted at run time (joint_count())
  using Vector = typename Model::Vector;
  using Matrix = typename Model::Matrix;
  using Vector3 = typename Model::Vector3;
  using Matrix3 = typename Model::Matrix3;
  using Pose = Eigen::Matrix<S, 4, 4>;
  using Jacobian = CappedMatrix<S, 6, N, 6, joint_capacity<N>>;
  static constexpr int kPairs = N == kAnyJoints ? Eigen::Dynamic : N * (N - 1) / 2;
  static constexpr int kMaxPairs = joint_capacity<N> * (joint_capacity<N> - 1) / 2;
  using CoriolisMatrix = CappedMatrix<S, N, kPairs, joint_capacity<N>, kMaxPairs>;  // B(q) of eq. 2
  // One entry per joint; for kAnyJoints the first joint_count() are the arm's.
  using DHTable = JointArray<DHParameters<S>, N>;
  using Links = JointArray<LinkInertia<S>, N>;
  using Frictions = JointArray<JointFriction<S>, N>;
  using Joints = JointArray<JointPlacement<S>, N>;
  using Transform = typename Model::Transform;

  // ---- factories ---------------------------------------------------------------------------

  // A general standard-DH chain. gravity_in_base is the gravitational acceleration vector in the
  // base frame (e.g. (0, 0, -9.81)). For kAnyJoints the joint count is torque_limits.size().
  static Result<Arm> serial_chain(const DHTable& dh, const Links& links, const Vector3& gravity_in_base,
                                  const Vector& torque_limits,
                                  const Frictions& friction = Frictions{}) noexcept {
    Arm arm(links, gravity_in_base, torque_limits, friction);
    arm.has_dh_ = true;
    arm.dh_ = dh;
    return finish(arm);
  }

  // A chain of URDF-style joints (joint.hpp): joint i placed on link i-1 (the base for i = 0),
  // link i's inertia in joint i's frame, the tool frame given in the last link's frame.
  // gravity_in_base as for serial_chain.
  static Result<Arm> from_joints(const Joints& joints, const Transform& tool, const Links& links,
                                 const Vector3& gravity_in_base, const Vector& torque_limits,
                                 const Frictions& friction = Frictions{}) noexcept {
    Arm arm(links, gravity_in_base, torque_limits, friction);
    arm.joints_ = joints;
    arm.tool_given_ = tool;
    return finish(arm);
  }

  // The closed-form planar two-link arm (eq. 2 written out). Only for N == 2.
  template <int M = N, std::enable_if_t<M == 2, int> = 0>
  static Result<Arm> two_link(const TwoLinkParameters<S>& p) noexcept {
    const Status s = TwoLinkClosedForm<S>::validate(p);
    if (!s) return s.error();
    Arm arm = from_two_link(p);
    const Status s2 = arm.validate();
    if (!s2) return s2.error();
    return arm;
  }

  // ---- variations (the plant differs from the controller's model) ---------------------------

  // A point mass at the tool frame's origin (for a DH chain the origin of the last DH frame). The
  // closed form stays closed: m2, lc2, I2 are recomputed exactly (parallel-axis theorem).
  Result<Arm> with_tip_payload(S mass) const noexcept {
    if (!detail::finite(mass) || mass < S(0))
      return Error::make(ErrorKind::invalid_value, "tip payload mass is ", mass,
                         " kg; must be finite and >= 0");
    if (closed_) {
      if constexpr (N == 2) return two_link(closed_form_.with_tip_payload_parameters(mass));
    }
    Links links = links_;
    const int n = joint_count();
    LinkInertia<S>& last = links[n - 1];
    const Vector3 tip = (chain_.link_frame[n - 1].inverse() * chain_.tool).translation;  // in link n's frame
    const S m = last.mass + mass;
    const Vector3 com = m > S(0) ? Vector3((last.mass * last.com + mass * tip) / m) : last.com;
    last.inertia = last.inertia + last.mass * detail::point_inertia<S>(last.com - com) +
                   mass * detail::point_inertia<S>(tip - com);
    last.mass = m;
    last.com = com;
    return rebuilt(links, chain_.friction);
  }

  // All masses and inertia tensors multiplied by mass_scale > 0 (centres of mass unchanged).
  Result<Arm> with_scaled_inertia(S mass_scale) const noexcept {
    if (!detail::finite(mass_scale) || !(mass_scale > S(0)))
      return Error::make(ErrorKind::invalid_value, "mass_scale is ", mass_scale, "; must be finite and > 0");
    if (closed_) {
      if constexpr (N == 2) return two_link(closed_form_.with_scaled_inertia_parameters(mass_scale));
    }
    Links links = links_;
    for (auto& l : links) {
      l.mass *= mass_scale;
      l.inertia *= mass_scale;
    }
    return rebuilt(links, chain_.friction);
  }

  Result<Arm> with_friction(const Frictions& friction) const noexcept {
    if (closed_) {
      if constexpr (N == 2) {
        TwoLinkParameters<S> p = closed_form_.parameters();
        p.friction = friction;
        return two_link(p);
      }
    }
    return rebuilt(links_, friction);
  }

  // The same arm in another scalar type (e.g. float for an embedded controller). Not re-validated:
  // a valid double arm stays valid when rounded.
  template <class T>
  Arm<N, T> cast() const noexcept {
    typename Arm<N, T>::Links links;
    typename Arm<N, T>::Frictions fr;
    const Frictions& f = chain_.friction;
    for (int i = 0; i < joint_count(); ++i) {
      links[i].mass = T(links_[i].mass);
      links[i].com = links_[i].com.template cast<T>();
      links[i].inertia = links_[i].inertia.template cast<T>();
      fr[i] = JointFriction<T>{T(f[i].viscous), T(f[i].coulomb), T(f[i].velocity_scale)};
    }
    Arm<N, T> out(links, chain_.gravity.template cast<T>(), torque_limits_.template cast<T>(), fr);
    out.has_dh_ = has_dh_;
    for (int i = 0; i < joint_count(); ++i) {
      out.dh_[i] =
          DHParameters<T>{T(dh_[i].theta_offset), T(dh_[i].d), T(dh_[i].a), T(dh_[i].alpha), dh_[i].type};
      out.joints_[i] =
          JointPlacement<T>{joints_[i].rotation.template cast<T>(), joints_[i].translation.template cast<T>(),
                            joints_[i].axis.template cast<T>(), joints_[i].type};
    }
    out.tool_given_ = tool_given_.template cast<T>();
    out.derive();
    out.closed_ = closed_;
    out.closed_form_ = closed_form_.template cast<T>();
    return out;
  }

  // The same arm held with another compile-time joint count: Arm<kAnyJoints> from a fixed one
  // (what Python's any-count arm is made of), or back to the fixed N equal to joint_count().
  // Rebuilt from its description and validated again; a closed-form two-link arm becomes its DH
  // chain (the closed form is an Arm<2> only).
  template <int M>
  Result<Arm<M, S>> with_joint_count() const noexcept {
    const int n = joint_count();
    if (M != kAnyJoints && M != n)
      return Error::make(ErrorKind::size_mismatch, "an arm of ", n, " joints cannot be held as one of ", M);
    if (n > joint_capacity<M>)
      return Error::make(ErrorKind::limit_exceeded, "an arm of ", n, " joints exceeds the capacity ",
                         joint_capacity<M>);
    typename Arm<M, S>::Links links{};
    typename Arm<M, S>::Frictions friction{};
    typename Arm<M, S>::Vector limits(n);
    for (int i = 0; i < n; ++i) {
      links[i] = links_[i];
      friction[i] = chain_.friction[i];
      limits[i] = torque_limits_[i];
    }
    if (has_dh_) {
      typename Arm<M, S>::DHTable dh{};
      for (int i = 0; i < n; ++i) dh[i] = dh_[i];
      return Arm<M, S>::serial_chain(dh, links, chain_.gravity, limits, friction);
    }
    typename Arm<M, S>::Joints joints{};
    for (int i = 0; i < n; ++i) joints[i] = joints_[i];
    return Arm<M, S>::from_joints(joints, tool_given_, links, chain_.gravity, limits, friction);
  }

  // ---- dynamics ----------------------------------------------------------------------------

  // M(q) of eq. 1: symmetric positive definite.
  Matrix mass_matrix(const Vector& q) const noexcept {
    if constexpr (N == 2) {
      if (closed_) return closed_form_.mass_matrix(q);
    }
    Data d;
    forward_kinematics(chain_, q, d);
    return crba(chain_, d);
  }

  // B(q)[qd qd] + C(q)[qd^2] of eq. 2: Coriolis and centrifugal torques (no gravity, no friction).
  Vector coriolis_centrifugal(const Vector& q, const Vector& qd) const noexcept {
    if constexpr (N == 2) {
      if (closed_) return closed_form_.coriolis_centrifugal(q, qd);
    }
    Data d;
    forward_kinematics(chain_, q, d);
    return rnea(chain_, d, qd, Vector::Zero(joint_count()), Vector3::Zero());
  }

  // G(q) of eq. 2: the torque that holds the arm still against gravity.
  Vector gravity(const Vector& q) const noexcept {
    if constexpr (N == 2) {
      if (closed_) return closed_form_.gravity(q);
    }
    Data d;
    forward_kinematics(chain_, q, d);
    return rnea(chain_, d, Vector::Zero(joint_count()), Vector::Zero(joint_count()), -chain_.gravity);
  }

  // Joint friction torques F(qd), see JointFriction. Zero unless friction was set.
  Vector friction(const Vector& qd) const noexcept { return chain_.friction_torques(qd); }

  // N(q, qd) of eq. 1 = B[qd qd] + C[qd^2] + G + friction (friction is included; zero unless set).
  Vector nonlinear_effects(const Vector& q, const Vector& qd) const noexcept {
    if constexpr (N == 2) {
      if (closed_) return closed_form_.nonlinear_effects(q, qd);
    }
    Data d;
    forward_kinematics(chain_, q, d);
    return rnea(chain_, d, qd, Vector::Zero(joint_count()), -chain_.gravity) + friction(qd);
  }

  // tau = M(q) qdd + N(q, qd), eq. 1 (friction included).
  Vector inverse_dynamics(const Vector& q, const Vector& qd, const Vector& qdd) const noexcept {
    if constexpr (N == 2) {
      if (closed_) return closed_form_.inverse_dynamics(q, qd, qdd);
    }
    Data d;
    forward_kinematics(chain_, q, d);
    return rnea(chain_, d, qd, qdd, -chain_.gravity) + friction(qd);
  }

  // qdd = M(q)^-1 (tau - N(q, qd)), eq. 3: for a chain by LDLT of CRBA (forward_dynamics.hpp),
  // which is faster here than the articulated-body algorithm (aba.hpp) for every arm we bench
  // (bench/peer_pinocchio.cpp times both); for the closed form TwoLinkClosedForm's one pass.
  Vector forward_dynamics(const Vector& q, const Vector& qd, const Vector& tau) const noexcept {
    if constexpr (N == 2) {
      if (closed_) return closed_form_.forward_dynamics(q, qd, tau);
    }
    Data d;
    forward_kinematics(chain_, q, d);
    return forward_dynamics_ldlt(chain_, d, qd, tau);
  }

  // Whether M(q) is safely invertible: every LDLT pivot above 1e-10 of M's largest diagonal
  // entry (a singular or ill-conditioned M makes forward dynamics a meaningless huge number,
  // e.g. -1e33, rather than a NaN). For callers that want a verdict, not for the inner loop.
  bool mass_matrix_invertible(const Vector& q, S* pivot_ratio = nullptr) const noexcept {
    const Matrix m = mass_matrix(q);
    const Eigen::LDLT<Matrix> ldlt(m);
    const S scale = m.diagonal().cwiseAbs().maxCoeff();
    S smallest = ldlt.info() == Eigen::Success ? ldlt.vectorD().minCoeff() : S(0);
    const S ratio = scale > S(0) ? smallest / scale : S(0);
    if (pivot_ratio) *pivot_ratio = ratio;
    return ratio > S(1e-10) && detail::finite(ratio);
  }

  // B(q) of eq. 2 (N x N(N-1)/2): column (j,k), j < k in row-major pair order
  // (1,2), (1,3), ..., (N-1,N), multiplies qd_j qd_k.
  CoriolisMatrix coriolis_matrix(const Vector& q) const noexcept {
    const int n = joint_count();
    CoriolisMatrix b(n, n * (n - 1) / 2);
    if constexpr (kPairs != 0) {  // a fixed single joint has no pairs (and a 1 x 0 B)
      int col = 0;
      for (int j = 0; j < n; ++j)
        for (int k = j + 1; k < n; ++k) {
          const Vector hj = coriolis_centrifugal(q, Vector::Unit(n, j));
          const Vector hk = coriolis_centrifugal(q, Vector::Unit(n, k));
          const Vector hjk = coriolis_centrifugal(q, Vector::Unit(n, j) + Vector::Unit(n, k));
          b.col(col++) = hjk - hj - hk;
        }
    }
    return b;
  }

  // C(q) of eq. 2 (N x N): column j multiplies qd_j^2.
  Matrix centrifugal_matrix(const Vector& q) const noexcept {
    const int n = joint_count();
    Matrix c(n, n);
    for (int j = 0; j < n; ++j) c.col(j) = coriolis_centrifugal(q, Vector::Unit(n, j));
    return c;
  }

  S kinetic_energy(const Vector& q, const Vector& qd) const noexcept {
    return S(0.5) * qd.dot(mass_matrix(q) * qd);
  }

  // -sum_i m_i g . c_i(q): zero with every centre of mass at the base origin.
  S potential_energy(const Vector& q) const noexcept {
    Data d;
    forward_kinematics(chain_, q, d);
    return fuzzyarm::potential_energy(chain_, d);
  }

  // ---- kinematics (eqs. 5-10) --------------------------------------------------------------

  // The tool frame in the base frame; for a DH chain T_N^0 of eq. 10, the last DH frame. It is
  // the solution X(q) of the kinematic relation Psi(X, q) = 0 of eq. 4 for a serial chain.
  Pose end_effector_pose(const Vector& q) const noexcept {
    Data d;
    forward_kinematics(chain_, q, d);
    return tool_pose(chain_, d);
  }

  // out[i] = the frame of link i+1 (1-based link numbering) in the base frame, the one its
  // LinkInertia is given in: for a DH chain T_{i+1}^0, the DH frame; for from_joints, joint i's.
  void link_poses(const Vector& q, JointArray<Pose, N>& out) const noexcept {
    Data d;
    forward_kinematics(chain_, q, d);
    for (int i = 0; i < joint_count(); ++i) out[i] = link_pose(chain_, d, i);
  }

  // Geometric Jacobian of the tool frame's origin in the base frame: linear velocity in rows
  // 0-2, angular velocity in rows 3-5.
  Jacobian jacobian(const Vector& q) const noexcept {
    Data d;
    forward_kinematics(chain_, q, d);
    return tool_jacobian(chain_, d);
  }

  // ---- accessors ---------------------------------------------------------------------------
  // The joint count: N, or for kAnyJoints the count the arm was built with.
  constexpr int joint_count() const noexcept { return chain_.joint_count(); }
  const Vector& torque_limits() const noexcept { return torque_limits_; }
  bool is_closed_form() const noexcept { return closed_; }
  // Whether the arm was built from DH rows (serial_chain, two_link); dh() is meaningful only then.
  bool has_dh() const noexcept { return has_dh_; }
  const DHTable& dh() const noexcept { return dh_; }
  const DHParameters<S>& dh_row(int i) const noexcept { return dh_[i]; }
  // The links as given to the factory: each in its DH frame (serial_chain, two_link) or its joint
  // frame (from_joints).
  const Links& links() const noexcept { return links_; }
  const LinkInertia<S>& link(int i) const noexcept { return links_[i]; }
  const Vector3& gravity_vector() const noexcept { return chain_.gravity; }
  const Frictions& joint_friction() const noexcept { return chain_.friction; }
  // Meaningful only when is_closed_form().
  const TwoLinkParameters<S>& two_link_parameters() const noexcept { return closed_form_.parameters(); }
  // Meaningful only when is_closed_form() (otherwise an empty placeholder, M = 0).
  const TwoLinkClosedForm<S>& closed_form() const noexcept { return closed_form_; }
  // The chain the algorithms run on, for calling them directly (chain.hpp); for the closed form,
  // the equivalent DH chain.
  const Model& chain() const noexcept { return chain_; }

  // The chain as the algorithms hold it, for export (URDF, MuJoCo, Pinocchio): joint i's frame
  // in joint i-1's (the base's for i = 0) at q = 0, its axis the local +z; link i's inertia in
  // that frame; the tool frame in joint N's frame; the link frame (links()) in joint i's frame.
  const Transform& joint_placement(int i) const noexcept { return chain_.placement[i]; }
  JointType joint_type(int i) const noexcept { return chain_.type[i]; }
  const LinkInertia<S>& joint_inertia(int i) const noexcept { return chain_.body[i]; }
  const Transform& tool() const noexcept { return chain_.tool; }
  const Transform& link_frame(int i) const noexcept { return chain_.link_frame[i]; }

 private:
  template <int, class>
  friend class Arm;

  Arm(const Links& links, const Vector3& gravity, const Vector& limits, const Frictions& friction) noexcept
      : links_(links), torque_limits_(limits) {
    chain_.gravity = gravity;
    chain_.friction = friction;
    chain_.joints.set(static_cast<int>(limits.size()));
  }

  // Checks the description, derives the chain from it, then checks the dynamics.
  static Result<Arm> finish(Arm& arm) noexcept {
    if constexpr (N == kAnyJoints) {
      const int n = arm.joint_count();
      if (n < 1 || n > kMaxJoints)
        return Error::make(ErrorKind::limit_exceeded, "an arm has 1 to ", kMaxJoints,
                           " joints (the torque limits give the count); got ", n);
    }
    if (Status s = arm.check_description(); !s) return s.error();
    arm.derive();
    if (Status s = arm.validate(); !s) return s.error();
    return arm;
  }

  Result<Arm> rebuilt(const Links& links, const Frictions& friction) const noexcept {
    if (has_dh_) return serial_chain(dh_, links, chain_.gravity, torque_limits_, friction);
    return from_joints(joints_, tool_given_, links, chain_.gravity, torque_limits_, friction);
  }

  // A rotation taking +z to the unit vector a (normalized by stableNorm, which neither overflows
  // for an axis of 1e200 nor underflows for 1e-200): the identity for +z itself (so a chain whose axes
  // are all +z is held exactly as given), Rodrigues' formula otherwise, and for a within 90
  // degrees of -z, Rodrigues' to -a composed with a half turn about x (no division near 0).
  static Matrix3 rotation_from_z(const Vector3& a) noexcept {
    const Vector3 z = Vector3::UnitZ();
    if (a == z) return Matrix3::Identity();
    auto rodrigues = [&](const Vector3& b) {  // z to b, for b . z >= 0
      const Vector3 v = z.cross(b);
      Matrix3 k;
      k << S(0), -v[2], v[1], v[2], S(0), -v[0], -v[1], v[0], S(0);
      return Matrix3(Matrix3::Identity() + k + k * k / (S(1) + z.dot(b)));
    };
    if (a[2] >= S(0)) return rodrigues(a);
    return rodrigues(-a) * Vector3(S(1), S(-1), S(-1)).asDiagonal();
  }

  // The chain the algorithms run on, from the description (dh_ or joints_ and tool_given_).
  void derive() noexcept {
    const int n = joint_count();
    if (has_dh_) {
      // Joint i+1 moves DH frame i by Rz(q) or Tz(q) before row i+1's fixed transform (joint.hpp),
      // so the fixed transform of row i places joint i+1 and carries link i's DH frame.
      for (int i = 0; i < n; ++i) {
        const Transform fixed = dh_fixed_transform(dh_[i]);
        chain_.placement[i] = i == 0 ? Transform{} : dh_fixed_transform(dh_[i - 1]);
        chain_.type[i] = dh_[i].type;
        chain_.link_frame[i] = fixed;
      }
      chain_.tool = chain_.link_frame[n - 1];
    } else {
      // Joint i's frame is turned by A_i (A_i z = axis_i) so that it moves about its local z.
      Matrix3 previous = Matrix3::Identity();  // A_{i-1}
      for (int i = 0; i < n; ++i) {
        const JointPlacement<S>& j = joints_[i];
        const Matrix3 a = rotation_from_z(j.axis / j.axis.stableNorm());
        chain_.placement[i] =
            Transform{previous.transpose() * j.rotation * a, previous.transpose() * j.translation};
        chain_.type[i] = j.type;
        chain_.link_frame[i] = Transform{a.transpose(), Vector3::Zero()};
        previous = a;
      }
      chain_.tool = Transform{previous.transpose(), Vector3::Zero()} * tool_given_;
    }
    for (int i = 0; i < n; ++i) {
      const Transform& l = chain_.link_frame[i];
      chain_.body[i].mass = links_[i].mass;
      chain_.body[i].com = l.rotation * links_[i].com + l.translation;
      chain_.body[i].inertia = l.rotation * links_[i].inertia * l.rotation.transpose();
    }
  }

  // The equivalent DH chain: frame i at the far end of link i with x_i along the link, so the
  // centre of mass is at (lc_i - l_i, 0, 0). The link is modelled as a slender rod along x_i:
  // inertia diag(0, I_i, I_i) about its centre of mass (only the z entry acts in the plane).
  template <int M = N, std::enable_if_t<M == 2, int> = 0>
  static Arm from_two_link(const TwoLinkParameters<S>& p) noexcept {
    DHTable dh;
    dh[0] = DHParameters<S>{S(0), S(0), p.l1, S(0), JointType::Revolute};
    dh[1] = DHParameters<S>{S(0), S(0), p.l2, S(0), JointType::Revolute};
    Links links;
    links[0].mass = p.m1;
    links[0].com = Vector3(p.lc1 - p.l1, S(0), S(0));
    links[0].inertia = Vector3(S(0), p.I1, p.I1).asDiagonal();
    links[1].mass = p.m2;
    links[1].com = Vector3(p.lc2 - p.l2, S(0), S(0));
    links[1].inertia = Vector3(S(0), p.I2, p.I2).asDiagonal();
    Arm arm(links, Vector3(p.g, S(0), S(0)), p.torque_limits, p.friction);
    arm.has_dh_ = true;
    arm.dh_ = dh;
    arm.derive();
    arm.closed_ = true;
    arm.closed_form_ = TwoLinkClosedForm<S>(p);  // validated by two_link()
    return arm;
  }

  // |R^T R - I| and det R of a matrix that should be a rotation: max entry within this of I.
  static constexpr double kRotationTolerance = std::is_same<S, float>::value ? 1e-4 : 1e-8;
  static bool is_rotation(const Matrix3& r) noexcept {
    return detail::all_finite(r) &&
           (r.transpose() * r - Matrix3::Identity()).cwiseAbs().maxCoeff() <= S(kRotationTolerance) &&
           r.determinant() > S(0);
  }

  // The description (DH rows or joints and tool), before derive() uses it.
  Status check_description() const noexcept {
    const int n = joint_count();
    if (!has_dh_) {
      for (int i = 0; i < n; ++i) {
        const JointPlacement<S>& j = joints_[i];
        const int k = i + 1;
        if (!is_rotation(j.rotation))
          return Error::make(ErrorKind::invalid_value, "joint ", k,
                             " rotation is not a rotation matrix (orthonormal, det +1)");
        for (int c = 0; c < 3; ++c)
          if (!detail::finite(j.translation[c]))
            return Error::make(ErrorKind::invalid_value, "joint ", k, " translation[", c, "] is ",
                               j.translation[c]);
        if (!detail::all_finite(j.axis) || !(j.axis.stableNorm() > S(0)))
          return Error::make(ErrorKind::invalid_value, "joint ", k, " axis is (", j.axis[0], ", ", j.axis[1],
                             ", ", j.axis[2], "); must be finite and non-zero");
        if (j.type != JointType::Revolute && j.type != JointType::Prismatic)
          return Error::make(ErrorKind::invalid_value, "joint ", k, " type is ", static_cast<int>(j.type),
                             "; must be Revolute or Prismatic");
      }
      if (!is_rotation(tool_given_.rotation))
        return Error::make(ErrorKind::invalid_value,
                           "tool rotation is not a rotation matrix (orthonormal, det +1)");
      for (int c = 0; c < 3; ++c)
        if (!detail::finite(tool_given_.translation[c]))
          return Error::make(ErrorKind::invalid_value, "tool translation[", c, "] is ",
                             tool_given_.translation[c]);
      return Status::success();
    }
    for (int i = 0; i < n; ++i) {
      const DHParameters<S>& r = dh_[i];
      const int k = i + 1;
      if (!detail::finite(r.theta_offset))
        return Error::make(ErrorKind::invalid_value, "dh row ", k, " theta_offset is ", r.theta_offset);
      if (!detail::finite(r.d)) return Error::make(ErrorKind::invalid_value, "dh row ", k, " d is ", r.d);
      if (!detail::finite(r.a)) return Error::make(ErrorKind::invalid_value, "dh row ", k, " a is ", r.a);
      if (!detail::finite(r.alpha))
        return Error::make(ErrorKind::invalid_value, "dh row ", k, " alpha is ", r.alpha);
      if (r.type != JointType::Revolute && r.type != JointType::Prismatic)
        return Error::make(ErrorKind::invalid_value, "dh row ", k, " type is ", static_cast<int>(r.type),
                           "; must be Revolute or Prismatic");
    }
    return Status::success();
  }

  // Everything else, on the derived chain.
  Status validate() const noexcept {
    const int n = joint_count();
    for (int i = 0; i < n; ++i) {
      const LinkInertia<S>& l = links_[i];
      const int k = i + 1;
      if (!detail::finite(l.mass) || l.mass < S(0))
        return Error::make(ErrorKind::invalid_value, "link ", k, " mass is ", l.mass,
                           " kg; must be finite and >= 0");
      for (int c = 0; c < 3; ++c)
        if (!detail::finite(l.com[c]))
          return Error::make(ErrorKind::invalid_value, "link ", k, " com[", c, "] is ", l.com[c]);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          if (!detail::finite(l.inertia(r, c)))
            return Error::make(ErrorKind::invalid_value, "link ", k, " inertia[", r, "][", c, "] is ",
                               l.inertia(r, c));
      using std::abs;
      const S scale = l.inertia.cwiseAbs().maxCoeff();
      const S tol = S(64) * Eigen::NumTraits<S>::epsilon() * scale;
      for (int r = 0; r < 3; ++r)
        for (int c = r + 1; c < 3; ++c)
          if (abs(l.inertia(r, c) - l.inertia(c, r)) > tol)
            return Error::make(ErrorKind::invalid_value, "link ", k, " inertia is not symmetric: [", r, "][",
                               c, "] = ", l.inertia(r, c), " but [", c, "][", r, "] = ", l.inertia(c, r));
      // Positive semidefinite (not strictly definite): point masses and Corke's PUMA link 1
      // (mass 0, only the joint-axis inertia) are legitimate.
      const Eigen::SelfAdjointEigenSolver<Matrix3> eig(l.inertia, Eigen::EigenvaluesOnly);
      const S lowest = eig.eigenvalues()[0];
      if (lowest < -tol)
        return Error::make(ErrorKind::invalid_value, "link ", k,
                           " inertia is not positive semidefinite: smallest eigenvalue ", lowest, " kg m^2");
    }
    for (int c = 0; c < 3; ++c)
      if (!detail::finite(chain_.gravity[c]))
        return Error::make(ErrorKind::invalid_value, "gravity[", c, "] is ", chain_.gravity[c]);
    if (Status s = detail::check_limits_and_friction<N, S>(torque_limits_, chain_.friction); !s) return s;
    if (Status m = check_magnitudes(); !m) return m;
    // Every joint must move some inertia: M(0) positive definite.
    Data d0;
    forward_kinematics(chain_, Vector::Zero(n), d0);
    const Matrix m0 = crba(chain_, d0);
    const Eigen::LDLT<Matrix> ldlt(m0);
    const S mscale = m0.diagonal().cwiseAbs().maxCoeff();
    if (ldlt.info() != Eigen::Success || !(mscale > S(0)))
      return Error::make(ErrorKind::invalid_value, "mass matrix at q = 0 is not positive definite");
    for (int i = 0; i < n; ++i)
      if (!(ldlt.vectorD()[i] > S(64) * Eigen::NumTraits<S>::epsilon() * mscale))
        return Error::make(ErrorKind::invalid_value, "mass matrix at q = 0 is not positive definite (pivot ",
                           i + 1, " is ", ldlt.vectorD()[i], "): a joint moves no inertia");
    return Status::success();
  }

  // Every model number must be small enough that the dynamics' products of a few of them stay
  // finite: a mass of 1e300 would make M, N and the RNEA overflow to inf or NaN at run time.
  static constexpr double kMaxMagnitude = detail::max_model_magnitude<S>();

  Status check_magnitudes() const noexcept {
    using std::abs;
    auto big = [](S v) { return !(abs(static_cast<double>(v)) <= kMaxMagnitude); };
    auto say = [](const char* what, int k, S v) {
      return Error::make(ErrorKind::invalid_value, what, k, " is ", v, "; its magnitude must be at most ",
                         kMaxMagnitude, " (larger values overflow the dynamics)");
    };
    for (int i = 0; i < joint_count(); ++i) {
      if (has_dh_) {
        const DHParameters<S>& r = dh_[i];
        for (S v : {r.theta_offset, r.d, r.a, r.alpha})
          if (big(v)) return say("a parameter of dh row ", i + 1, v);
      } else if (big(joints_[i].translation.cwiseAbs().maxCoeff())) {
        return say("a translation coordinate of joint ", i + 1, joints_[i].translation.cwiseAbs().maxCoeff());
      }
      const LinkInertia<S>& l = links_[i];
      if (big(l.mass)) return say("the mass of link ", i + 1, l.mass);
      if (big(l.com.cwiseAbs().maxCoeff()))
        return say("a com coordinate of link ", i + 1, l.com.cwiseAbs().maxCoeff());
      if (big(l.inertia.cwiseAbs().maxCoeff()))
        return say("an inertia element of link ", i + 1, l.inertia.cwiseAbs().maxCoeff());
    }
    for (int c = 0; c < 3; ++c)
      if (big(chain_.gravity[c])) return say("gravity[", c, chain_.gravity[c]);
    if (!has_dh_ && big(tool_given_.translation.cwiseAbs().maxCoeff()))
      return Error::make(ErrorKind::invalid_value, "a translation coordinate of the tool is ",
                         tool_given_.translation.cwiseAbs().maxCoeff(), "; its magnitude must be at most ",
                         kMaxMagnitude);
    return Status::success();
  }

  // The description, as given (one of dh_ or joints_ + tool_given_).
  bool has_dh_ = false;
  DHTable dh_{};
  Joints joints_{};
  Transform tool_given_{};
  Links links_;
  Vector torque_limits_;
  // The chain the algorithms run on (derive(); gravity and friction set at construction).
  Model chain_{};
  // two_link(): the closed form, which the dynamics call instead of the chain.
  bool closed_ = false;
  TwoLinkClosedForm<S> closed_form_{};
};

}  // namespace fuzzyarm
