// Hardening: independent controllers and simulations on several threads give the same results
// as serial runs, bit for bit; shared read-only objects (Arm, fuzzy tables) are safe to share.
// CI also runs this file under ThreadSanitizer (tests/test_hardening.py).
#include <doctest/doctest.h>

#include <atomic>
#include <fuzzyarm/control/computed_torque.hpp>
#include <fuzzyarm/control/fuzzy_pd_gravity.hpp>
#include <fuzzyarm/control/modified_pd_gravity.hpp>
#include <fuzzyarm/control/pd_gravity.hpp>
#include <fuzzyarm/control/pid.hpp>
#include <fuzzyarm/model/integrator.hpp>
#include <fuzzyarm/model/models.hpp>
#include <fuzzyarm/sim/simulator.hpp>
#include <memory>
#include <thread>
#include <variant>
#include <vector>
#include "engine_once.hpp"

using namespace fuzzyarm;
using namespace fuzzyarm::sim;

namespace {
using V2 = Eigen::Vector2d;
using Variant =
    std::variant<PID<2>, PDGravity<2>, ComputedTorque<2>, ModifiedPDGravity<2>, FuzzyPDGravity<2>>;

std::vector<SimulationJob<2, Variant>> jobs_of_every_kind() {
  const auto model = pelican<double>();
  const auto plant = model->with_tip_payload(2.0);
  auto p49 = FuzzyPDGravity<2>::defaults_for(*model);
  p49.rule_base = FuzzyRuleBase::FortyNineRules;
  const Variant controllers[] = {
      Variant(*PID<2>::create(*model, {})),
      Variant(*PDGravity<2>::create(*model, {})),
      Variant(*ComputedTorque<2>::create(*model, {})),
      Variant(*ModifiedPDGravity<2>::create(*model, {})),
      Variant(*FuzzyPDGravity<2>::create(*model, FuzzyPDGravity<2>::defaults_for(*model))),
      Variant(*FuzzyPDGravity<2>::create(*model, p49)),
  };
  std::vector<SimulationJob<2, Variant>> jobs;
  for (int i = 0; i < 12; ++i) {
    SimulationOptions<2> o;
    o.duration = 0.4;
    o.injection = i % 3 == 0 ? DisturbanceInjection::Reference : DisturbanceInjection::Torque;
    o.disturbance_sigma = i % 3 == 0 ? V2(0.05, 0.02) : V2(4.0, 0.6);
    o.measurement_sigma_q = V2(1e-4, 1e-4);
    o.measurement_sigma_qd = V2(1e-3, 1e-3);
    o.seed = 1000 + static_cast<std::uint64_t>(i);
    const AnyReference<2> ref = *StepReference<2>::make(V2::Zero(), V2(0.3 + 0.05 * i, 0.1));
    jobs.push_back({controllers[i % 6], i % 2 ? *plant : *model, ref, o});
  }
  return jobs;
}
}  // namespace

TEST_CASE("hardening: simulate_batch of every controller kind on 1, 2, 3 and 4 threads is identical") {
  const auto jobs = jobs_of_every_kind();
  const auto serial = simulate_batch<2, Variant>(jobs, 1);
  for (unsigned threads : {2u, 3u, 4u}) {
    const auto parallel = simulate_batch<2, Variant>(jobs, threads);
    REQUIRE(parallel.size() == jobs.size());
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      REQUIRE(serial[i].ok());
      REQUIRE(parallel[i].ok());
      CHECK(parallel[i]->q == serial[i]->q);
      CHECK(parallel[i]->qd == serial[i]->qd);
      CHECK(parallel[i]->torque == serial[i]->torque);
      CHECK(parallel[i]->fuzzy_no_rule == serial[i]->fuzzy_no_rule);
      CHECK(parallel[i]->final_error == serial[i]->final_error);
      CHECK(!parallel[i]->diverged);
    }
  }
}

TEST_CASE("hardening: controllers on their own threads sharing one Arm and one set of fuzzy tables") {
  const auto arm = pelican<double>();
  const auto tables = fuzzy::pd_rule_base<double>(fuzzy::BuiltinOptions{});  // shared, read-only
  REQUIRE(tables.ok());
  using C = FuzzyPDGravity<2, double, fuzzy::SystemView<double>>;
  auto p = C::defaults_for(*arm);
  p.rule_base = FuzzyRuleBase::FortyNineRules;
  constexpr int kThreads = 4, kSteps = 3000;
  auto run = [&](int id, std::vector<double>& trace) {
    auto c = C::create(*arm, p, tables->view());
    if (!c) return;
    ArmState<2> x;
    JointReference<2> r;
    r.q = V2(0.2 + 0.1 * id, -0.1 * id);
    V2 q = V2::Zero(), qd = V2::Zero();
    for (int k = 0; k < kSteps; ++k) {
      x.q = q;
      x.qd = qd;
      const V2 tau = c->update(x, r);
      for (int j = 0; j < 5; ++j) rk4_step(*arm, q, qd, tau, 2e-4);
      trace.push_back(tau[0]);
      trace.push_back(q[1]);
    }
  };
  std::vector<std::vector<double>> serial(kThreads), parallel(kThreads);
  for (int i = 0; i < kThreads; ++i) run(i, serial[i]);
  std::vector<std::thread> pool;
  for (int i = 0; i < kThreads; ++i) pool.emplace_back(run, i, std::ref(parallel[i]));
  for (auto& t : pool) t.join();
  for (int i = 0; i < kThreads; ++i) {
    REQUIRE(serial[i].size() == 2u * kSteps);
    CHECK(parallel[i] == serial[i]);
  }
  CHECK(serial[0] != serial[1]);
}

// The copy-on-write rule of the Python fuzzy.System holder (python/src/bind_fuzzy.cpp): readers
// evaluate through their own shared_ptr to immutable compiled tables while a writer compiles a
// changed spec and swaps the holder's pointer. No reader ever sees freed or half-built tables,
// and each output equals the one of the system its snapshot holds.
TEST_CASE("hardening: evaluating a shared fuzzy system while its holder swaps in new ones") {
  using System = fuzzy::System<double>;
  fuzzy::BuiltinOptions coa, mom;
  mom.defuzz = fuzzy::Defuzz::mom;
  const auto spec_a = fuzzy::pd_rule_base_spec(coa), spec_b = fuzzy::pd_rule_base_spec(mom);
  std::shared_ptr<const System> holder = std::make_shared<const System>(*fuzzy::compile<double>(spec_a));
  const double in[2] = {0.37, -0.21};
  double expect_a[1], expect_b[1];
  fuzzy::compile<double>(spec_a)->evaluate(in, expect_a);
  fuzzy::compile<double>(spec_b)->evaluate(in, expect_b);
  REQUIRE(expect_a[0] != expect_b[0]);
  std::atomic<bool> stop{false};
  std::atomic<long> evaluations{0}, wrong{0};
  auto reader = [&] {
    while (!stop.load()) {
      const std::shared_ptr<const System> snapshot = std::atomic_load(&holder);
      double out[1];
      snapshot->evaluate(in, out);
      const bool is_b = snapshot->spec().defuzz == fuzzy::Defuzz::mom;
      if (out[0] != (is_b ? expect_b[0] : expect_a[0])) wrong.fetch_add(1);
      evaluations.fetch_add(1);
    }
  };
  std::vector<std::thread> readers;
  for (int i = 0; i < 3; ++i) readers.emplace_back(reader);
  for (int k = 0; k < 200; ++k) {
    auto next = std::make_shared<const System>(*fuzzy::compile<double>(k % 2 ? spec_a : spec_b));
    std::atomic_store(&holder, std::shared_ptr<const System>(std::move(next)));
    // Each swap is read across: on a loaded machine the readers may start only after the writer
    // is done (this test once saw 0 evaluations during the 200 swaps), so wait for one.
    const long seen = evaluations.load();
    while (evaluations.load() == seen) std::this_thread::yield();
  }
  stop = true;
  for (auto& t : readers) t.join();
  MESSAGE("copy-on-write: " << evaluations.load() << " evaluations during 200 swaps");
  CHECK(wrong.load() == 0);
  CHECK(evaluations.load() > 0);
}
