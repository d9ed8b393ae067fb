// The paper's "boundary derivative" (eq. 24): de_f = Kf s / (100 s + A) e, per joint.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "../core/joint_count.hpp"
#include "../core/result.hpp"

namespace fuzzyarm {

enum class Discretization { Tustin, BackwardEuler, ZeroOrderHold };

inline const char* to_string(Discretization d) noexcept {
  switch (d) {
    case Discretization::Tustin:
      return "tustin";
    case Discretization::BackwardEuler:
      return "backward_euler";
    case Discretization::ZeroOrderHold:
      return "zoh";
  }
  return "?";
}

// First-order difference equation y[k] = b0 e[k] + b1 e[k-1] - a1 y[k-1] (a0 normalized to 1).
template <class S>
struct FirstOrderSection {
  S b0 = 0, b1 = 0, a1 = 0;
};

// Coefficients of H(s) = Kf s / (100 s + A) sampled at Ts.
// With Kf = A the low-frequency gain is a true derivative (H(s) ~ s for s << A/100)
// and the pole sits at A/100 rad/s.
template <class S>
FirstOrderSection<S> boundary_derivative_section(double Kf, double A, double Ts,
                                                 Discretization method) noexcept {
  double b0 = 0, b1 = 0, a0 = 1, a1 = 0;
  switch (method) {
    case Discretization::Tustin:  // s = (2/Ts)(z-1)/(z+1)
      b0 = 2 * Kf;
      b1 = -2 * Kf;
      a0 = 200 + A * Ts;
      a1 = A * Ts - 200;
      break;
    case Discretization::BackwardEuler:  // s = (1 - z^-1)/Ts
      b0 = Kf;
      b1 = -Kf;
      a0 = 100 + A * Ts;
      a1 = -100;
      break;
    case Discretization::ZeroOrderHold:  // (1 - z^-1) Z{H(s)/s}: H(s)/s = (Kf/100) / (s + A/100)
      b0 = Kf / 100;
      b1 = -Kf / 100;
      a0 = 1;
      a1 = -std::exp(-A / 100 * Ts);
      break;
  }
  return {static_cast<S>(b0 / a0), static_cast<S>(b1 / a0), static_cast<S>(a1 / a0)};
}

// Per-joint boundary-derivative filter. update() is noexcept and allocation-free.
template <int N, class S = double>
class BoundaryDerivative {
 public:
  using Vector = JointVector<S, N>;

  struct Params {
    Vector A = every_joint<Vector>(S(20000));   // eq. 24's A; pole at A/100 rad/s
    Vector Kf = every_joint<Vector>(S(20000));  // eq. 24's K; Kf = A makes it a unit-gain derivative
    Discretization method = Discretization::Tustin;
    // false (default): reset() primes the filter with the current error, so the step in q_d
    // at t = 0 does not kick. true: the filter starts from rest (previous error 0), as a
    // Simulink transfer-function block with zero initial state sees the step: a kick of
    // b0 e(0) on the first sample.
    bool kick_on_reset = false;

    Status fit_joint_count(int n) noexcept {
      return first_error(fuzzyarm::fit_joint_count(A, n, "boundary derivative A"),
                         fuzzyarm::fit_joint_count(Kf, n, "boundary derivative Kf"));
    }
  };

  BoundaryDerivative() = default;  // zero coefficients until configured by create()

  static Result<BoundaryDerivative> create(const Params& p, double Ts) noexcept {
    if (!(Ts > 0) || !std::isfinite(Ts))
      return Error::make(ErrorKind::invalid_value, "sample time Ts must be positive and finite, got ", Ts);
    // The joint count: N, or (run-time count) A's size; Params::fit_joint_count sizes both.
    const int n = static_cast<int>(p.A.size());
    if (Status s = check_joint_count<N>(n); !s) return s.error();
    if (p.Kf.size() != n)
      return Error::make(ErrorKind::size_mismatch, "boundary derivative Kf has ",
                         static_cast<int>(p.Kf.size()), " values, A has ", n);
    for (int i = 0; i < n; ++i) {
      const double A = static_cast<double>(p.A[i]), Kf = static_cast<double>(p.Kf[i]);
      if (!(A > 0) || !std::isfinite(A))
        return Error::make(ErrorKind::invalid_value, "boundary derivative A[", i,
                           "] must be positive and finite, got ", A);
      if (!std::isfinite(Kf) || Kf < 0)
        return Error::make(ErrorKind::invalid_value, "boundary derivative Kf[", i,
                           "] must be finite and >= 0, got ", Kf);
    }
    BoundaryDerivative f;
    f.params_ = p;
    f.b0_ = f.b1_ = f.a1_ = f.e_prev_ = f.y_prev_ = Vector::Zero(n);
    for (int i = 0; i < n; ++i) {
      const auto sec = boundary_derivative_section<S>(static_cast<double>(p.Kf[i]),
                                                      static_cast<double>(p.A[i]), Ts, p.method);
      f.b0_[i] = sec.b0;
      f.b1_[i] = sec.b1;
      f.a1_[i] = sec.a1;
    }
    return f;
  }

  // The previous error is taken equal to the current one, so a step in q_d does not kick
  // (unless params.kick_on_reset: then it is zero, as for a filter starting from rest).
  void reset(const Vector& e) noexcept {
    e_prev_ = params_.kick_on_reset ? Vector::Zero(e.size()) : e;
    y_prev_.setZero();
  }

  // The filtered derivative this sample would give, without committing it (the controllers
  // commit state only once the whole torque is known to be finite).
  Vector peek(const Vector& e) const noexcept {
    return (b0_.array() * e.array() + b1_.array() * e_prev_.array() - a1_.array() * y_prev_.array()).matrix();
  }
  void commit(const Vector& e, const Vector& y) noexcept {
    e_prev_ = e;
    y_prev_ = y;
  }
  Vector update(const Vector& e) noexcept {
    const Vector y = peek(e);
    commit(e, y);
    return y;
  }

  const Params& params() const noexcept { return params_; }
  FirstOrderSection<S> section(int joint) const noexcept { return {b0_[joint], b1_[joint], a1_[joint]}; }

 private:
  Params params_;
  Vector b0_ = zero_vector<Vector>(), b1_ = zero_vector<Vector>(), a1_ = zero_vector<Vector>();
  Vector e_prev_ = zero_vector<Vector>(), y_prev_ = zero_vector<Vector>();
};

}  // namespace fuzzyarm
