// fuzzyarm._core: the compiled module. One file per concern keeps rebuilds short
// and lets the two cores compile in parallel.
#include "bindings.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  m.doc() = "fuzzyarm C++ core";
  m.attr("__version__") = FUZZYARM_VERSION;
  py::tuple dofs(fuzzyarm_py::BoundDofs::size());
  std::size_t i = 0;
  fuzzyarm_py::for_each_bound_dof([&](auto n) { dofs[i++] = n(); });
  m.attr("BOUND_DOFS") = dofs;
  fuzzyarm_py::bind_model(m);
  fuzzyarm_py::bind_fuzzy(m);
  fuzzyarm_py::bind_basis(m);
  fuzzyarm_py::bind_control(m);
  py::module_ sim =
      m.def_submodule("sim", "Simulation building blocks: random source, noise, references, metrics");
  fuzzyarm_py::bind_signals(sim);
  fuzzyarm_py::bind_metrics(sim);
  fuzzyarm_py::bind_simulator(m);
}
