// The paper's "modified" PD plus gravity (eqs. 24-25).
#pragma once

#include "../model/arm.hpp"
#include "boundary_derivative.hpp"
#include "controller_base.hpp"

namespace fuzzyarm {

// Parameters of ModifiedPDGravity. Defaults as PDGravity (Kelly et al.'s Pelican example),
// filter A = Kf = 20000.
template <int N, class S = double>
struct ModifiedPDGravityParams {
  using Vector = JointVector<S, N>;
  Vector Kp = every_joint<Vector>(S(30));      // [N m/rad]
  Vector Kv = kelly_derivative_gains<N, S>();  // [N m s/rad]
  typename BoundaryDerivative<N, S>::Params derivative{};
  ControllerSettings<N, S> settings{};

  Status fit_joint_count(int n) noexcept {
    return first_error(fuzzyarm::fit_joint_count(Kp, n, "Kp"), fuzzyarm::fit_joint_count(Kv, n, "Kv"),
                       derivative.fit_joint_count(n), settings.fit_joint_count(n));
  }
};

// tau = Kp e + Kv de_f + G^(q) (eq. 25), de_f = Kf s / (100 s + A) e (eq. 24), e = q_d - q.
// Model: any model with Arm's calls (Arm<N, S>, or TwoLinkClosedForm<S> for N = 2).
template <int N, class S = double, class ModelT = Arm<N, S>>
class ModifiedPDGravity
    : public ControllerBase<ModifiedPDGravity<N, S, ModelT>, N, S, ModifiedPDGravityParams<N, S>, ModelT> {
  using Base = ControllerBase<ModifiedPDGravity<N, S, ModelT>, N, S, ModifiedPDGravityParams<N, S>, ModelT>;
  friend Base;

 public:
  using typename Base::Model;
  using typename Base::Params;
  using typename Base::Reference;
  using typename Base::State;
  using typename Base::Vector;

 private:
  using Base::Base;

  struct Pending {
    Vector e, de_f;
  };

  static Status validate(const Model&, const Params& p) noexcept { return check_pd_gains<N, S>(p); }
  Status configure_internal(const Params& p) noexcept {
    auto d = BoundaryDerivative<N, S>::create(p.derivative, p.settings.Ts);
    if (!d) return d.error();
    derivative_ = *d;
    return Status::success();
  }

  Vector compute(const State& x, const Reference& r, Pending& out) noexcept {
    const Params& p = this->params_;
    out.e = r.q - x.q;
    if (!this->primed_) derivative_.reset(out.e);
    out.de_f = derivative_.peek(out.e);                                                         // eq. 24
    return p.Kp.cwiseProduct(out.e) + p.Kv.cwiseProduct(out.de_f) + this->model_.gravity(x.q);  // eq. 25
  }
  void commit(const Pending& p) noexcept { derivative_.commit(p.e, p.de_f); }

  BoundaryDerivative<N, S> derivative_;
};

}  // namespace fuzzyarm
