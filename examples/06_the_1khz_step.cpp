// 06. The 1 kHz step as firmware runs it: FuzzyPDGravity in float against the Pelican
// model (also float), 2 s of a step, through the installed fuzzyarm CMake package.
// No exceptions, no RTTI; nothing allocates inside the loop.
#include <cmath>
#include <cstdio>
#include <fuzzyarm/control/fuzzy_pd_gravity.hpp>
#include <fuzzyarm/model/integrator.hpp>
#include <fuzzyarm/model/models.hpp>

int main() {
  using Vec = Eigen::Vector2f;
  auto arm = fuzzyarm::pelican<float>();
  if (!arm) {
    std::printf("model error: %s\n", arm.error().message());
    return 1;
  }
  auto controller = fuzzyarm::FuzzyPDGravity<2, float>::create(
      *arm, fuzzyarm::FuzzyPDGravity<2, float>::defaults_for(*arm));
  if (!controller) {
    std::printf("controller error: %s\n", controller.error().message());
    return 1;
  }
  fuzzyarm::ArmState<2, float> state;
  fuzzyarm::JointReference<2, float> reference;
  reference.q = Vec(3.14159265f / 10, 3.14159265f / 30);
  Vec q = Vec::Zero(), qd = Vec::Zero();
  for (int k = 0; k < 2000; ++k) {  // 2 s at 1 kHz
    state.q = q;
    state.qd = qd;
    const Vec tau = controller->update(state, reference);
    for (int j = 0; j < 10; ++j) fuzzyarm::rk4_step(*arm, q, qd, tau, 1e-4f);
  }
  const Vec e = reference.q - q;
  std::printf("final error: %.3e %.3e rad\n", static_cast<double>(e[0]), static_cast<double>(e[1]));
  return (std::abs(e[0]) < 1e-3f && std::abs(e[1]) < 1e-3f) ? 0 : 1;
}
