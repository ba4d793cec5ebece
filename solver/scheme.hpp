#pragma once
// The thesis scheme as a set of passes over the particles, with the runtime options mapped once,
// at construction, onto one compiled variant: the pair loops of a run hold only its active terms.
#include <cstddef>

#include "solver/neighbour_list.hpp"
#include "solver/equation_of_state.hpp"
#include "solver/kernel.hpp"
#include "solver/particles.hpp"
#include "solver/scene.hpp"
#include "solver/terms/body_load.hpp"
#include "solver/terms/scheme_params.hpp"
#include "solver/terms/wall_pressure.hpp"

namespace slamsph {

struct SchemeConfig {
  KernelType kernel = KernelType::Quintic;
  double h = 0.0266;
  bool gradient_correction = true;
  bool correct_pressure_gradient = true;  // (3.37) in the pressure term of (3.35) too
  bool density_filter = true;  // whether the filter ever runs (its interval is the caller's)
  bool filter_free_surface = false;  // apply (3.39) to free-surface particles too
  bool free_surface = true;    // detection + (3.40)
  double free_surface_threshold = 0.65;
  bool shifting = true;
  bool viscosity = true;
  // Viscous penalty (4.1-4.3): per-particle viscosity from the solid colour (implies viscosity).
  bool viscous_penalty = false;
  double fluid_viscosity = 0.0, solid_viscosity = 0.0;  // nu_f, nu_s [m^2/s]
  bool extrapolated_wall_pressure = true;  // walls and body: Adami (2012); else (3.34) as the fluid
  // The pair formulation of continuity and momentum (docs/presets.md).
  Formulation formulation = Formulation::Thesis;
  // Density diffusion (params.density_diffusion > 0) with the renormalised gradients of Antuono
  // et al. (2010) in place of the Molteni-Colagrossi term; it adds a density-gradient pass.
  bool renormalised_diffusion = false;
  // The delta+ shifting (Sun et al. 2017), a pass after the forces; `shifting` is the thesis's.
  bool delta_plus_shifting = false;
  SchemeParams params;
};

// What one evaluation found, for the time step and the diagnostics.
struct EvaluationSummary {
  std::size_t free_surface_particles = 0;
};

class Scheme {
 public:
  Scheme(const SchemeConfig& config, const TaitEquationOfState& eos);
  const SchemeConfig& config() const { return config_; }
  const TaitEquationOfState& eos() const { return eos_; }
  double support() const { return support_; }
  // Neighbour lists reach a skin of 0.1 h beyond the support, so that one list serves both
  // evaluations of a step (the step rebuilds them at its half step if a particle outran the skin).
  static constexpr double kSkinOverH = 0.1;
  double list_radius() const { return support_ + kSkinOverH * config_.h; }
  // The fields the particles must carry for this scheme: those its active terms declare.
  FieldSet fields() const { return fields_; }

  // One evaluation of the right-hand side at the particles' current state: number density and
  // kernel sums, the density filter (when `filter_now`, replacing rho in place), free-surface
  // detection, pressure (3.33), then gradient correction, continuity and momentum rates in one
  // pass (forces()).
  // `boundary` is what the wall pressure extrapolation needs (gravity is the scheme's own).
  // `corrector_reads`: these rates feed a corrector (the half-step evaluation of a step). Only
  // then is the delta+ shift computed: the corrector alone applies it (Sun et al. 2017), so the
  // evaluations at a step's start leave the last one in place, unread, and save its pass.
  EvaluationSummary evaluate(Particles& P, const NeighbourList& list, bool filter_now,
                             double body_ax = 0.0, double body_ay = 0.0,
                             bool corrector_reads = true) const;

  // The variant's parts, also callable alone (tests, benchmarks).
  void kernel_sums(Particles& P, const NeighbourList& list, bool filter_now) const;
  void pressure(Particles& P) const;  // p and p / psi^2 from rho and psi
  // Wall and body pressure from the fluid (when configured), after pressure().
  void wall_pressure(Particles& P, const NeighbourList& list, double body_ax, double body_ay) const;
  // L_i of (3.38) alone: the same matrices that forces() computes and stores on its way.
  void gradient_correction(Particles& P, const NeighbourList& list) const;
  // (3.34) and (3.35), with L_i (3.38) computed and stored in the same pass when the correction is
  // on (or the formulation's continuity and momentum). With the renormalised density diffusion, the
  // density-gradient pass runs first; with the delta+ shifting, its pass after (left out where
  // `with_delta_plus_shift` is false: evaluate()'s step-start rates, which nothing shifts with).
  void forces(Particles& P, const NeighbourList& list, bool with_delta_plus_shift = true) const;
  // <grad rho>^L of delta-SPH alone (solver/terms/renormalised_density_gradient.hpp).
  void density_gradient(Particles& P, const NeighbourList& list) const;
  // The delta+ shift rates alone (solver/terms/delta_plus_shifting.hpp).
  void delta_plus_shift(Particles& P, const NeighbourList& list) const;
  // The fluid's load per unit depth on the solid particles and its moment about (ref_x, ref_y),
  // after forces(): minus the sum over fluid particles i of m_i a_i^s, a_i^s the part of i's
  // momentum rate (3.35) from its solid neighbours, summed by the same Momentum term as forces()
  // (solver/terms/body_load.hpp), m_i = rho_i / psi_i; equal and opposite to what the fluid feels.
  BodyLoad body_load(const Particles& P, const NeighbourList& list, double ref_x = 0.0,
                     double ref_y = 0.0) const;

 public:
  using SumFn = void (*)(const Scheme&, Particles&, const NeighbourList&, bool);
  using PassFn = void (*)(const Scheme&, Particles&, const NeighbourList&);
  using LoadFn = BodyLoad (*)(const Scheme&, const Particles&, const NeighbourList&, double, double);

 private:
  SchemeConfig config_;
  TaitEquationOfState eos_;
  double support_;
  SumFn sums_ = nullptr;
  PassFn correction_ = nullptr, forces_ = nullptr, density_gradient_ = nullptr, shift_ = nullptr;
  LoadFn load_ = nullptr;
  FieldSet fields_;
};

}  // namespace slamsph
