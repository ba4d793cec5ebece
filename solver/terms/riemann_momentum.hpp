#pragma once
// Momentum through the Riemann solver (Zhang, Hu & Adams 2017, solver/terms/riemann_solver.hpp),
// in the psi form of solver/terms/momentum.hpp (V = 1 / psi, m_i = rho_i V_i):
//   du_i/dt = -(psi_i / rho_i) sum_j 2 P* / (psi_i psi_j) grad_i W_ij + K nu sum_j Pi_ij grad_i W_ij V_j + g
//           = -(2 / rho_i) sum_j P* V_j grad_i W_ij + ...
// with the plain, antisymmetric gradient: P* is symmetric in i and j, so m_i a_ij = -m_j a_ji and
// the pair forces are equal and opposite. For equal states P* is the average pressure and the
// term is the usual -(1 / rho_i) sum (p_i + p_j) V_j grad W. The viscous part is that of (3.35).
// Wall and body particles enter with their own velocity and extrapolated pressure.
#include <cmath>
#include <cstdint>

#include "solver/pair_loops.hpp"
#include "solver/terms/riemann_solver.hpp"
#include "solver/terms/scheme_params.hpp"
#include "solver/terms/viscous_pair.hpp"

namespace slamsph {

template <bool Viscous>
struct RiemannMomentum {
  double ux, uy, p, rho, c0, eta, px = 0.0, py = 0.0, vx = 0.0, vy = 0.0;
  double viscous_factor, gravity;
  RiemannMomentum(const Particles& P, std::uint32_t i, const SchemeParams& s)
      : ux(P.vx[i]), uy(P.vy[i]), p(P.p[i]), rho(P.rho[i]), c0(s.sound_speed),
        eta(s.riemann_limiter), viscous_factor(s.viscous_factor), gravity(s.gravity) {}
  struct PairSums {
    double px = 0.0, py = 0.0, vx = 0.0, vy = 0.0;
  };
  // P* of the pair i, j (also for tests).
  double pair_pressure(const Particles& P, const GradientPair& q) const {
    const std::uint32_t j = q.j;
    const double inv_r = std::sqrt(q.inv_r2);
    const double nx = -q.rx * inv_r, ny = -q.ry * inv_r;
    const double u_left = ux * nx + uy * ny, u_right = q.uxj * nx + q.uyj * ny;
    return riemann_star(u_left, u_right, p, P.p[j], 0.5 * (rho + P.rho[j]), c0, eta).p_star;
  }
  PairSums pair_sums(const Particles& P, const GradientPair& q) const {
    PairSums c;
    const double f = 2.0 * pair_pressure(P, q) * q.vj;
    c.px = f * q.wx;
    c.py = f * q.wy;
    if constexpr (Viscous) {
      const ViscousPair v = viscous_pair(ux, uy, q);
      c.vx = v.x;
      c.vy = v.y;
    }
    return c;
  }
  void add(const PairSums& c) {
    px += c.px;
    py += c.py;
    if constexpr (Viscous) {
      vx += c.vx;
      vy += c.vy;
    }
  }
  void pair(const Particles& P, const GradientPair& q) { add(pair_sums(P, q)); }
  double rate(const Particles& P, std::uint32_t i, double pressure_sum, double viscous_sum) const {
    return -pressure_sum / P.rho[i] + viscous_factor * viscous_sum;
  }
  void store(Particles& P, std::uint32_t i) const {
    P.ax[i] = rate(P, i, px, vx);
    P.ay[i] = rate(P, i, py, vy) + gravity;
  }
};

}  // namespace slamsph
