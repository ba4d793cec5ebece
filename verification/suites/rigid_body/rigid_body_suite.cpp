#include "verification/suites/rigid_body/rigid_body_suite.hpp"

#include "solver/version.hpp"
#include "verification/suites/rigid_body/figures.hpp"
#include "verification/suites/rigid_body/judge.hpp"
#include "verification/suites/rigid_body/measure.hpp"

namespace slamsph::verification {

SuiteResults run_rigid_body_suite(const std::filesystem::path& metrics_file,
                                  const std::filesystem::path& run_dir) {
  using namespace rigid_body;
  suites::WallClock clock;
  suites::MetricBook book(metrics_file);
  SuiteResults r;
  r.suite = "rigid_body";
  r.title = "The body on its own: free fall, rigid rotation, force balance, floating";
  r.code_version = code_version();
  r.notes.push_back("The four checks and their theory: verification/cases/rigid_body/README.md.");

  const FreeFallMeasure fall = measure_free_fall(run_dir);
  judge_free_fall(book, fall);
  r.figures.push_back(free_fall_figure(fall));
  judge_spin(book, measure_spin(run_dir));
  judge_force_balance(book, measure_force_balance(run_dir));
  const FloatingMeasure floating = measure_floating(run_dir);
  const FloatingValues values = floating_values(floating);
  judge_floating(book, floating, values);
  r.figures.push_back(floating_figure(floating));
  r.notes.push_back(floating_note(floating, values));

  r.verdicts = book.finish();
  r.wall_seconds = clock.seconds();
  return r;
}

}  // namespace slamsph::verification
