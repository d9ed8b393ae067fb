// SystemView<S>: the compiled fuzzy system as a data view, counts, operator choices and pointers
// to the flat, immutable tables of tables.hpp. It owns nothing, allocates nothing and can be a
// constexpr object over static arrays (a generated header, see header_writer.hpp) for heap-free
// firmware; System<S> (system.hpp) is the owning host container. Its member functions forward to
// the engine's free functions (evaluate.hpp); including this file gives the whole engine:
// norms.hpp -> tables.hpp -> defuzz_sampled.hpp, defuzz_exact.hpp -> evaluate.hpp -> view.hpp.
#pragma once

#include <cstdint>

#include "fuzzyarm/fuzzy/evaluate.hpp"
#include "fuzzyarm/fuzzy/fixed.hpp"
#include "fuzzyarm/fuzzy/membership.hpp"
#include "fuzzyarm/fuzzy/spec.hpp"
#include "fuzzyarm/fuzzy/tables.hpp"

namespace fuzzyarm::fuzzy {

// An aggregate (generated headers brace-initialise it field by field, in this order).
template <class S>
struct SystemView {
  FisType type;
  AndOp and_op;
  OrOp or_op;
  Implication implication;
  Aggregation aggregation;
  Defuzz defuzz;
  Integration integration;
  std::int32_t n_in;
  std::int32_t n_out;
  std::int32_t n_rules;
  std::int32_t resolution;
  std::int32_t mask_words;
  const VariableTable<S>* inputs;
  const VariableTable<S>* outputs;
  const TermTable<S>* in_terms;
  const TermTable<S>* out_terms;
  const S* xs;                  // sample positions (sampled modes): n_out x resolution
  const S* samples;             // out_terms x resolution membership samples (sampled modes)
  const S* coefs;               // Sugeno: out_terms x (n_in + 1): c_1..c_n, c_0
  const std::int8_t* rule_ant;  // n_rules x n_in, MATLAB convention
  const std::int8_t* rule_con;  // n_rules x n_out
  const S* rule_weight;
  const std::uint8_t* rule_or;
  // Per input i: block at (i + first_term_i) * W: don't-care mask, then one per term.
  const std::uint64_t* masks;
  // Last, with a default: headers generated before it existed stay valid (they clamp).
  InputPolicy input_policy = InputPolicy::clamp;
  // Hedge codes (spec.hpp, RuleSpec), n_rules x n_in and n_rules x n_out, or nullptr for a system
  // without them (and headers generated before hedges existed).
  const std::uint8_t* rule_ant_hedge = nullptr;
  const std::uint8_t* rule_con_hedge = nullptr;

  int num_inputs() const noexcept { return n_in; }
  int num_outputs() const noexcept { return n_out; }

  // See fuzzy::evaluate (evaluate.hpp).
  EvalReport evaluate(const S* in, S* out) const noexcept {
    return ::fuzzyarm::fuzzy::evaluate(*this, in, out);
  }

  // Whether inputs outside their range are clamped (fixed point always saturates to the range).
  bool clamps() const noexcept { return clamps_inputs(*this); }

  // Membership of an input term at x (x inside the term's support).
  static S fuzzify(const TermTable<S>& t, S x) noexcept { return ::fuzzyarm::fuzzy::fuzzify(t, x); }
};

}  // namespace fuzzyarm::fuzzy
