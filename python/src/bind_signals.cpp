// fuzzyarm._core.sim, signals in time: the random source (sim/random.hpp), band-limited noise
// (sim/noise.hpp) and the references sampled on a time grid (sim/reference.hpp). The closed loop
// (sim/simulator.hpp) is bound in bind_simulator.cpp, the metrics in bind_metrics.cpp.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <fuzzyarm/sim/noise.hpp>
#include <fuzzyarm/sim/random.hpp>
#include <fuzzyarm/sim/reference.hpp>
#include <optional>
#include <string>
#include <vector>

#include "arrays.hpp"
#include "bindings.hpp"

namespace fuzzyarm_py {
namespace {

void bind_sim_random(py::module_& sim) {
  sim.def(
      "pcg64_state",
      [](std::uint64_t seed, std::uint64_t stream, std::uint64_t substream) {
        fuzzyarm::sim::Pcg64 g(seed, stream, substream);
        const auto s = g.state(), inc = g.increment();
        py::int_ shift(64);
        py::object state = (py::int_(s.hi).attr("__lshift__")(shift)).attr("__or__")(py::int_(s.lo));
        py::object incr = (py::int_(inc.hi).attr("__lshift__")(shift)).attr("__or__")(py::int_(inc.lo));
        return py::make_tuple(state, incr);
      },
      py::arg("seed"), py::arg("stream") = 0, py::arg("substream") = 0,
      "(state, inc) of PCG64 seeded with (seed, stream, substream), as 128-bit Python ints:\n"
      "the values to load into numpy.random.PCG64 to reproduce pcg64_raw().");
  sim.def(
      "pcg64_raw",
      [](std::uint64_t seed, std::uint64_t stream, std::uint64_t substream, py::ssize_t n) {
        if (n < 0) throw py::value_error("n is " + std::to_string(n) + "; it must be >= 0");
        py::array_t<std::uint64_t> out(n);
        auto* p = out.mutable_data();
        fuzzyarm::sim::Pcg64 g(seed, stream, substream);
        for (py::ssize_t k = 0; k < n; ++k) p[k] = g.next_u64();
        return out;
      },
      py::arg("seed"), py::arg("stream"), py::arg("substream"), py::arg("n"),
      "The first n raw 64-bit outputs of PCG64(seed, stream, substream), shape (n,), uint64.");
  sim.def(
      "standard_normal",
      [](std::uint64_t seed, std::uint64_t stream, std::uint64_t substream, py::ssize_t n) {
        if (n < 0) throw py::value_error("n is " + std::to_string(n) + "; it must be >= 0");
        py::array_t<double> out(n);
        auto* p = out.mutable_data();
        fuzzyarm::sim::NormalSource g(seed, stream, substream);
        for (py::ssize_t k = 0; k < n; ++k) p[k] = g.next();
        return out;
      },
      py::arg("seed"), py::arg("stream"), py::arg("substream"), py::arg("n"),
      "n standard normal samples (Marsaglia polar method on PCG64), shape (n,).");
}

// sigma per channel from either sigma or power (exactly one given).
std::vector<double> noise_sigma(double sample_time, const std::optional<Array>& sigma,
                                const std::optional<Array>& power) {
  if (sigma.has_value() == power.has_value()) throw py::value_error("give exactly one of sigma and power");
  const Array& a = sigma ? *sigma : *power;
  const py::ssize_t dof = dof_of(a, sigma ? "sigma" : "power");
  std::vector<double> s(a.data(), a.data() + dof);
  if (power) {
    if (!(std::isfinite(sample_time) && sample_time > 0.0))
      unwrap(fuzzyarm::Status(fuzzyarm::Error::make(fuzzyarm::ErrorKind::invalid_value,
                                                    "noise sample time Tn is ", sample_time,
                                                    "; it must be finite and > 0")));
    for (py::ssize_t i = 0; i < dof; ++i) {
      if (!(std::isfinite(s[std::size_t(i)]) && s[std::size_t(i)] >= 0.0))
        unwrap(fuzzyarm::Status(fuzzyarm::Error::make(fuzzyarm::ErrorKind::invalid_value,
                                                      "noise power of channel ", i, " is ", s[std::size_t(i)],
                                                      "; it must be finite and >= 0")));
      s[std::size_t(i)] = std::sqrt(s[std::size_t(i)] / sample_time);
    }
  }
  return s;
}

std::vector<fuzzyarm::sim::NoiseChannel<double>> make_channels(double sample_time,
                                                               const std::vector<double>& sigma,
                                                               std::uint64_t seed, std::uint64_t stream) {
  std::vector<fuzzyarm::sim::NoiseChannel<double>> ch;
  for (std::size_t i = 0; i < sigma.size(); ++i)
    ch.push_back(unwrap(fuzzyarm::sim::NoiseChannel<double>::make(sample_time, sigma[i], seed, stream, i)));
  return ch;
}

void bind_sim_noise(py::module_& sim) {
  sim.def(
      "band_limited_noise",
      [](const Array& t, double sample_time, std::optional<Array> sigma, std::optional<Array> power,
         std::uint64_t seed, std::uint64_t stream) {
        require_1d(t, "t");
        const auto s = noise_sigma(sample_time, sigma, power);
        auto ch = make_channels(sample_time, s, seed, stream);
        const py::ssize_t n = t.shape(0), dof = py::ssize_t(s.size());
        Array out({n, dof});
        auto* p = out.mutable_data();
        const double* tp = t.data();
        for (py::ssize_t k = 0; k < n; ++k)
          for (py::ssize_t i = 0; i < dof; ++i) p[k * dof + i] = ch[std::size_t(i)].value(tp[k]);
        return out;
      },
      py::arg("t"), py::arg("sample_time"), py::arg("sigma") = py::none(), py::arg("power") = py::none(),
      py::arg("seed") = 0, py::arg("stream") = 0,
      "Band-limited white noise (Simulink semantics) at times t (n,): returns (n, dof).\n"
      "Give sigma (dof,) -- the standard deviation per channel, e.g. 0.40 * U -- or Simulink's\n"
      "noise power (dof,), sigma = sqrt(power / sample_time). Values are held over\n"
      "[k Tn, (k+1) Tn), k = floor(t / Tn + 1e-9); channel i uses stream (seed, stream, i).");
  sim.def(
      "noise_samples",
      [](py::ssize_t count, double sample_time, std::optional<Array> sigma, std::optional<Array> power,
         std::uint64_t seed, std::uint64_t stream) {
        if (count < 0) throw py::value_error("count is " + std::to_string(count) + "; it must be >= 0");
        const auto s = noise_sigma(sample_time, sigma, power);
        auto ch = make_channels(sample_time, s, seed, stream);
        const py::ssize_t dof = py::ssize_t(s.size());
        Array out({count, dof});
        auto* p = out.mutable_data();
        for (py::ssize_t k = 0; k < count; ++k)
          for (py::ssize_t i = 0; i < dof; ++i) p[k * dof + i] = ch[std::size_t(i)].sample(k);
        return out;
      },
      py::arg("count"), py::arg("sample_time"), py::arg("sigma") = py::none(), py::arg("power") = py::none(),
      py::arg("seed") = 0, py::arg("stream") = 0,
      "The held values of intervals k = 0..count-1 (one per Tn), shape (count, dof).");
}

// Evaluates a scalar reference formula for every (t[k], joint) into three (n, dof) arrays.
template <class F>
py::tuple eval_reference(const Array& t, py::ssize_t dof, F&& f) {
  require_1d(t, "t");
  const py::ssize_t n = t.shape(0);
  Array q({n, dof}), qd({n, dof}), qdd({n, dof});
  double *pq = q.mutable_data(), *pqd = qd.mutable_data(), *pqdd = qdd.mutable_data();
  for (py::ssize_t k = 0; k < n; ++k)
    for (py::ssize_t i = 0; i < dof; ++i) {
      const auto r = f(std::size_t(i), t.data()[k]);
      pq[k * dof + i] = r.q;
      pqd[k * dof + i] = r.qd;
      pqdd[k * dof + i] = r.qdd;
    }
  return py::make_tuple(q, qd, qdd);
}

void bind_sim_reference(py::module_& sim) {
  sim.def(
      "step_reference",
      [](const Array& t, const Array& q0, const Array& qf, double t0) {
        const py::ssize_t dof = dof_of(qf, "q_f");
        const auto a = per_joint(q0, "q0", dof), b = per_joint(qf, "q_f", dof);
        for (py::ssize_t i = 0; i < dof; ++i)
          unwrap(fuzzyarm::sim::validate_step(int(i), a[std::size_t(i)], b[std::size_t(i)], t0));
        return eval_reference(
            t, dof, [&](std::size_t i, double tk) { return fuzzyarm::sim::step_scalar(a[i], b[i], t0, tk); });
      },
      py::arg("t"), py::arg("q0"), py::arg("q_f"), py::arg("t0") = 0.0,
      "Step from q0 to q_f (dof,) at t0: returns (q_d, qd_d, qdd_d), each (n, dof).");
  sim.def(
      "quintic_reference",
      [](const Array& t, const Array& q0, const Array& qf, double duration, double t0) {
        const py::ssize_t dof = dof_of(qf, "q_f");
        const auto a = per_joint(q0, "q0", dof), b = per_joint(qf, "q_f", dof);
        for (py::ssize_t i = 0; i < dof; ++i)
          unwrap(fuzzyarm::sim::validate_quintic(int(i), a[std::size_t(i)], b[std::size_t(i)], t0, duration));
        return eval_reference(t, dof, [&](std::size_t i, double tk) {
          return fuzzyarm::sim::quintic_scalar(a[i], b[i], t0, duration, tk);
        });
      },
      py::arg("t"), py::arg("q0"), py::arg("q_f"), py::arg("duration"), py::arg("t0") = 0.0,
      "Quintic point-to-point q0 -> q_f over [t0, t0 + duration], zero velocity and acceleration\n"
      "at both ends, held outside: returns (q_d, qd_d, qdd_d), each (n, dof).");
  sim.def(
      "sinusoid_reference",
      [](const Array& t, const Array& offset, const Array& amplitude, const Array& frequency,
         const Array& phase) {
        const py::ssize_t dof = dof_of(amplitude, "amplitude");
        const auto c = per_joint(offset, "offset", dof), a = per_joint(amplitude, "amplitude", dof),
                   f = per_joint(frequency, "frequency", dof), ph = per_joint(phase, "phase", dof);
        for (py::ssize_t i = 0; i < dof; ++i) {
          const auto j = std::size_t(i);
          unwrap(fuzzyarm::sim::validate_sinusoid(int(i), c[j], a[j], f[j], ph[j]));
        }
        return eval_reference(t, dof, [&](std::size_t i, double tk) {
          return fuzzyarm::sim::sinusoid_scalar(c[i], a[i], f[i], ph[i], tk);
        });
      },
      py::arg("t"), py::arg("offset"), py::arg("amplitude"), py::arg("frequency"), py::arg("phase") = 0.0,
      "offset + amplitude sin(2 pi frequency t + phase) (amplitude (dof,), others scalar or (dof,)),\n"
      "with exact derivatives: returns (q_d, qd_d, qdd_d), each (n, dof).");
}

}  // namespace

void bind_signals(py::module_& sim) {
  bind_sim_random(sim);
  bind_sim_noise(sim);
  bind_sim_reference(sim);
}

}  // namespace fuzzyarm_py
