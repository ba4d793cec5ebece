#pragma once
// Momentum, thesis (3.35) in the dimensionally consistent form (docs/scheme.md):
//   du_i/dt = -(psi_i / rho_i) sum_j (p_i / psi_i^2 + p_j / psi_j^2) grad_i W_ij
//             + K nu sum_j Pi_ij grad_i W_ij V_j + g,                K = 2 (n + 2) = 8 in 2-D
// with (3.36) Pi_ij = (u_j - u_i) . (r_j - r_i) / |r_j - r_i|^2 = (u_i - u_j) . r_ij / |r_ij|^2.
// With uniform particle mass m (rho = m psi) the pressure part is the textbook
// -sum_j m (p_i / rho_i^2 + p_j / rho_j^2) grad W. The viscous part is compiled in only when used.
#include <cstdint>

#include "solver/pair_loops.hpp"
#include "solver/terms/scheme_params.hpp"
#include "solver/terms/viscous_pair.hpp"
#include "solver/terms/viscous_penalty.hpp"

namespace slamsph {

// CorrectedPressure: the pressure term takes the corrected gradient L_i grad W_ij as in the thesis
// (3.37 applied to 3.35); otherwise the plain, antisymmetric one, with which the pair forces are
// equal and opposite and the scheme conserves momentum (and does not feed energy into still
// water; see solver/scene.hpp).
// Penalty: K nu_i with nu_i of the viscous penalty (4.3, solver/terms/viscous_penalty.hpp) in place
// of the uniform K nu.
template <bool Viscous, bool CorrectedPressure = true, bool Penalty = false>
struct Momentum {
  static_assert(Viscous || !Penalty, "the viscous penalty is a viscous term");
  static constexpr FieldSet kFields = Penalty ? kViscousPenaltyFields : FieldSet{};
  double ux, uy, pi_term, px = 0.0, py = 0.0, vx = 0.0, vy = 0.0;
  double viscous_factor, gravity;
  Momentum(const Particles& P, std::uint32_t i, const SchemeParams& s)
      : ux(P.vx[i]), uy(P.vy[i]), pi_term(P.p_over_psi2[i]),
        viscous_factor(Penalty ? kViscousK * P.nu[i] : s.viscous_factor), gravity(s.gravity) {}
  // One neighbour's part of the sums: (p_i / psi_i^2 + p_j / psi_j^2) grad W and Pi_ij grad W V_j.
  struct PairSums {
    double px = 0.0, py = 0.0, vx = 0.0, vy = 0.0;
  };
  PairSums pair_sums(const Particles&, const GradientPair& q) const {
    PairSums c;
    const double pij = pi_term + q.pj;
    if constexpr (CorrectedPressure) {
      c.px = pij * q.gx;
      c.py = pij * q.gy;
    } else {
      c.px = pij * q.wx;
      c.py = pij * q.wy;
    }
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
  // The rate of a pressure sum and a viscous sum (one component), gravity aside.
  double rate(const Particles& P, std::uint32_t i, double pressure_sum, double viscous_sum) const {
    return -P.psi[i] / P.rho[i] * pressure_sum + viscous_factor * viscous_sum;
  }
  void store(Particles& P, std::uint32_t i) const {
    P.ax[i] = rate(P, i, px, vx);
    P.ay[i] = rate(P, i, py, vy) + gravity;
  }
};

}  // namespace slamsph
