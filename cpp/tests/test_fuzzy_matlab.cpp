// MATLAB / Octave semantics (issue 17): Sugeno outputs unclamped, out-of-range input policy, the
// .fis variants MATLAB and Octave write, and the Octave / fuzzylite norms. Hand-computed values.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "alloc_counter.hpp"
#include "engine_once.hpp"
#include "fuzzyarm/fuzzy/fis.hpp"
#include "fuzzyarm/fuzzy/header_writer.hpp"
#include "fuzzyarm/fuzzy/system.hpp"

using namespace fuzzyarm::fuzzy;

namespace {
bool has(const char* hay, const char* needle) {
  return std::strstr(hay, needle) != nullptr;
}

// One input x on [0, 1]; lo = trapmf [-2 -1 0 1] (1 left of 0), hi = trimf [0 1 2];
// z on [0 1]: z1 = 2x - 1 (linear), z2 = 3 (constant).
SystemSpec sugeno_spec() {
  SystemSpec s;
  s.type = FisType::sugeno;
  s.and_op = AndOp::prod;
  s.defuzz = Defuzz::wtaver;
  VariableSpec x;
  x.name = "x";
  x.min = 0;
  x.max = 1;
  x.terms = {{"lo", Mf::trapmf, {-2, -1, 0, 1}}, {"hi", Mf::trimf, {0, 1, 2}}};
  VariableSpec z;
  z.name = "z";
  z.min = 0;
  z.max = 1;
  z.terms = {{"z1", Mf::linear, {2, -1}}, {"z2", Mf::constant, {3}}};
  s.inputs = {x};
  s.outputs = {z};
  s.rules = {{{1}, {1}, 1.0, false}, {{2}, {2}, 1.0, false}};
  return s;
}
double eval1(const System<double>& sys, double x, EvalReport* rep = nullptr) {
  double y;
  const EvalReport r = sys.evaluate(&x, &y);
  if (rep) *rep = r;
  return y;
}
}  // namespace

TEST_CASE("fuzzy: Sugeno outputs are not clamped to their range (hand-computed)") {
  SystemSpec s = sugeno_spec();
  const System<double> sys = compile<double>(s).value();
  // x = 0.5: w_lo = 0.5, w_hi = 0.5; (0.5 * 0 + 0.5 * 3) / 1 = 1.5 > max = 1.
  CHECK(eval1(sys, 0.5) == doctest::Approx(1.5).epsilon(1e-15));
  // x = 0: only lo fires, z1 = -1 < min = 0.
  CHECK(eval1(sys, 0.0) == -1.0);
  // x = 0.25: w = (0.75, 0.25): (0.75 * -0.5 + 0.25 * 3) / 1 = 0.375 (inside, unchanged).
  CHECK(eval1(sys, 0.25) == doctest::Approx(0.375).epsilon(1e-15));
  s.defuzz = Defuzz::wtsum;  // weighted sum: 0.5 * 0 + 0.5 * 3
  CHECK(eval1(compile<double>(s).value(), 0.5) == doctest::Approx(1.5).epsilon(1e-15));
  // float gives the same, and fixed point too (it saturates only its inputs).
  const System<float> f = compile<float>(sugeno_spec()).value();
  float xf = 0.0f, yf;
  f.evaluate(&xf, &yf);
  CHECK(yf == -1.0f);
  const System<Fixed> q = compile<Fixed>(sugeno_spec()).value();
  Fixed xq = Fixed::from_double(0.5), yq;
  q.evaluate(&xq, &yq);
  CHECK(yq.to_double() == doctest::Approx(1.5).epsilon(1e-4));
}

TEST_CASE("fuzzy: input_policy clamp vs evaluate, and the report") {
  SystemSpec s = sugeno_spec();
  EvalReport r;
  const System<double> clamp = compile<double>(s).value();
  // Clamped to 0: lo = 1, z1 at x = 0 -> -1.
  CHECK(eval1(clamp, -0.5, &r) == -1.0);
  CHECK((r.inputs_clamped == 1 && r.inputs_out_of_range == 1));
  s.input_policy = InputPolicy::evaluate;
  const System<double> ev = compile<double>(s).value();
  // Evaluated at -0.5: lo = 1 (trapmf plateau), hi = 0; z1 = 2 * -0.5 - 1 = -2.
  CHECK(eval1(ev, -0.5, &r) == -2.0);
  CHECK((r.inputs_clamped == 0 && r.inputs_out_of_range == 1));
  // x = 1.5: lo = 0, hi = 0.5 -> z2 = 3 (MATLAB evaluates trimf [0 1 2] at 1.5).
  CHECK(eval1(ev, 1.5, &r) == 3.0);
  CHECK(eval1(clamp, 1.5) == 3.0);   // clamped to 1: hi = 1, lo = 0 -> 3 as well
  CHECK(eval1(ev, 2.5, &r) == 0.5);  // nothing fires: the middle of the range
  CHECK(r.outputs_without_rule == 1);
  // Fixed point keeps saturating to the range whatever the policy (documented).
  const System<Fixed> q = compile<Fixed>(s).value();
  Fixed xq = Fixed::from_double(-0.5), yq;
  const EvalReport rq = q.evaluate(&xq, &yq);
  CHECK(yq.to_double() == -1.0);
  CHECK((rq.inputs_clamped == 1 && rq.inputs_out_of_range == 1));
  // Built-in rule bases clamp; files default to evaluate; the writer keeps the policy.
  CHECK(pd_rule_base_spec().input_policy == InputPolicy::clamp);
  CHECK(parse_fis(to_fis(pd_rule_base_spec()))->input_policy == InputPolicy::clamp);
  CHECK(parse_fis(to_fis(s))->input_policy == InputPolicy::evaluate);
  CHECK(has(header_source(ev, "ev").c_str(), "static_cast<fuzzyarm::fuzzy::InputPolicy>(1)"));
  CHECK(!has(header_source(clamp, "cl").c_str(), "InputPolicy"));
  fuzzyarm_test::AllocationGuard g;
  double x = -0.5, y;
  for (int k = 0; k < 100; ++k) ev.evaluate(&x, &y);
  CHECK(g.allocations() == 0);
}

TEST_CASE("fuzzy: .fis variants MATLAB and Octave read") {
  const std::string octave =
      "# Octave fuzzy-logic-toolkit spacing, keys in another order\r\n"
      "[System]\r\nName = \"oct\"\r\nAndMethod = 'einstein_product'\r\nOrMethod = "
      "'hamacher_sum'\r\nImpMethod = 'nilpotent_minimum'\r\n"
      "AggMethod = 'einstein_sum'\r\nDefuzzMethod = 'centroid'\r\nType = 'mamdani'\r\nNumInputs = "
      "1\r\nNumOutputs = 1\r\nNumRules = 2\r\n\r\n"
      "[Input1]\r\nMF2 = 'High' : 'trimf', [0 1 2 0]   % padded, old format\r\nMF1 = 'Low' : 'trapmf', [-1 0 "
      "0.2 1]\r\n"
      "NumMFs = 2\r\nRange = [0, 1]\r\nName = 'x'\r\n\r\n"
      "[Output1]\r\nName='y'\r\nRange=[0 10]\r\nNumMFs=2\r\nMF1='a':'gaussmf',[1.5 2 0 0]\r\nMF2=\"b\" : "
      "\"zmf\" , [3 8 0 0]\r\n\r\n"
      "[Rules]\r\n1, 1 (1) : 1\r\n2, -2 (0.5) : 1   # comment\r\n";
  auto p = parse_fis(octave);
  if (!p.ok()) MESSAGE(p.error().message());
  REQUIRE(p.ok());
  CHECK(p->name == "oct");
  CHECK(p->and_op == AndOp::einstein_prod);
  CHECK(p->or_op == OrOp::hamacher_sum);
  CHECK(p->implication == Implication::nilpotent_min);
  CHECK(p->aggregation == Aggregation::einstein_sum);
  CHECK(p->input_policy == InputPolicy::evaluate);
  CHECK(p->inputs[0].terms[0].name == "Low");
  CHECK(p->inputs[0].terms[1].params == std::vector<double>{0, 1, 2});
  CHECK(p->outputs[0].terms[0].params == std::vector<double>{1.5, 2});
  CHECK(p->outputs[0].terms[1].kind == Mf::zmf);
  CHECK(p->rules[1].consequent[0] == -2);
  // The writer writes MATLAB's layout and the fuzzylite names; it reads back identically.
  const std::string w = to_fis(*p);
  CHECK(has(w.c_str(), "AndMethod='einstein_product'"));
  CHECK(has(w.c_str(), "MF2='High':'trimf',[0 1 2]"));
  CHECK(to_fis(*parse_fis(w)) == w);
  // Nonzero extras are refused, naming the line and the MF.
  std::string bad = octave;
  bad.replace(bad.find("[0 1 2 0]"), 9, "[0 1 2 5]");
  auto b = parse_fis(bad);
  REQUIRE(!b.ok());
  CHECK(
      has(b.error().message(), "line 15: input 'x' MF2 'High' (trimf) has 4 parameters [0 1 2 5], needs 3"));
  CHECK(has(b.error().message(), "old-format padding"));
  // Missing and duplicated MF numbers.
  std::string dup = octave;
  dup.replace(dup.find("MF1 = 'Low'"), 3, "MF2");
  CHECK(has(parse_fis(dup).error().message(),
            "line 16: membership function MF2 appears twice (first on line 15)"));
  std::string gap = octave;
  gap.replace(gap.find("MF1 = 'Low'"), 3, "MF3");
  CHECK(has(parse_fis(gap).error().message(), "has 2 MF lines but one is MF3"));
}

TEST_CASE("fuzzy: the Octave / fuzzylite norms, hand-computed") {
  using namespace fuzzyarm::fuzzy::detail;
  CHECK(TEinstein<double>::op(0.5, 0.5) == doctest::Approx(0.2));        // 0.25 / (2 - 0.75)
  CHECK(THamacher<double>::op(0.5, 0.5) == doctest::Approx(1.0 / 3.0));  // 0.25 / 0.75
  CHECK(THamacher<double>::op(0.0, 0.0) == 0.0);
  CHECK(TNilpotent<double>::op(0.4, 0.7) == 0.4);
  CHECK(TNilpotent<double>::op(0.4, 0.6) == 0.0);  // a + b = 1 is not > 1
  CHECK(TBounded<double>::op(0.4, 0.7) == doctest::Approx(0.1));
  CHECK(TDrastic<double>::op(1.0, 0.3) == 0.3);
  CHECK(TDrastic<double>::op(0.9, 0.3) == 0.0);
  CHECK(AEinstein<double>::op(0.5, 0.5) == doctest::Approx(0.8));        // 1 / 1.25
  CHECK(AHamacher<double>::op(0.5, 0.5) == doctest::Approx(2.0 / 3.0));  // 0.5 / 0.75
  CHECK(AHamacher<double>::op(1.0, 1.0) == 1.0);
  CHECK(ANilpotent<double>::op(0.3, 0.5) == 0.5);
  CHECK(ANilpotent<double>::op(0.4, 0.6) == 1.0);
  CHECK(ADrasticSum<double>::op(0.0, 0.3) == 0.3);
  CHECK(ADrasticSum<double>::op(0.2, 0.3) == 1.0);
  // As rule AND / OR: x = 0.25 in a = trimf [0 0 1] (0.75) and b = trimf [0 1 1] (0.25).
  SystemSpec s;
  VariableSpec x;
  x.name = "x";
  x.terms = {{"a", Mf::trimf, {0, 0, 1}}, {"b", Mf::trimf, {0, 1, 1}}};
  VariableSpec u = x;
  u.name = "u";
  s.inputs = {x, u};
  VariableSpec z;
  z.name = "z";
  z.terms = {{"c", Mf::constant, {1}}, {"d", Mf::constant, {0}}};
  z.default_value = 0;  // a zero strength fires no rule
  s.outputs = {z};
  s.type = FisType::sugeno;
  s.defuzz = Defuzz::wtsum;
  s.rules = {{{1, 2}, {1}, 1.0, false}};  // a(x) AND b(u), z = 1: output = strength
  const double in[2] = {0.25, 0.25};
  struct Case {
    AndOp a;
    OrOp o;
    double and_v, or_v;
  };
  const Case cases[] = {
      {AndOp::einstein_prod, OrOp::einstein_sum, 0.1875 / (2 - (1 - 0.1875)), 1 / (1 + 0.1875)},
      {AndOp::hamacher_prod, OrOp::hamacher_sum, 0.1875 / (1 - 0.1875), (1 - 0.375) / (1 - 0.1875)},
      {AndOp::nilpotent_min, OrOp::nilpotent_max, 0.0, 1.0},
      {AndOp::bounded_prod, OrOp::bounded_sum, 0.0, 1.0},
      {AndOp::drastic_prod, OrOp::drastic_sum, 0.0, 1.0}};
  for (const Case& c : cases) {
    s.and_op = c.a;
    s.or_op = c.o;
    s.rules[0].use_or = false;
    double y;
    compile<double>(s).value().evaluate(in, &y);
    CHECK(y == doctest::Approx(c.and_v).epsilon(1e-14));
    s.rules[0].use_or = true;
    compile<double>(s).value().evaluate(in, &y);
    CHECK(y == doctest::Approx(c.or_v).epsilon(1e-14));
    float inf[2] = {0.25f, 0.25f}, yf;
    compile<float>(s).value().evaluate(inf, &yf);
    CHECK(yf == doctest::Approx(c.or_v).epsilon(1e-6));
  }
  // Fixed point: the exact ones compile, the dividing ones are refused by name.
  s.and_op = AndOp::nilpotent_min;
  s.or_op = OrOp::bounded_sum;
  CHECK(compile<Fixed>(s).ok());
  s.and_op = AndOp::einstein_prod;
  auto fx = compile<Fixed>(s);
  REQUIRE(!fx.ok());
  CHECK(has(fx.error().message(), "norm 'einstein_prod' divides per sample"));
}

TEST_CASE("fuzzy: new implications and aggregations integrate exactly as the dense grid does") {
  // Exact mode (breakpoints + quadrature) against midpoint with a very fine grid.
  SystemSpec s = single_input_rule_base_spec();
  s.outputs[0].terms[3] = {"Z", Mf::gaussmf, {0.2, 0.0}};
  const Implication imps[] = {Implication::einstein_prod, Implication::hamacher_prod,
                              Implication::nilpotent_min};
  const Aggregation aggs[] = {Aggregation::einstein_sum, Aggregation::hamacher_sum, Aggregation::max,
                              Aggregation::bounded_sum};
  for (Implication im : imps)
    for (Aggregation ag : aggs) {
      s.implication = im;
      s.aggregation = ag;
      s.integration = Integration::exact;
      const System<double> ex = compile<double>(s).value();
      s.integration = Integration::midpoint;
      s.resolution = 100000;
      const System<double> mid = compile<double>(s).value();
      double worst = 0;
      for (int k = 0; k <= 40; ++k) {
        const double x = -1 + k / 20.0 + 1e-3, a = eval1(ex, x), b = eval1(mid, x);
        worst = std::fmax(worst, std::fabs(a - b));
      }
      INFO(name_of(im), " / ", name_of(ag));
      CHECK(worst < 2e-5);
    }
  s.integration = Integration::exact;
  s.aggregation = Aggregation::nilpotent_max;
  auto r = compile<double>(s);
  REQUIRE(!r.ok());
  CHECK(has(r.error().message(), "aggregation 'nilpotent_max' with integration 'exact'"));
}

TEST_CASE("fuzzy: Octave's hedges and NOT, hand-computed, in double, float and Q16.16") {
  // x on [0, 1]: lo = 1 - x, hi = x. Sugeno z: c0 = 0, c1 = 1.
  const std::string text =
      "[System]\nName='hedges'\nType='sugeno'\nNumInputs=1\nNumOutputs=1\nNumRules=3\nAndMethod='prod'\n"
      "OrMethod='probor'\nImpMethod='prod'\nAggMethod='sum'\nDefuzzMethod='wtaver'\n\n"
      "[Input1]\nName='x'\nRange=[0 1]\nNumMFs=2\nMF1='lo':'trimf',[-1 0 1]\nMF2='hi':'trimf',[0 1 2]\n\n"
      "[Output1]\nName='z'\nRange=[0 0]\nNumMFs=2\nMF1='c0':'constant',[0]\nMF2='c1':'constant',[1]\n\n"
      "[Rules]\n1.3, 1 (1) : 1\n2.05, 2.2 (1) : 1\n-2.4, -2 (0.5) : 1\n";
  auto spec = parse_fis(text);
  REQUIRE(spec.ok());
  CHECK(spec->rules[0].antecedent_hedge == std::vector<int>{30});
  CHECK(spec->rules[1].consequent_hedge == std::vector<int>{20});
  CHECK(spec->rules[2].antecedent == std::vector<int>{-2});
  CHECK(to_fis(*spec).find("[Rules]\n1.3, 1 (1) : 1\n2.05, 2.2 (1) : 1\n-2.4, -2 (0.5) : 1\n") !=
        std::string::npos);
  const System<double> d = compile<double>(*spec).value();
  const System<float> f = compile<float>(*spec).value();
  const System<Fixed> q = compile<Fixed>(*spec).value();
  fuzzyarm_test::AllocationGuard g;
  for (double x : {0.1, 0.25, 0.5, 0.8}) {
    // Rule 1: w = (1 - x)^3 (extremely lo) -> c0. Rule 2: w = sqrt(x) (somewhat hi), its
    // consequent very: height w^(1/2) -> c1. Rule 3: w = 0.5 (1 - x^4), NOT c1: height 1 - w -> c1.
    const double w1 = (1 - x) * (1 - x) * (1 - x), h2 = std::sqrt(std::sqrt(x)),
                 h3 = 1 - 0.5 * (1 - x * x * x * x);
    const double want = (h2 + h3) / (w1 + h2 + h3);
    double y;
    d.evaluate(&x, &y);
    CHECK(y == doctest::Approx(want).epsilon(1e-14));
    const float xf = static_cast<float>(x);
    float yf;
    f.evaluate(&xf, &yf);
    CHECK(yf == doctest::Approx(want).epsilon(1e-5));
    const Fixed xq = Fixed::from_double(x);
    Fixed yq;
    q.evaluate(&xq, &yq);
    CHECK(std::fabs(yq.to_double() - want) < 1e-3);
  }
  CHECK(g.allocations() == 0);
  // Q16.16 roots are exact where the root is representable, and round to nearest.
  CHECK(detail::fixed_root(Fixed::from_double(0.25), 2) == Fixed::from_double(0.5));
  CHECK(detail::fixed_root(Fixed::from_double(0.125), 3) == Fixed::from_double(0.5));
  CHECK(detail::fixed_root(Fixed::from_double(1.0), 3) == Fixed::from_double(1.0));
  CHECK(std::fabs(detail::fixed_root(Fixed::from_double(0.3), 3).to_double() - std::cbrt(0.3)) <=
        0.5 / 65536);
  // A power of its own (.15: 1.5) runs in floating point; Q16.16 and headers refuse it by rule.
  std::string custom = text;
  custom.replace(custom.find("2.05, 2.2"), 9, "2.15, 2.2");
  auto c = parse_fis(custom);
  REQUIRE(c.ok());
  double x = 0.25, y;
  compile<double>(*c).value().evaluate(&x, &y);
  const double h2 = std::sqrt(std::pow(0.25, 1.5)), w1 = 0.75 * 0.75 * 0.75,
               h3 = 1 - 0.5 * (1 - std::pow(0.25, 4));
  CHECK(y == doctest::Approx((h2 + h3) / (w1 + h2 + h3)).epsilon(1e-14));
  auto cq = compile<Fixed>(*c);
  REQUIRE(!cq.ok());
  CHECK(has(cq.error().message(), "rule 2 input 'x' has a hedge of power 1.5: fixed point takes only"));
  CHECK(has(header_check(*c).error().message(),
            "rule 2 input 'x' has a hedge of power 1.5: a generated header"));
  CHECK(header_check(*spec).ok());
}

TEST_CASE("fuzzy: .fis numeric expressions, zero-term variables, duplicate term names") {
  const std::string text =
      "[System]\nName='x'\nType='mamdani'\nNumInputs=2\nNumOutputs=1\nNumRules=1\nAndMethod='min'\n"
      "OrMethod='max'\nImpMethod='min'\nAggMethod='max'\nDefuzzMethod='centroid'\n\n"
      "[Input1]\nName='a'\nRange=[-pi/4 pi/4]\nNumMFs=2\nMF1='t':'trimf',[-pi/4 0 (1 + 1)*pi/8]\n"
      "MF2='t':'trimf',[0 pi/8 2 * pi/8]\n\n"
      "[Input2]\nName='unused'\nRange=[0 1]\nNumMFs=0\n\n"
      "[Output1]\nName='y'\nRange=[0 1 - 2/2 + 1]\nNumMFs=1\nMF1='u':'trimf',[0 .5 1]\n\n"
      "[Rules]\n2 0, 1 (1/2) : 1\n";
  auto s = parse_fis(text);
  REQUIRE(s.ok());
  const double pi = 3.14159265358979323846;
  CHECK(s->inputs[0].min == -pi / 4);
  CHECK(s->inputs[0].terms[0].params == std::vector<double>{-pi / 4, 0, 2 * pi / 8});
  CHECK(s->inputs[1].terms.empty());
  CHECK(s->outputs[0].max == 1);
  CHECK(s->rules[0].weight == 0.5);
  CHECK(s->inputs[0].count_term("t") == 2);
  SystemSpec by_words = *s;
  const fuzzyarm::Status st = by_words.add_rule("if a is t then y is u");
  REQUIRE(!st.ok());
  CHECK(has(st.error().message(), "input 'a' has 2 terms named 't', so the name does not say which"));
  REQUIRE(compile<double>(*s).ok());
  CHECK(parse_fis(to_fis(*s)).ok());
  CHECK(to_fis(*parse_fis(to_fis(*s))) == to_fis(*s));
  // MATLAB's element split: "1 -2" is two elements, "1 - 2" one.
  std::vector<double> v;
  CHECK(detail::parse_vector("[1 -2 3 - 1, (2)]", &v));
  CHECK(v == std::vector<double>{1, -2, 2, 2});
  CHECK(!detail::parse_vector("[2pi]", &v));
  CHECK(!detail::parse_vector("[exp(1)]", &v));
}
