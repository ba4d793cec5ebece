#include "verification/suites/compare/compare.hpp"

#include <fmt/format.h>

#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/run_record.hpp"
#include "solver/scene.hpp"
#include "solver/version.hpp"
#include "verification/suites/common/suite_support.hpp"
#include "verification/suites/compare/compare_parts.hpp"
#include "verification/suites/hydrostatic/hydrostatic_suite.hpp"

namespace slamsph::verification {

namespace compare {

std::string file_name(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

}  // namespace compare

RunComparison compare_runs(const CompareOptions& opt) {
  const suites::WallClock clock;
  if (opt.run_files.empty()) throw std::invalid_argument("compare: no run file given");
  // Every file is opened and sorted before anything is measured: bad input costs nothing.
  std::vector<std::string> wedges, tanks;
  for (const std::string& path : opt.run_files) {
    Scene scene;
    try {
      scene = RunRecord(path).scene();
    } catch (const std::exception& e) {
      throw std::invalid_argument(fmt::format("compare: {}", e.what()));
    }
    (scene.wedge ? wedges : tanks).push_back(path);
  }
  const std::vector<compare::SeriesCurve> series = compare::parse_series_curves(opt.series);
  if (!opt.curves.empty() && wedges.empty())
    throw std::invalid_argument(
        "compare: --curve compares wedge runs' Cp(zeta), and no run file given is a wedge run");
  RunComparison out;
  out.results.suite = opt.name;
  out.results.title = wedges.empty()  ? "Still-tank runs against hydrostatics"
                      : tanks.empty() ? "Wedge runs against the similarity solution and the "
                                        "supplied curves"
                                      : "Wedge runs against the similarity solution, still tanks "
                                        "against hydrostatics";
  out.results.code_version = code_version();
  if (!wedges.empty()) compare::compare_wedge_runs(wedges, opt.curves, out);
  if (!tanks.empty())
    compare::compare_tank_runs(
        tanks, opt.settle_time >= 0.0 ? opt.settle_time : hydrostatic_default_plan().settle_time,
        series.empty(), out);
  if (!series.empty()) compare::compare_series(opt.run_files, series, out);
  out.results.notes.push_back(
      "Measured, not judged: no metric file holds tolerances for these runs. The suites that "
      "judge (verification/cases/) use these same measurements with their reasons.");
  out.results.wall_seconds = clock.seconds();
  return out;
}

}  // namespace slamsph::verification
