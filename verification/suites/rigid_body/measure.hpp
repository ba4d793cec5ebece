#pragma once
// Each check run through run_scene, with an observer that takes what the check measures.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace slamsph::verification::rigid_body {

// Keel position against y0 - g t^2 / 2 over kFreeFallSteps steps, and the speed at the end.
struct FreeFallMeasure {
  double worst_position_error_dx = 0.0;  // largest |y - (y0 - g t^2/2)| / dx over the steps
  double velocity_error = 0.0;           // |v + g t| / (g t) at the last step
  std::vector<double> t, error_dx;       // every 15th step, for the figure
};
FreeFallMeasure measure_free_fall(const std::filesystem::path& run_dir);

// Particle distances and turned angle after kSpinSteps steps.
struct SpinMeasure {
  double distance_error_dx = 0.0;  // largest change of a sampled particle distance, in dx
  double angle_error = 0.0;        // |theta - omega t| / (omega t)
};
SpinMeasure measure_spin(const std::filesystem::path& run_dir);

// The fluid's total force sum m_i a_i against the force on the body, at the first evaluation.
struct ForceBalanceMeasure {
  double imbalance = 0.0;   // |F_fluid + F_body| / sum m_i |a_i|
  double body_share = 0.0;  // |F_body| / sum m_i |a_i|
};
ForceBalanceMeasure measure_force_balance(const std::filesystem::path& run_dir);

// The keel's depth below the initial still level every 20 steps, and Archimedes's prediction.
struct FloatingMeasure {
  double end_time = 0.0;
  double dx = 0.0;
  double draft = 0.0;    // d with d^2 / tan b = M / rho0, below the risen level
  double settled = 0.0;  // d - A_sub / W: the keel's depth below the initial level
  std::vector<double> t, depth;
};
FloatingMeasure measure_floating(const std::filesystem::path& run_dir);

}  // namespace slamsph::verification::rigid_body
