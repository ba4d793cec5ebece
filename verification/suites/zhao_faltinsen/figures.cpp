#include "verification/suites/zhao_faltinsen/figures.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "verification/metrics/verdict.hpp"
#include "verification/theory/wedge_theory.hpp"

namespace slamsph::verification::zhao_faltinsen {

namespace {

std::string g3(double v) { return format_significant(v, 3); }
std::string g4(double v) { return format_significant(v, 4); }

const char* kZetaLabel = "zeta = z / (V t)";
const char* kCpLabel = "Cp = p / (0.5 rho V^2)";

// The MLM over zeta in [-1, 1] and Wagner's outer solution up to its spray root, cut at 1.6 x the
// peak (it is singular there).
void add_theory_series(Figure& fig, const CaseResult& cr) {
  const double deg = cr.c->deadrise_deg, beta = cr.phys.beta;
  Series mlm{fmt::format("MLM {} deg", deg), {}, {}, "lines"};
  Series wag{fmt::format("Wagner outer {} deg", deg), {}, {}, "lines"};
  const double top = 1.6 * cr.peak_scale();
  for (int i = 0; i <= 400; ++i) {
    const double z = -1.0 + 2.0 * i / 400.0;
    mlm.x.push_back(z);
    mlm.y.push_back(mlm_cp(beta, z));
    const double w = wagner_cp(beta, z);
    if (std::isfinite(w) && w <= top && xi_from_zeta(z) < 1.0) {
      wag.x.push_back(z);
      wag.y.push_back(w);
    }
  }
  fig.series.push_back(mlm);
  fig.series.push_back(wag);
}

Figure cp_figure(const CaseResult& cr) {
  Figure fig;
  fig.name = "cp_" + cr.c->name;
  fig.title = fmt::format("Cp(zeta), deadrise {} deg, V = {} m/s, c0 = {} m/s", cr.c->deadrise_deg,
                          cr.phys.V, cr.phys.c0);
  fig.xlabel = kZetaLabel;
  fig.ylabel = kCpLabel;
  for (const RunMeasure& m : cr.runs)
    if (m.run.completed)
      fig.series.push_back({"SPH dx = " + m.label + " (t in [0.5, 1] T)", m.pooled.zeta,
                            m.pooled.cp, "linespoints"});
  // The finest run's other reading of its sensors, to show what the reading changes.
  if (const RunMeasure* f = finest_completed(cr); f && f->pooled_other)
    fig.series.push_back({"SPH dx = " + f->label + ", " + f->other_name + " reading",
                          f->pooled_other->zeta, f->pooled_other->cp, "lines"});
  if (cr.curve)
    fig.series.push_back({cr.c->own_reference ? "Zhao-Faltinsen similarity (digitised)"
                                              : "Zhao-Faltinsen similarity, 30 deg (digitised)",
                          cr.curve->x, cr.curve->y, "lines"});
  if (cr.table_cp)
    fig.series.push_back({"similarity peak (table)", {*cr.table_zeta}, {*cr.table_cp}, "points"});
  add_theory_series(fig, cr);
  fig.caption = fmt::format(
      "Sensor readings with Shepard weight >= {} pooled over t in [0.5, 1] T (T = {} s) and "
      "averaged in zeta bins of {}; the similarity solution, Wagner's outer solution (cut at 1.6 x "
      "the peak) and the MLM. Look for the rise towards the spray root and its peak.",
      kMinSensorWeight, g4(cr.phys.T), kZetaBinWidth);
  return fig;
}

Figure collapse_figure(const CaseResult& cr, const RunMeasure& fine) {
  Figure col;
  col.name = "collapse_" + cr.c->name;
  col.title =
      fmt::format("Similarity collapse, deadrise {} deg, dx = {}", cr.c->deadrise_deg, fine.label);
  col.xlabel = kZetaLabel;
  col.ylabel = kCpLabel;
  for (std::size_t j = 0; j < fine.at_times.size(); ++j)
    col.series.push_back({fmt::format("t = {} T", kCollapseTimes[j]), fine.at_times[j].zeta,
                          fine.at_times[j].cp, "linespoints"});
  if (cr.curve)
    col.series.push_back({cr.c->own_reference ? "similarity (digitised)" : "similarity 30 deg",
                          cr.curve->x, cr.curve->y, "lines"});
  col.caption = fmt::format(
      "The 25 sensors at three instants (no time averaging); a self-similar flow puts them on one "
      "curve. Spread (rms about the mean over zeta up to the pooled peak {}): {}.",
      g3(fine.collapse_hi), g3(fine.collapse));
  return col;
}

Figure force_figure(const CaseResult& cr, const RunMeasure& fine) {
  Figure force;
  force.name = "force_" + cr.c->name;
  force.title = fmt::format("Vertical force coefficient, deadrise {} deg, dx = {}",
                            cr.c->deadrise_deg, fine.label);
  force.xlabel = "t / T";
  force.ylabel = "F / (rho V^3 t)";
  force.series.push_back({"SPH, integrated sensor pressure", fine.cf_t, fine.cf_sensor_t, "lines"});
  force.series.push_back({"SPH, pair forces on the body", fine.cf_t, fine.cf_pair_t, "lines"});
  const auto level = [&](const std::string& label, double v) {
    force.series.push_back({label, {kSpikeEnd, 1.0}, {v, v}, "lines"});
  };
  if (cr.own_curve()) level("similarity (digitised curve integrated)", cr.reference_force());
  level("MLM", mlm_force_coefficient(cr.phys.beta));
  level("Wagner", wagner_force_coefficient(cr.phys.beta));
  force.caption =
      "F / (rho V^3 t) is constant in a self-similar entry. The sensor integral is (1/tan beta) "
      "int Cp dzeta over the used sensors; the pair force is the fluid force on all body "
      "particles (it includes the vertical sides once they are wetted).";
  return force;
}

Figure sweep_figure(const std::string& name, const std::string& title, const std::string& xlabel,
                    const std::string& caption) {
  Figure f;
  f.name = name;
  f.title = title;
  f.xlabel = xlabel;
  f.ylabel = "relative error";
  f.logx = f.logy = true;
  f.caption = caption;
  return f;
}

// A series of the case where it has a finite value.
void add_if_finite(Figure& f, const CaseResult& cr, const std::vector<double>& x,
                   const std::vector<double>& y, const std::string& what) {
  bool any = false;
  for (double v : y) any = any || std::isfinite(v);
  if (any) f.series.push_back({cr.c->name + ": " + what, x, y, "linespoints"});
}

}  // namespace

const RunMeasure* finest_completed(const CaseResult& cr) {
  const RunMeasure* fine = nullptr;
  for (const RunMeasure& m : cr.runs)
    if (m.run.completed) fine = &m;
  return fine;
}

void add_case_figures(SuiteResults& res, const CaseResult& cr,
                      const std::filesystem::path& figure_dir) {
  res.figures.push_back(cp_figure(cr));
  const RunMeasure* fine = finest_completed(cr);
  if (!fine) return;
  res.figures.push_back(collapse_figure(cr, *fine));
  res.figures.push_back(force_figure(cr, *fine));
  if (auto pf = pressure_field_figure(cr, *fine, res.suite, figure_dir))
    res.figures.push_back(std::move(*pf));
}

void add_sweep_figures(SuiteResults& res, const std::vector<CaseResult>& cases, int threads) {
  Figure conv = sweep_figure(
      "convergence", "Error against dx", "dx [m]",
      "Relative errors against the similarity solution (peak table; digitised curve) against dx, "
      "log-log; the fitted orders are in the convergence table.");
  Figure wp = sweep_figure(
      "work_precision", "Work-precision: error against wall time",
      fmt::format("wall time [s] ({} threads)", threads),
      "The same errors against the wall time of each run (threads as labelled): the cost of a "
      "digit of accuracy.");
  for (const CaseResult& cr : cases) {
    const SweepErrors e = sweep_errors(cr);
    add_if_finite(conv, cr, e.dx, e.e_cp, "|Cp_max / similarity - 1|");
    add_if_finite(conv, cr, e.dx, e.e_l2, "rel L2 of Cp(zeta)");
    add_if_finite(conv, cr, e.dx, e.e_cf, "|CF / similarity - 1|");
    add_if_finite(wp, cr, e.wall, e.e_cp, "|Cp_max / similarity - 1|");
    add_if_finite(wp, cr, e.wall, e.e_l2, "rel L2 of Cp(zeta)");
  }
  if (!conv.series.empty()) res.figures.push_back(conv);
  if (!wp.series.empty()) res.figures.push_back(wp);
}

}  // namespace slamsph::verification::zhao_faltinsen
