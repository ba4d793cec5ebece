#pragma once
// The two bodies of the free-fall suite and the scene of each.
#include <string>
#include <vector>

#include "solver/scene.hpp"
#include "verification/suites/free_fall/free_fall_suite.hpp"

namespace slamsph::verification::free_fall {

struct FallingBody {
  std::string name;  // "thesis_density", "true_mass": the verdicts' case names
  double density;    // [kg/m^3]
};

// The body at the water's density (the thesis's assumption), then at its true density.
std::vector<FallingBody> bodies(const FreeFallOptions& o, const Scene& base);

// The case file with the options' overrides, the body's density and the run named
// free_fall_<body><label>.
Scene body_scene(const FreeFallOptions& o, const FallingBody& body);

}  // namespace slamsph::verification::free_fall
