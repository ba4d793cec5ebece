// Figures: the points that can be drawn (and a note of those that cannot), the gnuplot script
// and its run into a PNG beside the pages.
#include "verification/report/report_parts.hpp"

#include <fmt/format.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace slamsph::verification::report_parts {
namespace {

namespace fs = std::filesystem;

bool known_style(const std::string& style) {
  static const std::set<std::string> styles = {"lines", "points", "linespoints",
                                               "steps", "impulses", "dots"};
  return styles.count(style) > 0;
}

std::string points_phrase(std::size_t n) {
  return fmt::format("{} point{}", n, n == 1 ? "" : "s");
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

}  // namespace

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

std::string image_file(const std::string& suite, const Figure& f) {
  return suite + "_" + f.name + ".png";
}

void render_figures(const SuiteResults& r, const std::vector<PreparedFigure>& prepared,
                    const fs::path& out_dir, const std::string& context) {
  if (r.figures.empty()) return;
  const TempDir tmp;
  for (std::size_t i = 0; i < r.figures.size(); ++i) {
    const Figure& f = r.figures[i];
    render_figure(f, prepared[i], out_dir / image_file(r.suite, f), tmp,
                  fmt::format("{}, figure '{}'", context, f.name));
  }
}

}  // namespace slamsph::verification::report_parts
