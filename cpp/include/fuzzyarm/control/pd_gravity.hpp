// PD plus gravity compensation (Takegaki and Arimoto, 1981).
#pragma once

#include "../model/arm.hpp"
#include "controller_base.hpp"

namespace fuzzyarm {

// Parameters of PDGravity. Defaults are Kelly, Santibanez and Loria's example for the Pelican:
// Kp = diag(30, 30), Kv = diag(7, 3) (for N != 2 every joint gets Kp = 30, Kv = 7).
template <int N, class S = double>
struct PDGravityParams {
  using Vector = JointVector<S, N>;
  Vector Kp = every_joint<Vector>(S(30));      // [N m/rad]
  Vector Kv = kelly_derivative_gains<N, S>();  // [N m s/rad]
  ControllerSettings<N, S> settings{};

  Status fit_joint_count(int n) noexcept {
    return first_error(fuzzyarm::fit_joint_count(Kp, n, "Kp"), fuzzyarm::fit_joint_count(Kv, n, "Kv"),
                       settings.fit_joint_count(n));
  }
};

// tau = Kp e + Kv de + G^(q), e = q_d - q, de = qd_d - qd, G^ from the controller's own model.
// Model: any model with Arm's calls (Arm<N, S>, or TwoLinkClosedForm<S> for N = 2).
template <int N, class S = double, class ModelT = Arm<N, S>>
class PDGravity : public ControllerBase<PDGravity<N, S, ModelT>, N, S, PDGravityParams<N, S>, ModelT> {
  using Base = ControllerBase<PDGravity<N, S, ModelT>, N, S, PDGravityParams<N, S>, ModelT>;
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
    return p.Kp.cwiseProduct(r.q - x.q) + p.Kv.cwiseProduct(r.qd - x.qd) + this->model_.gravity(x.q);
  }
};

}  // namespace fuzzyarm
