// The joint count of a model, a controller or a simulation: fixed at compile time (N >= 1, the
// firmware and the fast paths), or kAnyJoints, counted at run time up to kMaxJoints (Python's
// arms of any joint count, and any C++ caller that reads its robot at run time). Either way the
// storage is fixed-size (Eigen's fixed capacity, std::array), so nothing here allocates.
//
// The aliases are Eigen's own types: for a fixed N, JointVector<S, N> is Eigen::Matrix<S, N, 1>.
// Code written against them loops to the run-time count, which for a fixed N is the constant N.
#pragma once

#include <Eigen/Core>
#include <array>

#include "result.hpp"

namespace fuzzyarm {

inline constexpr int kAnyJoints = Eigen::Dynamic;
// The capacity of a run-time joint count: room for a 7-joint arm on a mobile base or a
// dual-arm torso; every workspace is sized by it (the articulated-body scratch is 62 scalars
// per joint).
inline constexpr int kMaxJoints = 12;

template <int N>
inline constexpr int joint_capacity = N == kAnyJoints ? kMaxJoints : N;

template <int N>
inline constexpr bool valid_joint_count = N == kAnyJoints || N >= 1;

// Eigen's default storage order for a rows x cols matrix (row vectors are row-major), so that a
// capped matrix of fixed size is exactly the default Eigen::Matrix<S, rows, cols>.
template <int Rows, int Cols>
inline constexpr int default_storage = (Rows == 1 && Cols != 1)   ? Eigen::RowMajor
                                       : (Cols == 1 && Rows != 1) ? Eigen::ColMajor
                                                                  : Eigen::ColMajor;

template <class S, int Rows, int Cols, int MaxRows, int MaxCols>
using CappedMatrix = Eigen::Matrix<S, Rows, Cols, default_storage<MaxRows, MaxCols>, MaxRows, MaxCols>;

template <class S, int N>
using JointVector = CappedMatrix<S, N, 1, joint_capacity<N>, 1>;
template <class S, int N>
using JointMatrix = CappedMatrix<S, N, N, joint_capacity<N>, joint_capacity<N>>;
template <class T, int N>
using JointArray = std::array<T, joint_capacity<N>>;

// The joint count held by a run-time-sized object: nothing for a fixed N (the count is N,
// a constant the compiler folds into every loop), an int for kAnyJoints.
template <int N>
struct JointCount {
  static constexpr int value() noexcept { return N; }
  static constexpr void set(int) noexcept {}
};
template <>
struct JointCount<kAnyJoints> {
  int count = 0;
  constexpr int value() const noexcept { return count; }
  constexpr void set(int n) noexcept { count = n; }
};

// Whether V's size is set at run time.
template <class V>
inline constexpr bool runtime_sized = V::SizeAtCompileTime == Eigen::Dynamic;

// V::Zero() for a fixed size; for a run-time count an empty vector, sized where the count is known.
template <class V>
V zero_vector() noexcept {
  if constexpr (runtime_sized<V>)
    return V();
  else
    return V::Zero();
}

// A per-joint default: c on every joint. For a run-time count the single value c, which
// fit_joint_count spreads over the joints once the count is known (at create()).
template <class V>
V every_joint(typename V::Scalar c) noexcept {
  if constexpr (runtime_sized<V>)
    return V::Constant(1, c);
  else
    return V::Constant(c);
}

// A per-joint vector made one of n joints (run-time counts only; a fixed size is left alone):
// kept when it has n entries, its one entry put on every joint when it has one, else an error
// naming it.
template <class V>
Status fit_joint_count(V& v, int n, const char* name) noexcept {
  if constexpr (runtime_sized<V>) {
    if (v.size() == n) return Status::success();
    if (v.size() == 1) {
      const typename V::Scalar c = v[0];
      v.setConstant(n, c);
      return Status::success();
    }
    return Error::make(ErrorKind::size_mismatch, name, " has ", static_cast<int>(v.size()),
                       " values; the arm has ", n, " joints (give one per joint, or one for every joint)");
  } else {
    (void)v;
    (void)n;
    (void)name;
    return Status::success();
  }
}

// The first failed Status of several (all are evaluated), or success.
template <class... Statuses>
Status first_error(const Statuses&... statuses) noexcept {
  Status out = Status::success();
  ((out = (out.ok() && !statuses.ok()) ? statuses : out), ...);
  return out;
}

// A joint count given at run time, checked against what N allows: N itself, or for a run-time
// count 1..kMaxJoints (a fixed N is not bounded by kMaxJoints).
template <int N>
Status check_joint_count(long n) noexcept {
  if constexpr (N != kAnyJoints) {
    if (n != N) return Error::make(ErrorKind::size_mismatch, "expected ", N, " joints, got ", n);
  } else {
    if (n < 1 || n > kMaxJoints)
      return Error::make(ErrorKind::limit_exceeded, "a joint count must be 1 to ", kMaxJoints, ", got ", n);
  }
  return Status::success();
}

}  // namespace fuzzyarm
