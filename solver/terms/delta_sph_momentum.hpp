#pragma once
// Momentum of delta-SPH (Antuono et al. 2010, Comput. Phys. Commun. 181; Marrone et al. 2011,
// Comput. Methods Appl. Mech. Engrg. 200, 1526-1542; Sun et al. 2017):
//   du_i/dt = -(1 / rho_i) sum_j (p_i + p_j) grad_i W_ij V_j
//             + (alpha h c0 rho0 / rho_i + K nu) sum_j pi_ij grad_i W_ij V_j + g,
//   pi_ij = (u_j - u_i) . (r_j - r_i) / |r_ij|^2  (= Pi_ij of (3.36)),
// with the plain, antisymmetric gradient in the pressure part (m_i a_ij = -m_j a_ji with
// m_i = rho_i V_i). The artificial viscosity is the viscous operator of (3.35) with K nu replaced
// by alpha h c0 rho0 / rho_i; the physical K nu stays beside it when scheme.viscosity is on.
#include <cstdint>

#include "solver/pair_loops.hpp"
#include "solver/terms/scheme_params.hpp"
#include "solver/terms/viscous_pair.hpp"

namespace slamsph {

template <bool Viscous>
struct DeltaSphMomentum {
  double ux, uy, p, px = 0.0, py = 0.0, vx = 0.0, vy = 0.0;
  double physical_factor, artificial, gravity;
  DeltaSphMomentum(const Particles& P, std::uint32_t i, const SchemeParams& s)
      : ux(P.vx[i]), uy(P.vy[i]), p(P.p[i]),
        physical_factor(Viscous ? s.viscous_factor : 0.0), artificial(s.artificial_viscosity),
        gravity(s.gravity) {}
  struct PairSums {
    double px = 0.0, py = 0.0, vx = 0.0, vy = 0.0;
  };
  PairSums pair_sums(const Particles& P, const GradientPair& q) const {
    PairSums c;
    const double f = (p + P.p[q.j]) * q.vj;
    c.px = f * q.wx;
    c.py = f * q.wy;
    const ViscousPair v = viscous_pair(ux, uy, q);
    c.vx = v.x;
    c.vy = v.y;
    return c;
  }
  void add(const PairSums& c) {
    px += c.px;
    py += c.py;
    vx += c.vx;
    vy += c.vy;
  }
  void pair(const Particles& P, const GradientPair& q) { add(pair_sums(P, q)); }
  double rate(const Particles& P, std::uint32_t i, double pressure_sum, double viscous_sum) const {
    const double inv_rho = 1.0 / P.rho[i];
    return -pressure_sum * inv_rho + (artificial * inv_rho + physical_factor) * viscous_sum;
  }
  void store(Particles& P, std::uint32_t i) const {
    P.ax[i] = rate(P, i, px, vx);
    P.ay[i] = rate(P, i, py, vy) + gravity;
  }
};

}  // namespace slamsph
