#pragma once
// A suite's own run: run_scene with an observer that measures what the run file does not hold,
// the run file written into the suite's run directory.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>

#include "solver/run.hpp"
#include "solver/scene.hpp"

namespace slamsph {
class Simulation;
}

namespace slamsph::verification::suites {

using Observer = std::function<bool(const Simulation&)>;

// Runs `scene` (or `prepared`, in its own domain) with `observe` called once the simulation is
// built and after every step; the run file is <run_dir>/<scene.name>.h5.
RunResult run_observed(const Scene& scene, const std::filesystem::path& run_dir, Observer observe,
                       std::optional<PreparedStart> prepared = std::nullopt);

// The observer's answer for a check defined by a number of steps: go on until `steps` are done.
bool steps_remain(const Simulation& sim, std::int64_t steps);

}  // namespace slamsph::verification::suites
