#include "verification/suites/convergence/figures.hpp"

#include <fmt/format.h>

#include <cmath>

#include "verification/suites/convergence/plan.hpp"

namespace slamsph::verification::suites::convergence {
namespace {

std::string g3(double v) { return format_significant(v, 3); }

// A straight line of the given slope through (anchor_dx, anchor_e / 2): half the level of the
// series it is meant to be read against.
Series slope_guide(const std::vector<double>& dx, double slope, double anchor_dx, double anchor_e) {
  Series s;
  s.label = fmt::format("slope {}", slope);
  s.style = "lines";
  for (double d : dx) {
    s.x.push_back(d);
    s.y.push_back(0.5 * anchor_e * std::pow(d / anchor_dx, slope));
  }
  return s;
}

template <class T, class Fn>
std::string joined(const std::vector<T>& v, Fn&& format) {
  std::string s;
  for (const T& x : v) s += (s.empty() ? "" : ", ") + format(x);
  return s;
}

}  // namespace

Table orders_table() {
  Table orders;
  orders.title = "Observed orders (least-squares fit of log relative L2 error on log dx)";
  orders.header = {"kernel", "lattice", "operator", "order", "std. error", "R^2",
                   "local order (two finest)", "L2 error (finest)", "Linf error (finest)"};
  return orders;
}

void add_order_rows(const LatticeSeries& s, Table& orders) {
  for (const OperatorSeries& op : s.ops)
    orders.rows.push_back({s.kernel, s.lattice, op.op, g3(op.fit.order), g3(op.fit.order_stderr),
                           format_significant(op.fit.r_squared, 4), g3(op.local_order),
                           g3(op.l2.back()), g3(op.linf.back())});
}

Figure series_figure(const LatticeSeries& s) {
  Figure fig;
  fig.name = s.kernel + "_" + s.lattice;
  fig.title = fmt::format("{} kernel (h = {} dx), {} lattice{}", s.kernel,
                          format_significant(default_h_over_dx(s.type), 3), s.lattice,
                          s.jitter > 0.0 ? fmt::format(" (jitter {} dx)", s.jitter) : "");
  fig.xlabel = "dx";
  fig.ylabel = "relative L2 error";
  fig.logx = fig.logy = true;
  fig.caption =
      "Relative L2 error over the error window (particles at least two supports from the edge) "
      "against dx at fixed h/dx; the fitted order (+/- its standard error) is in each label. "
      "Guides: slope 2 and slope 1 below the corrected gradient, slope -1 below the plain gradient "
      "(perturbed lattices).";
  for (const OperatorSeries& op : s.ops)
    fig.series.push_back(
        {fmt::format("{} (p = {:.2f} +/- {:.2f})", op.op, op.fit.order, op.fit.order_stderr), s.dx,
         op.l2, "linespoints"});
  // Slope 2 from the corrected gradient's coarsest point, slope 1 to its finest point, and
  // (perturbed) slope -1 from the plain gradient's coarsest point.
  const OperatorSeries& corrected = s.at("gradient_corrected");
  fig.series.push_back(slope_guide(s.dx, 2.0, s.dx.front(), corrected.l2.front()));
  fig.series.push_back(slope_guide(s.dx, 1.0, s.dx.back(), corrected.l2.back()));
  if (s.jitter > 0.0)
    fig.series.push_back(slope_guide(s.dx, -1.0, s.dx.front(), s.at("gradient_plain").l2.front()));
  return fig;
}

std::string series_note(const LatticeSeries& s) {
  return fmt::format(
      "{} / {}: particles in the error window {} (n = {}) to {} (n = {}); linear field "
      "1 + 2x - 5y: corrected gradient max relative error {}; difference gradient without L "
      "max {}, relative L2 {} (finest) with fitted order {}.",
      s.kernel, s.lattice, s.interior.front(), s.n.front(), s.interior.back(), s.n.back(),
      g3(s.linear_corrected_max), g3(s.linear_plain_max), g3(s.linear_plain_l2.back()),
      g3(s.linear_plain_fit.order));
}

std::string setup_note() {
  const std::string ns = joined(kResolutions, [](int n) { return std::to_string(n); });
  const std::string hs = joined(kernel_list(), [](const std::string& k) {
    return fmt::format("{} {}", k, format_significant(default_h_over_dx(*kernel_from_string(k)), 3));
  });
  return fmt::format(
      "Method, operators and expected values: verification/cases/convergence/README.md. "
      "n = {} (dx = 1/n); h/dx: {}; perturbed lattices jittered by up to {} dx (std::mt19937, "
      "seed {} + n); error window [{}, {}]^2, at least {} supports from the lattice edge; "
      "p = {} Pa sin 2 pi x sin 2 pi y (rho0 = {} kg/m^3, c0 = {} m/s, gamma = {}); u = {} m/s.",
      ns, hs, kJitter, kSeed, kWindowLo, kWindowHi, kMarginSupports, kP0, kRho0, kC0, kGamma, kU);
}

}  // namespace slamsph::verification::suites::convergence
