#include "verification/suites/zhao_faltinsen/tables.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "solver/run.hpp"
#include "verification/metrics/convergence.hpp"
#include "verification/metrics/convergence_trend.hpp"
#include "verification/suites/zhao_faltinsen/ladder_analysis.hpp"
#include "verification/metrics/verdict.hpp"
#include "verification/references/interpolation.hpp"

namespace slamsph::verification::zhao_faltinsen {

namespace {

std::string g3(double v) { return format_significant(v, 3); }
std::string g4(double v) { return format_significant(v, 4); }
std::string whole(double v) { return fmt::format("{:.0f}", v); }

Table runs_table_frame() {
  Table t;
  t.title = "Runs and measured metrics";
  t.header = {"case",
              "preset",
              "dx",
              "delta/dx",
              "wetted half-width at 0.5 T / dx",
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
              "CF pooled (SE)",
              "band means of Cp: [-1, 0], [0, 0.3], [0.3, 0.6] (SE)",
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

// Wagner's wetted half-width at the start of the pooling window, c(T/2) = B/4 (c(T) = B/2), in
// spacings: how many particles span the face that the pooled profile is read on. delta/dx
// measures the jet root; this, the face. At high deadrise the jet root is thick (delta grows as
// tan beta) while the face still spans only B/(4 dx).
double wetted_half_width_over_dx(const CaseResult& cr, const RunMeasure& m) {
  return kPoolStart * 0.5 * cr.phys.breadth / m.dx;
}

std::vector<std::string> run_row(const CaseResult& cr, const RunMeasure& m, double cf_ref) {
  const RunSummary& r = m.run;
  if (!r.completed)
    return {cr.c->name, cr.preset_name(), m.label, g3(m.delta_over_dx),
            g3(wetted_half_width_over_dx(cr, m)), g4(r.particles),
            g4(r.steps), g3(r.threads), g3(r.wall), "", "failed: " + r.failure, r.diagnosis};
  const auto cmp = [&](double CurveComparison::*what) { return m.cmp ? g3((*m.cmp).*what) : "-"; };
  std::string bands;
  for (std::size_t b = 0; b < kBandCount; ++b)
    bands += fmt::format("{}{} ({})", b ? ", " : "", g4(m.band[b]), g3(m.band_spread[b].std_error));
  return {cr.c->name,
          cr.preset_name(),
          m.label,
          g3(m.delta_over_dx),
          g3(wetted_half_width_over_dx(cr, m)),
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
          fmt::format("{} ({})", g4(m.cf), g3(m.cf_spread.std_error)),
          bands,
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

// One quantity of one case and preset along its ladder: values with their standard errors, the
// reference, errors, the ratio-2 pair's order, the steps against the trend, Richardson over the
// three finest steps and the least-squares order of the errors.
std::vector<std::string> convergence_row(const CaseResult& cr, const QuantityLadder& q) {
  const std::size_t n = q.f.size();
  std::string vals, errs;
  for (std::size_t i = 0; i < n; ++i) {
    vals += fmt::format("{}{} ({})", i ? ", " : "", g4(q.f[i]), g3(q.se[i]));
    errs += (i ? ", " : "") + g3(q.err[i]);
  }
  std::string rich = "-", fit = "-";
  if (n >= 3) {
    const RichardsonResult r = richardson_three_grid({q.dx[n - 1], q.f[n - 1]},
                                                     {q.dx[n - 2], q.f[n - 2]},
                                                     {q.dx[n - 3], q.f[n - 3]});
    rich = fmt::format("{}, p {}, extrapolated {}", to_string(r.kind), g3(r.order),
                       g4(r.extrapolated));
  }
  bool ok = n >= 2;
  for (double e : q.err) ok = ok && std::isfinite(e) && e > 0.0;
  if (ok) {
    const OrderFit of = fit_observed_order(q.dx, q.err);
    fit = fmt::format("{} (r^2 {})", g3(of.order), g3(of.r_squared));
  }
  return {cr.c->name,
          cr.preset_name(),
          q.label,
          vals,
          std::isfinite(q.ref) ? g4(q.ref) : "-",
          std::isfinite(q.ref) ? errs : "-",
          q.pair ? g3(q.pair_order) : "no ratio-2 pair",
          std::to_string(q.against.size()),
          rich,
          fit};
}

Table convergence_table(const std::vector<CaseResult>& cases) {
  Table t;
  t.title = "Convergence along the ladder (coarse to fine; standard errors in brackets)";
  t.header = {"case",
              "preset",
              "quantity",
              "values (SE)",
              "similarity",
              "relative errors",
              "observed order, ratio-2 pair",
              "steps against the trend by > 2 SE",
              "Richardson, three finest (kind, p, extrapolated)",
              "fitted order of |error|"};
  for (const CaseResult& cr : cases) {
    if (sweep_errors(cr).dx.size() < 2) continue;
    for (const QuantityLadder& q : quantity_ladders(cr)) t.rows.push_back(convergence_row(cr, q));
  }
  return t;
}

std::string reach_cell(const QuantityLadder& q, double target) {
  const std::optional<double> w = cost_to_reach(q.wall, q.err, target);
  return w ? g3(*w) : std::string("not reached");
}

// The wall time each preset needs for 10 % and 5 % on the peak and on the force, interpolated
// along the ladder in log-log (cost_to_reach); "both" is the later of the two.
Table work_precision_table(const std::vector<CaseResult>& cases) {
  Table t;
  t.title = "Wall time to reach an error (interpolated along the ladder in log-log)";
  t.header = {"case", "preset", "Cp_max: 10 %", "Cp_max: 5 %", "force: 10 %", "force: 5 %",
              "both: 10 %", "both: 5 %"};
  for (const CaseResult& cr : cases) {
    const std::vector<QuantityLadder> qs = quantity_ladders(cr);
    if (qs[0].f.empty()) continue;
    std::vector<std::string> row = {cr.c->name, cr.preset_name()};
    for (const QuantityLadder* q : {&qs[0], &qs[1]})
      for (double target : {0.10, 0.05}) row.push_back(reach_cell(*q, target));
    for (double target : {0.10, 0.05}) {
      const auto a = cost_to_reach(qs[0].wall, qs[0].err, target);
      const auto b = cost_to_reach(qs[1].wall, qs[1].err, target);
      row.push_back(a && b ? g3(std::max(*a, *b)) : std::string("not reached"));
    }
    t.rows.push_back(row);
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
      cost.rows.push_back({m.label, it != thesis.end() ? g4(it->second) : "-", cr.label(),
                           whole(r.particles), whole(r.threads), g3(ws),
                           it != thesis.end() ? g3(it->second / ws) : "-",
                           g3(r.particles * r.steps / std::max(1e-9, r.wall))});
    }
  return cost;
}

// The judged similarity reference of each deadrise (the in-house solution) beside its
// cross-checks: the tabulated peak and the digitised curve, with their differences.
std::vector<std::string> reference_row(const CaseResult& cr) {
  const SimilarityCrossCheck& x = cr.cross;
  std::vector<std::string> row = {fmt::format("{}", cr.c->deadrise_deg)};
  if (!cr.own_curve()) {
    row.push_back("none: " + cr.curve_missing);
    row.resize(9, "-");
  } else {
    row.insert(row.end(), {g4(*cr.ref_cp), g4(*cr.ref_zeta), g4(cr.ref_force),
                           format_significant(x.residual, 2)});
    row.push_back(x.table_cp ? fmt::format("{} at {} ({:+.2f} %, {:+.4f})", g4(*x.table_cp),
                                           g4(*x.table_zeta), 100.0 * (*cr.ref_cp / *x.table_cp - 1.0),
                                           *cr.ref_zeta - *x.table_zeta)
                             : std::string("not tabulated"));
    if (x.digitised) {
      const FunctionSamples f = merge_duplicate_abscissae(x.digitised->x, x.digitised->y);
      const std::size_t ip = static_cast<std::size_t>(
          std::max_element(f.y.begin(), f.y.end()) - f.y.begin());
      const double cf = force_coefficient(x.digitised->x, x.digitised->y, cr.phys.beta);
      row.push_back(fmt::format("{} at {} ({:+.2f} %, {:+.4f})", g4(f.y[ip]), g4(f.x[ip]),
                                100.0 * (*cr.ref_cp / f.y[ip] - 1.0), *cr.ref_zeta - f.x[ip]));
      row.push_back(fmt::format("{} ({:+.2f} %)", g4(cf), 100.0 * (cr.ref_force / cf - 1.0)));
    } else {
      const std::string why = cr.c->digitised_curve.empty() ? "none known" : "not found";
      row.insert(row.end(), {why, why});
    }
    row.push_back(x.seconds < 0.01 ? std::string("0 (solved before)") : g3(x.seconds));
  }
  return row;
}

Table reference_table(const std::vector<CaseResult>& cases) {
  Table t;
  // The columns: the in-house solution (coarse resolution, reports/similarity.md), then Zhao &
  // Faltinsen (1993) as tabulated by Iafrati (2013) and as digitised, each with the in-house
  // value's difference from it; a solve time of 0: the process had solved that deadrise before.
  t.title = "Similarity reference (in-house, judged) and its cross-checks (not judged)";
  t.header = {"deadrise [deg]",
              "Cp_max",
              "zeta_max",
              "F/(rho V^3 t)",
              "residual",
              "tabulated peak (in-house minus it)",
              "digitised peak (in-house minus it)",
              "digitised force (in-house against it)",
              "solve [s]"};
  for (const CaseResult& cr : cases)
    if (cr.preset == cases.front().preset)  // one row per deadrise
      t.rows.push_back(reference_row(cr));
  return t;
}

}  // namespace

void add_tables(SuiteResults& res, const std::vector<CaseResult>& cases) {
  if (!cases.empty()) res.tables.push_back(reference_table(cases));
  Table runs = runs_table_frame();
  for (const CaseResult& cr : cases) {
    const double cf_ref = cr.reference_force();
    for (const RunMeasure& m : cr.runs) runs.rows.push_back(run_row(cr, m, cf_ref));
  }
  res.tables.push_back(runs);
  Table conv = convergence_table(cases);
  if (!conv.rows.empty()) res.tables.push_back(conv);
  Table wp = work_precision_table(cases);
  if (!wp.rows.empty()) res.tables.push_back(wp);
  res.tables.push_back(cost_table(cases));
}

}  // namespace slamsph::verification::zhao_faltinsen
