#pragma once
// Kernel normalisation suite: every kernel of the solver against its definition (normalisation
// constant derived from the kernel's polynomial, integrals and moments by GSL quadrature, values
// beyond the support, lattice sums and the solver's number density pass), judged against
// verification/cases/kernels/metrics.toml. Method: verification/cases/kernels/README.md. The
// pieces: plan.hpp (what is evaluated), shapes (the kernels written down independently), measure
// (kernel -> numbers, with quadrature and lattice_sums), judge (numbers -> verdicts), figures.
#include <filesystem>

#include "verification/report/results.hpp"

namespace slamsph::verification {

// Runs the suite; the verdicts are those of `metrics_file` (one failed verdict per metric the file
// expects but the suite did not compute, and per computed value the file has no tolerance for).
// Throws only when the metrics file cannot be read or parsed.
SuiteResults run_kernel_suite(const std::filesystem::path& metrics_file);

}  // namespace slamsph::verification
