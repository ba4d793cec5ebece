// Constant-velocity wedge entry against Zhao & Faltinsen (1993)
// (verification/suites/zhao_faltinsen/, verification/cases/zhao_faltinsen/).
//
// Boost test suite `zhao_faltinsen` (ctest verification.zhao_faltinsen, the default run): the
// analysis steps on synthetic sensor data with known answers (the pooling, the force, the band
// means, the standard errors under ringing, the ladder's orders and trend, the work-precision
// interpolation), the similarity reference (the in-house solution judged, the tabulated peak beside
// it, a failed solve skipping what needs it), then the coarse variant (dx = 20 mm, every case, the
// plan's presets) judged against the "coarse.*" metrics, and the same runs again with an empty
// reference search path (the digitised cross-checks noted as not available, every check still
// judged against the in-house solution).
// Boost test suite `zhao_faltinsen_acceptance` (ctest verification.zhao_faltinsen_acceptance,
// label "acceptance", disabled unless named): each preset along the ladder delta/dx = 1, sqrt 2, 2
// of plan.toml judged against the "acceptance.*" metrics; it writes zhao_faltinsen.results.toml for `slamsph report
// zhao_faltinsen`.
//
// Environment: the suite's knobs (SLAMSPH_ZF_REUSE_RUNS, SLAMSPH_ZF_THREADS, SLAMSPH_ZF_PRESETS,
// SLAMSPH_ZF_DEADRISES, SLAMSPH_ZF_RESOLUTIONS, SLAMSPH_ZF_SUITE_NAME), read by
// apply_zhao_faltinsen_environment (zhao_faltinsen_suite.hpp).
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "solver/kernel.hpp"
#include "verification/metrics/convergence.hpp"
#include "verification/metrics/convergence_trend.hpp"
#include "verification/metrics/metric_book.hpp"
#include "verification/references/search_path.hpp"
#include "verification/suites/zhao_faltinsen/face_contact.hpp"
#include "verification/suites/zhao_faltinsen/judge.hpp"
#include "verification/suites/zhao_faltinsen/ladder.hpp"
#include "verification/suites/zhao_faltinsen/ladder_analysis.hpp"
#include "verification/suites/zhao_faltinsen/ladder_judge.hpp"
#include "verification/suites/zhao_faltinsen/notes.hpp"
#include "verification/suites/zhao_faltinsen/plan.hpp"
#include "verification/suites/zhao_faltinsen/similarity_reference.hpp"
#include "verification/suites/zhao_faltinsen/zhao_faltinsen_suite.hpp"
#include "verification/theory/wedge_theory.hpp"
#include "verification_test_support.hpp"

namespace tt = boost::test_tools;
namespace utf = boost::unit_test;
using namespace slamsph::verification;
using slamsph::verification::testing::cases_dir;
using slamsph::verification::testing::results_dir;

namespace {

ZhaoFaltinsenOptions options_for(const std::string& variant, std::vector<double> dx) {
  ZhaoFaltinsenOptions o;
  o.variant = variant;
  o.resolutions = std::move(dx);
  o.cases_dir = cases_dir() / "zhao_faltinsen";
  o.run_dir = results_dir() / "zhao_faltinsen_runs" / variant;
  o.figure_dir = results_dir();
  o.progress = &std::clog;
  apply_zhao_faltinsen_environment(o);
  return o;
}

const SuiteResults& coarse_results() {
  static const SuiteResults r = [] {
    SuiteResults x = run_zhao_faltinsen_suite(options_for("coarse", {}));
    testing::write_results(x);
    return x;
  }();
  return r;
}

bool starts_with(const std::string& s, const std::string& head) {
  return s.compare(0, head.size(), head) == 0;
}

// A synthetic run: sensors on a 30 deg face whose pressure is exactly p(zeta) = cp(zeta) 0.5 rho
// V^2 at every time (a perfect similarity flow), with full support below the spray root.
WedgeSensorData synthetic_run(double (*cp)(double), double root_zeta) {
  WedgeSensorData d;
  d.beta = degrees(30.0);
  d.V = 1.0;
  d.rho0 = 1000.0;
  for (int k = 0; k < 25; ++k) d.arc.push_back((k + 0.5) / 25.0 * 0.4145);
  d.pressure.resize(25);
  d.weight.resize(25);
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.132 * i / 200.0;
    d.time.push_back(t);
    d.body_z.push_back(-d.V * t);
    d.force_y.push_back(0.0);
    for (std::size_t k = 0; k < d.arc.size(); ++k) {
      const double zeta = t > 0 ? (-d.V * t + d.arc[k] * std::sin(d.beta)) / (d.V * t) : 1e9;
      const bool wet = zeta <= root_zeta;
      d.pressure[k].push_back(wet ? 500.0 * cp(zeta) : std::nan(""));
      d.weight[k].push_back(wet ? 0.5 : 0.05);
    }
  }
  return d;
}

double linear_cp(double zeta) { return 4.0 + 2.0 * zeta; }
double constant_cp(double) { return 5.0; }

}  // namespace

BOOST_AUTO_TEST_SUITE(zhao_faltinsen)

// ---- the analysis steps on data with known answers ---------------------------------------------

BOOST_AUTO_TEST_CASE(pooled_profile_of_a_similarity_flow_is_that_flow) {
  const WedgeSensorData d = synthetic_run(&linear_cp, 0.5);
  const std::vector<CpSample> s = similarity_samples(d, 0.5 * 0.132, 0.132);
  BOOST_TEST_REQUIRE(!s.empty());
  for (const CpSample& x : s) BOOST_TEST(x.zeta <= 0.5 + 1e-12);
  const CpProfile p = bin_by_zeta(s, -1.0, 2.0);
  BOOST_TEST_REQUIRE(p.zeta.size() > 40u);
  // A linear profile: the bin mean of Cp is Cp at the bin's mean zeta, exactly.
  for (std::size_t i = 0; i < p.zeta.size(); ++i)
    BOOST_TEST(p.cp[i] == linear_cp(p.zeta[i]), tt::tolerance(1e-12));
  const ProfilePeak pk = profile_peak(p);
  BOOST_TEST(pk.zeta <= 0.5);
  BOOST_TEST(pk.zeta >= 0.5 - kZetaBinWidth);
}

BOOST_AUTO_TEST_CASE(peak_is_searched_below_the_jet) {
  // A jet reading far above the profile beyond kPeakZetaMax does not become the peak.
  CpProfile p;
  p.zeta = {-0.5, 0.0, 0.4, 0.55, 0.7};
  p.cp = {4.0, 5.0, 6.5, 3.0, 11.0};
  p.count = {5, 5, 5, 5, 5};
  const ProfilePeak pk = profile_peak(p, kPeakZetaMax);
  BOOST_TEST(pk.cp == 6.5);
  BOOST_TEST(pk.zeta == 0.4);
  BOOST_TEST(profile_peak(p).cp == 11.0);
  BOOST_CHECK_THROW(profile_peak(p, -0.9), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(readings_below_the_weight_threshold_are_left_out) {
  WedgeSensorData d = synthetic_run(&constant_cp, 0.3);
  // Every wetted reading of sensor 3 gets a weight just under the threshold.
  for (double& w : d.weight[3])
    if (w > 0.3) w = kMinSensorWeight * 0.99;
  for (const CpSample& x : similarity_samples(d, 0.0, 1.0)) BOOST_TEST(x.sensor != 3);
  const CpProfile p = profile_at(d, 0.1);
  for (std::size_t i = 0; i < p.zeta.size(); ++i) BOOST_TEST(p.cp[i] == 5.0, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(face_contact_weight_is_the_mean_weight_of_the_lower_face) {
  WedgeSensorData d = synthetic_run(&constant_cp, 0.3);
  BOOST_TEST(mean_face_weight(d, 0.066, 0.132, kContactZetaLo, kContactZetaHi) == 0.5,
             tt::tolerance(1e-12));
  // Readings below the support threshold count too: that is what the check is for.
  for (auto& w : d.weight)
    for (double& x : w) x = 0.1;
  BOOST_TEST(mean_face_weight(d, 0.066, 0.132, kContactZetaLo, kContactZetaHi) == 0.1,
             tt::tolerance(1e-12));
  BOOST_TEST(std::isnan(mean_face_weight(d, 0.2, 0.3, kContactZetaLo, kContactZetaHi)));
}

BOOST_AUTO_TEST_CASE(force_coefficient_is_the_integral_over_tan_beta) {
  const double beta = degrees(30.0);
  // Constant Cp = 5 from the keel to zeta = 0.5: (1/tan b) 5 * 1.5, the first point held to -1.
  const std::vector<double> z = {-0.9, -0.5, 0.0, 0.5, 0.9};
  const std::vector<double> c = {5.0, 5.0, 5.0, 5.0, 5.0};
  BOOST_TEST(force_coefficient(z, c, beta, 0.5) == 7.5 / std::tan(beta), tt::tolerance(1e-12));
  BOOST_TEST(force_coefficient(z, c, beta) == 9.5 / std::tan(beta), tt::tolerance(1e-12));
  BOOST_TEST(force_coefficient({}, {}, beta) == 0.0);
  // The trapezoidal rule integrates a linear profile exactly: int_{-1}^{0.5} (4 + 2 z) dz = 5.25
  // (from the first point at -1).
  const std::vector<double> zl = {-1.0, -0.25, 0.5};
  const std::vector<double> cl = {linear_cp(-1.0), linear_cp(-0.25), linear_cp(0.5)};
  BOOST_TEST(force_coefficient(zl, cl, beta) == 5.25 / std::tan(beta), tt::tolerance(1e-12));
  // Wagner's Cp, sampled densely, gives back Wagner's closed-form force (the singular end is an
  // integrable 1/sqrt, so a fine rule comes within a fraction of a per cent).
  std::vector<double> zw, cw;
  const double zeta_c = zeta_from_xi(1.0);
  for (int i = 0; i < 200000; ++i) {
    const double zz = -1.0 + (zeta_c + 1.0) * i / 200000.0;
    zw.push_back(zz);
    cw.push_back(wagner_cp(beta, zz));
  }
  BOOST_TEST(force_coefficient(zw, cw, beta) == wagner_force_coefficient(beta),
             tt::tolerance(0.01));
}

BOOST_AUTO_TEST_CASE(collapse_is_zero_for_one_curve_and_measures_a_spread) {
  const WedgeSensorData d = synthetic_run(&linear_cp, 0.4);
  std::vector<CpProfile> ps = {profile_at(d, 0.066), profile_at(d, 0.092), profile_at(d, 0.119)};
  BOOST_TEST(collapse_spread(ps, 0.4) == 0.0, tt::tolerance(1e-12));
  // Scale one profile by 1.1 and another by 0.9: the spread is the rms of (+-0.1, 0) over the mean.
  for (double& c : ps[0].cp) c *= 1.1;
  for (double& c : ps[2].cp) c *= 0.9;
  BOOST_TEST(collapse_spread(ps, 0.4) == std::sqrt(0.02 / 3.0), tt::tolerance(1e-9));
  BOOST_TEST(std::isnan(collapse_spread({ps[0]}, 0.4)));
}

BOOST_AUTO_TEST_CASE(bin_spread_is_the_standard_error_of_the_sub_window_means) {
  // Samples in the bin [0.4, 0.425) over t in [0, 1], ten sub-windows of 0.1: Cp = 6 + a in the
  // even sub-windows and 6 - a in the odd ones (three samples each); a sample outside the bin and
  // one outside the time window are ignored.
  const double a = 0.5;
  std::vector<CpSample> s;
  for (int w = 0; w < 10; ++w)
    for (int j = 0; j < 3; ++j)
      s.push_back({0.1 * w + 0.02 + 0.03 * j, 0.41, (w % 2 == 0) ? 6.0 + a : 6.0 - a, 0.5, 0});
  s.push_back({0.55, 0.3, 100.0, 0.5, 0});
  s.push_back({1.5, 0.41, 100.0, 0.5, 0});
  const BinSpread b = bin_spread_over_time(s, 0.412, 0.0, 1.0, 10);
  BOOST_TEST(b.count == 10);
  BOOST_TEST(b.mean == 6.0, tt::tolerance(1e-12));
  BOOST_TEST(b.min == 6.0 - a, tt::tolerance(1e-12));
  BOOST_TEST(b.max == 6.0 + a, tt::tolerance(1e-12));
  // Ten means at +-a: sample variance 10 a^2 / 9, standard error sqrt(10 a^2 / 9) / sqrt(10).
  BOOST_TEST(b.std_error == a / 3.0, tt::tolerance(1e-12));
  // The same value in every sub-window: no spread; sub-windows without a sample do not count.
  std::vector<CpSample> c;
  for (int w = 0; w < 10; w += 2) c.push_back({0.1 * w + 0.05, 0.41, 7.0, 0.5, 0});
  const BinSpread e = bin_spread_over_time(c, 0.41, 0.0, 1.0, 10);
  BOOST_TEST(e.count == 5);
  BOOST_TEST(e.std_error == 0.0);
  BOOST_TEST(std::isnan(bin_spread_over_time(c, 0.41, 0.0, 1.0, 1).std_error));
  BOOST_CHECK_THROW(bin_spread_over_time(c, 0.41, 1.0, 0.0, 10), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(pooled_peak_needs_readings_in_enough_sub_windows) {
  // Three bins over t in [0, 1] (ten sub-windows of 0.1): [0.4, 0.425) at Cp 6 in every
  // sub-window, [0.3, 0.325) at Cp 5 in every one, and [0.5, 0.525) at Cp 9, seen in the first
  // sub-window only (a transient the sensors pass through). The largest bin, 9, has no standard
  // error and is not the peak; 6 is. With the transient seen in three sub-windows (the fewest
  // kMinPeakWindows allows) it is the peak.
  std::vector<CpSample> s;
  for (int w = 0; w < 10; ++w)
    for (int j = 0; j < 3; ++j) {
      s.push_back({0.1 * w + 0.02 + 0.03 * j, 0.41, 6.0, 0.5, 0});
      s.push_back({0.1 * w + 0.02 + 0.03 * j, 0.31, 5.0, 0.5, 0});
    }
  for (int j = 0; j < 3; ++j) s.push_back({0.02 + 0.03 * j, 0.51, 9.0, 0.5, 0});
  const CpProfile p = bin_by_zeta(s, -1.0, 2.0);
  BOOST_TEST_REQUIRE(p.zeta.size() == 3u);
  BOOST_TEST(profile_peak(p).cp == 9.0);
  const ProfilePeak pk = pooled_peak(p, s, 0.0, 1.0);
  BOOST_TEST(pk.cp == 6.0);
  BOOST_TEST(pk.zeta == 0.41, tt::tolerance(1e-12));
  for (int w = 1; w < kMinPeakWindows; ++w) s.push_back({0.1 * w + 0.05, 0.51, 9.0, 0.5, 0});
  const CpProfile q = bin_by_zeta(s, -1.0, 2.0);
  BOOST_TEST(pooled_peak(q, s, 0.0, 1.0).cp == 9.0);
  // Below zeta_hi only, and nothing qualifies: an error, not a peak.
  BOOST_TEST(pooled_peak(q, s, 0.0, 1.0, kSpreadWindows, kMinPeakWindows, 0.35).cp == 5.0);
  BOOST_CHECK_THROW(pooled_peak(q, s, 0.0, 1.0, kSpreadWindows, 11), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(band_mean_is_the_mean_of_the_interpolant) {
  // A linear profile: the band mean is the value at the band's middle, wherever the points lie.
  CpProfile p;
  for (double z : {-0.95, -0.6, -0.1, 0.07, 0.33, 0.58}) {
    p.zeta.push_back(z);
    p.cp.push_back(linear_cp(z));
    p.count.push_back(5);
  }
  BOOST_TEST(band_mean(p, -0.9, 0.0) == linear_cp(-0.45), tt::tolerance(1e-12));
  BOOST_TEST(band_mean(p, 0.0, 0.3) == linear_cp(0.15), tt::tolerance(1e-12));
  // Beyond the last point the profile is held: over [0.58, 0.78] the mean is Cp(0.58).
  BOOST_TEST(band_mean(p, 0.58, 0.78) == linear_cp(0.58), tt::tolerance(1e-12));
  BOOST_TEST(std::isnan(band_mean(CpProfile{}, 0.0, 0.3)));
}

BOOST_AUTO_TEST_CASE(band_and_peak_bands_widen_by_the_measured_ringing) {
  // Synthetic ringing: over ten sub-windows of [0, 1] the whole profile reads 5 + a and 5 - a in
  // turn (four readings per bin); the band mean of each sub-window is 5 +- a, so the standard
  // error of the pooled band mean is sqrt(10 a^2 / 9) / sqrt(10) = a / 3, as for a single bin.
  const double a = 0.6;
  std::vector<CpSample> s;
  for (int w = 0; w < 10; ++w)
    for (int j = 0; j < 4; ++j)
      for (int b = 0; b < 40; ++b)
        s.push_back({0.1 * w + 0.01 + 0.02 * j, -1.0 + 0.025 * (b + 0.5),
                     (w % 2 == 0) ? 5.0 + a : 5.0 - a, 0.5, 0});
  const BinSpread band = functional_spread_over_time(
      s, 0.0, 1.0, 10, [](const CpProfile& p) { return band_mean(p, -1.0, 0.0); });
  BOOST_TEST(band.count == 10);
  BOOST_TEST(band.mean == 5.0, tt::tolerance(1e-12));
  BOOST_TEST(band.std_error == a / 3.0, tt::tolerance(1e-12));
  // The peak's band: |Cp - ref| <= 5 % ref + 2 SE. A pooled peak 6.3 against 7.0 with SE a / 3:
  // (0.7 - 2 a / 3) / 7 = 0.0429 beyond 2 SE (inside 5 %); without the measured SE, 0.1 (outside).
  const double se = bin_spread_over_time(s, -0.5, 0.0, 1.0, 10).std_error;
  BOOST_TEST(se == a / 3.0, tt::tolerance(1e-12));
  BOOST_TEST(slamsph::verification::zhao_faltinsen::peak_error_beyond_2se(6.3, 7.0, se) == (0.7 - 2.0 * a / 3.0) / 7.0,
             tt::tolerance(1e-12));
  BOOST_TEST(slamsph::verification::zhao_faltinsen::peak_error_beyond_2se(6.3, 7.0, std::nan("")) == 0.1,
             tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(a_ladder_with_a_known_order_gives_that_order) {
  // e = C dx^p along dx = 19, 13.5, 9.52 mm: the ratio-2 pair gives p exactly, and so does the
  // least-squares fit; the finest step's partner is the coarsest (19 / 9.52 = 1.996).
  const std::vector<double> dx = {0.019, 0.0135, 0.00952};
  for (double p : {0.5, 1.0, 2.0}) {
    std::vector<double> e;
    for (double h : dx) e.push_back(3.0 * std::pow(h, p));
    BOOST_TEST(pair_observed_order(dx[0], e[0], dx[2], e[2]) == p, tt::tolerance(1e-12));
    BOOST_TEST(fit_observed_order(dx, e).order == p, tt::tolerance(1e-9));
  }
  BOOST_TEST(slamsph::verification::zhao_faltinsen::ratio_two_partner(dx).value() == 0u);
  BOOST_TEST(!slamsph::verification::zhao_faltinsen::ratio_two_partner({0.010, 0.008, 0.006}).has_value());
  BOOST_TEST(std::isnan(pair_observed_order(dx[0], 0.0, dx[2], 0.1)));
  // An error that grows when refined has a negative order.
  BOOST_TEST(pair_observed_order(0.02, 0.1, 0.01, 0.2) == -1.0, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(trend_counts_only_reversals_beyond_two_standard_errors) {
  // Values rising 10, 11, 12 with a reversal of 1.0 in the middle step: with standard errors
  // 0.36 (2 sqrt(2) 0.36 = 1.018 > 1.0) it is not counted; with 0.35 (0.990 < 1.0) it is.
  const std::vector<double> f = {10.0, 11.5, 10.5, 12.0};
  BOOST_TEST(steps_against_trend(f, {0.36, 0.36, 0.36, 0.36}).empty());
  const std::vector<int> against = steps_against_trend(f, {0.35, 0.35, 0.35, 0.35});
  BOOST_TEST_REQUIRE(against.size() == 1u);
  BOOST_TEST(against[0] == 1);
  BOOST_TEST(steps_against_trend({12.0, 11.0, 10.0}, {}).empty());  // monotone falling
  BOOST_TEST(steps_against_trend({1.0, 2.0, 1.0}, {}).size() == 2u);  // no trend: both count
  BOOST_CHECK_THROW(steps_against_trend({1.0, 2.0}, {0.1}), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(cost_to_reach_interpolates_in_log_log) {
  // e = 0.4 (w / 10)^-0.5 at w = 10, 40, 160 s: e = 0.4, 0.2, 0.1. 10 % is reached at 160 s, 5 %
  // never; 0.25 lies between the first two: w = 10 (0.4 / 0.25)^2 = 25.6 s.
  const std::vector<double> w = {10.0, 40.0, 160.0}, e = {0.4, 0.2, 0.1};
  BOOST_TEST(cost_to_reach(w, e, 0.10).value() == 160.0, tt::tolerance(1e-12));
  BOOST_TEST(cost_to_reach(w, e, 0.25).value() == 25.6, tt::tolerance(1e-12));
  BOOST_TEST(!cost_to_reach(w, e, 0.05).has_value());
  BOOST_TEST(cost_to_reach(w, e, 0.5).value() == 10.0);  // already at the first step
}

BOOST_AUTO_TEST_CASE(ladder_spacing_is_the_jet_root_thickness_per_step) {
  namespace zf = slamsph::verification::zhao_faltinsen;
  // delta(T) = V T tan(b) / 4 with T = B tan(b) / (pi V): B tan^2(b) / (4 pi), independent of V.
  for (double deg : {20.0, 30.0, 35.6, 15.0}) {
    const double b = degrees(deg), B = 0.718;
    const double T = zf::similarity_window(B, b, 1.0);
    BOOST_TEST(zf::jet_root_thickness(2.0, T / 2.0, b) == B * std::tan(b) * std::tan(b) / (4.0 * pi),
               tt::tolerance(1e-12));
  }
  // 30 deg: delta(T) = 0.718 / (12 pi) = 19.05 mm; 20 deg: 7.569 mm (README, "Resolution ladder").
  BOOST_TEST(zf::ladder_spacing(0.718, degrees(30.0), 1.0, 2.0) == 9.52e-3);
  BOOST_TEST(zf::ladder_spacing(0.718, degrees(30.0), 1.0, 1.0) == 19e-3);
  BOOST_TEST(zf::ladder_spacing(0.718, degrees(20.0), 1.0, 2.0) == 3.78e-3);
  // 15 deg: delta(T) = 0.718 tan^2(15 deg) / (4 pi) = 4.102 mm, so 4.1, 2.9 and 2.05 mm (plan.toml).
  BOOST_TEST(zf::ladder_spacing(0.718, degrees(15.0), 1.0, 1.0) == 4.1e-3);
  BOOST_TEST(zf::ladder_spacing(0.718, degrees(15.0), 1.0, std::sqrt(2.0)) == 2.9e-3);
  BOOST_TEST(zf::ladder_spacing(0.718, degrees(15.0), 1.0, 2.0) == 2.05e-3);
  // The plan: a factor of 2 in spacing end to end, the thesis preset with no override, the
  // default the thesis preset.
  const zf::PlanFile plan = zf::read_plan_file(cases_dir() / "zhao_faltinsen" / "plan.toml");
  BOOST_TEST(plan.ladder.delta_over_dx.back() / plan.ladder.delta_over_dx.front() == 2.0,
             tt::tolerance(1e-12));
  // The fine ladder: the same factor of 2 end to end, its coarsest step the acceptance's finest,
  // so the 20 deg spacings are 3.78, 2.68 and 1.89 mm (delta(T) = 7.57 mm over 2, 2 sqrt 2, 4).
  BOOST_TEST(plan.fine_ladder.delta_over_dx.back() / plan.fine_ladder.delta_over_dx.front() == 2.0,
             tt::tolerance(1e-12));
  BOOST_TEST(plan.fine_ladder.delta_over_dx.front() == plan.ladder.delta_over_dx.back());
  const std::vector<double> fine20 = {3.78e-3, 2.68e-3, 1.89e-3};
  for (std::size_t k = 0; k < fine20.size(); ++k)
    BOOST_TEST(zf::ladder_spacing(0.718, degrees(20.0), 1.0, plan.fine_ladder.delta_over_dx[k]) ==
               fine20[k]);
  BOOST_TEST(plan.coarse_deadrises == (std::vector<double>{30.0, 20.0, 35.6, 15.0}),
             tt::per_element());
  BOOST_TEST(plan.ladder.deadrises == plan.coarse_deadrises, tt::per_element());
  BOOST_TEST(zf::find_preset(plan, "thesis").overrides.empty());
  BOOST_TEST(plan.default_presets == std::vector<std::string>{"thesis"}, tt::per_element());
  BOOST_CHECK_THROW(zf::find_preset(plan, "no_such_preset"), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(fine_ladder_plans_30_and_20_deg_one_octave_finer_with_every_preset) {
  namespace zf = slamsph::verification::zhao_faltinsen;
  ZhaoFaltinsenOptions o;
  o.cases_dir = cases_dir() / "zhao_faltinsen";
  o.run_dir = results_dir() / "zhao_faltinsen_runs" / "acceptance";
  o.fine_ladder = true;
  const zf::Plan plan = zf::plan_suite(o);
  BOOST_TEST(plan.suite == "zhao_faltinsen_fine");
  BOOST_TEST_REQUIRE(plan.cases.size() == 2u);
  BOOST_TEST(plan.cases[0]->name == "deadrise_30");
  BOOST_TEST(plan.cases[1]->name == "deadrise_20");
  std::vector<std::string> presets;
  for (const zf::SchemePreset* p : plan.presets) presets.push_back(p->name);
  BOOST_TEST(presets == (std::vector<std::string>{"thesis", "riemann", "delta_plus"}),
             tt::per_element());
  // The spacings of the run files the fine ladders were judged from, and delta/dx within the
  // rounding of a spacing to 3 digits in mm (at most 0.5e-3 of 1.89 mm, 0.27 %).
  const std::vector<zf::PlannedStep> s30 = zf::planned_steps(plan, *plan.cases[0]);
  const std::vector<zf::PlannedStep> s20 = zf::planned_steps(plan, *plan.cases[1]);
  const std::vector<double> dx30 = {9.52e-3, 6.73e-3, 4.76e-3}, dx20 = {3.78e-3, 2.68e-3, 1.89e-3};
  const std::vector<double> ratio = {2.0, 2.0 * std::sqrt(2.0), 4.0};
  BOOST_TEST_REQUIRE(s30.size() == 3u);
  BOOST_TEST_REQUIRE(s20.size() == 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    BOOST_TEST(s30[k].dx == dx30[k]);
    BOOST_TEST(s20[k].dx == dx20[k]);
    BOOST_TEST(s30[k].delta_over_dx == ratio[k], tt::tolerance(3e-3));
    BOOST_TEST(s20[k].delta_over_dx == ratio[k], tt::tolerance(3e-3));
  }
  // Named deadrises and presets still narrow it; the fine ladder is the acceptance's alone.
  o.deadrises = {20.0};
  o.presets = {"delta_plus"};
  const zf::Plan narrowed = zf::plan_suite(o);
  BOOST_TEST(narrowed.cases.size() == 1u);
  BOOST_TEST(narrowed.presets.size() == 1u);
  o.variant = "coarse";
  BOOST_CHECK_THROW(zf::plan_suite(o), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(one_sided_weight_is_the_kernel_integral_over_the_half_plane) {
  using slamsph::KernelType;
  using slamsph::verification::zhao_faltinsen::gap_for_weight;
  using slamsph::verification::zhao_faltinsen::one_sided_weight;
  for (KernelType k : {KernelType::Quintic, KernelType::CubicSpline, KernelType::WendlandC2,
                       KernelType::Gaussian}) {
    const double r = slamsph::default_h_over_dx(k);
    // Half of the kernel's mass with the fluid's edge on the face; all of it with the face a
    // support radius inside the fluid (the Gaussian, truncated at 3h, misses e^-9 of it).
    const double mass = k == KernelType::Gaussian ? 1.0 - std::exp(-9.0) : 1.0;
    BOOST_TEST(one_sided_weight(k, r, 0.0) == 0.5 * mass, tt::tolerance(1e-6));
    BOOST_TEST(one_sided_weight(k, r, -slamsph::support_factor(k) * r) == mass,
               tt::tolerance(1e-6));
    BOOST_TEST(gap_for_weight(k, r, one_sided_weight(k, r, 0.7)) == 0.7, tt::tolerance(1e-6));
  }
  // The quintic at h = 1.33 dx, dx/2 and dx off the face: 0.30 and 0.14 (the contact tolerance's
  // reason in metrics.toml); nested Simpson rules of 400 panels give 0.298634 and 0.143598. A face
  // beyond the support has weight 0.
  BOOST_TEST(one_sided_weight(KernelType::Quintic, 1.33, 0.5) == 0.298634, tt::tolerance(1e-4));
  BOOST_TEST(one_sided_weight(KernelType::Quintic, 1.33, 1.0) == 0.143598, tt::tolerance(1e-4));
  BOOST_TEST(one_sided_weight(KernelType::Quintic, 1.33, 4.0) == 0.0);
  BOOST_TEST(gap_for_weight(KernelType::Quintic, 1.33, 0.6) == 0.0);
}

BOOST_AUTO_TEST_CASE(a_low_face_weight_reads_as_the_gap_of_the_runs_kernel) {
  namespace zf = slamsph::verification::zhao_faltinsen;
  // A run whose lower face reads the weight of the quintic at h = 1.33 dx with the fluid's edge
  // 0.8 dx off the face: the note says so, in dx and in mm (dx = 10 mm), with the kernel named.
  zf::CaseResult cr;
  cr.c = &zhao_faltinsen_cases().front();
  cr.phys.kernel = slamsph::KernelType::Quintic;
  cr.phys.h_over_dx = 1.33;
  zf::RunMeasure m;
  m.dx = 0.01;
  m.label = "10mm";
  m.run.completed = true;
  m.contact = zf::one_sided_weight(slamsph::KernelType::Quintic, 1.33, 0.8);
  cr.runs.push_back(m);
  m.label = "8mm";
  m.contact = 0.31;  // in contact to within half a spacing: no note
  cr.runs.push_back(m);
  const std::vector<std::string> notes = zf::odd_run_notes({cr});
  BOOST_TEST_REQUIRE(notes.size() == 1u);
  BOOST_TEST(notes[0].find("deadrise_30 at dx = 10mm: the fluid is off the wedge face") !=
             std::string::npos);
  BOOST_TEST(notes[0].find("about 0.8 dx = 8 mm off the face") != std::string::npos, notes[0]);
  BOOST_TEST(notes[0].find("quintic kernel, h = 1.33 dx") != std::string::npos, notes[0]);
}

BOOST_AUTO_TEST_CASE(environment_narrows_the_acceptance_sweep_only) {
  // The variables as the test run found them, put back at the end.
  std::vector<std::pair<const char*, std::optional<std::string>>> saved;
  for (const char* name : {"SLAMSPH_ZF_REUSE_RUNS", "SLAMSPH_ZF_THREADS", "SLAMSPH_ZF_DEADRISES",
                           "SLAMSPH_ZF_RESOLUTIONS", "SLAMSPH_ZF_PRESETS"}) {
    const char* v = std::getenv(name);
    saved.emplace_back(name, v ? std::optional<std::string>(v) : std::nullopt);
  }
  ::setenv("SLAMSPH_ZF_REUSE_RUNS", "1", 1);
  ::setenv("SLAMSPH_ZF_THREADS", "3", 1);
  ::setenv("SLAMSPH_ZF_DEADRISES", "30", 1);
  ::setenv("SLAMSPH_ZF_RESOLUTIONS", "0.01,0.008", 1);
  ::setenv("SLAMSPH_ZF_PRESETS", "thesis,riemann", 1);
  ZhaoFaltinsenOptions a;
  apply_zhao_faltinsen_environment(a);
  ZhaoFaltinsenOptions c;
  c.variant = "coarse";
  apply_zhao_faltinsen_environment(c);
  for (const auto& [name, value] : saved)
    value ? ::setenv(name, value->c_str(), 1) : ::unsetenv(name);
  BOOST_TEST(a.reuse_runs);
  BOOST_TEST(a.threads == 3);
  BOOST_TEST(a.narrowed);
  BOOST_TEST(a.deadrises == std::vector<double>{30.0}, tt::per_element());
  BOOST_TEST(a.resolutions == (std::vector<double>{0.01, 0.008}), tt::per_element());
  BOOST_TEST(c.reuse_runs);
  BOOST_TEST(!c.narrowed);
  BOOST_TEST(c.deadrises.empty());  // the plan's coarse deadrises
  BOOST_TEST(c.resolutions.empty());  // the plan's coarse spacing
  for (const ZhaoFaltinsenOptions* o : {&a, &c})
    BOOST_TEST(o->presets == (std::vector<std::string>{"thesis", "riemann"}), tt::per_element());
}

// ---- the similarity reference ------------------------------------------------------------------

namespace zf = slamsph::verification::zhao_faltinsen;

const zf::Plan& coarse_plan() {
  static const zf::Plan p = zf::plan_suite(options_for("coarse", {}));
  return p;
}

const ZhaoFaltinsenCase& zf_case(const std::string& name) {
  for (const ZhaoFaltinsenCase& c : zhao_faltinsen_cases())
    if (c.name == name) return c;
  throw std::invalid_argument(name);
}

// The judged peak is the in-house solution's; the tabulated one is only beside it, and the two
// agree to the similarity solver's verified 0.5 % and 0.01 in zeta (issue 15, reports/similarity.md).
BOOST_AUTO_TEST_CASE(the_judged_reference_is_the_in_house_solution) {
  zf::ReferenceNotes notes;
  const auto table = zf::load_peak_table(coarse_plan(), notes);
  const zf::CaseResult cr =
      zf::case_with_references(zf_case("deadrise_30"), table, coarse_plan(), notes);
  const SimilaritySolution s = zf::cached_similarity_solution(30.0);
  BOOST_TEST_REQUIRE(cr.own_curve());
  BOOST_TEST(*cr.ref_cp == s.cp_max);
  BOOST_TEST(*cr.ref_zeta == s.zeta_max);
  BOOST_TEST(cr.reference_force() == s.force_coefficient);
  BOOST_TEST_REQUIRE(cr.cross.table_cp.has_value());
  BOOST_TEST(*cr.cross.table_cp == 6.927);  // reference_data/, Zhao & Faltinsen (1993)
  BOOST_TEST(std::fabs(*cr.ref_cp / *cr.cross.table_cp - 1.0) <= 0.005);
  BOOST_TEST(std::fabs(*cr.ref_zeta - *cr.cross.table_zeta) <= 0.01);
  // The compared window ends in the jet, past the peak.
  BOOST_TEST(cr.zeta_cut > *cr.ref_zeta);
}

// A deadrise the solver fails at has no reference: the checks that need one are skipped with the
// solver's reason, not judged against the tabulated peak or a digitised curve.
BOOST_AUTO_TEST_CASE(a_failed_similarity_solve_skips_what_needs_it) {
  zf::ReferenceNotes notes;
  const auto table = zf::load_peak_table(coarse_plan(), notes);
  const auto fails = [](double) -> SimilaritySolution {
    throw std::runtime_error("Newton's method did not converge");
  };
  zf::CaseResult cr =
      zf::case_with_references(zf_case("deadrise_30"), table, coarse_plan(), notes, fails);
  BOOST_TEST(!cr.own_curve());
  BOOST_TEST(!cr.ref_cp.has_value());
  BOOST_TEST(cr.cross.table_cp.has_value());  // still there, and still not used
  BOOST_TEST(cr.curve_missing.find("did not converge") != std::string::npos);
  BOOST_TEST(std::isnan(cr.reference_force()));
  cr.phys.beta = degrees(30.0);  // what the metrics without a reference need of the case
  cr.phys.c0 = 20.0;
  zf::RunMeasure m;
  m.label = "20mm";
  m.run.completed = true;
  cr.runs.push_back(m);
  suites::MetricBook book(cases_dir() / "zhao_faltinsen" / "metrics.toml", "coarse");
  zf::judge_cases(book, {cr}, "coarse");
  const std::string name = "coarse.deadrise_30.dx_20mm.cp_max_rel_error";
  const std::vector<Verdict> verdicts = book.finish();
  BOOST_TEST(testing::find_verdict(verdicts, name) == nullptr);
  bool skipped = false;
  for (const std::string& k : book.skipped())
    skipped = skipped || (k.find(name) == 0 && k.find("did not converge") != std::string::npos);
  BOOST_TEST(skipped);
}

// ---- the coarse variant (dx = 20 mm) ----------------------------------------------------------

BOOST_AUTO_TEST_CASE(coarse_every_metric_of_the_variant_is_judged) {
  const SuiteResults& r = coarse_results();
  std::size_t expected = 0;
  for (const std::string& name :
       load_case_metrics(cases_dir() / "zhao_faltinsen" / "metrics.toml").order)
    expected += starts_with(name, "coarse.");
  std::size_t judged = 0;
  for (const Verdict& v : r.verdicts) {
    BOOST_TEST(v.case_name != "(not computed)", v.metric << ": " << v.detail);
    judged += starts_with(v.metric, "coarse.");
  }
  // Every coarse metric is judged unless the similarity solver failed for a deadrise (then the
  // metrics against it are skipped, with the reason in the notes).
  bool solve_failed = false;
  for (const std::string& n : r.notes)
    solve_failed = solve_failed || n.find("similarity solution failed") != std::string::npos;
  // Every preset is judged against the same metrics.
  ZhaoFaltinsenOptions o = options_for("coarse", {});
  const std::size_t presets =
      o.presets.empty()
          ? slamsph::verification::zhao_faltinsen::read_plan_file(cases_dir() / "zhao_faltinsen" / "plan.toml")
                .default_presets.size()
          : o.presets.size();
  if (!solve_failed) BOOST_TEST(judged == expected * presets);
  BOOST_TEST(judged > 0u);
}

BOOST_AUTO_TEST_CASE(coarse_verdicts_pass) {
  const std::size_t n =
      testing::check_verdicts(coarse_results().verdicts, [](const Verdict&) { return true; });
  BOOST_TEST(n > 0u);
}

BOOST_AUTO_TEST_CASE(coarse_report_has_its_figures_and_tables) {
  const SuiteResults& r = coarse_results();
  std::vector<std::string> names;
  for (const Figure& f : r.figures) names.push_back(f.name);
  for (const char* want : {"cp_deadrise_30", "collapse_deadrise_30", "force_deadrise_30",
                           "pressure_field_deadrise_30", "cp_deadrise_20", "cp_deadrise_35_6",
                           "cp_deadrise_15"})
    BOOST_TEST((std::find(names.begin(), names.end(), want) != names.end()), want);
  BOOST_TEST(r.tables.size() >= 2u);
}

// Without the digitised curves: the note names the file and where it looked, and since they are a
// cross-check only, every check is still judged against the in-house similarity solution. Reuses
// the coarse runs.
BOOST_AUTO_TEST_CASE(missing_digitised_curves_leave_every_check_judged) {
  const SuiteResults& with = coarse_results();
  ZhaoFaltinsenOptions o = options_for("coarse", {});
  o.reuse_runs = true;
  o.figure_dir.clear();
  o.progress = nullptr;
  ReferenceSearchPath only_project;
  only_project.set_project_dir(ReferenceSearchPath::default_project_reference_dir());
  o.references = only_project;
  o.suite_name = "zhao_faltinsen_coarse_no_curves";
  const SuiteResults r = run_zhao_faltinsen_suite(o);
  bool noted = false;
  for (const std::string& n : r.notes)
    noted =
        noted || (n.find("reference not available: zhao_faltinsen_1993_similarity_cp_30deg.csv") !=
                      std::string::npos &&
                  n.find("looked in") != std::string::npos && n.find("cross-check") != std::string::npos);
  BOOST_TEST(noted);
  for (const Verdict& v : r.verdicts)
    BOOST_TEST(v.case_name != "(not computed)", v.metric << ": " << v.detail);
  // The same verdicts, with the same values, as with the curves on the search path.
  BOOST_TEST_REQUIRE(r.verdicts.size() == with.verdicts.size());
  for (std::size_t i = 0; i < r.verdicts.size(); ++i) {
    BOOST_TEST(r.verdicts[i].metric == with.verdicts[i].metric);
    BOOST_TEST(r.verdicts[i].value == with.verdicts[i].value, r.verdicts[i].metric);
  }
  BOOST_TEST(testing::find_verdict(r.verdicts, "coarse.deadrise_30.dx_20mm.cp_max_rel_error") !=
             nullptr);
  BOOST_TEST(testing::find_verdict(r.verdicts, "coarse.deadrise_15.dx_20mm.cp_max_rel_error") !=
             nullptr);
}

BOOST_AUTO_TEST_SUITE_END()

// ---- the acceptance ladder (delta/dx = 1, sqrt 2, 2): label "acceptance", run only when named -

BOOST_AUTO_TEST_SUITE(zhao_faltinsen_acceptance, *utf::disabled())

BOOST_AUTO_TEST_CASE(sweep) {
  // The ladder is the plan's (plan.toml), stated once. A narrowed sweep (SLAMSPH_ZF_DEADRISES /
  // SLAMSPH_ZF_RESOLUTIONS) judges only what it ran.
  const SuiteResults r = run_zhao_faltinsen_suite(options_for("acceptance", {}));
  testing::write_results(r);
  for (const Verdict& v : r.verdicts)
    BOOST_TEST(v.case_name != "(not computed)", v.metric << ": " << v.detail);
  testing::check_verdicts(r.verdicts, [](const Verdict&) { return true; });
}

BOOST_AUTO_TEST_SUITE_END()

// ---- the fine acceptance (delta/dx = 2, 2 sqrt 2, 4 at 30 and 20 deg): label "acceptance" -----

BOOST_AUTO_TEST_SUITE(zhao_faltinsen_fine_acceptance, *utf::disabled())

BOOST_AUTO_TEST_CASE(sweep) {
  // plan.toml's [fine_ladder]: its deadrises and every preset, the acceptance's metrics. The runs
  // go where the acceptance's go, so the steps the two ladders share (delta/dx = 2) are one run.
  ZhaoFaltinsenOptions o = options_for("acceptance", {});
  o.fine_ladder = true;
  const SuiteResults r = run_zhao_faltinsen_suite(o);
  testing::write_results(r);
  for (const Verdict& v : r.verdicts)
    BOOST_TEST(v.case_name != "(not computed)", v.metric << ": " << v.detail);
  testing::check_verdicts(r.verdicts, [](const Verdict&) { return true; });
}

BOOST_AUTO_TEST_SUITE_END()
