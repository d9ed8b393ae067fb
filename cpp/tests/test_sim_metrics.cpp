#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <fuzzyarm/sim/metrics.hpp>
#include <vector>

#include "alloc_counter.hpp"

using fuzzyarm::sim::compute_step_metrics;
using fuzzyarm::sim::IntegralAccumulator;
using fuzzyarm::sim::JointMetrics;
using fuzzyarm::sim::StepMetricsOptions;
using fuzzyarm::sim::TrajectoryView;

namespace {
// Row-major (n x 2) arrays: joint 0 = first-order 1 - exp(-t/tau) to target 1,
// joint 1 = first-order from 0.5 down to -0.5 with time constant 2 tau.
struct FirstOrder {
  double tau = 0.1, dt = 1e-4, T = 2.0;
  std::vector<double> t, q, qref, trq;
  FirstOrder() {
    const int n = int(std::lround(T / dt)) + 1;
    for (int k = 0; k < n; ++k) {
      const double tk = k * dt;
      t.push_back(tk);
      q.push_back(1.0 - std::exp(-tk / tau));
      q.push_back(0.5 - std::exp(-tk / (2 * tau)));  // from -0.5 up to 0.5
      qref.push_back(1.0);
      qref.push_back(0.5);
      trq.push_back(3.0 * std::exp(-tk / tau));
      trq.push_back(-2.0);
    }
  }
  TrajectoryView<double> view() const {
    TrajectoryView<double> v;
    v.t = t.data();
    v.n = t.size();
    v.dof = 2;
    v.q = {q.data(), 2, 1};
    v.q_ref = {qref.data(), 2, 1};
    v.tau = {trq.data(), 2, 1};
    return v;
  }
};
}  // namespace

TEST_CASE("first-order response: rise tau ln 9, settling tau ln 50, analytic integrals") {
  FirstOrder f;
  JointMetrics<double> j[2], all;
  REQUIRE(compute_step_metrics(f.view(), StepMetricsOptions{}, j, &all).ok());
  const double tau = f.tau, T = f.T;
  CHECK(j[0].step_amplitude == doctest::Approx(1.0));
  CHECK(j[0].rise_time == doctest::Approx(tau * std::log(9.0)).epsilon(1e-6));
  CHECK(j[0].settling_time == doctest::Approx(tau * std::log(50.0)).epsilon(1e-6));
  CHECK(j[0].overshoot_pct == 0.0);
  CHECK(j[0].iae == doctest::Approx(tau * (1 - std::exp(-T / tau))).epsilon(1e-6));
  CHECK(j[0].ise == doctest::Approx(tau / 2 * (1 - std::exp(-2 * T / tau))).epsilon(1e-6));
  CHECK(j[0].itae == doctest::Approx(tau * tau * (1 - (1 + T / tau) * std::exp(-T / tau))).epsilon(1e-6));
  CHECK(j[0].rms_error == doctest::Approx(std::sqrt(j[0].ise / T)));
  CHECK(j[0].peak_torque == doctest::Approx(3.0));
  CHECK(j[0].torque_total_variation == doctest::Approx(3.0 * (1 - std::exp(-T / tau))));
  // Joint 1: time constant 2 tau, amplitude 1 (from -0.5 to 0.5).
  CHECK(j[1].rise_time == doctest::Approx(2 * tau * std::log(9.0)).epsilon(1e-6));
  CHECK(j[1].settling_time == doctest::Approx(2 * tau * std::log(50.0)).epsilon(1e-6));
  CHECK(j[1].peak_torque == 2.0);
  CHECK(j[1].rms_torque == doctest::Approx(2.0));
  CHECK(j[1].torque_total_variation == 0.0);
  // Overall: max of times, sum of integrals, root-sum-square of RMS.
  CHECK(all.settling_time == j[1].settling_time);
  CHECK(all.rise_time == j[1].rise_time);
  CHECK(all.iae == doctest::Approx(j[0].iae + j[1].iae));
  CHECK(all.rms_error == doctest::Approx(std::sqrt((j[0].ise + j[1].ise) / T)));
  CHECK(all.peak_torque == 3.0);
}

TEST_CASE("edge cases: zero amplitude -> NaN, never reaching 90 % or settling -> inf") {
  std::vector<double> t, q, qref;
  for (int k = 0; k <= 1000; ++k) {
    const double tk = k * 1e-2;
    t.push_back(tk);
    q.push_back(0.0);                                              // joint 0: at the reference, A = 0
    q.push_back(0.5 * (1 - std::exp(-tk)));                        // joint 1: stalls at 50 %
    q.push_back(1.0 + 0.2 * std::cos(2 * 3.14159265358979 * tk));  // joint 2: never settles
    qref.insert(qref.end(), {0.0, 1.0, 1.0});
  }
  q[2] = 0.0;  // joint 2 starts at 0 so its amplitude is 1
  TrajectoryView<double> v;
  v.t = t.data();
  v.n = t.size();
  v.dof = 3;
  v.q = {q.data(), 3, 1};
  v.q_ref = {qref.data(), 3, 1};
  JointMetrics<double> j[3], all;
  REQUIRE(compute_step_metrics(v, StepMetricsOptions{}, j, &all).ok());
  CHECK(std::isnan(j[0].rise_time));
  CHECK(std::isnan(j[0].overshoot_pct));
  CHECK(std::isnan(j[0].settling_time));
  CHECK(j[0].iae == 0.0);
  CHECK(std::isinf(j[1].rise_time));
  CHECK(std::isinf(j[1].settling_time));
  CHECK(std::isnan(j[1].post_settle_rms_error));
  CHECK(std::isinf(j[2].settling_time));
  CHECK(j[2].overshoot_pct == doctest::Approx(20.0).epsilon(1e-3));
  CHECK(std::isnan(j[2].peak_torque));  // no torque given
  CHECK(std::isinf(all.settling_time));
  CHECK(std::isinf(all.rise_time));
  CHECK(std::isnan(all.post_settle_rms_error));
  CHECK(std::isnan(all.peak_torque));
}

TEST_CASE("streaming IntegralAccumulator equals the batch integrals") {
  FirstOrder f;
  JointMetrics<double> j[2], all;
  REQUIRE(compute_step_metrics(f.view(), StepMetricsOptions{}, j, &all).ok());
  IntegralAccumulator<2> acc;
  fuzzyarm_test::AllocationGuard g;
  for (std::size_t k = 0; k < f.t.size(); ++k) {
    const Eigen::Vector2d e(f.qref[2 * k] - f.q[2 * k], f.qref[2 * k + 1] - f.q[2 * k + 1]);
    acc.update(f.t[k], e, Eigen::Vector2d(f.trq[2 * k], f.trq[2 * k + 1]));
  }
  CHECK(g.allocations() == 0);
  for (int i = 0; i < 2; ++i) {
    CHECK(acc.iae()[i] == doctest::Approx(j[i].iae).epsilon(1e-12));
    CHECK(acc.ise()[i] == doctest::Approx(j[i].ise).epsilon(1e-12));
    CHECK(acc.itae()[i] == doctest::Approx(j[i].itae).epsilon(1e-12));
    CHECK(acc.rms_error()[i] == doctest::Approx(j[i].rms_error).epsilon(1e-12));
    CHECK(acc.rms_torque()[i] == doctest::Approx(j[i].rms_torque).epsilon(1e-12));
    CHECK(acc.peak_torque()[i] == j[i].peak_torque);
    CHECK(acc.torque_total_variation()[i] == doctest::Approx(j[i].torque_total_variation).epsilon(1e-12));
  }
  CHECK(acc.samples() == f.t.size());
}

TEST_CASE("Eigen convenience with a broadcast reference row") {
  FirstOrder f;
  const Eigen::Index n = Eigen::Index(f.t.size());
  Eigen::VectorXd t = Eigen::Map<const Eigen::VectorXd>(f.t.data(), n);
  Eigen::MatrixXd q =
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>>(f.q.data(), n, 2);
  Eigen::MatrixXd tau =
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>>(f.trq.data(), n, 2);
  Eigen::MatrixXd ref(1, 2);
  ref << 1.0, 0.5;
  auto r = fuzzyarm::sim::step_metrics<2, double>(t, q, ref, tau);
  REQUIRE(r.ok());
  CHECK(r->joint[0].rise_time == doctest::Approx(f.tau * std::log(9.0)).epsilon(1e-6));
  Eigen::MatrixXd bad(3, 2);
  auto e = fuzzyarm::sim::step_metrics<2, double>(t, bad, ref, tau);
  REQUIRE_FALSE(e.ok());
  CHECK(std::strcmp(e.error().message(), "q is 3 x 2; expected 20001 x 2") == 0);
}

TEST_CASE("metrics validation names the bad value; batch is allocation-free") {
  FirstOrder f;
  JointMetrics<double> j[2], all;
  StepMetricsOptions o;
  o.settle_band = 1.5;
  auto s = compute_step_metrics(f.view(), o, j, &all);
  REQUIRE_FALSE(s.ok());
  CHECK(std::strcmp(s.error().message(), "settle_band is 1.5; it must be in (0, 1)") == 0);
  f.t[5] = f.t[4];
  s = compute_step_metrics(f.view(), StepMetricsOptions{}, j, &all);
  REQUIRE_FALSE(s.ok());
  CHECK(std::strcmp(s.error().message(),
                    "t[5] = 0.0004 is not greater than t[4] = 0.0004; times must be strictly increasing") ==
        0);
  f.t[5] = 5e-4;
  f.q[7] = std::nan("");
  s = compute_step_metrics(f.view(), StepMetricsOptions{}, j, &all);
  REQUIRE_FALSE(s.ok());
  CHECK(std::strcmp(s.error().message(), "q[3][1] is nan") == 0);
  f.q[7] = 0.0;
  fuzzyarm_test::AllocationGuard g;
  s = compute_step_metrics(f.view(), StepMetricsOptions{}, j, &all);
  CHECK(g.allocations() == 0);
  CHECK(s.ok());
}
