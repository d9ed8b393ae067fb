// The output stage every controller shares: input checks, torque saturation and the
// bad-measurement policy (hold the last valid torque, then zero and latch). A measurement is
// bad when it is not finite or, the plausibility stage, when it is finite but beyond its
// per-joint bounds (an encoder glitch): either way it never reaches filter or tuner state.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>

#include "../core/joint_count.hpp"
#include "../core/result.hpp"
#include "types.hpp"

namespace fuzzyarm {

template <int N, class S>
bool all_finite(const JointVector<S, N>& v) noexcept {
  for (int i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

template <int N, class S>
bool all_finite(const ArmState<N, S>& x, const JointReference<N, S>& r) noexcept {
  return all_finite<N, S>(x.q) && all_finite<N, S>(x.qd) && all_finite<N, S>(r.q) && all_finite<N, S>(r.qd) &&
         all_finite<N, S>(r.qdd);
}

// Checks a gain vector once, at construction.
template <int N, class S>
Status check_gain(const JointVector<S, N>& v, const char* name, bool allow_zero = true) noexcept {
  for (int i = 0; i < v.size(); ++i) {
    const double x = static_cast<double>(v[i]);
    if (!std::isfinite(x) || x < 0 || (!allow_zero && x == 0))
      return Error::make(ErrorKind::invalid_value, name, "[", i, "] must be finite and ",
                         allow_zero ? ">= 0" : "> 0", ", got ", x);
  }
  return Status::success();
}

// Per-joint bounds a measurement must meet to be used. The Arm model holds no joint travel
// or speed limits, so the defaults are bounds no arm reaches in service: |q| <= 100 rad
// (16 turns), |qd| <= 1000 rad/s (the simulator's divergence limit), a position change between
// samples of at most max_velocity * Ts (what the velocity bound allows), and any velocity
// change (velocity_step = 2 * velocity). +inf switches a check off.
template <int N, class S = double>
struct PlausibilityBounds {
  using Vector = JointVector<S, N>;
  Vector position = every_joint<Vector>(S(100));        // [rad]
  Vector velocity = every_joint<Vector>(S(1000));       // [rad/s]
  Vector position_step = every_joint<Vector>(S(-1));    // [rad] per sample; < 0: velocity * Ts
  Vector velocity_step = every_joint<Vector>(S(2000));  // [rad/s] per sample

  Status fit_joint_count(int n) noexcept {
    return first_error(fuzzyarm::fit_joint_count(position, n, "max_position"),
                       fuzzyarm::fit_joint_count(velocity, n, "max_velocity"),
                       fuzzyarm::fit_joint_count(position_step, n, "max_position_step"),
                       fuzzyarm::fit_joint_count(velocity_step, n, "max_velocity_step"));
  }
};

template <int N, class S = double>
class SafetyStage {
 public:
  using Vector = JointVector<S, N>;

  SafetyStage() = default;

  static Result<SafetyStage> create(const Vector& torque_limits, int max_hold_cycles,
                                    const PlausibilityBounds<N, S>& bounds = {}, double Ts = 1e-3) noexcept {
    const int n = static_cast<int>(torque_limits.size());
    if (Status s = check_joint_count<N>(n); !s) return s.error();
    for (int i = 0; i < n; ++i)
      if (!(torque_limits[i] > 0) || !std::isfinite(static_cast<double>(torque_limits[i])))
        return Error::make(ErrorKind::invalid_value, "torque limit [", i,
                           "] must be positive and finite, got ", static_cast<double>(torque_limits[i]));
    if (max_hold_cycles < 1)
      return Error::make(ErrorKind::invalid_value, "max_hold_cycles must be >= 1, got ", max_hold_cycles);
    SafetyStage s;
    s.limits_ = torque_limits;
    s.max_hold_cycles_ = max_hold_cycles;
    s.bounds_ = bounds;
    if (Status fit = s.bounds_.fit_joint_count(n); !fit) return fit.error();
    s.last_ = Vector::Zero(n);
    s.last_q_ = Vector::Zero(n);
    s.last_qd_ = Vector::Zero(n);
    for (int i = 0; i < n; ++i) {
      if (s.bounds_.position_step[i] < S(0))
        s.bounds_.position_step[i] = static_cast<S>(s.bounds_.velocity[i] * Ts);
      const S* fields[4] = {&s.bounds_.position[i], &s.bounds_.velocity[i], &s.bounds_.position_step[i],
                            &s.bounds_.velocity_step[i]};
      const char* names[4] = {"max_position", "max_velocity", "max_position_step", "max_velocity_step"};
      for (int f = 0; f < 4; ++f)
        if (!(*fields[f] > S(0)))  // NaN fails too; +inf is allowed (check off)
          return Error::make(ErrorKind::invalid_value, names[f], "[", i,
                             "] must be > 0 (inf: no check), got ", static_cast<double>(*fields[f]));
    }
    return s;
  }

  void reset() noexcept {
    last_.setZero();
    bad_ = 0;
    latched_ = false;
    has_measurement_ = false;
  }

  const PlausibilityBounds<N, S>& plausibility_bounds() const noexcept { return bounds_; }

  // The plausibility stage, on a finite measurement: false (and the check and joint in
  // `status`) when a joint is beyond its bounds or moved too far since the last accepted
  // sample. A rejected sample is not remembered, so a burst is measured against the last
  // good sample and a slow drift is caught by the absolute bounds.
  // `periods`: sample times since the previous sample (1, unless samples were lost on the way, as
  // on a network link); the step bounds scale with it, so the arm's travel over a gap is not
  // taken for a glitch.
  bool plausible(const ArmState<N, S>& x, ControlStatus& status, int periods = 1) const noexcept {
    // Fast path, branch-free over the joints (the inputs are finite here): all within bounds.
    bool within = (x.q.cwiseAbs().array() <= bounds_.position.array()).all() &
                  (x.qd.cwiseAbs().array() <= bounds_.velocity.array()).all();
    const S gap = static_cast<S>(periods > 1 ? periods : 1);
    if (has_measurement_)
      within = within & ((x.q - last_q_).cwiseAbs().array() <= gap * bounds_.position_step.array()).all() &
               ((x.qd - last_qd_).cwiseAbs().array() <= gap * bounds_.velocity_step.array()).all();
    if (within) return true;
    std::uint8_t fired = 0;
    for (int i = 0; i < x.q.size(); ++i) {
      std::uint8_t joint = 0;
      if (std::abs(x.q[i]) > bounds_.position[i]) joint |= kPositionBound;
      if (std::abs(x.qd[i]) > bounds_.velocity[i]) joint |= kVelocityBound;
      if (has_measurement_) {
        if (std::abs(x.q[i] - last_q_[i]) > gap * bounds_.position_step[i]) joint |= kPositionStep;
        if (std::abs(x.qd[i] - last_qd_[i]) > gap * bounds_.velocity_step[i]) joint |= kVelocityStep;
      }
      if (joint && status.implausible_joint < 0) status.implausible_joint = i;
      fired |= joint;
    }
    status.implausible = fired;
    return fired == 0;
  }

  // An accepted measurement: the reference of the next step checks.
  void remember(const ArmState<N, S>& x) noexcept {
    last_q_ = x.q;
    last_qd_ = x.qd;
    has_measurement_ = true;
  }

  bool latched() const noexcept { return latched_; }
  const Vector& limits() const noexcept { return limits_; }
  const Vector& last_torque() const noexcept { return last_; }

  // A rejected sample: the last valid torque (zero before any), or zero and a latched fault
  // once max_hold_cycles bad samples came in a row.
  Vector reject(ControlStatus& status) noexcept {
    if (!latched_ && ++bad_ >= max_hold_cycles_) latched_ = true;
    status.fault = true;
    status.fault_latched = latched_;
    status.consecutive_bad_samples = bad_;
    return latched_ ? Vector::Zero(limits_.size()) : last_;
  }

  // Saturates a finite raw torque at the joint limits (documented clamping), records it as
  // the last valid torque and clears the bad-sample count.
  Vector accept(const Vector& raw, ControlStatus& status) noexcept {
    status.saturated_mask = saturation_mask(raw);
    const Vector tau = raw.cwiseMax(-limits_).cwiseMin(limits_);
    last_ = tau;
    bad_ = 0;
    status.consecutive_bad_samples = 0;
    return tau;
  }

  std::uint32_t saturation_mask(const Vector& raw) const noexcept {
    std::uint32_t mask = 0;
    for (int i = 0; i < raw.size(); ++i)
      if (raw[i] > limits_[i] || raw[i] < -limits_[i]) mask |= (1u << i);
    return mask;
  }

 private:
  Vector limits_ = every_joint<Vector>(S(1));
  Vector last_ = zero_vector<Vector>();
  int max_hold_cycles_ = 10;
  int bad_ = 0;
  bool latched_ = false;
  PlausibilityBounds<N, S> bounds_{};
  Vector last_q_ = zero_vector<Vector>(), last_qd_ = zero_vector<Vector>();
  bool has_measurement_ = false;
};

}  // namespace fuzzyarm
