#pragma once
// What the verification tests share: where the case files are, where results go, and the check
// that every verdict of a suite passed (each failure names case, metric, the check and the reason
// for its tolerance).
#include <boost/test/unit_test.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "verification/metrics/metric_book.hpp"
#include "verification/report/results.hpp"
#include "verification/metrics/verdict.hpp"

namespace slamsph::verification::testing {

inline std::filesystem::path cases_dir() { return SLAMSPH_CASES_DIR; }

// $SLAMSPH_RESULTS_DIR if set and not empty, else the build tree's results/.
inline std::filesystem::path results_dir() {
  const char* env = std::getenv("SLAMSPH_RESULTS_DIR");
  return (env && *env) ? std::filesystem::path(env) : std::filesystem::path(SLAMSPH_RESULTS_DIR);
}

// Writes the suite's results file and logs where (and what it cost).
inline void write_results(const SuiteResults& results) {
  const std::filesystem::path file = write_suite_results(results, results_dir());
  BOOST_TEST_MESSAGE("suite '" << results.suite << "': " << results.verdicts.size()
                               << " verdicts in " << results.wall_seconds << " s, written to "
                               << file.string());
  for (const Table& t : results.tables) {
    std::string text = t.title + "\n";
    for (const auto& c : t.header) text += c + " | ";
    for (const auto& row : t.rows) {
      text += "\n";
      for (const auto& c : row) text += c + " | ";
    }
    BOOST_TEST_MESSAGE(text);
  }
  for (const Verdict& v : results.verdicts)
    if (!v.passed) BOOST_TEST_MESSAGE("FAIL " << v.metric << " = " << v.value << ": " << v.detail);
}

// Asserts every verdict of `verdicts` that `select` picks; returns how many it checked.
template <class Select>
std::size_t check_verdicts(const std::vector<Verdict>& verdicts, Select select) {
  std::size_t n = 0;
  for (const Verdict& v : verdicts) {
    if (!select(v)) continue;
    ++n;
    BOOST_TEST(v.passed, v.case_name << " " << v.metric << ": " << v.detail << " (" << v.reason
                                     << ")");
  }
  return n;
}

inline const Verdict* find_verdict(const std::vector<Verdict>& verdicts, const std::string& metric) {
  for (const Verdict& v : verdicts)
    if (v.metric == metric) return &v;
  return nullptr;
}

}  // namespace slamsph::verification::testing
