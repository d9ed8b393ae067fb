// fuzzyarm._core.fuzzy.BasisExpansion: the fuzzy basis-function expansion of fuzzy/basis.hpp
// (eqs. 27-28) for design and fitting: batch activations, evaluation in double/float/Q16.16 and
// the normal equations of a least-squares fit, each looped in C++ with the GIL released.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cctype>
#include <fuzzyarm/fuzzy/basis.hpp>
#include <fuzzyarm/fuzzy/basis_header.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "arrays.hpp"
#include "bindings.hpp"
#include "py_basis.hpp"

namespace fuzzyarm_py {
namespace {

using fuzzyarm::fuzzy::BasisAxis;
using fuzzyarm::fuzzy::BasisExpansion;
using fuzzyarm::fuzzy::Fixed;
using fuzzyarm::fuzzy::kMaxBasisFiring;

std::vector<BasisAxis> axes_arg(const py::object& axes) {
  std::vector<BasisAxis> out;
  if (!py::isinstance<py::sequence>(axes) || py::isinstance<py::str>(axes))
    throw py::type_error("axes must be a sequence of (low, high, terms), got " +
                         py::repr(axes).cast<std::string>());
  const py::sequence seq = axes.cast<py::sequence>();
  for (std::size_t k = 0; k < seq.size(); ++k) {
    const py::object a = seq[k];
    const std::string name = "axes[" + std::to_string(k) + "]";
    if (!py::isinstance<py::sequence>(a) || py::isinstance<py::str>(a) || py::len(a) != 3)
      throw py::type_error(name + " must be (low, high, terms), got " + py::repr(a).cast<std::string>());
    const py::sequence t = a.cast<py::sequence>();
    out.push_back(BasisAxis{number_arg(t[0], name + " low"), number_arg(t[1], name + " high"),
                            static_cast<int>(integer_arg(t[2], name + " terms", -1))});
  }
  return out;
}

// theta as (num_outputs, num_rules), finite, or ValueError naming the shape or the entry.
void assign_theta(PyBasis& b, const py::object& value) {
  const Array t = Array::ensure(value);
  if (!t || t.ndim() != 2 || t.shape(0) != b.basis.num_outputs() || t.shape(1) != b.basis.num_rules())
    throw py::value_error("theta must have shape (" + std::to_string(b.basis.num_outputs()) + ", " +
                          std::to_string(b.basis.num_rules()) + ")" +
                          (t ? ", got " + shape_of(t) : std::string()));
  unwrap(b.basis.set_theta(t.data(), static_cast<long>(t.size())));
}

// X as (n, num_inputs), every value finite, or ValueError naming the first bad entry.
void check_inputs(const Array& X, int num_inputs) {
  if (X.ndim() != 2 || X.shape(1) != num_inputs)
    throw py::value_error("X has shape " + shape_of(X) + "; expected (n, " + std::to_string(num_inputs) +
                          ")");
  const double* x = X.data();
  for (py::ssize_t i = 0; i < X.size(); ++i)
    if (!std::isfinite(x[i]))
      throw py::value_error("X[" + std::to_string(i / num_inputs) + ", " + std::to_string(i % num_inputs) +
                            "] is " + py::repr(py::float_(x[i])).cast<std::string>() +
                            "; inputs must be finite");
}

// The expansion in another scalar type (validated there: a Q16.16 range check may fail).
template <class S>
BasisExpansion<S> as_scalar(const PyBasis& b) {
  BasisExpansion<S> e =
      unwrap(BasisExpansion<S>::make(b.axes.data(), b.basis.num_inputs(), b.basis.num_outputs()));
  unwrap(e.set_theta(b.basis.theta().data(), static_cast<long>(b.basis.theta().size())));
  return e;
}

template <class S>
py::array_t<double> evaluate_as(const BasisExpansion<S>& e, const Array& X) {
  using A = fuzzyarm::fuzzy::Arith<S>;
  const int n_in = e.num_inputs(), n_out = e.num_outputs();
  const py::ssize_t n = X.shape(0);
  py::array_t<double> Y({n, static_cast<py::ssize_t>(n_out)});
  double* y = Y.mutable_data();
  const double* x = X.data();
  {
    py::gil_scoped_release release;
    S xs[fuzzyarm::fuzzy::kMaxBasisInputs];
    S ys[fuzzyarm::fuzzy::kMaxBasisOutputs];
    for (py::ssize_t i = 0; i < n; ++i) {
      for (int k = 0; k < n_in; ++k) xs[k] = A::from_double(x[i * n_in + k]);
      e.evaluate(xs, ys);
      for (int j = 0; j < n_out; ++j) y[i * n_out + j] = A::to_double(ys[j]);
    }
  }
  return Y;
}

}  // namespace

void bind_basis(py::module_& root) {
  py::module_ f = root.def_submodule("fuzzy");
  py::class_<PyBasis>(f, "BasisExpansion", R"doc(Fuzzy basis functions (Wang and Mendel 1992), eqs. 27-28:
y_i(x) = theta_i^T zeta(x), one rule per cell of a grid of triangular sets on each input.

Each input k has a uniform triangular partition of [low_k, high_k] with terms_k >= 2 peaks, so
at most two sets per input are nonzero, with degrees 1 - f and f, and at most 2^d of the
prod(terms_k) rules fire; the normalization of eq. 28 is exactly 1. Inputs outside their range
are clamped to it (the end sets are shoulders). Rule index: input 0 varies slowest (numpy's
C order over the grid). theta has shape (num_outputs, num_rules) and starts at zero.)doc")
      .def(py::init([](const py::object& axes, const py::object& num_outputs, const py::object& theta) {
             auto b = std::make_unique<PyBasis>();
             b->axes = axes_arg(axes);
             const int n_out = static_cast<int>(integer_arg(num_outputs, "num_outputs", 1));
             b->basis = unwrap(
                 BasisExpansion<double>::make(b->axes.data(), static_cast<int>(b->axes.size()), n_out));
             if (!theta.is_none()) assign_theta(*b, theta);
             return b;
           }),
           py::arg("axes"), py::arg("num_outputs"), py::arg("theta") = py::none(),
           "axes: one (low, high, terms) per input; num_outputs >= 1; theta: (num_outputs, num_rules) or "
           "None (zeros). ValueError/TypeError naming a bad value.")
      .def_property_readonly("num_inputs", [](const PyBasis& b) { return b.basis.num_inputs(); })
      .def_property_readonly("num_outputs", [](const PyBasis& b) { return b.basis.num_outputs(); })
      .def_property_readonly("num_rules", [](const PyBasis& b) { return b.basis.num_rules(); })
      .def_property_readonly(
          "axes",
          [](const PyBasis& b) {
            std::vector<std::tuple<double, double, int>> out;
            for (const BasisAxis& a : b.axes) out.emplace_back(a.low, a.high, a.terms);
            return out;
          },
          "One (low, high, terms) per input.")
      .def_property(
          "theta",
          [](const PyBasis& b) {
            py::array_t<double> t({static_cast<py::ssize_t>(b.basis.num_outputs()),
                                   static_cast<py::ssize_t>(b.basis.num_rules())});
            std::copy(b.basis.theta().begin(), b.basis.theta().end(), t.mutable_data());
            return t;
          },
          &assign_theta,
          "The consequents, (num_outputs, num_rules); a copy. Assigning checks the shape and finiteness.")
      .def(
          "activations_batch",
          [](const PyBasis& b, const Array& X) {
            check_inputs(X, b.basis.num_inputs());
            const py::ssize_t n = X.shape(0), width = py::ssize_t{1} << b.basis.num_inputs();
            check_memory(static_cast<double>(n) * static_cast<double>(width) * 12.0, "activations_batch");
            py::array_t<std::int32_t> rules({n, width});
            py::array_t<double> zeta({n, width});
            std::int32_t* r = rules.mutable_data();
            double* z = zeta.mutable_data();
            const double* x = X.data();
            {
              py::gil_scoped_release release;
              std::int32_t rr[kMaxBasisFiring];
              double zz[kMaxBasisFiring];
              for (py::ssize_t i = 0; i < n; ++i) {
                const int count = b.basis.activations(x + i * b.basis.num_inputs(), rr, zz);
                for (py::ssize_t c = 0; c < width; ++c) {
                  r[i * width + c] = c < count ? rr[c] : -1;
                  z[i * width + c] = c < count ? zz[c] : 0.0;
                }
              }
            }
            return py::make_tuple(rules, zeta);
          },
          py::arg("X"),
          "The rules that fire at each row of X (n, num_inputs) and their activations zeta (eq. 28): "
          "(rules, zeta), both (n, 2**num_inputs); unused slots have rule -1 and zeta 0.")
      .def(
          "evaluate_batch",
          [](const PyBasis& b, const Array& X, const std::string& scalar) {
            check_inputs(X, b.basis.num_inputs());
            // A copy in every type, double too: the loop runs without the GIL, and another thread may
            // assign theta meanwhile.
            if (scalar == "double") return evaluate_as(as_scalar<double>(b), X);
            if (scalar == "float") return evaluate_as(as_scalar<float>(b), X);
            if (scalar == "fixed") return evaluate_as(as_scalar<Fixed>(b), X);
            throw py::value_error("scalar must be 'double', 'float' or 'fixed', got '" + scalar + "'");
          },
          py::arg("X"), py::arg("scalar") = "double",
          "theta zeta(x) (eq. 27) for each row of X (n, num_inputs): (n, num_outputs), in the scalar type a "
          "controller would run (double, float or Q16.16 'fixed').")
      .def(
          "normal_equations",
          [](const PyBasis& b, const Array& X, const Array& Y) {
            check_inputs(X, b.basis.num_inputs());
            const int n_out = b.basis.num_outputs();
            if (Y.ndim() != 2 || Y.shape(0) != X.shape(0) || Y.shape(1) != n_out)
              throw py::value_error("Y has shape " + shape_of(Y) + "; expected (" +
                                    std::to_string(X.shape(0)) + ", " + std::to_string(n_out) + ")");
            const double* y = Y.data();
            for (py::ssize_t i = 0; i < Y.size(); ++i)
              if (!std::isfinite(y[i]))
                throw py::value_error("Y[" + std::to_string(i / n_out) + ", " + std::to_string(i % n_out) +
                                      "] is not finite");
            const py::ssize_t R = b.basis.num_rules(), n = X.shape(0);
            check_memory(static_cast<double>(R) * static_cast<double>(R + n_out) * 8.0, "normal_equations");
            py::array_t<double> ZtZ({R, R});
            py::array_t<double> ZtY({R, static_cast<py::ssize_t>(n_out)});
            double* a = ZtZ.mutable_data();
            double* c = ZtY.mutable_data();
            std::fill(a, a + R * R, 0.0);
            std::fill(c, c + R * n_out, 0.0);
            const double* x = X.data();
            {
              py::gil_scoped_release release;
              std::int32_t rr[kMaxBasisFiring];
              double zz[kMaxBasisFiring];
              for (py::ssize_t i = 0; i < n; ++i) {
                const int count = b.basis.activations(x + i * b.basis.num_inputs(), rr, zz);
                for (int p = 0; p < count; ++p) {
                  double* row = a + static_cast<py::ssize_t>(rr[p]) * R;
                  for (int q = 0; q < count; ++q) row[rr[q]] += zz[p] * zz[q];
                  for (int j = 0; j < n_out; ++j) c[rr[p] * n_out + j] += zz[p] * y[i * n_out + j];
                }
              }
            }
            return py::make_tuple(ZtZ, ZtY);
          },
          py::arg("X"), py::arg("Y"),
          "Z^T Z (num_rules, num_rules) and Z^T Y (num_rules, num_outputs) of the regressor matrix Z "
          "(n, num_rules) whose row i is zeta(X[i]): the normal equations of theta^T = argmin |Z theta^T - "
          "Y|^2, "
          "accumulated over the firing rules only, without forming Z.")
      .def(
          "header_source",
          [](const PyBasis& b, const std::string& name, const std::string& scalar) {
            bool ok = !name.empty() && !std::isdigit(static_cast<unsigned char>(name[0]));
            for (const char c : name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
            if (!ok) throw py::value_error("name must be a C++ identifier, got '" + name + "'");
            if (scalar == "double") return fuzzyarm::fuzzy::basis_header_source(b.basis, name);
            if (scalar == "float") return fuzzyarm::fuzzy::basis_header_source(as_scalar<float>(b), name);
            if (scalar == "fixed") return fuzzyarm::fuzzy::basis_header_source(as_scalar<Fixed>(b), name);
            throw py::value_error("scalar must be 'double', 'float' or 'fixed', got '" + scalar + "'");
          },
          py::arg("name"), py::arg("scalar") = "fixed",
          "A self-contained C++ header of the expansion's tables and a constexpr BasisView named `view` in "
          "namespace fuzzyarm_generated::<name>, for heap-free firmware (fuzzy/basis_header.hpp); the "
          "firmware calls fuzzyarm::fuzzy::basis_evaluate(view, x, y).")
      .def(
          "out_of_range",
          [](const PyBasis& b, const Array& X) {
            check_inputs(X, b.basis.num_inputs());
            py::array_t<bool> out(X.shape(0));
            for (py::ssize_t i = 0; i < X.shape(0); ++i)
              out.mutable_data()[i] = b.basis.clamps(X.data() + i * b.basis.num_inputs());
            return out;
          },
          py::arg("X"), "Per row of X: whether an input lies outside its range (and is clamped to it).");
}

}  // namespace fuzzyarm_py
