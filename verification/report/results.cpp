#include "verification/report/results.hpp"

#include "verification/report/report_parts.hpp"

#include <fmt/format.h>
#include <toml.hpp>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string_view>

namespace slamsph::verification {
namespace {

namespace fs = std::filesystem;
using report_parts::check_suite_name;
using report_parts::create_directory;
using report_parts::write_file_atomically;

// ---------------------------------------------------------------------------------------------
// TOML writing (by hand, so that doubles and strings are written exactly as intended)

bool valid_utf8(std::string_view s) {
  std::size_t i = 0;
  const std::size_t n = s.size();
  while (i < n) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    std::uint32_t cp = 0;
    if ((c & 0xE0) == 0xC0) {
      len = 2;
      cp = c & 0x1Fu;
    } else if ((c & 0xF0) == 0xE0) {
      len = 3;
      cp = c & 0x0Fu;
    } else if ((c & 0xF8) == 0xF0) {
      len = 4;
      cp = c & 0x07u;
    } else {
      return false;
    }
    if (i + len > n) return false;
    for (std::size_t k = 1; k < len; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (cc & 0x3Fu);
    }
    static constexpr std::array<std::uint32_t, 5> min_for_length = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < min_for_length[len] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += len;
  }
  return true;
}

// A TOML basic string: quotes, backslashes and all control characters escaped; UTF-8 passes.
void append_toml_string(std::string& out, std::string_view s, std::string_view field) {
  if (!valid_utf8(s))
    throw std::runtime_error(fmt::format(
        "the string in '{}' is not valid UTF-8 (TOML files must be UTF-8)", field));
  out += '"';
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      default:
        if (c < 0x20 || c == 0x7F) out += fmt::format("\\u{:04X}", static_cast<unsigned>(c));
        else out += ch;
    }
  }
  out += '"';
}

// Shortest representation that reads back to the same double; always a TOML float (never an
// integer literal); nan, -nan, inf, -inf for the non-finite values.
std::string toml_double(double v) {
  if (std::isnan(v)) return std::signbit(v) ? "-nan" : "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  std::string text(buffer.data(), result.ptr);
  if (text.find_first_of(".eE") == std::string::npos) text += ".0";
  return text;
}

void key_string(std::string& out, const char* key, const std::string& value,
                const std::string& context) {
  out += key;
  out += " = ";
  append_toml_string(out, value, context.empty() ? std::string(key) : context + "." + key);
  out += '\n';
}
void key_double(std::string& out, const char* key, double value) {
  out += fmt::format("{} = {}\n", key, toml_double(value));
}
void key_bool(std::string& out, const char* key, bool value) {
  out += fmt::format("{} = {}\n", key, value ? "true" : "false");
}

void key_string_array(std::string& out, const char* key, const std::vector<std::string>& values,
                      const std::string& context, bool one_per_line) {
  out += key;
  out += " = [";
  if (values.empty()) {
    out += "]\n";
    return;
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (one_per_line) out += "\n  ";
    else if (i > 0) out += ", ";
    append_toml_string(out, values[i], fmt::format("{}.{}[{}]", context, key, i));
    if (one_per_line) out += ',';
  }
  out += one_per_line ? "\n]\n" : "]\n";
}

void key_double_array(std::string& out, const char* key, const std::vector<double>& values) {
  out += key;
  out += " = [";
  if (values.empty()) {
    out += "]\n";
    return;
  }
  constexpr std::size_t per_line = 6;
  for (std::size_t i = 0; i < values.size(); ++i) {
    out += (i % per_line == 0) ? "\n  " : " ";
    out += toml_double(values[i]);
    out += ',';
  }
  out += "\n]\n";
}

std::string to_toml(const SuiteResults& r) {
  std::string out;
  out += "# slamsph verification suite results: verdicts, figure data and tables of one suite.\n"
         "# Written by the suite; rendered by `slamsph report`.\n";
  out += "format_version = 1\n";
  key_string(out, "suite", r.suite, "");
  key_string(out, "title", r.title, "");
  key_string(out, "code_version", r.code_version, "");
  key_double(out, "wall_seconds", r.wall_seconds);
  key_string_array(out, "notes", r.notes, "", true);

  for (std::size_t i = 0; i < r.verdicts.size(); ++i) {
    const Verdict& v = r.verdicts[i];
    const std::string ctx = fmt::format("verdict[{}]", i);
    out += "\n[[verdict]]\n";
    key_string(out, "case", v.case_name, ctx);
    key_string(out, "metric", v.metric, ctx);
    key_double(out, "value", v.value);
    key_double(out, "tolerance", v.tolerance);
    key_string(out, "comparison", v.comparison, ctx);
    if (v.expected) key_double(out, "expected", *v.expected);
    key_string(out, "reason", v.reason, ctx);
    key_bool(out, "passed", v.passed);
    key_string(out, "detail", v.detail, ctx);
  }

  for (std::size_t i = 0; i < r.figures.size(); ++i) {
    const Figure& f = r.figures[i];
    const std::string ctx = fmt::format("figure[{}]", i);
    out += "\n[[figure]]\n";
    key_string(out, "name", f.name, ctx);
    key_string(out, "title", f.title, ctx);
    key_string(out, "xlabel", f.xlabel, ctx);
    key_string(out, "ylabel", f.ylabel, ctx);
    key_bool(out, "logx", f.logx);
    key_bool(out, "logy", f.logy);
    key_string(out, "caption", f.caption, ctx);
    for (std::size_t j = 0; j < f.series.size(); ++j) {
      const Series& s = f.series[j];
      const std::string sctx = fmt::format("{}.series[{}]", ctx, j);
      out += "\n[[figure.series]]\n";
      key_string(out, "label", s.label, sctx);
      key_string(out, "style", s.style, sctx);
      key_double_array(out, "x", s.x);
      key_double_array(out, "y", s.y);
    }
  }

  for (std::size_t i = 0; i < r.tables.size(); ++i) {
    const Table& t = r.tables[i];
    const std::string ctx = fmt::format("table[{}]", i);
    out += "\n[[table]]\n";
    key_string(out, "title", t.title, ctx);
    key_string_array(out, "header", t.header, ctx, false);
    out += "rows = [";
    for (std::size_t j = 0; j < t.rows.size(); ++j) {
      out += "\n  [";
      for (std::size_t k = 0; k < t.rows[j].size(); ++k) {
        if (k > 0) out += ", ";
        append_toml_string(out, t.rows[j][k], fmt::format("{}.rows[{}][{}]", ctx, j, k));
      }
      out += "],";
    }
    out += t.rows.empty() ? "]\n" : "\n]\n";
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// TOML reading

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(fmt::format("suite results {}: {}", source_, what));
  }

  static std::string at(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
  }

  const toml::value* find(const toml::value& table, const std::string& key) const {
    const auto& t = table.as_table();
    const auto it = t.find(key);
    return it == t.end() ? nullptr : &it->second;
  }
  const toml::value& need(const toml::value& table, const std::string& key,
                          const std::string& where) const {
    const toml::value* v = find(table, key);
    if (!v) fail(fmt::format("missing '{}'", at(where, key)));
    return *v;
  }
  std::string line_of(const toml::value& v) const {
    return fmt::format(" (line {})", v.location().line());
  }

  std::string as_string(const toml::value& v, const std::string& name) const {
    if (!v.is_string()) fail(fmt::format("'{}'{} must be a string", name, line_of(v)));
    return v.as_string().str;
  }
  double as_double(const toml::value& v, const std::string& name) const {
    if (v.is_floating()) return v.as_floating();
    if (v.is_integer()) return static_cast<double>(v.as_integer());
    fail(fmt::format("'{}'{} must be a number", name, line_of(v)));
  }
  bool as_bool(const toml::value& v, const std::string& name) const {
    if (!v.is_boolean()) fail(fmt::format("'{}'{} must be true or false", name, line_of(v)));
    return v.as_boolean();
  }
  const toml::array& as_array(const toml::value& v, const std::string& name) const {
    if (!v.is_array()) fail(fmt::format("'{}'{} must be an array", name, line_of(v)));
    return v.as_array();
  }

  std::string string(const toml::value& t, const std::string& key, const std::string& where) const {
    return as_string(need(t, key, where), at(where, key));
  }
  double number(const toml::value& t, const std::string& key, const std::string& where) const {
    return as_double(need(t, key, where), at(where, key));
  }
  bool boolean(const toml::value& t, const std::string& key, const std::string& where) const {
    return as_bool(need(t, key, where), at(where, key));
  }
  std::vector<std::string> strings(const toml::value& t, const std::string& key,
                                   const std::string& where) const {
    std::vector<std::string> out;
    const toml::value* v = find(t, key);
    if (!v) return out;
    const auto& list = as_array(*v, at(where, key));
    for (std::size_t i = 0; i < list.size(); ++i)
      out.push_back(as_string(list[i], fmt::format("{}[{}]", at(where, key), i)));
    return out;
  }
  std::vector<double> numbers(const toml::value& t, const std::string& key,
                              const std::string& where) const {
    std::vector<double> out;
    const toml::value* v = find(t, key);
    if (!v) return out;
    const auto& list = as_array(*v, at(where, key));
    out.reserve(list.size());
    for (std::size_t i = 0; i < list.size(); ++i)
      out.push_back(as_double(list[i], fmt::format("{}[{}]", at(where, key), i)));
    return out;
  }
  // An array of tables ([[key]]); empty when absent.
  std::vector<const toml::value*> tables(const toml::value& t, const std::string& key,
                                         const std::string& where) const {
    std::vector<const toml::value*> out;
    const toml::value* v = find(t, key);
    if (!v) return out;
    const auto& list = as_array(*v, at(where, key));
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (!list[i].is_table())
        fail(fmt::format("'{}[{}]'{} must be a table ([[{}]])", at(where, key), i,
                         line_of(list[i]), key));
      out.push_back(&list[i]);
    }
    return out;
  }

 private:
  std::string source_;
};

SuiteResults from_toml(const toml::value& root, const Reader& rd) {
  if (!root.is_table()) rd.fail("top level is not a table");
  if (const toml::value* version = rd.find(root, "format_version")) {
    if (!version->is_integer() || version->as_integer() != 1)
      rd.fail(fmt::format("unsupported format_version{} (this build reads version 1)",
                          rd.line_of(*version)));
  }
  SuiteResults r;
  r.suite = rd.string(root, "suite", "");
  r.title = rd.string(root, "title", "");
  r.code_version = rd.string(root, "code_version", "");
  r.wall_seconds = rd.number(root, "wall_seconds", "");
  r.notes = rd.strings(root, "notes", "");

  const auto verdicts = rd.tables(root, "verdict", "");
  for (std::size_t i = 0; i < verdicts.size(); ++i) {
    const toml::value& t = *verdicts[i];
    const std::string where = fmt::format("verdict[{}]{}", i, rd.line_of(t));
    Verdict v;
    v.case_name = rd.string(t, "case", where);
    v.metric = rd.string(t, "metric", where);
    v.value = rd.number(t, "value", where);
    v.tolerance = rd.number(t, "tolerance", where);
    v.comparison = rd.string(t, "comparison", where);
    if (const toml::value* e = rd.find(t, "expected")) v.expected = rd.as_double(*e, where + ".expected");
    v.reason = rd.string(t, "reason", where);
    v.passed = rd.boolean(t, "passed", where);
    v.detail = rd.string(t, "detail", where);
    r.verdicts.push_back(std::move(v));
  }

  const auto figures = rd.tables(root, "figure", "");
  for (std::size_t i = 0; i < figures.size(); ++i) {
    const toml::value& t = *figures[i];
    const std::string where = fmt::format("figure[{}]{}", i, rd.line_of(t));
    Figure f;
    f.name = rd.string(t, "name", where);
    f.title = rd.string(t, "title", where);
    f.xlabel = rd.string(t, "xlabel", where);
    f.ylabel = rd.string(t, "ylabel", where);
    f.logx = rd.boolean(t, "logx", where);
    f.logy = rd.boolean(t, "logy", where);
    f.caption = rd.string(t, "caption", where);
    const auto series = rd.tables(t, "series", where);
    for (std::size_t j = 0; j < series.size(); ++j) {
      const toml::value& st = *series[j];
      const std::string swhere = fmt::format("{}.series[{}]{}", where, j, rd.line_of(st));
      Series s;
      s.label = rd.string(st, "label", swhere);
      s.style = rd.string(st, "style", swhere);
      s.x = rd.numbers(st, "x", swhere);
      s.y = rd.numbers(st, "y", swhere);
      f.series.push_back(std::move(s));
    }
    r.figures.push_back(std::move(f));
  }

  const auto tables = rd.tables(root, "table", "");
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const toml::value& t = *tables[i];
    const std::string where = fmt::format("table[{}]{}", i, rd.line_of(t));
    Table tb;
    tb.title = rd.string(t, "title", where);
    tb.header = rd.strings(t, "header", where);
    if (const toml::value* rows = rd.find(t, "rows")) {
      const auto& list = rd.as_array(*rows, where + ".rows");
      for (std::size_t j = 0; j < list.size(); ++j) {
        const std::string rname = fmt::format("{}.rows[{}]", where, j);
        const auto& cells = rd.as_array(list[j], rname);
        std::vector<std::string> row;
        for (std::size_t k = 0; k < cells.size(); ++k)
          row.push_back(rd.as_string(cells[k], fmt::format("{}[{}]", rname, k)));
        tb.rows.push_back(std::move(row));
      }
    }
    r.tables.push_back(std::move(tb));
  }
  return r;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

std::filesystem::path write_suite_results(const SuiteResults& results,
                                          const std::filesystem::path& dir) {
  check_suite_name(results.suite, fmt::format("suite results in {}", dir.string()));
  const fs::path file = dir / (results.suite + ".results.toml");
  try {
    create_directory(dir, file.string());
    write_file_atomically(file, to_toml(results));
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("cannot write suite results {}: {}", file.string(), e.what()));
  }
  return file;
}

SuiteResults read_suite_results(const std::filesystem::path& file) {
  const std::string source = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("suite results {}: cannot open for reading", source));
  toml::value root;
  try {
    root = toml::parse(in, source);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("suite results {}: not valid TOML: {}", source, e.what()));
  }
  return from_toml(root, Reader(source));
}

}  // namespace slamsph::verification
