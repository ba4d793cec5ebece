#pragma once
// Hydrostatic equilibrium suite: the still-water tank of a case file (verification/cases/
// hydrostatic/) run with the solver's own tank scene, started from its hydrostatic state, at three
// or more resolutions (dx = H / n). After a settling time, over the averaging window [t_s, T]:
//   - the time-mean pressure at the case's interior probes (Shepard interpolation over the fluid,
//     Simulation::probe) against rho0 g d, d = H - y, H = lattice_surface(scene), as
//     |p_mean - rho0 g d| / (rho0 g H); the largest instantaneous error in the window; the observed
//     order of the time-mean error over the resolutions (least-squares fit of log error on log dx);
//   - the kinetic energy per unit mass against g H, and its growth: the mean over the last quarter
//     of the run over the mean over the quarter before;
//   - particle drift: the rms displacement of the fluid particles from their start, by id, at T,
//     in dx; free-surface level drift: the largest change of the surface level (the mean over the
//     interior columns of width dx of the highest fluid particle) from its start, in dx.
// A run that stops early (a named failure) gets NaN for all of its values, so its verdicts fail.
// Every value is judged against the metrics file; the set-up, the theory and every number are
// explained in verification/cases/hydrostatic/README.md.
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "verification/report/results.hpp"

namespace slamsph::verification {

// What the suite runs: the case, the resolutions and the windows.
struct HydrostaticPlan {
  std::string variant;     // "default" | "acceptance": the first part of every metric name
  std::string suite;       // results file stem ("hydrostatic", "hydrostatic_acceptance")
  std::string title;       // report heading
  std::string case_file;   // scene file in the metrics file's directory
  std::vector<int> layers;  // n = H / dx of each resolution, coarsest first (at least three)
  double settle_time = 0.5;       // [s] start t_s of the averaging window; it ends at run.end_time
  double sample_interval = 0.005;  // [s] between samples of probes, energy, surface and drift
};

// The default ctest: a 1.0 m x 0.5 m tank, n = 25, 35, 50 (dx = 20, 14.3, 10 mm), 2 s.
const HydrostaticPlan& hydrostatic_default_plan();
// The acceptance sweep: the thesis tank (2.8 m wide, 1.0 m deep), n = 50, 70, 100, 2 s.
const HydrostaticPlan& hydrostatic_acceptance_plan();

// Runs the plan; the case file is looked up beside `metrics_file`. Verdict case names are
// "<variant>/n<n>" per resolution and "<variant>" for the fits; metric names
// "<variant>.n<n>.<what>[.<probe>]" and "<variant>.pressure_order.<probe>", as in the metrics
// file. `progress` (may be null) gets one line per finished run. Throws only when the metrics or
// the case file cannot be read.
SuiteResults run_hydrostatic_suite(const std::filesystem::path& metrics_file,
                                   const HydrostaticPlan& plan = hydrostatic_default_plan(),
                                   std::ostream* progress = nullptr);

}  // namespace slamsph::verification
