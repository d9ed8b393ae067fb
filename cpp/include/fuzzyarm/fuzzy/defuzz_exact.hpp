// Exact defuzzification (Integration::exact, floating point only): the aggregated output set is
// cut at its breakpoints (term vertices, level crossings of the implication) into elementary
// intervals. On each, the rule outputs are either linear, and combined in closed form (sum, or
// the upper / lower envelope for max / min), or curved, and integrated by dense Gauss-Legendre.
// The pieces go to a sink that reduces them: centroid (COG / COA), area then bisector, maxima
// (mean / smallest / largest of maxima). center_of_sums is the closed-form fast path of eq. 17.
// Imp and Agg are norms.hpp functors, chosen once per evaluation by the caller.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "fuzzyarm/fuzzy/fixed.hpp"
#include "fuzzyarm/fuzzy/membership.hpp"
#include "fuzzyarm/fuzzy/norms.hpp"
#include "fuzzyarm/fuzzy/spec.hpp"
#include "fuzzyarm/fuzzy/tables.hpp"

namespace fuzzyarm::fuzzy::detail {

// ---- Sinks: consumers of the aggregated set, fed as linear segments or curved intervals.

template <class S>
struct GaussLegendre5 {
  static void nodes(S* x, S* w) noexcept {
    const double a = std::sqrt(5.0 - 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
    const double b = std::sqrt(5.0 + 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
    const double wa = (322.0 + 13.0 * std::sqrt(70.0)) / 900.0;
    const double wb = (322.0 - 13.0 * std::sqrt(70.0)) / 900.0;
    x[0] = S(-b);
    x[1] = S(-a);
    x[2] = S(0);
    x[3] = S(a);
    x[4] = S(b);
    w[0] = S(wb);
    w[1] = S(wa);
    w[2] = S(128.0 / 225.0);
    w[3] = S(wa);
    w[4] = S(wb);
  }
};

constexpr int kCurvedPanels = 64;  // per elementary interval, for curved sets ("dense quadrature")

template <class S>
struct CentroidSink {
  S area = 0;
  S moment = 0;

  void linear(S x0, S x1, S f0, S f1) noexcept {
    const S h = x1 - x0;
    area += h * (f0 + f1) / S(2);
    moment += h / S(6) * (f0 * (S(2) * x0 + x1) + f1 * (x0 + S(2) * x1));
  }

  template <class F>
  void curved(S a, S b, const F& f) noexcept {
    S gx[5];
    S gw[5];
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
  S x0 = a;
  S f0 = f(a + h * S(1e-9));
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

  template <class F>
  void curved(S a, S b, const F& f) noexcept {
    curved_as_chords(a, b, f, *this);
  }
};

// The first x where the running area reaches half (set by the caller from an AreaSink pass).
template <class S>
struct BisectorSink {
  S half = 0;
  S cum = 0;
  S result = 0;
  bool found = false;

  void linear(S x0, S x1, S f0, S f1) noexcept {
    if (found) return;
    const S h = x1 - x0;
    const S seg = h * (f0 + f1) / S(2);
    if (cum + seg < half) {
      cum += seg;
      return;
    }
    // Solve f0 u + slope u^2 / 2 = need for u in [0, h], in the form without cancellation.
    const S need = half - cum;
    const S slope = (f1 - f0) / h;
    const S disc = f0 * f0 + S(2) * slope * need;
    const S root = std::sqrt(disc > S(0) ? disc : S(0));
    S u = (f0 + root) > S(0) ? S(2) * need / (f0 + root) : h;
    if (u > h) u = h;
    if (u < S(0)) u = S(0);
    result = x0 + u;
    found = true;
  }

  template <class F>
  void curved(S a, S b, const F& f) noexcept {
    curved_as_chords(a, b, f, *this);
  }
};

// Maximum of the aggregated set: its height, smallest/largest maximiser, mean of maximisers
// (measure-weighted over plateaus; over isolated points if there is no plateau).
template <class S>
struct MaximaSink {
  S best = S(-1);
  S som = 0;
  S lom = 0;
  S plateau = 0;
  S plateau_moment = 0;
  S pts_sum = 0;
  S last_pt = 0;
  int pts = 0;

  void point(S x) noexcept {
    if (pts > 0 && x == last_pt) return;
    pts_sum += x;
    ++pts;
    last_pt = x;
  }

  // Heights within a few ulps are equal: crossings computed in floating point may overshoot a
  // plateau by rounding.
  static S tol(S v) noexcept { return S(64) * std::numeric_limits<S>::epsilon() * (v > S(1) ? v : S(1)); }

  void linear(S x0, S x1, S f0, S f1) noexcept {
    const S m = f0 > f1 ? f0 : f1;
    if (m > best + tol(best)) {
      best = m;
      plateau = 0;
      plateau_moment = 0;
      pts_sum = 0;
      pts = 0;
      som = f0 >= f1 ? x0 : x1;
      lom = som;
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

  template <class F>
  void curved(S a, S b, const F& f) noexcept {
    curved_as_chords(a, b, f, *this);
  }

  S mom() const noexcept {
    if (plateau > S(0)) return plateau_moment / plateau;
    return pts > 0 ? pts_sum / S(pts) : (som + lom) / S(2);
  }
};

// ---- Linear pieces on one elementary interval.

// Upper (Upper = true) or lower envelope of n lines on [a, b]; line j goes from ga[j] to gb[j].
template <bool Upper, class S, class Sink>
void envelope(S a, S b, const S* ga, const S* gb, int n, Sink& sink) noexcept {
  auto better = [](S u, S v) { return Upper ? u > v : u < v; };
  int cur = 0;
  for (int j = 1; j < n; ++j) {
    const S dj = gb[j] - ga[j];
    const S dc = gb[cur] - ga[cur];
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
      if (tc < tn || (tc == tn && nxt >= 0 && better(dj, gb[nxt] - ga[nxt]))) {
        tn = tc;
        nxt = j;
      }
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
  auto rising = [&](S x0, S x1) {
    *ya = (a - x0) / (x1 - x0);
    *yb = (b - x0) / (x1 - x0);
  };
  auto falling = [&](S x0, S x1) {
    *ya = (x1 - a) / (x1 - x0);
    *yb = (x1 - b) / (x1 - x0);
  };
  if (t.kind == static_cast<std::uint8_t>(Mf::trimf)) {
    if (m > p[0] && m < p[1]) {
      rising(p[0], p[1]);
    } else if (m > p[1] && m < p[2]) {
      falling(p[1], p[2]);
    }
  } else {
    if (m > p[0] && m < p[1]) {
      rising(p[0], p[1]);
    } else if (m >= p[1] && m <= p[2]) {
      *ya = S(1);
      *yb = S(1);
    } else if (m > p[2] && m < p[3]) {
      falling(p[2], p[3]);
    }
  }
}

// Linear rule output t(w, v) on an interval where v is linear (va, vb, midpoint vm) and where
// no level crossing of the implication lies inside: the norms.hpp implications, line by line.
template <class S>
void implied_line(Implication im, S w, S va, S vb, S vm, S* ga, S* gb) noexcept {
  auto both = [&](S g) {
    *ga = g;
    *gb = g;
  };
  switch (im) {
    // Values at level crossings are recomputed from the crossing point and may overshoot the
    // level by rounding: clip them, so plateaus stay exactly flat.
    case Implication::min:
      if (vm < w) {
        *ga = smin(va, w);
        *gb = smin(vb, w);
      } else {
        both(w);
      }
      return;
    case Implication::prod:
      *ga = w * va;
      *gb = w * vb;
      return;
    case Implication::bounded_prod:
      if (vm + w - S(1) > S(0)) {
        *ga = smax(S(0), va + w - S(1));
        *gb = smax(S(0), vb + w - S(1));
      } else {
        both(S(0));
      }
      return;
    case Implication::drastic_prod:
      if (w == S(1)) {
        *ga = va;
        *gb = vb;
      } else if (vm == S(1)) {
        both(w);
      } else {
        both(S(0));
      }
      return;
    case Implication::kleene_dienes:
      if (vm > S(1) - w) {
        *ga = smax(va, S(1) - w);
        *gb = smax(vb, S(1) - w);
      } else {
        both(S(1) - w);
      }
      return;
    case Implication::einstein_prod:  // not linear: exact_output integrates these as curved
    case Implication::hamacher_prod:
    case Implication::nilpotent_min:
      both(S(0));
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
  const S x0 = p[0];
  const S xb = p[1];
  const S xc = tri ? p[1] : p[2];
  const S x3 = tri ? p[2] : p[3];
  const S h = smin(w, S(1));
  const S x1 = clip ? x0 + h * (xb - x0) : xb;
  const S x2 = clip ? x3 - h * (x3 - xc) : xc;
  if (x0 >= lo && x3 <= hi) {  // the usual case: the whole trapezoid, in closed form
    sink.area += h * ((x3 - x0) + (x2 - x1)) * S(0.5);
    sink.moment += h * (x3 * x3 + x2 * x3 + x2 * x2 - x0 * x0 - x0 * x1 - x1 * x1) * (S(1) / S(6));
    return;
  }
  auto segment = [&](S xa, S ya, S xe, S ye) {
    const S u = smax(xa, lo);
    const S v = smin(xe, hi);
    if (!(v > u)) return;
    const S k = (ye - ya) / (xe - xa);  // xe > xa here
    sink.linear(u, v, ya + k * (u - xa), ya + k * (v - xa));
  };
  segment(x0, S(0), x1, h);
  segment(x1, h, x2, h);
  segment(x2, h, x3, S(0));
}

// ---- The two exact paths.

// eq. 17 (COG, center of sums; also the COA of a sum-aggregated set) in exact mode with min or
// product implication: the centroid of a sum of rule outputs is the ratio of their summed areas
// and first moments, and each rule output is one trapezoid in closed form. No breakpoints, no
// sort: the fastest mode for the built-in systems. Returns 1 (y set), 0 (no area) or -1 (a
// negated consequent, which is not a trapezoid).
template <class S>
inline int center_of_sums(const SystemView<S>& v, int o, const std::int16_t* fired, const S* fw, int nf,
                          S* y) noexcept {
  const VariableTable<S>& out = v.outputs[o];
  const bool clip = v.implication == Implication::min;
  CentroidSink<S> c;
  for (int f = 0; f < nf; ++f) {
    const int k = v.rule_con[static_cast<std::ptrdiff_t>(fired[f]) * v.n_out + o];
    if (k == 0) continue;
    if (k < 0) return -1;
    implied_trapezoid(v.out_terms[out.first_term + k - 1], fw[f], clip, out.min, out.max, c);
  }
  if (!(c.area > S(0))) return 0;
  *y = c.moment / c.area;
  return 1;
}

// The general exact path: breakpoints (term vertices, level crossings of the implication), then
// per elementary interval either linear rule outputs combined analytically, or dense
// Gauss-Legendre when curved. Writes *y and returns true, or false if the set is empty.
template <class S, class Imp, class Agg>
inline bool exact_output(const SystemView<S>& v, Imp, Agg, int o, const Piece<S>* pc, int np, S* y) noexcept {
  const VariableTable<S>& out = v.outputs[o];
  const S lo = out.min;
  const S hi = out.max;
  S bp[kMaxBreakpoints];
  int nb = 0;
  bp[nb++] = lo;
  bp[nb++] = hi;
  auto push = [&](S x) {
    if (x > lo && x < hi && nb < kMaxBreakpoints) bp[nb++] = x;
  };
  constexpr bool nilpotent = std::is_same<Imp, TNilpotent<S>>::value;
  constexpr bool kink_at_w = std::is_same<Imp, TMin<S>>::value || nilpotent;
  constexpr bool kink_at_1_minus_w =
      std::is_same<Imp, TBounded<S>>::value || std::is_same<Imp, TKleeneDienes<S>>::value;
  for (int p = 0; p < np; ++p) {
    const TermTable<S>& t = v.out_terms[pc[p].term];
    const Mf kind = static_cast<Mf>(t.kind);
    S tmp[6];
    const int nv = mf_breakpoints(kind, t.p, tmp);
    for (int k = 0; k < nv; ++k) push(tmp[k]);
    // Levels of mu where t(w, mu) has a kink or a jump: w (min, nilpotent), 1 - w (bounded,
    // Kleene-Dienes, nilpotent). The second level is compiled for nilpotent only (code size).
    S level = S(-1);
    if (kink_at_w) {
      level = pc[p].w;
    } else if (kink_at_1_minus_w) {
      level = S(1) - pc[p].w;
    }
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
  const bool curved = out.curved != 0 || std::is_same<Agg, AProbor<S>>::value ||
                      std::is_same<Agg, AEinstein<S>>::value || std::is_same<Agg, AHamacher<S>>::value ||
                      std::is_same<Imp, TEinstein<S>>::value || std::is_same<Imp, THamacher<S>>::value ||
                      nilpotent;
  const bool zero_id = !std::is_same<Agg, AMin<S>>::value;
  auto walk = [&](auto& sink) {
    for (int k = 0; k + 1 < nb; ++k) {
      const S a = bp[k];
      const S b = bp[k + 1];
      if (!(b > a)) continue;
      if (curved) {
        auto f = [&](S x) {
          S r = Agg::id();
          for (int p = 0; p < np; ++p) {
            const TermTable<S>& t = v.out_terms[pc[p].term];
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
      S ga[kMaxRules];
      S gb[kMaxRules];
      int nl = 0;
      int nonzero_mid = 0;
      for (int p = 0; p < np; ++p) {
        S va;
        S vb;
        pl_line(v.out_terms[pc[p].term], a, b, m, &va, &vb);
        va = smin(smax(va, S(0)), S(1));
        vb = smin(smax(vb, S(0)), S(1));
        if (pc[p].neg) {
          va = S(1) - va;
          vb = S(1) - vb;
        }
        S g0 = S(0);
        S g1 = S(0);
        implied_line(v.implication, pc[p].w, va, vb, (va + vb) / S(2), &g0, &g1);
        if (zero_id && g0 == S(0) && g1 == S(0)) continue;
        if (g0 + g1 > S(0)) ++nonzero_mid;
        ga[nl] = g0;
        gb[nl] = g1;
        ++nl;
      }
      if (nl == 0) continue;
      if (std::is_same<Agg, AMax<S>>::value) {
        envelope<true>(a, b, ga, gb, nl, sink);
        continue;
      }
      if (std::is_same<Agg, AMin<S>>::value) {
        envelope<false>(a, b, ga, gb, nl, sink);
        continue;
      }
      S sa = 0;
      S sb = 0;
      for (int j = 0; j < nl; ++j) {
        sa += ga[j];
        sb += gb[j];
      }
      if (std::is_same<Agg, ADrasticSum<S>>::value && nonzero_mid > 1) {
        sa = S(1);
        sb = S(1);
      }
      if (std::is_same<Agg, ABoundedSum<S>>::value && (sa > S(1) || sb > S(1))) {
        // The sum saturates at 1: split the interval where it crosses 1.
        if (sa >= S(1) && sb >= S(1)) {
          sink.linear(a, b, S(1), S(1));
          continue;
        }
        const S tc = (S(1) - sa) / (sb - sa);
        const S xc = a + tc * (b - a);
        if (sa < S(1)) {
          sink.linear(a, xc, sa, S(1));
          sink.linear(xc, b, S(1), S(1));
        } else {
          sink.linear(a, xc, S(1), S(1));
          sink.linear(xc, b, S(1), sb);
        }
        continue;
      }
      sink.linear(a, b, sa, sb);
    }
  };
  switch (v.defuzz) {
    case Defuzz::cog:
    case Defuzz::coa: {
      CentroidSink<S> c;
      walk(c);
      if (!(c.area > S(0))) return false;
      *y = c.moment / c.area;
      return true;
    }
    case Defuzz::bisector: {
      AreaSink<S> ar;
      walk(ar);
      if (!(ar.area > S(0))) return false;
      BisectorSink<S> bs;
      bs.half = ar.area / S(2);
      walk(bs);
      *y = bs.found ? bs.result : hi;
      return true;
    }
    default: {
      MaximaSink<S> mx;
      walk(mx);
      if (!(mx.best > S(0))) return false;
      if (v.defuzz == Defuzz::som) {
        *y = mx.som;
      } else if (v.defuzz == Defuzz::lom) {
        *y = mx.lom;
      } else {
        *y = mx.mom();
      }
      return true;
    }
  }
}

}  // namespace fuzzyarm::fuzzy::detail
