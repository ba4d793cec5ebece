#pragma once
// Density filter, thesis (3.39): rho^_i = rho_i - sum_j (rho_i - rho_j) W_ij / sum_j W_ij, which is
// the Shepard average sum_j rho_j W_ij / sum_j W_ij (it keeps a constant field exactly).
#include <cstdint>

#include "solver/pair_loops.hpp"
#include "solver/terms/scheme_params.hpp"

namespace slamsph {

struct DensityFilter {
  double rho_w = 0.0, w = 0.0;
  DensityFilter(const Particles&, std::uint32_t, const SchemeParams&) {}
  void pair(const Particles& P, const KernelPair& q) {
    rho_w += P.rho[q.j] * q.w;
    w += q.w;
  }
  void store(Particles& P, std::uint32_t i) const { P.rho_filtered[i] = rho_w / w; }
};

}  // namespace slamsph
