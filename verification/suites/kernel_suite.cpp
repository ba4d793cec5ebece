#include "verification/suites/kernel_suite.hpp"

#include <fmt/format.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/cell_grid.hpp"
#include "solver/equation_of_state.hpp"
#include "solver/kernel.hpp"
#include "solver/neighbour_list.hpp"
#include "solver/scheme.hpp"
#include "solver/version.hpp"
#include "verification/metrics/gsl_support.hpp"
#include "verification/suites/common/suite_support.hpp"

namespace slamsph::verification {
namespace {

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------------
// The kernels' shapes, written down here from their definitions (thesis (3.28), (3.29); Wendland
// 1995; the Gaussian), independently of solver/kernel.cpp. A polynomial kernel is
//   W(r) = alpha sum_t c_t (k_t - q)_+^{n_t} Q_t(q),   q = r / h,
// and its 2-D normalisation follows from 1 = 2 pi h^2 alpha int_0^R q w(q) dq with the exact
//   int_0^k q^{m+1} (k - q)^n dq = k^{m+n+2} (m+1)! n! / (m+n+2)!     (a Beta integral).
// ---------------------------------------------------------------------------------------------

struct ShapeTerm {
  double c;
  double k;
  int n;
  std::vector<double> Q;  // coefficients of Q(q), lowest power first
};

struct KernelShape {
  KernelType type;
  std::string name;
  double R;                    // support / h
  std::vector<double> knots;   // interior knots of the spline, in q
  std::vector<ShapeTerm> terms;
  bool gaussian = false;       // exp(-q^2) on [0, 3), no polynomial

  // w(q), the kernel without its constant.
  double w(double q) const {
    if (gaussian) return q < R ? std::exp(-q * q) : 0.0;
    double s = 0.0;
    for (const ShapeTerm& t : terms) {
      if (q >= t.k) continue;
      double Qv = 0.0;
      for (std::size_t m = t.Q.size(); m-- > 0;) Qv = Qv * q + t.Q[m];
      s += t.c * std::pow(t.k - q, t.n) * Qv;
    }
    return s;
  }
  // dw/dq.
  double dw(double q) const {
    if (gaussian) return q < R ? -2.0 * q * std::exp(-q * q) : 0.0;
    double s = 0.0;
    for (const ShapeTerm& t : terms) {
      if (q >= t.k) continue;
      double Qv = 0.0, dQ = 0.0;
      for (std::size_t m = t.Q.size(); m-- > 0;) Qv = Qv * q + t.Q[m];
      for (std::size_t m = t.Q.size(); m-- > 1;) dQ = dQ * q + static_cast<double>(m) * t.Q[m];
      const double a = t.k - q;
      s += t.c * (-t.n * std::pow(a, t.n - 1) * Qv + std::pow(a, t.n) * dQ);
    }
    return s;
  }
  // int_0^R q w(q) dq, exactly (Beta integrals; for the Gaussian the untruncated 1/2, which is
  // the convention of its constant 1 / (pi h^2)).
  double radial_integral() const {
    if (gaussian) return 0.5;
    long double total = 0.0L;
    for (const ShapeTerm& t : terms)
      for (std::size_t m = 0; m < t.Q.size(); ++m) {
        // k^{m+n+2} (m+1)! n! / (m+n+2)!
        long double v = std::pow(static_cast<long double>(t.k), static_cast<long double>(m + t.n + 2));
        for (int a = 1; a <= static_cast<int>(m) + 1; ++a) v *= a;
        for (int a = 1; a <= t.n; ++a) v *= a;
        for (int a = 1; a <= static_cast<int>(m) + t.n + 2; ++a) v /= a;
        total += static_cast<long double>(t.c) * static_cast<long double>(t.Q[m]) * v;
      }
    return static_cast<double>(total);
  }
  // alpha h^2 derived from the shape.
  double alpha_h2() const { return 1.0 / (2.0 * kPi * radial_integral()); }
  // The exact integral of the implemented (possibly truncated) kernel: 1, or 1 - e^{-9}.
  double expected_integral() const { return gaussian ? 1.0 - std::exp(-R * R) : 1.0; }
  // The exact diagonal of int x (x) grad W dA: -int W dA plus the boundary term of a truncated
  // kernel; the implemented grad W has no delta at the cut, so for the Gaussian
  //   pi int_0^R r^3 F dr = -2 int_0^3 q^3 e^{-q^2} dq = -(1 - (1 + R^2) e^{-R^2}).
  double expected_gradient_moment() const {
    return gaussian ? -(1.0 - (1.0 + R * R) * std::exp(-R * R)) : -1.0;
  }
};

std::vector<KernelShape> kernel_shapes() {
  std::vector<KernelShape> s;
  // (3.29): (3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5, pieces clamped at zero.
  s.push_back({KernelType::Quintic, "quintic", 3.0, {1.0, 2.0},
               {{1.0, 3.0, 5, {1.0}}, {-6.0, 2.0, 5, {1.0}}, {15.0, 1.0, 5, {1.0}}}, false});
  // Monaghan's cubic B-spline: (1/4) (2-q)^3 - (1-q)^3.
  s.push_back({KernelType::CubicSpline, "cubic", 2.0, {1.0},
               {{0.25, 2.0, 3, {1.0}}, {-1.0, 1.0, 3, {1.0}}}, false});
  // Wendland C2: (1 - q/2)^4 (2q + 1) = (1/16) (2 - q)^4 (1 + 2q).
  s.push_back({KernelType::WendlandC2, "wendland_c2", 2.0, {}, {{1.0 / 16.0, 2.0, 4, {1.0, 2.0}}},
               false});
  // Gaussian exp(-q^2), truncated at q = 3.
  s.push_back({KernelType::Gaussian, "gaussian", 3.0, {}, {}, true});
  return s;
}

// ---------------------------------------------------------------------------------------------
// GSL adaptive quadrature (QAGP: QAGS with known break points).
// ---------------------------------------------------------------------------------------------

struct Quadrature {
  double value = 0.0, abserr = 0.0;
  int status = GSL_SUCCESS;
};

using Fn1 = std::function<double(double)>;

double call_fn1(double x, void* params) { return (*static_cast<const Fn1*>(params))(x); }

class Integrator {
 public:
  explicit Integrator(std::size_t limit = 2000)
      : limit_(limit), ws_(gsl_integration_workspace_alloc(limit), &gsl_integration_workspace_free) {
    if (!ws_) throw std::runtime_error("gsl_integration_workspace_alloc failed");
  }
  // int f over [points.front(), points.back()] with the interior break points of `points`
  // (ascending). Round-off and limit statuses are reported, not thrown: the value's verdict
  // decides whether the accuracy was enough.
  Quadrature qagp(const Fn1& f, std::vector<double> points, double epsabs, double epsrel) {
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    Quadrature q;
    if (points.size() < 2 || points.front() == points.back()) return q;
    gsl_function g{&call_fn1, const_cast<Fn1*>(&f)};
    const ScopedGslErrorHandlerOff guard;
    q.status = gsl_integration_qagp(&g, points.data(), points.size(), epsabs, epsrel, limit_,
                                    ws_.get(), &q.value, &q.abserr);
    if (q.status != GSL_SUCCESS && q.status != GSL_EROUND && q.status != GSL_EMAXITER &&
        q.status != GSL_ESING && q.status != GSL_EDIVERGE)
      check_gsl(q.status, "gsl_integration_qagp");
    return q;
  }

 private:
  std::size_t limit_;
  std::unique_ptr<gsl_integration_workspace, decltype(&gsl_integration_workspace_free)> ws_;
};

// 2 pi h^2 int_0^R W(q h) q dq over the full support.
Quadrature radial_integral(const KernelShape& shape, const Fn1& W_of_q) {
  Integrator integ;
  std::vector<double> pts{0.0, shape.R};
  pts.insert(pts.end(), shape.knots.begin(), shape.knots.end());
  const Fn1 f = [&](double q) { return 2.0 * kPi * W_of_q(q) * q; };
  return integ.qagp(f, pts, 1e-16, 1e-14);
}

// int int g(sx, sy) over the disc |s| < R (nested QAGP: inner over sy with break points where
// the circles |s| = knot cross the line, outer over sx with break points at the knots).
struct Cartesian {
  double value = 0.0, abserr = 0.0;
  int worst_status = GSL_SUCCESS;
};

Cartesian cartesian_integral(const KernelShape& shape,
                             const std::function<double(double, double)>& g) {
  Integrator outer, inner;
  Cartesian out;
  const Fn1 outer_f = [&](double sx) {
    const double Y2 = shape.R * shape.R - sx * sx;
    if (Y2 <= 0.0) return 0.0;
    const double Y = std::sqrt(Y2);
    std::vector<double> pts{-Y, Y};
    for (double k : shape.knots)
      if (k > std::fabs(sx)) {
        const double y = std::sqrt(k * k - sx * sx);
        pts.push_back(-y);
        pts.push_back(y);
      }
    const Fn1 inner_f = [&](double sy) { return g(sx, sy); };
    const Quadrature q = inner.qagp(inner_f, pts, 1e-17, 1e-14);
    if (q.status != GSL_SUCCESS) out.worst_status = q.status;
    return q.value;
  };
  std::vector<double> pts{-shape.R, 0.0, shape.R};
  for (double k : shape.knots) {
    pts.push_back(-k);
    pts.push_back(k);
  }
  const Quadrature q = outer.qagp(outer_f, pts, 1e-16, 1e-13);
  out.value = q.value;
  out.abserr = q.abserr;
  if (q.status != GSL_SUCCESS) out.worst_status = q.status;
  return out;
}

// ---------------------------------------------------------------------------------------------
// Everything measured for one kernel.
// ---------------------------------------------------------------------------------------------

struct LatticeSums {
  double sum_error = 0.0;       // max over offsets |dx^2 sum W - int W|
  double gradient_sum = 0.0;    // max over offsets h |dx^2 sum grad W|
  double moment_error = 0.0;    // max over offsets, k, l |dx^2 sum (x_j - x)_k d_l W - (-E) d_kl|
};

// Direct lattice sums at offsets (a, b) dx, a, b in {0, 1/8, ..., 7/8}: the error of a lattice sum
// depends on where in the lattice cell it is evaluated (Poisson summation), so the maximum over
// the cell is what a particle off the lattice sees.
template <class K>
LatticeSums lattice_sums(const K& kernel, const KernelShape& shape, double dx, int offsets = 8) {
  LatticeSums out;
  const int reach = static_cast<int>(std::ceil(kernel.support / dx)) + 1;
  const double I0 = shape.expected_integral(), E = -shape.expected_gradient_moment();
  for (int a = 0; a < offsets; ++a)
    for (int b = 0; b < offsets; ++b) {
      const double ox = a * dx / offsets, oy = b * dx / offsets;
      double s = 0.0, gx = 0.0, gy = 0.0, m00 = 0.0, m01 = 0.0, m10 = 0.0, m11 = 0.0;
      for (int j = -reach; j <= reach + 1; ++j)
        for (int i = -reach; i <= reach + 1; ++i) {
          const double rx = ox - i * dx, ry = oy - j * dx;  // r = x - x_j
          const double r = std::hypot(rx, ry);
          s += kernel.W(r);
          if (r > 0.0) {
            const double f = kernel.F(r);
            gx += f * rx;
            gy += f * ry;
            // (x_j - x) (x) grad_x W = -r (x) F r
            m00 -= rx * f * rx;
            m01 -= rx * f * ry;
            m10 -= ry * f * rx;
            m11 -= ry * f * ry;
          }
        }
      const double V = dx * dx;
      out.sum_error = std::max(out.sum_error, std::fabs(V * s - I0));
      out.gradient_sum = std::max(out.gradient_sum, kernel.h * V * std::hypot(gx, gy));
      out.moment_error = std::max({out.moment_error, std::fabs(V * m00 - E), std::fabs(V * m11 - E),
                                   std::fabs(V * m01), std::fabs(V * m10)});
    }
  return out;
}

// The solver's own number-density pass on a perfect n x n lattice: max over particles a support
// away from the edges of |dx^2 psi_i - int W|.
double solver_number_density_error(const KernelShape& shape, double h_over_dx, int n) {
  const double dx = 1.0 / n;
  SchemeConfig cfg;
  cfg.kernel = shape.type;
  cfg.h = h_over_dx * dx;
  cfg.gradient_correction = false;
  cfg.density_filter = false;
  cfg.free_surface = false;
  cfg.shifting = false;
  cfg.viscosity = false;
  const Scheme scheme(cfg, TaitEquationOfState(1000.0, 40.0, 7.0));
  Particles P = suites::unit_square_lattice(n, 0.0, 1u, 1000.0);
  P.allocate_scratch(scheme.fields());
  CellGrid grid(suites::unit_square_box(n), scheme.list_radius());
  grid.sort(P);
  NeighbourList list;
  list.build(P, grid, scheme.list_radius());
  scheme.kernel_sums(P, list, false);
  const double margin = scheme.support();
  double err = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.x[i] < margin || P.x[i] > 1.0 - margin || P.y[i] < margin || P.y[i] > 1.0 - margin)
      continue;
    err = std::max(err, std::fabs(dx * dx * P.psi[i] - shape.expected_integral()));
  }
  return err;
}

struct KernelReport {
  std::string name;
  double h_over_dx = 0.0;
  double alpha_h2_derived = 0.0, alpha_h2_impl = 0.0;
  double integral_radial = 0.0, integral_radial_err = 0.0;
  double integral_cartesian = 0.0;
  double expected_integral = 1.0;
  LatticeSums lattice;
  double solver_psi_error = 0.0;
  std::vector<double> q, W_h2, dWdr_h3;             // shape figure
  std::vector<double> hdx_sweep, lattice_sweep;     // lattice error against h/dx
  std::vector<std::string> quadrature_notes;
};

template <class K>
KernelReport measure_kernel(const KernelShape& shape, suites::MetricBook& book) {
  KernelReport rep;
  rep.name = shape.name;
  rep.expected_integral = shape.expected_integral();
  const std::string& cs = shape.name;
  const auto metric = [&](const std::string& m, double v) { book.record(cs, cs + "." + m, v); };

  // h deliberately not 1, so that a wrong power of h in a constant shows.
  const double dx = 0.01;
  rep.h_over_dx = default_h_over_dx(shape.type);
  const double h = rep.h_over_dx * dx;
  const K kernel(h);
  const double R = shape.R;

  // Support radius: the implementation's against the definition.
  metric("support_rel_error", std::fabs(kernel.support - R * h) / (R * h));

  // The constant.
  rep.alpha_h2_derived = shape.alpha_h2();
  rep.alpha_h2_impl = kernel.alpha * h * h;
  const double alpha = rep.alpha_h2_derived / (h * h);
  metric("alpha_rel_error", std::fabs(kernel.alpha - alpha) / alpha);

  // W and F against the shape with the derived constant, over the support (q on a fine grid,
  // the knots and their neighbourhoods included); relative to W(0) and to max |F| r.
  {
    const double W0 = alpha * shape.w(0.0);
    double w_err = 0.0, f_err = 0.0, f_scale = 0.0;
    std::vector<double> qs;
    for (int k = 0; k <= 3000; ++k) qs.push_back(R * k / 3000.0 * (1.0 - 1e-12));
    for (double kn : shape.knots)
      for (double d : {-1e-6, -1e-9, 0.0, 1e-9, 1e-6}) qs.push_back(kn + d);
    for (double q : qs) f_scale = std::max(f_scale, std::fabs(alpha * shape.dw(q) / h));
    for (double q : qs) {
      const double r = q * h;
      w_err = std::max(w_err, std::fabs(kernel.W(r) - alpha * shape.w(q)) / W0);
      if (q > 1e-3) {
        // dW/dr = r F(r) = alpha w'(q) / h
        f_err = std::max(f_err, std::fabs(r * kernel.F(r) - alpha * shape.dw(q) / h) / f_scale);
      }
    }
    metric("shape_max_rel_error", w_err);
    metric("gradient_shape_max_rel_error", f_err);
    for (int k = 0; k <= 120; ++k) {
      const double q = (R + 0.5) * k / 120.0;
      rep.q.push_back(q);
      rep.W_h2.push_back(kernel.W(q * h) * h * h);
      rep.dWdr_h3.push_back(q > 0.0 ? q * h * kernel.F(q * h) * h * h * h : 0.0);
    }
  }

  // Integral of W over the full support: radial (2 pi int W r dr), by QAGP between the knots.
  {
    const Fn1 Wq = [&](double q) { return kernel.W(q * h) * h * h; };
    const Quadrature q = radial_integral(shape, Wq);
    rep.integral_radial = q.value;
    rep.integral_radial_err = q.abserr;
    if (q.status != GSL_SUCCESS)
      rep.quadrature_notes.push_back(
          fmt::format("{}: radial QAGP status {} ({})", cs, q.status, gsl_strerror(q.status)));
    metric("integral_radial", q.value);
  }

  // The Cartesian moments by nested QAGP over the disc, in s = x / h (dA = h^2 ds):
  //   int W dA            = h^2 int W(h|s|) ds
  //   int x_k W dA / h    = h^2 int s_k W ds
  //   h int d_l W dA      = h^4 int s_l F ds          (grad W = F r = F h s)
  //   int x_k d_l W dA    = h^4 int s_k s_l F ds
  {
    const auto Wd = [&](double sx, double sy) { return kernel.W(h * std::hypot(sx, sy)) * h * h; };
    // F is finite at r = 0 for every kernel; the guard keeps 1/r finite for the pair-loop form.
    const auto Fd = [&](double sx, double sy) {
      const double r = std::max(h * std::hypot(sx, sy), 1e-12 * h);
      return kernel.F(r) * h * h * h * h;
    };
    std::vector<std::string> statuses;
    auto run = [&](const char* what, const std::function<double(double, double)>& g) {
      const Cartesian c = cartesian_integral(shape, g);
      if (c.worst_status != GSL_SUCCESS)
        statuses.push_back(fmt::format("{} ({})", what, gsl_strerror(c.worst_status)));
      return c.value;
    };
    const double I = run("W", Wd);
    const double mx = run("x W", [&](double a, double b) { return a * Wd(a, b); });
    const double my = run("y W", [&](double a, double b) { return b * Wd(a, b); });
    const double gx = run("dW/dx", [&](double a, double b) { return a * Fd(a, b); });
    const double gy = run("dW/dy", [&](double a, double b) { return b * Fd(a, b); });
    const double g00 = run("x dW/dx", [&](double a, double b) { return a * a * Fd(a, b); });
    const double g01 = run("x dW/dy", [&](double a, double b) { return a * b * Fd(a, b); });
    const double g10 = run("y dW/dx", [&](double a, double b) { return b * a * Fd(a, b); });
    const double g11 = run("y dW/dy", [&](double a, double b) { return b * b * Fd(a, b); });
    const double E = shape.expected_gradient_moment();
    rep.integral_cartesian = I;
    metric("integral_cartesian", I);
    metric("first_moment_max", std::max(std::fabs(mx), std::fabs(my)));
    metric("gradient_zeroth_moment_max", std::max(std::fabs(gx), std::fabs(gy)));
    metric("gradient_first_moment_max_error",
           std::max({std::fabs(g00 - E), std::fabs(g11 - E), std::fabs(g01), std::fabs(g10)}));
    if (!statuses.empty()) {
      std::string s;
      for (const auto& t : statuses) s += (s.empty() ? "" : ", ") + t;
      rep.quadrature_notes.push_back(fmt::format("{}: nested QAGP reported {}", cs, s));
    }
  }

  // Beyond the support: W and grad W exactly zero for r >= R h (1 + 1e-12) (just outside, where
  // r / h cannot round back inside) up to three supports.
  {
    double worst = 0.0;
    for (int k = 0; k <= 4000; ++k) {
      const double r = R * h * (1.0 + 1e-12) + 2.0 * R * h * k / 4000.0;
      worst = std::max({worst, std::fabs(kernel.W(r)) * h * h, std::fabs(kernel.F(r) * r) * h * h * h});
    }
    metric("beyond_support_max", worst);
  }

  // Lattice sums at the kernel's default h/dx.
  rep.lattice = lattice_sums(kernel, shape, dx);
  metric("lattice_sum_max_error", rep.lattice.sum_error);
  metric("lattice_gradient_sum_max", rep.lattice.gradient_sum);
  metric("lattice_gradient_moment_max_error", rep.lattice.moment_error);

  // The solver's number density pass, on a 48 x 48 lattice.
  rep.solver_psi_error = solver_number_density_error(shape, rep.h_over_dx, 48);
  metric("solver_number_density_max_error", rep.solver_psi_error);

  // Lattice-sum error against h / dx (figure only).
  for (int k = 0; k <= 32; ++k) {
    const double hdx = 1.0 + 0.05 * k;
    const K kk(hdx * dx);
    rep.hdx_sweep.push_back(hdx);
    rep.lattice_sweep.push_back(std::max(lattice_sums(kk, shape, dx, 4).sum_error, 1e-17));
  }
  return rep;
}

std::string g4(double v) { return format_significant(v, 4); }
std::string g15(double v) { return fmt::format("{:.15g}", v); }

}  // namespace

SuiteResults run_kernel_suite(const std::filesystem::path& metrics_file) {
  const suites::WallClock clock;
  suites::MetricBook book(metrics_file);
  SuiteResults res;
  res.suite = "kernels";
  res.title = "Kernel normalisation";
  res.code_version = code_version();

  std::vector<KernelReport> reports;
  for (const KernelShape& shape : kernel_shapes()) {
    switch (shape.type) {
      case KernelType::Quintic: reports.push_back(measure_kernel<QuinticKernel>(shape, book)); break;
      case KernelType::CubicSpline:
        reports.push_back(measure_kernel<CubicSplineKernel>(shape, book));
        break;
      case KernelType::WendlandC2:
        reports.push_back(measure_kernel<WendlandC2Kernel>(shape, book));
        break;
      case KernelType::Gaussian:
        reports.push_back(measure_kernel<GaussianKernel>(shape, book));
        break;
    }
  }
  res.verdicts = book.finish();

  res.notes.push_back(
      "Every kernel of the solver (quintic spline, thesis (3.29); cubic B-spline, (3.28) in "
      "Monaghan's form; Wendland C2; Gaussian truncated at 3h) against its definition. The 2-D "
      "normalisation constant is derived in the suite from the kernel's polynomial, written "
      "down there independently of solver/kernel.cpp, by exact Beta integrals "
      "(int_0^k q^{m+1} (k-q)^n dq = k^{m+n+2} (m+1)! n!/(m+n+2)!): quintic 7/(478 pi h^2), "
      "cubic 10/(7 pi h^2), Wendland C2 7/(4 pi h^2); the Gaussian keeps 1/(pi h^2), so that its "
      "truncated integral is 1 - e^-9 and the diagonal of int x (x) grad W dA is "
      "-(1 - 10 e^-9) (the implemented gradient has no delta at the cut).");
  res.notes.push_back(
      "Integrals over the full support by GSL adaptive quadrature (QAGP with the spline knots as "
      "break points): radially (2 pi int W r dr) and over the disc in Cartesian coordinates "
      "(nested QAGP; the inner break points are where the knot circles cross the line). Moments "
      "are made dimensionless with h (x = h s). Evaluated at h = default h/dx x 0.01, so that a "
      "wrong power of h in a constant would show.");
  res.notes.push_back(
      "Lattice sums: on a perfect square lattice at the kernel's default h/dx, at 8 x 8 offsets "
      "in the lattice cell (the Poisson-summation error depends on where the sum is taken), of "
      "V W, V grad W and V (x_j - x) (x) grad W with V = dx^2; and the solver's own number "
      "density pass (Scheme::kernel_sums, dx^2 psi_i) on particles a support away from the edges "
      "of a 48 x 48 lattice.");
  for (const KernelReport& r : reports)
    for (const std::string& n : r.quadrature_notes) res.notes.push_back("Quadrature: " + n);

  Table t;
  t.title = "Kernels: constants, integrals and lattice sums";
  t.header = {"kernel", "h/dx", "alpha h^2 derived", "alpha h^2 solver",
              "int W dA (radial)", "|radial - expected|", "|Cartesian - expected|",
              "max |sum V W - int W|", "max |M - I| (lattice)", "solver max |dx^2 psi - int W|"};
  for (const KernelReport& r : reports)
    t.rows.push_back({r.name, g4(r.h_over_dx), g15(r.alpha_h2_derived), g15(r.alpha_h2_impl),
                      g15(r.integral_radial), g4(std::fabs(r.integral_radial - r.expected_integral)),
                      g4(std::fabs(r.integral_cartesian - r.expected_integral)),
                      g4(r.lattice.sum_error), g4(r.lattice.moment_error), g4(r.solver_psi_error)});
  res.tables.push_back(t);

  Figure shapes;
  shapes.name = "kernel_shapes";
  shapes.title = "Kernels W(q) h^2";
  shapes.xlabel = "q = r / h";
  shapes.ylabel = "W h^2";
  shapes.caption = "The solver's kernels as implemented; each falls to zero at its support (the "
                   "Gaussian is cut at q = 3, where it is e^-9 / pi).";
  Figure grads = shapes;
  grads.name = "kernel_gradients";
  grads.title = "Kernel derivatives dW/dr h^3";
  grads.ylabel = "dW/dr h^3";
  grads.caption = "dW/dr = r F(r) as implemented; zero at the origin and beyond the support.";
  grads.series.clear();
  shapes.series.clear();
  Figure sweep;
  sweep.name = "lattice_sum_error";
  sweep.title = "Lattice-sum error against h/dx";
  sweep.xlabel = "h / dx";
  sweep.ylabel = "max over offsets |sum_j dx^2 W - int W dA|";
  sweep.logy = true;
  sweep.caption = "Error of the zeroth lattice sum on a perfect lattice, maximum over 4 x 4 "
                  "offsets in the cell. Defaults: quintic 1.33, cubic 1.3, Wendland C2 2.0, "
                  "Gaussian 1.0.";
  for (const KernelReport& r : reports) {
    shapes.series.push_back({r.name, r.q, r.W_h2, "lines"});
    grads.series.push_back({r.name, r.q, r.dWdr_h3, "lines"});
    sweep.series.push_back({r.name, r.hdx_sweep, r.lattice_sweep, "linespoints"});
  }
  res.figures = {shapes, grads, sweep};
  res.wall_seconds = clock.seconds();
  return res;
}

}  // namespace slamsph::verification
