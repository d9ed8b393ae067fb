// Deterministic, seeded, platform-independent random numbers for the simulator.
//
// Why not <random>: std::normal_distribution (and the uniform real distributions)
// are implementation-defined, so libstdc++, libc++ and MSVC give different
// samples for the same engine. Results must reproduce bit for bit across
// machines and threads, so everything here is written out explicitly.
//
// Generator: PCG64 = PCG XSL-RR 128/64 (M. E. O'Neill, "PCG: A family of simple
// fast space-efficient statistically good algorithms for random number
// generation", HMC-CS-2014-0905), the same variant and multiplier as numpy's
// `np.random.PCG64`, so numpy is an independent oracle for the raw stream:
//   state <- state * M + inc             (mod 2^128, M = 0x2360ED051FC65DA4'4385DF649FCCF645)
//   out    = rotr64(hi(state) ^ lo(state), hi(state) >> 58)   (from the advanced state)
// The 128-bit arithmetic is written with 64-bit halves (no __int128), so any
// C++17 compiler gives the same bits.
//
// Seeding for (seed, stream, substream):
//   k0, k1, k2, ... = SplitMix64 sequence started at
//                     x0 = seed ^ mix64(stream ^ 0x9E3779B97F4A7C15) ^ mix64(~substream)
//   initstate = (k0 << 64) | k1
//   inc       = ((stream << 64 | substream) << 1) | 1        (odd: selects the LCG stream)
//   state = 0; step; state += initstate; step                  (O'Neill's pcg_srandom)
// Distinct (stream, substream) pairs (stream < 2^63) get distinct increments
// *and* decorrelated starting states. The simulator uses stream = simulation
// index and substream = channel (joint) index.
//
// Uniform:  u = (out >> 11) * 2^-53, in [0, 1), exact (53 random bits).
// Normal:   Marsaglia's polar method (Marsaglia & Bray 1964): draw
//           v1 = 2 u1 - 1, v2 = 2 u2 - 1 until 0 < s = v1^2 + v2^2 < 1, then
//           m = sqrt(-2 ln(s) / s) and return v1 m now, v2 m on the next call.
//           Only +, *, sqrt (IEEE correctly rounded) and log are used; log is
//           the one libm function, correctly rounded in glibc and musl, so the
//           normals are bit-identical wherever log is (uniform bits always are).
#pragma once

#include <cmath>
#include <cstdint>

namespace fuzzyarm {
namespace sim {

// SplitMix64 output function (Steele, Lea, Flood, "Fast splittable pseudorandom
// number generators", OOPSLA 2014): a bijective 64-bit mixer.
constexpr std::uint64_t mix64(std::uint64_t z) noexcept {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// SplitMix64 generator: x += golden gamma, output mix64(x).
class SplitMix64 {
 public:
  explicit constexpr SplitMix64(std::uint64_t seed) noexcept : x_(seed) {}
  constexpr std::uint64_t next() noexcept {
    x_ += 0x9E3779B97F4A7C15ULL;
    return mix64(x_);
  }

 private:
  std::uint64_t x_;
};

// An unsigned 128-bit integer as two 64-bit halves (arithmetic mod 2^128).
struct U128 {
  std::uint64_t hi = 0;
  std::uint64_t lo = 0;
};

constexpr U128 add128(U128 a, U128 b) noexcept {
  U128 r;
  r.lo = a.lo + b.lo;
  r.hi = a.hi + b.hi + (r.lo < a.lo ? 1U : 0U);
  return r;
}

// Full 64 x 64 -> 128 product from 32-bit limbs.
constexpr U128 mul64x64(std::uint64_t a, std::uint64_t b) noexcept {
  const std::uint64_t a0 = a & 0xFFFFFFFFULL, a1 = a >> 32;
  const std::uint64_t b0 = b & 0xFFFFFFFFULL, b1 = b >> 32;
  const std::uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
  const std::uint64_t mid = (p00 >> 32) + (p01 & 0xFFFFFFFFULL) + (p10 & 0xFFFFFFFFULL);
  U128 r;
  r.lo = (mid << 32) | (p00 & 0xFFFFFFFFULL);
  r.hi = p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
  return r;
}

// a * b mod 2^128.
constexpr U128 mul128(U128 a, U128 b) noexcept {
  U128 r = mul64x64(a.lo, b.lo);
  r.hi += a.hi * b.lo + a.lo * b.hi;
  return r;
}

// PCG XSL-RR 128/64 with a selectable stream (see the file comment).
class Pcg64 {
 public:
  static constexpr U128 kMultiplier{0x2360ED051FC65DA4ULL, 0x4385DF649FCCF645ULL};

  // Seeds from (seed, stream, substream) as documented above.
  explicit Pcg64(std::uint64_t seed = 0, std::uint64_t stream = 0, std::uint64_t substream = 0) noexcept {
    this->seed(seed, stream, substream);
  }

  void seed(std::uint64_t seed, std::uint64_t stream = 0, std::uint64_t substream = 0) noexcept {
    SplitMix64 sm(seed ^ mix64(stream ^ 0x9E3779B97F4A7C15ULL) ^ mix64(~substream));
    U128 init;
    init.hi = sm.next();
    init.lo = sm.next();
    inc_.hi = (stream << 1) | (substream >> 63);
    inc_.lo = (substream << 1) | 1U;
    state_ = U128{};
    step();
    state_ = add128(state_, init);
    step();
  }

  // Raw state, for cross-checks against other PCG64 implementations (numpy).
  U128 state() const noexcept { return state_; }
  U128 increment() const noexcept { return inc_; }

  // Next 64 random bits.
  std::uint64_t next_u64() noexcept {
    step();
    const std::uint64_t x = state_.hi ^ state_.lo;
    const unsigned rot = static_cast<unsigned>(state_.hi >> 58);
    return (x >> rot) | (x << ((64U - rot) & 63U));
  }

  // Uniform double in [0, 1) from the top 53 bits.
  double uniform() noexcept { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

 private:
  void step() noexcept { state_ = add128(mul128(state_, kMultiplier), inc_); }

  U128 state_{};
  U128 inc_{};
};

// Standard normal N(0, 1) samples by Marsaglia's polar method (file comment).
// Holds the second variate of each accepted pair; reseed() discards it.
class NormalSource {
 public:
  explicit NormalSource(std::uint64_t seed = 0, std::uint64_t stream = 0,
                        std::uint64_t substream = 0) noexcept
      : rng_(seed, stream, substream) {}

  void reseed(std::uint64_t seed, std::uint64_t stream = 0, std::uint64_t substream = 0) noexcept {
    rng_.seed(seed, stream, substream);
    has_spare_ = false;
  }

  double next() noexcept {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double v1 = 0.0, v2 = 0.0, s = 0.0;
    do {
      v1 = 2.0 * rng_.uniform() - 1.0;
      v2 = 2.0 * rng_.uniform() - 1.0;
      s = v1 * v1 + v2 * v2;
    } while (s >= 1.0 || s == 0.0);
    const double m = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v2 * m;
    has_spare_ = true;
    return v1 * m;
  }

  Pcg64& engine() noexcept { return rng_; }

 private:
  Pcg64 rng_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace sim
}  // namespace fuzzyarm
