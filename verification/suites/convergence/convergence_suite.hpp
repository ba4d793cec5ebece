#pragma once
// Derivative convergence suite: SPH interpolation and gradients of smooth fields on refined
// lattices at fixed h/dx, uniform and randomly perturbed (fixed seed), plain and with the kernel
// gradient correction (3.37-3.38), and the solver's own continuity (3.34) and momentum pressure
// (3.35) terms on prescribed smooth fields; observed orders from least-squares fits of log(error)
// on log(dx), judged against verification/cases/convergence/metrics.toml. Method:
// verification/cases/convergence/README.md. The pieces: plan (which lattices, kernels and
// operators), fields (the exact solutions), measure (particles -> error norms), series (levels ->
// orders), judge (numbers -> verdicts), figures.
#include <filesystem>
#include <string>
#include <vector>

#include "verification/report/results.hpp"

namespace slamsph::verification {

// The operators the suite measures (the names used in metric names and verdict case names).
const std::vector<std::string>& convergence_operators();
// The lattices: "uniform" and "perturbed".
const std::vector<std::string>& convergence_lattices();
// The kernels it runs ("quintic", ...).
const std::vector<std::string>& convergence_kernels();

// Runs the suite. Verdict case names are "<kernel>/<lattice>/<operator>" (or
// "<kernel>/<lattice>" for lattice-wide checks); metric names "<kernel>.<lattice>.<operator>.<what>"
// as in the metrics file. Throws only when the metrics file cannot be read or parsed.
SuiteResults run_convergence_suite(const std::filesystem::path& metrics_file);

}  // namespace slamsph::verification
