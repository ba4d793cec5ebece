#pragma once
// The compiled force passes of the scheme, shared by the files that pick them (scheme_forces.cpp
// for the thesis formulation, scheme_forces_presets.cpp for the others): a force pass is a list of
// rate terms (continuity, optional density diffusion, momentum) over plain or corrected gradients,
// and the body load is summed by the same momentum term over the same gradients.
#include <tuple>
#include <type_traits>

#include "solver/pair_loops.hpp"
#include "solver/scheme.hpp"
#include "solver/terms/body_load.hpp"
#include "solver/terms/continuity.hpp"
#include "solver/terms/gradient_correction.hpp"

namespace slamsph::scheme_variants {

// A compiled force pass, the body load that goes with it, and the fields its terms declare.
struct ForcesChoice {
  Scheme::PassFn run;
  Scheme::LoadFn load;
  FieldSet fields;
};

// Walls are fixed: only their density evolves (3.34); their velocity stays zero (no slip). With
// the correction on, the pass computes L_i (3.38) itself (GradientPass).
template <class K, bool Corrected, class... Rates>
using ForcesPass = GradientPass<Corrected, K, SchemeParams, std::tuple<Rates...>, std::tuple<Continuity>,
                                std::conditional_t<Corrected, GradientCorrection, void>>;

template <class K, bool Corrected, class... Rates>
void forces_variant(const Scheme& scheme, Particles& P, const NeighbourList& list) {
  ForcesPass<K, Corrected, Rates...>::run(K(scheme.config().h), list, P, scheme.config().params);
}

// The body's load by the force pass's own momentum term and gradients (continuity and density
// diffusion play no part in it).
template <class K, bool Corrected, class Momentum>
BodyLoad load_variant(const Scheme& scheme, const Particles& P, const NeighbourList& list,
                      double ref_x, double ref_y) {
  using Pass = GradientPass<Corrected, K, SchemeParams, std::tuple<>, std::tuple<>>;
  return body_load_pass<Pass, Momentum>(K(scheme.config().h), list, P, scheme.config().params,
                                        ref_x, ref_y);
}

// The pass of continuity, an optional diffusion (void: none) and momentum, in that order.
template <class K, bool Corrected, class ContinuityTerm, class Diffusion, class Momentum>
ForcesChoice forces_choice() {
  if constexpr (std::is_void_v<Diffusion>) {
    return {&forces_variant<K, Corrected, ContinuityTerm, Momentum>,
            &load_variant<K, Corrected, Momentum>,
            ForcesPass<K, Corrected, ContinuityTerm, Momentum>::kFields};
  } else {
    return {&forces_variant<K, Corrected, ContinuityTerm, Diffusion, Momentum>,
            &load_variant<K, Corrected, Momentum>,
            ForcesPass<K, Corrected, ContinuityTerm, Diffusion, Momentum>::kFields};
  }
}

// The kernel sums and the other gradient passes of a configuration, and the fields they declare
// (scheme_passes.cpp).
struct KernelPassesChoice {
  Scheme::SumFn sums = nullptr;
  Scheme::PassFn correction = nullptr, density_gradient = nullptr, shift = nullptr;
  FieldSet fields;
};
KernelPassesChoice kernel_passes(const SchemeConfig& c);

// The force passes of each formulation (scheme_forces*.cpp).
ForcesChoice thesis_forces(const SchemeConfig& c);
ForcesChoice riemann_forces(const SchemeConfig& c);
ForcesChoice delta_sph_forces(const SchemeConfig& c);

}  // namespace slamsph::scheme_variants
