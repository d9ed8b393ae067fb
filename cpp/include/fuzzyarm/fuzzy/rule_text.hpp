// A rule in words, "if e is NB and de is not PS then u is NM [with 0.5]", read into a RuleSpec
// (SystemSpec::add_rule, declared in spec.hpp).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "fuzzyarm/core/result.hpp"
#include "fuzzyarm/fuzzy/system_spec.hpp"
#include "fuzzyarm/fuzzy/text.hpp"

namespace fuzzyarm::fuzzy {

inline Status SystemSpec::add_rule(const std::string& text) {
  const std::vector<std::string> w = detail::split_words(text);
  RuleSpec r;
  r.antecedent.assign(inputs.size(), 0);
  r.consequent.assign(outputs.size(), 0);
  std::size_t i = 0;
  if (w.empty() || w[0] != "if")
    return Error::make(ErrorKind::parse_error, "rule '", text.c_str(), "': must start with 'if'");
  ++i;
  int connective = -1;  // 0 and, 1 or
  bool in_consequent = false;
  while (i < w.size()) {
    if (w[i] == "with") {
      if (!in_consequent || i + 2 != w.size() || !detail::parse_double(w[i + 1], &r.weight))
        return Error::make(ErrorKind::parse_error, "rule '", text.c_str(),
                           "': 'with' must be followed by one weight at the end");
      break;
    }
    if (i + 2 >= w.size())
      return Error::make(ErrorKind::parse_error, "rule '", text.c_str(), "': incomplete clause '",
                         w[i].c_str(), "'");
    const std::string& var = w[i];
    if (w[i + 1] != "is")
      return Error::make(ErrorKind::parse_error, "rule '", text.c_str(), "': expected 'is' after '",
                         var.c_str(), "', got '", w[i + 1].c_str(), "'");
    std::size_t t = i + 2;
    bool neg = false;
    if (w[t] == "not") {
      neg = true;
      ++t;
      if (t >= w.size())
        return Error::make(ErrorKind::parse_error, "rule '", text.c_str(), "': missing term after 'not'");
    }
    // A hedge word before the term (Octave's four): "x is not very low".
    int hedge = 0;
    const VariableSpec* vs = nullptr;
    {
      const int vi = in_consequent ? find_output(var) : find_input(var);
      if (vi >= 0) vs = in_consequent ? &outputs[vi] : &inputs[vi];
    }
    // A word is a hedge when a word follows it and the variable has no term of that name.
    auto hedge_at = [&](std::size_t k, const char* word) {
      return k + 1 < w.size() && w[k] == word && !(vs && vs->find_term(w[k]) >= 0);
    };
    if (hedge_at(t, "very") && hedge_at(t + 1, "very")) {
      hedge = kHedgeVeryVery;
      t += 2;
    } else if (hedge_at(t, "very")) {
      hedge = kHedgeVery;
      ++t;
    } else if (hedge_at(t, "somewhat")) {
      hedge = kHedgeSomewhat;
      ++t;
    } else if (hedge_at(t, "extremely")) {
      hedge = kHedgeExtremely;
      ++t;
    }
    const std::string& term = w[t];
    auto pick = [&](const VariableSpec& v, const char* what, int* ti) -> Status {
      *ti = v.find_term(term);
      if (*ti < 0)
        return Error::make(ErrorKind::parse_error, "rule '", text.c_str(), "': ", what, " '", var.c_str(),
                           "' has no term '", term.c_str(), "'");
      if (const int n = v.count_term(term); n > 1)
        return Error::make(ErrorKind::parse_error, "rule '", text.c_str(), "': ", what, " '", var.c_str(),
                           "' has ", n, " terms named '", term.c_str(),
                           "', so the name does not say which: give the rule by term index (a rule row)");
      return Status::success();
    };
    if (!in_consequent) {
      const int vi = find_input(var);
      if (vi < 0)
        return Error::make(ErrorKind::parse_error, "rule '", text.c_str(), "': unknown input '", var.c_str(),
                           "'");
      int ti;
      if (Status st = pick(inputs[vi], "input", &ti); !st) return st;
      if (r.antecedent[vi] != 0)
        return Error::make(ErrorKind::parse_error, "rule '", text.c_str(), "': input '", var.c_str(),
                           "' appears twice");
      r.antecedent[vi] = neg ? -(ti + 1) : ti + 1;
      if (hedge) {
        r.antecedent_hedge.resize(inputs.size(), 0);
        r.antecedent_hedge[vi] = hedge;
      }
    } else {
      const int vo = find_output(var);
      if (vo < 0)
        return Error::make(ErrorKind::parse_error, "rule '", text.c_str(), "': unknown output '", var.c_str(),
                           "'");
      int ti;
      if (Status st = pick(outputs[vo], "output", &ti); !st) return st;
      if (r.consequent[vo] != 0)
        return Error::make(ErrorKind::parse_error, "rule '", text.c_str(), "': output '", var.c_str(),
                           "' appears twice");
      r.consequent[vo] = neg ? -(ti + 1) : ti + 1;
      if (hedge) {
        r.consequent_hedge.resize(outputs.size(), 0);
        r.consequent_hedge[vo] = hedge;
      }
    }
    i = t + 1;
    if (i >= w.size()) break;
    if (w[i] == "then") {
      if (in_consequent)
        return Error::make(ErrorKind::parse_error, "rule '", text.c_str(), "': second 'then'");
      in_consequent = true;
      ++i;
      continue;
    }
    if (w[i] == "with") continue;
    if (w[i] == "and" || w[i] == "or") {
      if (!in_consequent) {
        const int c = w[i] == "or" ? 1 : 0;
        if (connective >= 0 && connective != c)
          return Error::make(ErrorKind::parse_error, "rule '", text.c_str(),
                             "': mixes 'and' and 'or' (use one connective per rule)");
        connective = c;
      } else if (w[i] != "and") {
        return Error::make(ErrorKind::parse_error, "rule '", text.c_str(),
                           "': consequents are joined by 'and', got 'or'");
      }
      ++i;
      continue;
    }
    return Error::make(ErrorKind::parse_error, "rule '", text.c_str(), "': unexpected word '", w[i].c_str(),
                       "'");
  }
  if (!in_consequent) return Error::make(ErrorKind::parse_error, "rule '", text.c_str(), "': missing 'then'");
  r.use_or = connective == 1;
  rules.push_back(r);
  return Status::success();
}

}  // namespace fuzzyarm::fuzzy
