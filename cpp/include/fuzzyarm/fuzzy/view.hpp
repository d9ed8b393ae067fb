// The compiled fuzzy system as flat, immutable tables and the inference engine over them.
//
// SystemView<S> is an aggregate of counts and pointers to arrays: it owns nothing, allocates
// nothing and can be a constexpr object over static arrays (a generated header, see
// header_writer.hpp) for heap-free firmware; System<S> (system.hpp) is the owning host container.
// evaluate() is const, noexcept, reentrant and allocation-free; its scratch space is on the stack
// and bounded by the limits in spec.hpp (about 32 kB for double at the default limits;
// lower FUZZYARM_FUZZY_MAX_RULES / _MAX_BREAKPOINTS for small stacks).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "fuzzyarm/fuzzy/fixed.hpp"
#include "fuzzyarm/fuzzy/membership.hpp"
#include "fuzzyarm/fuzzy/spec.hpp"

namespace fuzzyarm::fuzzy {

// What happened during one evaluate() call.
struct EvalReport {
  int outputs_without_rule = 0;  // outputs set to their default: no rule fired (or empty aggregated set)
  int inputs_clamped = 0;        // inputs outside their universe, clamped to it (InputPolicy::clamp)
  int inputs_out_of_range = 0;   // inputs outside their universe, under either policy
  int inputs_invalid = 0;        // NaN inputs: treated as matching no term
  int rules_fired = 0;           // rules with non-zero firing strength
};

template <class S>
struct VariableTable {
  S min, max, default_value;
  std::int32_t first_term, num_terms;
  std::uint8_t curved;  // outputs: some term is not piecewise linear
};

template <class S>
struct TermTable {
  std::uint8_t kind;   // Mf
  S p[4];              // parameters (first mf_param_count used)
  S inv[2];            // piecewise-linear inputs: 1/(b-a) and 1/(c-b) (trimf) or 1/(d-c) (trapmf); 0 if vertical
  S lo, hi;            // support: membership is 0 outside [lo, hi]
  std::int32_t sample_first, sample_last;  // Mamdani outputs, sampled modes: non-zero sample index range
};

namespace detail {
template <class S> constexpr bool is_nan(S x) noexcept {
  if constexpr (Arith<S>::kFloating) return x != x; else { (void)x; return false; }
}
template <class S> struct TMin { static S op(S w, S v) noexcept { return smin(w, v); } };
template <class S> struct TProd { static S op(S w, S v) noexcept { return w * v; } };
template <class S> struct TBounded { static S op(S w, S v) noexcept { return smax(Arith<S>::zero(), w + v - Arith<S>::one()); } };
template <class S> struct TDrastic {
  static S op(S w, S v) noexcept { return w == Arith<S>::one() ? v : (v == Arith<S>::one() ? w : Arith<S>::zero()); }
};
template <class S> struct TKleeneDienes { static S op(S w, S v) noexcept { return smax(Arith<S>::one() - w, v); } };
// Einstein and Hamacher divide: floating point only (check_fixed rejects them for Fixed).
template <class S> struct TEinstein {
  static S op(S a, S b) noexcept {
    if constexpr (Arith<S>::kFloating) return a * b / (S(2) - (a + b - a * b)); else { (void)a; (void)b; return Arith<S>::zero(); }
  }
};
template <class S> struct THamacher {
  static S op(S a, S b) noexcept {
    if constexpr (Arith<S>::kFloating) { const S p = a * b; return p == S(0) ? S(0) : p / (a + b - p); }
    else { (void)a; (void)b; return Arith<S>::zero(); }
  }
};
template <class S> struct TNilpotent {
  static S op(S a, S b) noexcept { return a + b > Arith<S>::one() ? smin(a, b) : Arith<S>::zero(); }
};

template <class S> struct AMax { static S id() noexcept { return Arith<S>::zero(); } static S op(S a, S b) noexcept { return smax(a, b); } };
template <class S> struct ASum { static S id() noexcept { return Arith<S>::zero(); } static S op(S a, S b) noexcept { return a + b; } };
template <class S> struct ABoundedSum { static S id() noexcept { return Arith<S>::zero(); } static S op(S a, S b) noexcept { return smin(Arith<S>::one(), a + b); } };
template <class S> struct AProbor { static S id() noexcept { return Arith<S>::zero(); } static S op(S a, S b) noexcept { return a + b - a * b; } };
template <class S> struct ADrasticSum {
  static S id() noexcept { return Arith<S>::zero(); }
  static S op(S a, S b) noexcept { return a == Arith<S>::zero() ? b : (b == Arith<S>::zero() ? a : Arith<S>::one()); }
};
template <class S> struct AMin { static S id() noexcept { return Arith<S>::one(); } static S op(S a, S b) noexcept { return smin(a, b); } };
template <class S> struct AEinstein {
  static S id() noexcept { return Arith<S>::zero(); }
  static S op(S a, S b) noexcept {
    if constexpr (Arith<S>::kFloating) return (a + b) / (S(1) + a * b); else { (void)a; (void)b; return Arith<S>::zero(); }
  }
};
template <class S> struct AHamacher {
  static S id() noexcept { return Arith<S>::zero(); }
  static S op(S a, S b) noexcept {
    if constexpr (Arith<S>::kFloating) { const S p = a * b; return p == S(1) ? S(1) : (a + b - S(2) * p) / (S(1) - p); }
    else { (void)a; (void)b; return Arith<S>::zero(); }
  }
};
template <class S> struct ANilpotent {
  static S id() noexcept { return Arith<S>::zero(); }
  static S op(S a, S b) noexcept { return a + b < Arith<S>::one() ? smax(a, b) : Arith<S>::one(); }
};

// Rule AND / OR use the same norm types (one switch per evaluation picks the instantiation).
template <class S, class F>
void with_and(AndOp op, F&& f) noexcept {
  switch (op) {
    case AndOp::min: f(TMin<S>{}); break;
    case AndOp::prod: f(TProd<S>{}); break;
    case AndOp::bounded_prod: f(TBounded<S>{}); break;
    case AndOp::drastic_prod: f(TDrastic<S>{}); break;
    case AndOp::einstein_prod: f(TEinstein<S>{}); break;
    case AndOp::hamacher_prod: f(THamacher<S>{}); break;
    case AndOp::nilpotent_min: f(TNilpotent<S>{}); break;
  }
}
template <class S, class F>
void with_or(OrOp op, F&& f) noexcept {
  switch (op) {
    case OrOp::max: f(AMax<S>{}); break;
    case OrOp::probor: f(AProbor<S>{}); break;
    case OrOp::bounded_sum: f(ABoundedSum<S>{}); break;
    case OrOp::drastic_sum: f(ADrasticSum<S>{}); break;
    case OrOp::einstein_sum: f(AEinstein<S>{}); break;
    case OrOp::hamacher_sum: f(AHamacher<S>{}); break;
    case OrOp::nilpotent_max: f(ANilpotent<S>{}); break;
  }
}

template <class S, class F>
void with_implication(Implication im, F&& f) noexcept {
  switch (im) {
    case Implication::min: f(TMin<S>{}); break;
    case Implication::prod: f(TProd<S>{}); break;
    case Implication::bounded_prod: f(TBounded<S>{}); break;
    case Implication::drastic_prod: f(TDrastic<S>{}); break;
    case Implication::kleene_dienes: f(TKleeneDienes<S>{}); break;
    default: break;  // the Octave / fuzzylite norms: with_any_implication
  }
}
template <class S, class F>
void with_any_implication(Implication im, F&& f) noexcept {
  switch (im) {
    case Implication::einstein_prod: f(TEinstein<S>{}); break;
    case Implication::hamacher_prod: f(THamacher<S>{}); break;
    case Implication::nilpotent_min: f(TNilpotent<S>{}); break;
    case Implication::kleene_dienes: break;  // only with min aggregation: with_implication
    default: with_implication<S>(im, f); break;
  }
}
template <class S, class F>
void with_aggregation(Aggregation ag, F&& f) noexcept {
  switch (ag) {
    case Aggregation::max: f(AMax<S>{}); break;
    case Aggregation::sum: f(ASum<S>{}); break;
    case Aggregation::bounded_sum: f(ABoundedSum<S>{}); break;
    case Aggregation::probor: f(AProbor<S>{}); break;
    case Aggregation::drastic_sum: f(ADrasticSum<S>{}); break;
    case Aggregation::min: f(AMin<S>{}); break;
    default: break;  // the Octave / fuzzylite norms: with_any_aggregation
  }
}
template <class S, class F>
void with_any_aggregation(Aggregation ag, F&& f) noexcept {
  switch (ag) {
    case Aggregation::einstein_sum: f(AEinstein<S>{}); break;
    case Aggregation::hamacher_sum: f(AHamacher<S>{}); break;
    case Aggregation::nilpotent_max: f(ANilpotent<S>{}); break;
    case Aggregation::min: break;  // only with Kleene-Dienes: with_aggregation
    default: with_aggregation<S>(ag, f); break;
  }
}

// One rule output for one output variable: consequent term (global index), complement flag, strength.
template <class S>
struct Piece {
  std::int32_t term;
  std::int32_t neg;
  S w;
};

// ---- exact-mode consumers of the aggregated set, fed as linear segments or curved intervals.
template <class S>
struct GaussLegendre5 {
  static void nodes(S* x, S* w) noexcept {
    const double a = std::sqrt(5.0 - 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
    const double b = std::sqrt(5.0 + 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
    const double wa = (322.0 + 13.0 * std::sqrt(70.0)) / 900.0, wb = (322.0 - 13.0 * std::sqrt(70.0)) / 900.0;
    x[0] = S(-b); x[1] = S(-a); x[2] = S(0); x[3] = S(a); x[4] = S(b);
    w[0] = S(wb); w[1] = S(wa); w[2] = S(128.0 / 225.0); w[3] = S(wa); w[4] = S(wb);
  }
};
constexpr int kCurvedPanels = 64;  // per elementary interval, for curved sets ("dense quadrature")

template <class S>
struct CentroidSink {
  S area = 0, moment = 0;
  void linear(S x0, S x1, S f0, S f1) noexcept {
    const S h = x1 - x0;
    area += h * (f0 + f1) / S(2);
    moment += h / S(6) * (f0 * (S(2) * x0 + x1) + f1 * (x0 + S(2) * x1));
  }
  template <class F>
  void curved(S a, S b, const F& f) noexcept {
    S gx[5], gw[5];
    GaussLegendre5<S>::nodes(gx, gw);
    const S h = (b - a) / S(kCurvedPanels);
    for (int p = 0; p < kCurvedPanels; ++p) {
      const S c = a + (S(p) + S(0.5)) * h;
      for (int k = 0; k < 5; ++k) {
        const S x = c + gx[k] * h / S(2);
        const S v = f(x) * gw[k] * h / S(2);
        area += v;
        moment += v * x;
      }
    }
  }
};

// Curved intervals seen as dense chords (bisector, maxima): kCurvedPanels * 4 chords.
template <class S, class Sink, class F>
void curved_as_chords(S a, S b, const F& f, Sink& sink) noexcept {
  const int n = kCurvedPanels * 4;
  const S h = (b - a) / S(n);
  S x0 = a, f0 = f(a + h * S(1e-9));
  for (int k = 1; k <= n; ++k) {
    const S x1 = k == n ? b : a + S(k) * h;
    const S f1 = f(k == n ? b - h * S(1e-9) : x1);
    sink.linear(x0, x1, f0, f1);
    x0 = x1;
    f0 = f1;
  }
}

template <class S>
struct AreaSink {
  S area = 0;
  void linear(S x0, S x1, S f0, S f1) noexcept { area += (x1 - x0) * (f0 + f1) / S(2); }
  template <class F> void curved(S a, S b, const F& f) noexcept { curved_as_chords(a, b, f, *this); }
};

template <class S>
struct BisectorSink {
  S half = 0, cum = 0, result = 0;
  bool found = false;
  void linear(S x0, S x1, S f0, S f1) noexcept {
    if (found) return;
    const S h = x1 - x0;
    const S seg = h * (f0 + f1) / S(2);
    if (cum + seg < half) { cum += seg; return; }
    const S need = half - cum;
    const S slope = (f1 - f0) / h;
    S u;
    const S disc = f0 * f0 + S(2) * slope * need;
    const S root = std::sqrt(disc > S(0) ? disc : S(0));
    u = (f0 + root) > S(0) ? S(2) * need / (f0 + root) : h;
    if (u > h) u = h;
    if (u < S(0)) u = S(0);
    result = x0 + u;
    found = true;
  }
  template <class F> void curved(S a, S b, const F& f) noexcept { curved_as_chords(a, b, f, *this); }
};

// Maximum of the aggregated set: its height, smallest/largest maximiser, mean of maximisers
// (measure-weighted over plateaus; over isolated points if there is no plateau).
template <class S>
struct MaximaSink {
  S best = S(-1), som = 0, lom = 0, plateau = 0, plateau_moment = 0, pts_sum = 0, last_pt = 0;
  int pts = 0;
  void point(S x) noexcept {
    if (pts > 0 && x == last_pt) return;
    pts_sum += x; ++pts; last_pt = x;
  }
  // Heights within a few ulps are equal: crossings computed in floating point may overshoot a
  // plateau by rounding.
  static S tol(S v) noexcept { return S(64) * std::numeric_limits<S>::epsilon() * (v > S(1) ? v : S(1)); }
  void linear(S x0, S x1, S f0, S f1) noexcept {
    const S m = f0 > f1 ? f0 : f1;
    if (m > best + tol(best)) {
      best = m; plateau = 0; plateau_moment = 0; pts_sum = 0; pts = 0; som = f0 >= f1 ? x0 : x1; lom = som;
    } else if (m > best) {
      best = m;
    }
    if (m < best - tol(best)) return;
    const S lo_f = f0 < f1 ? f0 : f1;
    if (lo_f >= best - tol(best)) {
      plateau += x1 - x0;
      plateau_moment += (x1 - x0) * (x0 + x1) / S(2);
      if (x0 < som) som = x0;
      if (x1 > lom) lom = x1;
    } else {
      const S x = f0 > f1 ? x0 : x1;
      point(x);
      if (x < som) som = x;
      if (x > lom) lom = x;
    }
  }
  template <class F> void curved(S a, S b, const F& f) noexcept { curved_as_chords(a, b, f, *this); }
  S mom() const noexcept { return plateau > S(0) ? plateau_moment / plateau : (pts > 0 ? pts_sum / S(pts) : (som + lom) / S(2)); }
};

// Upper (Upper = true) or lower envelope of n lines on [a, b]; line j goes from ga[j] to gb[j].
template <bool Upper, class S, class Sink>
void envelope(S a, S b, const S* ga, const S* gb, int n, Sink& sink) noexcept {
  auto better = [](S u, S v) { return Upper ? u > v : u < v; };
  int cur = 0;
  for (int j = 1; j < n; ++j) {
    const S dj = gb[j] - ga[j], dc = gb[cur] - ga[cur];
    if (better(ga[j], ga[cur]) || (ga[j] == ga[cur] && better(dj, dc))) cur = j;
  }
  S t0 = 0;
  for (int guard = 0; guard <= n; ++guard) {
    const S dc = gb[cur] - ga[cur];
    S tn = 1;
    int nxt = -1;
    for (int j = 0; j < n; ++j) {
      const S dj = gb[j] - ga[j];
      if (!better(dj, dc)) continue;
      S tc = (ga[cur] - ga[j]) / (dj - dc);
      if (tc < t0) tc = t0;
      if (tc < tn || (tc == tn && nxt >= 0 && better(dj, gb[nxt] - ga[nxt]))) { tn = tc; nxt = j; }
    }
    const bool last = nxt < 0 || tn >= S(1);
    const S t1 = last ? S(1) : tn;
    const S x0 = t0 == S(0) ? a : a + t0 * (b - a);
    const S x1 = t1 == S(1) ? b : a + t1 * (b - a);
    if (x1 > x0) sink.linear(x0, x1, ga[cur] + t0 * dc, ga[cur] + t1 * dc);
    if (last) return;
    t0 = tn;
    cur = nxt;
  }
}

// Values at a and b (limits from inside) of a piecewise-linear term on [a, b], an interval free of
// its vertices; m is the midpoint.
template <class S>
void pl_line(const TermTable<S>& t, S a, S b, S m, S* ya, S* yb) noexcept {
  const S* p = t.p;
  *ya = S(0);
  *yb = S(0);
  if (t.kind == static_cast<std::uint8_t>(Mf::trimf)) {
    if (m > p[0] && m < p[1]) { *ya = (a - p[0]) / (p[1] - p[0]); *yb = (b - p[0]) / (p[1] - p[0]); }
    else if (m > p[1] && m < p[2]) { *ya = (p[2] - a) / (p[2] - p[1]); *yb = (p[2] - b) / (p[2] - p[1]); }
  } else {
    if (m > p[0] && m < p[1]) { *ya = (a - p[0]) / (p[1] - p[0]); *yb = (b - p[0]) / (p[1] - p[0]); }
    else if (m >= p[1] && m <= p[2]) { *ya = S(1); *yb = S(1); }
    else if (m > p[2] && m < p[3]) { *ya = (p[3] - a) / (p[3] - p[2]); *yb = (p[3] - b) / (p[3] - p[2]); }
  }
}

// Linear rule output t(w, v) on an interval where v is linear (va, vb, midpoint vm) and where
// no level crossing of the implication lies inside.
template <class S>
void implied_line(Implication im, S w, S va, S vb, S vm, S* ga, S* gb) noexcept {
  switch (im) {
    // Values at level crossings are recomputed from the crossing point and may overshoot the
    // level by rounding: clip them, so plateaus stay exactly flat.
    case Implication::min: if (vm < w) { *ga = smin(va, w); *gb = smin(vb, w); } else { *ga = w; *gb = w; } return;
    case Implication::prod: *ga = w * va; *gb = w * vb; return;
    case Implication::bounded_prod:
      if (vm + w - S(1) > S(0)) { *ga = smax(S(0), va + w - S(1)); *gb = smax(S(0), vb + w - S(1)); } else { *ga = S(0); *gb = S(0); }
      return;
    case Implication::drastic_prod:
      if (w == S(1)) { *ga = va; *gb = vb; } else if (vm == S(1)) { *ga = w; *gb = w; } else { *ga = S(0); *gb = S(0); }
      return;
    case Implication::kleene_dienes:
      if (vm > S(1) - w) { *ga = smax(va, S(1) - w); *gb = smax(vb, S(1) - w); } else { *ga = S(1) - w; *gb = S(1) - w; }
      return;
    case Implication::einstein_prod:  // not linear: exact_output integrates these as curved
    case Implication::hamacher_prod:
    case Implication::nilpotent_min:
      *ga = S(0); *gb = S(0);
      return;
  }
}

// One rule output of a trimf/trapmf consequent under min (clip at w) or product (scale by w)
// implication is the trapezoid (x0, 0) (x1, h) (x2, h) (x3, 0); add the area and first moment of
// its part inside [lo, hi] to the centroid sink.
template <class S>
void implied_trapezoid(const TermTable<S>& t, S w, bool clip, S lo, S hi, CentroidSink<S>& sink) noexcept {
  const S* p = t.p;
  const bool tri = t.kind == static_cast<std::uint8_t>(Mf::trimf);
  const S x0 = p[0], xb = p[1], xc = tri ? p[1] : p[2], x3 = tri ? p[2] : p[3];
  const S h = smin(w, S(1));
  const S x1 = clip ? x0 + h * (xb - x0) : xb;
  const S x2 = clip ? x3 - h * (x3 - xc) : xc;
  if (x0 >= lo && x3 <= hi) {  // the usual case: the whole trapezoid, in closed form
    sink.area += h * ((x3 - x0) + (x2 - x1)) * S(0.5);
    sink.moment += h * (x3 * x3 + x2 * x3 + x2 * x2 - x0 * x0 - x0 * x1 - x1 * x1) * (S(1) / S(6));
    return;
  }
  auto segment = [&](S xa, S ya, S xe, S ye) {
    const S u = smax(xa, lo), v = smin(xe, hi);
    if (!(v > u)) return;
    const S k = (ye - ya) / (xe - xa);  // xe > xa here
    sink.linear(u, v, ya + k * (u - xa), ya + k * (v - xa));
  };
  segment(x0, S(0), x1, h);
  segment(x1, h, x2, h);
  segment(x2, h, x3, S(0));
}
}  // namespace detail

template <class S>
struct SystemView {
  FisType type;
  AndOp and_op;
  OrOp or_op;
  Implication implication;
  Aggregation aggregation;
  Defuzz defuzz;
  Integration integration;
  std::int32_t n_in, n_out, n_rules, resolution, mask_words;
  const VariableTable<S>* inputs;
  const VariableTable<S>* outputs;
  const TermTable<S>* in_terms;
  const TermTable<S>* out_terms;
  const S* xs;            // sample positions (sampled modes): n_out x resolution
  const S* samples;       // out_terms x resolution membership samples (sampled modes)
  const S* coefs;         // Sugeno: out_terms x (n_in + 1): c_1..c_n, c_0
  const std::int8_t* rule_ant;  // n_rules x n_in, MATLAB convention
  const std::int8_t* rule_con;  // n_rules x n_out
  const S* rule_weight;
  const std::uint8_t* rule_or;
  const std::uint64_t* masks;   // per input i: block at (i + first_term_i) * W: don't-care mask, then one per term
  // Last, with a default: headers generated before it existed stay valid (they clamp).
  InputPolicy input_policy = InputPolicy::clamp;

  int num_inputs() const noexcept { return n_in; }
  int num_outputs() const noexcept { return n_out; }

  // Evaluates the system at inputs[0..n_in) into outputs[0..n_out). Inputs outside their
  // universe are clamped to it (InputPolicy::clamp, and always for Fixed) or used as given
  // (InputPolicy::evaluate, MATLAB); NaN inputs match no term. Mamdani outputs lie in their
  // range; Sugeno outputs are the weighted average / sum as is (the range is informational). Outputs whose rules do not fire take
  // their default value and are counted in outputs_without_rule. Never NaN for finite tables.
  EvalReport evaluate(const S* in, S* out) const noexcept {
    // Up to 64 rules (the usual case) the rule masks are one word: a compile-time W lets the
    // compiler drop the mask loops (no memset/memcpy calls). Builds limited to 64 rules (firmware)
    // get that one instantiation only.
    if constexpr (kMaxRules <= 64) return evaluate_masks<1>(in, out);
    else return mask_words == 1 ? evaluate_masks<1>(in, out) : evaluate_masks<0>(in, out);
  }

 private:
  template <int kWords>  // 0: mask_words words, known at run time
  EvalReport evaluate_masks(const S* in, S* out) const noexcept {
    EvalReport rep;
    S mu[kMaxInputTerms];
    std::uint64_t cand[(kMaxRules + 63) / 64];
    const int W = kWords > 0 ? kWords : mask_words;
    for (int k = 0; k < W; ++k) cand[k] = ~std::uint64_t{0};
    const bool clamp = clamps();
    // 1. Fuzzification: only terms whose support holds the input are evaluated.
    for (int i = 0; i < n_in; ++i) {
      const VariableTable<S>& v = inputs[i];
      S x = in[i];
      const bool nan = detail::is_nan(x);
      if (nan) ++rep.inputs_invalid;
      else if (x < v.min) { ++rep.inputs_out_of_range; if (clamp) { x = v.min; ++rep.inputs_clamped; } }
      else if (x > v.max) { ++rep.inputs_out_of_range; if (clamp) { x = v.max; ++rep.inputs_clamped; } }
      const std::uint64_t* base = masks + static_cast<std::ptrdiff_t>(i + v.first_term) * W;
      std::uint64_t acc[(kMaxRules + 63) / 64];
      for (int k = 0; k < W; ++k) acc[k] = base[k];
      for (int t = 0; t < v.num_terms; ++t) {
        const TermTable<S>& term = in_terms[v.first_term + t];
        S m = Arith<S>::zero();
        if (!nan && !(x < term.lo) && !(x > term.hi)) m = fuzzify(term, x);
        mu[v.first_term + t] = m;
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
    // MATLAB's operators inline, as before; the other norms behind one call (keeps this loop small).
    if (and_op == AndOp::min) {
      if (or_op == OrOp::max) nf = rule_strengths<detail::TMin<S>, detail::AMax<S>>(cand, W, mu, fired, fw);
      else if (or_op == OrOp::probor) nf = rule_strengths<detail::TMin<S>, detail::AProbor<S>>(cand, W, mu, fired, fw);
      else nf = rule_strengths_any(cand, W, mu, fired, fw);
    } else if (and_op == AndOp::prod) {
      if (or_op == OrOp::max) nf = rule_strengths<detail::TProd<S>, detail::AMax<S>>(cand, W, mu, fired, fw);
      else if (or_op == OrOp::probor) nf = rule_strengths<detail::TProd<S>, detail::AProbor<S>>(cand, W, mu, fired, fw);
      else nf = rule_strengths_any(cand, W, mu, fired, fw);
    } else {
      nf = rule_strengths_any(cand, W, mu, fired, fw);
    }
    rep.rules_fired = nf;
    // 3. Per output: implication, aggregation, defuzzification.
    for (int o = 0; o < n_out; ++o) {
      const VariableTable<S>& v = outputs[o];
      bool ok = false;
      S y = v.default_value;
      if (type == FisType::sugeno) ok = sugeno_output(o, fired, fw, nf, in, &y);
      else ok = mamdani_output(o, fired, fw, nf, &y);
      if (!ok) { y = v.default_value; ++rep.outputs_without_rule; }
      if (type == FisType::mamdani) {  // in range by construction; guards rounding and defaults
        if (y < v.min) y = v.min;
        if (y > v.max) y = v.max;
      }
      out[o] = y;
    }
    return rep;
  }

 private:
  // Rule strengths of the candidate rules (AND norm A, OR norm O); returns how many fired.
  template <class A, class O>
  int rule_strengths(const std::uint64_t* cand, int W, const S* mu, std::int16_t* fired, S* fw) const noexcept {
    int nf = 0;
    for (int k = 0; k < W; ++k) {
      std::uint64_t bits = cand[k];
      while (bits) {
        const int r = k * 64 + __builtin_ctzll(bits);
        bits &= bits - 1;
        const std::int8_t* ant = rule_ant + static_cast<std::ptrdiff_t>(r) * n_in;
        const bool use_or = rule_or[r] != 0;
        S w = use_or ? Arith<S>::zero() : Arith<S>::one();
        for (int i = 0; i < n_in; ++i) {
          const int a = ant[i];
          if (a == 0) continue;
          S m = mu[inputs[i].first_term + (a > 0 ? a : -a) - 1];
          if (a < 0) m = Arith<S>::one() - m;
          w = use_or ? O::op(w, m) : A::op(w, m);
        }
        w = w * rule_weight[r];
        if (w > Arith<S>::zero()) { fired[nf] = static_cast<std::int16_t>(r); fw[nf] = w; ++nf; }
      }
    }
    return nf;
  }
  // Any AND x OR pair (the Octave / fuzzylite norms): one switch per evaluation.
  [[gnu::noinline]] int rule_strengths_any(const std::uint64_t* cand, int W, const S* mu, std::int16_t* fired, S* fw) const noexcept {
    int nf = 0;
    if constexpr (kAllNorms) {
      detail::with_and<S>(and_op, [&](auto and_f) {
        detail::with_or<S>(or_op, [&](auto or_f) { nf = rule_strengths<decltype(and_f), decltype(or_f)>(cand, W, mu, fired, fw); });
      });
    } else {
      (void)cand; (void)W; (void)mu; (void)fired; (void)fw;  // validate() refuses these norms here: no rule fires
    }
    return nf;
  }

 public:
  // Whether inputs outside their range are clamped (fixed point always saturates to the range).
  bool clamps() const noexcept { return !Arith<S>::kFloating || input_policy == InputPolicy::clamp; }

  // Membership of an input term at x (x inside the term's support).
  static S fuzzify(const TermTable<S>& t, S x) noexcept {
    const S* p = t.p;
    if (t.kind == static_cast<std::uint8_t>(Mf::trimf)) {
      if (x == p[1]) return Arith<S>::one();
      if (x < p[1]) return x > p[0] ? (x - p[0]) * t.inv[0] : Arith<S>::zero();
      return x < p[2] ? (p[2] - x) * t.inv[1] : Arith<S>::zero();
    }
    if (t.kind == static_cast<std::uint8_t>(Mf::trapmf)) {
      const S y1 = x >= p[1] ? Arith<S>::one() : (x > p[0] ? (x - p[0]) * t.inv[0] : Arith<S>::zero());
      const S y2 = x <= p[2] ? Arith<S>::one() : (x < p[3] ? (p[3] - x) * t.inv[1] : Arith<S>::zero());
      return smin(y1, y2);
    }
    if constexpr (Arith<S>::kFloating) return mf_eval(static_cast<Mf>(t.kind), p, x);
    else return Arith<S>::zero();  // compile() rejects curved input terms for fixed point
  }

 private:
  bool sugeno_output(int o, const std::int16_t* fired, const S* fw, int nf, const S* in, S* y) const noexcept {
    using W = typename Arith<S>::Wide;
    W num = W(0), den = W(0);
    bool any = false;
    S x[kMaxInputs];
    for (int i = 0; i < n_in; ++i) {
      S xi = in[i];
      if (detail::is_nan(xi)) xi = inputs[i].min;  // such rules do not fire anyway unless negated
      x[i] = clamps() ? smin(smax(xi, inputs[i].min), inputs[i].max) : xi;
    }
    for (int f = 0; f < nf; ++f) {
      const int k = rule_con[static_cast<std::ptrdiff_t>(fired[f]) * n_out + o];
      if (k == 0) continue;
      const int term = outputs[o].first_term + k - 1;
      const S* c = coefs + static_cast<std::ptrdiff_t>(term) * (n_in + 1);
      S z = c[n_in];
      if (out_terms[term].kind == static_cast<std::uint8_t>(Mf::linear))
        for (int i = 0; i < n_in; ++i) z = z + c[i] * x[i];
      num += Arith<S>::wide_mul(fw[f], z);
      den += Arith<S>::wide(fw[f]);
      any = true;
    }
    if (!any) return false;
    if (defuzz == Defuzz::wtsum) { *y = Arith<S>::narrow_product(num); return true; }
    if (!(den > W(0))) return false;
    *y = Arith<S>::ratio(num, den);
    return true;
  }

  bool mamdani_output(int o, const std::int16_t* fired, const S* fw, int nf, S* y) const noexcept {
    const VariableTable<S>& v = outputs[o];
    if constexpr (Arith<S>::kFloating) {
      if (integration == Integration::exact && v.curved == 0 &&
          (implication == Implication::min || implication == Implication::prod) &&
          (defuzz == Defuzz::cog || (defuzz == Defuzz::coa && aggregation == Aggregation::sum))) {
        const int r = center_of_sums(o, fired, fw, nf, y);
        if (r >= 0) return r > 0;  // r < 0: a negated consequent, take the general path
      }
    }
    detail::Piece<S> pieces[kMaxRules];
    int np = 0;
    const bool cog = defuzz == Defuzz::cog;
    const Aggregation agg = cog ? Aggregation::sum : aggregation;  // eq. 17 sums the rule outputs
    if (agg == Aggregation::max || agg == Aggregation::min) {
      // Same consequent: t(w, mu) is monotone in w, so only the strongest rule matters.
      S best[2 * kMaxTerms];
      for (int t = 0; t < 2 * v.num_terms; ++t) best[t] = Arith<S>::zero();
      for (int f = 0; f < nf; ++f) {
        const int k = rule_con[static_cast<std::ptrdiff_t>(fired[f]) * n_out + o];
        if (k == 0) continue;
        const int idx = 2 * ((k > 0 ? k : -k) - 1) + (k < 0);
        best[idx] = smax(best[idx], fw[f]);
      }
      for (int t = 0; t < 2 * v.num_terms; ++t)
        if (best[t] > Arith<S>::zero()) pieces[np++] = {v.first_term + t / 2, t % 2, best[t]};
    } else {
      for (int f = 0; f < nf; ++f) {
        const int k = rule_con[static_cast<std::ptrdiff_t>(fired[f]) * n_out + o];
        if (k == 0) continue;
        pieces[np++] = {v.first_term + (k > 0 ? k : -k) - 1, k < 0, fw[f]};
      }
    }
    if (np == 0) return false;
    // MATLAB's and the paper's operators inline, as before; the other norms behind one call.
    const auto classic_imp = [](Implication im) { return static_cast<int>(im) <= static_cast<int>(Implication::kleene_dienes); };
    const auto classic_agg = [](Aggregation ag) { return static_cast<int>(ag) <= static_cast<int>(Aggregation::min); };
    if (!classic_imp(implication) || !classic_agg(agg)) return norms_output(agg, o, pieces, np, y);
    bool ok = false;
    detail::with_implication<S>(implication, [&](auto imp) {
      detail::with_aggregation<S>(agg, [&](auto ag) {
        if constexpr (Arith<S>::kFloating) {
          if (integration == Integration::exact) { ok = exact_output(imp, ag, o, pieces, np, y); return; }
        }
        ok = sampled_output(imp, ag, o, pieces, np, y);
      });
    });
    return ok;
  }

  // Output sets with the Octave / fuzzylite norms (never Kleene-Dienes: validate() pairs it with min).
  [[gnu::noinline]] bool norms_output(Aggregation agg, int o, const detail::Piece<S>* pieces, int np, S* y) const noexcept {
    bool ok = false;
    if constexpr (kAllNorms) {
      detail::with_any_implication<S>(implication, [&](auto imp) {
        detail::with_any_aggregation<S>(agg, [&](auto ag) {
          ok = Arith<S>::kFloating && integration == Integration::exact ? exact_if_floating(imp, ag, o, pieces, np, y)
                                                                        : sampled_output(imp, ag, o, pieces, np, y);
        });
      });
    } else {
      (void)agg; (void)o; (void)pieces; (void)np; (void)y;  // refused by validate() in this build: the default value
    }
    return ok;
  }

  template <class Imp, class Agg>
  bool exact_if_floating(Imp imp, Agg ag, int o, const detail::Piece<S>* pc, int np, S* y) const noexcept {
    if constexpr (Arith<S>::kFloating) return exact_output(imp, ag, o, pc, np, y);
    else { (void)imp; (void)ag; (void)o; (void)pc; (void)np; (void)y; return false; }
  }

  // eq. 17 (COG, center of sums; also the COA of a sum-aggregated set) in exact mode with min or
  // product implication: the centroid of a sum of rule outputs is the ratio of their summed areas
  // and first moments, and each rule output is one trapezoid in closed form. No breakpoints, no
  // sort: the fastest mode for the built-in systems. Returns 1 (y set), 0 (no area) or -1 (a
  // negated consequent, which is not a trapezoid).
  int center_of_sums(int o, const std::int16_t* fired, const S* fw, int nf, S* y) const noexcept {
    const VariableTable<S>& v = outputs[o];
    const bool clip = implication == Implication::min;
    detail::CentroidSink<S> c;
    for (int f = 0; f < nf; ++f) {
      const int k = rule_con[static_cast<std::ptrdiff_t>(fired[f]) * n_out + o];
      if (k == 0) continue;
      if (k < 0) return -1;
      detail::implied_trapezoid(out_terms[v.first_term + k - 1], fw[f], clip, v.min, v.max, c);
    }
    if (!(c.area > S(0))) return 0;
    *y = c.moment / c.area;
    return 1;
  }

  // matlab / midpoint: the aggregated set on the precomputed grid.
  template <class Imp, class Agg>
  bool sampled_output(Imp, Agg, int o, const detail::Piece<S>* pc, int np, S* y) const noexcept {
    using Wd = typename Arith<S>::Wide;
    const int N = resolution;
    int i0 = N, i1 = -1;
    const bool full = std::is_same<Imp, detail::TKleeneDienes<S>>::value;
    for (int p = 0; p < np; ++p) {
      const TermTable<S>& t = out_terms[pc[p].term];
      if (full || pc[p].neg) { i0 = 0; i1 = N - 1; break; }
      if (t.sample_first < i0) i0 = t.sample_first;
      if (t.sample_last > i1) i1 = t.sample_last;
    }
    if (i1 < i0) return false;
    auto f_at = [&](int i) {
      S f = Agg::id();
      for (int p = 0; p < np; ++p) {
        S s = samples[static_cast<std::ptrdiff_t>(pc[p].term) * N + i];
        if (pc[p].neg) s = Arith<S>::one() - s;
        f = Agg::op(f, Imp::op(pc[p].w, s));
      }
      return f;
    };
    const S* xs = this->xs + static_cast<std::ptrdiff_t>(o) * N;
    switch (defuzz) {
      case Defuzz::cog:
      case Defuzz::coa: {
        Wd num = Wd(0), den = Wd(0);
        for (int i = i0; i <= i1; ++i) {
          const S f = f_at(i);
          num += Arith<S>::wide_mul(xs[i], f);
          den += Arith<S>::wide(f);
        }
        if (!(den > Wd(0))) return false;
        *y = Arith<S>::ratio(num, den);
        return true;
      }
      case Defuzz::bisector: {  // MATLAB: first x_k whose running sum reaches half the total
        Wd total = Wd(0);
        for (int i = i0; i <= i1; ++i) total += Arith<S>::wide(f_at(i));
        if (!(total > Wd(0))) return false;
        Wd cum = Wd(0);
        for (int i = i0; i <= i1; ++i) {
          cum += Arith<S>::wide(f_at(i));
          if (cum + cum >= total) { *y = xs[i]; return true; }
        }
        *y = xs[i1];
        return true;
      }
      default: {  // mom, som, lom over the samples equal to the maximum
        S best = Arith<S>::zero();
        Wd sum = Wd(0);
        long long cnt = 0;
        int first = -1, last = -1;
        for (int i = i0; i <= i1; ++i) {
          const S f = f_at(i);
          if (f > best) { best = f; sum = Wd(0); cnt = 0; first = i; }
          if (f == best && first >= 0) { sum += Arith<S>::wide(xs[i]); ++cnt; last = i; }
        }
        if (first < 0) return false;
        if (defuzz == Defuzz::som) *y = xs[first];
        else if (defuzz == Defuzz::lom) *y = xs[last];
        else *y = Arith<S>::ratio_count(sum, cnt);
        return true;
      }
    }
  }

  // exact: breakpoints (term vertices, level crossings of the implication), then per elementary
  // interval either linear rule outputs combined analytically, or dense Gauss-Legendre when curved.
  template <class Imp, class Agg>
  bool exact_output(Imp, Agg, int o, const detail::Piece<S>* pc, int np, S* y) const noexcept {
    const VariableTable<S>& v = outputs[o];
    const S lo = v.min, hi = v.max;
    S bp[kMaxBreakpoints];
    int nb = 0;
    bp[nb++] = lo;
    bp[nb++] = hi;
    auto push = [&](S x) { if (x > lo && x < hi && nb < kMaxBreakpoints) bp[nb++] = x; };
    for (int p = 0; p < np; ++p) {
      const TermTable<S>& t = out_terms[pc[p].term];
      const Mf kind = static_cast<Mf>(t.kind);
      S tmp[6];
      const int nv = mf_breakpoints(kind, t.p, tmp);
      for (int k = 0; k < nv; ++k) push(tmp[k]);
      // Levels of mu where t(w, mu) has a kink or a jump: w (min, nilpotent), 1 - w (bounded,
      // Kleene-Dienes, nilpotent). The second level is compiled for nilpotent only (code size).
      constexpr bool nilpotent = std::is_same<Imp, detail::TNilpotent<S>>::value;
      S level = S(-1);
      if (std::is_same<Imp, detail::TMin<S>>::value || nilpotent) level = pc[p].w;
      else if (std::is_same<Imp, detail::TBounded<S>>::value || std::is_same<Imp, detail::TKleeneDienes<S>>::value) level = S(1) - pc[p].w;
      if (pc[p].neg) level = S(1) - level;
      const int nc = mf_level_crossings(kind, t.p, level, tmp);
      for (int k = 0; k < nc; ++k) push(tmp[k]);
      if constexpr (nilpotent) {
        const int n2 = mf_level_crossings(kind, t.p, pc[p].neg ? pc[p].w : S(1) - pc[p].w, tmp);
        for (int k = 0; k < n2; ++k) push(tmp[k]);
      }
    }
    std::sort(bp, bp + nb);
    nb = static_cast<int>(std::unique(bp, bp + nb) - bp);
    // Rule outputs or their combination not piecewise linear: dense quadrature between breakpoints.
    const bool curved = v.curved != 0 || std::is_same<Agg, detail::AProbor<S>>::value ||
                        std::is_same<Agg, detail::AEinstein<S>>::value || std::is_same<Agg, detail::AHamacher<S>>::value ||
                        std::is_same<Imp, detail::TEinstein<S>>::value || std::is_same<Imp, detail::THamacher<S>>::value ||
                        std::is_same<Imp, detail::TNilpotent<S>>::value;
    const bool zero_id = !std::is_same<Agg, detail::AMin<S>>::value;
    auto walk = [&](auto& sink) {
      for (int k = 0; k + 1 < nb; ++k) {
        const S a = bp[k], b = bp[k + 1];
        if (!(b > a)) continue;
        if (curved) {
          auto f = [&](S x) {
            S r = Agg::id();
            for (int p = 0; p < np; ++p) {
              const TermTable<S>& t = out_terms[pc[p].term];
              S m = mf_eval(static_cast<Mf>(t.kind), t.p, x);
              if (pc[p].neg) m = S(1) - m;
              r = Agg::op(r, Imp::op(pc[p].w, m));
            }
            return r;
          };
          sink.curved(a, b, f);
          continue;
        }
        const S m = (a + b) / S(2);
        S ga[kMaxRules], gb[kMaxRules];
        int nl = 0, nonzero_mid = 0;
        for (int p = 0; p < np; ++p) {
          S va, vb;
          detail::pl_line(out_terms[pc[p].term], a, b, m, &va, &vb);
          va = smin(smax(va, S(0)), S(1));
          vb = smin(smax(vb, S(0)), S(1));
          if (pc[p].neg) { va = S(1) - va; vb = S(1) - vb; }
          S g0 = S(0), g1 = S(0);
          detail::implied_line(implication, pc[p].w, va, vb, (va + vb) / S(2), &g0, &g1);
          if (zero_id && g0 == S(0) && g1 == S(0)) continue;
          if (g0 + g1 > S(0)) ++nonzero_mid;
          ga[nl] = g0;
          gb[nl] = g1;
          ++nl;
        }
        if (nl == 0) continue;
        if (std::is_same<Agg, detail::AMax<S>>::value) detail::envelope<true>(a, b, ga, gb, nl, sink);
        else if (std::is_same<Agg, detail::AMin<S>>::value) detail::envelope<false>(a, b, ga, gb, nl, sink);
        else {
          S sa = 0, sb = 0;
          for (int j = 0; j < nl; ++j) { sa += ga[j]; sb += gb[j]; }
          if (std::is_same<Agg, detail::ADrasticSum<S>>::value && nonzero_mid > 1) { sa = S(1); sb = S(1); }
          if (std::is_same<Agg, detail::ABoundedSum<S>>::value && (sa > S(1) || sb > S(1))) {
            if (sa >= S(1) && sb >= S(1)) { sink.linear(a, b, S(1), S(1)); continue; }
            const S tc = (S(1) - sa) / (sb - sa);
            const S xc = a + tc * (b - a);
            if (sa < S(1)) { sink.linear(a, xc, sa, S(1)); sink.linear(xc, b, S(1), S(1)); }
            else { sink.linear(a, xc, S(1), S(1)); sink.linear(xc, b, S(1), sb); }
            continue;
          }
          sink.linear(a, b, sa, sb);
        }
      }
    };
    switch (defuzz) {
      case Defuzz::cog:
      case Defuzz::coa: {
        detail::CentroidSink<S> c;
        walk(c);
        if (!(c.area > S(0))) return false;
        *y = c.moment / c.area;
        return true;
      }
      case Defuzz::bisector: {
        detail::AreaSink<S> ar;
        walk(ar);
        if (!(ar.area > S(0))) return false;
        detail::BisectorSink<S> bs;
        bs.half = ar.area / S(2);
        walk(bs);
        *y = bs.found ? bs.result : hi;
        return true;
      }
      default: {
        detail::MaximaSink<S> mx;
        walk(mx);
        if (!(mx.best > S(0))) return false;
        *y = defuzz == Defuzz::som ? mx.som : defuzz == Defuzz::lom ? mx.lom : mx.mom();
        return true;
      }
    }
  }
};

}  // namespace fuzzyarm::fuzzy
