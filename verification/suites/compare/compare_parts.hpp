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

// Appends the still tanks' table, notes and lines; the window is [settle_time, end].
void compare_tank_runs(const std::vector<std::string>& run_files, double settle_time,
                       RunComparison& out);

}  // namespace slamsph::verification::compare
