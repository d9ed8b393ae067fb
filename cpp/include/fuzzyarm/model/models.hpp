// Ready-made arms.
#pragma once

#include <cmath>

#include "arm.hpp"
#include "integrator.hpp"

namespace fuzzyarm {

// The Pelican prototype: Kelly, Santibanez, Loria, "Control of Robot Manipulators in Joint
// Space", Springer 2005, Table 5.1: l1 = l2 = 0.26 m, lc1 = 0.0983 m, lc2 = 0.0229 m,
// m1 = 6.5225 kg, m2 = 2.0458 kg, I1 = 0.1213 kg m^2, I2 = 0.01616 kg m^2, g = 9.81 m/s^2;
// torque limits 150 N m (shoulder) and 15 N m (elbow). No friction, no motor inertia.
template <class S = double>
TwoLinkParameters<S> pelican_parameters() noexcept {
  TwoLinkParameters<S> p;
  p.m1 = S(6.5225);
  p.m2 = S(2.0458);
  p.l1 = S(0.26);
  p.l2 = S(0.26);
  p.lc1 = S(0.0983);
  p.lc2 = S(0.0229);
  p.I1 = S(0.1213);
  p.I2 = S(0.01616);
  p.g = S(9.81);
  p.torque_limits = Eigen::Matrix<S, 2, 1>(S(150), S(15));
  return p;
}

// The Pelican through the closed form of eq. 2.
template <class S = double>
Result<Arm<2, S>> pelican() noexcept {
  return Arm<2, S>::two_link(pelican_parameters<S>());
}

// The same Pelican through the general DH / Newton-Euler / CRBA path (a cross-check).
template <class S = double>
Result<Arm<2, S>> pelican_chain() noexcept {
  const Result<Arm<2, S>> closed = pelican<S>();
  if (!closed) return closed.error();
  return Arm<2, S>::serial_chain(closed->dh(), closed->links(), closed->gravity_vector(),
                                 closed->torque_limits(), closed->joint_friction());
}

// Unimation PUMA 560, standard DH, as tabulated in P. Corke's Robotics Toolbox for MATLAB,
// models/mdl_puma560.m ("params of 8/95"; from Corke and Armstrong-Helouvry, "A search for
// consensus among model parameters reported for the PUMA 560 robot", ICRA 1994, which builds on
// Armstrong, Khatib and Burdick, "The explicit dynamic model and inertial parameters of the
// PUMA 560 arm", ICRA 1986). d1 = 0 (the shoulder axis is the base origin). Link masses, centres
// of mass (in the link's DH frame) and inertia tensors about the centre of mass are the toolbox
// values; m1 = 0 with only Iyy1 = 0.35 kg m^2 about the joint-1 axis, as tabulated there.
// Motor (armature) inertia, gearing and friction are left out (all zero here).
// Torque limits: the joint maximum torques of Armstrong, Khatib and Burdick 1986 (Table 7):
// 97.6, 186.4, 89.4, 24.2, 20.1, 21.3 N m. Gravity (0, 0, -9.81) m/s^2.
template <class S = double>
Result<Arm<6, S>> puma560() noexcept {
  const S pi = S(3.14159265358979323846);
  using A = Arm<6, S>;
  typename A::DHTable dh;
  //                       theta_offset  d           a           alpha
  dh[0] = DHParameters<S>{S(0), S(0), S(0), pi / S(2), JointType::Revolute};
  dh[1] = DHParameters<S>{S(0), S(0), S(0.4318), S(0), JointType::Revolute};
  dh[2] = DHParameters<S>{S(0), S(0.15005), S(0.0203), -pi / S(2), JointType::Revolute};
  dh[3] = DHParameters<S>{S(0), S(0.4318), S(0), pi / S(2), JointType::Revolute};
  dh[4] = DHParameters<S>{S(0), S(0), S(0), -pi / S(2), JointType::Revolute};
  dh[5] = DHParameters<S>{S(0), S(0), S(0), S(0), JointType::Revolute};
  const S mass[6] = {S(0), S(17.4), S(4.8), S(0.82), S(0.34), S(0.09)};
  const S com[6][3] = {{S(0), S(0), S(0)},
                       {S(-0.3638), S(0.006), S(0.2275)},
                       {S(-0.0203), S(-0.0141), S(0.070)},
                       {S(0), S(0.019), S(0)},
                       {S(0), S(0), S(0)},
                       {S(0), S(0), S(0.032)}};
  // Principal moments Ixx, Iyy, Izz about the centre of mass (products of inertia are zero).
  const S inertia[6][3] = {{S(0), S(0.35), S(0)},
                           {S(0.13), S(0.524), S(0.539)},
                           {S(0.066), S(0.086), S(0.0125)},
                           {S(1.8e-3), S(1.3e-3), S(1.8e-3)},
                           {S(0.3e-3), S(0.4e-3), S(0.3e-3)},
                           {S(0.15e-3), S(0.15e-3), S(0.04e-3)}};
  typename A::Links links;
  for (int i = 0; i < 6; ++i) {
    links[i].mass = mass[i];
    links[i].com = Eigen::Matrix<S, 3, 1>(com[i][0], com[i][1], com[i][2]);
    links[i].inertia = Eigen::Matrix<S, 3, 1>(inertia[i][0], inertia[i][1], inertia[i][2]).asDiagonal();
  }
  typename A::Vector limits;
  limits << S(97.6), S(186.4), S(89.4), S(24.2), S(20.1), S(21.3);
  return A::serial_chain(dh, links, Eigen::Matrix<S, 3, 1>(S(0), S(0), S(-9.81)), limits);
}

}  // namespace fuzzyarm
