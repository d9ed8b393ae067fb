// Band-limited white noise with the semantics of Simulink's "Band-Limited White
// Noise" block: zero-mean Gaussian samples held constant (zero-order hold) over
// each noise sample interval [k Tn, (k+1) Tn), k = 0, 1, 2, ...
//
//   variance  sigma^2 = P / Tn      (P = "noise power", the height of the PSD of
//                                    the continuous white noise being approximated)
//   value(t)  = sigma_i * z_i[k],   k = floor(t / Tn + 1e-9)
//               (t <= 0, non-finite t and k >= 9e18 map to k = 0)
//
// The 1e-9 (of one interval) tolerance makes t = k*Tn computed in floating
// point (e.g. 3 * 0.1) fall into interval k, as the block's sample hit does.
// The held sequence is white with a flat spectrum up to the Nyquist frequency
// 1 / (2 Tn) of the hold.
//
// The paper (000_a8cb2e4aa271b4b9, sec. "Results": "band limited white noise
// with a predefined 40% of relative to the input signal amplitude") is read by
// the project as sigma_i = 0.40 * U_i; construct with from_sigma() for that,
// or with from_power() for Simulink's P parameter.
//
// Channel i draws z_i[0], z_i[1], ... from its own NormalSource(seed, stream, i)
// (random.hpp), so a channel's sequence does not depend on N or on the other
// channels, and simulations with different `stream` are independent.
// Sample k is a function of (seed, stream, i, k) only, whatever the query times:
// skipped intervals are drawn and discarded; a query earlier than the current
// interval restarts the channel from its seed and replays (O(k), never the
// case in a forward simulation). All per-sample calls are noexcept and
// allocation-free.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>

#include "fuzzyarm/core/joint_count.hpp"
#include "fuzzyarm/core/result.hpp"
#include "fuzzyarm/sim/random.hpp"

namespace fuzzyarm {
namespace sim {

// Interval index of time t for hold period tn (see file comment).
inline std::int64_t noise_interval(double t, double tn) noexcept {
  if (!(t > 0.0) || !std::isfinite(t)) return 0;  // t <= 0, NaN and inf map to 0
  const double k = std::floor(t / tn + 1e-9);
  return k >= 9.0e18 ? std::int64_t{0} : static_cast<std::int64_t>(k);
}

// One channel of held Gaussian noise with standard deviation sigma.
template <class S = double>
class NoiseChannel {
 public:
  NoiseChannel() noexcept = default;

  static Result<NoiseChannel> make(double tn, double sigma, std::uint64_t seed, std::uint64_t stream,
                                   std::uint64_t channel) noexcept {
    if (!(std::isfinite(tn) && tn > 0.0))
      return Error::make(ErrorKind::invalid_value, "noise sample time Tn is ", tn,
                         "; it must be finite and > 0");
    if (!(std::isfinite(sigma) && sigma >= 0.0))
      return Error::make(ErrorKind::invalid_value, "noise sigma of channel ", channel, " is ", sigma,
                         "; it must be finite and >= 0");
    NoiseChannel c;
    c.tn_ = tn;
    c.sigma_ = sigma;
    c.seed_ = seed;
    c.stream_ = stream;
    c.channel_ = channel;
    c.reseed(seed, stream);
    return c;
  }

  // Restart the sequence from (seed, stream); the next query draws sample 0 anew.
  void reseed(std::uint64_t seed, std::uint64_t stream) noexcept {
    seed_ = seed;
    stream_ = stream;
    normal_.reseed(seed, stream, channel_);
    k_ = -1;
    z_ = 0.0;
  }

  // Held value of interval k (k >= 0).
  S sample(std::int64_t k) noexcept {
    if (k < 0) k = 0;
    if (k < k_) {
      normal_.reseed(seed_, stream_, channel_);
      k_ = -1;
    }
    while (k_ < k) {
      z_ = normal_.next();
      ++k_;
    }
    return static_cast<S>(sigma_ * z_);
  }

  S value(double t) noexcept { return sample(noise_interval(t, tn_)); }

  double sample_time() const noexcept { return tn_; }
  double sigma() const noexcept { return sigma_; }
  double power() const noexcept { return sigma_ * sigma_ * tn_; }

 private:
  double tn_ = 1.0;
  double sigma_ = 0.0;
  std::uint64_t seed_ = 0, stream_ = 0, channel_ = 0;
  NormalSource normal_;
  std::int64_t k_ = -1;  // interval of the held z_, -1 before the first draw
  double z_ = 0.0;
};

// N channels (one per joint) of band-limited white noise with a common Tn.
template <int N, class S = double>
class BandLimitedWhiteNoise {
 public:
  using Vector = JointVector<S, N>;
  using Params = JointVector<double, N>;

  BandLimitedWhiteNoise() noexcept = default;

  // sigma_i directly (the project's "40 %": sigma_i = 0.40 * U_i).
  static Result<BandLimitedWhiteNoise> from_sigma(double tn, const Params& sigma, std::uint64_t seed,
                                                  std::uint64_t stream = 0) noexcept {
    BandLimitedWhiteNoise n;
    if (Status s = check_joint_count<N>(sigma.size()); !s) return s.error();
    n.count_.set(static_cast<int>(sigma.size()));
    for (int i = 0; i < n.count_.value(); ++i) {
      auto c = NoiseChannel<S>::make(tn, sigma[i], seed, stream, static_cast<std::uint64_t>(i));
      if (!c.ok()) return c.error();
      n.ch_[i] = *c;
    }
    return n;
  }

  // Simulink's noise power P_i per channel: sigma_i = sqrt(P_i / Tn).
  static Result<BandLimitedWhiteNoise> from_power(double tn, const Params& power, std::uint64_t seed,
                                                  std::uint64_t stream = 0) noexcept {
    if (!(std::isfinite(tn) && tn > 0.0))
      return Error::make(ErrorKind::invalid_value, "noise sample time Tn is ", tn,
                         "; it must be finite and > 0");
    if (Status s = check_joint_count<N>(power.size()); !s) return s.error();
    Params sigma(power.size());
    for (int i = 0; i < power.size(); ++i) {
      if (!(std::isfinite(power[i]) && power[i] >= 0.0))
        return Error::make(ErrorKind::invalid_value, "noise power of channel ", i, " is ", power[i],
                           "; it must be finite and >= 0");
      sigma[i] = std::sqrt(power[i] / tn);
    }
    return from_sigma(tn, sigma, seed, stream);
  }

  void reseed(std::uint64_t seed, std::uint64_t stream = 0) noexcept {
    for (int i = 0; i < count_.value(); ++i) ch_[i].reseed(seed, stream);
  }

  // Held values of interval k.
  Vector sample(std::int64_t k) noexcept {
    Vector v(count_.value());
    for (int i = 0; i < count_.value(); ++i) v[i] = ch_[i].sample(k);
    return v;
  }

  // Held values at time t.
  Vector value(double t) noexcept { return sample(noise_interval(t, sample_time())); }

  double sample_time() const noexcept { return ch_[0].sample_time(); }
  Params sigma() const noexcept {
    Params s(count_.value());
    for (int i = 0; i < count_.value(); ++i) s[i] = ch_[i].sigma();
    return s;
  }
  const NoiseChannel<S>& channel(int i) const noexcept { return ch_[i]; }

 private:
  NoiseChannel<S> ch_[joint_capacity<N>];
  JointCount<N> count_{};
};

}  // namespace sim
}  // namespace fuzzyarm
