// The plausibility stage of the fault policy: a finite measurement beyond its per-joint bounds
// (position, velocity, their step change since the last accepted sample) is a bad sample,
// exactly like a NaN one. The oracle is the same controller fed NaN at the glitched samples:
// torques, status and every later torque must match it bit for bit, so no filter, integrator
// or tuner ever saw the glitch.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <fuzzyarm/control/fuzzy_pd_gravity.hpp>
#include <fuzzyarm/control/modified_pd_gravity.hpp>
#include <fuzzyarm/control/pid.hpp>
#include <fuzzyarm/model/models.hpp>
#include <limits>

#include "alloc_counter.hpp"
#include "engine_once.hpp"

using namespace fuzzyarm;
using V2 = Eigen::Vector2d;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A smooth 1 Hz motion the arm could make: 0.3 rad amplitude on both joints.
ArmState<2> smooth(int k) {
  const double t = k * 1e-3, w = 2 * M_PI;
  ArmState<2> x;
  x.q = V2(0.3 * std::sin(w * t), -0.3 * std::sin(w * t));
  x.qd = V2(0.3 * w * std::cos(w * t), -0.3 * w * std::cos(w * t));
  return x;
}

JointReference<2> target() {
  JointReference<2> r;
  r.q = V2(M_PI / 10, M_PI / 30);
  return r;
}

// Runs `samples` updates where `corrupt(k, x)` may change the measurement, and the same with
// NaN wherever it did; checks they agree and returns the checks that fired, OR-ed.
template <class C>
std::uint8_t run_against_nan_oracle(C glitched, int samples,
                                    const std::function<bool(int, ArmState<2>&)>& corrupt,
                                    int* rejected = nullptr, bool* latched = nullptr) {
  C oracle = glitched;
  glitched.reset(smooth(0));
  oracle.reset(smooth(0));
  std::uint8_t fired = 0;
  int mismatches = 0, bad = 0;
  for (int k = 0; k < samples; ++k) {
    ArmState<2> x = smooth(k);
    const bool corrupted = corrupt(k, x);
    ArmState<2> y = x;
    if (corrupted) y.q[0] = kNaN;
    const V2 a = glitched.update(x, target()), b = oracle.update(y, target());
    const ControlStatus &sa = glitched.status(), &sb = oracle.status();
    fired |= sa.implausible;
    bad += sa.fault;
    if (!(a == b) || sa.fault != sb.fault || sa.fault_latched != sb.fault_latched) ++mismatches;
    if (!std::isfinite(a[0]) || !std::isfinite(a[1])) ++mismatches;
  }
  CHECK(mismatches == 0);
  if (rejected) *rejected = bad;
  if (latched) *latched = glitched.status().fault_latched;
  return fired;
}

template <class C>
void check_glitches(const C& controller) {
  SUBCASE("a single glitch of 1e10 rad is rejected and leaves no trace") {
    int rejected = 0;
    const auto fired = run_against_nan_oracle(
        controller, 3000,
        [](int k, ArmState<2>& x) {
          if (k != 1000) return false;
          x.q[0] = 1e10;
          return true;
        },
        &rejected);
    CHECK(rejected == 1);
    CHECK((fired & kPositionBound) != 0);
    CHECK((fired & kPositionStep) != 0);
  }
  SUBCASE("a glitch of 1e300 rad and one within the position bound (a 5 rad jump)") {
    for (double glitch : {1e300, 5.0}) {
      int rejected = 0;
      const auto fired = run_against_nan_oracle(
          controller, 2000,
          [glitch](int k, ArmState<2>& x) {
            if (k != 700) return false;
            x.q[0] += glitch;
            return true;
          },
          &rejected);
      CHECK(rejected == 1);
      CHECK((fired & kPositionStep) != 0);
      CHECK(((fired & kPositionBound) != 0) == (glitch > 100));
    }
  }
  SUBCASE("a burst shorter than max_hold_cycles holds, a longer one latches") {
    for (int length : {5, 12}) {
      int rejected = 0;
      bool latched = false;
      run_against_nan_oracle(
          controller, 2000,
          [length](int k, ArmState<2>& x) {
            if (k < 900 || k >= 900 + length) return false;
            x.q[0] = 40.0;  // within the position bound: only the step check catches it
            return true;
          },
          &rejected, &latched);
      if (length < 10) {
        CHECK(rejected == length);
        CHECK(!latched);
      } else {
        CHECK(latched);  // 10 bad samples in a row: zero torque until reset()
      }
    }
  }
  SUBCASE("a slow drift passes the step check and is caught by the position bound") {
    bool latched = false;
    const auto fired = run_against_nan_oracle(
        controller, 4500,
        [](int k, ArmState<2>& x) {
          if (k < 1000) return false;
          x.q[0] += 0.05 * (k - 999);  // 50 rad/s: under the 1 rad step bound even over 10 held samples
          return std::abs(x.q[0]) > 100;
        },
        nullptr, &latched);
    CHECK(fired == kPositionBound);
    CHECK(latched);
  }
}

}  // namespace

TEST_CASE("plausibility: glitches, bursts and drifts are bad samples for every kind of state") {
  const auto pel = pelican<double>();
  REQUIRE(pel.ok());
  SUBCASE("PID (integrator and filter)") {
    auto c = PID<2>::create(*pel, {});
    REQUIRE(c.ok());
    check_glitches(*c);
  }
  SUBCASE("ModifiedPDGravity (boundary derivative filter)") {
    auto c = ModifiedPDGravity<2>::create(*pel, {});
    REQUIRE(c.ok());
    check_glitches(*c);
  }
  SUBCASE("FuzzyPDGravity (online tuner)") {
    auto c = FuzzyPDGravity<2>::create(*pel, FuzzyPDGravity<2>::defaults_for(*pel));
    REQUIRE(c.ok());
    check_glitches(*c);
  }
}

TEST_CASE("plausibility: velocity checks, which joint fired, bounds validated, no allocation") {
  const auto pel = pelican<double>();
  PID<2>::Params p;
  p.settings.plausibility.velocity = V2(50, 20);
  p.settings.plausibility.velocity_step = V2(10, 10);
  auto c = PID<2>::create(*pel, p);
  REQUIRE(c.ok());
  fuzzyarm_test::AllocationGuard alloc;
  ArmState<2> x;
  c->update(x, target());
  CHECK(!c->status().fault);
  x.qd = V2(0, 25);  // joint 1 above its 20 rad/s bound, and a jump of 25 > 10
  c->update(x, target());
  CHECK(c->status().fault);
  CHECK(c->status().implausible == (kVelocityBound | kVelocityStep));
  CHECK(c->status().implausible_joint == 1);
  x.qd = V2(5, 5);  // back within both bounds of the last accepted sample (0, 0)
  c->update(x, target());
  CHECK(!c->status().fault);
  CHECK(c->status().implausible == 0);
  CHECK(alloc.allocations() == 0);
  // The default position step follows the velocity bound and Ts.
  CHECK(c->plausibility_bounds().position_step[0] == doctest::Approx(50 * 1e-3));
  CHECK(c->plausibility_bounds().position_step[1] == doctest::Approx(20 * 1e-3));

  for (double bad : {0.0, -1.0, kNaN}) {
    PID<2>::Params q;
    q.settings.plausibility.position[1] = bad;
    auto r = PID<2>::create(*pel, q);
    REQUIRE(!r.ok());
    CHECK(std::string(r.error().message()).find("max_position[1]") != std::string::npos);
  }
  PID<2>::Params off;  // +inf switches a check off
  off.settings.plausibility.position = V2::Constant(std::numeric_limits<double>::infinity());
  off.settings.plausibility.position_step = V2::Constant(std::numeric_limits<double>::infinity());
  auto d = PID<2>::create(*pel, off);
  REQUIRE(d.ok());
  ArmState<2> far;
  far.q = V2(1e10, 0);
  d->update(far, target());
  CHECK(!d->status().fault);
}

TEST_CASE("plausibility: after lost samples the step bounds scale with the gap") {
  // A network link to the robot loses samples: the first one after a gap of k periods may have
  // moved k times as far as one period allows, and is no glitch.
  const auto pel = pelican<double>();
  PID<2>::Params p;
  p.settings.plausibility.velocity = V2(10, 10);  // position step 10 rad/s x 1 ms = 0.01 rad
  p.settings.plausibility.velocity_step = V2(1, 1);
  auto c = PID<2>::create(*pel, p);
  REQUIRE(c.ok());
  ArmState<2> x;
  c->update(x, target());
  REQUIRE(!c->status().fault);
  ArmState<2> moved;
  moved.q = V2(0.025, 0);  // 2.5 periods of travel at the velocity bound
  moved.qd = V2(2.5, 0);
  auto gap_of = [&](int periods) {
    auto d = *c;  // the same history: the last accepted sample is x
    d.update(moved, target(), periods);
    return d.status();
  };
  CHECK(gap_of(1).implausible == (kPositionStep | kVelocityStep));
  CHECK(gap_of(2).implausible == (kPositionStep | kVelocityStep));
  CHECK(gap_of(3).implausible == 0);
  CHECK(!gap_of(3).fault);
  CHECK(!gap_of(30).fault);
  // The absolute bounds do not scale: 10 rad/s is 10 rad/s however long the gap.
  moved.qd = V2(11, 0);
  CHECK(gap_of(30).implausible == kVelocityBound);
  // periods < 1 is read as 1 (a caller's off-by-one cannot loosen the check).
  moved.qd = V2(2.5, 0);
  CHECK(gap_of(0).implausible == (kPositionStep | kVelocityStep));
  // update(x, r) is update(x, r, 1), bit for bit.
  auto e = *c, f = *c;
  ArmState<2> near;
  near.q = V2(0.005, -0.002);
  near.qd = V2(0.3, 0.1);
  CHECK(e.update(near, target()) == f.update(near, target(), 1));
}
