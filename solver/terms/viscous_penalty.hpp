#pragma once
// Viscous penalty, thesis (4.1)-(4.3): the solid as a very viscous phase. Each fluid particle's
// solid colour c_i^s = sum_{j solid} W_ij / psi_i (4.1, psi_i of 4.2) sets its viscosity by the
// weighted harmonic mean (4.3), 1 / nu_i = c_i^s / nu_s + c_i^f / nu_f, with c_i^f = 1 - c_i^s
// (walls count with the fluid: they stand in for the water beyond the tank). Far from the body
// nu_i = nu_f; at the face (c^s about 1/2) about 2 nu_f; with nu_s >> nu_f the result hardly
// depends on nu_s until c^s nears 1, i.e. for a fluid particle inside the body. The viscous term
// of (3.35) then uses nu_i of the particle of interest ("the viscosity of interested particle",
// section 4.3). Computed only in scenes with the option on.
#include <cstdint>

#include "solver/neighbour_list.hpp"
#include "solver/particles.hpp"

namespace slamsph {

// What viscous_penalty_viscosity() writes and the viscous term then reads.
inline constexpr FieldSet kViscousPenaltyFields{Field::ViscousPenalty};

// nu from the solid colour by (4.3).
inline double penalty_viscosity(double solid_colour, double nu_fluid, double nu_solid) {
  return 1.0 / (solid_colour / nu_solid + (1.0 - solid_colour) / nu_fluid);
}

template <class Kernel>
void viscous_penalty_viscosity(const Kernel& kernel, const NeighbourList& list, Particles& P,
                               double nu_fluid, double nu_solid) {
  constexpr auto fluid = static_cast<std::uint8_t>(Phase::Fluid);
  constexpr auto solid = static_cast<std::uint8_t>(Phase::Solid);
  const auto n = static_cast<std::int64_t>(P.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::uint32_t>(ii);
    if (P.phase[i] != fluid) {
      P.nu[i] = nu_solid;
      continue;
    }
    double w_solid = 0.0;
    for (const std::uint32_t* it = list.begin(i); it != list.end(i); ++it)
      if (P.phase[*it] == solid) {
        const double rx = P.x[i] - P.x[*it], ry = P.y[i] - P.y[*it];
        w_solid += kernel.W(std::sqrt(rx * rx + ry * ry));
      }
    P.nu[i] = penalty_viscosity(w_solid / P.psi[i], nu_fluid, nu_solid);  // psi: self included
  }
}

}  // namespace slamsph
