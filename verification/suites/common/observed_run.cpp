#include "verification/suites/common/observed_run.hpp"

#include <utility>

#include "solver/simulation.hpp"

namespace slamsph::verification::suites {

RunResult run_observed(const Scene& scene, const std::filesystem::path& run_dir, Observer observe,
                       std::optional<PreparedStart> prepared) {
  RunOptions options;
  options.out_dir = run_dir.string();
  options.observe = std::move(observe);
  options.prepared = std::move(prepared);
  return run_scene(scene, options);
}

bool steps_remain(const Simulation& sim, std::int64_t steps) { return sim.steps() < steps; }

}  // namespace slamsph::verification::suites
