#include "verification/report/results.hpp"

#include "verification/report/report_parts.hpp"

#include <fmt/format.h>
#include "solver/toml_reader.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string_view>

namespace slamsph::verification {

bool valid_file_stem(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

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
// TOML reading (through the TOML reading layer). Keys this build does not know are passed over,
// so that a results file written by a newer build still renders.

using toml_reader::Section;

// A key the table must give: absent, it is reported missing.
void need_string(Section& t, const char* key, std::string& out) {
  if (!t.string(key, out) && !t.find(key)) t.missing(key, "a string");
}
void need_number(Section& t, const char* key, double& out) {
  if (!t.any_number(key, out) && !t.find(key)) t.missing(key, "a number");
}
void need_boolean(Section& t, const char* key, bool& out) {
  if (!t.boolean(key, out) && !t.find(key)) t.missing(key, "true or false");
}

// Names an item of an array of tables by its line in messages.
void at_line(const Section& t) { t.context(fmt::format("at line {}", t.line())); }

Verdict read_verdict(Section& t) {
  at_line(t);
  Verdict v;
  need_string(t, "case", v.case_name);
  need_string(t, "metric", v.metric);
  need_number(t, "value", v.value);
  need_number(t, "tolerance", v.tolerance);
  need_string(t, "comparison", v.comparison);
  double expected = 0.0;
  if (t.any_number("expected", expected)) v.expected = expected;
  need_string(t, "reason", v.reason);
  need_boolean(t, "passed", v.passed);
  need_string(t, "detail", v.detail);
  return v;
}

Figure read_figure(Section& t) {
  at_line(t);
  Figure f;
  need_string(t, "name", f.name);
  need_string(t, "title", f.title);
  need_string(t, "xlabel", f.xlabel);
  need_string(t, "ylabel", f.ylabel);
  need_boolean(t, "logx", f.logx);
  need_boolean(t, "logy", f.logy);
  need_string(t, "caption", f.caption);
  for (Section& st : t.tables("series")) {
    at_line(st);
    Series s;
    need_string(st, "label", s.label);
    need_string(st, "style", s.style);
    st.numbers("x", s.x);
    st.numbers("y", s.y);
    f.series.push_back(std::move(s));
  }
  return f;
}

SuiteResults from_toml(const toml::value& root, const std::string& source) {
  toml_reader::Loader L(source);
  Section doc(L, "", &root);
  if (const toml::value* version = doc.find("format_version")) {
    if (!version->is_integer() || version->as_integer() != 1)
      doc.fail("format_version", fmt::format("unsupported format_version at line {} (this build "
                                             "reads version 1)",
                                             version->location().line()));
  }
  SuiteResults r;
  need_string(doc, "suite", r.suite);
  need_string(doc, "title", r.title);
  need_string(doc, "code_version", r.code_version);
  need_number(doc, "wall_seconds", r.wall_seconds);
  doc.strings("notes", r.notes);
  for (Section& t : doc.tables("verdict")) r.verdicts.push_back(read_verdict(t));
  for (Section& t : doc.tables("figure")) r.figures.push_back(read_figure(t));
  for (Section& t : doc.tables("table")) {
    at_line(t);
    Table tb;
    need_string(t, "title", tb.title);
    t.strings("header", tb.header);
    t.string_rows("rows", tb.rows);
    r.tables.push_back(std::move(tb));
  }
  L.finish_values();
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
  const auto text = toml_reader::read_text_file(source);
  if (!text) throw toml_reader::InputError(source, "", "cannot open for reading");
  return from_toml(toml_reader::parse(*text, source), source);
}

}  // namespace slamsph::verification
