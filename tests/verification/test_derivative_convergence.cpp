// Derivative convergence suite (verification/suites/convergence/) against
// verification/cases/convergence/metrics.toml: every verdict must pass, per lattice and operator;
// and a few values checked here directly, with the tolerances of the same metrics file.
#include <boost/test/data/monomorphic.hpp>
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "verification/metrics/metric_book.hpp"
#include "verification/suites/convergence/convergence_suite.hpp"
#include "verification_test_support.hpp"

namespace bdata = boost::unit_test::data;
namespace tt = boost::test_tools;
using namespace slamsph::verification;
using slamsph::verification::testing::cases_dir;

namespace {

std::filesystem::path metrics_file() { return cases_dir() / "convergence" / "metrics.toml"; }

const SuiteResults& results() {
  static const SuiteResults r = [] {
    SuiteResults x = run_convergence_suite(metrics_file());
    testing::write_results(x);
    return x;
  }();
  return r;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The value of a verdict, checked against its metric's expectation with Boost's tolerance: the
// within forms as relative tolerance about `expected` (tolerance / |expected|).
void check_within(const std::string& metric) {
  const CaseMetrics metrics = load_case_metrics(metrics_file());
  const MetricSpec& spec = metrics.at(metric);
  const Verdict* v = testing::find_verdict(results().verdicts, metric);
  BOOST_TEST_REQUIRE(v != nullptr, metric << " was not judged");
  BOOST_TEST_REQUIRE(spec.expected.has_value());
  const double rel = spec.comparison == Comparison::RelWithin
                         ? spec.tolerance
                         : spec.tolerance / std::fabs(*spec.expected);
  BOOST_TEST_CONTEXT(metric << " (" << spec.reason << ")") {
    BOOST_TEST(v->value == *spec.expected, tt::tolerance(rel));
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(derivative_convergence)

BOOST_AUTO_TEST_CASE(every_metric_of_the_case_file_is_judged) {
  const CaseMetrics m = load_case_metrics(metrics_file());
  for (const Verdict& v : results().verdicts)
    BOOST_TEST(v.case_name != "(not computed)", v.metric << ": " << v.detail);
  BOOST_TEST(results().verdicts.size() == m.size());
}

// Every operator on every lattice has its verdicts (for each kernel of the suite), and they pass.
BOOST_DATA_TEST_CASE(verdicts_pass,
                     bdata::make(convergence_lattices()) * bdata::make(convergence_operators()),
                     lattice, op) {
  for (const std::string& kernel : convergence_kernels()) {
    const std::string name = kernel + "/" + lattice + "/" + op;
    const std::size_t n = testing::check_verdicts(
        results().verdicts, [&](const Verdict& v) { return v.case_name == name; });
    BOOST_TEST(n >= 1u, name << " has no verdicts");
  }
}

// The lattice-wide checks (linear-field exactness, interior sizes).
BOOST_DATA_TEST_CASE(lattice_checks_pass, bdata::make(convergence_lattices()), lattice) {
  const std::size_t n = testing::check_verdicts(results().verdicts, [&](const Verdict& v) {
    return ends_with(v.case_name, "/" + lattice) &&
           v.case_name.find('/') == v.case_name.rfind('/');
  });
  BOOST_TEST(n >= convergence_kernels().size());
}

// Directly: the solver's kernel, second order for the corrected gradient and the corrected
// momentum term on the uniform lattice, and the momentum term with the right sign and size.
BOOST_AUTO_TEST_CASE(quintic_corrected_operators_are_second_order) {
  check_within("quintic.uniform.gradient_corrected.order");
  check_within("quintic.uniform.momentum_corrected.order");
  check_within("quintic.uniform.momentum_corrected.finest_projection");
  check_within("quintic.uniform.momentum_plain.finest_projection");
}

BOOST_AUTO_TEST_SUITE_END()
