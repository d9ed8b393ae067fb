// The arm model: kinematics and rigid-body dynamics of a serial chain, eqs. 1-10.
//
//   M(q) qdd + N(q, qd) = tau                                 (eq. 1)
//   N(q, qd) = B(q)[qd qd] + C(q)[qd^2] + G(q) + F(qd)        (eq. 2, plus joint friction F)
//   qdd = M(q)^-1 (tau - N(q, qd))                            (eq. 3, solved by LDLT)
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
// Chains are evaluated by recursive Newton-Euler (written in base coordinates) for N, G and
// inverse dynamics and by the composite-rigid-body algorithm for M.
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
#include "dh.hpp"
#include "joint.hpp"
#include "link.hpp"

namespace fuzzyarm {

// The closed-form planar arm (Kelly, Santibanez, Loria 2005, ch. 3; the Pelican of sec. 5.3).
// Link i has length l_i, mass m_i, centre of mass at distance lc_i from joint i along the link and
// inertia I_i about an axis through its centre of mass parallel to the joint axes. g is the
// gravitational acceleration (m/s^2), acting along +x of the base frame.
template <class S = double>
struct TwoLinkParameters {
  S m1 = S(0), m2 = S(0), l1 = S(0), l2 = S(0), lc1 = S(0), lc2 = S(0), I1 = S(0), I2 = S(0);
  S g = S(9.81);
  Eigen::Matrix<S, 2, 1> torque_limits = Eigen::Matrix<S, 2, 1>::Constant(S(1));
  std::array<JointFriction<S>, 2> friction{};
};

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
// |v|^2 E - v v^T: the inertia of a unit point mass at v about the origin (parallel axis term).
template <class S>
inline Eigen::Matrix<S, 3, 3> point_inertia(const Eigen::Matrix<S, 3, 1>& v) noexcept {
  return v.squaredNorm() * Eigen::Matrix<S, 3, 3>::Identity() - v * v.transpose();
}
}  // namespace detail

template <int N, class S = double>
class Arm {
  static_assert(N >= 1, "an arm has at least one joint");
  static_assert(std::is_floating_point_v<S>, "Arm needs a floating-point scalar");

 public:
  using Scalar = S;
  static constexpr int dof = N;
  using Vector = Eigen::Matrix<S, N, 1>;
  using Matrix = Eigen::Matrix<S, N, N>;
  using Vector3 = Eigen::Matrix<S, 3, 1>;
  using Matrix3 = Eigen::Matrix<S, 3, 3>;
  using Pose = Eigen::Matrix<S, 4, 4>;
  using Jacobian = Eigen::Matrix<S, 6, N>;
  static constexpr int kPairs = N * (N - 1) / 2;
  using CoriolisMatrix = Eigen::Matrix<S, N, kPairs>;  // B(q) of eq. 2
  using DHTable = std::array<DHParameters<S>, N>;
  using Links = std::array<LinkInertia<S>, N>;
  using Frictions = std::array<JointFriction<S>, N>;
  using Joints = std::array<JointPlacement<S>, N>;
  using Transform = RigidTransform<S>;

  // ---- factories ---------------------------------------------------------------------------

  // A general standard-DH chain. gravity_in_base is the gravitational acceleration vector in the
  // base frame (e.g. (0, 0, -9.81)).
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
    const Status s = validate_two_link(p);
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
      return Error::make("tip payload mass is ", mass, " kg; must be finite and >= 0");
    if (closed_) {
      if constexpr (N == 2) {
        TwoLinkParameters<S> p = two_link_;
        const S m = p.m2 + mass;
        const S lc = m > S(0) ? (p.m2 * p.lc2 + mass * p.l2) / m : p.lc2;
        p.I2 = p.I2 + p.m2 * (p.lc2 - lc) * (p.lc2 - lc) + mass * (p.l2 - lc) * (p.l2 - lc);
        p.m2 = m;
        p.lc2 = lc;
        return two_link(p);
      }
    }
    Links links = links_;
    LinkInertia<S>& last = links[N - 1];
    const Vector3 tip = (link_frame_[N - 1].inverse() * tool_).translation;  // in link N's frame
    const S m = last.mass + mass;
    const Vector3 com = m > S(0) ? Vector3((last.mass * last.com + mass * tip) / m) : last.com;
    last.inertia = last.inertia + last.mass * detail::point_inertia<S>(last.com - com) +
                   mass * detail::point_inertia<S>(tip - com);
    last.mass = m;
    last.com = com;
    return rebuilt(links, friction_);
  }

  // All masses and inertia tensors multiplied by mass_scale > 0 (centres of mass unchanged).
  Result<Arm> with_scaled_inertia(S mass_scale) const noexcept {
    if (!detail::finite(mass_scale) || !(mass_scale > S(0)))
      return Error::make("mass_scale is ", mass_scale, "; must be finite and > 0");
    if (closed_) {
      if constexpr (N == 2) {
        TwoLinkParameters<S> p = two_link_;
        p.m1 *= mass_scale;
        p.m2 *= mass_scale;
        p.I1 *= mass_scale;
        p.I2 *= mass_scale;
        return two_link(p);
      }
    }
    Links links = links_;
    for (auto& l : links) {
      l.mass *= mass_scale;
      l.inertia *= mass_scale;
    }
    return rebuilt(links, friction_);
  }

  Result<Arm> with_friction(const Frictions& friction) const noexcept {
    if (closed_) {
      if constexpr (N == 2) {
        TwoLinkParameters<S> p = two_link_;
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
    for (int i = 0; i < N; ++i) {
      links[i].mass = T(links_[i].mass);
      links[i].com = links_[i].com.template cast<T>();
      links[i].inertia = links_[i].inertia.template cast<T>();
      fr[i] =
          JointFriction<T>{T(friction_[i].viscous), T(friction_[i].coulomb), T(friction_[i].velocity_scale)};
    }
    Arm<N, T> out(links, gravity_.template cast<T>(), torque_limits_.template cast<T>(), fr);
    out.has_dh_ = has_dh_;
    for (int i = 0; i < N; ++i) {
      out.dh_[i] =
          DHParameters<T>{T(dh_[i].theta_offset), T(dh_[i].d), T(dh_[i].a), T(dh_[i].alpha), dh_[i].type};
      out.joints_[i] =
          JointPlacement<T>{joints_[i].rotation.template cast<T>(), joints_[i].translation.template cast<T>(),
                            joints_[i].axis.template cast<T>(), joints_[i].type};
    }
    out.tool_given_ = tool_given_.template cast<T>();
    out.derive();
    out.closed_ = closed_;
    const TwoLinkParameters<S>& p = two_link_;
    TwoLinkParameters<T>& c = out.two_link_;
    c.m1 = T(p.m1);
    c.m2 = T(p.m2);
    c.l1 = T(p.l1);
    c.l2 = T(p.l2);
    c.lc1 = T(p.lc1);
    c.lc2 = T(p.lc2);
    c.I1 = T(p.I1);
    c.I2 = T(p.I2);
    c.g = T(p.g);
    c.torque_limits = p.torque_limits.template cast<T>();
    for (int i = 0; i < 2; ++i)
      c.friction[i] = JointFriction<T>{T(p.friction[i].viscous), T(p.friction[i].coulomb),
                                       T(p.friction[i].velocity_scale)};
    return out;
  }

  // ---- dynamics ----------------------------------------------------------------------------

  // M(q) of eq. 1: symmetric positive definite.
  Matrix mass_matrix(const Vector& q) const noexcept {
    if constexpr (N == 2) {
      if (closed_) return closed_mass_matrix(q);
    }
    return crba(q);
  }

  // B(q)[qd qd] + C(q)[qd^2] of eq. 2: Coriolis and centrifugal torques (no gravity, no friction).
  Vector coriolis_centrifugal(const Vector& q, const Vector& qd) const noexcept {
    if constexpr (N == 2) {
      if (closed_) return closed_coriolis(q, qd);
    }
    return rnea(q, qd, Vector::Zero(), Vector3::Zero());
  }

  // G(q) of eq. 2: the torque that holds the arm still against gravity.
  Vector gravity(const Vector& q) const noexcept {
    if constexpr (N == 2) {
      if (closed_) return closed_gravity(q);
    }
    return rnea(q, Vector::Zero(), Vector::Zero(), -gravity_);
  }

  // Joint friction torques F(qd), see JointFriction. Zero unless friction was set.
  Vector friction(const Vector& qd) const noexcept {
    Vector f;
    for (int i = 0; i < N; ++i) f[i] = friction_torque(friction_[i], qd[i]);
    return f;
  }

  // N(q, qd) of eq. 1 = B[qd qd] + C[qd^2] + G + friction (friction is included; zero unless set).
  Vector nonlinear_effects(const Vector& q, const Vector& qd) const noexcept {
    if constexpr (N == 2) {
      if (closed_) return closed_coriolis(q, qd) + closed_gravity(q) + friction(qd);
    }
    return rnea(q, qd, Vector::Zero(), -gravity_) + friction(qd);
  }

  // tau = M(q) qdd + N(q, qd), eq. 1 (friction included).
  Vector inverse_dynamics(const Vector& q, const Vector& qd, const Vector& qdd) const noexcept {
    if constexpr (N == 2) {
      if (closed_)
        return closed_mass_matrix(q) * qdd + closed_coriolis(q, qd) + closed_gravity(q) + friction(qd);
    }
    return rnea(q, qd, qdd, -gravity_) + friction(qd);
  }

  // qdd = M(q)^-1 (tau - N(q, qd)), eq. 3: for a chain by an LDLT solve (no explicit inverse),
  // computing the link frames once for M and N; for the closed form see closed_forward_dynamics.
  Vector forward_dynamics(const Vector& q, const Vector& qd, const Vector& tau) const noexcept {
    if constexpr (N == 2) {
      if (closed_) return closed_forward_dynamics(q, qd, tau);
    }
    Frames f;
    frames(q, f);
    const Matrix m = crba(f);
    const Vector rhs = tau - (rnea(f, qd, Vector::Zero(), -gravity_) + friction(qd));
    const Eigen::LDLT<Matrix> ldlt(m);
    return ldlt.solve(rhs);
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
    CoriolisMatrix b;
    if constexpr (kPairs > 0) {
      int col = 0;
      for (int j = 0; j < N; ++j)
        for (int k = j + 1; k < N; ++k) {
          const Vector hj = coriolis_centrifugal(q, Vector::Unit(j));
          const Vector hk = coriolis_centrifugal(q, Vector::Unit(k));
          const Vector hjk = coriolis_centrifugal(q, Vector::Unit(j) + Vector::Unit(k));
          b.col(col++) = hjk - hj - hk;
        }
    }
    return b;
  }

  // C(q) of eq. 2 (N x N): column j multiplies qd_j^2.
  Matrix centrifugal_matrix(const Vector& q) const noexcept {
    Matrix c;
    for (int j = 0; j < N; ++j) c.col(j) = coriolis_centrifugal(q, Vector::Unit(j));
    return c;
  }

  S kinetic_energy(const Vector& q, const Vector& qd) const noexcept {
    return S(0.5) * qd.dot(mass_matrix(q) * qd);
  }

  // -sum_i m_i g . c_i(q): zero with every centre of mass at the base origin.
  S potential_energy(const Vector& q) const noexcept {
    Frames f;
    frames(q, f);
    S u = S(0);
    for (int i = 0; i < N; ++i) u -= body_[i].mass * gravity_.dot(f.o[i] + f.R[i] * body_[i].com);
    return u;
  }

  // ---- kinematics (eqs. 5-10) --------------------------------------------------------------

  // The tool frame in the base frame; for a DH chain T_N^0 of eq. 10, the last DH frame. It is
  // the solution X(q) of the kinematic relation Psi(X, q) = 0 of eq. 4 for a serial chain.
  Pose end_effector_pose(const Vector& q) const noexcept {
    Frames f;
    frames(q, f);
    return to_pose(f.R[N - 1] * tool_.rotation, f.o[N - 1] + f.R[N - 1] * tool_.translation);
  }

  // out[i] = the frame of link i+1 (1-based link numbering) in the base frame, the one its
  // LinkInertia is given in: for a DH chain T_{i+1}^0, the DH frame; for from_joints, joint i's.
  void link_poses(const Vector& q, std::array<Pose, N>& out) const noexcept {
    Frames f;
    frames(q, f);
    for (int i = 0; i < N; ++i) {
      const Transform& l = link_frame_[i];
      out[i] = to_pose(f.R[i] * l.rotation, f.o[i] + f.R[i] * l.translation);
    }
  }

  // Geometric Jacobian of the tool frame's origin in the base frame: linear velocity in rows
  // 0-2, angular velocity in rows 3-5.
  Jacobian jacobian(const Vector& q) const noexcept {
    Frames f;
    frames(q, f);
    Jacobian j;
    const Vector3 pe = f.o[N - 1] + f.R[N - 1] * tool_.translation;
    for (int i = 0; i < N; ++i) {
      const Vector3 z = axis(f, i);
      if (type_[i] == JointType::Revolute) {
        j.template block<3, 1>(0, i) = z.cross(pe - origin(f, i));
        j.template block<3, 1>(3, i) = z;
      } else {
        j.template block<3, 1>(0, i) = z;
        j.template block<3, 1>(3, i) = Vector3::Zero();
      }
    }
    return j;
  }

  // ---- accessors ---------------------------------------------------------------------------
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
  const Vector3& gravity_vector() const noexcept { return gravity_; }
  const Frictions& joint_friction() const noexcept { return friction_; }
  // Meaningful only when is_closed_form().
  const TwoLinkParameters<S>& two_link_parameters() const noexcept { return two_link_; }

  // The chain as the algorithms hold it, for export (URDF, MuJoCo, Pinocchio): joint i's frame
  // in joint i-1's (the base's for i = 0) at q = 0, its axis the local +z; link i's inertia in
  // that frame; the tool frame in joint N's frame; the link frame (links()) in joint i's frame.
  const Transform& joint_placement(int i) const noexcept { return placement_[i]; }
  JointType joint_type(int i) const noexcept { return type_[i]; }
  const LinkInertia<S>& joint_inertia(int i) const noexcept { return body_[i]; }
  const Transform& tool() const noexcept { return tool_; }
  const Transform& link_frame(int i) const noexcept { return link_frame_[i]; }

 private:
  template <int, class>
  friend class Arm;

  struct Frames {
    std::array<Matrix3, N> R;  // R[i]: orientation of joint i's frame in the base (axis: column 2)
    std::array<Vector3, N> o;  // o[i]: origin of joint i's frame in the base (a point on its axis)
  };

  Arm(const Links& links, const Vector3& gravity, const Vector& limits, const Frictions& friction) noexcept
      : links_(links), gravity_(gravity), torque_limits_(limits), friction_(friction) {}

  // Checks the description, derives the chain from it, then checks the dynamics.
  static Result<Arm> finish(Arm& arm) noexcept {
    if (Status s = arm.check_description(); !s) return s.error();
    arm.derive();
    if (Status s = arm.validate(); !s) return s.error();
    return arm;
  }

  Result<Arm> rebuilt(const Links& links, const Frictions& friction) const noexcept {
    if (has_dh_) return serial_chain(dh_, links, gravity_, torque_limits_, friction);
    return from_joints(joints_, tool_given_, links, gravity_, torque_limits_, friction);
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
    if (has_dh_) {
      // Joint i+1 moves DH frame i by Rz(q) or Tz(q) before row i+1's fixed transform (joint.hpp),
      // so the fixed transform of row i places joint i+1 and carries link i's DH frame.
      for (int i = 0; i < N; ++i) {
        const Transform fixed = dh_fixed_transform(dh_[i]);
        placement_[i] = i == 0 ? Transform{} : dh_fixed_transform(dh_[i - 1]);
        type_[i] = dh_[i].type;
        link_frame_[i] = fixed;
      }
      tool_ = link_frame_[N - 1];
    } else {
      // Joint i's frame is turned by A_i (A_i z = axis_i) so that it moves about its local z.
      Matrix3 previous = Matrix3::Identity();  // A_{i-1}
      for (int i = 0; i < N; ++i) {
        const JointPlacement<S>& j = joints_[i];
        const Matrix3 a = rotation_from_z(j.axis / j.axis.stableNorm());
        placement_[i] =
            Transform{previous.transpose() * j.rotation * a, previous.transpose() * j.translation};
        type_[i] = j.type;
        link_frame_[i] = Transform{a.transpose(), Vector3::Zero()};
        previous = a;
      }
      tool_ = Transform{previous.transpose(), Vector3::Zero()} * tool_given_;
    }
    for (int i = 0; i < N; ++i) {
      const Transform& l = link_frame_[i];
      body_[i].mass = links_[i].mass;
      body_[i].com = l.rotation * links_[i].com + l.translation;
      body_[i].inertia = l.rotation * links_[i].inertia * l.rotation.transpose();
    }
  }

  static Pose to_pose(const Matrix3& r, const Vector3& o) noexcept {
    Pose t = Pose::Identity();
    t.template topLeftCorner<3, 3>() = r;
    t.template topRightCorner<3, 1>() = o;
    return t;
  }

  // The joint frames in the base at q: R_n^0 of eq. 8 and d_n^0 of eq. 9 for a DH chain (there
  // the product of the U V), accumulated joint by joint: the placement, then Rz(q) or Tz(q).
  void frames(const Vector& q, Frames& f) const noexcept {
    using std::cos;
    using std::sin;
    Matrix3 r = Matrix3::Identity();
    Vector3 o = Vector3::Zero();
    for (int i = 0; i < N; ++i) {
      const Transform& p = placement_[i];
      o += r * p.translation;
      const Matrix3 rp = r * p.rotation;
      if (type_[i] == JointType::Revolute) {
        const S c = cos(q[i]), s = sin(q[i]);  // r = rp Rz(q), column by column
        r.col(0) = c * rp.col(0) + s * rp.col(1);
        r.col(1) = c * rp.col(1) - s * rp.col(0);
        r.col(2) = rp.col(2);
      } else {
        r = rp;
        o += rp.col(2) * q[i];
      }
      f.R[i] = r;
      f.o[i] = o;
    }
  }
  // Joint i (0-based) moves about / along z of its own frame, through its origin.
  static Vector3 axis(const Frames& f, int i) noexcept { return f.R[i].col(2); }
  static const Vector3& origin(const Frames& f, int i) noexcept { return f.o[i]; }

  // Recursive Newton-Euler in base coordinates. base_acc is the acceleration given to the base:
  // -gravity includes gravity (the usual trick), zero leaves it out. Friction is not included.
  Vector rnea(const Vector& q, const Vector& qd, const Vector& qdd, const Vector3& base_acc) const noexcept {
    Frames f;
    frames(q, f);
    return rnea(f, qd, qdd, base_acc);
  }
  Vector rnea(const Frames& f, const Vector& qd, const Vector& qdd, const Vector3& base_acc) const noexcept {
    std::array<Vector3, N> force, moment, com;
    // w, wd: angular velocity and acceleration of link i-1; acc: acceleration of its point at o_prev.
    Vector3 w = Vector3::Zero(), wd = Vector3::Zero(), acc = base_acc, o_prev = Vector3::Zero();
    for (int i = 0; i < N; ++i) {
      const Vector3 z = axis(f, i);
      const Vector3 p = f.o[i] - o_prev;
      acc = acc + wd.cross(p) + w.cross(w.cross(p));  // link i-1's point at o_i
      if (type_[i] == JointType::Revolute) {
        wd = wd + z * qdd[i] + w.cross(z * qd[i]);
        w = w + z * qd[i];
      } else {
        acc = acc + S(2) * w.cross(z * qd[i]) + z * qdd[i];  // Coriolis and sliding terms
      }
      o_prev = f.o[i];
      const LinkInertia<S>& l = body_[i];
      const Vector3 rc = f.R[i] * l.com;
      const Vector3 acc_c = acc + wd.cross(rc) + w.cross(w.cross(rc));
      const Matrix3 iw = f.R[i] * l.inertia * f.R[i].transpose();
      force[i] = l.mass * acc_c;
      moment[i] = iw * wd + w.cross(iw * w);
      com[i] = f.o[i] + rc;
    }
    Vector tau;
    // f_next, n_next: on link i+1 from link i, the moment about o_{i+1}.
    Vector3 f_next = Vector3::Zero(), n_next = Vector3::Zero(), o_next = Vector3::Zero();
    for (int i = N - 1; i >= 0; --i) {
      const Vector3& op = origin(f, i);
      const Vector3 fi = force[i] + f_next;
      const Vector3 ni = moment[i] + (com[i] - op).cross(force[i]) + n_next + (o_next - op).cross(f_next);
      const Vector3 z = axis(f, i);
      tau[i] = type_[i] == JointType::Revolute ? z.dot(ni) : z.dot(fi);
      o_next = op;
      f_next = fi;
      n_next = ni;
    }
    return tau;
  }

  // Composite rigid bodies, accumulated from the tip about the base origin: mass, first moment
  // sum m c and second moment sum (I + m (|c|^2 E - c c^T)). Column i of M is the generalized
  // momentum of the composite i..N moved by a unit rate of joint i.
  Matrix crba(const Vector& q) const noexcept {
    Frames f;
    frames(q, f);
    return crba(f);
  }
  Matrix crba(const Frames& f) const noexcept {
    Matrix m;
    S mc = S(0);
    Vector3 hc = Vector3::Zero();
    Matrix3 jc = Matrix3::Zero();
    for (int i = N - 1; i >= 0; --i) {
      const LinkInertia<S>& l = body_[i];
      const Vector3 c = f.o[i] + f.R[i] * l.com;
      mc += l.mass;
      hc += l.mass * c;
      jc += f.R[i] * l.inertia * f.R[i].transpose() + l.mass * detail::point_inertia<S>(c);
      const Vector3 z = axis(f, i);
      Vector3 lin, ang0;  // linear momentum; angular momentum about the base origin
      if (type_[i] == JointType::Revolute) {
        const Vector3& op = origin(f, i);
        lin = z.cross(hc - mc * op);
        ang0 = jc * z - hc.cross(z.cross(op));
      } else {
        lin = mc * z;
        ang0 = hc.cross(z);
      }
      for (int j = 0; j <= i; ++j) {
        const Vector3 zj = axis(f, j);
        const S v = type_[j] == JointType::Revolute ? zj.dot(ang0 - origin(f, j).cross(lin)) : zj.dot(lin);
        m(j, i) = v;
        m(i, j) = v;
      }
    }
    return m;
  }

  // ---- the closed form of the planar two-link arm (Kelly, Santibanez, Loria 2005) -----------
  // Each term is written once, as scalars from the sines and cosines it needs, so that forward
  // dynamics can share one sin/cos per joint among M, C and G (scalars, not Eigen temporaries:
  // packing them into 2-vectors made forward dynamics 27 ns instead of 14 ns per call here).
  struct ClosedMass {
    S m11, m12, m22;
  };
  ClosedMass closed_mass_at(S c2) const noexcept {
    const TwoLinkParameters<S>& p = two_link_;
    return {
        p.m1 * p.lc1 * p.lc1 + p.m2 * (p.l1 * p.l1 + p.lc2 * p.lc2 + S(2) * p.l1 * p.lc2 * c2) + p.I1 + p.I2,
        p.m2 * (p.lc2 * p.lc2 + p.l1 * p.lc2 * c2) + p.I2, p.m2 * p.lc2 * p.lc2 + p.I2};
  }
  struct JointPair {
    S j1, j2;
  };  // a torque per joint
  // B(q)[qd qd] + C(q)[qd^2] with h = m2 l1 lc2 sin q2: B = (-2h, 0)^T, C = [[0, -h], [h, 0]].
  JointPair closed_coriolis_at(S s2, const Vector& qd) const noexcept {
    const S h = two_link_.m2 * two_link_.l1 * two_link_.lc2 * s2;
    return {-h * (S(2) * qd[0] * qd[1] + qd[1] * qd[1]), h * qd[0] * qd[0]};
  }
  // G(q) from sin q1 and sin(q1 + q2).
  JointPair closed_gravity_at(S s1, S s12) const noexcept {
    const TwoLinkParameters<S>& p = two_link_;
    return {(p.m1 * p.lc1 + p.m2 * p.l1) * p.g * s1 + p.m2 * p.lc2 * p.g * s12, p.m2 * p.lc2 * p.g * s12};
  }
  Matrix closed_mass_matrix(const Vector& q) const noexcept {
    using std::cos;
    const ClosedMass c = closed_mass_at(cos(q[1]));
    Matrix m;
    m << c.m11, c.m12, c.m12, c.m22;
    return m;
  }
  Vector closed_coriolis(const Vector& q, const Vector& qd) const noexcept {
    using std::sin;
    const JointPair c = closed_coriolis_at(sin(q[1]), qd);
    return Vector(c.j1, c.j2);
  }
  Vector closed_gravity(const Vector& q) const noexcept {
    using std::sin;
    const JointPair g = closed_gravity_at(sin(q[0]), sin(q[0] + q[1]));
    return Vector(g.j1, g.j2);
  }

  // eq. 3 for the closed form in one pass, the simulator's inner call (4 per RK4 step): one
  // sin/cos pair per joint angle, sin(q1 + q2) by the addition formula, and M = L D L^T written
  // out for 2 x 2 (no explicit inverse). M is symmetric positive definite for every parameter set
  // two_link() accepts, so d1 = M11 > 0 and d2 = det M / M11 > 0 and the solve needs no pivoting.
  Vector closed_forward_dynamics(const Vector& q, const Vector& qd, const Vector& tau) const noexcept {
    using std::cos;
    using std::sin;
    const S s1 = sin(q[0]), c1 = cos(q[0]), s2 = sin(q[1]), c2 = cos(q[1]);
    const ClosedMass m = closed_mass_at(c2);
    const JointPair c = closed_coriolis_at(s2, qd);
    const JointPair g = closed_gravity_at(s1, s1 * c2 + c1 * s2);
    const S r1 = tau[0] - (c.j1 + g.j1 + friction_torque(friction_[0], qd[0]));
    const S r2 = tau[1] - (c.j2 + g.j2 + friction_torque(friction_[1], qd[1]));
    const S l21 = m.m12 / m.m11;
    const S d2 = m.m22 - l21 * m.m12;
    Vector qdd;
    qdd[1] = (r2 - l21 * r1) / d2;
    qdd[0] = r1 / m.m11 - l21 * qdd[1];
    return qdd;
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
    arm.two_link_ = p;
    return arm;
  }

  static Status validate_two_link(const TwoLinkParameters<S>& p) noexcept {
    const char* names[] = {"m1", "m2", "l1", "l2", "lc1", "lc2", "I1", "I2", "g"};
    const S values[] = {p.m1, p.m2, p.l1, p.l2, p.lc1, p.lc2, p.I1, p.I2, p.g};
    for (int i = 0; i < 9; ++i) {
      if (!detail::finite(values[i]))
        return Error::make("two_link: ", names[i], " is ", values[i], "; must be finite");
      if (!(std::abs(static_cast<double>(values[i])) <= kMaxMagnitude))
        return Error::make("two_link: ", names[i], " is ", values[i], "; its magnitude must be at most ",
                           kMaxMagnitude, " (larger values overflow the dynamics)");
    }
    if (p.m1 < S(0)) return Error::make("two_link: m1 is ", p.m1, " kg; must be >= 0");
    if (p.m2 < S(0)) return Error::make("two_link: m2 is ", p.m2, " kg; must be >= 0");
    if (p.I1 < S(0)) return Error::make("two_link: I1 is ", p.I1, " kg m^2; must be >= 0");
    if (p.I2 < S(0)) return Error::make("two_link: I2 is ", p.I2, " kg m^2; must be >= 0");
    if (!(p.l1 > S(0))) return Error::make("two_link: l1 is ", p.l1, " m; must be > 0");
    if (!(p.l2 > S(0))) return Error::make("two_link: l2 is ", p.l2, " m; must be > 0");
    // det M >= (m1 lc1^2 + I1) M22 > 0 for every q iff both factors are positive.
    if (!(p.m1 * p.lc1 * p.lc1 + p.I1 > S(0)))
      return Error::make("two_link: m1*lc1^2 + I1 is ", p.m1 * p.lc1 * p.lc1 + p.I1,
                         "; must be > 0 (M(q) singular)");
    if (!(p.m2 * p.lc2 * p.lc2 + p.I2 > S(0)))
      return Error::make("two_link: m2*lc2^2 + I2 is ", p.m2 * p.lc2 * p.lc2 + p.I2,
                         "; must be > 0 (M(q) singular)");
    return Status::success();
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
    if (!has_dh_) {
      for (int i = 0; i < N; ++i) {
        const JointPlacement<S>& j = joints_[i];
        const int k = i + 1;
        if (!is_rotation(j.rotation))
          return Error::make("joint ", k, " rotation is not a rotation matrix (orthonormal, det +1)");
        for (int c = 0; c < 3; ++c)
          if (!detail::finite(j.translation[c]))
            return Error::make("joint ", k, " translation[", c, "] is ", j.translation[c]);
        if (!detail::all_finite(j.axis) || !(j.axis.stableNorm() > S(0)))
          return Error::make("joint ", k, " axis is (", j.axis[0], ", ", j.axis[1], ", ", j.axis[2],
                             "); must be finite and non-zero");
        if (j.type != JointType::Revolute && j.type != JointType::Prismatic)
          return Error::make("joint ", k, " type is ", static_cast<int>(j.type),
                             "; must be Revolute or Prismatic");
      }
      if (!is_rotation(tool_given_.rotation))
        return Error::make("tool rotation is not a rotation matrix (orthonormal, det +1)");
      for (int c = 0; c < 3; ++c)
        if (!detail::finite(tool_given_.translation[c]))
          return Error::make("tool translation[", c, "] is ", tool_given_.translation[c]);
      return Status::success();
    }
    for (int i = 0; i < N; ++i) {
      const DHParameters<S>& r = dh_[i];
      const int k = i + 1;
      if (!detail::finite(r.theta_offset))
        return Error::make("dh row ", k, " theta_offset is ", r.theta_offset);
      if (!detail::finite(r.d)) return Error::make("dh row ", k, " d is ", r.d);
      if (!detail::finite(r.a)) return Error::make("dh row ", k, " a is ", r.a);
      if (!detail::finite(r.alpha)) return Error::make("dh row ", k, " alpha is ", r.alpha);
      if (r.type != JointType::Revolute && r.type != JointType::Prismatic)
        return Error::make("dh row ", k, " type is ", static_cast<int>(r.type),
                           "; must be Revolute or Prismatic");
    }
    return Status::success();
  }

  // Everything else, on the derived chain.
  Status validate() const noexcept {
    for (int i = 0; i < N; ++i) {
      const LinkInertia<S>& l = links_[i];
      const int k = i + 1;
      if (!detail::finite(l.mass) || l.mass < S(0))
        return Error::make("link ", k, " mass is ", l.mass, " kg; must be finite and >= 0");
      for (int c = 0; c < 3; ++c)
        if (!detail::finite(l.com[c])) return Error::make("link ", k, " com[", c, "] is ", l.com[c]);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          if (!detail::finite(l.inertia(r, c)))
            return Error::make("link ", k, " inertia[", r, "][", c, "] is ", l.inertia(r, c));
      using std::abs;
      const S scale = l.inertia.cwiseAbs().maxCoeff();
      const S tol = S(64) * Eigen::NumTraits<S>::epsilon() * scale;
      for (int r = 0; r < 3; ++r)
        for (int c = r + 1; c < 3; ++c)
          if (abs(l.inertia(r, c) - l.inertia(c, r)) > tol)
            return Error::make("link ", k, " inertia is not symmetric: [", r, "][", c,
                               "] = ", l.inertia(r, c), " but [", c, "][", r, "] = ", l.inertia(c, r));
      // Positive semidefinite (not strictly definite): point masses and Corke's PUMA link 1
      // (mass 0, only the joint-axis inertia) are legitimate.
      const Eigen::SelfAdjointEigenSolver<Matrix3> eig(l.inertia, Eigen::EigenvaluesOnly);
      const S lowest = eig.eigenvalues()[0];
      if (lowest < -tol)
        return Error::make("link ", k, " inertia is not positive semidefinite: smallest eigenvalue ", lowest,
                           " kg m^2");
    }
    for (int c = 0; c < 3; ++c)
      if (!detail::finite(gravity_[c])) return Error::make("gravity[", c, "] is ", gravity_[c]);
    for (int i = 0; i < N; ++i)
      if (!detail::finite(torque_limits_[i]) || !(torque_limits_[i] > S(0)))
        return Error::make("torque limit of joint ", i + 1, " is ", torque_limits_[i],
                           "; must be finite and > 0");
    for (int i = 0; i < N; ++i) {
      const JointFriction<S>& fr = friction_[i];
      if (!detail::finite(fr.viscous) || fr.viscous < S(0))
        return Error::make("friction of joint ", i + 1, ": viscous is ", fr.viscous,
                           "; must be finite and >= 0");
      if (!detail::finite(fr.coulomb) || fr.coulomb < S(0))
        return Error::make("friction of joint ", i + 1, ": coulomb is ", fr.coulomb,
                           "; must be finite and >= 0");
      if (!detail::finite(fr.velocity_scale) || !(fr.velocity_scale > S(0)))
        return Error::make("friction of joint ", i + 1, ": velocity_scale is ", fr.velocity_scale,
                           "; must be finite and > 0");
    }
    if (Status m = check_magnitudes(); !m) return m;
    // Every joint must move some inertia: M(0) positive definite.
    const Matrix m0 = crba(Vector::Zero());
    const Eigen::LDLT<Matrix> ldlt(m0);
    const S mscale = m0.diagonal().cwiseAbs().maxCoeff();
    if (ldlt.info() != Eigen::Success || !(mscale > S(0)))
      return Error::make("mass matrix at q = 0 is not positive definite");
    for (int i = 0; i < N; ++i)
      if (!(ldlt.vectorD()[i] > S(64) * Eigen::NumTraits<S>::epsilon() * mscale))
        return Error::make("mass matrix at q = 0 is not positive definite (pivot ", i + 1, " is ",
                           ldlt.vectorD()[i], "): a joint moves no inertia");
    return Status::success();
  }

  // Every model number must be small enough that the dynamics' products of a few of them stay
  // finite: a mass of 1e300 would make M, N and the RNEA overflow to inf or NaN at run time.
  static constexpr double kMaxMagnitude = std::is_same<S, float>::value ? 1e15 : 1e100;

  Status check_magnitudes() const noexcept {
    using std::abs;
    auto big = [](S v) { return !(abs(static_cast<double>(v)) <= kMaxMagnitude); };
    auto say = [](const char* what, int k, S v) {
      return Error::make(what, k, " is ", v, "; its magnitude must be at most ", kMaxMagnitude,
                         " (larger values overflow the dynamics)");
    };
    for (int i = 0; i < N; ++i) {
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
      if (big(torque_limits_[i])) return say("the torque limit of joint ", i + 1, torque_limits_[i]);
      const JointFriction<S>& fr = friction_[i];
      for (S v : {fr.viscous, fr.coulomb, fr.velocity_scale})
        if (big(v)) return say("a friction parameter of joint ", i + 1, v);
    }
    for (int c = 0; c < 3; ++c)
      if (big(gravity_[c])) return say("gravity[", c, gravity_[c]);
    if (!has_dh_ && big(tool_given_.translation.cwiseAbs().maxCoeff()))
      return Error::make("a translation coordinate of the tool is ",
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
  Vector3 gravity_;
  Vector torque_limits_;
  Frictions friction_;
  bool closed_ = false;
  TwoLinkParameters<S> two_link_{};
  // The chain the algorithms run on (derive()).
  std::array<Transform, N> placement_{};
  std::array<JointType, N> type_{};
  std::array<Transform, N> link_frame_{};
  Transform tool_{};
  Links body_{};
};

}  // namespace fuzzyarm
