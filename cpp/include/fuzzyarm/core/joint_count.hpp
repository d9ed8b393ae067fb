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

}  // namespace fuzzyarm
