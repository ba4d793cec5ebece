#include "verification/suites/free_fall/plan.hpp"

#include <cstdio>

namespace slamsph::verification::free_fall {

std::vector<FallingBody> bodies(const FreeFallOptions& o, const Scene& base) {
  return {{"thesis_density", base.fluid.rho0}, {"true_mass", o.true_density}};
}

Scene body_scene(const FreeFallOptions& o, const FallingBody& body) {
  std::vector<std::string> sets = o.overrides;
  char buf[64];
  std::snprintf(buf, sizeof buf, "motion.body_density=%.17g", body.density);
  sets.push_back(buf);
  sets.push_back("scene.name=\"free_fall_" + body.name + o.label + "\"");
  return load_scene(o.case_file.string(), sets);
}

}  // namespace slamsph::verification::free_fall
