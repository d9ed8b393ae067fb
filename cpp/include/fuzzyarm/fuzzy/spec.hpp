// The description of a fuzzy system (host side, configuration time): variables, terms, rules,
// operators. validate() checks it once; compile<S>() (system.hpp) turns it into flat tables.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "fuzzyarm/core/result.hpp"
#include "fuzzyarm/fuzzy/membership.hpp"

// Compile-time limits (scratch space during evaluate() lives on the stack and is sized by these).
// Override with -D before including; compile() rejects systems beyond them with a clear error.
#ifndef FUZZYARM_FUZZY_MAX_INPUTS
#define FUZZYARM_FUZZY_MAX_INPUTS 16
#endif
#ifndef FUZZYARM_FUZZY_MAX_OUTPUTS
#define FUZZYARM_FUZZY_MAX_OUTPUTS 8
#endif
#ifndef FUZZYARM_FUZZY_MAX_TERMS
#define FUZZYARM_FUZZY_MAX_TERMS 64  // per variable (rule tables use int8 indices)
#endif
#ifndef FUZZYARM_FUZZY_MAX_INPUT_TERMS
#define FUZZYARM_FUZZY_MAX_INPUT_TERMS 256  // summed over all inputs
#endif
#ifndef FUZZYARM_FUZZY_MAX_RULES
#define FUZZYARM_FUZZY_MAX_RULES 512
#endif
#ifndef FUZZYARM_FUZZY_MAX_BREAKPOINTS
#define FUZZYARM_FUZZY_MAX_BREAKPOINTS 512  // exact mode, per output
#endif
#ifndef FUZZYARM_FUZZY_MAX_RESOLUTION
#define FUZZYARM_FUZZY_MAX_RESOLUTION 100001
#endif
// The Einstein, Hamacher and nilpotent norms and the bounded/drastic ones as rule AND/OR
// double the engine's code (every norm pair is instantiated). Builds limited to 64 rules (firmware)
// leave them out unless this is set to 1; validate() then refuses them by name.
#ifndef FUZZYARM_FUZZY_ALL_NORMS
#if FUZZYARM_FUZZY_MAX_RULES > 64
#define FUZZYARM_FUZZY_ALL_NORMS 1
#else
#define FUZZYARM_FUZZY_ALL_NORMS 0
#endif
#endif

namespace fuzzyarm::fuzzy {

constexpr int kMaxInputs = FUZZYARM_FUZZY_MAX_INPUTS;
constexpr int kMaxOutputs = FUZZYARM_FUZZY_MAX_OUTPUTS;
constexpr int kMaxTerms = FUZZYARM_FUZZY_MAX_TERMS;
// Largest |range bound| or |term parameter|: products of two such values times the
// resolution (centroid sums, linear consequents) stay far below the double overflow, so a
// finite configuration never evaluates to NaN or inf.
constexpr double kMaxMagnitude = 1e100;
constexpr int kMaxInputTerms = FUZZYARM_FUZZY_MAX_INPUT_TERMS;
constexpr int kMaxRules = FUZZYARM_FUZZY_MAX_RULES;
constexpr int kMaxBreakpoints = FUZZYARM_FUZZY_MAX_BREAKPOINTS;
constexpr int kMaxResolution = FUZZYARM_FUZZY_MAX_RESOLUTION;
constexpr bool kAllNorms = FUZZYARM_FUZZY_ALL_NORMS != 0;
static_assert(kMaxTerms <= 127, "term indices are stored as int8");

enum class FisType : std::uint8_t { mamdani, sugeno };
// The t-norms and s-norms of MATLAB, Octave's fuzzy-logic-toolkit and fuzzylite (names below).
// Rule AND: t(a, b): min, algebraic product ab, bounded (Lukasiewicz) max(0, a + b - 1), drastic
// (b if a = 1, a if b = 1, else 0), Einstein ab / (2 - (a + b - ab)), Hamacher ab / (a + b - ab)
// (0 at a = b = 0), nilpotent minimum (min(a, b) if a + b > 1, else 0).
enum class AndOp : std::uint8_t {
  min,
  prod,
  bounded_prod,
  drastic_prod,
  einstein_prod,
  hamacher_prod,
  nilpotent_min
};
// Rule OR: s(a, b): max, algebraic sum a + b - ab (probor), bounded min(1, a + b), drastic (b if
// a = 0, a if b = 0, else 1), Einstein (a + b) / (1 + ab), Hamacher (a + b - 2ab) / (1 - ab) (1 at
// ab = 1), nilpotent maximum (max(a, b) if a + b < 1, else 1).
enum class OrOp : std::uint8_t {
  max,
  probor,
  bounded_sum,
  drastic_sum,
  einstein_sum,
  hamacher_sum,
  nilpotent_max
};
// Implication t(w, mu): the t-norms above, and Kleene-Dienes max(1 - w, mu) (only with min
// aggregation: the paper's "min-max"). Values are stored in generated headers: append only.
enum class Implication : std::uint8_t {
  min,
  prod,
  bounded_prod,
  drastic_prod,
  kleene_dienes,
  einstein_prod,
  hamacher_prod,
  nilpotent_min
};
// Aggregation s(a, b) over rules: the s-norms above, plain sum (not clipped), and min (only with
// Kleene-Dienes). max with min implication is eq. 15 (max-min); sum with min is eq. 16 (sum-min).
// Append only (generated headers store the values).
enum class Aggregation : std::uint8_t {
  max,
  sum,
  bounded_sum,
  probor,
  drastic_sum,
  min,
  einstein_sum,
  hamacher_sum,
  nilpotent_max
};
// Inputs outside their range: clamp to it (the built-in controllers' rule bases; fixed point
// always clamps, its saturating arithmetic would anyway), or evaluate every membership function
// at the given value (MATLAB's evalfis and fuzzylite; the default of systems read from a .fis).
// Either way EvalReport::inputs_out_of_range counts them.
enum class InputPolicy : std::uint8_t { clamp, evaluate };
// cog: eq. 17, centroid of the sum of the rule outputs ("center of sums", ignores aggregation);
// coa: eq. 18, centroid of the aggregated set (MATLAB's and fuzzylite's "centroid").
enum class Defuzz : std::uint8_t { cog, coa, bisector, mom, som, lom, wtaver, wtsum };
// How centroids/areas are integrated over the output universe [lo, hi] with N = resolution:
//  matlab:   x_i = lo + i (hi - lo)/(N - 1), i = 0..N-1, plain sums (MATLAB evalfis, N = 101).
//  midpoint: x_i = lo + (i + 1/2)(hi - lo)/N, i = 0..N-1 (fuzzylite, its resolution N = 100).
//  exact:    analytic for piecewise-linear sets; dense Gauss-Legendre for curved ones. A COG (or
//            the COA of a sum) with min or product implication is a sum of trapezoids and is
//            computed in closed form, rule by rule: the fastest mode for the built-in systems.
enum class Integration : std::uint8_t { matlab, midpoint, exact };
// The paper's seven aggregation methods (see README table).
enum class Preset : std::uint8_t {
  max_min,
  sum_min,
  max_bounded_product,
  max_drastic_product,
  max_bounded_sum,
  max_algebraic_sum,
  min_max
};

inline const char* name_of(AndOp v) noexcept {
  constexpr const char* n[] = {"min",           "prod",          "bounded_prod", "drastic_prod",
                               "einstein_prod", "hamacher_prod", "nilpotent_min"};
  return n[static_cast<int>(v)];
}
inline const char* name_of(OrOp v) noexcept {
  constexpr const char* n[] = {"max",          "probor",       "bounded_sum",  "drastic_sum",
                               "einstein_sum", "hamacher_sum", "nilpotent_max"};
  return n[static_cast<int>(v)];
}
inline const char* name_of(Implication v) noexcept {
  constexpr const char* n[] = {"min",           "prod",          "bounded_prod",  "drastic_prod",
                               "kleene_dienes", "einstein_prod", "hamacher_prod", "nilpotent_min"};
  return n[static_cast<int>(v)];
}
inline const char* name_of(Aggregation v) noexcept {
  constexpr const char* n[] = {"max", "sum",          "bounded_sum",  "probor",       "drastic_sum",
                               "min", "einstein_sum", "hamacher_sum", "nilpotent_max"};
  return n[static_cast<int>(v)];
}
inline const char* name_of(InputPolicy v) noexcept {
  return v == InputPolicy::clamp ? "clamp" : "evaluate";
}
inline const char* name_of(Defuzz v) noexcept {
  constexpr const char* n[] = {"cog", "coa", "bisector", "mom", "som", "lom", "wtaver", "wtsum"};
  return n[static_cast<int>(v)];
}
inline const char* name_of(Integration v) noexcept {
  constexpr const char* n[] = {"matlab", "midpoint", "exact"};
  return n[static_cast<int>(v)];
}
inline const char* name_of(Preset v) noexcept {
  constexpr const char* n[] = {
      "max-min",           "sum-min", "max-bounded-product", "max-drastic-product", "max-bounded-sum",
      "max-algebraic-sum", "min-max"};
  return n[static_cast<int>(v)];
}
inline const char* name_of(FisType v) noexcept {
  return v == FisType::mamdani ? "mamdani" : "sugeno";
}

namespace detail {
inline bool eq(const char* a, const char* b) noexcept {
  return std::strcmp(a, b) == 0;
}
}  // namespace detail

// Parsers accept our names and the MATLAB, Octave and fuzzylite spellings (fuzzylite's .fis names
// and its class names). One table per norm family: AND and implication share the t-norms, OR and
// aggregation the s-norms.
namespace detail {
struct NormName {
  const char* name;
  int t;  // t-norm index (AndOp / Implication numbering of the shared kinds), -1: not a t-norm
};
// Index k of a t-norm means AndOp k; Implication numbering differs (kleene_dienes sits at 4).
inline int tnorm_index(const char* s) noexcept {
  static constexpr NormName names[] = {{"min", 0},
                                       {"minimum", 0},
                                       {"Minimum", 0},
                                       {"prod", 1},
                                       {"product", 1},
                                       {"algebraic_product", 1},
                                       {"AlgebraicProduct", 1},
                                       {"bounded_prod", 2},
                                       {"bounded_product", 2},
                                       {"bounded_difference", 2},
                                       {"lukasiewicz", 2},
                                       {"BoundedDifference", 2},
                                       {"drastic_prod", 3},
                                       {"drastic_product", 3},
                                       {"DrasticProduct", 3},
                                       {"einstein_prod", 4},
                                       {"einstein_product", 4},
                                       {"EinsteinProduct", 4},
                                       {"hamacher_prod", 5},
                                       {"hamacher_product", 5},
                                       {"HamacherProduct", 5},
                                       {"nilpotent_min", 6},
                                       {"nilpotent_minimum", 6},
                                       {"NilpotentMinimum", 6}};
  for (const NormName& n : names)
    if (eq(s, n.name)) return n.t;
  return -1;
}
inline int snorm_index(const char* s) noexcept {  // OrOp numbering
  static constexpr NormName names[] = {
      {"max", 0},           {"maximum", 0},           {"Maximum", 0},
      {"probor", 1},        {"algebraic_sum", 1},     {"AlgebraicSum", 1},
      {"bounded_sum", 2},   {"lukasiewicz_sum", 2},   {"BoundedSum", 2},
      {"drastic_sum", 3},   {"DrasticSum", 3},        {"einstein_sum", 4},
      {"EinsteinSum", 4},   {"hamacher_sum", 5},      {"HamacherSum", 5},
      {"nilpotent_max", 6}, {"nilpotent_maximum", 6}, {"NilpotentMaximum", 6}};
  for (const NormName& n : names)
    if (eq(s, n.name)) return n.t;
  return -1;
}
}  // namespace detail

inline bool parse_name(const char* s, AndOp* v) noexcept {
  const int k = detail::tnorm_index(s);
  if (k < 0) return false;
  *v = static_cast<AndOp>(k);
  return true;
}
inline bool parse_name(const char* s, OrOp* v) noexcept {
  const int k = detail::snorm_index(s);
  if (k < 0) return false;
  *v = static_cast<OrOp>(k);
  return true;
}
inline bool parse_name(const char* s, Implication* v) noexcept {
  constexpr Implication from_t[] = {Implication::min,           Implication::prod,
                                    Implication::bounded_prod,  Implication::drastic_prod,
                                    Implication::einstein_prod, Implication::hamacher_prod,
                                    Implication::nilpotent_min};
  if (detail::eq(s, "kleene_dienes")) {
    *v = Implication::kleene_dienes;
    return true;
  }
  const int k = detail::tnorm_index(s);
  if (k < 0) return false;
  *v = from_t[k];
  return true;
}
inline bool parse_name(const char* s, Aggregation* v) noexcept {
  constexpr Aggregation from_s[] = {Aggregation::max,          Aggregation::probor,
                                    Aggregation::bounded_sum,  Aggregation::drastic_sum,
                                    Aggregation::einstein_sum, Aggregation::hamacher_sum,
                                    Aggregation::nilpotent_max};
  if (detail::eq(s, "sum") || detail::eq(s, "unbounded_sum") || detail::eq(s, "UnboundedSum")) {
    *v = Aggregation::sum;
    return true;
  }
  if (detail::eq(s, "min") || detail::eq(s, "minimum")) {
    *v = Aggregation::min;
    return true;
  }
  const int k = detail::snorm_index(s);
  if (k < 0) return false;
  *v = from_s[k];
  return true;
}
inline bool parse_name(const char* s, InputPolicy* v) noexcept {
  if (detail::eq(s, "clamp")) {
    *v = InputPolicy::clamp;
    return true;
  }
  if (detail::eq(s, "evaluate")) {
    *v = InputPolicy::evaluate;
    return true;
  }
  return false;
}
inline bool parse_name(const char* s, Defuzz* v) noexcept {
  using detail::eq;
  if (eq(s, "cog") || eq(s, "centerofsums") || eq(s, "center_of_sums")) {
    *v = Defuzz::cog;
    return true;
  }
  if (eq(s, "coa") || eq(s, "centroid")) {
    *v = Defuzz::coa;
    return true;
  }
  if (eq(s, "bisector")) {
    *v = Defuzz::bisector;
    return true;
  }
  if (eq(s, "mom")) {
    *v = Defuzz::mom;
    return true;
  }
  if (eq(s, "som")) {
    *v = Defuzz::som;
    return true;
  }
  if (eq(s, "lom")) {
    *v = Defuzz::lom;
    return true;
  }
  if (eq(s, "wtaver")) {
    *v = Defuzz::wtaver;
    return true;
  }
  if (eq(s, "wtsum")) {
    *v = Defuzz::wtsum;
    return true;
  }
  return false;
}
inline bool parse_name(const char* s, Integration* v) noexcept {
  for (int i = 0; i < 3; ++i)
    if (detail::eq(s, name_of(static_cast<Integration>(i)))) {
      *v = static_cast<Integration>(i);
      return true;
    }
  return false;
}
inline bool parse_name(const char* s, Preset* v) noexcept {
  for (int i = 0; i < 7; ++i)
    if (detail::eq(s, name_of(static_cast<Preset>(i)))) {
      *v = static_cast<Preset>(i);
      return true;
    }
  return false;
}
inline bool parse_name(const char* s, FisType* v) noexcept {
  if (detail::eq(s, "mamdani")) {
    *v = FisType::mamdani;
    return true;
  }
  if (detail::eq(s, "sugeno")) {
    *v = FisType::sugeno;
    return true;
  }
  return false;
}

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

namespace detail {
inline std::vector<std::string> split_words(const std::string& s) {
  std::vector<std::string> w;
  std::string cur;
  for (char c : s) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ',') {
      if (!cur.empty()) {
        w.push_back(cur);
        cur.clear();
      }
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) w.push_back(cur);
  return w;
}
inline bool parse_double(const std::string& s, double* v) {
  if (s.empty()) return false;
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return end && *end == '\0';
}
}  // namespace detail

inline Status SystemSpec::add_rule(const std::string& text) {
  const std::vector<std::string> w = detail::split_words(text);
  RuleSpec r;
  r.antecedent.assign(inputs.size(), 0);
  r.consequent.assign(outputs.size(), 0);
  std::size_t i = 0;
  if (w.empty() || w[0] != "if") return Error::make("rule '", text.c_str(), "': must start with 'if'");
  ++i;
  int connective = -1;  // 0 and, 1 or
  bool in_consequent = false;
  while (i < w.size()) {
    if (w[i] == "with") {
      if (!in_consequent || i + 2 != w.size() || !detail::parse_double(w[i + 1], &r.weight))
        return Error::make("rule '", text.c_str(), "': 'with' must be followed by one weight at the end");
      break;
    }
    if (i + 2 >= w.size())
      return Error::make("rule '", text.c_str(), "': incomplete clause '", w[i].c_str(), "'");
    const std::string& var = w[i];
    if (w[i + 1] != "is")
      return Error::make("rule '", text.c_str(), "': expected 'is' after '", var.c_str(), "', got '",
                         w[i + 1].c_str(), "'");
    std::size_t t = i + 2;
    bool neg = false;
    if (w[t] == "not") {
      neg = true;
      ++t;
      if (t >= w.size()) return Error::make("rule '", text.c_str(), "': missing term after 'not'");
    }
    // A hedge word before the term (Octave's four): "x is not very low".
    int hedge = 0;
    const VariableSpec* vs = nullptr;
    {
      const int vi = in_consequent ? find_output(var) : find_input(var);
      if (vi >= 0) vs = in_consequent ? &outputs[vi] : &inputs[vi];
    }
    // A word is a hedge when a word follows it and the variable has no term of that name.
    auto hedge_at = [&](std::size_t k, const char* word) {
      return k + 1 < w.size() && w[k] == word && !(vs && vs->find_term(w[k]) >= 0);
    };
    if (hedge_at(t, "very") && hedge_at(t + 1, "very")) {
      hedge = kHedgeVeryVery;
      t += 2;
    } else if (hedge_at(t, "very")) {
      hedge = kHedgeVery;
      ++t;
    } else if (hedge_at(t, "somewhat")) {
      hedge = kHedgeSomewhat;
      ++t;
    } else if (hedge_at(t, "extremely")) {
      hedge = kHedgeExtremely;
      ++t;
    }
    const std::string& term = w[t];
    auto pick = [&](const VariableSpec& v, const char* what, int* ti) -> Status {
      *ti = v.find_term(term);
      if (*ti < 0)
        return Error::make("rule '", text.c_str(), "': ", what, " '", var.c_str(), "' has no term '",
                           term.c_str(), "'");
      if (const int n = v.count_term(term); n > 1)
        return Error::make("rule '", text.c_str(), "': ", what, " '", var.c_str(), "' has ", n,
                           " terms named '", term.c_str(),
                           "', so the name does not say which: give the rule by term index (a rule row)");
      return Status::success();
    };
    if (!in_consequent) {
      const int vi = find_input(var);
      if (vi < 0) return Error::make("rule '", text.c_str(), "': unknown input '", var.c_str(), "'");
      int ti;
      if (Status st = pick(inputs[vi], "input", &ti); !st) return st;
      if (r.antecedent[vi] != 0)
        return Error::make("rule '", text.c_str(), "': input '", var.c_str(), "' appears twice");
      r.antecedent[vi] = neg ? -(ti + 1) : ti + 1;
      if (hedge) {
        r.antecedent_hedge.resize(inputs.size(), 0);
        r.antecedent_hedge[vi] = hedge;
      }
    } else {
      const int vo = find_output(var);
      if (vo < 0) return Error::make("rule '", text.c_str(), "': unknown output '", var.c_str(), "'");
      int ti;
      if (Status st = pick(outputs[vo], "output", &ti); !st) return st;
      if (r.consequent[vo] != 0)
        return Error::make("rule '", text.c_str(), "': output '", var.c_str(), "' appears twice");
      r.consequent[vo] = neg ? -(ti + 1) : ti + 1;
      if (hedge) {
        r.consequent_hedge.resize(outputs.size(), 0);
        r.consequent_hedge[vo] = hedge;
      }
    }
    i = t + 1;
    if (i >= w.size()) break;
    if (w[i] == "then") {
      if (in_consequent) return Error::make("rule '", text.c_str(), "': second 'then'");
      in_consequent = true;
      ++i;
      continue;
    }
    if (w[i] == "with") continue;
    if (w[i] == "and" || w[i] == "or") {
      if (!in_consequent) {
        const int c = w[i] == "or" ? 1 : 0;
        if (connective >= 0 && connective != c)
          return Error::make("rule '", text.c_str(), "': mixes 'and' and 'or' (use one connective per rule)");
        connective = c;
      } else if (w[i] != "and") {
        return Error::make("rule '", text.c_str(), "': consequents are joined by 'and', got 'or'");
      }
      ++i;
      continue;
    }
    return Error::make("rule '", text.c_str(), "': unexpected word '", w[i].c_str(), "'");
  }
  if (!in_consequent) return Error::make("rule '", text.c_str(), "': missing 'then'");
  r.use_or = connective == 1;
  rules.push_back(r);
  return Status::success();
}

// Checks one term of a variable (kind allowed here, parameter count and order).
inline Status validate_term(const SystemSpec& s, bool is_output, const VariableSpec& var,
                            const TermSpec& term) {
  const int n_in = static_cast<int>(s.inputs.size());
  const bool sugeno = s.type == FisType::sugeno;
  const int io = is_output ? 1 : 0;
  const char* what = is_output ? "output" : "input";
  const bool consequent_kind = term.kind == Mf::constant || term.kind == Mf::linear;
  if (io == 0 && consequent_kind)
    return Error::make("input '", var.name.c_str(), "' term '", term.name.c_str(), "' is ",
                       mf_name(term.kind), ": only Sugeno outputs take constant/linear");
  if (io == 1 && sugeno && !consequent_kind)
    return Error::make("Sugeno output '", var.name.c_str(), "' term '", term.name.c_str(), "' is ",
                       mf_name(term.kind), ": must be constant or linear");
  if (io == 1 && !sugeno && consequent_kind)
    return Error::make("Mamdani output '", var.name.c_str(), "' term '", term.name.c_str(), "' is ",
                       mf_name(term.kind), ": constant/linear need a Sugeno system");
  const int np = mf_param_count(term.kind, n_in);
  if (static_cast<int>(term.params.size()) != np)
    return Error::make(what, " '", var.name.c_str(), "' term '", term.name.c_str(), "' (", mf_name(term.kind),
                       ") has ", static_cast<int>(term.params.size()), " parameters, needs ", np);
  for (int k = 0; k < np; ++k)
    if (!std::isfinite(term.params[k]) || std::fabs(term.params[k]) > kMaxMagnitude)
      return Error::make(what, " '", var.name.c_str(), "' term '", term.name.c_str(), "' parameter ", k + 1,
                         " is ", term.params[k], ": must be finite with magnitude <= ", kMaxMagnitude);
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
    Error e = Error::make(what, " '", var.name.c_str(), "' term '", term.name.c_str(), "' ",
                          mf_name(term.kind), " [");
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
    return Error::make("number of inputs is ", n_in, ", must be in [1, ", kMaxInputs, "]");
  if (n_out < 1 || n_out > kMaxOutputs)
    return Error::make("number of outputs is ", n_out, ", must be in [1, ", kMaxOutputs, "]");
  const int n_rules = static_cast<int>(s.rules.size());
  if (n_rules < 1 || n_rules > kMaxRules)
    return Error::make("number of rules is ", n_rules, ", must be in [1, ", kMaxRules,
                       "] (FUZZYARM_FUZZY_MAX_RULES)");
  if (s.integration != Integration::exact) {
    const int lo = s.integration == Integration::matlab ? 2 : 1;
    if (s.resolution < lo || s.resolution > kMaxResolution)
      return Error::make("resolution is ", s.resolution, ", must be in [", lo, ", ", kMaxResolution, "] for ",
                         name_of(s.integration), " integration");
  }
  const bool sugeno = s.type == FisType::sugeno;
  if (sugeno != (s.defuzz == Defuzz::wtaver || s.defuzz == Defuzz::wtsum))
    return Error::make("defuzzification '", name_of(s.defuzz), "' does not apply to a ", name_of(s.type),
                       " system");
  if (!sugeno && ((s.implication == Implication::kleene_dienes) != (s.aggregation == Aggregation::min)))
    return Error::make("implication '", name_of(s.implication), "' with aggregation '",
                       name_of(s.aggregation),
                       "': Kleene-Dienes implication goes only with min aggregation (the min-max preset)");
  if (!kAllNorms) {
    if (const char* extra = norm_needing_all_norms(s))
      return Error::make("norm '", extra,
                         "' is not in this build (FUZZYARM_FUZZY_ALL_NORMS=0, the default when "
                         "FUZZYARM_FUZZY_MAX_RULES <= 64)");
  }
  if (!sugeno && s.integration == Integration::exact && s.defuzz != Defuzz::cog &&
      s.aggregation == Aggregation::nilpotent_max)
    return Error::make(
        "aggregation 'nilpotent_max' with integration 'exact': its jumps depend on pairs of rule outputs, "
        "which the exact integrator does not locate; use matlab or midpoint");
  int total_in_terms = 0;
  for (int io = 0; io < 2; ++io) {
    const auto& vars = io == 0 ? s.inputs : s.outputs;
    const char* what = io == 0 ? "input" : "output";
    for (std::size_t v = 0; v < vars.size(); ++v) {
      const VariableSpec& var = vars[v];
      if (var.name.empty()) return Error::make(what, " ", static_cast<int>(v + 1), " has an empty name");
      for (std::size_t u = 0; u < v; ++u)
        if (vars[u].name == var.name)
          return Error::make(what, " name '", var.name.c_str(), "' is used twice");
      // A Sugeno output's range is informational (its values come from the consequents): MATLAB
      // accepts an empty one, [0 0].
      const bool may_be_empty = io == 1 && sugeno;
      if (!std::isfinite(var.min) || !std::isfinite(var.max) ||
          !(may_be_empty ? var.min <= var.max : var.min < var.max))
        return Error::make(what, " '", var.name.c_str(), "' has range [", var.min, ", ", var.max,
                           may_be_empty ? "]: need finite min <= max" : "]: need finite min < max");
      if (std::fabs(var.min) > kMaxMagnitude || std::fabs(var.max) > kMaxMagnitude)
        return Error::make(what, " '", var.name.c_str(), "' has range [", var.min, ", ", var.max,
                           "]: its arithmetic would overflow; bounds must have magnitude <= ", kMaxMagnitude);
      const int nt = static_cast<int>(var.terms.size());
      // No terms is allowed (MATLAB's NumMFs=0): no rule can use the variable.
      if (nt > kMaxTerms)
        return Error::make(what, " '", var.name.c_str(), "' has ", nt, " terms, must be in [0, ", kMaxTerms,
                           "]");
      if (io == 0) total_in_terms += nt;
      if (io == 1 && !std::isnan(var.default_value) && !std::isfinite(var.default_value))
        return Error::make("output '", var.name.c_str(), "' default value is ", var.default_value,
                           ", must be finite (or NaN for mid-range)");
      for (int t = 0; t < nt; ++t) {
        const TermSpec& term = var.terms[t];
        if (term.name.empty())
          return Error::make(what, " '", var.name.c_str(), "' term ", t + 1, " has an empty name");
        // Two terms of one name are kept by index (old MATLAB files have them); only a rule
        // written in words cannot name them (add_rule says so).
        if (Status st = validate_term(s, io == 1, var, term); !st) return st;
      }
    }
  }
  if (total_in_terms > kMaxInputTerms)
    return Error::make("inputs have ", total_in_terms, " terms in all, limit is ", kMaxInputTerms,
                       " (FUZZYARM_FUZZY_MAX_INPUT_TERMS)");
  for (int r = 0; r < n_rules; ++r) {
    const RuleSpec& rule = s.rules[r];
    if (static_cast<int>(rule.antecedent.size()) != n_in)
      return Error::make("rule ", r + 1, " has ", static_cast<int>(rule.antecedent.size()),
                         " antecedent entries, needs ", n_in);
    if (static_cast<int>(rule.consequent.size()) != n_out)
      return Error::make("rule ", r + 1, " has ", static_cast<int>(rule.consequent.size()),
                         " consequent entries, needs ", n_out);
    bool any = false;
    for (int i = 0; i < n_in; ++i) {
      const int k = rule.antecedent[i];
      const int nt = static_cast<int>(s.inputs[i].terms.size());
      if (k < -nt || k > nt)
        return Error::make("rule ", r + 1, " input '", s.inputs[i].name.c_str(), "' term index ", k,
                           " is out of range [-", nt, ", ", nt, "]");
      any = any || k != 0;
    }
    if (!any) return Error::make("rule ", r + 1, " has no antecedent (all input indices are 0)");
    any = false;
    for (int o = 0; o < n_out; ++o) {
      const int k = rule.consequent[o];
      const int nt = static_cast<int>(s.outputs[o].terms.size());
      if (k < -nt || k > nt)
        return Error::make("rule ", r + 1, " output '", s.outputs[o].name.c_str(), "' term index ", k,
                           " is out of range [-", nt, ", ", nt, "]");
      any = any || k != 0;
    }
    if (!any) return Error::make("rule ", r + 1, " has no consequent (all output indices are 0)");
    for (int io = 0; io < 2; ++io) {
      const std::vector<int>& h = io ? rule.consequent_hedge : rule.antecedent_hedge;
      const std::vector<int>& idx = io ? rule.consequent : rule.antecedent;
      const char* what = io ? "output" : "input";
      if (h.empty()) continue;
      if (h.size() != idx.size())
        return Error::make("rule ", r + 1, " has ", static_cast<int>(h.size()), " ", what, " hedges, needs ",
                           static_cast<int>(idx.size()));
      for (std::size_t i = 0; i < h.size(); ++i) {
        const std::string& name = (io ? s.outputs : s.inputs)[i].name;
        if (h[i] < 0 || h[i] > kMaxHedgeCode)
          return Error::make("rule ", r + 1, " ", what, " '", name.c_str(), "' hedge code ", h[i],
                             " is not in [0, ", kMaxHedgeCode, "] (hundredths: power = code / 10)");
        if (h[i] != 0 && idx[i] == 0)
          return Error::make("rule ", r + 1, " ", what, " '", name.c_str(), "' has a hedge but no term");
        if (io == 1 && h[i] != 0 && !sugeno && s.integration == Integration::exact)
          return Error::make("rule ", r + 1, " hedges output '", name.c_str(),
                             "': a hedged output set is not piecewise linear, which exact integration "
                             "needs; use matlab or midpoint integration");
      }
    }
    if (!std::isfinite(rule.weight) || rule.weight < 0 || rule.weight > 1)
      return Error::make("rule ", r + 1, " weight is ", rule.weight, ", must be in [0, 1]");
  }
  return Status::success();
}

}  // namespace fuzzyarm::fuzzy
