// The compiled tables a fuzzy system is made of: one row per variable, one per term, and the
// rule outputs the engine collects per output variable. compile() (system.hpp) fills them once;
// a generated header (header_writer.hpp) writes them as constexpr arrays. Plain aggregates, so
// both can build them; SystemView<S> (view.hpp) points at them.
#pragma once

#include <cstdint>

namespace fuzzyarm::fuzzy {

template <class S>
struct VariableTable {
  S min;
  S max;
  S default_value;
  std::int32_t first_term;
  std::int32_t num_terms;
  std::uint8_t curved;  // outputs: some term is not piecewise linear
};

template <class S>
struct TermTable {
  std::uint8_t kind;  // Mf
  S p[4];             // parameters (first mf_param_count used)
  // Piecewise-linear inputs: 1/(b-a) and 1/(c-b) (trimf) or 1/(d-c) (trapmf); 0 if vertical.
  S inv[2];
  S lo;  // support: membership is 0 outside [lo, hi]
  S hi;
  // Mamdani outputs, sampled modes: the range of sample indices where membership is non-zero.
  std::int32_t sample_first;
  std::int32_t sample_last;
};

// The data view over the tables (view.hpp); the engine's free functions take it by reference.
template <class S>
struct SystemView;

namespace detail {

// One rule output for one output variable: consequent term (global index), complement flag,
// strength, hedge code (0: none; spec.hpp, RuleSpec).
template <class S>
struct Piece {
  std::int32_t term;
  std::int32_t neg;
  S w;
  // No default member initializer: it would make the engine zero every element of its
  // kMaxRules-long scratch array on each evaluation (measured: +70% per 49-rule evaluation).
  std::int32_t hedge;
};

}  // namespace detail
}  // namespace fuzzyarm::fuzzy
