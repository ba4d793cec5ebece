#include "verification/suites/kernels/judge.hpp"

#include <string>
#include <utility>

namespace slamsph::verification::suites::kernels {

void judge_kernel(const KernelMeasurement& m, MetricBook& book) {
  const std::pair<const char*, double> values[] = {
      {"support_rel_error", m.support_rel_error},
      {"alpha_rel_error", m.alpha_rel_error},
      {"shape_max_rel_error", m.shape_max_rel_error},
      {"gradient_shape_max_rel_error", m.gradient_shape_max_rel_error},
      {"integral_radial", m.integral_radial},
      {"integral_cartesian", m.integral_cartesian},
      {"first_moment_max", m.first_moment_max},
      {"gradient_zeroth_moment_max", m.gradient_zeroth_moment_max},
      {"gradient_first_moment_max_error", m.gradient_first_moment_max_error},
      {"beyond_support_max", m.beyond_support_max},
      {"lattice_sum_max_error", m.lattice.sum_error},
      {"lattice_gradient_sum_max", m.lattice.gradient_sum},
      {"lattice_gradient_moment_max_error", m.lattice.moment_error},
      {"solver_number_density_max_error", m.solver_psi_error},
  };
  for (const auto& [what, value] : values) book.record(m.name, m.name + "." + what, value);
}

}  // namespace slamsph::verification::suites::kernels
