// Controller parameter structs <-> flat Python dicts (JSON-serializable), one field table
// per struct, so tuned gains can be saved, loaded and passed as keyword arguments.
#pragma once

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace fuzzyarm_py {
namespace py = pybind11;

template <class Params>
struct FieldTable {
  struct Field {
    std::string name;
    std::string doc;
    std::function<py::object(const Params&)> get;
    std::function<void(Params&, py::handle)> set;
  };
  std::vector<Field> fields;

  // Per-joint vector: accepts a scalar (every joint) or a sequence of length N.
  template <int N, class S, class Access>
  FieldTable& vector(const std::string& name, Access access, const std::string& doc) {
    fields.push_back({name, doc,
                      [access](const Params& p) {
                        py::list out;
                        const auto& v = access(const_cast<Params&>(p));
                        for (int i = 0; i < N; ++i) out.append(static_cast<double>(v[i]));
                        return py::object(std::move(out));
                      },
                      [access, name](Params& p, py::handle value) {
                        auto& v = access(p);
                        // Any scalar number, numpy's too (np.float32 is no Python float).
                        if (PyNumber_Check(value.ptr()) && !PySequence_Check(value.ptr()) &&
                            !py::isinstance<py::bool_>(value)) {
                          v.setConstant(static_cast<S>(value.cast<double>()));
                          return;
                        }
                        std::vector<double> xs;
                        try {
                          xs = value.cast<std::vector<double>>();
                        } catch (const py::cast_error&) {
                          throw py::value_error("parameter '" + name + "' must be a number or a sequence of " +
                                                std::to_string(N) + " numbers, got " +
                                                py::repr(value).cast<std::string>());
                        }
                        if (static_cast<int>(xs.size()) != N)
                          throw py::value_error("parameter '" + name + "' needs " + std::to_string(N) +
                                                " values (one per joint), got " + std::to_string(xs.size()));
                        for (int i = 0; i < N; ++i) v[i] = static_cast<S>(xs[i]);
                      }});
    return *this;
  }

  template <class T, class Access>
  FieldTable& scalar(const std::string& name, Access access, const std::string& doc) {
    fields.push_back({name, doc, [access](const Params& p) { return py::cast(access(const_cast<Params&>(p))); },
                      [access, name](Params& p, py::handle value) {
                        try {
                          access(p) = value.cast<T>();
                        } catch (const py::cast_error&) {
                          throw py::value_error("parameter '" + name + "' has the wrong type: " +
                                                py::repr(value).cast<std::string>());
                        }
                      }});
    return *this;
  }

  // Enumerations travel as their names.
  template <class E, class Access>
  FieldTable& choice(const std::string& name, Access access, std::vector<std::pair<std::string, E>> names,
                     const std::string& doc) {
    fields.push_back({name, doc,
                      [access, names](const Params& p) {
                        for (const auto& [n, e] : names)
                          if (access(const_cast<Params&>(p)) == e) return py::object(py::str(n));
                        return py::object(py::none());
                      },
                      [access, names, name](Params& p, py::handle value) {
                        const std::string s = py::str(value).cast<std::string>();
                        std::string options;
                        for (const auto& [n, e] : names) {
                          if (n == s) {
                            access(p) = e;
                            return;
                          }
                          options += (options.empty() ? "" : ", ") + n;
                        }
                        throw py::value_error("parameter '" + name + "' must be one of " + options + ", got '" +
                                              s + "'");
                      }});
    return *this;
  }

  py::dict to_dict(const Params& p) const {
    py::dict d;
    for (const auto& f : fields) d[py::str(f.name)] = f.get(p);
    return d;
  }

  // Applies the given keys over `p`; an unknown key is an error naming it and the known ones.
  Params apply(Params p, const py::dict& values) const {
    for (auto item : values) {
      const std::string key = py::str(item.first).cast<std::string>();
      bool found = false;
      for (const auto& f : fields) {
        if (f.name == key) {
          f.set(p, item.second);
          found = true;
          break;
        }
      }
      if (!found) {
        std::string known;
        for (const auto& f : fields) known += (known.empty() ? "" : ", ") + f.name;
        throw py::value_error("unknown parameter '" + key + "'; known: " + known);
      }
    }
    return p;
  }

  std::string describe() const {
    std::string out;
    for (const auto& f : fields) out += "    " + f.name + ": " + f.doc + "\n";
    return out;
  }
};

}  // namespace fuzzyarm_py
