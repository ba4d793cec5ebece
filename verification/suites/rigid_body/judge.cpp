#include "verification/suites/rigid_body/judge.hpp"

#include <cmath>

namespace slamsph::verification::rigid_body {

namespace {

// Samples with t in [a, b]: their mean, and their rms about `centre` (about the mean when centre
// is NaN).
struct Window {
  double mean, rms;
};
Window window(const FloatingMeasure& m, double a, double b, double centre) {
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < m.t.size(); ++k)
    if (m.t[k] >= a && m.t[k] <= b) sum += m.depth[k], ++n;
  const double mean = n > 0 ? sum / n : std::nan("");
  const double c = std::isnan(centre) ? mean : centre;
  for (std::size_t k = 0; k < m.t.size(); ++k)
    if (m.t[k] >= a && m.t[k] <= b) sum2 += (m.depth[k] - c) * (m.depth[k] - c);
  return {mean, n > 0 ? std::sqrt(sum2 / n) : std::nan("")};
}

}  // namespace

FloatingValues floating_values(const FloatingMeasure& m) {
  const double T = m.end_time;
  return {window(m, T - 1.5, T, std::nan("")).mean, window(m, 0.0, 1.0, m.settled).rms,
          window(m, T - 1.0, T, m.settled).rms};
}

void judge_free_fall(suites::MetricBook& book, const FreeFallMeasure& m) {
  book.record("free fall, empty tank", "free_fall_position_error", m.worst_position_error_dx);
  book.record("free fall, empty tank", "free_fall_velocity_error", m.velocity_error);
}

void judge_spin(suites::MetricBook& book, const SpinMeasure& m) {
  book.record("spinning body", "rotation_distance_error", m.distance_error_dx);
  book.record("spinning body", "rotation_angle_error", m.angle_error);
}

void judge_force_balance(suites::MetricBook& book, const ForceBalanceMeasure& m) {
  book.record("fluid-body force balance", "momentum_exchange_imbalance", m.imbalance);
  // The test is not vacuous: the body does feel a force comparable with the fluid's forces.
  book.record("fluid-body force balance", "momentum_exchange_body_share", m.body_share);
}

void judge_floating(suites::MetricBook& book, const FloatingMeasure& m, const FloatingValues& v) {
  book.record("floating wedge", "archimedes_draft_error_dx", std::abs(v.mean_depth - m.settled) / m.dx);
  book.record("floating wedge", "archimedes_heave_decay", v.last_rms / v.first_rms);
}

}  // namespace slamsph::verification::rigid_body
