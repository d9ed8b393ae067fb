// The update() skeleton every controller shares (CRTP, no virtual call per step):
// reject bad samples, compute a candidate torque and candidate internal state, and commit
// that state only when the torque is finite, so a bad sample never enters a filter,
// integrator or tuning state.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "../core/result.hpp"
#include "safety.hpp"
#include "types.hpp"

namespace fuzzyarm {

// Settings every controller has.
template <int N, class S = double>
struct ControllerSettings {
  double Ts = 1e-3;          // sample time [s]
  int max_hold_cycles = 10;  // bad samples in a row before zero torque and a latched fault
  PlausibilityBounds<N, S> plausibility{};  // a finite measurement beyond these is a bad sample
};

// Kelly, Santibanez and Loria's derivative gains for the Pelican, Kv = diag(7, 3) N m s/rad,
// shared by PDGravity and ModifiedPDGravity; for N != 2 every joint gets 7.
template <int N, class S>
Eigen::Matrix<S, N, 1> kelly_derivative_gains() noexcept {
  Eigen::Matrix<S, N, 1> kv = Eigen::Matrix<S, N, 1>::Constant(S(7));
  if constexpr (N == 2) kv[1] = S(3);
  return kv;
}

template <class Derived, int N, class S>
class ControllerBase {
 public:
  using Vector = Eigen::Matrix<S, N, 1>;
  using Matrix = Eigen::Matrix<S, N, N>;
  using State = ArmState<N, S>;
  using Reference = JointReference<N, S>;

  // One control step. noexcept, allocation-free, never returns a non-finite torque.
  Vector update(const State& x, const Reference& r) noexcept {
    status_ = ControlStatus{};
    if (safety_.latched() || !all_finite<N, S>(x, r) || !safety_.plausible(x, status_))
      return safety_.reject(status_);
    typename Derived::Pending pending;
    const Vector raw = self().compute(x, r, pending);
    if (!all_finite<N, S>(raw)) return safety_.reject(status_);
    self().commit(pending);
    safety_.remember(x);
    primed_ = true;
    return safety_.accept(raw, status_);
  }

  // Clears every internal state and the latched fault. The state argument is the arm's
  // state at the restart; filters take their previous error from the first update, so a
  // step in the reference does not kick.
  void reset(const State& x = State{}) noexcept {
    (void)x;
    safety_.reset();
    status_ = ControlStatus{};
    primed_ = false;
    self().reset_internal();
  }

  const ControlStatus& status() const noexcept { return status_; }
  double sample_time() const noexcept { return Ts_; }
  const Vector& torque_limits() const noexcept { return safety_.limits(); }
  const PlausibilityBounds<N, S>& plausibility_bounds() const noexcept { return safety_.plausibility_bounds(); }

 protected:
  Status configure_base(const Vector& torque_limits, const ControllerSettings<N, S>& settings) noexcept {
    if (!(settings.Ts > 0) || !std::isfinite(settings.Ts))
      return Error::make("sample time Ts must be positive and finite, got ", settings.Ts);
    auto safety = SafetyStage<N, S>::create(torque_limits, settings.max_hold_cycles, settings.plausibility, settings.Ts);
    if (!safety) return safety.error();
    safety_ = *safety;
    Ts_ = settings.Ts;
    return Status::success();
  }

  Derived& self() noexcept { return static_cast<Derived&>(*this); }

  SafetyStage<N, S> safety_;
  ControlStatus status_;
  double Ts_ = 1e-3;
  bool primed_ = false;  // false until the first accepted sample after reset
};

}  // namespace fuzzyarm
