// Fuzzy engine: validation, inference against independent references written here, scalar
// types, allocation-free evaluation.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "engine_once.hpp"
#include "fuzzyarm/fuzzy/system.hpp"

using namespace fuzzyarm::fuzzy;

namespace {
// ---- Independent reference (test side): MATLAB trimf and a pointwise Mamdani aggregate.
double ref_tri(double x, double a, double b, double c) {
  if (x == b) return 1.0;
  if (a < x && x < b) return (x - a) / (b - a);
  if (b < x && x < c) return (c - x) / (c - b);
  return 0.0;
}
double ref_center(int k) {
  return (k - 3) / 3.0;
}
double ref_label_mu(int k, double x) {  // 0-based label k of the seven-triangle partition
  return ref_tri(x, k == 0 ? -1.0 : ref_center(k - 1), ref_center(k), k == 6 ? 1.0 : ref_center(k + 1));
}
// PD table at inputs (e, de): visit(w, mu) for each firing rule, with its min-AND strength w and
// its consequent's membership mu at output x.
template <class Visit>
void ref_pd_rules(double e, double de, double x, Visit visit) {
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j) {
      const double w = std::fmin(ref_label_mu(i, e), ref_label_mu(j, de));
      if (w <= 0) continue;
      int k = (i - 3) + (j - 3);
      k = k < -3 ? -3 : (k > 3 ? 3 : k);
      visit(w, ref_label_mu(k + 3, x));
    }
}
// PD table: aggregated max-min set value at output x for inputs (e, de).
double ref_pd_aggregate(double e, double de, double x) {
  double f = 0;
  ref_pd_rules(e, de, x, [&](double w, double mu) { f = std::fmax(f, std::fmin(w, mu)); });
  return f;
}
double ref_pd_matlab(double e, double de, int N = 101) {
  double num = 0, den = 0;
  for (int i = 0; i < N; ++i) {
    const double x = i == N - 1 ? 1.0 : -1.0 + i * (2.0 / (N - 1));
    const double f = ref_pd_aggregate(e, de, x);
    num += x * f;
    den += f;
  }
  return den > 0 ? num / den : 0.0;
}
// Centroid of set(x) on [-1, 1] by an M-cell midpoint rule with long double sums.
template <class Set>
double ref_dense_centroid(Set set, int M) {
  long double num = 0, den = 0;
  for (int i = 0; i < M; ++i) {
    const double x = -1.0 + (i + 0.5) * (2.0 / M);
    const double f = set(x);
    num += static_cast<long double>(x) * f;
    den += f;
  }
  return static_cast<double>(num / den);
}
double ref_pd_dense(double e, double de, int M) {
  return ref_dense_centroid([&](double x) { return ref_pd_aggregate(e, de, x); }, M);
}
// eq. 17, center of sums: the centroid of the sum of the rule outputs.
double ref_pd_center_of_sums(double e, double de, bool product, int M) {
  return ref_dense_centroid(
      [&](double x) {
        double f = 0;
        ref_pd_rules(e, de, x, [&](double w, double mu) { f += product ? w * mu : std::fmin(w, mu); });
        return f;
      },
      M);
}
struct Lcg {
  unsigned long long s = 12345;
  double uniform(double a, double b) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return a + (b - a) * static_cast<double>(s >> 11) / 9007199254740992.0;
  }
};
// A PD system against a reference centroid at 20 random inputs, to 1e-8 (the dense rules' error).
template <class Ref>
void check_pd_against(const System<double>& sys, Ref ref) {
  Lcg rng;
  for (int n = 0; n < 20; ++n) {
    const double in[2] = {rng.uniform(-1, 1), rng.uniform(-1, 1)};
    double out[1];
    sys.evaluate(in, out);
    CHECK(std::fabs(out[0] - ref(in[0], in[1])) < 1e-8);
  }
}
bool contains(const char* hay, const char* needle) {
  return std::strstr(hay, needle) != nullptr;
}
}  // namespace

TEST_CASE("fuzzy: pd_rule_base in matlab mode equals MATLAB's discrete centroid (reference here)") {
  const System<double> sys = pd_rule_base<double>();
  CHECK(sys.num_inputs() == 2);
  CHECK(sys.num_outputs() == 1);
  CHECK(sys.num_rules() == 49);
  Lcg rng;
  for (int n = 0; n < 500; ++n) {
    const double in[2] = {rng.uniform(-1, 1), rng.uniform(-1, 1)};
    double out[1];
    const EvalReport rep = sys.evaluate(in, out);
    CHECK(rep.outputs_without_rule == 0);
    CHECK(out[0] == doctest::Approx(ref_pd_matlab(in[0], in[1])).epsilon(1e-12));
  }
}

TEST_CASE("fuzzy: exact mode matches dense integration of the aggregated set") {
  BuiltinOptions opt;
  opt.integration = Integration::exact;
  auto sys = pd_rule_base<double>(opt);
  REQUIRE(sys.ok());
  check_pd_against(*sys, [](double e, double de) { return ref_pd_dense(e, de, 400000); });
}

TEST_CASE("fuzzy: exact COG (center of sums) in closed form matches dense integration") {
  for (const bool product : {false, true}) {
    BuiltinOptions opt;
    opt.defuzz = Defuzz::cog;
    opt.integration = Integration::exact;
    SystemSpec spec = pd_rule_base_spec(opt);
    if (product) spec.implication = Implication::prod;
    auto sys = compile<double>(spec);
    REQUIRE(sys.ok());
    check_pd_against(*sys,
                     [&](double e, double de) { return ref_pd_center_of_sums(e, de, product, 400000); });
  }
  // A consequent sticking out of the universe: only its part inside [lo, hi] counts. One rule,
  // u = NB clipped at w = mu_up(x) = x, NB = trimf(-2, -1, 0) on [-1, 1]: a plateau w on
  // [-1, -w], then the ramp -u down to 0.
  SystemSpec s;
  s.name = "cut";
  s.defuzz = Defuzz::cog;
  s.integration = Integration::exact;
  s.inputs = {VariableSpec{"x", 0.0, 1.0, {{"up", Mf::trimf, {0.0, 1.0, 2.0}}}}};
  s.outputs = {VariableSpec{"u", -1.0, 1.0, {{"NB", Mf::trimf, {-2.0, -1.0, 0.0}}}}};
  s.rules = {{{1}, {1}, 1.0, false}};
  auto cut = compile<double>(s);
  REQUIRE(cut.ok());
  for (const double w : {0.25, 0.5, 0.9}) {
    const double area = w * (1.0 - w) + w * w / 2.0;
    const double moment = w * (w * w - 1.0) / 2.0 - w * w * w / 3.0;
    const double in[1] = {w};
    double out[1];
    cut->evaluate(in, out);
    CHECK(out[0] == doctest::Approx(moment / area).epsilon(1e-13));
  }
}

TEST_CASE("fuzzy: single-input rule base maps label centres to themselves") {
  BuiltinOptions opt;
  opt.integration = Integration::exact;
  auto sys = single_input_rule_base<double>(opt);
  REQUIRE(sys.ok());
  for (int k = 1; k < 6; ++k) {  // interior labels: full symmetric triangle clipped at 1
    const double in[1] = {ref_center(k)};
    double out[1];
    sys->evaluate(in, out);
    CHECK(out[0] == doctest::Approx(ref_center(k)).epsilon(1e-12));
  }
}

TEST_CASE("fuzzy: validation names the bad value") {
  SystemSpec s = pd_rule_base_spec();
  s.inputs[0].terms[2].params = {0.5, 0.2, 0.9};
  auto r = compile<double>(s);
  REQUIRE(!r.ok());
  CHECK(contains(r.error().message(), "input 'e' term 'NS' trimf [0.5 0.2 0.9]"));

  s = pd_rule_base_spec();
  s.rules[3].antecedent[1] = 9;
  auto r2 = compile<double>(s);
  REQUIRE(!r2.ok());
  CHECK(contains(r2.error().message(), "rule 4 input 'de' term index 9 is out of range"));

  s = pd_rule_base_spec();
  s.outputs[0].min = 2.0;
  auto r3 = compile<double>(s);
  REQUIRE(!r3.ok());
  CHECK(contains(r3.error().message(), "output 'u' has range [2, 1]"));

  s = pd_rule_base_spec();
  s.implication = Implication::kleene_dienes;
  auto r4 = compile<double>(s);
  REQUIRE(!r4.ok());
  CHECK(contains(r4.error().message(), "Kleene-Dienes"));

  s = pd_rule_base_spec();
  s.integration = Integration::exact;
  auto r5 = compile<Fixed>(s);
  REQUIRE(!r5.ok());
  CHECK(contains(r5.error().message(), "not available for fixed point"));

  s = pd_rule_base_spec();
  s.resolution = 1;
  auto r6 = compile<double>(s);
  REQUIRE(!r6.ok());
  CHECK(contains(r6.error().message(), "resolution is 1"));

  s = pd_rule_base_spec();
  const auto st = s.add_rule("if e is NB and dx is PS then u is NM");
  REQUIRE(!st.ok());
  CHECK(contains(st.error().message(), "unknown input 'dx'"));
  const auto st2 = s.add_rule("if e is NB and de is XX then u is NM");
  CHECK(contains(st2.error().message(), "input 'de' has no term 'XX'"));
  const auto st3 = s.add_rule("if e is NB and de is PS or e is Z then u is NM");
  CHECK(!st3.ok());
}

TEST_CASE("fuzzy: rules from text equal the index rows") {
  SystemSpec s = pd_rule_base_spec();
  s.rules.clear();
  REQUIRE(s.add_rule("if e is NB and de is not PS then u is NM with 0.5").ok());
  REQUIRE(s.rules.size() == 1);
  CHECK(s.rules[0].antecedent == std::vector<int>{1, -5});
  CHECK(s.rules[0].consequent == std::vector<int>{2});
  CHECK(s.rules[0].weight == 0.5);
  CHECK(!s.rules[0].use_or);
  REQUIRE(s.add_rule("if e is Z or de is Z then u is Z").ok());
  CHECK(s.rules[1].use_or);
}

TEST_CASE("fuzzy: more than 64 rules (multi-word rule masks) evaluate like the same rules alone") {
  // 64 rules of weight 0 fill the first mask word, so the 49 PD rules live in words 1 and 2:
  // if those words were skipped, nothing would fire.
  SystemSpec padded = pd_rule_base_spec();
  const std::vector<RuleSpec> pd = padded.rules;
  padded.rules.assign(64, RuleSpec{{4, 4}, {4}, 0.0, false});
  padded.rules.insert(padded.rules.end(), pd.begin(), pd.end());
  auto big = compile<double>(padded);
  auto ref = pd_rule_base<double>(BuiltinOptions{});
  REQUIRE(big.ok());
  REQUIRE(ref.ok());
  REQUIRE(big->view().mask_words > 1);
  Lcg rng;
  for (int n = 0; n < 200; ++n) {
    const double in[2] = {rng.uniform(-1, 1), rng.uniform(-1, 1)};
    double a[1], b[1];
    const EvalReport ra = big->evaluate(in, a), rb = ref->evaluate(in, b);
    CHECK(a[0] == b[0]);
    CHECK(ra.rules_fired == rb.rules_fired);
    CHECK(ra.outputs_without_rule == 0);
  }
}

TEST_CASE("fuzzy: no rule fired gives the default and reports it") {
  SystemSpec s = pd_rule_base_spec();
  s.rules = {{{4, 0}, {4}, 1.0, false}};  // only "e is Z"
  s.outputs[0].default_value = 0.25;
  auto sys = compile<double>(s);
  REQUIRE(sys.ok());
  const double in[2] = {-0.9, 0.0};
  double out[1] = {99};
  const EvalReport rep = sys->evaluate(in, out);
  CHECK(rep.outputs_without_rule == 1);
  CHECK(out[0] == 0.25);
  const double in2[2] = {5.0, std::nan("")};
  const EvalReport rep2 = sys->evaluate(in2, out);
  CHECK(rep2.inputs_clamped == 1);
  CHECK(rep2.inputs_invalid == 1);
  CHECK(std::isfinite(out[0]));
}

TEST_CASE("fuzzy: fixed point stays within 1e-3 of the output range of double on a 201 x 201 grid") {
  const System<double> d = pd_rule_base<double>();
  const System<Fixed> f = pd_rule_base<Fixed>();
  auto fc = d.cast<Fixed>();
  REQUIRE(fc.ok());
  double worst = 0;
  for (int i = 0; i <= 200; ++i)
    for (int j = 0; j <= 200; ++j) {
      const double e = -1.0 + i * 0.01, de = -1.0 + j * 0.01;
      const double in[2] = {e, de};
      double yd[1];
      d.evaluate(in, yd);
      const Fixed inf[2] = {Fixed::from_double(e), Fixed::from_double(de)};
      Fixed yf[1], yc[1];
      f.evaluate(inf, yf);
      fc->evaluate(inf, yc);
      CHECK(yf[0] == yc[0]);
      worst = std::fmax(worst, std::fabs(yf[0].to_double() - yd[0]));
    }
  MESSAGE("fixed vs double worst error: " << worst);
  CHECK(worst < 1e-3 * 2.0);
}

TEST_CASE("fuzzy: float agrees with double") {
  for (int mode = 0; mode < 3; ++mode) {
    BuiltinOptions opt;
    opt.integration = static_cast<Integration>(mode);
    auto d = pd_rule_base<double>(opt);
    auto f = pd_rule_base<float>(opt);
    REQUIRE(d.ok());
    REQUIRE(f.ok());
    Lcg rng;
    for (int n = 0; n < 200; ++n) {
      const double in[2] = {rng.uniform(-1, 1), rng.uniform(-1, 1)};
      const float inf[2] = {static_cast<float>(in[0]), static_cast<float>(in[1])};
      double yd[1];
      float yf[1];
      d->evaluate(in, yd);
      f->evaluate(inf, yf);
      CHECK(std::fabs(yf[0] - yd[0]) < 1e-4);
    }
  }
}

TEST_CASE("fuzzy: evaluate allocates nothing, for every scalar, mode and defuzzifier") {
  for (int mode = 0; mode < 3; ++mode)
    for (int dz = 0; dz < 6; ++dz)
      for (int pr = 0; pr < 7; ++pr) {
        BuiltinOptions opt;
        opt.integration = static_cast<Integration>(mode);
        opt.defuzz = static_cast<Defuzz>(dz);
        opt.preset = static_cast<Preset>(pr);
        auto d = pd_rule_base<double>(opt);
        auto f = pd_rule_base<float>(opt);
        BuiltinOptions fopt = opt;
        if (mode == 2) fopt.integration = Integration::midpoint;  // fixed point has no exact mode
        auto x = pd_rule_base<Fixed>(fopt);
        REQUIRE(d.ok());
        REQUIRE(f.ok());
        REQUIRE(x.ok());
        double yd[1];
        float yf[1];
        Fixed yx[1];
        fuzzyarm_test::AllocationGuard g;
        for (int n = 0; n < 20; ++n) {
          const double in[2] = {-1 + 0.1 * n, 0.7 - 0.07 * n};
          const float inf[2] = {static_cast<float>(in[0]), static_cast<float>(in[1])};
          const Fixed inx[2] = {Fixed::from_double(in[0]), Fixed::from_double(in[1])};
          d->evaluate(in, yd);
          f->evaluate(inf, yf);
          x->evaluate(inx, yx);
        }
        CHECK(g.allocations() == 0);
        CHECK(std::isfinite(yd[0]));
      }
  // Strict check without any configuration inside the guard.
  BuiltinOptions opt;
  opt.integration = Integration::exact;
  auto d = pd_rule_base<double>(opt);
  const System<Fixed> x = pd_rule_base<Fixed>();
  double yd[1];
  Fixed yx[1];
  const double in[2] = {0.3, -0.2};
  const Fixed inx[2] = {Fixed::from_double(0.3), Fixed::from_double(-0.2)};
  fuzzyarm_test::AllocationGuard g;
  for (int n = 0; n < 100; ++n) {
    d->evaluate(in, yd);
    x.evaluate(inx, yx);
  }
  CHECK(g.allocations() == 0);
}
