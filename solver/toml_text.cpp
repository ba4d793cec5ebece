// The text side of the TOML reading layer: numbers and strings as TOML writes them, one-line
// messages, what a value is, and spelling suggestions.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>

#include "solver/toml_reader.hpp"

namespace slamsph::toml_reader {
namespace {

std::string error_text(const std::string& file, const std::string& key, const std::string& msg) {
  std::string s = file;
  if (!key.empty()) s += ": " + key;
  return s + ": " + msg;
}

// Optimal-string-alignment distance (Levenshtein plus adjacent transpositions).
std::size_t edit_distance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

InputError::InputError(std::string file, std::string key, std::string message)
    : std::runtime_error(error_text(file, key, message)),
      file_(std::move(file)),
      key_(std::move(key)),
      message_(std::move(message)) {}

std::string format_double(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, res.ptr);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

std::string show(double v) {
  std::string s = format_double(v);
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  return s;
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\t': out += "\\t"; break;
      case '\n': out += "\\n"; break;
      case '\f': out += "\\f"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::string flatten(const std::string& msg) {
  std::istringstream in(msg);
  std::string line, out;
  while (std::getline(in, line)) {
    line = trim(line);
    if (line.empty() || line == "|" || line == "...") continue;
    if (line.rfind("-->", 0) == 0) continue;  // " --> file": the file is already in the prefix
    if (line.rfind("[error]", 0) == 0) line = trim(line.substr(7));
    if (!out.empty()) out += ' ';
    out += line;
  }
  // One line, with runs of blanks (caret alignment, now meaningless) collapsed.
  std::string flat;
  for (char c : out) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    if (c == ' ' && !flat.empty() && flat.back() == ' ') continue;
    flat += c;
  }
  return flat;
}

std::string describe(const Value& v) {
  switch (v.type()) {
    case toml::value_t::boolean:
      return std::string("a boolean (") + (v.as_boolean() ? "true" : "false") + ")";
    case toml::value_t::integer: return "an integer (" + std::to_string(v.as_integer()) + ")";
    case toml::value_t::floating:
      return "a floating-point number (" + format_double(v.as_floating()) + ")";
    case toml::value_t::string: return "a string (" + quote(v.as_string().str) + ")";
    case toml::value_t::array: return "an array";
    case toml::value_t::table: return "a table";
    case toml::value_t::offset_datetime:
    case toml::value_t::local_datetime:
    case toml::value_t::local_date:
    case toml::value_t::local_time: return "a date/time";
    case toml::value_t::empty: break;
  }
  return "an empty value";
}

std::optional<std::string> closest(const std::string& key, const std::vector<std::string>& known) {
  std::optional<std::string> best;
  std::size_t best_d = SIZE_MAX;
  const std::string lk = lower(key);
  for (const auto& k : known) {
    const std::size_t d = edit_distance(lk, lower(k));
    const std::size_t limit = std::min(key.size(), k.size()) >= 5 ? 2 : 1;
    if (d <= limit && d < best_d) best = k, best_d = d;
  }
  return best;
}

}  // namespace slamsph::toml_reader
