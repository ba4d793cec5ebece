#include "solver/run.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>
#include <utility>
#include <vector>

#include "solver/checkpoint.hpp"
#include "solver/run_attributes.hpp"
#include "solver/run_file.hpp"
#include "solver/run_record.hpp"
#include "solver/series_columns.hpp"
#include "solver/simulation.hpp"
#include "solver/version.hpp"
#include "solver/wall_clock.hpp"
#include "solver/wedge_geometry.hpp"

namespace slamsph {

namespace {

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "--";
  const auto total = static_cast<long long>(std::llround(s));
  std::ostringstream o;
  if (total >= 3600) o << total / 3600 << "h" << std::setw(2) << std::setfill('0') << (total % 3600) / 60 << "m";
  else if (total >= 60) o << total / 60 << "m" << std::setw(2) << std::setfill('0') << total % 60 << "s";
  else o << total << "s";
  return o.str();
}

// Sets back the OpenMP thread count a run changed, so that a run leaves no global state behind.
class ThreadCountGuard {
 public:
  ThreadCountGuard() : before_(omp_get_max_threads()) {}
  ~ThreadCountGuard() { omp_set_num_threads(before_); }
  ThreadCountGuard(const ThreadCountGuard&) = delete;
  ThreadCountGuard& operator=(const ThreadCountGuard&) = delete;

 private:
  int before_;
};

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : "\n") + x;
  return s;
}

void snapshot(RunFile& file, const Simulation& sim) {
  const Particles& P = sim.particles();
  SnapshotView v;
  v.time = sim.time();
  v.n = P.size();
  v.x = P.x.data();
  v.y = P.y.data();
  v.vx = P.vx.data();
  v.vy = P.vy.data();
  v.p = P.p.data();
  v.rho = P.rho.data();
  v.phase = P.phase.data();
  v.free_surface = P.free_surface.empty() ? nullptr : P.free_surface.data();
  v.id = P.id.data();
  file.write_snapshot(v);
}

// What the run file says before the simulation is built: the case, its options and the start.
void open_record(RunFile& file, const Scene& scene, int threads) {
  const std::string resolved = scene.resolved_options();
  file.set_attribute("code_version", std::string(code_version()));
  file.set_attribute("scene_name", scene.name);
  file.set_attribute("case_file", recorded_case_path(scene.source_path));
  file.set_attribute("case_text", scene.source_text);
  file.set_attribute("overrides", join(scene.overrides));
  file.set_attribute("resolved_options", resolved);
  file.set_attribute("resolved_options_hash", options_hash(resolved));
  file.set_attribute("start_time", utc_now());
  file.set_attribute("threads", static_cast<std::int64_t>(threads));
  file.set_status("running");
}

// The numbers the run derived from its scene, and the body's, once the simulation is built.
void record_derived(RunFile& file, const Simulation& sim) {
  const Particles& P = sim.particles();
  file.set_attribute("particles", static_cast<std::int64_t>(P.size()));
  file.set_attribute("fluid_particles", static_cast<std::int64_t>(P.count(Phase::Fluid)));
  const DerivedQuantities& d = sim.derived();
  file.set_attribute("smoothing_length", d.smoothing_length);
  file.set_attribute("sound_speed", d.sound_speed);
  file.set_attribute("tait_b", d.tait_stiffness);
  file.set_attribute("first_dt", sim.initial_dt());
  file.set_attribute("entry_speed", d.entry_speed);
  file.set_attribute("contact_delay_s", d.contact_delay);
  file.set_attribute("first_echo_time_s", d.first_echo_time);
  if (const RigidBody* b = sim.body()) {
    std::vector<double> arcs;
    for (const auto& s : b->sensors) arcs.push_back(s.arc);
    file.set_attribute("sensor_arc_lengths", arcs);
    file.set_attribute("still_surface_y", sim.surface());
    file.set_attribute("body_mass", b->mass.mass);
    file.set_attribute("body_area", b->mass.area);
    file.set_attribute("body_inertia", b->mass.inertia);
  }
}

// The series of one run: its columns, and the extremes of what it has recorded.
class SeriesRecord {
 public:
  SeriesRecord(RunFile& file, const Simulation& sim, const RunCheckpoint* resumed)
      : file_(file), layout_(sim) {
    file_.define_series(layout_.names());
    if (resumed) {
      largest_speed_ = resumed->largest_speed;
      largest_deviation_ = resumed->largest_deviation;
    }
  }
  void append(const Simulation& sim) {
    const RowState state(sim);
    file_.append_series(layout_.row(state));
    largest_speed_ = std::max(largest_speed_, state.diagnostics.max_speed);
    largest_deviation_ = std::max(largest_deviation_, state.diagnostics.max_density_deviation);
  }
  double largest_speed() const { return largest_speed_; }
  double largest_deviation() const { return largest_deviation_; }

 private:
  RunFile& file_;
  SeriesLayout layout_;
  double largest_speed_ = 0.0, largest_deviation_ = 0.0;
};

// The first whole multiple of `interval` after `time`, in one step however many intervals a time
// step spans; where the interval is below the rounding of the time, the next double after it. The
// snapshot and the checkpoint schedules both advance by it.
double next_multiple_after(double time, double interval) {
  const double now = time * (1.0 + 1e-12);
  const double after = (std::floor(now / interval) + 1.0) * interval;
  return after > time ? after : std::nextafter(now, HUGE_VAL);
}

// Snapshots at whole multiples of output.snapshot_interval, counted from the contact, and one at
// the end.
class SnapshotSchedule {
 public:
  SnapshotSchedule(RunFile& file, Simulation& sim, double interval, const RunCheckpoint* resumed)
      : file_(file), dt_(interval) {
    if (dt_ <= 0.0) return;
    if (resumed) {
      next_ = resumed->next_snapshot;
      return;
    }
    snapshot(file_, sim);
    next_ = (std::floor(sim.time() / dt_ + 1e-9) + 1.0) * dt_;
  }
  // The snapshot of a whole multiple, when one is due; returns whether it wrote one.
  bool regular(Simulation& sim) {
    if (dt_ <= 0.0 || !(sim.time() >= next_ * (1.0 - 1e-12))) return false;
    snapshot(file_, sim);
    if (next_ <= sim.time() * (1.0 + 1e-12)) next_ = next_multiple_after(sim.time(), dt_);
    return true;
  }
  void last(Simulation& sim) {
    if (dt_ > 0.0) snapshot(file_, sim);
  }
  double next() const { return next_; }

 private:
  RunFile& file_;
  double dt_, next_ = 0.0;
};

// The wall time of a run: of this process, after what a run it continues had spent up to its
// checkpoint.
class RunWall {
 public:
  explicit RunWall(double before = 0.0) : before_(before) {}
  double seconds() const { return before_ + clock_.seconds(); }
  double this_process() const { return clock_.seconds(); }

 private:
  double before_;
  WallClock clock_;
};

// The progress line: simulated time, step, dt, ETA and throughput. The rate is the whole run's
// (its steps over its wall time, a continued run's included); the ETA extrapolates this process's
// own pace, since `start` is where this process began.
void print_progress(std::ostream& out, const Simulation& sim, double start, double end,
                    const RunWall& wall) {
  const double total = wall.seconds();
  const double rate =
      total > 0 ? static_cast<double>(sim.steps()) * static_cast<double>(sim.particles().size()) / total
                : 0.0;
  std::ostringstream o;
  o << std::fixed << std::setprecision(4) << "t = " << sim.time() << " / " << end << " s  step "
    << sim.steps() << "  dt " << std::scientific << std::setprecision(2) << sim.last_dt()
    << " s  ETA " << format_duration(wall.this_process() * (end - sim.time()) / (sim.time() - start))
    << "  " << std::fixed << std::setprecision(3) << rate / 1e6 << " M particle-steps/s\n";
  out << o.str() << std::flush;
}

// Flushes the series rows and the file whenever output.flush_seconds of wall time have passed
// since the last flush, so that a killed run loses at most that much; the file records when.
class FlushSchedule {
 public:
  FlushSchedule(RunFile& file, const RunWall& wall, double interval)
      : file_(file), wall_(wall), interval_(interval) {}
  void after_row() {
    const double now = wall_.seconds();
    if (now - last_ < interval_) return;
    last_ = now;
    file_.set_attribute("last_flush_wall_s", now);
    file_.flush();
  }

 private:
  RunFile& file_;
  const RunWall& wall_;
  double interval_, last_ = -std::numeric_limits<double>::infinity();  // the first row flushes
};

// A checkpoint every output.checkpoint_interval of simulated time, and one where a stop request
// ends the run, so that it goes on from where it stopped.
class CheckpointSchedule {
 public:
  CheckpointSchedule(RunFile& file, const Simulation& sim, double interval,
                     const RunCheckpoint* resumed)
      : file_(file), dt_(interval) {
    if (dt_ > 0.0)
      next_ = resumed ? resumed->next_checkpoint : (std::floor(sim.time() / dt_ + 1e-9) + 1.0) * dt_;
  }
  bool due(const Simulation& sim) const { return dt_ > 0.0 && sim.time() >= next_ * (1.0 - 1e-12); }
  void write(const Simulation& sim, const SeriesRecord& series, const SnapshotSchedule& snapshots,
             const RunWall& wall) {
    if (dt_ <= 0.0) return;
    if (next_ <= sim.time() * (1.0 + 1e-12)) next_ = next_multiple_after(sim.time(), dt_);
    RunCheckpoint c;
    c.simulation = sim.state();
    c.next_snapshot = snapshots.next();
    c.next_checkpoint = next_;
    c.largest_speed = series.largest_speed();
    c.largest_deviation = series.largest_deviation();
    c.wall_seconds = wall.seconds();
    file_.write_checkpoint(to_data(std::move(c)));
    file_.set_attribute("checkpoint_time_s", sim.time());  // after it: never ahead of the file
  }

 private:
  RunFile& file_;
  double dt_, next_ = 0.0;
};

// How the loop ended, besides the simulation's health.
struct LoopEnd {
  Health health;
  int stop_request = 0;  // the signal that asked the run to stop, 0 if none
};

// Steps the simulation to end_time, recording rows, snapshots and checkpoints, until it fails,
// the observer says stop or a stop is requested. The observer sees the simulation once before the
// first step and after every step. A run that continues from a checkpoint writes no first row.
// A checkpoint holds what the file has after the step's regular row and snapshot, not the
// extra ones of a last step, so that the run it continues is the run that was not stopped.
LoopEnd run_loop(Simulation& sim, const Scene& scene, const RunOptions& options, RunFile& file,
                 SeriesRecord& series, const RunWall& wall, const RunCheckpoint* resumed) {
  FlushSchedule flushes(file, wall, scene.output.flush_seconds);
  if (!resumed) {
    series.append(sim);
    flushes.after_row();
  }
  const double start = sim.time();  // negative when the wedge starts above the water
  SnapshotSchedule snapshots(file, sim, scene.output.snapshot_interval, resumed);
  CheckpointSchedule checkpoints(file, sim, scene.output.checkpoint_interval, resumed);
  const auto observe = [&] { return !options.observe || options.observe(sim); };
  const auto stop_request = [&] { return options.stop_request ? int(*options.stop_request) : 0; };
  LoopEnd end_state;
  bool observing = observe();
  const double end = scene.run.end_time;
  // A small tolerance so the last step that lands within rounding of end_time ends the run.
  while (observing && sim.time() < end * (1.0 - 1e-12)) {
    end_state.health = sim.step();
    const Health& health = end_state.health;
    // A failed step's state is not the flow's: the observer sees healthy states only.
    observing = health.ok() && observe();
    end_state.stop_request = stop_request();
    const bool reached = sim.time() >= end * (1.0 - 1e-12);
    const bool last = !health.ok() || !observing || end_state.stop_request != 0 || reached;
    const bool regular_row = sim.steps() % scene.output.series_every == 0;
    if (regular_row) {
      series.append(sim);
      flushes.after_row();
    }
    const bool regular_snapshot = snapshots.regular(sim);
    if (health.ok() && !reached && (checkpoints.due(sim) || end_state.stop_request != 0))
      checkpoints.write(sim, series, snapshots, wall);
    if (last && !regular_row) {
      series.append(sim);
      flushes.after_row();
    }
    if (last && !regular_snapshot) snapshots.last(sim);
    if (options.progress && (sim.steps() % scene.output.progress_every == 0 || last))
      print_progress(*options.progress, sim, start, end, wall);
    if (!health.ok() || end_state.stop_request != 0) break;
  }
  return end_state;
}

std::string signal_name(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

// What the run file says at the end: how the run went and the extremes of its series.
void finish_record(RunFile& file, const RunResult& r) {
  file.set_attribute("wall_time_s", r.wall_seconds);
  file.set_attribute("steps", static_cast<std::int64_t>(r.steps));
  file.set_attribute("simulated_time_s", r.simulated_time);
  file.set_attribute("particle_steps_per_second", r.particle_steps_per_second);
  file.set_attribute("failure", r.failure);
  file.set_attribute("largest_fluid_speed", r.largest_fluid_speed);
  file.set_attribute("largest_density_deviation", r.largest_density_deviation);
  file.set_attribute("sound_speed_over_largest_speed", sound_speed_margin(r));
  file.set_status(r.interrupted_by ? "interrupted" : r.completed ? "completed" : "failed",
                  r.diagnosis);
}

RunFile create_run_file(const Scene& scene, const RunOptions& options) {
  const std::string dir = options.out_dir.empty() ? scene.output.directory : options.out_dir;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw RunFileError("cannot create output directory " + dir + ": " + ec.message());
  return RunFile((std::filesystem::path(dir) / (scene.name + ".h5")).string());
}

}  // namespace

double sound_speed_margin(double sound_speed, double largest_fluid_speed) {
  return largest_fluid_speed > 0.0 ? sound_speed / largest_fluid_speed
                                   : std::numeric_limits<double>::infinity();
}

double estimated_particles(const Scene& scene) {
  // The lattice of build_tank, in floating point so that an absurd spacing cannot overflow.
  const double dx = scene.dx;
  const double nx = std::round(scene.tank.width / dx), layers = scene.tank.wall_layers;
  double n = nx * std::round(scene.tank.water_depth / dx) + layers * (nx + 2.0 * layers) +
             2.0 * layers * std::round(scene.tank.height / dx);
  if (scene.wedge.has_value()) {
    // A full body (wedge.layers = 0): its outline's area in particles of dx^2.
    n += outline_area(wedge_outline(scene.wedge->geometry)) / (dx * dx);
  }
  return n;
}

namespace {

// The run from its loop on, fresh or continued from `resumed`: the loop, then what the result and
// the run file say of it.
RunResult drive(const Scene& scene, const RunOptions& options, RunFile& file, Simulation& sim,
                const RunWall& wall, const RunCheckpoint* resumed, RunResult result) {
  SeriesRecord series(file, sim, resumed);
  const LoopEnd loop = run_loop(sim, scene, options, file, series, wall, resumed);
  const Health& health = loop.health;

  result.wall_seconds = wall.seconds();
  result.steps = sim.steps();
  result.simulated_time = sim.time();
  result.completed = health.ok();
  result.failure = to_string(health.failure);
  result.diagnosis = health.diagnosis;
  const bool reached_end = sim.time() >= scene.run.end_time * (1.0 - 1e-12);
  if (loop.stop_request != 0 && health.ok() && !reached_end) {
    std::ostringstream o;
    o << "stopped by " << signal_name(loop.stop_request) << " at t = " << sim.time() << " s of "
      << scene.run.end_time << " s, after " << sim.steps() << " steps";
    if (scene.output.checkpoint_interval > 0.0) o << "; a checkpoint there (--restart goes on)";
    result.interrupted_by = loop.stop_request;
    result.completed = false;
    result.diagnosis = o.str();
  }
  result.particle_steps_per_second =
      result.wall_seconds > 0 ? static_cast<double>(result.steps) * static_cast<double>(result.particles) / result.wall_seconds
                              : 0.0;
  result.sound_speed = sim.derived().sound_speed;
  result.largest_fluid_speed = series.largest_speed();
  result.largest_density_deviation = series.largest_deviation();
  finish_record(file, result);
  return result;
}

int thread_count(const RunOptions& options, int scene_threads) {
  const int threads = options.threads > 0 ? options.threads : scene_threads;
  if (threads > 0) omp_set_num_threads(threads);
  return omp_get_max_threads();
}

}  // namespace

RunResult run_scene(const Scene& scene, const RunOptions& options) {
  RunResult result;
  const ThreadCountGuard restore_threads;  // the caller's OpenMP thread count, after the run
  result.threads = thread_count(options, scene.run.threads);

  RunFile file = create_run_file(scene, options);
  result.run_file = file.path();
  result.xdmf_file = file.xdmf_path();
  const RunWall wall;
  open_record(file, scene, result.threads);
  // A prepared start is not the scene's: a restart could not build it again.
  if (scene.output.checkpoint_interval > 0.0 && !options.prepared)
    file.set_attribute("restart_times_s", std::vector<double>{});

  Simulation sim = options.prepared
                       ? Simulation(scene, options.prepared->particles, options.prepared->domain)
                       : Simulation(scene);
  result.particles = sim.particles().size();
  record_derived(file, sim);
  Scene recorded = scene;
  if (options.prepared) recorded.output.checkpoint_interval = 0.0;
  return drive(recorded, options, file, sim, wall, nullptr, std::move(result));
}

RunResult continue_run(const std::string& path, const RunOptions& options) {
  // Everything is read and checked before the file is changed: a refusal loses nothing.
  Scene scene;
  RunCheckpoint checkpoint;
  std::vector<double> restarts;
  int recorded_threads = 0;
  {
    const RunRecord record(path);
    const std::string version = record.text("code_version");
    if (version != code_version())
      throw RunFileError("run file '" + path + "': written by slamsph " + version +
                         ", cannot be continued by " + std::string(code_version()));
    if (record.status() == "completed")
      throw RunFileError("run file '" + path + "': the run is already completed");
    checkpoint = from_data(record.checkpoint(), path);
    try {
      scene = record.scene();
    } catch (const SceneError& e) {
      throw RunFileError("run file '" + path + "': its resolved options do not read back: " + e.what());
    }
    recorded_threads = static_cast<int>(record.integer("threads"));
    if (record.has_attribute("restart_times_s")) restarts = record.numbers("restart_times_s");
  }
  RunResult result;
  const ThreadCountGuard restore_threads;
  result.threads = thread_count(options, recorded_threads);
  Simulation sim(scene);
  result.particles = sim.particles().size();  // before the restore: this refreshes the pressure
  try {
    sim.restore(std::move(checkpoint.simulation));
  } catch (const std::runtime_error& e) {
    throw RunFileError("run file '" + path + "': its checkpoint does not fit its scene: " + e.what());
  }
  RunFile file(path, RunFile::ContinueFromCheckpoint{});
  result.run_file = file.path();
  result.xdmf_file = file.xdmf_path();
  const RunWall wall(checkpoint.wall_seconds);
  restarts.push_back(sim.time());
  file.set_attribute("restart_times_s", restarts);
  file.set_attribute("threads", static_cast<std::int64_t>(result.threads));
  file.set_status("running");
  return drive(scene, options, file, sim, wall, &checkpoint, std::move(result));
}

}  // namespace slamsph
