// fuzzyarm._core.fuzzy: build fuzzy systems, evaluate them (one vector or a batch, in C++),
// read/write MATLAB .fis text, generate embedded headers.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <fuzzyarm/fuzzy/explain.hpp>
#include <fuzzyarm/fuzzy/fis.hpp>
#include <fuzzyarm/fuzzy/header_writer.hpp>
#include <fuzzyarm/fuzzy/system.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "kernels/fuzzy_engine.hpp"
#include "py_system.hpp"

namespace fuzzyarm_py {
namespace {
namespace fz = fuzzyarm::fuzzy;

template <class E>
E parse_enum(const std::string& s, const char* what) {
  E v{};
  if (!fz::parse_name(s.c_str(), &v)) throw py::value_error(std::string("unknown ") + what + " '" + s + "'");
  return v;
}

fz::Mf parse_mf(const std::string& s) {
  fz::Mf k;
  if (!fz::mf_from_name(s.c_str(), &k)) {
    std::string known;
    for (int i = 0; i < fz::kMfKinds; ++i)
      known += std::string(i ? ", " : "") + fz::mf_name(static_cast<fz::Mf>(i));
    throw py::value_error("unknown membership function '" + s + "' (" + known + ")");
  }
  return k;
}

void configure(PySystem& s, const std::optional<std::string>& type, const std::optional<std::string>& preset,
               const std::optional<std::string>& and_method, const std::optional<std::string>& or_method,
               const std::optional<std::string>& implication, const std::optional<std::string>& aggregation,
               const std::optional<std::string>& defuzz, const std::optional<std::string>& integration,
               const std::optional<int>& resolution, const std::optional<std::string>& input_policy) {
  if (type) s.spec.type = parse_enum<fz::FisType>(*type, "type");
  if (preset) s.spec.apply(parse_enum<fz::Preset>(*preset, "preset"));
  if (and_method) s.spec.and_op = parse_enum<fz::AndOp>(*and_method, "and_method");
  if (or_method) s.spec.or_op = parse_enum<fz::OrOp>(*or_method, "or_method");
  if (implication) s.spec.implication = parse_enum<fz::Implication>(*implication, "implication");
  if (aggregation) s.spec.aggregation = parse_enum<fz::Aggregation>(*aggregation, "aggregation");
  if (defuzz)
    s.spec.defuzz = parse_enum<fz::Defuzz>(*defuzz, "defuzz");
  else if (type && s.spec.type == fz::FisType::sugeno && s.spec.defuzz != fz::Defuzz::wtsum)
    s.spec.defuzz = fz::Defuzz::wtaver;
  if (integration) s.spec.integration = parse_enum<fz::Integration>(*integration, "integration");
  if (resolution) s.spec.resolution = *resolution;
  if (input_policy)
    s.spec.input_policy = parse_enum<fz::InputPolicy>(*input_policy, "input_policy (clamp, evaluate)");
  s.touch();
}

void add_terms(PySystem& s, fz::VariableSpec& v, const py::object& terms) {
  if (terms.is_none()) return;
  for (auto item : py::cast<py::dict>(terms)) {
    auto tup = py::cast<py::tuple>(item.second);
    if (tup.size() != 2)
      throw py::value_error("term '" + py::cast<std::string>(item.first) + "' must be (kind, params)");
    v.terms.push_back({py::cast<std::string>(item.first), parse_mf(py::cast<std::string>(tup[0])),
                       py::cast<std::vector<double>>(tup[1])});
  }
  s.touch();
}

template <class S>
py::array_t<double> batch(std::shared_ptr<const fz::System<S>> shared,
                          py::array_t<double, py::array::c_style | py::array::forcecast> X,
                          py::array_t<int>* counts) {
  const fz::System<S>& sys = *shared;  // `shared` keeps the tables alive if a builder call swaps them
  if (X.ndim() != 2 || X.shape(1) != sys.num_inputs())
    throw py::value_error("X must have shape (n, " + std::to_string(sys.num_inputs()) + ")");
  const py::ssize_t n = X.shape(0);
  const int ni = sys.num_inputs(), no = sys.num_outputs();
  py::array_t<double> Y({n, static_cast<py::ssize_t>(no)});
  py::array_t<int> C(n);
  const double* x = X.data();
  double* y = Y.mutable_data();
  int* c = C.mutable_data();
  std::atomic<bool> cancel{false};
  auto rows = [&]() -> bool {
    S in[fz::kMaxInputs], out[fz::kMaxOutputs];
    for (py::ssize_t r = 0; r < n; ++r) {
      if (r % 4096 == 0 && cancel.load(std::memory_order_relaxed)) return false;
      for (int i = 0; i < ni; ++i) in[i] = fz::Arith<S>::from_double(x[r * ni + i]);
      c[r] = sys.evaluate(in, out).outputs_without_rule;
      for (int o = 0; o < no; ++o) y[r * no + o] = fz::Arith<S>::to_double(out[o]);
    }
    return true;
  };
  if (static_cast<double>(n) * sys.num_rules() < kCancellableWork) {
    py::gil_scoped_release release;
    rows();
  } else {
    run_cancellable(cancel, rows);
  }
  if (counts) *counts = C;
  return Y;
}

py::dict report_dict(const fz::EvalReport& r) {
  py::dict d;
  d["outputs_without_rule"] = r.outputs_without_rule;
  d["inputs_clamped"] = r.inputs_clamped;
  d["inputs_out_of_range"] = r.inputs_out_of_range;
  d["inputs_invalid"] = r.inputs_invalid;
  d["rules_fired"] = r.rules_fired;
  return d;
}

py::tuple term_tuple(const fz::TermSpec& t) {
  return py::make_tuple(t.name, fz::mf_name(t.kind), t.params);
}
}  // namespace

void bind_fuzzy(py::module_& m) {
  py::module_ f = m.def_submodule("fuzzy", "Fuzzy inference engine (paper eqs. 14-18)");
  py::class_<PySystem>(f, "System", R"doc(A fuzzy inference system (Mamdani or Sugeno).

Build it with add_input/add_output/add_rule, then evaluate(x) or evaluate_batch(X).
Operators: and_method and implication take the t-norms min|prod|bounded_prod|drastic_prod|
einstein_prod|hamacher_prod|nilpotent_min (implication also kleene_dienes); or_method and
aggregation the s-norms max|probor|bounded_sum|drastic_sum|einstein_sum|hamacher_sum|
nilpotent_max (aggregation also sum and min); MATLAB/Octave/fuzzylite spellings are accepted
(bounded_difference, einstein_product, nilpotent_maximum, ...). Or a paper preset (max-min,
sum-min, max-bounded-product, max-drastic-product, max-bounded-sum, max-algebraic-sum, min-max). defuzz cog (eq. 17, center of sums) | coa (eq. 18, centroid of the
aggregated set) | bisector | mom | som | lom | wtaver | wtsum; integration matlab (N points with
both ends) | midpoint (N cells) | exact. input_policy: clamp (default for systems built here)
inputs outside their range to it, or evaluate them as given (MATLAB; default of from_fis/
load_fis); evaluate_report counts them in inputs_out_of_range. Sugeno outputs are not clamped
to their range (MATLAB: it is informational).)doc")
      .def(
          py::init(
              [](const std::string& name, const std::string& type, const std::optional<std::string>& preset,
                 const std::optional<std::string>& and_method, const std::optional<std::string>& or_method,
                 const std::optional<std::string>& implication, const std::optional<std::string>& aggregation,
                 const std::optional<std::string>& defuzz, const std::string& integration, int resolution) {
                auto s = std::make_unique<PySystem>();
                s->spec.name = name;
                configure(*s, type, preset, and_method, or_method, implication, aggregation, defuzz,
                          integration, resolution, std::nullopt);
                return s;
              }),
          py::arg("name") = "fuzzy", py::arg("type") = "mamdani", py::arg("preset") = py::none(),
          py::arg("and_method") = py::none(), py::arg("or_method") = py::none(),
          py::arg("implication") = py::none(), py::arg("aggregation") = py::none(),
          py::arg("defuzz") = py::none(), py::arg("integration") = "matlab", py::arg("resolution") = 101)
      .def("configure", &configure, py::arg("type") = py::none(), py::arg("preset") = py::none(),
           py::arg("and_method") = py::none(), py::arg("or_method") = py::none(),
           py::arg("implication") = py::none(), py::arg("aggregation") = py::none(),
           py::arg("defuzz") = py::none(), py::arg("integration") = py::none(),
           py::arg("resolution") = py::none(), py::arg("input_policy") = py::none(),
           "Change operators / defuzzifier / integration / input policy in place.")
      .def(
          "add_input",
          [](PySystem& s, const std::string& name, std::pair<double, double> range, const py::object& terms) {
            fz::VariableSpec v;
            v.name = name;
            v.min = range.first;
            v.max = range.second;
            s.spec.inputs.push_back(v);
            for (auto& r : s.spec.rules) {
              r.antecedent.push_back(0);
              if (!r.antecedent_hedge.empty()) r.antecedent_hedge.push_back(0);
            }
            add_terms(s, s.spec.inputs.back(), terms);
          },
          py::arg("name"), py::arg("range"), py::arg("terms") = py::none(),
          "Add an input; terms is {name: (kind, [params])}.")
      .def(
          "add_output",
          [](PySystem& s, const std::string& name, std::pair<double, double> range, const py::object& terms,
             const std::optional<double>& default_value) {
            fz::VariableSpec v;
            v.name = name;
            v.min = range.first;
            v.max = range.second;
            if (default_value) v.default_value = *default_value;
            s.spec.outputs.push_back(v);
            for (auto& r : s.spec.rules) {
              r.consequent.push_back(0);
              if (!r.consequent_hedge.empty()) r.consequent_hedge.push_back(0);
            }
            add_terms(s, s.spec.outputs.back(), terms);
          },
          py::arg("name"), py::arg("range"), py::arg("terms") = py::none(), py::arg("default") = py::none(),
          "Add an output; default is its value when no rule fires (None: middle of the range).")
      .def(
          "add_term",
          [](PySystem& s, const std::string& var, const std::string& name, const std::string& kind,
             std::vector<double> params) {
            fz::VariableSpec& v = s.var(var);
            // Files may repeat a term name (kept by index); a system built here names each once.
            if (v.find_term(name) >= 0)
              throw py::value_error("variable '" + var + "' already has a term named '" + name + "'");
            v.terms.push_back({name, parse_mf(kind), std::move(params)});
            s.touch();
          },
          py::arg("variable"), py::arg("name"), py::arg("kind"), py::arg("params"))
      .def(
          "add_rule",
          [](PySystem& s, const std::string& text) {
            unwrap(s.spec.add_rule(text));
            s.touch();
          },
          py::arg("text"), "Add 'if e is NB and de is not PS then u is NM [with 0.5]'.")
      .def(
          "add_rule_row",
          [](PySystem& s, std::vector<int> ant, std::vector<int> con, double weight,
             const std::string& connective) {
            if (connective != "and" && connective != "or")
              throw py::value_error("connective must be 'and' or 'or', got '" + connective + "'");
            s.spec.rules.push_back({std::move(ant), std::move(con), weight, connective == "or"});
            s.touch();
          },
          py::arg("antecedent"), py::arg("consequent"), py::arg("weight") = 1.0,
          py::arg("connective") = "and",
          "Add a MATLAB-style rule row (1-based term indices, negative = NOT, 0 = unused).")
      .def(
          "validate",
          [](PySystem& s) {
            unwrap(fz::validate(s.spec));
            s.sys_d();
          },
          "Raise ValueError if the system is invalid.")
      .def_property_readonly("name", [](const PySystem& s) { return s.spec.name; })
      .def_property_readonly("type", [](const PySystem& s) { return fz::name_of(s.spec.type); })
      .def_property_readonly("and_method", [](const PySystem& s) { return fz::name_of(s.spec.and_op); })
      .def_property_readonly("or_method", [](const PySystem& s) { return fz::name_of(s.spec.or_op); })
      .def_property_readonly("implication", [](const PySystem& s) { return fz::name_of(s.spec.implication); })
      .def_property_readonly("aggregation", [](const PySystem& s) { return fz::name_of(s.spec.aggregation); })
      .def_property_readonly("defuzz", [](const PySystem& s) { return fz::name_of(s.spec.defuzz); })
      .def_property_readonly("integration", [](const PySystem& s) { return fz::name_of(s.spec.integration); })
      .def_property_readonly("resolution", [](const PySystem& s) { return s.spec.resolution; })
      .def_property(
          "input_policy", [](const PySystem& s) { return fz::name_of(s.spec.input_policy); },
          [](PySystem& s, const std::string& p) {
            s.spec.input_policy = parse_enum<fz::InputPolicy>(p, "input_policy (clamp, evaluate)");
            s.touch();
          },
          "Inputs outside their range: 'clamp' to it or 'evaluate' as given (MATLAB).")
      .def_property_readonly("num_inputs",
                             [](const PySystem& s) { return static_cast<int>(s.spec.inputs.size()); })
      .def_property_readonly("num_outputs",
                             [](const PySystem& s) { return static_cast<int>(s.spec.outputs.size()); })
      .def_property_readonly("num_rules",
                             [](const PySystem& s) { return static_cast<int>(s.spec.rules.size()); })
      .def_property_readonly("input_names",
                             [](const PySystem& s) {
                               std::vector<std::string> n;
                               for (auto& v : s.spec.inputs) n.push_back(v.name);
                               return n;
                             })
      .def_property_readonly("output_names",
                             [](const PySystem& s) {
                               std::vector<std::string> n;
                               for (auto& v : s.spec.outputs) n.push_back(v.name);
                               return n;
                             })
      .def(
          "range",
          [](PySystem& s, const std::string& var) {
            auto& v = s.var(var);
            return std::make_pair(v.min, v.max);
          },
          py::arg("variable"))
      .def(
          "terms",
          [](PySystem& s, const std::string& var) {
            py::list l;
            for (auto& t : s.var(var).terms) l.append(term_tuple(t));
            return l;
          },
          py::arg("variable"), "[(name, kind, params)] of a variable.")
      .def(
          "membership",
          [](PySystem& s, const std::string& var,
             py::array_t<double, py::array::c_style | py::array::forcecast> x) {
            const fz::VariableSpec& v = s.var(var);
            if (x.ndim() > 1)
              throw py::value_error("x must be a number or a 1-D array, got " + std::to_string(x.ndim()) +
                                    " dimensions");
            for (const fz::TermSpec& t : v.terms)
              if (t.kind == fz::Mf::constant || t.kind == fz::Mf::linear)
                throw py::value_error("variable '" + var + "' is a Sugeno output: its terms are " +
                                      fz::mf_name(t.kind) + " consequents, not membership functions");
            const py::ssize_t n = x.size();
            const py::ssize_t k = static_cast<py::ssize_t>(v.terms.size());
            py::array_t<double> mu({n, k});
            auto m = mu.mutable_unchecked<2>();
            const double* xs = x.data();
            for (py::ssize_t i = 0; i < n; ++i)
              for (py::ssize_t j = 0; j < k; ++j) {
                const fz::TermSpec& t = v.terms[static_cast<std::size_t>(j)];
                m(i, j) = std::isnan(xs[i]) ? 0.0 : fz::mf_eval(t.kind, t.params.data(), xs[i]);
              }
            return mu;
          },
          py::arg("variable"), py::arg("x"),
          "Degrees (len(x), num_terms) of every term of a variable at the points x (MATLAB evalmf).")
      .def(
          "explain",
          [](PySystem& s, std::vector<double> x, int points) {
            const auto& sys = s.sys_d();
            if (static_cast<int>(x.size()) != sys.num_inputs())
              throw py::value_error("need " + std::to_string(sys.num_inputs()) + " inputs, got " +
                                    std::to_string(x.size()));
            const fz::Explanation ex = unwrap(fz::explain(sys, x.data(), points));
            auto arr = [](const std::vector<double>& v, std::vector<py::ssize_t> shape) {
              py::array_t<double> a(shape);
              std::copy(v.begin(), v.end(), a.mutable_data());
              return a;
            };
            const py::ssize_t no = ex.num_outputs, nr = ex.num_rules, P = ex.points;
            py::list degrees;
            for (int i = 0; i < ex.num_inputs; ++i) {
              const auto b = ex.degrees.begin() + ex.first_term[i];
              const auto e =
                  i + 1 < ex.num_inputs ? ex.degrees.begin() + ex.first_term[i + 1] : ex.degrees.end();
              degrees.append(arr(std::vector<double>(b, e), {static_cast<py::ssize_t>(e - b)}));
            }
            py::dict d;
            d["inputs"] = arr(ex.inputs, {static_cast<py::ssize_t>(ex.inputs.size())});
            d["degrees"] = degrees;
            d["strengths"] = arr(ex.strengths, {nr});
            d["outputs"] = arr(ex.outputs, {no});
            d["report"] = report_dict(ex.report);
            if (s.spec.type == fz::FisType::mamdani) {
              d["grid"] = arr(ex.grid, {no, P});
              d["implied"] = arr(ex.implied, {no, nr, P});
              d["aggregated"] = arr(ex.aggregated, {no, P});
            } else {
              d["rule_values"] = arr(ex.rule_values, {no, nr});
              d["rule_weights"] = arr(ex.rule_weights, {no, nr});
            }
            return d;
          },
          py::arg("x"), py::arg("points") = 201,
          "Why the output is what it is (MATLAB ruleview), as a dict: inputs (as used), degrees (per "
          "input, per term), strengths (per rule, weight included), outputs (evaluate's), report; "
          "Mamdani: grid (n_out, points), implied (n_out, n_rules, points), aggregated (n_out, points); "
          "Sugeno: rule_values (n_out, n_rules) and rule_weights (n_out, n_rules: the weight each value "
          "enters the average with, the strength hedged / negated as the consequent says).")
      .def_property_readonly(
          "rules",
          [](const PySystem& s) {
            py::list l;
            for (auto& r : s.spec.rules)
              l.append(py::make_tuple(r.antecedent, r.consequent, r.weight, r.use_or ? "or" : "and"));
            return l;
          },
          "[(antecedent, consequent, weight, connective)] MATLAB-style rows.")
      .def_property_readonly(
          "hedges",
          [](const PySystem& s) {
            py::list l;
            for (auto& r : s.spec.rules) {
              std::vector<int> a(r.antecedent.size()), c(r.consequent.size());
              for (std::size_t i = 0; i < a.size(); ++i) a[i] = r.ant_hedge(i);
              for (std::size_t o = 0; o < c.size(); ++o) c[o] = r.con_hedge(o);
              l.append(py::make_tuple(a, c));
            }
            return l;
          },
          "[(antecedent_codes, consequent_codes)] per rule: Octave's hedge codes, the hundredths of a "
          ".fis rule entry (5 somewhat, 20 very, 30 extremely, 40 very very; another code c is the "
          "power c / 10); 0: no hedge.")
      .def(
          "evaluate",
          [](PySystem& s, std::vector<double> x) {
            const auto& sys = s.sys_d();
            if (static_cast<int>(x.size()) != sys.num_inputs())
              throw py::value_error("need " + std::to_string(sys.num_inputs()) + " inputs, got " +
                                    std::to_string(x.size()));
            py::array_t<double> y(sys.num_outputs());
            sys.evaluate(x.data(), y.mutable_data());
            return y;
          },
          py::arg("x"), "Outputs (num_outputs,) for one input vector.")
      .def(
          "evaluate_report",
          [](PySystem& s, std::vector<double> x) {
            const auto& sys = s.sys_d();
            if (static_cast<int>(x.size()) != sys.num_inputs())
              throw py::value_error("need " + std::to_string(sys.num_inputs()) + " inputs, got " +
                                    std::to_string(x.size()));
            py::array_t<double> y(sys.num_outputs());
            const fz::EvalReport r = sys.evaluate(x.data(), y.mutable_data());
            return py::make_tuple(y, report_dict(r));
          },
          py::arg("x"),
          "(outputs, report dict: outputs_without_rule, inputs_clamped, inputs_out_of_range, inputs_invalid, "
          "rules_fired).")
      .def(
          "evaluate_batch",
          [](PySystem& s, py::array_t<double, py::array::c_style | py::array::forcecast> X,
             const std::string& scalar, bool return_counts) -> py::object {
            py::array_t<int> counts;
            py::array_t<double> Y;
            if (scalar == "double")
              Y = batch(s.shared_d(), X, &counts);
            else if (scalar == "float")
              Y = batch(s.shared_f(), X, &counts);
            else if (scalar == "fixed")
              Y = batch(s.shared_x(), X, &counts);
            else
              throw py::value_error("scalar must be 'double', 'float' or 'fixed', got '" + scalar + "'");
            if (return_counts) return py::make_tuple(Y, counts);
            return Y;
          },
          py::arg("X"), py::arg("scalar") = "double", py::arg("return_counts") = false,
          "Outputs (n, num_outputs) for inputs X (n, num_inputs), looped in C++ (GIL released). "
          "scalar: double | float | fixed (Q16.16). return_counts adds (n,) outputs_without_rule.")
      .def(
          "to_fis", [](const PySystem& s) { return fz::to_fis(s.spec); }, "MATLAB .fis text.")
      .def_static(
          "from_fis",
          [](const std::string& text) {
            auto s = std::make_unique<PySystem>();
            s->spec = unwrap(fz::parse_fis(text));
            // Old MATLAB files may name two terms of a variable alike: kept by index, but a rule
            // in words cannot name them, so the user is told once per name.
            for (int io = 0; io < 2; ++io)
              for (const fz::VariableSpec& v : io ? s->spec.outputs : s->spec.inputs)
                for (std::size_t t = 0; t < v.terms.size(); ++t) {
                  const int n = v.count_term(v.terms[t].name);
                  if (n < 2 || v.find_term(v.terms[t].name) != static_cast<int>(t)) continue;
                  const std::string msg = std::string(io ? "output '" : "input '") + v.name + "' has " +
                                          std::to_string(n) + " terms named '" + v.terms[t].name +
                                          "': they are kept by index; a rule in words cannot name them";
                  if (PyErr_WarnEx(PyExc_UserWarning, msg.c_str(), 1) != 0) throw py::error_already_set();
                }
            return s;
          },
          py::arg("text"))
      .def(
          "header_source",
          [](PySystem& s, const std::string& ident, const std::string& scalar) {
            unwrap(fz::header_check(s.spec));
            if (scalar == "double") return fz::header_source(s.sys_d(), ident);
            if (scalar == "float") return fz::header_source(s.sys_f(), ident);
            if (scalar == "fixed") return fz::header_source(s.sys_x(), ident);
            throw py::value_error("scalar must be 'double', 'float' or 'fixed', got '" + scalar + "'");
          },
          py::arg("ident"), py::arg("scalar") = "double",
          "C++ header with constexpr tables (namespace fuzzyarm_generated::<ident>).")
      .def("copy",
           [](const PySystem& s) {
             auto c = std::make_unique<PySystem>();
             c->spec = s.spec;
             return c;
           })
      .def("__repr__", [](const PySystem& s) {
        return "<fuzzyarm.fuzzy.System '" + s.spec.name + "' " + fz::name_of(s.spec.type) + ": " +
               std::to_string(s.spec.inputs.size()) + " inputs, " + std::to_string(s.spec.outputs.size()) +
               " outputs, " + std::to_string(s.spec.rules.size()) + " rules>";
      });

  auto builtin = [](fz::SystemSpec (*make)(const fz::BuiltinOptions&)) {
    return [make](const std::string& preset, const std::string& defuzz, const std::string& integration,
                  int resolution) {
      fz::BuiltinOptions o;
      o.preset = parse_enum<fz::Preset>(preset, "preset");
      o.defuzz = parse_enum<fz::Defuzz>(defuzz, "defuzz");
      o.integration = parse_enum<fz::Integration>(integration, "integration");
      o.resolution = resolution;
      auto s = std::make_unique<PySystem>();
      s->spec = make(o);
      s->sys_d();
      return s;
    };
  };
  f.def("pd_rule_base", builtin(&fz::pd_rule_base_spec), py::arg("preset") = "max-min",
        py::arg("defuzz") = "coa", py::arg("integration") = "matlab", py::arg("resolution") = 101,
        "The paper's 49-rule PD system: e, de, u on [-1, 1], seven triangles NB..PB, u = clip(i + j).");
  f.def("single_input_rule_base", builtin(&fz::single_input_rule_base_spec), py::arg("preset") = "max-min",
        py::arg("defuzz") = "coa", py::arg("integration") = "matlab", py::arg("resolution") = 101,
        "The paper's 7-rule system: e -> u, NB -> NB ... PB -> PB.");
}

}  // namespace fuzzyarm_py
