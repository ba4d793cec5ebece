#pragma once
// Sums of a kernel over a perfect square lattice: direct, at offsets in the lattice cell, and the
// solver's own number density pass.
#include <algorithm>
#include <cmath>

#include "verification/suites/kernels/shapes.hpp"

namespace slamsph::verification::suites::kernels {

struct LatticeSums {
  double sum_error = 0.0;       // max over offsets |dx^2 sum W - int W|
  double gradient_sum = 0.0;    // max over offsets h |dx^2 sum grad W|
  double moment_error = 0.0;    // max over offsets, k, l |dx^2 sum (x_j - x)_k d_l W - (-E) d_kl|
};

// Direct lattice sums at offsets (a, b) dx / offsets, a, b in {0, ..., offsets - 1}: the error of a
// lattice sum depends on where in the lattice cell it is evaluated (Poisson summation), so the
// maximum over the cell is what a particle off the lattice sees.
template <class K>
LatticeSums lattice_sums(const K& kernel, const KernelShape& shape, double dx, int offsets) {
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

// The solver's number-density pass (Scheme::kernel_sums) on a perfect n x n lattice of the unit
// square at h = h_over_dx / n: max over particles a support away from the edges of
// |dx^2 psi_i - int W|.
double solver_number_density_error(const KernelShape& shape, double h_over_dx, int n);

}  // namespace slamsph::verification::suites::kernels
