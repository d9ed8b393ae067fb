// fuzzyarm._core: the arm model (Arm2, Arm6, DH and link structs). Numpy in and out; bad input
// raises ValueError naming the argument.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <fuzzyarm/model/model_header.hpp>
#include <fuzzyarm/model/models.hpp>
#include <initializer_list>
#include <string>
#include <vector>

#include "arrays.hpp"
#include "bindings.hpp"

namespace fuzzyarm_py {
namespace {
using namespace fuzzyarm;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

std::string shape_of(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i)
    s += std::to_string(a.shape(i)) + (a.ndim() == 1 || i + 1 < a.ndim() ? "," : "");
  return s + ")";
}

py::array_t<double> as_array(const py::handle& obj, const std::string& name) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a) throw py::value_error(name + " must be an array of numbers");
  return a;
}

// A vector of n finite numbers (n = R for a fixed size; an arm's joint count for kAnyJoints).
template <int R>
JointVector<double, R> vec(const py::handle& obj, const std::string& name, int n = R) {
  const auto a = as_array(obj, name);
  if (a.ndim() != 1 || a.shape(0) != n)
    throw py::value_error(name + " must have shape (" + std::to_string(n) + ",), got " + shape_of(a));
  JointVector<double, R> v(n);
  for (int i = 0; i < n; ++i) {
    v[i] = a.at(i);
    if (!std::isfinite(v[i]))
      throw py::value_error(name + "[" + std::to_string(i) + "] is " + std::to_string(v[i]));
  }
  return v;
}

Mat3 mat3(const py::handle& obj, const std::string& name) {
  const auto a = as_array(obj, name);
  if (a.ndim() != 2 || a.shape(0) != 3 || a.shape(1) != 3)
    throw py::value_error(name + " must have shape (3, 3), got " + shape_of(a));
  Mat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = a.at(r, c);
  return m;
}

double finite_scalar(double v, const char* name) {
  if (!std::isfinite(v)) throw py::value_error(std::string(name) + " is " + std::to_string(v));
  return v;
}

// ValueError where M(q) is singular or ill-conditioned: forward dynamics there is undefined
// (it used to come back as a huge finite number with no flag).
template <int N>
void check_invertible(const Arm<N, double>& a, const JointVector<double, N>& q, const char* what) {
  double ratio = 0;
  if (a.mass_matrix_invertible(q, &ratio)) return;
  std::string at;
  for (int i = 0; i < q.size(); ++i) at += (i ? ", " : "") + std::to_string(q[i]);
  throw py::value_error(
      std::string(what) + ": the mass matrix M(q) is singular or ill-conditioned at q = [" + at +
      "] (smallest LDLT pivot / largest diagonal entry = " + py::str(py::float_(ratio)).cast<std::string>() +
      ", below 1e-10); the acceleration is undefined there");
}

// The joint count a description gives (its row count): N, or for kAnyJoints 1 to kMaxJoints.
template <int N>
int joint_count_of(std::size_t rows, const char* what) {
  if (N != kAnyJoints && rows != static_cast<std::size_t>(N))
    throw py::value_error(std::string(what) + " has " + std::to_string(rows) + " rows; this arm needs " +
                          std::to_string(N));
  if (rows < 1 || rows > static_cast<std::size_t>(kMaxJoints))
    throw py::value_error(std::string(what) + " has " + std::to_string(rows) + " rows; an arm has 1 to " +
                          std::to_string(kMaxJoints) + " joints");
  return static_cast<int>(rows);
}
template <int N>
JointArray<DHParameters<double>, N> dh_rows(const std::vector<DHParameters<double>>& rows) {
  const int n = joint_count_of<N>(rows.size(), "dh_rows");
  JointArray<DHParameters<double>, N> out{};
  for (int i = 0; i < n; ++i) out[i] = rows[i];
  return out;
}
template <int N>
JointArray<LinkInertia<double>, N> link_rows(const std::vector<LinkInertia<double>>& rows, int n) {
  if (rows.size() != static_cast<std::size_t>(n))
    throw py::value_error("links has " + std::to_string(rows.size()) + " entries; this arm needs " +
                          std::to_string(n));
  JointArray<LinkInertia<double>, N> out{};
  for (int i = 0; i < n; ++i) out[i] = rows[i];
  return out;
}
// A homogeneous transform (4, 4) with a last row (0, 0, 0, 1); the rotation is checked by the arm.
RigidTransform<double> transform_arg(const py::handle& obj, const std::string& name) {
  const auto a = as_array(obj, name);
  if (a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4)
    throw py::value_error(name + " must have shape (4, 4), got " + shape_of(a));
  RigidTransform<double> t;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      const double v = a.at(r, c);
      if (!std::isfinite(v))
        throw py::value_error(name + "[" + std::to_string(r) + ", " + std::to_string(c) + "] is " +
                              std::to_string(v));
      if (r == 3 && v != (c == 3 ? 1.0 : 0.0))
        throw py::value_error(name + " must have a last row (0, 0, 0, 1); [3, " + std::to_string(c) +
                              "] is " + py::repr(py::float_(v)).cast<std::string>());
      if (r < 3 && c < 3) t.rotation(r, c) = v;
      if (r < 3 && c == 3) t.translation[r] = v;
    }
  return t;
}

// One joint's friction: a JointFriction or a mapping with its fields (as models.serial_chain takes).
JointFriction<double> friction_entry(py::handle entry, const std::string& where) {
  if (py::isinstance<JointFriction<double>>(entry)) return entry.cast<JointFriction<double>>();
  if (!py::isinstance<py::dict>(entry))
    throw py::type_error(where +
                         " must be a JointFriction or a dict with viscous, coulomb, velocity_scale; got " +
                         py::repr(entry).cast<std::string>());
  JointFriction<double> f;
  for (auto item : entry.cast<py::dict>()) {
    const std::string key = py::str(item.first).cast<std::string>();
    double* field = key == "viscous"          ? &f.viscous
                    : key == "coulomb"        ? &f.coulomb
                    : key == "velocity_scale" ? &f.velocity_scale
                                              : nullptr;
    if (!field)
      throw py::value_error(where + " has unknown key '" + key +
                            "'; known: viscous, coulomb, velocity_scale");
    *field = number_arg(item.second, where + "['" + key + "']");
  }
  return f;
}

// None (no friction) or one entry per joint; a bare dict or number is a TypeError naming friction.
template <int N>
JointArray<JointFriction<double>, N> friction_rows(const py::object& obj, int n) {
  JointArray<JointFriction<double>, N> out{};
  if (obj.is_none()) return out;
  if (py::isinstance<py::dict>(obj) || py::isinstance<py::str>(obj) || !py::isinstance<py::sequence>(obj))
    throw py::type_error("friction must be a list of " + std::to_string(n) +
                         " JointFriction (or dicts), one per joint; got " +
                         py::repr(obj).cast<std::string>());
  const auto rows = obj.cast<py::sequence>();
  if (rows.size() != static_cast<std::size_t>(n))
    throw py::value_error("friction has " + std::to_string(rows.size()) + " entries; this arm needs " +
                          std::to_string(n));
  for (int i = 0; i < n; ++i) out[i] = friction_entry(rows[i], "friction[" + std::to_string(i) + "]");
  return out;
}

// --- stacks of states: q of shape (k, N) runs k calls in C++ without the GIL.

using Rows = py::array_t<double, py::array::c_style | py::array::forcecast>;

// True when any argument is a 2-D array (a stack of states); then every argument must be one
// (stack_arg names the one that is not). Otherwise the single-state path.
bool is_stack(std::initializer_list<py::handle> args) {
  for (const auto& obj : args) {
    const auto a = py::array::ensure(obj);
    if (a && a.ndim() == 2) return true;
  }
  return false;
}

// A (k, N) stack, every value finite; k < 0 takes the first stack's count, else it must match.
Rows stack_arg(const py::handle& obj, const std::string& name, int N, py::ssize_t k) {
  Rows a = as_array(obj, name);
  if (a.ndim() != 2 || a.shape(1) != N || (k >= 0 && a.shape(0) != k))
    throw py::value_error(name + " has shape " + shape_of(a) + "; expected (" +
                          (k >= 0 ? std::to_string(k) : std::string("k")) + ", " + std::to_string(N) + ")" +
                          (k >= 0 ? ", like q" : ""));
  const double* p = a.data();
  for (py::ssize_t i = 0; i < a.size(); ++i)
    if (!std::isfinite(p[i]))
      throw py::value_error(name + "[" + std::to_string(i / N) + ", " + std::to_string(i % N) + "] is " +
                            std::to_string(p[i]));
  return a;
}

// Runs f(rows, out) for each of the k rows of the stacks (GIL released) into an array of shape
// (k, tail...). f returns false to stop at a row it cannot compute; *bad is then that row.
template <std::size_t Args, class F>
py::array_t<double> over_stacks(int N, const std::array<py::handle, Args>& objs,
                                const std::array<const char*, Args>& names,
                                const std::vector<py::ssize_t>& tail, const char* what, F&& f,
                                py::ssize_t* bad = nullptr) {
  std::array<Rows, Args> in;
  in[0] = stack_arg(objs[0], names[0], N, -1);
  const py::ssize_t k = in[0].shape(0);
  for (std::size_t j = 1; j < Args; ++j) in[j] = stack_arg(objs[j], names[j], N, k);
  py::ssize_t width = 1;
  for (const auto t : tail) width *= t;
  check_memory(static_cast<double>(k) * static_cast<double>(width) * 8.0, what, "pass a shorter stack");
  std::vector<py::ssize_t> shape{k};
  shape.insert(shape.end(), tail.begin(), tail.end());
  py::array_t<double> out(shape);
  std::array<const double*, Args> base;
  for (std::size_t j = 0; j < Args; ++j) base[j] = in[j].data();
  double* po = out.mutable_data();
  py::ssize_t stopped = -1;
  {
    py::gil_scoped_release release;
    std::array<const double*, Args> row;
    for (py::ssize_t i = 0; i < k; ++i) {
      for (std::size_t j = 0; j < Args; ++j) row[j] = base[j] + i * N;
      if (!f(row, po + i * width)) {
        stopped = i;
        break;
      }
    }
  }
  if (bad) *bad = stopped;
  return out;
}

template <int N>
using CMap = Eigen::Map<const JointVector<double, N>>;

// Eigen stores column-major; a numpy row of the output is row-major.
template <class M>
void write_row_major(const Eigen::MatrixBase<M>& m, double* out) {
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) out[r * m.cols() + c] = m(r, c);
}

// A single call's Eigen result as the numpy array a stack's path also returns.
template <class M>
py::array_t<double> as_numpy(const M& m) {
  return py::cast(m).template cast<py::array_t<double>>();
}

template <int N>
void bind_arm(py::module_& m, const std::string& name) {
  using A = Arm<N, double>;
  using V = typename A::Vector;
  const std::string n = N == kAnyJoints ? "N" : std::to_string(N);
  const std::string what =
      N == kAnyJoints ? "N-joint arm (any N from 1 to " + std::to_string(kMaxJoints) + ")" : n + "-joint arm";
  py::class_<A> cls(
      m, name.c_str(),
      ("Immutable " + what +
       ": M(q) qdd + N(q, qd) = tau (eq. 1). Vectors are float arrays of "
       "shape (" +
       n + ",). Make one with serial_chain()" + (N == 2 ? " or two_link()" : "") + " or fuzzyarm.models.")
          .c_str());
  cls.def_static(
         "serial_chain",
         [](const std::vector<DHParameters<double>>& dh, const std::vector<LinkInertia<double>>& links,
            const py::object& gravity, const py::object& torque_limits, const py::object& friction) {
           const int nj = joint_count_of<N>(dh.size(), "dh_rows");
           return unwrap(A::serial_chain(dh_rows<N>(dh), link_rows<N>(links, nj), vec<3>(gravity, "gravity"),
                                         vec<N>(torque_limits, "torque_limits", nj),
                                         friction_rows<N>(friction, nj)));
         },
         py::arg("dh_rows"), py::arg("links"), py::arg("gravity"), py::arg("torque_limits"),
         py::arg("friction") = py::none(),
         "General standard-DH chain (eqs. 5-10): recursive Newton-Euler for N(q, qd) and tau, composite "
         "rigid "
         "bodies for M(q). gravity: gravitational acceleration in the base frame, shape (3,).")
      .def_static(
          "from_joints",
          [n](const py::object& placements, const py::object& axes, const std::vector<JointType>& types,
              const py::object& tool, const std::vector<LinkInertia<double>>& links,
              const py::object& gravity, const py::object& torque_limits, const py::object& friction) {
            const auto p = as_array(placements, "placements");
            if (p.ndim() != 3 || p.shape(1) != 4 || p.shape(2) != 4 || (N != kAnyJoints && p.shape(0) != N))
              throw py::value_error("placements must have shape (" + n + ", 4, 4), got " + shape_of(p));
            const int nj = joint_count_of<N>(static_cast<std::size_t>(p.shape(0)), "placements");
            const std::string count = std::to_string(nj);
            const auto ax = as_array(axes, "axes");
            if (ax.ndim() != 2 || ax.shape(0) != nj || ax.shape(1) != 3)
              throw py::value_error("axes must have shape (" + count + ", 3), got " + shape_of(ax));
            if (types.size() != static_cast<std::size_t>(nj))
              throw py::value_error("types has " + std::to_string(types.size()) +
                                    " entries; this arm needs " + count);
            typename A::Joints joints{};
            for (int i = 0; i < nj; ++i) {
              const std::string where = "placements[" + std::to_string(i) + "]";
              const RigidTransform<double> t = transform_arg(p[py::int_(i)], where);
              joints[i].rotation = t.rotation;
              joints[i].translation = t.translation;
              joints[i].axis = vec<3>(ax[py::int_(i)], "axes[" + std::to_string(i) + "]");
              joints[i].type = types[i];
            }
            return unwrap(A::from_joints(
                joints, transform_arg(tool, "tool"), link_rows<N>(links, nj), vec<3>(gravity, "gravity"),
                vec<N>(torque_limits, "torque_limits", nj), friction_rows<N>(friction, nj)));
          },
          py::arg("placements"), py::arg("axes"), py::arg("types"), py::arg("tool"), py::arg("links"),
          py::arg("gravity"), py::arg("torque_limits"), py::arg("friction") = py::none(),
          "Chain of URDF-style joints: placements (N, 4, 4), joint i's frame in link i-1's (the base's "
          "for i = 0) at q = 0 (a URDF <origin>); axes (N, 3), each joint's axis in its own frame (any "
          "non-zero length); types, JointType per joint; tool (4, 4), the tool frame in the last link's "
          "frame; links, each link's inertia in its joint's frame. No fixed joints: merge them first "
          "(fuzzyarm.models.from_urdf does).")
      .def(
          "mass_matrix",
          [](const A& a, const py::object& q) {
            const int nj = a.joint_count();
            if (is_stack({q}))
              return over_stacks<1>(nj, {q}, {"q"}, {nj, nj}, "mass_matrix",
                                    [&a, nj](const auto& r, double* o) {
                                      write_row_major(a.mass_matrix(CMap<N>(r[0], nj)), o);
                                      return true;
                                    });
            return as_numpy(a.mass_matrix(vec<N>(q, "q", nj)));
          },
          py::arg("q"),
          "M(q) of eq. 1, shape (N, N), symmetric positive definite. A stack q of shape (k, N) gives shape "
          "(k, N, N), looped in C++ without the GIL.")
      .def(
          "coriolis_centrifugal",
          [](const A& a, const py::object& q, const py::object& qd) {
            const int nj = a.joint_count();
            if (is_stack({q, qd}))
              return over_stacks<2>(
                  nj, {q, qd}, {"q", "qd"}, {nj}, "coriolis_centrifugal", [&a, nj](const auto& r, double* o) {
                    write_row_major(a.coriolis_centrifugal(CMap<N>(r[0], nj), CMap<N>(r[1], nj)), o);
                    return true;
                  });
            return as_numpy(a.coriolis_centrifugal(vec<N>(q, "q", nj), vec<N>(qd, "qd", nj)));
          },
          py::arg("q"), py::arg("qd"),
          "B(q)[qd qd] + C(q)[qd^2] of eq. 2, shape (N,); stacks of shape (k, N) give (k, N).")
      .def(
          "dynamics_terms_batch",
          [](const A& a, const Array& q, const Array& qd, const Array& qdd) {
            const int nj = a.joint_count();
            // One row per sample; the loop runs in C++ (estimators fit 1e5 samples).
            const py::ssize_t n = q.ndim() == 2 ? q.shape(0) : -1;
            const auto require = [n, nj](const Array& arr, const char* label) {
              if (arr.ndim() != 2 || arr.shape(1) != nj || arr.shape(0) != n)
                throw py::value_error(std::string(label) + " has shape " + shape_of(arr) + "; expected (" +
                                      (n >= 0 ? std::to_string(n) : std::string("n")) + ", " +
                                      std::to_string(nj) + "), like q");
            };
            require(q, "q");
            require(qd, "qd");
            require(qdd, "qdd");
            stack_arg(q, "q", nj, n);  // every value finite, the first bad one named
            stack_arg(qd, "qd", nj, n);
            stack_arg(qdd, "qdd", nj, n);
            check_memory(4.0 * static_cast<double>(n) * nj * 8.0, "dynamics_terms_batch",
                         "pass fewer samples");
            py::array_t<double> inertial({n, static_cast<py::ssize_t>(nj)}),
                cc({n, static_cast<py::ssize_t>(nj)}), grav({n, static_cast<py::ssize_t>(nj)}),
                fric({n, static_cast<py::ssize_t>(nj)});
            double *pi = inertial.mutable_data(), *pc = cc.mutable_data(), *pg = grav.mutable_data(),
                   *pf = fric.mutable_data();
            const double *pq = q.data(), *pqd = qd.data(), *pqdd = qdd.data();
            {
              py::gil_scoped_release release;
              for (py::ssize_t i = 0; i < n; ++i) {
                const Eigen::Map<const V> qi(pq + i * nj, nj), qdi(pqd + i * nj, nj), qddi(pqdd + i * nj, nj);
                Eigen::Map<V>(pi + i * nj, nj) = a.mass_matrix(qi) * qddi;
                Eigen::Map<V>(pc + i * nj, nj) = a.coriolis_centrifugal(qi, qdi);
                Eigen::Map<V>(pg + i * nj, nj) = a.gravity(qi);
                Eigen::Map<V>(pf + i * nj, nj) = a.friction(qdi);
              }
            }
            py::dict out;
            out["inertial"] = inertial;
            out["coriolis_centrifugal"] = cc;
            out["gravity"] = grav;
            out["friction"] = fric;
            return out;
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"),
          "The terms of eq. 1 for n samples, looped in C++ (GIL released): q, qd, qdd of shape (n, N) give a "
          "dict of (n, N) arrays: inertial = M(q) qdd, coriolis_centrifugal = B(q)[qd qd] + C(q)[qd^2] (eq. "
          "2), "
          "gravity = G(q), friction = F(qd); their sum is the inverse dynamics.")
      .def(
          "coriolis_matrix",
          [](const A& a, const py::object& q) { return a.coriolis_matrix(vec<N>(q, "q", a.joint_count())); },
          py::arg("q"),
          "B(q) of eq. 2, shape (N, N(N-1)/2); columns multiply qd_j qd_k for j < k in row-major order.")
      .def(
          "centrifugal_matrix",
          [](const A& a, const py::object& q) {
            return a.centrifugal_matrix(vec<N>(q, "q", a.joint_count()));
          },
          py::arg("q"), "C(q) of eq. 2, shape (N, N); column j multiplies qd_j^2.")
      .def(
          "gravity",
          [](const A& a, const py::object& q) {
            const int nj = a.joint_count();
            if (is_stack({q}))
              return over_stacks<1>(nj, {q}, {"q"}, {nj}, "gravity", [&a, nj](const auto& r, double* o) {
                write_row_major(a.gravity(CMap<N>(r[0], nj)), o);
                return true;
              });
            return as_numpy(a.gravity(vec<N>(q, "q", nj)));
          },
          py::arg("q"),
          "G(q) of eq. 2, shape (N,): the torque that holds the arm still; a stack (k, N) gives (k, N).")
      .def(
          "friction",
          [](const A& a, const py::object& qd) {
            const int nj = a.joint_count();
            if (is_stack({qd}))
              return over_stacks<1>(nj, {qd}, {"qd"}, {nj}, "friction", [&a, nj](const auto& r, double* o) {
                write_row_major(a.friction(CMap<N>(r[0], nj)), o);
                return true;
              });
            return as_numpy(a.friction(vec<N>(qd, "qd", nj)));
          },
          py::arg("qd"),
          "Joint friction viscous*qd + coulomb*tanh(qd/velocity_scale), shape (N,); zero unless set; a stack "
          "(k, N) gives (k, N).")
      .def(
          "nonlinear_effects",
          [](const A& a, const py::object& q, const py::object& qd) {
            const int nj = a.joint_count();
            if (is_stack({q, qd}))
              return over_stacks<2>(
                  nj, {q, qd}, {"q", "qd"}, {nj}, "nonlinear_effects", [&a, nj](const auto& r, double* o) {
                    write_row_major(a.nonlinear_effects(CMap<N>(r[0], nj), CMap<N>(r[1], nj)), o);
                    return true;
                  });
            return as_numpy(a.nonlinear_effects(vec<N>(q, "q", nj), vec<N>(qd, "qd", nj)));
          },
          py::arg("q"), py::arg("qd"),
          "N(q, qd) of eq. 1 = B[qd qd] + C[qd^2] + G + friction, shape (N,); stacks (k, N) give (k, N), "
          "looped in C++ without the GIL.")
      .def(
          "inverse_dynamics",
          [](const A& a, const py::object& q, const py::object& qd, const py::object& qdd) {
            const int nj = a.joint_count();
            if (is_stack({q, qd, qdd}))
              return over_stacks<3>(
                  nj, {q, qd, qdd}, {"q", "qd", "qdd"}, {nj}, "inverse_dynamics",
                  [&a, nj](const auto& r, double* o) {
                    write_row_major(
                        a.inverse_dynamics(CMap<N>(r[0], nj), CMap<N>(r[1], nj), CMap<N>(r[2], nj)), o);
                    return true;
                  });
            return as_numpy(
                a.inverse_dynamics(vec<N>(q, "q", nj), vec<N>(qd, "qd", nj), vec<N>(qdd, "qdd", nj)));
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"),
          "tau = M(q) qdd + N(q, qd) (eq. 1), shape (N,); stacks (k, N) give (k, N), looped in C++ without "
          "the GIL (like the Robotics Toolbox's rne(Q, QD, QDD)).")
      .def(
          "forward_dynamics",
          [](const A& a, const py::object& q, const py::object& qd, const py::object& tau) {
            const int nj = a.joint_count();
            if (is_stack({q, qd, tau})) {
              py::ssize_t bad = -1;
              double ratio = 0;
              auto out = over_stacks<3>(
                  nj, {q, qd, tau}, {"q", "qd", "tau"}, {nj}, "forward_dynamics",
                  [&a, &ratio, nj](const auto& r, double* o) {
                    const CMap<N> qi(r[0], nj);
                    if (!a.mass_matrix_invertible(qi, &ratio)) return false;
                    const V qdd = a.forward_dynamics(qi, CMap<N>(r[1], nj), CMap<N>(r[2], nj));
                    if (!qdd.allFinite()) return false;
                    write_row_major(qdd, o);
                    return true;
                  },
                  &bad);
              if (bad >= 0) {
                const Rows qs = as_array(q, "q");
                const std::string where = "forward_dynamics: row " + std::to_string(bad);
                check_invertible(a, V(CMap<N>(qs.data() + bad * nj, nj)),
                                 where.c_str());  // the single call's message
                throw py::value_error("forward_dynamics: row " + std::to_string(bad) +
                                      ": the acceleration is not finite (inputs too large for double)");
              }
              return out;
            }
            const V qv = vec<N>(q, "q", nj);
            check_invertible(a, qv, "forward_dynamics");
            const V qdd = a.forward_dynamics(qv, vec<N>(qd, "qd", nj), vec<N>(tau, "tau", nj));
            if (!qdd.allFinite())
              throw py::value_error(
                  "forward_dynamics: the acceleration is not finite (inputs too large for double)");
            return as_numpy(qdd);
          },
          py::arg("q"), py::arg("qd"), py::arg("tau"),
          "qdd = M^-1 (tau - N) (eq. 3, LDLT solve), shape (N,). ValueError where M(q) is singular or "
          "ill-conditioned (smallest LDLT pivot below 1e-10 of M's largest diagonal entry) or qdd is not "
          "finite. Stacks (k, N) give (k, N), looped in C++ without the GIL; the error names the row.")
      .def(
          "kinetic_energy",
          [](const A& a, const py::object& q, const py::object& qd) {
            const int nj = a.joint_count();
            return a.kinetic_energy(vec<N>(q, "q", nj), vec<N>(qd, "qd", nj));
          },
          py::arg("q"), py::arg("qd"), "1/2 qd^T M(q) qd (J).")
      .def(
          "potential_energy",
          [](const A& a, const py::object& q) { return a.potential_energy(vec<N>(q, "q", a.joint_count())); },
          py::arg("q"), "-sum m_i g . c_i(q) (J), zero with every centre of mass at the base origin.")
      .def(
          "end_effector_pose",
          [](const A& a, const py::object& q) {
            const int nj = a.joint_count();
            if (is_stack({q}))
              return over_stacks<1>(nj, {q}, {"q"}, {4, 4}, "end_effector_pose",
                                    [&a, nj](const auto& r, double* o) {
                                      write_row_major(a.end_effector_pose(CMap<N>(r[0], nj)), o);
                                      return true;
                                    });
            return as_numpy(a.end_effector_pose(vec<N>(q, "q", nj)));
          },
          py::arg("q"),
          "T_N^0 of eq. 10: the last DH frame in the base frame, shape (4, 4); a stack (k, N) gives "
          "(k, 4, 4).")
      .def(
          "link_poses",
          [](const A& a, const py::object& q) {
            const int nj = a.joint_count();
            JointArray<Eigen::Matrix4d, N> poses;
            a.link_poses(vec<N>(q, "q", nj), poses);
            py::array_t<double> out({static_cast<py::ssize_t>(nj), py::ssize_t(4), py::ssize_t(4)});
            auto w = out.template mutable_unchecked<3>();
            for (int i = 0; i < nj; ++i)
              for (int r = 0; r < 4; ++r)
                for (int c = 0; c < 4; ++c) w(i, r, c) = poses[i](r, c);
            return out;
          },
          py::arg("q"), "T_i^0 for i = 1..N (eq. 10), shape (N, 4, 4).")
      .def(
          "jacobian",
          [](const A& a, const py::object& q) {
            const int nj = a.joint_count();
            if (is_stack({q}))
              return over_stacks<1>(nj, {q}, {"q"}, {6, nj}, "jacobian", [&a, nj](const auto& r, double* o) {
                write_row_major(a.jacobian(CMap<N>(r[0], nj)), o);
                return true;
              });
            return as_numpy(a.jacobian(vec<N>(q, "q", nj)));
          },
          py::arg("q"),
          "Geometric Jacobian of the last DH frame in the base frame, shape (6, N): linear rows 0-2, angular "
          "3-5; a stack (k, N) gives (k, 6, N).")
      .def(
          "rk4_step",
          [](const A& a, const py::object& q, const py::object& qd, const py::object& tau,
             const py::object& dt_arg) {
            const int nj = a.joint_count();
            V qv = vec<N>(q, "q", nj), qdv = vec<N>(qd, "qd", nj);
            const double dt = number_arg(dt_arg, "dt");
            if (!std::isfinite(dt) || !(dt > 0))
              throw py::value_error("dt is " + std::to_string(dt) + "; must be > 0");
            check_invertible(a, qv, "rk4_step");
            rk4_step(a, qv, qdv, vec<N>(tau, "tau", nj), dt);
            if (!qv.allFinite() || !qdv.allFinite())
              throw py::value_error(
                  "rk4_step: the state after the step is not finite (inputs too large for double; "
                  "|tau| up to " +
                  std::to_string(vec<N>(tau, "tau", nj).cwiseAbs().maxCoeff()) + ")");
            return py::make_tuple(qv, qdv);
          },
          py::arg("q"), py::arg("qd"), py::arg("tau"), py::arg("dt"),
          "One fixed-step RK4 step of eq. 3 under constant tau; returns (q, qd). ValueError where M(q) is "
          "singular or the result is not finite (never a silent NaN).")
      .def(
          "with_tip_payload",
          [](const A& a, const py::object& mass) {
            return unwrap(a.with_tip_payload(number_arg(mass, "mass")));
          },
          py::arg("mass"), "Copy with a point mass (kg) at the origin of the last DH frame.")
      .def(
          "with_scaled_inertia",
          [](const A& a, const py::object& s) {
            return unwrap(a.with_scaled_inertia(number_arg(s, "mass_scale")));
          },
          py::arg("mass_scale"), "Copy with every mass and inertia tensor multiplied by mass_scale.")
      .def(
          "with_friction",
          [](const A& a, const py::object& friction) {
            const int nj = a.joint_count();
            return unwrap(a.with_friction(friction_rows<N>(friction, nj)));
          },
          py::arg("friction"), "Copy with the given per-joint JointFriction list.")
      .def_property_readonly("torque_limits", [](const A& a) { return V(a.torque_limits()); })
      .def_property_readonly("is_closed_form", &A::is_closed_form)
      .def_property_readonly(
          "dh_rows",
          [](const A& a) -> py::object {
            if (!a.has_dh()) return py::none();
            return py::cast(
                std::vector<DHParameters<double>>(a.dh().begin(), a.dh().begin() + a.joint_count()));
          },
          "The DH rows the arm was built from, or None for an arm built from joints (from_joints).")
      .def_property_readonly(
          "joint_placements",
          [](const A& a) {
            const int nj = a.joint_count();
            py::array_t<double> out({static_cast<py::ssize_t>(nj), py::ssize_t(4), py::ssize_t(4)});
            for (int i = 0; i < nj; ++i) write_row_major(a.joint_placement(i).matrix(), out.mutable_data(i));
            return out;
          },
          "(N, 4, 4): joint i's frame in joint i-1's (the base's for i = 0) at q = 0, as the dynamics "
          "hold it: every joint turns about or slides along its local +z. With joint_types, "
          "joint_inertias and tool_pose, the whole chain (what to_urdf writes).")
      .def_property_readonly("joint_types",
                             [](const A& a) {
                               const int nj = a.joint_count();
                               std::vector<JointType> t(static_cast<std::size_t>(nj));
                               for (int i = 0; i < nj; ++i) t[i] = a.joint_type(i);
                               return t;
                             })
      .def_property_readonly(
          "joint_inertias",
          [](const A& a) {
            const int nj = a.joint_count();
            std::vector<LinkInertia<double>> out(static_cast<std::size_t>(nj));
            for (int i = 0; i < nj; ++i) out[i] = a.joint_inertia(i);
            return out;
          },
          "Each link's inertia in its joint's frame (the frames of joint_placements).")
      .def(
          "header_source",
          [](const A& a, const std::string& ident) { return unwrap(model_header_source(a, ident)); },
          py::arg("ident"),
          "C++ header that rebuilds this arm with Arm::from_joints (namespace "
          "fuzzyarm_generated::<ident>, make<S>()), for builds with no URDF parser; see "
          "fuzzyarm.models.to_header.")
      .def_property_readonly(
          "tool_pose", [](const A& a) { return Eigen::Matrix4d(a.tool().matrix()); },
          "(4, 4): the tool frame (end_effector_pose's) in the last joint's frame of joint_placements.")
      .def_property_readonly("links",
                             [](const A& a) {
                               return std::vector<LinkInertia<double>>(a.links().begin(),
                                                                       a.links().begin() + a.joint_count());
                             })
      .def_property_readonly("gravity_vector", [](const A& a) { return Vec3(a.gravity_vector()); })
      .def_property_readonly("joint_friction",
                             [](const A& a) {
                               return std::vector<JointFriction<double>>(
                                   a.joint_friction().begin(), a.joint_friction().begin() + a.joint_count());
                             })
      .def("__repr__", [name](const A& a) {
        if constexpr (N == kAnyJoints)
          return std::string(name) + "(" + std::to_string(a.joint_count()) + " joints, " +
                 (a.has_dh() ? "DH chain" : "joint chain") + ")";
        return std::string(name) + "(" +
               (a.is_closed_form() ? "closed form"
                : a.has_dh()       ? "DH chain"
                                   : "joint chain") +
               ")";
      });
  // The joint count: a class property for a fixed count, the instance's for the run-time one.
  if constexpr (N == kAnyJoints)
    cls.def_property_readonly("dof", [](const A& a) { return a.joint_count(); });
  else
    cls.def_property_readonly_static("dof", [](const py::object&) { return N; });
  if constexpr (N == 2) {
    cls.def_static(
        "two_link", [](const TwoLinkParameters<double>& p) { return unwrap(A::two_link(p)); },
        py::arg("params"), "Closed-form planar two-link arm (eq. 2 written out, Kelly et al. 2005).");
    cls.def_property_readonly("two_link_parameters", [](const A& a) -> py::object {
      if (!a.is_closed_form()) return py::none();
      return py::cast(a.two_link_parameters());
    });
  }
}
}  // namespace

void bind_model(py::module_& m) {
  py::enum_<JointType>(m, "JointType")
      .value("Revolute", JointType::Revolute)
      .value("Prismatic", JointType::Prismatic);

  py::class_<DHParameters<double>>(m, "DHParameters",
                                   "One standard-DH row (eqs. 5-10); q adds to theta or d.")
      .def(py::init([](const py::object& theta_offset, const py::object& d, const py::object& a,
                       const py::object& alpha, const py::object& type) {
             if (!py::isinstance<JointType>(type))
               throw py::type_error(
                   "type must be a JointType (JointType.Revolute or JointType.Prismatic), got " +
                   py::repr(type).cast<std::string>());
             return DHParameters<double>{
                 finite_scalar(number_arg(theta_offset, "theta_offset"), "theta_offset"),
                 finite_scalar(number_arg(d, "d"), "d"), finite_scalar(number_arg(a, "a"), "a"),
                 finite_scalar(number_arg(alpha, "alpha"), "alpha"), type.cast<JointType>()};
           }),
           py::arg("theta_offset") = 0.0, py::arg("d") = 0.0, py::arg("a") = 0.0, py::arg("alpha") = 0.0,
           py::arg("type") = JointType::Revolute)
      .def_readonly("theta_offset", &DHParameters<double>::theta_offset)
      .def_readonly("d", &DHParameters<double>::d)
      .def_readonly("a", &DHParameters<double>::a)
      .def_readonly("alpha", &DHParameters<double>::alpha)
      .def_readonly("type", &DHParameters<double>::type)
      .def("__repr__", [](const DHParameters<double>& p) {
        return "DHParameters(theta_offset=" + std::to_string(p.theta_offset) + ", d=" + std::to_string(p.d) +
               ", a=" + std::to_string(p.a) + ", alpha=" + std::to_string(p.alpha) +
               (p.type == JointType::Revolute ? ", Revolute)" : ", Prismatic)");
      });

  py::class_<LinkInertia<double>>(
      m, "LinkInertia",
      "Mass (kg), centre of mass (m, shape (3,)) and inertia about it (kg m^2, shape "
      "(3, 3)), both in the link's own DH frame (Corke's convention).")
      .def(py::init([](const py::object& mass, const py::object& com, const py::object& inertia) {
             LinkInertia<double> l;
             l.mass = number_arg(mass, "mass");
             l.com = vec<3>(com, "com");
             l.inertia = mat3(inertia, "inertia");
             return l;
           }),
           py::arg("mass"), py::arg("com"), py::arg("inertia"))
      .def_readonly("mass", &LinkInertia<double>::mass)
      .def_property_readonly("com", [](const LinkInertia<double>& l) { return Vec3(l.com); })
      .def_property_readonly("inertia", [](const LinkInertia<double>& l) { return Mat3(l.inertia); });

  py::class_<JointFriction<double>>(
      m, "JointFriction",
      "tau_f = viscous*qd + coulomb*tanh(qd/velocity_scale); all >= 0 (velocity_scale > 0).")
      .def(py::init(
               [](const py::object& viscous, const py::object& coulomb, const py::object& velocity_scale) {
                 return JointFriction<double>{number_arg(viscous, "viscous"), number_arg(coulomb, "coulomb"),
                                              number_arg(velocity_scale, "velocity_scale")};
               }),
           py::arg("viscous") = 0.0, py::arg("coulomb") = 0.0, py::arg("velocity_scale") = 0.01)
      .def_readonly("viscous", &JointFriction<double>::viscous)
      .def_readonly("coulomb", &JointFriction<double>::coulomb)
      .def_readonly("velocity_scale", &JointFriction<double>::velocity_scale);

  py::class_<TwoLinkParameters<double>>(
      m, "TwoLinkParameters",
      "Planar two-link arm of Kelly, Santibanez, Loria (2005): q = 0 hangs down, "
      "gravity g along base +x.")
      .def(py::init([](const py::object& m1, const py::object& m2, const py::object& l1, const py::object& l2,
                       const py::object& lc1, const py::object& lc2, const py::object& I1,
                       const py::object& I2, const py::object& g, const py::object& torque_limits,
                       const py::object& friction) {
             TwoLinkParameters<double> p;
             p.m1 = number_arg(m1, "m1");
             p.m2 = number_arg(m2, "m2");
             p.l1 = number_arg(l1, "l1");
             p.l2 = number_arg(l2, "l2");
             p.lc1 = number_arg(lc1, "lc1");
             p.lc2 = number_arg(lc2, "lc2");
             p.I1 = number_arg(I1, "I1");
             p.I2 = number_arg(I2, "I2");
             p.g = number_arg(g, "g");
             const auto a = as_array(torque_limits, "torque_limits");
             if (a.ndim() != 1 || a.shape(0) != 2)
               throw py::value_error("torque_limits must have shape (2,), got " + shape_of(a));
             p.torque_limits = Eigen::Vector2d(a.at(0), a.at(1));
             p.friction = friction_rows<2>(friction, 2);
             return p;
           }),
           py::arg("m1"), py::arg("m2"), py::arg("l1"), py::arg("l2"), py::arg("lc1"), py::arg("lc2"),
           py::arg("I1"), py::arg("I2"), py::arg("g") = 9.81,
           py::arg("torque_limits") = std::vector<double>{150.0, 15.0}, py::arg("friction") = py::none())
      .def_readonly("m1", &TwoLinkParameters<double>::m1)
      .def_readonly("m2", &TwoLinkParameters<double>::m2)
      .def_readonly("l1", &TwoLinkParameters<double>::l1)
      .def_readonly("l2", &TwoLinkParameters<double>::l2)
      .def_readonly("lc1", &TwoLinkParameters<double>::lc1)
      .def_readonly("lc2", &TwoLinkParameters<double>::lc2)
      .def_readonly("I1", &TwoLinkParameters<double>::I1)
      .def_readonly("I2", &TwoLinkParameters<double>::I2)
      .def_readonly("g", &TwoLinkParameters<double>::g)
      .def_property_readonly(
          "torque_limits",
          [](const TwoLinkParameters<double>& p) { return Eigen::Vector2d(p.torque_limits); })
      .def_property_readonly("friction", [](const TwoLinkParameters<double>& p) {
        return std::vector<JointFriction<double>>(p.friction.begin(), p.friction.end());
      });

  for_each_bound_model(
      [&m](auto n) { bind_arm<decltype(n)::value>(m, "Arm" + dof_suffix<decltype(n)::value>()); });
  m.attr("MAX_JOINTS") = kMaxJoints;

  m.def(
      "pelican", [] { return unwrap(pelican<double>()); },
      "The Pelican, closed form (Kelly et al. 2005, Table 5.1).");
  m.def(
      "pelican_chain", [] { return unwrap(pelican_chain<double>()); },
      "The Pelican through the DH/RNEA/CRBA path.");
  m.def("puma560", [] { return unwrap(puma560<double>()); }, "PUMA 560, Corke's mdl_puma560 (standard DH).");
}
}  // namespace fuzzyarm_py
