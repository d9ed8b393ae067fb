// fuzzyarm._core.sim: references, simulate() and simulate_batch() (GIL released).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <fuzzyarm/sim/simulator.hpp>

#include "arrays.hpp"
#include "bindings.hpp"
#include "kernels/controllers.hpp"
#include "kernels/sim_kernels.hpp"
#include "params.hpp"

namespace fuzzyarm_py {
namespace {

using namespace fuzzyarm;
using namespace fuzzyarm::sim;

template <int N>
struct PyReference {
  AnyReference<N> reference;
  std::string kind;
};

const EnumTable<DisturbanceInjection>& injections() {
  static const EnumTable<DisturbanceInjection> t{{{"none", DisturbanceInjection::None},
                                                  {"torque", DisturbanceInjection::Torque},
                                                  {"reference", DisturbanceInjection::Reference}}};
  return t;
}

// SimulationOptions<N>'s fields, in the order of sim.Job; errors name the bare option, e.g.
// "disturbance_sigma needs 2 values", as they always did.
template <int N>
const FieldTable<SimulationOptions<N>>& options_table() {
  using O = SimulationOptions<N>;
  static const FieldTable<O> table = [] {
    FieldTable<O> t("simulation option", false);
    t.template scalar<double>("duration", [](O& o) -> auto& { return o.duration; }, "simulated time [s]");
    t.template scalar<double>("Ts", [](O& o) -> auto& { return o.Ts; }, "control period [s]");
    t.custom(
        "substeps", [](const O& o) { return py::object(py::int_(o.substeps)); },
        [](O& o, py::handle v) {  // beyond the bound: validate() names it
          o.substeps = static_cast<int>(std::min<long long>(integer_arg(v, "substeps", 1), kMaxSubsteps + 1));
        },
        "RK4 steps per control period (an integer in [1, 10000])");
    t.template choice<DisturbanceInjection>(
        "injection", [](O& o) -> auto& { return o.injection; }, injections(),
        "where the band-limited disturbance enters");
    t.template vector<N, double>(
        "disturbance_sigma", [](O& o) -> auto& { return o.disturbance_sigma; },
        "disturbance standard deviation per joint [N m] or [rad]");
    t.template scalar<double>(
        "disturbance_Tn", [](O& o) -> auto& { return o.disturbance_Tn; },
        "disturbance sample (hold) time [s]");
    t.template vector<N, double>(
        "measurement_sigma_q", [](O& o) -> auto& { return o.measurement_sigma_q; },
        "position measurement noise per joint [rad]");
    t.template vector<N, double>(
        "measurement_sigma_qd", [](O& o) -> auto& { return o.measurement_sigma_qd; },
        "velocity measurement noise per joint [rad/s]");
    t.custom(
        "seed", [](const O& o) { return py::object(py::int_(o.seed)); },
        [](O& o, py::handle v) { o.seed = static_cast<std::uint64_t>(integer_arg(v, "seed", 0)); },
        "seed of the noise streams (an integer >= 0)");
    t.template scalar<double>(
        "divergence_limit", [](O& o) -> auto& { return o.divergence_limit; },
        "|q| or |qd| beyond this ends the run: diverged");
    t.custom(
        "record", [](const O& o) { return py::object(py::bool_(o.record)); },
        [](O& o, py::handle v) {
          if (!py::isinstance<py::bool_>(v) && !py::isinstance<py::int_>(v))
            throw py::type_error("record must be True or False, got " + py::repr(v).cast<std::string>());
          o.record = v.cast<bool>();
        },
        "False: summary only (for tuning), nothing per sample is stored");
    return t;
  }();
  return table;
}

template <int N>
struct OptionsTag {};
template <int N>
using Options = Record<SimulationOptions<N>, OptionsTag<N>>;

// The options of a run: a SimulationOptions object, or a dict of some of its fields.
template <int N>
SimulationOptions<N> options_from(py::handle options) {
  if (py::isinstance<Options<N>>(options)) return options.cast<const Options<N>&>().value;
  if (py::isinstance<py::dict>(options))
    return options_table<N>().apply(SimulationOptions<N>{}, options.cast<py::dict>());
  throw py::type_error("options must be a SimulationOptions" + dof_suffix<N>() + " or a dict, got " +
                       py::repr(options).cast<std::string>());
}

// An initial state: None (zeros), a number (every joint) or n numbers (n: the plant's joints).
template <int N>
JointVector<double, N> initial_from(py::handle value, const char* name, int n) {
  JointVector<double, N> v = JointVector<double, N>::Zero(n);
  if (!value.is_none()) assign_vector<N, double>(v, value, name, n);
  return v;
}

// A joint vector argument (a reference's q0, ...): a 1-D array of N numbers, or for a run-time
// count of 1 to kMaxJoints (exactly n where the count is known, n >= 0); a TypeError or
// ValueError naming it otherwise.
template <int N>
JointVector<double, N> vector_arg(py::handle value, const char* name, long n = N) {
  const auto wrong = [&] {
    return py::type_error(std::string(name) + " must be a 1-D sequence of numbers, got " +
                          py::repr(value).cast<std::string>());
  };
  if (py::isinstance<py::str>(value) || value.is_none()) throw wrong();
  const auto a = Array::ensure(value);
  if (!a) {
    PyErr_Clear();
    throw wrong();
  }
  if (a.ndim() != 1) throw wrong();
  const long got = static_cast<long>(a.shape(0));
  if (n >= 0 ? got != n : (got < 1 || got > kMaxJoints))
    throw py::value_error(std::string(name) + " has " + std::to_string(got) + " values; expected " +
                          (n >= 0 ? std::to_string(n) : "1 to " + std::to_string(kMaxJoints)));
  return Eigen::Map<const JointVector<double, N>>(a.data(), got);
}

template <int N>
AnyController<N> controller_from(py::handle obj) {
  // The bound classes are the variant's alternatives; copy the caller's controller in.
  if (py::isinstance<PID<N>>(obj)) return obj.cast<const PID<N>&>();
  if (py::isinstance<PDGravity<N>>(obj)) return obj.cast<const PDGravity<N>&>();
  if (py::isinstance<ComputedTorque<N>>(obj)) return obj.cast<const ComputedTorque<N>&>();
  if (py::isinstance<ModifiedPDGravity<N>>(obj)) return obj.cast<const ModifiedPDGravity<N>&>();
  if (py::isinstance<FuzzyPDGravity<N>>(obj)) return obj.cast<const FuzzyPDGravity<N>&>();
  throw py::type_error("expected a fuzzyarm controller for " +
                       (N == kAnyJoints ? std::string("any") : std::to_string(N)) + " joints, got " +
                       py::repr(obj).cast<std::string>());
}

template <int N>
void bind_dof(py::module_& m) {
  using V = JointVector<double, N>;
  using Ref = PyReference<N>;
  using Res = SimulationResult<N>;
  const std::string suffix = dof_suffix<N>();

  bind_record<Options<N>, SimulationOptions<N>>(
      m, ("SimulationOptions" + suffix).c_str(), "SimulationOptions" + suffix,
      "Options of one closed-loop run (SimulationOptions<" + suffix + "> in C++), with their C++ defaults.",
      options_table<N>());

  py::class_<Ref>(m, ("Reference" + suffix).c_str(), "A reference trajectory (q_d, qd_d, qdd_d) of t.")
      .def_static(
          "step",
          [](py::handle q0, py::handle qf) {
            return Ref{unwrap(StepReference<N>::make(vector_arg<N>(q0, "q0"), vector_arg<N>(qf, "q_target"))),
                       "step"};
          },
          py::arg("q0"), py::arg("q_target"), "Step from q0 to q_target at t = 0.")
      .def_static(
          "quintic",
          [](py::handle q0, py::handle qf, double T) {
            return Ref{
                unwrap(QuinticReference<N>::make(vector_arg<N>(q0, "q0"), vector_arg<N>(qf, "q_target"), T)),
                "quintic"};
          },
          py::arg("q0"), py::arg("q_target"), py::arg("duration"),
          "Quintic point-to-point move, zero velocity and acceleration at both ends.")
      .def_static(
          "sinusoid",
          [](py::handle offset, py::handle amplitude, py::handle frequency, py::handle phase) {
            return Ref{unwrap(SinusoidReference<N>::make(
                           vector_arg<N>(offset, "offset"), vector_arg<N>(amplitude, "amplitude"),
                           vector_arg<N>(frequency, "frequency"), vector_arg<N>(phase, "phase"))),
                       "sinusoid"};
          },
          py::arg("offset"), py::arg("amplitude"), py::arg("frequency"), py::arg("phase"),
          "offset + amplitude sin(2 pi frequency t + phase).")
      .def_readonly("kind", &Ref::kind)
      .def(
          "at",
          [](const Ref& r, double t) {
            return std::visit(
                [t](const auto& ref) {
                  const auto s = ref.at(t);
                  return py::make_tuple(V(s.q), V(s.qd), V(s.qdd));
                },
                r.reference);
          },
          py::arg("t"), "(q_d, qd_d, qdd_d) at time t.");

  py::class_<Res>(m, ("SimulationResult" + suffix).c_str(), "Trajectories (per control sample) and summary.")
      .def_readonly("t", &Res::t)
      .def_readonly("q", &Res::q)
      .def_readonly("qd", &Res::qd)
      .def_readonly("q_ref", &Res::q_ref)
      .def_readonly("qd_ref", &Res::qd_ref)
      .def_readonly("qdd_ref", &Res::qdd_ref)
      .def_readonly("torque", &Res::torque)
      .def_readonly("disturbance", &Res::disturbance)
      .def_readonly("fuzzy_torque", &Res::fuzzy_torque)
      .def_readonly("coriolis_centrifugal", &Res::coriolis_centrifugal)
      .def_readonly("saturated_mask", &Res::saturated_mask)
      .def_readonly("fault", &Res::fault)
      .def_readonly("fuzzy_no_rule", &Res::fuzzy_no_rule)
      .def_readonly("samples", &Res::samples)
      .def_readonly("saturated_samples", &Res::saturated_samples)
      .def_readonly("fault_samples", &Res::fault_samples)
      .def_readonly("diverged", &Res::diverged)
      .def_readonly("cancelled", &Res::cancelled)
      .def_readonly("final_q", &Res::final_q)
      .def_readonly("final_qd", &Res::final_qd)
      .def_readonly("final_error", &Res::final_error)
      .def_property_readonly("iae", [](const Res& r) { return V(r.integrals.iae()); })
      .def_property_readonly("ise", [](const Res& r) { return V(r.integrals.ise()); })
      .def_property_readonly("itae", [](const Res& r) { return V(r.integrals.itae()); })
      .def_property_readonly("peak_torque", [](const Res& r) { return V(r.integrals.peak_torque()); })
      .def_property_readonly("rms_torque", [](const Res& r) { return V(r.integrals.rms_torque()); })
      .def_property_readonly("torque_total_variation",
                             [](const Res& r) { return V(r.integrals.torque_total_variation()); });

  m.def(("simulate" + suffix).c_str(),
        [](const Arm<N, double>& plant, py::handle controller, const Ref& reference, py::handle options,
           py::handle q0, py::handle qd0) {
          const AnyController<N> c = controller_from<N>(controller);
          SimulationOptions<N> o = options_from<N>(options);
          const int n = plant.joint_count();
          const V x0 = initial_from<N>(q0, "q0", n), v0 = initial_from<N>(qd0, "qd0", n);
          if constexpr (N == kAnyJoints) unwrap(o.fit_joint_count(n));
          unwrap(validate(o));
          const std::string what = "simulate: recording " + std::to_string(sample_count(o)) + " samples";
          check_memory(recorded_bytes(o, n), what);
          auto run = [&](const SimulationOptions<N>& opts) {
            return simulate_any<N>(plant, c, reference.reference, opts, x0, v0);
          };
          try {
            if (static_cast<double>(sample_count(o)) * o.substeps < kCancellableWork) {
              py::gil_scoped_release release;
              return unwrap(run(o));
            }
            std::atomic<bool> cancel{false};
            SimulationOptions<N> cancellable = o;
            cancellable.cancel = &cancel;
            return unwrap(run_cancellable(cancel, [&] { return run(cancellable); }));
          } catch (const std::bad_alloc&) {  // the check passed but the allocation failed anyway
            raise_memory_error(recorded_bytes(o, n), available_memory_bytes(), what);
          }
        },
        py::arg("plant"), py::arg("controller"), py::arg("reference"), py::arg("options") = py::dict(),
        py::arg("q0") = py::none(), py::arg("qd0") = py::none());

  m.def(
      ("simulate_batch" + suffix).c_str(),
      [](const py::list& jobs, py::handle threads_arg) {
        const auto threads =
            static_cast<unsigned>(std::min<long long>(integer_arg(threads_arg, "threads", 0), 4096));
        std::vector<SimulationJob<N, AnyController<N>>> batch;
        batch.reserve(jobs.size());
        std::atomic<bool> cancel{false};
        double bytes = 0;
        for (py::handle job : jobs) {                         // a sim.Job or any object with these attributes
          const py::object plant_object = job.attr("plant");  // held while `plant` refers into it
          const auto& plant = plant_object.cast<const Arm<N, double>&>();
          const int n = plant.joint_count();
          batch.push_back({controller_from<N>(job.attr("controller")), plant,
                           job.attr("reference").cast<const Ref&>().reference,
                           options_from<N>(job.attr("options")), initial_from<N>(job.attr("q0"), "q0", n),
                           initial_from<N>(job.attr("qd0"), "qd0", n)});
          batch.back().options.cancel = &cancel;
          // A run-time count: the options fitted to the plant here (simulate() would too) so
          // that the memory estimate is the run's; a misfit is left for simulate() to report.
          if constexpr (N == kAnyJoints) (void)batch.back().options.fit_joint_count(n);
          if (validate(batch.back().options)) bytes += recorded_bytes(batch.back().options, n);
        }
        check_memory(bytes, "simulate_batch: recording " + std::to_string(batch.size()) + " runs");
        std::vector<Result<Res>> results =
            run_cancellable(cancel, [&] { return simulate_batch_any<N>(batch, threads); });
        std::vector<Res> out;
        out.reserve(results.size());
        for (std::size_t i = 0; i < results.size(); ++i) {
          if (!results[i].ok()) raise_error(results[i].error(), "job " + std::to_string(i) + ": ");
          out.push_back(std::move(results[i].value()));
        }
        return out;
      },
      py::arg("jobs"), py::arg("threads") = 0,
      "Runs jobs (objects with plant, controller, reference, options, q0, qd0: sim.Job) on a C++ thread pool "
      "(0: all cores).");

  m.def(
      ("disturbance_scale" + suffix).c_str(),
      [](const Arm<N, double>& plant, py::handle q_home, py::handle q_target, const std::string& injection) {
        const int n = plant.joint_count();
        return V(disturbance_scale(plant, vector_arg<N>(q_home, "q_home", n),
                                   vector_arg<N>(q_target, "q_target", n),
                                   injections().parse(injection, "injection")));
      },
      py::arg("plant"), py::arg("q_home"), py::arg("q_target"), py::arg("injection"),
      "U_i of the paper's 40 % disturbance: |G_i(q_target)| (torque) or |q_target - q_home| (reference).");
}

}  // namespace

void bind_simulator(py::module_& root) {
  py::module_ m = root.def_submodule("simulator", "Closed-loop simulation (C++)");
  for_each_bound_model([&m](auto n) { bind_dof<decltype(n)::value>(m); });
  m.attr("INJECTIONS") = injections().names();
}

}  // namespace fuzzyarm_py
