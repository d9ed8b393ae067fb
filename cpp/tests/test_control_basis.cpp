// FuzzyPDGravity with the basis-function term (control/basis_term.hpp): the term is Theta zeta of
// the measured state, the rest of eq. 26 unchanged; the adaptive law moves Theta only outside
// the dead zone, within the bound, allocation-free, and reset() restores it.
#include <doctest/doctest.h>

#include <cmath>
#include <fuzzyarm/control/fuzzy_pd_gravity.hpp>
#include <fuzzyarm/model/models.hpp>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "engine_once.hpp"

using namespace fuzzyarm;
using V2 = Eigen::Vector2d;

namespace {
// q2, qd1, qd2 (the variables of the two-link arm's B + C).
const fuzzy::BasisAxis kAxes[3] = {{-2.0, 2.0, 5}, {-6.0, 6.0, 5}, {-6.0, 6.0, 5}};
const std::int32_t kSources[3] = {1, 2, 3};

fuzzy::BasisExpansion<double> expansion(double joint1_value, double joint2_value) {
  auto e = fuzzy::BasisExpansion<double>::make(kAxes, 3, 2);
  REQUIRE(e.ok());
  std::vector<double> theta(static_cast<std::size_t>(2 * e->num_rules()));
  for (int r = 0; r < e->num_rules(); ++r) {
    theta[static_cast<std::size_t>(r)] = joint1_value;
    theta[static_cast<std::size_t>(e->num_rules() + r)] = joint2_value;
  }
  REQUIRE(e->set_theta(theta.data(), static_cast<long>(theta.size())).ok());
  return *e;
}
}  // namespace

TEST_CASE("FuzzyPDGravity with a basis term adds Theta zeta(q, qd) to the Mamdani-free law") {
  auto arm = pelican<double>();
  auto p = FuzzyPDGravity<2>::defaults_for(*arm);
  auto none = p;
  none.theta.setZero();  // the reference: the same law without a fuzzy term
  auto reference = FuzzyPDGravity<2>::create(*arm, none);
  auto term = BasisTerm<2>::make(expansion(1.5, -0.25), kSources, 3);
  REQUIRE(term.ok());
  auto c = FuzzyPDGravity<2>::create(*arm, p, *term);
  REQUIRE(reference.ok());
  REQUIRE(c.ok());
  REQUIRE(c->basis_term() != nullptr);
  CHECK(reference->basis_term() == nullptr);
  ArmState<2> x;
  x.q = V2(0.1, -0.4);
  x.qd = V2(0.7, 2.0);
  JointReference<2> r;
  r.q = V2(0.3, 0.2);
  const V2 tau = c->update(x, r), tau0 = reference->update(x, r);
  // A constant consequent per joint: the partition of unity makes the term that constant.
  CHECK(tau[0] - tau0[0] == doctest::Approx(1.5).epsilon(1e-12));
  CHECK(tau[1] - tau0[1] == doctest::Approx(-0.25).epsilon(1e-12));
  CHECK(c->fuzzy_torque()[0] == doctest::Approx(1.5));
  CHECK(c->status().fuzzy_no_rule == 0);
}

TEST_CASE("basis term: the adaptive law is bounded, has a dead zone, allocates nothing and resets") {
  auto arm = pelican<double>();
  auto p = FuzzyPDGravity<2>::defaults_for(*arm);
  BasisAdaptation<double> law;
  law.gamma = 50.0;
  law.bound = 2.0;
  law.dead_zone = 0.05;
  auto term = BasisTerm<2>::make(expansion(0.0, 0.0), kSources, 3, law);
  REQUIRE(term.ok());
  auto c = FuzzyPDGravity<2>::create(*arm, p, *term);
  REQUIRE(c.ok());
  ArmState<2> x;
  x.q = V2(0.0, 0.3);
  x.qd = V2(0.0, 0.0);
  JointReference<2> r;
  r.q = V2(0.5, 0.3);  // joint 1 lags (s > 0), joint 2 is on target (s = 0, in the dead zone)
  c->update(x, r);
  const double first = c->fuzzy_torque()[0];
  fuzzyarm_test::AllocationGuard guard;
  for (int k = 0; k < 2000; ++k) c->update(x, r);
  CHECK(guard.allocations() == 0);
  // Theta of joint 1 grew (s > 0: the torque pushes the lagging joint on) up to its bound ...
  CHECK(first == doctest::Approx(0.0));
  CHECK(c->fuzzy_torque()[0] == doctest::Approx(2.0).epsilon(1e-12));
  for (double v : c->basis_term()->expansion().theta()) CHECK(std::fabs(v) <= 2.0 + 1e-15);
  // ... joint 2's did not move (dead zone).
  CHECK(c->fuzzy_torque()[1] == 0.0);
  c->reset();
  c->update(x, r);
  CHECK(c->fuzzy_torque()[0] == doctest::Approx(0.0));
}

TEST_CASE("basis term: a bad configuration is an error naming it") {
  const auto message = [](auto made) {
    return made.ok() ? std::string("ok") : std::string(made.error().message());
  };
  const std::int32_t bad_source[3] = {1, 2, 4};
  CHECK(message(BasisTerm<2>::make(expansion(0, 0), bad_source, 3)) ==
        "basis term: input source 2 is 4; must be in [0, 4) (q_j: j, qd_j: N + j)");
  CHECK(message(BasisTerm<2>::make(expansion(0, 0), kSources, 2)) ==
        "basis term: 2 input sources for an expansion of 3 inputs");
  BasisAdaptation<double> law;
  law.bound = 1.0;
  CHECK(message(BasisTerm<2>::make(expansion(1.5, 0), kSources, 3, law)) == "ok");  // fixed Theta: no bound
  law.gamma = 1.0;
  CHECK(message(BasisTerm<2>::make(expansion(1.5, 0), kSources, 3, law)) ==
        "basis term: a consequent is 1.5, beyond the bound 1");
  law.bound = 10.0;
  law.gamma = -1.0;
  CHECK(message(BasisTerm<2>::make(expansion(0, 0), kSources, 3, law)) ==
        "basis term: gamma is -1; must be >= 0");
  auto one_output = fuzzy::BasisExpansion<double>::make(kAxes, 3, 1);
  REQUIRE(one_output.ok());
  CHECK(message(BasisTerm<2>::make(*one_output, kSources, 3)) ==
        "basis term: the expansion has 1 outputs; the arm has 2 joints");
}
