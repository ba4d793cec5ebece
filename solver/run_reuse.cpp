// Run reuse (declared in run.hpp): a suite may judge a run file instead of running its scene
// again when the file holds a completed run of that scene.
#include <exception>
#include <filesystem>
#include <string>
#include <system_error>

#include "solver/run.hpp"
#include "solver/run_attributes.hpp"
#include "solver/run_record.hpp"

namespace slamsph {

std::string resolved_options_hash(const Scene& scene) { return options_hash(scene.resolved_options()); }

bool reusable_run_file(const std::string& path, const Scene& scene) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return false;
  try {
    const RunRecord run(path);
    if (!run.has_attribute("resolved_options_hash") || run.status() != "completed") return false;
    const std::string recorded_hash = run.text("resolved_options_hash");
    if (recorded_hash == resolved_options_hash(scene)) return true;
    // The checkpoint interval changes nothing a run computes (a restarted run is the run never
    // stopped, bit for bit: tests/cli/restart.sh), so a run that wrote checkpoints, to go on
    // across a stop, is the same run as one that wrote none.
    Scene same = scene;
    same.output.checkpoint_interval = run.scene().output.checkpoint_interval;
    return recorded_hash == resolved_options_hash(same);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace slamsph
