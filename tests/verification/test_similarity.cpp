// The self-similar wedge-entry solution (verification/theory/similarity_*): its quadratures against
// closed forms, the exact solution it must reproduce at 90 deg, and the 30 deg solution against
// Zhao & Faltinsen (1993)'s tabulated peak (reference_data/), on the coarse grid (seconds). The
// acceptance variant repeats 30 deg on the reference grid: the grid convergence of the peak.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "verification/references/reference_curve.hpp"
#include "verification/suites/similarity/plan.hpp"
#include "verification/suites/similarity/similarity_suite.hpp"
#include "verification/theory/similarity_quadrature.hpp"
#include "verification/theory/similarity_solution.hpp"
#include "verification/theory/wedge_theory.hpp"
#include "verification_test_support.hpp"

using namespace slamsph::verification;

namespace {

struct TabulatedPeak {
  double cp, zeta;
};
TabulatedPeak tabulated_peak(double deadrise) {
  const auto file = slamsph::verification::testing::cases_dir().parent_path().parent_path() /
                    "reference_data" / "zhao_faltinsen_1993_similarity_peaks.csv";
  const ReferenceTable t = read_reference_table(file);
  const auto& b = t.column("deadrise_deg");
  for (std::size_t i = 0; i < b.size(); ++i)
    if (b[i] == deadrise) return {t.column("Cp_max")[i], t.column("zeta_max")[i]};
  BOOST_FAIL("no tabulated peak for this deadrise");
  return {};
}

// A state whose free-surface data are those of analytic functions real on the real axis: the slope
// correction d = Im of 1/(1 + zeta)^2 on the imaginary axis, -2 eta/(1 + eta^2)^2, and phi - 1 =
// Re of 1/(1 + zeta), 1/(1 + eta^2); the face integrals must give 1/(1 + xi)^2, 1/(1 + xi) and
// its derivative.
SimilarityFlowState closed_form_state(double step) {
  SimilarityGrid g = similarity_coarse_grid();
  g.step = step;
  SimilarityFlowState s;
  s.step = g.step;
  s.k = 0.0;
  for (int j = 0; j < g.nodes(); ++j) {
    const double sj = g.s_min + g.step * j, l = g.log_eta(sj), eta = std::exp(l);
    s.l.push_back(l), s.dl.push_back(g.log_eta_rate(sj)), s.eta.push_back(eta);
    s.d.push_back(-2.0 * eta / ((1.0 + eta * eta) * (1.0 + eta * eta)));
    s.phi.push_back(1.0 + 1.0 / (1.0 + eta * eta));
  }
  return s;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(similarity)

BOOST_AUTO_TEST_CASE(face_integrals_reproduce_an_analytic_function) {
  const auto s = closed_form_state(0.1);
  for (double xi : {1e-3, 0.05, 0.3, 0.7, 0.95}) {
    // Trapezoidal rule in s with smooth kernels on the coarse grid stretched 4x along the jet:
    // measured errors 1e-8 to 1.3e-6; 1e-5 leaves room and still catches a wrong kernel, weight or
    // sign (errors of order 0.1) at once.
    BOOST_TEST(std::fabs(face_lambda_correction(s, xi) - 1.0 / ((1.0 + xi) * (1.0 + xi))) < 1e-5);
    BOOST_TEST(std::fabs(face_potential(s, xi) - (1.0 + 1.0 / (1.0 + xi))) < 1e-5);
    BOOST_TEST(std::fabs(face_potential_derivative(s, xi) + 1.0 / ((1.0 + xi) * (1.0 + xi))) < 1e-5);
  }
}

BOOST_AUTO_TEST_CASE(vertical_plate_is_the_undisturbed_flow) {
  // beta = 90 deg: no disturbance; d = 0, lambda = 0 is the exact solution (Z = i - i zeta,
  // phi = Y) and every collocation equation must vanish to round-off.
  const SimilarityGrid g = similarity_coarse_grid();
  const auto s = evaluate_similarity_flow(pi / 2.0, g, std::vector<double>(g.nodes(), 0.0));
  double largest = 0.0;
  for (double r : similarity_residuals(s)) largest = std::max(largest, std::fabs(r));
  BOOST_TEST_MESSAGE("90 deg: largest residual " << largest);
  BOOST_TEST(largest < 1e-12);
  BOOST_TEST(std::fabs(s.k - 1.0) < 1e-12);
}

BOOST_AUTO_TEST_CASE(wedge_30deg_peak_against_zhao_faltinsen) {
  const auto s = solve_similarity(30.0, similarity_coarse_grid());
  const auto ref = tabulated_peak(30.0);
  BOOST_TEST_MESSAGE("30 deg coarse: Cp_max " << s.cp_max << " at zeta " << s.zeta_max
                     << " (Zhao & Faltinsen " << ref.cp << " at " << ref.zeta << "), root zeta "
                     << s.spray_root_zeta << ", tip zeta " << s.jet_tip_zeta << ", tip angle "
                     << s.jet_tip_angle_deg << " deg, F/(rho V^3 t) " << s.force_coefficient
                     << ", Newton " << s.newton_iterations << " iterations, residual "
                     << s.residual_norm << ", smallest Cp " << s.cp_min);
  BOOST_TEST(s.residual_norm < 1e-9);
  // The tolerances: Cp_max within 0.5 %, zeta_max within 0.01.
  BOOST_TEST(std::fabs(s.cp_max / ref.cp - 1.0) < 0.005);
  BOOST_TEST(std::fabs(s.zeta_max - ref.zeta) < 0.01);
  // The jet: thin, tangent to the face within a few degrees, its tip above the spray root.
  BOOST_TEST(s.jet_tip_angle_deg > 0.0);
  BOOST_TEST(s.jet_tip_angle_deg < 5.0);
  BOOST_TEST(s.jet_tip_zeta > s.spray_root_zeta);
  // The force from the curve's points by the trapezoidal rule against the Gauss quadrature of the
  // same pressure: the curve is sampled every 0.05 in log(xi) and 1/120 near the keel; 1 %.
  BOOST_TEST(std::fabs(force_coefficient_from_curve(s) / s.force_coefficient - 1.0) < 0.01);
  BOOST_TEST_MESSAGE("ratios to Wagner's: Cp_max " << s.cp_max / wagner_jet_root_peak(degrees(30.0))
                     << ", force " << s.force_coefficient / wagner_force_coefficient(degrees(30.0))
                     << "; to the MLM: Cp_max " << s.cp_max / mlm_peak(degrees(30.0)).cp
                     << ", force " << s.force_coefficient / mlm_force_coefficient(degrees(30.0)));
}

BOOST_AUTO_TEST_CASE(peak_is_the_largest_face_pressure) {
  // Cp_max is the largest pressure on the face wherever it lies: at the spray root at 30 deg
  // (refined between the face points, so at least the largest of them) and at the keel at 45 and
  // 60 deg, where the similarity pressure has no spray-root peak (it then is the keel point
  // itself, zeta = -1).
  for (const double deadrise : {30.0, 45.0, 60.0}) {
    const auto s = solve_similarity(deadrise, similarity_coarse_grid());
    double largest = s.face.front().cp, zeta = s.face.front().zeta;
    for (const auto& f : s.face)
      if (f.cp > largest) largest = f.cp, zeta = f.zeta;
    BOOST_TEST_MESSAGE(deadrise << " deg: Cp_max " << s.cp_max << " at " << s.zeta_max
                       << ", largest face point " << largest << " at " << zeta);
    BOOST_TEST(s.cp_max >= largest);
    if (deadrise > 40.0) {
      BOOST_TEST(s.cp_max == s.face.front().cp);
      BOOST_TEST(std::fabs(s.zeta_max + 1.0) < 1e-12);
    }
  }
}

BOOST_AUTO_TEST_CASE(jet_truncation_does_not_move_the_solution) {
  // Below the grid's end the jet is the tip's exact power law (a uniform stream in a thin wedge),
  // which the discretisation continues: ending the grid at log(eta) = -100 or about -200 must give
  // the same flow to the discretisation's error. Measured on the rough grid at 30 deg: tip
  // exponents 1.3e-5 apart (relative), Cp_max 1.7e-6; the end correction this replaced moved the
  // exponent by 26 % (0.0143 to 0.0180) and Newton's method failed on the deeper grid. 1e-4 and
  // 1e-5 are above the measured and far below that defect.
  SimilarityResolution deep = similarity_rough_resolution();
  deep.jet_depth = 4.0;  // log(eta) down to -4/p, about -200 at 30 deg
  const auto a = solve_similarity(30.0, similarity_rough_resolution());
  const auto b = solve_similarity(30.0, deep);
  BOOST_TEST_MESSAGE("30 deg rough: grid ends at " << a.flow.l.front() << " and " << b.flow.l.front()
                     << ": tip exponent " << a.flow.tip_exponent << ", " << b.flow.tip_exponent
                     << "; Cp_max " << a.cp_max << ", " << b.cp_max);
  BOOST_TEST(b.flow.l.front() < -150.0);
  BOOST_TEST(std::fabs(b.flow.tip_exponent / a.flow.tip_exponent - 1.0) < 1e-4);
  BOOST_TEST(std::fabs(b.cp_max / a.cp_max - 1.0) < 1e-5);
  BOOST_TEST(a.cp_min > -0.01);
}

// The suite's default run: 30 and 20 deg (20 by continuation from 30) on the coarse grid.
BOOST_AUTO_TEST_CASE(suite_on_the_coarse_grid) {
  const auto table = slamsph::verification::testing::cases_dir().parent_path().parent_path() /
                     "reference_data" / "zhao_faltinsen_1993_similarity_peaks.csv";
  const SuiteResults r =
      run_similarity_suite(slamsph::verification::testing::cases_dir() / "similarity" /
                               "metrics_coarse.toml",
                           slamsph::verification::similarity::default_plan(table));
  slamsph::verification::testing::write_results(r);
  BOOST_TEST(slamsph::verification::testing::check_verdicts(r.verdicts, [](const Verdict&) { return true; }) > 0u);
}

BOOST_AUTO_TEST_SUITE_END()

// Acceptance (about a minute): the convergence ladder at 30, 20 and 10 deg.
BOOST_AUTO_TEST_SUITE(similarity_acceptance, *boost::unit_test::disabled())

// The five deadrises of the report on the coarse grid and the grid convergence at 30, 20 and 10
// deg (rough, coarse, reference and fine grids); the results are those `slamsph report similarity`
// renders. Every verdict is asserted.
BOOST_AUTO_TEST_CASE(suite_for_the_report) {
  const auto table = slamsph::verification::testing::cases_dir().parent_path().parent_path() /
                     "reference_data" / "zhao_faltinsen_1993_similarity_peaks.csv";
  const SuiteResults r = run_similarity_suite(
      slamsph::verification::testing::cases_dir() / "similarity" / "metrics.toml",
      slamsph::verification::similarity::acceptance_plan(table));
  slamsph::verification::testing::write_results(r);
  BOOST_TEST(slamsph::verification::testing::check_verdicts(r.verdicts, [](const Verdict&) { return true; }) > 0u);
}

BOOST_AUTO_TEST_SUITE_END()
