// Verdicts, their Markdown table, and case metric files.
#include "harness_test_support.hpp"
#include "verification/metrics/metric_book.hpp"
#include "verification/metrics/verdict.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace sv = slamsph::verification;
using sv::Comparison;
using sv::testing::ScratchDir;

namespace {
std::string message_of(const std::string& toml) {
  try {
    sv::parse_case_metrics(toml, "case/metrics.toml");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST(HarnessVerdict, ComparisonsDecideAsDefined) {
  EXPECT_TRUE(sv::make_verdict("c", "m", 0.05, Comparison::LessEqual, 0.05, "r").passed);  // equal passes
  EXPECT_FALSE(sv::make_verdict("c", "m", 0.0501, Comparison::LessEqual, 0.05, "r").passed);
  EXPECT_TRUE(sv::make_verdict("c", "m", 2.0, Comparison::GreaterEqual, 1.9, "r").passed);
  EXPECT_FALSE(sv::make_verdict("c", "m", 1.8, Comparison::GreaterEqual, 1.9, "r").passed);
  // |6.95 - 6.927| = 0.023 <= 0.03; 0.5 % of 6.927 is 0.034635.
  EXPECT_TRUE(sv::make_verdict("c", "m", 6.95, Comparison::AbsWithin, 0.03, "r", 6.927).passed);
  EXPECT_FALSE(sv::make_verdict("c", "m", 6.96, Comparison::AbsWithin, 0.03, "r", 6.927).passed);
  EXPECT_TRUE(sv::make_verdict("c", "m", 6.96, Comparison::RelWithin, 0.005, "r", 6.927).passed);
  EXPECT_FALSE(sv::make_verdict("c", "m", 6.97, Comparison::RelWithin, 0.005, "r", 6.927).passed);
  EXPECT_TRUE(sv::make_verdict("c", "m", 6.90, Comparison::RelWithin, 0.005, "r", 6.927).passed);
  // NaN never passes, whatever the comparison.
  for (auto cmp : {Comparison::LessEqual, Comparison::GreaterEqual, Comparison::AbsWithin,
                   Comparison::RelWithin})
    EXPECT_FALSE(sv::make_verdict("c", "m", std::nan(""), cmp, 1.0, "r", 1.0).passed);
  // Input errors.
  EXPECT_THROW(sv::make_verdict("c", "m", 1.0, Comparison::AbsWithin, 0.1, "r"), std::invalid_argument);
  EXPECT_THROW(sv::make_verdict("c", "m", 1.0, Comparison::LessEqual, -0.1, "r"), std::invalid_argument);
  EXPECT_THROW(sv::make_verdict("c", "m", 1.0, Comparison::LessEqual, 0.1, ""), std::invalid_argument);
}

TEST(HarnessVerdict, DetailAndFormatting) {
  const sv::Verdict v = sv::make_verdict("wedge_30", "cp_l2_rel", 0.0123456, Comparison::LessEqual,
                                         0.05, "digitisation uncertainty");
  EXPECT_EQ(v.comparison, "<=");
  EXPECT_EQ(v.detail, "0.01235 <= 0.05");
  EXPECT_EQ(sv::format_significant(6.92219), "6.922");
  EXPECT_EQ(sv::format_significant(1234567.0), "1.235e+06");
  EXPECT_EQ(sv::format_significant(std::nan("")), "NaN");
  EXPECT_EQ(sv::format_significant(-INFINITY), "-inf");
  const sv::Verdict w = sv::make_verdict("wedge_30", "cp_peak", 6.9222, Comparison::RelWithin,
                                         0.005, "Iafrati 2013", 6.927);
  EXPECT_EQ(sv::describe_tolerance(w), "6.927 ± 0.5 %");
  EXPECT_EQ(sv::to_string(Comparison::RelWithin), "rel_within");
  EXPECT_EQ(sv::comparison_from_string(">="), Comparison::GreaterEqual);
  EXPECT_EQ(sv::comparison_from_string("<"), std::nullopt);
}

TEST(HarnessVerdict, MarkdownTable) {
  const std::vector<sv::Verdict> verdicts = {
      sv::make_verdict("wedge_30", "cp_l2_rel", 0.0123456, Comparison::LessEqual, 0.05,
                       "digitisation | reading"),
      sv::make_verdict("wedge_30", "cp_peak", 7.5, Comparison::AbsWithin, 0.1, "table", 6.927)};
  const std::string table = sv::render_markdown_table(verdicts);
  EXPECT_EQ(table,
            "| case | metric | value | tolerance | reason | result |\n"
            "|---|---|---:|---|---|---|\n"
            "| wedge_30 | cp_l2_rel | 0.01235 | <= 0.05 | digitisation \\| reading | pass |\n"
            "| wedge_30 | cp_peak | 7.5 | 6.927 ± 0.1 | table | **FAIL** |\n");
  EXPECT_FALSE(sv::all_passed(verdicts));
  EXPECT_TRUE(sv::all_passed({verdicts[0]}));
}

TEST(HarnessCaseMetrics, ParsesMetricsAndEvaluatesThem) {
  const std::string text = R"(
# metrics of a case
[[metric]]
name = "cp_l2_rel"
comparison = "<="
tolerance = 0.15
reason = "SPH pressure noise at dx = 8 mm"

[[metric]]
name = "cp_peak"
comparison = "rel_within"
tolerance = 0.05
expected = 6.927
reason = "Iafrati 2013 Table 1"

[[metric]]
name = "order"
comparison = ">="
tolerance = 1
reason = "first order at least"
)";
  const sv::CaseMetrics m = sv::parse_case_metrics(text, "wedge30/metrics.toml");
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m.order, (std::vector<std::string>{"cp_l2_rel", "cp_peak", "order"}));
  const sv::MetricSpec& peak = m.at("cp_peak");
  EXPECT_EQ(peak.comparison, Comparison::RelWithin);
  EXPECT_DOUBLE_EQ(peak.tolerance, 0.05);
  ASSERT_TRUE(peak.expected.has_value());
  EXPECT_DOUBLE_EQ(*peak.expected, 6.927);
  EXPECT_EQ(peak.reason, "Iafrati 2013 Table 1");
  EXPECT_DOUBLE_EQ(m.at("order").tolerance, 1.0);  // an integer tolerance is accepted
  EXPECT_FALSE(m.at("cp_l2_rel").expected.has_value());
  EXPECT_THROW(m.at("nope"), std::out_of_range);

  const sv::Verdict v = sv::evaluate(peak, 6.5, "wedge30");  // 6.2 % off: fails a 5 % tolerance
  EXPECT_FALSE(v.passed);
  EXPECT_EQ(v.case_name, "wedge30");
  EXPECT_EQ(v.metric, "cp_peak");
  EXPECT_EQ(v.reason, "Iafrati 2013 Table 1");
  EXPECT_TRUE(sv::evaluate(m.at("cp_l2_rel"), 0.1, "wedge30").passed);
  EXPECT_FALSE(sv::evaluate(m.at("order"), 0.9, "wedge30").passed);
}

TEST(HarnessCaseMetrics, SchemaErrorsNameFileAndMetric) {
  const std::string missing_reason = "[[metric]]\nname = \"cp_peak\"\ncomparison = \"<=\"\ntolerance = 0.1\n";
  std::string msg = message_of(missing_reason);
  EXPECT_TRUE(contains(msg, "case/metrics.toml")) << msg;
  EXPECT_TRUE(contains(msg, "cp_peak")) << msg;
  EXPECT_TRUE(contains(msg, "reason")) << msg;

  msg = message_of("[[metric]]\nname = \"m1\"\ncomparison = \"<=\"\ntolerance = 0.1\nreason = \"x\"\n"
                   "tolerence = 0.2\n");
  EXPECT_TRUE(contains(msg, "case/metrics.toml") && contains(msg, "m1") && contains(msg, "tolerence"))
      << msg;

  msg = message_of("[[metric]]\nname = \"m2\"\ncomparison = \"abs_within\"\ntolerance = 0.1\n"
                   "reason = \"x\"\n");
  EXPECT_TRUE(contains(msg, "m2") && contains(msg, "expected")) << msg;

  msg = message_of("[[metric]]\nname = \"m3\"\ncomparison = \"<\"\ntolerance = 0.1\nreason = \"x\"\n");
  EXPECT_TRUE(contains(msg, "m3") && contains(msg, "comparison")) << msg;

  msg = message_of("[[metric]]\nname = \"m4\"\ncomparison = \"<=\"\ntolerance = \"big\"\nreason = \"x\"\n");
  EXPECT_TRUE(contains(msg, "m4") && contains(msg, "tolerance")) << msg;

  msg = message_of("[[metric]]\nname = \"m5\"\ncomparison = \"<=\"\ntolerance = 0.1\nreason = \"x\"\n"
                   "[[metric]]\nname = \"m5\"\ncomparison = \"<=\"\ntolerance = 0.1\nreason = \"y\"\n");
  EXPECT_TRUE(contains(msg, "m5") && contains(msg, "duplicate")) << msg;

  msg = message_of("title = \"x\"\n[[metric]]\nname = \"m6\"\ncomparison = \"<=\"\ntolerance = 0.1\n"
                   "reason = \"x\"\n");
  EXPECT_TRUE(contains(msg, "title")) << msg;

  msg = message_of("[[metric]]\nname = \"m7\"\ncomparison = \"<=\"\ntolerance = 0.1\nreason = \"  \"\n");
  EXPECT_TRUE(contains(msg, "m7") && contains(msg, "reason")) << msg;

  msg = message_of("[[metric]\nname = 1\n");  // TOML syntax error
  EXPECT_TRUE(contains(msg, "case/metrics.toml")) << msg;

  EXPECT_THROW(sv::parse_case_metrics(missing_reason, "f.toml"), std::runtime_error);
}

TEST(HarnessCaseMetrics, LoadsFromFile) {
  ScratchDir dir;
  const auto file = dir.write("metrics.toml",
                              "[[metric]]\nname = \"a\"\ncomparison = \"<=\"\ntolerance = 0.5\n"
                              "reason = \"because\"\n");
  const sv::CaseMetrics m = sv::load_case_metrics(file);
  EXPECT_EQ(m.source_path, file.string());
  EXPECT_TRUE(m.contains("a"));
  EXPECT_TRUE(contains(m.at("a").source, file.string()));
  EXPECT_THROW(sv::load_case_metrics(dir.path() / "absent.toml"), std::runtime_error);
}
