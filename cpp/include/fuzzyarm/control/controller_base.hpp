// What every controller shares, written once (CRTP, no virtual call per step):
// - the update() skeleton: reject bad samples, compute a candidate torque and candidate
//   internal state, and commit that state only when the torque is finite, so a bad sample never
//   enters a filter, integrator or tuning state;
// - the arm model and the parameters it was built with, their accessors, and the default
//   factory create(model, params): Derived::validate, then Derived::configure_internal, then
//   the safety stage.
// A controller defines its Params, its law compute() and its validate(); see docs/DESIGN.md,
// "Controllers".
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <type_traits>
#include <utility>

#include "../core/result.hpp"
#include "../model/arm.hpp"
#include "safety.hpp"
#include "types.hpp"

namespace fuzzyarm {

// Settings every controller has.
template <int N, class S = double>
struct ControllerSettings {
  double Ts = 1e-3;                         // sample time [s]
  int max_hold_cycles = 10;                 // bad samples in a row before zero torque and a latched fault
  PlausibilityBounds<N, S> plausibility{};  // a finite measurement beyond these is a bad sample

  Status fit_joint_count(int n) noexcept { return plausibility.fit_joint_count(n); }
};

// Kelly, Santibanez and Loria's derivative gains for the Pelican, Kv = diag(7, 3) N m s/rad,
// shared by PDGravity and ModifiedPDGravity; for N != 2 (a run-time count too) every joint gets 7.
template <int N, class S>
JointVector<S, N> kelly_derivative_gains() noexcept {
  JointVector<S, N> kv = every_joint<JointVector<S, N>>(S(7));
  if constexpr (N == 2) kv[1] = S(3);
  return kv;
}

// Kp and Kv, the gains of every PD law: finite and >= 0 (messages name them).
template <int N, class S, class Params>
Status check_pd_gains(const Params& p) noexcept {
  if (Status s = check_gain<N, S>(p.Kp, "Kp"); !s) return s;
  return check_gain<N, S>(p.Kv, "Kv");
}

// The Model of a controller that needs no arm model (PID): only torque limits.
struct NoModel {};

namespace detail {
// Whether Model has N joints (kAnyJoints: a run-time count, checked at create()) and scalar S
// (NoModel fits every controller).
template <class Model, int N, class S>
struct model_fits : std::bool_constant<Model::dof == N && std::is_same<typename Model::Scalar, S>::value> {};
template <int N, class S>
struct model_fits<NoModel, N, S> : std::true_type {};
}  // namespace detail

// Derived: the controller; Params: its parameters (with a `settings` member of type
// ControllerSettings<N, S>); Model: the arm model it computes with, or NoModel.
template <class Derived, int N, class S, class ParamsT, class ModelT = Arm<N, S>>
class ControllerBase {
 public:
  using Vector = JointVector<S, N>;
  using Matrix = JointMatrix<S, N>;
  using State = ArmState<N, S>;
  using Reference = JointReference<N, S>;
  using Params = ParamsT;
  using Model = ModelT;
  static_assert(detail::model_fits<Model, N, S>::value,
                "the model's joint count and scalar must be the controller's");

  // The default factory: Derived::validate(model, params) (a static hook returning Status),
  // then Derived::configure_internal(params) (builds filters or tuners; may fail), then the
  // safety stage from the model's torque limits and params.settings. The first error wins.
  static Result<Derived> create(const Model& model, const Params& p) noexcept {
    return make(model, model.torque_limits(), p);
  }

  // One control step. noexcept, allocation-free, never returns a non-finite torque. For a
  // run-time joint count, a state or reference of another size is a bad sample.
  Vector update(const State& x, const Reference& r) noexcept { return update(x, r, 1); }

  // The same, `periods` sample times after the previous update (more than 1 when samples were
  // lost between them, as on a network link to the robot): the plausibility stage's step bounds
  // scale with the gap. The filters still take one sample time per update.
  Vector update(const State& x, const Reference& r, int periods) noexcept {
    status_ = ControlStatus{};
    if (safety_.latched() || !sized(x, r) || !all_finite<N, S>(x, r) ||
        !safety_.plausible(x, status_, periods))
      return safety_.reject(status_);
    typename Derived::Pending pending;
    const Vector raw = self().compute(x, r, pending);
    if (!all_finite<N, S>(raw)) return safety_.reject(status_);
    self().commit(pending);
    safety_.remember(x);
    primed_ = true;
    return safety_.accept(raw, status_);
  }

  // Clears every internal state and the latched fault, and forgets the arm: the first update
  // after it is checked against the absolute plausibility bounds only. Filters take their
  // previous error from the first update, so a step in the reference does not kick.
  void reset() noexcept {
    safety_.reset();
    status_ = ControlStatus{};
    primed_ = false;
    self().reset_internal();
  }

  // The same, where the arm is known to be at x (the restart state): x becomes the last accepted
  // measurement, so the first update is also checked for a step against x (a glitch on the very
  // first sample is rejected, as on any other). An x that is not finite or beyond the absolute
  // bounds is not remembered (it would reject every later sample): then as reset().
  // The filters and integrators cannot use x (their state is the error, which needs the
  // reference): they start as after reset().
  void reset(const State& x) noexcept {
    reset();
    ControlStatus ignored;
    if (sized(x) && all_finite<N, S>(x.q) && all_finite<N, S>(x.qd) && safety_.plausible(x, ignored))
      safety_.remember(x);
  }

  const ControlStatus& status() const noexcept { return status_; }
  // The joint count: N, or the run-time count of the model it was created for.
  int joint_count() const noexcept { return static_cast<int>(safety_.limits().size()); }
  double sample_time() const noexcept { return Ts_; }
  const Vector& torque_limits() const noexcept { return safety_.limits(); }
  const PlausibilityBounds<N, S>& plausibility_bounds() const noexcept {
    return safety_.plausibility_bounds();
  }
  const Params& params() const noexcept { return params_; }
  const Model& model() const noexcept {
    static_assert(!std::is_same<Model, NoModel>::value, "this controller holds no arm model");
    return model_;
  }

 protected:
  ControllerBase() = default;
  ControllerBase(const Model& model, const Params& p) : model_(model), params_(p) {}

  // create() for any torque limits; extra arguments go to Derived's constructor after
  // (model, params), e.g. FuzzyPDGravity's fuzzy system.
  // For a run-time joint count (the torque limits' size) every per-joint parameter is first
  // fitted to it (fit_joint_count: one value stands for every joint).
  template <class... Extra>
  static Result<Derived> make(const Model& model, const Vector& torque_limits, const Params& given,
                              const Extra&... extra) noexcept {
    Params p = given;
    if constexpr (N == kAnyJoints) {
      const int n = static_cast<int>(torque_limits.size());
      if (Status s = check_joint_count<N>(n); !s) return s.error();
      if constexpr (!std::is_same<Model, NoModel>::value) {
        if (model.joint_count() != n)
          return Error::make(ErrorKind::size_mismatch, "the model has ", model.joint_count(), " joints but ",
                             n, " torque limits");
      }
      if (Status s = p.fit_joint_count(n); !s) return s.error();
    }
    if (Status s = Derived::validate(model, p); !s) return s.error();
    Derived c(model, p, extra...);
    if (Status s = c.configure_internal(p); !s) return s.error();
    if (Status s = c.configure_base(torque_limits, p.settings); !s) return s.error();
    return c;
  }

  // Whether x (and r) have the controller's joint count (always, for a fixed N).
  bool sized(const State& x) const noexcept {
    const Eigen::Index n = safety_.limits().size();
    return x.q.size() == n && x.qd.size() == n;
  }
  bool sized(const State& x, const Reference& r) const noexcept {
    const Eigen::Index n = safety_.limits().size();
    return sized(x) && r.q.size() == n && r.qd.size() == n && r.qdd.size() == n;
  }

  // Hooks with nothing to do; a controller with its own state hides them.
  struct Pending {};  // the candidate state of one update: nothing
  Status configure_internal(const Params&) noexcept { return Status::success(); }
  void commit(const Pending&) noexcept {}
  void reset_internal() noexcept {}

  Status configure_base(const Vector& torque_limits, const ControllerSettings<N, S>& settings) noexcept {
    if (!(settings.Ts > 0) || !std::isfinite(settings.Ts))
      return Error::make(ErrorKind::invalid_value, "sample time Ts must be positive and finite, got ",
                         settings.Ts);
    auto safety = SafetyStage<N, S>::create(torque_limits, settings.max_hold_cycles, settings.plausibility,
                                            settings.Ts);
    if (!safety) return safety.error();
    safety_ = *safety;
    Ts_ = settings.Ts;
    return Status::success();
  }

  Derived& self() noexcept { return static_cast<Derived&>(*this); }

  SafetyStage<N, S> safety_;
  ControlStatus status_;
  double Ts_ = 1e-3;
  bool primed_ = false;  // false until the first accepted sample after reset
  Model model_;
  Params params_;
};

}  // namespace fuzzyarm
