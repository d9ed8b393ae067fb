// 01. Simulate a step, from C++: the paper's controller (fuzzy term + modified PD + gravity) on
// the Pelican arm, a step from rest to (pi/10, pi/30) rad for 3 s with the 40 % torque noise, as
// 01_simulate_a_step.py does through Python (the same simulator: the same numbers).
#include <cstdio>
#include <fuzzyarm/control/fuzzy_pd_gravity.hpp>
#include <fuzzyarm/model/models.hpp>
#include <fuzzyarm/sim/metrics.hpp>
#include <fuzzyarm/sim/simulator.hpp>

namespace {
int fail(const fuzzyarm::Error& e) {
  std::printf("%s: %s\n", fuzzyarm::error_kind_name(e.kind()), e.message());
  return 1;
}
}  // namespace

int main() {
  using Vec = Eigen::Vector2d;
  constexpr double kPi = 3.14159265358979323846;
  const auto arm = fuzzyarm::pelican<double>();
  if (!arm) return fail(arm.error());
  const auto controller = fuzzyarm::FuzzyPDGravity<2, double>::create(
      *arm, fuzzyarm::FuzzyPDGravity<2, double>::defaults_for(*arm));
  if (!controller) return fail(controller.error());

  const Vec target(kPi / 10, kPi / 30);
  const auto step = fuzzyarm::sim::StepReference<2>::make(Vec::Zero(), target);
  if (!step) return fail(step.error());
  fuzzyarm::sim::SimulationOptions<2> options;  // 3 s, Ts = 1 ms, 10 RK4 substeps
  options.injection = fuzzyarm::sim::DisturbanceInjection::Torque;
  options.disturbance_sigma =
      0.4 * fuzzyarm::sim::disturbance_scale<2>(*arm, Vec(Vec::Zero()), target, options.injection);
  options.seed = 1;
  const auto run = fuzzyarm::sim::simulate(*arm, *controller, fuzzyarm::sim::AnyReference<2>(*step), options);
  if (!run) return fail(run.error());
  const auto metrics = fuzzyarm::sim::step_metrics<2, double>(run->t, run->q, run->q_ref, run->torque);
  if (!metrics) return fail(metrics.error());
  std::printf("%d samples; ITAE %.4g, rise %.3g s, final error %.2e rad\n", run->samples,
              metrics->overall.itae, metrics->overall.rise_time, run->final_error.cwiseAbs().maxCoeff());
  return run->final_error.cwiseAbs().maxCoeff() < 1e-2 ? 0 : 1;
}
