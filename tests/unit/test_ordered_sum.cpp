// The fixed-block sums over particles (solver/ordered_sum.hpp): the right totals, and the same bits
// at any thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <array>
#include <cmath>
#include <cstdint>

#include "solver/ordered_sum.hpp"

namespace slamsph {
namespace {

// Sums of integers below 2^53 are exact in any order: 0 + 1 + ... + (n - 1) = n (n - 1) / 2, and
// a second sum of the squares, for lengths on both sides of a block boundary.
TEST(OrderedSum, GivesTheExactSumsOfIntegers) {
  for (std::int64_t n : {0, 1, 2, 127, 128, 129, 255, 256, 1000, 4097}) {
    const auto s = ordered_sum<2>(n, [](std::int64_t i, std::array<double, 2>& acc) {
      acc[0] += static_cast<double>(i);
      acc[1] += static_cast<double>(i * i);
    });
    EXPECT_EQ(s[0], static_cast<double>(n * (n - 1) / 2)) << "n = " << n;
    EXPECT_EQ(s[1], static_cast<double>((n - 1) * n * (2 * n - 1) / 6)) << "n = " << n;
  }
}

// Terms whose sum rounds (1 / (i + 1)): an OpenMP reduction adds each thread's share, and its
// last bits follow the thread count; these must not.
TEST(OrderedSum, IsTheSameAtAnyThreadCount) {
  const int before = omp_get_max_threads();
  const std::int64_t n = 10007;
  auto harmonic = [&] {
    return ordered_sum<1>(n, [](std::int64_t i, std::array<double, 1>& acc) {
      acc[0] += 1.0 / static_cast<double>(i + 1);
    })[0];
  };
  omp_set_num_threads(1);
  const double serial = harmonic();
  for (int threads : {2, 3, 4, 7}) {
    omp_set_num_threads(threads);
    EXPECT_EQ(harmonic(), serial) << threads << " threads";
  }
  omp_set_num_threads(before);
  // H_n = ln n + gamma + 1/(2n) - 1/(12 n^2) + O(n^-4); the tolerance is the rounding of 10^4
  // additions at worst (n eps H_n, about 1e-11), with room.
  const double nd = static_cast<double>(n);
  EXPECT_NEAR(serial, std::log(nd) + 0.5772156649015329 + 0.5 / nd - 1.0 / (12.0 * nd * nd), 1e-10);
}

}  // namespace
}  // namespace slamsph
