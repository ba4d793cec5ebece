#pragma once
// `slamsph compare`: run files that no suite planned, measured as the suites measure their own.
// - Wedge entries at constant velocity (any deadrise, entry speed, breadth, tank, spacing or
//   scheme), as the Zhao-Faltinsen suite measures its runs (verification/suites/zhao_faltinsen/:
//   the pooled Cp(zeta), its peak with the standard error under the acoustic ringing, the force
//   coefficients, the band means), against the in-house similarity solution of their deadrise,
//   Wagner's outer solution and the MLM, and against any Cp(zeta) curves the user supplies in the
//   reference-curve CSV format (verification/references/reference_curve.hpp). Runs of one case at
//   several spacings form a ladder, with the suite's convergence table and figures.
// - Any /series column of any run (the body's velocity or force, a probe's pressure) against a
//   supplied time history: the error norms over the overlap and the peaks.
// - Still tanks, as the hydrostatic suite measures its probes (verification/suites/hydrostatic/):
//   the time-mean excess of each probe's pressure over rho0 g d, in rho0 g H, after a settling
//   time, with the run's wall time and rate.
// Numbers, not verdicts: no metric file holds tolerances for a run nobody planned.
#include <string>
#include <vector>

#include "verification/report/results.hpp"

namespace slamsph::verification {

struct CompareOptions {
  std::vector<std::string> run_files;
  std::vector<std::string> curves;  // Cp(zeta) CSV files: zeta = z / (V t) first, Cp second
  // "COLUMN=FILE.csv": a /series column of every run file against a curve of t [s] (the run
  // file's time) and the column's SI unit, for any run (a body's velocity or force, a probe).
  std::vector<std::string> series;
  std::string name = "compare";     // the results' name: [a-z0-9_]+
  double settle_time = -1.0;        // still tanks: the window's start [s]; < 0: the hydrostatic
                                    // suite's (hydrostatic_default_plan().settle_time)
};

struct RunComparison {
  SuiteResults results;            // rendered by write_report
  std::vector<std::string> lines;  // one line per run (and per run and curve) for the terminal
};

// Throws std::invalid_argument, naming the file and what to change, for input that cannot be
// compared: no run file, a file that is not a run file, a wedge that is not driven at constant
// velocity, a wedge run that ends before its similarity window T = B tan(beta) / (pi V), a tank
// run that ends before the settling time, two runs of one case at one spacing, a curve file that
// does not read, curves with no wedge run to compare them with, a --series that is not
// COLUMN=FILE or names a column a run file does not have.
RunComparison compare_runs(const CompareOptions& options);

}  // namespace slamsph::verification
