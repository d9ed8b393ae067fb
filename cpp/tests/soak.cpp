// Soak: 10^7 control steps (default; argv[1] overrides) of FuzzyPDGravity with the paper's
// 40 % torque disturbance on the uncertain Pelican: model with viscous friction (0.2, 0.05)
// N m s/rad, plant = model + 2 kg tip payload + 20 % more friction (python/fuzzyarm/sim.py
// scenario("uncertain")). The reference alternates every 2 s between home and a step target
// (pi/10, pi/30). Checks: no non-finite value, bounded state, zero allocations in the loop, and no
// subnormal value in the torque, the fuzzy term, the gain factor or the state (subnormal arithmetic
// is what would make a fixed-size, allocation-free step slow down over time). The per-step time
// (median over 1000-step blocks, first vs last 10^5) is printed for the reader, not asserted:
// CI machines are shared, and a timed check fails on load, not on a defect.
// Exit status 0 when every check holds.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fuzzyarm/control/fuzzy_pd_gravity.hpp>
#include <fuzzyarm/model/integrator.hpp>
#include <fuzzyarm/model/models.hpp>
#include <fuzzyarm/sim/noise.hpp>
#include <vector>

#include "alloc_counter.hpp"

using namespace fuzzyarm;
using V2 = Eigen::Vector2d;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 10000000L;
  constexpr long kWindow = 100000, kBlock = 1000;
  constexpr int kSubsteps = 5;
  constexpr double Ts = 1e-3, h = Ts / kSubsteps;
  if (steps < 2 * kWindow) {
    std::fprintf(stderr, "need at least %ld steps\n", 2 * kWindow);
    return 2;
  }
  Arm<2, double>::Frictions nominal{}, heavier{};
  nominal[0].viscous = 0.2;
  nominal[1].viscous = 0.05;
  for (int i = 0; i < 2; ++i) heavier[i].viscous = 1.2 * nominal[i].viscous;
  const auto model = pelican<double>()->with_friction(nominal);
  if (!model) return std::fprintf(stderr, "model: %s\n", model.error().message()), 2;
  const auto payload = model->with_tip_payload(2.0);
  if (!payload) return std::fprintf(stderr, "plant: %s\n", payload.error().message()), 2;
  const auto plant = payload->with_friction(heavier);
  if (!plant) return std::fprintf(stderr, "plant: %s\n", plant.error().message()), 2;
  auto c = FuzzyPDGravity<2>::create(*model, FuzzyPDGravity<2>::defaults_for(*model));
  if (!c) return std::fprintf(stderr, "controller: %s\n", c.error().message()), 2;

  const V2 home = V2::Zero(), target(M_PI / 10, M_PI / 30);
  const V2 sigma = 0.40 * plant->gravity(target).cwiseAbs();  // 40 % of U_i = |G_i(q_d)|, Tn = Ts
  auto noise = sim::BandLimitedWhiteNoise<2>::from_sigma(Ts, sigma, 2024);
  if (!noise) return std::fprintf(stderr, "noise: %s\n", noise.error().message()), 2;

  std::vector<double> first_blocks, last_blocks;
  first_blocks.reserve(kWindow / kBlock);
  last_blocks.reserve(kWindow / kBlock);
  ArmState<2> x;
  JointReference<2> r;
  V2 q = home, qd = V2::Zero();
  double max_q = 0, max_qd = 0, max_tau = 0, max_err_settled = 0;
  long nonfinite = 0, subnormal = 0, faults = 0, saturated = 0, no_rule = 0;
  auto count_subnormal = [](const V2& v) {
    return long(std::fpclassify(v[0]) == FP_SUBNORMAL) + long(std::fpclassify(v[1]) == FP_SUBNORMAL);
  };
  Clock::duration block_time{};
  const auto wall0 = Clock::now();
  std::size_t allocations = 0;
  {
    fuzzyarm_test::AllocationGuard alloc;
    for (long k = 0; k < steps; ++k) {
      r.q = (k / 2000) % 2 == 0 ? target : home;
      x.q = q;
      x.qd = qd;
      const auto t0 = Clock::now();
      const V2 tau = c->update(x, r);
      block_time += Clock::now() - t0;
      const V2 applied = tau + noise->sample(k);
      for (int j = 0; j < kSubsteps; ++j) rk4_step(*plant, q, qd, applied, h);
      if (!std::isfinite(tau[0]) || !std::isfinite(tau[1]) || !std::isfinite(q[0]) || !std::isfinite(q[1]) ||
          !std::isfinite(qd[0]) || !std::isfinite(qd[1]))
        ++nonfinite;
      subnormal += count_subnormal(tau) + count_subnormal(c->fuzzy_torque()) +
                   count_subnormal(c->gain_factor()) + count_subnormal(q) + count_subnormal(qd);
      const ControlStatus& st = c->status();
      faults += st.fault;
      saturated += st.saturated_mask != 0;
      no_rule += st.fuzzy_no_rule != 0;
      max_q = std::max(max_q, q.cwiseAbs().maxCoeff());
      max_qd = std::max(max_qd, qd.cwiseAbs().maxCoeff());
      max_tau = std::max(max_tau, tau.cwiseAbs().maxCoeff());
      if (k % 2000 >= 1500) max_err_settled = std::max(max_err_settled, (r.q - q).cwiseAbs().maxCoeff());
      if ((k + 1) % kBlock == 0) {
        const double ns = std::chrono::duration<double, std::nano>(block_time).count() / kBlock;
        if (k < kWindow)
          first_blocks.push_back(ns);
        else if (k >= steps - kWindow)
          last_blocks.push_back(ns);
        block_time = Clock::duration{};
      }
    }
    allocations = alloc.allocations();
  }
  const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const double t_first = median(first_blocks), t_last = median(last_blocks);
  const double drift = t_last / t_first;
  std::printf("soak: %ld control steps (%d RK4 substeps each), wall %.1f s\n", steps, kSubsteps, wall);
  std::printf(
      "soak: update() median per-step time (not asserted): first 1e5 steps %.1f ns, last 1e5 steps %.1f ns, "
      "ratio %.3f\n",
      t_first, t_last, drift);
  std::printf(
      "soak: max |q| %.4f rad, max |qd| %.4f rad/s, max |tau| %.3f N m, max |e| after 1.5 s settling %.4g "
      "rad\n",
      max_q, max_qd, max_tau, max_err_settled);
  std::printf(
      "soak: non-finite steps %ld, subnormal values %ld, faults %ld, saturated steps %ld, no-rule steps %ld, "
      "allocations %zu\n",
      nonfinite, subnormal, faults, saturated, no_rule, allocations);
  const bool bounded = max_q < 2.0 && max_qd < 50.0;
  const bool ok = nonfinite == 0 && faults == 0 && allocations == 0 && subnormal == 0 && bounded;
  std::printf("soak: %s\n", ok ? "PASS" : "FAIL");
  return ok ? 0 : 1;
}
