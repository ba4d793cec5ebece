#pragma once
// From the samples of the runs to the values the metrics file judges, and the verdicts.
#include <string>
#include <vector>

#include "solver/scene.hpp"
#include "verification/suites/common/suite_support.hpp"
#include "verification/suites/hydrostatic/measure.hpp"

namespace slamsph::verification::hydrostatic {

// The values of one resolution over the averaging window [t_s, T] (NaN for a run that stopped).
struct RunMetrics {
  std::vector<double> pressure_error;         // |time-mean error| per probe
  std::vector<double> pressure_error_signed;  // the time-mean error per probe
  double pressure_peak = kNaN, ke_per_mass = kNaN, ke_growth = kNaN, ke_trend = kNaN;
  double particle_drift = kNaN, surface_drift = kNaN, surface_end = kNaN;
  // rms oscillation of the pressure error at the mid-depth probe over the third and the last
  // quarter of the run (the acoustic field: steady, decaying or growing).
  double ringing_q3 = kNaN, ringing_q4 = kNaN;
};

RunMetrics metrics_of(const ResolutionRun& r, const HydrostaticPlan& plan);

// The observed order of the time-mean pressure error at one probe over the resolutions.
struct ProbeOrder {
  std::string probe;
  double depth = 0.0;           // d = H - y [m]
  std::vector<double> errors;   // per resolution, coarsest first
  double order = kNaN, order_stderr = kNaN, r_squared = kNaN;  // NaN unless the fit succeeds
  std::string why_not_fitted;   // empty when it did
};

std::vector<ProbeOrder> pressure_orders(const std::vector<ResolutionRun>& runs,
                                        const std::vector<RunMetrics>& metrics,
                                        const std::vector<Probe>& probes);

// Every verdict: per resolution ("<variant>/n<n>"), then the orders ("<variant>").
void judge(suites::MetricBook& book, const HydrostaticPlan& plan, const std::vector<Probe>& probes,
           const std::vector<ResolutionRun>& runs, const std::vector<RunMetrics>& metrics,
           const std::vector<ProbeOrder>& orders);

}  // namespace slamsph::verification::hydrostatic
