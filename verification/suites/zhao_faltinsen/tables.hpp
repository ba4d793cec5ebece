#pragma once
// The Zhao-Faltinsen suite's tables: every run with its measured numbers, the convergence over the
// sweep (Richardson, GCI, fitted order) and the cost per step beside the thesis's Table 4.1.
#include <vector>

#include "verification/report/results.hpp"
#include "verification/suites/zhao_faltinsen/measure.hpp"

namespace slamsph::verification::zhao_faltinsen {

// Appends the runs table, the convergence table (where a case has three completed runs) and the
// cost table to res.tables.
void add_tables(SuiteResults& res, const std::vector<CaseResult>& cases);

}  // namespace slamsph::verification::zhao_faltinsen
