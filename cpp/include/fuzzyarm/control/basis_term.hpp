// The fuzzy term of eq. 26 as an estimate of B + C (eqs. 27-29): a fuzzy basis-function expansion
// (fuzzy/basis.hpp) of the measured state, tau_fuzzy = Theta zeta(x), x chosen from (q, qd), with
// an optional adaptive law for Theta.
//
// Adaptation (off unless gamma > 0), per joint i and firing rule r, once per accepted sample:
//
//   theta_i,r <- clamp(theta_i,r + Ts gamma zeta_r(x) s_i, -bound, bound),   s = de_f + lambda e
//
// with e = q_d - q (our error sign: s > 0 when the arm lags, so the torque the law adds pushes
// it on; the textbook law -Gamma zeta s is written for e = q - q_d). The clamp is the projection
// onto the box |theta| <= bound, so Theta cannot drift; no update while |s_i| <= dead_zone, so
// noise alone does not move it. reset() restores the Theta the term was configured with.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "../core/joint_count.hpp"
#include "../core/result.hpp"
#include "../fuzzy/basis.hpp"

namespace fuzzyarm {

template <class S>
struct BasisAdaptation {
  S gamma = S(0);      // adaptation gain [N m / (rad/s) / s]; 0: off (Theta fixed)
  S bound = S(100);    // |theta| <= bound [N m] (projection)
  S dead_zone = S(0);  // no update while |s_i| <= dead_zone [rad/s]
};

template <int N, class S = double>
class BasisTerm {
 public:
  using Vector = JointVector<S, N>;

  // One step's firing rules and activations, kept for the adaptation at commit.
  struct Activations {
    std::int32_t rule[fuzzy::kMaxBasisFiring];
    S zeta[fuzzy::kMaxBasisFiring];
    int count = 0;
  };

  // source[k] names input k: j in [0, N) is q_j, N + j is qd_j (0-based joints).
  static Result<BasisTerm> make(const fuzzy::BasisExpansion<S>& expansion, const std::int32_t* source,
                                int count, const BasisAdaptation<S>& adaptation = {}) {
    // The joint count: N, or (run-time count) the expansion's outputs.
    const int n = expansion.num_outputs();
    if (N != kAnyJoints && n != N)
      return Error::make(ErrorKind::size_mismatch, "basis term: the expansion has ", n,
                         " outputs; the arm has ", N, " joints");
    if (Status s = check_joint_count<N>(n); !s)
      return Error::make(s.error().kind(), "basis term: ", s.error().message());
    if (count != expansion.num_inputs())
      return Error::make(ErrorKind::size_mismatch, "basis term: ", count,
                         " input sources for an expansion of ", expansion.num_inputs(), " inputs");
    BasisTerm t;
    for (int k = 0; k < count; ++k) {
      if (source[k] < 0 || source[k] >= 2 * n)
        return Error::make(ErrorKind::invalid_value, "basis term: input source ", k, " is ", source[k],
                           "; must be in [0, ", 2 * n, ") (q_j: j, qd_j: N + j)");
      t.source_[static_cast<std::size_t>(k)] = source[k];
    }
    if (!(std::isfinite(static_cast<double>(adaptation.gamma)) && adaptation.gamma >= S(0)))
      return Error::make(ErrorKind::invalid_value, "basis term: gamma is ",
                         static_cast<double>(adaptation.gamma), "; must be >= 0");
    if (!(std::isfinite(static_cast<double>(adaptation.bound)) && adaptation.bound > S(0)))
      return Error::make(ErrorKind::invalid_value, "basis term: bound is ",
                         static_cast<double>(adaptation.bound), "; must be > 0");
    if (!(std::isfinite(static_cast<double>(adaptation.dead_zone)) && adaptation.dead_zone >= S(0)))
      return Error::make(ErrorKind::invalid_value, "basis term: dead_zone is ",
                         static_cast<double>(adaptation.dead_zone), "; must be >= 0");
    // The bound is the adaptation's projection set: a fixed Theta (gamma = 0) is not held to it.
    for (const S v : expansion.theta())
      if (adaptation.gamma > S(0) &&
          std::fabs(static_cast<double>(v)) > static_cast<double>(adaptation.bound))
        return Error::make(ErrorKind::invalid_value, "basis term: a consequent is ", static_cast<double>(v),
                           ", beyond the bound ", static_cast<double>(adaptation.bound));
    t.expansion_ = expansion;
    t.initial_theta_ = expansion.theta();
    t.count_ = count;
    t.joints_.set(n);
    t.adaptation_ = adaptation;
    return t;
  }

  // tau_fuzzy = Theta zeta(x) (eqs. 27-28) at the measured state; act keeps what fired.
  Vector evaluate(const Vector& q, const Vector& qd, Activations& act) const noexcept {
    S x[fuzzy::kMaxBasisInputs];
    for (int k = 0; k < count_; ++k) {
      const std::int32_t s = source_[static_cast<std::size_t>(k)];
      x[k] = s < joint_count() ? q[s] : qd[s - joint_count()];
    }
    const fuzzy::BasisView<S> v = expansion_.view();
    act.count = fuzzy::basis_activations(v, x, act.rule, act.zeta);
    Vector tau(joint_count());
    fuzzy::basis_weighted_sum(v, act.rule, act.zeta, act.count, tau.data());  // n_out == N (make)
    return tau;
  }

  // The adaptive law above for one accepted sample (allocation-free: Theta is updated in place).
  void adapt(const Activations& act, const Vector& s, S Ts) noexcept {
    if (!(adaptation_.gamma > S(0))) return;
    S* theta = expansion_.theta_data();
    const long rules = expansion_.num_rules();
    for (int i = 0; i < joint_count(); ++i) {
      if (!(std::fabs(s[i]) > adaptation_.dead_zone)) continue;
      const S rate = Ts * adaptation_.gamma * s[i];
      for (int r = 0; r < act.count; ++r) {
        S& th = theta[static_cast<long>(i) * rules + act.rule[r]];
        th += rate * act.zeta[r];
        th = th > adaptation_.bound ? adaptation_.bound : (th < -adaptation_.bound ? -adaptation_.bound : th);
      }
    }
  }

  void reset() noexcept { std::copy(initial_theta_.begin(), initial_theta_.end(), expansion_.theta_data()); }

  const fuzzy::BasisExpansion<S>& expansion() const noexcept { return expansion_; }
  int num_inputs() const noexcept { return count_; }
  int joint_count() const noexcept { return joints_.value(); }
  std::int32_t source(int k) const noexcept { return source_[static_cast<std::size_t>(k)]; }
  const BasisAdaptation<S>& adaptation() const noexcept { return adaptation_; }

 private:
  fuzzy::BasisExpansion<S> expansion_;
  std::vector<S> initial_theta_;
  std::array<std::int32_t, fuzzy::kMaxBasisInputs> source_{};
  int count_ = 0;
  JointCount<N> joints_{};
  BasisAdaptation<S> adaptation_{};
};

}  // namespace fuzzyarm
