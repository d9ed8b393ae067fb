// Checks shared by the model types (Arm, TwoLinkClosedForm) at construction: torque limits and
// joint friction, each error naming the joint and the value.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>

#include "../core/result.hpp"
#include "chain.hpp"
#include "link.hpp"

namespace fuzzyarm::detail {

template <int N, class S>
inline Status check_limits_and_friction(const JointVector<S, N>& torque_limits,
                                        const JointArray<JointFriction<S>, N>& friction) noexcept {
  using std::isfinite;
  constexpr double kMax = max_model_magnitude<S>();
  const int n = static_cast<int>(torque_limits.size());
  for (int i = 0; i < n; ++i)
    if (!isfinite(torque_limits[i]) || !(torque_limits[i] > S(0)))
      return Error::make(ErrorKind::invalid_value, "torque limit of joint ", i + 1, " is ", torque_limits[i],
                         "; must be finite and > 0");
  for (int i = 0; i < n; ++i) {
    const JointFriction<S>& fr = friction[i];
    if (!isfinite(fr.viscous) || fr.viscous < S(0))
      return Error::make(ErrorKind::invalid_value, "friction of joint ", i + 1, ": viscous is ", fr.viscous,
                         "; must be finite and >= 0");
    if (!isfinite(fr.coulomb) || fr.coulomb < S(0))
      return Error::make(ErrorKind::invalid_value, "friction of joint ", i + 1, ": coulomb is ", fr.coulomb,
                         "; must be finite and >= 0");
    if (!isfinite(fr.velocity_scale) || !(fr.velocity_scale > S(0)))
      return Error::make(ErrorKind::invalid_value, "friction of joint ", i + 1, ": velocity_scale is ",
                         fr.velocity_scale, "; must be finite and > 0");
  }
  auto big = [](S v) { return !(std::abs(static_cast<double>(v)) <= kMax); };
  for (int i = 0; i < n; ++i) {
    if (big(torque_limits[i]))
      return Error::make(ErrorKind::invalid_value, "the torque limit of joint ", i + 1, " is ",
                         torque_limits[i], "; its magnitude must be at most ", kMax,
                         " (larger values overflow the dynamics)");
    for (S v : {friction[i].viscous, friction[i].coulomb, friction[i].velocity_scale})
      if (big(v))
        return Error::make(ErrorKind::invalid_value, "a friction parameter of joint ", i + 1, " is ", v,
                           "; its magnitude must be at most ", kMax,
                           " (larger values overflow the dynamics)");
  }
  return Status::success();
}

}  // namespace fuzzyarm::detail
