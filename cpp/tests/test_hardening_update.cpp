// Hardening: update() under random and adversarial states, references and parameters (NaN,
// infinities, huge values, denormals, signed zeros). Whatever comes in, the torque is finite and
// within the limits, nothing allocates, and the fault policy of SafetyStage holds: a rejected
// sample repeats the last accepted torque, max_hold_cycles rejections in a row give zero torque
// and a latched fault that only reset() clears.
// Samples per controller: 10^6, or FUZZYARM_HARDENING_SAMPLES from the environment.
#include <doctest/doctest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fuzzyarm/control/computed_torque.hpp>
#include <fuzzyarm/control/fuzzy_pd_gravity.hpp>
#include <fuzzyarm/control/modified_pd_gravity.hpp>
#include <fuzzyarm/control/pd_gravity.hpp>
#include <fuzzyarm/control/pid.hpp>
#include <fuzzyarm/model/models.hpp>
#include <limits>
#include <string>

#include "alloc_counter.hpp"
#include "engine_once.hpp"

using namespace fuzzyarm;

namespace {

long samples_per_controller() {
  const char* s = std::getenv("FUZZYARM_HARDENING_SAMPLES");
  const long n = s ? std::atol(s) : 0;
  return n > 0 ? n : 1000000L;
}

// splitmix64: small, fast, deterministic.
struct Rng {
  std::uint64_t s;
  std::uint64_t next() noexcept {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  bool chance(double p) noexcept { return uniform() < p; }
};

// One adversarial scalar of type S.
template <class S>
S adversarial(Rng& g) noexcept {
  using L = std::numeric_limits<S>;
  const double u = g.uniform();
  const S sign = g.chance(0.5) ? S(1) : S(-1);
  if (u < 0.05) return L::quiet_NaN();
  if (u < 0.08) return -L::quiet_NaN();
  if (u < 0.12) return sign * L::infinity();
  if (u < 0.16) return sign * L::max();
  if (u < 0.22) {  // huge: 2^20 .. 2^920, capped at the type's maximum
    const double h = std::ldexp(1.0 + g.uniform(), 20 + static_cast<int>(g.next() % 900));
    return sign * (h > static_cast<double>(L::max()) ? L::max() : static_cast<S>(h));
  }
  if (u < 0.28) return sign * L::denorm_min() * static_cast<S>(1 + g.next() % 1000);  // denormal
  if (u < 0.31) return sign * L::min();                                               // smallest normal
  if (u < 0.34) return sign * S(0);
  if (u < 0.45) return sign * static_cast<S>(g.uniform() * 1e6);
  return static_cast<S>((g.uniform() - 0.5) * 20.0);  // ordinary
}

template <int N, class S>
void fill(Eigen::Matrix<S, N, 1>& v, Rng& g, bool ordinary, double ordinary_span = 6.0) noexcept {
  for (int i = 0; i < N; ++i)
    v[i] = ordinary ? static_cast<S>((g.uniform() - 0.5) * ordinary_span) : adversarial<S>(g);
}

template <int N, class S>
bool finite(const Eigen::Matrix<S, N, 1>& v) {
  for (int i = 0; i < N; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

// Runs `n` adversarial samples through controller `c`; returns how many were accepted.
template <class C>
long hammer(C& c, long n, std::uint64_t seed, int max_hold) {
  constexpr int N = C::Vector::RowsAtCompileTime;
  using S = typename C::Vector::Scalar;
  using Vec = typename C::Vector;
  Rng g{seed};
  typename C::State x;
  typename C::Reference r;
  const Vec limits = c.torque_limits();
  Vec last = Vec::Zero();
  int bad = 0;
  long accepted = 0, failures = 0;
  bool latched = false;
  fuzzyarm_test::AllocationGuard alloc;
  for (long k = 0; k < n; ++k) {
    // Mostly ordinary samples with adversarial components mixed in, so filters and tuners carry
    // state between bad samples; sometimes a whole adversarial sample.
    const double mode = g.uniform();
    const bool all_ordinary = mode < 0.55;
    const bool all_adversarial = mode > 0.9;
    // Ordinary positions within +-0.45 rad, so consecutive ordinary samples pass the default
    // plausibility step bound (1 rad at 1 kHz); larger jumps are the adversarial part.
    fill<N, S>(x.q, g, all_ordinary || (!all_adversarial && g.chance(0.7)), 0.9);
    fill<N, S>(x.qd, g, all_ordinary || (!all_adversarial && g.chance(0.7)));
    fill<N, S>(r.q, g, all_ordinary || (!all_adversarial && g.chance(0.7)));
    fill<N, S>(r.qd, g, all_ordinary || (!all_adversarial && g.chance(0.8)));
    fill<N, S>(r.qdd, g, all_ordinary || (!all_adversarial && g.chance(0.8)));
    const bool input_finite = finite<N, S>(x.q) && finite<N, S>(x.qd) && finite<N, S>(r.q) &&
                              finite<N, S>(r.qd) && finite<N, S>(r.qdd);
    const Vec tau = c.update(x, r);
    const ControlStatus& st = c.status();
    bool ok = finite<N, S>(tau);
    for (int i = 0; i < N && ok; ++i) ok = !(tau[i] > limits[i]) && !(tau[i] < -limits[i]);
    if (!input_finite || latched) ok = ok && st.fault;  // a bad sample is never accepted
    if (st.fault) {
      if (!latched && ++bad >= max_hold) latched = true;
      ok = ok && st.fault_latched == latched && st.consecutive_bad_samples == bad;
      ok = ok && (latched ? tau == Vec::Zero() : tau == last);  // hold, then zero
    } else {
      ++accepted;
      bad = 0;
      last = tau;
      ok = ok && st.consecutive_bad_samples == 0 && !st.fault_latched;
    }
    if (!ok && ++failures <= 5) {
      FAIL_CHECK("sample " << k << ": tau = " << tau.transpose() << " fault " << st.fault << " latched "
                           << st.fault_latched << " bad " << st.consecutive_bad_samples << " (expected "
                           << bad << ")");
    }
    if (latched && g.chance(0.05)) {  // only reset() leaves the latched state
      c.reset();
      latched = false;
      bad = 0;
      last = Vec::Zero();
    }
  }
  CHECK(failures == 0);
  CHECK(alloc.allocations() == 0);
  return accepted;
}

template <class C>
void hammer_and_report(const char* name, C c, std::uint64_t seed) {
  const long n = samples_per_controller();
  const long accepted = hammer(c, n, seed, 10);
  MESSAGE(std::string(name) << ": " << n << " adversarial samples, " << accepted << " accepted");
  CHECK(accepted > n / 10);  // the test reaches the accepted path too
  CHECK(accepted < n);
}

}  // namespace

TEST_CASE("hardening: update() of every controller under adversarial inputs") {
  const auto pel = pelican<double>();
  REQUIRE(pel.ok());
  SUBCASE("PDGravity") {
    auto c = PDGravity<2>::create(*pel, {});
    REQUIRE(c.ok());
    hammer_and_report("PDGravity<2>", *c, 1);
  }
  SUBCASE("ComputedTorque") {
    auto c = ComputedTorque<2>::create(*pel, {});
    REQUIRE(c.ok());
    hammer_and_report("ComputedTorque<2>", *c, 2);
  }
  SUBCASE("ModifiedPDGravity") {
    auto c = ModifiedPDGravity<2>::create(*pel, {});
    REQUIRE(c.ok());
    hammer_and_report("ModifiedPDGravity<2>", *c, 3);
  }
  SUBCASE("PID") {
    auto c = PID<2>::create(*pel, {});
    REQUIRE(c.ok());
    hammer_and_report("PID<2>", *c, 4);
  }
  SUBCASE("FuzzyPDGravity, 7 rules") {
    auto c = FuzzyPDGravity<2>::create(*pel, FuzzyPDGravity<2>::defaults_for(*pel));
    REQUIRE(c.ok());
    hammer_and_report("FuzzyPDGravity<2> 7 rules", *c, 5);
  }
  SUBCASE("FuzzyPDGravity, 49 rules") {
    auto p = FuzzyPDGravity<2>::defaults_for(*pel);
    p.rule_base = FuzzyRuleBase::FortyNineRules;
    auto c = FuzzyPDGravity<2>::create(*pel, p);
    REQUIRE(c.ok());
    hammer_and_report("FuzzyPDGravity<2> 49 rules", *c, 6);
  }
  SUBCASE("FuzzyPDGravity in float, over a SystemView") {
    const Arm<2, float> armf = pel->cast<float>();
    const auto sys = fuzzy::single_input_rule_base<float>(fuzzy::BuiltinOptions{});
    REQUIRE(sys.ok());
    using C = FuzzyPDGravity<2, float, fuzzy::SystemView<float>>;
    auto c = C::create(armf, C::defaults_for(armf), sys->view());
    REQUIRE(c.ok());
    hammer_and_report("FuzzyPDGravity<2, float, SystemView>", *c, 7);
  }
}

TEST_CASE("hardening: FuzzyPDGravity over a SystemView equals the owning System") {
  const auto pel = pelican<double>();
  const auto sys = fuzzy::pd_rule_base<double>(fuzzy::BuiltinOptions{});
  REQUIRE(sys.ok());
  auto p = FuzzyPDGravity<2>::defaults_for(*pel);
  p.rule_base = FuzzyRuleBase::FortyNineRules;
  auto owning = FuzzyPDGravity<2>::create(*pel, p, *sys);
  auto viewed = FuzzyPDGravity<2, double, fuzzy::SystemView<double>>::create(*pel, p, sys->view());
  REQUIRE(owning.ok());
  REQUIRE(viewed.ok());
  Rng g{11};
  ArmState<2> x;
  JointReference<2> r;
  for (int k = 0; k < 20000; ++k) {
    fill<2, double>(x.q, g, true);
    fill<2, double>(x.qd, g, true);
    fill<2, double>(r.q, g, true);
    const Eigen::Vector2d a = owning->update(x, r), b = viewed->update(x, r);
    REQUIRE(a == b);
    REQUIRE(owning->fuzzy_torque() == viewed->fuzzy_torque());
  }
  // The view's shape is checked like the owning system's.
  fuzzy::SystemView<double> wrong = sys->view();
  wrong.n_out = 2;
  CHECK(!FuzzyPDGravity<2, double, fuzzy::SystemView<double>>::create(*pel, p, wrong).ok());
}

TEST_CASE("hardening: adversarial parameters are rejected at create() or give finite torques") {
  const auto pel = pelican<double>();
  const auto sys7 = fuzzy::single_input_rule_base<double>(fuzzy::BuiltinOptions{});
  const auto sys49 = fuzzy::pd_rule_base<double>(fuzzy::BuiltinOptions{});
  REQUIRE(sys7.ok());
  REQUIRE(sys49.ok());
  Rng g{99};
  auto gain = [&](Eigen::Vector2d& v, double ordinary_scale) {
    for (int i = 0; i < 2; ++i) v[i] = g.chance(0.6) ? g.uniform() * ordinary_scale : adversarial<double>(g);
  };
  long created = 0, rejected = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    auto p = FuzzyPDGravity<2>::defaults_for(*pel);
    gain(p.Kp, 200);
    gain(p.Kv, 40);
    gain(p.theta, 10);
    gain(p.E, 2);
    gain(p.dE, 10);
    gain(p.lambda, 20);
    gain(p.S_scale, 10);
    if (g.chance(0.3)) p.settings.Ts = adversarial<double>(g);
    if (g.chance(0.2)) p.settings.max_hold_cycles = static_cast<int>(g.next() % 5) - 1;
    if (g.chance(0.3)) gain(p.derivative.A, 40000);
    if (g.chance(0.3)) gain(p.derivative.Kf, 40000);
    p.rule_base = g.chance(0.5) ? FuzzyRuleBase::SevenRules : FuzzyRuleBase::FortyNineRules;
    auto c = FuzzyPDGravity<2>::create(*pel, p, p.rule_base == FuzzyRuleBase::SevenRules ? *sys7 : *sys49);
    if (!c) {
      ++rejected;
      CHECK(c.error().message()[0] != '\0');
      continue;
    }
    ++created;
    hammer(*c, 300, 1000 + trial, p.settings.max_hold_cycles);
  }
  MESSAGE("adversarial parameter sets: " << created << " created, " << rejected
                                         << " rejected with a message");
  CHECK(created > 0);
  CHECK(rejected > 0);
}
