// The fuzzy operators, each written once: t-norms (rule AND, implication), s-norms (rule OR,
// aggregation), as stateless functors with a static op(), plus the switches that turn an
// operator enum (spec.hpp) into one of them. The engine calls a switch once per evaluation and
// gets one instantiation per operator pair, so no sample pays a virtual call or a branch on the
// operator (fuzzylite's split into norms, without its virtual call per sample).
// Paper: min implication with max aggregation is eq. 15 (max-min), with sum eq. 16 (sum-min).
#pragma once

#include "fuzzyarm/fuzzy/fixed.hpp"
#include "fuzzyarm/fuzzy/spec.hpp"

namespace fuzzyarm::fuzzy::detail {

template <class S>
constexpr bool is_nan(S x) noexcept {
  if constexpr (Arith<S>::kFloating) {
    return x != x;
  } else {
    (void)x;
    return false;
  }
}

// ---- t-norms t(w, v): rule AND and implication (w the firing strength, v the membership).

template <class S>
struct TMin {
  static S op(S w, S v) noexcept { return smin(w, v); }
};

template <class S>
struct TProd {
  static S op(S w, S v) noexcept { return w * v; }
};

template <class S>
struct TBounded {
  static S op(S w, S v) noexcept { return smax(Arith<S>::zero(), w + v - Arith<S>::one()); }
};

template <class S>
struct TDrastic {
  static S op(S w, S v) noexcept {
    if (w == Arith<S>::one()) return v;
    return v == Arith<S>::one() ? w : Arith<S>::zero();
  }
};

// An implication only (not a t-norm): max(1 - w, v).
template <class S>
struct TKleeneDienes {
  static S op(S w, S v) noexcept { return smax(Arith<S>::one() - w, v); }
};

// Einstein and Hamacher divide: floating point only (check_fixed rejects them for Fixed).
template <class S>
struct TEinstein {
  static S op(S a, S b) noexcept {
    if constexpr (Arith<S>::kFloating) {
      return a * b / (S(2) - (a + b - a * b));
    } else {
      (void)a;
      (void)b;
      return Arith<S>::zero();
    }
  }
};

template <class S>
struct THamacher {
  static S op(S a, S b) noexcept {
    if constexpr (Arith<S>::kFloating) {
      const S p = a * b;
      return p == S(0) ? S(0) : p / (a + b - p);
    } else {
      (void)a;
      (void)b;
      return Arith<S>::zero();
    }
  }
};

template <class S>
struct TNilpotent {
  static S op(S a, S b) noexcept { return a + b > Arith<S>::one() ? smin(a, b) : Arith<S>::zero(); }
};

// ---- s-norms s(a, b): rule OR and aggregation; id() is the neutral element of the fold.

template <class S>
struct AMax {
  static S id() noexcept { return Arith<S>::zero(); }
  static S op(S a, S b) noexcept { return smax(a, b); }
};

// Aggregation only (not an s-norm): the plain sum.
template <class S>
struct ASum {
  static S id() noexcept { return Arith<S>::zero(); }
  static S op(S a, S b) noexcept { return a + b; }
};

template <class S>
struct ABoundedSum {
  static S id() noexcept { return Arith<S>::zero(); }
  static S op(S a, S b) noexcept { return smin(Arith<S>::one(), a + b); }
};

template <class S>
struct AProbor {
  static S id() noexcept { return Arith<S>::zero(); }
  static S op(S a, S b) noexcept { return a + b - a * b; }
};

template <class S>
struct ADrasticSum {
  static S id() noexcept { return Arith<S>::zero(); }
  static S op(S a, S b) noexcept {
    if (a == Arith<S>::zero()) return b;
    return b == Arith<S>::zero() ? a : Arith<S>::one();
  }
};

// Aggregation only, paired with Kleene-Dienes (validate() enforces the pair).
template <class S>
struct AMin {
  static S id() noexcept { return Arith<S>::one(); }
  static S op(S a, S b) noexcept { return smin(a, b); }
};

template <class S>
struct AEinstein {
  static S id() noexcept { return Arith<S>::zero(); }
  static S op(S a, S b) noexcept {
    if constexpr (Arith<S>::kFloating) {
      return (a + b) / (S(1) + a * b);
    } else {
      (void)a;
      (void)b;
      return Arith<S>::zero();
    }
  }
};

template <class S>
struct AHamacher {
  static S id() noexcept { return Arith<S>::zero(); }
  static S op(S a, S b) noexcept {
    if constexpr (Arith<S>::kFloating) {
      const S p = a * b;
      return p == S(1) ? S(1) : (a + b - S(2) * p) / (S(1) - p);
    } else {
      (void)a;
      (void)b;
      return Arith<S>::zero();
    }
  }
};

template <class S>
struct ANilpotent {
  static S id() noexcept { return Arith<S>::zero(); }
  static S op(S a, S b) noexcept { return a + b < Arith<S>::one() ? smax(a, b) : Arith<S>::one(); }
};

// ---- From operator enums to functors: f(functor) is called once with the chosen one.

// Rule AND / OR use the same norm types as implication / aggregation.
template <class S, class F>
void with_and(AndOp op, F&& f) noexcept {
  switch (op) {
    case AndOp::min:
      f(TMin<S>{});
      break;
    case AndOp::prod:
      f(TProd<S>{});
      break;
    case AndOp::bounded_prod:
      f(TBounded<S>{});
      break;
    case AndOp::drastic_prod:
      f(TDrastic<S>{});
      break;
    case AndOp::einstein_prod:
      f(TEinstein<S>{});
      break;
    case AndOp::hamacher_prod:
      f(THamacher<S>{});
      break;
    case AndOp::nilpotent_min:
      f(TNilpotent<S>{});
      break;
  }
}

template <class S, class F>
void with_or(OrOp op, F&& f) noexcept {
  switch (op) {
    case OrOp::max:
      f(AMax<S>{});
      break;
    case OrOp::probor:
      f(AProbor<S>{});
      break;
    case OrOp::bounded_sum:
      f(ABoundedSum<S>{});
      break;
    case OrOp::drastic_sum:
      f(ADrasticSum<S>{});
      break;
    case OrOp::einstein_sum:
      f(AEinstein<S>{});
      break;
    case OrOp::hamacher_sum:
      f(AHamacher<S>{});
      break;
    case OrOp::nilpotent_max:
      f(ANilpotent<S>{});
      break;
  }
}

// MATLAB's and the paper's implications; with_any_implication adds the Octave / fuzzylite ones.
template <class S, class F>
void with_implication(Implication im, F&& f) noexcept {
  switch (im) {
    case Implication::min:
      f(TMin<S>{});
      break;
    case Implication::prod:
      f(TProd<S>{});
      break;
    case Implication::bounded_prod:
      f(TBounded<S>{});
      break;
    case Implication::drastic_prod:
      f(TDrastic<S>{});
      break;
    case Implication::kleene_dienes:
      f(TKleeneDienes<S>{});
      break;
    default:
      break;  // the Octave / fuzzylite norms: with_any_implication
  }
}

template <class S, class F>
void with_any_implication(Implication im, F&& f) noexcept {
  switch (im) {
    case Implication::einstein_prod:
      f(TEinstein<S>{});
      break;
    case Implication::hamacher_prod:
      f(THamacher<S>{});
      break;
    case Implication::nilpotent_min:
      f(TNilpotent<S>{});
      break;
    case Implication::kleene_dienes:
      break;  // only with min aggregation: with_implication
    default:
      with_implication<S>(im, f);
      break;
  }
}

// MATLAB's and the paper's aggregations; with_any_aggregation adds the Octave / fuzzylite ones.
template <class S, class F>
void with_aggregation(Aggregation ag, F&& f) noexcept {
  switch (ag) {
    case Aggregation::max:
      f(AMax<S>{});
      break;
    case Aggregation::sum:
      f(ASum<S>{});
      break;
    case Aggregation::bounded_sum:
      f(ABoundedSum<S>{});
      break;
    case Aggregation::probor:
      f(AProbor<S>{});
      break;
    case Aggregation::drastic_sum:
      f(ADrasticSum<S>{});
      break;
    case Aggregation::min:
      f(AMin<S>{});
      break;
    default:
      break;  // the Octave / fuzzylite norms: with_any_aggregation
  }
}

template <class S, class F>
void with_any_aggregation(Aggregation ag, F&& f) noexcept {
  switch (ag) {
    case Aggregation::einstein_sum:
      f(AEinstein<S>{});
      break;
    case Aggregation::hamacher_sum:
      f(AHamacher<S>{});
      break;
    case Aggregation::nilpotent_max:
      f(ANilpotent<S>{});
      break;
    case Aggregation::min:
      break;  // only with Kleene-Dienes: with_aggregation
    default:
      with_aggregation<S>(ag, f);
      break;
  }
}

// Whether the operator is one of MATLAB's and the paper's (the inline fast path), or one of the
// Octave / fuzzylite norms (behind one non-inlined call, compiled only with FUZZYARM_FUZZY_ALL_NORMS).
constexpr bool classic_implication(Implication im) noexcept {
  return static_cast<int>(im) <= static_cast<int>(Implication::kleene_dienes);
}
constexpr bool classic_aggregation(Aggregation ag) noexcept {
  return static_cast<int>(ag) <= static_cast<int>(Aggregation::min);
}

}  // namespace fuzzyarm::fuzzy::detail
