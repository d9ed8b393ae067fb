// Fuzzy systems as files: MATLAB .fis round trip and errors, generated constexpr headers.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "alloc_counter.hpp"
#include "fuzzyarm/fuzzy/fis.hpp"
#include "fuzzyarm/fuzzy/header_writer.hpp"
#include "fuzzyarm/fuzzy/system.hpp"
// Generated from pd_rule_base by header_source (tests/test_fuzzy_files.py regenerates and compares).
#include "../../tests/data/fuzzy/pd49_double.hpp"
#include "../../tests/data/fuzzy/pd49_exact_float.hpp"
#include "../../tests/data/fuzzy/pd49_fixed.hpp"
// Generated from tests/data/fuzzy/hedged.fis (Octave's hedges) by header_source.
#include "../../tests/data/fuzzy/hedged_fixed.hpp"
#include "engine_once.hpp"

using namespace fuzzyarm::fuzzy;

namespace {
std::string read(const std::string& rel) {
  std::ifstream f(std::string(FUZZYARM_SOURCE_DIR) + "/" + rel);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}
bool contains(const char* hay, const char* needle) {
  return std::strstr(hay, needle) != nullptr;
}

// Static storage, no heap: the generated view is a constant expression.
static_assert(fuzzyarm_generated::pd49_double::view.n_rules == 49, "generated table");
static_assert(fuzzyarm_generated::pd49_fixed::view.n_in == 2, "generated table");
}  // namespace

TEST_CASE("fuzzy: generated headers are current and evaluate identically, without heap") {
  const System<double> d = pd_rule_base<double>();
  const System<Fixed> x = pd_rule_base<Fixed>();
  BuiltinOptions opt;
  opt.integration = Integration::exact;
  const System<float> f = pd_rule_base<float>(opt).value();
  CHECK(header_source(d, "pd49_double") == read("tests/data/fuzzy/pd49_double.hpp"));
  CHECK(header_source(x, "pd49_fixed") == read("tests/data/fuzzy/pd49_fixed.hpp"));
  CHECK(header_source(f, "pd49_exact_float") == read("tests/data/fuzzy/pd49_exact_float.hpp"));
  const auto& gd = fuzzyarm_generated::pd49_double::view;
  const auto& gx = fuzzyarm_generated::pd49_fixed::view;
  const auto& gf = fuzzyarm_generated::pd49_exact_float::view;
  int n = 0;
  fuzzyarm_test::AllocationGuard g;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 40; ++j) {
      const double in[2] = {-1.1 + i * 0.055, -1.05 + j * 0.0525};
      double a[1], b[1];
      const EvalReport ra = d.evaluate(in, a), rb = gd.evaluate(in, b);
      n += a[0] == b[0] && ra.outputs_without_rule == rb.outputs_without_rule;
      const Fixed inx[2] = {Fixed::from_double(in[0]), Fixed::from_double(in[1])};
      Fixed xa[1], xb[1];
      x.evaluate(inx, xa);
      gx.evaluate(inx, xb);
      n += xa[0] == xb[0];
      const float inf[2] = {static_cast<float>(in[0]), static_cast<float>(in[1])};
      float fa[1], fb[1];
      f.evaluate(inf, fa);
      gf.evaluate(inf, fb);
      n += fa[0] == fb[0];
    }
  CHECK(g.allocations() == 0);
  CHECK(n == 3 * 41 * 41);
}

TEST_CASE("fuzzy: .fis round trip is exact") {
  SystemSpec s = pd_rule_base_spec();
  s.rules[5].weight = 0.3;
  s.rules[6].use_or = true;
  s.rules[7].antecedent[0] = -2;
  s.outputs[0].default_value = 0.125;
  s.integration = Integration::midpoint;
  s.resolution = 250;
  const std::string t = to_fis(s);
  auto p = parse_fis(t);
  REQUIRE(p.ok());
  CHECK(to_fis(*p) == t);
  CHECK(p->rules[5].weight == 0.3);
  CHECK(p->rules[6].use_or);
  CHECK(p->rules[7].antecedent[0] == -2);
  CHECK(p->outputs[0].default_value == 0.125);
  CHECK(p->resolution == 250);
  CHECK(p->inputs[1].terms[2].params == s.inputs[1].terms[2].params);
  CHECK(to_fis(pd_rule_base_spec()) == read("tests/data/pd_rule_base.fis"));
}

TEST_CASE("fuzzy: .fis errors give the line and what is wrong") {
  const std::string good = to_fis(single_input_rule_base_spec());
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const std::size_t at = t.find(from);
    REQUIRE(at != std::string::npos);
    t.replace(at, from.size(), to);
    return parse_fis(t);
  };
  auto r1 = with("MF2='NM':'trimf',[-1 ", "MF2='NM':'trimf',[-0.1 ");
  REQUIRE(!r1.ok());
  CHECK(contains(r1.error().message(), "line 20: input 'e' term 'NM' trimf [-0.1"));
  auto r2 = with("3, 3 (1) : 1", "3, 9 (1) : 1");
  REQUIRE(!r2.ok());
  CHECK(contains(r2.error().message(), "rule output 1 index 9 out of range"));
  CHECK(contains(r2.error().message(), "line "));
  auto r3 = with("'trimf'", "'trinf'");
  CHECK(contains(r3.error().message(), "unknown membership function type 'trinf'"));
  auto r4 = with("AggMethod='max'", "AggMethod='maxx'");
  CHECK(contains(r4.error().message(), "line 11: unknown AggMethod 'maxx'"));
  auto r5 = with("NumRules=7", "NumRules=8");
  CHECK(contains(r5.error().message(), "NumRules is 8 but [Rules] has 7 rules"));
  auto r6 = with("Range=[-1 1]", "Range=[1 -1]");
  CHECK(contains(r6.error().message(), "Range [1 -1] is empty"));
  auto r7 = parse_fis("garbage");
  CHECK(contains(r7.error().message(), "line 1:"));
}

TEST_CASE("fuzzy: a generated Q16.16 header with Octave's hedges is current and evaluates as the host") {
  auto spec = parse_fis(read("tests/data/fuzzy/hedged.fis"));
  REQUIRE(spec.ok());
  REQUIRE(header_check(*spec).ok());
  const System<Fixed> x = compile<Fixed>(*spec).value();
  const System<double> d = compile<double>(*spec).value();
  CHECK(header_source(x, "hedged_fixed") == read("tests/data/fuzzy/hedged_fixed.hpp"));
  const auto& gx = fuzzyarm_generated::hedged_fixed::view;
  REQUIRE(gx.rule_ant_hedge != nullptr);
  int same = 0;
  double worst = 0;
  fuzzyarm_test::AllocationGuard g;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j) {
      const double in[2] = {-1 + i * 0.1, -1 + j * 0.1};
      const Fixed inx[2] = {Fixed::from_double(in[0]), Fixed::from_double(in[1])};
      Fixed a[1], b[1];
      x.evaluate(inx, a);
      gx.evaluate(inx, b);
      same += a[0] == b[0];
      double y[1];
      d.evaluate(in, y);
      worst = std::fmax(worst, std::fabs(a[0].to_double() - y[0]));
    }
  CHECK(g.allocations() == 0);
  CHECK(same == 21 * 21);
  CHECK(worst < 2e-3);  // Q16.16 against double, hedges included
}
