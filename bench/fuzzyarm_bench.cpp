// fuzzyarm-bench: microbenchmarks of the core (Google Benchmark) and the latency tail of one
// control step with a heap-allocation count.
//
//   fuzzyarm-bench [--smoke] [--latency-steps=N] [--no-latency] [Google Benchmark flags...]
//
// --smoke: --benchmark_min_time=0.01 and a 10^5-step latency loop (CI, well under a minute).
// Arms: pelican, pelican_chain, puma560, and ur5 / panda (7 joints) from bench/generated/.
// Cases: fuzzy/<7|49>/<double|float|fixed>/<defuzz>/<integration>, controller/<name>/<arm>,
// model/<quantity>/<arm>, sim/<arm>/<controller>/record=<0|1> (items/s = control steps/s).
// The peers (fuzzylite 6, Pinocchio) are the sibling executables fuzzyarm-bench-fuzzylite and
// fuzzyarm-bench-pinocchio.
#define FUZZYARM_BENCH_COUNT_ALLOCATIONS
#include "bench_common.hpp"

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "fuzzyarm/control/computed_torque.hpp"
#include "fuzzyarm/control/fuzzy_pd_gravity.hpp"
#include "fuzzyarm/control/modified_pd_gravity.hpp"
#include "fuzzyarm/control/pd_gravity.hpp"
#include "fuzzyarm/control/pid.hpp"
#include "fuzzyarm/fuzzy/basis.hpp"
#include "fuzzyarm/fuzzy/system.hpp"
#include "fuzzyarm/model/models.hpp"
#include "fuzzyarm/sim/simulator.hpp"
#include "generated/panda.hpp"  // the UR5 and Panda of the shipped URDFs (fuzzyarm.models.to_header)
#include "generated/ur5.hpp"

namespace fb = fuzzyarm_bench;
namespace fz = fuzzyarm::fuzzy;
using fuzzyarm::Arm;

namespace {

constexpr int kInputs = 4096;  // distinct inputs cycled through (power of two)

// ---------------------------------------------------------------------------------------------
// Fuzzy evaluation
template <class S>
S to_scalar(double v) {
  return fz::Arith<S>::from_double(v);
}

template <class S>
void fuzzy_case(benchmark::State& st, const fz::System<S>& sys) {
  const int n_in = sys.num_inputs();
  std::vector<S> in(static_cast<std::size_t>(kInputs) * n_in);
  fb::Rng rng(42);
  for (auto& v : in) v = to_scalar<S>(rng.uniform(-1.05, 1.05));  // a few clamped inputs too
  const fz::SystemView<S>& view = sys.view();
  long i = 0;
  S out[fz::kMaxOutputs];
  for (auto _ : st) {
    const S* x = &in[static_cast<std::size_t>(i & (kInputs - 1)) * n_in];
    benchmark::DoNotOptimize(view.evaluate(x, out));
    benchmark::DoNotOptimize(out[0]);
    ++i;
  }
  st.SetItemsProcessed(st.iterations());
}

template <class S>
int register_fuzzy(const char* scalar_name) {
  int skipped = 0;
  const fz::Defuzz defuzz[] = {fz::Defuzz::cog, fz::Defuzz::coa, fz::Defuzz::bisector,
                               fz::Defuzz::mom, fz::Defuzz::som, fz::Defuzz::lom};
  const fz::Integration integ[] = {fz::Integration::matlab, fz::Integration::midpoint,
                                   fz::Integration::exact};
  for (int rules : {7, 49})
    for (fz::Defuzz d : defuzz)
      for (fz::Integration g : integ) {
        fz::BuiltinOptions o;
        o.defuzz = d;
        o.integration = g;
        o.resolution = g == fz::Integration::midpoint ? 100 : 101;
        auto sys = rules == 7 ? fz::single_input_rule_base<S>(o) : fz::pd_rule_base<S>(o);
        if (!sys) {
          ++skipped;
          continue;
        }  // e.g. exact integration in fixed point
        const std::string name = std::string("fuzzy/") + std::to_string(rules) + "/" + scalar_name + "/" +
                                 fz::name_of(d) + "/" + fz::name_of(g) + "/N=" + std::to_string(o.resolution);
        benchmark::RegisterBenchmark(name.c_str(),
                                     [s = std::move(*sys)](benchmark::State& st) { fuzzy_case<S>(st, s); });
      }
  return skipped;
}

// Fuzzy basis functions (eqs. 27-28): 3 inputs x 5 sets (125 rules, at most 8 firing), two
// outputs (a two-joint arm), theta random; inputs cycled through kInputs random points.
template <class S>
void register_basis(const char* scalar_name) {
  const fz::BasisAxis axes[3] = {{-1.0, 1.0, 5}, {-5.0, 5.0, 5}, {-8.0, 8.0, 5}};
  auto made = fz::BasisExpansion<S>::make(axes, 3, 2);
  if (!made) return;
  fz::BasisExpansion<S> basis = *made;
  fb::Rng rng(7);
  std::vector<double> theta(static_cast<std::size_t>(2 * basis.num_rules()));
  for (auto& t : theta) t = rng.uniform(-1.0, 1.0);
  if (!basis.set_theta(theta.data(), static_cast<long>(theta.size()))) return;
  const std::string name = std::string("basis/3x5/") + scalar_name;
  benchmark::RegisterBenchmark(name.c_str(), [basis](benchmark::State& st) {
    std::vector<S> in(static_cast<std::size_t>(kInputs) * 3);
    fb::Rng r(42);
    for (std::size_t k = 0; k < in.size(); ++k)
      in[k] = to_scalar<S>(r.uniform(-1.0, 1.0) * (k % 3 == 0 ? 1 : 6));
    const fz::BasisView<S> view = basis.view();
    S out[2];
    long i = 0;
    for (auto _ : st) {
      fz::basis_evaluate(view, &in[static_cast<std::size_t>(i & (kInputs - 1)) * 3], out);
      benchmark::DoNotOptimize(out[0]);
      benchmark::DoNotOptimize(out[1]);
      ++i;
    }
    st.SetItemsProcessed(st.iterations());
  });
}

// ---------------------------------------------------------------------------------------------
// A moving state: joint i follows 0.6 sin(2 pi f_i t + phi_i), sampled at 1 kHz.
// `n` states of `joints` joints (N, or a run-time count for N = kAnyJoints).
template <int N>
struct Motion {
  std::vector<fuzzyarm::ArmState<N, double>> x;
  fuzzyarm::JointReference<N, double> r;
  Motion(int n, int joints) : x(static_cast<std::size_t>(n)) {
    for (int k = 0; k < n; ++k) state_at(k * 1e-3, x[static_cast<std::size_t>(k)], joints);
    r.q.setZero(joints);
    r.qd.setZero(joints);
    r.qdd.setZero(joints);
    for (int i = 0; i < joints; ++i) r.q[i] = 0.5 + 0.1 * i;
  }
  static void state_at(double t, fuzzyarm::ArmState<N, double>& s, int joints) noexcept {
    s.q.resize(joints);  // within the fixed capacity: no allocation
    s.qd.resize(joints);
    for (int i = 0; i < joints; ++i) {
      const double w = 2.0 * M_PI * (0.7 + 0.3 * i), ph = 0.4 * i;
      s.q[i] = 0.6 * std::sin(w * t + ph);
      s.qd[i] = 0.6 * w * std::cos(w * t + ph);
    }
  }
};

template <class C, int N>
void controller_case(benchmark::State& st, C c) {
  Motion<N> m(kInputs, c.joint_count());
  long i = 0;
  for (auto _ : st) {
    auto tau = c.update(m.x[static_cast<std::size_t>(i & (kInputs - 1))], m.r);
    benchmark::DoNotOptimize(tau);
    ++i;
  }
  st.SetItemsProcessed(st.iterations());
}

template <int N>
void register_controllers(const Arm<N, double>& arm, const char* arm_name) {
  using namespace fuzzyarm;
  auto reg = [&](const char* ctl, auto c) {
    const std::string name = std::string("controller/") + ctl + "/" + arm_name;
    benchmark::RegisterBenchmark(name.c_str(),
                                 [c](benchmark::State& st) { controller_case<decltype(c), N>(st, c); });
  };
  // The cycled inputs jump at the wrap (up to 1.2 rad on the Puma's joint 4), beyond the default
  // plausibility step bound: switch that check's bound off (+inf) so every update takes the
  // accepted path; the comparisons still run, so their cost is measured.
  auto wide = [](auto params) {
    params.settings.plausibility.position_step.setConstant(std::numeric_limits<double>::infinity());
    return params;
  };
  reg("PID", PID<N>::create(arm, wide(typename PID<N>::Params{})).value());
  reg("PDGravity", PDGravity<N>::create(arm, wide(typename PDGravity<N>::Params{})).value());
  reg("ComputedTorque", ComputedTorque<N>::create(arm, wide(typename ComputedTorque<N>::Params{})).value());
  reg("ModifiedPDGravity",
      ModifiedPDGravity<N>::create(arm, wide(typename ModifiedPDGravity<N>::Params{})).value());
  auto p = wide(FuzzyPDGravity<N>::defaults_for(arm));
  reg("FuzzyPDGravity7", FuzzyPDGravity<N>::create(arm, p).value());
  p.rule_base = FuzzyRuleBase::FortyNineRules;
  reg("FuzzyPDGravity49", FuzzyPDGravity<N>::create(arm, p).value());
}

// ---------------------------------------------------------------------------------------------
template <int N>
void register_model(const Arm<N, double>& arm, const char* arm_name) {
  auto reg = [&](const char* what, auto f) {
    const std::string name = std::string("model/") + what + "/" + arm_name;
    benchmark::RegisterBenchmark(name.c_str(), [arm, f](benchmark::State& st) {
      Motion<N> m(kInputs, arm.joint_count());
      long i = 0;
      for (auto _ : st) {
        const auto& x = m.x[static_cast<std::size_t>(i & (kInputs - 1))];
        auto y = f(arm, x);
        benchmark::DoNotOptimize(y);
        ++i;
      }
      st.SetItemsProcessed(st.iterations());
    });
  };
  using A = Arm<N, double>;
  using X = fuzzyarm::ArmState<N, double>;
  reg("M", [](const A& a, const X& x) { return a.mass_matrix(x.q); });
  reg("N", [](const A& a, const X& x) { return a.nonlinear_effects(x.q, x.qd); });
  reg("G", [](const A& a, const X& x) { return a.gravity(x.q); });
  reg("forward_dynamics", [](const A& a, const X& x) { return a.forward_dynamics(x.q, x.qd, x.q); });
  reg("inverse_dynamics", [](const A& a, const X& x) { return a.inverse_dynamics(x.q, x.qd, x.qd); });
}

// ---------------------------------------------------------------------------------------------
template <int N, class C>
void register_sim(const Arm<N, double>& arm, const char* arm_name, const char* ctl_name, const C& c) {
  for (bool record : {false, true}) {
    const std::string name =
        std::string("sim/") + arm_name + "/" + ctl_name + "/rk4x10/record=" + (record ? "1" : "0");
    benchmark::RegisterBenchmark(name.c_str(), [arm, c, record](benchmark::State& st) {
      using V = Eigen::Matrix<double, N, 1>;
      V qf;
      for (int i = 0; i < N; ++i) qf[i] = 0.5 + 0.1 * i;
      const fuzzyarm::sim::AnyReference<N> ref = fuzzyarm::sim::StepReference<N>::make(V::Zero(), qf).value();
      fuzzyarm::sim::SimulationOptions<N> o;
      o.duration = 1.0;
      o.Ts = 1e-3;
      o.substeps = 10;
      o.record = record;
      long steps = 0;
      for (auto _ : st) {
        auto res = fuzzyarm::sim::simulate(arm, c, ref, o);
        steps += res->samples;
        benchmark::DoNotOptimize(res->final_q);
      }
      st.SetItemsProcessed(steps);  // items/s = control steps per second
    })->Unit(benchmark::kMillisecond);
  }
}

// ---------------------------------------------------------------------------------------------
// Latency tail: `steps` consecutive FuzzyPDGravity updates, each timed with steady_clock.
template <int N>
void latency(const Arm<N, double>& arm, const char* arm_name, fuzzyarm::FuzzyRuleBase rb, long steps) {
  using namespace fuzzyarm;
  auto p = FuzzyPDGravity<N>::defaults_for(arm);
  p.rule_base = rb;
  auto c = FuzzyPDGravity<N>::create(arm, p).value();
  std::vector<std::int64_t> ns(static_cast<std::size_t>(steps));
  ArmState<N, double> x;
  JointReference<N, double> r;
  for (int i = 0; i < N; ++i) r.q[i] = 0.5 + 0.1 * i;
  double sink = 0;
  // Clock overhead: back-to-back reads.
  std::vector<std::int64_t> oh(10000);
  for (auto& v : oh) {
    const auto a = std::chrono::steady_clock::now();
    const auto b = std::chrono::steady_clock::now();
    v = std::chrono::duration_cast<std::chrono::nanoseconds>(b - a).count();
  }
  std::sort(oh.begin(), oh.end());
  const std::uint64_t alloc0 = fb::allocation_counter().load();
  for (long k = 0; k < steps; ++k) {
    Motion<N>::state_at(static_cast<double>(k) * 1e-3, x, N);
    const auto a = std::chrono::steady_clock::now();
    const auto tau = c.update(x, r);
    const auto b = std::chrono::steady_clock::now();
    sink += tau[0];
    ns[static_cast<std::size_t>(k)] = std::chrono::duration_cast<std::chrono::nanoseconds>(b - a).count();
  }
  const std::uint64_t allocs = fb::allocation_counter().load() - alloc0;
  benchmark::DoNotOptimize(sink);
  std::sort(ns.begin(), ns.end());
  auto pct = [&](double q) {
    return ns[std::min<std::size_t>(ns.size() - 1,
                                    static_cast<std::size_t>(q * static_cast<double>(ns.size())))];
  };
  std::printf(
      "latency FuzzyPDGravity%s/%s: steps %ld  p50 %lld ns  p99 %lld ns  p99.9 %lld ns  max %lld ns"
      "  (clock overhead p50 %lld ns, included)\n",
      rb == FuzzyRuleBase::SevenRules ? "7" : "49", arm_name, steps, static_cast<long long>(pct(0.5)),
      static_cast<long long>(pct(0.99)), static_cast<long long>(pct(0.999)),
      static_cast<long long>(ns.back()), static_cast<long long>(oh[oh.size() / 2]));
  std::printf("allocations FuzzyPDGravity%s/%s: %llu in %ld updates\n",
              rb == FuzzyRuleBase::SevenRules ? "7" : "49", arm_name, static_cast<unsigned long long>(allocs),
              steps);
}

}  // namespace

int main(int argc, char** argv) {
  long latency_steps = 1000000;
  bool smoke = false, run_latency = true;
  std::vector<char*> args;
  args.push_back(argv[0]);
  static char min_time[] = "--benchmark_min_time=0.01";
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--smoke") == 0)
      smoke = true;
    else if (std::strcmp(argv[i], "--no-latency") == 0)
      run_latency = false;
    else if (std::strncmp(argv[i], "--latency-steps=", 16) == 0)
      latency_steps = std::atol(argv[i] + 16);
    else
      args.push_back(argv[i]);
  }
  if (smoke) {
    args.insert(args.begin() + 1, min_time);
    if (latency_steps == 1000000) latency_steps = 100000;
  }
  int n = static_cast<int>(args.size());

  const auto pelican = fuzzyarm::pelican<double>().value();
  const auto pelican_chain = fuzzyarm::pelican_chain<double>().value();
  const auto puma = fuzzyarm::puma560<double>().value();
  const auto ur5 = fuzzyarm_generated::ur5::make<double>().value();
  const auto panda = fuzzyarm_generated::panda::make<double>().value();

  int skipped =
      register_fuzzy<double>("double") + register_fuzzy<float>("float") + register_fuzzy<fz::Fixed>("fixed");
  register_basis<double>("double");
  register_basis<float>("float");
  register_basis<fz::Fixed>("fixed");
  register_controllers(pelican, "pelican");
  register_controllers(puma, "puma560");
  register_controllers(ur5, "ur5");
  register_controllers(panda, "panda");
  register_model(pelican, "pelican");
  register_model(pelican_chain, "pelican_chain");
  register_model(puma, "puma560");
  register_model(ur5, "ur5");
  register_model(panda, "panda");
  // The Panda again with a run-time joint count (Arm<kAnyJoints>, Python's ArmAny): the cost of
  // not fixing N at compile time, beside the fixed-size rows of the same run.
  const auto panda_any = panda.with_joint_count<fuzzyarm::kAnyJoints>().value();
  register_controllers(panda_any, "panda_any");
  register_model(panda_any, "panda_any");
  {
    using namespace fuzzyarm;
    register_sim(pelican, "pelican", "FuzzyPDGravity7",
                 FuzzyPDGravity<2>::create(pelican, FuzzyPDGravity<2>::defaults_for(pelican)).value());
    register_sim(pelican, "pelican", "PDGravity",
                 PDGravity<2>::create(pelican, PDGravity<2>::Params{}).value());
    register_sim(puma, "puma560", "FuzzyPDGravity7",
                 FuzzyPDGravity<6>::create(puma, FuzzyPDGravity<6>::defaults_for(puma)).value());
  }
  std::printf("fuzzy cases not built (configuration rejected, e.g. exact integration in fixed point): %d\n",
              skipped);

  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();

  if (run_latency) {
    latency(pelican, "pelican", fuzzyarm::FuzzyRuleBase::SevenRules, latency_steps);
    latency(pelican, "pelican", fuzzyarm::FuzzyRuleBase::FortyNineRules, latency_steps);
    latency(puma, "puma560", fuzzyarm::FuzzyRuleBase::SevenRules, latency_steps);
    latency(panda, "panda", fuzzyarm::FuzzyRuleBase::SevenRules, latency_steps);
  }
  std::fflush(stdout);
  return 0;
}
