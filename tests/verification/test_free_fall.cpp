// The free-fall suite at a coarse resolution (20 mm: about a minute on two cores), and the
// comparison with user-supplied Zhirong et al. curves tested with a synthetic file; the 10 mm
// run against momentum theory is the acceptance test free_fall_acceptance.
#include <boost/test/unit_test.hpp>

#include <cstdlib>
#include <fstream>

#include "verification/suites/free_fall/free_fall_suite.hpp"
#include "verification_test_support.hpp"

using namespace slamsph::verification;
using slamsph::verification::testing::cases_dir;
using slamsph::verification::testing::results_dir;

BOOST_AUTO_TEST_SUITE(free_fall)

BOOST_AUTO_TEST_CASE(coarse_free_fall_against_momentum_theory) {
  // A synthetic "Zhirong" velocity curve in the reference format, in a directory of its own: the
  // suite must find it through the search path and compare it with the norms.
  const std::filesystem::path refs = results_dir() / "free_fall_synthetic_reference";
  std::filesystem::create_directories(refs);
  {
    std::ofstream f(refs / "zhirong_2016_37.3deg_velocity.csv");
    f << "# synthetic test curve: constant 2.5 m/s (not a measurement)\n# units: s, m/s\nt,V\n";
    for (int k = 0; k <= 20; ++k) f << 0.005 * k << "," << 2.5 << "\n";
  }
  FreeFallOptions o;
  o.case_file = cases_dir() / "free_fall" / "wedge_free_fall.toml";
  o.run_dir = results_dir() / "free_fall_runs";
  o.overrides = {"geometry.dx=0.02", "output.snapshot_interval=0.05", "output.progress_every=100000"};
  o.reference_dirs = {refs};
  o.label = "_coarse";
  o.judge_decay = false;
  const SuiteResults r = run_free_fall_suite(cases_dir() / "free_fall" / "metrics_coarse.toml", o);
  testing::write_results(r);
  BOOST_TEST(testing::check_verdicts(r.verdicts, [](const Verdict&) { return true; }) == 1u);
  // The synthetic velocity file was compared; the four others are reported missing by name.
  bool compared = false;
  for (const auto& t : r.tables)
    for (const auto& row : t.rows) compared = compared || row[0] == "zhirong_2016_37.3deg_velocity.csv";
  BOOST_TEST(compared);
  int missing = 0;
  for (const auto& n : r.notes)
    missing += n.rfind("reference not available: zhirong_2016_37.3deg_", 0) == 0 ? 1 : 0;
  BOOST_TEST(missing == 4);
}

BOOST_AUTO_TEST_SUITE_END()

// dx = 10 mm, both masses, judged against momentum theory over the first 20 ms (label acceptance).
BOOST_AUTO_TEST_SUITE(free_fall_acceptance, *boost::unit_test::disabled())

BOOST_AUTO_TEST_CASE(free_fall_at_10mm_against_momentum_theory) {
  FreeFallOptions o;
  o.case_file = cases_dir() / "free_fall" / "wedge_free_fall.toml";
  o.run_dir = results_dir() / "free_fall_runs";
  o.overrides = {"output.progress_every=100000"};
  SuiteResults r = run_free_fall_suite(cases_dir() / "free_fall" / "metrics.toml", o);
  r.suite = "free_fall_10mm";
  testing::write_results(r);
  BOOST_TEST(testing::check_verdicts(r.verdicts, [](const Verdict&) { return true; }) == 3u);
}

BOOST_AUTO_TEST_SUITE_END()
