// C++ literals of fuzzy scalars, for the generated headers (header_writer.hpp, basis_header.hpp):
// exact (17 significant digits for floating point, the raw integer for Q16.16).
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>

#include "fuzzyarm/fuzzy/fixed.hpp"

namespace fuzzyarm::fuzzy {

namespace detail {
template <class S>
const char* scalar_name() {
  if (std::is_same<S, double>::value) return "double";
  if (std::is_same<S, float>::value) return "float";
  return "fuzzyarm::fuzzy::Fixed";
}
template <class S>
std::string lit(S v) {
  if constexpr (std::is_same<S, Fixed>::value) {
    return "S{" + std::to_string(v.raw) + "}";
  } else {
    const double d = static_cast<double>(v);
    if (std::isinf(d)) return d > 0 ? "S(HUGE_VAL)" : "S(-HUGE_VAL)";
    char buf[48];
    std::snprintf(buf, sizeof buf, "S(%.17g)", d);
    return buf;
  }
}
}  // namespace detail

}  // namespace fuzzyarm::fuzzy
