#include "solver/neighbour_list.hpp"

#include <algorithm>

namespace slamsph {

void NeighbourList::build(const Particles& P, const CellGrid& grid, double radius) {
  radius_ = radius;
  const double r2max = radius * radius;
  const auto n = static_cast<std::int64_t>(P.size());
  const double* __restrict x = P.x.data();
  const double* __restrict y = P.y.data();
  count_.resize(P.size());
  offset_.resize(P.size() + 1);
  // Two sweeps over the candidates: count, then fill. Both are branch-free in the inner loop
  // (a mispredicted "inside the support?" branch per candidate cost more than the arithmetic).
#pragma omp parallel for schedule(static)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::uint32_t>(ii);
    IndexRange ranges[3];
    const int nr = grid.neighbour_ranges_of(i, ranges);
    const double xi = x[i], yi = y[i];
    std::uint32_t c = 0;
    for (int k = 0; k < nr; ++k)
      for (std::uint32_t j = ranges[k].begin; j < ranges[k].end; ++j) {
        const double rx = xi - x[j], ry = yi - y[j];
        c += (rx * rx + ry * ry < r2max && j != i) ? 1u : 0u;
      }
    count_[i] = c;
  }
  offset_[0] = 0;
  for (std::size_t i = 0; i < P.size(); ++i) offset_[i + 1] = offset_[i] + count_[i];
  index_.resize(offset_[P.size()]);
#pragma omp parallel for schedule(static)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::uint32_t>(ii);
    IndexRange ranges[3];
    const int nr = grid.neighbour_ranges_of(i, ranges);
    const double xi = x[i], yi = y[i];
    // Branch-free compaction writes one slot past the last kept entry, so it goes through a
    // per-thread buffer as long as the candidate set.
    std::size_t candidates = 0;
    for (int k = 0; k < nr; ++k) candidates += ranges[k].end - ranges[k].begin;
    thread_local std::vector<std::uint32_t> buffer;
    if (buffer.size() < candidates + 1) buffer.resize(2 * candidates + 1);
    std::uint32_t* out = buffer.data();
    std::uint32_t c = 0;
    for (int k = 0; k < nr; ++k)
      for (std::uint32_t j = ranges[k].begin; j < ranges[k].end; ++j) {
        const double rx = xi - x[j], ry = yi - y[j];
        out[c] = j;
        c += (rx * rx + ry * ry < r2max && j != i) ? 1u : 0u;
      }
    std::copy(out, out + c, index_.data() + offset_[i]);
  }
}

}  // namespace slamsph
