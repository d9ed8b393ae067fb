// validate(spec): everything compile() relies on, checked once at configuration time; messages
// name the bad field and its value, each with its ErrorKind.
#pragma once

#include <cmath>
#include <string>

#include "fuzzyarm/core/result.hpp"
#include "fuzzyarm/fuzzy/membership.hpp"
#include "fuzzyarm/fuzzy/system_spec.hpp"

namespace fuzzyarm::fuzzy {

// Checks one term of a variable (kind allowed here, parameter count and order).
inline Status validate_term(const SystemSpec& s, bool is_output, const VariableSpec& var,
                            const TermSpec& term) {
  const int n_in = static_cast<int>(s.inputs.size());
  const bool sugeno = s.type == FisType::sugeno;
  const int io = is_output ? 1 : 0;
  const char* what = is_output ? "output" : "input";
  const bool consequent_kind = term.kind == Mf::constant || term.kind == Mf::linear;
  if (io == 0 && consequent_kind)
    return Error::make(ErrorKind::invalid_value, "input '", var.name.c_str(), "' term '", term.name.c_str(),
                       "' is ", mf_name(term.kind), ": only Sugeno outputs take constant/linear");
  if (io == 1 && sugeno && !consequent_kind)
    return Error::make(ErrorKind::invalid_value, "Sugeno output '", var.name.c_str(), "' term '",
                       term.name.c_str(), "' is ", mf_name(term.kind), ": must be constant or linear");
  if (io == 1 && !sugeno && consequent_kind)
    return Error::make(ErrorKind::invalid_value, "Mamdani output '", var.name.c_str(), "' term '",
                       term.name.c_str(), "' is ", mf_name(term.kind),
                       ": constant/linear need a Sugeno system");
  const int np = mf_param_count(term.kind, n_in);
  if (static_cast<int>(term.params.size()) != np)
    return Error::make(ErrorKind::invalid_value, what, " '", var.name.c_str(), "' term '", term.name.c_str(),
                       "' (", mf_name(term.kind), ") has ", static_cast<int>(term.params.size()),
                       " parameters, needs ", np);
  for (int k = 0; k < np; ++k)
    if (!std::isfinite(term.params[k]) || std::fabs(term.params[k]) > kMaxMagnitude)
      return Error::make(ErrorKind::invalid_value, what, " '", var.name.c_str(), "' term '",
                         term.name.c_str(), "' parameter ", k + 1, " is ", term.params[k],
                         ": must be finite with magnitude <= ", kMaxMagnitude);
  const double* p = term.params.data();
  const char* bad = nullptr;
  switch (term.kind) {
    case Mf::trimf:
      if (!(p[0] <= p[1] && p[1] <= p[2] && p[0] < p[2])) bad = "needs a <= b <= c and a < c";
      break;
    case Mf::trapmf:
      if (!(p[0] <= p[1] && p[1] <= p[2] && p[2] <= p[3] && p[0] < p[3]))
        bad = "needs a <= b <= c <= d and a < d";
      break;
    case Mf::gbellmf:
      if (!(p[0] > 0 && p[1] > 0)) bad = "needs width a > 0 and slope b > 0";
      break;
    case Mf::gaussmf:
      if (!(p[0] > 0)) bad = "needs sigma > 0";
      break;
    case Mf::gauss2mf:
      if (!(p[0] > 0 && p[2] > 0)) bad = "needs sigma1 > 0 and sigma2 > 0";
      break;
    case Mf::sigmf:
      if (p[0] == 0) bad = "needs slope a != 0";
      break;
    case Mf::smf:
    case Mf::zmf:
      if (!(p[0] < p[1])) bad = "needs a < b";
      break;
    case Mf::pimf:
      if (!(p[0] < p[1] && p[1] <= p[2] && p[2] < p[3])) bad = "needs a < b <= c < d";
      break;
    case Mf::dsigmf:
    case Mf::psigmf:
      if (p[0] == 0 || p[2] == 0) bad = "needs slopes a1 != 0 and a2 != 0";
      break;
    case Mf::linsmf:
    case Mf::linzmf:
      if (!(p[0] <= p[1])) bad = "needs a <= b";
      break;
    default:
      break;
  }
  if (bad) {
    Error e = Error::make(ErrorKind::invalid_value, what, " '", var.name.c_str(), "' term '",
                          term.name.c_str(), "' ", mf_name(term.kind), " [");
    for (int k = 0; k < np; ++k) {
      if (k) e.append(' ');
      e.append(p[k]);
    }
    e.append("] ");
    e.append(bad);
    return e;
  }
  return Status::success();
}

// The first operator of s that only FUZZYARM_FUZZY_ALL_NORMS builds have (the Octave / fuzzylite
// norms), or nullptr when MATLAB's operators suffice.
inline const char* norm_needing_all_norms(const SystemSpec& s) noexcept {
  const bool sugeno = s.type == FisType::sugeno;
  return static_cast<int>(s.and_op) > static_cast<int>(AndOp::prod)   ? name_of(s.and_op)
         : static_cast<int>(s.or_op) > static_cast<int>(OrOp::probor) ? name_of(s.or_op)
         : !sugeno && static_cast<int>(s.implication) > static_cast<int>(Implication::kleene_dienes)
             ? name_of(s.implication)
         : !sugeno && static_cast<int>(s.aggregation) > static_cast<int>(Aggregation::min)
             ? name_of(s.aggregation)
             : nullptr;
}

// Checks everything compile() relies on. Messages name the bad field and its value.
inline Status validate(const SystemSpec& s) {
  const int n_in = static_cast<int>(s.inputs.size());
  const int n_out = static_cast<int>(s.outputs.size());
  if (n_in < 1 || n_in > kMaxInputs)
    return Error::make(ErrorKind::limit_exceeded, "number of inputs is ", n_in, ", must be in [1, ",
                       kMaxInputs, "]");
  if (n_out < 1 || n_out > kMaxOutputs)
    return Error::make(ErrorKind::limit_exceeded, "number of outputs is ", n_out, ", must be in [1, ",
                       kMaxOutputs, "]");
  const int n_rules = static_cast<int>(s.rules.size());
  if (n_rules < 1 || n_rules > kMaxRules)
    return Error::make(ErrorKind::limit_exceeded, "number of rules is ", n_rules, ", must be in [1, ",
                       kMaxRules, "] (FUZZYARM_FUZZY_MAX_RULES)");
  if (s.integration != Integration::exact) {
    const int lo = s.integration == Integration::matlab ? 2 : 1;
    if (s.resolution < lo || s.resolution > kMaxResolution)
      return Error::make(ErrorKind::limit_exceeded, "resolution is ", s.resolution, ", must be in [", lo,
                         ", ", kMaxResolution, "] for ", name_of(s.integration), " integration");
  }
  const bool sugeno = s.type == FisType::sugeno;
  if (sugeno != (s.defuzz == Defuzz::wtaver || s.defuzz == Defuzz::wtsum))
    return Error::make(ErrorKind::invalid_value, "defuzzification '", name_of(s.defuzz),
                       "' does not apply to a ", name_of(s.type), " system");
  if (!sugeno && ((s.implication == Implication::kleene_dienes) != (s.aggregation == Aggregation::min)))
    return Error::make(ErrorKind::invalid_value, "implication '", name_of(s.implication),
                       "' with aggregation '", name_of(s.aggregation),
                       "': Kleene-Dienes implication goes only with min aggregation (the min-max preset)");
  if (!kAllNorms) {
    if (const char* extra = norm_needing_all_norms(s))
      return Error::make(ErrorKind::unsupported, "norm '", extra,
                         "' is not in this build (FUZZYARM_FUZZY_ALL_NORMS=0, the default when "
                         "FUZZYARM_FUZZY_MAX_RULES <= 64)");
  }
  if (!sugeno && s.integration == Integration::exact && s.defuzz != Defuzz::cog &&
      s.aggregation == Aggregation::nilpotent_max)
    return Error::make(
        ErrorKind::unsupported,
        "aggregation 'nilpotent_max' with integration 'exact': its jumps depend on pairs of rule outputs, "
        "which the exact integrator does not locate; use matlab or midpoint");
  int total_in_terms = 0;
  for (int io = 0; io < 2; ++io) {
    const auto& vars = io == 0 ? s.inputs : s.outputs;
    const char* what = io == 0 ? "input" : "output";
    for (std::size_t v = 0; v < vars.size(); ++v) {
      const VariableSpec& var = vars[v];
      if (var.name.empty())
        return Error::make(ErrorKind::invalid_value, what, " ", static_cast<int>(v + 1),
                           " has an empty name");
      for (std::size_t u = 0; u < v; ++u)
        if (vars[u].name == var.name)
          return Error::make(ErrorKind::invalid_value, what, " name '", var.name.c_str(), "' is used twice");
      // A Sugeno output's range is informational (its values come from the consequents): MATLAB
      // accepts an empty one, [0 0].
      const bool may_be_empty = io == 1 && sugeno;
      if (!std::isfinite(var.min) || !std::isfinite(var.max) ||
          !(may_be_empty ? var.min <= var.max : var.min < var.max))
        return Error::make(ErrorKind::invalid_value, what, " '", var.name.c_str(), "' has range [", var.min,
                           ", ", var.max,
                           may_be_empty ? "]: need finite min <= max" : "]: need finite min < max");
      if (std::fabs(var.min) > kMaxMagnitude || std::fabs(var.max) > kMaxMagnitude)
        return Error::make(ErrorKind::invalid_value, what, " '", var.name.c_str(), "' has range [", var.min,
                           ", ", var.max,
                           "]: its arithmetic would overflow; bounds must have magnitude <= ", kMaxMagnitude);
      const int nt = static_cast<int>(var.terms.size());
      // No terms is allowed (MATLAB's NumMFs=0): no rule can use the variable.
      if (nt > kMaxTerms)
        return Error::make(ErrorKind::limit_exceeded, what, " '", var.name.c_str(), "' has ", nt,
                           " terms, must be in [0, ", kMaxTerms, "]");
      if (io == 0) total_in_terms += nt;
      if (io == 1 && !std::isnan(var.default_value) && !std::isfinite(var.default_value))
        return Error::make(ErrorKind::invalid_value, "output '", var.name.c_str(), "' default value is ",
                           var.default_value, ", must be finite (or NaN for mid-range)");
      for (int t = 0; t < nt; ++t) {
        const TermSpec& term = var.terms[t];
        if (term.name.empty())
          return Error::make(ErrorKind::invalid_value, what, " '", var.name.c_str(), "' term ", t + 1,
                             " has an empty name");
        // Two terms of one name are kept by index (old MATLAB files have them); only a rule
        // written in words cannot name them (add_rule says so).
        if (Status st = validate_term(s, io == 1, var, term); !st) return st;
      }
    }
  }
  if (total_in_terms > kMaxInputTerms)
    return Error::make(ErrorKind::limit_exceeded, "inputs have ", total_in_terms, " terms in all, limit is ",
                       kMaxInputTerms, " (FUZZYARM_FUZZY_MAX_INPUT_TERMS)");
  for (int r = 0; r < n_rules; ++r) {
    const RuleSpec& rule = s.rules[r];
    if (static_cast<int>(rule.antecedent.size()) != n_in)
      return Error::make(ErrorKind::size_mismatch, "rule ", r + 1, " has ",
                         static_cast<int>(rule.antecedent.size()), " antecedent entries, needs ", n_in);
    if (static_cast<int>(rule.consequent.size()) != n_out)
      return Error::make(ErrorKind::size_mismatch, "rule ", r + 1, " has ",
                         static_cast<int>(rule.consequent.size()), " consequent entries, needs ", n_out);
    bool any = false;
    for (int i = 0; i < n_in; ++i) {
      const int k = rule.antecedent[i];
      const int nt = static_cast<int>(s.inputs[i].terms.size());
      if (k < -nt || k > nt)
        return Error::make(ErrorKind::invalid_value, "rule ", r + 1, " input '", s.inputs[i].name.c_str(),
                           "' term index ", k, " is out of range [-", nt, ", ", nt, "]");
      any = any || k != 0;
    }
    if (!any)
      return Error::make(ErrorKind::invalid_value, "rule ", r + 1,
                         " has no antecedent (all input indices are 0)");
    any = false;
    for (int o = 0; o < n_out; ++o) {
      const int k = rule.consequent[o];
      const int nt = static_cast<int>(s.outputs[o].terms.size());
      if (k < -nt || k > nt)
        return Error::make(ErrorKind::invalid_value, "rule ", r + 1, " output '", s.outputs[o].name.c_str(),
                           "' term index ", k, " is out of range [-", nt, ", ", nt, "]");
      any = any || k != 0;
    }
    if (!any)
      return Error::make(ErrorKind::invalid_value, "rule ", r + 1,
                         " has no consequent (all output indices are 0)");
    for (int io = 0; io < 2; ++io) {
      const std::vector<int>& h = io ? rule.consequent_hedge : rule.antecedent_hedge;
      const std::vector<int>& idx = io ? rule.consequent : rule.antecedent;
      const char* what = io ? "output" : "input";
      if (h.empty()) continue;
      if (h.size() != idx.size())
        return Error::make(ErrorKind::size_mismatch, "rule ", r + 1, " has ", static_cast<int>(h.size()), " ",
                           what, " hedges, needs ", static_cast<int>(idx.size()));
      for (std::size_t i = 0; i < h.size(); ++i) {
        const std::string& name = (io ? s.outputs : s.inputs)[i].name;
        if (h[i] < 0 || h[i] > kMaxHedgeCode)
          return Error::make(ErrorKind::invalid_value, "rule ", r + 1, " ", what, " '", name.c_str(),
                             "' hedge code ", h[i], " is not in [0, ", kMaxHedgeCode,
                             "] (hundredths: power = code / 10)");
        if (h[i] != 0 && idx[i] == 0)
          return Error::make(ErrorKind::invalid_value, "rule ", r + 1, " ", what, " '", name.c_str(),
                             "' has a hedge but no term");
        if (io == 1 && h[i] != 0 && !sugeno && s.integration == Integration::exact)
          return Error::make(ErrorKind::invalid_value, "rule ", r + 1, " hedges output '", name.c_str(),
                             "': a hedged output set is not piecewise linear, which exact integration "
                             "needs; use matlab or midpoint integration");
      }
    }
    if (!std::isfinite(rule.weight) || rule.weight < 0 || rule.weight > 1)
      return Error::make(ErrorKind::invalid_value, "rule ", r + 1, " weight is ", rule.weight,
                         ", must be in [0, 1]");
  }
  return Status::success();
}

}  // namespace fuzzyarm::fuzzy
