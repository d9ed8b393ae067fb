// The skeleton every controller gets from ControllerBase (control/controller_base.hpp): the
// default factory (validate, then configure_internal, then the safety stage; the first error
// wins), the accessors, the default hooks, and what reset(state) does with the state: it seeds
// the plausibility stage's last sample, so the first update after it is checked for a step.
#include <doctest/doctest.h>

#include <cmath>
#include <fuzzyarm/control/computed_torque.hpp>
#include <fuzzyarm/control/fuzzy_pd_gravity.hpp>
#include <fuzzyarm/control/modified_pd_gravity.hpp>
#include <fuzzyarm/control/pd_gravity.hpp>
#include <fuzzyarm/control/pid.hpp>
#include <fuzzyarm/model/models.hpp>
#include <limits>
#include <string>
#include <type_traits>

#include "alloc_counter.hpp"
#include "engine_once.hpp"

using namespace fuzzyarm;
using V2 = Eigen::Vector2d;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool mentions(const Error& e, const char* what) {
  return std::string(e.message()).find(what) != std::string::npos;
}

// A controller written only against the base, as docs/DESIGN.md tells: Params, validate and the
// law; no Pending, commit, reset_internal or configure_internal (the base's empty hooks).
struct GravityOnlyParams {
  double scale = 1.0;
  ControllerSettings<2> settings{};
};

class GravityOnly : public ControllerBase<GravityOnly, 2, double, GravityOnlyParams> {
  using Base = ControllerBase<GravityOnly, 2, double, GravityOnlyParams>;
  friend Base;
  using Base::Base;

  static Status validate(const Model&, const Params& p) noexcept {
    if (!(p.scale >= 0)) return Error::make(ErrorKind::invalid_value, "scale must be >= 0, got ", p.scale);
    return Status::success();
  }
  Vector compute(const State& x, const Reference&, Pending&) noexcept {
    return params_.scale * model_.gravity(x.q);
  }
};

JointReference<2> target() {
  JointReference<2> r;
  r.q = V2(0.3, -0.1);
  return r;
}

ArmState<2> at(double q0, double q1) {
  ArmState<2> x;
  x.q = V2(q0, q1);
  return x;
}

// reset(x) remembers x: a 5 rad jump from it (within the 100 rad position bound, beyond the
// 1 rad step bound) is a bad sample; reset() forgets the arm, so the same sample is accepted.
template <class C>
void check_reset_seeds_the_step_check(C c) {
  const ArmState<2> start = at(1.0, -0.5), jumped = at(6.0, -0.5);
  fuzzyarm_test::AllocationGuard alloc;
  c.reset(start);
  c.update(jumped, target());
  CHECK(c.status().fault);
  CHECK(c.status().implausible == kPositionStep);
  CHECK(c.status().implausible_joint == 0);
  c.update(start, target());  // the state given, no step: accepted
  CHECK(!c.status().fault);

  c.reset();
  c.update(jumped, target());
  CHECK(!c.status().fault);

  // A state that cannot be the arm's (not finite, or beyond the absolute bound) is not
  // remembered: as reset().
  for (const ArmState<2>& impossible : {at(kNaN, 0), at(1e3, 0)}) {
    c.reset(impossible);
    c.update(jumped, target());
    CHECK(!c.status().fault);
  }
  CHECK(alloc.allocations() == 0);
}

// reset(x) clears everything a run left (filters, integrator, tuner, latched fault): the used
// controller then gives the same torques, bit for bit, as an unused copy reset to the same x.
template <class C>
void check_reset_clears_the_history(const C& fresh) {
  C used = fresh, unused = fresh;
  for (int k = 0; k < 200; ++k) used.update(at(0.001 * k, -0.002 * k), target());
  for (int k = 0; k < 10; ++k) used.update(at(kNaN, 0), target());
  REQUIRE(used.status().fault_latched);
  const ArmState<2> start = at(0.05, 0.02);
  used.reset(start);
  unused.reset(start);
  int mismatches = 0;
  for (int k = 0; k < 300; ++k) {
    const ArmState<2> x = at(0.05 + 0.0005 * k, 0.02 - 0.0003 * k);
    if (!(used.update(x, target()) == unused.update(x, target()))) ++mismatches;
  }
  CHECK(mismatches == 0);
  CHECK(!used.status().fault_latched);
}

template <class C>
void check_reset(const C& c) {
  check_reset_seeds_the_step_check(c);
  check_reset_clears_the_history(c);
}

}  // namespace

// Only PID (a batch simulation's std::variant default-constructs its first alternative) is
// default-constructible; the others exist only through create().
static_assert(std::is_default_constructible<PID<2>>::value, "PID() as before");
static_assert(!std::is_default_constructible<PDGravity<2>>::value, "no unconfigured controller");
static_assert(!std::is_default_constructible<FuzzyPDGravity<2>>::value, "no unconfigured controller");
static_assert(!std::is_constructible<PDGravity<2>, const Arm<2>&, const PDGravity<2>::Params&>::value,
              "the (model, params) constructor skips validation: create() only");
static_assert(std::is_same<PDGravity<2>::Model, Arm<2>>::value && std::is_same<PID<2>::Model, NoModel>::value,
              "the Model each controller computes with");

TEST_CASE("controller base: reset(state) seeds the step check, and clears every history") {
  const auto pel = pelican<double>();
  REQUIRE(pel.ok());
  SUBCASE("PID") {
    check_reset(*PID<2>::create(*pel, {}));
  }
  SUBCASE("PDGravity") {
    check_reset(*PDGravity<2>::create(*pel, {}));
  }
  SUBCASE("ComputedTorque") {
    check_reset(*ComputedTorque<2>::create(*pel, {}));
  }
  SUBCASE("ModifiedPDGravity") {
    check_reset(*ModifiedPDGravity<2>::create(*pel, {}));
  }
  SUBCASE("FuzzyPDGravity") {
    check_reset(*FuzzyPDGravity<2>::create(*pel, FuzzyPDGravity<2>::defaults_for(*pel)));
  }
  SUBCASE("a controller with only the base's hooks") {
    check_reset(*GravityOnly::create(*pel, {}));
  }
}

TEST_CASE("controller base: create keeps model and params, and validation comes first") {
  const auto pel = pelican<double>();
  REQUIRE(pel.ok());
  ModifiedPDGravity<2>::Params p;
  p.Kp = V2(40, 35);
  p.derivative.A = V2(1000, 2000);
  auto c = ModifiedPDGravity<2>::create(*pel, p);
  REQUIRE(c.ok());
  CHECK(c->params().Kp == p.Kp);
  CHECK(c->params().derivative.A == p.derivative.A);
  CHECK(c->model().torque_limits() == pel->torque_limits());
  CHECK(c->torque_limits() == pel->torque_limits());

  // Three bad fields: the controller's own validate() names its gain first, then its filter
  // (configure_internal), then the safety stage.
  p.Kv[1] = -1;
  p.derivative.A[0] = 0;
  p.settings.max_hold_cycles = 0;
  auto e1 = ModifiedPDGravity<2>::create(*pel, p);
  REQUIRE(!e1.ok());
  CHECK(mentions(e1.error(), "Kv[1]"));
  p.Kv[1] = 3;
  auto e2 = ModifiedPDGravity<2>::create(*pel, p);
  REQUIRE(!e2.ok());
  CHECK(mentions(e2.error(), "boundary derivative A[0]"));
  p.derivative.A[0] = 1000;
  auto e3 = ModifiedPDGravity<2>::create(*pel, p);
  REQUIRE(!e3.ok());
  CHECK(mentions(e3.error(), "max_hold_cycles"));

  // PID: no model, built from torque limits; a bad limit is the safety stage's error.
  auto pid = PID<2>::create(V2(5, 0), {});
  REQUIRE(!pid.ok());
  CHECK(mentions(pid.error(), "torque limit [1]"));

  // FuzzyPDGravity checks the fuzzy system it is given after its gains.
  auto one_input = fuzzy::single_input_rule_base<double>(fuzzy::BuiltinOptions{});
  REQUIRE(one_input.ok());
  auto fp = FuzzyPDGravity<2>::defaults_for(*pel);
  fp.E[0] = 0;
  auto f1 = FuzzyPDGravity<2>::create(*pel, fp, *one_input);
  REQUIRE(!f1.ok());
  CHECK(mentions(f1.error(), "E[0]"));

  // The base-only controller: its validate() runs, its accessors work.
  GravityOnlyParams gp;
  gp.scale = -1;
  auto g = GravityOnly::create(*pel, gp);
  REQUIRE(!g.ok());
  CHECK(mentions(g.error(), "scale must be >= 0, got -1"));
  gp.scale = 0.5;
  auto h = GravityOnly::create(*pel, gp);
  REQUIRE(h.ok());
  CHECK(h->params().scale == 0.5);
  const ArmState<2> x = at(0.4, 0.7);
  const V2 half = 0.5 * pel->gravity(x.q);
  CHECK(h->update(x, target()) == half.cwiseMax(-pel->torque_limits()).cwiseMin(pel->torque_limits()));
}
