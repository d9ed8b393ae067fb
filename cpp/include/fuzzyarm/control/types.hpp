// Inputs, outputs and status shared by every controller.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "../core/joint_count.hpp"

namespace fuzzyarm {

// Measured joint state.
template <int N, class S = double>
struct ArmState {
  JointVector<S, N> q = zero_vector<JointVector<S, N>>();  // empty for a run-time count until set
  JointVector<S, N> qd = zero_vector<JointVector<S, N>>();
};

// Desired joint motion at this sample.
template <int N, class S = double>
struct JointReference {
  JointVector<S, N> q = zero_vector<JointVector<S, N>>();
  JointVector<S, N> qd = zero_vector<JointVector<S, N>>();
  JointVector<S, N> qdd = zero_vector<JointVector<S, N>>();
};

// Which plausibility check rejected a measurement (bits of ControlStatus::implausible).
enum PlausibilityCheck : std::uint8_t {
  kPositionBound = 1,  // |q_i| above its bound
  kVelocityBound = 2,  // |qd_i| above its bound
  kPositionStep = 4,   // |q_i - q_i of the last accepted sample| above its bound
  kVelocityStep = 8,   // the same for qd_i
};

// What one update did, besides its torque.
struct ControlStatus {
  std::uint32_t saturated_mask = 0;  // bit i: joint i hit its torque limit
  int fuzzy_no_rule = 0;             // joints whose fuzzy system fired no rule
  bool fault = false;                // this sample was rejected (non-finite input or result)
  bool fault_latched = false;        // too many bad samples in a row: zero torque until reset()
  int consecutive_bad_samples = 0;
  std::uint8_t implausible = 0;  // PlausibilityCheck bits that fired on this sample (0: none)
  int implausible_joint = -1;    // first joint that failed a plausibility check

  int saturated_count() const noexcept {
    int n = 0;
    for (std::uint32_t m = saturated_mask; m != 0; m &= m - 1) ++n;
    return n;
  }
};

}  // namespace fuzzyarm
