#pragma once
// The free-fall runs against momentum theory: the speed each body lost to the water in the first
// 20 ms, where it lies between von Kármán's and Wagner's, and the mass effect; the verdicts.
#include <vector>

#include "solver/scene.hpp"
#include "verification/suites/common/suite_support.hpp"
#include "verification/suites/free_fall/measure.hpp"
#include "verification/theory/momentum_theory.hpp"

namespace slamsph::verification::free_fall {

inline constexpr double kWindow = 0.02;  // the first 20 ms after contact

// One body with kinematics, beside momentum theory for its mass.
struct TheoryComparison {
  const FallRun* run = nullptr;
  std::vector<FreeFallState> wagner, von_karman;
  double v0 = 0.0;         // the run's first downward speed
  double loss_sph = 0.0, loss_wagner = 0.0, loss_von_karman = 0.0;  // V0 + g t - V at 20 ms
  double band = 0.0;       // where loss_sph lies: 0 von Kármán .. 1 Wagner
};

// The fluid's share of the speed change: V0 + g t - V(t) (gravity's part removed).
inline double fluid_speed_loss(double v0, double g, double t, double v) { return v0 + g * t - v; }

// The comparison for every body with kinematics, in the order of `runs`.
std::vector<TheoryComparison> compare_with_momentum_theory(const Scene& base,
                                                           const std::vector<FallRun>& runs);

// The speed-loss ratio of the water-density body over the true-mass body, SPH and theory (NaN
// unless both bodies have kinematics).
struct MassEffect {
  double sph, theory;
};
MassEffect mass_effect(const std::vector<TheoryComparison>& compared);

// decay_within_momentum_bounds per body (when judge_decay; NaN for a body without kinematics),
// then mass_effect_ratio_error.
void judge(suites::MetricBook& book, const FreeFallOptions& o, const std::vector<FallRun>& runs,
           const std::vector<TheoryComparison>& compared);

}  // namespace slamsph::verification::free_fall
