// fuzzyarm._core.sim, step-response and effort metrics (sim/metrics.hpp).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <fuzzyarm/sim/metrics.hpp>
#include <optional>
#include <string>
#include <vector>

#include "arrays.hpp"
#include "bindings.hpp"

namespace fuzzyarm_py {
namespace {

py::dict to_dict(const fuzzyarm::sim::JointMetrics<double>& m) {
  py::dict d;
  d["step_amplitude"] = m.step_amplitude;
  d["rise_time"] = m.rise_time;
  d["overshoot_pct"] = m.overshoot_pct;
  d["settling_time"] = m.settling_time;
  d["steady_state_error"] = m.steady_state_error;
  d["final_rms_error"] = m.final_rms_error;
  d["iae"] = m.iae;
  d["ise"] = m.ise;
  d["itae"] = m.itae;
  d["rms_error"] = m.rms_error;
  d["post_settle_rms_error"] = m.post_settle_rms_error;
  d["peak_torque"] = m.peak_torque;
  d["rms_torque"] = m.rms_torque;
  d["torque_total_variation"] = m.torque_total_variation;
  return d;
}

void bind_sim_metrics(py::module_& sim) {
  sim.def(
      "step_metrics",
      [](const Array& t, const Array& q, const Array& q_ref, std::optional<Array> tau, double settle_band,
         double final_window, double rise_low, double rise_high) {
        require_1d(t, "t");
        const py::ssize_t n = t.shape(0);
        if (q.ndim() != 2 || q.shape(0) != n)
          throw py::value_error("q has shape " + shape_of(q) + "; expected (" + std::to_string(n) + ", dof)");
        const py::ssize_t dof = q.shape(1);
        const bool row = q_ref.ndim() == 1;
        if (!((row && q_ref.shape(0) == dof) ||
              (q_ref.ndim() == 2 && q_ref.shape(0) == n && q_ref.shape(1) == dof)))
          throw py::value_error("q_ref has shape " + shape_of(q_ref) + "; expected (" + std::to_string(n) +
                                ", " + std::to_string(dof) + ") or (" + std::to_string(dof) + ",)");
        if (tau && (tau->ndim() != 2 || tau->shape(0) != n || tau->shape(1) != dof))
          throw py::value_error("tau has shape " + shape_of(*tau) + "; expected (" + std::to_string(n) +
                                ", " + std::to_string(dof) + ")");
        fuzzyarm::sim::TrajectoryView<double> v;
        v.t = t.data();
        v.n = std::size_t(n);
        v.dof = int(dof);
        v.q = {q.data(), dof, 1};
        v.q_ref = {q_ref.data(), row ? 0 : dof, 1};
        if (tau) v.tau = {tau->data(), dof, 1};
        fuzzyarm::sim::StepMetricsOptions o;
        o.settle_band = settle_band;
        o.final_window = final_window;
        o.rise_low = rise_low;
        o.rise_high = rise_high;
        std::vector<fuzzyarm::sim::JointMetrics<double>> joints(std::size_t(dof > 0 ? dof : 0));
        fuzzyarm::sim::JointMetrics<double> overall;
        fuzzyarm::Status status;
        {
          py::gil_scoped_release release;
          status = fuzzyarm::sim::compute_step_metrics(v, o, joints.data(), &overall);
        }
        unwrap(status);
        py::list per_joint;
        for (const auto& m : joints) per_joint.append(to_dict(m));
        py::dict out;
        out["joints"] = per_joint;
        out["overall"] = to_dict(overall);
        return out;
      },
      py::arg("t"), py::arg("q"), py::arg("q_ref"), py::arg("tau") = py::none(),
      py::arg("settle_band") = 0.02, py::arg("final_window") = 0.10, py::arg("rise_low") = 0.10,
      py::arg("rise_high") = 0.90,
      "Step-response metrics (see fuzzyarm/sim/metrics.hpp): t (n,), q (n, dof), q_ref (n, dof)\n"
      "or (dof,), tau (n, dof) or None. Returns {'joints': [dict per joint], 'overall': dict}.");
}

}  // namespace

void bind_metrics(py::module_& sim) {
  bind_sim_metrics(sim);
}

}  // namespace fuzzyarm_py
