#pragma once
// The gather of the pair loops: what a pass reads of each neighbour j (position, velocity, and in
// the gradient passes V_j and p_j / psi_j^2), read through i's list into contiguous buffers. The
// values are first packed per particle into records (32 and 16 bytes), so a neighbour costs one or
// two loads instead of six scattered ones; with AVX-512 eight records are loaded at a time and
// transposed into vectors. The buffers hold the same bits as direct loads would: xi - x_j is the
// same subtraction, the rest are copies (reports/performance.md has what it saved).
#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include "solver/particles.hpp"

namespace slamsph {

struct alignas(32) MotionRecord {
  double x, y, vx, vy;
};
struct alignas(16) PressureRecord {
  double volume, p_over_psi2;
};

// The packed records of one simulation's particles. A pass packs what it reads at its start, in
// its own parallel region (a region of its own per pack cost more than the copies on a small
// tank), so a record is never stale whoever called the pass.
struct NeighbourRecords {
  std::vector<MotionRecord> motion;
  std::vector<PressureRecord> pressure;
  // Sizes the records for P: before the parallel region (a resize is not thread-safe).
  void size_for(const Particles& P, bool with_pressure) {
    motion.resize(P.size());
    if (with_pressure) pressure.resize(P.size());
  }
  // Copies P into the sized records: inside a parallel region each thread its static share, and
  // the loop's barrier holds the team until all are in; outside one, the calling thread all.
  void fill(const Particles& P, bool with_pressure);
  // Both, from outside a parallel region.
  void pack(const Particles& P, bool with_pressure) {
    size_for(P, with_pressure);
#pragma omp parallel
    fill(P, with_pressure);
  }
};

// One set per calling thread, like the per-thread pair buffers: the OpenMP team of a pass reads
// its caller's, and simulations run side by side on different threads do not share one.
inline NeighbourRecords& neighbour_records() {
  thread_local NeighbourRecords records;
  return records;
}

inline void NeighbourRecords::fill(const Particles& P, bool with_pressure) {
  const auto n = static_cast<std::int64_t>(P.size());
  MotionRecord* __restrict r = motion.data();
  PressureRecord* __restrict q = pressure.data();
  const double* __restrict x = P.x.data();
  const double* __restrict y = P.y.data();
  const double* __restrict vx = P.vx.data();
  const double* __restrict vy = P.vy.data();
  const double* __restrict v = P.volume.data();
  const double* __restrict pq = P.p_over_psi2.data();
#pragma omp for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    r[i] = {x[i], y[i], vx[i], vy[i]};
    if (with_pressure) q[i] = {v[i], pq[i]};
  }
}

// GCC 12's AVX-512 intrinsics start several results from _mm512_undefined_pd(), and once
// inlined they draw -Wmaybe-uninitialized (GCC bug 105593, fixed in GCC 13): silenced here only.
#if defined(__AVX512F__) && defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#if defined(__AVX512F__)
// [lo | hi]. (The masked form: GCC 12's plain _mm512_insertf64x4 starts from an undefined vector
// and draws a -Wmaybe-uninitialized warning.)
inline __m512d join(__m256d lo, __m256d hi) {
  const __m512d l = _mm512_zextpd256_pd512(lo);
  return _mm512_mask_insertf64x4(l, 0xFF, l, hi, 1);
}
#endif

// The entries k0 <= k < m one by one: the tail of the vector loops, and the whole gather where
// AVX-512 is not compiled in (tests compare the two).
template <bool Velocity>
inline void gather_motion_scalar(const MotionRecord* __restrict rec,
                                 const std::uint32_t* __restrict nb, std::size_t k0, std::size_t m,
                                 double xi, double yi, double* __restrict rx, double* __restrict ry,
                                 double* __restrict ux, double* __restrict uy) {
  for (std::size_t k = k0; k < m; ++k) {
    const MotionRecord& r = rec[nb[k]];
    rx[k] = xi - r.x;
    ry[k] = yi - r.y;
    if constexpr (Velocity) {
      ux[k] = r.vx;
      uy[k] = r.vy;
    }
  }
}
inline void gather_pressure_scalar(const PressureRecord* __restrict rec,
                                   const std::uint32_t* __restrict nb, std::size_t k0,
                                   std::size_t m, double* __restrict v, double* __restrict q) {
  for (std::size_t k = k0; k < m; ++k) {
    v[k] = rec[nb[k]].volume;
    q[k] = rec[nb[k]].p_over_psi2;
  }
}

// For k < m, j = nb[k]: rx[k] = xi - x_j, ry[k] = yi - y_j and, with Velocity, ux[k] = vx_j,
// uy[k] = vy_j.
template <bool Velocity>
inline void gather_motion(const MotionRecord* __restrict rec, const std::uint32_t* __restrict nb,
                          std::size_t m, double xi, double yi, double* __restrict rx,
                          double* __restrict ry, double* __restrict ux, double* __restrict uy) {
  std::size_t k = 0;
#if defined(__AVX512F__)
  const double* base = reinterpret_cast<const double*>(rec);
  const __m512d vxi = _mm512_set1_pd(xi), vyi = _mm512_set1_pd(yi);
  // After the unpacks below, the lanes that hold x (and v_x) of neighbours 0..7, in order.
  const __m512i first = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13);
  const __m512i second = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  for (; k + 8 <= m; k += 8) {
    auto two = [&](std::size_t a) {  // [record a | record a + 4] = [x y vx vy | x y vx vy]
      return join(_mm256_load_pd(base + 4 * nb[k + a]), _mm256_load_pd(base + 4 * nb[k + a + 4]));
    };
    const __m512d z0 = two(0), z1 = two(1), z2 = two(2), z3 = two(3);
    // [x0 x1 vx0 vx1 | x4 x5 vx4 vx5] and [y0 y1 vy0 vy1 | y4 y5 vy4 vy5]; likewise 2, 3, 6, 7.
    const __m512d t0 = _mm512_unpacklo_pd(z0, z1), t1 = _mm512_unpackhi_pd(z0, z1);
    const __m512d t2 = _mm512_unpacklo_pd(z2, z3), t3 = _mm512_unpackhi_pd(z2, z3);
    _mm512_storeu_pd(rx + k, _mm512_sub_pd(vxi, _mm512_permutex2var_pd(t0, first, t2)));
    _mm512_storeu_pd(ry + k, _mm512_sub_pd(vyi, _mm512_permutex2var_pd(t1, first, t3)));
    if constexpr (Velocity) {
      _mm512_storeu_pd(ux + k, _mm512_permutex2var_pd(t0, second, t2));
      _mm512_storeu_pd(uy + k, _mm512_permutex2var_pd(t1, second, t3));
    }
  }
#endif
  gather_motion_scalar<Velocity>(rec, nb, k, m, xi, yi, rx, ry, ux, uy);
}

// For k < m, j = nb[k]: v[k] = V_j, q[k] = p_j / psi_j^2.
inline void gather_pressure(const PressureRecord* __restrict rec, const std::uint32_t* __restrict nb,
                            std::size_t m, double* __restrict v, double* __restrict q) {
  std::size_t k = 0;
#if defined(__AVX512F__)
  const double* base = reinterpret_cast<const double*>(rec);
  const __m512i even = _mm512_setr_epi64(0, 2, 4, 6, 8, 10, 12, 14);
  const __m512i odd = _mm512_setr_epi64(1, 3, 5, 7, 9, 11, 13, 15);
  for (; k + 8 <= m; k += 8) {
    auto four = [&](std::size_t a) {  // records a .. a + 3: [V q | V q | V q | V q]
      const __m256d lo = _mm256_insertf128_pd(
          _mm256_zextpd128_pd256(_mm_load_pd(base + 2 * nb[k + a])), _mm_load_pd(base + 2 * nb[k + a + 1]), 1);
      const __m256d hi = _mm256_insertf128_pd(
          _mm256_zextpd128_pd256(_mm_load_pd(base + 2 * nb[k + a + 2])), _mm_load_pd(base + 2 * nb[k + a + 3]), 1);
      return join(lo, hi);
    };
    const __m512d a = four(0), b = four(4);
    _mm512_storeu_pd(v + k, _mm512_permutex2var_pd(a, even, b));
    _mm512_storeu_pd(q + k, _mm512_permutex2var_pd(a, odd, b));
  }
#endif
  gather_pressure_scalar(rec, nb, k, m, v, q);
}

#if defined(__AVX512F__) && defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

}  // namespace slamsph
