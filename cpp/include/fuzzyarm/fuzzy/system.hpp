// fuzzyarm::fuzzy::System<S>: a validated fuzzy system compiled into flat tables (owning host
// container of a SystemView<S>), for S = double, float or Fixed (Q16.16). Paper: "Fuzzy Logic
// Theory", eqs. 14-18. Build with compile<S>(spec) (returns Result, never throws); evaluate() is
// const, noexcept and allocation-free, so one System can be shared by threads.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "fuzzyarm/core/result.hpp"
#include "fuzzyarm/fuzzy/fixed.hpp"
#include "fuzzyarm/fuzzy/membership.hpp"
#include "fuzzyarm/fuzzy/spec.hpp"
#include "fuzzyarm/fuzzy/view.hpp"

namespace fuzzyarm::fuzzy {

struct Range {
  double min, max;
};

template <class S>
class System;
template <class S>
Result<System<S>> compile(const SystemSpec& spec);

template <class S>
class System {
 public:
  using Scalar = S;
  System(const System& o) : spec_(o.spec_), t_(o.t_), view_(o.view_) { rebind(); }
  System(System&& o) noexcept : spec_(std::move(o.spec_)), t_(std::move(o.t_)), view_(o.view_) { rebind(); }
  System& operator=(const System& o) {
    if (this != &o) {
      spec_ = o.spec_;
      t_ = o.t_;
      view_ = o.view_;
      rebind();
    }
    return *this;
  }
  System& operator=(System&& o) noexcept {
    spec_ = std::move(o.spec_);
    t_ = std::move(o.t_);
    view_ = o.view_;
    rebind();
    return *this;
  }

  int num_inputs() const noexcept { return view_.n_in; }
  int num_outputs() const noexcept { return view_.n_out; }
  int num_rules() const noexcept { return view_.n_rules; }
  Range input_range(int i) const noexcept { return {spec_.inputs[i].min, spec_.inputs[i].max}; }
  Range output_range(int o) const noexcept { return {spec_.outputs[o].min, spec_.outputs[o].max}; }
  const SystemSpec& spec() const noexcept { return spec_; }
  const SystemView<S>& view() const noexcept { return view_; }

  EvalReport evaluate(const S* inputs, S* outputs) const noexcept { return view_.evaluate(inputs, outputs); }

  // The same system for another scalar type (recompiled from the spec: configuration time).
  template <class T>
  Result<System<T>> cast() const {
    return compile<T>(spec_);
  }

 private:
  template <class T>
  friend Result<System<T>> compile(const SystemSpec& spec);
  struct Tables {
    std::vector<VariableTable<S>> inputs, outputs;
    std::vector<TermTable<S>> in_terms, out_terms;
    std::vector<S> xs, samples, coefs, rule_weight;
    std::vector<std::int8_t> rule_ant, rule_con;
    std::vector<std::uint8_t> rule_or;
    std::vector<std::uint64_t> masks;
    std::vector<std::uint8_t> rule_ant_hedge, rule_con_hedge;  // empty: no hedges
  };
  System() = default;
  template <class V>
  static const typename V::value_type* ptr(const V& v) noexcept {
    return v.empty() ? nullptr : v.data();
  }
  void rebind() noexcept {
    view_.inputs = ptr(t_.inputs);
    view_.outputs = ptr(t_.outputs);
    view_.in_terms = ptr(t_.in_terms);
    view_.out_terms = ptr(t_.out_terms);
    view_.xs = ptr(t_.xs);
    view_.samples = ptr(t_.samples);
    view_.coefs = ptr(t_.coefs);
    view_.rule_ant = ptr(t_.rule_ant);
    view_.rule_con = ptr(t_.rule_con);
    view_.rule_weight = ptr(t_.rule_weight);
    view_.rule_or = ptr(t_.rule_or);
    view_.masks = ptr(t_.masks);
    view_.rule_ant_hedge = ptr(t_.rule_ant_hedge);
    view_.rule_con_hedge = ptr(t_.rule_con_hedge);
  }
  SystemSpec spec_;
  Tables t_;
  SystemView<S> view_{};
};

namespace detail {
// The first hedge that is not one of Octave's four named ones (a power of its own), as an error
// naming the rule, or success. Fixed point and generated headers take the four only.
inline Status check_named_hedges(const SystemSpec& s, const char* where) {
  for (std::size_t r = 0; r < s.rules.size(); ++r)
    for (int io = 0; io < 2; ++io) {
      const std::vector<int>& h = io ? s.rules[r].consequent_hedge : s.rules[r].antecedent_hedge;
      for (std::size_t i = 0; i < h.size(); ++i)
        if (h[i] != 0 && !hedge_named(h[i]))
          return Error::make(ErrorKind::unsupported, "rule ", static_cast<int>(r + 1), " ",
                             io ? "output '" : "input '", (io ? s.outputs : s.inputs)[i].name.c_str(),
                             "' has a hedge of power ", h[i] / 10.0, ": ", where,
                             " takes only somewhat, very, extremely and very very (powers 0.5, 2, 3, 4)");
    }
  return Status::success();
}

// Fixed point: everything must fit Q16.16 and the int64 centroid sums must not overflow.
inline Status check_fixed(const SystemSpec& s) {
  if (Status st = check_named_hedges(s, "fixed point"); !st) return st;
  constexpr double kLim = 30000.0;
  const double fmax = (s.aggregation == Aggregation::sum || s.defuzz == Defuzz::cog)
                          ? static_cast<double>(s.rules.size())
                          : 1.0;
  if (s.integration == Integration::exact)
    return Error::make(ErrorKind::unsupported,
                       "integration 'exact' is not available for fixed point: use 'matlab' or 'midpoint'");
  // Einstein and Hamacher norms divide per sample: not exact in Q16.16, so not offered there.
  auto divides = [](int k) { return k == 4 || k == 5; };
  const bool mamdani = s.type == FisType::mamdani;
  const char* bad =
      divides(static_cast<int>(s.and_op))  ? name_of(s.and_op)
      : divides(static_cast<int>(s.or_op)) ? name_of(s.or_op)
      : (mamdani &&
         (s.implication == Implication::einstein_prod || s.implication == Implication::hamacher_prod))
          ? name_of(s.implication)
      : (mamdani &&
         (s.aggregation == Aggregation::einstein_sum || s.aggregation == Aggregation::hamacher_sum))
          ? name_of(s.aggregation)
          : nullptr;
  if (bad)
    return Error::make(ErrorKind::unsupported, "norm '", bad,
                       "' divides per sample and is not available for fixed point: use double or float");
  for (int io = 0; io < 2; ++io) {
    const auto& vars = io == 0 ? s.inputs : s.outputs;
    for (const VariableSpec& v : vars) {
      if (std::fabs(v.min) > kLim || std::fabs(v.max) > kLim)
        return Error::make(ErrorKind::limit_exceeded, "variable '", v.name.c_str(), "' range [", v.min, ", ",
                           v.max, "] exceeds fixed-point limit ", kLim);
      const double xmax = std::fmax(std::fabs(v.min), std::fabs(v.max));
      if (io == 1 && s.type == FisType::mamdani && xmax * fmax * s.resolution >= 2147483648.0)
        return Error::make(ErrorKind::limit_exceeded, "output '", v.name.c_str(),
                           "': |range| * resolution * max set height = ", xmax * fmax * s.resolution,
                           " overflows the fixed-point centroid sums (limit 2^31)");
      for (const TermSpec& t : v.terms) {
        if (io == 0 && !mf_piecewise_linear(t.kind))
          return Error::make(ErrorKind::unsupported, "input '", v.name.c_str(), "' term '", t.name.c_str(),
                             "' is ", mf_name(t.kind),
                             ": fixed point supports only piecewise-linear inputs (trimf, trapmf, linsmf, "
                             "linzmf)");
        for (double p : t.params)
          if (std::fabs(p) > kLim)
            return Error::make(ErrorKind::limit_exceeded, "term '", t.name.c_str(), "' parameter ", p,
                               " exceeds fixed-point limit ", kLim);
        if (io == 0) {
          const double* p = t.params.data();
          const bool two = t.kind == Mf::linsmf || t.kind == Mf::linzmf;  // [a b]: one edge
          const double e0 = p[1] - p[0];
          const double e1 = two ? 0.0 : t.kind == Mf::trimf ? p[2] - p[1] : p[3] - p[2];
          if ((e0 > 0 && e0 < 1.0 / 16384) || (e1 > 0 && e1 < 1.0 / 16384))
            return Error::make(ErrorKind::limit_exceeded, "input '", v.name.c_str(), "' term '",
                               t.name.c_str(), "' has an edge narrower than 1/16384 (fixed point)");
        }
      }
    }
  }
  return Status::success();
}

// Floating types narrower than double (float): ranges and parameters whose products would
// overflow the type are refused, so evaluation never returns inf or NaN.
inline Status check_magnitude(const SystemSpec& s, double limit) {
  for (int io = 0; io < 2; ++io)
    for (const VariableSpec& v : io == 0 ? s.inputs : s.outputs) {
      if (std::fabs(v.min) > limit || std::fabs(v.max) > limit)
        return Error::make(ErrorKind::limit_exceeded, "variable '", v.name.c_str(), "' range [", v.min, ", ",
                           v.max, "] overflows this scalar type (limit ", limit, ")");
      for (const TermSpec& t : v.terms)
        for (double p : t.params)
          if (std::fabs(p) > limit)
            return Error::make(ErrorKind::limit_exceeded, "term '", t.name.c_str(), "' parameter ", p,
                               " overflows this scalar type (limit ", limit, ")");
    }
  return Status::success();
}
}  // namespace detail

template <class S>
Result<System<S>> compile(const SystemSpec& spec) {
  using A = Arith<S>;
  if (Status st = validate(spec); !st) return st.error();
  if constexpr (!A::kFloating) {
    if (Status st = detail::check_fixed(spec); !st) return st.error();
  } else {
    if (Status st = detail::check_magnitude(
            spec, std::sqrt(static_cast<double>(std::numeric_limits<S>::max())) * 1e-4);
        !st)
      return st.error();
  }
  const int n_in = static_cast<int>(spec.inputs.size()), n_out = static_cast<int>(spec.outputs.size());
  const int n_rules = static_cast<int>(spec.rules.size());
  const bool mamdani = spec.type == FisType::mamdani;
  const bool sampled = mamdani && spec.integration != Integration::exact;
  const int N = sampled ? spec.resolution : 0;
  if (mamdani && spec.integration == Integration::exact) {
    const bool merge = (spec.aggregation == Aggregation::max || spec.aggregation == Aggregation::min) &&
                       spec.defuzz != Defuzz::cog;
    for (int o = 0; o < n_out; ++o) {
      int pieces = 0;
      if (merge)
        pieces = 2 * static_cast<int>(spec.outputs[o].terms.size());
      else
        for (const RuleSpec& r : spec.rules) pieces += r.consequent[o] != 0;
      const int need = 2 + 10 * pieces;
      if (need > kMaxBreakpoints)
        return Error::make(ErrorKind::limit_exceeded, "exact integration of output '",
                           spec.outputs[o].name.c_str(), "' may need ", need, " breakpoints, limit is ",
                           kMaxBreakpoints,
                           " (FUZZYARM_FUZZY_MAX_BREAKPOINTS): use matlab/midpoint or max aggregation");
    }
  }
  System<S> sys;
  sys.spec_ = spec;
  auto& t = sys.t_;
  auto conv = [](double v) { return A::from_double(v); };
  int first = 0;
  for (int io = 0; io < 2; ++io) {
    const auto& vars = io == 0 ? spec.inputs : spec.outputs;
    first = 0;
    for (const VariableSpec& v : vars) {
      VariableTable<S> vt{};
      vt.min = conv(v.min);
      vt.max = conv(v.max);
      vt.default_value = conv(std::isnan(v.default_value) ? (v.min + v.max) / 2 : v.default_value);
      vt.first_term = first;
      vt.num_terms = static_cast<std::int32_t>(v.terms.size());
      vt.curved = 0;
      for (const TermSpec& ts : v.terms) {
        TermTable<S> tt{};
        tt.kind = static_cast<std::uint8_t>(ts.kind);
        double p[4] = {0, 0, 0, 0};
        for (std::size_t k = 0; k < ts.params.size() && k < 4; ++k) p[k] = ts.params[k];
        for (int k = 0; k < 4; ++k) tt.p[k] = conv(p[k]);
        if (ts.kind == Mf::trimf) {
          tt.inv[0] = conv(p[1] > p[0] ? 1.0 / (p[1] - p[0]) : 0.0);
          tt.inv[1] = conv(p[2] > p[1] ? 1.0 / (p[2] - p[1]) : 0.0);
        } else if (ts.kind == Mf::trapmf) {
          tt.inv[0] = conv(p[1] > p[0] ? 1.0 / (p[1] - p[0]) : 0.0);
          tt.inv[1] = conv(p[3] > p[2] ? 1.0 / (p[3] - p[2]) : 0.0);
        } else if (ts.kind == Mf::linsmf || ts.kind == Mf::linzmf) {
          tt.inv[0] = conv(p[1] > p[0] ? 1.0 / (p[1] - p[0]) : 0.0);
          tt.inv[1] = A::zero();
        } else {
          tt.inv[0] = tt.inv[1] = A::zero();
        }
        double lo, hi;
        mf_support(ts.kind, p, &lo, &hi);
        // Clamped inputs never leave the range, so the support can be cut to it; evaluated ones
        // (InputPolicy::evaluate) can, and then need the term's whole support.
        if (io == 1 || spec.input_policy == InputPolicy::clamp || !A::kFloating) {
          lo = std::fmax(lo, v.min);
          hi = std::fmin(hi, v.max);
        }
        tt.lo = conv(lo);
        tt.hi = conv(hi);
        tt.sample_first = 0;
        tt.sample_last = -1;
        if (io == 1 && !mf_trapezoid(ts.kind) && mamdani) vt.curved = 1;
        (io == 0 ? t.in_terms : t.out_terms).push_back(tt);
        ++first;
      }
      (io == 0 ? t.inputs : t.outputs).push_back(vt);
    }
  }
  if (sampled) {
    // Grid per output: all outputs share N but not their ranges, so xs holds n_out * N values.
    t.xs.resize(static_cast<std::size_t>(n_out) * N);
    t.samples.resize(t.out_terms.size() * static_cast<std::size_t>(N));
    for (int o = 0; o < n_out; ++o) {
      const VariableSpec& v = spec.outputs[o];
      for (int i = 0; i < N; ++i) {
        const double x = spec.integration == Integration::matlab
                             ? (i == N - 1 ? v.max : v.min + i * ((v.max - v.min) / (N - 1)))
                             : v.min + (i + 0.5) * ((v.max - v.min) / N);
        t.xs[static_cast<std::size_t>(o) * N + i] = conv(x);
        for (std::size_t k = 0; k < v.terms.size(); ++k) {
          const int g = t.outputs[o].first_term + static_cast<int>(k);
          const double m = mf_eval(v.terms[k].kind, v.terms[k].params.data(), x);
          const S ms = conv(m);
          t.samples[static_cast<std::size_t>(g) * N + i] = ms;
          if (ms > A::zero()) {
            if (t.out_terms[g].sample_last < 0) t.out_terms[g].sample_first = i;
            t.out_terms[g].sample_last = i;
          }
        }
      }
    }
  }
  if (!mamdani) {
    t.coefs.assign(t.out_terms.size() * static_cast<std::size_t>(n_in + 1), A::zero());
    for (int o = 0; o < n_out; ++o)
      for (std::size_t k = 0; k < spec.outputs[o].terms.size(); ++k) {
        const TermSpec& ts = spec.outputs[o].terms[k];
        S* c = &t.coefs[static_cast<std::size_t>(t.outputs[o].first_term + k) * (n_in + 1)];
        if (ts.kind == Mf::constant)
          c[n_in] = conv(ts.params[0]);
        else
          for (int j = 0; j <= n_in; ++j) c[j] = conv(ts.params[j]);
      }
  }
  const int W = (n_rules + 63) / 64;
  t.masks.assign(static_cast<std::size_t>(n_in + static_cast<int>(t.in_terms.size())) * W, 0);
  for (int r = 0; r < n_rules; ++r) {
    const RuleSpec& rs = spec.rules[r];
    for (int i = 0; i < n_in; ++i) t.rule_ant.push_back(static_cast<std::int8_t>(rs.antecedent[i]));
    for (int o = 0; o < n_out; ++o) t.rule_con.push_back(static_cast<std::int8_t>(rs.consequent[o]));
    if (!rs.antecedent_hedge.empty() && t.rule_ant_hedge.empty())
      t.rule_ant_hedge.assign(static_cast<std::size_t>(n_rules) * n_in, 0);
    if (!rs.consequent_hedge.empty() && t.rule_con_hedge.empty())
      t.rule_con_hedge.assign(static_cast<std::size_t>(n_rules) * n_out, 0);
    for (int i = 0; i < static_cast<int>(rs.antecedent_hedge.size()); ++i)
      t.rule_ant_hedge[static_cast<std::size_t>(r) * n_in + i] =
          static_cast<std::uint8_t>(rs.antecedent_hedge[i]);
    for (int o = 0; o < static_cast<int>(rs.consequent_hedge.size()); ++o)
      t.rule_con_hedge[static_cast<std::size_t>(r) * n_out + o] =
          static_cast<std::uint8_t>(rs.consequent_hedge[o]);
    t.rule_weight.push_back(conv(rs.weight));
    t.rule_or.push_back(rs.use_or ? 1 : 0);
    bool always = rs.use_or;
    for (int a : rs.antecedent) always = always || a < 0;
    const std::uint64_t bit = std::uint64_t{1} << (r % 64);
    for (int i = 0; i < n_in; ++i) {
      const std::size_t base = static_cast<std::size_t>(i + t.inputs[i].first_term) * W;
      const int a = rs.antecedent[i];
      if (always || a == 0)
        t.masks[base + r / 64] |= bit;
      else
        t.masks[base + static_cast<std::size_t>(a) * W + r / 64] |= bit;
    }
  }
  SystemView<S>& v = sys.view_;
  v.type = spec.type;
  v.and_op = spec.and_op;
  v.or_op = spec.or_op;
  v.implication = spec.implication;
  v.aggregation = spec.aggregation;
  v.defuzz = spec.defuzz;
  v.integration = spec.integration;
  v.input_policy = spec.input_policy;
  v.n_in = n_in;
  v.n_out = n_out;
  v.n_rules = n_rules;
  v.resolution = N;
  v.mask_words = W;
  sys.rebind();
  return sys;
}

// ---- The paper's controllers.
struct BuiltinOptions {
  Preset preset = Preset::max_min;
  Defuzz defuzz = Defuzz::coa;
  Integration integration = Integration::matlab;
  int resolution = 101;
};

namespace detail {
inline VariableSpec seven_triangles(const char* name) {
  static const char* labels[7] = {"NB", "NM", "NS", "Z", "PS", "PM", "PB"};
  VariableSpec v;
  v.name = name;
  v.min = -1.0;
  v.max = 1.0;
  for (int k = 0; k < 7; ++k) {
    // Centres (k - 3) / 3; each foot is exactly the neighbour's centre. The end terms are
    // shoulders: their peak sits on the universe edge (inputs are clamped to it).
    const double b = (k - 3) / 3.0, a = k == 0 ? -1.0 : (k - 4) / 3.0, d = k == 6 ? 1.0 : (k - 2) / 3.0;
    v.terms.push_back({labels[k], Mf::trimf, {a, b, d}});
  }
  return v;
}
inline SystemSpec builtin_base(const char* name, const BuiltinOptions& opt) {
  SystemSpec s;
  s.name = name;
  s.apply(opt.preset);
  s.defuzz = opt.defuzz;
  s.integration = opt.integration;
  s.resolution = opt.resolution;
  return s;
}
}  // namespace detail

// Two inputs e, de and output u on [-1, 1], seven triangles NB..PB each, the 7 x 7 MacVicar-Whelan
// table: rule (i, j) -> u label clip(i + j, -3, 3) (labels indexed -3..3), max-min, COA.
inline SystemSpec pd_rule_base_spec(const BuiltinOptions& opt = {}) {
  SystemSpec s = detail::builtin_base("pd_rule_base", opt);
  s.inputs = {detail::seven_triangles("e"), detail::seven_triangles("de")};
  s.outputs = {detail::seven_triangles("u")};
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j) {
      const int k = i + j < -3 ? -3 : (i + j > 3 ? 3 : i + j);
      s.rules.push_back({{i + 4, j + 4}, {k + 4}, 1.0, false});
    }
  return s;
}
// The built-in rule bases clamp inputs to [-1, 1] (InputPolicy::clamp, the SystemSpec default):
// the controller feeds them saturated, normalised errors, and the end terms act as shoulders.
// One input e, output u, seven rules NB -> NB ... PB -> PB (the paper's "7 rules" variant).
inline SystemSpec single_input_rule_base_spec(const BuiltinOptions& opt = {}) {
  SystemSpec s = detail::builtin_base("single_input_rule_base", opt);
  s.inputs = {detail::seven_triangles("e")};
  s.outputs = {detail::seven_triangles("u")};
  for (int k = 1; k <= 7; ++k) s.rules.push_back({{k}, {k}, 1.0, false});
  return s;
}

template <class S>
Result<System<S>> pd_rule_base(const BuiltinOptions& opt) {
  return compile<S>(pd_rule_base_spec(opt));
}
template <class S>
Result<System<S>> single_input_rule_base(const BuiltinOptions& opt) {
  return compile<S>(single_input_rule_base_spec(opt));
}
// Default options (max-min, COA, matlab N = 101): always valid for double, float and Fixed.
template <class S>
System<S> pd_rule_base() {
  return std::move(pd_rule_base<S>(BuiltinOptions{}).value());
}
template <class S>
System<S> single_input_rule_base() {
  return std::move(single_input_rule_base<S>(BuiltinOptions{}).value());
}

}  // namespace fuzzyarm::fuzzy
