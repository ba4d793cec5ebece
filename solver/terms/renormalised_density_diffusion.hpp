#pragma once
// The density diffusion of delta-SPH (Antuono et al. 2010, Comput. Phys. Commun. 181, 532-549),
// added to continuity:
//   d rho_i / dt += delta h c0 sum_j psi_ij . grad_i W_ij V_j,
//   psi_ij = 2 (rho_j - rho_i) r_ji / |r_ij|^2 - (<grad rho>_i^L + <grad rho>_j^L)
// over fluid neighbours, with the renormalised gradients of renormalised_density_gradient.hpp
// (stored by the pass before). For a linear density rho = a + b . r every pair vanishes exactly:
// <grad rho>^L = b at both ends, and with grad_i W_ij = F r_ij the first part is
// 2 (b . r_ji) F (r_ji . r_ij) / r^2 = 2 F b . r_ij = 2 b . grad_i W_ij, the second part's value.
// So hydrostatics is left alone even where the free surface cuts
// the support, where the Molteni-Colagrossi term (density_diffusion.hpp, the first part alone)
// does not vanish. On a density that is not linear the second part is of higher order and the
// term still approximates delta h c0 lap(rho) in the bulk.
#include <cstdint>

#include "solver/pair_loops.hpp"
#include "solver/terms/scheme_params.hpp"

namespace slamsph {

struct RenormalisedDensityDiffusion {
  static constexpr bool kBranchesPerPair = true;  // walls and the body take no part
  static constexpr FieldSet kFields{Field::DensityGradient};
  double rho_i, gx_i, gy_i, coefficient, sum = 0.0;
  RenormalisedDensityDiffusion(const Particles& P, std::uint32_t i, const SchemeParams& s)
      : rho_i(P.rho[i]), gx_i(P.grad_rho_x[i]), gy_i(P.grad_rho_y[i]),
        coefficient(s.density_diffusion) {}
  void pair(const Particles& P, const GradientPair& q) {
    if (P.phase[q.j] != static_cast<std::uint8_t>(Phase::Fluid)) return;
    // r_ji . grad_i W_ij = -r_ij . grad_i W_ij (plain gradient, as the Molteni-Colagrossi term).
    const double first = -2.0 * (P.rho[q.j] - rho_i) * (q.rx * q.wx + q.ry * q.wy) * q.inv_r2;
    const double second = (gx_i + P.grad_rho_x[q.j]) * q.wx + (gy_i + P.grad_rho_y[q.j]) * q.wy;
    sum += (first - second) * q.vj;
  }
  // After the continuity term in the pass: it adds to the rate that term stored.
  void store(Particles& P, std::uint32_t i) const { P.drho[i] += coefficient * sum; }
};

}  // namespace slamsph
