#include "solver/scheme.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <type_traits>
#include <utility>

#include "solver/pair_loops.hpp"
#include "solver/scheme_variants.hpp"
#include "solver/terms/delta_plus_shifting.hpp"
#include "solver/terms/density_filter.hpp"
#include "solver/terms/free_surface.hpp"
#include "solver/terms/gradient_correction.hpp"
#include "solver/terms/number_density.hpp"
#include "solver/terms/particle_shifting.hpp"
#include "solver/terms/renormalised_density_gradient.hpp"
#include "solver/terms/viscous_penalty.hpp"

namespace slamsph {

namespace {

// A kernel-sum pass of a term list: its loop, and the fields its terms declare.
template <class List>
struct SumPass;
template <class... Terms>
struct SumPass<std::tuple<Terms...>> {
  static constexpr FieldSet fields = fields_of<Terms...>();
  template <class K>
  static void run(const K& kernel, const NeighbourList& list, Particles& P, const SchemeParams& s) {
    kernel_sum_pass<K, SchemeParams, Terms...>(kernel, list, P, s);
  }
};

// A term when `On`, nothing otherwise.
template <bool On, class Term>
using optional_term = std::conditional_t<On, std::tuple<Term>, std::tuple<>>;

// The kernel sums with the optional terms dropped at compile time.
template <bool Filter, bool Average, bool Shift>
using KernelSumTerms = SumPass<decltype(std::tuple_cat(
    std::declval<std::tuple<NumberDensity>>(), std::declval<optional_term<Filter, DensityFilter>>(),
    std::declval<optional_term<Average, VelocityAverage>>(),
    std::declval<optional_term<Shift, ParticleShifting>>()))>;

template <class K, bool Average, bool Shift>
void sums_variant(const Scheme& scheme, Particles& P, const NeighbourList& list, bool filter_now) {
  static_assert(Average || !Shift, "shifting reads delta u");
  const K kernel(scheme.config().h);
  if (filter_now)
    KernelSumTerms<true, Average, Shift>::run(kernel, list, P, scheme.config().params);
  else
    KernelSumTerms<false, Average, Shift>::run(kernel, list, P, scheme.config().params);
}

template <class K>
using CorrectionPass = GradientPass<false, K, SchemeParams, std::tuple<GradientCorrection>,
                                    std::tuple<GradientCorrection>>;

template <class K>
void correction_variant(const Scheme& scheme, Particles& P, const NeighbourList& list) {
  CorrectionPass<K>::run(K(scheme.config().h), list, P, scheme.config().params);
}

// <grad rho>^L before the force pass (fluid particles; walls and body are not read).
template <class K>
using DensityGradientPass = GradientPass<false, K, SchemeParams, std::tuple<RenormalisedDensityGradient>,
                                         std::tuple<>>;
template <class K>
void density_gradient_variant(const Scheme& scheme, Particles& P, const NeighbourList& list) {
  DensityGradientPass<K>::run(K(scheme.config().h), list, P, scheme.config().params);
}

// The delta+ shift after the force pass; wall and body particles store zero.
template <class K>
using DeltaPlusShiftPass =
    GradientPass<false, K, SchemeParams, std::tuple<DeltaPlusShifting>, std::tuple<DeltaPlusShifting>>;
template <class K>
void shift_variant(const Scheme& scheme, Particles& P, const NeighbourList& list) {
  DeltaPlusShiftPass<K>::run(K(scheme.config().h), list, P, scheme.config().params);
}

// The force pass of the configuration's formulation.
scheme_variants::ForcesChoice pick_forces(const SchemeConfig& c) {
  switch (c.formulation) {
    case Formulation::Riemann: return scheme_variants::riemann_forces(c);
    case Formulation::DeltaSph: return scheme_variants::delta_sph_forces(c);
    case Formulation::Thesis: break;
  }
  return scheme_variants::thesis_forces(c);
}

// The kernel sums of a configuration and the fields they declare (with the density filter, the
// fields of the filtering variant, a superset of the other).
template <class K, bool Average, bool Shift>
FieldSet sums_fields(const SchemeConfig& c) {
  return c.density_filter ? KernelSumTerms<true, Average, Shift>::fields
                          : KernelSumTerms<false, Average, Shift>::fields;
}

}  // namespace

Scheme::Scheme(const SchemeConfig& config, const TaitEquationOfState& eos)
    : config_(config), eos_(eos), support_(support_factor(config.kernel) * config.h) {
  const bool average = config.free_surface || config.shifting;
  with_kernel(config.kernel, config.h, [&](auto kernel) {
    using K = decltype(kernel);
    if (config.shifting) {
      sums_ = &sums_variant<K, true, true>;
      fields_ = sums_fields<K, true, true>(config);
    } else if (average) {
      sums_ = &sums_variant<K, true, false>;
      fields_ = sums_fields<K, true, false>(config);
    } else {
      sums_ = &sums_variant<K, false, false>;
      fields_ = sums_fields<K, false, false>(config);
    }
    correction_ = &correction_variant<K>;
    if (config.gradient_correction) fields_ |= CorrectionPass<K>::kFields;
    if (config.renormalised_diffusion && config.params.density_diffusion > 0.0) {
      density_gradient_ = &density_gradient_variant<K>;
      fields_ |= DensityGradientPass<K>::kFields;
    }
    if (config.delta_plus_shifting) {
      shift_ = &shift_variant<K>;
      fields_ |= DeltaPlusShiftPass<K>::kFields;
    }
    return 0;
  });
  const scheme_variants::ForcesChoice forces = pick_forces(config);
  forces_ = forces.run;
  load_ = forces.load;
  fields_ |= forces.fields;
  if (config.free_surface) fields_ |= kFreeSurfaceDetectionFields;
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

void Scheme::forces(Particles& P, const NeighbourList& list, bool with_delta_plus_shift) const {
  density_gradient(P, list);
  forces_(*this, P, list);
  if (with_delta_plus_shift) delta_plus_shift(P, list);
}

void Scheme::density_gradient(Particles& P, const NeighbourList& list) const {
  if (density_gradient_) density_gradient_(*this, P, list);
}

void Scheme::delta_plus_shift(Particles& P, const NeighbourList& list) const {
  if (shift_) shift_(*this, P, list);
}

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
                                   double body_ax, double body_ay, bool corrector_reads) const {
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
  // With the gradient correction (3.38) in the force pass, and the delta+ shift only where the
  // corrector will apply it (nothing else reads it; the next evaluation overwrites it).
  forces(P, list, corrector_reads);
  return summary;
}

BodyLoad Scheme::body_load(const Particles& P, const NeighbourList& list, double ref_x,
                           double ref_y) const {
  return load_(*this, P, list, ref_x, ref_y);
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
