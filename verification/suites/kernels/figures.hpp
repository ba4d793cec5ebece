#pragma once
// Numbers -> the report: the table of constants, integrals and lattice sums, the shape and
// lattice-sum figures, and the notes (the run's numbers; the method is in the case README).
#include <string>
#include <vector>

#include "verification/report/results.hpp"
#include "verification/suites/kernels/measure.hpp"

namespace slamsph::verification::suites::kernels {

Table kernel_table(const std::vector<KernelMeasurement>& kernels);
std::vector<Figure> kernel_figures(const std::vector<KernelMeasurement>& kernels);
std::vector<std::string> kernel_notes(const std::vector<KernelMeasurement>& kernels);

}  // namespace slamsph::verification::suites::kernels
