// The report's entry point, and the text both of its pages print alike.
#include "verification/report/report_parts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace slamsph::verification {

namespace report_parts {

std::string one_line(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '\n') out += ' ';
    else if (c != '\r') out += c;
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

}  // namespace report_parts

namespace fs = std::filesystem;
using namespace report_parts;

void write_report(const SuiteResults& results, const std::filesystem::path& out_dir) {
  const std::string context = fmt::format("report for suite '{}'", results.suite);
  check_suite_name(results.suite, context);
  std::set<std::string> names;
  std::vector<PreparedFigure> prepared;
  for (std::size_t i = 0; i < results.figures.size(); ++i) {
    const Figure& f = results.figures[i];
    const std::string fctx = fmt::format("{}, figure '{}'", context, f.name);
    if (!valid_file_stem(f.name))
      throw std::runtime_error(
          fmt::format("{}: figure name must be non-empty and use only [a-z0-9_]", fctx));
    if (!names.insert(f.name).second)
      throw std::runtime_error(fmt::format("{}: duplicate figure name", fctx));
    prepared.push_back(prepare_figure(f, fctx));
  }

  create_directory(out_dir, context);
  render_figures(results, prepared, out_dir, context);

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
