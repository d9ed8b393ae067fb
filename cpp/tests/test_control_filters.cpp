#include <doctest/doctest.h>

#include <cmath>
#include <fuzzyarm/control/boundary_derivative.hpp>
#include <fuzzyarm/control/online_tuning.hpp>
#include <fuzzyarm/control/pid.hpp>

#include "alloc_counter.hpp"

using namespace fuzzyarm;
using V2 = Eigen::Vector2d;

TEST_CASE("boundary derivative: unit DC derivative gain and no kick at reset") {
  for (auto method : {Discretization::Tustin, Discretization::BackwardEuler, Discretization::ZeroOrderHold}) {
    BoundaryDerivative<2>::Params p;
    p.method = method;
    auto f = BoundaryDerivative<2>::create(p, 1e-3);
    REQUIRE(f.ok());
    // A ramp e = t has derivative 1: the filter output converges to Kf/A = 1.
    f->reset(V2::Zero());
    V2 y = V2::Zero();
    for (int k = 1; k <= 2000; ++k) y = f->update(V2::Constant(k * 1e-3));
    // Tustin and backward Euler keep the unit ramp gain; ZOH assumes a staircase input and
    // gives b0 Ts / (1 - exp(-A Ts / 100)) = 0.2 / (1 - exp(-0.2)).
    const double expected = method == Discretization::ZeroOrderHold ? 0.2 / (1 - std::exp(-0.2)) : 1.0;
    CHECK(y[0] == doctest::Approx(expected).epsilon(1e-9));
    // A constant error right after reset gives exactly zero derivative.
    f->reset(V2(0.3, -0.2));
    const V2 y0 = f->update(V2(0.3, -0.2));
    CHECK(y0.norm() == 0.0);
  }
}

TEST_CASE("boundary derivative: kick_on_reset starts from rest, as Simulink sees the step") {
  BoundaryDerivative<2>::Params p;
  p.kick_on_reset = true;
  auto f = BoundaryDerivative<2>::create(p, 1e-3);
  REQUIRE(f.ok());
  const V2 e0(0.3, -0.2);
  f->reset(e0);
  // Previous error 0 and previous output 0: the first output is b0 e(0), the kick.
  const V2 y0 = f->update(e0);
  const double b0 = f->section(0).b0;
  CHECK(b0 > 0);
  CHECK(y0[0] == doctest::Approx(b0 * 0.3).epsilon(1e-15));
  CHECK(y0[1] == doctest::Approx(b0 * -0.2).epsilon(1e-15));
}

TEST_CASE("boundary derivative: Tustin coefficients match the bilinear map") {
  const double Kf = 20000, A = 20000, Ts = 1e-3;
  const auto sec = boundary_derivative_section<double>(Kf, A, Ts, Discretization::Tustin);
  // H(z) = 2 Kf (z - 1) / ((200 + A Ts) z + (A Ts - 200))
  CHECK(sec.b0 == doctest::Approx(2 * Kf / (200 + A * Ts)));
  CHECK(sec.b1 == doctest::Approx(-2 * Kf / (200 + A * Ts)));
  CHECK(sec.a1 == doctest::Approx((A * Ts - 200) / (200 + A * Ts)));
}

TEST_CASE("boundary derivative rejects bad parameters with the field name") {
  BoundaryDerivative<2>::Params p;
  p.A[1] = 0;
  auto f = BoundaryDerivative<2>::create(p, 1e-3);
  REQUIRE_FALSE(f.ok());
  CHECK(std::string(f.error().message()).find("A[1]") != std::string::npos);
  CHECK_FALSE(BoundaryDerivative<2>::create({}, -1.0).ok());
}

TEST_CASE("online tuning: bounded alpha is 1 at rest and capped") {
  auto t = OnlineGainTuner<2>::create({}, 1e-3);
  REQUIRE(t.ok());
  auto rest = t->peek(V2::Zero(), V2::Zero());
  CHECK(rest.alpha[0] == 1.0);
  CHECK(rest.alpha[1] == 1.0);
  auto big = t->peek(V2(100, -100), V2::Zero());
  CHECK(big.alpha[0] == doctest::Approx(2.0));
  CHECK(big.alpha[1] == doctest::Approx(2.0));
}

TEST_CASE("online tuning: literal mode is eq. 30 with a time integral") {
  OnlineGainTuner<2>::Params p;
  p.mode = TuningMode::Literal;
  p.K = V2(3, 4);
  p.integral_limit = V2::Constant(100);
  auto t = OnlineGainTuner<2>::create(p, 1e-3);
  REQUIRE(t.ok());
  const V2 e(0.5, -0.25), de(0.1, 0.2);
  for (int k = 0; k < 10; ++k) t->commit(t->peek(e, de));
  const auto s = t->peek(e, de);  // integral is 11 samples of Ts * e
  for (int i = 0; i < 2; ++i) {
    const double I = 11 * 1e-3 * e[i];
    CHECK(s.alpha[i] == doctest::Approx(p.K[i] * e[i] + de[i] + p.K[i] * p.K[i] / 2 * I));
  }
}

TEST_CASE("online tuning: integral is clamped against windup") {
  OnlineGainTuner<2>::Params p;
  p.integral_limit = V2(0.01, 0.02);
  auto t = OnlineGainTuner<2>::create(p, 1e-3);
  for (int k = 0; k < 10000; ++k) t->commit(t->peek(V2(1, -1), V2::Zero()));
  CHECK(t->integral()[0] == doctest::Approx(0.01));
  CHECK(t->integral()[1] == doctest::Approx(-0.02));
}

TEST_CASE("PID: integrator freezes while saturated in the error's direction") {
  PID<2>::Params p;
  p.Kp = V2(1, 1);
  p.Ki = V2(100, 100);
  p.Kv = V2::Zero();
  auto c = PID<2>::create(V2(5, 5), p);
  REQUIRE(c.ok());
  ArmState<2> x;
  JointReference<2> r;
  r.q = V2(1, 0);
  V2 tau = V2::Zero();
  for (int k = 0; k < 5000; ++k) tau = c->update(x, r);
  // Without anti-windup the integral would reach 5 s * 1 rad; with it, it stops once
  // Kp e + Ki I exceeds the 5 N m limit: I <= (5 - 1) / 100 + one sample.
  CHECK(c->integral()[0] <= 0.04 + 1e-3 + 1e-12);
  CHECK(tau[0] == doctest::Approx(5.0).epsilon(0.03));
}

TEST_CASE("PID: bad samples hold, then latch zero; state untouched") {
  auto c = PID<2>::create(V2(50, 50), {});
  REQUIRE(c.ok());
  ArmState<2> x;
  JointReference<2> r;
  r.q = V2(0.2, 0.1);
  V2 tau = c->update(x, r);
  const V2 integral = c->integral();
  ArmState<2> bad = x;
  bad.q[1] = std::nan("");
  for (int k = 1; k <= 9; ++k) {
    const V2 held = c->update(bad, r);
    CHECK(held == tau);
    CHECK(c->status().fault);
    CHECK_FALSE(c->status().fault_latched);
  }
  CHECK(c->integral() == integral);
  CHECK(c->update(bad, r) == V2::Zero());  // 10th bad sample in a row
  CHECK(c->status().fault_latched);
  CHECK(c->update(x, r) == V2::Zero());  // latched until reset
  c->reset(x);
  CHECK(c->update(x, r).norm() > 0);
  CHECK_FALSE(c->status().fault);
}

TEST_CASE("PID update allocates nothing") {
  auto c = PID<2>::create(V2(50, 50), {});
  ArmState<2> x;
  JointReference<2> r;
  r.q = V2(0.2, 0.1);
  fuzzyarm_test::AllocationGuard guard;
  double sum = 0;
  for (int k = 0; k < 1000; ++k) sum += c->update(x, r)[0];
  CHECK(guard.allocations() == 0);
  CHECK(std::isfinite(sum));
}
