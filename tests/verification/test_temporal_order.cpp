// The temporal order of the fluid's and the free body's predictor-corrector
// (verification/suites/temporal_order/) against verification/cases/temporal_order/metrics.toml:
// every verdict must pass. No solver run, no run files: the integrators are driven directly on
// manufactured problems, in well under a second.
#include <boost/test/unit_test.hpp>

#include "verification/suites/temporal_order/temporal_order_suite.hpp"
#include "verification_test_support.hpp"

using namespace slamsph::verification;
using slamsph::verification::testing::cases_dir;

BOOST_AUTO_TEST_SUITE(temporal_order)

BOOST_AUTO_TEST_CASE(predictor_corrector_is_second_order) {
  const SuiteResults r = run_temporal_order_suite(cases_dir() / "temporal_order" / "metrics.toml");
  testing::write_results(r);
  const std::size_t n = testing::check_verdicts(r.verdicts, [](const Verdict&) { return true; });
  BOOST_TEST(n == 7u);
}

BOOST_AUTO_TEST_SUITE_END()
