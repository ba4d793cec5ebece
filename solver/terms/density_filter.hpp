#pragma once
// Density filter, thesis (3.39): rho^_i = rho_i - sum_j (rho_i - rho_j) W_ij / sum_j W_ij, which is
// the Shepard average sum_j rho_j W_ij / sum_j W_ij (it keeps a constant field exactly).
//
// It filters fluid particles only. Wall and body particles keep the density their continuity
// equation gives them: filtered too, each column of wall particles averages itself towards its
// mean, the layers above the water take on the density of those below (a still 0.4 m tank's top
// wall particles reached 2.5 kPa within 0.5 s), and that spurious pressure pushes the water off
// the walls and inflates it (its mass sum rho V grew 23 % in 2 s).
#include <cstdint>

#include "solver/pair_loops.hpp"
#include "solver/terms/scheme_params.hpp"

namespace slamsph {

struct DensityFilter {
  static constexpr FieldSet kFields{Field::DensityFilter};
  double rho_w = 0.0, w = 0.0;
  DensityFilter(const Particles&, std::uint32_t, const SchemeParams&) {}
  void pair(const Particles& P, const KernelPair& q) {
    rho_w += P.rho[q.j] * q.w;
    w += q.w;
  }
  void store(Particles& P, std::uint32_t i) const {
    P.rho_filtered[i] = P.phase[i] == static_cast<std::uint8_t>(Phase::Fluid) ? rho_w / w : P.rho[i];
  }
};

}  // namespace slamsph
