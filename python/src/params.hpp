// The one path for parameters: a C++ struct (a controller's Params, SimulationOptions) <->
// one FieldTable (names, docs, types, defaults: the only place they are spelled) <-> a bound
// Python class with a typed property per field <-> a flat JSON-serializable dict (files,
// keyword arguments). Enumerations travel as names, from one EnumTable per enum.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <functional>
#include <fuzzyarm/core/joint_count.hpp>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace fuzzyarm_py {
namespace py = pybind11;

// The names of one enumeration, in declaration order: used to parse options and parameters
// and exposed to Python as a tuple, so Python never spells them itself.
template <class E>
struct EnumTable {
  std::vector<std::pair<std::string, E>> entries;

  const char* name_of(E e) const {
    for (const auto& [n, v] : entries)
      if (v == e) return n.c_str();
    return nullptr;
  }
  std::string joined() const {
    std::string out;
    for (const auto& [n, v] : entries) out += (out.empty() ? "" : ", ") + n;
    return out;
  }
  // `label` names the value in the error, e.g. "injection" or "parameter 'inertia'".
  E parse(const std::string& s, const std::string& label) const {
    for (const auto& [n, v] : entries)
      if (n == s) return v;
    throw py::value_error(label + " must be one of " + joined() + ", got '" + s + "'");
  }
  py::tuple names() const {
    py::tuple out(entries.size());
    for (std::size_t i = 0; i < entries.size(); ++i) out[i] = py::str(entries[i].first);
    return out;
  }
};

// A per-joint vector from a scalar (every joint) or a sequence of n numbers; `label` names it.
// n is N for a fixed count; for a run-time count (N = kAnyJoints) the arm's count where it is
// known, or n < 0 where it is not (a Params object before it meets an arm): then a scalar is the
// one value for every joint and a sequence may have 1 to kMaxJoints numbers (create() checks it
// against the arm).
template <int N, class S>
void assign_vector(fuzzyarm::JointVector<S, N>& v, py::handle value, const std::string& label, long n = N) {
  const std::string count = n >= 0 ? std::to_string(n) : "1 to " + std::to_string(fuzzyarm::kMaxJoints);
  const auto wrong = [&] {
    return py::value_error(label + " must be a number or a sequence of " + count + " numbers, got " +
                           py::repr(value).cast<std::string>());
  };
  // Any scalar number, numpy's too (np.float32 is no Python float), and a 0-d array (a sequence
  // to PySequence_Check, whose len() fails).
  const bool zero_d = py::isinstance<py::array>(value) && value.cast<py::array>().ndim() == 0;
  if (zero_d ||
      (PyNumber_Check(value.ptr()) && !PySequence_Check(value.ptr()) && !py::isinstance<py::bool_>(value))) {
    const double x = PyFloat_AsDouble(value.ptr());
    if (x == -1.0 && PyErr_Occurred()) {
      PyErr_Clear();
      throw wrong();
    }
    if constexpr (N == fuzzyarm::kAnyJoints)
      v.setConstant(n >= 0 ? n : 1, static_cast<S>(x));
    else
      v.setConstant(static_cast<S>(x));
    return;
  }
  std::vector<double> xs;
  try {
    xs = value.cast<std::vector<double>>();
  } catch (const py::cast_error&) {
    throw wrong();
  } catch (const py::error_already_set&) {  // e.g. a sequence whose len() or items fail
    throw wrong();
  }
  const long got = static_cast<long>(xs.size());
  if (n >= 0 ? got != n : (got < 1 || got > fuzzyarm::kMaxJoints))
    throw py::value_error(label + " needs " + count + " values (one per joint), got " + std::to_string(got));
  v.resize(got);  // within the fixed capacity; a no-op for a fixed N
  for (long i = 0; i < got; ++i) v[i] = static_cast<S>(xs[static_cast<std::size_t>(i)]);
}

template <class Params>
struct FieldTable {
  struct Field {
    std::string name;
    std::string doc;
    std::function<py::object(const Params&)> get;
    std::function<void(Params&, py::handle)> set;
    std::vector<std::string> choices;  // the accepted names of an enumeration field
  };
  // `noun` names a key in "unknown <noun> 'x'"; `quoted`: field errors say "<noun> 'x'"
  // (parameters) rather than the bare name (simulation options, as their messages always did).
  explicit FieldTable(std::string noun = "parameter", bool quoted = true)
      : noun_(std::move(noun)), quoted_(quoted) {}

  const std::vector<Field>& fields() const { return fields_; }

  const Field* find(const std::string& name) const {
    const auto it = index_.find(name);
    return it == index_.end() ? nullptr : &fields_[it->second];
  }

  // Per-joint vector: accepts a scalar (every joint) or a sequence of length N.
  template <int N, class S, class Access>
  FieldTable& vector(const std::string& name, Access access, const std::string& doc) {
    return add({name,
                doc,
                [access](const Params& p) {
                  py::list out;
                  const auto& v = access(const_cast<Params&>(p));
                  for (Eigen::Index i = 0; i < v.size(); ++i) out.append(static_cast<double>(v[i]));
                  return py::object(std::move(out));
                },
                [access, label = label_of(name)](Params& p, py::handle value) {
                  assign_vector<N, S>(access(p), value, label);
                },
                {}});
  }

  template <class T, class Access>
  FieldTable& scalar(const std::string& name, Access access, const std::string& doc) {
    return add({name,
                doc,
                [access](const Params& p) { return py::cast(access(const_cast<Params&>(p))); },
                [access, label = label_of(name)](Params& p, py::handle value) {
                  if constexpr (std::is_same_v<T, bool>) {
                    // strict: True/False (or a numpy bool), not 1, 0.5 or "yes" read as truth values
                    const bool numpy_bool = py::isinstance(value, py::module_::import("numpy").attr("bool_"));
                    if (!py::isinstance<py::bool_>(value) && !numpy_bool)
                      throw py::value_error(label + " must be True or False, got " +
                                            py::repr(value).cast<std::string>());
                  }
                  try {
                    access(p) = value.cast<T>();
                  } catch (const py::cast_error&) {
                    throw py::value_error(label +
                                          " has the wrong type: " + py::repr(value).cast<std::string>());
                  }
                },
                {}});
  }

  // Enumerations travel as their names (the table's).
  template <class E, class Access>
  FieldTable& choice(const std::string& name, Access access, const EnumTable<E>& names,
                     const std::string& doc) {
    std::vector<std::string> choices;
    for (const auto& entry : names.entries) choices.push_back(entry.first);
    return add({name, doc,
                [access, &names](const Params& p) {
                  const char* n = names.name_of(access(const_cast<Params&>(p)));
                  return n ? py::object(py::str(n)) : py::object(py::none());
                },
                [access, &names, label = label_of(name)](Params& p, py::handle value) {
                  access(p) = names.parse(py::str(value).cast<std::string>(), label);
                },
                std::move(choices)});
  }

  // A field with its own conversion (integers, strict booleans); `set` raises naming it.
  FieldTable& custom(const std::string& name, std::function<py::object(const Params&)> get,
                     std::function<void(Params&, py::handle)> set, const std::string& doc) {
    return add({name, doc, std::move(get), std::move(set), {}});
  }

  py::dict to_dict(const Params& p) const {
    py::dict d;
    for (const auto& f : fields_) d[py::str(f.name)] = f.get(p);
    return d;
  }

  // Applies the given keys over `p`; an unknown key is an error naming it and the known ones.
  Params apply(Params p, const py::dict& values) const {
    for (auto item : values) {
      const std::string key = py::str(item.first).cast<std::string>();
      const Field* f = find(key);
      if (!f) throw py::value_error("unknown " + noun_ + " '" + key + "'; known: " + known());
      f->set(p, item.second);
    }
    return p;
  }

  std::string known() const {
    std::string out;
    for (const auto& f : fields_) out += (out.empty() ? "" : ", ") + f.name;
    return out;
  }

  std::string describe() const {
    std::string out;
    for (const auto& f : fields_) out += "    " + f.name + ": " + f.doc + "\n";
    return out;
  }

 private:
  std::string label_of(const std::string& name) const { return quoted_ ? noun_ + " '" + name + "'" : name; }

  FieldTable& add(Field f) {
    index_.emplace(f.name, fields_.size());
    fields_.push_back(std::move(f));
    return *this;
  }

  std::string noun_;
  bool quoted_;
  std::vector<Field> fields_;
  std::unordered_map<std::string, std::size_t> index_;  // name -> position in fields_, built once
};

// A struct bound as its own Python class. `Tag` keeps two bound classes apart even when two
// controllers share one Params type (pybind11 registers each C++ type once).
template <class P, class Tag>
struct Record {
  P value{};
};

// Binds Record<P, Tag> as `name` in `scope`: __init__(**fields) over P{} (its C++ defaults),
// a typed property per field (its setter converts and refuses as the dict path does), to_dict,
// from_dict, __eq__, __repr__, copy, pickling, and the class properties `fields` (names),
// `docs` (name -> doc) and `choices` (enumeration field -> accepted names).
// `table` must outlive the module (the callers' tables are function-level statics).
template <class R, class P>
py::class_<R> bind_record(py::handle scope, const char* name, const std::string& qualname,
                          const std::string& doc, const FieldTable<P>& table) {
  py::class_<R> cls(scope, name, (doc + "\n\nFields:\n" + table.describe()).c_str());
  cls.def(py::init([&table](const py::kwargs& fields) { return R{table.apply(P{}, fields)}; }),
          "Every field at its default, the given ones (by name) replaced.");
  for (const auto& f : table.fields()) {
    cls.def_property(f.name.c_str(), py::cpp_function([get = f.get](const R& r) { return get(r.value); }),
                     py::cpp_function([set = f.set](R& r, py::handle value) { set(r.value, value); }),
                     f.doc.c_str());
  }
  cls.def(
         "to_dict", [&table](const R& r) { return table.to_dict(r.value); },
         "The fields as a JSON-serializable dict (vectors as lists, enumerations as names).")
      .def_static(
          "from_dict", [&table](const py::dict& d) { return R{table.apply(P{}, d)}; }, py::arg("values"),
          "Inverse of to_dict; missing keys keep their defaults, an unknown key is a ValueError naming it.")
      .def("__eq__",
           [&table](const R& a, py::handle b) -> py::object {
             if (!py::isinstance<R>(b)) return py::reinterpret_borrow<py::object>(Py_NotImplemented);
             return py::bool_(table.to_dict(a.value).equal(table.to_dict(b.cast<const R&>().value)));
           })
      .def("__repr__",
           [&table, qualname](const R& r) {
             std::string out = qualname + "(";
             for (const auto& f : table.fields())
               out += (out.back() == '(' ? "" : ", ") + f.name + "=" + std::string(py::repr(f.get(r.value)));
             return out + ")";
           })
      .def("copy", [](const R& r) { return R(r); })
      .def("__copy__", [](const R& r) { return R(r); })
      .def("__deepcopy__", [](const R& r, py::handle) { return R(r); })
      .def(py::pickle([&table](const R& r) { return table.to_dict(r.value); },
                      [&table](const py::dict& d) { return R{table.apply(P{}, d)}; }))
      .def_property_readonly_static("fields",
                                    [&table](py::handle) {
                                      py::list names;
                                      for (const auto& f : table.fields()) names.append(f.name);
                                      return py::tuple(names);
                                    })
      .def_property_readonly_static("docs",
                                    [&table](py::handle) {
                                      py::dict docs;
                                      for (const auto& f : table.fields()) docs[py::str(f.name)] = f.doc;
                                      return docs;
                                    })
      .def_property_readonly_static("choices", [&table](py::handle) {
        py::dict out;
        for (const auto& f : table.fields())
          if (!f.choices.empty()) out[py::str(f.name)] = py::tuple(py::cast(f.choices));
        return out;
      });
  return cls;
}

}  // namespace fuzzyarm_py
