#include "verification/suites/convergence/convergence_suite.hpp"

#include "solver/version.hpp"
#include "verification/suites/common/suite_support.hpp"
#include "verification/suites/convergence/figures.hpp"
#include "verification/suites/convergence/judge.hpp"
#include "verification/suites/convergence/plan.hpp"
#include "verification/suites/convergence/series.hpp"

namespace slamsph::verification {

const std::vector<std::string>& convergence_operators() { return suites::convergence::operator_list(); }
const std::vector<std::string>& convergence_lattices() { return suites::convergence::lattice_list(); }
const std::vector<std::string>& convergence_kernels() { return suites::convergence::kernel_list(); }

SuiteResults run_convergence_suite(const std::filesystem::path& metrics_file) {
  using namespace suites::convergence;
  const suites::WallClock clock;
  suites::MetricBook book(metrics_file);
  SuiteResults res;
  res.suite = "convergence";
  res.title = "Derivative convergence";
  res.code_version = code_version();
  res.notes.push_back(setup_note());

  Table orders = orders_table();
  for (const std::string& kernel : kernel_list())
    for (const std::string& lattice : lattice_list()) {
      const LatticeSeries s = measure_series(kernel, lattice);
      judge_series(s, book);
      add_order_rows(s, orders);
      res.figures.push_back(series_figure(s));
      res.notes.push_back(series_note(s));
    }
  res.tables.push_back(orders);
  res.verdicts = book.finish();
  res.wall_seconds = clock.seconds();
  return res;
}

}  // namespace slamsph::verification
