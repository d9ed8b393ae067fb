// Fuzzy basis functions (Wang and Mendel, 1992): the paper's eqs. 27-28 read as a linear expansion,
//
//   zeta_r(x) = prod_k mu_{k, j_k(r)}(x_k) / sum_r' prod_k mu_{k, j_k(r')}(x_k)      (eq. 28)
//   y_i(x)    = theta_i^T zeta(x)                                                   (eq. 27)
//
// with one rule per cell of a grid of triangular sets on each input, and one consequent theta_i,r
// per rule and output. With the antecedents fixed, y is linear in theta: theta can be fitted by
// least squares (fuzzyarm.estimate) or adapted online.
//
// The sets of input k are a uniform triangular partition of [low_k, high_k] with terms_k >= 2
// peaks, low_k + j (high_k - low_k) / (terms_k - 1): at any x_k at most two sets are nonzero, and
// their degrees are 1 - f and f. So at most 2^d of the prod(terms_k) rules fire, and only those
// are visited. Degrees summing to one per input makes the denominator of eq. 28 exactly
// prod_k 1 = 1, so it is not computed (in Q16.16 the per-input pair still sums to exactly one;
// the products round to nearest). Inputs outside their range are clamped to it (the end sets are
// shoulders), which is documented and reported by basis_clamps.
//
// BasisView<S> owns nothing and allocates nothing (a constexpr view over static arrays can run
// in firmware); BasisExpansion<S> is the host container that validates a configuration once and
// owns the tables. Every per-step function is noexcept and allocation-free.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "fuzzyarm/core/result.hpp"
#include "fuzzyarm/fuzzy/fixed.hpp"

namespace fuzzyarm::fuzzy {

inline constexpr int kMaxBasisInputs = 6;
inline constexpr int kMaxBasisFiring = 1 << kMaxBasisInputs;  // 2^d rules fire at most
inline constexpr int kMaxBasisTerms = 64;                     // sets per input
inline constexpr int kMaxBasisOutputs = 16;
inline constexpr long kMaxBasisRules = 1L << 20;

// One input's grid, as configured (double: configuration time only).
struct BasisAxis {
  double low = -1.0;
  double high = 1.0;
  int terms = 5;
};

template <class S>
struct BasisView {
  std::int32_t n_in;
  std::int32_t n_out;
  std::int32_t n_rules;
  const S* low;                // n_in
  const S* high;               // n_in
  const S* inv_step;           // n_in: (terms - 1) / (high - low)
  const std::int32_t* terms;   // n_in
  const std::int32_t* stride;  // n_in: rule index = sum_k j_k stride_k (input 0 varies slowest)
  const S* theta;              // n_out x n_rules, row-major
};

// The rules that fire at x and their activations zeta (eq. 28), in rule-index order of the
// visit; returns how many (1..2^n_in). rule and zeta hold at least kMaxBasisFiring entries.
// x must be finite (the controllers reject non-finite samples before any fuzzy term).
template <class S>
int basis_activations(const BasisView<S>& v, const S* x, std::int32_t* rule, S* zeta) noexcept {
  using A = Arith<S>;
  int count = 1;
  rule[0] = 0;
  zeta[0] = A::one();
  for (int k = 0; k < v.n_in; ++k) {
    S xk = x[k] < v.low[k] ? v.low[k] : (v.high[k] < x[k] ? v.high[k] : x[k]);
    S u = (xk - v.low[k]) * v.inv_step[k];
    std::int32_t j;
    S f;
    if constexpr (A::kFloating) {
      j = static_cast<std::int32_t>(u);  // u >= 0: truncation is floor
      if (j > v.terms[k] - 2) j = v.terms[k] - 2;
      f = u - static_cast<S>(j);
      if (f > A::one()) f = A::one();  // rounding of (high - low) * inv_step
    } else {
      j = u.raw >> Fixed::kFracBits;
      if (j > v.terms[k] - 2) j = v.terms[k] - 2;
      f = Fixed::saturate(std::int64_t{u.raw} - (std::int64_t{j} << Fixed::kFracBits));
      if (A::one() < f) f = A::one();
    }
    const S g = A::one() - f;
    const std::int32_t base = j * v.stride[k], next = base + v.stride[k];
    // Both sets nonzero: every rule so far splits in two; otherwise the one nonzero set.
    if (A::zero() < f && A::zero() < g) {
      for (int r = 0; r < count; ++r) {
        rule[count + r] = rule[r] + next;
        zeta[count + r] = zeta[r] * f;
        rule[r] += base;
        zeta[r] = zeta[r] * g;
      }
      count *= 2;
    } else {
      const std::int32_t offset = A::zero() < f ? next : base;
      for (int r = 0; r < count; ++r) rule[r] += offset;
    }
  }
  return count;
}

// y_i = sum over the firing rules of theta_i,r zeta_r (eq. 27) from basis_activations' output;
// out holds n_out values. Q16.16 accumulates in Q32.32 and rounds once.
template <class S>
void basis_weighted_sum(const BasisView<S>& v, const std::int32_t* rule, const S* zeta, int count,
                        S* out) noexcept {
  using A = Arith<S>;
  for (int i = 0; i < v.n_out; ++i) {
    const S* row = v.theta + static_cast<long>(i) * v.n_rules;
    typename A::Wide acc = typename A::Wide{};
    for (int r = 0; r < count; ++r) acc += A::wide_mul(row[rule[r]], zeta[r]);
    out[i] = A::narrow_product(acc);
  }
}

// y = Theta zeta(x) (eq. 27), out holds n_out values.
template <class S>
void basis_evaluate(const BasisView<S>& v, const S* x, S* out) noexcept {
  std::int32_t rule[kMaxBasisFiring];
  S zeta[kMaxBasisFiring];
  basis_weighted_sum(v, rule, zeta, basis_activations(v, x, rule, zeta), out);
}

// Whether any input lies outside its grid's range (and so was clamped to it).
template <class S>
bool basis_clamps(const BasisView<S>& v, const S* x) noexcept {
  for (int k = 0; k < v.n_in; ++k)
    if (x[k] < v.low[k] || v.high[k] < x[k]) return true;
  return false;
}

// The host container: validated once by make, then a view. Copies keep their own tables.
template <class S>
class BasisExpansion {
 public:
  // Grids (one per input) and the output count; theta starts at zero.
  static Result<BasisExpansion> make(const BasisAxis* axes, int num_inputs, int num_outputs) {
    if (num_inputs < 1 || num_inputs > kMaxBasisInputs)
      return Error::make(ErrorKind::limit_exceeded, "basis: num_inputs is ", num_inputs, "; must be in [1, ",
                         kMaxBasisInputs, "]");
    if (num_outputs < 1 || num_outputs > kMaxBasisOutputs)
      return Error::make(ErrorKind::limit_exceeded, "basis: num_outputs is ", num_outputs,
                         "; must be in [1, ", kMaxBasisOutputs, "]");
    BasisExpansion b;
    b.n_in_ = num_inputs;
    b.n_out_ = num_outputs;
    long rules = 1;
    for (int k = num_inputs - 1; k >= 0; --k) {
      const BasisAxis& a = axes[k];
      if (a.terms < 2 || a.terms > kMaxBasisTerms)
        return Error::make(ErrorKind::limit_exceeded, "basis: input ", k, " has terms = ", a.terms,
                           "; must be in [2, ", kMaxBasisTerms, "]");
      if (!(std::isfinite(a.low) && std::isfinite(a.high) && a.low < a.high))
        return Error::make(ErrorKind::invalid_value, "basis: input ", k, " range is [", a.low, ", ", a.high,
                           "]; must be finite with low < high");
      const double inv = (a.terms - 1) / (a.high - a.low);
      if constexpr (!Arith<S>::kFloating) {
        // Q16.16 holds |v| < 32768 and steps of 2^-16: the range and 1/step must fit with margin.
        if (std::fabs(a.low) > 30000.0 || std::fabs(a.high) > 30000.0 || (a.high - a.low) > 30000.0 ||
            inv > 30000.0 || inv < 1.0 / 4096.0)
          return Error::make(
              ErrorKind::invalid_value, "basis: input ", k, " range [", a.low, ", ", a.high, "] with ",
              a.terms, " terms does not fit Q16.16 (|bounds|, width and 1/step must be in [2^-12, 30000])");
      }
      b.low_[k] = Arith<S>::from_double(a.low);
      b.high_[k] = Arith<S>::from_double(a.high);
      b.inv_step_[k] = Arith<S>::from_double(inv);
      b.terms_[k] = a.terms;
      b.stride_[k] = static_cast<std::int32_t>(rules);
      b.axes_[k] = a;
      rules *= a.terms;
      if (rules > kMaxBasisRules)
        return Error::make(ErrorKind::limit_exceeded, "basis: the grid has more than ", kMaxBasisRules,
                           " rules (input ", k, " onward)");
    }
    b.n_rules_ = static_cast<std::int32_t>(rules);
    b.theta_.assign(static_cast<std::size_t>(rules) * num_outputs, Arith<S>::zero());
    return b;
  }

  BasisView<S> view() const noexcept {
    return BasisView<S>{n_in_,         n_out_,         n_rules_,
                        low_.data(),   high_.data(),   inv_step_.data(),
                        terms_.data(), stride_.data(), theta_.data()};
  }
  int num_inputs() const noexcept { return n_in_; }
  int num_outputs() const noexcept { return n_out_; }
  int num_rules() const noexcept { return n_rules_; }
  const BasisAxis& axis(int k) const noexcept { return axes_[k]; }

  // theta as n_out x n_rules, row-major. Setting it is configuration (or an adaptation step that
  // writes in place through theta_data, which allocates nothing).
  const std::vector<S>& theta() const noexcept { return theta_; }
  S* theta_data() noexcept { return theta_.data(); }
  Status set_theta(const double* values, long count) {
    if (count != static_cast<long>(theta_.size()))
      return Error::make(ErrorKind::size_mismatch, "basis: theta has ", count, " values; the grid needs ",
                         static_cast<long>(theta_.size()), " (outputs x rules)");
    for (long i = 0; i < count; ++i) {
      if (!std::isfinite(values[i]))
        return Error::make(ErrorKind::invalid_value, "basis: theta[", i, "] is ", values[i],
                           "; must be finite");
      if constexpr (!Arith<S>::kFloating)
        if (std::fabs(values[i]) > 32767.0)
          return Error::make(ErrorKind::limit_exceeded, "basis: theta[", i, "] is ", values[i],
                             "; beyond the Q16.16 range");
    }
    for (long i = 0; i < count; ++i) theta_[static_cast<std::size_t>(i)] = Arith<S>::from_double(values[i]);
    return Status::success();
  }

  int activations(const S* x, std::int32_t* rule, S* zeta) const noexcept {
    return basis_activations(view(), x, rule, zeta);
  }
  void evaluate(const S* x, S* out) const noexcept { basis_evaluate(view(), x, out); }
  bool clamps(const S* x) const noexcept { return basis_clamps(view(), x); }

 private:
  std::int32_t n_in_ = 0, n_out_ = 0, n_rules_ = 0;
  std::array<S, kMaxBasisInputs> low_{}, high_{}, inv_step_{};
  std::array<std::int32_t, kMaxBasisInputs> terms_{}, stride_{};
  std::array<BasisAxis, kMaxBasisInputs> axes_{};
  std::vector<S> theta_;
};

}  // namespace fuzzyarm::fuzzy
