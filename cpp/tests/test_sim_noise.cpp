#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fuzzyarm/sim/noise.hpp>
#include <fuzzyarm/sim/random.hpp>
#include <vector>

#include "alloc_counter.hpp"

using fuzzyarm::sim::BandLimitedWhiteNoise;
using fuzzyarm::sim::NoiseChannel;
using fuzzyarm::sim::NormalSource;
using fuzzyarm::sim::Pcg64;
using fuzzyarm::sim::SplitMix64;

namespace {
constexpr int kSamples = 100000;

struct Moments {
  double mean = 0, var = 0;
};
Moments moments(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v;
  const double mean = s / double(x.size());
  double q = 0;
  for (double v : x) q += (v - mean) * (v - mean);
  return {mean, q / double(x.size() - 1)};
}
double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const Moments ma = moments(a), mb = moments(b);
  double c = 0;
  for (std::size_t i = 0; i < a.size(); ++i) c += (a[i] - ma.mean) * (b[i] - mb.mean);
  return c / double(a.size() - 1) / std::sqrt(ma.var * mb.var);
}
}  // namespace

TEST_CASE("SplitMix64 and PCG64 reproduce published / numpy-checked first outputs (regression)") {
  // SplitMix64 from state 0: the value published with the algorithm (Vigna's reference code).
  SplitMix64 sm(0);
  CHECK(sm.next() == 0xE220A8397B1DCDAFULL);
  // PCG64(seed 42, stream 3, substream 1): equal to numpy.random.PCG64 set to the same
  // (state, inc); tests/test_sim_noise.py re-checks this against numpy for many seeds.
  Pcg64 g(42, 3, 1);
  CHECK(g.increment().hi == 6U);
  CHECK(g.increment().lo == 3U);
  CHECK(g.next_u64() == 7945037634642276424ULL);
  CHECK(g.next_u64() == 17396502744037559875ULL);
  CHECK(g.next_u64() == 2040481369172503631ULL);
  CHECK(g.next_u64() == 11257003210093365570ULL);
}

TEST_CASE("128-bit helpers match known products") {
  using fuzzyarm::sim::mul64x64;
  const auto p = mul64x64(0xFFFFFFFFFFFFFFFFULL, 0xFFFFFFFFFFFFFFFFULL);  // (2^64-1)^2
  CHECK(p.hi == 0xFFFFFFFFFFFFFFFEULL);
  CHECK(p.lo == 1U);
  const auto q = mul64x64(0x100000000ULL, 0x100000000ULL);  // 2^64
  CHECK(q.hi == 1U);
  CHECK(q.lo == 0U);
}

TEST_CASE("same seed gives the same sequence, reseed restarts, different streams differ") {
  NormalSource a(7, 1, 2), b(7, 1, 2), c(7, 2, 2), d(7, 1, 3), e(8, 1, 2);
  std::vector<double> first;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.next();
    first.push_back(x);
    CHECK(x == b.next());
  }
  a.reseed(7, 1, 2);
  int equal_c = 0, equal_d = 0, equal_e = 0;
  for (int i = 0; i < 1000; ++i) {
    CHECK(a.next() == first[std::size_t(i)]);
    equal_c += c.next() == first[std::size_t(i)];
    equal_d += d.next() == first[std::size_t(i)];
    equal_e += e.next() == first[std::size_t(i)];
  }
  CHECK(equal_c == 0);
  CHECK(equal_d == 0);
  CHECK(equal_e == 0);
}

TEST_CASE("uniform and normal moments match their definitions within 4 standard errors") {
  Pcg64 g(2024);
  std::vector<double> u(kSamples);
  for (auto& x : u) {
    x = g.uniform();
    REQUIRE(x >= 0.0);
    REQUIRE(x < 1.0);
  }
  const Moments mu = moments(u);
  const double n = kSamples;
  CHECK(std::abs(mu.mean - 0.5) < 4.0 * std::sqrt(1.0 / 12.0 / n));
  // Var of the sample variance of U(0,1): (mu4 - sigma^4)/n = (1/80 - 1/144)/n.
  CHECK(std::abs(mu.var - 1.0 / 12.0) < 4.0 * std::sqrt((1.0 / 80.0 - 1.0 / 144.0) / n));

  NormalSource ns(99);
  std::vector<double> z(kSamples);
  double m3 = 0, m4 = 0;
  for (auto& x : z) {
    x = ns.next();
    m3 += x * x * x;
    m4 += x * x * x * x;
  }
  const Moments mz = moments(z);
  CHECK(std::abs(mz.mean) < 4.0 / std::sqrt(n));
  CHECK(std::abs(mz.var - 1.0) < 4.0 * std::sqrt(2.0 / n));
  CHECK(std::abs(m3 / n) < 4.0 * std::sqrt(15.0 / n));        // skewness 0, Var(z^3) = 15
  CHECK(std::abs(m4 / n - 3.0) < 4.0 * std::sqrt(96.0 / n));  // kurtosis 3, Var(z^4) = 105 - 9
  // Tail mass beyond 2 sigma: 2 (1 - Phi(2)) = 0.0455003.
  int tail = 0;
  for (double x : z) tail += std::abs(x) > 2.0;
  const double p = 0.04550026;
  CHECK(std::abs(tail / n - p) < 4.0 * std::sqrt(p * (1 - p) / n));
}

TEST_CASE("band-limited noise: variance = power / Tn, sigma per channel") {
  const double tn = 0.01;
  Eigen::Vector2d power(0.5, 2e-3);
  auto made = BandLimitedWhiteNoise<2>::from_power(tn, power, 5, 0);
  REQUIRE(made.ok());
  auto noise = *made;
  CHECK(noise.sigma()[0] == doctest::Approx(std::sqrt(50.0)));
  CHECK(noise.channel(1).power() == doctest::Approx(2e-3));
  std::vector<double> c0(kSamples), c1(kSamples);
  for (int k = 0; k < kSamples; ++k) {
    const Eigen::Vector2d v = noise.sample(k);
    c0[std::size_t(k)] = v[0];
    c1[std::size_t(k)] = v[1];
  }
  const double n = kSamples;
  for (int i = 0; i < 2; ++i) {
    const Moments m = moments(i == 0 ? c0 : c1);
    const double var = power[i] / tn;
    CHECK(std::abs(m.mean) < 4.0 * std::sqrt(var / n));
    CHECK(std::abs(m.var - var) < 4.0 * var * std::sqrt(2.0 / n));
  }
  CHECK(std::abs(correlation(c0, c1)) < 4.0 / std::sqrt(n));  // channels uncorrelated

  // sigma given directly (the project's 40 % rule).
  auto s = BandLimitedWhiteNoise<1>::from_sigma(0.001, Eigen::Matrix<double, 1, 1>(0.4 * 2.5), 11);
  REQUIRE(s.ok());
  std::vector<double> x(kSamples);
  for (int k = 0; k < kSamples; ++k) x[std::size_t(k)] = s->sample(k)[0];
  CHECK(std::abs(moments(x).var - 1.0) < 4.0 * std::sqrt(2.0 / n));
}

TEST_CASE("noise is held within each Tn interval and changes at the boundaries") {
  const double tn = 0.1;
  auto made = BandLimitedWhiteNoise<3>::from_sigma(tn, Eigen::Vector3d(1.0, 2.0, 0.5), 3, 4);
  REQUIRE(made.ok());
  auto noise = *made;
  const double dt = 0.001;  // simulator step, 100 steps per interval
  Eigen::Vector3d held = noise.value(0.0);
  int changes = 0;
  for (int step = 1; step <= 5000; ++step) {
    const double t = step * dt;
    const Eigen::Vector3d v = noise.value(t);
    const bool boundary = step % 100 == 0;
    if (boundary) {
      ++changes;
      for (int i = 0; i < 3; ++i) CHECK(v[i] != held[i]);
    } else {
      for (int i = 0; i < 3; ++i) CHECK(v[i] == held[i]);
    }
    held = v;
  }
  CHECK(changes == 50);
  // t = 3 * 0.1 (= 0.30000000000000004) and 0.3 are both in interval 3.
  CHECK(fuzzyarm::sim::noise_interval(3 * 0.1, tn) == 3);
  CHECK(fuzzyarm::sim::noise_interval(0.7, tn) == 7);
  CHECK(fuzzyarm::sim::noise_interval(0.0999, tn) == 0);
  CHECK(fuzzyarm::sim::noise_interval(-1.0, tn) == 0);
}

TEST_CASE("sample k depends only on (seed, stream, channel, k), not on the query pattern") {
  auto a = NoiseChannel<double>::make(0.01, 1.0, 21, 2, 1);
  auto b = NoiseChannel<double>::make(0.01, 1.0, 21, 2, 1);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  std::vector<double> seq;
  for (int k = 0; k < 200; ++k) seq.push_back(a->sample(k));
  CHECK(b->sample(150) == seq[150]);  // skipping ahead
  CHECK(b->sample(37) == seq[37]);    // going back replays
  CHECK(b->sample(199) == seq[199]);
  // Channel i of an N-channel noise is the same as a lone channel i.
  auto multi = BandLimitedWhiteNoise<2>::from_sigma(0.01, Eigen::Vector2d(3.0, 1.0), 21, 2);
  REQUIRE(multi.ok());
  CHECK(multi->sample(42)[1] == seq[42]);
  // Reseed gives a different sequence, and back.
  a->reseed(22, 2);
  CHECK(a->sample(0) != seq[0]);
  a->reseed(21, 2);
  CHECK(a->sample(0) == seq[0]);
  // Two simulation streams are uncorrelated.
  auto s1 = NoiseChannel<double>::make(0.01, 1.0, 21, 100, 0);
  auto s2 = NoiseChannel<double>::make(0.01, 1.0, 21, 101, 0);
  std::vector<double> x1(kSamples), x2(kSamples);
  for (int k = 0; k < kSamples; ++k) {
    x1[std::size_t(k)] = s1->sample(k);
    x2[std::size_t(k)] = s2->sample(k);
  }
  CHECK(std::abs(correlation(x1, x2)) < 4.0 / std::sqrt(double(kSamples)));
  // Lag-1 autocorrelation of the held sequence is 0 (white).
  std::vector<double> lag0(x1.begin(), x1.end() - 1), lag1(x1.begin() + 1, x1.end());
  CHECK(std::abs(correlation(lag0, lag1)) < 4.0 / std::sqrt(double(kSamples)));
}

TEST_CASE("noise validation names the bad value") {
  auto bad_tn = BandLimitedWhiteNoise<2>::from_sigma(0.0, Eigen::Vector2d(1, 1), 1);
  REQUIRE_FALSE(bad_tn.ok());
  CHECK(std::strcmp(bad_tn.error().message(), "noise sample time Tn is 0; it must be finite and > 0") == 0);
  auto bad_sigma = BandLimitedWhiteNoise<2>::from_sigma(0.1, Eigen::Vector2d(1, -0.5), 1);
  REQUIRE_FALSE(bad_sigma.ok());
  CHECK(std::strcmp(bad_sigma.error().message(),
                    "noise sigma of channel 1 is -0.5; it must be finite and >= 0") == 0);
  auto bad_power = BandLimitedWhiteNoise<2>::from_power(0.1, Eigen::Vector2d(std::nan(""), 1), 1);
  REQUIRE_FALSE(bad_power.ok());
  CHECK(std::strcmp(bad_power.error().message(),
                    "noise power of channel 0 is nan; it must be finite and >= 0") == 0);
  CHECK_FALSE(BandLimitedWhiteNoise<1>::from_sigma(INFINITY, Eigen::Matrix<double, 1, 1>(1.0), 1).ok());
}

TEST_CASE("noise per-sample calls are allocation-free, float works") {
  auto made =
      BandLimitedWhiteNoise<6, float>::from_sigma(0.01, Eigen::Matrix<double, 6, 1>::Constant(0.4), 1, 9);
  REQUIRE(made.ok());
  auto noise = *made;
  float acc = 0;
  fuzzyarm_test::AllocationGuard g;
  for (int step = 0; step < 10000; ++step) acc += noise.value(step * 1e-3).sum();
  noise.reseed(2, 9);
  acc += noise.sample(3).sum();
  acc += noise.sample(1).sum();  // backward replay
  CHECK(g.allocations() == 0);
  CHECK(std::isfinite(acc));
}
