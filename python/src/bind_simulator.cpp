// fuzzyarm._core.sim: references, simulate() and simulate_batch() (GIL released).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <fuzzyarm/sim/simulator.hpp>

#include "bindings.hpp"
#include "controllers.hpp"

namespace fuzzyarm_py {
namespace {

using namespace fuzzyarm;
using namespace fuzzyarm::sim;

template <int N>
struct PyReference {
  AnyReference<N> reference;
  std::string kind;
};

template <int N>
SimulationOptions<N> options_from(const py::dict& d) {
  using V = Eigen::Matrix<double, N, 1>;
  SimulationOptions<N> o;
  auto vec = [&](const char* key, V& out) {
    py::object v = d[key];
    if (py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v)) {
      out.setConstant(v.cast<double>());
      return;
    }
    const auto xs = v.cast<std::vector<double>>();
    if (static_cast<int>(xs.size()) != N)
      throw py::value_error(std::string("option '") + key + "' needs " + std::to_string(N) + " values, got " +
                            std::to_string(xs.size()));
    for (int i = 0; i < N; ++i) out[i] = xs[i];
  };
  for (auto item : d) {
    const std::string key = py::str(item.first).cast<std::string>();
    if (key == "duration") o.duration = item.second.cast<double>();
    else if (key == "Ts") o.Ts = item.second.cast<double>();
    else if (key == "substeps") o.substeps = static_cast<int>(std::min<long long>(integer_arg(item.second, "substeps", 1), kMaxSubsteps + 1));
    else if (key == "disturbance_Tn") o.disturbance_Tn = item.second.cast<double>();
    else if (key == "seed") o.seed = static_cast<std::uint64_t>(integer_arg(item.second, "seed", 0));
    else if (key == "divergence_limit") o.divergence_limit = item.second.cast<double>();
    else if (key == "record") {
      if (!py::isinstance<py::bool_>(item.second) && !py::isinstance<py::int_>(item.second))
        throw py::type_error("record must be True or False, got " + py::repr(item.second).cast<std::string>());
      o.record = item.second.cast<bool>();
    }
    else if (key == "disturbance_sigma") vec("disturbance_sigma", o.disturbance_sigma);
    else if (key == "measurement_sigma_q") vec("measurement_sigma_q", o.measurement_sigma_q);
    else if (key == "measurement_sigma_qd") vec("measurement_sigma_qd", o.measurement_sigma_qd);
    else if (key == "injection") {
      const std::string s = item.second.cast<std::string>();
      if (s == "none") o.injection = DisturbanceInjection::None;
      else if (s == "torque") o.injection = DisturbanceInjection::Torque;
      else if (s == "reference") o.injection = DisturbanceInjection::Reference;
      else throw py::value_error("injection must be none, torque or reference, got '" + s + "'");
    } else {
      throw py::value_error("unknown simulation option '" + key +
                            "'; known: duration, Ts, substeps, injection, disturbance_sigma, disturbance_Tn, "
                            "measurement_sigma_q, measurement_sigma_qd, seed, divergence_limit, record");
    }
  }
  return o;
}

template <int N>
AnyController<N> controller_from(py::handle obj) {
  // The bound classes are the variant's alternatives; copy the caller's controller in.
  if (py::isinstance<PID<N>>(obj)) return obj.cast<const PID<N>&>();
  if (py::isinstance<PDGravity<N>>(obj)) return obj.cast<const PDGravity<N>&>();
  if (py::isinstance<ComputedTorque<N>>(obj)) return obj.cast<const ComputedTorque<N>&>();
  if (py::isinstance<ModifiedPDGravity<N>>(obj)) return obj.cast<const ModifiedPDGravity<N>&>();
  if (py::isinstance<FuzzyPDGravity<N>>(obj)) return obj.cast<const FuzzyPDGravity<N>&>();
  throw py::type_error("expected a fuzzyarm controller for " + std::to_string(N) + " joints, got " +
                       py::repr(obj).cast<std::string>());
}

template <int N>
void bind_dof(py::module_& m) {
  using V = Eigen::Matrix<double, N, 1>;
  using Ref = PyReference<N>;
  using Res = SimulationResult<N>;
  const std::string suffix = std::to_string(N);

  py::class_<Ref>(m, ("Reference" + suffix).c_str(), "A reference trajectory (q_d, qd_d, qdd_d) of t.")
      .def_static(
          "step", [](const V& q0, const V& qf) { return Ref{unwrap(StepReference<N>::make(q0, qf)), "step"}; },
          py::arg("q0"), py::arg("q_target"), "Step from q0 to q_target at t = 0.")
      .def_static(
          "quintic",
          [](const V& q0, const V& qf, double T) {
            return Ref{unwrap(QuinticReference<N>::make(q0, qf, T)), "quintic"};
          },
          py::arg("q0"), py::arg("q_target"), py::arg("duration"),
          "Quintic point-to-point move, zero velocity and acceleration at both ends.")
      .def_static(
          "sinusoid",
          [](const V& offset, const V& amplitude, const V& frequency, const V& phase) {
            return Ref{unwrap(SinusoidReference<N>::make(offset, amplitude, frequency, phase)), "sinusoid"};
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

  m.def(
      ("simulate" + suffix).c_str(),
      [](const Arm<N, double>& plant, py::handle controller, const Ref& reference, const py::dict& options,
         std::optional<V> q0, std::optional<V> qd0) {
        const AnyController<N> c = controller_from<N>(controller);
        const SimulationOptions<N> o = options_from<N>(options);
        const V x0 = q0 ? *q0 : V::Zero(), v0 = qd0 ? *qd0 : V::Zero();
        unwrap(validate(o));
        const std::string what = "simulate: recording " + std::to_string(sample_count(o)) + " samples";
        check_memory(recorded_bytes(o), what);
        auto run = [&](const SimulationOptions<N>& opts) {
          return std::visit([&](const auto& ctl) { return simulate(plant, ctl, reference.reference, opts, x0, v0); }, c);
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
          raise_memory_error(recorded_bytes(o), available_memory_bytes(), what);
        }
      },
      py::arg("plant"), py::arg("controller"), py::arg("reference"), py::arg("options") = py::dict(),
      py::arg("q0") = py::none(), py::arg("qd0") = py::none());

  m.def(
      ("simulate_batch" + suffix).c_str(),
      [](const py::list& jobs, py::handle threads_arg) {
        const auto threads = static_cast<unsigned>(std::min<long long>(integer_arg(threads_arg, "threads", 0), 4096));
        std::vector<SimulationJob<N, AnyController<N>>> batch;
        batch.reserve(jobs.size());
        std::atomic<bool> cancel{false};
        double bytes = 0;
        for (py::handle item : jobs) {
          const auto t = item.cast<py::tuple>();
          if (t.size() != 6)
            throw py::value_error("each job is (plant, controller, reference, options, q0, qd0)");
          const V x0 = t[4].is_none() ? V::Zero() : t[4].cast<V>();
          const V v0 = t[5].is_none() ? V::Zero() : t[5].cast<V>();
          batch.push_back({controller_from<N>(t[1]), t[0].cast<const Arm<N, double>&>(),
                           t[2].cast<const Ref&>().reference, options_from<N>(t[3].cast<py::dict>()), x0, v0});
          batch.back().options.cancel = &cancel;
          if (validate(batch.back().options)) bytes += recorded_bytes(batch.back().options);
        }
        check_memory(bytes, "simulate_batch: recording " + std::to_string(batch.size()) + " runs");
        std::vector<Result<Res>> results = run_cancellable(cancel, [&] { return simulate_batch<N, AnyController<N>>(batch, threads); });
        std::vector<Res> out;
        out.reserve(results.size());
        for (std::size_t i = 0; i < results.size(); ++i) {
          if (!results[i].ok()) {
            const std::string message = "job " + std::to_string(i) + ": " + results[i].error().message();
            if (message.find(": out of memory") != std::string::npos) {  // see simulate_batch
              PyErr_SetString(PyExc_MemoryError, message.c_str());
              throw py::error_already_set();
            }
            throw py::value_error(message);
          }
          out.push_back(std::move(results[i].value()));
        }
        return out;
      },
      py::arg("jobs"), py::arg("threads") = 0,
      "Runs (plant, controller, reference, options, q0, qd0) jobs on a C++ thread pool (0: all cores).");

  m.def(
      ("disturbance_scale" + suffix).c_str(),
      [](const Arm<N, double>& plant, const V& q_home, const V& q_target, const std::string& injection) {
        DisturbanceInjection d = DisturbanceInjection::None;
        if (injection == "torque") d = DisturbanceInjection::Torque;
        else if (injection == "reference") d = DisturbanceInjection::Reference;
        else if (injection != "none")
          throw py::value_error("injection must be none, torque or reference, got '" + injection + "'");
        return V(disturbance_scale(plant, q_home, q_target, d));
      },
      py::arg("plant"), py::arg("q_home"), py::arg("q_target"), py::arg("injection"),
      "U_i of the paper's 40 % disturbance: |G_i(q_target)| (torque) or |q_target - q_home| (reference).");
}

}  // namespace

void bind_simulator(py::module_& root) {
  py::module_ m = root.def_submodule("simulator", "Closed-loop simulation (C++)");
  bind_dof<2>(m);
  bind_dof<6>(m);
}

}  // namespace fuzzyarm_py
