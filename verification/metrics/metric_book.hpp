#pragma once
// Expected metrics and their tolerances for one verification case, kept in a TOML file beside the
// case. Format (toml11 v3):
//
//   [[metric]]
//   name       = "cp_l2_rel"        # string, unique in the file
//   comparison = "<="               # "<=" | ">=" | "abs_within" | "rel_within"
//   tolerance  = 0.15               # float (an integer is accepted), non-negative
//   expected   = 6.927              # float, required by the within forms, rejected by the others
//   reason     = "why this tolerance"   # string, required, non-empty
//
// Only [[metric]] tables are allowed at top level and only these keys inside them: anything else
// (a typo such as "tolerence") is an error naming the file, the metric and the line.
#include "verification/metrics/verdict.hpp"

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace slamsph::verification {

struct MetricSpec {
  std::string name;
  Comparison comparison = Comparison::LessEqual;
  double tolerance = 0.0;
  std::optional<double> expected;
  std::string reason;
  std::string source;  // file (and line) it came from
};

struct CaseMetrics {
  std::string source_path;
  std::map<std::string, MetricSpec> by_name;
  std::vector<std::string> order;  // names in file order

  std::size_t size() const { return by_name.size(); }
  bool contains(const std::string& name) const { return by_name.count(name) != 0; }
  // Throws std::out_of_range naming the file and the metric when absent.
  const MetricSpec& at(const std::string& name) const;
};

// Throws std::runtime_error (file, metric, line in the message) on any syntax or schema error.
CaseMetrics load_case_metrics(const std::filesystem::path& path);
CaseMetrics parse_case_metrics(const std::string& toml_text, const std::string& source_name);

// The verdict of `value` against the spec.
Verdict evaluate(const MetricSpec& spec, double value, const std::string& case_name = "");

}  // namespace slamsph::verification
