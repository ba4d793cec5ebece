#include "verification/suites/temporal_order/temporal_order_suite.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "solver/version.hpp"
#include "verification/suites/common/suite_support.hpp"
#include "verification/suites/temporal_order/manufactured.hpp"

namespace slamsph::verification {

namespace {

using temporal_order::ErrorSample;
using Quantity = double (*)(const ErrorSample&);

struct Tracked {
  std::string metric, label;  // metric stem ("fluid.position") and the figure's label
  Quantity error;
};

const std::vector<Tracked>& fluid_quantities() {
  static const std::vector<Tracked> q = {
      {"fluid.position", "fluid |r - r_exact| [m]", [](const ErrorSample& e) { return e.position; }},
      {"fluid.velocity", "fluid |u - u_exact| [m/s]", [](const ErrorSample& e) { return e.velocity; }},
      {"fluid.density", "fluid |rho - rho_exact| [kg/m^3]",
       [](const ErrorSample& e) { return e.density; }}};
  return q;
}

const std::vector<Tracked>& body_quantities() {
  static const std::vector<Tracked> q = {
      {"body.position", "body centroid |r - r_exact| [m]", [](const ErrorSample& e) { return e.position; }},
      {"body.velocity", "body centroid |u - u_exact| [m/s]",
       [](const ErrorSample& e) { return e.velocity; }},
      {"body.angle", "body |theta - theta_exact| [rad]", [](const ErrorSample& e) { return e.angle; }},
      {"body.angular_rate", "body |omega - omega_exact| [rad/s]",
       [](const ErrorSample& e) { return e.angular_rate; }}};
  return q;
}

// log2 of the error ratio of runs k and k + 1 (dt halved).
double order(const std::vector<ErrorSample>& s, std::size_t k, Quantity q) {
  return std::log2(q(s[k]) / q(s[k + 1]));
}

// Judges the finest pair's order of each quantity, and tabulates errors and both pairs' orders.
void judge(suites::MetricBook& book, const std::string& case_name,
           const std::vector<ErrorSample>& s, const std::vector<Tracked>& quantities, Table& table) {
  for (const Tracked& t : quantities) {
    const double coarse = order(s, 0, t.error), fine = order(s, 1, t.error);
    book.record(case_name, t.metric + "_order", fine,
                "errors " + format_significant(t.error(s[0])) + ", " +
                    format_significant(t.error(s[1])) + ", " + format_significant(t.error(s[2])) +
                    " at N = " + std::to_string(s[0].steps) + ", " + std::to_string(s[1].steps) +
                    ", " + std::to_string(s[2].steps) + "; order of the coarse pair " +
                    format_significant(coarse));
    table.rows.push_back({t.metric, format_significant(t.error(s[0])),
                          format_significant(t.error(s[1])), format_significant(t.error(s[2])),
                          format_significant(coarse), format_significant(fine)});
  }
}

Figure error_figure(const std::string& name, const std::string& title,
                    const std::vector<ErrorSample>& s, const std::vector<Tracked>& quantities) {
  Figure f;
  f.name = name;
  f.title = title;
  f.xlabel = "dt [s]";
  f.ylabel = "error at t = T";
  f.logx = f.logy = true;
  for (const Tracked& t : quantities) {
    Series series{t.label, {}, {}, "linespoints"};
    for (const ErrorSample& e : s) series.x.push_back(e.dt), series.y.push_back(t.error(e));
    f.series.push_back(series);
  }
  // A dt^2 guide through the first quantity's finest error.
  Series guide{"slope 2 (dt^2)", {}, {}, "lines"};
  const double e_fine = quantities.front().error(s.back()), dt_fine = s.back().dt;
  for (const ErrorSample& e : s)
    guide.x.push_back(e.dt), guide.y.push_back(e_fine * (e.dt / dt_fine) * (e.dt / dt_fine));
  f.series.push_back(guide);
  f.caption = "Errors at t = T against the step; parallel to the dt^2 guide for a second-order "
              "scheme. A first-order defect shows as a slope of 1.";
  return f;
}

}  // namespace

SuiteResults run_temporal_order_suite(const std::filesystem::path& metrics_file) {
  suites::WallClock clock;
  suites::MetricBook book(metrics_file);
  SuiteResults r;
  r.suite = "temporal_order";
  r.title = "Temporal order of the predictor-corrector integrators (fluid and free body)";
  r.code_version = code_version();
  r.notes.push_back("The manufactured problems, their exact solutions and the expected order: "
                    "verification/cases/temporal_order/README.md. T = " +
                    format_significant(temporal_order::kEndTime) + " s, dt = T/N, T/2N, T/4N with N = " +
                    std::to_string(temporal_order::kCoarseSteps) +
                    "; the judged order is that of the finest pair.");
  Table table;
  table.title = "Errors at t = T and observed orders log2(e(dt) / e(dt/2))";
  table.header = {"quantity", "error N", "error 2N", "error 4N", "order N/2N", "order 2N/4N"};
  const std::vector<ErrorSample> fluid = temporal_order::fluid_runs();
  const std::vector<ErrorSample> body = temporal_order::body_runs();
  judge(book, "fluid predictor-corrector, oscillators", fluid, fluid_quantities(), table);
  judge(book, "free body, springs", body, body_quantities(), table);
  r.tables.push_back(table);
  r.figures.push_back(error_figure("fluid_error", "Fluid predictor-corrector: error against dt",
                                   fluid, fluid_quantities()));
  r.figures.push_back(error_figure("body_error", "Free body predictor-corrector: error against dt",
                                   body, body_quantities()));
  r.verdicts = book.finish();
  r.wall_seconds = clock.seconds();
  return r;
}

}  // namespace slamsph::verification
