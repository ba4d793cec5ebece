#pragma once
// Kernel normalisation suite: for every kernel of the solver, the normalisation constant derived
// here from the kernel's polynomial (never taken from the implementation), the implementation
// against that polynomial, integral of W over its support by GSL adaptive quadrature (radial and
// Cartesian), its first moment, the zeroth and first moments of grad W, W and grad W beyond the
// support, and lattice sums (direct, at many offsets, and the solver's own number density pass).
// Every value is judged against verification/cases/kernels/metrics.toml.
#include <filesystem>

#include "verification/report/results.hpp"

namespace slamsph::verification {

// Runs the suite; the verdicts are those of `metrics_file` (one failed verdict per metric the file
// expects but the suite did not compute, and per computed value the file has no tolerance for).
// Throws only when the metrics file cannot be read or parsed.
SuiteResults run_kernel_suite(const std::filesystem::path& metrics_file);

}  // namespace slamsph::verification
