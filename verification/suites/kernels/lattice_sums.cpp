#include "verification/suites/kernels/lattice_sums.hpp"

#include "solver/cell_grid.hpp"
#include "solver/equation_of_state.hpp"
#include "solver/neighbour_list.hpp"
#include "solver/scheme.hpp"
#include "verification/suites/common/suite_support.hpp"

namespace slamsph::verification::suites::kernels {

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
  Particles P = unit_square_lattice(n, 0.0, 1u, 1000.0);
  P.allocate_scratch(scheme.fields());
  CellGrid grid(unit_square_box(n), scheme.list_radius());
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

}  // namespace slamsph::verification::suites::kernels
