// The body-alone checks of the fluid-solid coupling (verification/suites/rigid_body/)
// against verification/cases/rigid_body/metrics.toml: every verdict must pass. The run files go to
// rigid_body_runs/ in the results directory.
#include <boost/test/unit_test.hpp>

#include "verification/suites/rigid_body/rigid_body_suite.hpp"
#include "verification_test_support.hpp"

using namespace slamsph::verification;
using slamsph::verification::testing::cases_dir;

BOOST_AUTO_TEST_SUITE(rigid_body)

BOOST_AUTO_TEST_CASE(body_alone_checks_pass) {
  const SuiteResults r = run_rigid_body_suite(cases_dir() / "rigid_body" / "metrics.toml",
                                              testing::results_dir() / "rigid_body_runs");
  testing::write_results(r);
  const std::size_t n = testing::check_verdicts(r.verdicts, [](const Verdict&) { return true; });
  BOOST_TEST(n == 8u);
}

BOOST_AUTO_TEST_SUITE_END()
