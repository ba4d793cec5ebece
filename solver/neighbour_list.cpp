#include "solver/neighbour_list.hpp"

#include <algorithm>

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#endif

namespace slamsph {

namespace {

// The candidates b <= j < e of particle i (a run of consecutive indices: one row of cells) that
// lie within the radius, j != i. Both sweeps of the build go through here, so they keep the same
// pairs. With Keep, the kept indices are appended at out + c in ascending order; the slots past
// them may be overwritten (the vector path stores eight per block of eight candidates, so out
// needs as many slots as the particle has candidates). Returns c plus the number kept.
template <bool Keep>
inline std::uint32_t scan_candidates(const double* __restrict x, const double* __restrict y,
                                     std::uint32_t b, std::uint32_t e, std::uint32_t i, double xi,
                                     double yi, double r2max, std::uint32_t* __restrict out,
                                     std::uint32_t c) {
  std::uint32_t j = b;
#if defined(__AVX512F__) && defined(__AVX512VL__)
  // Eight candidates per block: their distances compared in one vector, the kept indices
  // compressed in a register and stored as one vector (a scalar compaction loop, one store and
  // one dependent add per candidate, was 7 % of a wedge run).
  const __m512d vxi = _mm512_set1_pd(xi), vyi = _mm512_set1_pd(yi), vr2 = _mm512_set1_pd(r2max);
  const __m256i lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (; j + 8 <= e; j += 8) {
    const __m512d rx = _mm512_sub_pd(vxi, _mm512_loadu_pd(x + j));
    const __m512d ry = _mm512_sub_pd(vyi, _mm512_loadu_pd(y + j));
    const __m512d r2 = _mm512_add_pd(_mm512_mul_pd(rx, rx), _mm512_mul_pd(ry, ry));
    auto keep = static_cast<unsigned>(_mm512_cmp_pd_mask(r2, vr2, _CMP_LT_OQ));
    if (i - j < 8u) keep &= ~(1u << (i - j));  // the particle itself
    if constexpr (Keep) {
      const __m256i idx = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(j)), lanes);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + c),
                          _mm256_maskz_compress_epi32(static_cast<__mmask8>(keep), idx));
    }
    c += static_cast<std::uint32_t>(__builtin_popcount(keep));
  }
#endif
  for (; j < e; ++j) {
    const double rx = xi - x[j], ry = yi - y[j];
    if constexpr (Keep) out[c] = j;
    c += (rx * rx + ry * ry < r2max && j != i) ? 1u : 0u;
  }
  return c;
}

}  // namespace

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
    std::uint32_t c = 0;
    for (int k = 0; k < nr; ++k)
      c = scan_candidates<false>(x, y, ranges[k].begin, ranges[k].end, i, x[i], y[i], r2max,
                                 nullptr, c);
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
    // The compaction writes past the last kept entry, so it goes through a per-thread buffer
    // as long as the candidate set.
    std::size_t candidates = 0;
    for (int k = 0; k < nr; ++k) candidates += ranges[k].end - ranges[k].begin;
    thread_local std::vector<std::uint32_t> buffer;
    if (buffer.size() < candidates + 1) buffer.resize(2 * candidates + 1);
    std::uint32_t c = 0;
    for (int k = 0; k < nr; ++k)
      c = scan_candidates<true>(x, y, ranges[k].begin, ranges[k].end, i, x[i], y[i], r2max,
                                buffer.data(), c);
    std::copy(buffer.data(), buffer.data() + c, index_.data() + offset_[i]);
  }
}

}  // namespace slamsph
