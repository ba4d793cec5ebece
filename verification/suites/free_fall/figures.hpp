#pragma once
// What the report shows of the free-fall suite: the kinematics beside momentum theory, the sensor
// pressures, the cost of the runs, and the numbers of the set-up and of the comparison.
#include <string>
#include <vector>

#include "solver/scene.hpp"
#include "verification/report/results.hpp"
#include "verification/suites/free_fall/judge.hpp"

namespace slamsph::verification::free_fall {

// Speed, keel height and the first 20 ms of the speed loss, SPH against momentum theory; then the
// sensor pressures of the true-mass body.
std::vector<Figure> figures(const Scene& base, const std::vector<TheoryComparison>& compared,
                            const FallRun& true_mass);

// Body density, mass, particles, steps and wall time of each run with kinematics.
Table runs_table(const std::vector<TheoryComparison>& compared);

// The case in numbers, then per body its speed loss (and its band position where not judged),
// then the mass effect.
std::vector<std::string> notes(const FreeFallOptions& o, const Scene& base,
                               const std::vector<TheoryComparison>& compared);

}  // namespace slamsph::verification::free_fall
