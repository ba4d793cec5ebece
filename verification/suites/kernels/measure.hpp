#pragma once
// Kernel -> numbers: everything the suite measures for one kernel of the solver, at its default
// h/dx and h = (h/dx) kSpacing (plan.hpp).
#include <string>
#include <vector>

#include "verification/suites/kernels/lattice_sums.hpp"
#include "verification/suites/kernels/shapes.hpp"

namespace slamsph::verification::suites::kernels {

struct KernelMeasurement {
  std::string name;
  double h_over_dx = 0.0;
  double expected_integral = 1.0;
  // Definition against implementation.
  double support_rel_error = 0.0;
  double alpha_h2_derived = 0.0, alpha_h2_impl = 0.0, alpha_rel_error = 0.0;
  double shape_max_rel_error = 0.0, gradient_shape_max_rel_error = 0.0;
  // Integrals over the support and beyond it.
  double integral_radial = 0.0, integral_cartesian = 0.0;
  double first_moment_max = 0.0, gradient_zeroth_moment_max = 0.0;
  double gradient_first_moment_max_error = 0.0;
  double beyond_support_max = 0.0;
  // Lattices.
  LatticeSums lattice;
  double solver_psi_error = 0.0;
  // Figures: the shape, and the zeroth lattice-sum error against h/dx.
  std::vector<double> q, W_h2, dWdr_h3;
  std::vector<double> hdx_sweep, lattice_sweep;
  // GSL statuses other than success, one line each.
  std::vector<std::string> quadrature_notes;
};

KernelMeasurement measure_kernel(const KernelShape& shape);

}  // namespace slamsph::verification::suites::kernels
