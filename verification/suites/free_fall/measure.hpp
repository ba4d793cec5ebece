#pragma once
// A free-fall run and what the suite reads from its run file.
#include <cstdint>
#include <string>
#include <vector>

#include "verification/suites/free_fall/plan.hpp"

namespace slamsph::verification::free_fall {

struct FallRun {
  std::string name;
  double density = 0.0, mass = 0.0;
  std::vector<double> t, z, v;            // keel height above the still surface, downward speed
  std::vector<std::vector<double>> p;     // sensors
  double wall = 0.0;
  std::int64_t steps = 0, particles = 0;
  // A run that stopped early leaves no kinematics to judge (t is then empty).
  bool has_kinematics() const { return t.size() >= 3; }
};

// Runs the body's scene through run_scene into o.run_dir and reads its series back.
FallRun run_body(const FreeFallOptions& o, const FallingBody& body);

// y at `when` by linear interpolation between the samples around it (NaN beyond the last).
double at_time(const std::vector<double>& t, const std::vector<double>& y, double when);

}  // namespace slamsph::verification::free_fall
