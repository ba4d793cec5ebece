#include "verification/theory/momentum_theory.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace slamsph::verification {

namespace {
constexpr double kPi = 3.14159265358979323846;

double added_mass(const FreeFallParameters& p, double zeta) {
  const double factor = p.width == WettedWidth::Wagner ? kPi / 2.0 : 1.0;
  const double c = std::min(factor * std::max(zeta, 0.0) / std::tan(p.deadrise), p.half_breadth);
  return p.rho * kPi * c * c / 2.0;
}

// State y = {zeta, P = (M + m_a) V}.
int rhs(double, const double y[], double f[], void* params) {
  const auto& p = *static_cast<const FreeFallParameters*>(params);
  f[0] = y[1] / (p.mass + added_mass(p, y[0]));
  f[1] = p.mass * p.gravity;
  return GSL_SUCCESS;
}
}  // namespace

std::vector<FreeFallState> momentum_theory_free_fall(const FreeFallParameters& p, double t_end,
                                                     double dt_out) {
  if (!(p.mass > 0.0) || !(p.deadrise > 0.0) || !(dt_out > 0.0))
    throw std::invalid_argument("momentum_theory_free_fall: mass, deadrise and dt_out must be positive");
  FreeFallParameters q = p;
  gsl_odeiv2_system sys{rhs, nullptr, 2, &q};
  gsl_odeiv2_driver* d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-6, 1e-12, 1e-10);
  double y[2] = {0.0, p.mass * p.entry_speed};
  double t = 0.0;
  std::vector<FreeFallState> out;
  out.push_back({0.0, 0.0, p.entry_speed});
  const int steps = static_cast<int>(std::ceil(t_end / dt_out - 1e-9));
  for (int k = 1; k <= steps; ++k) {
    const double ti = std::min(k * dt_out, t_end);
    const int status = gsl_odeiv2_driver_apply(d, &t, ti, y);
    if (status != GSL_SUCCESS) {
      gsl_odeiv2_driver_free(d);
      throw std::runtime_error("momentum_theory_free_fall: GSL ODE driver failed (status " +
                               std::to_string(status) + ")");
    }
    out.push_back({t, y[0], y[1] / (p.mass + added_mass(p, y[0]))});
  }
  gsl_odeiv2_driver_free(d);
  return out;
}

}  // namespace slamsph::verification
