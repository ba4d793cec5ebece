#include "verification/suites/hydrostatic/hydrostatic_suite.hpp"

#include <fmt/format.h>

#include <ostream>
#include <stdexcept>

#include "solver/scene.hpp"
#include "solver/version.hpp"
#include "verification/suites/hydrostatic/figures.hpp"
#include "verification/suites/hydrostatic/judge.hpp"
#include "verification/suites/hydrostatic/measure.hpp"

namespace slamsph::verification {

namespace {

void report_progress(std::ostream* progress, const HydrostaticPlan& plan,
                     const hydrostatic::ResolutionRun& r) {
  if (!progress) return;
  *progress << fmt::format("hydrostatic {}: {} {} at t = {:.3f} s: {} steps, {} particles, "
                           "{:.1f} s wall on {} threads{}\n",
                           plan.variant, run_name(r), r.completed ? "completed" : "STOPPED",
                           r.reached, r.steps, r.particles, r.wall, r.threads,
                           r.completed ? "" : ": " + r.diagnosis)
            << std::flush;
}

}  // namespace

SuiteResults run_hydrostatic_suite(const std::filesystem::path& metrics_file,
                                   const std::filesystem::path& run_dir,
                                   const HydrostaticPlan& plan, std::ostream* progress) {
  using namespace hydrostatic;
  const suites::WallClock clock;
  suites::MetricBook book(metrics_file);
  const std::filesystem::path case_file = metrics_file.parent_path() / plan.case_file;
  const Scene base = load_scene(case_file.string());
  if (plan.layers.size() < 3)
    throw std::invalid_argument("hydrostatic suite: the plan needs at least three resolutions");

  std::vector<ResolutionRun> runs;
  std::vector<RunMetrics> metrics;
  for (int n : plan.layers) {
    runs.push_back(measure_resolution(case_file, run_dir, plan, n));
    metrics.push_back(metrics_of(runs.back(), plan));
    report_progress(progress, plan, runs.back());
  }
  const std::vector<ProbeOrder> orders = pressure_orders(runs, metrics, base.probes);
  judge(book, plan, base.probes, runs, metrics, orders);

  SuiteResults res;
  res.suite = plan.suite;
  res.title = plan.title;
  res.code_version = code_version();
  const SuiteView view{plan, base.probes, runs, metrics, orders};
  res.figures = figures(view);
  res.tables = tables(view);
  res.verdicts = book.finish();
  res.notes = notes(view, res.verdicts);
  res.wall_seconds = clock.seconds();
  return res;
}

}  // namespace slamsph::verification
