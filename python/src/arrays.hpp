// numpy argument checks shared by the bindings of fuzzyarm/sim (signals, metrics): each throws
// ValueError naming the argument and its shape.
#pragma once

#include <pybind11/numpy.h>

#include <string>
#include <vector>

namespace fuzzyarm_py {
namespace py = pybind11;

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

inline std::string shape_of(const Array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// A 1-D array of length n, or throws ValueError naming it.
inline void require_1d(const Array& a, const char* name, py::ssize_t n = -1) {
  if (a.ndim() != 1 || (n >= 0 && a.shape(0) != n))
    throw py::value_error(std::string(name) + " has shape " + shape_of(a) + "; expected (" +
                          (n >= 0 ? std::to_string(n) : std::string("n")) + ",)");
}

// Per-joint parameter vector: a scalar broadcast to dof, or a (dof,) array.
inline std::vector<double> per_joint(const Array& a, const char* name, py::ssize_t dof) {
  if (a.ndim() == 0) return std::vector<double>(static_cast<std::size_t>(dof), *a.data());
  require_1d(a, name, dof);
  return std::vector<double>(a.data(), a.data() + dof);
}

inline py::ssize_t dof_of(const Array& a, const char* name) {
  if (a.ndim() != 1)
    throw py::value_error(std::string(name) + " has shape " + shape_of(a) + "; expected (dof,)");
  if (a.shape(0) < 1) throw py::value_error(std::string(name) + " is empty; need at least one joint");
  return a.shape(0);
}

}  // namespace fuzzyarm_py
