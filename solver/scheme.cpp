#include "solver/scheme.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <type_traits>
#include <utility>

#include "solver/pair_loops.hpp"
#include "solver/scheme_variants.hpp"
#include "solver/terms/free_surface.hpp"
#include "solver/terms/viscous_penalty.hpp"

namespace slamsph {

namespace {

// The force pass of the configuration's formulation.
scheme_variants::ForcesChoice pick_forces(const SchemeConfig& c) {
  switch (c.formulation) {
    case Formulation::Riemann: return scheme_variants::riemann_forces(c);
    case Formulation::DeltaSph: return scheme_variants::delta_sph_forces(c);
    case Formulation::Thesis: break;
  }
  return scheme_variants::thesis_forces(c);
}

}  // namespace

Scheme::Scheme(const SchemeConfig& config, const TaitEquationOfState& eos)
    : config_(config), eos_(eos), support_(support_factor(config.kernel) * config.h) {
  const scheme_variants::KernelPassesChoice passes = scheme_variants::kernel_passes(config);
  sums_ = passes.sums;
  correction_ = passes.correction;
  density_gradient_ = passes.density_gradient;
  shift_ = passes.shift;
  fields_ = passes.fields;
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
