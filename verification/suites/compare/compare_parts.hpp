#pragma once
// The two halves of `slamsph compare` (compare.hpp): wedge entries and still tanks. Internal to
// this folder.
#include <string>
#include <vector>

#include "verification/suites/compare/compare.hpp"

namespace slamsph::verification::compare {

// A file as reports name it: its name alone (reports carry no absolute path of the machine).
std::string file_name(const std::string& path);

// Appends the wedge runs' figures, tables, notes and lines.
void compare_wedge_runs(const std::vector<std::string>& run_files,
                        const std::vector<std::string>& curves, RunComparison& out);

// Appends the still tanks' table, notes and lines; the window is [settle_time, end]. A tank that
// cannot be compared with hydrostatics (no probe, gravity off, too short) throws where
// `required`, else it is left out with a note (its series may still be compared).
void compare_tank_runs(const std::vector<std::string>& run_files, double settle_time,
                       bool required, RunComparison& out);

// A /series column and the curve it is compared with ("COLUMN=FILE" on the command line).
struct SeriesCurve {
  std::string column, file;
};
// Throws std::invalid_argument for a spec that is not COLUMN=FILE.
std::vector<SeriesCurve> parse_series_curves(const std::vector<std::string>& specs);

// Appends, for each curve, a figure of the column of every run file beside it, the norms table
// and the lines. The runs' time is the abscissa: the curve's first column must be t [s].
void compare_series(const std::vector<std::string>& run_files,
                    const std::vector<SeriesCurve>& curves, RunComparison& out);

}  // namespace slamsph::verification::compare
