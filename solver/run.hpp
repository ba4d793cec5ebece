#pragma once
// Runs a scene to its end time (or to a named failure) and writes its HDF5 run file.
#include <csignal>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>

#include "solver/cell_grid.hpp"
#include "solver/particles.hpp"
#include "solver/scene.hpp"

namespace slamsph {

class Simulation;

// A particle set prepared by the caller, run in its own domain instead of the scene's geometry
// (the rigid-body checks run a body alone, without a tank).
struct PreparedStart {
  Particles particles;
  Box domain;
};

struct RunOptions {
  std::string out_dir;       // overrides the scene's output.directory when not empty
  int threads = 0;           // overrides run.threads when > 0
  std::ostream* progress = nullptr;  // progress lines go here (stderr in the CLI); null = silent
  // Called once the simulation is built and after every healthy step, with the pressure
  // consistent with the density: for suites that measure what the run file does not hold. The
  // run stops early when it returns false. The run sets OpenMP's thread count back when it ends.
  std::function<bool(const Simulation&)> observe;
  std::optional<PreparedStart> prepared;
  // Polled after every step: a non-zero value (a signal number) asks the run to stop cleanly
  // there, its rows and file flushed and its status "interrupted" (with a checkpoint there when
  // output.checkpoint_interval > 0, so that continue_run goes on from it). The library installs no signal
  // handler; the CLI points this at the flag its SIGINT and SIGTERM handler sets.
  const volatile std::sig_atomic_t* stop_request = nullptr;
};

struct RunResult {
  bool completed = false;    // reached end_time healthy
  int interrupted_by = 0;    // the stop request's value (a signal number) when it ended the run
  std::string run_file, xdmf_file;
  std::string failure;       // Failure name, "none" when completed
  std::string diagnosis;
  double wall_seconds = 0.0;
  double simulated_time = 0.0;
  std::int64_t steps = 0;
  std::size_t particles = 0;
  int threads = 1;
  double particle_steps_per_second = 0.0;
  double sound_speed = 0.0;  // c0 of the scene
  // Over the recorded series rows: the fastest fluid particle and the largest |rho / rho0 - 1|.
  double largest_fluid_speed = 0.0;
  double largest_density_deviation = 0.0;
};

// The thesis's rule for the speed of sound (after (3.33)): c0 at least ten times the largest
// flow speed keeps density variations within about 1 %.
inline constexpr double kSoundSpeedOverFlowSpeed = 10.0;
// c0 over the fastest fluid particle (infinite if nothing moved).
double sound_speed_margin(double sound_speed, double largest_fluid_speed);
inline double sound_speed_margin(const RunResult& r) {
  return sound_speed_margin(r.sound_speed, r.largest_fluid_speed);
}

// How many particles the scene will hold (tank, walls and a full wedge), from the geometry alone,
// so that a spacing too fine for the machine is refused before anything is built.
double estimated_particles(const Scene& scene);
// Memory per particle of a run, measured with the wedge case (maximum resident set of the 30 deg
// case at dx = 10 and 5 mm, 31 621 and 121 560 particles: 43.4 and 105.7 MB at 0c6efec, 0.69 kB
// per particle between them: the particle fields, the neighbour lists of about 50 entries, the
// cell grid, the pair loops' packed neighbour records of 48 B). Rounded up, so that the refusal
// errs on the side of the machine.
inline constexpr double kBytesPerParticle = 750.0;

// The key of run reuse: options_hash (run_attributes.hpp) of the scene's resolved options, which
// the run file records as resolved_options_hash.
std::string resolved_options_hash(const Scene& scene);

// Whether the run file at `path` holds a completed run of exactly this scene (the hash of its
// resolved options, output.checkpoint_interval aside), so that a suite may judge it instead of
// running it again. False for a missing or unreadable file, and for one written before the hash
// was recorded.
bool reusable_run_file(const std::string& path, const Scene& scene);

// The run file records the scene (run_attributes.hpp) and one series row (series_columns.hpp)
// every output.series_every steps and at the end, flushed at least every output.flush_seconds of
// wall time. Throws RunFileError when the run file cannot be written; a stop request ends it
// "interrupted"; every other problem of the run ends it with completed = false and the run file
// marked "failed".
// With output.checkpoint_interval > 0 the run file also holds the latest checkpoint, taken every
// interval of simulated time and where a stop request ends the run (solver/checkpoint.hpp).
RunResult run_scene(const Scene& scene, const RunOptions& options);

// Continues the run of the run file at `path` from its checkpoint to the end time, into the same
// file: the scene and options are the file's, the series rows and snapshots written after the
// checkpoint are removed, and the rows that follow are those the run would have written had it
// not stopped (bit for bit at the same thread count; options.threads > 0 overrides the file's).
// options.out_dir and options.prepared are not used. Throws RunFileError, with the file
// unchanged, when it has no complete checkpoint, is completed, was written by another code
// version, or its checkpoint cannot be read or does not fit its scene.
RunResult continue_run(const std::string& path, const RunOptions& options);

}  // namespace slamsph
