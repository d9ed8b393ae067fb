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
  // First: every error raised from here on carries one of these as its `kind`.
  py::enum_<fuzzyarm::ErrorKind> kinds(m, "ErrorKind",
                                       "What went wrong, as an Error of the C++ core says it: the `kind` "
                                       "attribute of the ValueError (MemoryError for out_of_memory) raised "
                                       "for it. Argument checks of the bindings and of the Python layer "
                                       "(types, shapes, names) carry none.");
  for (int k = 0; k < fuzzyarm::kErrorKindCount; ++k) {
    const auto kind = static_cast<fuzzyarm::ErrorKind>(k);
    kinds.value(fuzzyarm::error_kind_name(kind), kind);
  }
  py::register_local_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const fuzzyarm_py::CoreError& e) {
      PyObject* type = e.kind == fuzzyarm::ErrorKind::out_of_memory ? PyExc_MemoryError : PyExc_ValueError;
      const py::object exc = py::reinterpret_borrow<py::object>(type)(e.what());
      exc.attr("kind") = py::cast(e.kind);
      PyErr_SetObject(type, exc.ptr());
    }
  });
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
