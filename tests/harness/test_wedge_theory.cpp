// Closed-form wedge-entry references: Wagner and the modified Logvinovich model.
#include "verification/theory/wedge_theory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace sv = slamsph::verification;
using sv::degrees;
using sv::pi;

TEST(HarnessWedgeTheory, MlmPeakMatchesPublishedValues) {
  // pi^2/(4 sin^2 beta) - sin^2 beta: 9.620 at 30 deg, 20.976 at 20 deg (to the printed
  // precision, i.e. within half a unit of the last printed digit).
  EXPECT_NEAR(sv::mlm_peak(degrees(30)).cp, 9.620, 5e-4);
  EXPECT_NEAR(sv::mlm_peak(degrees(20)).cp, 20.976, 5e-4);
  // At 30 deg, sin^2 = 1/4 exactly: pi^2 - 1/4.
  EXPECT_NEAR(sv::mlm_peak(degrees(30)).cp, pi * pi - 0.25, 1e-13);
}

TEST(HarnessWedgeTheory, NumericalMaximumEqualsClosedForm) {
  for (double deg : {10.0, 20.0, 30.0, 45.0, 60.0, 80.0}) {
    const sv::PressurePeak closed = sv::mlm_peak(degrees(deg));
    const sv::PressurePeak numeric = sv::mlm_peak_numerical(degrees(deg));
    // At a smooth maximum the value is second order in the position error, so the value agrees
    // to round-off while the position is found only to about sqrt(machine epsilon).
    EXPECT_NEAR(numeric.cp, closed.cp, 1e-12 * closed.cp) << deg << " deg";
    EXPECT_NEAR(numeric.xi, closed.xi, 1e-6) << deg << " deg";
    EXPECT_NEAR(numeric.zeta, sv::zeta_from_xi(numeric.xi), 1e-15);
    // The closed form's position: u* = pi/sin(2 beta), xi* = sqrt(1 - 1/u*^2).
    const double u = pi / std::sin(2.0 * degrees(deg));
    EXPECT_NEAR(closed.xi, std::sqrt(1.0 - 1.0 / (u * u)), 1e-15);
    // And the formula evaluated there gives the closed-form peak.
    EXPECT_NEAR(sv::mlm_cp_formula_xi(degrees(deg), closed.xi), closed.cp, 1e-12 * closed.cp);
  }
}

TEST(HarnessWedgeTheory, WagnerValues) {
  // Jet-root peak (pi/(2 tan beta))^2. By hand: tan 30 = 1/sqrt 3, so (pi sqrt(3)/2)^2 = 3 pi^2/4
  // = 7.4022033; tan 20 = 0.36397023, pi/(2 tan 20) = 4.3157274, squared 18.625503.
  EXPECT_NEAR(sv::wagner_jet_root_peak(degrees(30)), 3.0 * pi * pi / 4.0, 1e-13);
  EXPECT_NEAR(sv::wagner_jet_root_peak(degrees(30)), 7.4022033, 1e-7);
  EXPECT_NEAR(sv::wagner_jet_root_peak(degrees(20)), 18.625503, 1e-6);
  // Outer solution at the keel (xi = 0, zeta = -1): pi/tan beta = pi sqrt 3 at 30 deg.
  EXPECT_NEAR(sv::wagner_cp(degrees(30), -1.0), pi * std::sqrt(3.0), 1e-13);
  // xi = 1/2 at zeta = pi/4 - 1: Cp = (pi/tan beta)/sqrt(3/4) = 2 pi at 30 deg.
  EXPECT_NEAR(sv::wagner_cp(degrees(30), pi / 4.0 - 1.0), 2.0 * pi, 1e-12);
  EXPECT_EQ(sv::wagner_cp(degrees(30), 0.6), 0.0);  // beyond the jet root (zeta > pi/2 - 1): dry
  EXPECT_TRUE(std::isinf(sv::wagner_cp_xi(degrees(30), 1.0)));
  // Wetted half-width c = pi V t/(2 tan beta).
  EXPECT_NEAR(sv::wagner_wetted_half_width(degrees(30), 2.0, 0.01), pi * 0.02 * std::sqrt(3.0) / 2.0,
              1e-15);
  EXPECT_NEAR(sv::xi_from_zeta(pi / 2.0 - 1.0), 1.0, 1e-15);
  EXPECT_EQ(sv::xi_from_zeta(-1.0), 0.0);
}

TEST(HarnessWedgeTheory, WagnerForceIntegralEqualsClosedForm) {
  // 2 int_0^c 0.5 rho V^2 Cp dx = rho V^3 t pi^3/(4 tan^2 beta): the identity, by QAWS quadrature
  // of the outer pressure with its inverse-square-root singularity at the jet root. QAWS is asked
  // for 1e-12 relative accuracy.
  for (double deg : {10.0, 20.0, 30.0, 40.0, 60.0}) {
    const double beta = degrees(deg);
    const double expected = pi * pi * pi / (4.0 * std::tan(beta) * std::tan(beta));
    EXPECT_NEAR(sv::wagner_force_coefficient(beta), expected, 1e-13 * expected);
    EXPECT_NEAR(sv::wagner_force_coefficient_quadrature(beta), expected, 1e-10 * expected) << deg;
  }
  // The dimensional chain: F/(rho V^3 t) does not depend on rho, V, t.
  const double beta = degrees(30);
  const double rho = 998.2, V = 6.5, t = 0.0123;
  EXPECT_NEAR(sv::wagner_vertical_force(beta, rho, V, t) / (rho * V * V * V * t),
              sv::wagner_force_coefficient(beta), 1e-10 * sv::wagner_force_coefficient(beta));
  // At 30 deg: pi^3 * 3/4 = 23.2543...
  EXPECT_NEAR(sv::wagner_force_coefficient(beta), 0.75 * pi * pi * pi, 1e-12);
  EXPECT_EQ(sv::wagner_vertical_force(beta, rho, V, 0.0), 0.0);
}

TEST(HarnessWedgeTheory, MlmPressureIsClippedAtZero) {
  const double beta = degrees(30);
  // Near the jet root the formula is negative: at xi = 0.999, u = 1/sqrt(1 - 0.998001) = 22.37,
  // Cp = A u - cos^2 u^2 - sin^2 = 5.441*22.37 - 0.75*500.4 - 0.25 = -253.7 < 0.
  const double xi = 0.999;
  EXPECT_LT(sv::mlm_cp_formula_xi(beta, xi), -200.0);
  EXPECT_EQ(sv::mlm_cp_xi(beta, xi), 0.0);
  EXPECT_EQ(sv::mlm_cp(beta, sv::zeta_from_xi(xi)), 0.0);
  EXPECT_EQ(sv::mlm_cp(beta, 0.6), 0.0);  // beyond the jet root
  // The sign change is at the root u_+ of -cos^2 u^2 + A u - sin^2 = 0.
  const double xi_end = sv::mlm_positive_region_end_xi(beta);
  EXPECT_NEAR(sv::mlm_cp_formula_xi(beta, xi_end), 0.0, 1e-9);
  EXPECT_GT(sv::mlm_cp_xi(beta, xi_end - 1e-6), 0.0);
  EXPECT_EQ(sv::mlm_cp_xi(beta, xi_end + 1e-6), 0.0);
  EXPECT_EQ(sv::mlm_positive_region_start_xi(beta), 0.0);  // positive at the keel for 30 deg
  // At the keel: Cp = pi/tan beta - 1.
  EXPECT_NEAR(sv::mlm_cp(beta, -1.0), pi * std::sqrt(3.0) - 1.0, 1e-13);
  // Beyond atan(pi) = 72.3 deg the formula is negative at the keel: pi/tan(80 deg) - 1 < 0.
  EXPECT_EQ(sv::mlm_cp(degrees(80), -1.0), 0.0);
  EXPECT_GT(sv::mlm_positive_region_start_xi(degrees(80)), 0.0);
}

TEST(HarnessWedgeTheory, MlmForceQuadratureMatchesAntiderivative) {
  for (double deg : {10.0, 20.0, 30.0, 45.0, 80.0}) {
    const double beta = degrees(deg);
    const double closed = sv::mlm_force_coefficient_closed_form(beta);
    // GSL QAG asked for 1e-12 relative accuracy on a smooth integrand.
    EXPECT_NEAR(sv::mlm_force_coefficient(beta), closed, 1e-10 * closed) << deg;
    // The MLM force lies below Wagner's: it subtracts the nonlinear terms and the negative part.
    EXPECT_LT(closed, sv::wagner_force_coefficient(beta));
    EXPECT_GT(closed, 0.0);
  }
  const double beta = degrees(20), rho = 1025.0, V = 3.0, t = 0.02;
  EXPECT_NEAR(sv::mlm_vertical_force(beta, rho, V, t) / (rho * V * V * V * t),
              sv::mlm_force_coefficient(beta), 1e-10 * sv::mlm_force_coefficient(beta));
}

TEST(HarnessWedgeTheory, DomainErrors) {
  EXPECT_THROW(sv::mlm_peak(30.0), std::domain_error);  // degrees passed as radians
  EXPECT_THROW(sv::wagner_cp(0.0, 0.0), std::domain_error);
  EXPECT_THROW(sv::wagner_cp(degrees(30), -1.5), std::domain_error);  // below the apex
  EXPECT_THROW(sv::mlm_cp(degrees(30), -1.01), std::domain_error);
  EXPECT_THROW(sv::wagner_vertical_force(degrees(30), -1.0, 1.0, 1.0), std::domain_error);
}
