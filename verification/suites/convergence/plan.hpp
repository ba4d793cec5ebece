#pragma once
// Which lattices, kernels and operators the derivative convergence suite measures, and the
// constants of the set-up. The method is in verification/cases/convergence/README.md.
#include <string>
#include <vector>

namespace slamsph::verification::suites::convergence {

// Lattices n x n on the unit square: dx = 1/n, refinement ratio about sqrt 2.
inline const std::vector<int> kResolutions = {32, 45, 64, 90, 128, 181, 256, 362, 512};
// Perturbed lattice: each coordinate moved by U(-J dx, J dx), fixed seed (plus n).
inline constexpr double kJitter = 0.1;
inline constexpr unsigned kSeed = 20060401u;
// Errors over the fixed window [1/4, 3/4]^2; every particle in it at least kMarginSupports supports
// from the lattice edge, so that its neighbours' volumes come from complete supports.
inline constexpr double kWindowLo = 0.25, kWindowHi = 0.75;
inline constexpr double kMarginSupports = 2.0;
// Field amplitudes and the equation of state the solver's terms see.
inline constexpr double kP0 = 1000.0;  // Pa: rho = rho0 (1 + p/B)^(1/7) stays within 0.1 % of rho0
inline constexpr double kU = 1.0;      // m/s
inline constexpr double kRho0 = 1000.0, kC0 = 40.0, kGamma = 7.0;
// Kinematic viscosity of the viscous-term measurement (the term is linear in nu).
inline constexpr double kNu = 1.0;  // m^2/s

// The names used in metric names and verdict case names. Function-local statics: the test
// registers its data-driven cases from these lists during static initialisation.
const std::vector<std::string>& operator_list();
const std::vector<std::string>& lattice_list();  // "uniform", "perturbed"
const std::vector<std::string>& kernel_list();
// The jitter of a lattice, in units of dx.
double lattice_jitter(const std::string& lattice);

}  // namespace slamsph::verification::suites::convergence
