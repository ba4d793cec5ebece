#pragma once
// Pressure of the wall and body particles extrapolated from their fluid neighbours, Adami, Hu &
// Adams (2012, J. Comput. Phys. 231, eq. 27):
//   p_w = [ sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf ] / sum_f W_wf,   r_wf = r_w - r_f,
// the Shepard average of the fluid pressure plus the hydrostatic (and inertial) head across r_wf,
// so that a still tank's walls hold p = rho g (H - y) without a density of their own to drift. A
// particle without fluid in its support takes p = 0. Its density is set from p through (3.33), so
// that every rho in the run stays consistent with its pressure.
#include <cstdint>

#include "solver/equation_of_state.hpp"
#include "solver/neighbour_list.hpp"
#include "solver/particles.hpp"

namespace slamsph {

// The acceleration felt by the non-fluid particles: walls are fixed, the body moves rigidly (its
// centroid's acceleration; the rotational terms are left out, a rotating wedge turns slowly).
struct BoundaryAcceleration {
  double gx = 0.0, gy = 0.0;        // gravity
  double body_ax = 0.0, body_ay = 0.0;
};

template <class Kernel>
void extrapolate_wall_pressure(const Kernel& kernel, const NeighbourList& list, Particles& P,
                               const TaitEquationOfState& eos, const BoundaryAcceleration& a) {
  constexpr auto fluid = static_cast<std::uint8_t>(Phase::Fluid);
  constexpr auto solid = static_cast<std::uint8_t>(Phase::Solid);
  // Tension beyond -B would have no density; such a value means the run has failed anyway.
  const double p_floor = -0.99 * eos.B;
  const auto n = static_cast<std::int64_t>(P.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t ww = 0; ww < n; ++ww) {
    const auto w = static_cast<std::uint32_t>(ww);
    if (P.phase[w] == fluid) continue;
    const double ex = a.gx - (P.phase[w] == solid ? a.body_ax : 0.0);
    const double ey = a.gy - (P.phase[w] == solid ? a.body_ay : 0.0);
    double sw = 0.0, spw = 0.0, shead = 0.0;
    for (const std::uint32_t* it = list.begin(w); it != list.end(w); ++it) {
      const std::uint32_t f = *it;
      if (P.phase[f] != fluid) continue;
      const double rx = P.x[w] - P.x[f], ry = P.y[w] - P.y[f];
      const double W = kernel.W(std::sqrt(rx * rx + ry * ry));
      sw += W;
      spw += P.p[f] * W;
      shead += P.rho[f] * (ex * rx + ey * ry) * W;
    }
    double p = sw > 0.0 ? (spw + shead) / sw : 0.0;
    if (p < p_floor) p = p_floor;
    P.p[w] = p;
    P.p_over_psi2[w] = p / (P.psi[w] * P.psi[w]);
    P.rho[w] = eos.density(p);
  }
}

}  // namespace slamsph
