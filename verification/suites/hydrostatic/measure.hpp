#pragma once
// One resolution of the hydrostatic suite: the tank run through run_scene, with an observer that
// samples, every plan.sample_interval of simulated time, what the run file does not hold: the
// probe errors, the kinetic energy, the surface level, the particle drift by id, and the
// centreline pressure profile over the averaging window.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "verification/suites/hydrostatic/hydrostatic_suite.hpp"

namespace slamsph::verification::hydrostatic {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The pressure profile of the figures: Shepard probes at x = W/2, depths d = k H / 20, k = 1..19
// (the verdicts use the case file's probes only: those lie a full support from the bottom and from
// the surface, where the one-sided Shepard sum is biased by the pressure gradient).
inline constexpr int kProfileDivisions = 20;
// Depth bands for the number-density evidence table: quarters of the still-water depth (the top
// one also takes whatever rose above H).
inline constexpr int kBands = 4;

struct ResolutionRun {
  int n = 0;
  std::string label;  // "n25"
  double dx = 0.0, H = 0.0, width = 0.0, c0 = 0.0, h = 0.0, end_time = 0.0, g = 0.0, rho0 = 0.0;
  double rho_g_H = 0.0, mass0 = 0.0, mass_end = kNaN;
  int threads = 0;
  bool completed = false;
  std::string diagnosis;
  double reached = 0.0;
  std::size_t particles = 0, fluid = 0;
  std::int64_t steps = 0;
  double wall = 0.0;
  // Samples.
  std::vector<double> t, ke, level, drift;
  std::vector<std::vector<double>> probe_err;  // [probe][sample]: (p - rho0 g d) / (rho0 g H)
  std::vector<double> profile_depth, profile_sum;  // summed p / (rho0 g H) over the window
  std::size_t profile_samples = 0;
  // Number density psi dx^2 of the fluid by depth band, at the start and at the end.
  std::vector<double> psi_start, psi_end;
};

// Runs resolution n = H / dx of the plan's case; the run file goes into run_dir.
ResolutionRun measure_resolution(const std::filesystem::path& case_file,
                                 const std::filesystem::path& run_dir, const HydrostaticPlan& plan,
                                 int n);

// "dx = 25 mm (H/dx = 20)": the run's name in figures and notes.
std::string run_name(const ResolutionRun& r);

}  // namespace slamsph::verification::hydrostatic
