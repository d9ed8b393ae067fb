// Step-response and effort metrics of a sampled closed-loop run, per joint and
// overall. Inputs are samples k = 0..n-1 (n >= 2) of time t[k] (strictly
// increasing), position q[k][j], reference q_ref[k][j] and (optionally) torque
// tau[k][j], read through strided views, so numpy arrays and Eigen matrices
// are used in place (a row stride of 0 broadcasts one reference row).
//
// Definitions for joint j (t_0 = t[0] is the step instant, D = t[n-1] - t[0]):
//   error            e[k] = q_ref[k] - q[k]
//   step amplitude   A = q_ref[n-1] - q[0]       (initial value -> final reference)
//   normalised       y[k] = (q[k] - q[0]) / A
//   rise time        t_hi - t_lo, where t_x is the first time y reaches x
//                    (x = rise_low = 0.1, rise_high = 0.9), linearly interpolated
//                    between the samples k-1, k with y[k-1] < x <= y[k].
//                    +inf if y never reaches rise_high (or rise_low).
//   overshoot %      100 * max(0, max_k y[k] - 1)   (beyond the final reference)
//   settling time    band b = settle_band * |A| (2 %). With m the last sample with
//                    |e[m]| > b: settling = the time |e| crosses b between m and
//                    m+1 (linear interpolation of |e|) minus t_0; 0 if |e| <= b at
//                    every sample; +inf if |e[n-1]| > b (never settles).
//   steady-state err mean of |e[k]| over the final window t[k] >= t[n-1] - w D
//                    (w = final_window = 0.1, arithmetic mean of the samples).
//   final RMS error  sqrt(mean of e[k]^2) over the same final window.
//   IAE, ISE, ITAE   trapezoidal integrals of |e|, e^2, (t - t_0)|e| over [t_0, t[n-1]]:
//                    sum_k (t[k+1]-t[k]) (f[k] + f[k+1]) / 2, f sampled (|e| is
//                    sampled, not split at zero crossings).
//   RMS error        sqrt(ISE / D).
//   post-settle RMS  fluctuation index: sqrt(trapz(e^2) / (t[n-1] - t[m+1])) over the
//                    samples m+1..n-1 that stay in the band (|e[n-1]| if only the last
//                    does); NaN if the response never settles.
//   peak torque      max_k |tau[k]|;  RMS torque  sqrt(trapz(tau^2) / D)
//   torque TV        total variation sum_k |tau[k+1] - tau[k]| (fluctuation index).
// A = 0 (exactly) makes rise time, overshoot, settling time and post-settle RMS
// NaN (they are relative to A); without torque samples the torque metrics are NaN.
//
// Overall (all joints):
//   max  of rise time, overshoot, settling time, steady-state error, peak torque
//        (+inf propagates: the worst joint decides);
//   sum  of IAE, ISE, ITAE, torque TV;
//   root-sum-square of RMS error (= sqrt(sum ISE / D), the RMS of the error-vector
//        norm), final RMS error, post-settle RMS, RMS torque;
//   step amplitude: max |A_j|.
// Joints with A = 0 are left out of the amplitude-relative overall values; if
// every joint has A = 0 those are NaN.
//
// compute_step_metrics() is noexcept and allocation-free; IntegralAccumulator
// gives the integral metrics sample by sample (streaming, equal to the batch).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <limits>

#include "fuzzyarm/core/joint_count.hpp"
#include "fuzzyarm/core/result.hpp"

namespace fuzzyarm {
namespace sim {

struct StepMetricsOptions {
  double settle_band = 0.02;   // fraction of |A|, in (0, 1)
  double final_window = 0.10;  // fraction of the run, in (0, 1]
  double rise_low = 0.10;      // 0 < rise_low < rise_high < 1
  double rise_high = 0.90;
};

inline Status validate(const StepMetricsOptions& o) noexcept {
  if (!(o.settle_band > 0.0 && o.settle_band < 1.0))
    return Error::make(ErrorKind::invalid_value, "settle_band is ", o.settle_band, "; it must be in (0, 1)");
  if (!(o.final_window > 0.0 && o.final_window <= 1.0))
    return Error::make(ErrorKind::invalid_value, "final_window is ", o.final_window,
                       "; it must be in (0, 1]");
  if (!(o.rise_low > 0.0 && o.rise_low < o.rise_high && o.rise_high < 1.0))
    return Error::make(ErrorKind::invalid_value, "rise_low = ", o.rise_low, " and rise_high = ", o.rise_high,
                       " must satisfy 0 < rise_low < rise_high < 1");
  return Status::success();
}

// A read-only 2-D strided view: element (k, j) = data[k * row_stride + j * col_stride].
template <class S>
struct MatrixView {
  const S* data = nullptr;
  std::ptrdiff_t row_stride = 0;
  std::ptrdiff_t col_stride = 1;
  S operator()(std::size_t k, int j) const noexcept {
    return data[static_cast<std::ptrdiff_t>(k) * row_stride + static_cast<std::ptrdiff_t>(j) * col_stride];
  }
};

template <class S>
struct TrajectoryView {
  const S* t = nullptr;  // (n,)
  std::size_t n = 0;
  int dof = 0;
  MatrixView<S> q;      // (n, dof)
  MatrixView<S> q_ref;  // (n, dof), or row_stride 0 for a constant reference
  MatrixView<S> tau;    // (n, dof); data == nullptr: no torque
};

template <class S>
struct JointMetrics {
  static constexpr S nan = std::numeric_limits<S>::quiet_NaN();
  S step_amplitude = nan;
  S rise_time = nan;
  S overshoot_pct = nan;
  S settling_time = nan;
  S steady_state_error = nan;
  S final_rms_error = nan;
  S iae = nan, ise = nan, itae = nan;
  S rms_error = nan;
  S post_settle_rms_error = nan;
  S peak_torque = nan, rms_torque = nan, torque_total_variation = nan;
};

namespace detail {

template <class S>
S interpolate_time(S t0, S t1, S f0, S f1, S level) noexcept {
  // f0 -> f1 crosses level within [t0, t1]; f1 != f0 is guaranteed by the callers.
  return t0 + (level - f0) / (f1 - f0) * (t1 - t0);
}

// First time y (normalised) reaches level; +inf if never.
template <class S>
S first_reach(const TrajectoryView<S>& v, int j, S y0, S amp, S level) noexcept {
  S prev = (v.q(0, j) - y0) / amp;
  if (prev >= level) return v.t[0];
  for (std::size_t k = 1; k < v.n; ++k) {
    const S y = (v.q(k, j) - y0) / amp;
    if (y >= level) return interpolate_time(v.t[k - 1], v.t[k], prev, y, level);
    prev = y;
  }
  return std::numeric_limits<S>::infinity();
}

template <class S>
S max_ignoring(S acc, S x, bool use) noexcept {
  if (!use) return acc;
  if (std::isnan(acc)) return x;
  if (std::isnan(x)) return x;  // NaN of an included joint propagates
  return x > acc ? x : acc;
}

}  // namespace detail

// Validates the view (shapes, strictly increasing finite t, finite samples).
template <class S>
Status validate(const TrajectoryView<S>& v) noexcept {
  if (v.n < 2) return Error::make(ErrorKind::invalid_value, "need at least 2 samples, got n = ", v.n);
  if (v.dof < 1) return Error::make(ErrorKind::invalid_value, "need at least 1 joint, got dof = ", v.dof);
  if (!v.t || !v.q.data || !v.q_ref.data)
    return Error::make(ErrorKind::invalid_value, "t, q and q_ref must be given");
  for (std::size_t k = 0; k < v.n; ++k) {
    if (!std::isfinite(double(v.t[k])))
      return Error::make(ErrorKind::invalid_value, "t[", k, "] is ", double(v.t[k]), "; it must be finite");
    if (k > 0 && !(v.t[k] > v.t[k - 1]))
      return Error::make(ErrorKind::invalid_value, "t[", k, "] = ", double(v.t[k]), " is not greater than t[",
                         k - 1, "] = ", double(v.t[k - 1]), "; times must be strictly increasing");
    for (int j = 0; j < v.dof; ++j) {
      if (!std::isfinite(double(v.q(k, j))))
        return Error::make(ErrorKind::invalid_value, "q[", k, "][", j, "] is ", double(v.q(k, j)));
      if (!std::isfinite(double(v.q_ref(k, j))))
        return Error::make(ErrorKind::invalid_value, "q_ref[", k, "][", j, "] is ", double(v.q_ref(k, j)));
      if (v.tau.data && !std::isfinite(double(v.tau(k, j))))
        return Error::make(ErrorKind::invalid_value, "tau[", k, "][", j, "] is ", double(v.tau(k, j)));
    }
  }
  return Status::success();
}

// Metrics of one joint (precondition: validate(v) and validate(o) succeeded).
template <class S>
JointMetrics<S> joint_step_metrics(const TrajectoryView<S>& v, int j, const StepMetricsOptions& o) noexcept {
  constexpr S inf = std::numeric_limits<S>::infinity();
  JointMetrics<S> m;
  const std::size_t n = v.n;
  const S t0 = v.t[0], tend = v.t[n - 1], dur = tend - t0;
  const S y0 = v.q(0, j);
  const S amp = v.q_ref(n - 1, j) - y0;
  m.step_amplitude = amp;

  // Integrals (trapezoidal) and torque statistics.
  S iae = 0, ise = 0, itae = 0, tau2 = 0, peak = 0, tv = 0;
  S e_prev = v.q_ref(0, j) - v.q(0, j);
  S tau_prev = v.tau.data ? v.tau(0, j) : S(0);
  peak = std::abs(tau_prev);
  for (std::size_t k = 1; k < n; ++k) {
    const S dt = v.t[k] - v.t[k - 1];
    const S e = v.q_ref(k, j) - v.q(k, j);
    iae += S(0.5) * dt * (std::abs(e_prev) + std::abs(e));
    ise += S(0.5) * dt * (e_prev * e_prev + e * e);
    itae += S(0.5) * dt * ((v.t[k - 1] - t0) * std::abs(e_prev) + (v.t[k] - t0) * std::abs(e));
    e_prev = e;
    if (v.tau.data) {
      const S tau = v.tau(k, j);
      tau2 += S(0.5) * dt * (tau_prev * tau_prev + tau * tau);
      tv += std::abs(tau - tau_prev);
      if (std::abs(tau) > peak) peak = std::abs(tau);
      tau_prev = tau;
    }
  }
  m.iae = iae;
  m.ise = ise;
  m.itae = itae;
  m.rms_error = std::sqrt(ise / dur);
  if (v.tau.data) {
    m.peak_torque = peak;
    m.rms_torque = std::sqrt(tau2 / dur);
    m.torque_total_variation = tv;
  }

  // Final window.
  const S tw = tend - S(o.final_window) * dur;
  S sum_abs = 0, sum_sq = 0;
  std::size_t count = 0;
  for (std::size_t k = n; k-- > 0;) {
    if (v.t[k] < tw && count > 0) break;
    const S e = v.q_ref(k, j) - v.q(k, j);
    sum_abs += std::abs(e);
    sum_sq += e * e;
    ++count;
  }
  m.steady_state_error = sum_abs / S(count);
  m.final_rms_error = std::sqrt(sum_sq / S(count));

  if (amp == S(0)) return m;  // amplitude-relative metrics stay NaN

  // Rise time and overshoot.
  const S t_lo = detail::first_reach(v, j, y0, amp, S(o.rise_low));
  const S t_hi = detail::first_reach(v, j, y0, amp, S(o.rise_high));
  m.rise_time = (std::isinf(t_lo) || std::isinf(t_hi)) ? inf : t_hi - t_lo;
  S ymax = -inf;
  for (std::size_t k = 0; k < n; ++k) {
    const S y = (v.q(k, j) - y0) / amp;
    if (y > ymax) ymax = y;
  }
  m.overshoot_pct = ymax > S(1) ? S(100) * (ymax - S(1)) : S(0);

  // Settling time: last sample outside the band.
  const S band = S(o.settle_band) * std::abs(amp);
  std::size_t last_out = n;  // n: none outside
  for (std::size_t k = n; k-- > 0;) {
    if (std::abs(v.q_ref(k, j) - v.q(k, j)) > band) {
      last_out = k;
      break;
    }
  }
  if (last_out == n - 1) {
    m.settling_time = inf;
    return m;  // post-settle RMS stays NaN
  }
  std::size_t first_in = 0;
  if (last_out == n) {
    m.settling_time = S(0);
  } else {
    const std::size_t a = last_out;
    const S ea = std::abs(v.q_ref(a, j) - v.q(a, j));
    const S eb = std::abs(v.q_ref(a + 1, j) - v.q(a + 1, j));
    m.settling_time = detail::interpolate_time(v.t[a], v.t[a + 1], ea, eb, band) - t0;
    first_in = a + 1;
  }
  if (first_in == n - 1) {
    m.post_settle_rms_error = std::abs(v.q_ref(n - 1, j) - v.q(n - 1, j));
  } else {
    S sq = 0;
    S ep = v.q_ref(first_in, j) - v.q(first_in, j);
    for (std::size_t k = first_in + 1; k < n; ++k) {
      const S e = v.q_ref(k, j) - v.q(k, j);
      sq += S(0.5) * (v.t[k] - v.t[k - 1]) * (ep * ep + e * e);
      ep = e;
    }
    m.post_settle_rms_error = std::sqrt(sq / (tend - v.t[first_in]));
  }
  return m;
}

// Combines per-joint metrics into the overall values (file comment).
template <class S>
JointMetrics<S> combine_joints(const JointMetrics<S>* joints, int dof) noexcept {
  JointMetrics<S> o;
  S amp = 0, iae = 0, ise = 0, itae = 0, tv = 0, rms2 = 0, frms2 = 0, prms2 = 0, trms2 = 0;
  S sse = 0, peak = 0;
  bool any_amp = false, torque = true;
  for (int j = 0; j < dof; ++j) {
    const JointMetrics<S>& m = joints[j];
    const bool rel = m.step_amplitude != S(0);
    any_amp = any_amp || rel;
    amp = std::abs(m.step_amplitude) > amp ? std::abs(m.step_amplitude) : amp;
    o.rise_time = detail::max_ignoring(o.rise_time, m.rise_time, rel);
    o.overshoot_pct = detail::max_ignoring(o.overshoot_pct, m.overshoot_pct, rel);
    o.settling_time = detail::max_ignoring(o.settling_time, m.settling_time, rel);
    if (rel) prms2 += m.post_settle_rms_error * m.post_settle_rms_error;
    sse = m.steady_state_error > sse ? m.steady_state_error : sse;
    iae += m.iae;
    ise += m.ise;
    itae += m.itae;
    rms2 += m.rms_error * m.rms_error;
    frms2 += m.final_rms_error * m.final_rms_error;
    torque = torque && !std::isnan(m.peak_torque);
    peak = m.peak_torque > peak ? m.peak_torque : peak;
    tv += m.torque_total_variation;
    trms2 += m.rms_torque * m.rms_torque;
  }
  o.step_amplitude = amp;
  o.steady_state_error = sse;
  o.iae = iae;
  o.ise = ise;
  o.itae = itae;
  o.rms_error = std::sqrt(rms2);
  o.final_rms_error = std::sqrt(frms2);
  if (any_amp) o.post_settle_rms_error = std::sqrt(prms2);
  if (torque) {
    o.peak_torque = peak;
    o.torque_total_variation = tv;
    o.rms_torque = std::sqrt(trms2);
  }
  return o;
}

// Batch metrics: fills joints[0..dof-1] and *overall. Allocation-free.
template <class S>
Status compute_step_metrics(const TrajectoryView<S>& v, const StepMetricsOptions& o, JointMetrics<S>* joints,
                            JointMetrics<S>* overall) noexcept {
  if (auto s = validate(o); !s) return s;
  if (auto s = validate(v); !s) return s;
  for (int j = 0; j < v.dof; ++j) joints[j] = joint_step_metrics(v, j, o);
  if (overall) *overall = combine_joints(joints, v.dof);
  return Status::success();
}

template <int N, class S = double>
struct StepMetrics {
  JointMetrics<S> joint[joint_capacity<N>];
  JointMetrics<S> overall;
};

// Convenience for Eigen column-major (n x N) matrices; q_ref may be one row. For a run-time
// count (N = kAnyJoints) the joint count is q's columns, 1 to kMaxJoints.
template <int N, class S, class Derived1, class Derived2, class Derived3>
Result<StepMetrics<N, S>> step_metrics(const Eigen::Matrix<S, Eigen::Dynamic, 1>& t,
                                       const Eigen::MatrixBase<Derived1>& q,
                                       const Eigen::MatrixBase<Derived2>& q_ref,
                                       const Eigen::MatrixBase<Derived3>& tau,
                                       const StepMetricsOptions& o = StepMetricsOptions{}) noexcept {
  const std::size_t n = static_cast<std::size_t>(t.size());
  const long joints = N == kAnyJoints ? static_cast<long>(q.cols()) : N;
  if (Status s = check_joint_count<N>(joints); !s) return s.error();
  if (q.rows() != t.size() || q.cols() != joints)
    return Error::make(ErrorKind::size_mismatch, "q is ", q.rows(), " x ", q.cols(), "; expected ", t.size(),
                       " x ", joints);
  if (!(q_ref.rows() == t.size() || q_ref.rows() == 1) || q_ref.cols() != joints)
    return Error::make(ErrorKind::size_mismatch, "q_ref is ", q_ref.rows(), " x ", q_ref.cols(),
                       "; expected ", t.size(), " x ", joints, " or 1 x ", joints);
  if (tau.size() != 0 && (tau.rows() != t.size() || tau.cols() != joints))
    return Error::make(ErrorKind::size_mismatch, "tau is ", tau.rows(), " x ", tau.cols(), "; expected ",
                       t.size(), " x ", joints);
  TrajectoryView<S> v;
  v.t = t.data();
  v.n = n;
  v.dof = static_cast<int>(joints);
  v.q = {q.derived().data(), q.derived().rowStride(), q.derived().colStride()};
  v.q_ref = {q_ref.derived().data(), q_ref.rows() == 1 ? 0 : q_ref.derived().rowStride(),
             q_ref.derived().colStride()};
  if (tau.size() != 0) v.tau = {tau.derived().data(), tau.derived().rowStride(), tau.derived().colStride()};
  StepMetrics<N, S> out;
  if (auto s = compute_step_metrics(v, o, out.joint, &out.overall); !s) return s.error();
  return out;
}

// Streaming integral metrics: update() once per sample, in time order; the
// results equal the batch IAE, ISE, ITAE, RMS error, peak / RMS torque and torque TV.
template <int N, class S = double>
class IntegralAccumulator {
 public:
  using Vector = JointVector<S, N>;

  void reset() noexcept { *this = IntegralAccumulator(); }

  void update(S t, const Vector& error, const Vector& tau) noexcept {
    const Vector abs_e = error.cwiseAbs();
    if (count_ == 0) {
      // Sized by the first sample (a run-time joint count); zero, as after reset().
      iae_ = ise_ = itae_ = tau2_ = tv_ = Vector::Zero(error.size());
      t0_ = t;
      peak_ = tau.cwiseAbs();
    } else {
      const S dt = t - t_prev_;
      iae_ += S(0.5) * dt * (abs_prev_ + abs_e);
      ise_ += S(0.5) * dt * (e_prev_.cwiseProduct(e_prev_) + error.cwiseProduct(error));
      itae_ += S(0.5) * dt * ((t_prev_ - t0_) * abs_prev_ + (t - t0_) * abs_e);
      tau2_ += S(0.5) * dt * (tau_prev_.cwiseProduct(tau_prev_) + tau.cwiseProduct(tau));
      tv_ += (tau - tau_prev_).cwiseAbs();
      peak_ = peak_.cwiseMax(tau.cwiseAbs());
    }
    t_prev_ = t;
    e_prev_ = error;
    abs_prev_ = abs_e;
    tau_prev_ = tau;
    ++count_;
  }

  std::size_t samples() const noexcept { return count_; }
  S duration() const noexcept { return count_ ? t_prev_ - t0_ : S(0); }
  const Vector& iae() const noexcept { return iae_; }
  const Vector& ise() const noexcept { return ise_; }
  const Vector& itae() const noexcept { return itae_; }
  const Vector& peak_torque() const noexcept { return peak_; }
  const Vector& torque_total_variation() const noexcept { return tv_; }
  Vector rms_error() const noexcept { return (ise_ / duration()).cwiseSqrt(); }
  Vector rms_torque() const noexcept { return (tau2_ / duration()).cwiseSqrt(); }

 private:
  Vector iae_ = zero_vector<Vector>(), ise_ = zero_vector<Vector>(), itae_ = zero_vector<Vector>();
  Vector tau2_ = zero_vector<Vector>(), tv_ = zero_vector<Vector>(), peak_ = zero_vector<Vector>();
  Vector e_prev_ = zero_vector<Vector>(), abs_prev_ = zero_vector<Vector>(),
         tau_prev_ = zero_vector<Vector>();
  S t0_ = 0, t_prev_ = 0;
  std::size_t count_ = 0;
};

}  // namespace sim
}  // namespace fuzzyarm
