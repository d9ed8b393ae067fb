// fuzzy/basis.hpp: the fuzzy basis-function expansion (eqs. 27-28) in double, float and Q16.16;
// validation, the partition of unity, the firing-rule visit and allocation-free evaluation.
#include <doctest/doctest.h>

#include <cmath>
#include <fuzzyarm/fuzzy/basis.hpp>
#include <string>
#include <vector>

#include "alloc_counter.hpp"

using fuzzyarm::fuzzy::Arith;
using fuzzyarm::fuzzy::BasisAxis;
using fuzzyarm::fuzzy::BasisExpansion;
using fuzzyarm::fuzzy::Fixed;
using fuzzyarm::fuzzy::kMaxBasisFiring;

namespace {
const BasisAxis kAxes[3] = {{-1.0, 1.0, 5}, {-2.0, 2.0, 5}, {-3.0, 3.0, 5}};

// theta_r = the rule index: y(x) is then the activation-weighted mean rule index.
std::vector<double> index_theta(int rules) {
  std::vector<double> t(static_cast<std::size_t>(rules));
  for (int r = 0; r < rules; ++r) t[static_cast<std::size_t>(r)] = r;
  return t;
}
}  // namespace

TEST_CASE_TEMPLATE("fuzzy basis: activations are a partition of unity over at most 2^d firing rules", S,
                   double, float, Fixed) {
  using A = Arith<S>;
  auto made = BasisExpansion<S>::make(kAxes, 3, 1);
  REQUIRE(made.ok());
  const BasisExpansion<S>& b = made.value();
  CHECK(b.num_rules() == 125);
  const double tolerance = A::kFloating ? 1e-6 : 4e-4;
  for (int i = 0; i < 200; ++i) {
    const double xd[3] = {-1.2 + 0.0123 * i, 2.1 - 0.021 * i, -3.0 + 0.03 * i};
    S x[3];
    for (int k = 0; k < 3; ++k) x[k] = A::from_double(xd[k]);
    std::int32_t rule[kMaxBasisFiring];
    S zeta[kMaxBasisFiring];
    const int count = b.activations(x, rule, zeta);
    REQUIRE(count >= 1);
    REQUIRE(count <= 8);
    double sum = 0;
    for (int r = 0; r < count; ++r) {
      CHECK(rule[r] >= 0);
      CHECK(rule[r] < 125);
      // A product of two small Q16.16 degrees may round to zero; in floating point none is zero.
      CHECK(A::to_double(zeta[r]) >= (A::kFloating ? 1e-300 : 0.0));
      sum += A::to_double(zeta[r]);
    }
    CHECK(sum == doctest::Approx(1.0).epsilon(tolerance));
  }
  // On a grid point exactly one rule fires: peaks (0.5, 0, -1) are sets 3, 2, 0 of grids whose
  // steps (0.5, 1, 2) are exact in every scalar type.
  const BasisAxis exact_axes[3] = {{-1.0, 1.0, 5}, {-2.0, 2.0, 5}, {-1.0, 3.0, 3}};
  auto exact = BasisExpansion<S>::make(exact_axes, 3, 1);
  REQUIRE(exact.ok());
  const S on_grid[3] = {A::from_double(0.5), A::from_double(0.0), A::from_double(-1.0)};
  std::int32_t rule[kMaxBasisFiring];
  S zeta[kMaxBasisFiring];
  REQUIRE(exact->activations(on_grid, rule, zeta) == 1);
  CHECK(rule[0] == 3 * 15 + 2 * 3 + 0);  // input 0 varies slowest
  CHECK(A::to_double(zeta[0]) == 1.0);
}

TEST_CASE_TEMPLATE("fuzzy basis: evaluation interpolates the consequents and allocates nothing", S, double,
                   float, Fixed) {
  using A = Arith<S>;
  auto made = BasisExpansion<S>::make(kAxes, 3, 2);
  REQUIRE(made.ok());
  BasisExpansion<S> b = made.value();
  std::vector<double> theta = index_theta(125);
  for (int r = 0; r < 125; ++r) theta.push_back(1.0);  // second output: the constant 1
  REQUIRE(b.set_theta(theta.data(), static_cast<long>(theta.size())).ok());
  // Multilinear interpolation of an affine function of the grid indices is exact: with
  // theta_r = 25 j0 + 5 j1 + j2, y = 25 u0 + 5 u1 + u2 (u: position in grid steps).
  const double xd[3] = {0.3, -0.7, 1.1};
  S x[3];
  for (int k = 0; k < 3; ++k) x[k] = A::from_double(xd[k]);
  const double expected = 25 * (0.3 + 1) * 2 + 5 * (-0.7 + 2) * 1 + (1.1 + 3) * (4.0 / 6.0);
  S y[2];
  fuzzyarm_test::AllocationGuard guard;
  for (int i = 0; i < 1000; ++i) b.evaluate(x, y);
  CHECK(guard.allocations() == 0);
  CHECK(A::to_double(y[0]) == doctest::Approx(expected).epsilon(A::kFloating ? 1e-6 : 1e-3));
  CHECK(A::to_double(y[1]) == doctest::Approx(1.0).epsilon(A::kFloating ? 1e-6 : 1e-3));
  // Outside the range the inputs are clamped: the corner rule, alone.
  const S far[3] = {A::from_double(9.0), A::from_double(-9.0), A::from_double(9.0)};
  CHECK(b.clamps(far));
  CHECK_FALSE(b.clamps(x));
  b.evaluate(far, y);
  CHECK(A::to_double(y[0]) == doctest::Approx(4 * 25 + 0 * 5 + 4).epsilon(1e-6));
}

TEST_CASE("fuzzy basis: a bad configuration is an error naming the value") {
  const auto message = [](const BasisAxis* axes, int n, int outputs) {
    auto r = BasisExpansion<double>::make(axes, n, outputs);
    return r.ok() ? std::string("ok") : std::string(r.error().message());
  };
  const BasisAxis one_term[1] = {{-1.0, 1.0, 1}};
  const BasisAxis reversed[1] = {{1.0, -1.0, 3}};
  CHECK(message(one_term, 1, 1) == "basis: input 0 has terms = 1; must be in [2, 64]");
  CHECK(message(reversed, 1, 1) == "basis: input 0 range is [1, -1]; must be finite with low < high");
  CHECK(message(kAxes, 0, 1) == "basis: num_inputs is 0; must be in [1, 6]");
  CHECK(message(kAxes, 3, 0) == "basis: num_outputs is 0; must be in [1, 16]");
  const BasisAxis wide[1] = {{-40000.0, 40000.0, 3}};
  CHECK(BasisExpansion<double>::make(wide, 1, 1).ok());
  auto fixed = BasisExpansion<Fixed>::make(wide, 1, 1);
  REQUIRE_FALSE(fixed.ok());
  CHECK(std::string(fixed.error().message()).find("does not fit Q16.16") != std::string::npos);
  auto b = BasisExpansion<double>::make(kAxes, 3, 1);
  REQUIRE(b.ok());
  const double short_theta[2] = {0, 0};
  CHECK(std::string(b->set_theta(short_theta, 2).error().message()) ==
        "basis: theta has 2 values; the grid needs 125 (outputs x rules)");
}
