#pragma once
// Numbers -> the report: the table of observed orders, one log-log figure per kernel and lattice,
// and the notes (the run's numbers; the method is in the case README).
#include <string>

#include "verification/report/results.hpp"
#include "verification/suites/convergence/series.hpp"

namespace slamsph::verification::suites::convergence {

Table orders_table();
void add_order_rows(const LatticeSeries& s, Table& orders);
Figure series_figure(const LatticeSeries& s);
std::string series_note(const LatticeSeries& s);
std::string setup_note();

}  // namespace slamsph::verification::suites::convergence
