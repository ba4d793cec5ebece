// slamsph command line: `slamsph run CASE.toml [--set key=value ...] [--out DIR] [--threads N]`,
// `slamsph run --restart RUN.h5 [--threads N]` (continues a run from its checkpoint);
// `slamsph keys` lists the keys a case file may hold.
// Exit status: 0 completed, 1 the run stopped with a diagnosis (its run file says "failed") or an
// error no check foresaw (a message; a run file already begun may still say "running"), 2 bad input
// (nothing written), a run file that cannot be written or continued (--restart: unchanged), 130 / 143 stopped by SIGINT / SIGTERM
// (its run file says "interrupted", every row flushed; a second signal exits at once).
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <csignal>
#include <algorithm>
#include <functional>
#include <stdexcept>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "solver/run.hpp"
#include "solver/run_file.hpp"
#include "solver/scene.hpp"
#include "solver/scene_physics.hpp"
#include "solver/version.hpp"
#ifdef SLAMSPH_HAVE_VERIFICATION
#include <filesystem>

#include "verification/report/results.hpp"
#include "verification/suites/compare/compare.hpp"
#include "verification/theory/similarity_solution.hpp"
#endif

namespace {

// The signal that asked the run to stop; the run polls it after every step.
volatile std::sig_atomic_t g_stop_request = 0;

extern "C" void request_stop(int signal) {
  if (g_stop_request != 0) _exit(128 + signal);  // a second signal: at once, as the user asked
  g_stop_request = signal;
}

// SIGINT and SIGTERM end the run cleanly. SIGXFSZ is ignored so that a file-size limit (a full
// disk) makes the write fail with an error the run file layer reports, instead of killing the
// process with the file half written.
void install_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = request_stop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  std::signal(SIGXFSZ, SIG_IGN);
}

// 0 when unknown.
double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

// The last lines of a run, its exit status, and the CLI's errors, for a fresh and a continued
// run alike.
int report_run(const std::function<slamsph::RunResult()>& run, bool quiet) {
  install_signal_handlers();
  try {
    const auto r = run();
    std::cerr << (r.completed ? "completed" : r.interrupted_by ? "INTERRUPTED" : "FAILED") << ": " << r.steps << " steps to t = "
              << r.simulated_time << " s, " << r.particles << " particles, " << r.wall_seconds
              << " s wall on " << r.threads << " threads, " << r.particle_steps_per_second / 1e6
              << " M particle-steps/s\n";
    if (!r.completed) std::cerr << "slamsph: run stopped: " << r.diagnosis << "\n";
    if (r.interrupted_by) std::cerr << "slamsph: the run file holds every row up to there\n";
    const double margin = slamsph::sound_speed_margin(r);
    if (!quiet && margin < slamsph::kSoundSpeedOverFlowSpeed)
      std::cerr << "slamsph: note: c0 = " << r.sound_speed << " m/s is " << std::setprecision(2)
                << margin << " times the fastest fluid particle (" << std::setprecision(3)
                << r.largest_fluid_speed << " m/s); the thesis asks for "
                << slamsph::kSoundSpeedOverFlowSpeed
                << " times (after (3.33)) to keep the density within about 1 %; the largest "
                   "density deviation was "
                << std::setprecision(2) << 100.0 * r.largest_density_deviation << " %\n";
    std::cout << "run file: " << r.run_file << "\n"
              << "paraview: " << r.xdmf_file << "\n";
    if (r.interrupted_by) return 128 + r.interrupted_by;
    return r.completed ? 0 : 1;
  } catch (const slamsph::RunFileError& e) {
    std::cerr << "slamsph: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    // Anything the scene checks did not foresee: a message and a status, not an abort.
    std::cerr << "slamsph: error: the run could not go on: " << e.what() << "\n";
    return 1;
  }
}

slamsph::RunOptions cli_run_options(const std::string& out, int threads, bool quiet) {
  slamsph::RunOptions options;
  options.out_dir = out;
  options.threads = threads;
  options.progress = quiet ? nullptr : &std::cerr;
  options.stop_request = &g_stop_request;
  return options;
}

int run_command(const std::string& case_file, const std::vector<std::string>& sets,
                const std::string& out, int threads, bool quiet) {
  slamsph::Scene scene;
  try {
    scene = slamsph::load_scene(case_file, sets);
  } catch (const slamsph::SceneError& e) {
    std::cerr << "slamsph: error: " << e.what() << "\n";
    return 2;
  }
  // A spacing too fine for this machine's memory is refused before anything is built or written
  // (dx = 0.1 mm in the thesis tank would need 2.8e8 particles and about 200 GB).
  const double particles = slamsph::estimated_particles(scene);
  const double need = particles * slamsph::kBytesPerParticle;
  const double have = physical_memory_bytes();
  if (have > 0.0 && need > 0.8 * have) {
    std::cerr << std::setprecision(3) << "slamsph: error: geometry.dx = " << scene.dx
              << " m would need about " << particles << " particles and " << need / 1e9
              << " GB of memory (about " << slamsph::kBytesPerParticle / 1e3
              << " kB each); this machine has " << have / 1e9 << " GB\n";
    return 2;
  }
  if (!quiet)
    for (const std::string& note : slamsph::advisories(scene, slamsph::resolve(scene))) std::cerr << "slamsph: note: " << note << "\n";
  const slamsph::RunOptions options = cli_run_options(out, threads, quiet);
  return report_run([&] { return slamsph::run_scene(scene, options); }, quiet);
}

// `slamsph keys`: every key a case file may hold, with its default and a line on what it means.
int keys_command() {
  const std::vector<slamsph::CaseKey> keys = slamsph::case_keys();
  const auto shown = [](const slamsph::CaseKey& k) {
    return k.required ? std::string("(required)") : k.literal ? k.default_value : "(" + k.default_value + ")";
  };
  std::size_t key_width = 0, default_width = 0;
  for (const auto& k : keys) {
    key_width = std::max(key_width, k.key.size());
    default_width = std::max(default_width, shown(k).size());
  }
  for (const auto& k : keys)
    std::cout << std::left << std::setw(static_cast<int>(key_width)) << k.key << "  "
              << std::setw(static_cast<int>(default_width)) << shown(k) << "  "
              << (k.wedge_only ? "kind = \"wedge\" only: " : "") << k.doc << "\n";
  return 0;
}

#ifdef SLAMSPH_HAVE_VERIFICATION
// Renders the results files that the verification suites wrote (ctest writes them under the
// build's results/ directory) into Markdown and HTML reports with plots.
// The suites with a results file (<suite>.results.toml) in `dir`, sorted.
std::vector<std::string> suites_with_results(const std::string& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const std::string tail = ".results.toml";
    if (name.size() > tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0)
      found.push_back(name.substr(0, name.size() - tail.size()));
  }
  std::sort(found.begin(), found.end());
  return found;
}

int report_command(std::vector<std::string> suites, const std::string& results_dir,
                   const std::string& out_dir) {
  namespace fs = std::filesystem;
  namespace v = slamsph::verification;
  const std::vector<std::string> available = suites_with_results(results_dir);
  for (const auto& suite : suites)
    if (std::find(available.begin(), available.end(), suite) == available.end()) {
      std::cerr << "slamsph: error: no results for suite " << suite << " in " << results_dir
                << " (found: ";
      for (std::size_t i = 0; i < available.size(); ++i) std::cerr << (i ? ", " : "") << available[i];
      std::cerr << (available.empty() ? "none" : "") << "); run its tests first (ctest -L verification)\n";
      return 2;
    }
  if (suites.empty()) {
    suites = available;
    if (suites.empty()) {
      std::cerr << "slamsph: error: no results files (*.results.toml) in " << results_dir
                << "; run the suites first (ctest -L verification)\n";
      return 2;
    }
  }
  int status = 0;
  for (const auto& suite : suites) {
    const fs::path file = fs::path(results_dir) / (suite + ".results.toml");
    try {
      const v::SuiteResults results = v::read_suite_results(file);
      v::write_report(results, out_dir);
      std::size_t passed = 0;
      for (const auto& verdict : results.verdicts) passed += verdict.passed;
      std::cout << "report: " << (fs::path(out_dir) / (suite + ".md")).string() << " ("
                << passed << " of " << results.verdicts.size() << " checks pass)\n";
    } catch (const std::exception& e) {
      std::cerr << "slamsph: error: " << e.what() << "\n";
      status = 2;
    }
  }
  return status;
}

// slamsph similarity --deadrise B [--out DIR]: the self-similar wedge-entry solution, Cp(zeta) on
// the face as a reference-curve CSV and a figure (gnuplot, through the report writer).
// A command's errors as the CLI reports them: bad input (std::invalid_argument) exits 2, anything
// else 1, each with one line on stderr.
int with_command_errors(const std::function<int()>& command) {
  try {
    return command();
  } catch (const std::invalid_argument& e) {
    std::cerr << "slamsph: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "slamsph: error: " << e.what() << "\n";
    return 1;
  }
}

int similarity_command(double deadrise, const std::string& out_dir, bool fine) {
  namespace v = slamsph::verification;
  return with_command_errors([&] {
    // Below 30 deg a continuation in deadrise from 30 deg (seconds to minutes on the coarse grid).
    const v::SimilaritySolution s = v::solve_similarity(
        deadrise, fine ? v::similarity_reference_resolution() : v::similarity_coarse_resolution());
    std::ostringstream angle;
    angle << deadrise;
    std::string stem = "similarity_" + angle.str() + "deg";
    std::replace(stem.begin(), stem.end(), '.', 'p');  // a figure name is [a-z0-9_]
    std::filesystem::create_directories(out_dir);
    const auto csv = std::filesystem::path(out_dir) / (stem + ".csv");
    v::write_reference_curve(v::similarity_reference_curve(s), csv);
    v::SuiteResults r;
    r.suite = stem;
    r.title = "Similarity solution, deadrise " + std::to_string(deadrise) + " deg";
    v::Figure f;
    f.name = "cp";
    f.title = r.title, f.xlabel = "zeta = z/(V t)", f.ylabel = "Cp = p/(0.5 rho V^2)";
    v::Series curve{"similarity solution", {}, {}, "lines"};
    for (const auto& p : s.face) curve.x.push_back(p.zeta), curve.y.push_back(p.cp);
    f.series.push_back(curve);
    f.caption = "Pressure on the face from the keel (zeta = -1) to the jet tip.";
    r.figures.push_back(f);
    r.notes.push_back("Cp_max " + std::to_string(s.cp_max) + " at zeta " + std::to_string(s.zeta_max) +
                      "; spray root at zeta " + std::to_string(s.spray_root_zeta) + ", jet tip at zeta " +
                      std::to_string(s.jet_tip_zeta) + "; F/(rho V^3 t) = " +
                      std::to_string(s.force_coefficient) + ".");
    v::write_report(r, out_dir);
    std::cout << "similarity: deadrise " << deadrise << " deg: Cp_max " << s.cp_max << " at zeta "
              << s.zeta_max << ", spray root zeta " << s.spray_root_zeta << ", jet tip zeta "
              << s.jet_tip_zeta << ", F/(rho V^3 t) " << s.force_coefficient << "\n"
              << "similarity: " << csv.string() << ", "
              << (std::filesystem::path(out_dir) / (stem + "_cp.png")).string() << "\n";
    return 0;
  });
}

// slamsph compare RUN.h5 ... [--curve CSV ...] [--series COLUMN=CSV ...] [--settle S] [--out DIR]
// [--name NAME]: wedge runs measured against the similarity solution of their deadrise and the
// supplied curves, still tanks against hydrostatics, any series against a supplied history.
int compare_command(const slamsph::verification::CompareOptions& options,
                    const std::string& out_dir) {
  namespace v = slamsph::verification;
  return with_command_errors([&] {
    const v::RunComparison c = v::compare_runs(options);
    v::write_suite_results(c.results, out_dir);
    v::write_report(c.results, out_dir);
    for (const std::string& line : c.lines) std::cout << "compare: " << line << "\n";
    std::cout << "compare: " << (std::filesystem::path(out_dir) / (options.name + ".md")).string()
              << "\n";
    return 0;
  });
}
#endif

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
  std::string restart;
  run->add_option("case", case_file, "Case file (TOML)");
  run->add_option("--restart", restart,
                  "Continue the run of this run file from its checkpoint, into the same file "
                  "(with --threads at most)");
  run->add_option("--set", sets, "Override an option: key=value (dotted key, TOML value)")
      ->take_all();
  run->add_option("--out", out, "Output directory (default: the case's output.directory)");
  run->add_option("--threads", threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(0, 4096));
  run->add_flag("--quiet", quiet, "No progress lines");

  auto* keys = app.add_subcommand("keys", "List every case-file key with its default and meaning");

#ifdef SLAMSPH_HAVE_VERIFICATION
  auto* report = app.add_subcommand("report", "Write Markdown/HTML reports with plots from suite results");
  std::vector<std::string> suites;
  std::string results_dir = SLAMSPH_DEFAULT_RESULTS_DIR, reports_dir = SLAMSPH_DEFAULT_REPORTS_DIR;
  report->add_option("suites", suites, "Suites to report (default: every results file found)");
  report->add_option("--results", results_dir, "Directory of <suite>.results.toml files")
      ->capture_default_str();
  report->add_option("--out", reports_dir, "Where the reports go")->capture_default_str();

  auto* similarity = app.add_subcommand(
      "similarity", "Solve the self-similar wedge entry: Cp(zeta) as CSV and figure");
  double deadrise = 0.0;
  std::string similarity_out = ".";
  similarity->add_option("--deadrise", deadrise, "Deadrise angle in degrees (4 to 80)")
      ->required()
      ->check(CLI::Range(4.0, 80.0));
  similarity->add_option("--out", similarity_out, "Output directory")->capture_default_str();
  bool similarity_fine = false;
  similarity->add_flag("--fine", similarity_fine,
                       "The reference grid (half the coarse spacing; several times slower)");

  auto* compare = app.add_subcommand(
      "compare",
      "Measure run files: constant-velocity wedges against the similarity solution of their "
      "deadrise and supplied Cp(zeta) curves, still tanks against hydrostatics: a report");
  slamsph::verification::CompareOptions compare_options;
  std::string compare_out = ".";
  compare->add_option("runs", compare_options.run_files,
                      "Run files (HDF5); runs of one case at several dx form a ladder")
      ->required();
  compare->add_option("--curve", compare_options.curves,
                      "A Cp(zeta) curve to compare with (reference-curve CSV: '#' provenance "
                      "lines, a header, zeta,Cp rows); may be given more than once");
  compare->add_option("--series", compare_options.series,
                      "COLUMN=CURVE.csv: a /series column of every run (body_vy, body_force_y, "
                      "probe_<name>, ...) against a curve of t [s] (the run file's time) and the "
                      "column's SI unit; may be given more than once");
  compare->add_option("--settle", compare_options.settle_time,
                      "Still tanks: start of the averaging window [s] (default: the hydrostatic "
                      "suite's settling time, 0.5 s)")
      ->check(CLI::Range(0.0, 1e9));
  compare->add_option("--out", compare_out, "Output directory")->capture_default_str();
  compare->add_option("--name", compare_options.name, "Report name ([a-z0-9_]+)")
      ->capture_default_str()
      ->check([](const std::string& n) {
        return slamsph::verification::valid_file_stem(n) ? std::string()
                                                         : std::string("a name of [a-z0-9_]+");
      });
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (*run) {
    if (restart.empty() == case_file.empty() || (!restart.empty() && (!sets.empty() || !out.empty()))) {
      std::cerr << "slamsph: error: run takes a case file, or --restart RUN.h5 without a case, "
                   "--set or --out (the run file's scene and place are kept)\n";
      return 2;
    }
    if (!restart.empty()) {
      const slamsph::RunOptions options = cli_run_options("", threads, quiet);
      return report_run([&] { return slamsph::continue_run(restart, options); }, quiet);
    }
    return run_command(case_file, sets, out, threads, quiet);
  }
  if (*keys) return keys_command();
#ifdef SLAMSPH_HAVE_VERIFICATION
  if (*report) return report_command(suites, results_dir, reports_dir);
  if (*similarity) return similarity_command(deadrise, similarity_out, similarity_fine);
  if (*compare) return compare_command(compare_options, compare_out);
#endif
  return 2;
}
