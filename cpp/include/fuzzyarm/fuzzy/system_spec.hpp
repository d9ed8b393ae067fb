// The description of a fuzzy system as data (host side, configuration time): terms, variables,
// rules with their hedges, the system. SystemSpec::add_rule is defined in rule_text.hpp; include
// spec.hpp, which gives this header with the rule parser and validate().
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "fuzzyarm/core/result.hpp"
#include "fuzzyarm/fuzzy/limits.hpp"
#include "fuzzyarm/fuzzy/membership.hpp"
#include "fuzzyarm/fuzzy/names.hpp"

namespace fuzzyarm::fuzzy {

struct TermSpec {
  std::string name;
  Mf kind = Mf::trimf;
  std::vector<double> params;
};

struct VariableSpec {
  std::string name;
  double min = 0.0, max = 1.0;
  std::vector<TermSpec> terms;
  // Outputs only: value when no rule fires. NaN means the middle of the range (as MATLAB).
  double default_value = NAN;

  int find_term(const std::string& t) const noexcept {
    for (std::size_t i = 0; i < terms.size(); ++i)
      if (terms[i].name == t) return static_cast<int>(i);
    return -1;
  }
  // How many terms are named t (old MATLAB files may name two terms alike; they are kept by index).
  int count_term(const std::string& t) const noexcept {
    int n = 0;
    for (const TermSpec& term : terms) n += term.name == t;
    return n;
  }
};

// MATLAB-style rule row, the "if x is A and y is B then z is C" of eq. 14 (Mamdani; Sugeno
// consequents are functions of the inputs): antecedent[i] = k > 0 uses term k (1-based) of input
// i, -k its complement (NOT), 0 = input not used; consequent[o] likewise for outputs (0 = output
// untouched).
//
// Hedges, as Octave's fuzzy-logic-toolkit writes them in a .fis file: an entry k.dd is term k with
// the hedge code dd (its two-digit fraction), and the power p = dd / 10: somewhat (.05, p = 0.5),
// very (.20, p = 2), extremely (.30, p = 3), very very (.40, p = 4), any other code a power of its
// own. An antecedent degree becomes mu^p (1 - mu^p with NOT); a Mamdani consequent's set becomes
// mu(y)^p (1 - mu(y)^p with NOT) before implication; a Sugeno consequent's weight becomes w^(1/p)
// (1 - w^(1/p) with NOT). antecedent_hedge / consequent_hedge are empty (no hedges) or hold one
// code per entry (0: none).
struct RuleSpec {
  std::vector<int> antecedent;
  std::vector<int> consequent;
  double weight = 1.0;
  bool use_or = false;                  // false: AND, true: OR
  std::vector<int> antecedent_hedge{};  // {}: rows written {ant, con, weight, or} stay warning-free
  std::vector<int> consequent_hedge{};

  int ant_hedge(std::size_t i) const noexcept {
    return i < antecedent_hedge.size() ? antecedent_hedge[i] : 0;
  }
  int con_hedge(std::size_t o) const noexcept {
    return o < consequent_hedge.size() ? consequent_hedge[o] : 0;
  }
};

// The hedge codes (hundredths of a rule entry) Octave names.
constexpr int kHedgeSomewhat = 5;
constexpr int kHedgeVery = 20;
constexpr int kHedgeExtremely = 30;
constexpr int kHedgeVeryVery = 40;
constexpr int kMaxHedgeCode = 99;  // two digits
inline bool hedge_named(int code) noexcept {
  return code == kHedgeSomewhat || code == kHedgeVery || code == kHedgeExtremely || code == kHedgeVeryVery;
}
// "somewhat", "very", "extremely", "very very"; nullptr for none or a custom power.
inline const char* hedge_word(int code) noexcept {
  return code == kHedgeSomewhat    ? "somewhat"
         : code == kHedgeVery      ? "very"
         : code == kHedgeExtremely ? "extremely"
         : code == kHedgeVeryVery  ? "very very"
                                   : nullptr;
}

struct SystemSpec {
  std::string name = "fuzzy";
  FisType type = FisType::mamdani;
  AndOp and_op = AndOp::min;
  OrOp or_op = OrOp::max;
  Implication implication = Implication::min;
  Aggregation aggregation = Aggregation::max;
  Defuzz defuzz = Defuzz::coa;
  Integration integration = Integration::matlab;
  int resolution = 101;
  InputPolicy input_policy = InputPolicy::clamp;  // parse_fis sets evaluate (MATLAB's semantics)
  std::vector<VariableSpec> inputs, outputs;
  std::vector<RuleSpec> rules;

  void apply(Preset p) noexcept {
    switch (p) {
      case Preset::max_min:
        implication = Implication::min;
        aggregation = Aggregation::max;
        break;
      case Preset::sum_min:
        implication = Implication::min;
        aggregation = Aggregation::sum;
        break;
      case Preset::max_bounded_product:
        implication = Implication::bounded_prod;
        aggregation = Aggregation::max;
        break;
      case Preset::max_drastic_product:
        implication = Implication::drastic_prod;
        aggregation = Aggregation::max;
        break;
      case Preset::max_bounded_sum:
        implication = Implication::min;
        aggregation = Aggregation::bounded_sum;
        break;
      case Preset::max_algebraic_sum:
        implication = Implication::min;
        aggregation = Aggregation::probor;
        break;
      case Preset::min_max:
        implication = Implication::kleene_dienes;
        aggregation = Aggregation::min;
        break;
    }
  }

  int find_input(const std::string& n) const noexcept {
    for (std::size_t i = 0; i < inputs.size(); ++i)
      if (inputs[i].name == n) return static_cast<int>(i);
    return -1;
  }
  int find_output(const std::string& n) const noexcept {
    for (std::size_t i = 0; i < outputs.size(); ++i)
      if (outputs[i].name == n) return static_cast<int>(i);
    return -1;
  }

  // Adds a rule written as text:
  //   if e is NB and de is not PS then u is NM [and v is PB] [with 0.5]
  // Antecedent clauses are joined all by "and" or all by "or"; "is not" negates.
  Status add_rule(const std::string& text);
};

}  // namespace fuzzyarm::fuzzy
