// The cell-linked list finds exactly the brute-force neighbours, whatever the particle layout.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <random>
#include <set>

#include "solver/cell_grid.hpp"
#include "solver/neighbour_list.hpp"

using namespace slamsph;

namespace {

std::set<std::uint32_t> grid_neighbours(const Particles& P, const CellGrid& g, std::uint32_t i,
                                        double radius) {
  std::set<std::uint32_t> ids;
  IndexRange ranges[3];
  const int nr = g.neighbour_ranges_of(i, ranges);
  for (int k = 0; k < nr; ++k)
    for (std::uint32_t j = ranges[k].begin; j < ranges[k].end; ++j) {
      if (j == i) continue;
      const double dx = P.x[i] - P.x[j], dy = P.y[i] - P.y[j];
      if (dx * dx + dy * dy < radius * radius) ids.insert(P.id[j]);
    }
  return ids;
}

void expect_equal_to_brute_force(Particles P, const Box& box, double radius) {
  CellGrid g(box, radius);
  g.sort(P);
  for (std::uint32_t i = 0; i < P.size(); ++i) {
    std::set<std::uint32_t> brute;
    for (std::uint32_t j : brute_force_neighbours(P, i, radius)) brute.insert(P.id[j]);
    ASSERT_EQ(grid_neighbours(P, g, i, radius), brute) << "particle id " << P.id[i];
  }
}

}  // namespace

TEST(CellGrid, RandomSetsEqualBruteForce) {
  std::mt19937 rng(42);
  const Box box{-1.0, -0.5, 2.0, 1.5};
  for (int trial = 0; trial < 5; ++trial) {
    std::uniform_real_distribution<double> ux(box.x_min, box.x_max), uy(box.y_min, box.y_max);
    Particles P;
    const int n = 300 + 200 * trial;
    for (int k = 0; k < n; ++k) P.add(ux(rng), uy(rng), 1000.0, Phase::Fluid);
    expect_equal_to_brute_force(P, box, 0.07 + 0.03 * trial);
  }
}

TEST(CellGrid, EdgesEmptyCellsAndCoincidentPoints) {
  const Box box{0.0, 0.0, 1.0, 1.0};
  Particles P;
  // Corners and edges of the box (the upper edges fall into the last cell).
  for (double x : {0.0, 1.0})
    for (double y : {0.0, 0.5, 1.0}) P.add(x, y, 1000.0, Phase::Fluid);
  // A cluster in one corner leaves most cells empty; three coincident points.
  for (int k = 0; k < 20; ++k) P.add(0.01 * k, 0.02, 1000.0, Phase::Wall);
  for (int k = 0; k < 3; ++k) P.add(0.3, 0.3, 1000.0, Phase::Fluid);
  // Points exactly one cell size apart, on cell boundaries.
  for (int k = 0; k <= 10; ++k) P.add(0.1 * k, 0.9, 1000.0, Phase::Fluid);
  expect_equal_to_brute_force(P, box, 0.1);
}

TEST(CellGrid, SortKeepsEveryParticleAndOrdersByCell) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Particles P;
  for (int k = 0; k < 1000; ++k) P.add(u(rng), u(rng), 1000.0 + k, Phase::Fluid);
  const Particles before = P;
  CellGrid g(Box{0, 0, 1, 1}, 0.05);
  g.sort(P);
  std::vector<std::uint32_t> cells;
  for (std::size_t i = 0; i < P.size(); ++i) {
    // Every field moved together: id k still carries density 1000 + k and its position.
    const auto k = P.id[i];
    EXPECT_EQ(P.rho[i], before.rho[k]);
    EXPECT_EQ(P.x[i], before.x[k]);
    EXPECT_EQ(P.y[i], before.y[k]);
    cells.push_back(static_cast<std::uint32_t>(g.cell_y(P.y[i]) * g.nx() + g.cell_x(P.x[i])));
  }
  EXPECT_TRUE(std::is_sorted(cells.begin(), cells.end()));
}

TEST(NeighbourList, HoldsExactlyThePairsWithinItsRadius) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Particles P;
  for (int k = 0; k < 1500; ++k) P.add(u(rng), u(rng), 1000.0, Phase::Fluid);
  for (int k = 0; k < 2; ++k) P.add(0.5, 0.5, 1000.0, Phase::Fluid);  // coincident pair
  const double radius = 0.06;
  CellGrid g(Box{0, 0, 1, 1}, radius);
  g.sort(P);
  NeighbourList list;
  list.build(P, g, radius);
  std::size_t total = 0;
  for (std::uint32_t i = 0; i < P.size(); ++i) {
    std::set<std::uint32_t> from_list(list.begin(i), list.end(i));
    EXPECT_EQ(from_list.size(), static_cast<std::size_t>(list.end(i) - list.begin(i)));
    const auto brute = brute_force_neighbours(P, i, radius);
    EXPECT_EQ(from_list, std::set<std::uint32_t>(brute.begin(), brute.end())) << "particle " << i;
    // In ascending (cell) order, as the sums of the passes run: the rows of cells come in
    // index order, and so do the candidates within a row.
    EXPECT_TRUE(std::is_sorted(list.begin(i), list.end(i))) << "particle " << i;
    total += brute.size();
  }
  EXPECT_EQ(list.pairs(), total);
}

// The build splits the particles among the threads (each counts, then fills, its share's lists):
// the lists must be the same, entry for entry and in order, at any thread count, also when one
// object is rebuilt with another count.
TEST(NeighbourList, IsTheSameAtAnyThreadCount) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Particles P;
  for (int k = 0; k < 2000; ++k) P.add(u(rng), u(rng), 1000.0, Phase::Fluid);
  const double radius = 0.05;
  CellGrid g(Box{0, 0, 1, 1}, radius);
  g.sort(P);
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  NeighbourList serial;
  serial.build(P, g, radius);
  NeighbourList rebuilt;
  for (int threads : {3, 2, 1, 4}) {
    omp_set_num_threads(threads);
    rebuilt.build(P, g, radius);
    ASSERT_EQ(rebuilt.pairs(), serial.pairs()) << threads << " threads";
    for (std::uint32_t i = 0; i < P.size(); ++i)
      ASSERT_TRUE(std::equal(serial.begin(i), serial.end(i), rebuilt.begin(i), rebuilt.end(i)))
          << "particle " << i << ", " << threads << " threads";
  }
  omp_set_num_threads(before);
  EXPECT_GT(serial.pairs(), 0u);
}
