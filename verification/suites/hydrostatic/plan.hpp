#pragma once
// The scene of one resolution of a hydrostatic plan.
#include <filesystem>

#include "solver/scene.hpp"
#include "verification/suites/hydrostatic/hydrostatic_suite.hpp"

namespace slamsph::verification::hydrostatic {

// The case file with geometry.dx = H / n (H its water depth, so that the lattice surface is the
// case's depth) and the run named <suite>_n<n>; everything else as the case file has it.
Scene resolution_scene(const std::filesystem::path& case_file, const HydrostaticPlan& plan, int n);

}  // namespace slamsph::verification::hydrostatic
