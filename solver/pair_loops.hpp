#pragma once
// The two gather loops of the scheme. Each particle i sums over its neighbours j in cell order;
// a pass is a list of terms (one header each under solver/terms/), and only the listed terms are
// compiled into its inner loop. A term is a small struct:
//   Term(const Particles&, uint32 i, const Params&)   per-i set-up, accumulators start at zero
//   void pair(const Particles&, const Pair&)           one neighbour (the self pair is included
//                                                      in kernel sums and excluded in gradients)
//   void store(Particles&, uint32 i) const             write the result
// No term writes to particle j, so the loops run in parallel without races.
#include <cmath>
#include <cstdint>
#include <tuple>

#include "solver/cell_grid.hpp"
#include "solver/particles.hpp"

namespace slamsph {

// r_ij = r_i - r_j, its length, and W(r_ij).
struct KernelPair {
  std::uint32_t i, j;
  double rx, ry, r, w;
};

// r_ij, |r_ij|^2 and the (possibly corrected) kernel gradient grad_i W_ij.
struct GradientPair {
  std::uint32_t i, j;
  double rx, ry, r2, gx, gy;
};

// Which particles a pass visits.
enum class Visit { All, FluidOnly };

template <class Kernel, class Params, class... Terms>
void kernel_sum_pass(const Kernel& kernel, const CellGrid& grid, Particles& P,
                     const Params& params) {
  const auto n = static_cast<std::int64_t>(P.size());
  const double* __restrict x = P.x.data();
  const double* __restrict y = P.y.data();
#pragma omp parallel for schedule(static)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::uint32_t>(ii);
    std::tuple<Terms...> terms{Terms(P, i, params)...};
    IndexRange ranges[3];
    const int nr = grid.neighbour_ranges_of(i, ranges);
    const double xi = x[i], yi = y[i];
    for (int k = 0; k < nr; ++k) {
      for (std::uint32_t j = ranges[k].begin; j < ranges[k].end; ++j) {
        const double rx = xi - x[j], ry = yi - y[j];
        const double r2 = rx * rx + ry * ry;
        if (r2 >= kernel.support2) continue;
        const double r = std::sqrt(r2);
        const KernelPair q{i, j, rx, ry, r, kernel.W(r)};
        std::apply([&](auto&... t) { (t.pair(P, q), ...); }, terms);
      }
    }
    std::apply([&](auto&... t) { (t.store(P, i), ...); }, terms);
  }
}

// Gradient pass; with Corrected the gradient is L_i grad_i W_ij (3.37). FluidTerms run for fluid
// particles; WallTerms (a std::tuple of term types) for the others.
template <bool Corrected, class Kernel, class Params, class FluidTerms, class WallTerms>
struct GradientPass;

template <bool Corrected, class Kernel, class Params, class... FT, class... WT>
struct GradientPass<Corrected, Kernel, Params, std::tuple<FT...>, std::tuple<WT...>> {
  template <class... T>
  static inline void sum(const Kernel& kernel, const IndexRange* ranges, int nr,
                         const Particles& P, std::uint32_t i, std::tuple<T...>& terms) {
    const double* __restrict x = P.x.data();
    const double* __restrict y = P.y.data();
    const double xi = x[i], yi = y[i];
    double l00 = 1.0, l01 = 0.0, l10 = 0.0, l11 = 1.0;
    if constexpr (Corrected) {
      l00 = P.L00[i];
      l01 = P.L01[i];
      l10 = P.L10[i];
      l11 = P.L11[i];
    }
    for (int k = 0; k < nr; ++k) {
      for (std::uint32_t j = ranges[k].begin; j < ranges[k].end; ++j) {
        const double rx = xi - x[j], ry = yi - y[j];
        const double r2 = rx * rx + ry * ry;
        if (r2 >= kernel.support2 || r2 == 0.0) continue;
        const double f = kernel.F(std::sqrt(r2));
        double gx = f * rx, gy = f * ry;
        if constexpr (Corrected) {
          const double cx = l00 * gx + l01 * gy, cy = l10 * gx + l11 * gy;
          gx = cx;
          gy = cy;
        }
        const GradientPair q{i, j, rx, ry, r2, gx, gy};
        std::apply([&](auto&... t) { (t.pair(P, q), ...); }, terms);
      }
    }
  }

  static void run(const Kernel& kernel, const CellGrid& grid, Particles& P, const Params& params) {
    const auto n = static_cast<std::int64_t>(P.size());
#pragma omp parallel for schedule(static)
    for (std::int64_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::uint32_t>(ii);
      IndexRange ranges[3];
      const int nr = grid.neighbour_ranges_of(i, ranges);
      if (P.phase[i] == static_cast<std::uint8_t>(Phase::Fluid)) {
        std::tuple<FT...> terms{FT(P, i, params)...};
        sum(kernel, ranges, nr, P, i, terms);
        std::apply([&](auto&... t) { (t.store(P, i), ...); }, terms);
      } else {
        std::tuple<WT...> terms{WT(P, i, params)...};
        sum(kernel, ranges, nr, P, i, terms);
        std::apply([&](auto&... t) { (t.store(P, i), ...); }, terms);
      }
    }
  }
};

}  // namespace slamsph
