#pragma once
// The two gather loops of the scheme. Each particle i sums over its neighbour list (cell order);
// a pass is a list of terms (one header each under solver/terms/), and only the listed terms are
// compiled into its inner loop. A term is a small struct:
//   Term(const Particles&, uint32 i, const Params&)   per-i set-up, accumulators start at zero
//   void pair(const Particles&, const Pair&)           one neighbour (the self pair is included
//                                                      in kernel sums and excluded in gradients)
//   void store(Particles&, uint32 i) const             write the result
// No term writes to particle j, so the loops run in parallel without races.
#include <array>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <vector>

#include "solver/neighbour_gather.hpp"
#include "solver/neighbour_list.hpp"
#include "solver/particles.hpp"

namespace slamsph {

// r_ij = r_i - r_j, its length, and W(r_ij). The list holds pairs up to support + skin; beyond the
// support W and F are zero, so a term needs no range check of its own.
struct KernelPair {
  std::uint32_t i, j;
  double rx, ry, r, w;
  double inv_r3;  // 1 / r^3 inside the support, 0 for the self pair and beyond (kUsesInvR3 terms)
  double inside;  // 1 where inv_r3 is set, 0 where not (kUsesInvR3 terms): a factor, not a branch
  double uxj, uyj;  // u_j in a pass with a kUsesNeighbourVelocity term, 0 otherwise
};

// A kernel-sum term that declares `static constexpr bool kUsesInvR3 = true` reads
// KernelPair::inv_r3, which the pass then computes in its vectorised geometry loop: one vector
// division per few pairs instead of a scalar division and a branch per pair inside the term.
template <class T, class = void>
struct uses_inv_r3 : std::false_type {};
template <class T>
struct uses_inv_r3<T, std::void_t<decltype(T::kUsesInvR3)>> : std::bool_constant<T::kUsesInvR3> {};

// A kernel-sum term that declares `static constexpr bool kUsesNeighbourVelocity = true` reads u_j
// from the pair (uxj, uyj), which the pass gathers beside the positions (neighbour_gather.hpp):
// the term loop then reads contiguous buffers and vectorises without gathers. In a pass without
// such a term they are 0. The gradient passes hand every term u_j, V_j and p_j / psi_j^2: from
// the records where the pass uses them (kUsesRecords below), from the arrays where it does not.
template <class T, class = void>
struct uses_neighbour_velocity : std::false_type {};
template <class T>
struct uses_neighbour_velocity<T, std::void_t<decltype(T::kUsesNeighbourVelocity)>>
    : std::bool_constant<T::kUsesNeighbourVelocity> {};

// r_ij, 1 / |r_ij|^2, the (possibly corrected) kernel gradient grad_i W_ij and the plain one.
struct GradientPair {
  std::uint32_t i, j;
  double rx, ry, inv_r2, gx, gy;
  double wx, wy;  // uncorrected grad_i W_ij (antisymmetric in i, j)
  double w;       // W(r_ij) in a pass with a kUsesKernelValue term, 0 otherwise
  // What every gradient pass reads of j, from the packed records (neighbour_gather.hpp): u_j,
  // V_j and p_j / psi_j^2, the same values as P.vx[j], P.vy[j], P.volume[j], P.p_over_psi2[j].
  double uxj, uyj, vj, pj;
};

// A gradient term that declares `static constexpr bool kUsesKernelValue = true` reads
// GradientPair::w, which the pass then evaluates; other passes pay nothing for it.
template <class T, class = void>
struct uses_kernel_value : std::false_type {};
template <class T>
struct uses_kernel_value<T, std::void_t<decltype(T::kUsesKernelValue)>>
    : std::bool_constant<T::kUsesKernelValue> {};

// A gradient term whose pair() branches on the neighbour (a phase test with an early return)
// declares `static constexpr bool kBranchesPerPair = true`. A pass with such a term runs its term
// loop scalar, and then reads u_j, V_j and p_j / psi_j^2 straight from the particle arrays, as
// cheap there as anywhere; the other passes vectorise their term loops and gather these values
// from packed records first (neighbour_gather.hpp), which costs about 2 cycles per list entry and
// saves the vector loop's own gathers. Either way the pair holds the same values. (Measured on the
// delta_plus preset, whose renormalised density terms branch: with records in every pass a step
// took 1.09 times as long as before; reports/performance.md.)
template <class T, class = void>
struct branches_per_pair : std::false_type {};
template <class T>
struct branches_per_pair<T, std::void_t<decltype(T::kBranchesPerPair)>>
    : std::bool_constant<T::kBranchesPerPair> {};

// Which particles a pass visits.
enum class Visit { All, FluidOnly };

// Each particle's loop runs in two stages: first the geometry and kernel of all its list entries
// into small per-thread buffers, a loop without reductions that the compiler vectorises (the
// clamps and selects of the kernels become vector blends, not the mispredicted branches they
// are in scalar code); then the terms accumulate over the buffers.
struct PairBuffers {
  std::vector<double> rx, ry, r, w, inv_r3, inside, ux, uy, v, pq;
  void reserve(std::size_t m) {
    if (rx.size() < m) {
      const std::size_t n = 2 * m;
      v.resize(n);
      pq.resize(n);
      rx.resize(n);
      ry.resize(n);
      r.resize(n);
      w.resize(n);
      inv_r3.resize(n);
      inside.resize(n);
      ux.resize(n);
      uy.resize(n);
    }
  }
};

inline PairBuffers& pair_buffers() {
  thread_local PairBuffers buffers;
  return buffers;
}

template <class Kernel, class Params, class... Terms>
void kernel_sum_pass(const Kernel& kernel, const NeighbourList& list, Particles& P,
                     const Params& params) {
  const auto n = static_cast<std::int64_t>(P.size());
  const double w0 = kernel.W(0.0);
  constexpr bool kInvR3 = (uses_inv_r3<Terms>::value || ...);
  constexpr bool kU = (uses_neighbour_velocity<Terms>::value || ...);
  NeighbourRecords& records = neighbour_records();
  records.size_for(P, false);
  const MotionRecord* rec = records.motion.data();
#pragma omp parallel
  {
    records.fill(P, false);
#pragma omp for schedule(static)
    for (std::int64_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::uint32_t>(ii);
      const std::uint32_t* __restrict nb = list.begin(i);
      const auto m = static_cast<std::size_t>(list.end(i) - nb);
      PairBuffers& b = pair_buffers();
      b.reserve(m);
      double* __restrict brx = b.rx.data();
      double* __restrict bry = b.ry.data();
      double* __restrict br = b.r.data();
      double* __restrict bw = b.w.data();
      double* __restrict bi3 = b.inv_r3.data();
      double* __restrict bin = b.inside.data();
      double* __restrict bux = b.ux.data();
      double* __restrict buy = b.uy.data();
      const double xi = P.x[i], yi = P.y[i];
      const Kernel kernel_local = kernel;  // a local copy cannot alias the buffers
      // The gather (from packed records), then the arithmetic on contiguous buffers.
      gather_motion<kU>(rec, nb, m, xi, yi, brx, bry, bux, buy);
      for (std::size_t k = 0; k < m; ++k) {
        const double rx = brx[k], ry = bry[k];
        const double r = std::sqrt(rx * rx + ry * ry);
        br[k] = r;
        bw[k] = kernel_local.W(r);
      }
      if constexpr (kInvR3) {
        for (std::size_t k = 0; k < m; ++k) {
          const double r = br[k];
          const bool inside = r > 0.0 && bw[k] > 0.0;
          bi3[k] = inside ? 1.0 / (inside ? r * r * r : 1.0) : 0.0;
          bin[k] = inside ? 1.0 : 0.0;
        }
      }
      std::tuple<Terms...> terms{Terms(P, i, params)...};
      const KernelPair self{i, i, 0.0, 0.0, 0.0, w0, 0.0, 0.0, P.vx[i], P.vy[i]};
      std::apply([&](auto&... t) { (t.pair(P, self), ...); }, terms);
      for (std::size_t k = 0; k < m; ++k) {
        const KernelPair q{i, nb[k], brx[k], bry[k], br[k], bw[k], kInvR3 ? bi3[k] : 0.0,
                           kInvR3 ? bin[k] : 0.0, kU ? bux[k] : 0.0, kU ? buy[k] : 0.0};
        std::apply([&](auto&... t) { (t.pair(P, q), ...); }, terms);
      }
      std::apply([&](auto&... t) { (t.store(P, i), ...); }, terms);
    }
  }
}

// Gradient pass; with Corrected the gradient is L_i grad_i W_ij (3.37). FluidTerms run for fluid
// particles; WallTerms (a std::tuple of term types) for the others. With a CorrectionTerm (the
// term of (3.38)) each particle first sums its own L_i over the same buffers and stores it, then
// applies it: the rates need only L_i, never a neighbour's, so the correction and the rates share
// one gather and one kernel evaluation per pair (the sums are those of a separate plain pass, in
// the same order). Without one, L_i is read from the particles.
template <bool Corrected, class Kernel, class Params, class FluidTerms, class WallTerms,
          class CorrectionTerm = void>
struct GradientPass;

template <bool Corrected, class Kernel, class Params, class... FT, class... WT, class CorrectionTerm>
struct GradientPass<Corrected, Kernel, Params, std::tuple<FT...>, std::tuple<WT...>,
                    CorrectionTerm> {
  static constexpr bool kComputesL = Corrected && !std::is_void_v<CorrectionTerm>;
  static constexpr bool kVisitsWalls = sizeof...(WT) > 0 || kComputesL;
  // Whether the pass reads the packed records: where no term it runs branches per neighbour.
  static constexpr bool kUsesRecords =
      !(branches_per_pair<FT>::value || ... || branches_per_pair<CorrectionTerm>::value) &&
      !(kVisitsWalls && (branches_per_pair<WT>::value || ...));
  // What the pass's terms declare, and L_i wherever the gradient is corrected.
  static constexpr FieldSet kFields =
      fields_of<FT..., WT..., CorrectionTerm>() |
      (Corrected ? FieldSet{Field::GradientCorrection} : FieldSet{});

  // The terms of particle i over the neighbours nb[0..m) (its list, or a part of it). Ps is
  // const Particles where nothing is stored (no CorrectionTerm). `records` holds P's packed
  // records where kUsesRecords.
  template <class Ps, class... T>
  static inline void sum(const Kernel& kernel, const std::uint32_t* __restrict nb, std::size_t m,
                         Ps& P, std::uint32_t i, const Params& params, const NeighbourRecords& records,
                         std::tuple<T...>& terms) {
    PairBuffers& b = pair_buffers();
    b.reserve(m);
    double* __restrict brx = b.rx.data();
    double* __restrict bry = b.ry.data();
    double* __restrict bf = b.r.data();    // F(r_ij)
    double* __restrict binv = b.w.data();  // 1 / r_ij^2
    double* __restrict bw = b.inv_r3.data();  // W(r_ij), kUsesKernelValue terms only
    double* __restrict bux = b.ux.data();
    double* __restrict buy = b.uy.data();
    double* __restrict bv = b.v.data();
    double* __restrict bp = b.pq.data();
    constexpr bool kW = (uses_kernel_value<T>::value || ...);
    constexpr bool kR = kUsesRecords;
    (void)bw;
    const double xi = P.x[i], yi = P.y[i];
    const Kernel kernel_local = kernel;  // a local copy cannot alias the buffers
    if constexpr (kR) {
      gather_motion<true>(records.motion.data(), nb, m, xi, yi, brx, bry, bux, buy);
      gather_pressure(records.pressure.data(), nb, m, bv, bp);
    } else {
      for (std::size_t k = 0; k < m; ++k) {
        brx[k] = xi - P.x[nb[k]];
        bry[k] = yi - P.y[nb[k]];
      }
    }
    // u_j, V_j, p_j / psi_j^2 of list entry k: from the buffers, or from the arrays.
    auto neighbour = [&](std::size_t k) {
      if constexpr (kR) {
        return std::array<double, 4>{bux[k], buy[k], bv[k], bp[k]};
      } else {
        const std::uint32_t j = nb[k];
        return std::array<double, 4>{P.vx[j], P.vy[j], P.volume[j], P.p_over_psi2[j]};
      }
    };
    for (std::size_t k = 0; k < m; ++k) {
      const double rx = brx[k], ry = bry[k];
      const double r2 = rx * rx + ry * ry;
      // Coincident particles have no direction: their gradient and 1/r^2 are set to zero.
      const bool apart = r2 > 0.0;
      const double r = std::sqrt(r2), inv_r = 1.0 / (apart ? r : 1.0);
      bf[k] = apart ? kernel_local.F(r, inv_r) : 0.0;
      binv[k] = apart ? inv_r * inv_r : 0.0;
    }
    if constexpr (kW) {
      for (std::size_t k = 0; k < m; ++k)
        bw[k] = kernel_local.W(std::sqrt(brx[k] * brx[k] + bry[k] * bry[k]));
    }
    if constexpr (kComputesL) {
      CorrectionTerm c(P, i, params);
      for (std::size_t k = 0; k < m; ++k) {
        const double wx = bf[k] * brx[k], wy = bf[k] * bry[k];
        const auto u = neighbour(k);
        c.pair(P, GradientPair{i, nb[k], brx[k], bry[k], binv[k], wx, wy, wx, wy, 0.0, u[0], u[1],
                               u[2], u[3]});
      }
      c.store(P, i);
    }
    double l00 = 1.0, l01 = 0.0, l10 = 0.0, l11 = 1.0;
    if constexpr (Corrected) {
      l00 = P.L00[i];
      l01 = P.L01[i];
      l10 = P.L10[i];
      l11 = P.L11[i];
    }
    for (std::size_t k = 0; k < m; ++k) {
      const double rx = brx[k], ry = bry[k], f = bf[k];
      const double wx = f * rx, wy = f * ry;
      double gx = wx, gy = wy;
      if constexpr (Corrected) {
        gx = l00 * wx + l01 * wy;
        gy = l10 * wx + l11 * wy;
      }
      const auto u = neighbour(k);
      const GradientPair q{i, nb[k], rx, ry, binv[k], gx, gy, wx, wy, kW ? bw[k] : 0.0,
                           u[0], u[1], u[2], u[3]};
      std::apply([&](auto&... t) { (t.pair(P, q), ...); }, terms);
    }
  }

  static void run(const Kernel& kernel, const NeighbourList& list, Particles& P,
                  const Params& params) {
    NeighbourRecords& records = neighbour_records();
    if constexpr (kUsesRecords) records.size_for(P, true);
    const auto n = static_cast<std::int64_t>(P.size());
#pragma omp parallel
    {
      if constexpr (kUsesRecords) records.fill(P, true);
#pragma omp for schedule(static)
      for (std::int64_t ii = 0; ii < n; ++ii) {
        const auto i = static_cast<std::uint32_t>(ii);
        const std::uint32_t* nb = list.begin(i);
        const auto m = static_cast<std::size_t>(list.end(i) - nb);
        if (P.phase[i] == static_cast<std::uint8_t>(Phase::Fluid)) {
          std::tuple<FT...> terms{FT(P, i, params)...};
          sum(kernel, nb, m, P, i, params, records, terms);
          std::apply([&](auto&... t) { (t.store(P, i), ...); }, terms);
        } else if constexpr (kVisitsWalls) {
          // (A pass with nothing to compute for walls and the body does not visit them.)
          std::tuple<WT...> terms{WT(P, i, params)...};
          sum(kernel, nb, m, P, i, params, records, terms);
          std::apply([&](auto&... t) { (t.store(P, i), ...); }, terms);
        }
      }
    }
  }
};

}  // namespace slamsph
