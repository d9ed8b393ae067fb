// Sampled defuzzification (Integration::matlab and ::midpoint): the aggregated output set is
// evaluated on the grid that compile() precomputed (xs, samples) and reduced to one value by
// COG / COA, bisector, or mean / smallest / largest of maxima, as MATLAB does. Works for every
// scalar, Fixed included (wide accumulators). Imp and Agg are norms.hpp functors, chosen once
// per evaluation by the caller.
#pragma once

#include <cstddef>
#include <type_traits>

#include "fuzzyarm/fuzzy/fixed.hpp"
#include "fuzzyarm/fuzzy/hedge.hpp"
#include "fuzzyarm/fuzzy/norms.hpp"
#include "fuzzyarm/fuzzy/spec.hpp"
#include "fuzzyarm/fuzzy/tables.hpp"

namespace fuzzyarm::fuzzy::detail {

// Output o of view v from the rule outputs pc[0..np): writes *y and returns true, or returns
// false if the aggregated set is empty.
// kHedged: some piece has a hedge (a separate instantiation, evaluate.hpp's hedged_output, so
// that systems without hedges run the loop they ran before).
template <class S, class Imp, class Agg, bool kHedged = false>
inline bool sampled_output(const SystemView<S>& v, Imp, Agg, int o, const Piece<S>* pc, int np,
                           S* y) noexcept {
  using Wd = typename Arith<S>::Wide;
  const int N = v.resolution;
  int i0 = N;
  int i1 = -1;
  // Kleene-Dienes is 1 - w where the consequent is 0, a complement is 1 there: the whole grid.
  const bool full = std::is_same<Imp, TKleeneDienes<S>>::value;
  for (int p = 0; p < np; ++p) {
    const TermTable<S>& t = v.out_terms[pc[p].term];
    if (full || pc[p].neg) {
      i0 = 0;
      i1 = N - 1;
      break;
    }
    if (t.sample_first < i0) i0 = t.sample_first;
    if (t.sample_last > i1) i1 = t.sample_last;
  }
  if (i1 < i0) return false;
  auto f_at = [&](int i) {
    S f = Agg::id();
    for (int p = 0; p < np; ++p) {
      S s = v.samples[static_cast<std::ptrdiff_t>(pc[p].term) * N + i];
      if constexpr (kHedged) {
        if (pc[p].hedge) s = hedge_pow(s, pc[p].hedge);
      }
      if (pc[p].neg) s = Arith<S>::one() - s;
      f = Agg::op(f, Imp::op(pc[p].w, s));
    }
    return f;
  };
  const S* xs = v.xs + static_cast<std::ptrdiff_t>(o) * N;
  switch (v.defuzz) {
    case Defuzz::cog:
    case Defuzz::coa: {
      Wd num = Wd(0);
      Wd den = Wd(0);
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
        if (cum + cum >= total) {
          *y = xs[i];
          return true;
        }
      }
      *y = xs[i1];
      return true;
    }
    default: {  // mom, som, lom over the samples equal to the maximum
      S best = Arith<S>::zero();
      Wd sum = Wd(0);
      long long cnt = 0;
      int first = -1;
      int last = -1;
      for (int i = i0; i <= i1; ++i) {
        const S f = f_at(i);
        if (f > best) {
          best = f;
          sum = Wd(0);
          cnt = 0;
          first = i;
        }
        if (f == best && first >= 0) {
          sum += Arith<S>::wide(xs[i]);
          ++cnt;
          last = i;
        }
      }
      if (first < 0) return false;
      if (v.defuzz == Defuzz::som) {
        *y = xs[first];
      } else if (v.defuzz == Defuzz::lom) {
        *y = xs[last];
      } else {
        *y = Arith<S>::ratio_count(sum, cnt);
      }
      return true;
    }
  }
}

}  // namespace fuzzyarm::fuzzy::detail
