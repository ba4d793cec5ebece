#pragma once
// Continuity through the Riemann solver (Zhang, Hu & Adams 2017, solver/terms/riemann_solver.hpp):
//   d rho_i / dt = 2 rho_i sum_j (u_i - u*) . grad_i W_ij V_j,
//   u* = (u_i + u_j) / 2 + (U* - (U_L + U_R) / 2) n,   n = r_ji / |r_ji|,
// the pair-average velocity with its component along n replaced by U*. For equal pressures it is
// (3.34); a pressure jump adds the acoustic density diffusion -rho_i / (rho_bar c0) (p_i - p_j)
// |grad W| V_j. Wall and body particles enter with their own velocity (zero, or the body's) and
// their extrapolated pressure and density.
// Hydrostatic balance (scheme.riemann_hydrostatic_balance, g = SchemeParams::
// riemann_balance_gravity, vertical): the jump is taken as p_i - p_j - rho_bar g (y_i - y_j), zero
// for water at rest (p_j - p_i = rho g (y_j - y_i)). Without it the jump of the hydrostatic
// gradient is a density diffusion whose sum, like the Molteni-Colagrossi term's, does not cancel
// where the free surface cuts the support, and the still tank settles 2-4 % of rho0 g H too high.
// The same idea as subtracting the hydrostatic density from the diffusion term (Fourtakas et al.
// 2019, Comput. Fluids 190, 346-361); a departure from Zhang, Hu & Adams (2017).
#include <cmath>
#include <cstdint>

#include "solver/pair_loops.hpp"
#include "solver/terms/riemann_solver.hpp"
#include "solver/terms/scheme_params.hpp"

namespace slamsph {

struct RiemannContinuity {
  double ux, uy, p, rho, c0, g, div = 0.0;
  RiemannContinuity(const Particles& P, std::uint32_t i, const SchemeParams& s)
      : ux(P.vx[i]), uy(P.vy[i]), p(P.p[i]), rho(P.rho[i]), c0(s.sound_speed),
        g(s.riemann_balance_gravity) {}
  void pair(const Particles& P, const GradientPair& q) {
    const std::uint32_t j = q.j;
    // n = r_ji / |r_ji| = -r_ij sqrt(1 / r^2); coincident particles have inv_r2 = 0 and no pair.
    const double inv_r = std::sqrt(q.inv_r2);
    const double nx = -q.rx * inv_r, ny = -q.ry * inv_r;
    const double rho_bar = 0.5 * (rho + P.rho[j]);
    // Only U* - U_bar enters u*; the limiter (eta = 0 here) acts on P* alone.
    // g = 0 (off) leaves p - 0 = p: the unbalanced jump bit for bit.
    const double p_left = p - rho_bar * g * q.ry;
    const double jump = riemann_star(0.0, 0.0, p_left, P.p[j], rho_bar, c0, 0.0).u_star_jump;
    const double sx = 0.5 * (ux + q.uxj) + jump * nx, sy = 0.5 * (uy + q.uyj) + jump * ny;
    div += 2.0 * ((ux - sx) * q.gx + (uy - sy) * q.gy) * q.vj;
  }
  void store(Particles& P, std::uint32_t i) const { P.drho[i] = rho * div; }
};

}  // namespace slamsph
