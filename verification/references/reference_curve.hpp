#pragma once
// Reference curves and tables: the CSV format shared by the project's reference_data/ and the
// digitised literature curves found through the reference search path.
//
// File format (read and written exactly like this):
//   # provenance line              zero or more '#' comment lines (source, figure, digitiser,
//   # another provenance line      units, licence, uncertainty); the text after "# " is kept
//   x_name,y_name                  one header line, comma separated column names
//   -0.98,4.65                     comma separated numbers, one row per line
// Blank lines are ignored anywhere; '#' lines after the header are provenance too. Leading and
// trailing blanks around fields are ignored, a trailing '\r' (CRLF files) and a UTF-8 BOM are
// tolerated. Every data row has as many fields as the header. A malformed or non-finite number, a
// wrong field count or a missing header throws std::runtime_error naming the file and the line.
//
// Point order: digitised curves come in stroke order, may run backwards and may hold exact duplicate
// abscissae where the digitiser followed a near-vertical segment (the curves are rounded to five
// significant digits, so a steep drop produces repeated x with different y). The reader keeps every
// point and sorts the curve by abscissa with a stable sort, so points with equal x keep their file
// order. Where a curve has to be used as a function of x (interpolation, norms), the rule is:
//   exact duplicate abscissae are merged into one point whose ordinate is the mean of theirs
// (see merge_duplicate_abscissae). Nearly equal but distinct abscissae are kept as they are.
#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace slamsph::verification {

// A table with any number of named columns, rows in file order.
struct ReferenceTable {
  std::vector<std::string> provenance;    // the '#' lines, without the leading "# "
  std::vector<std::string> column_names;  // from the header line
  std::vector<std::vector<double>> columns;  // columns[j][i]: row i of column j
  std::string source_path;                // file it was read from (or the name given to the parser)

  std::size_t row_count() const { return columns.empty() ? 0 : columns.front().size(); }
  // The column called `name`; throws std::out_of_range naming the table and the column otherwise.
  const std::vector<double>& column(const std::string& name) const;
};

// A two-column curve y(x).
struct ReferenceCurve {
  std::vector<std::string> provenance;
  std::string x_name, y_name;
  std::vector<double> x, y;
  std::string source_path;

  std::size_t size() const { return x.size(); }
  // Throws std::invalid_argument when x and y differ in length, are empty or hold non-finite values.
  void validate() const;
};

// Parses a table from `in`; `source_name` is used in error messages and stored as source_path.
ReferenceTable parse_reference_table(std::istream& in, const std::string& source_name);
// Reads a table from a file; throws std::runtime_error if the file cannot be opened.
ReferenceTable read_reference_table(const std::filesystem::path& path);

// Parses/reads a curve: a table with exactly two columns, sorted by abscissa (stable).
ReferenceCurve parse_reference_curve(std::istream& in, const std::string& source_name);
ReferenceCurve read_reference_curve(const std::filesystem::path& path);
// Two named columns of a table as a curve, sorted by abscissa (stable).
ReferenceCurve curve_from_table(const ReferenceTable& table, const std::string& x_column,
                                const std::string& y_column);

// Writes the curve in the file format above: "# " + each provenance line, the header, then one
// "x,y" row per point with the shortest decimal form that reads back to the same double, so a
// write-read round trip keeps points bit for bit. Throws std::invalid_argument for a curve that
// cannot be written faithfully (names or provenance holding newlines, names holding commas,
// mismatched lengths) and std::runtime_error if the file cannot be written.
void write_reference_curve(const ReferenceCurve& curve, std::ostream& out);
void write_reference_curve(const ReferenceCurve& curve, const std::filesystem::path& path);

// The provenance lines joined by " / " (empty when there are none), for a note or a caption.
std::string provenance_line(const ReferenceCurve& curve);

// Stable sort of the points by abscissa (equal abscissae keep their relative order).
void sort_by_abscissa(ReferenceCurve& curve);
bool is_sorted_by_abscissa(const ReferenceCurve& curve);

// Samples of a function: strictly increasing x.
struct FunctionSamples {
  std::vector<double> x, y;
  std::size_t merged_points = 0;  // how many input points were absorbed by merging duplicates
};
// The curve as a function of x: stable sort by abscissa, then every run of exactly equal abscissae
// becomes one point with the mean of the run's ordinates. Throws std::invalid_argument for
// mismatched lengths or non-finite values.
FunctionSamples merge_duplicate_abscissae(const std::vector<double>& x, const std::vector<double>& y);

// The largest ordinate of a curve and where it is (first such point in the curve's order).
struct CurvePeak {
  double x = 0.0, y = 0.0;
  std::size_t index = 0;
};
// Throws std::invalid_argument for an empty curve.
CurvePeak find_peak(const ReferenceCurve& curve);

}  // namespace slamsph::verification
