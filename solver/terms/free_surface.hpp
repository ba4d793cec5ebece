#pragma once
// Free surface, thesis 3.6.3. Detection: a fluid particle whose neighbour count is below a fraction
// (0.65) of the largest count in the domain lies on the free surface. Correction (3.40):
//   delta u_i = sum_j (u_i - u_j) W_ij / sum_j W_ij,   u^_i = u_i - eps delta u_i
// on free-surface particles only; the integrator applies it, this term computes delta u_i (which
// particle shifting (3.43) also needs, for every particle).
#include <cstdint>

#include "solver/pair_loops.hpp"
#include "solver/terms/scheme_params.hpp"

namespace slamsph {

struct VelocityAverage {
  static constexpr FieldSet kFields{Field::VelocityAverage};
  static constexpr bool kUsesNeighbourVelocity = true;
  double ux, uy, dx = 0.0, dy = 0.0, w = 0.0;
  VelocityAverage(const Particles& P, std::uint32_t i, const SchemeParams&)
      : ux(P.vx[i]), uy(P.vy[i]) {}
  void pair(const Particles&, const KernelPair& q) {
    dx += (ux - q.uxj) * q.w;
    dy += (uy - q.uyj) * q.w;
    w += q.w;
  }
  void store(Particles& P, std::uint32_t i) const {
    P.du_x[i] = dx / w;
    P.du_y[i] = dy / w;
  }
};

// What detect_free_surface() writes.
inline constexpr FieldSet kFreeSurfaceDetectionFields{Field::FreeSurface};

// The largest neighbour count in the domain: the reference of the 65 % rule.
std::uint16_t largest_neighbour_count(const Particles& P);
// Marks fluid particles with fewer than threshold * (largest count) neighbours; returns how many.
std::size_t detect_free_surface(Particles& P, double threshold);

}  // namespace slamsph
