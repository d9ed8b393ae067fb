// The operators and settings of a fuzzy system as enums, their names (name_of), and the parsers of
// those names in our, MATLAB's, Octave's and fuzzylite's spellings (parse_name).
#pragma once

#include <cstdint>
#include <cstring>

namespace fuzzyarm::fuzzy {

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

}  // namespace fuzzyarm::fuzzy
