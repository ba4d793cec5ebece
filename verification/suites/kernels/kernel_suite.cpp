#include "verification/suites/kernels/kernel_suite.hpp"

#include <vector>

#include "solver/version.hpp"
#include "verification/suites/common/suite_support.hpp"
#include "verification/suites/kernels/figures.hpp"
#include "verification/suites/kernels/judge.hpp"
#include "verification/suites/kernels/measure.hpp"
#include "verification/suites/kernels/shapes.hpp"

namespace slamsph::verification {

SuiteResults run_kernel_suite(const std::filesystem::path& metrics_file) {
  using namespace suites::kernels;
  const suites::WallClock clock;
  suites::MetricBook book(metrics_file);
  SuiteResults res;
  res.suite = "kernels";
  res.title = "Kernel normalisation";
  res.code_version = code_version();

  std::vector<KernelMeasurement> kernels;
  for (const KernelShape& shape : kernel_shapes()) {
    kernels.push_back(measure_kernel(shape));
    judge_kernel(kernels.back(), book);
  }
  res.verdicts = book.finish();
  res.notes = kernel_notes(kernels);
  res.tables.push_back(kernel_table(kernels));
  res.figures = kernel_figures(kernels);
  res.wall_seconds = clock.seconds();
  return res;
}

}  // namespace slamsph::verification
