// fuzzyarm::fuzzy::Fixed: Q16.16 fixed point (int32 storage, int64 intermediates, saturating).
//
// Range [-32768, 32768 - 2^-16], resolution 2^-16 = 1.53e-5. Every operation saturates instead of
// wrapping. Multiplication rounds to nearest. The fuzzy engine uses only integer arithmetic on
// this type; the one division per output (centroid, weighted average) goes through
// Arith<Fixed>::ratio. Conversions from double exist for configuration time only.
#pragma once

#include <cstdint>
#include <limits>
#include <type_traits>

namespace fuzzyarm::fuzzy {

struct Fixed {
  std::int32_t raw = 0;

  static constexpr int kFracBits = 16;
  static constexpr std::int64_t kOne = std::int64_t{1} << kFracBits;

  static constexpr Fixed from_raw(std::int32_t r) noexcept {
    Fixed f;
    f.raw = r;
    return f;
  }
  static constexpr Fixed saturate(std::int64_t r) noexcept {
    return from_raw(r > std::numeric_limits<std::int32_t>::max()   ? std::numeric_limits<std::int32_t>::max()
                    : r < std::numeric_limits<std::int32_t>::min() ? std::numeric_limits<std::int32_t>::min()
                                                                   : static_cast<std::int32_t>(r));
  }
  // Configuration time only (uses floating point): round to nearest, saturate.
  static constexpr Fixed from_double(double v) noexcept {
    if (!(v == v)) return from_raw(0);
    const double s = v * static_cast<double>(kOne);
    if (s >= 2147483647.0) return from_raw(std::numeric_limits<std::int32_t>::max());
    if (s <= -2147483648.0) return from_raw(std::numeric_limits<std::int32_t>::min());
    return from_raw(static_cast<std::int32_t>(s < 0 ? s - 0.5 : s + 0.5));
  }
  constexpr double to_double() const noexcept { return static_cast<double>(raw) / static_cast<double>(kOne); }

  friend constexpr Fixed operator+(Fixed a, Fixed b) noexcept {
    return saturate(std::int64_t{a.raw} + b.raw);
  }
  friend constexpr Fixed operator-(Fixed a, Fixed b) noexcept {
    return saturate(std::int64_t{a.raw} - b.raw);
  }
  friend constexpr Fixed operator-(Fixed a) noexcept { return saturate(-std::int64_t{a.raw}); }
  friend constexpr Fixed operator*(Fixed a, Fixed b) noexcept {
    const std::int64_t p = std::int64_t{a.raw} * b.raw;
    return saturate((p + (std::int64_t{1} << (kFracBits - 1))) >> kFracBits);  // round half up
  }
  friend constexpr bool operator<(Fixed a, Fixed b) noexcept { return a.raw < b.raw; }
  friend constexpr bool operator>(Fixed a, Fixed b) noexcept { return a.raw > b.raw; }
  friend constexpr bool operator<=(Fixed a, Fixed b) noexcept { return a.raw <= b.raw; }
  friend constexpr bool operator>=(Fixed a, Fixed b) noexcept { return a.raw >= b.raw; }
  friend constexpr bool operator==(Fixed a, Fixed b) noexcept { return a.raw == b.raw; }
  friend constexpr bool operator!=(Fixed a, Fixed b) noexcept { return a.raw != b.raw; }
};

// Scalar traits used by the engine: constants, conversions, wide accumulators, the one division.
template <class S>
struct Arith {
  static_assert(std::is_floating_point<S>::value, "fuzzy scalar must be float, double or Fixed");
  using Wide = S;  // accumulators
  static constexpr bool kFloating = true;
  static constexpr S zero() noexcept { return S(0); }
  static constexpr S one() noexcept { return S(1); }
  static constexpr S from_double(double v) noexcept { return static_cast<S>(v); }
  static constexpr double to_double(S v) noexcept { return static_cast<double>(v); }
  static constexpr Wide wide(S v) noexcept { return v; }               // same scale as ratio's denominator
  static constexpr Wide wide_mul(S a, S b) noexcept { return a * b; }  // same scale as ratio's numerator
  static constexpr S ratio(Wide num, Wide den) noexcept { return num / den; }
  static constexpr S narrow_product(Wide p) noexcept { return p; }  // wide_mul scale back to S
  static constexpr Wide wide_int(long long n) noexcept { return static_cast<S>(n); }
  static constexpr S ratio_count(Wide sum, long long n) noexcept { return sum / static_cast<S>(n); }
};

template <>
struct Arith<Fixed> {
  using Wide = std::int64_t;
  static constexpr bool kFloating = false;
  static constexpr Fixed zero() noexcept { return Fixed::from_raw(0); }
  static constexpr Fixed one() noexcept { return Fixed::from_raw(static_cast<std::int32_t>(Fixed::kOne)); }
  static constexpr Fixed from_double(double v) noexcept { return Fixed::from_double(v); }
  static constexpr double to_double(Fixed v) noexcept { return v.to_double(); }
  static constexpr Wide wide(Fixed v) noexcept { return v.raw; }                                     // Q16.16
  static constexpr Wide wide_mul(Fixed a, Fixed b) noexcept { return std::int64_t{a.raw} * b.raw; }  // Q32.32
  // Q32.32 / Q16.16 -> Q16.16, rounded to nearest: the single integer division.
  static constexpr Fixed ratio(Wide num, Wide den) noexcept {
    if (den == 0) return zero();
    const bool neg = (num < 0) != (den < 0);
    const std::uint64_t n = static_cast<std::uint64_t>(num < 0 ? -num : num);
    const std::uint64_t d = static_cast<std::uint64_t>(den < 0 ? -den : den);
    const std::uint64_t q = (n + d / 2) / d;
    const std::int64_t r = q > 0x7fffffffULL ? 0x80000000LL : static_cast<std::int64_t>(q);
    return Fixed::saturate(neg ? -r : r);
  }
  static constexpr Fixed narrow_product(Wide p) noexcept {
    return Fixed::saturate((p + (std::int64_t{1} << 15)) >> 16);
  }
  static constexpr Wide wide_int(long long n) noexcept { return n; }
  static constexpr Fixed ratio_count(Wide sum_raw, long long n) noexcept {
    if (n == 0) return zero();
    const bool neg = sum_raw < 0;
    const std::uint64_t s = static_cast<std::uint64_t>(neg ? -sum_raw : sum_raw);
    const std::int64_t q =
        static_cast<std::int64_t>((s + static_cast<std::uint64_t>(n) / 2) / static_cast<std::uint64_t>(n));
    return Fixed::saturate(neg ? -q : q);
  }
};

template <class S>
constexpr S smin(S a, S b) noexcept {
  return b < a ? b : a;
}
template <class S>
constexpr S smax(S a, S b) noexcept {
  return a < b ? b : a;
}

}  // namespace fuzzyarm::fuzzy
