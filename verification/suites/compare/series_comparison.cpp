// Time series in `slamsph compare`: a column of each run file's /series (the body's velocity or
// force, a probe's pressure, ...) against a curve the user supplies with the same abscissa, the
// series' time in seconds (for a wedge from the keel's first contact, as the run file records it),
// and the column's SI unit: the error norms over the overlap and the two peaks.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/run_record.hpp"
#include "verification/metrics/norms.hpp"
#include "verification/metrics/verdict.hpp"
#include "verification/references/interpolation.hpp"
#include "verification/references/reference_curve.hpp"
#include "verification/suites/compare/compare_parts.hpp"

namespace slamsph::verification::compare {

namespace {

std::string g3(double v) { return format_significant(v, 3); }
std::string g4(double v) { return format_significant(v, 4); }

// "body_vy=drop_test.csv" -> column, file.
SeriesCurve parse_series_curve(const std::string& spec) {
  const std::size_t eq = spec.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
    throw std::invalid_argument(fmt::format(
        "compare: --series '{}': expected COLUMN=CURVE.csv (a /series column of the run files, "
        "e.g. body_vy=drop_test.csv)",
        spec));
  return {spec.substr(0, eq), spec.substr(eq + 1)};
}

// The largest |value| and where it is.
struct Peak {
  double value = 0.0, at = 0.0;
};
Peak largest_magnitude(const std::vector<double>& x, const std::vector<double>& y) {
  Peak p;
  for (std::size_t i = 0; i < y.size(); ++i)
    if (std::isfinite(y[i]) && std::fabs(y[i]) > std::fabs(p.value)) p = {y[i], x[i]};
  return p;
}

}  // namespace

std::vector<SeriesCurve> parse_series_curves(const std::vector<std::string>& specs) {
  std::vector<SeriesCurve> out;
  for (const std::string& s : specs) out.push_back(parse_series_curve(s));
  return out;
}

void compare_series(const std::vector<std::string>& run_files,
                    const std::vector<SeriesCurve>& specs, RunComparison& out) {
  Table t;
  t.title = "Time series against the supplied curves (over the overlap of their time ranges)";
  t.header = {"run",    "column", "curve",   "points used (t range [s])", "rel L1",
              "rel L2", "rel Linf (at t [s])", "run's largest |value| (t [s])",
              "curve's largest |value| (t [s])", "run against curve at the peak"};
  for (const SeriesCurve& spec : specs) {
    ReferenceCurve curve;
    try {
      curve = read_reference_curve(spec.file);
      curve.validate();
    } catch (const std::exception& e) {
      throw std::invalid_argument(
          fmt::format("compare: --series curve {}: {}", file_name(spec.file), e.what()));
    }
    const std::string label = file_name(spec.file);
    Figure f;
    f.name = "series_" + std::to_string(&spec - specs.data() + 1);
    f.title = fmt::format("{} against {}", spec.column, label);
    f.xlabel = "t [s]";
    f.ylabel = spec.column;
    f.caption = fmt::format(
        "The run files' /series column {} against the supplied curve {} (its time axis as the "
        "run file's: for a wedge from the keel's first contact). The norms are in the series "
        "table.",
        spec.column, label);
    const Peak cp = largest_magnitude(curve.x, curve.y);
    for (const std::string& path : run_files) {
      std::vector<double> time, v;
      {
        const RunRecord record(path);
        if (!record.has_series(spec.column)) {
          std::string names;
          for (const std::string& c : record.series_columns()) names += (names.empty() ? "" : ", ") + c;
          throw std::invalid_argument(fmt::format("compare: {}: no /series column '{}'; it has: {}",
                                                  file_name(path), spec.column, names));
        }
        time = record.series("time");
        v = record.series(spec.column);
      }
      f.series.push_back({file_name(path), time, v, "lines"});
      const Peak rp = largest_magnitude(time, v);
      std::vector<std::string> row = {file_name(path), spec.column, label};
      try {
        const CurveComparison c =
            compare_to_reference(time, v, curve, InterpolationMethod::Linear);
        row.insert(row.end(),
                   {fmt::format("{} ({} to {})", c.n_used, g3(c.overlap_min), g3(c.overlap_max)),
                    g3(c.rel_l1), g3(c.rel_l2), fmt::format("{} ({})", g3(c.rel_linf), g3(c.x_at_linf)),
                    fmt::format("{} ({})", g4(rp.value), g3(rp.at)),
                    fmt::format("{} ({})", g4(cp.value), g3(cp.at)),
                    fmt::format("{:+.1f} %", 100.0 * (rp.value / cp.value - 1.0))});
        out.lines.push_back(fmt::format(
            "{} {} against {}: rel L1 {}, L2 {}, Linf {} over t {} to {} s ({} rows); largest "
            "|value| {} at {} s against the curve's {} at {} s ({:+.1f} %)",
            file_name(path), spec.column, label, g3(c.rel_l1), g3(c.rel_l2), g3(c.rel_linf),
            g3(c.overlap_min), g3(c.overlap_max), c.n_used, g4(rp.value), g3(rp.at), g4(cp.value),
            g3(cp.at), 100.0 * (rp.value / cp.value - 1.0)));
      } catch (const std::invalid_argument& e) {
        // No row of the run within the curve's time range: said, not thrown.
        row.insert(row.end(), {"none: " + std::string(e.what()), "-", "-", "-", "-", "-", "-"});
        out.lines.push_back(fmt::format("{} {} against {}: not compared: {}", file_name(path),
                                        spec.column, label, e.what()));
      }
      t.rows.push_back(row);
    }
    f.series.push_back({label, curve.x, curve.y, "lines"});
    out.results.figures.push_back(f);
    const std::string prov = provenance_line(curve);
    out.results.notes.push_back(fmt::format("Supplied series curve `{}` (for {}): {}.", label,
                                            spec.column, prov.empty() ? "no provenance lines" : prov));
  }
  out.results.tables.push_back(t);
}

}  // namespace slamsph::verification::compare
