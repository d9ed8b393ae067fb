// Computed-torque control (eq. 13), the model-based benchmark of the paper.
#pragma once

#include "../model/arm.hpp"
#include "controller_base.hpp"

namespace fuzzyarm {

// Parameters of ComputedTorque, in acceleration units: with an exact model
// e'' + Kv e' + Kp e = 0. Defaults Kp = 100, Kv = 20: critically damped at 10 rad/s.
template <int N, class S = double>
struct ComputedTorqueParams {
  using Vector = JointVector<S, N>;
  Vector Kp = every_joint<Vector>(S(100));  // [1/s^2]
  Vector Kv = every_joint<Vector>(S(20));   // [1/s]
  ControllerSettings<N, S> settings{};

  Status fit_joint_count(int n) noexcept {
    return first_error(fuzzyarm::fit_joint_count(Kp, n, "Kp"), fuzzyarm::fit_joint_count(Kv, n, "Kv"),
                       settings.fit_joint_count(n));
  }
};

// tau = M^(q) (qdd_d + Kv de + Kp e) + N^(q, qd), with e = q_d - q and de = qd_d - qd (eq. 13).
// Model: any model with Arm's calls (Arm<N, S>, or TwoLinkClosedForm<S> for N = 2).
template <int N, class S = double, class ModelT = Arm<N, S>>
class ComputedTorque
    : public ControllerBase<ComputedTorque<N, S, ModelT>, N, S, ComputedTorqueParams<N, S>, ModelT> {
  using Base = ControllerBase<ComputedTorque<N, S, ModelT>, N, S, ComputedTorqueParams<N, S>, ModelT>;
  friend Base;

 public:
  using typename Base::Model;
  using typename Base::Params;
  using typename Base::Reference;
  using typename Base::State;
  using typename Base::Vector;

 private:
  using Base::Base;

  static Status validate(const Model&, const Params& p) noexcept { return check_pd_gains<N, S>(p); }

  Vector compute(const State& x, const Reference& r, typename Base::Pending&) noexcept {
    const Params& p = this->params_;
    const Model& arm = this->model_;
    const Vector v = r.qdd + p.Kv.cwiseProduct(r.qd - x.qd) + p.Kp.cwiseProduct(r.q - x.q);
    return arm.mass_matrix(x.q) * v + arm.nonlinear_effects(x.q, x.qd);  // eq. 13
  }
};

}  // namespace fuzzyarm
