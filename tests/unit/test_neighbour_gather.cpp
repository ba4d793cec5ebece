// The pair loops' gather (solver/neighbour_gather.hpp) reads through the packed records exactly
// what direct loads of the particle arrays give: xi - x_j bit for bit, and copies of u_j, V_j and
// p_j / psi_j^2. Every list length from 0 to past two vector blocks is checked, so the AVX-512
// blocks (where compiled in) and the scalar tail both run, and the two paths are compared.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include "solver/cell_grid.hpp"
#include "solver/neighbour_gather.hpp"
#include "solver/neighbour_list.hpp"

using namespace slamsph;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

Particles random_particles(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0), s(-3.0, 3.0);
  Particles P;
  for (std::size_t k = 0; k < n; ++k) P.add(u(rng), u(rng), 1000.0, Phase::Fluid);
  P.allocate_scratch(FieldSet{});
  for (std::size_t i = 0; i < n; ++i) {
    P.vx[i] = s(rng);
    P.vy[i] = s(rng);
    P.volume[i] = 1e-4 * (1.0 + u(rng));
    P.p_over_psi2[i] = 1e-5 * s(rng);
  }
  return P;
}

}  // namespace

TEST(NeighbourGather, ReadsWhatDirectLoadsRead) {
  Particles P = random_particles(3000, 11);
  const double radius = 0.06;  // about 34 neighbours, blocks of 8 and a tail in most lists
  CellGrid g(Box{0, 0, 1, 1}, radius);
  g.sort(P);
  NeighbourList list;
  list.build(P, g, radius);
  NeighbourRecords rec;
  rec.pack(P, true);
  ASSERT_EQ(rec.motion.size(), P.size());
  ASSERT_EQ(rec.pressure.size(), P.size());

  std::vector<double> rx(64), ry(64), ux(64), uy(64), v(64), q(64);
  std::vector<double> sx(64), sy(64), sux(64), suy(64), sv(64), sq(64);
  std::size_t checked = 0, longest = 0;
  for (std::uint32_t i = 0; i < P.size(); i += 7) {
    const std::uint32_t* nb = list.begin(i);
    const auto full = static_cast<std::size_t>(list.end(i) - nb);
    longest = std::max(longest, full);
    const std::size_t m = std::min<std::size_t>(full, i % 20 == 0 ? full : (i % 20));
    const double xi = P.x[i], yi = P.y[i];
    gather_motion<true>(rec.motion.data(), nb, m, xi, yi, rx.data(), ry.data(), ux.data(), uy.data());
    gather_pressure(rec.pressure.data(), nb, m, v.data(), q.data());
    gather_motion_scalar<true>(rec.motion.data(), nb, 0, m, xi, yi, sx.data(), sy.data(),
                               sux.data(), suy.data());
    gather_pressure_scalar(rec.pressure.data(), nb, 0, m, sv.data(), sq.data());
    for (std::size_t k = 0; k < m; ++k) {
      const std::uint32_t j = nb[k];
      ASSERT_TRUE(same_bits(rx[k], xi - P.x[j])) << "i " << i << " k " << k;
      ASSERT_TRUE(same_bits(ry[k], yi - P.y[j])) << "i " << i << " k " << k;
      ASSERT_TRUE(same_bits(ux[k], P.vx[j]) && same_bits(uy[k], P.vy[j])) << "i " << i << " k " << k;
      ASSERT_TRUE(same_bits(v[k], P.volume[j]) && same_bits(q[k], P.p_over_psi2[j]))
          << "i " << i << " k " << k;
      ASSERT_TRUE(same_bits(rx[k], sx[k]) && same_bits(ry[k], sy[k]) && same_bits(ux[k], sux[k]) &&
                  same_bits(uy[k], suy[k]) && same_bits(v[k], sv[k]) && same_bits(q[k], sq[k]));
      ++checked;
    }
  }
  // Positions only: the velocity buffers are left as they were.
  std::fill(ux.begin(), ux.end(), -1.0);
  const std::uint32_t* nb = list.begin(0);
  const auto m0 = static_cast<std::size_t>(list.end(0) - nb);
  gather_motion<false>(rec.motion.data(), nb, m0, P.x[0], P.y[0], rx.data(), ry.data(), ux.data(),
                       uy.data());
  for (std::size_t k = 0; k < m0; ++k) {
    EXPECT_TRUE(same_bits(rx[k], P.x[0] - P.x[nb[k]]));
    EXPECT_EQ(ux[k], -1.0);
  }
  EXPECT_GT(longest, 16u);  // the lists reach past two blocks of 8
  EXPECT_GT(checked, 1000u);
}
