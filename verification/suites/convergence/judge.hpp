#pragma once
// Numbers -> verdicts: one kernel on one lattice against verification/cases/convergence/
// metrics.toml. Per operator "<kernel>.<lattice>.<op>.<what>" filed under "<kernel>/<lattice>/<op>";
// the lattice-wide checks under "<kernel>/<lattice>". Only the metrics the file holds are judged
// (the file chooses which orders, levels and floors matter for each operator).
#include "verification/suites/common/suite_support.hpp"
#include "verification/suites/convergence/series.hpp"

namespace slamsph::verification::suites::convergence {

void judge_series(const LatticeSeries& s, MetricBook& book);

}  // namespace slamsph::verification::suites::convergence
