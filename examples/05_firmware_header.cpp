// 05. The controller from generated headers, as firmware builds it: the UR5 from ur5_model.hpp
// (fuzzyarm.models.to_header; no URDF parser) and the 7-rule fuzzy system from pd7_float.hpp
// (fuzzyarm.fuzzy.to_header; no .fis reader, no heap), FuzzyPDGravity in float on a small step
// of every joint for 1 s. 05_firmware_header.py writes such headers; the two included here are
// the ones examples/firmware ships (a test keeps them current).
#include <cmath>
#include <cstdio>
#include <fuzzyarm/control/fuzzy_pd_gravity.hpp>
#include <fuzzyarm/model/integrator.hpp>

#include "firmware/generated/pd7_float.hpp"
#include "firmware/generated/ur5_model.hpp"

int main() {
  using Vec = Eigen::Matrix<float, 6, 1>;
  using Controller = fuzzyarm::FuzzyPDGravity<6, float, fuzzyarm::fuzzy::SystemView<float>>;
  auto arm = fuzzyarm_generated::ur5_model::make<float>();
  if (!arm) {
    std::printf("model error (%s): %s\n", fuzzyarm::error_kind_name(arm.error().kind()),
                arm.error().message());
    return 1;
  }
  auto controller =
      Controller::create(*arm, Controller::defaults_for(*arm), fuzzyarm_generated::pd7_float::view);
  if (!controller) {
    std::printf("controller error: %s\n", controller.error().message());
    return 1;
  }
  Vec q, qd = Vec::Zero();
  q << 0.0f, -1.5707964f, 0.0f, -1.5707964f, 0.0f, 0.0f;  // the arm upright
  fuzzyarm::JointReference<6, float> reference;
  reference.q = q + Vec::Constant(0.05f);
  fuzzyarm::ArmState<6, float> state;
  for (int k = 0; k < 1000; ++k) {  // 1 s at 1 kHz, the plant integrated at 10 kHz
    state.q = q;
    state.qd = qd;
    const Vec tau = controller->update(state, reference);
    for (int j = 0; j < 10; ++j) fuzzyarm::rk4_step(*arm, q, qd, tau, 1e-4f);
  }
  const float error = (reference.q - q).cwiseAbs().maxCoeff();
  std::printf("UR5 from generated headers: largest joint error after 1 s %.2e rad\n",
              static_cast<double>(error));
  return error < 1e-2f && !controller->status().fault ? 0 : 1;
}
