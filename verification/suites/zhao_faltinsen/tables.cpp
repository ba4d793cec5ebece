#include "verification/suites/zhao_faltinsen/tables.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "solver/run.hpp"
#include "verification/metrics/convergence.hpp"
#include "verification/metrics/verdict.hpp"

namespace slamsph::verification::zhao_faltinsen {

namespace {

std::string g3(double v) { return format_significant(v, 3); }
std::string g4(double v) { return format_significant(v, 4); }
std::string whole(double v) { return fmt::format("{:.0f}", v); }

Table runs_table_frame() {
  Table t;
  t.title = "Runs and measured metrics";
  t.header = {"case",
              "dx",
              "particles",
              "steps",
              "threads",
              "wall [s]",
              "wall/step [s]",
              "Cp_max",
              "zeta_max",
              "peak bin over 0.05 T sub-windows: range, std error",
              "rel L1",
              "rel L2",
              "rel Linf",
              "CF pooled",
              "CF sensors (mean)",
              "CF pairs (mean)",
              "CF reference",
              "MLM lower-face L2",
              "face contact weight",
              "collapse",
              "spike Cp (t)",
              "c0 / fastest fluid particle (thesis: at least 10)",
              "other reading: Cp_max (zeta), rel L2, lower face vs MLM",
              "reused"};
  return t;
}

std::string spread_cell(const BinSpread& s) {
  return std::isfinite(s.std_error)
             ? fmt::format("{} to {}, {}", g3(s.min), g3(s.max), g3(s.std_error))
             : "-";
}

std::string other_reading_cell(const RunMeasure& m) {
  if (!m.pooled_other) return "-";
  return fmt::format("{}: {} ({}), {}, {}", m.other_name, g4(m.peak_other.cp),
                     g3(m.peak_other.zeta), m.cmp_other ? g3(m.cmp_other->rel_l2) : "-",
                     g3(m.mlm_lower_other));
}

std::vector<std::string> run_row(const CaseResult& cr, const RunMeasure& m, double cf_ref) {
  const RunSummary& r = m.run;
  if (!r.completed)
    return {cr.c->name, m.label, g4(r.particles),        g4(r.steps), g3(r.threads),
            g3(r.wall), "",      "failed: " + r.failure, r.diagnosis};
  const auto cmp = [&](double CurveComparison::*what) { return m.cmp ? g3((*m.cmp).*what) : "-"; };
  return {cr.c->name,
          m.label,
          whole(r.particles),
          whole(r.steps),
          whole(r.threads),
          g3(r.wall),
          g3(r.wall / std::max(1.0, r.steps)),
          g4(m.peak.cp),
          g3(m.peak.zeta),
          spread_cell(m.peak_spread),
          cmp(&CurveComparison::rel_l1),
          cmp(&CurveComparison::rel_l2),
          cmp(&CurveComparison::rel_linf),
          g4(m.cf),
          g4(m.cf_sensor),
          g4(m.cf_pair),
          std::isfinite(cf_ref) ? g4(cf_ref) : "-",
          g3(m.mlm_lower),
          g3(m.contact),
          g3(m.collapse),
          fmt::format("{} ({} s)", g3(m.spike_cp), g3(m.spike_t)),
          r.largest_speed > 0.0 ? g3(sound_speed_margin(cr.phys.c0, r.largest_speed)) : "-",
          other_reading_cell(m),
          r.reused ? "yes (" + r.code_version + ")" : "no"};
}

// Richardson over the three finest grids and the fitted order of |error| over all of them.
std::vector<std::string> convergence_row(const std::string& cname, const std::string& quantity,
                                         const std::vector<double>& dx,
                                         const std::vector<double>& f,
                                         const std::vector<double>& err, double ref) {
  const std::size_t n = dx.size();
  const RichardsonResult r =
      richardson_three_grid({dx[n - 1], f[n - 1]}, {dx[n - 2], f[n - 2]}, {dx[n - 3], f[n - 3]});
  std::string vals;
  for (double v : f) vals += (vals.empty() ? "" : ", ") + g4(v);
  std::string fit = "-";
  bool ok = true;
  for (double e : err) ok = ok && std::isfinite(e) && e > 0.0;
  if (ok) {
    const OrderFit of = fit_observed_order(dx, err);
    fit = fmt::format("{} (r^2 {})", g3(of.order), g3(of.r_squared));
  }
  return {cname,
          quantity,
          vals,
          to_string(r.kind),
          g3(r.order),
          g4(r.extrapolated),
          g3(r.gci_fine_rel) + (r.note.empty() ? "" : " (" + r.note + ")"),
          std::isfinite(ref) ? g4(ref) : "-",
          fit};
}

Table convergence_table(const std::vector<CaseResult>& cases) {
  Table t;
  t.title = "Convergence over the sweep (Richardson, GCI with Fs = 1.25, three finest grids)";
  t.header = {"case",           "quantity",   "values (coarse to fine)",
              "kind",           "observed p", "extrapolated",
              "GCI fine (rel)", "reference",  "fitted order of |error|"};
  for (const CaseResult& cr : cases) {
    const SweepErrors e = sweep_errors(cr);
    if (e.dx.size() < 3) continue;
    const double peak = cr.table_cp ? *cr.table_cp : std::numeric_limits<double>::quiet_NaN();
    t.rows.push_back(convergence_row(cr.c->name, "Cp_max", e.dx, e.cp_max, e.e_cp, peak));
    t.rows.push_back(convergence_row(cr.c->name, "CF = F/(rho V^3 t)", e.dx, e.cf, e.e_cf,
                                     cr.reference_force()));
  }
  return t;
}

// The thesis's own cost (Table 4.1, time per cycle) beside the project's cost per step.
Table cost_table(const std::vector<CaseResult>& cases) {
  Table cost;
  cost.title = "Cost per step against the thesis's Table 4.1 (time per cycle)";
  cost.header = {"dx",
                 "thesis time per cycle [s]",
                 "case",
                 "particles",
                 "threads",
                 "wall/step [s]",
                 "thesis / project",
                 "particle-steps per second"};
  const std::map<std::string, double> thesis = {{"6mm", 9.162}, {"8mm", 3.450}, {"10mm", 1.638}};
  for (const CaseResult& cr : cases)
    for (const RunMeasure& m : cr.runs) {
      const RunSummary& r = m.run;
      const auto it = thesis.find(m.label);
      const double ws = r.wall / std::max(1.0, r.steps);
      cost.rows.push_back({m.label, it != thesis.end() ? g4(it->second) : "-", cr.c->name,
                           whole(r.particles), whole(r.threads), g3(ws),
                           it != thesis.end() ? g3(it->second / ws) : "-",
                           g3(r.particles * r.steps / std::max(1e-9, r.wall))});
    }
  return cost;
}

}  // namespace

void add_tables(SuiteResults& res, const std::vector<CaseResult>& cases) {
  Table runs = runs_table_frame();
  for (const CaseResult& cr : cases) {
    const double cf_ref = cr.reference_force();
    for (const RunMeasure& m : cr.runs) runs.rows.push_back(run_row(cr, m, cf_ref));
  }
  res.tables.push_back(runs);
  Table conv = convergence_table(cases);
  if (!conv.rows.empty()) res.tables.push_back(conv);
  res.tables.push_back(cost_table(cases));
}

}  // namespace slamsph::verification::zhao_faltinsen
