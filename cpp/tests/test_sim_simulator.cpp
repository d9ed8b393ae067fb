#include <doctest/doctest.h>

#include <cmath>
#include <fuzzyarm/control/computed_torque.hpp>
#include <fuzzyarm/control/fuzzy_pd_gravity.hpp>
#include <fuzzyarm/control/modified_pd_gravity.hpp>
#include <fuzzyarm/control/pd_gravity.hpp>
#include <fuzzyarm/model/models.hpp>
#include <fuzzyarm/sim/simulator.hpp>
#include <string>
#include <variant>
#include "engine_once.hpp"

using namespace fuzzyarm;
using namespace fuzzyarm::sim;
using V2 = Eigen::Vector2d;

namespace {
AnyReference<2> step_to(const V2& q_d) {
  return *StepReference<2>::make(V2::Zero(), q_d);
}
}  // namespace

TEST_CASE("simulate: PD + gravity step on the exact Pelican settles") {
  auto arm = pelican<double>();
  auto c = PDGravity<2>::create(*arm, {});
  SimulationOptions<2> o;
  o.duration = 5.0;
  auto r = simulate(*arm, *c, step_to(V2(M_PI / 10, M_PI / 30)), o);
  REQUIRE(r.ok());
  CHECK(r->samples == 5000);
  CHECK(r->q.rows() == 5000);
  CHECK(r->t[4999] == doctest::Approx(4.999));
  CHECK(r->final_error.cwiseAbs().maxCoeff() < 1e-6);
  CHECK_FALSE(r->diverged);
}

TEST_CASE("simulate: summary-only run equals the recorded run") {
  auto arm = pelican<double>();
  auto c = PDGravity<2>::create(*arm, {});
  SimulationOptions<2> o;
  o.duration = 1.0;
  o.injection = DisturbanceInjection::Torque;
  o.disturbance_sigma = 0.4 * disturbance_scale(*arm, V2(V2::Zero()), V2(0.3, 0.1), o.injection);
  o.seed = 7;
  auto a = simulate(*arm, *c, step_to(V2(0.3, 0.1)), o);
  o.record = false;
  auto b = simulate(*arm, *c, step_to(V2(0.3, 0.1)), o);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(b->q.rows() == 0);
  CHECK(a->integrals.itae() == b->integrals.itae());
  CHECK(a->final_q == b->final_q);
  // The disturbance is really there and has the requested spread.
  const double sd = std::sqrt((a->disturbance.col(0).array() - a->disturbance.col(0).mean()).square().mean());
  CHECK(sd == doctest::Approx(o.disturbance_sigma[0]).epsilon(0.1));
}

TEST_CASE("simulate records the fuzzy torque and the plant's true B + C (eq. 29)") {
  auto arm = pelican<double>();
  auto fz = FuzzyPDGravity<2>::create(*arm, FuzzyPDGravity<2>::defaults_for(*arm));
  auto pd = PDGravity<2>::create(*arm, {});
  REQUIRE(fz.ok());
  REQUIRE(pd.ok());
  SimulationOptions<2> o;
  o.duration = 0.5;
  auto a = simulate(*arm, *fz, step_to(V2(M_PI / 2, M_PI / 4)), o);
  auto b = simulate(*arm, *pd, step_to(V2(M_PI / 2, M_PI / 4)), o);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(a->fuzzy_torque.rows() == 500);
  CHECK(a->fuzzy_torque.cwiseAbs().maxCoeff() > 0);   // the fuzzy term acts during the step
  CHECK(b->fuzzy_torque.cwiseAbs().maxCoeff() == 0);  // PD + gravity has none
  for (int k : {0, 100, 499}) {
    const V2 q = a->q.row(k).transpose(), qd = a->qd.row(k).transpose();
    const V2 bc = arm->coriolis_centrifugal(q, qd);
    CHECK((a->coriolis_centrifugal.row(k).transpose() - bc).norm() == 0.0);
  }
  CHECK(a->coriolis_centrifugal.cwiseAbs().maxCoeff() > 0);
}

TEST_CASE("simulate_batch on 2 threads equals serial runs bit for bit") {
  using Variant = std::variant<PDGravity<2>, ComputedTorque<2>>;
  auto arm = pelican<double>();
  auto plant = arm->with_tip_payload(2.0);
  REQUIRE(plant.ok());
  std::vector<SimulationJob<2, Variant>> jobs;
  for (int i = 0; i < 6; ++i) {
    SimulationOptions<2> o;
    o.duration = 0.5;
    o.injection = DisturbanceInjection::Torque;
    o.disturbance_sigma = V2(3.0, 0.5);
    o.seed = static_cast<std::uint64_t>(i);
    Variant v =
        i % 2 ? Variant(*ComputedTorque<2>::create(*arm, {})) : Variant(*PDGravity<2>::create(*arm, {}));
    jobs.push_back({v, *plant, step_to(V2(0.5, 0.2)), o});
  }
  const auto parallel = simulate_batch<2, Variant>(jobs, 2);
  const auto serial = simulate_batch<2, Variant>(jobs, 1);
  REQUIRE(parallel.size() == jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    REQUIRE(parallel[i].ok());
    CHECK(parallel[i]->q == serial[i]->q);
    CHECK(parallel[i]->torque == serial[i]->torque);
  }
  CHECK(parallel[0]->q != parallel[2]->q);  // different seeds, different runs
}

TEST_CASE("simulate stops a diverging run and says so") {
  auto arm = pelican<double>();
  PDGravity<2>::Params p;
  p.Kp = V2::Zero();
  p.Kv = V2::Zero();
  auto c = PDGravity<2>::create(*arm, p);
  auto weaker = arm->with_scaled_inertia(0.5);  // gravity compensation now overshoots
  SimulationOptions<2> o;
  o.duration = 10.0;
  o.divergence_limit = 0.5;
  auto r = simulate(*weaker, *c, step_to(V2(1.0, 0.0)), o, V2(0.5, 0.0));
  REQUIRE(r.ok());
  CHECK(r->diverged);
  CHECK(r->samples < 10000);
  CHECK(r->q.rows() == r->samples);
}

TEST_CASE("simulate validates options") {
  auto arm = pelican<double>();
  auto c = PDGravity<2>::create(*arm, {});
  SimulationOptions<2> o;
  o.substeps = 0;
  auto r = simulate(*arm, *c, step_to(V2(0.1, 0.1)), o);
  REQUIRE_FALSE(r.ok());
  CHECK(std::string(r.error().message()).find("substeps") != std::string::npos);
}

TEST_CASE("simulate: contracts and bounds (issue 15), each with an error that says why") {
  auto arm = pelican<double>();
  auto c = PDGravity<2>::create(*arm, {});
  auto message = [&](const SimulationOptions<2>& o) {
    auto r = simulate(*arm, *c, step_to(V2(0.1, 0.1)), o);
    REQUIRE_FALSE(r.ok());
    return std::string(r.error().message());
  };
  SimulationOptions<2> o;
  o.substeps = kMaxSubsteps + 1;  // 2^31 - 1 used to run for ever
  CHECK(message(o).find("substeps must be in [1, 10000]") != std::string::npos);
  o = {};
  o.duration = 4e-4;  // shorter than one sample: zero samples and NaN metrics before
  CHECK(message(o).find("shorter than one control sample") != std::string::npos);
  o = {};
  o.duration = 2e6;  // 2e9 samples
  CHECK(message(o).find("more than the limit") != std::string::npos);
  // A controller built for 10 ms in a 1 ms simulation.
  PDGravity<2>::Params slow;
  slow.settings.Ts = 1e-2;
  auto c10 = PDGravity<2>::create(*arm, slow);
  REQUIRE(c10.ok());
  auto r = simulate(*arm, *c10, step_to(V2(0.1, 0.1)), SimulationOptions<2>{});
  REQUIRE_FALSE(r.ok());
  CHECK(std::string(r.error().message()).find("controller's Ts = 0.01") != std::string::npos);
  // Memory a recorded run needs, known before it starts.
  SimulationOptions<2> big;
  big.duration = 1e5;
  // t and 9 tables of N = 2 doubles (state, reference, torque, disturbance, fuzzy torque, B + C), 3 status
  // columns
  CHECK(recorded_bytes(big) == doctest::Approx(1e8 * (8 * 19 + 4 + 1 + 4)));
  big.record = false;
  CHECK(recorded_bytes(big) == 0);
}

TEST_CASE("simulate: a cancel request stops the run at the next poll") {
  auto arm = pelican<double>();
  auto c = PDGravity<2>::create(*arm, {});
  std::atomic<bool> cancel{true};
  SimulationOptions<2> o;
  o.duration = 1000.0;  // 10^6 samples; cancelled after the first kCancelPollSamples
  o.record = false;
  o.cancel = &cancel;
  auto r = simulate(*arm, *c, step_to(V2(0.1, 0.1)), o);
  REQUIRE(r.ok());
  CHECK(r->cancelled);
  CHECK(r->samples == kCancelPollSamples);
  cancel = false;
  o.duration = 10.0;
  auto full = simulate(*arm, *c, step_to(V2(0.1, 0.1)), o);
  CHECK_FALSE(full->cancelled);
  CHECK(full->samples == 10000);
}

TEST_CASE("the closed-form two-link arm is a model type: controllers and the simulator run on it alone") {
  // TwoLinkClosedForm (model/two_link.hpp) as model and plant, against Arm<2>::two_link (which
  // holds the same closed form) and against the equivalent DH chain (a different algorithm).
  auto form = TwoLinkClosedForm<double>::create(pelican_parameters<double>());
  REQUIRE(form.ok());
  auto arm = pelican<double>();
  auto chain = pelican_chain<double>();
  REQUIRE(arm.ok());
  REQUIRE(chain.ok());
  SimulationOptions<2> o;
  o.duration = 1.0;
  o.injection = DisturbanceInjection::Torque;
  o.disturbance_sigma = 0.4 * disturbance_scale(*form, V2(V2::Zero()), V2(0.3, 0.1), o.injection);
  o.seed = 3;
  CHECK(o.disturbance_sigma == 0.4 * disturbance_scale(*arm, V2(V2::Zero()), V2(0.3, 0.1), o.injection));
  auto check = [&](const auto& on_form, const auto& on_arm, const auto& on_chain) {
    REQUIRE(on_form.ok());
    REQUIRE(on_arm.ok());
    REQUIRE(on_chain.ok());
    auto a = simulate(*form, *on_form, step_to(V2(0.3, 0.1)), o);
    auto b = simulate(*arm, *on_arm, step_to(V2(0.3, 0.1)), o);
    auto c = simulate(*chain, *on_chain, step_to(V2(0.3, 0.1)), o);
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    REQUIRE(c.ok());
    CHECK((a->q - b->q).cwiseAbs().maxCoeff() == 0.0);  // the same closed form, bit for bit
    CHECK((a->torque - b->torque).cwiseAbs().maxCoeff() == 0.0);
    CHECK((a->q - c->q).cwiseAbs().maxCoeff() < 1e-9);  // the chain's RNEA/CRBA agree
  };
  check(PDGravity<2, double, TwoLinkClosedForm<double>>::create(*form, {}), PDGravity<2>::create(*arm, {}),
        PDGravity<2>::create(*chain, {}));
  check(ComputedTorque<2, double, TwoLinkClosedForm<double>>::create(*form, {}),
        ComputedTorque<2>::create(*arm, {}), ComputedTorque<2>::create(*chain, {}));
  check(FuzzyPDGravity<2, double, fuzzy::System<double>, TwoLinkClosedForm<double>>::create(*form, {}),
        FuzzyPDGravity<2>::create(*arm, {}), FuzzyPDGravity<2>::create(*chain, {}));
  check(ModifiedPDGravity<2, double, TwoLinkClosedForm<double>>::create(*form, {}),
        ModifiedPDGravity<2>::create(*arm, {}), ModifiedPDGravity<2>::create(*chain, {}));
  // simulate_batch takes it as plant too: a batch equals the single runs, bit for bit.
  using Pd = PDGravity<2, double, TwoLinkClosedForm<double>>;
  using Ct = ComputedTorque<2, double, TwoLinkClosedForm<double>>;
  using Variant = std::variant<Pd, Ct>;
  std::vector<SimulationJob<2, Variant, TwoLinkClosedForm<double>>> jobs;
  for (double target : {0.1, 0.3, 0.5}) {
    jobs.push_back({Variant(*Pd::create(*form, {})), *form, step_to(V2(target, -target)), o});
    jobs.push_back({Variant(*Ct::create(*form, {})), *form, step_to(V2(-target, target)), o});
  }
  const auto batch = simulate_batch(jobs, 2);
  REQUIRE(batch.size() == jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    REQUIRE(batch[i].ok());
    auto single =
        std::visit([&](const auto& c) { return simulate(*form, c, jobs[i].reference, jobs[i].options); },
                   jobs[i].controller);
    REQUIRE(single.ok());
    CHECK((batch[i]->q - single->q).cwiseAbs().maxCoeff() == 0.0);
  }
  // Its validation names the bad parameter, torque limits and friction included.
  auto rejects = [](TwoLinkParameters<double> bad, const char* what) {
    auto r = TwoLinkClosedForm<double>::create(bad);
    REQUIRE_FALSE(r.ok());
    CHECK(std::string(r.error().message()).find(what) != std::string::npos);
  };
  TwoLinkParameters<double> bad = pelican_parameters<double>();
  bad.l2 = -0.1;
  rejects(bad, "l2 is -0.1");
  bad = pelican_parameters<double>();
  bad.torque_limits[1] = -1.0;
  rejects(bad, "torque limit of joint 2 is -1");
  bad = pelican_parameters<double>();
  bad.friction[0].velocity_scale = 0.0;
  rejects(bad, "velocity_scale is 0");
  CHECK_FALSE(form->with_tip_payload(-1.0).ok());
  CHECK_FALSE(form->with_scaled_inertia(std::nan("")).ok());
  // Its variations are Arm's: a payload of 2 kg, the same forward dynamics.
  auto heavier = form->with_tip_payload(2.0);
  REQUIRE(heavier.ok());
  const V2 q(0.3, -0.7), qd(1.0, 2.0), tau(5.0, -1.0);
  CHECK((heavier->forward_dynamics(q, qd, tau) - arm->with_tip_payload(2.0)->forward_dynamics(q, qd, tau))
            .norm() == 0.0);
}
