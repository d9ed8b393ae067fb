#include <doctest/doctest.h>

#include <cmath>
#include <fuzzyarm/control/fuzzy_pd_gravity.hpp>
#include <fuzzyarm/control/modified_pd_gravity.hpp>
#include <fuzzyarm/model/integrator.hpp>
#include <fuzzyarm/model/models.hpp>

#include "alloc_counter.hpp"
#include "engine_once.hpp"

using namespace fuzzyarm;
using V2 = Eigen::Vector2d;

TEST_CASE("FuzzyPDGravity (7 and 49 rules) brings the Pelican to the step target") {
  auto arm = pelican<double>();
  for (auto base : {FuzzyRuleBase::SevenRules, FuzzyRuleBase::FortyNineRules}) {
    auto p = FuzzyPDGravity<2>::defaults_for(*arm);
    p.rule_base = base;
    auto c = FuzzyPDGravity<2>::create(*arm, p);
    REQUIRE(c.ok());
    V2 q = V2::Zero(), qd = V2::Zero();
    ArmState<2> x;
    JointReference<2> r;
    r.q = V2(M_PI / 10, M_PI / 30);
    for (int k = 0; k < 3000; ++k) {
      x.q = q;
      x.qd = qd;
      const V2 tau = c->update(x, r);
      for (int j = 0; j < 10; ++j) rk4_step(*arm, q, qd, tau, 1e-4);
    }
    CHECK((r.q - q).cwiseAbs().maxCoeff() < 1e-3);
    CHECK(c->status().fuzzy_no_rule == 0);
  }
}

TEST_CASE("FuzzyPDGravity with theta = 0, tuning off and M^ = I equals ModifiedPDGravity") {
  auto arm = pelican<double>();
  auto p = FuzzyPDGravity<2>::defaults_for(*arm);
  p.theta.setZero();
  p.tuning.mode = TuningMode::Off;
  p.inertia = InertiaEstimate::Identity;
  p.Kp = V2(30, 30);
  p.Kv = V2(7, 3);
  auto f = FuzzyPDGravity<2>::create(*arm, p);
  auto m = ModifiedPDGravity<2>::create(*arm, {});
  REQUIRE(f.ok());
  REQUIRE(m.ok());
  V2 q = V2::Zero(), qd = V2::Zero();
  ArmState<2> x;
  JointReference<2> r;
  r.q = V2(0.7, -0.4);  // a step: qdd_d = 0
  for (int k = 0; k < 2000; ++k) {
    x.q = q;
    x.qd = qd;
    const V2 tf = f->update(x, r);
    const V2 tm = m->update(x, r);
    REQUIRE(tf == tm);  // exactly, sample by sample
    for (int j = 0; j < 10; ++j) rk4_step(*arm, q, qd, tf, 1e-4);
  }
}

TEST_CASE("FuzzyPDGravity rejects a fuzzy system of the wrong shape and bad scales") {
  auto arm = pelican<double>();
  auto p = FuzzyPDGravity<2>::defaults_for(*arm);
  p.E[1] = 0;
  p.rule_base = FuzzyRuleBase::FortyNineRules;
  auto c = FuzzyPDGravity<2>::create(*arm, p);
  REQUIRE_FALSE(c.ok());
  CHECK(std::string(c.error().message()).find("E[1]") != std::string::npos);
}

TEST_CASE("FuzzyPDGravity update allocates nothing (N = 2 and N = 6, 7 and 49 rules)") {
  auto pel = pelican<double>();
  auto puma = puma560<double>();
  auto p2 = FuzzyPDGravity<2>::defaults_for(*pel);
  auto p6 = FuzzyPDGravity<6>::defaults_for(*puma);
  p6.rule_base = FuzzyRuleBase::FortyNineRules;
  auto c2 = FuzzyPDGravity<2>::create(*pel, p2);
  auto c6 = FuzzyPDGravity<6>::create(*puma, p6);
  REQUIRE(c2.ok());
  REQUIRE(c6.ok());
  ArmState<2> x2;
  JointReference<2> r2;
  r2.q = V2(0.3, 0.1);
  ArmState<6> x6;
  JointReference<6> r6;
  r6.q.setConstant(0.2);
  fuzzyarm_test::AllocationGuard guard;
  double sum = 0;
  for (int k = 0; k < 200; ++k) sum += c2->update(x2, r2).sum() + c6->update(x6, r6).sum();
  CHECK(guard.allocations() == 0);
  CHECK(std::isfinite(sum));
}

TEST_CASE("FuzzyPDGravity in float matches double") {
  auto arm = pelican<double>();
  auto armf = arm->cast<float>();
  auto cd = FuzzyPDGravity<2>::create(*arm, FuzzyPDGravity<2>::defaults_for(*arm));
  auto cf = FuzzyPDGravity<2, float>::create(armf, FuzzyPDGravity<2, float>::defaults_for(armf));
  REQUIRE(cf.ok());
  ArmState<2> xd;
  JointReference<2> rd;
  rd.q = V2(0.2, 0.05);
  xd.qd = V2(0.1, -0.3);
  ArmState<2, float> xf;
  JointReference<2, float> rf;
  xf.qd = xd.qd.cast<float>();
  rf.q = rd.q.cast<float>();
  for (int k = 0; k < 10; ++k) {
    const V2 a = cd->update(xd, rd);
    const Eigen::Vector2f b = cf->update(xf, rf);
    CHECK(b.cast<double>().isApprox(a, 1e-4));
  }
}

TEST_CASE("49-rule base with product AND and singleton outputs makes the fuzzy term linear") {
  // Sugeno form of pd_rule_base(): product AND, singleton consequents at the labels' centres
  // k/3, weighted average. The triangles form a partition of unity that reproduces linear
  // functions, so F(e_n, de_n) = e_n + de_n wherever no clipped label (|i + j| > 3) fires.
  fuzzy::SystemSpec spec = fuzzy::pd_rule_base_spec();
  spec.type = fuzzy::FisType::sugeno;
  spec.and_op = fuzzy::AndOp::prod;
  spec.defuzz = fuzzy::Defuzz::wtaver;
  for (int k = 0; k < 7; ++k) {
    spec.outputs[0].terms[k].kind = fuzzy::Mf::constant;
    spec.outputs[0].terms[k].params = {(k - 3) / 3.0};
  }
  auto system = fuzzy::compile<double>(spec);
  REQUIRE(system.ok());

  auto arm = pelican<double>();
  auto p = FuzzyPDGravity<2>::defaults_for(*arm);
  p.rule_base = FuzzyRuleBase::FortyNineRules;
  p.tuning.mode = TuningMode::Off;
  p.E = V2(0.5, 0.4);
  p.dE = V2(5, 4);
  auto c = FuzzyPDGravity<2>::create(*arm, p, *system);
  REQUIRE(c.ok());
  ArmState<2> x;
  JointReference<2> r;
  int checked = 0;
  for (double e0 = -0.1; e0 <= 0.1; e0 += 0.05) {
    for (double e1 = -0.08; e1 <= 0.08; e1 += 0.04) {
      r.q = V2(e0, e1);  // x.q = 0: e = r.q, and right after reset de_f = 0
      c->reset(x);
      c->update(x, r);
      for (int i = 0; i < 2; ++i) {
        const double en = r.q[i] / p.E[i];  // de_n = 0 on the first sample
        CHECK(c->fuzzy_torque()[i] == doctest::Approx(p.theta[i] * en).epsilon(1e-12));
      }
      // A second sample with a moving error exercises de_f too: u = e_n + de_n.
      const V2 e_prev = r.q;
      x.q = V2(0.002, -0.002);
      c->update(x, r);
      const auto sec = boundary_derivative_section<double>(20000, 20000, 1e-3, Discretization::Tustin);
      for (int i = 0; i < 2; ++i) {
        const double e = r.q[i] - x.q[i];
        const double de_f = sec.b0 * e + sec.b1 * e_prev[i];
        CHECK(std::abs(de_f / p.dE[i]) > 0.05);  // the derivative input really moves
        const double expected = p.theta[i] * (e / p.E[i] + de_f / p.dE[i]);
        CHECK(c->fuzzy_torque()[i] == doctest::Approx(expected).epsilon(1e-12));
      }
      ++checked;
      x.q.setZero();
    }
  }
  CHECK(checked == 25);
}
