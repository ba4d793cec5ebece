#pragma once
// Numbers -> verdicts: each measured value of a kernel against its metric "<kernel>.<what>" of
// verification/cases/kernels/metrics.toml, filed under the kernel's name.
#include "verification/suites/common/suite_support.hpp"
#include "verification/suites/kernels/measure.hpp"

namespace slamsph::verification::suites::kernels {

void judge_kernel(const KernelMeasurement& m, MetricBook& book);

}  // namespace slamsph::verification::suites::kernels
