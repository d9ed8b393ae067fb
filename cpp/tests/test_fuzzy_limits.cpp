// Fuzzy ranges whose arithmetic would overflow are refused at validation/compile time, with a
// message naming the variable; the largest accepted ones evaluate to finite outputs whose
// report agrees with them (issue 15: +-1e300 gave NaN or 0 while a rule "fired").
#include <doctest/doctest.h>

#include <cmath>
#include <fuzzyarm/fuzzy/system.hpp>
#include <string>
#include "engine_once.hpp"

using namespace fuzzyarm::fuzzy;

namespace {
SystemSpec two_rule_system(double bound) {
  SystemSpec s;
  for (auto* vars : {&s.inputs, &s.outputs}) {
    VariableSpec v;
    v.name = vars == &s.inputs ? "e" : "u";
    v.min = -bound;
    v.max = bound;
    v.terms = {{"N", Mf::trimf, {-bound, -bound, 0}}, {"P", Mf::trimf, {0, bound, bound}}};
    vars->push_back(v);
  }
  REQUIRE(s.add_rule("if e is N then u is N").ok());
  REQUIRE(s.add_rule("if e is P then u is P").ok());
  return s;
}
}  // namespace

TEST_CASE("fuzzy: ranges beyond kMaxMagnitude are refused, naming the variable") {
  for (double bound : {1e300, 1e101}) {
    const auto r = compile<double>(two_rule_system(bound));
    REQUIRE_FALSE(r.ok());
    CHECK(std::string(r.error().message()).find("input 'e' has range") != std::string::npos);
  }
  SystemSpec s = two_rule_system(1.0);
  s.inputs[0].terms[0].params[0] = -1e200;  // a term parameter far outside its range
  REQUIRE_FALSE(validate(s).ok());
  CHECK(std::string(validate(s).error().message()).find("parameter 1") != std::string::npos);
}

TEST_CASE("fuzzy: the largest accepted ranges evaluate to finite outputs the report agrees with") {
  for (double bound : {1e100, 1e15, 1.0}) {
    const auto d = compile<double>(two_rule_system(bound));
    REQUIRE(d.ok());
    for (int k = -4; k <= 4; ++k) {
      const double x[1] = {bound * k / 4.0};
      double y[1];
      const EvalReport report = d->evaluate(x, y);
      CHECK(std::isfinite(y[0]));
      CHECK((report.rules_fired > 0) == (report.outputs_without_rule == 0));
      if (k != 0) CHECK((y[0] > 0) == (k > 0));  // the rule that fired shows in the output's sign
    }
    const auto f = compile<float>(two_rule_system(bound));
    CHECK(f.ok() == (bound < 1e16));  // float holds up to sqrt(FLT_MAX) * 1e-4 = 1.8e15
    if (!f.ok())
      CHECK(std::string(f.error().message()).find("overflows this scalar type") != std::string::npos);
  }
}
