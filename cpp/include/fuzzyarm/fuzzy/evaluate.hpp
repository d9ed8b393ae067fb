// The inference engine as free functions over a SystemView (view.hpp), in the order of one
// evaluation: fuzzify the inputs (only the terms whose support holds them), rule strengths (only
// the rules the masks leave as candidates), then per output Sugeno's weighted average or
// Mamdani's implication, aggregation and defuzzification (defuzz_sampled.hpp, defuzz_exact.hpp).
// Operators are dispatched once per evaluation (norms.hpp): MATLAB's and the paper's inline, the
// Octave / fuzzylite norms behind one non-inlined call. Everything is const, noexcept,
// reentrant and allocation-free; scratch space is on the stack and bounded by the limits in
// spec.hpp (about 32 kB for double at the default limits; lower FUZZYARM_FUZZY_MAX_RULES /
// _MAX_BREAKPOINTS for small stacks).
// Include view.hpp, not this file: it defines SystemView and includes this file first.
// The engine's functions are declared `inline`, as they were when they were SystemView members:
// GCC's inliner gives declared-inline functions larger limits, and without them fuzzify and
// rule_strengths went out of line (exact COG measured 6-15% slower). For the same reason the
// operator dispatch of the rule strengths stays in evaluate_masks' body.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "fuzzyarm/fuzzy/defuzz_exact.hpp"
#include "fuzzyarm/fuzzy/defuzz_sampled.hpp"
#include "fuzzyarm/fuzzy/fixed.hpp"
#include "fuzzyarm/fuzzy/hedge.hpp"
#include "fuzzyarm/fuzzy/membership.hpp"
#include "fuzzyarm/fuzzy/norms.hpp"
#include "fuzzyarm/fuzzy/spec.hpp"
#include "fuzzyarm/fuzzy/tables.hpp"

namespace fuzzyarm::fuzzy {

// What happened during one evaluate() call.
struct EvalReport {
  int outputs_without_rule = 0;  // outputs set to their default: no rule fired (or empty aggregated set)
  int inputs_clamped = 0;        // inputs outside their universe, clamped to it (InputPolicy::clamp)
  int inputs_out_of_range = 0;   // inputs outside their universe, under either policy
  int inputs_invalid = 0;        // NaN inputs: treated as matching no term
  int rules_fired = 0;           // rules with non-zero firing strength
};

// Whether inputs outside their range are clamped (fixed point always saturates to the range).
template <class S>
inline bool clamps_inputs(const SystemView<S>& v) noexcept {
  return !Arith<S>::kFloating || v.input_policy == InputPolicy::clamp;
}

// Membership of an input term at x (x inside the term's support). The piecewise-linear terms use
// the reciprocals compiled into the table (no division); curved ones are floating point only.
template <class S>
inline S fuzzify(const TermTable<S>& t, S x) noexcept {
  const S* p = t.p;
  if (t.kind == static_cast<std::uint8_t>(Mf::trimf)) {
    if (x == p[1]) return Arith<S>::one();
    if (x < p[1]) return x > p[0] ? (x - p[0]) * t.inv[0] : Arith<S>::zero();
    return x < p[2] ? (p[2] - x) * t.inv[1] : Arith<S>::zero();
  }
  if (t.kind == static_cast<std::uint8_t>(Mf::trapmf)) {
    const S rise = x >= p[1] ? Arith<S>::one() : (x > p[0] ? (x - p[0]) * t.inv[0] : Arith<S>::zero());
    const S fall = x <= p[2] ? Arith<S>::one() : (x < p[3] ? (p[3] - x) * t.inv[1] : Arith<S>::zero());
    return smin(rise, fall);
  }
  if (t.kind == static_cast<std::uint8_t>(Mf::linsmf)) {  // a = b: inv 0, a crisp step at a
    return x < p[0] ? Arith<S>::zero() : (x >= p[1] ? Arith<S>::one() : (x - p[0]) * t.inv[0]);
  }
  if (t.kind == static_cast<std::uint8_t>(Mf::linzmf)) {
    return x < p[0] ? Arith<S>::one() : (x >= p[1] ? Arith<S>::zero() : (p[1] - x) * t.inv[0]);
  }
  if constexpr (Arith<S>::kFloating) {
    return mf_eval(static_cast<Mf>(t.kind), p, x);
  } else {
    return Arith<S>::zero();  // compile() rejects curved input terms for fixed point
  }
}

namespace detail {

// Rule strengths of the candidate rules (bit r of cand: rule r may fire) under AND norm A and
// OR norm O; writes the rules that fire and their strengths, returns how many fired. kHedged:
// the system has antecedent hedges (a separate instantiation, so that systems without them run
// the loop they ran before).
template <class A, class O, class S, bool kHedged = false>
inline int rule_strengths(const SystemView<S>& v, const std::uint64_t* cand, int W, const S* mu,
                          std::int16_t* fired, S* fw) noexcept {
  int nf = 0;
  for (int k = 0; k < W; ++k) {
    std::uint64_t bits = cand[k];
    while (bits) {
      const int r = k * 64 + __builtin_ctzll(bits);
      bits &= bits - 1;
      const std::int8_t* ant = v.rule_ant + static_cast<std::ptrdiff_t>(r) * v.n_in;
      const bool use_or = v.rule_or[r] != 0;
      S w = use_or ? Arith<S>::zero() : Arith<S>::one();
      for (int i = 0; i < v.n_in; ++i) {
        const int a = ant[i];
        if (a == 0) continue;
        S m = mu[v.inputs[i].first_term + (a > 0 ? a : -a) - 1];
        if constexpr (kHedged) {
          const int h = v.rule_ant_hedge[static_cast<std::ptrdiff_t>(r) * v.n_in + i];
          if (h) m = hedge_pow(m, h);
        }
        if (a < 0) m = Arith<S>::one() - m;
        w = use_or ? O::op(w, m) : A::op(w, m);
      }
      w = w * v.rule_weight[r];
      if (w > Arith<S>::zero()) {
        fired[nf] = static_cast<std::int16_t>(r);
        fw[nf] = w;
        ++nf;
      }
    }
  }
  return nf;
}

// Any AND x OR pair (the Octave / fuzzylite norms): one switch per evaluation.
template <class S>
[[gnu::noinline]] int rule_strengths_any(const SystemView<S>& v, const std::uint64_t* cand, int W,
                                         const S* mu, std::int16_t* fired, S* fw) noexcept {
  int nf = 0;
  if constexpr (kAllNorms) {
    with_and<S>(v.and_op, [&](auto and_f) {
      with_or<S>(v.or_op, [&](auto or_f) {
        nf = rule_strengths<decltype(and_f), decltype(or_f)>(v, cand, W, mu, fired, fw);
      });
    });
  } else {
    // validate() refuses these norms in this build: no rule fires.
    (void)v;
    (void)cand;
    (void)W;
    (void)mu;
    (void)fired;
    (void)fw;
  }
  return nf;
}

// Systems with antecedent hedges: every AND x OR pair their build offers, behind one call.
template <class S>
[[gnu::noinline]] int rule_strengths_hedged(const SystemView<S>& v, const std::uint64_t* cand, int W,
                                            const S* mu, std::int16_t* fired, S* fw) noexcept {
  int nf = 0;
  if constexpr (kAllNorms) {
    with_and<S>(v.and_op, [&](auto and_f) {
      with_or<S>(v.or_op, [&](auto or_f) {
        nf = rule_strengths<decltype(and_f), decltype(or_f), S, true>(v, cand, W, mu, fired, fw);
      });
    });
  } else {  // validate() allows only MATLAB's norms in this build
    const bool prod = v.and_op == AndOp::prod, probor = v.or_op == OrOp::probor;
    nf = prod ? (probor ? rule_strengths<TProd<S>, AProbor<S>, S, true>(v, cand, W, mu, fired, fw)
                        : rule_strengths<TProd<S>, AMax<S>, S, true>(v, cand, W, mu, fired, fw))
              : (probor ? rule_strengths<TMin<S>, AProbor<S>, S, true>(v, cand, W, mu, fired, fw)
                        : rule_strengths<TMin<S>, AMax<S>, S, true>(v, cand, W, mu, fired, fw));
  }
  return nf;
}

// Mamdani output o of a system with hedged consequents (sampled integration: validate() refuses
// exact), behind one call.
template <class S>
[[gnu::noinline]] bool hedged_output(const SystemView<S>& v, Aggregation agg, int o, const Piece<S>* pieces,
                                     int np, S* y) noexcept {
  bool ok = false;
  auto run = [&](auto imp) {
    auto with_agg = [&](auto ag) {
      ok = sampled_output<S, decltype(imp), decltype(ag), true>(v, imp, ag, o, pieces, np, y);
    };
    if (classic_aggregation(agg)) {
      with_aggregation<S>(agg, with_agg);
    } else if constexpr (kAllNorms) {
      with_any_aggregation<S>(agg, with_agg);
    }
  };
  if (classic_implication(v.implication)) {
    with_implication<S>(v.implication, run);
  } else if constexpr (kAllNorms) {
    with_any_implication<S>(v.implication, run);
  }
  return ok;
}

// Sugeno output o: weighted average (or weighted sum) of the constant / linear consequents.
template <class S>
inline bool sugeno_output(const SystemView<S>& v, int o, const std::int16_t* fired, const S* fw, int nf,
                          const S* in, S* y) noexcept {
  using W = typename Arith<S>::Wide;
  W num = W(0);
  W den = W(0);
  bool any = false;
  S x[kMaxInputs];
  for (int i = 0; i < v.n_in; ++i) {
    S xi = in[i];
    if (is_nan(xi)) xi = v.inputs[i].min;  // such rules do not fire anyway unless negated
    x[i] = clamps_inputs(v) ? smin(smax(xi, v.inputs[i].min), v.inputs[i].max) : xi;
  }
  for (int f = 0; f < nf; ++f) {
    const std::ptrdiff_t at = static_cast<std::ptrdiff_t>(fired[f]) * v.n_out + o;
    const int k = v.rule_con[at];
    if (k == 0) continue;
    const int term = v.outputs[o].first_term + (k > 0 ? k : -k) - 1;
    const S* c = v.coefs + static_cast<std::ptrdiff_t>(term) * (v.n_in + 1);
    S z = c[v.n_in];
    if (v.out_terms[term].kind == static_cast<std::uint8_t>(Mf::linear)) {
      for (int i = 0; i < v.n_in; ++i) z = z + c[i] * x[i];
    }
    // Octave's hedge and NOT on a Sugeno consequent act on the rule's weight: w^(1/p), 1 - w.
    S h = fw[f];
    if (v.rule_con_hedge && v.rule_con_hedge[at]) h = hedge_root(h, v.rule_con_hedge[at]);
    if (k < 0) h = Arith<S>::one() - h;
    num += Arith<S>::wide_mul(h, z);
    den += Arith<S>::wide(h);
    any = true;
  }
  if (!any) return false;
  if (v.defuzz == Defuzz::wtsum) {
    *y = Arith<S>::narrow_product(num);
    return true;
  }
  if (!(den > W(0))) return false;
  *y = Arith<S>::ratio(num, den);
  return true;
}

template <class S, class Imp, class Agg>
inline bool exact_if_floating(const SystemView<S>& v, Imp imp, Agg ag, int o, const Piece<S>* pc, int np,
                              S* y) noexcept {
  if constexpr (Arith<S>::kFloating) {
    return exact_output(v, imp, ag, o, pc, np, y);
  } else {
    (void)v;
    (void)imp;
    (void)ag;
    (void)o;
    (void)pc;
    (void)np;
    (void)y;
    return false;
  }
}

// Mamdani output o with the Octave / fuzzylite norms (never Kleene-Dienes: validate() pairs it
// with min).
template <class S>
[[gnu::noinline]] bool norms_output(const SystemView<S>& v, Aggregation agg, int o, const Piece<S>* pieces,
                                    int np, S* y) noexcept {
  bool ok = false;
  if constexpr (kAllNorms) {
    with_any_implication<S>(v.implication, [&](auto imp) {
      with_any_aggregation<S>(agg, [&](auto ag) {
        if (Arith<S>::kFloating && v.integration == Integration::exact) {
          ok = exact_if_floating(v, imp, ag, o, pieces, np, y);
        } else {
          ok = sampled_output(v, imp, ag, o, pieces, np, y);
        }
      });
    });
  } else {
    // Refused by validate() in this build: the default value.
    (void)v;
    (void)agg;
    (void)o;
    (void)pieces;
    (void)np;
    (void)y;
  }
  return ok;
}

// Mamdani output o: the rule outputs as pieces, then the aggregated set defuzzified.
template <class S>
inline bool mamdani_output(const SystemView<S>& v, int o, const std::int16_t* fired, const S* fw, int nf,
                           S* y) noexcept {
  const VariableTable<S>& out = v.outputs[o];
  if constexpr (Arith<S>::kFloating) {
    const bool trapezoids = v.integration == Integration::exact && out.curved == 0 &&
                            (v.implication == Implication::min || v.implication == Implication::prod);
    const bool of_sums =
        v.defuzz == Defuzz::cog || (v.defuzz == Defuzz::coa && v.aggregation == Aggregation::sum);
    if (trapezoids && of_sums) {
      const int r = center_of_sums(v, o, fired, fw, nf, y);
      if (r >= 0) return r > 0;  // r < 0: a negated consequent, take the general path
    }
  }
  Piece<S> pieces[kMaxRules];
  int np = 0;
  const bool cog = v.defuzz == Defuzz::cog;
  const Aggregation agg = cog ? Aggregation::sum : v.aggregation;  // eq. 17 sums the rule outputs
  if ((agg == Aggregation::max || agg == Aggregation::min) && !v.rule_con_hedge) {
    // Same consequent: t(w, mu) is monotone in w, so only the strongest rule matters.
    S best[2 * kMaxTerms];
    for (int t = 0; t < 2 * out.num_terms; ++t) best[t] = Arith<S>::zero();
    for (int f = 0; f < nf; ++f) {
      const int k = v.rule_con[static_cast<std::ptrdiff_t>(fired[f]) * v.n_out + o];
      if (k == 0) continue;
      const int idx = 2 * ((k > 0 ? k : -k) - 1) + (k < 0);
      best[idx] = smax(best[idx], fw[f]);
    }
    for (int t = 0; t < 2 * out.num_terms; ++t) {
      if (best[t] > Arith<S>::zero()) pieces[np++] = {out.first_term + t / 2, t % 2, best[t], 0};
    }
  } else {
    for (int f = 0; f < nf; ++f) {
      const std::ptrdiff_t at = static_cast<std::ptrdiff_t>(fired[f]) * v.n_out + o;
      const int k = v.rule_con[at];
      if (k == 0) continue;
      pieces[np++] = {out.first_term + (k > 0 ? k : -k) - 1, k < 0, fw[f],
                      v.rule_con_hedge ? v.rule_con_hedge[at] : 0};
    }
  }
  if (np == 0) return false;
  if (v.rule_con_hedge) return hedged_output(v, agg, o, pieces, np, y);
  // MATLAB's and the paper's operators inline; the other norms behind one call.
  if (!classic_implication(v.implication) || !classic_aggregation(agg)) {
    return norms_output(v, agg, o, pieces, np, y);
  }
  bool ok = false;
  with_implication<S>(v.implication, [&](auto imp) {
    with_aggregation<S>(agg, [&](auto ag) {
      if constexpr (Arith<S>::kFloating) {
        if (v.integration == Integration::exact) {
          ok = exact_output(v, imp, ag, o, pieces, np, y);
          return;
        }
      }
      ok = sampled_output(v, imp, ag, o, pieces, np, y);
    });
  });
  return ok;
}

// One evaluation with rule masks of kWords 64-bit words (0: v.mask_words, known at run time).
template <int kWords, class S>
inline EvalReport evaluate_masks(const SystemView<S>& v, const S* in, S* out) noexcept {
  EvalReport rep;
  S mu[kMaxInputTerms];
  std::uint64_t cand[(kMaxRules + 63) / 64];
  const int W = kWords > 0 ? kWords : v.mask_words;
  for (int k = 0; k < W; ++k) cand[k] = ~std::uint64_t{0};
  const bool clamp = clamps_inputs(v);
  // 1. Fuzzification: only terms whose support holds the input are evaluated.
  for (int i = 0; i < v.n_in; ++i) {
    const VariableTable<S>& var = v.inputs[i];
    S x = in[i];
    const bool nan = is_nan(x);
    if (nan) {
      ++rep.inputs_invalid;
    } else if (x < var.min || x > var.max) {
      ++rep.inputs_out_of_range;
      if (clamp) {
        x = x < var.min ? var.min : var.max;
        ++rep.inputs_clamped;
      }
    }
    // The rules input i does not exclude: its don't-care mask, plus the mask of each term > 0.
    const std::uint64_t* base = v.masks + static_cast<std::ptrdiff_t>(i + var.first_term) * W;
    std::uint64_t acc[(kMaxRules + 63) / 64];
    for (int k = 0; k < W; ++k) acc[k] = base[k];
    for (int t = 0; t < var.num_terms; ++t) {
      const TermTable<S>& term = v.in_terms[var.first_term + t];
      S m = Arith<S>::zero();
      if (!nan && !(x < term.lo) && !(x > term.hi)) m = fuzzify(term, x);
      mu[var.first_term + t] = m;
      if (m > Arith<S>::zero()) {
        const std::uint64_t* tm = base + static_cast<std::ptrdiff_t>(1 + t) * W;
        for (int k = 0; k < W; ++k) acc[k] |= tm[k];
      }
    }
    for (int k = 0; k < W; ++k) cand[k] &= acc[k];
  }
  // 2. Rule strengths, only for rules that can fire.
  std::int16_t fired[kMaxRules];
  S fw[kMaxRules];
  int nf;
  // MATLAB's operators inline, in this loop; the other norms behind one call (keeps it small).
  if (v.rule_ant_hedge) {
    nf = rule_strengths_hedged(v, cand, W, mu, fired, fw);
  } else if (v.and_op == AndOp::min && v.or_op == OrOp::max) {
    nf = rule_strengths<TMin<S>, AMax<S>>(v, cand, W, mu, fired, fw);
  } else if (v.and_op == AndOp::min && v.or_op == OrOp::probor) {
    nf = rule_strengths<TMin<S>, AProbor<S>>(v, cand, W, mu, fired, fw);
  } else if (v.and_op == AndOp::prod && v.or_op == OrOp::max) {
    nf = rule_strengths<TProd<S>, AMax<S>>(v, cand, W, mu, fired, fw);
  } else if (v.and_op == AndOp::prod && v.or_op == OrOp::probor) {
    nf = rule_strengths<TProd<S>, AProbor<S>>(v, cand, W, mu, fired, fw);
  } else {
    nf = rule_strengths_any(v, cand, W, mu, fired, fw);
  }
  rep.rules_fired = nf;
  // 3. Per output: implication, aggregation, defuzzification.
  for (int o = 0; o < v.n_out; ++o) {
    const VariableTable<S>& var = v.outputs[o];
    bool ok = false;
    S y = var.default_value;
    if (v.type == FisType::sugeno) {
      ok = sugeno_output(v, o, fired, fw, nf, in, &y);
    } else {
      ok = mamdani_output(v, o, fired, fw, nf, &y);
    }
    if (!ok) {
      y = var.default_value;
      ++rep.outputs_without_rule;
    }
    if (v.type == FisType::mamdani) {  // in range by construction; guards rounding and defaults
      if (y < var.min) y = var.min;
      if (y > var.max) y = var.max;
    }
    out[o] = y;
  }
  return rep;
}

// The one entry into the engine, and the only engine function not declared `inline`: one
// instantiation is about 0.9 MB of code and 45 s of -O3 per scalar type, so a program that
// evaluates systems in several translation units can compile it once, with an explicit
// instantiation in one file and `extern template` declarations in the others (the Python
// extension does: python/src/fuzzy_engine.hpp). C++ ignores `extern template` for inline
// functions, hence this one is not. Callers use evaluate() below.
template <class S>
EvalReport evaluate_engine(const SystemView<S>& v, const S* in, S* out) noexcept {
  // Up to 64 rules (the usual case) the rule masks are one word: a compile-time W lets the
  // compiler drop the mask loops (no memset/memcpy calls). Builds limited to 64 rules (firmware)
  // get that one instantiation only.
  if constexpr (kMaxRules <= 64) {
    return evaluate_masks<1>(v, in, out);
  } else {
    return v.mask_words == 1 ? evaluate_masks<1>(v, in, out) : evaluate_masks<0>(v, in, out);
  }
}

}  // namespace detail

// Evaluates the system at in[0..n_in) into out[0..n_out). Inputs outside their universe are
// clamped to it (InputPolicy::clamp, and always for Fixed) or used as given (InputPolicy::evaluate,
// MATLAB); NaN inputs match no term. Mamdani outputs lie in their range; Sugeno outputs are the
// weighted average / sum as is (the range is informational). Outputs whose rules do not fire take
// their default value and are counted in outputs_without_rule. Never NaN for finite tables.
template <class S>
inline EvalReport evaluate(const SystemView<S>& v, const S* in, S* out) noexcept {
  return detail::evaluate_engine(v, in, out);
}

}  // namespace fuzzyarm::fuzzy
