#include "verification/report/results.hpp"

#include <fmt/format.h>
#include "solver/toml_reader.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace slamsph::verification {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Shared helpers

// The suite name becomes part of file names: it must be a plain file stem.
void check_suite_name(const std::string& suite, const std::string& context) {
  const bool ok = !suite.empty() && suite != "." && suite != ".." &&
                  suite.find_first_of(std::string_view("/\\\0\n\r", 5)) == std::string::npos;
  if (!ok)
    throw std::runtime_error(fmt::format(
        "{}: suite name '{}' is not usable as a file stem (empty, '.', '..', or contains a "
        "slash, backslash, NUL or newline)",
        context, suite));
}

// Writes `text` to `file` through a temporary file in the same directory and a rename, so that a
// reader never sees a half-written file.
void write_file_atomically(const fs::path& file, const std::string& text) {
  fs::path tmp = file;
  tmp += fmt::format(".tmp.{}", static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("cannot open {} for writing", tmp.string()));
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error(fmt::format("error writing {}", tmp.string()));
    }
  }
  std::error_code ec;
  fs::rename(tmp, file, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error(
        fmt::format("cannot rename {} to {}: {}", tmp.string(), file.string(), ec.message()));
  }
}

void create_directory(const fs::path& dir, const std::string& for_file) {
  if (dir.empty()) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw std::runtime_error(fmt::format("cannot create directory {} for {}: {}", dir.string(),
                                         for_file, ec.message()));
}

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

// ---------------------------------------------------------------------------------------------
// Figures: data preparation and gnuplot

struct Point {
  double x, y;
};
struct PlotSeries {
  std::string label, style;
  std::vector<Point> points;
};
struct PreparedFigure {
  std::vector<PlotSeries> series;       // those with at least one plottable point
  std::size_t non_finite = 0;           // points skipped for NaN/inf coordinates
  std::size_t non_positive = 0;         // points skipped for a non-positive coordinate on a log axis
  std::vector<std::string> empty_series;  // labels of series with nothing to plot
  std::string note;                     // what was left out, for the caption; empty if nothing
};

bool valid_figure_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

bool known_style(const std::string& style) {
  static const std::set<std::string> styles = {"lines", "points", "linespoints",
                                               "steps", "impulses", "dots"};
  return styles.count(style) > 0;
}

std::string points_phrase(std::size_t n) {
  return fmt::format("{} point{}", n, n == 1 ? "" : "s");
}

PreparedFigure prepare_figure(const Figure& f, const std::string& context) {
  PreparedFigure p;
  for (std::size_t j = 0; j < f.series.size(); ++j) {
    const Series& s = f.series[j];
    if (s.x.size() != s.y.size())
      throw std::runtime_error(fmt::format("{}: series {} ('{}') has {} x values but {} y values",
                                           context, j, s.label, s.x.size(), s.y.size()));
    if (!known_style(s.style))
      throw std::runtime_error(fmt::format(
          "{}: series {} ('{}') has unknown style '{}' (use lines, points or linespoints)",
          context, j, s.label, s.style));
    PlotSeries ps{s.label, s.style, {}};
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const double x = s.x[i], y = s.y[i];
      if (!std::isfinite(x) || !std::isfinite(y)) {
        ++p.non_finite;
        continue;
      }
      if ((f.logx && x <= 0.0) || (f.logy && y <= 0.0)) {
        ++p.non_positive;
        continue;
      }
      ps.points.push_back({x, y});
    }
    if (ps.points.empty()) p.empty_series.push_back(s.label.empty() ? fmt::format("#{}", j + 1) : s.label);
    else p.series.push_back(std::move(ps));
  }
  std::vector<std::string> parts;
  if (p.non_positive > 0)
    parts.push_back(fmt::format("{} with a zero or negative value cannot be shown on the "
                                "logarithmic axis and {} left out",
                                points_phrase(p.non_positive), p.non_positive == 1 ? "is" : "are"));
  if (p.non_finite > 0)
    parts.push_back(fmt::format("{} with a NaN or infinite value {} left out",
                                points_phrase(p.non_finite), p.non_finite == 1 ? "is" : "are"));
  if (!p.empty_series.empty()) {
    std::string names;
    for (std::size_t i = 0; i < p.empty_series.size(); ++i)
      names += (i ? ", '" : "'") + p.empty_series[i] + "'";
    parts.push_back(fmt::format("series {} {} no plottable points", names,
                                p.empty_series.size() == 1 ? "has" : "have"));
  }
  if (!parts.empty()) {
    std::string note = "Note: ";
    for (std::size_t i = 0; i < parts.size(); ++i) note += (i ? "; " : "") + parts[i];
    note += ".";
    p.note = note;
  }
  return p;
}

// A gnuplot single-quoted string: nothing inside is interpreted (no backslash escapes, no
// backquote command substitution, no macros) except '' for a quote. Newlines become spaces.
std::string gp_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "''";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  out += '\'';
  return out;
}

// A POSIX shell single-quoted word.
std::string sh_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  out += '\'';
  return out;
}

// A logarithmic axis fitted to the data: gnuplot's autoscale widens it to whole decades (0.006 to
// 0.01 m drawn over 0.001 to 0.1), which leaves most of the frame empty. The range is the data's
// widened by 15 % each side. Within two decades labelled tics are added at round values, from the
// sparsest set that puts at least three in range (1-2-5, then 1-2-3-4-5-6-8, then halves as well),
// so a short axis still carries numbers.
std::string fitted_log_axis(char axis, const PreparedFigure& p) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const PlotSeries& ps : p.series)
    for (const Point& pt : ps.points) {
      const double v = axis == 'x' ? pt.x : pt.y;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (!(lo > 0.0) || !std::isfinite(hi)) return {};
  if (hi / lo < 1.5) {  // one value, or nearly: a factor 1.5 about their geometric mean
    const double mid = std::sqrt(lo * hi);
    lo = mid / 1.5;
    hi = mid * 1.5;
  } else {
    lo /= 1.15;
    hi *= 1.15;
  }
  // %g: with a range set, gnuplot's default format pads every decade to the smallest one's digits.
  std::string s = fmt::format("set {}range [{:.6g}:{:.6g}]\nset format {} '%g'\n", axis, lo, hi, axis);
  if (hi / lo > 100.0) return s;
  static const std::vector<std::vector<double>> mantissa_sets = {
      {1, 2, 5}, {1, 2, 3, 4, 5, 6, 8}, {1, 1.5, 2, 2.5, 3, 4, 5, 6, 7, 8, 9}};
  std::vector<double> tics;
  for (const std::vector<double>& mantissas : mantissa_sets) {
    tics.clear();
    for (int e = static_cast<int>(std::floor(std::log10(lo))); e <= std::ceil(std::log10(hi)); ++e)
      for (double m : mantissas) {
        const double v = m * std::pow(10.0, e);
        if (v >= lo && v <= hi) tics.push_back(v);
      }
    if (tics.size() >= 3) break;
  }
  std::string list;
  for (double v : tics) list += fmt::format("{}'{:g}' {:g}", list.empty() ? "" : ", ", v, v);
  if (!list.empty()) s += fmt::format("set {}tics add ({})\n", axis, list);
  return s;
}

std::string gnuplot_script(const Figure& f, const PreparedFigure& p, const fs::path& png) {
  std::string s;
  s += "set encoding utf8\n";
  s += "if (strstrt(' '.GPVAL_TERMINALS.' ', ' pngcairo ') > 0) {\n"
       "  set terminal pngcairo size 900,720 noenhanced\n"
       "} else {\n"
       "  set terminal png size 900,720 noenhanced\n"
       "}\n";
  s += "set output " + gp_quote(png.string()) + "\n";
  s += "set title " + gp_quote(f.title) + "\n";
  s += "set xlabel " + gp_quote(f.xlabel) + "\n";
  s += "set ylabel " + gp_quote(f.ylabel) + "\n";
  s += "set grid\n";
  s += "set pointsize 1.3\n";
  // Above the plot, in columns: long series labels beside it left the plot a third of the width,
  // and below it gnuplot lets the key overlap the x label.
  s += "set key above box\n";
  if (f.logx) s += "set logscale x\n";
  if (f.logy) s += "set logscale y\n";
  if (f.logx) s += fitted_log_axis('x', p);
  if (f.logy) s += fitted_log_axis('y', p);
  for (std::size_t i = 0; i < p.series.size(); ++i) {
    s += fmt::format("$d{} << EOD\n", i);
    for (const Point& pt : p.series[i].points) s += fmt::format("{} {}\n", pt.x, pt.y);
    s += "EOD\n";
  }
  if (p.series.empty()) {
    // Nothing to plot: an empty frame with fixed ranges and a label, so the page still has it.
    s += f.logx ? "set xrange [1:10]\n" : "set xrange [0:1]\n";
    s += f.logy ? "set yrange [1:10]\n" : "set yrange [0:1]\n";
    s += "set label 1 'no data to plot' at graph 0.5, graph 0.5 center\n";
    s += "plot NaN notitle\n";
  } else {
    s += "plot ";
    for (std::size_t i = 0; i < p.series.size(); ++i) {
      const PlotSeries& ps = p.series[i];
      if (i > 0) s += ", \\\n     ";
      s += fmt::format("$d{} using 1:2 with {} lw 2 ", i, ps.style);
      s += ps.label.empty() ? std::string("notitle") : "title " + gp_quote(ps.label);
    }
    s += "\n";
  }
  s += "set output\n";
  return s;
}

class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "slamsph_gnuplot_XXXXXX").string();
    if (!::mkdtemp(pattern.data()))
      throw std::runtime_error(fmt::format("cannot create a temporary directory {}", pattern));
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  return text.str();
}

std::string gnuplot_program() {
  const char* env = std::getenv("SLAMSPH_GNUPLOT");
  return env && *env ? std::string(env) : std::string("gnuplot");
}

bool has_png_signature(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::array<char, 8> head{};
  in.read(head.data(), head.size());
  static constexpr std::array<char, 8> signature = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};
  return in.gcount() == 8 && head == signature;
}

void render_figure(const Figure& f, const PreparedFigure& p, const fs::path& png,
                   const TempDir& tmp, const std::string& context) {
  const fs::path script = tmp.path() / (f.name + ".gp");
  const fs::path log = tmp.path() / (f.name + ".log");
  {
    std::ofstream out(script, std::ios::binary);
    out << gnuplot_script(f, p, png);
    out.close();
    if (!out) throw std::runtime_error(fmt::format("{}: cannot write {}", context, script.string()));
  }
  const std::string command = gnuplot_program() + " " + sh_quote(script.string());
  const std::string full = command + " </dev/null >" + sh_quote(log.string()) + " 2>&1";
  const int status = std::system(full.c_str());
  std::string why;
  if (status == -1) {
    why = "could not be started";
  } else if (WIFSIGNALED(status)) {
    why = fmt::format("was killed by signal {}", WTERMSIG(status));
  } else if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
    const int code = WEXITSTATUS(status);
    why = fmt::format("exited with status {}", code);
    if (code == 127) why += " (gnuplot not found: is it installed and on PATH?)";
  } else {
    std::error_code ec;
    if (!fs::exists(png, ec) || fs::file_size(png, ec) == 0 || !has_png_signature(png))
      why = fmt::format("exited normally but did not write a PNG image {}", png.string());
  }
  if (!why.empty()) {
    std::string output = read_text(log);
    while (!output.empty() && (output.back() == '\n' || output.back() == ' ')) output.pop_back();
    if (output.size() > 4000) output = "..." + output.substr(output.size() - 4000);
    std::error_code ec;
    fs::remove(png, ec);
    throw std::runtime_error(fmt::format("{}: command `{}` {}{}", context, command, why,
                                         output.empty() ? "" : ":\n" + output));
  }
}

// ---------------------------------------------------------------------------------------------
// Markdown

std::string one_line(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '\n') out += ' ';
    else if (c != '\r') out += c;
  }
  return out;
}

std::string md_cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += "<br>";
    else if (c != '\r') out += c;
  }
  return out;
}

std::string md_alt(const std::string& text) {
  std::string out;
  for (char c : one_line(text)) {
    if (c == '[' || c == ']' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

std::string trim_trailing(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r' || s.back() == '\t'))
    s.pop_back();
  return s;
}

std::string wall_time(double seconds) {
  if (!std::isfinite(seconds)) return format_significant(seconds);
  if (std::fabs(seconds) >= 1000.0)
    return fmt::format("{:.0f} s ({} min)", seconds, format_significant(seconds / 60.0, 3));
  return format_significant(seconds, 3) + " s";
}

std::string summary_line(const std::vector<Verdict>& verdicts) {
  const auto passed = static_cast<std::size_t>(
      std::count_if(verdicts.begin(), verdicts.end(), [](const Verdict& v) { return v.passed; }));
  return fmt::format("{} of {} checks pass", passed, verdicts.size());
}

std::string image_file(const std::string& suite, const Figure& f) {
  return suite + "_" + f.name + ".png";
}

std::string full_caption(const Figure& f, const PreparedFigure& p) {
  std::string caption = trim_trailing(f.caption);
  if (!p.note.empty()) caption += (caption.empty() ? "" : " ") + p.note;
  return caption;
}

std::size_t table_columns(const Table& t) {
  std::size_t n = t.header.size();
  for (const auto& row : t.rows) n = std::max(n, row.size());
  return n;
}

std::string markdown(const SuiteResults& r, const std::vector<PreparedFigure>& prepared) {
  std::string md;
  md += "# " + one_line(r.title.empty() ? r.suite : r.title) + "\n\n";
  md += fmt::format("Code version: {}; wall time: {}.\n\n",
                    r.code_version.empty() ? std::string("unknown") : one_line(r.code_version),
                    wall_time(r.wall_seconds));
  for (const auto& note : r.notes) {
    const std::string text = trim_trailing(note);
    if (!text.empty()) md += text + "\n\n";
  }

  md += "## Verdicts\n\n";
  md += render_markdown_table(r.verdicts);
  md += "\n" + summary_line(r.verdicts) + "\n\n";

  if (!r.figures.empty()) {
    md += "## Figures\n\n";
    for (std::size_t i = 0; i < r.figures.size(); ++i) {
      const Figure& f = r.figures[i];
      md += "### " + one_line(f.title.empty() ? f.name : f.title) + "\n\n";
      md += "![" + md_alt(f.caption) + "](" + image_file(r.suite, f) + ")\n\n";
      const std::string caption = full_caption(f, prepared[i]);
      if (!caption.empty()) md += caption + "\n\n";
    }
  }

  if (!r.tables.empty()) {
    md += "## Tables\n\n";
    for (const Table& t : r.tables) {
      if (!t.title.empty()) md += "### " + one_line(t.title) + "\n\n";
      const std::size_t n = table_columns(t);
      if (n == 0) {
        md += "*(empty table)*\n\n";
        continue;
      }
      const auto row_text = [n](const std::vector<std::string>& cells) {
        std::string line = "|";
        for (std::size_t k = 0; k < n; ++k)
          line += " " + (k < cells.size() ? md_cell(cells[k]) : std::string()) + " |";
        return line + "\n";
      };
      md += row_text(t.header);
      md += "|";
      for (std::size_t k = 0; k < n; ++k) md += "---|";
      md += "\n";
      for (const auto& row : t.rows) md += row_text(row);
      md += "\n";
    }
  }
  return trim_trailing(md) + "\n";
}

// ---------------------------------------------------------------------------------------------
// HTML

std::string html_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      case '\r': break;
      default: out += c;
    }
  }
  return out;
}

// Plain text for a table cell or heading: escaped, newlines as <br>.
std::string html_text(std::string_view s) {
  std::string out;
  std::size_t start = 0;
  while (true) {
    const std::size_t nl = s.find('\n', start);
    out += html_escape(s.substr(start, nl == std::string_view::npos ? std::string_view::npos : nl - start));
    if (nl == std::string_view::npos) break;
    out += "<br>";
    start = nl + 1;
  }
  return out;
}

bool safe_link(std::string_view url) {
  if (url.empty() || url.find_first_of(" \t\n\"'<>") != std::string_view::npos) return false;
  for (std::string_view scheme : {"http://", "https://", "mailto:"})
    if (url.substr(0, scheme.size()) == scheme) return true;
  // Relative links only: no scheme at all.
  const std::size_t colon = url.find(':');
  return colon == std::string_view::npos || url.find_first_of("/?#") < colon;
}

// A small subset of inline Markdown, everything else escaped: `code`, **bold**, [text](url) and
// backslash escapes of punctuation. Raw HTML in the text is shown, not interpreted.
std::string html_inline(std::string_view s) {
  std::string out;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == '\\' && i + 1 < s.size() && std::string_view("\\`*_[]()#|<>!-.{}+").find(s[i + 1]) != std::string_view::npos) {
      out += html_escape(s.substr(i + 1, 1));
      i += 2;
      continue;
    }
    if (c == '`') {
      const std::size_t end = s.find('`', i + 1);
      if (end != std::string_view::npos) {
        out += "<code>" + html_escape(s.substr(i + 1, end - i - 1)) + "</code>";
        i = end + 1;
        continue;
      }
    }
    if (c == '*' && s.substr(i, 2) == "**") {
      const std::size_t end = s.find("**", i + 2);
      if (end != std::string_view::npos && end > i + 2) {
        out += "<strong>" + html_inline(s.substr(i + 2, end - i - 2)) + "</strong>";
        i = end + 2;
        continue;
      }
    }
    if (c == '[') {
      const std::size_t close = s.find("](", i + 1);
      if (close != std::string_view::npos) {
        const std::size_t end = s.find(')', close + 2);
        const std::string_view text = s.substr(i + 1, close - i - 1);
        if (end != std::string_view::npos && text.find('\n') == std::string_view::npos) {
          const std::string_view url = s.substr(close + 2, end - close - 2);
          if (safe_link(url)) {
            out += "<a href=\"" + html_escape(url) + "\">" + html_inline(text) + "</a>";
            i = end + 1;
            continue;
          }
        }
      }
    }
    out += html_escape(s.substr(i, 1));
    ++i;
  }
  return out;
}

// Markdown paragraphs (separated by blank lines) as <p> elements.
std::string html_paragraphs(const std::string& text, const char* css_class = nullptr) {
  std::string out;
  std::string paragraph;
  const auto flush = [&] {
    const std::string p = trim_trailing(paragraph);
    if (!p.empty()) {
      out += css_class ? fmt::format("<p class=\"{}\">", css_class) : std::string("<p>");
      out += html_inline(p) + "</p>\n";
    }
    paragraph.clear();
  };
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) flush();
    else paragraph += line + "\n";
  }
  flush();
  return out;
}

constexpr const char* kCss = R"(body { font-family: -apple-system, "Segoe UI", Helvetica, Arial, sans-serif;
  max-width: 62em; margin: 2em auto; padding: 0 1em; line-height: 1.45; color: #222; }
h1 { border-bottom: 2px solid #ddd; padding-bottom: .2em; }
h2 { border-bottom: 1px solid #eee; padding-bottom: .15em; margin-top: 1.6em; }
.meta { color: #555; }
code { background: #f3f3f3; padding: 0 .25em; border-radius: 3px; }
table { border-collapse: collapse; margin: .8em 0; }
th, td { border: 1px solid #ccc; padding: .3em .6em; text-align: left; vertical-align: top; }
th { background: #f3f3f3; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tr.pass { background: #f0f9f1; }
tr.fail { background: #fdecea; }
tr.pass td.result { color: #1a7f37; font-weight: bold; }
tr.fail td.result { color: #c62828; font-weight: bold; }
p.summary { font-weight: bold; color: #1a7f37; }
p.summary.fail { color: #c62828; }
figure { margin: 1.2em 0 2em 0; }
figure img { max-width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { color: #444; font-size: .95em; margin-top: .3em; }
)";

std::string html(const SuiteResults& r, const std::vector<PreparedFigure>& prepared) {
  const std::string title = r.title.empty() ? r.suite : r.title;
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  h += "<title>" + html_escape(one_line(title)) + "</title>\n";
  h += "<style>\n" + std::string(kCss) + "</style>\n</head>\n<body>\n";
  h += "<h1>" + html_escape(one_line(title)) + "</h1>\n";
  h += "<p class=\"meta\">Code version: <code>" +
       html_escape(r.code_version.empty() ? std::string("unknown") : one_line(r.code_version)) +
       "</code>; wall time: " + html_escape(wall_time(r.wall_seconds)) + ".</p>\n";
  for (const auto& note : r.notes) h += html_paragraphs(note);

  h += "<h2>Verdicts</h2>\n";
  h += "<table class=\"verdicts\">\n<thead><tr><th>case</th><th>metric</th><th>value</th>"
       "<th>tolerance</th><th>reason</th><th>result</th></tr></thead>\n<tbody>\n";
  for (const Verdict& v : r.verdicts) {
    h += v.passed ? "<tr class=\"pass\">" : "<tr class=\"fail\">";
    h += "<td>" + html_text(v.case_name) + "</td>";
    h += "<td>" + html_text(v.metric) + "</td>";
    h += "<td class=\"num\">" + html_escape(format_significant(v.value)) + "</td>";
    h += "<td>" + html_text(describe_tolerance(v)) + "</td>";
    h += "<td>" + html_inline(v.reason) + "</td>";
    h += "<td class=\"result\" title=\"" + html_escape(one_line(v.detail)) + "\">" +
         (v.passed ? "pass" : "FAIL") + "</td>";
    h += "</tr>\n";
  }
  h += "</tbody>\n</table>\n";
  h += fmt::format("<p class=\"summary{}\">{}</p>\n", all_passed(r.verdicts) ? "" : " fail",
                   summary_line(r.verdicts));

  if (!r.figures.empty()) {
    h += "<h2>Figures</h2>\n";
    for (std::size_t i = 0; i < r.figures.size(); ++i) {
      const Figure& f = r.figures[i];
      h += "<figure>\n";
      h += "<h3>" + html_escape(one_line(f.title.empty() ? f.name : f.title)) + "</h3>\n";
      h += "<img src=\"" + html_escape(image_file(r.suite, f)) + "\" alt=\"" +
           html_escape(one_line(f.caption)) + "\">\n";
      const std::string caption = full_caption(f, prepared[i]);
      if (!caption.empty()) h += "<figcaption>" + html_inline(caption) + "</figcaption>\n";
      h += "</figure>\n";
    }
  }

  if (!r.tables.empty()) {
    h += "<h2>Tables</h2>\n";
    for (const Table& t : r.tables) {
      if (!t.title.empty()) h += "<h3>" + html_escape(one_line(t.title)) + "</h3>\n";
      const std::size_t n = table_columns(t);
      if (n == 0) {
        h += "<p><em>(empty table)</em></p>\n";
        continue;
      }
      h += "<table>\n";
      if (!t.header.empty()) {
        h += "<thead><tr>";
        for (std::size_t k = 0; k < n; ++k)
          h += "<th>" + (k < t.header.size() ? html_text(t.header[k]) : std::string()) + "</th>";
        h += "</tr></thead>\n";
      }
      h += "<tbody>\n";
      for (const auto& row : t.rows) {
        h += "<tr>";
        for (std::size_t k = 0; k < n; ++k)
          h += "<td>" + (k < row.size() ? html_text(row[k]) : std::string()) + "</td>";
        h += "</tr>\n";
      }
      h += "</tbody>\n</table>\n";
    }
  }
  h += "</body>\n</html>\n";
  return h;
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

void write_report(const SuiteResults& results, const std::filesystem::path& out_dir) {
  const std::string context = fmt::format("report for suite '{}'", results.suite);
  check_suite_name(results.suite, context);
  std::set<std::string> names;
  std::vector<PreparedFigure> prepared;
  for (std::size_t i = 0; i < results.figures.size(); ++i) {
    const Figure& f = results.figures[i];
    const std::string fctx = fmt::format("{}, figure '{}'", context, f.name);
    if (!valid_figure_name(f.name))
      throw std::runtime_error(
          fmt::format("{}: figure name must be non-empty and use only [a-z0-9_]", fctx));
    if (!names.insert(f.name).second)
      throw std::runtime_error(fmt::format("{}: duplicate figure name", fctx));
    prepared.push_back(prepare_figure(f, fctx));
  }

  create_directory(out_dir, context);
  if (!results.figures.empty()) {
    const TempDir tmp;
    for (std::size_t i = 0; i < results.figures.size(); ++i) {
      const Figure& f = results.figures[i];
      render_figure(f, prepared[i], out_dir / image_file(results.suite, f), tmp,
                    fmt::format("{}, figure '{}'", context, f.name));
    }
  }

  const fs::path md = out_dir / (results.suite + ".md");
  const fs::path page = out_dir / (results.suite + ".html");
  try {
    write_file_atomically(md, markdown(results, prepared));
    write_file_atomically(page, html(results, prepared));
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{}: {}", context, e.what()));
  }
}

}  // namespace slamsph::verification
