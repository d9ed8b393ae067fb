// Independent-joint PID (eq. 12) with the boundary-derivative filter of eq. 24 on the error.
#pragma once

#include "boundary_derivative.hpp"
#include "controller_base.hpp"

namespace fuzzyarm {

// Parameters of PID.
template <int N, class S = double>
struct PIDParams {
  using Vector = JointVector<S, N>;
  Vector Kp = every_joint<Vector>(S(30));  // [N m/rad]
  Vector Ki = every_joint<Vector>(S(20));  // [N m/(rad s)]
  Vector Kv = every_joint<Vector>(S(5));   // [N m s/rad]
  typename BoundaryDerivative<N, S>::Params derivative{};
  ControllerSettings<N, S> settings{};

  Status fit_joint_count(int n) noexcept {
    return first_error(fuzzyarm::fit_joint_count(Kp, n, "Kp"), fuzzyarm::fit_joint_count(Ki, n, "Ki"),
                       fuzzyarm::fit_joint_count(Kv, n, "Kv"), derivative.fit_joint_count(n),
                       settings.fit_joint_count(n));
  }
};

// tau = Kp e + Ki int(e) + Kv de_f (eq. 12), e = q_d - q, de_f of eq. 24.
// The paper's eq. 11 writes e = q - q_d; with positive gains that would be positive
// feedback, so all our controllers use e = q_d - q.
// Anti-windup: a joint's integrator stops integrating while its torque is saturated in the
// direction the error pushes (conditional integration).
// PID uses no arm model (Model = NoModel): it is built from torque limits, or from a model's.
template <int N, class S = double>
class PID : public ControllerBase<PID<N, S>, N, S, PIDParams<N, S>, NoModel> {
  using Base = ControllerBase<PID<N, S>, N, S, PIDParams<N, S>, NoModel>;
  friend Base;

 public:
  using typename Base::Params;
  using typename Base::Reference;
  using typename Base::State;
  using typename Base::Vector;

  PID() = default;

  static Result<PID> create(const Vector& torque_limits, const Params& p) noexcept {
    return Base::make(NoModel{}, torque_limits, p);
  }
  template <class ArmModel>
  static Result<PID> create(const ArmModel& model, const Params& p) noexcept {
    return create(model.torque_limits(), p);
  }

  const Vector& integral() const noexcept { return integral_; }

 private:
  using Base::Base;

  struct Pending {
    Vector e, de_f, integral;
  };

  static Status validate(const NoModel&, const Params& p) noexcept {
    if (Status s = check_gain<N, S>(p.Kp, "Kp"); !s) return s;
    if (Status s = check_gain<N, S>(p.Ki, "Ki"); !s) return s;
    return check_gain<N, S>(p.Kv, "Kv");
  }
  Status configure_internal(const Params& p) noexcept {
    auto d = BoundaryDerivative<N, S>::create(p.derivative, p.settings.Ts);
    if (!d) return d.error();
    derivative_ = *d;
    integral_ = Vector::Zero(p.Kp.size());
    return Status::success();
  }

  Vector compute(const State& x, const Reference& r, Pending& out) noexcept {
    const Params& p = this->params_;
    out.e = r.q - x.q;
    if (!this->primed_) derivative_.reset(out.e);
    out.de_f = derivative_.peek(out.e);  // eq. 24
    out.integral = integral_ + S(this->Ts_) * out.e;
    Vector tau =  // eq. 12
        p.Kp.cwiseProduct(out.e) + p.Ki.cwiseProduct(out.integral) + p.Kv.cwiseProduct(out.de_f);
    const Vector& lim = this->safety_.limits();
    for (int i = 0; i < tau.size(); ++i) {
      const bool pushing_up = tau[i] > lim[i] && out.e[i] > 0;
      const bool pushing_down = tau[i] < -lim[i] && out.e[i] < 0;
      if (pushing_up || pushing_down) {  // freeze this joint's integrator
        tau[i] -= p.Ki[i] * (out.integral[i] - integral_[i]);
        out.integral[i] = integral_[i];
      }
    }
    return tau;
  }
  void commit(const Pending& p) noexcept {
    derivative_.commit(p.e, p.de_f);
    integral_ = p.integral;
  }
  void reset_internal() noexcept { integral_.setZero(); }

  BoundaryDerivative<N, S> derivative_;
  Vector integral_ = zero_vector<Vector>();
};

}  // namespace fuzzyarm
