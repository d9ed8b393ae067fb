// Joint-space references for the closed-loop experiments: each gives the
// desired position q_d, velocity qd_d and acceleration qdd_d of N joints at
// time t. The paper's Figures 2 and 3 use the step ("the first, second, and
// third joints are moved from home to the final position").
//
//   Step:      q_d = q0 for t < t0, q_f for t >= t0;  qd_d = qdd_d = 0.
//              (The derivative impulse at t0 is not represented: a step
//              reference for a PD law means qd_d = 0, as in Simulink.)
//   Quintic:   tau = clamp((t - t0) / T, 0, 1),  s = 10 tau^3 - 15 tau^4 + 6 tau^5
//              q_d   = q0 + (q_f - q0) s
//              qd_d  = (q_f - q0) (30 tau^2 - 60 tau^3 + 30 tau^4) / T
//              qdd_d = (q_f - q0) (60 tau - 180 tau^2 + 120 tau^3) / T^2
//              so q_d(t0) = q0, q_d(t0 + T) = q_f, with zero velocity and
//              acceleration at both ends; it holds q0 before t0 and q_f after.
//   Sinusoid:  q_d   = c + a sin(w t + phi),   w = 2 pi f
//              qd_d  = a w cos(w t + phi)
//              qdd_d = -a w^2 sin(w t + phi)
//
// The scalar formulas are free functions (used by the bindings for any number
// of joints); the classes validate once at construction (Result) and evaluate
// noexcept and allocation-free.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <initializer_list>

#include "fuzzyarm/core/joint_count.hpp"
#include "fuzzyarm/core/result.hpp"

namespace fuzzyarm {
namespace sim {

template <class S>
struct ScalarRef {
  S q, qd, qdd;
};

template <int N, class S = double>
struct ReferenceSample {
  JointVector<S, N> q, qd, qdd;

  // Sized for n joints (N, or a run-time count; within the fixed capacity, no allocation).
  explicit ReferenceSample(Eigen::Index n = joint_capacity<N>) noexcept : q(n), qd(n), qdd(n) {}
};

template <class S>
ScalarRef<S> step_scalar(S q0, S qf, S t0, S t) noexcept {
  return {t < t0 ? q0 : qf, S(0), S(0)};
}

template <class S>
ScalarRef<S> quintic_scalar(S q0, S qf, S t0, S duration, S t) noexcept {
  S tau = (t - t0) / duration;
  if (!(tau > S(0))) tau = S(0);
  if (tau > S(1)) tau = S(1);
  const S d = qf - q0;
  const S t2 = tau * tau, t3 = t2 * tau;
  const S s = t3 * (S(10) + tau * (S(-15) + S(6) * tau));
  const S ds = t2 * (S(30) + tau * (S(-60) + S(30) * tau));
  const S dds = tau * (S(60) + tau * (S(-180) + S(120) * tau));
  return {q0 + d * s, d * ds / duration, d * dds / (duration * duration)};
}

template <class S>
ScalarRef<S> sinusoid_scalar(S offset, S amplitude, S frequency, S phase, S t) noexcept {
  const S w = S(2) * S(3.14159265358979323846264338327950288) * frequency;
  const S arg = w * t + phase;
  const S sn = std::sin(arg), cs = std::cos(arg);
  return {offset + amplitude * sn, amplitude * w * cs, -amplitude * w * w * sn};
}

namespace detail {
inline Status check_finite(const char* what, int i, double v) noexcept {
  if (!std::isfinite(v))
    return Error::make(ErrorKind::invalid_value, what, " of joint ", i, " is ", v, "; it must be finite");
  return Status::success();
}
}  // namespace detail

// Per-joint validation, shared by the classes and the bindings.
inline Status validate_step(int joint, double q0, double qf, double t0) noexcept {
  if (auto s = detail::check_finite("step start q0", joint, q0); !s) return s;
  if (auto s = detail::check_finite("step target q_f", joint, qf); !s) return s;
  if (!std::isfinite(t0))
    return Error::make(ErrorKind::invalid_value, "step time t0 is ", t0, "; it must be finite");
  return Status::success();
}

inline Status validate_quintic(int joint, double q0, double qf, double t0, double duration) noexcept {
  if (auto s = detail::check_finite("quintic start q0", joint, q0); !s) return s;
  if (auto s = detail::check_finite("quintic target q_f", joint, qf); !s) return s;
  if (!std::isfinite(t0))
    return Error::make(ErrorKind::invalid_value, "quintic start time t0 is ", t0, "; it must be finite");
  if (!(std::isfinite(duration) && duration > 0.0))
    return Error::make(ErrorKind::invalid_value, "quintic duration T is ", duration,
                       "; it must be finite and > 0");
  return Status::success();
}

inline Status validate_sinusoid(int joint, double offset, double amplitude, double frequency,
                                double phase) noexcept {
  if (auto s = detail::check_finite("sinusoid offset", joint, offset); !s) return s;
  if (auto s = detail::check_finite("sinusoid amplitude", joint, amplitude); !s) return s;
  if (!(std::isfinite(frequency) && frequency >= 0.0))
    return Error::make(ErrorKind::invalid_value, "sinusoid frequency of joint ", joint, " is ", frequency,
                       " Hz; it must be finite and >= 0");
  if (auto s = detail::check_finite("sinusoid phase", joint, phase); !s) return s;
  return Status::success();
}

// A run-time count: every vector of a reference has the first's joint count, which is 1..kMaxJoints.
template <int N, class V>
Status same_joint_count(const V& first, std::initializer_list<const V*> others) noexcept {
  if (Status s = check_joint_count<N>(first.size()); !s) return s;
  for (const V* v : others)
    if (v->size() != first.size())
      return Error::make(ErrorKind::size_mismatch, "a reference vector has ", static_cast<long>(v->size()),
                         " entries, another ", static_cast<long>(first.size()));
  return Status::success();
}

template <int N, class S = double>
class StepReference {
 public:
  using Vector = JointVector<S, N>;
  static Result<StepReference> make(const Vector& q0, const Vector& qf, S t0 = S(0)) noexcept {
    if (Status s = same_joint_count<N>(q0, {&qf}); !s) return s.error();
    for (int i = 0; i < q0.size(); ++i)
      if (auto s = validate_step(i, double(q0[i]), double(qf[i]), double(t0)); !s) return s.error();
    StepReference r;
    r.q0_ = q0;
    r.qf_ = qf;
    r.t0_ = t0;
    return r;
  }
  ReferenceSample<N, S> at(S t) const noexcept {
    ReferenceSample<N, S> out(q0_.size());
    out.q = t < t0_ ? q0_ : qf_;
    out.qd.setZero();
    out.qdd.setZero();
    return out;
  }
  const Vector& start() const noexcept { return q0_; }
  const Vector& target() const noexcept { return qf_; }

 private:
  Vector q0_ = zero_vector<Vector>(), qf_ = zero_vector<Vector>();
  S t0_ = S(0);
};

template <int N, class S = double>
class QuinticReference {
 public:
  using Vector = JointVector<S, N>;
  static Result<QuinticReference> make(const Vector& q0, const Vector& qf, S duration, S t0 = S(0)) noexcept {
    if (Status s = same_joint_count<N>(q0, {&qf}); !s) return s.error();
    for (int i = 0; i < q0.size(); ++i)
      if (auto s = validate_quintic(i, double(q0[i]), double(qf[i]), double(t0), double(duration)); !s)
        return s.error();
    QuinticReference r;
    r.q0_ = q0;
    r.qf_ = qf;
    r.t0_ = t0;
    r.T_ = duration;
    return r;
  }
  ReferenceSample<N, S> at(S t) const noexcept {
    ReferenceSample<N, S> out(q0_.size());
    for (int i = 0; i < q0_.size(); ++i) {
      const ScalarRef<S> r = quintic_scalar(q0_[i], qf_[i], t0_, T_, t);
      out.q[i] = r.q;
      out.qd[i] = r.qd;
      out.qdd[i] = r.qdd;
    }
    return out;
  }
  const Vector& start() const noexcept { return q0_; }
  const Vector& target() const noexcept { return qf_; }
  S duration() const noexcept { return T_; }

 private:
  Vector q0_ = zero_vector<Vector>(), qf_ = zero_vector<Vector>();
  S t0_ = S(0), T_ = S(1);
};

template <int N, class S = double>
class SinusoidReference {
 public:
  using Vector = JointVector<S, N>;
  // frequency in Hz, phase in rad (for a run-time count, an empty phase is zero on every joint).
  static Result<SinusoidReference> make(const Vector& offset, const Vector& amplitude,
                                        const Vector& frequency,
                                        const Vector& phase = zero_vector<Vector>()) noexcept {
    const Vector phi =
        runtime_sized<Vector> && phase.size() == 0 ? Vector(Vector::Zero(offset.size())) : phase;
    if (Status s = same_joint_count<N>(offset, {&amplitude, &frequency, &phi}); !s) return s.error();
    for (int i = 0; i < offset.size(); ++i)
      if (auto s = validate_sinusoid(i, double(offset[i]), double(amplitude[i]), double(frequency[i]),
                                     double(phi[i]));
          !s)
        return s.error();
    SinusoidReference r;
    r.c_ = offset;
    r.a_ = amplitude;
    r.f_ = frequency;
    r.phi_ = phi;
    return r;
  }
  ReferenceSample<N, S> at(S t) const noexcept {
    ReferenceSample<N, S> out(c_.size());
    for (int i = 0; i < c_.size(); ++i) {
      const ScalarRef<S> r = sinusoid_scalar(c_[i], a_[i], f_[i], phi_[i], t);
      out.q[i] = r.q;
      out.qd[i] = r.qd;
      out.qdd[i] = r.qdd;
    }
    return out;
  }

 private:
  Vector c_ = zero_vector<Vector>(), a_ = zero_vector<Vector>(), f_ = zero_vector<Vector>(),
         phi_ = zero_vector<Vector>();
};

}  // namespace sim
}  // namespace fuzzyarm
