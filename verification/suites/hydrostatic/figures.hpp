#pragma once
// What the report shows of the hydrostatic suite: tables (tables.cpp), figures (figures.cpp) and
// notes (notes.cpp); the values they show are those the judge computed.
#include <string>
#include <vector>

#include "solver/scene.hpp"
#include "verification/report/results.hpp"
#include "verification/suites/hydrostatic/judge.hpp"

namespace slamsph::verification::hydrostatic {

// The suite's runs and what was made of them.
struct SuiteView {
  const HydrostaticPlan& plan;
  const std::vector<Probe>& probes;
  const std::vector<ResolutionRun>& runs;
  const std::vector<RunMetrics>& metrics;
  const std::vector<ProbeOrder>& orders;
  double end_time() const { return runs.front().end_time; }
  // The quarter-wave period 4 H / c0 of the water column.
  double acoustic_period() const { return 4.0 * runs.front().H / runs.front().c0; }
};

// Runs, measured values per resolution, observed orders, number density by depth band.
std::vector<Table> tables(const SuiteView& v);
// Pressure profile and its error, kinetic energy, pressure history and ringing, surface level,
// particle drift, convergence of the pressure error.
std::vector<Figure> figures(const SuiteView& v);
// The numbers of the set-up, what could not be fitted, which runs stopped and which verdicts
// failed.
std::vector<std::string> notes(const SuiteView& v, const std::vector<Verdict>& verdicts);

// Number formats of the tables and notes.
std::string g3(double v);
std::string g4(double v);
std::string percent(double v);

}  // namespace slamsph::verification::hydrostatic
