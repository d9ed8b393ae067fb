// fuzzyarm._core.control: every controller for each bound joint count (2, 6, 7) and for a
// run-time count (the *Any classes), in double.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <limits>

#include "arrays.hpp"
#include "bindings.hpp"
#include "kernels/controllers.hpp"
#include "params.hpp"
#include "py_basis.hpp"
#include "py_system.hpp"

namespace fuzzyarm_py {
namespace {

using namespace fuzzyarm;

// The enumerations' names: the only place they are spelled (Python reads them from here).
const EnumTable<Discretization>& discretizations() {
  static const EnumTable<Discretization> t{{{"tustin", Discretization::Tustin},
                                            {"backward_euler", Discretization::BackwardEuler},
                                            {"zoh", Discretization::ZeroOrderHold}}};
  return t;
}
const EnumTable<FuzzyRuleBase>& rule_bases() {
  static const EnumTable<FuzzyRuleBase> t{
      {{"7", FuzzyRuleBase::SevenRules}, {"49", FuzzyRuleBase::FortyNineRules}}};
  return t;
}
const EnumTable<InertiaEstimate>& inertia_estimates() {
  static const EnumTable<InertiaEstimate> t{
      {{"model", InertiaEstimate::Model}, {"identity", InertiaEstimate::Identity}}};
  return t;
}
const EnumTable<TuningMode>& tuning_modes() {
  static const EnumTable<TuningMode> t{
      {{"bounded", TuningMode::Bounded}, {"literal", TuningMode::Literal}, {"off", TuningMode::Off}}};
  return t;
}

template <int N, class Params>
void add_settings(FieldTable<Params>& t) {
  t.template scalar<double>("Ts", [](Params& p) -> auto& { return p.settings.Ts; }, "sample time [s]");
  t.template scalar<int>(
      "max_hold_cycles", [](Params& p) -> auto& { return p.settings.max_hold_cycles; },
      "bad samples in a row before zero torque and a latched fault");
  // The plausibility stage (control/safety.hpp): a finite sample beyond these is a bad sample.
  t.template vector<N, double>(
      "max_position", [](Params& p) -> auto& { return p.settings.plausibility.position; },
      "plausible |q| [rad] (inf: no check)");
  t.template vector<N, double>(
      "max_velocity", [](Params& p) -> auto& { return p.settings.plausibility.velocity; },
      "plausible |qd| [rad/s] (inf: no check)");
  t.template vector<N, double>(
      "max_position_step", [](Params& p) -> auto& { return p.settings.plausibility.position_step; },
      "plausible |q change| per sample [rad] (< 0: max_velocity * Ts)");
  t.template vector<N, double>(
      "max_velocity_step", [](Params& p) -> auto& { return p.settings.plausibility.velocity_step; },
      "plausible |qd change| per sample [rad/s]");
}

template <int N, class Params>
void add_derivative(FieldTable<Params>& t) {
  t.template vector<N, double>(
      "A", [](Params& p) -> auto& { return p.derivative.A; },
      "boundary derivative A of eq. 24 (pole at A/100 rad/s)");
  t.template vector<N, double>(
      "Kf", [](Params& p) -> auto& { return p.derivative.Kf; },
      "boundary derivative gain K of eq. 24 (Kf = A: unit derivative)");
  t.template choice<Discretization>(
      "derivative_method", [](Params& p) -> auto& { return p.derivative.method; }, discretizations(),
      "discretization of eq. 24");
  t.template scalar<bool>(
      "derivative_kick", [](Params& p) -> auto& { return p.derivative.kick_on_reset; },
      "false: no derivative kick at reset; true: the filter starts from rest and "
      "sees the step as Simulink does");
}

template <int N, class Params>
void add_pd(FieldTable<Params>& t, const char* units_p, const char* units_v) {
  t.template vector<N, double>("Kp", [](Params& p) -> auto& { return p.Kp; }, units_p);
  t.template vector<N, double>("Kv", [](Params& p) -> auto& { return p.Kv; }, units_v);
}

template <int N>
FieldTable<typename PID<N>::Params> pid_fields() {
  using P = typename PID<N>::Params;
  FieldTable<P> t;
  add_pd<N>(t, "proportional gain [N m/rad]", "derivative gain [N m s/rad]");
  t.template vector<N, double>("Ki", [](P& p) -> auto& { return p.Ki; }, "integral gain [N m/(rad s)]");
  add_derivative<N>(t);
  add_settings<N>(t);
  return t;
}

template <class C, int N>
FieldTable<typename C::Params> pd_fields(const char* up, const char* uv) {
  FieldTable<typename C::Params> t;
  add_pd<N>(t, up, uv);
  add_settings<N>(t);
  return t;
}

template <int N>
FieldTable<typename ModifiedPDGravity<N>::Params> modified_fields() {
  FieldTable<typename ModifiedPDGravity<N>::Params> t;
  add_pd<N>(t, "proportional gain [N m/rad]", "gain on the boundary derivative [N m s/rad]");
  add_derivative<N>(t);
  add_settings<N>(t);
  return t;
}

template <int N>
FieldTable<typename FuzzyPDGravity<N>::Params> fuzzy_fields() {
  using P = typename FuzzyPDGravity<N>::Params;
  FieldTable<P> t;
  add_pd<N>(t, "proportional gain inside M^ [1/s^2]", "derivative gain inside M^ [1/s]");
  t.template vector<N, double>(
      "theta", [](P& p) -> auto& { return p.theta; }, "fuzzy gain updating factor of eqs. 27-29 [N m]");
  t.template choice<FuzzyRuleBase>(
      "rule_base", [](P& p) -> auto& { return p.rule_base; }, rule_bases(),
      "built-in rule base: 7 rules on s, or 49 rules on (e, de)");
  t.template vector<N, double>(
      "E", [](P& p) -> auto& { return p.E; }, "error scale of the 49-rule input [rad]");
  t.template vector<N, double>(
      "dE", [](P& p) -> auto& { return p.dE; }, "error-rate scale of the 49-rule input [rad/s]");
  t.template vector<N, double>(
      "lambda", [](P& p) -> auto& { return p.lambda; }, "s = de_f + lambda e of the 7-rule input [1/s]");
  t.template vector<N, double>(
      "S_scale", [](P& p) -> auto& { return p.S_scale; }, "scale of s for the 7-rule input [rad/s]");
  t.template choice<InertiaEstimate>(
      "inertia", [](P& p) -> auto& { return p.inertia; }, inertia_estimates(),
      "M^ of eq. 26: the model's M(q), or the identity");
  add_derivative<N>(t);
  t.template choice<TuningMode>(
      "tuning_mode", [](P& p) -> auto& { return p.tuning.mode; }, tuning_modes(),
      "eq. 30 online tuning: bounded (default), literal, off");
  t.template vector<N, double>("K", [](P& p) -> auto& { return p.tuning.K; }, "eq. 30's K [1/s]");
  t.template vector<N, double>(
      "gamma", [](P& p) -> auto& { return p.tuning.gamma; },
      "bounded mode: alpha = min(alpha_max, 1 + gamma |s|) [s/rad]");
  t.template scalar<double>(
      "alpha_max", [](P& p) -> auto& { return p.tuning.alpha_max; }, "bounded mode: largest alpha");
  t.template vector<N, double>(
      "integral_limit", [](P& p) -> auto& { return p.tuning.integral_limit; },
      "bound on the error integral of eq. 30 [rad s]");
  add_settings<N>(t);
  return t;
}

py::dict status_dict(const ControlStatus& s) {
  py::dict d;
  d["saturated_mask"] = s.saturated_mask;
  d["saturated_joints"] = s.saturated_count();
  d["fuzzy_no_rule"] = s.fuzzy_no_rule;
  d["fault"] = s.fault;
  d["fault_latched"] = s.fault_latched;
  d["consecutive_bad_samples"] = s.consecutive_bad_samples;
  py::list checks;  // the plausibility checks that rejected this sample
  if (s.implausible & kPositionBound) checks.append("position");
  if (s.implausible & kVelocityBound) checks.append("velocity");
  if (s.implausible & kPositionStep) checks.append("position_step");
  if (s.implausible & kVelocityStep) checks.append("velocity_step");
  d["implausible"] = checks;
  d["implausible_joint"] = s.implausible_joint;
  return d;
}

// A joint vector argument of update/reset: n numbers (a list, an array; n is the controller's
// joint count), or a TypeError/ValueError naming it rather than pybind11's "incompatible function
// arguments". NaN and inf pass: the controller's safety stage treats them as bad samples.
template <int N>
JointVector<double, N> joint_arg(py::handle value, const char* name, int n) {
  if (value.is_none() || py::isinstance<py::str>(value))
    throw py::type_error(std::string(name) + " must be " + std::to_string(n) + " numbers, got " +
                         py::repr(value).cast<std::string>());
  const auto a = Array::ensure(value);
  if (!a)
    throw py::type_error(std::string(name) + " must be " + std::to_string(n) + " numbers, got " +
                         py::repr(value).cast<std::string>());
  if (a.ndim() != 1 || a.shape(0) != n)
    throw py::value_error(std::string(name) + " has shape " + shape_of(a) + "; expected (" +
                          std::to_string(n) + ",), one value per joint");
  return Eigen::Map<const JointVector<double, N>>(a.data(), n);
}

// An optional joint vector: None is zero.
template <int N>
JointVector<double, N> joint_arg_or_zero(py::handle value, const char* name, int n) {
  return value.is_none() ? JointVector<double, N>(JointVector<double, N>::Zero(n))
                         : joint_arg<N>(value, name, n);
}

// Each controller's Params as its own Python class (the tag keeps them apart even if two
// controllers shared one Params type).
template <class C>
struct ParamsTag {};
template <class C>
using ParamsOf = Record<typename C::Params, ParamsTag<C>>;

// The documented defaults for an arm: FuzzyPDGravity's theta depends on it, the others' do not.
template <class C>
struct IsFuzzy : std::false_type {};
template <int N>
struct IsFuzzy<FuzzyPDGravity<N>> : std::true_type {};

template <int N, class C>
typename C::Params defaults_for(const Arm<N, double>& arm) {
  if constexpr (IsFuzzy<C>::value)
    return C::defaults_for(arm);
  else {
    (void)arm;
    return typename C::Params{};
  }
}

// A controller's parameters from its Params object (taken whole) or a dict (over the arm's defaults).
template <int N, class C>
typename C::Params params_from(py::handle params, const FieldTable<typename C::Params>& table,
                               const Arm<N, double>& arm, const std::string& name) {
  if (py::isinstance<ParamsOf<C>>(params)) return params.cast<const ParamsOf<C>&>().value;
  if (py::isinstance<py::dict>(params)) return table.apply(defaults_for<N, C>(arm), params.cast<py::dict>());
  throw py::type_error(name + ": params must be a " + name + ".Params or a dict, got " +
                       py::str(py::type::of(params).attr("__name__")).cast<std::string>());
}

// C.Params: the bound parameter class, with for_arm (the defaults an arm implies) and validate.
template <int N, class C>
void bind_params(py::class_<C>& cls, const std::string& name, const FieldTable<typename C::Params>& table) {
  using P = typename C::Params;
  using R = ParamsOf<C>;
  bind_record<R, P>(
      cls, "Params", name + ".Params",
      "Parameters of " + name +
          ": Params(**fields) starts from the C++ defaults (Params{}); "
          "Params.for_arm(arm, **fields) from the documented defaults for an arm (they differ only "
          "for FuzzyPDGravity, whose theta is 5 % of each torque limit).",
      table)
      .def_static(
          "for_arm",
          [&table](const Arm<N, double>& arm, const py::kwargs& fields) {
            return R{table.apply(defaults_for<N, C>(arm), fields)};
          },
          py::arg("arm"), "The documented defaults for `arm`, the given fields replaced.")
      .def(
          "validate", [](const R& r, const Arm<N, double>& arm) { (void)unwrap(C::create(arm, r.value)); },
          py::arg("arm"),
          "Raises ValueError naming the first bad field, as the controller's constructor does.");
}

// Methods every controller class has.
template <int N, class C, class Table>
void add_common(py::class_<C>& cls, const Table& table) {
  using V = JointVector<double, N>;
  cls.def(
         "update",
         [](C& c, py::handle q, py::handle qd, py::handle q_d, py::handle qd_d, py::handle qdd_d) {
           const int n = c.joint_count();
           ArmState<N> x;
           x.q = joint_arg<N>(q, "q", n);
           x.qd = joint_arg<N>(qd, "qd", n);
           JointReference<N> r;
           r.q = joint_arg<N>(q_d, "q_d", n);
           r.qd = joint_arg_or_zero<N>(qd_d, "qd_d", n);
           r.qdd = joint_arg_or_zero<N>(qdd_d, "qdd_d", n);
           return V(c.update(x, r));
         },
         py::arg("q"), py::arg("qd"), py::arg("q_d"), py::arg("qd_d") = py::none(),
         py::arg("qdd_d") = py::none(),
         "One control step: torque (N,) for the measured state and the reference; never non-finite.")
      .def(
          "reset",
          [](C& c, py::handle q, py::handle qd) {
            if (q.is_none()) {
              // Without a state the controller forgets the arm: claiming q = 0 would make the
              // plausibility stage reject an arm that is far from zero.
              if (!qd.is_none())
                throw py::value_error("reset: qd was given without q; give q too (or neither)");
              c.reset();
              return;
            }
            ArmState<N> x;
            x.q = joint_arg<N>(q, "q", c.joint_count());
            x.qd = joint_arg_or_zero<N>(qd, "qd", c.joint_count());
            c.reset(x);
          },
          py::arg("q") = py::none(), py::arg("qd") = py::none(),
          "Clears internal states and a latched fault. With q (and qd, default 0) the arm's state at\n"
          "the restart: the first update is checked for a step against it (max_position_step).")
      .def_property_readonly(
          "status", [](const C& c) { return status_dict(c.status()); },
          "Status of the last update: saturation, fuzzy no-rule count, fault flags.")
      .def_property_readonly(
          "params", [&table](const C& c) { return table.to_dict(c.params()); },
          "Parameters as a JSON-serializable dict (accepted back as keyword arguments).")
      .def_property_readonly(
          "parameters", [](const C& c) { return ParamsOf<C>{c.params()}; },
          "Parameters as this class's Params object (a copy).")
      .def_property_readonly("torque_limits", [](const C& c) { return V(c.torque_limits()); })
      .def_property_readonly("sample_time", &C::sample_time)
      .def("copy", [](const C& c) { return C(c); }, "An independent copy (same parameters and state).");
  // The joint count: a class property for a fixed count, the instance's for the run-time one.
  if constexpr (N == kAnyJoints)
    cls.def_property_readonly("dof", [](const C& c) { return c.joint_count(); });
  else
    cls.def_property_readonly_static("dof", [](py::object) { return N; });
}

// A controller class built from (arm, params: Params object or dict), with the methods every
// controller has; `spec_name` is its name in specs and on the command line (class attribute `name`).
template <int N, class C, class Table>
py::class_<C> bind_controller(py::module_& m, const std::string& name, const char* spec_name,
                              const std::string& summary, const Table& table) {
  py::class_<C> cls(m, name.c_str(), (summary + "\n\nParameters:\n" + table.describe()).c_str());
  cls.def(py::init([&table, name](const Arm<N, double>& arm, py::handle params) {
            return unwrap(C::create(arm, params_from<N, C>(params, table, arm, name)));
          }),
          py::arg("arm"), py::arg("params") = py::dict());
  cls.attr("name") = spec_name;
  bind_params<N>(cls, name, table);
  add_common<N>(cls, table);
  return cls;
}

// The basis term of FuzzyPDGravity from an expansion, its input sources (q_j: j, qd_j: N + j)
// and the adaptive law (gamma, bound, dead_zone), or None: fixed consequents.
template <int N>
BasisTerm<N> basis_term(const PyBasis& b, const py::object& sources, const py::object& adaptation) {
  if (sources.is_none())
    throw py::type_error(
        "a BasisExpansion as fuzzy_system needs its inputs: pass a fuzzyarm.estimate.BasisTerm or BasisFit");
  const auto sequence_arg = [](const py::object& v, const char* name) {
    if (!py::isinstance<py::sequence>(v) || py::isinstance<py::str>(v))
      throw py::type_error(std::string(name) + " must be a sequence, got " + py::repr(v).cast<std::string>());
    return v.cast<py::sequence>();
  };
  std::vector<std::int32_t> src;
  for (const py::handle s : sequence_arg(sources, "basis_sources"))
    src.push_back(static_cast<std::int32_t>(integer_arg(s, "basis_sources entry", 0)));
  BasisAdaptation<double> law;
  if (!adaptation.is_none()) {
    const auto t = sequence_arg(adaptation, "basis_adaptation");
    if (t.size() != 3) throw py::value_error("basis_adaptation must be (gamma, bound, dead_zone)");
    law.gamma = number_arg(t[0], "gamma");
    law.bound = number_arg(t[1], "bound");
    law.dead_zone = number_arg(t[2], "dead_zone");
  } else {
    law.bound = std::numeric_limits<double>::max();
  }
  return unwrap(BasisTerm<N>::make(b.basis, src.data(), static_cast<int>(src.size()), law));
}

template <int N>
void bind_dof(py::module_& m) {
  using V = JointVector<double, N>;
  const std::string suffix = dof_suffix<N>();

  static const auto pid_table = pid_fields<N>();
  bind_controller<N, PID<N>>(m, "PID" + suffix, "pid",
                             "PID of eq. 12 with the boundary derivative of eq. 24; e = q_d - q.", pid_table)
      .def_property_readonly("integral", [](const PID<N>& c) { return V(c.integral()); });

  static const auto pd_table =
      pd_fields<PDGravity<N>, N>("proportional gain [N m/rad]", "derivative gain on qd_d - qd [N m s/rad]");
  bind_controller<N, PDGravity<N>>(m, "PDGravity" + suffix, "pd-gravity",
                                   "PD + gravity: tau = Kp e + Kv de + G^(q).", pd_table);

  static const auto ct_table =
      pd_fields<ComputedTorque<N>, N>("proportional gain [1/s^2]", "derivative gain [1/s]");
  bind_controller<N, ComputedTorque<N>>(
      m, "ComputedTorque" + suffix, "computed-torque",
      "Computed torque (eq. 13): tau = M^(q)(qdd_d + Kv de + Kp e) + N^(q, qd).", ct_table);

  static const auto mpd_table = modified_fields<N>();
  bind_controller<N, ModifiedPDGravity<N>>(
      m, "ModifiedPDGravity" + suffix, "modified-pd-gravity",
      "Modified PD + gravity (eqs. 24-25): tau = Kp e + Kv de_f + G^(q).", mpd_table);

  // FuzzyPDGravity: defaults depend on the arm (theta), and any fuzzy system can be plugged in.
  using F = FuzzyPDGravity<N>;
  static const auto fuzzy_table = fuzzy_fields<N>();
  py::class_<F> cls(
      m, ("FuzzyPDGravity" + suffix).c_str(),
      ("The paper's controller (eq. 26): tau = theta F(.) + M^(q)(qdd_d + Kp_a e + Kv_a de_f) + "
       "G^(q), online tuning of eq. 30.\n\nParameters:\n" +
       fuzzy_table.describe())
          .c_str());
  const std::string name = "FuzzyPDGravity" + suffix;
  cls.def(py::init([name](const Arm<N, double>& arm, py::handle params, py::object system,
                          const py::object& basis_sources, const py::object& basis_adaptation) {
            const auto p = params_from<N, F>(params, fuzzy_table, arm, name);
            if (system.is_none()) return unwrap(F::create(arm, p));
            if (py::isinstance<PyBasis>(system))
              return unwrap(F::create(
                  arm, p, basis_term<N>(system.cast<const PyBasis&>(), basis_sources, basis_adaptation)));
            if (!py::isinstance<PySystem>(system))
              throw py::type_error(
                  "fuzzy_system must be a fuzzyarm.fuzzy.System (built, or read by "
                  "fuzzy.load_fis) or a basis term (fuzzyarm.estimate.BasisTerm or BasisFit), got " +
                  std::string(py::str(py::type::of(system).attr("__name__"))));
            return unwrap(F::create(arm, p, system.cast<PySystem&>().sys_d()));
          }),
          py::arg("arm"), py::arg("params") = py::dict(), py::arg("fuzzy_system") = py::none(),
          py::arg("basis_sources") = py::none(), py::arg("basis_adaptation") = py::none());
  cls.attr("name") = "fuzzy-pd-gravity";
  bind_params<N>(cls, name, fuzzy_table);
  cls.def_property_readonly(
      "gain_factor", [](const F& c) { return V(c.gain_factor()); }, "alpha of eq. 30 in the last update");
  cls.def_property_readonly(
      "fuzzy_torque", [](const F& c) { return V(c.fuzzy_torque()); }, "tau_fuzzy of the last update [N m]");
  cls.def_property_readonly(
      "fuzzy_system",
      [](const F& c) {
        auto s = std::make_unique<PySystem>();  // a copy: editing it leaves the controller as it is
        s->spec = c.fuzzy_system().spec();
        return s;
      },
      "A copy of the Mamdani fuzzy system (a fuzzyarm.fuzzy.System; unused with a basis term).");
  cls.def_property_readonly(
      "basis_expansion",
      [](const F& c) -> py::object {
        const auto* term = c.basis_term();
        if (!term) return py::none();
        auto b = std::make_unique<PyBasis>();  // a copy, with the consequents as adapted so far
        for (int k = 0; k < term->expansion().num_inputs(); ++k) b->axes.push_back(term->expansion().axis(k));
        b->basis = term->expansion();
        return py::cast(std::move(b));
      },
      "A copy of the basis-function term's expansion with its current (adapted) consequents, or None "
      "for the Mamdani term.");
  add_common<N>(cls, fuzzy_table);
}

// The eq. 24 filter for one signal, as the controllers build it.
BoundaryDerivative<1> make_filter(double Kf, double A, double Ts, const std::string& method) {
  typename BoundaryDerivative<1>::Params p;
  p.A[0] = A;
  p.Kf[0] = Kf;
  p.method = discretizations().parse(method, "method");
  return unwrap(BoundaryDerivative<1>::create(p, Ts));
}

}  // namespace

void bind_control(py::module_& root) {
  py::module_ m = root.def_submodule(
      "control", "Controllers (C++), one class per bound joint count N, and *Any for any other count");
  for_each_bound_model([&m](auto n) { bind_dof<decltype(n)::value>(m); });
  m.attr("DISCRETIZATIONS") = discretizations().names();
  m.attr("RULE_BASES") = rule_bases().names();
  m.attr("INERTIA_ESTIMATES") = inertia_estimates().names();
  m.attr("TUNING_MODES") = tuning_modes().names();

  m.def(
      "boundary_derivative_coefficients",
      [](double Kf, double A, double Ts, const std::string& method) {
        const auto s = make_filter(Kf, A, Ts, method).section(0);
        return py::make_tuple(py::make_tuple(s.b0, s.b1), py::make_tuple(1.0, s.a1));
      },
      py::arg("Kf"), py::arg("A"), py::arg("Ts"), py::arg("method") = "tustin",
      "((b0, b1), (1, a1)) of H(z) for H(s) = Kf s / (100 s + A) (eq. 24).");
  m.def(
      "boundary_derivative_response",
      [](const Eigen::VectorXd& e, double Kf, double A, double Ts, const std::string& method) {
        auto f = make_filter(Kf, A, Ts, method);
        Eigen::VectorXd y(e.size());
        f.reset(Eigen::Matrix<double, 1, 1>::Zero());  // zero initial conditions, as lsim
        for (Eigen::Index k = 0; k < e.size(); ++k) y[k] = f.update(Eigen::Matrix<double, 1, 1>(e[k]))[0];
        return y;
      },
      py::arg("e"), py::arg("Kf"), py::arg("A"), py::arg("Ts"), py::arg("method") = "tustin",
      "Filters the samples e with the discretized eq. 24 from zero initial conditions.");
}

}  // namespace fuzzyarm_py
