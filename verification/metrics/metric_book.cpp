#include "verification/metrics/metric_book.hpp"

#include <fmt/format.h>
#include <toml.hpp>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace slamsph::verification {
namespace {

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw std::runtime_error(fmt::format("case metrics {}: {}", source, what));
}

CaseMetrics from_toml(const toml::value& root, const std::string& source) {
  if (!root.is_table()) fail(source, "top level is not a table");
  CaseMetrics metrics;
  metrics.source_path = source;
  for (const auto& [key, value] : root.as_table())
    if (key != "metric")
      fail(source, fmt::format("unknown top-level key '{}' (line {}); only [[metric]] tables are "
                               "allowed",
                               key, value.location().line()));
  if (!root.contains("metric")) fail(source, "no [[metric]] tables");
  const toml::value& list = root.at("metric");
  if (!list.is_array()) fail(source, "'metric' must be an array of tables ([[metric]])");

  static const std::set<std::string> known = {"name", "comparison", "tolerance", "expected",
                                              "reason"};
  std::size_t index = 0;
  for (const toml::value& entry : list.as_array()) {
    ++index;
    const auto line = entry.location().line();
    if (!entry.is_table())
      fail(source, fmt::format("metric #{} (line {}) is not a table", index, line));
    const auto& table = entry.as_table();

    std::string name;
    const auto name_it = table.find("name");
    if (name_it == table.end() || !name_it->second.is_string() ||
        name_it->second.as_string().str.empty())
      fail(source, fmt::format("metric #{} (line {}): 'name' must be a non-empty string", index, line));
    name = name_it->second.as_string().str;
    const std::string where = fmt::format("metric '{}' (line {})", name, line);

    for (const auto& [key, value] : table)
      if (known.count(key) == 0)
        fail(source, fmt::format("{}: unknown key '{}' (line {}); allowed: name, comparison, "
                                 "tolerance, expected, reason",
                                 where, key, value.location().line()));

    const auto number = [&](const char* key) -> std::optional<double> {
      const auto it = table.find(key);
      if (it == table.end()) return std::nullopt;
      double v = 0.0;
      if (it->second.is_floating()) v = it->second.as_floating();
      else if (it->second.is_integer()) v = static_cast<double>(it->second.as_integer());
      else fail(source, fmt::format("{}: '{}' must be a number", where, key));
      if (!std::isfinite(v)) fail(source, fmt::format("{}: '{}' must be finite", where, key));
      return v;
    };
    const auto text = [&](const char* key) -> std::optional<std::string> {
      const auto it = table.find(key);
      if (it == table.end()) return std::nullopt;
      if (!it->second.is_string()) fail(source, fmt::format("{}: '{}' must be a string", where, key));
      return it->second.as_string().str;
    };

    MetricSpec spec;
    spec.name = name;
    spec.source = fmt::format("{}:{}", source, line);

    const auto comparison = text("comparison");
    if (!comparison)
      fail(source, fmt::format("{}: missing 'comparison' (\"<=\", \">=\", \"abs_within\" or "
                               "\"rel_within\")",
                               where));
    const auto cmp = comparison_from_string(*comparison);
    if (!cmp)
      fail(source, fmt::format("{}: unknown comparison '{}' (\"<=\", \">=\", \"abs_within\" or "
                               "\"rel_within\")",
                               where, *comparison));
    spec.comparison = *cmp;

    const auto tolerance = number("tolerance");
    if (!tolerance) fail(source, fmt::format("{}: missing 'tolerance'", where));
    if (*tolerance < 0.0)
      fail(source, fmt::format("{}: tolerance must be non-negative, got {}", where, *tolerance));
    spec.tolerance = *tolerance;

    spec.expected = number("expected");
    const bool within = spec.comparison == Comparison::AbsWithin ||
                        spec.comparison == Comparison::RelWithin;
    if (within && !spec.expected)
      fail(source, fmt::format("{}: comparison '{}' needs 'expected'", where, *comparison));
    if (!within && spec.expected)
      fail(source, fmt::format("{}: 'expected' has no meaning for comparison '{}' (the tolerance "
                               "is the bound)",
                               where, *comparison));
    if (spec.comparison == Comparison::RelWithin && *spec.expected == 0.0)
      fail(source, fmt::format("{}: rel_within needs a nonzero expected value", where));

    const auto reason = text("reason");
    if (!reason || reason->find_first_not_of(" \t\n\r") == std::string::npos)
      fail(source, fmt::format("{}: missing 'reason': every tolerance must say why it is what it is",
                               where));
    spec.reason = *reason;

    if (metrics.by_name.count(name))
      fail(source, fmt::format("{}: duplicate metric name (first at {})", where,
                               metrics.by_name.at(name).source));
    metrics.order.push_back(name);
    metrics.by_name.emplace(name, std::move(spec));
  }
  if (metrics.by_name.empty()) fail(source, "no [[metric]] tables");
  return metrics;
}

}  // namespace

const MetricSpec& CaseMetrics::at(const std::string& name) const {
  const auto it = by_name.find(name);
  if (it == by_name.end())
    throw std::out_of_range(fmt::format("case metrics {}: no metric named '{}'", source_path, name));
  return it->second;
}

CaseMetrics parse_case_metrics(const std::string& toml_text, const std::string& source_name) {
  std::istringstream in(toml_text);
  toml::value root;
  try {
    root = toml::parse(in, source_name);
  } catch (const toml::exception& e) {
    fail(source_name, fmt::format("TOML error: {}", e.what()));
  }
  return from_toml(root, source_name);
}

CaseMetrics load_case_metrics(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path.string(), "cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_case_metrics(text.str(), path.string());
}

Verdict evaluate(const MetricSpec& spec, double value, const std::string& case_name) {
  return make_verdict(case_name, spec.name, value, spec.comparison, spec.tolerance, spec.reason,
                      spec.expected);
}

}  // namespace slamsph::verification
