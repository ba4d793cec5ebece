#include "verification/suites/hydrostatic/measure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "solver/run_record.hpp"
#include "solver/simulation.hpp"
#include "solver/tank_geometry.hpp"
#include "verification/metrics/verdict.hpp"
#include "verification/suites/common/observed_run.hpp"
#include "verification/suites/hydrostatic/plan.hpp"
#include "verification/suites/hydrostatic/windows.hpp"

namespace slamsph::verification::hydrostatic {

namespace {

constexpr auto kFluid = static_cast<std::uint8_t>(Phase::Fluid);

// Mean psi dx^2 of the fluid particles in each quarter of the still-water depth.
std::vector<double> band_number_density(const Particles& P, double H, double dx) {
  std::vector<double> sum(kBands, 0.0), count(kBands, 0.0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] != kFluid) continue;
    const int b = std::clamp(static_cast<int>(std::floor(P.y[i] / H * kBands)), 0, kBands - 1);
    sum[b] += P.psi[i] * dx * dx;
    count[b] += 1.0;
  }
  for (int b = 0; b < kBands; ++b) sum[b] = count[b] > 0 ? sum[b] / count[b] : kNaN;
  return sum;
}

// The surface level: the mean, over the columns of width dx at least one support from either side
// wall, of the highest fluid particle in the column.
double surface_level(const Particles& P, double width, double dx, double support) {
  const int columns = static_cast<int>(std::round(width / dx));
  const int skip = static_cast<int>(std::ceil(support / dx - 1e-9));
  std::vector<double> top(columns, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] != kFluid) continue;
    const int c = static_cast<int>(std::floor(P.x[i] / dx));
    if (c >= 0 && c < columns) top[c] = std::max(top[c], P.y[i]);
  }
  double sum = 0.0;
  int used = 0;
  for (int c = skip; c < columns - skip; ++c)
    if (std::isfinite(top[c])) {
      sum += top[c];
      ++used;
    }
  return used > 0 ? sum / used : kNaN;
}

// The run's observer: the start state on its first call, then a sample whenever a sampling time
// has come, and the end state when the run reaches T (it then ends the run).
class StillWaterSampler {
 public:
  StillWaterSampler(ResolutionRun& run, const Scene& scene, const HydrostaticPlan& plan)
      : r_(run), probes_(scene.probes), plan_(plan), eps_(1e-9 * std::max(1.0, run.end_time)) {}

  bool operator()(const Simulation& sim) {
    if (!started_) start(sim);
    if (sim.time() >= next_ - eps_) {
      sample(sim);
      next_ += plan_.sample_interval;
    }
    if (sim.time() < r_.end_time - eps_) return true;
    r_.mass_end = sim.diagnostics().fluid_mass;
    r_.psi_end = band_number_density(sim.particles(), r_.H, r_.dx);
    return false;
  }

 private:
  void start(const Simulation& sim);
  void sample(const Simulation& sim);

  ResolutionRun& r_;
  const std::vector<Probe>& probes_;
  const HydrostaticPlan& plan_;
  const double eps_;
  bool started_ = false;
  double next_ = 0.0, support_ = 0.0;
  std::vector<double> x0_, y0_;  // start positions by id
};

void StillWaterSampler::start(const Simulation& sim) {
  started_ = true;
  support_ = sim.scheme().support();
  const Particles& P = sim.particles();
  r_.particles = P.size();
  r_.fluid = P.count(Phase::Fluid);
  std::uint32_t max_id = 0;
  for (std::uint32_t id : P.id) max_id = std::max(max_id, id);
  x0_.assign(max_id + 1u, kNaN);
  y0_.assign(max_id + 1u, kNaN);
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.phase[i] == kFluid) {
      x0_[P.id[i]] = P.x[i];
      y0_[P.id[i]] = P.y[i];
    }
  r_.mass0 = sim.diagnostics().fluid_mass;
  r_.psi_start = band_number_density(P, r_.H, r_.dx);
  r_.probe_err.assign(probes_.size(), {});
  for (int k = 1; k < kProfileDivisions; ++k) r_.profile_depth.push_back(r_.H * k / kProfileDivisions);
  r_.profile_sum.assign(r_.profile_depth.size(), 0.0);
}

void StillWaterSampler::sample(const Simulation& sim) {
  const Particles& P = sim.particles();
  const Diagnostics d = sim.diagnostics();
  double sq = 0.0;
  std::size_t nf = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] != kFluid) continue;
    const double ex = P.x[i] - x0_[P.id[i]], ey = P.y[i] - y0_[P.id[i]];
    sq += ex * ex + ey * ey;
    ++nf;
  }
  r_.t.push_back(sim.time());
  r_.ke.push_back(d.kinetic_energy);
  r_.level.push_back(surface_level(P, r_.width, r_.dx, support_));
  r_.drift.push_back(nf > 0 ? std::sqrt(sq / static_cast<double>(nf)) / r_.dx : kNaN);
  for (std::size_t k = 0; k < probes_.size(); ++k) {
    r_.probe_err[k].push_back(hydrostatic_excess(sim.probe(probes_[k].x, probes_[k].y).pressure,
                                                 probes_[k].y, r_.H, r_.rho0, r_.g));
  }
  if (sim.time() >= plan_.settle_time - 1e-12) {
    const double xc = 0.5 * r_.width;
    for (std::size_t k = 0; k < r_.profile_depth.size(); ++k)
      r_.profile_sum[k] += sim.probe(xc, r_.H - r_.profile_depth[k]).pressure / r_.rho_g_H;
    ++r_.profile_samples;
  }
}

// The scene's numbers the judging needs.
void describe(ResolutionRun& r, const Scene& scene, int n) {
  r.n = n;
  r.label = fmt::format("n{}", n);
  r.dx = scene.dx;
  r.H = lattice_surface(scene);
  r.width = scene.tank.width;
  r.end_time = scene.run.end_time;
  r.g = std::abs(scene.gravity);
  r.rho0 = scene.fluid.rho0;
  r.rho_g_H = r.rho0 * r.g * r.H;
}

}  // namespace

ResolutionRun measure_resolution(const std::filesystem::path& case_file,
                                 const std::filesystem::path& run_dir, const HydrostaticPlan& plan,
                                 int n) {
  const Scene scene = resolution_scene(case_file, plan, n);
  ResolutionRun r;
  describe(r, scene, n);
  StillWaterSampler sampler(r, scene, plan);
  const RunResult run = suites::run_observed(
      scene, run_dir, [&sampler](const Simulation& sim) { return sampler(sim); });
  r.threads = run.threads;
  r.completed = run.completed;
  r.diagnosis = run.diagnosis;
  r.reached = run.simulated_time;
  r.steps = run.steps;
  r.wall = run.wall_seconds;
  // The numbers the run derived from its scene, as its run file records them.
  const RunRecord record(run.run_file);
  r.c0 = record.number("sound_speed");
  r.h = record.number("smoothing_length");
  if (!r.completed) {
    r.mass_end = kNaN;
    r.psi_end.assign(kBands, kNaN);
  }
  return r;
}

std::string run_name(const ResolutionRun& r) {
  return fmt::format("dx = {} mm (H/dx = {})", format_significant(1000.0 * r.dx, 3), r.n);
}

}  // namespace slamsph::verification::hydrostatic
