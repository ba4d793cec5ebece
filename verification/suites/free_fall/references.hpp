#pragma once
// Zhirong et al. (2016) drop-test curves, compared when a user supplies them on the reference
// search path (none are in the repository).
#include <filesystem>
#include <string>
#include <vector>

#include "verification/report/results.hpp"
#include "verification/suites/free_fall/measure.hpp"

namespace slamsph::verification::free_fall {

struct DropTestComparison {
  Table table;                         // one row per curve found (L2, relative L2, Linf)
  std::vector<std::string> not_found;  // "reference not available: ..." per missing curve
};

// The true-mass run's keel height, speed and sensor pressures against the curves for
// `deadrise_deg` found on the standard search path with `extra_dirs` added.
DropTestComparison compare_with_drop_test(const FallRun& true_mass, double deadrise_deg,
                                          const std::vector<std::filesystem::path>& extra_dirs);

}  // namespace slamsph::verification::free_fall
