// A run-time joint count (kAnyJoints) through controllers and the simulator, built as its own
// binary with Eigen's size assertions on (no NDEBUG; CMakeLists.txt): a vector of the wrong size
// anywhere in the per-step code aborts here instead of reading past its end in a release build.
#include <doctest/doctest.h>

#include <cmath>
#include <fuzzyarm/control/computed_torque.hpp>
#include <fuzzyarm/control/fuzzy_pd_gravity.hpp>
#include <fuzzyarm/control/modified_pd_gravity.hpp>
#include <fuzzyarm/control/pd_gravity.hpp>
#include <fuzzyarm/control/pid.hpp>
#include <fuzzyarm/model/models.hpp>
#include <fuzzyarm/sim/simulator.hpp>
#include <string>

#include "alloc_counter.hpp"
#include "engine_once.hpp"

#ifdef NDEBUG
#error "any_joints_asserts.cpp needs Eigen's assertions: build it without NDEBUG"
#endif

using namespace fuzzyarm;
using namespace fuzzyarm::sim;
using fuzzyarm_test::AllocationGuard;
using AnyArm = Arm<kAnyJoints>;
using AV = AnyArm::Vector;

namespace {
bool says(const Error& e, const char* what) {
  return std::string(e.message()).find(what) != std::string::npos;
}

// The same run on the fixed-size arm and on its run-time-count copy: equal to rounding. The
// default gains suit the Pelican; on the PUMA 560 (wrist inertias of 1e-4 kg m^2) some loops
// are unstable at 1 kHz, and a diverging run amplifies rounding, so the PUMA runs are short.
template <int N, template <int, class, class> class Controller>
void check_closed_loop(const Arm<N>& fixed, const Eigen::Matrix<double, N, 1>& target, const char* name,
                       double duration) {
  INFO(std::string(name), " on ", N, " joints");
  auto any = fixed.template with_joint_count<kAnyJoints>();
  REQUIRE(any.ok());
  // The defaults, but Kelly's Kv = (7, 3) of a fixed N = 2 (a run-time count has 7 on every joint).
  const typename Controller<N, double, Arm<N>>::Params p;
  typename Controller<kAnyJoints, double, AnyArm>::Params pa;
  pa.Kp = p.Kp;
  pa.Kv = p.Kv;
  auto on_fixed = Controller<N, double, Arm<N>>::create(fixed, p);
  auto on_any = Controller<kAnyJoints, double, AnyArm>::create(*any, pa);
  REQUIRE(on_fixed.ok());
  REQUIRE(on_any.ok());
  CHECK(on_any->joint_count() == N);
  SimulationOptions<N> o;
  o.duration = duration;
  o.injection = DisturbanceInjection::Torque;
  o.disturbance_sigma =
      0.4 * disturbance_scale(fixed, Eigen::Matrix<double, N, 1>(Eigen::Matrix<double, N, 1>::Zero()), target,
                              o.injection);
  o.seed = 7;
  SimulationOptions<kAnyJoints> oa;
  oa.duration = o.duration;
  oa.injection = o.injection;
  oa.disturbance_sigma = o.disturbance_sigma;
  oa.seed = o.seed;
  auto ref = StepReference<N>::make(Eigen::Matrix<double, N, 1>::Zero(), target);
  auto ref_any = StepReference<kAnyJoints>::make(AV::Zero(N), AV(target));
  REQUIRE(ref.ok());
  REQUIRE(ref_any.ok());
  auto a = simulate(fixed, *on_fixed, AnyReference<N>(*ref), o);
  auto b = simulate(*any, *on_any, AnyReference<kAnyJoints>(*ref_any), oa);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(b->q.cols() == N);
  CHECK(b->samples == a->samples);
  CHECK(b->diverged == a->diverged);
  CHECK((a->q - b->q).cwiseAbs().maxCoeff() < 1e-9);
  CHECK((a->torque - b->torque).cwiseAbs().maxCoeff() < 1e-6 * (1 + a->torque.cwiseAbs().maxCoeff()));
  CHECK((a->integrals.iae() - b->integrals.iae()).norm() < 1e-9);
  // step_metrics takes the run-time count from q's columns.
  auto mf = step_metrics<N, double>(a->t, a->q, a->q_ref, a->torque);
  auto ma = step_metrics<kAnyJoints, double>(b->t, b->q, b->q_ref, b->torque);
  REQUIRE(mf.ok());
  REQUIRE(ma.ok());
  for (int j = 0; j < N; ++j) CHECK(std::abs(ma->joint[j].iae - mf->joint[j].iae) < 1e-9);
  CHECK(std::abs(ma->overall.rms_torque - mf->overall.rms_torque) < 1e-6 * (1 + mf->overall.rms_torque));
}

// The fuzzy controller's template arguments in the order check_closed_loop passes them.
template <int N, class S, class Model>
using Fuzzy = FuzzyPDGravity<N, S, fuzzy::System<S>, Model>;
template <int N, class S, class Model>
using Pid = PID<N, S>;
}  // namespace

TEST_CASE("a run-time joint count: every controller in closed loop equals the fixed-size one") {
  auto puma = puma560();
  REQUIRE(puma.ok());
  const Eigen::Matrix<double, 6, 1> target =
      (Eigen::Matrix<double, 6, 1>() << 0.3, -0.2, 0.25, 0.1, -0.1, 0.2).finished();
  check_closed_loop<6, PDGravity>(*puma, target, "PDGravity", 0.05);
  check_closed_loop<6, ModifiedPDGravity>(*puma, target, "ModifiedPDGravity", 0.05);
  check_closed_loop<6, ComputedTorque>(*puma, target, "ComputedTorque", 0.05);
  check_closed_loop<6, Fuzzy>(*puma, target, "Fuzzy", 0.05);
  check_closed_loop<6, Pid>(*puma, target, "Pid", 0.05);
  auto pelican_chain_arm = pelican_chain();
  REQUIRE(pelican_chain_arm.ok());
  const Eigen::Vector2d to(0.3, 0.1);
  check_closed_loop<2, PDGravity>(*pelican_chain_arm, to, "PDGravity", 1.0);
  check_closed_loop<2, ModifiedPDGravity>(*pelican_chain_arm, to, "ModifiedPDGravity", 1.0);
  check_closed_loop<2, ComputedTorque>(*pelican_chain_arm, to, "ComputedTorque", 1.0);
  check_closed_loop<2, Fuzzy>(*pelican_chain_arm, to, "Fuzzy", 1.0);
  check_closed_loop<2, Pid>(*pelican_chain_arm, to, "Pid", 1.0);
}

TEST_CASE("a run-time joint count: one joint and three, allocation-free updates") {
  // Three joints (one prismatic): a 7-joint-style controller on a count no fixed size was built for.
  AnyArm::DHTable dh{};
  dh[0] = DHParameters<double>{0.0, 0.3, 0.0, 1.2, JointType::Revolute};
  dh[1] = DHParameters<double>{0.2, 0.0, 0.4, -0.5, JointType::Prismatic};
  dh[2] = DHParameters<double>{0.0, 0.1, 0.3, 0.0, JointType::Revolute};
  AnyArm::Links links{};
  for (int i = 0; i < 3; ++i)
    links[i] = LinkInertia<double>{1.0 + i, Eigen::Vector3d(0.05, -0.02 * i, 0.1),
                                   Eigen::Vector3d(0.02, 0.03, 0.01 + 0.01 * i).asDiagonal()};
  auto three =
      AnyArm::serial_chain(dh, links, Eigen::Vector3d(0, 0, -9.81), AV(Eigen::Vector3d(80, 300, 40)));
  REQUIRE(three.ok());
  auto fuzzy = FuzzyPDGravity<kAnyJoints>::create(*three, FuzzyPDGravity<kAnyJoints>::defaults_for(*three));
  REQUIRE(fuzzy.ok());
  CHECK(fuzzy->params().Kp.size() == 3);  // the one default value spread over the joints
  CHECK(fuzzy->params().theta.size() == 3);
  ArmState<kAnyJoints> x;
  x.q = AV::Constant(3, 0.1);
  x.qd = AV::Zero(3);
  JointReference<kAnyJoints> r;
  r.q = AV::Constant(3, 0.3);
  r.qd = r.qdd = AV::Zero(3);
  double sink = 0;
  {
    AllocationGuard g;
    for (int k = 0; k < 100; ++k) sink += fuzzy->update(x, r).sum();
    CHECK(g.allocations() == 0);
  }
  CHECK(std::isfinite(sink));
  CHECK_FALSE(fuzzy->status().fault);
  // A state of another size is a bad sample (held torque, then a latched fault), never a read
  // past the vectors.
  ArmState<kAnyJoints> wrong;
  wrong.q = AV::Zero(2);
  wrong.qd = AV::Zero(2);
  const AV held = fuzzy->update(wrong, r);
  CHECK(fuzzy->status().fault);
  CHECK(held.size() == 3);
  // A step on all three joints, settled.
  SimulationOptions<kAnyJoints> o;
  o.duration = 3.0;
  auto step = StepReference<kAnyJoints>::make(AV::Zero(3), AV(Eigen::Vector3d(0.3, 0.05, -0.2)));
  REQUIRE(step.ok());
  auto fresh = FuzzyPDGravity<kAnyJoints>::create(*three, FuzzyPDGravity<kAnyJoints>::defaults_for(*three));
  auto run = simulate(*three, *fresh, AnyReference<kAnyJoints>(*step), o);
  REQUIRE(run.ok());
  CHECK(run->final_error.cwiseAbs().maxCoeff() < 1e-3);

  // One joint: a pendulum held at 0.5 rad.
  AnyArm::DHTable dh1{DHParameters<double>{0.0, 0.0, 0.5, 0.0, JointType::Revolute}};
  AnyArm::Links l1{
      LinkInertia<double>{2.0, Eigen::Vector3d(-0.25, 0, 0), Eigen::Vector3d(0, 0.04, 0.04).asDiagonal()}};
  auto one = AnyArm::serial_chain(dh1, l1, Eigen::Vector3d(9.81, 0, 0), AV::Constant(1, 20.0));
  REQUIRE(one.ok());
  auto pd = PDGravity<kAnyJoints>::create(*one, {});
  REQUIRE(pd.ok());
  auto to_half = StepReference<kAnyJoints>::make(AV::Zero(1), AV::Constant(1, 0.5));
  auto held_run = simulate(*one, *pd, AnyReference<kAnyJoints>(*to_half), o);
  REQUIRE(held_run.ok());
  CHECK(std::abs(held_run->final_q[0] - 0.5) < 1e-4);  // PD + exact gravity: no steady-state error
}

TEST_CASE("a run-time joint count: mismatched sizes are errors that name them") {
  auto any = puma560()->with_joint_count<kAnyJoints>();
  REQUIRE(any.ok());
  PDGravityParams<kAnyJoints> p;
  p.Kp = AV::Constant(4, 30.0);
  auto bad = PDGravity<kAnyJoints>::create(*any, p);
  REQUIRE_FALSE(bad.ok());
  CHECK(says(bad.error(), "Kp has 4 values; the arm has 6 joints"));
  ModifiedPDGravityParams<kAnyJoints> mp;
  mp.derivative.A = AV::Constant(2, 100.0);
  auto bad_derivative = ModifiedPDGravity<kAnyJoints>::create(*any, mp);
  REQUIRE_FALSE(bad_derivative.ok());
  CHECK(says(bad_derivative.error(), "boundary derivative A has 2 values"));
  auto good = PDGravity<kAnyJoints>::create(*any, {});
  REQUIRE(good.ok());
  SimulationOptions<kAnyJoints> o;
  o.duration = 0.1;
  auto three_joint_ref = StepReference<kAnyJoints>::make(AV::Zero(3), AV::Constant(3, 0.1));
  REQUIRE(three_joint_ref.ok());
  auto r = simulate(*any, *good, AnyReference<kAnyJoints>(*three_joint_ref), o);
  REQUIRE_FALSE(r.ok());
  CHECK(says(r.error(), "the reference has 3 joints; the plant has 6"));
  auto six_ref = StepReference<kAnyJoints>::make(AV::Zero(6), AV::Constant(6, 0.1));
  o.measurement_sigma_q = AV::Constant(5, 0.01);
  auto r2 = simulate(*any, *good, AnyReference<kAnyJoints>(*six_ref), o);
  REQUIRE_FALSE(r2.ok());
  CHECK(says(r2.error(), "measurement_sigma_q has 5 values"));
  o.measurement_sigma_q = AV::Constant(1, 0.0);
  auto r3 = simulate(*any, *good, AnyReference<kAnyJoints>(*six_ref), o, AV(AV::Zero(4)));
  REQUIRE_FALSE(r3.ok());
  CHECK(says(r3.error(), "the initial state has 4"));
  auto mixed = StepReference<kAnyJoints>::make(AV::Zero(6), AV::Zero(5));
  REQUIRE_FALSE(mixed.ok());
  auto too_many = StepReference<kAnyJoints>::make(AV::Zero(0), AV::Zero(0));
  REQUIRE_FALSE(too_many.ok());
  CHECK(says(too_many.error(), "1 to 12"));
}
