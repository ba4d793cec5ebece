#pragma once
// Continuity, thesis (3.34): d rho_i / dt = rho_i sum_j (u_i - u_j) . grad_i W_ij V_j.
#include <cstdint>

#include "solver/pair_loops.hpp"
#include "solver/terms/scheme_params.hpp"

namespace slamsph {

struct Continuity {
  double ux, uy, div = 0.0;
  Continuity(const Particles& P, std::uint32_t i, const SchemeParams&) : ux(P.vx[i]), uy(P.vy[i]) {}
  void pair(const Particles&, const GradientPair& q) {
    div += ((ux - q.uxj) * q.gx + (uy - q.uyj) * q.gy) * q.vj;
  }
  void store(Particles& P, std::uint32_t i) const { P.drho[i] = P.rho[i] * div; }
};

}  // namespace slamsph
