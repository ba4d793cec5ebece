#include "verification/metrics/verdict.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace slamsph::verification {

std::string to_string(Comparison comparison) {
  switch (comparison) {
    case Comparison::LessEqual: return "<=";
    case Comparison::GreaterEqual: return ">=";
    case Comparison::AbsWithin: return "abs_within";
    case Comparison::RelWithin: return "rel_within";
  }
  return "unknown";
}

std::optional<Comparison> comparison_from_string(std::string_view text) {
  if (text == "<=") return Comparison::LessEqual;
  if (text == ">=") return Comparison::GreaterEqual;
  if (text == "abs_within") return Comparison::AbsWithin;
  if (text == "rel_within") return Comparison::RelWithin;
  return std::nullopt;
}

std::string format_significant(double value, int significant) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (significant < 1) significant = 1;
  return fmt::format("{:.{}g}", value, significant);
}

Verdict make_verdict(std::string case_name, std::string metric, double value, Comparison comparison,
                     double tolerance, std::string reason, std::optional<double> expected) {
  const auto where = [&] { return fmt::format("verdict for case '{}', metric '{}'", case_name, metric); };
  if (!std::isfinite(tolerance) || tolerance < 0.0)
    throw std::invalid_argument(
        fmt::format("{}: tolerance must be finite and non-negative, got {}", where(), tolerance));
  if (reason.empty())
    throw std::invalid_argument(fmt::format("{}: a tolerance needs a reason", where()));
  const bool within = comparison == Comparison::AbsWithin || comparison == Comparison::RelWithin;
  if (within && !(expected && std::isfinite(*expected)))
    throw std::invalid_argument(
        fmt::format("{}: comparison '{}' needs a finite expected value", where(), to_string(comparison)));

  Verdict v;
  v.case_name = std::move(case_name);
  v.metric = std::move(metric);
  v.value = value;
  v.tolerance = tolerance;
  v.comparison = to_string(comparison);
  v.expected = within ? expected : std::nullopt;
  v.reason = std::move(reason);

  const std::string val = format_significant(value);
  if (!std::isfinite(value)) {
    v.passed = false;
    v.detail = fmt::format("value is {}: fails", val);
    return v;
  }
  switch (comparison) {
    case Comparison::LessEqual:
      v.passed = value <= tolerance;
      v.detail = fmt::format("{} {} {}", val, v.passed ? "<=" : ">", format_significant(tolerance));
      break;
    case Comparison::GreaterEqual:
      v.passed = value >= tolerance;
      v.detail = fmt::format("{} {} {}", val, v.passed ? ">=" : "<", format_significant(tolerance));
      break;
    case Comparison::AbsWithin: {
      const double dev = std::fabs(value - *expected);
      v.passed = dev <= tolerance;
      v.detail = fmt::format("|{} - {}| = {} {} {}", val, format_significant(*expected),
                             format_significant(dev), v.passed ? "<=" : ">",
                             format_significant(tolerance));
      break;
    }
    case Comparison::RelWithin: {
      const double dev = std::fabs(value - *expected);
      const double allowed = tolerance * std::fabs(*expected);
      v.passed = dev <= allowed;
      v.detail = fmt::format("|{} - {}| = {} ({} %) {} {} ({} %)", val,
                             format_significant(*expected), format_significant(dev),
                             *expected != 0.0 ? format_significant(100.0 * dev / std::fabs(*expected), 3)
                                              : std::string("inf"),
                             v.passed ? "<=" : ">", format_significant(allowed),
                             format_significant(100.0 * tolerance, 3));
      break;
    }
  }
  return v;
}

std::string describe_tolerance(const Verdict& v) {
  const auto cmp = comparison_from_string(v.comparison);
  const std::string tol = format_significant(v.tolerance);
  if (!cmp) return v.comparison + " " + tol;
  switch (*cmp) {
    case Comparison::LessEqual: return "<= " + tol;
    case Comparison::GreaterEqual: return ">= " + tol;
    case Comparison::AbsWithin:
      return fmt::format("{} ± {}", v.expected ? format_significant(*v.expected) : "?", tol);
    case Comparison::RelWithin:
      return fmt::format("{} ± {} %", v.expected ? format_significant(*v.expected) : "?",
                         format_significant(100.0 * v.tolerance, 3));
  }
  return tol;
}

namespace {
std::string cell(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += "<br>";
    else if (c != '\r') out += c;
  }
  return out;
}
}  // namespace

std::string render_markdown_table(const std::vector<Verdict>& verdicts) {
  std::string out = "| case | metric | value | tolerance | reason | result |\n"
                    "|---|---|---:|---|---|---|\n";
  for (const auto& v : verdicts)
    out += fmt::format("| {} | {} | {} | {} | {} | {} |\n", cell(v.case_name), cell(v.metric),
                       format_significant(v.value), cell(describe_tolerance(v)), cell(v.reason),
                       v.passed ? "pass" : "**FAIL**");
  return out;
}

bool all_passed(const std::vector<Verdict>& verdicts) {
  for (const auto& v : verdicts)
    if (!v.passed) return false;
  return true;
}

}  // namespace slamsph::verification
