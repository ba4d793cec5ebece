#include "verification/metrics/metric_book.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "solver/toml_reader.hpp"

namespace slamsph::verification {
namespace {

using toml_reader::InputError;
using toml_reader::Range;
using toml_reader::Section;

const Range<double> kAnyFinite{[](double) { return true; }, "a finite number"};
const Range<double> kTolerance{[](double x) { return x >= 0.0; }, "a non-negative number"};

std::vector<std::string> comparison_names() {
  std::vector<std::string> names;
  for (const Comparison c : {Comparison::LessEqual, Comparison::GreaterEqual, Comparison::AbsWithin,
                             Comparison::RelWithin})
    names.push_back(to_string(c));
  return names;
}

// A key the table must give: whether it was read; an absent one is reported missing (an invalid
// one its reader has reported).
bool given(Section& t, const char* key, bool read, const std::string& takes) {
  if (!read && !t.find(key)) t.missing(key, takes);
  return read;
}

bool blank(const std::string& s) { return s.find_first_not_of(" \t\n\r") == std::string::npos; }

// The keys of one [[metric]] table; false when one of them is missing or invalid (recorded).
bool read_metric(Section& t, MetricSpec& spec) {
  static const std::vector<std::string> names = comparison_names();
  bool ok = given(t, "name", t.string("name", spec.name), "a non-empty string naming the metric");
  if (ok && spec.name.empty()) {
    t.fail("name", "expected a non-empty string naming the metric, got \"\"");
    ok = false;
  }
  if (ok) t.context(fmt::format("metric '{}' (line {})", spec.name, t.line()));
  std::size_t cmp = 0;
  if (given(t, "comparison", t.choice("comparison", cmp, "comparison", names),
            "one of " + toml_reader::join(names)))
    spec.comparison = *comparison_from_string(names[cmp]);
  else
    ok = false;
  ok &= given(t, "tolerance", t.number("tolerance", spec.tolerance, kTolerance), kTolerance.expected);
  double expected = 0.0;
  if (t.number("expected", expected, kAnyFinite))
    spec.expected = expected;
  else if (t.find("expected"))
    ok = false;
  const char* why = "a reason: every tolerance must say why it is what it is";
  if (!given(t, "reason", t.string("reason", spec.reason), why)) return false;
  if (blank(spec.reason)) {
    t.fail("reason", std::string("expected ") + why + ", got a blank string");
    return false;
  }
  return ok;
}

// The relation of the comparison to `expected`: the within forms need it, the bounds reject it.
void check_expected(Section& t, const MetricSpec& spec) {
  const std::string cmp = to_string(spec.comparison);
  const bool within = spec.comparison == Comparison::AbsWithin || spec.comparison == Comparison::RelWithin;
  if (within && !spec.expected)
    t.fail("expected", fmt::format("comparison '{}' needs 'expected'", cmp));
  if (!within && spec.expected)
    t.fail("expected", fmt::format("'expected' has no meaning for comparison '{}' (the tolerance is "
                                   "the bound)", cmp));
  if (spec.comparison == Comparison::RelWithin && spec.expected && *spec.expected == 0.0)
    t.fail("expected", "rel_within needs a nonzero expected value");
}

CaseMetrics from_toml(const toml::value& root, const std::string& source) {
  toml_reader::Loader L(source);
  Section doc(L, "", &root);
  CaseMetrics metrics;
  metrics.source_path = source;
  std::vector<Section> entries = doc.tables("metric");
  for (std::size_t i = 0; i < entries.size(); ++i) {
    Section& t = entries[i];
    t.context(fmt::format("metric #{} (line {})", i + 1, t.line()));
    MetricSpec spec;
    spec.source = fmt::format("{}:{}", source, t.line());
    if (!read_metric(t, spec)) continue;
    check_expected(t, spec);
    if (metrics.by_name.count(spec.name)) {
      t.fail("name", fmt::format("duplicate metric name (first at {})", metrics.by_name.at(spec.name).source));
      continue;
    }
    metrics.order.push_back(spec.name);
    metrics.by_name.emplace(spec.name, std::move(spec));
  }
  L.finish(root);
  if (metrics.by_name.empty()) throw InputError(source, "", "no [[metric]] tables");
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
  return from_toml(toml_reader::parse(toml_text, source_name), source_name);
}

CaseMetrics load_case_metrics(const std::filesystem::path& path) {
  const auto text = toml_reader::read_text_file(path.string());
  if (!text) throw InputError(path.string(), "", "cannot open for reading");
  return parse_case_metrics(*text, path.string());
}

Verdict evaluate(const MetricSpec& spec, double value, const std::string& case_name) {
  return make_verdict(case_name, spec.name, value, spec.comparison, spec.tolerance, spec.reason,
                      spec.expected);
}

}  // namespace slamsph::verification
