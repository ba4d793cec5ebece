#include "verification/references/reference_curve.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <numeric>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace slamsph::verification {
namespace {

std::string_view trim(std::string_view s) {
  const auto is_blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.push_back(trim(line.substr(start)));
      return fields;
    }
    fields.push_back(trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

// Locale-independent parse of a whole field as a finite double.
std::optional<double> parse_number(std::string_view field) {
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  if (field.empty()) return std::nullopt;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (ec != std::errc() || end != field.data() + field.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

[[noreturn]] void fail(const std::string& source, std::size_t line, const std::string& what) {
  throw std::runtime_error(fmt::format("reference file {}:{}: {}", source, line, what));
}

void check_same_length_finite(const std::vector<double>& x, const std::vector<double>& y,
                              const std::string& what) {
  if (x.size() != y.size())
    throw std::invalid_argument(
        fmt::format("{}: x has {} points but y has {}", what, x.size(), y.size()));
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw std::invalid_argument(
          fmt::format("{}: point {} is not finite ({}, {})", what, i, x[i], y[i]));
}

}  // namespace

const std::vector<double>& ReferenceTable::column(const std::string& name) const {
  for (std::size_t j = 0; j < column_names.size(); ++j)
    if (column_names[j] == name) return columns.at(j);
  throw std::out_of_range(fmt::format("reference table {}: no column named '{}' (columns: {})",
                                      source_path, name, fmt::join(column_names, ", ")));
}

void ReferenceCurve::validate() const {
  const std::string what = fmt::format("reference curve '{}'", source_path);
  check_same_length_finite(x, y, what);
  if (x.empty()) throw std::invalid_argument(what + ": no points");
}

ReferenceTable parse_reference_table(std::istream& in, const std::string& source_name) {
  ReferenceTable table;
  table.source_path = source_name;
  bool have_header = false;
  std::string raw;
  std::size_t line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    std::string_view line = raw;
    if (line_no == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);  // UTF-8 BOM
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string_view content = trim(line);
    if (content.empty()) continue;
    if (content.front() == '#') {
      std::string_view text = content.substr(1);
      if (!text.empty() && text.front() == ' ') text.remove_prefix(1);
      // Keep the comment exactly as written after "# " (trailing blanks removed by trim above).
      table.provenance.emplace_back(text);
      continue;
    }
    const std::vector<std::string_view> fields = split_commas(content);
    if (!have_header) {
      bool all_numeric = true;
      for (const auto& f : fields) {
        if (f.empty()) fail(source_name, line_no, "empty column name in the header line");
        all_numeric = all_numeric && parse_number(f).has_value();
      }
      if (all_numeric)
        fail(source_name, line_no,
             "expected a header line of column names before the numbers, found only numbers");
      for (const auto& f : fields) table.column_names.emplace_back(f);
      table.columns.assign(fields.size(), {});
      have_header = true;
      continue;
    }
    if (fields.size() != table.column_names.size())
      fail(source_name, line_no,
           fmt::format("expected {} comma-separated values (header: {}), found {}",
                       table.column_names.size(), fmt::join(table.column_names, ","),
                       fields.size()));
    for (std::size_t j = 0; j < fields.size(); ++j) {
      const auto value = parse_number(fields[j]);
      if (!value)
        fail(source_name, line_no,
             fmt::format("malformed number '{}' in column {} ('{}')", fields[j], j + 1,
                         table.column_names[j]));
      table.columns[j].push_back(*value);
    }
  }
  if (in.bad()) throw std::runtime_error(fmt::format("reference file {}: read error", source_name));
  if (!have_header)
    throw std::runtime_error(
        fmt::format("reference file {}: no header line (file empty or only comments)", source_name));
  if (table.row_count() == 0)
    throw std::runtime_error(fmt::format("reference file {}: no data rows", source_name));
  return table;
}

ReferenceTable read_reference_table(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(
        fmt::format("reference file {}: cannot open for reading", path.string()));
  return parse_reference_table(in, path.string());
}

ReferenceCurve curve_from_table(const ReferenceTable& table, const std::string& x_column,
                                const std::string& y_column) {
  ReferenceCurve curve;
  curve.provenance = table.provenance;
  curve.x_name = x_column;
  curve.y_name = y_column;
  curve.x = table.column(x_column);
  curve.y = table.column(y_column);
  curve.source_path = table.source_path;
  sort_by_abscissa(curve);
  return curve;
}

namespace {
ReferenceCurve curve_from_two_column_table(const ReferenceTable& table) {
  if (table.column_names.size() != 2)
    throw std::runtime_error(fmt::format(
        "reference file {}: a curve needs exactly 2 columns, the header names {} ({})",
        table.source_path, table.column_names.size(), fmt::join(table.column_names, ",")));
  return curve_from_table(table, table.column_names[0], table.column_names[1]);
}
}  // namespace

ReferenceCurve parse_reference_curve(std::istream& in, const std::string& source_name) {
  return curve_from_two_column_table(parse_reference_table(in, source_name));
}

ReferenceCurve read_reference_curve(const std::filesystem::path& path) {
  return curve_from_two_column_table(read_reference_table(path));
}

void write_reference_curve(const ReferenceCurve& curve, std::ostream& out) {
  const std::string what = fmt::format("writing reference curve '{}'", curve.source_path);
  check_same_length_finite(curve.x, curve.y, what);
  const auto bad_name = [](const std::string& s) {
    return s.empty() || s.find_first_of(",\n\r") != std::string::npos || s.front() == '#' ||
           s.find_first_not_of(" \t") == std::string::npos;
  };
  if (bad_name(curve.x_name) || bad_name(curve.y_name))
    throw std::invalid_argument(fmt::format(
        "{}: column names must be non-empty, must not start with '#' and must not hold commas or "
        "newlines ('{}', '{}')",
        what, curve.x_name, curve.y_name));
  for (const auto& line : curve.provenance)
    if (line.find_first_of("\n\r") != std::string::npos)
      throw std::invalid_argument(fmt::format("{}: provenance line holds a newline: '{}'", what, line));
  for (const auto& line : curve.provenance) out << (line.empty() ? "#" : "# " + line) << '\n';
  out << curve.x_name << ',' << curve.y_name << '\n';
  // fmt's default format for double is the shortest representation that round-trips.
  for (std::size_t i = 0; i < curve.x.size(); ++i) out << fmt::format("{},{}\n", curve.x[i], curve.y[i]);
  if (!out) throw std::runtime_error(what + ": write failed");
}

void write_reference_curve(const ReferenceCurve& curve, const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::out | std::ios::trunc);
  if (!out)
    throw std::runtime_error(fmt::format("reference file {}: cannot open for writing", path.string()));
  write_reference_curve(curve, out);
  out.close();
  if (!out) throw std::runtime_error(fmt::format("reference file {}: write failed", path.string()));
}

void sort_by_abscissa(ReferenceCurve& curve) {
  check_same_length_finite(curve.x, curve.y,
                           fmt::format("sorting reference curve '{}'", curve.source_path));
  std::vector<std::size_t> order(curve.x.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return curve.x[a] < curve.x[b]; });
  std::vector<double> xs(order.size()), ys(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    xs[k] = curve.x[order[k]];
    ys[k] = curve.y[order[k]];
  }
  curve.x = std::move(xs);
  curve.y = std::move(ys);
}

bool is_sorted_by_abscissa(const ReferenceCurve& curve) {
  return std::is_sorted(curve.x.begin(), curve.x.end());
}

FunctionSamples merge_duplicate_abscissae(const std::vector<double>& x, const std::vector<double>& y) {
  ReferenceCurve sorted;
  sorted.source_path = "function samples";
  sorted.x = x;
  sorted.y = y;
  sort_by_abscissa(sorted);
  FunctionSamples out;
  out.x.reserve(sorted.x.size());
  out.y.reserve(sorted.y.size());
  std::size_t i = 0;
  while (i < sorted.x.size()) {
    std::size_t j = i;
    double sum = 0.0;
    while (j < sorted.x.size() && sorted.x[j] == sorted.x[i]) sum += sorted.y[j++];
    out.x.push_back(sorted.x[i]);
    out.y.push_back(sum / static_cast<double>(j - i));
    out.merged_points += j - i - 1;
    i = j;
  }
  return out;
}

CurvePeak find_peak(const ReferenceCurve& curve) {
  curve.validate();
  CurvePeak peak{curve.x[0], curve.y[0], 0};
  for (std::size_t i = 1; i < curve.size(); ++i)
    if (curve.y[i] > peak.y) peak = {curve.x[i], curve.y[i], i};
  return peak;
}

std::string provenance_line(const ReferenceCurve& curve) {
  std::string out;
  for (const std::string& line : curve.provenance) out += (out.empty() ? "" : " / ") + line;
  return out;
}

}  // namespace slamsph::verification
