// Octave's hedges on a membership degree (spec.hpp, RuleSpec): code dd means the power dd / 10.
// hedge_pow raises a degree to it (antecedents, Mamdani consequent sets); hedge_root takes the
// inverse power (Octave's Sugeno consequent weights, w^(1/p)). The four named hedges are exact
// products or roots in every scalar type, Q16.16 included (integer roots, rounded to nearest);
// another power is floating point only (compile() refuses it for Fixed).
#pragma once

#include <cmath>
#include <cstdint>
#include <type_traits>

#include "fuzzyarm/fuzzy/fixed.hpp"

namespace fuzzyarm::fuzzy::detail {

// The integer k-th root of x (k = 2 or 3), rounded to nearest: bisection on y^k <= x, then one
// rounding step ((2y + 1)^k <= 2^k x means y + 1/2 is still below the root). x < 2^52.
inline std::uint64_t integer_root(std::uint64_t x, int k) noexcept {
  std::uint64_t lo = 0;
  std::uint64_t hi = k == 2 ? (std::uint64_t{1} << 27) : (std::uint64_t{1} << 18);
  auto pow_k = [k](std::uint64_t y) { return k == 2 ? y * y : y * y * y; };
  while (lo < hi) {  // largest y with y^k <= x
    const std::uint64_t mid = (lo + hi + 1) / 2;
    if (pow_k(mid) <= x)
      lo = mid;
    else
      hi = mid - 1;
  }
  const std::uint64_t odd = 2 * lo + 1;
  return pow_k(odd) <= (x << k) ? lo + 1 : lo;
}

// A Q16.16 degree in [0, 1]: sqrt (k = 2) or cube root (k = 3), rounded to nearest.
inline Fixed fixed_root(Fixed m, int k) noexcept {
  const std::int64_t r = m.raw < 0 ? 0 : (m.raw > Fixed::kOne ? Fixed::kOne : m.raw);
  // root(r / 2^16) * 2^16 = root(r * 2^(16 (k - 1)))
  const std::uint64_t x = static_cast<std::uint64_t>(r) << (16 * (k - 1));
  return Fixed::from_raw(static_cast<std::int32_t>(integer_root(x, k)));
}

template <class S>
inline S hedge_sqrt(S m) noexcept {
  if constexpr (std::is_same<S, Fixed>::value) {
    return fixed_root(m, 2);
  } else {
    return std::sqrt(m);
  }
}
template <class S>
inline S hedge_cbrt(S m) noexcept {
  if constexpr (std::is_same<S, Fixed>::value) {
    return fixed_root(m, 3);
  } else {
    return std::cbrt(m);
  }
}

// m^(code / 10).
template <class S>
inline S hedge_pow(S m, int code) noexcept {
  switch (code) {
    case 5:
      return hedge_sqrt(m);
    case 20:
      return m * m;
    case 30:
      return m * m * m;
    case 40: {
      const S m2 = m * m;
      return m2 * m2;
    }
    default:
      if constexpr (Arith<S>::kFloating) {
        return std::pow(m, static_cast<S>(code) / S(10));
      } else {
        return m;  // not reached: compile() refuses custom powers for Fixed
      }
  }
}

// w^(10 / code): the inverse power.
template <class S>
inline S hedge_root(S w, int code) noexcept {
  switch (code) {
    case 5:
      return w * w;
    case 20:
      return hedge_sqrt(w);
    case 30:
      return hedge_cbrt(w);
    case 40:
      return hedge_sqrt(hedge_sqrt(w));
    default:
      if constexpr (Arith<S>::kFloating) {
        return std::pow(w, S(10) / static_cast<S>(code));
      } else {
        return w;  // not reached: compile() refuses custom powers for Fixed
      }
  }
}

}  // namespace fuzzyarm::fuzzy::detail
