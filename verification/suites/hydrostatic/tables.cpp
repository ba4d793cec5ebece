#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "verification/suites/hydrostatic/figures.hpp"

namespace slamsph::verification::hydrostatic {

std::string g3(double v) { return format_significant(v, 3); }
std::string g4(double v) { return format_significant(v, 4); }
std::string percent(double v) { return std::isfinite(v) ? fmt::format("{:+.2f} %", 100.0 * v) : "NaN"; }

namespace {

Table runs_table(const SuiteView& v) {
  Table t;
  t.title = "Runs (wall time on the threads shown; the suite's total is in the header)";
  t.header = {"resolution", "dx [m]", "h [m]", "fluid / all particles", "steps",
              "threads", "wall [s]", "particle-steps/s", "status"};
  for (const ResolutionRun& r : v.runs)
    t.rows.push_back(
        {r.label, g4(r.dx), g4(r.h), fmt::format("{} / {}", r.fluid, r.particles),
         fmt::format("{}", r.steps), fmt::format("{}", r.threads), fmt::format("{:.1f}", r.wall),
         g3(static_cast<double>(r.particles) * static_cast<double>(r.steps) / std::max(r.wall, 1e-9)),
         r.completed ? "completed" : fmt::format("stopped at t = {:.4f} s: {}", r.reached, r.diagnosis)});
  return t;
}

Table values_table(const SuiteView& v) {
  Table t;
  t.title = fmt::format("Measured values per resolution (window t in [{}, {}] s)", v.plan.settle_time,
                        v.end_time());
  t.header = {"resolution"};
  for (const Probe& p : v.probes) t.header.push_back("p error " + p.name + " (signed)");
  t.header.insert(t.header.end(),
                  {"peak |p error|", "KE / (M g H)", "KE growth (last quarter / quarter before)",
                   "KE trend (LSQ slope x window / mean)",
                   "p ringing rms, mid probe: 3rd quarter -> last quarter", "particle drift [dx]",
                   "surface drift max [dx]", "surface change at T [dx]"});
  for (std::size_t k = 0; k < v.runs.size(); ++k) {
    const RunMetrics& m = v.metrics[k];
    std::vector<std::string> row = {v.runs[k].label};
    for (double e : m.pressure_error_signed) row.push_back(percent(e));
    row.insert(row.end(), {g3(m.pressure_peak), g3(m.ke_per_mass), g4(m.ke_growth), g3(m.ke_trend),
                           g3(m.ringing_q3) + " -> " + g3(m.ringing_q4), g3(m.particle_drift),
                           g3(m.surface_drift), g3(m.surface_end)});
    t.rows.push_back(row);
  }
  return t;
}

Table orders_table(const SuiteView& v) {
  Table t;
  t.title = "Observed order of the time-mean pressure error |p_mean - rho0 g d| / (rho0 g H) "
            "(least-squares fit of log error on log dx)";
  t.header = {"probe", "depth d [m]", "order", "std. error", "R^2"};
  for (const ResolutionRun& r : v.runs) t.header.push_back(r.label + " error");
  for (const ProbeOrder& o : v.orders) {
    std::vector<std::string> row = {o.probe, g3(o.depth), g3(o.order), g3(o.order_stderr),
                                    g3(o.r_squared)};
    for (double e : o.errors) row.push_back(g3(e));
    t.rows.push_back(row);
  }
  return t;
}

std::string band_name(int b) {
  const double lo = static_cast<double>(b) / kBands, hi = static_cast<double>(b + 1) / kBands;
  return b == kBands - 1 ? fmt::format("y > {:.2f} H", lo) : fmt::format("{:.2f}-{:.2f} H", lo, hi);
}

Table density_table(const SuiteView& v) {
  Table t;
  t.title = "Evidence: number density psi dx^2 of the fluid by depth band (1 inside the "
            "start lattice) and the diagnostic fluid mass sum rho_i V_i, at t = 0 and at T";
  t.header = {"resolution", "moment"};
  for (int b = 0; b < kBands; ++b) t.header.push_back(band_name(b));
  t.header.push_back("fluid mass [kg/m]");
  for (const ResolutionRun& r : v.runs) {
    std::vector<std::string> a = {r.label, "t = 0"}, b = {r.label, fmt::format("t = {}", r.reached)};
    for (int k = 0; k < kBands; ++k) {
      a.push_back(g3(r.psi_start[k]));
      b.push_back(g3(r.psi_end[k]));
    }
    a.push_back(g4(r.mass0));
    b.push_back(std::isfinite(r.mass_end)
                    ? fmt::format("{} ({})", g4(r.mass_end), percent(r.mass_end / r.mass0 - 1.0))
                    : "NaN");
    t.rows.push_back(a);
    t.rows.push_back(b);
  }
  return t;
}

}  // namespace

std::vector<Table> tables(const SuiteView& v) {
  return {runs_table(v), values_table(v), orders_table(v), density_table(v)};
}

}  // namespace slamsph::verification::hydrostatic
