// fuzzyarm::fuzzy::explain: why a system gives the output it gives, for one input vector (the
// data of MATLAB's ruleview): the input degrees, every rule's firing strength and, per output,
// each rule's implied set and the aggregated set on a grid, beside evaluate()'s output.
// A design tool, not a control-step function: it allocates and runs in double precision only.
// It follows the engine's steps (evaluate.hpp) with the same norms (norms.hpp), but computes
// every rule and every grid point instead of the engine's candidate rules and supports, so a
// test can hold the two against each other.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "fuzzyarm/core/result.hpp"
#include "fuzzyarm/fuzzy/norms.hpp"
#include "fuzzyarm/fuzzy/system.hpp"

namespace fuzzyarm::fuzzy {

struct Explanation {
  int num_inputs = 0, num_outputs = 0, num_rules = 0;
  int points = 0;                    // grid points per output (Mamdani)
  std::vector<double> inputs;        // as the engine uses them: clamped under InputPolicy::clamp
  std::vector<int> first_term;       // index into degrees of each input's first term
  std::vector<double> degrees;       // membership of every input term (input-major, term order)
  std::vector<double> strengths;     // firing strength of every rule, rule weight included
  std::vector<double> outputs;       // evaluate()'s outputs
  std::vector<double> grid;          // n_out x points: each output's range, both ends included
  std::vector<double> implied;       // n_out x n_rules x points: implication(w_r, mu_r(y)); 0 for
                                     // a rule that does not fire or has no consequent for o
  std::vector<double> aggregated;    // n_out x points: the aggregated set (sum for defuzz cog,
                                     // eq. 17); 0 where no rule fires
  std::vector<double> rule_values;   // Sugeno, n_out x n_rules: each rule's consequent z (NaN: none)
  std::vector<double> rule_weights;  // Sugeno, n_out x n_rules: the weight z enters the average
                                     // with: the strength, hedged / negated as the consequent says
  EvalReport report;
};

namespace detail {
inline double rule_strength(const SystemSpec& s, const RuleSpec& r, const std::vector<double>& degrees,
                            const std::vector<int>& first) noexcept {
  double w = r.use_or ? 0.0 : 1.0;
  auto combine = [&](auto norm) {
    for (std::size_t i = 0; i < r.antecedent.size(); ++i) {
      const int a = r.antecedent[i];
      if (a == 0) continue;
      double m = degrees[static_cast<std::size_t>(first[i] + (a > 0 ? a : -a) - 1)];
      if (const int h = r.ant_hedge(i)) m = hedge_pow(m, h);
      if (a < 0) m = 1.0 - m;
      w = norm.op(w, m);
    }
  };
  if (r.use_or)
    with_or<double>(s.or_op, combine);
  else
    with_and<double>(s.and_op, combine);
  return w * r.weight;
}
}  // namespace detail

// Explanation of sys at x[0..num_inputs) with `points` grid points per Mamdani output
// (2 <= points <= 1e6). Errors: a bad point count.
inline Result<Explanation> explain(const System<double>& sys, const double* x, int points) {
  if (points < 2 || points > 1000000)
    return Error::make(ErrorKind::invalid_value, "points must be in [2, 1000000], got ", points);
  const SystemSpec& s = sys.spec();
  Explanation ex;
  ex.num_inputs = sys.num_inputs();
  ex.num_outputs = sys.num_outputs();
  ex.num_rules = sys.num_rules();
  const bool mamdani = s.type == FisType::mamdani;
  ex.points = mamdani ? points : 0;
  ex.outputs.resize(static_cast<std::size_t>(ex.num_outputs));
  ex.report = sys.evaluate(x, ex.outputs.data());

  // 1. Fuzzification, with the engine's input policy.
  for (int i = 0; i < ex.num_inputs; ++i) {
    const VariableSpec& v = s.inputs[i];
    double xi = x[i];
    if (!std::isnan(xi) && s.input_policy == InputPolicy::clamp) xi = std::fmin(std::fmax(xi, v.min), v.max);
    ex.inputs.push_back(xi);
    ex.first_term.push_back(static_cast<int>(ex.degrees.size()));
    for (const TermSpec& t : v.terms)
      ex.degrees.push_back(std::isnan(xi) ? 0.0 : mf_eval(t.kind, t.params.data(), xi));
  }
  // 2. Rule strengths.
  for (const RuleSpec& r : s.rules)
    ex.strengths.push_back(detail::rule_strength(s, r, ex.degrees, ex.first_term));

  // 3. Per output.
  const std::size_t n_rules = static_cast<std::size_t>(ex.num_rules);
  if (!mamdani) {
    ex.rule_values.assign(static_cast<std::size_t>(ex.num_outputs) * n_rules,
                          std::numeric_limits<double>::quiet_NaN());
    ex.rule_weights.assign(static_cast<std::size_t>(ex.num_outputs) * n_rules, 0.0);
    for (int o = 0; o < ex.num_outputs; ++o)
      for (std::size_t r = 0; r < n_rules; ++r) {
        const int k = s.rules[r].consequent[o];
        if (k == 0) continue;
        const TermSpec& t = s.outputs[o].terms[static_cast<std::size_t>(k > 0 ? k : -k) - 1];
        double z = t.params.back();
        if (t.kind == Mf::linear)
          for (int i = 0; i < ex.num_inputs; ++i) {
            const VariableSpec& v = s.inputs[i];
            double xi = std::isnan(x[i]) ? v.min : x[i];  // as sugeno_output does
            if (s.input_policy == InputPolicy::clamp) xi = std::fmin(std::fmax(xi, v.min), v.max);
            z += t.params[static_cast<std::size_t>(i)] * xi;
          }
        ex.rule_values[static_cast<std::size_t>(o) * n_rules + r] = z;
        double h = ex.strengths[r];
        if (h > 0.0) {  // as sugeno_output: rules that do not fire do not enter
          if (const int c = s.rules[r].con_hedge(static_cast<std::size_t>(o))) h = detail::hedge_root(h, c);
          if (k < 0) h = 1.0 - h;
        }
        ex.rule_weights[static_cast<std::size_t>(o) * n_rules + r] = h;
      }
    return ex;
  }
  const std::size_t P = static_cast<std::size_t>(points);
  ex.grid.resize(static_cast<std::size_t>(ex.num_outputs) * P);
  ex.implied.assign(static_cast<std::size_t>(ex.num_outputs) * n_rules * P, 0.0);
  ex.aggregated.assign(static_cast<std::size_t>(ex.num_outputs) * P, 0.0);
  const Aggregation agg = s.defuzz == Defuzz::cog ? Aggregation::sum : s.aggregation;
  for (int o = 0; o < ex.num_outputs; ++o) {
    const VariableSpec& v = s.outputs[o];
    double* grid = &ex.grid[static_cast<std::size_t>(o) * P];
    for (std::size_t j = 0; j < P; ++j)
      grid[j] = j + 1 == P ? v.max : v.min + static_cast<double>(j) * ((v.max - v.min) / (P - 1));
    bool any = false;
    auto imply = [&](auto imp) {
      for (std::size_t r = 0; r < n_rules; ++r) {
        const int k = s.rules[r].consequent[o];
        if (k == 0 || !(ex.strengths[r] > 0.0)) continue;  // the engine skips rules that do not fire
        any = true;
        const TermSpec& t = v.terms[static_cast<std::size_t>(k > 0 ? k : -k) - 1];
        double* set = &ex.implied[(static_cast<std::size_t>(o) * n_rules + r) * P];
        for (std::size_t j = 0; j < P; ++j) {
          double m = mf_eval(t.kind, t.params.data(), grid[j]);
          if (const int h = s.rules[r].con_hedge(static_cast<std::size_t>(o))) m = detail::hedge_pow(m, h);
          if (k < 0) m = 1.0 - m;
          set[j] = imp.op(ex.strengths[r], m);
        }
      }
    };
    if (detail::classic_implication(s.implication))
      detail::with_implication<double>(s.implication, imply);
    else
      detail::with_any_implication<double>(s.implication, imply);
    if (!any) continue;
    auto aggregate = [&](auto ag) {
      double* out = &ex.aggregated[static_cast<std::size_t>(o) * P];
      for (std::size_t j = 0; j < P; ++j) {
        double f = ag.id();
        for (std::size_t r = 0; r < n_rules; ++r)
          if (s.rules[r].consequent[o] != 0 && ex.strengths[r] > 0.0)
            f = ag.op(f, ex.implied[(static_cast<std::size_t>(o) * n_rules + r) * P + j]);
        out[j] = f;
      }
    };
    if (detail::classic_aggregation(agg))
      detail::with_aggregation<double>(agg, aggregate);
    else
      detail::with_any_aggregation<double>(agg, aggregate);
  }
  return ex;
}

}  // namespace fuzzyarm::fuzzy
