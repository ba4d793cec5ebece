#pragma once
// A verdict: one metric of one case set against its tolerance, with the reason for the tolerance.
//
// Comparisons:
//   "<="         passed if value <= tolerance
//   ">="         passed if value >= tolerance
//   "abs_within" passed if |value - expected| <= tolerance
//   "rel_within" passed if |value - expected| <= tolerance * |expected|  (tolerance a fraction:
//                0.005 means 0.5 %)
// A NaN or infinite value never passes (detail says why). The within forms need `expected`.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace slamsph::verification {

enum class Comparison { LessEqual, GreaterEqual, AbsWithin, RelWithin };

// "<=", ">=", "abs_within", "rel_within".
std::string to_string(Comparison comparison);
// Inverse of to_string; std::nullopt for anything else.
std::optional<Comparison> comparison_from_string(std::string_view text);

struct Verdict {
  std::string case_name, metric;
  double value = 0.0, tolerance = 0.0;
  std::string comparison;           // to_string(Comparison)
  std::optional<double> expected;   // the within forms only
  std::string reason;               // why this tolerance
  bool passed = false;
  std::string detail;               // the check spelled out, e.g. "0.0123 <= 0.05"
};

// Builds and decides a verdict. Throws std::invalid_argument when a within form has no expected
// value, when the tolerance is negative or not finite, or the reason is empty.
Verdict make_verdict(std::string case_name, std::string metric, double value, Comparison comparison,
                     double tolerance, std::string reason,
                     std::optional<double> expected = std::nullopt);

// A number with `significant` significant digits (general format: 0.0123, 6.927, 1.235e+06);
// "NaN", "inf", "-inf" for non-finite values.
std::string format_significant(double value, int significant = 4);

// The tolerance column: "<= 0.05", ">= 1.9", "6.927 ± 0.03", "6.927 ± 0.5 %".
std::string describe_tolerance(const Verdict& verdict);

// Markdown table with columns | case | metric | value | tolerance | reason | result |, one row per
// verdict, result "pass" or "**FAIL**"; '|' and newlines inside cells are escaped.
std::string render_markdown_table(const std::vector<Verdict>& verdicts);

bool all_passed(const std::vector<Verdict>& verdicts);

}  // namespace slamsph::verification
