// slamsph command line: `slamsph run CASE.toml [--set key=value ...] [--out DIR] [--threads N]`.
// Exit status: 0 completed, 1 the run stopped with a diagnosis (its run file says "failed"),
// 2 bad input (nothing written).
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>
#include <vector>

#include "solver/run.hpp"
#include "solver/run_file.hpp"
#include "solver/scene.hpp"
#include "solver/version.hpp"

namespace {

int run_command(const std::string& case_file, const std::vector<std::string>& sets,
                const std::string& out, int threads, bool quiet) {
  slamsph::Scene scene;
  try {
    scene = slamsph::load_scene(case_file, sets);
  } catch (const slamsph::SceneError& e) {
    std::cerr << "slamsph: error: " << e.what() << "\n";
    return 2;
  }
  slamsph::RunOptions options;
  options.out_dir = out;
  options.threads = threads;
  options.progress = quiet ? nullptr : &std::cerr;
  try {
    const auto r = slamsph::run_scene(scene, options);
    std::cerr << (r.completed ? "completed" : "FAILED") << ": " << r.steps << " steps to t = "
              << r.simulated_time << " s, " << r.particles << " particles, " << r.wall_seconds
              << " s wall on " << r.threads << " threads, " << r.particle_steps_per_second / 1e6
              << " M particle-steps/s\n";
    if (!r.completed) std::cerr << "slamsph: run stopped: " << r.diagnosis << "\n";
    std::cout << "run file: " << r.run_file << "\n"
              << "paraview: " << r.xdmf_file << "\n";
    return r.completed ? 0 : 1;
  } catch (const slamsph::RunFileError& e) {
    std::cerr << "slamsph: error: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"slamsph: 2-D weakly-compressible SPH for wedge water entry"};
  app.set_version_flag("--version", std::string(slamsph::code_version()));
  app.require_subcommand(1);

  auto* run = app.add_subcommand("run", "Run a case file and write its HDF5 run file");
  std::string case_file, out;
  std::vector<std::string> sets;
  int threads = 0;
  bool quiet = false;
  run->add_option("case", case_file, "Case file (TOML)")->required();
  run->add_option("--set", sets, "Override an option: key=value (dotted key, TOML value)")
      ->take_all();
  run->add_option("--out", out, "Output directory (default: the case's output.directory)");
  run->add_option("--threads", threads, "OpenMP threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  run->add_flag("--quiet", quiet, "No progress lines");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (*run) return run_command(case_file, sets, out, threads, quiet);
  return 2;
}
