#pragma once
// GSL adaptive quadrature over a kernel's support (QAGP: QAGS with known break points, the
// spline knots): radially, and over the disc in Cartesian coordinates by nested QAGP.
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include "verification/suites/kernels/shapes.hpp"

namespace slamsph::verification::suites::kernels {

using Fn1 = std::function<double(double)>;
using Fn2 = std::function<double(double, double)>;

struct Quadrature {
  double value = 0.0, abserr = 0.0;
  int status = GSL_SUCCESS;
};

class Integrator {
 public:
  explicit Integrator(std::size_t limit = 2000);
  // int f over [points.front(), points.back()] with the interior break points of `points`
  // (ascending). Round-off and limit statuses are reported, not thrown: the value's verdict
  // decides whether the accuracy was enough.
  Quadrature qagp(const Fn1& f, std::vector<double> points, double epsabs, double epsrel);

 private:
  std::size_t limit_;
  std::unique_ptr<gsl_integration_workspace, decltype(&gsl_integration_workspace_free)> ws_;
};

// 2 pi int_0^R W_of_q(q) q dq over the full support (W_of_q already carries h^2).
Quadrature radial_integral(const KernelShape& shape, const Fn1& W_of_q);

// int int g(sx, sy) over the disc |s| < R (nested QAGP: inner over sy with break points where
// the circles |s| = knot cross the line, outer over sx with break points at the knots).
struct Cartesian {
  double value = 0.0, abserr = 0.0;
  int worst_status = GSL_SUCCESS;
};
Cartesian cartesian_integral(const KernelShape& shape, const Fn2& g);

}  // namespace slamsph::verification::suites::kernels
