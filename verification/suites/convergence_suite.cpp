#include "verification/suites/convergence_suite.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/cell_grid.hpp"
#include "solver/equation_of_state.hpp"
#include "solver/kernel.hpp"
#include "solver/neighbour_list.hpp"
#include "solver/particles.hpp"
#include "solver/scheme.hpp"
#include "solver/version.hpp"
#include "verification/metrics/convergence.hpp"
#include "verification/suites/common/suite_support.hpp"

namespace slamsph::verification {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

// ---------------------------------------------------------------------------------------------
// Set-up (also written into the results' notes and verification/cases/convergence/README.md).
// ---------------------------------------------------------------------------------------------

// Lattices n x n on the unit square: dx = 1/n, refinement ratio about sqrt 2.
const std::vector<int> kResolutions = {32, 45, 64, 90, 128, 181, 256, 362, 512};
// Perturbed lattice: each coordinate moved by U(-J dx, J dx), fixed seed (per resolution).
constexpr double kJitter = 0.1;
constexpr unsigned kSeed = 20060401u;
// Errors are taken over the fixed window [1/4, 3/4]^2 (one full period of sin^2 in each direction,
// the same part of the field at every resolution). Every particle in it must be at least two
// supports from the lattice edge: the volumes V_j = 1/psi_j of its neighbours then come from
// complete supports (the solver has no periodic boundaries; one support from the edge the
// neighbours' psi_j are already truncated). measure_level() checks this.
constexpr double kWindowLo = 0.25, kWindowHi = 0.75;
constexpr double kMarginSupports = 2.0;
// Fields: f = sin 2 pi x sin 2 pi y; pressure p = P0 f; velocity u = U (sin 2 pi x cos 2 pi y,
// cos 2 pi x sin 2 pi y), div u = 4 pi U cos 2 pi x cos 2 pi y.
constexpr double kP0 = 1000.0;  // Pa: rho = rho0 (1 + p/B)^(1/7) stays within 0.1 % of rho0
constexpr double kU = 1.0;      // m/s
constexpr double kRho0 = 1000.0, kC0 = 40.0, kGamma = 7.0;

// Function-local statics: the test registers its data-driven cases from these lists during
// static initialisation of another translation unit.
const std::vector<std::string>& operator_list() {
  static const std::vector<std::string> v = {
      "interpolation_plain", "interpolation_shepard", "gradient_plain",
      "gradient_difference", "gradient_corrected",    "momentum_plain",
      "momentum_corrected",  "continuity_plain",      "continuity_corrected"};
  return v;
}
const std::vector<std::string>& lattice_list() {
  static const std::vector<std::string> v = {"uniform", "perturbed"};
  return v;
}
const std::vector<std::string>& kernel_list() {
  static const std::vector<std::string> v = {"quintic", "wendland_c2", "cubic"};
  return v;
}

const char* describe_operator(const std::string& op) {
  if (op == "interpolation_plain") return "sum_j V_j f_j W_ij (self included)";
  if (op == "interpolation_shepard") return "sum_j V_j f_j W_ij / sum_j V_j W_ij";
  if (op == "gradient_plain") return "sum_j V_j f_j grad_i W_ij";
  if (op == "gradient_difference") return "sum_j V_j (f_j - f_i) grad_i W_ij";
  if (op == "gradient_corrected") return "sum_j V_j (f_j - f_i) L_i grad_i W_ij (3.37-3.38)";
  if (op == "momentum_plain") return "solver (3.35) pressure term, no correction: a vs -grad p / rho";
  if (op == "momentum_corrected") return "solver (3.35) pressure term with L_i: a vs -grad p / rho";
  if (op == "continuity_plain") return "solver (3.34), no correction: drho/rho vs -div u";
  if (op == "continuity_corrected") return "solver (3.34) with L_i: drho/rho vs -div u";
  return "";
}

// Relative error norms of a scalar or 2-vector quantity over the interior particles, and the
// projection sum(computed . exact) / sum(|exact|^2): 1 for a correct operator, -1 for a sign error.
struct Norm {
  double se = 0.0, sr = 0.0, emax = 0.0, rmax = 0.0, dot = 0.0;
  void add(double cx, double cy, double ex, double ey) {
    const double dx = cx - ex, dy = cy - ey;
    const double e2 = dx * dx + dy * dy, r2 = ex * ex + ey * ey;
    se += e2;
    sr += r2;
    emax = std::max(emax, std::sqrt(e2));
    rmax = std::max(rmax, std::sqrt(r2));
    dot += cx * ex + cy * ey;
  }
  double l2() const { return std::sqrt(se / sr); }
  double linf() const { return emax / rmax; }
  double projection() const { return dot / sr; }
};

// |a - b| over |exact|: how far an uncorrected operator sits from its corrected twin, relative
// to the exact value (on a uniform lattice: the discretisation floor, resolution independent).
struct Gap {
  double sd = 0.0, sr = 0.0;
  void add(double ax, double ay, double bx, double by, double ex, double ey) {
    sd += (ax - bx) * (ax - bx) + (ay - by) * (ay - by);
    sr += ex * ex + ey * ey;
  }
  double l2() const { return std::sqrt(sd / sr); }
};

struct LevelResult {
  int n = 0;
  double dx = 0.0;
  std::size_t interior = 0;
  std::map<std::string, Norm> ops;
  std::map<std::string, Gap> gaps;  // plain operators against their corrected twins
  double linear_corrected = 0.0;  // max relative error of the corrected gradient of a linear field
  Norm linear_plain;              // the difference gradient of the linear field without L
};

template <class K>
LevelResult measure_level(KernelType type, int n, double jitter) {
  LevelResult out;
  out.n = n;
  out.dx = 1.0 / n;
  const double h = default_h_over_dx(type) * out.dx;
  const K kernel(h);
  const TaitEquationOfState eos(kRho0, kC0, kGamma);

  SchemeConfig cfg;
  cfg.kernel = type;
  cfg.h = h;
  cfg.density_filter = false;
  cfg.free_surface = false;
  cfg.shifting = false;
  cfg.viscosity = false;
  cfg.params.gravity = 0.0;
  cfg.params.viscous_factor = 0.0;
  cfg.gradient_correction = true;
  const Scheme corrected(cfg, eos);
  cfg.gradient_correction = false;
  const Scheme plain(cfg, eos);

  Particles P = suites::unit_square_lattice(n, jitter, kSeed + static_cast<unsigned>(n), kRho0);
  P.allocate_scratch(corrected.fields());
  CellGrid grid(suites::unit_square_box(n), corrected.list_radius());
  grid.sort(P);
  NeighbourList list;
  list.build(P, grid, corrected.list_radius());

  // Prescribed state after the sort (which permutes it): velocity field and rho = rho(p) so that
  // the solver's equation of state gives back p.
  const std::size_t N = P.size();
  for (std::size_t i = 0; i < N; ++i) {
    const double sx = std::sin(kTwoPi * P.x[i]), cx = std::cos(kTwoPi * P.x[i]);
    const double sy = std::sin(kTwoPi * P.y[i]), cy = std::cos(kTwoPi * P.y[i]);
    P.vx[i] = kU * sx * cy;
    P.vy[i] = kU * cx * sy;
    P.rho[i] = eos.density(kP0 * sx * sy);
  }

  // The solver's passes: volumes, pressure, correction matrices, rates with and without L.
  corrected.kernel_sums(P, list, false);
  corrected.pressure(P);
  corrected.gradient_correction(P, list);
  plain.forces(P, list);
  const std::vector<double> ax_p = P.ax, ay_p = P.ay, drho_p = P.drho;
  corrected.forces(P, list);

  const double margin = kMarginSupports * corrected.support();
  if (kWindowLo < margin || 1.0 - kWindowHi < margin)
    throw std::logic_error(fmt::format("convergence suite: n = {} is too coarse for the error window "
                                       "[{}, {}] two supports from the edge",
                                       n, kWindowLo, kWindowHi));
  const double w0 = kernel.W(0.0);

  // Field values once per particle; the window's particles; then the SPH sums, in parallel (each
  // particle gathers over its own list, as the solver's passes do), and the norms in one thread.
  std::vector<double> f(N), lin(N);
  std::vector<std::uint32_t> inside;
  for (std::uint32_t i = 0; i < N; ++i) {
    f[i] = std::sin(kTwoPi * P.x[i]) * std::sin(kTwoPi * P.y[i]);
    lin[i] = 1.0 + 2.0 * P.x[i] - 5.0 * P.y[i];
    if (P.x[i] >= kWindowLo && P.x[i] <= kWindowHi && P.y[i] >= kWindowLo && P.y[i] <= kWindowHi)
      inside.push_back(i);
  }
  struct Sums {
    double interp, shepard_den, gpx, gpy, gdx, gdy, gcx, gcy, lpx, lpy, lcx, lcy;
  };
  std::vector<Sums> sums(inside.size());
  const auto M = static_cast<std::int64_t>(inside.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < M; ++k) {
    const std::uint32_t i = inside[static_cast<std::size_t>(k)];
    const double xi = P.x[i], yi = P.y[i], fi = f[i], li = lin[i];
    const double L00 = P.L00[i], L01 = P.L01[i], L10 = P.L10[i], L11 = P.L11[i];
    Sums q{P.volume[i] * fi * w0, P.volume[i] * w0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    for (const std::uint32_t* it = list.begin(i); it != list.end(i); ++it) {
      const std::uint32_t j = *it;
      const double rx = xi - P.x[j], ry = yi - P.y[j];
      const double r = std::sqrt(rx * rx + ry * ry);
      const double V = P.volume[j];
      const double w = kernel.W(r);
      const double F = r > 0.0 ? kernel.F(r) : 0.0;
      const double wx = F * rx, wy = F * ry;  // grad_i W_ij
      const double cx = L00 * wx + L01 * wy, cy = L10 * wx + L11 * wy;
      const double fj = f[j], dfj = f[j] - fi, dl = lin[j] - li;
      q.interp += V * fj * w;
      q.shepard_den += V * w;
      q.gpx += V * fj * wx;
      q.gpy += V * fj * wy;
      q.gdx += V * dfj * wx;
      q.gdy += V * dfj * wy;
      q.gcx += V * dfj * cx;
      q.gcy += V * dfj * cy;
      q.lpx += V * dl * wx;
      q.lpy += V * dl * wy;
      q.lcx += V * dl * cx;
      q.lcy += V * dl * cy;
    }
    sums[static_cast<std::size_t>(k)] = q;
  }

  Norm &interp_plain = out.ops["interpolation_plain"], &interp_shepard = out.ops["interpolation_shepard"];
  Norm &grad_plain = out.ops["gradient_plain"], &grad_diff = out.ops["gradient_difference"];
  Norm &grad_corr = out.ops["gradient_corrected"];
  Norm &mom_plain = out.ops["momentum_plain"], &mom_corr = out.ops["momentum_corrected"];
  Norm &cont_plain = out.ops["continuity_plain"], &cont_corr = out.ops["continuity_corrected"];
  Gap &gap_grad = out.gaps["gradient_plain"], &gap_diff = out.gaps["gradient_difference"];
  Gap &gap_mom = out.gaps["momentum_plain"], &gap_cont = out.gaps["continuity_plain"];
  const double lin_norm = std::hypot(2.0, 5.0);
  out.interior = inside.size();
  for (std::size_t k = 0; k < inside.size(); ++k) {
    const std::uint32_t i = inside[k];
    const Sums& q = sums[k];
    const double xi = P.x[i], yi = P.y[i], fi = f[i];
    const double gxe = kTwoPi * std::cos(kTwoPi * xi) * std::sin(kTwoPi * yi);
    const double gye = kTwoPi * std::sin(kTwoPi * xi) * std::cos(kTwoPi * yi);
    interp_plain.add(q.interp, 0.0, fi, 0.0);
    interp_shepard.add(q.interp / q.shepard_den, 0.0, fi, 0.0);
    grad_plain.add(q.gpx, q.gpy, gxe, gye);
    grad_diff.add(q.gdx, q.gdy, gxe, gye);
    grad_corr.add(q.gcx, q.gcy, gxe, gye);
    gap_grad.add(q.gpx, q.gpy, q.gcx, q.gcy, gxe, gye);
    gap_diff.add(q.gdx, q.gdy, q.gcx, q.gcy, gxe, gye);
    out.linear_corrected =
        std::max(out.linear_corrected, std::hypot(q.lcx - 2.0, q.lcy + 5.0) / lin_norm);
    out.linear_plain.add(q.lpx, q.lpy, 2.0, -5.0);

    // Solver terms: a = -grad p / rho_i, drho / rho = -div u.
    const double aex = -kP0 * gxe / P.rho[i], aey = -kP0 * gye / P.rho[i];
    mom_plain.add(ax_p[i], ay_p[i], aex, aey);
    mom_corr.add(P.ax[i], P.ay[i], aex, aey);
    gap_mom.add(ax_p[i], ay_p[i], P.ax[i], P.ay[i], aex, aey);
    const double div = 2.0 * kTwoPi * kU * std::cos(kTwoPi * xi) * std::cos(kTwoPi * yi);
    const double rate_p = drho_p[i] / P.rho[i], rate_c = P.drho[i] / P.rho[i];
    cont_plain.add(rate_p, 0.0, -div, 0.0);
    cont_corr.add(rate_c, 0.0, -div, 0.0);
    gap_cont.add(rate_p, 0.0, rate_c, 0.0, -div, 0.0);
  }
  return out;
}

LevelResult measure(KernelType type, int n, double jitter) {
  switch (type) {
    case KernelType::CubicSpline: return measure_level<CubicSplineKernel>(type, n, jitter);
    case KernelType::WendlandC2: return measure_level<WendlandC2Kernel>(type, n, jitter);
    case KernelType::Gaussian: return measure_level<GaussianKernel>(type, n, jitter);
    case KernelType::Quintic: break;
  }
  return measure_level<QuinticKernel>(type, n, jitter);
}

std::string g3(double v) { return format_significant(v, 3); }

}  // namespace

const std::vector<std::string>& convergence_operators() { return operator_list(); }
const std::vector<std::string>& convergence_lattices() { return lattice_list(); }
const std::vector<std::string>& convergence_kernels() { return kernel_list(); }

SuiteResults run_convergence_suite(const std::filesystem::path& metrics_file) {
  const suites::WallClock clock;
  suites::MetricBook book(metrics_file);
  SuiteResults res;
  res.suite = "convergence";
  res.title = "Derivative convergence";
  res.code_version = code_version();

  Table orders;
  orders.title = "Observed orders (least-squares fit of log relative L2 error on log dx)";
  orders.header = {"kernel", "lattice", "operator", "order", "std. error", "R^2",
                   "local order (two finest)", "L2 error (finest)", "Linf error (finest)"};

  for (const std::string& kname : kernel_list()) {
    const KernelType type = *kernel_from_string(kname);
    for (const std::string& lattice : lattice_list()) {
      const double jitter = lattice == "perturbed" ? kJitter : 0.0;
      std::vector<LevelResult> levels;
      for (int n : kResolutions) levels.push_back(measure(type, n, jitter));

      std::vector<double> dx;
      for (const LevelResult& l : levels) dx.push_back(l.dx);
      const std::string base = kname + "." + lattice;
      const std::string case_base = kname + "/" + lattice;

      Figure fig;
      fig.name = kname + "_" + lattice;
      fig.title = fmt::format("{} kernel (h = {} dx), {} lattice{}", kname,
                              format_significant(default_h_over_dx(type), 3), lattice,
                              lattice == "perturbed" ? fmt::format(" (jitter {} dx)", kJitter) : "");
      fig.xlabel = "dx";
      fig.ylabel = "relative L2 error";
      fig.logx = fig.logy = true;
      fig.caption =
          "Relative L2 error over particles two supports from the edge against dx at fixed h/dx; "
          "the fitted order (+/- its standard error) is in each label. Guides: slope 2 and slope 1 "
          "below the corrected gradient, slope -1 below the plain gradient (perturbed lattices).";

      for (const std::string& op : operator_list()) {
        std::vector<double> e2, einf;
        for (const LevelResult& l : levels) {
          e2.push_back(l.ops.at(op).l2());
          einf.push_back(l.ops.at(op).linf());
        }
        const OrderFit fit = fit_observed_order(dx, e2);
        const std::size_t m = e2.size();
        const double local = std::log(e2[m - 2] / e2[m - 1]) / std::log(dx[m - 2] / dx[m - 1]);
        const std::string mb = base + "." + op;
        const std::string cn = case_base + "/" + op;
        const auto record = [&](const std::string& what, double v) {
          if (book.metrics().contains(mb + "." + what)) book.record(cn, mb + "." + what, v);
        };
        record("order", fit.order);
        record("local_order", local);
        record("finest_l2_error", e2.back());
        record("coarsest_l2_error", e2.front());
        record("finest_projection", levels.back().ops.at(op).projection());
        if (levels.back().gaps.count(op)) {
          record("floor_finest", levels.back().gaps.at(op).l2());
          record("floor_coarsest", levels.front().gaps.at(op).l2());
        }
        orders.rows.push_back({kname, lattice, op, g3(fit.order), g3(fit.order_stderr),
                               format_significant(fit.r_squared, 4), g3(local), g3(e2.back()),
                               g3(einf.back())});
        fig.series.push_back({fmt::format("{} (p = {:.2f} +/- {:.2f})", op, fit.order,
                                          fit.order_stderr),
                              dx, e2, "linespoints"});
      }
      // Guides, each at half the level of the series it is meant to be read against: slope 2
      // from the corrected gradient's coarsest point, slope 1 to its finest point, and (perturbed)
      // slope -1 from the plain gradient's coarsest point.
      {
        const auto guide = [&](double slope, double anchor_dx, double anchor_e) {
          Series s;
          s.label = fmt::format("slope {}", slope);
          s.style = "lines";
          for (double d : dx) {
            s.x.push_back(d);
            s.y.push_back(0.5 * anchor_e * std::pow(d / anchor_dx, slope));
          }
          fig.series.push_back(s);
        };
        const LevelResult &coarse = levels.front(), &fine = levels.back();
        guide(2.0, coarse.dx, coarse.ops.at("gradient_corrected").l2());
        guide(1.0, fine.dx, fine.ops.at("gradient_corrected").l2());
        if (jitter > 0.0) guide(-1.0, coarse.dx, coarse.ops.at("gradient_plain").l2());
      }
      res.figures.push_back(fig);

      double lin_c = 0.0, lin_p = 0.0;
      std::vector<double> lin_l2;
      for (const LevelResult& l : levels) {
        lin_c = std::max(lin_c, l.linear_corrected);
        lin_p = std::max(lin_p, l.linear_plain.linf());
        lin_l2.push_back(l.linear_plain.l2());
      }
      const OrderFit lin_fit = fit_observed_order(dx, lin_l2);
      const auto record_if = [&](const std::string& name, double v) {
        if (book.metrics().contains(name)) book.record(case_base, name, v);
      };
      record_if(base + ".linear_field.corrected_max_error", lin_c);
      record_if(base + ".linear_field.plain_max_error", lin_p);
      record_if(base + ".linear_field.plain_l2_finest", lin_l2.back());
      record_if(base + ".linear_field.plain_l2_order", lin_fit.order);
      // Lattice-wide minimum of interior particles (the fits mean something only with enough).
      record_if(base + ".interior_particles_coarsest", static_cast<double>(levels.front().interior));
      res.notes.push_back(fmt::format(
          "{} / {}: particles in the error window {} (n = {}) to {} (n = {}); linear field "
          "1 + 2x - 5y: corrected gradient max relative error {}; difference gradient without L "
          "max {}, relative L2 {} (finest) with fitted order {}.",
          kname, lattice, levels.front().interior, levels.front().n, levels.back().interior,
          levels.back().n, g3(lin_c), g3(lin_p), g3(lin_l2.back()), g3(lin_fit.order)));
    }
  }
  res.tables.push_back(orders);

  {
    std::string ops;
    for (const std::string& op : operator_list())
      ops += fmt::format("\n- `{}`: {}", op, describe_operator(op));
    std::string ns;
    for (int n : kResolutions) ns += (ns.empty() ? "" : ", ") + std::to_string(n);
    res.notes.insert(
        res.notes.begin(),
        fmt::format(
            "Lattices of n x n particles on the unit square, n = {} (dx = 1/n), h/dx fixed at each "
            "kernel's default; perturbed lattices move each coordinate by a uniform random offset "
            "in [-{} dx, {} dx] (std::mt19937, seed {} + n). Volumes V_j = 1/psi_j and the "
            "correction matrices L_i come from the solver's passes (Scheme::kernel_sums, "
            "Scheme::gradient_correction); the momentum and continuity rates are the solver's "
            "own (Scheme::pressure, Scheme::forces) with zero gravity and viscosity off, for "
            "p = {} Pa sin 2 pi x sin 2 pi y (rho from the inverse Tait law, rho0 = {}, c0 = {}) "
            "and u = {} m/s (sin 2 pi x cos 2 pi y, cos 2 pi x sin 2 pi y). Field f = sin 2 pi x "
            "sin 2 pi y. Errors: relative L2 (root of sum |e|^2 over sum |exact|^2) over particles "
            "at least {} supports from the edge. Orders: least-squares slope of log error on "
            "log dx (GSL). Theory: Quinlan, Basa & Lastiwka (2006), Int. J. Numer. Meth. Engng "
            "67, 2074-2093. Operators:{}",
            ns, kJitter, kJitter, kSeed, kP0, kRho0, kC0, kU, kMarginSupports, ops));
  }

  res.verdicts = book.finish();
  res.wall_seconds = clock.seconds();
  return res;
}

}  // namespace slamsph::verification
