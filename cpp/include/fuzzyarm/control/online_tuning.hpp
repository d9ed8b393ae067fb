// Online gain tuning of the paper's eq. 30, with a bounded default.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "../core/joint_count.hpp"
#include "../core/result.hpp"

namespace fuzzyarm {

// How alpha (the gain updating factor of eq. 30) is formed from s = K e + de_f + (K^2/2) I.
enum class TuningMode {
  Bounded,  // alpha = min(alpha_max, 1 + gamma |s|): gains grow with the error, nominal at rest
  Literal,  // alpha = s exactly as printed in eq. 30: alpha -> 0 at rest and changes sign with e,
            // which removes the PD action at the target and can flip the feedback sign;
            // kept so the paper's form can be simulated and compared
  Off,      // alpha = 1
};

inline const char* to_string(TuningMode m) noexcept {
  switch (m) {
    case TuningMode::Bounded:
      return "bounded";
    case TuningMode::Literal:
      return "literal";
    case TuningMode::Off:
      return "off";
  }
  return "?";
}

template <int N, class S = double>
class OnlineGainTuner {
 public:
  using Vector = JointVector<S, N>;

  struct Params {
    TuningMode mode = TuningMode::Bounded;
    Vector K = every_joint<Vector>(S(5));        // eq. 30's K [1/s]
    Vector gamma = every_joint<Vector>(S(0.2));  // sensitivity of alpha to |s| [s/rad]
    S alpha_max = S(2);                          // upper bound of alpha in Bounded mode
    // Bound on I = Ts * sum(e) [rad s]. The paper's plain sum of e would be 1/Ts = 1000 times
    // larger at 1 kHz; we integrate in time and clamp the integral against windup.
    Vector integral_limit = every_joint<Vector>(S(0.5));

    Status fit_joint_count(int n) noexcept {
      return first_error(fuzzyarm::fit_joint_count(K, n, "tuning K"),
                         fuzzyarm::fit_joint_count(gamma, n, "tuning gamma"),
                         fuzzyarm::fit_joint_count(integral_limit, n, "tuning integral_limit"));
    }
  };

  struct Step {
    Vector alpha;
    Vector integral;  // candidate integral, committed with commit()
  };

  OnlineGainTuner() = default;

  static Result<OnlineGainTuner> create(const Params& p, double Ts) noexcept {
    if (!(Ts > 0) || !std::isfinite(Ts))
      return Error::make(ErrorKind::invalid_value, "sample time Ts must be positive and finite, got ", Ts);
    // The joint count: N, or (run-time count) K's size; Params::fit_joint_count sizes them all.
    const int n = static_cast<int>(p.K.size());
    if (Status s = check_joint_count<N>(n); !s) return s.error();
    if (p.gamma.size() != n || p.integral_limit.size() != n)
      return Error::make(ErrorKind::size_mismatch, "tuning gamma and integral_limit must have K's ", n,
                         " values");
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(static_cast<double>(p.K[i])) || p.K[i] < 0)
        return Error::make(ErrorKind::invalid_value, "tuning K[", i, "] must be finite and >= 0, got ",
                           static_cast<double>(p.K[i]));
      if (!std::isfinite(static_cast<double>(p.gamma[i])) || p.gamma[i] < 0)
        return Error::make(ErrorKind::invalid_value, "tuning gamma[", i, "] must be finite and >= 0, got ",
                           static_cast<double>(p.gamma[i]));
      if (!(p.integral_limit[i] > 0) || !std::isfinite(static_cast<double>(p.integral_limit[i])))
        return Error::make(ErrorKind::invalid_value, "tuning integral_limit[", i,
                           "] must be positive and finite, got ", static_cast<double>(p.integral_limit[i]));
    }
    if (!(p.alpha_max >= 1) || !std::isfinite(static_cast<double>(p.alpha_max)))
      return Error::make(ErrorKind::invalid_value, "tuning alpha_max must be finite and >= 1, got ",
                         static_cast<double>(p.alpha_max));
    OnlineGainTuner t;
    t.params_ = p;
    t.Ts_ = static_cast<S>(Ts);
    t.integral_ = Vector::Zero(n);
    return t;
  }

  void reset() noexcept { integral_.setZero(); }

  // eq. 30 for the error e and its boundary derivative de_f; nothing is committed.
  Step peek(const Vector& e, const Vector& de_f) const noexcept {
    Step out;
    out.integral = (integral_ + Ts_ * e).cwiseMax(-params_.integral_limit).cwiseMin(params_.integral_limit);
    switch (params_.mode) {
      case TuningMode::Off:
        out.alpha.setOnes(e.size());
        break;
      case TuningMode::Literal:
        out.alpha = surface(e, de_f, out.integral);
        break;
      case TuningMode::Bounded:
        out.alpha =
            (Vector::Ones(e.size()) + params_.gamma.cwiseProduct(surface(e, de_f, out.integral).cwiseAbs()))
                .cwiseMin(Vector::Constant(e.size(), params_.alpha_max));
        break;
    }
    return out;
  }
  void commit(const Step& s) noexcept { integral_ = s.integral; }

  // s = K e + de_f + (K^2 / 2) I   (eq. 30)
  Vector surface(const Vector& e, const Vector& de_f, const Vector& integral) const noexcept {
    return (params_.K.cwiseProduct(e) + de_f +
            (params_.K.cwiseProduct(params_.K) * S(0.5)).cwiseProduct(integral));
  }

  const Params& params() const noexcept { return params_; }
  const Vector& integral() const noexcept { return integral_; }

 private:
  Params params_;
  S Ts_ = S(0.001);
  Vector integral_ = zero_vector<Vector>();
};

}  // namespace fuzzyarm
