#include "solver/run.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>
#include <vector>

#include "solver/run_file.hpp"
#include "solver/simulation.hpp"
#include "solver/version.hpp"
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

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : "\n") + x;
  return s;
}

void snapshot(RunFile& file, Simulation& sim) {
  sim.refresh_pressure();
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
  if (scene.kind == SceneKind::Wedge) {
    // A full body (wedge.layers = 0): its outline's area in particles of dx^2.
    n += outline_area(wedge_outline(scene.wedge)) / (dx * dx);
  }
  return n;
}

bool reusable_run_file(const std::string& path, const Scene& scene) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return false;
  try {
    return RunFileReader::string_attribute(path, "status") == "completed" &&
           RunFileReader::string_attribute(path, "resolved_options") == scene.resolved_options();
  } catch (const std::exception&) {
    return false;
  }
}

RunResult run_scene(const Scene& scene, const RunOptions& options) {
  RunResult result;
  const int threads = options.threads > 0 ? options.threads : scene.run.threads;
  if (threads > 0) omp_set_num_threads(threads);
  result.threads = omp_get_max_threads();

  const std::string dir = options.out_dir.empty() ? scene.output.directory : options.out_dir;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw RunFileError("cannot create output directory " + dir + ": " + ec.message());
  RunFile file((std::filesystem::path(dir) / (scene.name + ".h5")).string());
  result.run_file = file.path();
  result.xdmf_file = file.xdmf_path();

  const auto wall_start = std::chrono::steady_clock::now();
  auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  file.set_attribute("code_version", std::string(code_version()));
  file.set_attribute("scene_name", scene.name);
  file.set_attribute("case_file", scene.source_path);
  file.set_attribute("case_text", scene.source_text);
  file.set_attribute("overrides", join(scene.overrides));
  file.set_attribute("resolved_options", scene.resolved_options());
  file.set_attribute("start_time", utc_now());
  file.set_attribute("threads", static_cast<std::int64_t>(result.threads));
  file.set_status("running");

  Simulation sim = options.prepared
                       ? Simulation(scene, options.prepared->particles, options.prepared->domain)
                       : Simulation(scene);
  const Particles& P = sim.particles();
  result.particles = P.size();
  file.set_attribute("particles", static_cast<std::int64_t>(P.size()));
  file.set_attribute("fluid_particles", static_cast<std::int64_t>(P.count(Phase::Fluid)));
  file.set_attribute("smoothing_length", sim.smoothing_length());
  file.set_attribute("sound_speed", scene.sound_speed());

  std::vector<std::string> columns{"time", "dt", "kinetic_energy", "fluid_mass",
                                   "max_density_deviation", "max_speed", "free_surface_particles"};
  for (const auto& probe : scene.probes) columns.push_back("probe_" + probe.name);
  const std::size_t body_column = columns.size();
  const bool linear_sensors = scene.sensors.reading == SensorReading::Linear;
  if (sim.body()) {
    // The keel's height above the still surface, its vertical velocity, the fluid force on the
    // body, and each face sensor's pressure with its Shepard weight (about 1/2 with full fluid
    // support on one side of a flat face, less where the support is cut off), and the other
    // reading of the same sensor (sensor_k_linear or sensor_k_shepard) to set beside it.
    for (const char* c : {"body_z", "body_vy", "body_force_x", "body_force_y", "body_theta"})
      columns.push_back(c);
    for (std::size_t k = 0; k < sim.body()->sensors.size(); ++k) {
      columns.push_back("sensor_" + std::to_string(k));
      columns.push_back("sensor_" + std::to_string(k) + "_weight");
      columns.push_back("sensor_" + std::to_string(k) + (linear_sensors ? "_shepard" : "_linear"));
    }
    const auto& sensors = sim.body()->sensors;
    std::vector<double> arcs;
    for (const auto& s : sensors) arcs.push_back(s.arc);
    std::ostringstream a;
    a.precision(17);
    for (std::size_t k = 0; k < arcs.size(); ++k) a << (k ? "," : "") << arcs[k];
    file.set_attribute("sensor_arc_lengths", a.str());
    file.set_attribute("still_surface_y", sim.surface());
    file.set_attribute("contact_delay_s", scene.contact_delay());
    file.set_attribute("body_mass", sim.body()->mass.mass);
    file.set_attribute("body_area", sim.body()->mass.area);
    file.set_attribute("body_inertia", sim.body()->mass.inertia);
  }
  file.define_series(columns);
  std::vector<double> row(columns.size());
  auto record = [&] {
    sim.refresh_pressure();
    const Diagnostics d = sim.diagnostics();
    row[0] = sim.time();
    row[1] = sim.last_dt();
    row[2] = d.kinetic_energy;
    row[3] = d.fluid_mass;
    row[4] = d.max_density_deviation;
    row[5] = d.max_speed;
    result.largest_fluid_speed = std::max(result.largest_fluid_speed, d.max_speed);
    result.largest_density_deviation =
        std::max(result.largest_density_deviation, d.max_density_deviation);
    row[6] = static_cast<double>(d.free_surface_particles);
    for (std::size_t k = 0; k < scene.probes.size(); ++k)
      row[7 + k] = sim.probe_pressure(scene.probes[k].x, scene.probes[k].y);
    if (const Body* b = sim.body()) {
      std::size_t c = body_column;
      row[c++] = b->keel().y - sim.surface();
      row[c++] = b->keel_vy();
      row[c++] = b->force_x;
      row[c++] = b->force_y;
      row[c++] = b->state.theta;
      for (const ProbeReading& r : sim.sensor_readings()) {
        row[c++] = r.pressure;
        row[c++] = r.weight;
        row[c++] = linear_sensors ? r.shepard : r.linear;
      }
    }
    file.append_series(row);
  };

  record();
  const double start = sim.time();  // negative when the wedge starts above the water
  double next_snapshot = 0.0;
  const double snap_dt = scene.output.snapshot_interval;
  if (snap_dt > 0.0) {
    snapshot(file, sim);
    // Snapshots at whole multiples of the interval, counted from the contact.
    next_snapshot = (std::floor(start / snap_dt + 1e-9) + 1.0) * snap_dt;
  }

  Health health;
  const auto observe = [&] {
    if (!options.observe) return true;
    sim.refresh_pressure();
    return options.observe(sim);
  };
  bool observing = observe();
  const double end = scene.run.end_time;
  // A small tolerance so the last step that lands within rounding of end_time ends the run.
  while (observing && sim.time() < end * (1.0 - 1e-12)) {
    health = sim.step();
    observing = observe();
    const bool last = !health.ok() || !observing || sim.time() >= end * (1.0 - 1e-12);
    if (sim.steps() % scene.output.series_every == 0 || last) record();
    if (snap_dt > 0.0 && (sim.time() >= next_snapshot * (1.0 - 1e-12) || last)) {
      snapshot(file, sim);
      while (next_snapshot <= sim.time() * (1.0 + 1e-12)) next_snapshot += snap_dt;
    }
    if (options.progress && (sim.steps() % scene.output.progress_every == 0 || last)) {
      const double w = wall();
      const double rate = w > 0 ? static_cast<double>(sim.steps()) * static_cast<double>(P.size()) / w : 0.0;
      std::ostringstream o;
      o << std::fixed << std::setprecision(4) << "t = " << sim.time() << " / " << end << " s  step "
        << sim.steps() << "  dt " << std::scientific << std::setprecision(2) << sim.last_dt()
        << " s  ETA " << format_duration(w * (end - sim.time()) / (sim.time() - start)) << "  "
        << std::fixed << std::setprecision(3) << rate / 1e6 << " M particle-steps/s\n";
      *options.progress << o.str() << std::flush;
    }
    if (!health.ok()) break;
  }

  result.wall_seconds = wall();
  result.steps = sim.steps();
  result.simulated_time = sim.time();
  result.completed = health.ok();
  result.failure = to_string(health.failure);
  result.diagnosis = health.diagnosis;
  result.particle_steps_per_second =
      result.wall_seconds > 0 ? static_cast<double>(result.steps) * static_cast<double>(result.particles) / result.wall_seconds
                              : 0.0;
  file.set_attribute("wall_time_s", result.wall_seconds);
  file.set_attribute("steps", static_cast<std::int64_t>(result.steps));
  file.set_attribute("simulated_time_s", result.simulated_time);
  file.set_attribute("particle_steps_per_second", result.particle_steps_per_second);
  file.set_attribute("failure", result.failure);
  result.sound_speed = scene.sound_speed();
  file.set_attribute("largest_fluid_speed", result.largest_fluid_speed);
  file.set_attribute("largest_density_deviation", result.largest_density_deviation);
  file.set_attribute("sound_speed_over_largest_speed", sound_speed_margin(result));
  file.set_status(result.completed ? "completed" : "failed", result.diagnosis);
  return result;
}

}  // namespace slamsph
