// Membership functions (paper, "Fuzzy Logic Theory": triangular, trapezoidal, bell, Gaussian)
// plus MATLAB's gauss2mf, sigmf, smf, zmf, pimf, and Sugeno consequents (constant, linear).
// Formulas and parameter order follow MATLAB's Fuzzy Logic Toolbox:
//   trimf [a b c], trapmf [a b c d], gbellmf [a b c] = 1/(1+|(x-c)/a|^(2b)),
//   gaussmf [sigma c], gauss2mf [s1 c1 s2 c2], sigmf [a c] = 1/(1+exp(-a(x-c))),
//   smf [a b], zmf [a b], pimf [a b c d] = smf(a,b)*zmf(c,d),
//   dsigmf [a1 c1 a2 c2] = |sigmf(a1,c1) - sigmf(a2,c2)| (fuzzylite's SigmoidDifference; for
//   MATLAB's intended use, same-sign slopes and c1 < c2, the difference is >= 0 and they agree),
//   psigmf [a1 c1 a2 c2] = sigmf(a1,c1)*sigmf(a2,c2),
//   linsmf [a b] (0 below a, linear to 1 at b; a = b: a crisp step up at a),
//   linzmf [a b] (1 below a, linear to 0 at b; a = b: a crisp step down at a),
//   constant [z], linear [c_1 ... c_n c_0] (z = sum c_i x_i + c_0).
// New kinds go at the end: generated headers store the kind's number.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace fuzzyarm::fuzzy {

enum class Mf : std::uint8_t {
  trimf,
  trapmf,
  gbellmf,
  gaussmf,
  gauss2mf,
  sigmf,
  smf,
  zmf,
  pimf,
  constant,
  linear,
  dsigmf,
  psigmf,
  linsmf,
  linzmf
};
constexpr int kMfKinds = 15;

inline const char* mf_name(Mf k) noexcept {
  constexpr const char* names[kMfKinds] = {"trimf",  "trapmf", "gbellmf", "gaussmf", "gauss2mf",
                                           "sigmf",  "smf",    "zmf",     "pimf",    "constant",
                                           "linear", "dsigmf", "psigmf",  "linsmf",  "linzmf"};
  const int i = static_cast<int>(k);
  return i >= 0 && i < kMfKinds ? names[i] : "?";
}
inline bool mf_from_name(const char* s, Mf* out) noexcept {
  for (int i = 0; i < kMfKinds; ++i)
    if (std::strcmp(s, mf_name(static_cast<Mf>(i))) == 0) {
      *out = static_cast<Mf>(i);
      return true;
    }
  return false;
}
// Number of parameters; linear needs n_inputs + 1.
constexpr int mf_param_count(Mf k, int n_inputs) noexcept {
  switch (k) {
    case Mf::trimf:
      return 3;
    case Mf::trapmf:
      return 4;
    case Mf::gbellmf:
      return 3;
    case Mf::gaussmf:
      return 2;
    case Mf::gauss2mf:
      return 4;
    case Mf::sigmf:
      return 2;
    case Mf::smf:
      return 2;
    case Mf::zmf:
      return 2;
    case Mf::pimf:
      return 4;
    case Mf::constant:
      return 1;
    case Mf::linear:
      return n_inputs + 1;
    case Mf::dsigmf:
    case Mf::psigmf:
      return 4;
    case Mf::linsmf:
    case Mf::linzmf:
      return 2;
  }
  return 0;
}
// Piecewise linear: fuzzified from compiled reciprocals, so fixed point takes them as inputs.
constexpr bool mf_piecewise_linear(Mf k) noexcept {
  return k == Mf::trimf || k == Mf::trapmf || k == Mf::linsmf || k == Mf::linzmf;
}
// A bounded trapezoid (triangle included): the closed-form paths of exact integration
// (implied_trapezoid, pl_line) take these output terms; every other output term is integrated
// by quadrature between its breakpoints, exactly for the other piecewise-linear ones.
constexpr bool mf_trapezoid(Mf k) noexcept {
  return k == Mf::trimf || k == Mf::trapmf;
}

namespace detail {
template <class T>
T smf_(T x, T a, T b) {
  if (x <= a) return T(0);
  if (x >= b) return T(1);
  const T m = (a + b) / T(2);
  if (x <= m) {
    const T u = (x - a) / (b - a);
    return T(2) * u * u;
  }
  const T u = (x - b) / (b - a);
  return T(1) - T(2) * u * u;
}
template <class T>
T zmf_(T x, T a, T b) {
  if (x <= a) return T(1);
  if (x >= b) return T(0);
  const T m = (a + b) / T(2);
  if (x <= m) {
    const T u = (x - a) / (b - a);
    return T(1) - T(2) * u * u;
  }
  const T u = (x - b) / (b - a);
  return T(2) * u * u;
}
}  // namespace detail

// Floating-point evaluation of a membership function (not for constant/linear).
namespace detail {
template <class T>
T sigmoid_(T x, T a, T c) noexcept {
  return T(1) / (T(1) + std::exp(-a * (x - c)));
}
}  // namespace detail

template <class T>
T mf_eval(Mf k, const T* p, T x) noexcept {
  using std::exp;
  using std::fabs;
  using std::pow;
  switch (k) {
    case Mf::trimf: {
      const T a = p[0], b = p[1], c = p[2];
      if (x == b) return T(1);
      if (a < x && x < b) return (x - a) / (b - a);
      if (b < x && x < c) return (c - x) / (c - b);
      return T(0);
    }
    case Mf::trapmf: {
      const T a = p[0], b = p[1], c = p[2], d = p[3];
      T y1 = x >= b ? T(1) : (a < x ? (x - a) / (b - a) : T(0));
      T y2 = x <= c ? T(1) : (x < d ? (d - x) / (d - c) : T(0));
      return y1 < y2 ? y1 : y2;
    }
    case Mf::gbellmf: {
      const T u = fabs((x - p[2]) / p[0]);
      return T(1) / (T(1) + pow(u, T(2) * p[1]));
    }
    case Mf::gaussmf: {
      const T u = (x - p[1]) / p[0];
      return exp(-u * u / T(2));
    }
    case Mf::gauss2mf: {
      T y1 = T(1), y2 = T(1);
      if (x < p[1]) {
        const T u = (x - p[1]) / p[0];
        y1 = exp(-u * u / T(2));
      }
      if (x > p[3]) {
        const T u = (x - p[3]) / p[2];
        y2 = exp(-u * u / T(2));
      }
      return y1 * y2;
    }
    case Mf::sigmf:
      return T(1) / (T(1) + exp(-p[0] * (x - p[1])));
    case Mf::smf:
      return detail::smf_(x, p[0], p[1]);
    case Mf::zmf:
      return detail::zmf_(x, p[0], p[1]);
    case Mf::pimf:
      return detail::smf_(x, p[0], p[1]) * detail::zmf_(x, p[2], p[3]);
    case Mf::dsigmf:
      return fabs(detail::sigmoid_(x, p[0], p[1]) - detail::sigmoid_(x, p[2], p[3]));
    case Mf::psigmf:
      return detail::sigmoid_(x, p[0], p[1]) * detail::sigmoid_(x, p[2], p[3]);
    case Mf::linsmf:
      return x < p[0] ? T(0) : (x >= p[1] ? T(1) : (x - p[0]) / (p[1] - p[0]));
    case Mf::linzmf:
      return x < p[0] ? T(1) : (x >= p[1] ? T(0) : (p[1] - x) / (p[1] - p[0]));
    case Mf::constant:
    case Mf::linear:
      return T(0);
  }
  return T(0);
}

// Closed interval outside which the function is exactly 0 ([-inf, inf] if never 0).
template <class T>
void mf_support(Mf k, const T* p, T* lo, T* hi) noexcept {
  const T inf = T(HUGE_VAL);
  *lo = -inf;
  *hi = inf;
  switch (k) {
    case Mf::trimf:
      *lo = p[0];
      *hi = p[2];
      break;
    case Mf::trapmf:
      *lo = p[0];
      *hi = p[3];
      break;
    case Mf::smf:
      *lo = p[0];
      break;
    case Mf::zmf:
      *hi = p[1];
      break;
    case Mf::pimf:
      *lo = p[0];
      *hi = p[3];
      break;
    case Mf::linsmf:
      *lo = p[0];
      break;
    case Mf::linzmf:
      *hi = p[1];
      break;
    default:
      break;
  }
}

// Points where the function's formula changes (vertices, centres, inflections). Returns count (<= 6).
template <class T>
int mf_breakpoints(Mf k, const T* p, T* out) noexcept {
  switch (k) {
    case Mf::trimf:
      out[0] = p[0];
      out[1] = p[1];
      out[2] = p[2];
      return 3;
    case Mf::trapmf:
      out[0] = p[0];
      out[1] = p[1];
      out[2] = p[2];
      out[3] = p[3];
      return 4;
    case Mf::gbellmf:
      out[0] = p[2] - p[0];
      out[1] = p[2];
      out[2] = p[2] + p[0];
      return 3;
    case Mf::gaussmf:
      out[0] = p[1];
      return 1;
    case Mf::gauss2mf:
      out[0] = p[1];
      out[1] = p[3];
      return 2;
    case Mf::sigmf:
      out[0] = p[1];
      return 1;
    case Mf::smf:
    case Mf::zmf:
      out[0] = p[0];
      out[1] = (p[0] + p[1]) / T(2);
      out[2] = p[1];
      return 3;
    case Mf::pimf:
      out[0] = p[0];
      out[1] = (p[0] + p[1]) / T(2);
      out[2] = p[1];
      out[3] = p[2];
      out[4] = (p[2] + p[3]) / T(2);
      out[5] = p[3];
      return 6;
    case Mf::dsigmf:
    case Mf::psigmf: {
      out[0] = p[1];
      out[1] = p[3];
      // dsigmf: |f1 - f2| has a kink where f1 = f2, i.e. a1 (x - c1) = a2 (x - c2).
      if (k == Mf::dsigmf && p[0] != p[2]) {
        out[2] = (p[0] * p[1] - p[2] * p[3]) / (p[0] - p[2]);
        return 3;
      }
      return 2;
    }
    case Mf::linsmf:
    case Mf::linzmf:
      out[0] = p[0];
      out[1] = p[1];
      return 2;
    default:
      return 0;
  }
}

// Points x where mu(x) == L for 0 < L < 1, solved analytically (<= 4 points); dsigmf and psigmf
// by Newton's method (<= 2 points). For gauss2mf with c1 > c2 the product region is not solved
// (it is smooth; quadrature handles it).
template <class T>
int mf_level_crossings(Mf k, const T* p, T L, T* out) noexcept {
  using std::log;
  using std::pow;
  using std::sqrt;
  if (!(L > T(0) && L < T(1))) return 0;
  int n = 0;
  switch (k) {
    case Mf::trimf:
      if (p[1] > p[0]) out[n++] = p[0] + L * (p[1] - p[0]);
      if (p[2] > p[1]) out[n++] = p[2] - L * (p[2] - p[1]);
      return n;
    case Mf::trapmf:
      if (p[1] > p[0]) out[n++] = p[0] + L * (p[1] - p[0]);
      if (p[3] > p[2]) out[n++] = p[3] - L * (p[3] - p[2]);
      return n;
    case Mf::gbellmf: {
      const T r = pow(T(1) / L - T(1), T(1) / (T(2) * p[1])) * std::fabs(p[0]);
      out[n++] = p[2] - r;
      out[n++] = p[2] + r;
      return n;
    }
    case Mf::gaussmf: {
      const T r = std::fabs(p[0]) * sqrt(-T(2) * log(L));
      out[n++] = p[1] - r;
      out[n++] = p[1] + r;
      return n;
    }
    case Mf::gauss2mf: {
      const T r = sqrt(-T(2) * log(L));
      out[n++] = p[1] - std::fabs(p[0]) * r;
      out[n++] = p[3] + std::fabs(p[2]) * r;
      return n;
    }
    case Mf::sigmf:
      if (p[0] != T(0)) out[n++] = p[1] - log(T(1) / L - T(1)) / p[0];
      return n;
    case Mf::smf:
      out[n++] = L <= T(0.5) ? p[0] + (p[1] - p[0]) * sqrt(L / T(2))
                             : p[1] - (p[1] - p[0]) * sqrt((T(1) - L) / T(2));
      return n;
    case Mf::zmf:
      out[n++] = L >= T(0.5) ? p[0] + (p[1] - p[0]) * sqrt((T(1) - L) / T(2))
                             : p[1] - (p[1] - p[0]) * sqrt(L / T(2));
      return n;
    case Mf::pimf:  // each side separately (exact where the other factor is 1)
      out[n++] = L <= T(0.5) ? p[0] + (p[1] - p[0]) * sqrt(L / T(2))
                             : p[1] - (p[1] - p[0]) * sqrt((T(1) - L) / T(2));
      out[n++] = L >= T(0.5) ? p[2] + (p[3] - p[2]) * sqrt((T(1) - L) / T(2))
                             : p[3] - (p[3] - p[2]) * sqrt(L / T(2));
      return n;
    case Mf::dsigmf:
    case Mf::psigmf: {
      // No closed form: Newton from each sigmoid's own crossing (f1 = L; f2 = L for the product,
      // f2 = 1 - L for the difference). A point that does not converge is dropped; the kink is
      // then left to the quadrature. A breakpoint only splits an interval, so a point that is not
      // a crossing would not change the integral either.
      const T logit = log(T(1) / L - T(1));
      const T guesses[2] = {p[1] - logit / p[0], k == Mf::psigmf ? p[3] - logit / p[2] : p[3] + logit / p[2]};
      for (T x : guesses) {
        for (int it = 0; it < 30 && std::isfinite(x); ++it) {
          const T s1 = detail::sigmoid_(x, p[0], p[1]);
          const T s2 = detail::sigmoid_(x, p[2], p[3]);
          const T d1 = p[0] * s1 * (T(1) - s1);
          const T d2 = p[2] * s2 * (T(1) - s2);
          const T f = k == Mf::psigmf ? s1 * s2 : std::fabs(s1 - s2);
          const T df = k == Mf::psigmf ? d1 * s2 + s1 * d2 : (s1 >= s2 ? d1 - d2 : d2 - d1);
          if (std::fabs(f - L) <= T(8) * std::numeric_limits<T>::epsilon()) {
            out[n++] = x;
            break;
          }
          if (df == T(0)) break;
          x -= (f - L) / df;
        }
      }
      return n;
    }
    case Mf::linsmf:
      if (p[1] > p[0]) out[n++] = p[0] + L * (p[1] - p[0]);
      return n;
    case Mf::linzmf:
      if (p[1] > p[0]) out[n++] = p[1] - L * (p[1] - p[0]);
      return n;
    default:
      return 0;
  }
}

}  // namespace fuzzyarm::fuzzy
