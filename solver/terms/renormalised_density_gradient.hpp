#pragma once
// The renormalised density gradient of delta-SPH (Antuono et al. 2010, Comput. Phys. Commun. 181,
// 532-549), a pass of its own before the force pass, which reads it at both ends of a pair:
//   <grad rho>_i^L = L_i sum_j (rho_j - rho_i) grad_i W_ij V_j,
//   L_i = [ sum_j V_j grad_i W_ij (x) (r_j - r_i) ]^{-1}   (as (3.38))
// over fluid neighbours only, with L_i summed over the same neighbours: the renormalisation then
// makes the gradient of a linear density exact wherever the fluid support is cut (free surface,
// walls, body), which is what lets the diffusion of renormalised_density_diffusion.hpp vanish on
// hydrostatics. Walls and the body do not enter (their density is extrapolated, not a fluid state).
// Where det M < GradientCorrection::kMinDeterminant (splashes) L = I, as for (3.38).
#include <cmath>
#include <cstdint>

#include "solver/pair_loops.hpp"
#include "solver/terms/gradient_correction.hpp"
#include "solver/terms/scheme_params.hpp"

namespace slamsph {

struct RenormalisedDensityGradient {
  static constexpr FieldSet kFields{Field::DensityGradient};
  static constexpr bool kBranchesPerPair = true;  // walls and the body take no part
  double rho_i, m00 = 0.0, m01 = 0.0, m10 = 0.0, m11 = 0.0, gx = 0.0, gy = 0.0;
  RenormalisedDensityGradient(const Particles& P, std::uint32_t i, const SchemeParams&)
      : rho_i(P.rho[i]) {}
  void pair(const Particles& P, const GradientPair& q) {
    if (P.phase[q.j] != static_cast<std::uint8_t>(Phase::Fluid)) return;
    const double v = q.vj;
    m00 -= v * q.wx * q.rx;  // r_j - r_i = -r_ij
    m01 -= v * q.wx * q.ry;
    m10 -= v * q.wy * q.rx;
    m11 -= v * q.wy * q.ry;
    const double d = (P.rho[q.j] - rho_i) * v;
    gx += d * q.wx;
    gy += d * q.wy;
  }
  void store(Particles& P, std::uint32_t i) const {
    const double det = m00 * m11 - m01 * m10;
    if (!(det >= GradientCorrection::kMinDeterminant) || !std::isfinite(det)) {
      P.grad_rho_x[i] = gx;
      P.grad_rho_y[i] = gy;
      return;
    }
    const double inv = 1.0 / det;
    P.grad_rho_x[i] = (m11 * gx - m01 * gy) * inv;
    P.grad_rho_y[i] = (-m10 * gx + m00 * gy) * inv;
  }
};

}  // namespace slamsph
