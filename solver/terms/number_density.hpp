#pragma once
// Number density psi_i = sum_j W_ij, self included (4.2), the particle volume V_i = 1 / psi_i
// (the thesis' "sum 1/W_ij" is a typo), and the neighbour count used by free-surface detection.
#include <algorithm>
#include <cstdint>

#include "solver/pair_loops.hpp"
#include "solver/terms/scheme_params.hpp"

namespace slamsph {

struct NumberDensity {
  double psi = 0.0;
  std::uint32_t count = 0;
  NumberDensity(const Particles&, std::uint32_t, const SchemeParams&) {}
  void pair(const Particles&, const KernelPair& q) {
    psi += q.w;
    count += q.w > 0.0 ? 1u : 0u;  // the list reaches a skin beyond the support
  }
  void store(Particles& P, std::uint32_t i) const {
    P.psi[i] = psi;
    P.volume[i] = 1.0 / psi;
    P.neighbours[i] = static_cast<std::uint16_t>(std::min<std::uint32_t>(count, 65535u));
  }
};

}  // namespace slamsph
