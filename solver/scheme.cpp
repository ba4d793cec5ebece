#include "solver/scheme.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <type_traits>

#include "solver/pair_loops.hpp"
#include "solver/terms/continuity.hpp"
#include "solver/terms/density_diffusion.hpp"
#include "solver/terms/density_filter.hpp"
#include "solver/terms/free_surface.hpp"
#include "solver/terms/gradient_correction.hpp"
#include "solver/terms/momentum.hpp"
#include "solver/terms/number_density.hpp"
#include "solver/terms/particle_shifting.hpp"
#include "solver/terms/viscous_penalty.hpp"

namespace slamsph {

namespace {

// A term list with the optional terms dropped at compile time.
template <bool Filter, bool Average, bool Shift>
struct KernelSumTerms {
  template <class K>
  static void run(const K& kernel, const NeighbourList& list, Particles& P, const SchemeParams& s) {
    if constexpr (Shift) {
      static_assert(Average, "shifting reads delta u");
      if constexpr (Filter)
        kernel_sum_pass<K, SchemeParams, NumberDensity, DensityFilter, VelocityAverage,
                        ParticleShifting>(kernel, list, P, s);
      else
        kernel_sum_pass<K, SchemeParams, NumberDensity, VelocityAverage, ParticleShifting>(
            kernel, list, P, s);
    } else if constexpr (Average) {
      if constexpr (Filter)
        kernel_sum_pass<K, SchemeParams, NumberDensity, DensityFilter, VelocityAverage>(kernel, list,
                                                                                        P, s);
      else
        kernel_sum_pass<K, SchemeParams, NumberDensity, VelocityAverage>(kernel, list, P, s);
    } else {
      if constexpr (Filter)
        kernel_sum_pass<K, SchemeParams, NumberDensity, DensityFilter>(kernel, list, P, s);
      else
        kernel_sum_pass<K, SchemeParams, NumberDensity>(kernel, list, P, s);
    }
  }
};

template <class K, bool Average, bool Shift>
void sums_variant(const Scheme& scheme, Particles& P, const NeighbourList& list, bool filter_now) {
  const K kernel(scheme.config().h);
  if (filter_now)
    KernelSumTerms<true, Average, Shift>::run(kernel, list, P, scheme.config().params);
  else
    KernelSumTerms<false, Average, Shift>::run(kernel, list, P, scheme.config().params);
}

template <class K>
void correction_variant(const Scheme& scheme, Particles& P, const NeighbourList& list) {
  GradientPass<false, K, SchemeParams, std::tuple<GradientCorrection>,
               std::tuple<GradientCorrection>>::run(K(scheme.config().h), list, P,
                                                    scheme.config().params);
}

template <class K, bool Corrected, bool Viscous, bool CorrectedPressure, bool Penalty,
          bool Diffusion>
void forces_variant(const Scheme& scheme, Particles& P, const NeighbourList& list) {
  // Walls are fixed: only their density evolves (3.34); their velocity stays zero (no slip).
  // With the correction on, the pass computes L_i (3.38) itself (GradientPass).
  using CorrectionTerm = std::conditional_t<Corrected, GradientCorrection, void>;
  using MomentumTerm = Momentum<Viscous, CorrectedPressure, Penalty>;
  using FluidTerms = std::conditional_t<Diffusion,
                                        std::tuple<Continuity, DensityDiffusion, MomentumTerm>,
                                        std::tuple<Continuity, MomentumTerm>>;
  GradientPass<Corrected, K, SchemeParams, FluidTerms, std::tuple<Continuity>,
               CorrectionTerm>::run(K(scheme.config().h), list, P, scheme.config().params);
}

// The compiled force variants of one kernel: correction (none, continuity only, continuity and
// pressure) x density diffusion (off, on) x viscosity (none, uniform, viscous penalty).
template <class K, bool Corrected, bool CorrectedPressure, bool Diffusion>
Scheme::PassFn pick_viscosity(const SchemeConfig& c) {
  if (c.viscous_penalty)
    return &forces_variant<K, Corrected, true, CorrectedPressure, true, Diffusion>;
  if (c.viscosity) return &forces_variant<K, Corrected, true, CorrectedPressure, false, Diffusion>;
  return &forces_variant<K, Corrected, false, CorrectedPressure, false, Diffusion>;
}

template <class K, bool Corrected, bool CorrectedPressure>
Scheme::PassFn pick_diffusion(const SchemeConfig& c) {
  if (c.params.density_diffusion > 0.0)
    return pick_viscosity<K, Corrected, CorrectedPressure, true>(c);
  return pick_viscosity<K, Corrected, CorrectedPressure, false>(c);
}

template <class K>
Scheme::PassFn pick_forces(const SchemeConfig& c) {
  if (!c.gradient_correction) return pick_diffusion<K, false, false>(c);
  if (c.correct_pressure_gradient) return pick_diffusion<K, true, true>(c);
  return pick_diffusion<K, true, false>(c);
}

}  // namespace

Scheme::Scheme(const SchemeConfig& config, const TaitEquationOfState& eos)
    : config_(config), eos_(eos), support_(support_factor(config.kernel) * config.h) {
  const bool average = config.free_surface || config.shifting;
  with_kernel(config.kernel, config.h, [&](auto kernel) {
    using K = decltype(kernel);
    if (config.shifting)
      sums_ = &sums_variant<K, true, true>;
    else if (average)
      sums_ = &sums_variant<K, true, false>;
    else
      sums_ = &sums_variant<K, false, false>;
    correction_ = &correction_variant<K>;
    forces_ = pick_forces<K>(config);
    return 0;
  });
}

FieldSet Scheme::fields() const {
  FieldSet f;
  f.gradient_correction = config_.gradient_correction;
  f.density_filter = config_.density_filter;
  f.free_surface = config_.free_surface;
  f.shifting = config_.shifting;
  f.viscous_penalty = config_.viscous_penalty;
  return f;
}

std::uint16_t largest_neighbour_count(const Particles& P) {
  std::uint16_t max_count = 0;
  for (std::uint16_t c : P.neighbours) max_count = std::max(max_count, c);
  return max_count;
}

void Scheme::kernel_sums(Particles& P, const NeighbourList& list, bool filter_now) const {
  sums_(*this, P, list, filter_now && config_.density_filter);
  if (!(filter_now && config_.density_filter)) return;
  if (!config_.filter_free_surface) {
    // Near the free surface the Shepard average (3.39) sees only the denser water below, so it
    // raises the density of the surface particles every time it runs: they repel each other,
    // the surface layers drift apart and the water inflates (a still 1.0 m x 0.5 m tank gained
    // 10 % in sum rho V over 2 s). Particles with an incomplete support keep their density.
    const double limit = config_.free_surface_threshold * largest_neighbour_count(P);
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.neighbours[i] < limit) P.rho_filtered[i] = P.rho[i];
  }
  P.rho.swap(P.rho_filtered);
}

void Scheme::pressure(Particles& P) const {
  const auto n = static_cast<std::int64_t>(P.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const double p = eos_.pressure(P.rho[i]);
    P.p[i] = p;
    P.p_over_psi2[i] = p / (P.psi[i] * P.psi[i]);
  }
}

void Scheme::gradient_correction(Particles& P, const NeighbourList& list) const {
  if (config_.gradient_correction) correction_(*this, P, list);
}

void Scheme::forces(Particles& P, const NeighbourList& list) const { forces_(*this, P, list); }

void Scheme::wall_pressure(Particles& P, const NeighbourList& list, double body_ax,
                           double body_ay) const {
  if (!config_.extrapolated_wall_pressure) return;
  const BoundaryAcceleration a{0.0, config_.params.gravity, body_ax, body_ay};
  with_kernel(config_.kernel, config_.h, [&](auto kernel) {
    extrapolate_wall_pressure(kernel, list, P, eos_, a);
    return 0;
  });
}

EvaluationSummary Scheme::evaluate(Particles& P, const NeighbourList& list, bool filter_now,
                                   double body_ax, double body_ay) const {
  EvaluationSummary summary;
  kernel_sums(P, list, filter_now);
  if (config_.free_surface)
    summary.free_surface_particles = detect_free_surface(P, config_.free_surface_threshold);
  pressure(P);
  wall_pressure(P, list, body_ax, body_ay);
  if (config_.viscous_penalty)
    with_kernel(config_.kernel, config_.h, [&](auto kernel) {
      viscous_penalty_viscosity(kernel, list, P, config_.fluid_viscosity, config_.solid_viscosity);
      return 0;
    });
  forces(P, list);  // with the gradient correction (3.38) in the same pass
  return summary;
}

Scheme::SolidLoad Scheme::solid_force(const Particles& P, const NeighbourList& list, double ref_x,
                                      double ref_y) const {
  constexpr auto fluid = static_cast<std::uint8_t>(Phase::Fluid);
  constexpr auto solid = static_cast<std::uint8_t>(Phase::Solid);
  const bool corrected = config_.gradient_correction;
  const bool viscous = config_.viscosity || config_.viscous_penalty;
  const bool penalty = config_.viscous_penalty;
  const bool corrected_pressure = corrected && config_.correct_pressure_gradient;
  const double kv = config_.params.viscous_factor;
  double sx = 0.0, sy = 0.0, tz = 0.0;
  with_kernel(config_.kernel, config_.h, [&](auto kernel) {
    const auto n = static_cast<std::int64_t>(P.size());
#pragma omp parallel for reduction(+ : sx, sy, tz) schedule(static)
    for (std::int64_t jj = 0; jj < n; ++jj) {
      const auto j = static_cast<std::uint32_t>(jj);
      if (P.phase[j] != solid) continue;
      for (const std::uint32_t* it = list.begin(j); it != list.end(j); ++it) {
        const std::uint32_t i = *it;
        if (P.phase[i] != fluid) continue;
        const double rx = P.x[i] - P.x[j], ry = P.y[i] - P.y[j];
        const double r2 = rx * rx + ry * ry;
        if (r2 == 0.0) continue;
        const double r = std::sqrt(r2), f = kernel.F(r, 1.0 / r);
        const double wx = f * rx, wy = f * ry;  // grad_i W_ij
        double gx = wx, gy = wy;
        if (corrected) {
          gx = P.L00[i] * wx + P.L01[i] * wy;
          gy = P.L10[i] * wx + P.L11[i] * wy;
        }
        // The same gradients as Momentum: corrected unless the pressure term is left plain.
        const double pgx = corrected_pressure ? gx : wx, pgy = corrected_pressure ? gy : wy;
        const double pij = P.p_over_psi2[i] + P.p_over_psi2[j];
        double ax = -pij * pgx, ay = -pij * pgy;  // m_i times the pressure acceleration
        if (viscous) {
          const double Pi = ((P.vx[i] - P.vx[j]) * rx + (P.vy[i] - P.vy[j]) * ry) / r2 *
                            P.volume[j] * (penalty ? kViscousK * P.nu[i] : kv) * P.rho[i] / P.psi[i];
          ax += Pi * gx;
          ay += Pi * gy;
        }
        // The body particle j takes -ax, -ay; its moment arm is r_j - c.
        sx -= ax;
        sy -= ay;
        tz -= (P.x[j] - ref_x) * ay - (P.y[j] - ref_y) * ax;
      }
    }
    return 0;
  });
  return SolidLoad{sx, sy, tz};
}

std::size_t detect_free_surface(Particles& P, double threshold) {
  const double limit = threshold * largest_neighbour_count(P);
  std::size_t n_surface = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const bool surface =
        P.phase[i] == static_cast<std::uint8_t>(Phase::Fluid) && P.neighbours[i] < limit;
    P.free_surface[i] = surface ? 1 : 0;
    n_surface += surface;
  }
  return n_surface;
}

}  // namespace slamsph
