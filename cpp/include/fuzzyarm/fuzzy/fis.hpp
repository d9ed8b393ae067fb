// MATLAB .fis text files: parse_fis(text) -> SystemSpec, to_fis(spec) -> text (round trip exact:
// numbers are written in the shortest form that reads back exactly, as MATLAB writes them).
// Errors carry the line number.
// Operator names: MATLAB's (min, prod, max, probor, sum, centroid, bisector, mom, som, lom,
// wtaver, wtsum) and, for the others, the Octave toolkit's and fuzzylite's spelling
// (bounded_difference, drastic_product, einstein_product, hamacher_product, nilpotent_minimum,
// bounded_sum, drastic_sum, einstein_sum, hamacher_sum, nilpotent_maximum); COG (eq. 17, center of
// sums) is 'centerofsums'. Settings MATLAB has no key for (integration mode, resolution, output
// default, input policy) are stored in "%fuzzyarm" comment lines, which other readers ignore.
//
// The reader takes what MATLAB's and Octave's readfis take: keys in any order inside a section
// (MF lines too, placed by their number), spaces around '=', ':' and ',', single or double quotes,
// '%' and '#' comments (whole lines or after a value), CRLF line ends, and old-format parameter
// vectors padded with zeros to a common length (the leading parameters are used; nonzero extras
// are an error naming the line and the MF). A system read from a file evaluates out-of-range
// inputs as given (InputPolicy::evaluate, MATLAB's semantics) unless its file says otherwise.
#pragma once

#include <cctype>
#include <cmath>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "fuzzyarm/core/result.hpp"
#include "fuzzyarm/fuzzy/spec.hpp"
#include "fuzzyarm/fuzzy/text.hpp"

namespace fuzzyarm::fuzzy {

namespace detail {
// A number as MATLAB writes it: the shortest form that reads back exactly, without an exponent
// where plain digits do it (10, not 1e+01; 123456789; 0.0001), so that a file saved again stays
// as it was. Beyond those magnitudes the exponent form, as MATLAB's num2str (1e-05, 1e+20).
inline std::string fmt_num(double v) {
  const double a = std::fabs(v);
  const bool plain = a == 0.0 || (a >= 1e-4 && a < 1e17);  // %.17g writes these without exponent
  char buf[40];
  for (int p = 1; p <= 17; ++p) {
    std::snprintf(buf, sizeof buf, "%.*g", p, v);
    if (std::strtod(buf, nullptr) == v && (!plain || !std::strchr(buf, 'e'))) return buf;
  }
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
// An MF value: 'name' : 'type' , [params] (spaces anywhere between the parts, comma optional).
inline bool parse_mf_value(const std::string& v, std::string* name, std::string* kind, std::string* params) {
  std::size_t i = 0;
  if (!read_quoted(v, &i, name) || !read_char(v, &i, ':') || !read_quoted(v, &i, kind)) return false;
  read_char(v, &i, ',');
  skip_space(v, &i);
  *params = v.substr(i);
  return true;
}
// Numeric fields as old MATLAB files write them: numbers, or simple expressions of numbers, pi,
// + - * / and parentheses (Range=[-pi/4 pi/4]); nothing else is evaluated. Inside a vector,
// elements are separated by spaces or commas, and MATLAB's rule splits "1 -2" in two elements
// but reads "1 - 2" as one (a sign after a space starts an element unless a space follows it).
class ExprReader {
 public:
  explicit ExprReader(const std::string& s) : s_(s) {}
  std::size_t pos() const { return i_; }
  bool at_end() {
    skip();
    return i_ >= s_.size();
  }
  // One expression at the current position; in a vector, stops before the next element.
  bool expr(double* v, bool in_vector) {
    if (!term(v)) return false;
    for (;;) {
      const std::size_t save = i_;
      const bool spaced = skip();
      if (i_ >= s_.size() || (s_[i_] != '+' && s_[i_] != '-')) {
        i_ = save;
        return true;
      }
      // "a -b" in a vector: two elements.
      if (in_vector && spaced && i_ + 1 < s_.size() && s_[i_ + 1] != ' ' && s_[i_ + 1] != '\t') {
        i_ = save;
        return true;
      }
      const char op = s_[i_++];
      double r;
      if (!term(&r)) return false;
      *v = op == '+' ? *v + r : *v - r;
    }
  }
  // Skips spaces and tabs; whether there were any.
  bool skip() {
    const std::size_t a = i_;
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t')) ++i_;
    return i_ > a;
  }
  bool separator() {
    skip();
    if (i_ < s_.size() && s_[i_] == ',') {
      ++i_;
      return true;
    }
    return false;
  }

 private:
  bool term(double* v) {
    if (!unary(v)) return false;
    for (;;) {
      const std::size_t save = i_;
      skip();
      if (i_ >= s_.size() || (s_[i_] != '*' && s_[i_] != '/')) {
        i_ = save;
        return true;
      }
      const char op = s_[i_++];
      double r;
      if (!unary(&r)) return false;
      *v = op == '*' ? *v * r : *v / r;
    }
  }
  bool unary(double* v) {
    skip();
    bool negate = false;
    while (i_ < s_.size() && (s_[i_] == '-' || s_[i_] == '+')) {  // a loop: no recursion per sign
      negate = negate != (s_[i_] == '-');
      ++i_;
      skip();
    }
    if (!primary(v)) return false;
    if (negate) *v = -*v;
    return true;
  }
  bool primary(double* v) {
    skip();
    if (i_ >= s_.size()) return false;
    if (s_[i_] == '(') {
      // Nesting is bounded, so a file of '(' cannot exhaust the stack.
      if (++depth_ > kMaxDepth) return false;
      ++i_;
      if (!expr(v, false)) return false;
      skip();
      if (i_ >= s_.size() || s_[i_] != ')') return false;
      ++i_;
      --depth_;
      return true;
    }
    if (s_.compare(i_, 2, "pi") == 0 &&
        (i_ + 2 >= s_.size() || !std::isalnum(static_cast<unsigned char>(s_[i_ + 2])))) {
      i_ += 2;
      *v = 3.14159265358979323846;
      return true;
    }
    // A number as strtod reads it (as before: inf and nan too, which validation then refuses).
    const char* start = s_.c_str() + i_;
    char* end = nullptr;
    *v = std::strtod(start, &end);
    if (end == start) return false;
    i_ += static_cast<std::size_t>(end - start);
    return true;
  }
  static constexpr int kMaxDepth = 32;
  const std::string& s_;
  std::size_t i_ = 0;
  int depth_ = 0;
};
// A scalar numeric field: a number or a simple expression (see ExprReader).
inline bool parse_number(const std::string& text, double* v) {
  const std::string t = trim(text);
  ExprReader r(t);
  return !t.empty() && r.expr(v, false) && r.at_end();
}
inline bool parse_vector(const std::string& v, std::vector<double>* out) {
  std::string s = trim(v);
  if (s.size() < 2 || s.front() != '[' || s.back() != ']') return false;
  out->clear();
  const std::string body = s.substr(1, s.size() - 2);
  ExprReader r(body);
  while (!r.at_end()) {
    double d;
    if (!r.expr(&d, true)) return false;
    out->push_back(d);
    // The next element needs a separator: a comma, or the space MATLAB splits at.
    const std::size_t before = r.pos();
    const bool comma = r.separator();
    if (!comma && r.pos() == before && !r.at_end()) return false;
  }
  return true;
}
// A rule entry: a term index k (negative: NOT), or Octave's k.dd with the hedge code dd (the
// fraction in hundredths, rounded as Octave does: power dd / 10). Returns nullptr or what is wrong.
inline const char* parse_rule_entry(const std::string& w, int* k, int* hedge) {
  double d;
  if (!parse_double(w, &d) || !(d >= -2147483648.0 && d <= 2147483647.0))
    return "is not a term index (an integer, or Octave's index.hedge such as 1.3)";
  *hedge = 0;
  if (d == std::trunc(d)) {
    *k = static_cast<int>(d);
    return nullptr;
  }
  const double a = std::fabs(d), index = std::trunc(a);
  const double code = std::round(100 * (a - index));
  if (index == 0) return "has a hedge but no term index";
  if (code >= 100) return "has a hedge fraction that rounds to 1.00 (two digits: .01 to .99)";
  *k = static_cast<int>(d < 0 ? -index : index);
  *hedge = static_cast<int>(code);
  return nullptr;
}
// The entry as Octave writes it: k, or k.dd without a trailing zero (1.3, -2.05).
inline std::string rule_entry(int k, int hedge) {
  std::string o = std::to_string(k);
  if (hedge > 0 && hedge <= kMaxHedgeCode) {  // validate() keeps codes in [0, 99]
    o += '.';
    o += static_cast<char>('0' + hedge / 10);
    if (hedge % 10) o += static_cast<char>('0' + hedge % 10);
  }
  return o;
}
inline bool parse_int(const std::string& s, int* v) {
  double d;
  // Range-check before converting: casting an out-of-range double to int is undefined
  // (found by the libFuzzer harness, tests/fuzz/corpus/fis/crash_parse_int_*).
  if (!parse_double(trim(s), &d) || !(d >= -2147483648.0 && d <= 2147483647.0) || d != std::trunc(d))
    return false;
  *v = static_cast<int>(d);
  return true;
}
// The names MATLAB writes, else the Octave toolkit's / fuzzylite's.
inline const char* fis_name(AndOp v) {
  constexpr const char* n[] = {"min",
                               "prod",
                               "bounded_difference",
                               "drastic_product",
                               "einstein_product",
                               "hamacher_product",
                               "nilpotent_minimum"};
  return n[static_cast<int>(v)];
}
inline const char* fis_name(OrOp v) {
  constexpr const char* n[] = {"max",          "probor",       "bounded_sum",      "drastic_sum",
                               "einstein_sum", "hamacher_sum", "nilpotent_maximum"};
  return n[static_cast<int>(v)];
}
inline const char* fis_name(Implication v) {
  constexpr const char* n[] = {"min",
                               "prod",
                               "bounded_difference",
                               "drastic_product",
                               "kleene_dienes",
                               "einstein_product",
                               "hamacher_product",
                               "nilpotent_minimum"};
  return n[static_cast<int>(v)];
}
inline const char* fis_name(Aggregation v) {
  constexpr const char* n[] = {"max", "sum",          "bounded_sum",  "probor",           "drastic_sum",
                               "min", "einstein_sum", "hamacher_sum", "nilpotent_maximum"};
  return n[static_cast<int>(v)];
}
inline const char* fis_name(Defuzz v) {
  constexpr const char* n[] = {"centerofsums", "centroid", "bisector", "mom",
                               "som",          "lom",      "wtaver",   "wtsum"};
  return n[static_cast<int>(v)];
}
}  // namespace detail

inline std::string to_fis(const SystemSpec& s) {
  using detail::fmt_num;
  std::string o;
  o += "[System]\nName='" + s.name + "'\nType='" + name_of(s.type) + "'\nVersion=2.0\n";
  o += "NumInputs=" + std::to_string(s.inputs.size()) + "\nNumOutputs=" + std::to_string(s.outputs.size()) +
       "\nNumRules=" + std::to_string(s.rules.size()) + "\n";
  o += std::string("AndMethod='") + detail::fis_name(s.and_op) + "'\nOrMethod='" + detail::fis_name(s.or_op) +
       "'\nImpMethod='" + detail::fis_name(s.implication) + "'\nAggMethod='" +
       detail::fis_name(s.aggregation) + "'\nDefuzzMethod='" + detail::fis_name(s.defuzz) + "'\n";
  // Only what differs from MATLAB's evaluation is written, so a MATLAB file read and written
  // again is unchanged: a file without these lines integrates as MATLAB does (101 points, both
  // ends) and evaluates out-of-range inputs as given.
  if (s.integration != Integration::matlab)
    o += std::string("%fuzzyarm Integration='") + name_of(s.integration) + "'\n";
  if (s.resolution != 101) o += "%fuzzyarm Resolution=" + std::to_string(s.resolution) + "\n";
  if (s.input_policy == InputPolicy::clamp) o += "%fuzzyarm InputPolicy='clamp'\n";
  for (int io = 0; io < 2; ++io) {
    const auto& vars = io == 0 ? s.inputs : s.outputs;
    for (std::size_t v = 0; v < vars.size(); ++v) {
      const VariableSpec& var = vars[v];
      o += std::string("\n[") + (io == 0 ? "Input" : "Output") + std::to_string(v + 1) + "]\nName='" +
           var.name + "'\n";
      o += "Range=[" + fmt_num(var.min) + " " + fmt_num(var.max) +
           "]\nNumMFs=" + std::to_string(var.terms.size()) + "\n";
      for (std::size_t t = 0; t < var.terms.size(); ++t) {
        const TermSpec& term = var.terms[t];
        o += "MF" + std::to_string(t + 1) + "='" + term.name + "':'" + mf_name(term.kind) + "',[";
        for (std::size_t k = 0; k < term.params.size(); ++k) o += (k ? " " : "") + fmt_num(term.params[k]);
        o += "]\n";
      }
      if (io == 1 && !std::isnan(var.default_value))
        o += "%fuzzyarm Default=" + fmt_num(var.default_value) + "\n";
    }
  }
  o += "\n[Rules]\n";
  for (const RuleSpec& r : s.rules) {
    for (std::size_t i = 0; i < r.antecedent.size(); ++i)
      o += (i ? " " : "") + detail::rule_entry(r.antecedent[i], r.ant_hedge(i));
    o += ",";
    for (std::size_t c = 0; c < r.consequent.size(); ++c)
      o += " " + detail::rule_entry(r.consequent[c], r.con_hedge(c));
    o += " (" + fmt_num(r.weight) + ") : " + (r.use_or ? "2" : "1") + "\n";
  }
  return o;
}

namespace detail {
// An MF line read but not yet checked: its checks need the system type and NumInputs, which
// may come later in [System] (any key order).
struct PendingMf {
  int line, io, var, index;  // index: the k of "MFk", 1-based
  TermSpec term;
};
// Old MATLAB files pad every parameter vector with zeros to one length: keep the leading
// parameters, refuse nonzero extras (they would be silently ignored otherwise).
inline Status unpad(const PendingMf& mf, const VariableSpec& var, int n_in, TermSpec* t) {
  const int np = mf_param_count(t->kind, n_in);
  if (static_cast<int>(t->params.size()) <= np) return Status::success();
  for (std::size_t k = static_cast<std::size_t>(np); k < t->params.size(); ++k)
    if (t->params[k] != 0.0) {
      Error e = Error::make(ErrorKind::size_mismatch, mf.io ? "output '" : "input '", var.name.c_str(),
                            "' MF", mf.index, " '", t->name.c_str(), "' (", mf_name(t->kind), ") has ",
                            static_cast<int>(t->params.size()), " parameters [");
      for (std::size_t j = 0; j < t->params.size(); ++j) {
        if (j) e.append(' ');
        e.append(t->params[j]);
      }
      e.append("], needs ");
      e.append(np);
      e.append(": extra parameters must be 0 (old-format padding)");
      return e;
    }
  t->params.resize(static_cast<std::size_t>(np));
  return Status::success();
}
}  // namespace detail

inline Result<SystemSpec> parse_fis(const std::string& text) {
  SystemSpec s;
  s.name.clear();
  s.input_policy = InputPolicy::evaluate;  // MATLAB's semantics unless the file says clamp
  enum class Sec { none, system, input, output, rules } sec = Sec::none;
  int cur = -1, num_in = -1, num_out = -1, num_rules = -1;
  std::vector<int> num_mfs_in, num_mfs_out;
  std::vector<detail::PendingMf> mfs;
  std::vector<int> rule_lines, empty_range_lines;
  int line_no = 0;
  std::size_t pos = 0;
  // A line that cannot be read is a parse error; a value the engine cannot hold keeps its kind.
  auto err_as = [&](ErrorKind kind, auto... parts) {
    return Error::make(kind, "line ", line_no, ": ", parts...);
  };
  auto err = [&](auto... parts) { return err_as(ErrorKind::parse_error, parts...); };
  while (pos <= text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    std::string line = detail::trim(text.substr(pos, nl - pos));
    pos = nl + 1;
    ++line_no;
    bool ext = false;
    if (line.rfind("%fuzzyarm", 0) == 0) {
      ext = true;
      line = detail::trim(line.substr(9));
    } else
      line = detail::strip_comment(line);
    if (line.empty()) continue;
    if (!ext && line.front() == '[' && line.back() == ']') {
      const std::string name = detail::trim(line.substr(1, line.size() - 2));
      if (name == "System")
        sec = Sec::system;
      else if (name == "Rules") {
        sec = Sec::rules;
        if (num_in < 0 || num_out < 0) return err("[Rules] before NumInputs/NumOutputs in [System]");
      } else if (name.rfind("Input", 0) == 0 || name.rfind("Output", 0) == 0) {
        const bool in = name[0] == 'I';
        int k;
        if (!detail::parse_int(name.substr(in ? 5 : 6), &k))
          return err("bad section name [", name.c_str(), "]");
        auto& vars = in ? s.inputs : s.outputs;
        if (k != static_cast<int>(vars.size()) + 1)
          return err("section [", name.c_str(), "] out of order (expected ",
                     static_cast<int>(vars.size()) + 1, ")");
        if (k > (in ? kMaxInputs : kMaxOutputs))
          return err_as(ErrorKind::limit_exceeded, "section [", name.c_str(), "]: at most ",
                        in ? kMaxInputs : kMaxOutputs, in ? " inputs" : " outputs");
        vars.emplace_back();
        vars.back().name.clear();
        (in ? num_mfs_in : num_mfs_out).push_back(-1);
        sec = in ? Sec::input : Sec::output;
        cur = k - 1;
      } else {
        return err("unknown section [", name.c_str(), "]");
      }
      continue;
    }
    if (sec == Sec::rules && !ext) {
      // "a1 ... an, c1 ... cm (w) : k"
      const std::size_t comma = line.find(','), lp = line.find('('), rp = line.find(')'),
                        colon = line.find(':');
      if (comma == std::string::npos || lp == std::string::npos || rp == std::string::npos ||
          colon == std::string::npos || !(comma < lp && lp < rp && rp < colon))
        return err("rule must look like '1 2, 3 (1) : 1', got '", line.c_str(), "'");
      RuleSpec r;
      std::vector<int> ant_hedge, con_hedge;
      bool hedged = false;
      for (const std::string& w : detail::split_words(line.substr(0, comma))) {
        int k, h;
        if (const char* why = detail::parse_rule_entry(w, &k, &h))
          return err("rule antecedent '", w.c_str(), "' ", why);
        r.antecedent.push_back(k);
        ant_hedge.push_back(h);
        hedged = hedged || h != 0;
      }
      for (const std::string& w : detail::split_words(line.substr(comma + 1, lp - comma - 1))) {
        int k, h;
        if (const char* why = detail::parse_rule_entry(w, &k, &h))
          return err("rule consequent '", w.c_str(), "' ", why);
        r.consequent.push_back(k);
        con_hedge.push_back(h);
        hedged = hedged || h != 0;
      }
      if (hedged) {  // kept only when used, so a file without hedges reads as before
        r.antecedent_hedge = std::move(ant_hedge);
        r.consequent_hedge = std::move(con_hedge);
        for (int io = 0; io < 2; ++io) {
          std::vector<int>& h = io ? r.consequent_hedge : r.antecedent_hedge;
          bool any = false;
          for (int c : h) any = any || c != 0;
          if (!any) h.clear();
        }
      }
      if (!detail::parse_number(line.substr(lp + 1, rp - lp - 1), &r.weight))
        return err("rule weight '", line.substr(lp + 1, rp - lp - 1).c_str(), "' is not a number");
      int c;
      if (!detail::parse_int(line.substr(colon + 1), &c) || (c != 1 && c != 2))
        return err("rule connective must be 1 (and) or 2 (or), got '",
                   detail::trim(line.substr(colon + 1)).c_str(), "'");
      r.use_or = c == 2;
      if (static_cast<int>(r.antecedent.size()) != num_in)
        return err("rule has ", static_cast<int>(r.antecedent.size()), " antecedent indices, NumInputs is ",
                   num_in);
      if (static_cast<int>(r.consequent.size()) != num_out)
        return err("rule has ", static_cast<int>(r.consequent.size()), " consequent indices, NumOutputs is ",
                   num_out);
      // Term indices are checked at the end (MF lines may follow in any order); bound them here
      // so the int8 rule tables cannot overflow.
      for (int k : r.antecedent)
        if (k < -kMaxTerms || k > kMaxTerms)
          return err("rule input index ", k, " out of range [-", kMaxTerms, ", ", kMaxTerms, "]");
      for (int k : r.consequent)
        if (k < -kMaxTerms || k > kMaxTerms)
          return err("rule output index ", k, " out of range [-", kMaxTerms, ", ", kMaxTerms, "]");
      if (!std::isfinite(r.weight) || r.weight < 0 || r.weight > 1)
        return err("rule weight ", r.weight, " not in [0, 1]");
      s.rules.push_back(r);
      rule_lines.push_back(line_no);
      if (static_cast<int>(s.rules.size()) > kMaxRules)
        return err_as(ErrorKind::limit_exceeded, "more than ", kMaxRules,
                      " rules (FUZZYARM_FUZZY_MAX_RULES)");
      continue;
    }
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos) return err("expected key=value, got '", line.c_str(), "'");
    const std::string key = detail::trim(line.substr(0, eq)), val = detail::trim(line.substr(eq + 1));
    std::string str;
    const bool quoted = detail::unquote(val, &str);
    if (sec == Sec::system) {
      if (key == "Name") {
        if (!quoted) return err("Name must be quoted");
        s.name = str;
      } else if (key == "Type") {
        if (!quoted || !parse_name(str.c_str(), &s.type))
          return err("unknown Type ", val.c_str(), " (mamdani or sugeno)");
      } else if (key == "Version") {
      } else if (key == "NumInputs") {
        if (!detail::parse_int(val, &num_in) || num_in < 1)
          return err("NumInputs '", val.c_str(), "' is not a positive integer");
        // Checked here, before anything is sized by it (a libFuzzer input asked for 35 million inputs).
        if (num_in > kMaxInputs)
          return err_as(ErrorKind::limit_exceeded, "NumInputs is ", num_in, "; the engine supports at most ",
                        kMaxInputs, " (FUZZYARM_FUZZY_MAX_INPUTS)");
      } else if (key == "NumOutputs") {
        if (!detail::parse_int(val, &num_out) || num_out < 1)
          return err("NumOutputs '", val.c_str(), "' is not a positive integer");
        if (num_out > kMaxOutputs)
          return err_as(ErrorKind::limit_exceeded, "NumOutputs is ", num_out,
                        "; the engine supports at most ", kMaxOutputs, " (FUZZYARM_FUZZY_MAX_OUTPUTS)");
      } else if (key == "NumRules") {
        if (!detail::parse_int(val, &num_rules) || num_rules < 0)
          return err("NumRules '", val.c_str(), "' is not an integer >= 0");
      } else if (key == "AndMethod") {
        if (!quoted || !parse_name(str.c_str(), &s.and_op))
          return err("unknown AndMethod ", val.c_str(),
                     " (min, prod, bounded_difference, drastic_product, einstein_product, hamacher_product, "
                     "nilpotent_minimum)");
      } else if (key == "OrMethod") {
        if (!quoted || !parse_name(str.c_str(), &s.or_op))
          return err(
              "unknown OrMethod ", val.c_str(),
              " (max, probor, bounded_sum, drastic_sum, einstein_sum, hamacher_sum, nilpotent_maximum)");
      } else if (key == "ImpMethod") {
        if (!quoted || !parse_name(str.c_str(), &s.implication))
          return err("unknown ImpMethod ", val.c_str());
      } else if (key == "AggMethod") {
        if (!quoted || !parse_name(str.c_str(), &s.aggregation))
          return err("unknown AggMethod ", val.c_str());
      } else if (key == "DefuzzMethod") {
        if (!quoted || !parse_name(str.c_str(), &s.defuzz)) return err("unknown DefuzzMethod ", val.c_str());
      } else if (key == "Integration") {
        if (!quoted || !parse_name(str.c_str(), &s.integration))
          return err("unknown Integration ", val.c_str(), " (matlab, midpoint, exact)");
      } else if (key == "Resolution") {
        if (!detail::parse_int(val, &s.resolution))
          return err("Resolution '", val.c_str(), "' is not an integer");
      } else if (key == "InputPolicy" && ext) {
        if (!quoted || !parse_name(str.c_str(), &s.input_policy))
          return err("unknown InputPolicy ", val.c_str(), " (clamp, evaluate)");
      } else if (!ext)
        return err("unknown [System] key '", key.c_str(), "'");
    } else if (sec == Sec::input || sec == Sec::output) {
      const bool in = sec == Sec::input;
      VariableSpec& var = (in ? s.inputs : s.outputs)[cur];
      int& nmf = (in ? num_mfs_in : num_mfs_out)[cur];
      if (key == "Name") {
        if (!quoted) return err("Name must be quoted");
        var.name = str;
      } else if (key == "Range") {
        std::vector<double> r;
        if (!detail::parse_vector(val, &r) || r.size() != 2)
          return err("Range must be [min max], got ", val.c_str());
        var.min = r[0];
        var.max = r[1];
        // An output may have an empty range [a a] if the system is Sugeno (known at the end).
        if (!(in ? var.min < var.max : var.min <= var.max))
          return err("Range [", var.min, " ", var.max, "] is empty: need min < max");
        if (!in && var.min == var.max) empty_range_lines.push_back(line_no);
      } else if (key == "NumMFs") {
        if (!detail::parse_int(val, &nmf) || nmf < 0)
          return err("NumMFs '", val.c_str(), "' is not an integer");
        if (nmf > kMaxTerms)
          return err_as(ErrorKind::limit_exceeded, "NumMFs is ", nmf, "; at most ", kMaxTerms,
                        " (FUZZYARM_FUZZY_MAX_TERMS)");
      } else if (key == "Default" && ext) {
        if (!detail::parse_number(val, &var.default_value))
          return err("Default '", val.c_str(), "' is not a number");
      } else if (key.rfind("MF", 0) == 0) {
        int k;
        if (!detail::parse_int(key.substr(2), &k) || k < 1 || k > kMaxTerms)
          return err("membership function key '", key.c_str(), "' is not MF1 ... MF", kMaxTerms);
        for (const detail::PendingMf& m : mfs)
          if (m.io == (in ? 0 : 1) && m.var == cur && m.index == k)
            return err("membership function ", key.c_str(), " appears twice (first on line ", m.line, ")");
        detail::PendingMf mf{line_no, in ? 0 : 1, cur, k, {}};
        std::string kind, params;
        if (!detail::parse_mf_value(val, &mf.term.name, &kind, &params))
          return err("membership function must look like 'name':'trimf',[a b c], got ", val.c_str());
        if (!mf_from_name(kind.c_str(), &mf.term.kind))
          return err("unknown membership function type '", kind.c_str(), "'");
        if (!detail::parse_vector(params, &mf.term.params))
          return err("parameters of '", mf.term.name.c_str(), "' must be [numbers], got ", params.c_str());
        mfs.push_back(std::move(mf));
      } else if (!ext)
        return err("unknown key '", key.c_str(), "'");
    } else {
      return err("key '", key.c_str(), "' outside a section");
    }
  }
  if (!empty_range_lines.empty() && s.type != FisType::sugeno) {
    line_no = empty_range_lines.front();
    return err("Range is empty: need min < max (only a Sugeno output may have an empty range)");
  }
  line_no = 0;
  if (num_in < 0 || num_out < 0)
    return Error::make(ErrorKind::parse_error, "file has no [System] section with NumInputs and NumOutputs");
  if (static_cast<int>(s.inputs.size()) != num_in)
    return Error::make(ErrorKind::parse_error, "NumInputs is ", num_in, " but the file has ",
                       static_cast<int>(s.inputs.size()), " [Input] sections");
  if (static_cast<int>(s.outputs.size()) != num_out)
    return Error::make(ErrorKind::parse_error, "NumOutputs is ", num_out, " but the file has ",
                       static_cast<int>(s.outputs.size()), " [Output] sections");
  // Place the MF lines by their number, then check them with the final type and NumInputs.
  for (int io = 0; io < 2; ++io)
    for (std::size_t v = 0; v < (io ? s.outputs : s.inputs).size(); ++v) {
      VariableSpec& var = (io ? s.outputs : s.inputs)[v];
      int count = 0;
      for (const detail::PendingMf& m : mfs) count += m.io == io && m.var == static_cast<int>(v);
      var.terms.resize(static_cast<std::size_t>(count));
      for (const detail::PendingMf& m : mfs) {
        if (m.io != io || m.var != static_cast<int>(v)) continue;
        line_no = m.line;
        if (m.index > count)
          return err(io ? "output '" : "input '", var.name.c_str(), "' has ", count,
                     " MF lines but one is MF", m.index);
        TermSpec t = m.term;
        if (Status st = detail::unpad(m, var, num_in, &t); !st)
          return err_as(st.error().kind(), st.error().message());
        SystemSpec probe;
        probe.type = s.type;
        probe.inputs.resize(static_cast<std::size_t>(num_in));
        if (Status st = validate_term(probe, io == 1, var, t); !st)
          return err_as(st.error().kind(), st.error().message());
        var.terms[static_cast<std::size_t>(m.index - 1)] = std::move(t);
      }
      line_no = 0;
      const int n = (io ? num_mfs_out : num_mfs_in)[v];
      if (n >= 0 && n != count)
        return Error::make(ErrorKind::parse_error, io ? "output '" : "input '", var.name.c_str(),
                           "' NumMFs is ", n, " but ", count, " MF lines follow");
    }
  for (std::size_t r = 0; r < s.rules.size(); ++r)
    for (int io = 0; io < 2; ++io) {
      const auto& idx = io ? s.rules[r].consequent : s.rules[r].antecedent;
      for (std::size_t i = 0; i < idx.size(); ++i) {
        const int nt = static_cast<int>((io ? s.outputs : s.inputs)[i].terms.size());
        line_no = rule_lines[r];
        if (nt == 0 && idx[i] != 0)
          return err("rule ", io ? "output " : "input ", static_cast<int>(i + 1), " index ", idx[i], ": ",
                     io ? "output '" : "input '", (io ? s.outputs : s.inputs)[i].name.c_str(),
                     "' has no terms (NumMFs=0), so no rule can use it");
        if (idx[i] < -nt || idx[i] > nt)
          return err("rule ", io ? "output " : "input ", static_cast<int>(i + 1), " index ", idx[i],
                     " out of range [-", nt, ", ", nt, "]");
      }
    }
  line_no = 0;
  if (num_rules >= 0 && num_rules != static_cast<int>(s.rules.size()))
    return Error::make(ErrorKind::parse_error, "NumRules is ", num_rules, " but [Rules] has ",
                       static_cast<int>(s.rules.size()), " rules");
  if (Status st = validate(s); !st) return st.error();
  return s;
}

}  // namespace fuzzyarm::fuzzy
