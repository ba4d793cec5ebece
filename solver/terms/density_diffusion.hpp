#pragma once
// Density diffusion of Molteni & Colagrossi (2009, Comput. Phys. Commun. 180, 861-872), added to
// continuity (3.34); not part of the thesis scheme, off unless scheme.density_diffusion > 0:
//   d rho_i / dt += delta h c0 sum_j 2 (rho_j - rho_i) (r_ji . grad_i W_ij) / |r_ij|^2 V_j
// over fluid neighbours only (the wall and body densities are extrapolated, not a fluid state).
// The sum approximates delta h c0 lap(rho): it damps the acoustic noise of the weakly compressible
// fluid at the grid scale and vanishes for a uniform density. Fluid particles only. It does not
// vanish for a hydrostatic (linear) density where the support is cut by the free surface (the
// first-order part no longer cancels; Antuono et al. 2010 correct that with a renormalised
// gradient), so it is meant for cases without gravity such as the constant-velocity wedge.
#include <cstdint>

#include "solver/pair_loops.hpp"
#include "solver/terms/scheme_params.hpp"

namespace slamsph {

struct DensityDiffusion {
  double rho_i, coefficient, sum = 0.0;
  DensityDiffusion(const Particles& P, std::uint32_t i, const SchemeParams& s)
      : rho_i(P.rho[i]), coefficient(s.density_diffusion) {}
  void pair(const Particles& P, const GradientPair& q) {
    // r_ji . grad_i W_ij = -r_ij . grad_i W_ij (plain gradient: the term stays symmetric in i, j).
    const double fluid = P.phase[q.j] == static_cast<std::uint8_t>(Phase::Fluid) ? 1.0 : 0.0;
    sum -= fluid * 2.0 * (P.rho[q.j] - rho_i) * (q.rx * q.wx + q.ry * q.wy) * q.inv_r2 *
           q.vj;
  }
  // After Continuity in the pass: it adds to the rate that Continuity stored.
  void store(Particles& P, std::uint32_t i) const { P.drho[i] += coefficient * sum; }
};

}  // namespace slamsph
