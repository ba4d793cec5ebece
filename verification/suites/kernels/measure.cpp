#include "verification/suites/kernels/measure.hpp"

#include <fmt/format.h>
#include <gsl/gsl_errno.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "solver/kernel.hpp"
#include "verification/suites/kernels/plan.hpp"
#include "verification/suites/kernels/quadrature.hpp"

namespace slamsph::verification::suites::kernels {
namespace {

// The support and the constant against the definition.
template <class K>
void measure_constants(const K& kernel, const KernelShape& shape, KernelMeasurement& m) {
  const double h = kernel.h, R = shape.R;
  m.support_rel_error = std::fabs(kernel.support - R * h) / (R * h);
  m.alpha_h2_derived = shape.alpha_h2();
  m.alpha_h2_impl = kernel.alpha * h * h;
  const double alpha = m.alpha_h2_derived / (h * h);
  m.alpha_rel_error = std::fabs(kernel.alpha - alpha) / alpha;
}

// W and F against the shape with the derived constant, over the support (q on a fine grid, the
// knots and their neighbourhoods included); relative to W(0) and to max |F| r. Also the samples of
// the shape figures.
template <class K>
void measure_shape(const K& kernel, const KernelShape& shape, KernelMeasurement& m) {
  const double h = kernel.h, R = shape.R;
  const double alpha = m.alpha_h2_derived / (h * h);
  const double W0 = alpha * shape.w(0.0);
  double w_err = 0.0, f_err = 0.0, f_scale = 0.0;
  std::vector<double> qs;
  for (int k = 0; k <= kShapeSamples; ++k)
    qs.push_back(R * k / static_cast<double>(kShapeSamples) * (1.0 - 1e-12));
  for (double kn : shape.knots)
    for (double d : kKnotOffsets) qs.push_back(kn + d);
  for (double q : qs) f_scale = std::max(f_scale, std::fabs(alpha * shape.dw(q) / h));
  for (double q : qs) {
    const double r = q * h;
    w_err = std::max(w_err, std::fabs(kernel.W(r) - alpha * shape.w(q)) / W0);
    // dW/dr = r F(r) = alpha w'(q) / h; the difference as one fused multiply-add, as the
    // compiler contracted it when these numbers were first measured.
    if (q > 1e-3)
      f_err = std::max(f_err,
                       std::fabs(std::fma(r, kernel.F(r), -(alpha * shape.dw(q) / h))) / f_scale);
  }
  m.shape_max_rel_error = w_err;
  m.gradient_shape_max_rel_error = f_err;
  for (int k = 0; k <= kFigureSamples; ++k) {
    const double q = (R + 0.5) * k / static_cast<double>(kFigureSamples);
    m.q.push_back(q);
    m.W_h2.push_back(kernel.W(q * h) * h * h);
    m.dWdr_h3.push_back(q > 0.0 ? q * h * kernel.F(q * h) * h * h * h : 0.0);
  }
}

// Integral of W over the full support: radial (2 pi int W r dr), by QAGP between the knots.
template <class K>
void measure_radial_integral(const K& kernel, const KernelShape& shape, KernelMeasurement& m) {
  const double h = kernel.h;
  const Fn1 Wq = [&](double q) { return kernel.W(q * h) * h * h; };
  const Quadrature q = radial_integral(shape, Wq);
  m.integral_radial = q.value;
  if (q.status != GSL_SUCCESS)
    m.quadrature_notes.push_back(
        fmt::format("{}: radial QAGP status {} ({})", m.name, q.status, gsl_strerror(q.status)));
}

// The Cartesian moments by nested QAGP over the disc, in s = x / h (dA = h^2 ds):
//   int W dA            = h^2 int W(h|s|) ds
//   int x_k W dA / h    = h^2 int s_k W ds
//   h int d_l W dA      = h^4 int s_l F ds          (grad W = F r = F h s)
//   int x_k d_l W dA    = h^4 int s_k s_l F ds
template <class K>
void measure_moments(const K& kernel, const KernelShape& shape, KernelMeasurement& m) {
  const double h = kernel.h;
  const auto Wd = [&](double sx, double sy) { return kernel.W(h * std::hypot(sx, sy)) * h * h; };
  // F is finite at r = 0 for every kernel; the guard keeps 1/r finite for the pair-loop form.
  const auto Fd = [&](double sx, double sy) {
    const double r = std::max(h * std::hypot(sx, sy), 1e-12 * h);
    return kernel.F(r) * h * h * h * h;
  };
  std::string statuses;
  const auto run = [&](const char* what, const Fn2& g) {
    const Cartesian c = cartesian_integral(shape, g);
    if (c.worst_status != GSL_SUCCESS)
      statuses += fmt::format("{}{} ({})", statuses.empty() ? "" : ", ", what,
                              gsl_strerror(c.worst_status));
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
  m.integral_cartesian = I;
  m.first_moment_max = std::max(std::fabs(mx), std::fabs(my));
  m.gradient_zeroth_moment_max = std::max(std::fabs(gx), std::fabs(gy));
  m.gradient_first_moment_max_error =
      std::max({std::fabs(g00 - E), std::fabs(g11 - E), std::fabs(g01), std::fabs(g10)});
  if (!statuses.empty())
    m.quadrature_notes.push_back(fmt::format("{}: nested QAGP reported {}", m.name, statuses));
}

// W and grad W beyond the support, from just outside it (where r / h cannot round back inside) to
// three supports.
template <class K>
double beyond_support_max(const K& kernel, const KernelShape& shape) {
  const double h = kernel.h, R = shape.R;
  double worst = 0.0;
  for (int k = 0; k <= kBeyondSamples; ++k) {
    const double r = R * h * (1.0 + kBeyondGap) + 2.0 * R * h * k / kBeyondSamples;
    worst = std::max({worst, std::fabs(kernel.W(r)) * h * h, std::fabs(kernel.F(r) * r) * h * h * h});
  }
  return worst;
}

// The zeroth lattice-sum error against h / dx (figure only).
template <class K>
void sweep_lattice_sum(const KernelShape& shape, KernelMeasurement& m) {
  for (int k = 0; k <= kSweepSteps; ++k) {
    const double hdx = kSweepFrom + kSweepStep * k;
    const K kk(hdx * kSpacing);
    m.hdx_sweep.push_back(hdx);
    m.lattice_sweep.push_back(
        std::max(lattice_sums(kk, shape, kSpacing, kSweepOffsets).sum_error, 1e-17));
  }
}

template <class K>
void measure_with(const K& kernel, const KernelShape& shape, KernelMeasurement& m) {
  measure_constants(kernel, shape, m);
  measure_shape(kernel, shape, m);
  measure_radial_integral(kernel, shape, m);
  measure_moments(kernel, shape, m);
  m.beyond_support_max = beyond_support_max(kernel, shape);
  m.lattice = lattice_sums(kernel, shape, kSpacing, kLatticeOffsets);
  m.solver_psi_error = solver_number_density_error(shape, m.h_over_dx, kSolverLattice);
  sweep_lattice_sum<K>(shape, m);
}

}  // namespace

KernelMeasurement measure_kernel(const KernelShape& shape) {
  KernelMeasurement m;
  m.name = shape.name;
  m.expected_integral = shape.expected_integral();
  m.h_over_dx = default_h_over_dx(shape.type);
  with_kernel(shape.type, m.h_over_dx * kSpacing, [&](const auto& kernel) {
    measure_with<std::decay_t<decltype(kernel)>>(kernel, shape, m);
  });
  return m;
}

}  // namespace slamsph::verification::suites::kernels
