#pragma once
// The fluid's load on a rigid body, (3.35) read from the body's side. The part of fluid particle i's
// momentum rate that comes from its solid neighbours j, a_i^s = sum_{j solid} a_ij, is summed by the
// fluid's own Momentum term (the same pair code, over those neighbours alone); the body feels the
// opposite of m_i a_i^s, m_i = rho_i / psi_i, so that the exchange balances by construction:
//   F = -sum_i m_i a_i^s,   T = -sum_i m_i [ (r_i - c) x a_i^s + sum_{j solid} (r_j - r_i) x a_ij ]
// about a point c, each pair's moment taken at the solid particle it acts on.
#include <array>
#include <cstdint>
#include <tuple>
#include <vector>

#include "solver/neighbour_list.hpp"
#include "solver/ordered_sum.hpp"
#include "solver/pair_loops.hpp"
#include "solver/particles.hpp"
#include "solver/terms/scheme_params.hpp"

namespace slamsph {

struct BodyLoad {
  double fx = 0.0, fy = 0.0;  // force per unit depth [N/m]
  double torque = 0.0;        // moment about the reference point [N m/m]
};

// a_i^s by the momentum term's pair sums, and the moments about r_i of its pressure and viscous
// pair parts.
template <class MomentumTerm>
struct SolidShare {
  MomentumTerm momentum;
  double moment_p = 0.0, moment_v = 0.0;
  SolidShare(const Particles& P, std::uint32_t i, const SchemeParams& s) : momentum(P, i, s) {}
  void pair(const Particles& P, const GradientPair& q) {
    const auto c = momentum.pair_sums(P, q);
    momentum.add(c);
    // (r_j - r_i) x c = -(r_ij x c)
    moment_p -= q.rx * c.py - q.ry * c.px;
    moment_v -= q.rx * c.vy - q.ry * c.vx;
  }
};

// The fluid particles with a solid particle in their lists, in index order (the lists are
// symmetric, so the solid particles' own lists name them).
inline std::vector<std::uint32_t> fluid_next_to_solid(const NeighbourList& list,
                                                      const Particles& P) {
  constexpr auto fluid = static_cast<std::uint8_t>(Phase::Fluid);
  constexpr auto solid = static_cast<std::uint8_t>(Phase::Solid);
  std::vector<std::uint8_t> near(P.size(), 0);
  for (std::uint32_t j = 0; j < P.size(); ++j)
    if (P.phase[j] == solid)
      for (const std::uint32_t* it = list.begin(j); it != list.end(j); ++it)
        if (P.phase[*it] == fluid) near[*it] = 1;
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < P.size(); ++i)
    if (near[i]) out.push_back(i);
  return out;
}

// The load about (ref_x, ref_y), after the force pass (it reads the L_i that pass stored). Pass is
// the gradient pass of the fluid's (plain or corrected gradients), MomentumTerm its momentum term.
template <class Pass, class MomentumTerm, class Kernel, class Params>
BodyLoad body_load_pass(const Kernel& kernel, const NeighbourList& list, const Particles& P,
                        const Params& params, double ref_x, double ref_y) {
  constexpr auto solid = static_cast<std::uint8_t>(Phase::Solid);
  const std::vector<std::uint32_t> near = fluid_next_to_solid(list, P);
  const auto n = static_cast<std::int64_t>(near.size());
  NeighbourRecords& records = neighbour_records();
  if constexpr (Pass::kUsesRecords) records.pack(P, true);
  // Summed in fixed blocks (solver/ordered_sum.hpp): the load, and a free body's path with it, are
  // the same at any thread count.
  const auto load = ordered_sum<3>(n, [&](std::int64_t k, std::array<double, 3>& acc) {
    const std::uint32_t i = near[static_cast<std::size_t>(k)];
    thread_local std::vector<std::uint32_t> solids;
    solids.clear();
    for (const std::uint32_t* it = list.begin(i); it != list.end(i); ++it)
      if (P.phase[*it] == solid) solids.push_back(*it);
    std::tuple<SolidShare<MomentumTerm>> terms{SolidShare<MomentumTerm>(P, i, params)};
    Pass::sum(kernel, solids.data(), solids.size(), P, i, params, records, terms);
    const SolidShare<MomentumTerm>& s = std::get<0>(terms);
    const double m = P.rho[i] / P.psi[i];
    const double ax = s.momentum.rate(P, i, s.momentum.px, s.momentum.vx);
    const double ay = s.momentum.rate(P, i, s.momentum.py, s.momentum.vy);
    const double moment = s.momentum.rate(P, i, s.moment_p, s.moment_v);
    acc[0] -= m * ax;
    acc[1] -= m * ay;
    acc[2] -= m * ((P.x[i] - ref_x) * ay - (P.y[i] - ref_y) * ax + moment);
  });
  return BodyLoad{load[0], load[1], load[2]};
}

}  // namespace slamsph
