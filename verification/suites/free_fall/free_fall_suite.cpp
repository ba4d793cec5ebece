#include "verification/suites/free_fall/free_fall_suite.hpp"

#include "solver/scene.hpp"
#include "solver/version.hpp"
#include "verification/suites/free_fall/figures.hpp"
#include "verification/suites/free_fall/judge.hpp"
#include "verification/suites/free_fall/measure.hpp"
#include "verification/suites/free_fall/plan.hpp"
#include "verification/suites/free_fall/references.hpp"

namespace slamsph::verification {

SuiteResults run_free_fall_suite(const std::filesystem::path& metrics_file,
                                 const FreeFallOptions& o) {
  using namespace free_fall;
  suites::WallClock clock;
  suites::MetricBook book(metrics_file);
  const Scene base = load_scene(o.case_file.string(), o.overrides);

  std::vector<FallRun> runs;
  for (const FallingBody& body : bodies(o, base)) runs.push_back(run_body(o, body));
  const FallRun& true_mass = runs.back();
  const std::vector<TheoryComparison> compared = compare_with_momentum_theory(base, runs);
  judge(book, o, runs, compared);

  SuiteResults r;
  r.suite = "free_fall";
  r.title = "Free fall with fluid-solid interaction: wedge of 37.3 degrees into 0.5 m of water";
  r.code_version = code_version();
  r.notes = notes(o, base, compared);
  r.figures = figures(base, compared, true_mass);
  r.tables.push_back(runs_table(compared));
  DropTestComparison drop = compare_with_drop_test(true_mass, base.wedge->geometry.deadrise_deg, o.reference_dirs);
  r.notes.insert(r.notes.end(), drop.not_found.begin(), drop.not_found.end());
  if (!drop.table.rows.empty()) r.tables.push_back(drop.table);
  r.verdicts = book.finish();
  r.wall_seconds = clock.seconds();
  return r;
}

}  // namespace slamsph::verification
