#include "verification/suites/convergence/plan.hpp"

namespace slamsph::verification::suites::convergence {

const std::vector<std::string>& operator_list() {
  static const std::vector<std::string> v = {
      "interpolation_plain", "interpolation_shepard", "gradient_plain",
      "gradient_difference", "gradient_corrected",    "momentum_plain",
      "momentum_corrected",  "continuity_plain",      "continuity_corrected",
      "viscous_plain",       "viscous_corrected"};
  return v;
}

const std::vector<std::string>& lattice_list() {
  static const std::vector<std::string> v = {"uniform", "perturbed"};
  return v;
}

const std::vector<std::string>& kernel_list() {
  static const std::vector<std::string> v = {"quintic", "wendland_c2", "cubic"};
  return v;
}

double lattice_jitter(const std::string& lattice) { return lattice == "perturbed" ? kJitter : 0.0; }

}  // namespace slamsph::verification::suites::convergence
