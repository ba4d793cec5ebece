// Kernel normalisation suite (verification/suites/kernels/) against
// verification/cases/kernels/metrics.toml: every verdict must pass, per kernel; and two values
// checked here directly, with the tolerances of the same metrics file.
#include <boost/test/data/monomorphic.hpp>
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "solver/kernel.hpp"
#include "verification/metrics/metric_book.hpp"
#include "verification/suites/kernels/kernel_suite.hpp"
#include "verification_test_support.hpp"

namespace bdata = boost::unit_test::data;
namespace tt = boost::test_tools;
using namespace slamsph;
using namespace slamsph::verification;
using slamsph::verification::testing::cases_dir;

namespace {

const std::vector<std::string> kKernels = {"quintic", "cubic", "wendland_c2", "gaussian"};

std::filesystem::path metrics_file() { return cases_dir() / "kernels" / "metrics.toml"; }

// The suite runs once per process; its results file is written when it first runs.
const SuiteResults& results() {
  static const SuiteResults r = [] {
    SuiteResults x = run_kernel_suite(metrics_file());
    testing::write_results(x);
    return x;
  }();
  return r;
}

// int_0^R q w(q) dq of each kernel's shape w, by hand from its polynomial (Beta integrals
// int_0^k q (k - q)^n dq = k^{n+2} / ((n+1)(n+2)), int_0^k q^2 (k - q)^n dq = 2 k^{n+3} / ((n+1)(n+2)(n+3))):
//   quintic (3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5:  (3^7 - 6 2^7 + 15) / 42 = 1434 / 42
//   cubic   (2-q)^3 / 4 - (1-q)^3:            (2^5 / 4 - 1) / 20 = 7 / 20
//   Wendland C2 (2-q)^4 (1 + 2q) / 16:        (2^6 / 30 + 2 * 2 * 2^7 / 210) / 16 = 2 / 7
//   Gaussian exp(-q^2), untruncated:          1 / 2
double radial_moment_by_hand(const std::string& k) {
  if (k == "quintic") return (std::pow(3.0, 7) - 6.0 * std::pow(2.0, 7) + 15.0) / 42.0;
  if (k == "cubic") return (std::pow(2.0, 5) / 4.0 - 1.0) / 20.0;
  if (k == "wendland_c2") return (std::pow(2.0, 6) / 30.0 + 4.0 * std::pow(2.0, 7) / 210.0) / 16.0;
  return 0.5;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(kernel_normalisation)

BOOST_AUTO_TEST_CASE(every_metric_of_the_case_file_is_judged) {
  const CaseMetrics m = load_case_metrics(metrics_file());
  std::size_t judged = 0;
  for (const Verdict& v : results().verdicts) {
    BOOST_TEST(v.case_name != "(not computed)", v.metric << ": " << v.detail);
    if (m.contains(v.metric)) ++judged;
  }
  BOOST_TEST(judged == m.size());
  BOOST_TEST(results().verdicts.size() == m.size());
}

BOOST_DATA_TEST_CASE(verdicts_pass, bdata::make(kKernels), kernel) {
  const std::size_t n = testing::check_verdicts(
      results().verdicts, [&](const Verdict& v) { return v.case_name == kernel; });
  // Every metric the file holds for this kernel was judged: support, constant, shape, gradient
  // shape, two integrals, three moments, beyond the support, three lattice sums and the solver's
  // number density.
  std::size_t expected = 0;
  const CaseMetrics metrics = load_case_metrics(metrics_file());
  for (const std::string& name : metrics.order)
    if (name.rfind(kernel + ".", 0) == 0) ++expected;
  BOOST_TEST(expected >= 14u);
  BOOST_TEST(n == expected);
}

// The constant of the implementation against the one derived here from the polynomial, to the
// tolerance of "<kernel>.alpha_rel_error".
BOOST_DATA_TEST_CASE(constant_matches_polynomial, bdata::make(kKernels), kernel) {
  const KernelType type = *kernel_from_string(kernel);
  const double h = 0.0173;
  const double alpha_h2 = 1.0 / (2.0 * 3.14159265358979323846 * radial_moment_by_hand(kernel));
  const double tol = load_case_metrics(metrics_file()).at(kernel + ".alpha_rel_error").tolerance;
  const double impl = with_kernel(type, h, [&](auto k) { return k.alpha * h * h; });
  BOOST_TEST(impl == alpha_h2, tt::tolerance(tol));
  // W(0) = alpha w(0): the constant is the one W uses.
  const double w0 = kernel == "quintic" ? 66.0 : 1.0;  // 3^5 - 6 2^5 + 15; the others 1
  const double W0 = with_kernel(type, h, [&](auto k) { return k.W(0.0) * h * h; });
  BOOST_TEST(W0 == alpha_h2 * w0, tt::tolerance(tol));
}

// The quadrature value itself, to the tolerance of "<kernel>.integral_radial" (expected 1, or
// 1 - e^-9 for the Gaussian truncated at 3h).
BOOST_DATA_TEST_CASE(integral_of_W_is_one, bdata::make(kKernels), kernel) {
  const CaseMetrics metrics = load_case_metrics(metrics_file());
  const MetricSpec& spec = metrics.at(kernel + ".integral_radial");
  const Verdict* v = testing::find_verdict(results().verdicts, kernel + ".integral_radial");
  BOOST_TEST_REQUIRE(v != nullptr);
  BOOST_TEST_REQUIRE(spec.expected.has_value());
  const double expected = kernel == "gaussian" ? 1.0 - std::exp(-9.0) : 1.0;
  // The file states the expected value in decimal: equal up to its last printed digit.
  BOOST_TEST(*spec.expected == expected, tt::tolerance(1e-15));
  BOOST_TEST(v->value == expected, tt::tolerance(spec.tolerance));
}

BOOST_AUTO_TEST_SUITE_END()
