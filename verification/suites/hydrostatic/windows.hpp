#pragma once
// Statistics of a sampled time series over a window [lo, hi] of simulated time (samples within
// 1e-12 s of either end count as inside).
#include <vector>

namespace slamsph::verification::hydrostatic {

// A probe's error as the suite judges it: (p - rho0 g d) / (rho0 g H) at depth d = H - y below
// the still surface (y above the tank's floor).
double hydrostatic_excess(double p, double y, double H, double rho0, double g);

// Mean of v over the samples with t in [lo, hi]; NaN when none.
double window_mean(const std::vector<double>& t, const std::vector<double>& v, double lo, double hi);

// Root-mean-square deviation of v from its mean over the window: the amplitude of what oscillates
// about the mean there (the acoustic ringing at a probe).
double window_rms(const std::vector<double>& t, const std::vector<double>& v, double lo, double hi);

// Least-squares slope of v on t over the window, times (hi - lo), over the mean: the relative
// change across the window that a straight line through the samples shows (NaN below 3 samples).
double relative_trend(const std::vector<double>& t, const std::vector<double>& v, double lo, double hi);

}  // namespace slamsph::verification::hydrostatic
