// The kernel sums and the gradient passes other than the force pass (the correction alone, the
// renormalised density gradient, the delta+ shift): compiled here, apart from the Scheme's own
// arithmetic in scheme.cpp, because this file's sums may be reassociated (solver/CMakeLists.txt).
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

namespace slamsph::scheme_variants {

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

// The kernel sums of a configuration and the fields they declare (with the density filter, the
// fields of the filtering variant, a superset of the other).
template <class K, bool Average, bool Shift>
FieldSet sums_fields(const SchemeConfig& c) {
  return c.density_filter ? KernelSumTerms<true, Average, Shift>::fields
                          : KernelSumTerms<false, Average, Shift>::fields;
}

}  // namespace

KernelPassesChoice kernel_passes(const SchemeConfig& config) {
  KernelPassesChoice out;
  const bool average = config.free_surface || config.shifting;
  with_kernel(config.kernel, config.h, [&](auto kernel) {
    using K = decltype(kernel);
    if (config.shifting) {
      out.sums = &sums_variant<K, true, true>;
      out.fields = sums_fields<K, true, true>(config);
    } else if (average) {
      out.sums = &sums_variant<K, true, false>;
      out.fields = sums_fields<K, true, false>(config);
    } else {
      out.sums = &sums_variant<K, false, false>;
      out.fields = sums_fields<K, false, false>(config);
    }
    out.correction = &correction_variant<K>;
    if (config.gradient_correction) out.fields |= CorrectionPass<K>::kFields;
    if (config.renormalised_diffusion && config.params.density_diffusion > 0.0) {
      out.density_gradient = &density_gradient_variant<K>;
      out.fields |= DensityGradientPass<K>::kFields;
    }
    if (config.delta_plus_shifting) {
      out.shift = &shift_variant<K>;
      out.fields |= DeltaPlusShiftPass<K>::kFields;
    }
    return 0;
  });
  return out;
}

}  // namespace slamsph::scheme_variants
