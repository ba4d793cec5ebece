#include "verification/suites/kernels/quadrature.hpp"

#include <gsl/gsl_errno.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "verification/metrics/gsl_support.hpp"

namespace slamsph::verification::suites::kernels {
namespace {

double call_fn1(double x, void* params) { return (*static_cast<const Fn1*>(params))(x); }

}  // namespace

Integrator::Integrator(std::size_t limit)
    : limit_(limit), ws_(gsl_integration_workspace_alloc(limit), &gsl_integration_workspace_free) {
  if (!ws_) throw std::runtime_error("gsl_integration_workspace_alloc failed");
}

Quadrature Integrator::qagp(const Fn1& f, std::vector<double> points, double epsabs,
                            double epsrel) {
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

Quadrature radial_integral(const KernelShape& shape, const Fn1& W_of_q) {
  Integrator integ;
  std::vector<double> pts{0.0, shape.R};
  pts.insert(pts.end(), shape.knots.begin(), shape.knots.end());
  const Fn1 f = [&](double q) { return 2.0 * kPi * W_of_q(q) * q; };
  return integ.qagp(f, pts, 1e-16, 1e-14);
}

Cartesian cartesian_integral(const KernelShape& shape, const Fn2& g) {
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

}  // namespace slamsph::verification::suites::kernels
