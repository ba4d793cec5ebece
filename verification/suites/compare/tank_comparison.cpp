// Still tanks in `slamsph compare`: each probe of the run file's series against hydrostatics, as
// the hydrostatic suite judges its probes (hydrostatic_excess and window_mean of
// verification/suites/hydrostatic/windows.hpp), with the run's cost.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/run_record.hpp"
#include "solver/scene.hpp"
#include "verification/metrics/verdict.hpp"
#include "verification/suites/compare/compare_parts.hpp"
#include "verification/suites/hydrostatic/windows.hpp"

namespace slamsph::verification::compare {

namespace {

std::string g3(double v) { return format_significant(v, 3); }

struct ProbeExcess {
  std::string probe;
  double depth = 0.0, mean = 0.0, rms = 0.0, largest = 0.0;
  std::size_t rows = 0;
};

struct TankRun {
  std::string file;
  double end = 0.0, wall = 0.0, rate = 0.0;
  std::int64_t threads = 0, particles = 0, steps = 0;
  std::string status, preset;
  std::vector<ProbeExcess> probes;
};

TankRun measure_tank(const std::string& path, double settle) {
  const RunRecord record(path);
  const Scene scene = record.scene();
  TankRun r;
  r.file = file_name(path);
  r.status = record.status();
  r.preset = to_string(scene.scheme.preset);
  const double g = std::fabs(scene.gravity), H = scene.tank.water_depth, rho0 = scene.fluid.rho0;
  if (!(g > 0.0))
    throw std::invalid_argument(fmt::format(
        "compare: {}: gravity is off, so the still tank has no hydrostatic pressure to compare "
        "with",
        r.file));
  if (scene.probes.empty())
    throw std::invalid_argument(
        fmt::format("compare: {}: the tank has no [[probes]] to compare with hydrostatics", r.file));
  const std::vector<double> t = record.series("time");
  r.end = t.empty() ? 0.0 : t.back();
  if (!(r.end > settle))
    throw std::invalid_argument(fmt::format(
        "compare: {}: the run reaches t = {} s ({}), not past the settling time {} s where the "
        "hydrostatic window starts: run it longer or give --settle",
        r.file, g3(r.end), r.status, g3(settle)));
  r.wall = record.number("wall_time_s");
  r.rate = record.number("particle_steps_per_second");
  r.threads = record.integer("threads");
  r.particles = record.integer("particles");
  r.steps = record.integer("steps");
  for (const Probe& probe : scene.probes) {
    const std::vector<double> p = record.series("probe_" + probe.name);
    std::vector<double> e(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) e[i] = hydrostatic::hydrostatic_excess(p[i], probe.y, H, rho0, g);
    ProbeExcess x;
    x.probe = probe.name;
    x.depth = H - probe.y;
    x.mean = hydrostatic::window_mean(t, e, settle, r.end);
    x.rms = hydrostatic::window_rms(t, e, settle, r.end);
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= settle - 1e-12) {
        x.largest = std::max(x.largest, std::fabs(e[i]));
        ++x.rows;
      }
    r.probes.push_back(x);
  }
  return r;
}

}  // namespace

void compare_tank_runs(const std::vector<std::string>& run_files, double settle, bool required,
                       RunComparison& out) {
  Table t;
  t.title = "Still tanks: probe pressure against rho0 g d, in % of rho0 g H, over t in [settle, end]";
  t.header = {"run",  "preset", "probe (depth)", "window [s]", "rows", "time-mean excess",
              "rms about the mean", "largest |excess|", "wall [s]", "threads", "particles",
              "particle-steps/s"};
  for (const std::string& path : run_files) {
    TankRun r;
    try {
      r = measure_tank(path, settle);
    } catch (const std::invalid_argument& e) {
      if (required) throw;
      out.results.notes.push_back(std::string("Not compared with hydrostatics: ") + e.what() + ".");
      continue;
    } catch (const std::exception& e) {
      throw std::invalid_argument(fmt::format("compare: {}: {}", file_name(path), e.what()));
    }
    for (const ProbeExcess& x : r.probes) {
      t.rows.push_back({r.file, r.preset, fmt::format("{} ({} m)", x.probe, g3(x.depth)),
                        fmt::format("{} to {}", g3(settle), g3(r.end)), std::to_string(x.rows),
                        fmt::format("{:+.2f} %", 100.0 * x.mean), fmt::format("{:.2f} %", 100.0 * x.rms),
                        fmt::format("{:.2f} %", 100.0 * x.largest), fmt::format("{:.1f}", r.wall),
                        std::to_string(r.threads), std::to_string(r.particles), g3(r.rate)});
      out.lines.push_back(fmt::format(
          "{} ({}): probe {} (depth {} m): time-mean excess {:+.2f} % of rho0 g H over t in [{}, "
          "{}] s ({} rows), rms about it {:.2f} %; wall {:.1f} s on {} threads, {} particle-steps/s",
          r.file, r.preset, x.probe, g3(x.depth), 100.0 * x.mean, g3(settle), g3(r.end), x.rows,
          100.0 * x.rms, r.wall, r.threads, g3(r.rate)));
    }
    if (r.status != "completed")
      out.results.notes.push_back(fmt::format(
          "{}: the run file says \"{}\" at t = {} s; it is measured on the rows it holds.", r.file,
          r.status, g3(r.end)));
  }
  if (t.rows.empty()) return;
  out.results.tables.push_back(t);
  out.results.notes.push_back(fmt::format(
      "Still tanks: each probe's pressure as the run file's series records it (the probe's Shepard "
      "reading), its excess (p - rho0 g d) / (rho0 g H) at depth d = H - y, and the time mean over "
      "t in [{} s, end] (the hydrostatic suite's measure, verification/suites/hydrostatic/; the "
      "window starts at {} s, the suite's settling time unless --settle says otherwise). The "
      "series holds every output.series_every-th step, so the mean is over those rows.",
      g3(settle), g3(settle)));
}

}  // namespace slamsph::verification::compare
