#include "verification/suites/common/observed_run.hpp"

#include <omp.h>

#include <utility>

#include "solver/simulation.hpp"

namespace slamsph::verification::suites {

namespace {

class ThreadCountGuard {
 public:
  ThreadCountGuard() : before_(omp_get_max_threads()) {}
  ~ThreadCountGuard() { omp_set_num_threads(before_); }
  ThreadCountGuard(const ThreadCountGuard&) = delete;
  ThreadCountGuard& operator=(const ThreadCountGuard&) = delete;

 private:
  int before_;
};

}  // namespace

RunResult run_observed(const Scene& scene, const std::filesystem::path& run_dir, Observer observe,
                       std::optional<PreparedStart> prepared) {
  const ThreadCountGuard threads;
  RunOptions options;
  options.out_dir = run_dir.string();
  options.observe = std::move(observe);
  options.prepared = std::move(prepared);
  return run_scene(scene, options);
}

bool steps_remain(const Simulation& sim, std::int64_t steps) { return sim.steps() < steps; }

}  // namespace slamsph::verification::suites
