#pragma once
// Making the runs of the plan, or reusing them: a run file in the run directory is judged again
// instead of run when the options ask for reuse and reusable_run_file (solver/run.hpp) says it
// holds a completed run of exactly this scene.
#include <string>

#include "solver/scene.hpp"
#include "verification/suites/zhao_faltinsen/measure.hpp"
#include "verification/suites/zhao_faltinsen/zhao_faltinsen_suite.hpp"

namespace slamsph::verification::zhao_faltinsen {

// Runs (or reuses) the scene and reads the run's own record (wall time, threads, particles, steps,
// code version, the fastest fluid particle) from its file. `what` names the run in progress lines.
// What a run file records of its run (wall time, threads, particles, steps, code version, the
// fastest fluid particle); `completed` from its status.
RunSummary recorded_run(const std::string& run_file);

RunSummary make_or_reuse_run(const Scene& scene, const std::string& what,
                            const ZhaoFaltinsenOptions& options);

}  // namespace slamsph::verification::zhao_faltinsen
