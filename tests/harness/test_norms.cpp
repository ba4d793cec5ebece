// Interpolation of reference curves and error norms on the overlap.
#include "verification/references/interpolation.hpp"
#include "verification/metrics/norms.hpp"
#include "verification/theory/wedge_theory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace sv = slamsph::verification;
using sv::InterpolationMethod;

namespace {

sv::ReferenceCurve sampled(double a, double b, std::size_t n, double (*f)(double)) {
  sv::ReferenceCurve c;
  c.x_name = "x";
  c.y_name = "y";
  c.source_path = "synthetic";
  for (std::size_t i = 0; i < n; ++i) {
    const double x = a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1);
    c.x.push_back(x);
    c.y.push_back(f(x));
  }
  return c;
}

double sine(double x) { return std::sin(x); }

}  // namespace

TEST(HarnessNorms, PlainVectorNorms) {
  // e = a - b = {3, -4, 0, 1}: L1 = 8/4 = 2, L2 = sqrt(26/4), Linf = 4.
  const sv::ErrorNorms n = sv::error_norms({4, -3, 1, 2}, {1, 1, 1, 1});
  EXPECT_DOUBLE_EQ(n.l1, 2.0);
  EXPECT_DOUBLE_EQ(n.l2, std::sqrt(6.5));
  EXPECT_DOUBLE_EQ(n.linf, 4.0);
  EXPECT_THROW(sv::error_norms({1, 2}, {1}), std::invalid_argument);
  EXPECT_THROW(sv::error_norms({}, {}), std::invalid_argument);
  const sv::ErrorNorms v = sv::norms_of({-2, 2});
  EXPECT_DOUBLE_EQ(v.l1, 2.0);
  EXPECT_DOUBLE_EQ(v.l2, 2.0);
  EXPECT_DOUBLE_EQ(v.linf, 2.0);
}

TEST(HarnessNorms, CurveAgainstItselfIsZero) {
  for (auto method : {InterpolationMethod::Linear, InterpolationMethod::Steffen}) {
    const sv::ReferenceCurve ref = sampled(0.0, sv::pi, 101, sine);
    const sv::CurveComparison c = sv::compare_to_reference(ref.x, ref.y, ref, method);
    // At the nodes both interpolants reproduce the data; the only departure allowed is round-off
    // at the right end, where GSL evaluates the last interval's polynomial at its far end
    // (y_lo + (y_hi - y_lo) need not round to y_hi): a few ulps of values of order 1.
    const double tol = 4e-16;
    EXPECT_LE(c.l1, tol);
    EXPECT_LE(c.l2, tol);
    EXPECT_LE(c.linf, tol);
    EXPECT_LE(c.rel_l1, tol);
    EXPECT_LE(c.rel_l2, tol);
    EXPECT_LE(c.rel_linf, tol);
    EXPECT_EQ(c.n_used, 101u);
    EXPECT_EQ(c.n_dropped_below + c.n_dropped_above, 0u);
    EXPECT_DOUBLE_EQ(c.overlap_min, 0.0);
    EXPECT_DOUBLE_EQ(c.overlap_max, sv::pi);
  }
}

TEST(HarnessNorms, ConstantShiftGivesTheShiftInEveryNorm) {
  const double d = 0.125;
  const sv::ReferenceCurve ref = sampled(0.0, sv::pi, 101, sine);
  // Computed points off the nodes: the reference is then interpolated, so use a linear reference
  // (y = 2x + 1), which linear interpolation reproduces to round-off anywhere.
  sv::ReferenceCurve line;
  line.x = {0.0, 1.0, 2.0, 3.0};
  line.y = {1.0, 3.0, 5.0, 7.0};
  std::vector<double> x, y;
  for (int i = 0; i <= 300; ++i) {
    x.push_back(0.01 * i);
    y.push_back(2.0 * x.back() + 1.0 + d);
  }
  const sv::CurveComparison c = sv::compare_to_reference(x, y, line);
  // |e| = d at every point; only round-off of y (values up to 7) separates the norms from d.
  const double tol = 1e-14;
  EXPECT_NEAR(c.l1, d, tol);
  EXPECT_NEAR(c.l2, d, tol);
  EXPECT_NEAR(c.linf, d, tol);
  // And on the sine's own nodes, shifted: exactly d up to round-off of values of order 1.
  std::vector<double> ys = ref.y;
  for (double& v : ys) v += d;
  const sv::CurveComparison s = sv::compare_to_reference(ref.x, ys, ref, InterpolationMethod::Steffen);
  EXPECT_NEAR(s.l1, d, 1e-15);
  EXPECT_NEAR(s.l2, d, 1e-15);
  EXPECT_NEAR(s.linf, d, 1e-15);
}

TEST(HarnessNorms, SineWithKnownPerturbationHasAnalyticNorms) {
  // Reference sin x on [0, pi], densely tabulated (20001 points, Steffen); computed
  // sin x + a sin 2x on N = 1001 uniform points x_k = k pi/(N-1). The error is a sin 2x_k plus the
  // reference's interpolation error (at most about h^2/8 max|f''| = (pi/20000)^2/8 ~ 3e-9 for
  // linear, smaller for Steffen).
  //   L2^2 = a^2 (1/N) sum sin^2 2x_k = a^2 (N-1)/(2N) exactly (sum over k of sin^2(2 pi k/(N-1))
  //          is (N-1)/2), which tends to a^2/2: L2 -> a/sqrt(2);
  //   Linf = a, attained at x = pi/4 (a node, since N-1 is divisible by 4);
  //   L1 -> a * 2/pi (the mean of |sin 2x|), within O(1/N).
  const double a = 0.05;
  const std::size_t N = 1001;
  const sv::ReferenceCurve ref = sampled(0.0, sv::pi, 20001, sine);
  std::vector<double> x, y;
  for (std::size_t k = 0; k < N; ++k) {
    const double xk = sv::pi * static_cast<double>(k) / static_cast<double>(N - 1);
    x.push_back(xk);
    y.push_back(std::sin(xk) + a * std::sin(2.0 * xk));
  }
  const sv::CurveComparison c = sv::compare_to_reference(x, y, ref, InterpolationMethod::Steffen);
  const double interp_tol = 1e-8;  // bound on the reference's interpolation error (see above)
  EXPECT_NEAR(c.l2, a * std::sqrt((N - 1.0) / (2.0 * N)), interp_tol);
  EXPECT_NEAR(c.l2, a / std::sqrt(2.0), a * 1e-3);  // the N -> infinity limit, O(1/N) away
  EXPECT_NEAR(c.linf, a, interp_tol);
  // |sin 2x| = 1 at two nodes, pi/4 and 3pi/4; which one carries the maximum is decided by
  // round-off and interpolation error, so either is right.
  EXPECT_TRUE(std::fabs(c.x_at_linf - sv::pi / 4.0) < 1e-12 ||
              std::fabs(c.x_at_linf - 3.0 * sv::pi / 4.0) < 1e-12)
      << c.x_at_linf;
  EXPECT_NEAR(c.l1, a * 2.0 / sv::pi, a * 2e-3);  // midpoint-like sum of |sin 2x|: O(1/N)
  // Relative L2: the reference's RMS on the same nodes is sqrt((N-1)/(2N)) as well (sum sin^2 x_k
  // = (N-1)/2), so rel_L2 = a to the interpolation tolerance.
  EXPECT_NEAR(c.rel_l2, a, interp_tol / 0.7);
  EXPECT_NEAR(c.rel_linf, a, interp_tol);
  EXPECT_EQ(c.n_used, N);
}

TEST(HarnessNorms, UnsortedReferenceWithGapDropsAndCountsOutsidePoints) {
  // Reference given out of order: nodes (0,1), (1,3), (2,5), (3,7) on y = 2x + 1, then a gap to
  // (10, 0). Between 3 and 10 linear interpolation gives y = 7 - (x - 3).
  sv::ReferenceCurve ref;
  ref.source_path = "gap";
  ref.x = {3.0, 0.0, 10.0, 1.0, 2.0};
  ref.y = {7.0, 1.0, 0.0, 3.0, 5.0};
  sv::sort_by_abscissa(ref);
  EXPECT_EQ(ref.x, (std::vector<double>{0, 1, 2, 3, 10}));
  EXPECT_EQ(ref.y, (std::vector<double>{1, 3, 5, 7, 0}));
  const sv::Interpolant interp(ref, InterpolationMethod::Linear);
  EXPECT_DOUBLE_EQ(*interp(6.5), 3.5);
  EXPECT_DOUBLE_EQ(*interp(0.5), 2.0);
  EXPECT_DOUBLE_EQ(*interp(10.0), 0.0);  // end points are inside
  EXPECT_EQ(interp(-0.001), std::nullopt);  // no extrapolation
  EXPECT_EQ(interp(10.001), std::nullopt);
  EXPECT_EQ(interp(std::numeric_limits<double>::quiet_NaN()), std::nullopt);
  EXPECT_THROW(interp.at(11.0), std::out_of_range);

  // Computed: two points below the range, three inside, three above.
  const std::vector<double> x = {-2.0, -0.5, 0.5, 6.5, 10.0, 10.5, 11.0, 12.0};
  const std::vector<double> y = {9.0, 9.0, 2.0 + 0.1, 3.5 - 0.4, 0.0 + 0.2, 9.0, 9.0, 9.0};
  const sv::CurveComparison c = sv::compare_to_reference(x, y, interp);
  EXPECT_EQ(c.n_used, 3u);
  EXPECT_EQ(c.n_dropped_below, 2u);
  EXPECT_EQ(c.n_dropped_above, 3u);
  EXPECT_DOUBLE_EQ(c.overlap_min, 0.5);
  EXPECT_DOUBLE_EQ(c.overlap_max, 10.0);
  // Errors {0.1, -0.4, 0.2}: L1 = 0.7/3, L2 = sqrt(0.21/3), Linf = 0.4 at x = 6.5.
  // Reference values {2, 3.5, 0}: L1 = 5.5/3, L2 = sqrt(16.25/3), Linf = 3.5.
  const double tol = 1e-14;  // round-off in differences of numbers of order 1
  EXPECT_NEAR(c.l1, 0.7 / 3.0, tol);
  EXPECT_NEAR(c.l2, std::sqrt(0.21 / 3.0), tol);
  EXPECT_NEAR(c.linf, 0.4, tol);
  EXPECT_DOUBLE_EQ(c.x_at_linf, 6.5);
  EXPECT_NEAR(c.rel_l1, 0.7 / 5.5, tol);
  EXPECT_NEAR(c.rel_l2, std::sqrt(0.21 / 16.25), tol);
  EXPECT_NEAR(c.rel_linf, 0.4 / 3.5, tol);
}

TEST(HarnessNorms, NoOverlapAndBadInputAreErrors) {
  sv::ReferenceCurve ref;
  ref.x = {0.0, 1.0};
  ref.y = {0.0, 1.0};
  EXPECT_THROW(sv::compare_to_reference({2.0, 3.0}, {0.0, 0.0}, ref), std::invalid_argument);
  EXPECT_THROW(sv::compare_to_reference({0.5}, {0.0, 0.0}, ref), std::invalid_argument);
  EXPECT_THROW(sv::compare_to_reference({std::nan("")}, {0.0}, ref), std::invalid_argument);
  // A NaN ordinate is not hidden: it propagates into the norms.
  const auto c = sv::compare_to_reference({0.5, 0.6}, {std::nan(""), 0.6}, ref);
  EXPECT_TRUE(std::isnan(c.l1));
  EXPECT_TRUE(std::isnan(c.l2));
  EXPECT_TRUE(std::isnan(c.linf));
}

TEST(HarnessInterpolation, DuplicatesMergedAndMethodsBehave) {
  // Exact duplicate abscissa at x = 1 (ordinates 2 and 4) becomes one node with y = 3.
  const std::vector<double> x = {0.0, 1.0, 1.0, 2.0, 3.0};
  const std::vector<double> y = {0.0, 2.0, 4.0, 3.0, 3.0};
  const sv::Interpolant lin(x, y, InterpolationMethod::Linear);
  EXPECT_EQ(lin.nodes_x(), (std::vector<double>{0, 1, 2, 3}));
  EXPECT_EQ(lin.nodes_y(), (std::vector<double>{0, 3, 3, 3}));
  EXPECT_EQ(lin.merged_points(), 1u);
  EXPECT_DOUBLE_EQ(*lin(0.5), 1.5);
  const sv::Interpolant st(x, y, InterpolationMethod::Steffen);
  // Steffen is monotone between nodes: on the flat part [1, 3] it stays exactly 3 (no overshoot),
  // and on [0, 1] it stays within [0, 3].
  for (double t = 1.0; t <= 3.0; t += 0.125) EXPECT_DOUBLE_EQ(*st(t), 3.0);
  for (double t = 0.0; t <= 1.0; t += 0.0625) {
    EXPECT_GE(*st(t), 0.0);
    EXPECT_LE(*st(t), 3.0);
  }
  // Copies are independent and equal.
  const sv::Interpolant copy = st;
  EXPECT_DOUBLE_EQ(*copy(0.3), *st(0.3));
  // Too few distinct abscissae for the method.
  EXPECT_THROW(sv::Interpolant({0.0, 0.0}, {1.0, 2.0}, InterpolationMethod::Linear),
               std::invalid_argument);
  EXPECT_THROW(sv::Interpolant({0.0, 1.0}, {1.0, 2.0}, InterpolationMethod::Steffen),
               std::invalid_argument);
  EXPECT_THROW(sv::Interpolant({0.0, 1.0, std::nan("")}, {1.0, 2.0, 3.0}, InterpolationMethod::Linear),
               std::invalid_argument);
}
