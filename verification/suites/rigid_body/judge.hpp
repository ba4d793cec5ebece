#pragma once
// The rigid-body checks' numbers against verification/cases/rigid_body/metrics.toml.
#include "verification/suites/common/suite_support.hpp"
#include "verification/suites/rigid_body/measure.hpp"

namespace slamsph::verification::rigid_body {

// The floating wedge's judged numbers: the mean depth over the last 1.5 s (one and a half heave
// periods), and the heave's rms about the Archimedes depth over the first and the last second.
struct FloatingValues {
  double mean_depth, first_rms, last_rms;
};
FloatingValues floating_values(const FloatingMeasure& m);

void judge_free_fall(suites::MetricBook& book, const FreeFallMeasure& m);
void judge_spin(suites::MetricBook& book, const SpinMeasure& m);
void judge_force_balance(suites::MetricBook& book, const ForceBalanceMeasure& m);
void judge_floating(suites::MetricBook& book, const FloatingMeasure& m, const FloatingValues& v);

}  // namespace slamsph::verification::rigid_body
