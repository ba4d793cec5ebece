#pragma once
// Sums over the particles (or any index range) whose bits do not depend on the thread count: the
// range is cut into fixed blocks, each block is summed in index order (the blocks in parallel),
// and the block sums are added in block order. An OpenMP reduction adds each thread's share
// instead, so its last bits follow the number of threads, and a free-falling body (whose load
// moves it) then took another path at every thread count.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace slamsph {

// The indices one block holds: fixed, so that the sums are a function of n alone.
inline constexpr std::int64_t kOrderedSumBlock = 128;

// K sums over 0 <= i < n: add(i, acc) adds index i's terms to acc[0..K) (acc starts at zero).
template <std::size_t K, class Add>
std::array<double, K> ordered_sum(std::int64_t n, Add&& add) {
  const std::int64_t blocks = (n + kOrderedSumBlock - 1) / kOrderedSumBlock;
  std::vector<std::array<double, K>> partial(static_cast<std::size_t>(blocks));
#pragma omp parallel for schedule(static)
  for (std::int64_t b = 0; b < blocks; ++b) {
    std::array<double, K> acc{};
    const std::int64_t end = std::min(n, (b + 1) * kOrderedSumBlock);
    for (std::int64_t i = b * kOrderedSumBlock; i < end; ++i) add(i, acc);
    partial[static_cast<std::size_t>(b)] = acc;
  }
  std::array<double, K> total{};
  for (const std::array<double, K>& p : partial)
    for (std::size_t k = 0; k < K; ++k) total[k] += p[k];
  return total;
}

}  // namespace slamsph
