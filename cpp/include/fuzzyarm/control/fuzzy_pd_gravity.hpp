// The paper's proposed controller: a Mamdani fuzzy estimate of the Coriolis/centrifugal
// torques in parallel with a modified PD inside M^(q) and gravity compensation, with
// online gain tuning (eqs. 24-30).
#pragma once

#include <cmath>
#include <optional>
#include <type_traits>

#include "../fuzzy/system.hpp"
#include "../model/arm.hpp"
#include "basis_term.hpp"
#include "boundary_derivative.hpp"
#include "controller_base.hpp"
#include "online_tuning.hpp"

namespace fuzzyarm {

enum class FuzzyRuleBase {
  SevenRules,      // single_input_rule_base() on s = de_f + lambda e (the abstract's 7 rules)
  FortyNineRules,  // pd_rule_base() on (e / E, de_f / dE) (the Methodology's 49 rules)
};

enum class InertiaEstimate {
  Model,     // M^(q) of the controller's own arm model, as eq. 26
  Identity,  // M^ = I: a model-free variant (and a wiring test against ModifiedPDGravity)
};

// Parameters of FuzzyPDGravity (below).
template <int N, class S = double>
struct FuzzyPDGravityParams {
  using Vector = JointVector<S, N>;
  Vector Kp = every_joint<Vector>(S(100));   // [1/s^2]
  Vector Kv = every_joint<Vector>(S(20));    // [1/s]; critically damped at 10 rad/s with Kp
  Vector theta = every_joint<Vector>(S(1));  // [N m]; defaults_for() takes 5 % of each torque limit
  FuzzyRuleBase rule_base = FuzzyRuleBase::SevenRules;
  Vector E = every_joint<Vector>(S(0.5));      // error scale [rad] (49 rules)
  Vector dE = every_joint<Vector>(S(5));       // error-rate scale [rad/s] (49 rules)
  Vector lambda = every_joint<Vector>(S(10));  // s = de_f + lambda e [1/s] (7 rules)
  Vector S_scale = every_joint<Vector>(S(5));  // scale of s [rad/s] (7 rules)
  InertiaEstimate inertia = InertiaEstimate::Model;
  typename BoundaryDerivative<N, S>::Params derivative{};
  typename OnlineGainTuner<N, S>::Params tuning{};
  ControllerSettings<N, S> settings{};

  Status fit_joint_count(int n) noexcept {
    return first_error(fuzzyarm::fit_joint_count(Kp, n, "Kp"), fuzzyarm::fit_joint_count(Kv, n, "Kv"),
                       fuzzyarm::fit_joint_count(theta, n, "theta"), fuzzyarm::fit_joint_count(E, n, "E"),
                       fuzzyarm::fit_joint_count(dE, n, "dE"), fuzzyarm::fit_joint_count(lambda, n, "lambda"),
                       fuzzyarm::fit_joint_count(S_scale, n, "S_scale"), derivative.fit_joint_count(n),
                       tuning.fit_joint_count(n), settings.fit_joint_count(n));
  }
};

// eq. 26:  tau = tau_fuzzy + M^(q) (qdd_d + Kp_a e + Kv_a de_f) + G^(q)
//   tau_fuzzy_i = theta_i F(e_i / E_i, de_f_i / dE_i)     (49 rules), or
//   tau_fuzzy_i = theta_i F(s_i / S_i), s_i = de_f_i + lambda_i e_i   (7 rules, default)
// theta is the gain updating factor of eqs. 27-29 (a torque scale [N m], F in [-1, 1]);
// de_f is the boundary derivative of eq. 24; Kp_a = alpha Kp and Kv_a = alpha Kv with alpha
// from eq. 30 (OnlineGainTuner). Gains are in acceleration units because they act through M^.
//
// FuzzySystem is held by value: the owning fuzzy::System<S> (default), or any type with
// num_inputs(), num_outputs() and evaluate(const S*, S*) -> fuzzy::EvalReport, such as the
// non-owning fuzzy::SystemView<S> of a generated header, for heap-free firmware (use the
// create(model, params, system) overload with it).
//
// With the owning System<S>, the fuzzy term can instead be a basis-function estimate of B + C
// (control/basis_term.hpp, eqs. 27-29 read as Wang and Mendel's expansion): create(model, params,
// basis) replaces theta F(.) by Theta zeta(q, qd), adapted online when its gamma > 0 (s uses
// lambda). theta, E, dE and S_scale then have no effect; the Mamdani system is kept but unused.
// Model: any model with Arm's calls (Arm<N, S>, or TwoLinkClosedForm<S> for N = 2).
template <int N, class S = double, class FuzzySystem = fuzzy::System<S>, class ModelT = Arm<N, S>>
class FuzzyPDGravity : public ControllerBase<FuzzyPDGravity<N, S, FuzzySystem, ModelT>, N, S,
                                             FuzzyPDGravityParams<N, S>, ModelT> {
  using Base =
      ControllerBase<FuzzyPDGravity<N, S, FuzzySystem, ModelT>, N, S, FuzzyPDGravityParams<N, S>, ModelT>;
  friend Base;

 public:
  using typename Base::Matrix;
  using typename Base::Model;
  using typename Base::Params;  // the same parameters for every FuzzySystem type
  using typename Base::Reference;
  using typename Base::State;
  using typename Base::Vector;
  using System = FuzzySystem;
  // The basis term needs the host containers; firmware types (SystemView) have none.
  static constexpr bool kHostSystem = std::is_same<FuzzySystem, fuzzy::System<S>>::value;
  using Basis = BasisTerm<N, S>;

  // Documented defaults for an arm: theta_i = 5 % of joint i's torque limit.
  static Params defaults_for(const Model& model) noexcept {
    Params p;
    p.theta = model.torque_limits() * S(0.05);
    return p;
  }

  // With the built-in rule base named by p.rule_base (compiled here: owning System<S> only).
  static Result<FuzzyPDGravity> create(const Model& model, const Params& p) noexcept {
    static_assert(std::is_same<FuzzySystem, fuzzy::System<S>>::value,
                  "create(model, params) compiles a fuzzy::System<S>; pass the system for other types");
    auto system = p.rule_base == FuzzyRuleBase::SevenRules
                      ? fuzzy::single_input_rule_base<S>(fuzzy::BuiltinOptions{})
                      : fuzzy::pd_rule_base<S>(fuzzy::BuiltinOptions{});
    if (!system) return system.error();
    return create(model, p, *system);
  }

  // With any fuzzy system of one output and one input (fed s / S) or two inputs
  // (fed e / E and de_f / dE), e.g. one loaded from a .fis file, or a SystemView (no heap).
  static Result<FuzzyPDGravity> create(const Model& model, const Params& p, const System& system) noexcept {
    return Base::make(model, model.torque_limits(), p, system);
  }

  // With a basis term in place of the Mamdani term (host containers only).
  static Result<FuzzyPDGravity> create(const Model& model, const Params& p, const Basis& basis) noexcept {
    static_assert(kHostSystem, "the basis term needs the owning fuzzy::System<S>");
    if constexpr (N == kAnyJoints) {  // a fixed N: BasisTerm<N>::make checked the outputs
      if (basis.joint_count() != model.joint_count())
        return Error::make(ErrorKind::size_mismatch, "the basis term has ", basis.joint_count(),
                           " outputs; the arm has ", model.joint_count(), " joints");
    }
    auto made = create(model, p);
    if (!made) return made.error();
    made->basis_ = basis;
    return made;
  }

  const System& fuzzy_system() const noexcept { return system_; }
  // The basis term (with its current, possibly adapted, consequents), if the controller has one.
  const Basis* basis_term() const noexcept {
    if constexpr (kHostSystem) return basis_ ? &*basis_ : nullptr;
    return nullptr;
  }
  // alpha of eq. 30 used by the last accepted update.
  const Vector& gain_factor() const noexcept { return alpha_; }
  // tau_fuzzy of the last accepted update.
  const Vector& fuzzy_torque() const noexcept { return tau_fuzzy_; }

 private:
  struct NoBasis {};
  struct Pending {
    Vector e, de_f, tau_fuzzy, alpha;
    typename OnlineGainTuner<N, S>::Step tuning;
    // What the basis term fired this step, for its adaptation at commit (host types only: the
    // 768 bytes stay off a firmware stack).
    std::conditional_t<kHostSystem, typename Basis::Activations, NoBasis> basis;
  };

  FuzzyPDGravity(const Model& model, const Params& p, const System& system)
      : Base(model, p), system_(system) {}

  static Status validate(const Model&, const Params& p) noexcept {
    if (Status s = check_pd_gains<N, S>(p); !s) return s;
    if (Status s = check_gain<N, S>(p.theta, "theta"); !s) return s;
    if (Status s = check_gain<N, S>(p.lambda, "lambda"); !s) return s;
    if (Status s = check_gain<N, S>(p.E, "E", false); !s) return s;
    if (Status s = check_gain<N, S>(p.dE, "dE", false); !s) return s;
    return check_gain<N, S>(p.S_scale, "S_scale", false);
  }
  Status configure_internal(const Params& p) noexcept {
    if (system_.num_outputs() != 1)
      return Error::make(ErrorKind::size_mismatch, "fuzzy system must have 1 output, got ",
                         system_.num_outputs());
    if (system_.num_inputs() != 1 && system_.num_inputs() != 2)
      return Error::make(ErrorKind::size_mismatch,
                         "fuzzy system must have 1 input (s) or 2 inputs (e, de), got ",
                         system_.num_inputs());
    auto d = BoundaryDerivative<N, S>::create(p.derivative, p.settings.Ts);
    if (!d) return d.error();
    auto t = OnlineGainTuner<N, S>::create(p.tuning, p.settings.Ts);
    if (!t) return t.error();
    derivative_ = *d;
    tuner_ = *t;
    alpha_ = Vector::Ones(p.Kp.size());
    tau_fuzzy_ = Vector::Zero(p.Kp.size());
    return Status::success();
  }

  Vector compute(const State& x, const Reference& r, Pending& out) noexcept {
    const Params& p = this->params_;
    const Model& arm = this->model_;
    out.e = r.q - x.q;
    if (!this->primed_) derivative_.reset(out.e);
    out.de_f = derivative_.peek(out.e);         // eq. 24
    out.tuning = tuner_.peek(out.e, out.de_f);  // eq. 30
    out.alpha = out.tuning.alpha;

    bool basis_term = false;
    if constexpr (kHostSystem) {
      if (basis_) {  // eqs. 27-29: tau_fuzzy = Theta zeta(q, qd), the estimate of B + C
        out.tau_fuzzy = basis_->evaluate(x.q, x.qd, out.basis);
        this->status_.fuzzy_no_rule = 0;  // a basis grid always fires
        basis_term = true;
      }
    }
    if (!basis_term) mamdani_term(out);

    const Vector v = r.qdd + out.alpha.cwiseProduct(p.Kp).cwiseProduct(out.e) +
                     out.alpha.cwiseProduct(p.Kv).cwiseProduct(out.de_f);  // eq. 25 inside M^
    const Vector linear = p.inertia == InertiaEstimate::Model ? Vector(arm.mass_matrix(x.q) * v) : v;
    return out.tau_fuzzy + linear + arm.gravity(x.q);  // eq. 26
  }

  // eq. 27 with the Mamdani rule base: tau_fuzzy_i = theta_i F(.) of joint i's (e, de_f).
  void mamdani_term(Pending& out) noexcept {
    const Params& p = this->params_;
    // The normalized fuzzy inputs of every joint, chosen once per update (not per joint).
    const int n = static_cast<int>(out.e.size());
    S inputs[joint_capacity<N>][2];
    out.tau_fuzzy.resize(n);  // within the fixed capacity: no allocation
    if (system_.num_inputs() == 1) {
      for (int i = 0; i < n; ++i) inputs[i][0] = (out.de_f[i] + p.lambda[i] * out.e[i]) / p.S_scale[i];
    } else {
      for (int i = 0; i < n; ++i) {
        inputs[i][0] = out.e[i] / p.E[i];
        inputs[i][1] = out.de_f[i] / p.dE[i];
      }
    }
    int no_rule = 0;
    // eq. 27: tau_fuzzy = theta F; eq. 28: F is the normalized (defuzzified) output of the rule
    // base; eq. 29 says the result is B + C (reproduce measures it). One evaluation per joint.
    for (int i = 0; i < n; ++i) {
      S f = S(0);
      const auto report = system_.evaluate(inputs[i], &f);
      no_rule += report.outputs_without_rule > 0 ? 1 : 0;
      out.tau_fuzzy[i] = p.theta[i] * f;
    }
    this->status_.fuzzy_no_rule = no_rule;
  }

  void commit(const Pending& p) noexcept {
    if constexpr (kHostSystem) {
      if (basis_) {
        const Vector s = p.de_f + this->params_.lambda.cwiseProduct(p.e);
        basis_->adapt(p.basis, s, this->params_.settings.Ts);
      }
    }
    derivative_.commit(p.e, p.de_f);
    tuner_.commit(p.tuning);
    alpha_ = p.alpha;
    tau_fuzzy_ = p.tau_fuzzy;
  }
  void reset_internal() noexcept {
    if constexpr (kHostSystem)
      if (basis_) basis_->reset();
    tuner_.reset();
    alpha_.setOnes();
    tau_fuzzy_.setZero();
  }

  System system_;
  std::conditional_t<kHostSystem, std::optional<Basis>, NoBasis> basis_{};
  BoundaryDerivative<N, S> derivative_;
  OnlineGainTuner<N, S> tuner_;
  Vector alpha_ = every_joint<Vector>(S(1));
  Vector tau_fuzzy_ = zero_vector<Vector>();
};

}  // namespace fuzzyarm
