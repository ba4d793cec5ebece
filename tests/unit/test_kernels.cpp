// Kernel values against values derived by hand from the thesis' polynomials, derivatives against a
// central finite difference, compact support and continuity at the spline knots.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/kernel.hpp"

using namespace slamsph;

namespace {
constexpr double kPi = 3.14159265358979323846;

template <class K>
void expect_derivative_matches_finite_difference(const K& k) {
  // dW/dr = r F(r). Central difference with step 1e-6 h: truncation ~ (1e-6)^2 W''' h^2 is far
  // below the 1e-6 relative tolerance; rounding ~ 1e-16 / 1e-6 = 1e-10 relative.
  for (double q = 0.05; q < k.support / k.h; q += 0.0731) {
    const double r = q * k.h, e = 1e-6 * k.h;
    const double fd = (k.W(r + e) - k.W(r - e)) / (2 * e);
    const double analytic = r * k.F(r);
    EXPECT_NEAR(analytic, fd, 1e-6 * std::abs(k.alpha / k.h) + 1e-9 * std::abs(fd)) << "q = " << q;
  }
}
}  // namespace

TEST(Kernel, QuinticValuesFromThesisPolynomial) {
  const double h = 0.0133;
  const QuinticKernel k(h);
  const double a = 7.0 / (478.0 * kPi * h * h);
  // (3.29) at q = 0: 3^5 - 6 * 2^5 + 15 * 1^5 = 243 - 192 + 15 = 66.
  EXPECT_NEAR(k.W(0.0), 66.0 * a, 1e-12 * a);
  // q = 0.5: 2.5^5 - 6 * 1.5^5 + 15 * 0.5^5 = 97.65625 - 45.5625 + 0.46875 = 52.5625.
  EXPECT_NEAR(k.W(0.5 * h), 52.5625 * a, 1e-12 * a);
  // q = 1.5: 1.5^5 - 6 * 0.5^5 = 7.59375 - 0.1875 = 7.40625.
  EXPECT_NEAR(k.W(1.5 * h), 7.40625 * a, 1e-12 * a);
  // q = 2.5: 0.5^5 = 0.03125.
  EXPECT_NEAR(k.W(2.5 * h), 0.03125 * a, 1e-13 * a);
  EXPECT_EQ(k.W(3.0 * h), 0.0);
  EXPECT_EQ(k.W(3.5 * h), 0.0);
  EXPECT_EQ(k.F(3.0 * h), 0.0);
  // dW/dq at q = 1: -5 * 2^4 + 30 * 1^4 = -80 + 30 = -50, so F(h) = -50 a / h^2.
  EXPECT_NEAR(k.F(h), -50.0 * a / (h * h), 1e-10 * a / (h * h));
  // Near r = 0, dW/dq = -120 q + 120 q^3 - 50 q^4 (expanded by hand), so F -> -120 a / h^2 (finite).
  EXPECT_NEAR(k.F(1e-9 * h), -120.0 * a / (h * h), 1e-12 * a / (h * h));
  EXPECT_NEAR(k.F(1e-3 * h), (-120.0 + 120e-6 - 50e-9) * a / (h * h), 1e-9 * a / (h * h));
  EXPECT_NEAR(k.F(0.0), -120.0 * a / (h * h), 1e-12 * a / (h * h));
  // The q < 1 branch agrees with the textbook three-term form away from the origin.
  const double q = 0.6, d = -5 * std::pow(3 - q, 4) + 30 * std::pow(2 - q, 4) - 75 * std::pow(1 - q, 4);
  EXPECT_NEAR(k.F(q * h), a * d / (h * q * h), 1e-12 * std::abs(a * d / (h * q * h)));
}

TEST(Kernel, CubicValuesFromThesisPolynomial) {
  const double h = 0.013;
  const CubicSplineKernel k(h);
  // (3.28) with the 2/3 typo fixed: (15 / 7 pi h^2) (2/3 - q^2 + q^3/2) and (1/6) (2 - q)^3.
  const double a = 15.0 / (7.0 * kPi * h * h);
  EXPECT_NEAR(k.W(0.0), a * 2.0 / 3.0, 1e-12 * a);
  EXPECT_NEAR(k.W(0.5 * h), a * (2.0 / 3.0 - 0.25 + 0.0625), 1e-12 * a);
  EXPECT_NEAR(k.W(1.5 * h), a * (0.125 / 6.0), 1e-12 * a);
  // At q = 2 the spline vanishes (to round-off in q = r / h); beyond it, exactly.
  EXPECT_LT(k.W(2.0 * h), 1e-30 * a);
  EXPECT_EQ(k.W(2.0001 * h), 0.0);
}

TEST(Kernel, WendlandAndGaussianValues) {
  const double h = 0.02;
  const WendlandC2Kernel w(h);
  const double aw = 7.0 / (4.0 * kPi * h * h);
  EXPECT_NEAR(w.W(0.0), aw, 1e-12 * aw);
  // q = 1: (1/2)^4 * 3 = 0.1875.
  EXPECT_NEAR(w.W(h), 0.1875 * aw, 1e-12 * aw);
  EXPECT_EQ(w.W(2.0 * h), 0.0);
  const GaussianKernel g(h);
  const double ag = 1.0 / (kPi * h * h);
  EXPECT_NEAR(g.W(h), ag * std::exp(-1.0), 1e-12 * ag);
  EXPECT_EQ(g.W(3.0 * h), 0.0);
}

TEST(Kernel, DerivativesMatchFiniteDifferences) {
  expect_derivative_matches_finite_difference(QuinticKernel(0.0133));
  expect_derivative_matches_finite_difference(CubicSplineKernel(0.013));
  expect_derivative_matches_finite_difference(WendlandC2Kernel(0.02));
  expect_derivative_matches_finite_difference(GaussianKernel(0.01));
}

TEST(Kernel, ContinuousAtKnots) {
  const double h = 0.01, e = 1e-9 * h;
  const QuinticKernel k(h);
  for (double q : {1.0, 2.0}) {
    EXPECT_NEAR(k.W(q * h - e), k.W(q * h + e), 1e-8 * k.W(0.0));
    EXPECT_NEAR(k.F(q * h - e), k.F(q * h + e), 1e-6 * std::abs(k.F(h)));
  }
  const CubicSplineKernel c(h);
  EXPECT_NEAR(c.W(h - e), c.W(h + e), 1e-8 * c.W(0.0));
  EXPECT_NEAR(c.F(h - e), c.F(h + e), 1e-6 * std::abs(c.F(h)));
}

TEST(Kernel, NamesRoundTrip) {
  for (KernelType t : {KernelType::Quintic, KernelType::CubicSpline, KernelType::WendlandC2,
                       KernelType::Gaussian}) {
    ASSERT_TRUE(kernel_from_string(to_string(t)).has_value());
    EXPECT_EQ(*kernel_from_string(to_string(t)), t);
  }
  EXPECT_FALSE(kernel_from_string("sextic").has_value());
  EXPECT_DOUBLE_EQ(default_h_over_dx(KernelType::Quintic), 1.33);
  EXPECT_DOUBLE_EQ(support_factor(KernelType::Quintic), 3.0);
}
