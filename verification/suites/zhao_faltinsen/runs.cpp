#include "verification/suites/zhao_faltinsen/runs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <ostream>
#include <string>

#include "solver/run.hpp"
#include "solver/run_file.hpp"

namespace slamsph::verification::zhao_faltinsen {

namespace {

RunSummary run_afresh(const Scene& scene, const std::string& what, const ZhaoFaltinsenOptions& opt) {
  if (opt.progress) *opt.progress << "zhao_faltinsen: " << what << " ...\n" << std::flush;
  RunOptions ro;
  ro.out_dir = opt.run_dir.string();
  ro.threads = opt.threads;
  ro.progress = opt.progress;
  const RunResult rr = run_scene(scene, ro);
  RunSummary r;
  r.run_file = rr.run_file;
  r.completed = rr.completed;
  r.failure = rr.failure;
  r.diagnosis = rr.diagnosis;
  if (opt.progress)
    *opt.progress << fmt::format(
                         "zhao_faltinsen: {}: {} steps, {} particles, {:.1f} s on {} threads{}\n",
                         what, rr.steps, rr.particles, rr.wall_seconds, rr.threads,
                         rr.completed ? "" : " FAILED: " + rr.diagnosis)
                  << std::flush;
  return r;
}

void read_record(RunSummary& r) {
  r.wall = RunFileReader::double_attribute(r.run_file, "wall_time_s");
  r.threads = RunFileReader::double_attribute(r.run_file, "threads");
  r.particles = RunFileReader::double_attribute(r.run_file, "particles");
  r.steps = RunFileReader::double_attribute(r.run_file, "steps");
  r.code_version = RunFileReader::string_attribute(r.run_file, "code_version");
  for (double u : RunFileReader::series(r.run_file, "max_speed"))
    r.largest_speed = std::max(r.largest_speed, u);
}

}  // namespace

RunSummary recorded_run(const std::string& run_file) {
  RunSummary r;
  r.run_file = run_file;
  r.completed = RunFileReader::string_attribute(run_file, "status") == "completed";
  read_record(r);
  return r;
}

RunSummary make_or_reuse_run(const Scene& scene, const std::string& what,
                            const ZhaoFaltinsenOptions& opt) {
  const std::string file = (opt.run_dir / (scene.name + ".h5")).string();
  RunSummary r;
  if (opt.reuse_runs && reusable_run_file(file, scene)) {
    r.reused = true;
    r.completed = true;
    r.run_file = file;
    if (opt.progress) *opt.progress << "zhao_faltinsen: reusing " << file << "\n" << std::flush;
  } else {
    r = run_afresh(scene, what, opt);
  }
  read_record(r);
  return r;
}

}  // namespace slamsph::verification::zhao_faltinsen
