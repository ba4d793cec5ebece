#include "solver/neighbour_list.hpp"

#include <omp.h>

#include <algorithm>

namespace slamsph {

void NeighbourList::build(const Particles& P, const CellGrid& grid, double radius) {
  radius_ = radius;
  const double r2max = radius * radius;
  const std::size_t n = P.size();
  const double* __restrict x = P.x.data();
  const double* __restrict y = P.y.data();
  count_.resize(n);
  offset_.resize(n + 1);
#pragma omp parallel
  {
    // One sweep over the candidates: each thread compacts the lists of its contiguous share of
    // the particles into a buffer of its own, and copies it into place once the offsets are
    // known (a count sweep and a fill sweep took twice the distance tests).
    const auto nth = static_cast<std::size_t>(omp_get_num_threads());
    const auto tid = static_cast<std::size_t>(omp_get_thread_num());
#pragma omp single
    chunks_.resize(nth);
    std::vector<std::uint32_t>& out = chunks_[tid];
    const std::size_t first = n * tid / nth, last = n * (tid + 1) / nth;
    std::size_t used = 0;
    for (std::size_t ii = first; ii < last; ++ii) {
      const auto i = static_cast<std::uint32_t>(ii);
      IndexRange ranges[3];
      const int nr = grid.neighbour_ranges_of(i, ranges);
      std::size_t candidates = 0;
      for (int k = 0; k < nr; ++k) candidates += ranges[k].end - ranges[k].begin;
      // Branch-free compaction (a mispredicted "inside the support?" branch per candidate cost
      // more than the arithmetic) writes one slot past the last kept entry.
      if (out.size() < used + candidates + 1) out.resize(2 * (used + candidates + 1));
      std::uint32_t* __restrict o = out.data() + used;
      const double xi = x[i], yi = y[i];
      std::uint32_t c = 0;
      for (int k = 0; k < nr; ++k)
        for (std::uint32_t j = ranges[k].begin; j < ranges[k].end; ++j) {
          const double rx = xi - x[j], ry = yi - y[j];
          o[c] = j;
          c += (rx * rx + ry * ry < r2max && j != i) ? 1u : 0u;
        }
      count_[i] = c;
      used += c;
    }
#pragma omp barrier
#pragma omp single
    {
      offset_[0] = 0;
      for (std::size_t i = 0; i < n; ++i) offset_[i + 1] = offset_[i] + count_[i];
      index_.resize(offset_[n]);
    }
    std::copy(out.data(), out.data() + used, index_.data() + offset_[first]);
  }
}

}  // namespace slamsph
