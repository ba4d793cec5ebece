#pragma once
// `slamsph compare`: wedge runs that no suite planned (any deadrise, entry speed, breadth, tank,
// spacing or scheme) measured from their run files exactly as the Zhao-Faltinsen suite measures
// its own (verification/suites/zhao_faltinsen/: the pooled Cp(zeta), its peak with the standard
// error under the acoustic ringing, the force coefficients, the band means), against the
// in-house similarity solution of their deadrise, Wagner's outer solution and the MLM, and
// against any Cp(zeta) curves the user supplies in the reference-curve CSV format
// (verification/references/reference_curve.hpp). Runs of one case at several spacings form a
// ladder, with the suite's convergence table and figures. Numbers, not verdicts: no metric file
// holds tolerances for a case nobody planned.
#include <string>
#include <vector>

#include "verification/report/results.hpp"

namespace slamsph::verification {

struct WedgeComparisonOptions {
  std::vector<std::string> run_files;
  std::vector<std::string> curves;  // Cp(zeta) CSV files: zeta = z / (V t) first, Cp second
  std::string name = "compare";     // the results' name: [a-z0-9_]+
};

struct WedgeComparison {
  SuiteResults results;            // rendered by write_report
  std::vector<std::string> lines;  // one line per run (and per run and curve) for the terminal
};

// Throws std::invalid_argument, naming the file and what to change, for input that cannot be
// compared: no run file, a file that is not a run file, a still-tank run, a wedge that is not
// driven at constant velocity, a run that ends before its similarity window T = B tan(beta) /
// (pi V), two runs of one case at one spacing, a curve file that does not read.
WedgeComparison compare_wedge_runs(const WedgeComparisonOptions& options);

}  // namespace slamsph::verification
