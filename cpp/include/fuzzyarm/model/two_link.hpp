// The closed-form planar two-link arm (Kelly, Santibanez, Loria, "Control of Robot Manipulators
// in Joint Space", Springer 2005, ch. 3; the Pelican of sec. 5.3): a model type of its own, with
// M, B, C and G of eq. 2 written out and eq. 3 solved in one pass. Arm<2> (arm.hpp) holds one
// when built by Arm::two_link, beside the equivalent DH chain it uses for kinematics and export.
//
// Convention: q = 0 hangs straight down, gravity points along +x of the base frame, both joints
// turn about +z.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>

#include "../core/result.hpp"
#include "chain.hpp"
#include "checks.hpp"
#include "link.hpp"

namespace fuzzyarm {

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

// The model calls a controller (control/) and the simulator (sim/) make, the same as Arm's:
// mass_matrix, coriolis_centrifugal, gravity, friction, nonlinear_effects, inverse_dynamics,
// forward_dynamics and torque_limits, so PDGravity<2, S, TwoLinkClosedForm<S>> runs on it alone.
template <class S = double>
class TwoLinkClosedForm {
 public:
  using Scalar = S;
  static constexpr int dof = 2;
  using Vector = Eigen::Matrix<S, 2, 1>;
  using Matrix = Eigen::Matrix<S, 2, 2>;

  const TwoLinkParameters<S>& parameters() const noexcept { return p_; }
  const Vector& torque_limits() const noexcept { return p_.torque_limits; }

  // The one way in: validates p (validate()) and makes the model.
  static Result<TwoLinkClosedForm> create(const TwoLinkParameters<S>& p) noexcept {
    if (Status s = validate(p); !s) return s.error();
    return TwoLinkClosedForm(p);
  }

  // Whether M(q) is positive definite for every q, and every number (torque limits and friction
  // too) finite and in range.
  static Status validate(const TwoLinkParameters<S>& p) noexcept {
    constexpr double kMax = detail::max_model_magnitude<S>();
    const char* names[] = {"m1", "m2", "l1", "l2", "lc1", "lc2", "I1", "I2", "g"};
    const S values[] = {p.m1, p.m2, p.l1, p.l2, p.lc1, p.lc2, p.I1, p.I2, p.g};
    for (int i = 0; i < 9; ++i) {
      using std::isfinite;
      if (!isfinite(values[i]))
        return Error::make(ErrorKind::invalid_value, "two_link: ", names[i], " is ", values[i],
                           "; must be finite");
      if (!(std::abs(static_cast<double>(values[i])) <= kMax))
        return Error::make(ErrorKind::invalid_value, "two_link: ", names[i], " is ", values[i],
                           "; its magnitude must be at most ", kMax,
                           " (larger values overflow the dynamics)");
    }
    if (p.m1 < S(0))
      return Error::make(ErrorKind::invalid_value, "two_link: m1 is ", p.m1, " kg; must be >= 0");
    if (p.m2 < S(0))
      return Error::make(ErrorKind::invalid_value, "two_link: m2 is ", p.m2, " kg; must be >= 0");
    if (p.I1 < S(0))
      return Error::make(ErrorKind::invalid_value, "two_link: I1 is ", p.I1, " kg m^2; must be >= 0");
    if (p.I2 < S(0))
      return Error::make(ErrorKind::invalid_value, "two_link: I2 is ", p.I2, " kg m^2; must be >= 0");
    if (!(p.l1 > S(0)))
      return Error::make(ErrorKind::invalid_value, "two_link: l1 is ", p.l1, " m; must be > 0");
    if (!(p.l2 > S(0)))
      return Error::make(ErrorKind::invalid_value, "two_link: l2 is ", p.l2, " m; must be > 0");
    // det M >= (m1 lc1^2 + I1) M22 > 0 for every q iff both factors are positive.
    if (!(p.m1 * p.lc1 * p.lc1 + p.I1 > S(0)))
      return Error::make(ErrorKind::invalid_value, "two_link: m1*lc1^2 + I1 is ", p.m1 * p.lc1 * p.lc1 + p.I1,
                         "; must be > 0 (M(q) singular)");
    if (!(p.m2 * p.lc2 * p.lc2 + p.I2 > S(0)))
      return Error::make(ErrorKind::invalid_value, "two_link: m2*lc2^2 + I2 is ", p.m2 * p.lc2 * p.lc2 + p.I2,
                         "; must be > 0 (M(q) singular)");
    return detail::check_limits_and_friction<2, S>(p.torque_limits, p.friction);
  }

  // ---- variations: exact, on the parameters -------------------------------------------------

  // A point mass at the end of link 2 (parallel-axis theorem for I2), mass >= 0.
  Result<TwoLinkClosedForm> with_tip_payload(S mass) const noexcept {
    using std::isfinite;
    if (!isfinite(mass) || mass < S(0))
      return Error::make(ErrorKind::invalid_value, "tip payload mass is ", mass,
                         " kg; must be finite and >= 0");
    return create(with_tip_payload_parameters(mass));
  }
  // Masses and inertias times mass_scale > 0.
  Result<TwoLinkClosedForm> with_scaled_inertia(S mass_scale) const noexcept {
    using std::isfinite;
    if (!isfinite(mass_scale) || !(mass_scale > S(0)))
      return Error::make(ErrorKind::invalid_value, "mass_scale is ", mass_scale, "; must be finite and > 0");
    return create(with_scaled_inertia_parameters(mass_scale));
  }

  // The parameters of those variations, unchecked (Arm checks the argument and validates).
  TwoLinkParameters<S> with_tip_payload_parameters(S mass) const noexcept {
    TwoLinkParameters<S> p = p_;
    const S m = p.m2 + mass;
    const S lc = m > S(0) ? (p.m2 * p.lc2 + mass * p.l2) / m : p.lc2;
    p.I2 = p.I2 + p.m2 * (p.lc2 - lc) * (p.lc2 - lc) + mass * (p.l2 - lc) * (p.l2 - lc);
    p.m2 = m;
    p.lc2 = lc;
    return p;
  }
  TwoLinkParameters<S> with_scaled_inertia_parameters(S mass_scale) const noexcept {
    TwoLinkParameters<S> p = p_;
    p.m1 *= mass_scale;
    p.m2 *= mass_scale;
    p.I1 *= mass_scale;
    p.I2 *= mass_scale;
    return p;
  }

  template <class T>
  TwoLinkClosedForm<T> cast() const noexcept {
    TwoLinkParameters<T> c;
    c.m1 = T(p_.m1);
    c.m2 = T(p_.m2);
    c.l1 = T(p_.l1);
    c.l2 = T(p_.l2);
    c.lc1 = T(p_.lc1);
    c.lc2 = T(p_.lc2);
    c.I1 = T(p_.I1);
    c.I2 = T(p_.I2);
    c.g = T(p_.g);
    c.torque_limits = p_.torque_limits.template cast<T>();
    for (int i = 0; i < 2; ++i)
      c.friction[i] = JointFriction<T>{T(p_.friction[i].viscous), T(p_.friction[i].coulomb),
                                       T(p_.friction[i].velocity_scale)};
    return TwoLinkClosedForm<T>(c);
  }

  // ---- dynamics -------------------------------------------------------------------------------
  // Each term is written once, as scalars from the sines and cosines it needs, so that forward
  // dynamics can share one sin/cos per joint among M, C and G (scalars, not Eigen temporaries:
  // packing them into 2-vectors made forward dynamics 27 ns instead of 14 ns per call here).

  Matrix mass_matrix(const Vector& q) const noexcept {
    using std::cos;
    const Mass c = mass_at(cos(q[1]));
    Matrix m;
    m << c.m11, c.m12, c.m12, c.m22;
    return m;
  }
  Vector coriolis_centrifugal(const Vector& q, const Vector& qd) const noexcept {
    using std::sin;
    const Pair c = coriolis_at(sin(q[1]), qd);
    return Vector(c.j1, c.j2);
  }
  Vector gravity(const Vector& q) const noexcept {
    using std::sin;
    const Pair g = gravity_at(sin(q[0]), sin(q[0] + q[1]));
    return Vector(g.j1, g.j2);
  }
  Vector friction(const Vector& qd) const noexcept {
    return Vector(friction_torque(p_.friction[0], qd[0]), friction_torque(p_.friction[1], qd[1]));
  }
  // N(q, qd) of eq. 1, friction included.
  Vector nonlinear_effects(const Vector& q, const Vector& qd) const noexcept {
    return coriolis_centrifugal(q, qd) + gravity(q) + friction(qd);
  }
  // tau = M(q) qdd + N(q, qd), eq. 1.
  Vector inverse_dynamics(const Vector& q, const Vector& qd, const Vector& qdd) const noexcept {
    return mass_matrix(q) * qdd + nonlinear_effects(q, qd);
  }

  // eq. 3 in one pass, the simulator's inner call (4 per RK4 step): one sin/cos pair per joint
  // angle, sin(q1 + q2) by the addition formula, and M = L D L^T written out for 2 x 2 (no
  // explicit inverse). M is symmetric positive definite for every parameter set validate()
  // accepts, so d1 = M11 > 0 and d2 = det M / M11 > 0 and the solve needs no pivoting.
  Vector forward_dynamics(const Vector& q, const Vector& qd, const Vector& tau) const noexcept {
    using std::cos;
    using std::sin;
    const S s1 = sin(q[0]), c1 = cos(q[0]), s2 = sin(q[1]), c2 = cos(q[1]);
    const Mass m = mass_at(c2);
    const Pair c = coriolis_at(s2, qd);
    const Pair g = gravity_at(s1, s1 * c2 + c1 * s2);
    const S r1 = tau[0] - (c.j1 + g.j1 + friction_torque(p_.friction[0], qd[0]));
    const S r2 = tau[1] - (c.j2 + g.j2 + friction_torque(p_.friction[1], qd[1]));
    const S l21 = m.m12 / m.m11;
    const S d2 = m.m22 - l21 * m.m12;
    Vector qdd;
    qdd[1] = (r2 - l21 * r1) / d2;
    qdd[0] = r1 / m.m11 - l21 * qdd[1];
    return qdd;
  }

 private:
  template <int, class>
  friend class Arm;
  template <class>
  friend class TwoLinkClosedForm;
  TwoLinkClosedForm() = default;  // M = 0: only Arm's placeholder for a chain arm
  explicit TwoLinkClosedForm(const TwoLinkParameters<S>& p) noexcept : p_(p) {}

  struct Mass {
    S m11, m12, m22;
  };
  struct Pair {
    S j1, j2;
  };  // a torque per joint
  Mass mass_at(S c2) const noexcept {
    const TwoLinkParameters<S>& p = p_;
    return {
        p.m1 * p.lc1 * p.lc1 + p.m2 * (p.l1 * p.l1 + p.lc2 * p.lc2 + S(2) * p.l1 * p.lc2 * c2) + p.I1 + p.I2,
        p.m2 * (p.lc2 * p.lc2 + p.l1 * p.lc2 * c2) + p.I2, p.m2 * p.lc2 * p.lc2 + p.I2};
  }
  // B(q)[qd qd] + C(q)[qd^2] with h = m2 l1 lc2 sin q2: B = (-2h, 0)^T, C = [[0, -h], [h, 0]].
  Pair coriolis_at(S s2, const Vector& qd) const noexcept {
    const S h = p_.m2 * p_.l1 * p_.lc2 * s2;
    return {-h * (S(2) * qd[0] * qd[1] + qd[1] * qd[1]), h * qd[0] * qd[0]};
  }
  // G(q) from sin q1 and sin(q1 + q2).
  Pair gravity_at(S s1, S s12) const noexcept {
    const TwoLinkParameters<S>& p = p_;
    return {(p.m1 * p.lc1 + p.m2 * p.l1) * p.g * s1 + p.m2 * p.lc2 * p.g * s12, p.m2 * p.lc2 * p.g * s12};
  }

  TwoLinkParameters<S> p_{};
};

}  // namespace fuzzyarm
