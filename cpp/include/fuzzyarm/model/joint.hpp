// A joint of a serial chain described as URDF describes it: where the joint sits on its parent
// link (a rigid transform), the axis it turns about or slides along, and its type. Standard DH
// rows (dh.hpp) are one way to build such a chain, a URDF file another (fuzzyarm.models.from_urdf,
// which merges fixed joints into the links on both sides before it gets here).
#pragma once

#include <Eigen/Core>

#include "dh.hpp"

namespace fuzzyarm {

// Joint i of a chain, as a URDF <joint>:
// - rotation, translation: the joint frame in the frame of link i-1 (the base for the first
//   joint) at q = 0, i.e. the URDF <origin rpy xyz>; rotation must be orthonormal.
// - axis: the direction, in the joint frame, it turns about (revolute) or slides along
//   (prismatic), the URDF <axis>; any non-zero length, it is normalized once at construction.
// Link i's frame is the joint frame, moving with the joint (the URDF child link frame).
template <class S = double>
struct JointPlacement {
  Eigen::Matrix<S, 3, 3> rotation = Eigen::Matrix<S, 3, 3>::Identity();
  Eigen::Matrix<S, 3, 1> translation = Eigen::Matrix<S, 3, 1>::Zero();
  Eigen::Matrix<S, 3, 1> axis = Eigen::Matrix<S, 3, 1>::UnitZ();
  JointType type = JointType::Revolute;
};

// A rigid transform (rotation, then translation): x -> rotation x + translation.
template <class S = double>
struct RigidTransform {
  Eigen::Matrix<S, 3, 3> rotation = Eigen::Matrix<S, 3, 3>::Identity();
  Eigen::Matrix<S, 3, 1> translation = Eigen::Matrix<S, 3, 1>::Zero();

  RigidTransform operator*(const RigidTransform& b) const noexcept {
    return {rotation * b.rotation, rotation * b.translation + translation};
  }
  RigidTransform inverse() const noexcept {
    return {rotation.transpose(), -(rotation.transpose() * translation)};
  }
  Eigen::Matrix<S, 4, 4> matrix() const noexcept {
    Eigen::Matrix<S, 4, 4> t = Eigen::Matrix<S, 4, 4>::Identity();
    t.template topLeftCorner<3, 3>() = rotation;
    t.template topRightCorner<3, 1>() = translation;
    return t;
  }
  template <class T>
  RigidTransform<T> cast() const noexcept {
    return {rotation.template cast<T>(), translation.template cast<T>()};
  }
};

// The transform of one DH row at q = 0: Rz(theta_offset) Tz(d) Tx(a) Rx(alpha). Joint i of a DH
// chain moves its frame by Rz(q) (revolute) or Tz(q) (prismatic) *before* this transform, since
// both commute with Rz(theta_offset) Tz(d): T_i^{i-1}(q) = motion(q) dh_fixed_transform(row).
template <class S>
inline RigidTransform<S> dh_fixed_transform(const DHParameters<S>& row) noexcept {
  return {dh_rotation(row.theta_offset, row.alpha), dh_displacement(row.theta_offset, row.a, row.d)};
}

}  // namespace fuzzyarm
