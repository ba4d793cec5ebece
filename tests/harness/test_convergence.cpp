// Observed order fits, Richardson extrapolation and Roache's GCI.
#include "verification/metrics/convergence.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace sv = slamsph::verification;
using sv::ConvergenceKind;
using sv::GridSolution;

TEST(HarnessConvergence, ExactSecondOrderSequenceFitsOrderTwo) {
  const double C = 3.7;
  const std::vector<double> dx = {0.1, 0.05, 0.025, 0.0125, 0.00625};
  std::vector<double> e;
  for (double h : dx) e.push_back(C * h * h);
  const sv::OrderFit fit = sv::fit_observed_order(dx, e);
  // log e = log C + 2 log dx exactly; only round-off in the logs (~1e-16 relative) remains.
  EXPECT_NEAR(fit.order, 2.0, 1e-12);
  EXPECT_NEAR(fit.intercept, std::log(C), 1e-12);
  EXPECT_NEAR(fit.r_squared, 1.0, 1e-12);
  EXPECT_LT(fit.order_stderr, 1e-12);
  EXPECT_EQ(fit.n_points, dx.size());
}

TEST(HarnessConvergence, LeastSquaresFitMatchesHandComputation) {
  // log dx = {0, 1, 2}, log e = {0, 1, 3}. By hand: mean x = 1, mean y = 4/3,
  // slope = sum (x - 1)(y - 4/3) / sum (x - 1)^2 = (4/3 + 5/3)/2 = 3/2, intercept = 4/3 - 3/2 = -1/6.
  // Residuals {1/6, -1/3, 1/6}, sum of squares 1/6, s^2 = (1/6)/(3 - 2) = 1/6,
  // stderr(slope) = sqrt(s^2 / 2) = sqrt(1/12); SS_tot = 16/9 + 1/9 + 25/9 = 14/3,
  // R^2 = 1 - (1/6)/(14/3) = 27/28.
  const std::vector<double> dx = {1.0, std::exp(1.0), std::exp(2.0)};
  const std::vector<double> e = {1.0, std::exp(1.0), std::exp(3.0)};
  const sv::OrderFit fit = sv::fit_observed_order(dx, e);
  const double tol = 1e-14;  // round-off of exp/log pairs
  EXPECT_NEAR(fit.order, 1.5, tol);
  EXPECT_NEAR(fit.intercept, -1.0 / 6.0, tol);
  EXPECT_NEAR(fit.order_stderr, std::sqrt(1.0 / 12.0), tol);
  EXPECT_NEAR(fit.r_squared, 27.0 / 28.0, tol);
}

TEST(HarnessConvergence, FitRejectsBadInput) {
  EXPECT_THROW(sv::fit_observed_order({0.1}, {1.0}), std::invalid_argument);
  EXPECT_THROW(sv::fit_observed_order({0.1, 0.2}, {1.0}), std::invalid_argument);
  EXPECT_THROW(sv::fit_observed_order({0.1, 0.2}, {1.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(sv::fit_observed_order({0.1, -0.2}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(sv::fit_observed_order({0.1, 0.1}, {1.0, 2.0}), std::invalid_argument);
  // Two points: slope defined, its standard error is not (no residual degrees of freedom).
  const sv::OrderFit two = sv::fit_observed_order({0.1, 0.2}, {0.01, 0.04});
  EXPECT_NEAR(two.order, 2.0, 1e-12);
  EXPECT_TRUE(std::isnan(two.order_stderr));
}

TEST(HarnessConvergence, RichardsonRecoversLimitOfExactSecondOrderSequence) {
  // f(h) = f0 + C h^2 on h = 1, 2, 4 (constant ratio 2): p = ln(e32/e21)/ln 2 = ln 4/ln 2 = 2 and
  // f1 + (f1 - f2)/(2^2 - 1) = f0, both to round-off.
  const double f0 = 1.25, C = -0.3;
  const auto f = [&](double h) { return f0 + C * h * h; };
  const sv::RichardsonResult r =
      sv::richardson_three_grid({1.0, f(1.0)}, {2.0, f(2.0)}, {4.0, f(4.0)});
  EXPECT_EQ(r.kind, ConvergenceKind::Monotone);
  EXPECT_NEAR(r.order, 2.0, 1e-13);
  EXPECT_NEAR(r.extrapolated, f0, 1e-14);
  EXPECT_EQ(r.iterations, 0);  // closed form for a constant ratio
  // Exact power law: the asymptotic-range ratio GCI_coarse/(r^p GCI_fine) is exactly 1.
  EXPECT_NEAR(r.asymptotic_ratio, 1.0, 1e-13);
  EXPECT_NEAR(sv::observed_order_constant_ratio(f(1.0), f(2.0), f(4.0), 2.0), 2.0, 1e-13);
}

TEST(HarnessConvergence, GciOfAHandWorkedExample) {
  // f1 = 10.0, f2 = 10.2, f3 = 10.8 on h = 1, 2, 4 (r = 2). By hand:
  //   e21 = 0.2, e32 = 0.6, e32/e21 = 3, p = ln 3/ln 2 = 1.5849625007211562, r^p = 3;
  //   f_ext = f1 + (f1 - f2)/(r^p - 1) = 10 - 0.2/2 = 9.9;
  //   GCI_fine   = 1.25 * 0.2 / (3 - 1) = 0.125,  relative 0.125/10 = 0.0125 (1.25 %);
  //   GCI_coarse = 1.25 * 0.6 / (3 - 1) = 0.375,  relative 0.375/10.2 = 0.036764705882352941;
  //   asymptotic ratio = GCI_coarse/(r^p GCI_fine) = 0.375/(3 * 0.125) = 1.
  // (The data are f = 9.9 + 0.1 h^p exactly, so the ratio is 1.)
  const sv::RichardsonResult r = sv::richardson_three_grid({1.0, 10.0}, {2.0, 10.2}, {4.0, 10.8});
  const double tol = 1e-12;  // 10.2 - 10.0 carries round-off of ~1e-15 relative to 10
  EXPECT_EQ(r.kind, ConvergenceKind::Monotone);
  EXPECT_NEAR(r.order, 1.5849625007211562, tol);
  EXPECT_NEAR(r.extrapolated, 9.9, tol);
  EXPECT_NEAR(r.gci_fine, 0.125, tol);
  EXPECT_NEAR(r.gci_fine_rel, 0.0125, tol);
  EXPECT_NEAR(r.gci_coarse, 0.375, tol);
  EXPECT_NEAR(r.gci_coarse_rel, 0.036764705882352941, tol);
  EXPECT_NEAR(r.asymptotic_ratio, 1.0, tol);
  EXPECT_DOUBLE_EQ(r.safety_factor, 1.25);
  EXPECT_NEAR(sv::grid_convergence_index(0.2, 2.0, std::log2(3.0)), 0.125, 1e-15);
  // Two-grid practice: Fs = 3 with an assumed order.
  EXPECT_NEAR(sv::grid_convergence_index(0.2, 2.0, 2.0, 3.0), 0.2, 1e-15);
}

TEST(HarnessConvergence, NonConstantRefinementRatio) {
  // The thesis's resolutions dx = 6, 8, 10 mm (r21 = 4/3, r32 = 5/4) and f = f0 + C h^1.7.
  // The root finder must recover p = 1.7 and f0; tolerances: the differences e21 ~ 4e-3 of values
  // ~5 carry relative round-off ~1e-13, which moves p by about that over ln r ~ 0.25.
  const double f0 = 5.0, C = 40.0, p = 1.7;
  const auto f = [&](double h) { return f0 + C * std::pow(h, p); };
  const sv::RichardsonResult r =
      sv::richardson_three_grid({0.006, f(0.006)}, {0.008, f(0.008)}, {0.010, f(0.010)});
  EXPECT_EQ(r.kind, ConvergenceKind::Monotone);
  EXPECT_GT(r.iterations, 0);  // the general equation was solved iteratively
  EXPECT_NEAR(r.order, p, 1e-9);
  EXPECT_NEAR(r.extrapolated, f0, 1e-10);
  EXPECT_NEAR(r.asymptotic_ratio, 1.0, 1e-9);
  EXPECT_NEAR(r.r21, 4.0 / 3.0, 1e-15);
  EXPECT_NEAR(r.r32, 1.25, 1e-15);

  // Unequal ratios with a coarser spread, and a first-order sequence.
  const auto g = [&](double h) { return -2.0 + 0.5 * h; };
  const sv::RichardsonResult s = sv::richardson_three_grid({1.0, g(1.0)}, {1.5, g(1.5)}, {4.5, g(4.5)});
  EXPECT_NEAR(s.order, 1.0, 1e-10);
  EXPECT_NEAR(s.extrapolated, -2.0, 1e-10);
}

TEST(HarnessConvergence, OscillatoryDivergentAndDegenerateCasesAreReported) {
  // Oscillatory convergence: e21 = -0.05, e32 = +0.2, R = -0.25. Constant ratio 2: Celik's apparent
  // order |ln|e32/e21||/ln 2 = ln 4/ln 2 = 2.
  const sv::RichardsonResult osc = sv::richardson_three_grid({1.0, 1.01}, {2.0, 0.96}, {4.0, 1.16});
  EXPECT_EQ(osc.kind, ConvergenceKind::Oscillatory);
  EXPECT_NEAR(osc.convergence_ratio, -0.25, 1e-12);
  EXPECT_NEAR(osc.order, 2.0, 1e-12);
  EXPECT_FALSE(osc.note.empty());

  // Oscillatory divergence: |R| = 4.
  const sv::RichardsonResult od = sv::richardson_three_grid({1.0, 1.2}, {2.0, 1.0}, {4.0, 1.05});
  EXPECT_EQ(od.kind, ConvergenceKind::OscillatoryDivergence);
  EXPECT_TRUE(std::isnan(od.extrapolated));
  EXPECT_TRUE(std::isnan(od.gci_fine));

  // Monotone divergence: e21 = 0.1, e32 = 0.05, p = ln 0.5/ln 2 = -1.
  const sv::RichardsonResult md = sv::richardson_three_grid({1.0, 1.0}, {2.0, 1.1}, {4.0, 1.15});
  EXPECT_EQ(md.kind, ConvergenceKind::MonotoneDivergence);
  EXPECT_NEAR(md.order, -1.0, 1e-12);
  EXPECT_TRUE(std::isnan(md.extrapolated));
  EXPECT_FALSE(md.note.empty());

  // Identical solutions: converged, no order.
  const sv::RichardsonResult same = sv::richardson_three_grid({1.0, 2.0}, {2.0, 2.0}, {4.0, 2.0});
  EXPECT_EQ(same.kind, ConvergenceKind::Converged);
  EXPECT_TRUE(std::isnan(same.order));
  EXPECT_DOUBLE_EQ(same.extrapolated, 2.0);
  EXPECT_EQ(same.gci_fine, 0.0);

  // One difference zero: undetermined.
  const sv::RichardsonResult und = sv::richardson_three_grid({1.0, 2.0}, {2.0, 2.0}, {4.0, 2.5});
  EXPECT_EQ(und.kind, ConvergenceKind::Undetermined);
  EXPECT_TRUE(std::isnan(und.order));

  // Grids out of order are an input error.
  EXPECT_THROW(sv::richardson_three_grid({2.0, 1.0}, {1.0, 1.0}, {4.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(sv::richardson_three_grid({1.0, std::nan("")}, {2.0, 1.0}, {4.0, 1.0}),
               std::invalid_argument);
}
