#include "verification/suites/hydrostatic_suite.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/kernel.hpp"
#include "solver/scene.hpp"
#include "solver/simulation.hpp"
#include "solver/tank_geometry.hpp"
#include "solver/version.hpp"
#include "verification/metrics/convergence.hpp"
#include "verification/suites/common/suite_support.hpp"

namespace slamsph::verification {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The pressure profile of the figures: Shepard probes at x = W/2, depths d = k H / 20, k = 1..19
// (the verdicts use the case file's probes only: those lie a full support from the bottom and from
// the surface, where the one-sided Shepard sum is biased by the pressure gradient).
constexpr int kProfileDivisions = 20;
// Depth bands for the number-density evidence table: quarters of the still-water depth (the top
// one also takes whatever rose above H).
constexpr int kBands = 4;

std::string g3(double v) { return format_significant(v, 3); }
std::string g4(double v) { return format_significant(v, 4); }
std::string percent(double v) { return std::isfinite(v) ? fmt::format("{:+.2f} %", 100.0 * v) : "NaN"; }

// Restores the OpenMP thread count the suite found.
class ThreadGuard {
 public:
  explicit ThreadGuard(int threads) : before_(omp_get_max_threads()) {
    if (threads > 0) omp_set_num_threads(threads);
  }
  ~ThreadGuard() { omp_set_num_threads(before_); }
  ThreadGuard(const ThreadGuard&) = delete;
  ThreadGuard& operator=(const ThreadGuard&) = delete;

 private:
  int before_;
};

struct Run {
  int n = 0;
  std::string label;  // "n25"
  double dx = 0.0, H = 0.0, width = 0.0, c0 = 0.0, h = 0.0, end_time = 0.0, g = 0.0, rho0 = 0.0;
  double rho_g_H = 0.0, mass0 = 0.0, mass_end = kNaN;
  int threads = 0;
  bool completed = false;
  std::string diagnosis;
  double reached = 0.0;
  std::size_t particles = 0, fluid = 0;
  std::int64_t steps = 0;
  double wall = 0.0;
  // Samples.
  std::vector<double> t, ke, level, drift;
  std::vector<std::vector<double>> probe_err;  // [probe][sample]: (p - rho0 g d) / (rho0 g H)
  std::vector<double> profile_depth, profile_sum;  // summed p / (rho0 g H) over the window
  std::size_t profile_samples = 0;
  // Number density psi dx^2 of the fluid by depth band, at the start and at the end.
  std::vector<double> psi_start, psi_end;
};

// Mean psi dx^2 of the fluid particles in each quarter of the still-water depth.
std::vector<double> band_number_density(const Particles& P, double H, double dx) {
  std::vector<double> sum(kBands, 0.0), count(kBands, 0.0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] != static_cast<std::uint8_t>(Phase::Fluid)) continue;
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
    if (P.phase[i] != static_cast<std::uint8_t>(Phase::Fluid)) continue;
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

Run run_resolution(const std::filesystem::path& case_file, const HydrostaticPlan& plan, int n) {
  Run r;
  r.n = n;
  r.label = fmt::format("n{}", n);
  // dx = H / n from the case's water depth, so that the lattice surface is the case's depth.
  const Scene base = load_scene(case_file.string());
  r.dx = base.tank.water_depth / n;
  const Scene scene = load_scene(case_file.string(), {fmt::format("geometry.dx={:.17g}", r.dx)});
  const ThreadGuard threads(scene.run.threads);
  r.threads = omp_get_max_threads();
  r.H = lattice_surface(scene);
  r.width = scene.tank.width;
  r.c0 = scene.sound_speed();
  r.h = scene.smoothing_length();
  r.end_time = scene.run.end_time;
  r.g = std::abs(scene.gravity);
  r.rho0 = scene.fluid.rho0;
  r.rho_g_H = r.rho0 * r.g * r.H;

  const suites::WallClock clock;
  Simulation sim(scene);
  const double support = sim.scheme().support();
  {
    const Particles& P = sim.particles();
    r.particles = P.size();
    r.fluid = P.count(Phase::Fluid);
  }
  // Start positions by id.
  std::vector<double> x0, y0;
  {
    const Particles& P = sim.particles();
    std::uint32_t max_id = 0;
    for (std::uint32_t id : P.id) max_id = std::max(max_id, id);
    x0.assign(max_id + 1u, kNaN);
    y0.assign(max_id + 1u, kNaN);
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.phase[i] == static_cast<std::uint8_t>(Phase::Fluid)) {
        x0[P.id[i]] = P.x[i];
        y0[P.id[i]] = P.y[i];
      }
  }
  r.mass0 = sim.diagnostics().fluid_mass;
  r.psi_start = band_number_density(sim.particles(), r.H, r.dx);
  r.probe_err.assign(scene.probes.size(), {});
  for (int k = 1; k < kProfileDivisions; ++k)
    r.profile_depth.push_back(r.H * k / kProfileDivisions);
  r.profile_sum.assign(r.profile_depth.size(), 0.0);
  const double xc = 0.5 * r.width;

  const auto sample = [&] {
    sim.refresh_pressure();
    const Particles& P = sim.particles();
    const Diagnostics d = sim.diagnostics();
    double sq = 0.0;
    std::size_t nf = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.phase[i] != static_cast<std::uint8_t>(Phase::Fluid)) continue;
      const double ex = P.x[i] - x0[P.id[i]], ey = P.y[i] - y0[P.id[i]];
      sq += ex * ex + ey * ey;
      ++nf;
    }
    r.t.push_back(sim.time());
    r.ke.push_back(d.kinetic_energy);
    r.level.push_back(surface_level(P, r.width, r.dx, support));
    r.drift.push_back(nf > 0 ? std::sqrt(sq / static_cast<double>(nf)) / r.dx : kNaN);
    for (std::size_t k = 0; k < scene.probes.size(); ++k) {
      const Probe& pr = scene.probes[k];
      const double depth = r.H - pr.y;
      r.probe_err[k].push_back((sim.probe(pr.x, pr.y).pressure - r.rho0 * r.g * depth) / r.rho_g_H);
    }
    if (sim.time() >= plan.settle_time - 1e-12) {
      for (std::size_t k = 0; k < r.profile_depth.size(); ++k)
        r.profile_sum[k] += sim.probe(xc, r.H - r.profile_depth[k]).pressure / r.rho_g_H;
      ++r.profile_samples;
    }
  };

  double next = 0.0;
  const double eps = 1e-9 * std::max(1.0, r.end_time);
  r.completed = true;
  while (true) {
    if (sim.time() >= next - eps) {
      sample();
      next += plan.sample_interval;
    }
    if (sim.time() >= r.end_time - eps) break;
    const Health health = sim.step();
    if (!health.ok()) {
      r.completed = false;
      r.diagnosis = health.diagnosis;
      break;
    }
  }
  r.reached = sim.time();
  r.steps = sim.steps();
  r.wall = clock.seconds();
  if (r.completed) {
    r.mass_end = sim.diagnostics().fluid_mass;
    r.psi_end = band_number_density(sim.particles(), r.H, r.dx);
  } else {
    r.psi_end.assign(kBands, kNaN);
  }
  return r;
}

// Mean of v over the samples with t in [lo, hi].
double window_mean(const std::vector<double>& t, const std::vector<double>& v, double lo, double hi) {
  double s = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= lo - 1e-12 && t[i] <= hi + 1e-12) {
      s += v[i];
      ++n;
    }
  return n > 0 ? s / static_cast<double>(n) : kNaN;
}

// Root-mean-square deviation of v from its mean over the samples with t in [lo, hi]: the amplitude
// of what oscillates about the mean there (the acoustic ringing at a probe).
double window_rms(const std::vector<double>& t, const std::vector<double>& v, double lo, double hi) {
  const double mean = window_mean(t, v, lo, hi);
  double s = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= lo - 1e-12 && t[i] <= hi + 1e-12) {
      s += (v[i] - mean) * (v[i] - mean);
      ++n;
    }
  return n > 0 ? std::sqrt(s / static_cast<double>(n)) : kNaN;
}

// Least-squares slope of v on t over [lo, hi], times (hi - lo), over the mean: the relative change
// across the window that a straight line through the samples shows.
double relative_trend(const std::vector<double>& t, const std::vector<double>& v, double lo, double hi) {
  double st = 0, sv = 0, stt = 0, stv = 0;
  double n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= lo - 1e-12 && t[i] <= hi + 1e-12) {
      st += t[i];
      sv += v[i];
      stt += t[i] * t[i];
      stv += t[i] * v[i];
      n += 1;
    }
  if (n < 3) return kNaN;
  const double slope = (n * stv - st * sv) / (n * stt - st * st);
  return slope * (hi - lo) / (sv / n);
}

struct RunMetrics {
  std::vector<double> pressure_error;         // |time-mean error| per probe
  std::vector<double> pressure_error_signed;  // the time-mean error per probe
  double pressure_peak = kNaN, ke_per_mass = kNaN, ke_growth = kNaN, ke_trend = kNaN;
  double particle_drift = kNaN, surface_drift = kNaN, surface_end = kNaN;
  // rms oscillation of the pressure error at the mid-depth probe over the third and the last
  // quarter of the run (the acoustic field: steady, decaying or growing).
  double ringing_q3 = kNaN, ringing_q4 = kNaN;
};

RunMetrics metrics_of(const Run& r, const HydrostaticPlan& plan) {
  RunMetrics m;
  const double T = r.end_time, ts = plan.settle_time;
  m.pressure_error.assign(r.probe_err.size(), kNaN);
  m.pressure_error_signed.assign(r.probe_err.size(), kNaN);
  if (!r.completed) return m;
  double peak = 0.0;
  for (std::size_t k = 0; k < r.probe_err.size(); ++k) {
    const double mean = window_mean(r.t, r.probe_err[k], ts, T);
    m.pressure_error_signed[k] = mean;
    m.pressure_error[k] = std::abs(mean);
    for (std::size_t i = 0; i < r.t.size(); ++i)
      if (r.t[i] >= ts - 1e-12) peak = std::isnan(r.probe_err[k][i]) ? kNaN : std::max(peak, std::abs(r.probe_err[k][i]));
  }
  m.pressure_peak = peak;
  m.ke_per_mass = window_mean(r.t, r.ke, ts, T) / (r.mass0 * r.g * r.H);
  m.ke_growth = window_mean(r.t, r.ke, 0.75 * T, T) / window_mean(r.t, r.ke, 0.5 * T, 0.75 * T);
  m.ke_trend = relative_trend(r.t, r.ke, ts, T);
  if (!r.probe_err.empty()) {
    const std::vector<double>& mid = r.probe_err[r.probe_err.size() / 2];
    m.ringing_q3 = window_rms(r.t, mid, 0.5 * T, 0.75 * T);
    m.ringing_q4 = window_rms(r.t, mid, 0.75 * T, T);
  }
  m.particle_drift = r.drift.back();
  double worst = 0.0;
  for (double l : r.level) worst = std::isnan(l) ? kNaN : std::max(worst, std::abs(l - r.level.front()));
  m.surface_drift = worst / r.dx;
  m.surface_end = (r.level.back() - r.level.front()) / r.dx;
  return m;
}

// Every `stride`-th sample of a time series (the figures need no more than a few hundred points).
Series thin_series(std::string label, const std::vector<double>& t, const std::vector<double>& v,
                   double scale, std::size_t max_points, std::string style = "lines") {
  Series s;
  s.label = std::move(label);
  s.style = std::move(style);
  const std::size_t stride = std::max<std::size_t>(1, (t.size() + max_points - 1) / max_points);
  for (std::size_t i = 0; i < t.size(); i += stride) {
    s.x.push_back(t[i]);
    s.y.push_back(v[i] * scale);
  }
  return s;
}

std::string run_name(const Run& r) {
  return fmt::format("dx = {} mm (H/dx = {})", format_significant(1000.0 * r.dx, 3), r.n);
}

}  // namespace

const HydrostaticPlan& hydrostatic_default_plan() {
  static const HydrostaticPlan p{"default", "hydrostatic", "Hydrostatic equilibrium (still-water tank)",
                                 "tank.toml", {20, 28, 40}, 0.5, 0.005};
  return p;
}

const HydrostaticPlan& hydrostatic_acceptance_plan() {
  static const HydrostaticPlan p{"acceptance", "hydrostatic_acceptance",
                                 "Hydrostatic equilibrium, thesis tank (acceptance sweep)",
                                 "thesis_tank.toml", {50, 70, 100}, 0.5, 0.005};
  return p;
}

SuiteResults run_hydrostatic_suite(const std::filesystem::path& metrics_file,
                                   const HydrostaticPlan& plan, std::ostream* progress) {
  const suites::WallClock clock;
  suites::MetricBook book(metrics_file);
  const std::filesystem::path case_file = metrics_file.parent_path() / plan.case_file;
  const Scene base = load_scene(case_file.string());
  if (plan.layers.size() < 3)
    throw std::invalid_argument("hydrostatic suite: the plan needs at least three resolutions");

  SuiteResults res;
  res.suite = plan.suite;
  res.title = plan.title;
  res.code_version = code_version();

  std::vector<Run> runs;
  std::vector<RunMetrics> metrics;
  for (int n : plan.layers) {
    runs.push_back(run_resolution(case_file, plan, n));
    metrics.push_back(metrics_of(runs.back(), plan));
    const Run& r = runs.back();
    if (progress)
      *progress << fmt::format("hydrostatic {}: {} {} at t = {:.3f} s: {} steps, {} particles, "
                               "{:.1f} s wall on {} threads{}\n",
                               plan.variant, run_name(r), r.completed ? "completed" : "STOPPED",
                               r.reached, r.steps, r.particles, r.wall, r.threads,
                               r.completed ? "" : ": " + r.diagnosis)
                << std::flush;
  }
  const Run& first = runs.front();
  const double T = first.end_time, ts = plan.settle_time;
  const double acoustic_period = 4.0 * first.H / first.c0;

  // ---- verdicts per resolution
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const Run& r = runs[k];
    const RunMetrics& m = metrics[k];
    const std::string cn = plan.variant + "/" + r.label, mb = plan.variant + "." + r.label;
    book.record(cn, mb + ".completed", r.completed ? 1.0 : 0.0);
    for (std::size_t p = 0; p < base.probes.size(); ++p)
      book.record(cn, mb + ".pressure_error." + base.probes[p].name, m.pressure_error[p]);
    book.record(cn, mb + ".pressure_error_peak", m.pressure_peak);
    book.record(cn, mb + ".ke_per_mass", m.ke_per_mass);
    // The Done-when asks for no growth of kinetic energy at the finest resolution; at the coarser
    // ones the ratio is in the values table (measured: 1.068 at dx = 25 mm, 0.85 at 17.9 mm).
    if (k + 1 == runs.size()) book.record(cn, mb + ".ke_growth", m.ke_growth);
    book.record(cn, mb + ".particle_drift", m.particle_drift);
    book.record(cn, mb + ".surface_drift", m.surface_drift);
  }
  // ---- observed orders of the time-mean pressure error
  std::vector<double> dx;
  for (const Run& r : runs) dx.push_back(r.dx);
  Table orders;
  orders.title = "Observed order of the time-mean pressure error |p_mean - rho0 g d| / (rho0 g H) "
                 "(least-squares fit of log error on log dx)";
  orders.header = {"probe", "depth d [m]", "order", "std. error", "R^2"};
  for (const Run& r : runs) orders.header.push_back(r.label + " error");
  Figure conv;
  conv.name = "pressure_error_convergence";
  conv.title = "Time-mean interior pressure error against dx";
  conv.xlabel = "dx [m]";
  conv.ylabel = "|p_mean - rho0 g d| / (rho0 g H)";
  conv.logx = conv.logy = true;
  conv.caption = fmt::format(
      "Time-mean error at each interior probe over t in [{}, {}] s against dx, with the fitted "
      "order in each label; the Done-when bound 0.02 is the horizontal line. An order above zero "
      "means the error falls with resolution.",
      ts, T);
  for (std::size_t p = 0; p < base.probes.size(); ++p) {
    std::vector<double> e;
    for (const RunMetrics& m : metrics) e.push_back(m.pressure_error[p]);
    // NaN unless the fit succeeds (a run that stopped has NaN errors; the fit refuses them).
    struct {
      double order = kNaN, order_stderr = kNaN, r_squared = kNaN;
    } fit;
    std::string why;
    try {
      const OrderFit f = fit_observed_order(dx, e);
      fit.order = f.order;
      fit.order_stderr = f.order_stderr;
      fit.r_squared = f.r_squared;
    } catch (const std::exception& ex) {
      why = ex.what();
    }
    book.record(plan.variant, plan.variant + ".pressure_order." + base.probes[p].name, fit.order);
    const double depth = first.H - base.probes[p].y;
    std::vector<std::string> row = {base.probes[p].name, g3(depth), g3(fit.order), g3(fit.order_stderr),
                                    g3(fit.r_squared)};
    for (double v : e) row.push_back(g3(v));
    orders.rows.push_back(row);
    conv.series.push_back({fmt::format("{} (d = {} m, p = {:.2f})", base.probes[p].name, g3(depth),
                                       fit.order),
                           dx, e, "linespoints"});
    if (!why.empty())
      res.notes.push_back(fmt::format("The order at {} could not be fitted: {}", base.probes[p].name, why));
  }
  conv.series.push_back({"bound 0.02", {dx.back(), dx.front()}, {0.02, 0.02}, "lines"});

  // ---- tables
  Table runs_table;
  runs_table.title = "Runs (wall time on the threads shown; the suite's total is in the header)";
  runs_table.header = {"resolution", "dx [m]", "h [m]", "fluid / all particles", "steps",
                       "threads", "wall [s]", "particle-steps/s", "status"};
  for (const Run& r : runs)
    runs_table.rows.push_back(
        {r.label, g4(r.dx), g4(r.h), fmt::format("{} / {}", r.fluid, r.particles),
         fmt::format("{}", r.steps), fmt::format("{}", r.threads), fmt::format("{:.1f}", r.wall),
         g3(static_cast<double>(r.particles) * static_cast<double>(r.steps) / std::max(r.wall, 1e-9)),
         r.completed ? "completed" : fmt::format("stopped at t = {:.4f} s: {}", r.reached, r.diagnosis)});

  Table values;
  values.title = fmt::format("Measured values per resolution (window t in [{}, {}] s)", ts, T);
  values.header = {"resolution"};
  for (const Probe& p : base.probes) values.header.push_back("p error " + p.name + " (signed)");
  values.header.insert(values.header.end(),
                       {"peak |p error|", "KE / (M g H)", "KE growth (last quarter / quarter before)",
                        "KE trend (LSQ slope x window / mean)",
                        "p ringing rms, mid probe: 3rd quarter -> last quarter", "particle drift [dx]",
                        "surface drift max [dx]", "surface change at T [dx]"});
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const RunMetrics& m = metrics[k];
    std::vector<std::string> row = {runs[k].label};
    for (double v : m.pressure_error_signed) row.push_back(percent(v));
    row.insert(row.end(), {g3(m.pressure_peak), g3(m.ke_per_mass), g4(m.ke_growth), g3(m.ke_trend),
                           g3(m.ringing_q3) + " -> " + g3(m.ringing_q4), g3(m.particle_drift),
                           g3(m.surface_drift), g3(m.surface_end)});
    values.rows.push_back(row);
  }

  Table density;
  density.title = "Evidence: number density psi dx^2 of the fluid by depth band (1 inside the "
                  "start lattice) and the diagnostic fluid mass sum rho_i V_i, at t = 0 and at T";
  density.header = {"resolution", "moment"};
  for (int b = 0; b < kBands; ++b)
    density.header.push_back(b == kBands - 1 ? fmt::format("y > {:.2f} H", static_cast<double>(b) / kBands)
                                             : fmt::format("{:.2f}-{:.2f} H", static_cast<double>(b) / kBands,
                                                           static_cast<double>(b + 1) / kBands));
  density.header.push_back("fluid mass [kg/m]");
  for (const Run& r : runs) {
    std::vector<std::string> a = {r.label, "t = 0"}, b = {r.label, fmt::format("t = {}", r.reached)};
    for (int k = 0; k < kBands; ++k) {
      a.push_back(g3(r.psi_start[k]));
      b.push_back(g3(r.psi_end[k]));
    }
    a.push_back(g4(r.mass0));
    b.push_back(std::isfinite(r.mass_end)
                    ? fmt::format("{} ({})", g4(r.mass_end), percent(r.mass_end / r.mass0 - 1.0))
                    : "NaN");
    density.rows.push_back(a);
    density.rows.push_back(b);
  }

  // ---- figures
  Figure prof;
  prof.name = "pressure_profile";
  prof.title = fmt::format("Time-mean pressure against depth at x = W/2 (t in [{}, {}] s)", ts, T);
  prof.xlabel = "depth d = H - y [m]";
  prof.ylabel = "p_mean [kPa]";
  prof.caption = "Time-mean Shepard-probe pressure at 19 depths on the centreline, for every "
                 "resolution, and the hydrostatic line rho0 g d. The interior probes of the verdicts "
                 "lie a full support from the bottom and the surface; nearer, the one-sided "
                 "Shepard sum reads low (the pressure gradient over a truncated support).";
  Figure prof_err;
  prof_err.name = "pressure_error_profile";
  prof_err.title = "Time-mean pressure error against depth at x = W/2";
  prof_err.xlabel = "depth d = H - y [m]";
  prof_err.ylabel = "(p_mean - rho0 g d) / (rho0 g H)";
  prof_err.caption = "The same profiles as error relative to rho0 g H, with the Done-when band "
                     "+-0.02. The points nearest the bottom and the surface carry the Shepard "
                     "truncation bias; the verdict probes are the interior ones (README).";
  {
    Series theory;
    theory.label = "rho0 g d";
    theory.style = "lines";
    for (int k = 0; k <= kProfileDivisions; ++k) {
      const double d = first.H * k / kProfileDivisions;
      theory.x.push_back(d);
      theory.y.push_back(first.rho0 * first.g * d / 1000.0);
    }
    for (const Run& r : runs) {
      Series s, e;
      s.label = e.label = run_name(r);
      s.style = e.style = "linespoints";
      for (std::size_t k = 0; k < r.profile_depth.size(); ++k) {
        const double mean = r.completed && r.profile_samples > 0
                                ? r.profile_sum[k] / static_cast<double>(r.profile_samples)
                                : kNaN;
        s.x.push_back(r.profile_depth[k]);
        s.y.push_back(mean * r.rho_g_H / 1000.0);
        e.x.push_back(r.profile_depth[k]);
        e.y.push_back(mean - r.profile_depth[k] / r.H);
      }
      prof.series.push_back(s);
      prof_err.series.push_back(e);
    }
    prof.series.push_back(theory);
    prof_err.series.push_back({"+0.02", {0.0, first.H}, {0.02, 0.02}, "lines"});
    prof_err.series.push_back({"-0.02", {0.0, first.H}, {-0.02, -0.02}, "lines"});
  }

  Figure ke;
  ke.name = "kinetic_energy";
  ke.title = "Kinetic energy per unit mass against time";
  ke.xlabel = "t [s]";
  ke.ylabel = "KE / (M g H)";
  ke.logy = true;
  ke.caption = fmt::format(
      "Kinetic energy of the fluid over its mass M and g H. The start-up acoustic wave (period "
      "4 H / c0 = {} s) rings down first; the growth verdict compares the mean over the last quarter "
      "[{}, {}] s with the quarter before.",
      g3(acoustic_period), 0.75 * T, T);
  Figure hist;
  const std::size_t mid = base.probes.size() / 2;
  hist.name = "pressure_error_history";
  hist.title = fmt::format("Instantaneous pressure error at {} (d = {} m)", base.probes[mid].name,
                           g3(first.H - base.probes[mid].y));
  hist.xlabel = "t [s]";
  hist.ylabel = "(p - rho0 g d) / (rho0 g H)";
  hist.caption = fmt::format(
      "The start-up pressure wave and the settled state at the mid-depth probe; the averaging "
      "window begins at t = {} s ({:.1f} acoustic periods 4 H / c0).",
      ts, ts / acoustic_period);
  Figure ring;
  ring.name = "pressure_ringing";
  ring.title = fmt::format("Acoustic ringing at {} (rms per {} s block)", base.probes[mid].name,
                           g3(2.0 * acoustic_period));
  ring.xlabel = "t [s] (block centre)";
  ring.ylabel = "rms (p - p_block mean) / (rho0 g H)";
  ring.logy = true;
  ring.caption = fmt::format(
      "Amplitude of the pressure oscillation at the mid-depth probe in consecutive blocks of two "
      "acoustic periods (2 x 4 H / c0 = {} s): a settling scheme shows it falling after the "
      "start-up wave, a scheme that pumps the acoustic mode shows it rising.",
      g3(2.0 * acoustic_period));
  Figure surf;
  surf.name = "surface_level";
  surf.title = "Free-surface level change against time";
  surf.xlabel = "t [s]";
  surf.ylabel = "(level - level at t = 0) / dx";
  surf.caption = "Surface level: the mean over the interior columns (width dx, a support from the "
                 "side walls) of the highest fluid particle, in particle spacings; still water "
                 "keeps it at zero.";
  Figure drift;
  drift.name = "particle_drift";
  drift.title = "Particle drift against time";
  drift.xlabel = "t [s]";
  drift.ylabel = "rms |r_i(t) - r_i(0)| / dx";
  drift.caption = "Root-mean-square displacement of the fluid particles from their start "
                  "positions (matched by id), in particle spacings.";
  for (const Run& r : runs) {
    ke.series.push_back(thin_series(run_name(r), r.t, r.ke, 1.0 / (r.mass0 * r.g * r.H), 400));
    if (!r.probe_err.empty()) {
      hist.series.push_back(thin_series(run_name(r), r.t, r.probe_err[mid], 1.0, 800));
      Series rs;
      rs.label = run_name(r);
      rs.style = "linespoints";
      const double block = 2.0 * acoustic_period;
      for (double lo = 0.0; lo + block <= r.reached + 1e-9; lo += block) {
        rs.x.push_back(lo + 0.5 * block);
        rs.y.push_back(window_rms(r.t, r.probe_err[mid], lo, lo + block));
      }
      ring.series.push_back(rs);
    }
    std::vector<double> lv;
    for (double l : r.level) lv.push_back((l - r.level.front()) / r.dx);
    surf.series.push_back(thin_series(run_name(r), r.t, lv, 1.0, 400));
    drift.series.push_back(thin_series(run_name(r), r.t, r.drift, 1.0, 400));
  }
  res.figures = {prof, prof_err, ke, hist, ring, surf, drift, conv};
  res.tables = {runs_table, values, orders, density};

  // ---- notes
  std::string ns, probes;
  for (const Run& r : runs) ns += (ns.empty() ? "" : ", ") + fmt::format("{} ({} mm)", r.n, g3(1000 * r.dx));
  for (const Probe& p : base.probes)
    probes += (probes.empty() ? "" : ", ") +
              fmt::format("{} at ({}, {}) m, d = {} m", p.name, g3(p.x), g3(p.y), g3(first.H - p.y));
  res.notes.insert(
      res.notes.begin(),
      fmt::format(
          "Still water in a {} m wide tank filled to H = {} m (case `{}`; the scheme of the thesis "
          "with every correction on), started from the hydrostatic state (fluid and wall densities "
          "from p = rho0 g (H - y) through the Tait law), run to T = {} s at H/dx = {}; c0 = {} m/s, "
          "h = 1.33 dx, acoustic period 4 H / c0 = {} s. Samples every {} s; averages over the "
          "window t in [{}, {}] s ({:.1f} to {:.1f} acoustic periods after the start). Interior "
          "probes (Shepard interpolation over the fluid): {}. Theory: p = rho0 g d with d = H - y "
          "(the compressible correction, about rho0 g d * g d / (2 c0^2), is below 0.3 % of rho0 g H "
          "here). Metrics: pressure error |p_mean - rho0 g d| / (rho0 g H) per probe and its "
          "observed order; the largest instantaneous error in the window; KE / (M g H) in the "
          "window (M the fluid mass at t = 0); KE growth = mean KE over [{}, {}] s / mean KE over "
          "[{}, {}] s; particle drift = rms displacement from the start by id at T, in dx; surface "
          "drift = largest |level(t) - level(0)| in dx. See verification/cases/hydrostatic/README.md.",
          g3(first.width), g3(first.H), plan.case_file, T, ns, g3(first.c0), g3(acoustic_period),
          plan.sample_interval, ts, T, ts / acoustic_period, T / acoustic_period, probes, 0.75 * T, T,
          0.5 * T, 0.75 * T));
  res.notes.push_back(
      "Context (from the issue): on the thesis tank (2.8 m x 1.0 m, 2 s) DualSPHysics and PySPH both "
      "show a time-mean pressure excess of 2-3 % of rho0 g H at 0.9 m depth that does not shrink "
      "from dx = 20 mm to 10 mm, and instantaneous errors up to 8 % from the start-up pressure wave; "
      "the wall initialisation drives most of it.");
  for (const Run& r : runs)
    if (!r.completed)
      res.notes.push_back(fmt::format("**{} stopped early** at t = {:.4f} s: {}. Its values are NaN "
                                      "and its verdicts fail.",
                                      run_name(r), r.reached, r.diagnosis));

  res.verdicts = book.finish();
  {
    std::string failed;
    for (const Verdict& v : res.verdicts)
      if (!v.passed) failed += (failed.empty() ? "" : ", ") + v.metric;
    if (!failed.empty())
      res.notes.push_back(fmt::format(
          "Failed verdicts: {}. Where the thesis scheme misses a bound the bound is kept; what the "
          "scheme reaches and why is in the tables below and in the README (section \"What the "
          "thesis scheme reaches\"): the number-density table shows the column compacting at the "
          "bottom and thinning at the top while the diagnostic fluid mass grows.",
          failed));
  }
  res.wall_seconds = clock.seconds();
  return res;
}

}  // namespace slamsph::verification
