// Text helpers of the two readers of fuzzy-system text: the .fis parser (fis.hpp) and the rule
// parser (rule_text.hpp). Host side, configuration time (they allocate).
#pragma once

#include <cstddef>
#include <cstdlib>
#include <string>
#include <vector>

namespace fuzzyarm::fuzzy::detail {

inline std::vector<std::string> split_words(const std::string& s) {
  std::vector<std::string> w;
  std::string cur;
  for (char c : s) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ',') {
      if (!cur.empty()) {
        w.push_back(cur);
        cur.clear();
      }
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) w.push_back(cur);
  return w;
}
inline bool parse_double(const std::string& s, double* v) {
  if (s.empty()) return false;
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return end && *end == '\0';
}
inline std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t' || s[a] == '\r')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r')) --b;
  return s.substr(a, b - a);
}
inline bool is_quote(char c) {
  return c == '\'' || c == '"';
}
// A quoted value; quotes of either kind inside are refused (the writer uses single quotes, and
// MATLAB has no escape for them).
inline bool unquote(const std::string& v, std::string* out) {
  if (v.size() >= 2 && is_quote(v.front()) && v.back() == v.front() &&
      v.find_first_of("'\"", 1) == v.size() - 1) {
    *out = v.substr(1, v.size() - 2);
    return true;
  }
  return false;
}
// Cuts a '%' or '#' comment that starts outside quotes.
inline std::string strip_comment(const std::string& line) {
  char q = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (q) {
      if (c == q) q = 0;
    } else if (is_quote(c))
      q = c;
    else if (c == '%' || c == '#')
      return trim(line.substr(0, i));
  }
  return line;
}
inline void skip_space(const std::string& v, std::size_t* i) {
  while (*i < v.size() && (v[*i] == ' ' || v[*i] == '\t')) ++*i;
}
// Reads a quoted string at *i (after spaces), either quote style.
inline bool read_quoted(const std::string& v, std::size_t* i, std::string* out) {
  skip_space(v, i);
  if (*i >= v.size() || !is_quote(v[*i])) return false;
  const std::size_t end = v.find_first_of("'\"", *i + 1);
  if (end == std::string::npos || v[end] != v[*i]) return false;
  *out = v.substr(*i + 1, end - *i - 1);
  *i = end + 1;
  return true;
}
inline bool read_char(const std::string& v, std::size_t* i, char c) {
  skip_space(v, i);
  if (*i >= v.size() || v[*i] != c) return false;
  ++*i;
  return true;
}

}  // namespace fuzzyarm::fuzzy::detail
